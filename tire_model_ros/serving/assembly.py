"""
The one assembly path of the tire node's service, and its runtime changes, ROS-free.

:func:`build_service` turns flat parameter values (what a params file or the node's
declared parameters give) into a :class:`.wheel_service.WheelService`: the node and the
offline replay both call it, so a replay configured by a params file computes what the
node configured by that file publishes. :func:`prepare_change` and :func:`apply_change`
are the two halves of a runtime reconfiguration (validate, then apply), which the node
calls from rclpy's on-set and post-set callbacks.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

from .channels import format_frame_id, make_channels
from .node_parameters import (
    DEFAULT_NODE_NAME,
    is_ros_own,
    is_tire_parameter,
    NODE_SCHEMA,
    node_settings,
)
from .road_parameters import road_for, wheel_friction
from .service_config import ServiceConfig, TRANSIENT_KEYS
from .wheel_service import WheelService
from ..core.errors import ParameterError, suggestion
from ..core.parameters import TireParameters
from ..core.presets import load_preset
from ..core.wheels import default_sides


def base_tire(settings: Mapping[str, Any]) -> TireParameters:
    """Load the base tire set: ``tire_file`` if given, else the ``tire_preset``."""
    tire_file = settings['tire_file']
    return (TireParameters.from_file(tire_file) if tire_file
            else load_preset(settings['tire_preset']))


def service_config(params: TireParameters, settings: Mapping[str, Any],
                   node_name: str, namespace: str = '',
                   previous: WheelService | None = None) -> ServiceConfig:
    """
    Build the ServiceConfig from checked settings (the template is checked here).

    The road's files are read again only if its settings differ from ``previous``'s.
    """
    format_frame_id(settings['frame_id_template'], 'w', node_name, namespace)
    road = None
    if settings['input'] == 'state':
        road = (road_for(settings, previous.config.road, previous.settings)
                if previous is not None else road_for(settings))
    return ServiceConfig(params=params, convention=settings['axis_convention'],
                         max_load_age=settings['max_load_age'],
                         road_friction_scale=settings['road_friction_scale'],
                         pressure=settings['pressure'], temperature=settings['temperature'],
                         input_mode=settings['input'], load_source=settings['load_source'],
                         wrench_frame=settings['wrench_frame'],
                         spin_axis=settings['spin_axis'], road_height=settings['road.height'],
                         slip_speed_floor=settings['slip_speed_floor'],
                         turn_slip=settings['turn_slip'],
                         road=road, wheel_friction=wheel_friction(settings),
                         road_source=settings['road.source'],
                         **{f'transient_{k}': settings[f'transient.{k}']
                            for k in TRANSIENT_KEYS})


def tire_overrides(values: Mapping[str, Any]) -> dict[str, Any]:
    """Return the ``tire.*`` entries of ``values``."""
    return {k: v for k, v in values.items() if is_tire_parameter(k)}


class ParameterErrors(ParameterError):
    """Several parameters broke a rule at once: every one of them in one message."""

    def __init__(self, errors: list[ParameterError]) -> None:
        first = errors[0]
        super().__init__(first.name, first.value, first.rule)
        self.errors = errors
        self.args = (f'{len(errors)} parameters: ' + ' | '.join(map(str, errors)),)


def check_names(values: Mapping[str, Any], base: TireParameters) -> None:
    """
    Refuse every misspelled name of ``values`` at once (a "did you mean" each).

    A node's own name unknown to the node, a ``tire.*`` name unknown to the base tire's
    model: one error, or :class:`ParameterErrors` naming them all, so that a params file
    with two typos needs one correction, not two starts.
    """
    schema = base.model.schema
    errors = []
    for name, value in values.items():
        if is_ros_own(name):
            continue
        if is_tire_parameter(name):
            if schema.strip(name) not in schema.by_name and not isinstance(value, Mapping):
                errors.append(schema.unknown(schema.strip(name), value))
        elif name not in NODE_SCHEMA:
            errors.append(ParameterError(name, value, f'not a parameter of {DEFAULT_NODE_NAME}'
                                         + suggestion(name, NODE_SCHEMA.names())))
    if len(errors) == 1:
        raise errors[0]
    if errors:
        raise ParameterErrors(errors)


def build_service(values: Mapping[str, Any], node_name: str = DEFAULT_NODE_NAME,
                  namespace: str = '') -> WheelService:
    """
    Build the node's WheelService from flat parameter ``values`` (as a params file gives).

    Missing node parameters take the node's defaults; ``tire.*`` values override the base
    tire. ``namespace`` is the node's (frame ids may name it). Raises ParameterError
    naming the parameter (every misspelled name at once: :func:`check_names`).
    """
    try:
        settings = node_settings(values)
    except ParameterError:
        # a misspelled name among others: report them all, with the tire's names too
        settings = node_settings({k: v for k, v in values.items() if k in NODE_SCHEMA})
        check_names(values, base_tire(settings))
        raise
    base = base_tire(settings)
    check_names(values, base)
    overrides = tire_overrides(values)
    params = base.replace(overrides) if overrides else base
    config = service_config(params, settings, node_name, namespace)
    wheels = settings['wheels']
    sides = settings['wheel_sides']
    channels = make_channels(wheels, default_sides(wheels) if sides is None else sides,
                             settings['frame_id_template'], node_name, namespace,
                             'state' if settings['input'] == 'state' else 'kinematics')
    if config.input_mode == 'state':
        for ch in channels:
            ch.transient = config.transient_wheel(side=ch.side)
    return WheelService(config, channels, settings, node_name, namespace)


#: Node parameters whose change re-bases every tire.* parameter on a new tire.
BASE_PARAMETERS = ('tire_preset', 'tire_file')


@dataclass(frozen=True)
class Change:
    """A validated runtime change: the new settings and configuration, not yet applied."""

    settings: dict[str, Any]
    config: ServiceConfig
    frame_ids: dict[str, str]     #: wheel -> frame id under the new template
    rebased: bool = False         #: a new base tire: every tire.* parameter may change


def prepare_change(service: WheelService, changes: Mapping[str, Any]) -> Change | None:
    """
    Validate ``changes`` (flat names) against the whole current set; None if not ours.

    A change of ``tire_preset`` or ``tire_file`` re-bases the tire: the new file's values,
    with the ``tire.*`` values of the same change on top (earlier ``tire.*`` changes are
    dropped). Setting either, even to the value it has, reads the base again: setting
    ``tire_file`` to its own path reloads a file edited on disk. The tire model cannot
    change at runtime. Raises ParameterError for an unknown name, a read-only parameter,
    a bad value or a tire set that is invalid as a whole. Nothing is changed until
    :func:`apply_change`.
    """
    node_changes = {k: v for k, v in changes.items()
                    if not is_tire_parameter(k) and not is_ros_own(k)}
    tire_changes = tire_overrides(changes)
    if not node_changes and not tire_changes:
        return None
    for name in node_changes:
        if name in NODE_SCHEMA and NODE_SCHEMA[name].read_only:
            raise ParameterError(name, node_changes[name], 'is read-only: set it at start-up')
    settings = node_settings({**service.settings, **node_changes})
    current = service.config.params
    rebased = any(n in node_changes for n in BASE_PARAMETERS)
    if rebased:
        base = base_tire(settings)
        if base.model is not current.model:
            which = 'tire_file' if settings['tire_file'] else 'tire_preset'
            raise ParameterError(which, settings[which],
                                 f'is a {base.model_name} tire and this node serves a '
                                 f'{current.model_name} one: restart the node to change the '
                                 'tire model')
        params = base.replace(tire_changes) if tire_changes else base
    else:
        params = current.replace(tire_changes) if tire_changes else current
    config = service_config(params, settings, service.node_name, service.namespace,
                            service)
    frame_ids = {ch.name: format_frame_id(settings['frame_id_template'], ch.name,
                                          service.node_name, service.namespace)
                 for ch in service.channels.values()}
    return Change(settings, config, frame_ids, rebased)


def apply_change(service: WheelService, change: Change) -> None:
    """
    Apply a prepared change: the configuration, then the frame ids and transient stages.

    The node's callbacks and this run on one thread, so the next message sees all of it.
    A wheel's transient-slip deflections go on under the new parameters.
    """
    service.config = change.config
    service.settings = change.settings
    for name, frame_id in change.frame_ids.items():
        ch = service.channels[name]
        ch.frame_id = frame_id
        if ch.transient is not None:
            ch.transient = change.config.transient_wheel(ch.transient, ch.side)
