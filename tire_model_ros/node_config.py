"""The node's configuration, free of ROS: parameters, defaults, params files, validation.

The node (``node.py``) declares these parameters with rclpy. The offline bag replay reads
the same params file through :func:`load_params_file` and builds the same service with
:func:`build_service`, so a replay configured by a params file computes what the node
configured by that file publishes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
import math
from pathlib import Path
from typing import Any

from .parameters import PREFIX, ParameterError, TireParameters, read_yaml
from .presets import load_preset
from .wheel_service import (
    ServiceConfig,
    WheelService,
    default_sides,
    format_frame_id,
    make_channels,
)

DEFAULT_WHEELS = ['front_left', 'front_right', 'rear_left', 'rear_right']
RELIABILITIES = ('best_effort', 'reliable')
DEFAULT_NODE_NAME = 'tire_force_node'


@dataclass(frozen=True)
class NodeParameter:
    """One of the node's own parameters (``default`` None: declared by type, not set)."""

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
    NodeParameter('wheel_sides', None,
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
NODE_DEFAULTS = {p.name: p.default for p in NODE_PARAMETERS}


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


def service_config(params: TireParameters, values: Mapping[str, Any], node_name: str,
                   current: ServiceConfig | None = None) -> ServiceConfig:
    """Validate the runtime node parameters in ``values`` and build the ServiceConfig.

    ServiceConfig checks its own fields; the template and the diagnostics period are
    checked here.
    """
    kw = {'params': params, 'convention': values['axis_convention'],
          'max_load_age': values['max_load_age'],
          'road_friction_scale': values['road_friction_scale'],
          'pressure': values['pressure'], 'temperature': values['temperature']}
    if not isinstance(values['frame_id_template'], str):
        raise ValueError(f"frame_id_template = {values['frame_id_template']!r}: must be "
                         'a string')
    format_frame_id(values['frame_id_template'], 'w', node_name)
    number('diagnostics_period', values['diagnostics_period'], low=0.0, strict=True)
    return ServiceConfig(**kw) if current is None else current.with_changes(**kw)


def base_tire(values: Mapping[str, Any]) -> TireParameters:
    """Load the base tire set: ``tire_file`` if given, else the ``tire_preset``."""
    tire_file, preset = values['tire_file'], values['tire_preset']
    if not isinstance(tire_file, str) or not isinstance(preset, str):
        raise ValueError('tire_file and tire_preset must be strings')
    return TireParameters.from_yaml(tire_file) if tire_file else load_preset(preset)


def build_service(values: Mapping[str, Any], node_name: str = DEFAULT_NODE_NAME
                  ) -> WheelService:
    """Build the node's WheelService from flat parameter ``values`` (as a params file gives).

    Missing node parameters take the node's defaults; ``tire.*`` values override the base
    tire. Raises ParameterError or ValueError naming the parameter.
    """
    for name in values:
        if not (name.startswith(PREFIX) or name in NODE_DEFAULTS or name == 'use_sim_time'):
            raise ValueError(f'{name}: not a parameter of tire_force_node')
    merged = {**NODE_DEFAULTS, **{k: v for k, v in values.items() if not k.startswith(PREFIX)}}
    base = base_tire(merged)
    overrides = {k: v for k, v in values.items() if k.startswith(PREFIX)}
    params = base.replace(overrides) if overrides else base
    config = service_config(params, merged, node_name)
    wheels = merged['wheels']
    if not isinstance(wheels, list) or not all(isinstance(w, str) for w in wheels):
        raise ValueError(f'wheels = {wheels!r}: must be a list of names')
    sides = merged['wheel_sides']
    channels = make_channels(wheels, default_sides(wheels) if sides is None else sides,
                             merged['frame_id_template'], node_name)
    return WheelService(config, channels)


def _flatten(mapping: Mapping[str, Any], prefix: str = '') -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in mapping.items():
        name = f'{prefix}{key}'
        if isinstance(value, Mapping):
            out.update(_flatten(value, name + '.'))
        else:
            out[name] = value
    return out


def load_params_file(path: str | Path, node_name: str = DEFAULT_NODE_NAME) -> dict[str, Any]:
    """Read the flat parameters a ROS params file gives the node ``node_name``.

    Sections apply as rcl applies them: ``/**`` first, then ``/**/NAME``, then ``NAME`` or
    ``/NAME`` (later ones override). ParameterError if the file has none for the node.
    """
    path = Path(path)
    data = read_yaml(path, 'params_file')
    if not isinstance(data, Mapping):
        raise ParameterError('params_file', str(path), 'must be a mapping of node names')
    base = node_name.rsplit('/', 1)[-1]
    values: dict[str, Any] = {}
    found = False
    for key in ('/**', f'/**/{base}', base, f'/{base}', node_name):
        section = data.get(key)
        if isinstance(section, Mapping) and isinstance(section.get('ros__parameters'), Mapping):
            values.update(_flatten(section['ros__parameters']))
            found = True
    if not found:
        raise ParameterError('params_file', str(path),
                             f'has no ros__parameters for node {node_name!r} '
                             f'(sections: {sorted(map(str, data))})')
    return values
