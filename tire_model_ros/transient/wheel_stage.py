"""
The transient-slip stage of one wheel, between the wheel-state adapter and the model.

:class:`TransientWheel` is what a server (the node's ``input: state`` mode, the offline
replay, the MuJoCo demo's in-process source) keeps per wheel to give the tire transient
slip and a standstill that holds (:mod:`.transient`, an extension of the paper)::

    wheel = WheelStateAdapter(tire, side='left', convention='iso')
    tw = TransientWheel(tire, convention='iso')          # one per wheel
    i = wheel.inputs(position, orientation, lin, ang, load)
    i = tw.before(i, stamp)                  # deflections integrated to the stamp [s]
    result = model_call(i.kappa, i.alpha, i.gamma, i.fz, i.speed)   # SAE result
    result = tw.after(i, result)             # low-speed damping, friction limit
    force, torque = wheel.wrench(i, result)

* :meth:`TransientWheel.before` takes the adapter's :class:`.wheel_state.ModelInputs` and
  the message's stamp, applies the stream rules (first step, repeats, backwards stamps,
  gaps, airborne, non-finite input: :mod:`.transient`), integrates the contact-point
  deflections exactly over the interval with the slip velocities ``Vsx = vx -
  rolling_speed`` and ``Vsy = vy``, and returns the inputs with ``kappa`` and ``alpha``
  replaced by the transient slips, in the same convention. A direction whose carcass
  stiffness is 0 keeps the adapter's slip (its low-speed rule included).
* :meth:`TransientWheel.after` adds the low-speed damping to the model's ``fx`` and
  ``fy`` (SAE result, whatever the call's convention), scaled to stay inside the friction
  ellipse, and returns the result (a NamedTuple keeps its type).
* ``active`` is False when the tire's carcass stiffnesses are both 0 (the presets): then
  both calls return their argument itself, so the results are today's, bit for bit.

The slip stiffnesses and friction limits come from the tire's model through
:meth:`.model.TireModel.slip_properties` at the message's load and speed, so every
registered model works. :meth:`TransientWheel.replay` runs the same per-message code
over a recorded sequence (the offline path): equal to stepping, message by message.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
import math
from typing import Any, NamedTuple

import numpy as np

from .relaxation import (
    advance,
    CarcassLaw,
    check_settings,
    friction_scale,
    friction_scale_array,
    next_interval,
    TransientSettings,
    TransientState,
)
from ..core import conventions
from ..core.slip_properties import SlipProperties
from ..wheel.low_speed import fade_zero_slip, standstill_weight
from ..wheel.wheel_state import ModelInputs

#: a NamedTuple from a tuple, without the generated __new__: about 2x faster per
#: message (benchmarks/wheel_state.py --tricks)
_new = tuple.__new__
#: The ModelInputs fields the stage reads (a replay's columns).
COLUMNS = ('kappa', 'alpha', 'fz', 'speed', 'vx', 'vy', 'rolling_speed')


class TransientDiagnostics(NamedTuple):
    """The last message of a wheel, for diagnostics (the call's convention, SI)."""

    u: float            #: longitudinal deflection of the contact point [m]
    v: float            #: lateral deflection [m]
    sigma_kappa: float  #: longitudinal relaxation length [m] (0: steady state)
    sigma_alpha: float  #: lateral relaxation length [m] (0: steady state)
    damping_x: float    #: low-speed damping in fx, after the friction limit [N]
    damping_y: float    #: low-speed damping along the convention's y [N]
    dt: float           #: the interval integrated [s] (0 repeat, < 0 held, NaN reset)


class WheelSeries(NamedTuple):
    """A replayed wheel (:meth:`TransientWheel.replay`): per message, as arrays."""

    kappa: np.ndarray        #: the slips to give the model (the call's convention)
    alpha: np.ndarray
    u: np.ndarray            #: deflections after each message [m]
    v: np.ndarray
    sigma_kappa: np.ndarray  #: [m]
    sigma_alpha: np.ndarray  #: [m]
    damping_x: np.ndarray    #: damping before the friction limit [N] (convention)
    damping_y: np.ndarray
    friction_x: np.ndarray   #: friction limits of the ellipse [N]
    friction_y: np.ndarray
    dt: np.ndarray           #: the intervals integrated [s]
    convention: str

    def after(self, fx: Any, fy: Any) -> tuple[np.ndarray, np.ndarray]:
        """
        Return the model's SAE ``fx``, ``fy`` (arrays) with the damping added.

        The vectorised :meth:`TransientWheel.after`: the same friction-ellipse scaling.
        """
        fx = np.asarray(fx, dtype=float)
        fy_iso = -np.asarray(fy, dtype=float)
        iso = -conventions.lateral_sign(self.convention)
        dx, dy = self.damping_x, iso * self.damping_y
        damped = (dx != 0.0) | (dy != 0.0)
        if not np.any(damped):
            return fx, -fy_iso
        s = friction_scale_array(fx, fy_iso, dx, dy, self.friction_x, self.friction_y)
        return (np.where(damped, fx + s * dx, fx), -np.where(damped, fy_iso + s * dy, fy_iso))


def _last_value(function: Callable[[float], Any]) -> Callable[[float], Any]:
    """Return ``function`` remembering its last argument and value (a repeated load)."""
    last: list[Any] = [None, None]

    def cached(fz: float) -> Any:
        if last[0] != fz:
            last[1] = function(fz)
            last[0] = fz
        return last[1]

    return cached


class TransientWheel:
    """
    One wheel's transient-slip state and the two calls around its model evaluation.

    ``tire`` is the :class:`~.parameters.TireParameters` (its ``transient.*`` carcass law
    and its model's slip properties); ``convention`` is the adapter's (``'sae'`` or
    ``'iso'``); ``road_friction_scale``, ``pressure`` and ``temperature`` the operating
    point the model is called at (the speed is each message's ``speed``); ``settings``
    and keyword changes the :class:`.transient.TransientSettings` (``low_speed``,
    ``damping_ratio``, ``damping_mass``, ``max_gap``).
    """

    def __init__(self, tire: Any, convention: str = 'sae', *,
                 road_friction_scale: float = 1.0, pressure: float | None = None,
                 temperature: float | None = None, settings: TransientSettings | None = None,
                 **changes: Any) -> None:
        self.tire = tire
        self.convention = conventions.check(convention)
        self.settings = check_settings(settings, changes)
        self.law = law = CarcassLaw.from_tire(tire, pressure)
        self._active = law.active
        if law.own is not None:
            # the file's carcass is a model call at the load (the Magic Formula's: one
            # scalar evaluation, 10-30 us): once per load, as the slip properties are
            law = law._replace(own=_last_value(law.own))
        self._law = law
        self.road_friction_scale = float(road_friction_scale)
        self.pressure, self.temperature = pressure, temperature
        self._iso = -conventions.lateral_sign(convention)   # convention y = iso y * this
        self._model = tire.model
        self._co = tire.coefficients
        #: the model's own standstill fade is the stage's job here (transient_speed_floor)
        self._floor = float(tire.model.transient_speed_floor(tire))
        self._speed = 0.0
        self._cache: tuple[float, float, SlipProperties] | None = None
        self.reset()

    @property
    def active(self) -> bool:
        """Tell whether the tire has transient slip (a carcass stiffness > 0)."""
        return self._active

    @property
    def diagnostics(self) -> TransientDiagnostics:
        """Return the last message's deflections, relaxation lengths, damping and step."""
        d = self._diagnostics
        if type(d) is not TransientDiagnostics:    # built when read, not per message
            a, dt, damping = d
            iso = self._iso
            dx, dy = (a.damping_x, a.damping_y) if damping is None else damping
            d = self._diagnostics = TransientDiagnostics(
                a.u, iso * a.v, a.sigma_kappa, a.sigma_alpha, dx, iso * dy, dt)
        return d

    @property
    def state(self) -> TransientState:
        """Return the deflections (the call's convention) and whether the wheel started."""
        return TransientState(self._u, self._iso * self._v, self._initialised)

    @property
    def reference_time(self) -> float:
        """Return the stamp the state refers to [s] (NaN before the first message)."""
        return self._reference

    def reset(self) -> None:
        """Forget the state: relaxed; the next message is a first one (:mod:`.transient`)."""
        self._u = self._v = 0.0
        self._initialised = False
        self._reference = math.nan
        self._pending: tuple[float, float, float, float] | None = None
        self._fade: float | None = None
        self._diagnostics: Any = TransientDiagnostics(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, math.nan)

    def replace(self, tire: Any = None, **changes: Any) -> TransientWheel:
        """
        Return this wheel with new tire parameters, operating point or settings.

        ``changes`` may name ``road_friction_scale``, ``pressure``, ``temperature`` and
        the settings. The parameter-change rule: the deflections (and the reference time)
        go on, the relaxation lengths are re-evaluated from the new parameters at the
        next message. A tire without transient slip starts over (steady state).
        """
        point = {name: changes.pop(name, getattr(self, name))
                 for name in ('road_friction_scale', 'pressure', 'temperature')}
        new = TransientWheel(self.tire if tire is None else tire, self.convention,
                             settings=self.settings.replace(**changes), **point)
        if new.active:
            new._u, new._v, new._initialised = self._u, self._v, self._initialised
            new._reference = self._reference
        return new

    def _properties(self, fz: float) -> SlipProperties:
        """Return the model's slip properties at ``fz`` and the message's speed (cached)."""
        speed, cache = self._speed, self._cache
        if cache is not None and cache[0] == fz and cache[1] == speed:
            return cache[2]
        props = self._model.slip_properties(self._co, fz, self.road_friction_scale,
                                            self.pressure, speed, self.temperature)
        self._cache = (fz, speed, props)
        return props

    def _message(self, stamp: float, kappa: float, alpha: float, fz: float, speed: float,
                 vx: float, vy: float, rolling: float) -> tuple[Any, float, float, float]:
        """Advance the state by one message; return (step, dt, kappa, alpha) to evaluate."""
        dt, self._reference = next_interval(self._reference, stamp, self.settings.max_gap)
        self._speed = speed if speed >= self._floor else self._floor
        law = self._law
        a = advance(self._u, self._v, self._initialised, dt, vx, vx - rolling, vy, fz,
                    self._properties, law, self.settings)
        self._u, self._v, self._initialised = a.u, a.v, a.initialised
        iso = self._iso
        if a.sigma_kappa > 0.0 or (fz <= 0.0 and law.longitudinal > 0.0):
            kappa = iso * a.kappa
        elif a.sigma_kappa != a.sigma_kappa:
            kappa = math.nan                 # a non-finite input
        if a.sigma_alpha > 0.0 or (fz <= 0.0 and law.lateral > 0.0):
            alpha = iso * math.atan(a.tan_alpha)
        elif a.sigma_alpha != a.sigma_alpha:
            alpha = math.nan
        return a, dt, kappa, alpha

    def before(self, i: ModelInputs, stamp: float) -> ModelInputs:
        """
        Integrate the deflections to ``stamp`` [s]; return ``i`` with the transient slips.

        ``i`` comes from :meth:`.wheel_state.WheelStateAdapter.inputs` (the same
        convention as this wheel); the stamp rules are those of :mod:`.transient`. When
        ``active`` is False, ``i`` itself is returned.
        """
        if not self._active:
            return i
        a, dt, kappa, alpha = self._message(float(stamp), i[0], i[1], i[3], i[4], i.vx,
                                            i.vy, i.rolling_speed)
        self._pending = (a.damping_x, a.damping_y, a.friction_x, a.friction_y)
        self._diagnostics = (a, dt, None)      # the diagnostics property builds them
        if i[4] < self._floor:          # speed: the stage, not the model, fades at rest
            self._fade = i[4]
            return _new(ModelInputs, (kappa, alpha, i[2], i[3], self._floor) + tuple(i[5:]))
        self._fade = None
        return _new(ModelInputs, (kappa, alpha) + tuple(i[2:]))

    def after(self, i: ModelInputs, result: Sequence[float]) -> Any:
        """
        Return the model's result with the low-speed damping added to ``fx`` and ``fy``.

        ``result`` is the model's SAE result at the inputs :meth:`before` returned (its
        first six items ``fx, fy, fz, mx, my, mz``). The damping is scaled by the largest
        factor in [0, 1] that keeps the force inside the friction ellipse (none when the
        model's own force is outside it). Without damping the result itself is returned.
        """
        pending = self._pending
        if pending is None:
            return result
        if self._fade is not None and i.fz > 0.0 and hasattr(result, '_replace'):
            # the model was given the speed floor: its zero-slip forces (offsets that
            # roll, such as ply steer) fade out at rest here, as wheel.low_speed does
            co = self._co if i.vx >= 0.0 else self.tire.backward_coefficients
            zero = self._model.point(co, 0.0, 0.0, i.gamma, i.fz, self.road_friction_scale,
                                     self.pressure, i.speed, self.temperature)
            result = fade_zero_slip(result, zero, standstill_weight(self._fade, self._floor))
        dx, dy, lx, ly = pending
        if dx == 0.0 and dy == 0.0:
            return result
        fx, fy = result[0], -result[1]
        s = friction_scale(fx, fy, dx, dy, lx, ly)
        dx, dy = s * dx, s * dy
        d = self._diagnostics
        if type(d) is TransientDiagnostics:
            self._diagnostics = d._replace(damping_x=dx, damping_y=self._iso * dy)
        else:
            self._diagnostics = (d[0], d[1], (dx, dy))
        if hasattr(result, '_replace'):
            return result._replace(fx=fx + dx, fy=-(fy + dy))
        return (fx + dx, -(fy + dy), *tuple(result)[2:])

    def replay(self, stamps: Any, inputs: Sequence[ModelInputs] | Mapping[str, Any],
               start: tuple[TransientState, float] | None = None
               ) -> tuple[WheelSeries, tuple[TransientState, float]]:
        """
        Run a recorded sequence of one wheel through this wheel's rules, in one call.

        ``stamps`` [s] and ``inputs``: the adapter's ModelInputs per message, or a mapping
        of arrays by the names of :data:`COLUMNS`. Starts from ``start`` = (state,
        reference time), by default a fresh wheel; this wheel is not changed. Returns the
        series (the slips to evaluate the model at, in one batch call if wished, and
        :meth:`WheelSeries.after` for the damping) and the final (state, reference time).
        The per-message code is :meth:`before`'s: the results equal stepping.
        """
        if isinstance(inputs, Mapping):
            cols = [np.asarray(inputs[name], dtype=float).reshape(-1) for name in COLUMNS]
        else:
            cols = [np.array([getattr(i, name) for i in inputs], dtype=float)
                    for name in COLUMNS]
        t = np.asarray(stamps, dtype=float).reshape(-1)
        cols = [np.broadcast_to(c, t.shape) for c in cols]
        run = self.replace()
        if start is not None:
            state, reference = start
            run._u, run._v = state.u, self._iso * state.v
            run._initialised, run._reference = state.initialised, float(reference)
        else:
            run.reset()
        rows = np.zeros((11, t.size))
        iso = self._iso
        for n, values in enumerate(zip(t.tolist(), *(c.tolist() for c in cols))):
            stamp, kappa, alpha, fz, speed, vx, vy, rolling = values
            if run._active:
                a, dt, kappa, alpha = run._message(stamp, kappa, alpha, fz, speed, vx, vy,
                                                   rolling)
                rows[:, n] = (kappa, alpha, a.u, iso * a.v, a.sigma_kappa, a.sigma_alpha,
                              a.damping_x, iso * a.damping_y, a.friction_x, a.friction_y, dt)
            else:
                rows[:2, n] = kappa, alpha
        return WheelSeries(*rows, self.convention), (run.state, run.reference_time)


__all__ = ['COLUMNS', 'TransientDiagnostics', 'TransientWheel', 'WheelSeries']
