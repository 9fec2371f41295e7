"""
The tire node's own parameters, as fields of the one validation vocabulary.

The tire's parameters are the ``tire.*`` fields of its model's schema; these are the
rest. :func:`node_settings` checks a set of them and fills in the defaults.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import replace
from typing import Any

from .road_parameters import MARKER_FIELDS, ROAD_FIELDS
from ..core.errors import ParameterError, suggestion
from ..core.operating_point import OPERATING_POINT
from ..core.parameters import PREFIX
from ..core.schema import Field, Schema
from ..core.wheels import FOUR_WHEELS
from ..transient.relaxation import SETTINGS as TRANSIENT_SETTINGS
from ..wheel.kinematics import SPIN_AXES

DEFAULT_NODE_NAME = 'tire_force_node'
#: What each wheel's input is: slips and a load, or the wheel link's state.
INPUTS = ('slips', 'state')
RELIABILITIES = ('best_effort', 'reliable')
#: Parameters rclpy itself gives every node; never ours to reject.
ROS_OWN = ('use_sim_time', 'start_type_description_service')

NODE_SCHEMA = Schema([
    Field('wheels', 'strings', list(FOUR_WHEELS),
          'Wheel names; each wheel W uses the topics W/kinematics (or W/state), W/load and '
          'W/wrench.', read_only=True),
    Field('input', 'choice', 'slips',
          'What each wheel W gives: slips (W/kinematics: kappa, alpha, gamma; and W/load) '
          'or state (W/state: nav_msgs/Odometry of the wheel link; the node computes the '
          'slips, inclination, speed and contact point, and the wrench at the wheel '
          'centre).', choices=INPUTS, read_only=True),
    Field('load_source', 'choice', 'deflection',
          'input state: the normal load from the deflection (Fz = C_z delta + D_z '
          'd(delta)/dt of the wheel-centre height; the tire needs geometry.'
          'vertical_stiffness) or from the topic W/load.', choices=('deflection', 'topic'),
          read_only=True),
    Field('wrench_frame', 'choice', 'wheel',
          'input state: frame of the wrench at the wheel centre: wheel (the link, the '
          "state's child_frame_id) or world (the state's header.frame_id).",
          choices=('wheel', 'world')),
    Field('spin_axis', 'choice', '+y',
          'input state: the link axis about which a positive rotation rolls the wheel '
          'forward (+y: the usual URDF wheel joint).', choices=tuple(SPIN_AXES)),
    Field('road.height', 'float', 0.0,
          'input state: height of the flat road, z in the frame of the states [m].',
          unit='m', low=-1e4, high=1e4),
    *ROAD_FIELDS,
    Field('slip_speed_floor', 'float', 1.0,
          'input state: v_low of the low-speed slip rule [m/s]: below it the slip '
          'denominator is (Vx^2 + v_low^2) / (2 v_low), never 0.', unit='m/s', low=0.01,
          high=10.0),
    Field('turn_slip', 'bool', True,
          'input state: give the tire model the turn slip phi = psi_dot / V_c from the '
          "wheel's yaw rate (Pacejka 2012 sec. 4.3.3; bounded below slip_speed_floor); a "
          "model without turn slip (Salaani's) ignores it, and the node says so once."),
    # the transient-slip stage's settings (the carcass itself is the tire's tire.transient.*)
    *(replace(f, name=f'transient.{f.name}', label=f'transient.{f.name}',
              description=f'input state, transient slip: {f.description}')
      for f in TRANSIENT_SETTINGS),
    Field('wheel_sides', 'strings', None,
          'Side of each wheel: left, right or center. Not set: taken from the wheel names '
          '(front_left, fl, FL, lf, rear_l, ... are left; anything without a side is '
          'center). The conicity mirrors between left and right.', read_only=True),
    Field('tire_preset', 'str', 'default',
          'Shipped tire preset used as the base set; a change re-bases every tire.* '
          'parameter.'),
    Field('tire_file', 'str', '',
          'A tire file used as the base instead of tire_preset: a parameter file (YAML) or '
          'a Magic Formula .tir file. A change re-bases every tire.* parameter; setting it '
          'to the same path again re-reads the file (an edit on disk).'),
    Field('axis_convention', 'choice', 'iso',
          'Axes of inputs and outputs: iso (ISO 8855, REP 103) or sae (SAE J670).',
          choices=('iso', 'sae')),
    Field('frame_id_template', 'str', '{namespace}{wheel}_tire',
          'header.frame_id of each wrench; {wheel}, {node} and {namespace} (the node '
          "namespace and a slash, e.g. 'car1/'; empty in the root namespace) are replaced."),
    Field('max_load_age', 'float', 0.1,
          'A load further than this from the kinematics stamp, before or after it, is '
          'stale [s]; 0 = no check.', unit='s', low=0.0, high=3600.0),
    replace(OPERATING_POINT['road_friction_scale'], label='road_friction_scale'),
    replace(OPERATING_POINT['pressure'], default=0.0, label='pressure',
            description='Inflation pressure of the operating point [Pa]; 0 = the tire '
            'reference.'),
    replace(OPERATING_POINT['temperature'], default=0.0, label='temperature',
            description='Tire temperature of the operating point [K]; 0 = the tire '
            'reference.'),
    *MARKER_FIELDS,
    Field('diagnostics_period', 'float', 1.0, 'Period of /diagnostics [s] (steady clock).',
          unit='s', low=0.01, high=3600.0),
    Field('qos.input.reliability', 'choice', 'best_effort',
          'Reliability of the kinematics and load subscriptions (best_effort also '
          'receives from reliable publishers such as ros2 bag play).',
          choices=RELIABILITIES, read_only=True),
    Field('qos.input.depth', 'int', 100, 'History depth of the subscriptions.', low=1,
          high=10000, read_only=True),
    Field('qos.input.history', 'choice', 'keep_all',
          'History of the subscriptions: keep_last (depth) or keep_all.',
          choices=('keep_last', 'keep_all'), read_only=True),
    Field('qos.output.reliability', 'choice', 'reliable',
          'Reliability of the wrench publishers.', choices=RELIABILITIES, read_only=True),
    Field('qos.output.depth', 'int', 100, 'History depth of the wrench publishers.', low=1,
          high=10000, read_only=True),
    Field('executor', 'choice', 'events',
          'events (rclpy.experimental.EventsExecutor, the fastest) or single '
          '(SingleThreadedExecutor); falls back to single.', choices=('events', 'single'),
          read_only=True),
])
NODE_DEFAULTS = {f.name: f.default for f in NODE_SCHEMA}
RUNTIME_NODE_PARAMETERS = frozenset(f.name for f in NODE_SCHEMA if not f.read_only)


def is_tire_parameter(name: str) -> bool:
    """Tell whether ``name`` is one of the ``tire.*`` parameters."""
    return name.startswith(PREFIX)


def is_ros_own(name: str) -> bool:
    """Tell whether ``name`` is a parameter rclpy gives every node (not the node's own)."""
    return name in ROS_OWN or name.startswith('qos_overrides.')


def node_settings(values: Mapping[str, Any]) -> dict[str, Any]:
    """
    Check the node's own parameters in ``values``; all of them, defaults filled in.

    ``tire.*`` names and rclpy's own parameters are skipped; any other unknown name is a
    :class:`ParameterError` with a "did you mean". A value None leaves the default.
    """
    given = {}
    for name, value in values.items():
        if is_tire_parameter(name) or is_ros_own(name):
            continue
        if name not in NODE_SCHEMA:
            raise ParameterError(name, value, f'not a parameter of {DEFAULT_NODE_NAME}'
                                 + suggestion(name, NODE_SCHEMA.names()))
        if value is not None:
            given[name] = value
    settings = {f.name: f.default for f in NODE_SCHEMA}
    for name, value in given.items():
        settings[name] = NODE_SCHEMA[name].check(value)
    return settings
