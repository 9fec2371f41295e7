"""
What determines a served wrench: the tire, the axes, the operating point and the input.

A :class:`ServiceConfig` is immutable: a reconfiguration replaces it in one assignment,
so a message is always served with one complete configuration, never half of one.
Everything that does not change from message to message (the model's scalar function,
the tire's coefficients, the operating point, the axis signs) is prepared here once, in
:attr:`ServiceConfig.wrench`, because the per-message cost bounds the node's throughput.

With ``input = 'state'`` the configuration also holds one
:class:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter` per wheel side (the conicity
mirrors), built from the tire's ``geometry.*`` values and the node's ``spin_axis``,
``road.height`` and ``slip_speed_floor``, and :attr:`ServiceConfig.state_models`, the
model call at an adapter's inputs (:func:`~tire_model_ros.wheel.wheel_state.model_call`,
the one :meth:`~tire_model_ros.wheel.wheel_state.WheelStateAdapter.serve` makes).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from .node_parameters import NODE_SCHEMA
from ..core import conventions
from ..core.conventions import SIDES
from ..core.errors import ParameterError
from ..core.parameters import TireParameters
from ..transient.relaxation import SETTINGS as TRANSIENT_SETTINGS
from ..transient.wheel_stage import TransientWheel
from ..wheel.kinematics import KinematicsError, WheelGeometry
from ..wheel.road import Road
from ..wheel.vertical_load import load_law
from ..wheel.wheel_state import model_call, WheelStateAdapter

Wrench = tuple[float, float, float, float, float, float]
#: the transient-slip settings, node parameters ``transient.<key>``
TRANSIENT_KEYS = tuple(f.name for f in TRANSIENT_SETTINGS)


def wrench_function(params: TireParameters, convention: str, road_friction_scale: float,
                    pressure: float | None, temperature: float | None
                    ) -> Callable[[float, float, float, float, float | None], tuple[Any, Wrench]]:
    """
    Return ``wrench(kappa, alpha, gamma, load, speed)`` -> ``(result, wrench)``.

    Slips and inclination are in ``convention``; ``result`` is the model's result (SAE)
    and ``wrench`` the ``(fx, fy, fz, mx, my, mz)`` of ``conventions.wrench_from_sae`` in
    ``convention``. Exactly ``evaluate()`` on the slips converted to SAE axes, written out
    with everything fixed bound once: the model's scalar path, the coefficients, the
    operating point and the axis signs (the conventions module's mappings are sign
    flips, read off by passing ones).
    """
    point = params.model.point
    co = params.coefficients
    road = float(road_friction_scale)
    sk, sa, sg = conventions.slips_to_sae(convention, 1.0, 1.0, 1.0)
    (s_fx, s_fy, s_fz), (s_mx, s_my, s_mz) = conventions.wrench_from_sae(
        convention, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)

    def wrench(kappa: float, alpha: float, gamma: float, load: float,
               speed: float | None = None) -> tuple[Any, Wrench]:
        r = point(co, sk * kappa, sa * alpha, sg * gamma, load, road, pressure, speed,
                  temperature)
        return r, (s_fx * r.fx, s_fy * r.fy, s_fz * r.fz, s_mx * r.mx, s_my * r.my,
                   s_mz * r.mz)

    return wrench


def state_adapters(params: TireParameters, convention: str, settings: dict[str, Any],
                   pressure: float | None, temperature: float | None,
                   road_friction_scale: float, road: Road | None = None
                   ) -> dict[str, WheelStateAdapter]:
    """
    Return one wheel-state adapter per side, for ``input: state``.

    ``settings`` holds the node's ``load_source``, ``wrench_frame``, ``spin_axis``,
    ``road.height`` and ``slip_speed_floor``. Raises ParameterError naming the tire
    parameter a state input needs and the tire lacks (``geometry.unloaded_radius``, and
    ``geometry.vertical_stiffness`` for ``load_source: deflection``).
    """
    try:
        geometry = WheelGeometry.from_parameters(
            params, settings['spin_axis'], settings['road.height'],
            settings['slip_speed_floor'])
    except KinematicsError as exc:  # the node's schema bounds these: a bug if reached
        raise ParameterError('input', 'state', str(exc)) from None
    if settings['load_source'] == 'deflection':
        load_law(params)  # ParameterError naming tire.geometry.vertical_stiffness
    return {side: WheelStateAdapter(params, geometry, side, convention,
                                    settings['wrench_frame'], pressure, temperature,
                                    road_friction_scale, road=road)
            for side in SIDES}


@dataclass(frozen=True)
class ServiceConfig:
    """
    Everything that determines the output, swapped atomically on reconfiguration.

    ``pressure`` [Pa] and ``temperature`` [K] are the operating point of the tire model;
    0 means the tire's reference point (no correction). ``max_load_age`` is in seconds.
    Each setting is checked by its field of
    :data:`tire_model_ros.serving.node_parameters.NODE_SCHEMA`.
    """

    params: TireParameters
    convention: str = 'iso'
    max_load_age: float = 0.1
    road_friction_scale: float = 1.0
    pressure: float = 0.0
    temperature: float = 0.0
    input_mode: str = 'slips'
    load_source: str = 'deflection'
    wrench_frame: str = 'wheel'
    spin_axis: str = '+y'
    road_height: float = 0.0
    slip_speed_floor: float = 1.0
    transient_low_speed: float = 1.0
    transient_damping_ratio: float = 1.0
    transient_damping_mass: float = 40.0
    transient_max_gap: float = 1.0
    turn_slip: bool = True
    #: input state: the road under the wheels (:mod:`..wheel.road`), None = flat
    road: Road | None = None
    #: input state: wheel -> its own friction scale (road.wheel_friction_scales)
    wheel_friction: dict[str, float] | None = None
    road_source: str = 'map'

    def __post_init__(self) -> None:
        for name, schema_name in (('convention', 'axis_convention'),
                                  ('max_load_age', 'max_load_age'),
                                  ('road_friction_scale', 'road_friction_scale'),
                                  ('pressure', 'pressure'), ('temperature', 'temperature'),
                                  ('input_mode', 'input'), ('load_source', 'load_source'),
                                  ('wrench_frame', 'wrench_frame'),
                                  ('spin_axis', 'spin_axis'), ('road_height', 'road.height'),
                                  ('slip_speed_floor', 'slip_speed_floor'),
                                  ('turn_slip', 'turn_slip'),
                                  *((f'transient_{k}', f'transient.{k}') for k in
                                    TRANSIENT_KEYS)):
            object.__setattr__(self, name, NODE_SCHEMA[schema_name].check(getattr(self, name)))
        pressure, temperature = self.pressure or None, self.temperature or None
        object.__setattr__(self, 'wrench', wrench_function(
            self.params, self.convention, self.road_friction_scale, pressure, temperature))
        object.__setattr__(self, 'max_load_age_ns', int(round(self.max_load_age * 1e9)))
        adapters: dict[str, WheelStateAdapter] = {}
        if self.input_mode == 'state':
            adapters = state_adapters(
                self.params, self.convention,
                {'load_source': self.load_source, 'wrench_frame': self.wrench_frame,
                 'spin_axis': self.spin_axis, 'road.height': self.road_height,
                 'slip_speed_floor': self.slip_speed_floor},
                pressure, temperature, self.road_friction_scale, self.road)
        #: side -> adapter (input: state only)
        object.__setattr__(self, 'adapters', adapters)
        #: side -> the tire mounted on it (conicity, a .tir's mirror image by TYRESIDE)
        mounted = {side: self.params.mounted(side) for side in SIDES}
        object.__setattr__(self, 'mounted', mounted)
        #: side -> wrench function and state model of the tire mounted on that side
        object.__setattr__(self, 'wrenches', {side: wrench_function(
            p, self.convention, self.road_friction_scale, pressure, temperature)
            for side, p in mounted.items()})
        object.__setattr__(self, 'state_models', {side: model_call(
            p, self.convention, self.road_friction_scale, pressure, temperature,
            self.slip_speed_floor) for side, p in mounted.items()})
        object.__setattr__(self, 'load_from_topic', self.load_source == 'topic')
        #: input state, turn_slip on and a model that has it: phi from the wheel state
        object.__setattr__(self, 'turn_slip_active', self.turn_slip and adapters != {}
                           and self.params.model.has_turn_slip)
        object.__setattr__(self, 'road_from_topic', self.road_source == 'topic')
        #: side -> the inclination offset of the tire's conicity (input: slips; the
        #: wheel-state adapters apply it themselves)
        object.__setattr__(self, 'conicity_gamma', {
            side: float(p['conicity']) if 'conicity' in p.model.schema else 0.0
            for side, p in mounted.items()})

    @property
    def transient_settings(self) -> dict[str, float]:
        """Return the transient-slip stage's settings (``transient.relaxation.SETTINGS`` names)."""
        return {k: getattr(self, f'transient_{k}') for k in TRANSIENT_KEYS}

    def transient_wheel(self, previous: TransientWheel | None = None,
                        side: str = 'center') -> TransientWheel:
        """
        Return the transient-slip stage of a wheel on ``side`` under this configuration.

        ``previous`` is the wheel's stage under the configuration before: its deflections
        go on (the parameter-change rule of :mod:`..transient.relaxation`).
        """
        point = {'road_friction_scale': self.road_friction_scale,
                 'pressure': self.pressure or None, 'temperature': self.temperature or None}
        if previous is None or previous.convention != self.convention:
            return TransientWheel(self.mounted[side], self.convention, **point,
                                  **self.transient_settings)
        return previous.replace(self.mounted[side], **point, **self.transient_settings)

    def with_changes(self, **changes: object) -> ServiceConfig:
        """Return a validated copy with ``changes`` applied (ParameterError if invalid)."""
        return replace(self, **changes)


def turn_slip_status(config: ServiceConfig) -> str:
    """Return what the node does with turn slip under ``config`` (diagnostics, notice)."""
    if not config.turn_slip:
        return 'off (turn_slip: false)'
    if not config.params.model.has_turn_slip:
        return (f'ignored: the {config.params.model_name} model has no turn slip (its '
                'source has none)')
    if config.input_mode != 'state':
        return 'off: input slips carries no turn slip (input: state computes it)'
    return 'on (from the wheel state)'
