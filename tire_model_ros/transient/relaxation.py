"""
Transient slip and standstill: the single-contact-point model, its rules and its kernel.

An **extension** of Salaani's paper, which is a steady-state model: it answers a slip
with its full force at once and has no slip at standstill. Real tires build their force
over a rolled distance, the relaxation length, and at standstill they act as springs.
This module puts the single-contact-point transient model of Pacejka (*Tire and Vehicle
Dynamics*, 3rd ed., 2012, sec. 7.2: 7.2.1 linear, 7.2.2 semi-non-linear, which this is)
in front of any registered steady-state model. :mod:`.transient_tire` steps it on
velocities (next to ``evaluate``), :mod:`.transient_wheel` on a wheel's
:class:`.wheel_state.ModelInputs` (the node's and the demo's stage).

Axes and units: ISO 8855 / REP 103 inside this module (x forward, y left, z up), SI.
Per wheel, at the contact centre S:

* ``vx``: forward velocity of the wheel centre along contact x [m/s] (negative in
  reverse; only ``|vx|`` enters);
* ``vsx = vx - omega Re``: longitudinal slip velocity [m/s], positive when braking;
* ``vsy``: lateral slip velocity of S along contact y (left) [m/s];
* ``fz``: normal load [N], positive pressing on the road.

Model. The contact point S' is tied to the wheel by the carcass springs ``k_x``, ``k_y``
[N/m]; the states are the deflections ``u``, ``v`` [m] of S' from S. For a massless
contact point in the linear range the road's force on the tire equals the carcass force,
``Fx = k_x u``, and S' slips at ``vsx + du/dt``, so the steady-state model seen from S'
gives ``Fx = -C_Fkappa (vsx + du/dt)/|vx|``; laterally ``Fy = k_y v = -C_Falpha (vsy +
dv/dt)/|vx|``. Equating::

    du/dt + (|vx|/sigma_kappa) u = -vsx        sigma_kappa = C_Fkappa / k_x
    dv/dt + (|vx|/sigma_alpha) v = -vsy        sigma_alpha = C_Falpha / k_y
    kappa' = u / sigma_kappa                   tan(alpha') = -v / sigma_alpha   (ISO)

and ``kappa'``, ``alpha'`` go to the steady-state model. ``C_Fkappa = |dFx/dkappa|`` and
``C_Falpha = |dFy/dalpha|`` at zero slip come from the model itself
(:meth:`.model.TireModel.slip_properties`; for Salaani ``(4/pi) C_kappa`` and ``(4/pi)
C_alpha``, so ``sigma_alpha = (4/pi) C_alpha / k_y`` as issue 16 states), at each step's
load. The carcass law is ``k = k0 (Fz/Fz_ref)^n`` (the tire's ``transient.*``
parameters, :mod:`.common_parameters`). In steady state ``u = -sigma vsx/|vx|``:
``kappa' = -vsx/|vx|`` and ``tan(alpha') = vsy/|vx|``, the kinematic slips (ISO), at any
angle (``atan``, not the linearised ``-v/sigma``, keeps that exact). A driving wheel
(``vsx < 0``) has ``u > 0`` (S' ahead of S) and ``Fx > 0``; a wheel moving left
(``vsy > 0``) has ``v < 0`` and is pushed right. At ``vx = 0`` the equations are
``du/dt = -vsx``: the tire is a spring. MF-Tyre defines its relaxation lengths the same
way, ``sigma = K/C`` (Besselink, Schmeitz and Pacejka, VSD 48 suppl., 2010, eq 17-19).

Exact integration. Over a step the inputs are held (each message's values over the
interval that ends at its stamp), and ``x' = -a x + b`` with ``a = |vx|/sigma`` has the
solution ``x(t + dt) = x e^(-a dt) + b (1 - e^(-a dt))/a``, the integral computed as
``-expm1(-a dt)/a`` and by its series at small ``a dt`` (so ``a = 0``, a wheel at rest,
is ``x + b dt`` exactly). Any ``dt`` is stable, a ``dt`` much longer than ``sigma/|vx|``
lands on the steady state without overshoot, one step of ``dt`` equals two of ``dt/2``,
and inputs that vary converge at first order in ``dt`` (the zero-order hold).

Low speed (an extension of the extension; its settings are :data:`SETTINGS`). Below
``low_speed`` ``V_low`` the weight ``w = (1 + cos(pi |vx|/V_low))/2`` (0 from ``V_low``
on, the fade of MF-Tyre's VXLOW region) switches on

* a damping force ``c w du/dt`` (x) and ``c w dv/dt`` (y) on the wheel, ``c = 2 zeta
  sqrt(k m)``: ``zeta`` times critical damping for a mass ``m`` on the carcass spring,
  with ``du/dt`` the state equation's rate at the end of the step (0 in steady state);
* the total force is kept inside the friction ellipse ``(Fx/Fx_max)^2 + (Fy/Fy_max)^2 <=
  1`` by scaling the damping down (none is added if the model's own force is outside).

The friction cap, at every speed: ``|u| <= 3 Fx_max/k_x``, ``|v| <= 3 Fy_max/k_y``.
``3 F_max/k = sigma 3 F_max/C_F`` is the deflection at the slip where the brush model of
the same stiffness and friction slides completely (Pacejka sec. 3.2); beyond it S'
slides instead of winding the carcass up (the state stays at the cap and its rate is 0)
and, while the wheel moves, the slip S' sees is the wheel's kinematic slip, so a locked
wheel gets its sliding force at any speed (at rest the kinematic slips are infinite and
tell no direction: the cap's slips stay). A glitched message (a spin of 1e300 rad/s
for 1 ms) winds the carcass up no further than a locked wheel does, and relaxes over a
few relaxation lengths. It is exact: the free solution is monotonic, so the capped step is
``clip(exact(clip(x)))``.

Springback (the fully non-linear form where it matters). The state ``sigma kappa'`` is
the carcass deflection ``F/k`` only in the linear range; the carcass itself holds no more
than friction does, ``F_max/k``. When the carcass unloads at low speed (the step brings
the state back towards 0: a slide that stops, a car sprung back by its tires), the patch
sticks and the wheel moves back by the carcass deflection, so the step's change is
applied to ``u_c = F_b/k`` and mapped back: ``F_b = F_max (1 - (1 - theta)^3)``, ``theta
= |state| k/(3 F_max)``, is the brush model of the same stiffness and friction, whose
full slide is the cap (:func:`carcass_deflection`, :func:`slip_state`, its exact
inverse). This is Pacejka's fully non-linear single-point model (sec. 7.2.3: the force is
the carcass spring's, ``F = k u_c``, and ``du_c/dt = -vs - |vx| kappa'``) with the brush
curve as the force-deflection relation, in the unloading direction; loading keeps the
semi-non-linear law above. After a locked wheel slides a corner to rest, the body
springs back by at most ``F_max/k`` (0.985 ``F_max/k`` for the Goodyear at 4 kN; the cap,
``3 F_max/k``, before).

Start-up and gaps. A fresh wheel's carcass is relaxed (``u = v = 0``), and when the
interval is unknown (the first message, a gap beyond ``max_gap``, a clock reset, a
non-finite stamp) the state is the one the message's inputs build from the deflection
the carcass held (0 at the start) over ``max_gap``, exactly: ``d e^(-a T) - vs (1 -
e^(-a T))/a``, ``T = max_gap``. The distance rolled, ``|vx| T``, decides: rolling, many
relaxation lengths pass and the state is the steady state (the kinematic slips); at
standstill nothing rolls and the deflection changes only by ``-vs T``, so a slip
velocity of rounding size (1e-9 m/s) gives a deflection of that size, not the cap, and a
parked car keeps what holds it across a pause.

Rules of a message stream (``dt`` = this stamp minus the reference time, see
:func:`next_interval`):

========================= ====================================================
first step                from relaxed, the inputs held over ``max_gap``
``dt == 0``               nothing changes (a repeated message: the same output)
``-max_gap <= dt < 0``    hold: state kept, not integrated; reference time kept
``|dt| > max_gap``, NaN   from the state held, the inputs held over ``max_gap``
``fz <= 0`` (airborne)    forces 0, deflections 0; on touchdown the force builds
                          up over the relaxation length
parameter change          deflections kept, sigma re-evaluated at the next step
non-finite input          NaN slips and forces, state kept
``k_x = k_y = 0``         steady state: the model at the kinematic slips
========================= ====================================================
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import asdict, dataclass
import math
from math import isfinite
from typing import Any, NamedTuple

import numpy as np

from ..core.errors import ParameterError
from ..core.schema import Field, Schema
from ..core.slip_properties import SlipProperties

#: The brush model slides completely at ``slip = 3 F_max / C_F`` (Pacejka sec. 3.2).
SLIDING_SLIP_FACTOR = 3.0
#: Bound on |kappa'| and |tan(alpha')| of the states [-]: finite for any finite input
#: (the Salaani core clips kappa to [-1e6, 1] anyway).
SLIP_LIMIT = 1e6
#: Bound on a kinematic slip ratio at ``vx = 0`` (a direction in steady state).
KINEMATIC_LIMIT = 1e300
#: Bound on the deflection rates the damping uses [m/s]: keeps ``c * rate`` finite.
RATE_LIMIT = 1e6
#: The load law ``(Fz/Fz_ref)^n`` is taken with the ratio clipped to these.
LOAD_RATIO_MIN, LOAD_RATIO_MAX = 1e-30, 1e30
#: Below this ``a dt`` the integral ``(1 - e^(-a dt))/a`` uses its series (error < 1e-16).
SERIES_LIMIT = 1e-5

#: The transient model's settings that are not the tire's: how the simulation couples to
#: it (the mass the damping is tuned for) and the message stream (the gap limit). The
#: tire's carcass stiffnesses and their load law are tire parameters (``transient.*``).
SETTINGS = Schema([
    Field('low_speed', 'float', 1.0,
          'V_low [m/s]: below it the low-speed damping and the friction cap act, fading '
          "out at V_low (MF-Tyre's usual VXLOW); 0 = neither.", unit='m/s', low=0.0,
          high=100.0),
    Field('damping_ratio', 'float', 1.0,
          'zeta of the low-speed damping c = 2 zeta sqrt(k m) [-] (1: critical).', low=0.0,
          high=100.0),
    Field('damping_mass', 'float', 40.0,
          'm of c = 2 zeta sqrt(k m) [kg]: the unsprung mass of a passenger-car corner.',
          unit='kg', low=0.0, high=1e6),
    Field('max_gap', 'float', 1.0,
          'A step longer than this, or a stamp this much older, re-initialises [s].',
          unit='s', low=0.0, strict=True, high=1e9),
])


@dataclass(frozen=True)
class TransientSettings:
    """
    The settings of :data:`SETTINGS`, validated (:class:`.errors.ParameterError`).

    Defaults: ``V_low = 1 m/s``; damping critical (``zeta = 1``) for 40 kg, the unsprung
    mass of a passenger-car corner (wheel, tire, hub, brake), which gives ``c_x = 8000``
    and ``c_y = 5060 N s/m`` for ``k_x = 4e5``, ``k_y = 1.6e5 N/m``; a 1 s gap limit,
    many relaxation times (``sigma/V`` is 0.01-0.3 s above 2 m/s).
    """

    low_speed: float = 1.0
    damping_ratio: float = 1.0
    damping_mass: float = 40.0
    max_gap: float = 1.0

    def __post_init__(self) -> None:
        checked = SETTINGS.validate(asdict(self))
        for name, value in checked.items():
            object.__setattr__(self, name, value)

    def replace(self, **changes: Any) -> TransientSettings:
        """Return a validated copy with ``changes`` (unknown names are errors)."""
        for name, value in changes.items():
            if name not in SETTINGS:
                raise SETTINGS.unknown(name, value)
        return TransientSettings(**{**asdict(self), **changes})


class CarcassLaw(NamedTuple):
    """
    A tire's carcass stiffnesses ``k = k0 (Fz/Fz_ref)^n`` [N/m] (``transient.*``).

    Or the tire file's own (``own``: the model's
    :meth:`.model.TireModel.carcass_stiffness`, e.g. a ``.tir`` file's MF 6.x
    ``LONGITUDINAL_STIFFNESS`` with its load and pressure laws) when both ``transient.*``
    stiffnesses are 0: a runtime ``tire.transient.*`` overrides the file.
    """

    longitudinal: float    #: k_x0 [N/m], 0 = steady state
    lateral: float         #: k_y0 [N/m], 0 = steady state
    reference_load: float  #: Fz_ref [N]
    exponent: float        #: n [-]
    own: Any = None        #: fz -> (k_x, k_y) of the tire file, or None

    @classmethod
    def from_tire(cls, tire: Any, pressure: float | None = None) -> CarcassLaw:
        """
        Read the law from a tire's ``transient.*`` values (a TireParameters).

        A model whose schema lacks the common fields has no carcass stiffness: zeros.
        With both stiffnesses 0 the model's own carcass is used, at ``pressure`` [Pa].
        """
        values = []
        for name, default in (('longitudinal_stiffness', 0.0), ('lateral_stiffness', 0.0),
                              ('reference_load', 4000.0), ('load_exponent', 0.0)):
            try:
                values.append(float(tire['transient.' + name]))
            except KeyError:
                values.append(default)
        model = getattr(tire, 'model', None)
        if not (values[0] > 0.0 or values[1] > 0.0) and model is not None and \
                model.carcass_stiffness(tire, 4000.0, pressure) is not None:
            return cls(*values, lambda fz: model.carcass_stiffness(tire, fz, pressure))
        return cls(*values)

    @property
    def active(self) -> bool:
        """Tell whether either direction is transient (a stiffness > 0, or the file's)."""
        return self.longitudinal > 0.0 or self.lateral > 0.0 or self.own is not None

    def at(self, fz: float) -> tuple[float, float]:
        """Return ``(k_x, k_y)`` [N/m] at the load ``fz`` > 0 [N]."""
        if self.own is not None:
            return self.own(fz)
        if not self.exponent:
            return self.longitudinal, self.lateral
        r = fz / self.reference_load
        r = LOAD_RATIO_MIN if r < LOAD_RATIO_MIN else (LOAD_RATIO_MAX if r > LOAD_RATIO_MAX
                                                       else r)
        f = r ** self.exponent
        return self.longitudinal * f, self.lateral * f


def carcass_source(tire: Any) -> str:
    """
    Return one line: where a tire's transient carcass comes from (its stiffnesses' source).

    The model's own ``carcass`` line of :meth:`.model.TireModel.describe` where it has one
    (a ``.tir`` file: MF 6.x ``LONGITUDINAL_STIFFNESS``/``LATERAL_STIFFNESS`` with PCFX/PCFY,
    MF 5.2 PTX/PTY relaxation lengths, or the ``tire.transient.*`` that override them);
    else the ``tire.transient.*`` values, or that there is none (steady state).
    """
    describe = getattr(tire, 'describe', None)
    for label, text in (describe() if describe is not None else ()):
        if label == 'carcass':
            return text
    law = CarcassLaw.from_tire(tire)
    if not law.active:
        return 'none: tire.transient.longitudinal_stiffness and lateral_stiffness are 0 ' \
            '(steady state)'
    return (f'tire.transient.*: k_x = {law.longitudinal:g} N/m, k_y = {law.lateral:g} N/m '
            f'at {law.reference_load:g} N, load exponent {law.exponent:g}')


class TransientState(NamedTuple):
    """
    One wheel's state: the contact-point deflections and whether it has started.

    ``v`` is in the axes of the caller's convention: ISO (left positive) or SAE (right
    positive); ``u`` is the same number in both.
    """

    u: float = 0.0             #: longitudinal deflection of S' from S [m]
    v: float = 0.0             #: lateral deflection of S' from S [m]
    initialised: bool = False  #: False until the first step (the carcass starts relaxed)


class Advance(NamedTuple):
    """One step of the kernel, ISO axes. A ``sigma`` of 0 marks a steady direction."""

    u: float            #: longitudinal deflection after the step [m]
    v: float            #: lateral deflection after the step [m] (left positive)
    kappa: float        #: kappa' = u/sigma_kappa (ISO) [-]; the kinematic slip if steady
    tan_alpha: float    #: tan(alpha') = -v/sigma_alpha (ISO) [-]; kinematic if steady
    sigma_kappa: float  #: [m], 0: steady state in x
    sigma_alpha: float  #: [m], 0: steady state in y
    damping_x: float    #: c_x w du/dt before the friction limit [N] (ISO)
    damping_y: float    #: c_y w dv/dt before the friction limit [N] (ISO)
    friction_x: float   #: F_x,max [N] of the friction ellipse
    friction_y: float   #: F_y,max [N]
    initialised: bool   #: the state after the step has started


def fade(speed: float, low_speed: float) -> float:
    """Return the low-speed weight ``(1 + cos(pi V/V_low))/2`` below V_low, else 0."""
    if speed >= low_speed:
        return 0.0
    return 0.5 * (1.0 + math.cos(math.pi * speed / low_speed))


def decay_integral(a: float, dt: float) -> float:
    """Return ``(1 - e^(-a dt))/a`` for ``a, dt >= 0``: ``dt`` at ``a = 0``, no division."""
    x = a * dt
    if x > SERIES_LIMIT:
        return -math.expm1(-x) / a
    return dt * (1.0 - x * (0.5 - x / 6.0))


def _clip(x: float, cap: float) -> float:
    return -cap if x < -cap else (cap if x > cap else x)


def carcass_deflection(state: float, k: float, limit: float) -> float:
    """
    Return the carcass deflection [m] that the slip state ``state`` [m] holds.

    The brush model of the same slip stiffness and friction limit ``limit`` [N] (the curve
    whose full-sliding point is the friction cap ``3 limit / k``, Pacejka sec. 3.2) holds
    ``F = limit (1 - (1 - theta)^3)``, ``theta = |state| k / (3 limit)``, on a carcass
    spring of stiffness ``k`` [N/m]: ``u_c = F / k = state (1 - theta + theta^2 / 3)``,
    at most ``limit / k`` (at the cap).
    """
    theta = min(abs(state) * k / (SLIDING_SLIP_FACTOR * limit), 1.0)
    return state * (1.0 - theta + theta * theta / SLIDING_SLIP_FACTOR)


def slip_state(deflection: float, k: float, limit: float) -> float:
    """Return the slip state [m] whose carcass deflection is ``deflection`` [m] (inverse)."""
    y = min(abs(deflection) * k / limit, 1.0)
    theta = -math.expm1(math.log1p(-y) / 3.0) if y < 1.0 else 1.0   # 1 - cbrt(1 - y)
    return math.copysign(SLIDING_SLIP_FACTOR * limit * theta / k, deflection)


def _springback(d0: float, d1: float, k: float, limit: float, w: float) -> float:
    """
    Return the state after a step from ``d0`` to ``d1`` that unloads the carcass at low speed.

    The slip state ``sigma kappa'`` is the carcass deflection only in the linear range;
    when the contact point stops sliding and the carcass unloads (the step brings the
    state back towards 0), the patch sticks and the wheel moves back by what the carcass
    holds, :func:`carcass_deflection`, at most ``limit / k``: at rest the step's change is
    applied to the carcass deflection, not to the slip state. Its weight ``min(1, 2 w)``
    (``w`` the low-speed weight) is 1 up to V_low/2, where a springback of a corner moves
    (0.24 m/s at most for 408 kg on the Goodyear's carcass), and 0 from V_low on.
    """
    if not (w > 0.0 and (d1 - d0) * d0 < 0.0 and limit > 0.0 and k > 0.0):
        return d1
    rest = slip_state(carcass_deflection(d0, k, limit) + (d1 - d0), k, limit)
    return d1 + min(1.0, 2.0 * w) * (rest - d1)


def springback_gain(deflection: float, vs: float, speed: float, sigma: float, k: float,
                    limit: float, low_speed: float) -> float:
    """
    Return ``d(state)/d(semi-non-linear state)`` of the step that ended at ``deflection``.

    1 unless the step unloaded the carcass at low speed (:func:`_springback`); then the
    slope of :func:`slip_state` at the carcass deflection, ``1/(1 - theta)^2``, weighted.
    Whether it unloaded is read from the rate at the end of the step, ``-vs - (speed /
    sigma) deflection``, which has the sign of the step's change (the exact solution is
    monotonic). For a Jacobian of the step (the demo's spin stabiliser).
    """
    weight = min(1.0, 2.0 * fade(speed, low_speed))
    if not (weight > 0.0 and sigma > 0.0 and limit > 0.0 and k > 0.0):
        return 1.0
    rate = -vs - speed / sigma * deflection
    if not rate * deflection < 0.0:
        return 1.0
    theta = min(abs(deflection) * k / (SLIDING_SLIP_FACTOR * limit), 1.0 - 1e-6)
    return 1.0 - weight + weight / ((1.0 - theta) * (1.0 - theta))


def _axis(deflection: float, initialise: bool, hold: bool, dt: float, speed: float,
          vs: float, c_f: float, k: float, limit: float, w: float,
          zeta_mass: float, max_gap: float) -> tuple[float, float, float, float]:
    """
    Advance one direction: ``d' + (speed/sigma) d = -vs`` exactly, friction capped.

    ``c_f`` slip stiffness, ``k`` carcass stiffness, ``limit`` friction limit, ``w`` the
    low-speed weight, ``zeta_mass = zeta^2 m``; ``initialise`` integrates the state
    given (0 for a fresh wheel) over ``max_gap`` instead of ``dt``. Returns (deflection, slip =
    deflection/sigma, sigma, damping before the friction limit).
    """
    sigma = c_f / k if k > 0.0 else 0.0
    if not 0.0 < sigma < math.inf:
        # steady state: k off, or no slip stiffness at this load (no deflection builds)
        if speed > 0.0:
            slip = _clip(-vs / speed, KINEMATIC_LIMIT)
        else:
            slip = 0.0 if vs == 0.0 else -math.copysign(KINEMATIC_LIMIT, vs)
        return 0.0, slip, 0.0, 0.0
    cap = min(sigma * SLIP_LIMIT, 1e300, SLIDING_SLIP_FACTOR * limit / k)
    a = min(speed / sigma, 1e300)
    if initialise:
        # the state the inputs build from what the carcass held (0: relaxed) in max_gap
        d0 = _clip(deflection, cap)
        deflection = _clip(d0 * math.exp(-a * max_gap) - vs * decay_integral(a, max_gap),
                           cap)
        deflection = _springback(d0, deflection, k, limit, w)
    elif not hold:
        d0 = _clip(deflection, cap)
        deflection = _clip(d0 * math.exp(-a * dt) - vs * decay_integral(a, dt), cap)
        deflection = _springback(d0, deflection, k, limit, w)
    damping = 0.0
    if w > 0.0 and zeta_mass > 0.0:
        rate = -vs - a * deflection if deflection != 0.0 else -vs
        if abs(deflection) >= cap and rate * deflection > 0.0:
            rate = 0.0   # S' slides at the friction cap: the carcass no longer deforms
        rate = _clip(rate, RATE_LIMIT)
        damping = 2.0 * math.sqrt(k * zeta_mass) * w * rate
    slip = deflection / sigma
    if abs(deflection) >= cap and vs * deflection < 0.0 and speed > 0.0:
        # S' slides at the cap: its slip is the wheel's (a locked wheel's sliding force);
        # not at rest, where the kinematic slips are infinite and tell no direction
        kinematic = -vs / speed
        if abs(slip) < abs(kinematic) <= SLIP_LIMIT:
            slip = kinematic
    return deflection, _clip(slip, SLIP_LIMIT), sigma, damping


_NAN_ADVANCE = (math.nan,) * 8


def advance(state_u: float, state_v: float, initialised: bool, dt: float, vx: float,
            vsx: float, vsy: float, fz: float, properties: Callable[[float], SlipProperties],
            law: CarcassLaw, settings: TransientSettings) -> Advance:
    """
    Advance one wheel's deflections (ISO axes) by ``dt`` [s] with these inputs held.

    ``state_u``, ``state_v`` [m] and ``initialised`` are the state before the step
    (``v`` ISO, left positive); ``vx, vsx, vsy`` [m/s] and ``fz`` [N] the inputs (ISO,
    see the module docstring); ``properties(fz)`` the steady-state model's
    :class:`.slip_properties.SlipProperties`, called only for a finite load > 0. Applies
    every rule of the module docstring; ``dt`` is already this stamp's interval
    (:func:`next_interval`).
    """
    if not (isfinite(vx) and isfinite(vsx) and isfinite(vsy) and isfinite(fz)):
        return Advance(state_u, state_v, *_NAN_ADVANCE, initialised)
    if fz <= 0.0:
        return Advance(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, True)
    props = properties(fz)
    kx, ky = law.at(fz)
    initialise = (not initialised) or not (-settings.max_gap <= dt <= settings.max_gap)
    hold = dt <= 0.0
    speed = abs(vx)
    w = fade(speed, settings.low_speed)
    zm = settings.damping_ratio * settings.damping_ratio * settings.damping_mass
    lx, ly = float(props.longitudinal_friction), float(props.lateral_friction)
    gap = settings.max_gap
    if not initialised:
        state_u = state_v = 0.0          # a fresh wheel's carcass is relaxed
    u, kappa, sk, dx = _axis(state_u, initialise, hold, dt, speed, vsx,
                             float(props.longitudinal_stiffness), kx, lx, w, zm, gap)
    v, slip_y, sa, dy = _axis(state_v, initialise, hold, dt, speed, vsy,
                              float(props.cornering_stiffness), ky, ly, w, zm, gap)
    return Advance(u, v, kappa, -slip_y, sk, sa, dx, dy, lx, ly, True)


def friction_scale(fx: float, fy: float, dx: float, dy: float, lx: float,
                   ly: float) -> float:
    """
    Return the largest ``s`` in [0, 1] with ``(fx + s dx, fy + s dy)`` in the ellipse.

    The ellipse is ``(Fx/lx)^2 + (Fy/ly)^2 <= 1`` (friction limits ``lx``, ``ly`` [N]).
    0 if the force ``(fx, fy)`` is already outside it, a limit is not > 0 or the damping
    is beyond any finite scale. The root of the quadratic is taken in the stable form.
    """
    if not (lx > 0.0 and ly > 0.0):
        return 0.0
    px, py, qx, qy = fx / lx, fy / ly, dx / lx, dy / ly
    room = 1.0 - (px * px + py * py)
    a = qx * qx + qy * qy
    if not room > 0.0:
        return 0.0
    b = px * qx + py * qy
    if not (math.isfinite(a) and math.isfinite(b)):
        return 0.0
    if a <= room - 2.0 * b:   # s = 1 fits: |p + q|^2 <= 1
        return 1.0
    root = math.sqrt(b * b + a * room)
    s = room / (b + root) if b >= 0.0 else (root - b) / a
    return s if 0.0 <= s <= 1.0 else 0.0


def friction_scale_array(fx: np.ndarray, fy: np.ndarray, dx: np.ndarray, dy: np.ndarray,
                         lx: np.ndarray, ly: np.ndarray) -> np.ndarray:
    """Return :func:`friction_scale` element by element (the same arithmetic)."""
    with np.errstate(all='ignore'):
        px, py, qx, qy = fx / lx, fy / ly, dx / lx, dy / ly
        room = 1.0 - (px * px + py * py)
        a = qx * qx + qy * qy
        b = px * qx + py * qy
        root = np.sqrt(b * b + a * room)
        s = np.where(b >= 0.0, room / (b + root), (root - b) / a)
        s = np.where(a <= room - 2.0 * b, 1.0, s)
        good = ((lx > 0.0) & (ly > 0.0) & (room > 0.0) & np.isfinite(a) & np.isfinite(b)
                & (s >= 0.0) & (s <= 1.0))
    return np.where(good, s, 0.0)


def next_interval(reference: float, stamp: float, max_gap: float) -> tuple[float, float]:
    """
    Return ``(dt, new reference)`` for a message at ``stamp`` [s].

    ``reference`` is the time the state refers to (NaN before the first finite stamp,
    whose ``dt`` is then 0). A stamp earlier than the reference by at most ``max_gap``
    gives ``dt < 0`` (held) and keeps the reference; any other finite stamp moves it
    there (a gap or a time reset re-initialises the state and restarts from it). A
    non-finite stamp gives ``dt = nan`` (re-initialise) and keeps the reference. This is
    the bookkeeping of :class:`.transient_wheel.TransientWheel` and :func:`intervals`.
    """
    if not math.isfinite(stamp):
        return math.nan, reference
    if not math.isfinite(reference):
        return 0.0, stamp
    dt = stamp - reference
    if -max_gap <= dt < 0.0:
        return dt, reference
    return dt, stamp


def intervals(stamps: Any, max_gap: float = 1.0) -> np.ndarray:
    """Return the ``dt`` [s] of each stamp of a message sequence (:func:`next_interval`)."""
    t = np.asarray(stamps, dtype=float).reshape(-1)
    out = np.zeros(t.size)
    ref = math.nan
    for i, ti in enumerate(t.tolist()):
        out[i], ref = next_interval(ref, ti, max_gap)
    return out


def check_settings(settings: TransientSettings | None, changes: dict[str, Any]
                   ) -> TransientSettings:
    """Return ``settings`` (default: the defaults) with keyword ``changes``, validated."""
    base = TransientSettings() if settings is None else settings
    if not isinstance(base, TransientSettings):
        raise ParameterError('settings', base, 'must be a TransientSettings')
    return base.replace(**changes) if changes else base


__all__ = ['Advance', 'CarcassLaw', 'KINEMATIC_LIMIT', 'SETTINGS', 'SLIDING_SLIP_FACTOR',
           'SLIP_LIMIT', 'TransientSettings', 'TransientState', 'advance',
           'carcass_deflection', 'carcass_source', 'check_settings', 'decay_integral', 'fade',
           'friction_scale', 'friction_scale_array', 'intervals', 'next_interval', 'slip_state',
           'springback_gain']
