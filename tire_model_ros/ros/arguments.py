"""
The tire node's command line: params files, ``-p`` parameters, ``--help`` and its text.

rcl parses the ROS arguments itself, but rclpy hands a node neither the files nor the
overrides as the user typed them; these functions read them from ``argv`` so that the
node can name a params file that says nothing to it and an override rclpy cannot type
(docs/node.md, "rclpy workarounds").
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import yaml

from ..core.errors import ParameterError
from ..serving.node_parameters import NODE_SCHEMA
from ..serving.params_files import (
    load_params_file,
    no_section_error,
    read_params_file,
    sections_for,
)


def params_files(argv: Sequence[str]) -> list[str]:
    """Return the files of every ``--params-file`` among the ROS arguments of ``argv``."""
    return [value for flag, value in _ros_arguments(argv) if flag == '--params-file']


def command_line_parameters(argv: Sequence[str]) -> dict[str, str]:
    """Return the ``-p name:=value`` overrides among the ROS arguments of ``argv``, as typed."""
    given = {}
    for flag, value in _ros_arguments(argv):
        if flag in ('-p', '--param') and ':=' in value:
            name, text = value.split(':=', 1)
            given[name.rsplit(':', 1)[-1]] = text   # a node-name prefix (node:name) dropped
    return given


def _ros_arguments(argv: Sequence[str]) -> list[tuple[str, str]]:
    """Return the (flag, value) pairs of the ROS arguments of ``argv``."""
    pairs, ros = [], False
    for i, arg in enumerate(argv):
        if arg == '--ros-args':
            ros = True
        elif arg == '--':
            ros = False
        elif ros and arg in ('--params-file', '-p', '--param') and i + 1 < len(argv):
            pairs.append((arg, argv[i + 1]))
    return pairs


def check_params_files(paths: Sequence[str], full_name: str) -> None:
    """Raise :class:`ParameterError` for a params file with no section for ``full_name``."""
    for path in paths:  # a file that says nothing to this node is a mistake
        data = read_params_file(path)
        if not sections_for(data, full_name):
            raise no_section_error(path, data, full_name)


def untyped_overrides(params_files: Sequence[str], command_line: Mapping[str, str],
                      name: str, namespace: str) -> str:
    """Name the overrides rclpy has no type for (``[]``, null), as the user gave them."""
    given: dict[str, Any] = {}
    for path in params_files:
        try:
            given.update(load_params_file(path, name, namespace))
        except (ParameterError, FileNotFoundError):
            pass
    for key, text in command_line.items():   # -p wins over the files, as in rcl
        try:
            given[key] = yaml.safe_load(text)
        except yaml.YAMLError:
            given[key] = text
    unset = [key for key, value in given.items() if value is None or value == []]
    return '; '.join(str(ParameterError(key, given.get(key), 'a ROS parameter cannot '
                                        'hold an empty list or null: give a value, or '
                                        'leave the parameter out for its default'))
                     for key in unset)


def wants_help(argv: Sequence[str]) -> bool:
    """Tell whether ``-h`` or ``--help`` comes before any ``--ros-args``."""
    argv = list(argv)
    own = argv[1:argv.index('--ros-args')] if '--ros-args' in argv else argv[1:]
    return '-h' in own or '--help' in own


def usage() -> str:
    """Return the ``--help`` text: what the node does, its parameters, an example."""
    lines = [
        'usage: tire_force_node [-h] [--ros-args ...]',
        '',
        'Serve tire wrenches: per wheel W, W/kinematics (geometry_msgs/Vector3Stamped: x',
        'kappa, y alpha [rad], z gamma [rad]) and W/load (geometry_msgs/WrenchStamped:',
        "force.z = normal load [N]) in, W/wrench (geometry_msgs/WrenchStamped: the road's",
        'force [N] and moment [N m] on the tire at the contact point) out, and',
        '/diagnostics. Axes: axis_convention (iso: ISO 8855 / REP 103, or sae).',
        'With input:=state, W/state (nav_msgs/Odometry of the wheel link) in and W/wrench',
        'out: the wrench to apply at the wheel centre, in the link or the world frame',
        '(wrench_frame); the load from the deflection (load_source) or W/load.',
        '',
        'parameters (-p NAME:=VALUE or --params-file FILE; runtime ones by ros2 param set):',
    ]
    for field in NODE_SCHEMA:
        default = 'from the wheel names' if field.default is None else field.default
        when = 'start-up' if field.read_only else 'runtime'
        lines.append(f'  {field.name} (default {default}; {when}): {field.description}')
    lines += [
        '  tire.* (runtime): every parameter of the tire model, e.g. tire.friction.y.peak',
        '',
        'example:',
        '  ros2 run tire_model_ros tire_force_node --ros-args -p axis_convention:=iso \\',
        '      -p tire_preset:=continental_p265_70r17',
        '  ros2 run tire_model_ros tire_force_node --ros-args -p input:=state \\',
        '      -p wrench_frame:=world',
        '',
        'exit status: 0 after SIGINT or SIGTERM, 2 for invalid arguments or parameters.',
    ]
    return '\n'.join(lines) + '\n'
