"""
``TransientTire``: the stateful companion of ``evaluate``, stepped on a wheel's velocities.

``evaluate(params, kappa, alpha, gamma, fz)`` is stateless: slips in, forces out. With
transient slip (:mod:`.transient`, an extension of the paper) a wheel has a state, the
contact-point deflections, and its inputs are velocities, because slips do not exist at
standstill::

    from tire_model_ros import load_preset, TransientTire
    tire = load_preset('default').replace({'transient.longitudinal_stiffness': 4.0e5,
                                           'transient.lateral_stiffness': 1.6e5})
    tt = TransientTire(tire)                  # SAE axes, like evaluate
    state = tt.initial_state()                # one per wheel
    out, state = tt.step(state, 0.001, vx=10.0, vsx=0.0, vsy=0.3, gamma=0.0, fz=4000.0)
    out.result.fy, out.alpha, out.v           # the model's result, slips, deflection

Inputs, in the convention's axes (``'sae'``: y right, as ``evaluate``; ``'iso'``: y
left), SI: ``vx`` the forward velocity of the wheel centre along the wheel heading [m/s]
(negative in reverse), ``vsx = vx - omega Re`` the longitudinal slip velocity (the same
in both conventions; positive braking), ``vsy`` the lateral velocity of the contact
centre along the convention's y, ``gamma`` the inclination [rad], ``fz`` the load [N].
The kinematic slips are then ``kappa = vsx/|vx|`` (SAE) and ``alpha = atan(vsy/|vx|)``.

The result is the model's (SAE axes, its first six fields ``fx, fy, fz, mx, my, mz``) at
the transient slips, with the low-speed damping added to ``fx`` and ``fy``. Rolling
backwards (``vx < 0``) the model is the tire's ``backward_coefficients``: its ply steer
turns round with the direction of rolling
(:meth:`.model.TireModel.backward_coefficients`), so free rolling gives the opposite
lateral force; ``my`` and ``mz`` are the model's, as ``evaluate`` gives them for forward
rolling (a wheel-state server turns them round, :mod:`.wheel_state`). A tire whose
carcass stiffnesses are 0 (the presets' default) gives exactly ``evaluate`` at the
kinematic slips, bit for bit; at ``vx = 0`` those are ``kappa = +-1e300`` (clipped by the
model: locked) and ``alpha = +-90 deg``. The operating point (road friction, pressure,
speed, temperature) is fixed per instance, as ``evaluate``'s keywords are.

:meth:`TransientTire.replay` runs a message sequence of one wheel as arrays: the same
recursion (the same scalar code) and one batch model call, equal to stepping to 1e-12.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from .relaxation import (
    advance,
    CarcassLaw,
    check_settings,
    friction_scale,
    friction_scale_array,
    TransientSettings,
    TransientState,
)
from ..core import conventions
from ..core.operating_point import check_operating_point
from ..core.slip_properties import SlipProperties


class TransientOutput(NamedTuple):
    """One step of :class:`TransientTire`; slips, deflections, damping in the convention."""

    result: Any         #: the model's result at (kappa, alpha), SAE, damping in fx, fy
    kappa: float        #: transient slip ratio kappa' fed to the model [-]
    alpha: float        #: transient slip angle alpha' fed to the model [rad]
    u: float            #: longitudinal deflection after the step [m]
    v: float            #: lateral deflection after the step [m]
    sigma_kappa: float  #: longitudinal relaxation length [m] (0: steady state)
    sigma_alpha: float  #: lateral relaxation length [m] (0: steady state)
    damping_x: float    #: low-speed damping in fx, after the friction limit [N]
    damping_y: float    #: low-speed damping along the convention's y [N]


class TransientSeries(NamedTuple):
    """A replayed sequence: the fields of :class:`TransientOutput` as arrays."""

    result: Any         #: the model's result of arrays (one batch call), damping added
    kappa: np.ndarray
    alpha: np.ndarray
    u: np.ndarray
    v: np.ndarray
    sigma_kappa: np.ndarray
    sigma_alpha: np.ndarray
    damping_x: np.ndarray
    damping_y: np.ndarray


def _with_forces(result: Any, fx: Any, fy: Any) -> Any:
    """Return ``result`` with ``fx``, ``fy`` replaced (a NamedTuple, or a tuple)."""
    if hasattr(result, '_replace'):
        return result._replace(fx=fx, fy=fy)
    return (fx, fy, *tuple(result)[2:])


class TransientTire:
    """
    A tire with transient slip, stepped per wheel (the wheels keep their states).

    ``params`` is a :class:`~.parameters.TireParameters` of any registered model; its
    ``transient.*`` values give the carcass law. ``convention`` (``'sae'`` or ``'iso'``)
    is the axes of ``vsy`` and of the slips, deflections and damping reported.
    ``road_friction_scale``, ``pressure``, ``speed`` and ``temperature`` are the operating
    point (as ``evaluate``'s keywords); ``settings`` and keyword changes give the
    :class:`.transient.TransientSettings` (``low_speed``, ``damping_ratio``,
    ``damping_mass``, ``max_gap``). The instance holds no per-wheel state.
    """

    def __init__(self, params: Any, convention: str = 'sae', *,
                 road_friction_scale: float = 1.0, pressure: float | None = None,
                 speed: float | None = None, temperature: float | None = None,
                 settings: TransientSettings | None = None, **changes: Any) -> None:
        self.params = params
        self.convention = conventions.check(convention)
        self._iso = -conventions.lateral_sign(convention)   # convention y = iso * this
        self.settings = check_settings(settings, changes)
        self.law = CarcassLaw.from_tire(params, pressure)
        road, pressure, speed, temperature = check_operating_point(
            road_friction_scale, pressure, speed, temperature)
        self.operating_point = (road, pressure, speed, temperature)
        self._model = params.model
        self._co = params.coefficients
        self._last: tuple[float, SlipProperties] | None = None

    def replace(self, params: Any = None, **changes: Any) -> TransientTire:
        """
        Return a tire with new parameters, operating point or settings.

        ``changes`` may name ``road_friction_scale``, ``pressure``, ``speed``,
        ``temperature`` and the settings; the wheels' states go on with it.
        """
        names = ('road_friction_scale', 'pressure', 'speed', 'temperature')
        point = {name: changes.pop(name, value)
                 for name, value in zip(names, self.operating_point)}
        return TransientTire(self.params if params is None else params, self.convention,
                             settings=self.settings.replace(**changes), **point)

    @staticmethod
    def initial_state() -> TransientState:
        """Return the state of a wheel that has not stepped (relaxed; see :mod:`.transient`)."""
        return TransientState()

    def properties(self, fz: float) -> SlipProperties:
        """Return the model's slip stiffnesses and friction limits at ``fz`` (cached once)."""
        last = self._last
        if last is not None and last[0] == fz:
            return last[1]
        road, pressure, speed, temperature = self.operating_point
        props = self._model.slip_properties(self._co, fz, road, pressure, speed, temperature)
        self._last = (fz, props)
        return props

    def relaxation_lengths(self, fz: float) -> tuple[float, float]:
        """Return ``(sigma_kappa, sigma_alpha)`` [m] at the load ``fz`` > 0 (0: steady)."""
        props = self.properties(float(fz))
        kx, ky = self.law.at(float(fz))
        return (props.longitudinal_stiffness / kx if kx > 0.0 else 0.0,
                props.cornering_stiffness / ky if ky > 0.0 else 0.0)

    def _advance(self, state: TransientState, dt: float, vx: float, vsx: float,
                 vsy: float, fz: float) -> tuple[Any, float, float]:
        """Return the kernel's step and the ISO slips (kappa, alpha) to evaluate at."""
        iso = self._iso
        a = advance(state.u, iso * state.v, state.initialised, dt, vx, vsx, iso * vsy, fz,
                    self.properties, self.law, self.settings)
        return a, a.kappa, math.atan(a.tan_alpha)

    def step(self, state: TransientState, dt: float, vx: float, vsx: float, vsy: float,
             gamma: float, fz: float, turn_slip: float | None = None
             ) -> tuple[TransientOutput, TransientState]:
        """
        Advance one wheel by ``dt`` [s] with these inputs held; evaluate the model.

        Inputs as in the module docstring; ``dt`` is the time since the previous step
        (:func:`.transient.next_interval` turns stamps into it: 0 repeats, negative holds,
        beyond ``max_gap`` or NaN re-initialises). ``turn_slip``: phi [1/m] in the
        convention's axes (as ``evaluate``'s, which is SAE), None or 0 none; a model without
        turn slip ignores it. Returns the output and the new state.
        """
        dt, vx, vsx, vsy = float(dt), float(vx), float(vsx), float(vsy)
        gamma, fz = float(gamma), float(fz)
        a, kappa, alpha = self._advance(state, dt, vx, vsx, vsy, fz)
        s = self._iso
        road, pressure, speed, temperature = self.operating_point
        co = self._co if vx >= 0.0 else self.params.backward_coefficients
        if turn_slip is None or turn_slip == 0.0 or not self._model.has_turn_slip:
            result = self._model.point(co, -kappa, -alpha, gamma, fz, road, pressure, speed,
                                       temperature)
        else:   # the convention's phi to SAE, as alpha
            result = self._model.point(co, -kappa, -alpha, gamma, fz, road, pressure, speed,
                                       temperature, turn_slip=-s * float(turn_slip))
        dx, dy = a.damping_x, a.damping_y
        if dx != 0.0 or dy != 0.0:
            fx, fy = result[0], -result[1]
            scale = friction_scale(fx, fy, dx, dy, a.friction_x, a.friction_y)
            dx, dy = scale * dx, scale * dy
            result = _with_forces(result, fx + dx, -(fy + dy))
        new = TransientState(a.u, s * a.v, a.initialised)
        return TransientOutput(result, s * kappa, s * alpha, a.u, s * a.v, a.sigma_kappa,
                               a.sigma_alpha, dx, s * dy), new

    def replay(self, dt: Any, vx: Any, vsx: Any, vsy: Any, gamma: Any, fz: Any,
               state: TransientState | None = None
               ) -> tuple[TransientSeries, TransientState]:
        """
        Run one wheel's message sequence (1-D arrays that broadcast) from ``state``.

        The same results as :meth:`step` message by message, to 1e-12 (the recursion is
        the same scalar code; the model is one ``array`` call, which agrees with its
        ``point`` to 1e-12). ``state`` defaults to :meth:`initial_state`. Returns the
        series and the final state.
        """
        cols = np.broadcast_arrays(*(np.atleast_1d(np.asarray(c, dtype=float))
                                     for c in (dt, vx, vsx, vsy, gamma, fz)))
        dt_a, vx_a, vsx_a, vsy_a, gamma_a, fz_a = (np.ascontiguousarray(c).reshape(-1)
                                                   for c in cols)
        n = dt_a.size
        state = self.initial_state() if state is None else state
        rows = np.zeros((10, n))
        for i, (d, x, sx, sy, f) in enumerate(zip(dt_a.tolist(), vx_a.tolist(),
                                                  vsx_a.tolist(), vsy_a.tolist(),
                                                  fz_a.tolist())):
            a, kappa, alpha = self._advance(state, d, x, sx, sy, f)
            state = TransientState(a.u, self._iso * a.v, a.initialised)
            rows[:, i] = (kappa, alpha, a.u, a.v, a.sigma_kappa, a.sigma_alpha, a.damping_x,
                          a.damping_y, a.friction_x, a.friction_y)
        kappa, alpha, u, v, sk, sa, dx, dy, lx, ly = rows
        road, pressure, speed, temperature = self.operating_point
        result = self._model.array(self._co, -kappa, -alpha, gamma_a, fz_a, road, pressure,
                                   speed, temperature)
        back = vx_a < 0.0
        if np.any(back):          # rolling backwards: the backward coefficients (ply steer)
            other = self._model.array(self.params.backward_coefficients, -kappa, -alpha,
                                      gamma_a, fz_a, road, pressure, speed, temperature)
            result = type(result)(*(np.where(back, b, f) if np.ndim(f) or np.ndim(b) else f
                                    for f, b in zip(result, other)))
        damped = (dx != 0.0) | (dy != 0.0)
        if np.any(damped):
            fx, fy = np.asarray(result[0], dtype=float), -np.asarray(result[1], dtype=float)
            scale = friction_scale_array(fx, fy, dx, dy, lx, ly)
            dx, dy = np.where(damped, scale * dx, dx), np.where(damped, scale * dy, dy)
            result = _with_forces(result, np.where(damped, fx + dx, fx),
                                  -np.where(damped, fy + dy, fy))
        s = self._iso
        return TransientSeries(result, s * kappa, s * alpha, u, s * v, sk, sa, dx,
                               s * dy), state


__all__ = ['TransientOutput', 'TransientSeries', 'TransientTire']
