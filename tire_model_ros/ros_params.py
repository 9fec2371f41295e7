"""ROS parameters of the tire node: the ``tire.*`` tree and the node's own settings.

Every field of the core schema (:data:`tire_model_ros.parameters.SCHEMA`) becomes a ROS
parameter ``tire.<dotted name>`` with a ``ParameterDescriptor`` that carries its units and
rule. The ``tire.*`` parameters and the numeric node parameters use dynamic typing, so a
value of the wrong type (``1`` for ``1.0``, a string for a number) reaches the core's
validation and is rejected with its name, value and rule. rclpy would otherwise raise its
own type error at start-up.
"""

from __future__ import annotations

from dataclasses import dataclass
import math
from typing import Any

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.parameter import Parameter

from .parameters import PREFIX, Field

DEFAULT_WHEELS = ['front_left', 'front_right', 'rear_left', 'rear_right']
RELIABILITIES = ('best_effort', 'reliable')


@dataclass(frozen=True)
class NodeParameter:
    """One of the node's own parameters."""

    name: str
    default: Any
    description: str
    constraints: str = ''
    read_only: bool = False
    numeric: bool = False


NODE_PARAMETERS: tuple[NodeParameter, ...] = (
    NodeParameter('wheels', DEFAULT_WHEELS,
                  'Wheel names; each wheel W uses the topics W/kinematics, W/load, W/wrench.',
                  'unique, valid ROS names', read_only=True),
    NodeParameter('wheel_sides', Parameter.Type.STRING_ARRAY,
                  'Side of each wheel (left/right). Not set: taken from the wheel names. '
                  'No modelled effect mirrors yet (ply steer acts alike on both sides).',
                  'one of left, right per wheel', read_only=True),
    NodeParameter('tire_preset', 'default', 'Shipped tire preset used as the base set.',
                  'a name in config/tires', read_only=True),
    NodeParameter('tire_file', '',
                  'A tire parameter file used as the base instead of tire_preset.',
                  'path to a YAML file with a tire: mapping', read_only=True),
    NodeParameter('axis_convention', 'iso',
                  'Axes of inputs and outputs: iso (ISO 8855, REP 103) or sae (SAE J670).',
                  'iso or sae'),
    NodeParameter('frame_id_template', '{wheel}_tire',
                  'header.frame_id of each wrench; {wheel} and {node} are replaced.'),
    NodeParameter('max_load_age', 0.1,
                  'A load older than this (message-stamp time) is stale [s]; 0 = no check.',
                  '>= 0', numeric=True),
    NodeParameter('road_friction_scale', 1.0,
                  'Multiplies both peak frictions (wet road, ice) [-].', '0 < value <= 10',
                  numeric=True),
    NodeParameter('pressure', 0.0,
                  'Inflation pressure for the eq 1 sensitivities [Pa]; 0 = the tire reference.',
                  '>= 0', numeric=True),
    NodeParameter('temperature', 0.0,
                  'Tire temperature for the eq 1 sensitivities [K]; 0 = the tire reference.',
                  '>= 0', numeric=True),
    NodeParameter('diagnostics_period', 1.0, 'Period of /diagnostics [s] (steady clock).',
                  '> 0', numeric=True),
    NodeParameter('qos.input.reliability', 'best_effort',
                  'Reliability of the kinematics and load subscriptions (best_effort also '
                  'receives from reliable publishers such as ros2 bag play).',
                  'best_effort or reliable', read_only=True),
    NodeParameter('qos.input.depth', 100, 'History depth of the subscriptions.', '>= 1',
                  read_only=True),
    NodeParameter('qos.output.reliability', 'reliable',
                  'Reliability of the wrench publishers.', 'best_effort or reliable',
                  read_only=True),
    NodeParameter('qos.output.depth', 100, 'History depth of the wrench publishers.', '>= 1',
                  read_only=True),
    NodeParameter('executor', 'events',
                  'events (rclpy.experimental.EventsExecutor, the fastest) or single '
                  '(SingleThreadedExecutor); falls back to single.', 'events or single',
                  read_only=True),
)
RUNTIME_NODE_PARAMETERS = frozenset(p.name for p in NODE_PARAMETERS if not p.read_only)


def node_descriptor(p: NodeParameter) -> ParameterDescriptor:
    """Build the descriptor of one node parameter."""
    return ParameterDescriptor(name=p.name, description=p.description,
                               additional_constraints=p.constraints, read_only=p.read_only,
                               dynamic_typing=p.numeric)


def tire_descriptor(field: Field) -> ParameterDescriptor:
    """Build the descriptor of one ``tire.*`` parameter from the core schema."""
    if field.kind == 'choice':
        rule = 'one of ' + ', '.join(field.choices)
    elif field.kind == 'floats':
        rule = f'{field.length} finite numbers'
    elif field.kind == 'float':
        rule = field.rule().replace('must ', '')
    else:
        rule = 'a string'
    return ParameterDescriptor(name=PREFIX + field.name, description=field.description,
                               additional_constraints=rule, dynamic_typing=True)


def tire_parameter_value(value: Any) -> Any:
    """Convert a core value to a ROS parameter value (tuples become lists)."""
    return list(value) if isinstance(value, tuple) else value


def from_ros(value: Any) -> Any:
    """Convert a ROS parameter value to a plain Python value (arrays become lists)."""
    if value is None or isinstance(value, (str, bool, int, float)):
        return value
    try:
        return list(value)
    except TypeError:
        return value


def number(name: str, value: Any, *, low: float = -math.inf, strict: bool = False,
           integer: bool = False) -> float:
    """Check a numeric node parameter; ValueError naming name, value and rule."""
    ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    if ok and integer:
        ok = float(value).is_integer()
    if ok:
        x = float(value)
        ok = math.isfinite(x) and (x > low if strict else x >= low)
    if not ok:
        kind = 'an integer' if integer else 'a finite number'
        raise ValueError(f"{name} = {value!r}: must be {kind} {'>' if strict else '>='} "
                         f'{low:g}')
    return float(value)


def choice(name: str, value: Any, choices: tuple[str, ...]) -> str:
    """Check a string choice; ValueError naming name, value and the choices."""
    if value not in choices:
        raise ValueError(f'{name} = {value!r}: must be one of {list(choices)}')
    return value
