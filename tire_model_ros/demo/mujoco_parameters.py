"""``mujoco_sim_node``'s parameters: their defaults, their check and the ``--help`` text."""

from __future__ import annotations

import os
import sys
from typing import Any

from .mujoco_drivers import MANEUVERS
from .tire_estimates import with_geometry, with_transient
from ..core.presets import load_tire
from ..core.wheels import FOUR_WHEELS

#: where the wrenches come from: the tire nodes over DDS, or the package in process
SOURCES = ('dds', 'in_process')


USAGE = """usage: mujoco_sim_node [-h] [--ros-args ...]

Drive the MuJoCo car (pip install mujoco) through a maneuver in lockstep with tire nodes
in input: state mode over DDS (W/state out, W/wrench back), or with the package's tire
model in process, then print a summary and exit. Wheels W: {wheels}.

parameters (-p NAME:=VALUE):
  maneuver (default step_steer): {maneuvers}
  wrench_source (default dds): dds (the tire nodes) or in_process (no tire node needed)
  tire (default default): preset or tire file; its geometry (R0, C_z) places the car,
      stabilises the spin integration and, in process, gives the wrenches (a preset
      without geometry takes the estimates of tire_model_ros.demo.tire_estimates)
  transient (default true): in process, transient slip and a standstill that holds:
      the tire's transient.* carcass stiffnesses, or the estimates for a preset that
      gives none; false: the steady-state model. Over DDS the tire nodes decide (the
      spin stabiliser follows the tire's own transient.* values)
  dt (default 0.001): time step [s], 0 < dt <= 0.01 (above 1 ms a standing car may
      limit-cycle: the tire's damping at standstill is explicit)
  duration (default 0: the maneuver's): simulated time [s]
  tire_namespace (default ''): namespace of the tire nodes' topics
  world_frame (default odom): header.frame_id of the states (z up)
  slip_speed_floor (default 1.0): v_low of the low-speed slip rule [m/s] (in process,
      and for the spin stabiliser: give the tire nodes' value)
  settle_time (default 0.5): peaks are reported after this start-up time [s]
  bag (default ''): write a bag of the run here (a folder; no .bag suffix)
  plot (default ''): write a PNG of the run here (needs matplotlib)
  step_timeout (default 2.0): seconds to wait for the tire nodes' answer to a step
  road_params (default ''): the tire nodes' params file of the maneuver's road (its
      road.* keys; python -m tire_model_ros.demo.road_files writes it): the world's hfield and
      the in-process tires read it; '' writes the maneuver's own into a temporary folder
  markers (default /front_tires/markers,/rear_tires/markers): the tire nodes' MarkerArray
      topics the bag records (over DDS), comma-separated; '' = none

example:
  mujoco_sim_node --ros-args -p maneuver:=braking_in_turn -p plot:=out/mujoco.png
  python -m tire_model_ros.demo.mujoco_sim_node --ros-args -p wrench_source:=in_process
  python -m tire_model_ros.demo.mujoco_sim_node --ros-args -p wrench_source:=in_process \
      -p maneuver:=park_on_grade -p plot:=out/park_on_grade.png

exit status: 0 done (also after SIGINT or SIGTERM), 2 invalid parameters or no mujoco,
3 the tire nodes did not answer, 4 a wrench in an unknown frame.
"""

PARAMETERS = (('maneuver', 'step_steer'), ('wrench_source', 'dds'), ('tire', 'default'),
              ('transient', True), ('dt', 0.001), ('duration', 0.0), ('tire_namespace', ''),
              ('world_frame', 'odom'), ('slip_speed_floor', 1.0), ('settle_time', 0.5),
              ('bag', ''), ('plot', ''), ('step_timeout', 2.0), ('road_params', ''),
              ('markers', '/front_tires/markers,/rear_tires/markers'))


def usage() -> str:
    """Return the ``--help`` text."""
    return USAGE.format(maneuvers=', '.join(sorted(MANEUVERS)), wheels=', '.join(FOUR_WHEELS))


def check_parameters(get: dict[str, Any]) -> tuple[Any, Any]:
    """Validate the parameters; return (maneuver, tire). ValueError names the culprit."""
    if get['maneuver'] not in MANEUVERS:
        raise ValueError(f"maneuver = {get['maneuver']!r}: must be one of {sorted(MANEUVERS)}")
    if get['wrench_source'] not in SOURCES:
        raise ValueError(f"wrench_source = {get['wrench_source']!r}: must be one of "
                         f'{list(SOURCES)}')
    if not 0.0 < get['dt'] <= 0.01:
        raise ValueError(f"dt = {get['dt']}: must satisfy 0 < dt <= 0.01")
    for name in ('duration', 'settle_time'):
        if not get[name] >= 0.0:
            raise ValueError(f'{name} = {get[name]}: must be >= 0')
    if not (get['slip_speed_floor'] > 0.0 and get['step_timeout'] > 0.0):
        raise ValueError('slip_speed_floor and step_timeout must be > 0')
    if not get['world_frame']:
        raise ValueError("world_frame = '': must name a frame")
    bag = get['bag']
    if bag and bag.rstrip('/').endswith('.bag'):
        raise ValueError(f'bag = {bag!r}: a rosbag2 bag is a folder; give its name without '
                         'a .bag suffix')
    if bag and os.path.exists(bag):
        raise ValueError(f'bag = {bag!r}: already exists')
    if not isinstance(get['transient'], bool):
        raise ValueError(f"transient = {get['transient']!r}: must be true or false")
    tire = with_geometry(load_tire(get['tire']))
    if get['wrench_source'] == 'in_process' and not get['transient']:
        tire = tire.replace({'transient.longitudinal_stiffness': 0.0,
                             'transient.lateral_stiffness': 0.0})
    elif get['wrench_source'] == 'in_process':
        try:
            tire = with_transient(tire)
        except ValueError:
            print(f'mujoco_sim_node: tire {tire.name!r} gives no carcass stiffnesses '
                  '(tire.transient.*) and has no estimate: steady-state slip',
                  file=sys.stderr)
    if not tire['geometry.vertical_stiffness'] > 0.0:
        raise ValueError(f"tire {get['tire']!r}: tire.geometry.vertical_stiffness must be "
                         'given (> 0)')
    maneuver = MANEUVERS[get['maneuver']]()
    if get['duration'] > 0:
        from dataclasses import replace
        maneuver = replace(maneuver, duration=float(get['duration']))
    return maneuver, tire
