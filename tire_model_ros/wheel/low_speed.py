"""
Zero-slip forces at standstill: the fade of the wheel-state path (an extension of the paper).

At zero slip a tire still gives forces: ply steer and conicity (a lateral force and an
aligning torque), camber thrust, a residual torque. They come from the tread rolling
through the contact patch, so a tire at rest gives none: a parked car is not pushed
sideways by its tires' ply steer. The slips of the wheel-state input do go to zero at
standstill (:mod:`.kinematics`), but a model evaluated at zero slip returns those forces
at any speed. Salaani's paper has no speed; the Magic Formula fades them itself (its
low-speed mode, which the model declares with ``handles_low_speed``).

For a model that does not, the wheel-state path subtracts the share ``1 - w(V)`` of the
model's zero-slip result (``kappa = alpha = 0``, the same inclination and load) from
``fx``, ``fy``, ``mx`` and ``mz``, with the weight of MF-Tyre's low-speed model (the
``reductionSmooth`` of MFeval 4.3.1's solver, Besselink et al., Vehicle System Dynamics
48, 2010)::

    w(V) = (1 - cos(pi V / v_low)) / 2    for V < v_low,    1 above

``V = |Vx|`` and ``v_low`` the slip-speed floor of the low-speed slip rule: above it the
model's result is untouched, below it the zero-slip forces fade out smoothly (C1) and
vanish at standstill. ``fz`` and ``my`` (the rolling resistance, which has its own
smoothing through zero spin) are left as they are.

Within friction. The subtraction is linear, the tire is not: a tire sliding sideways
with a large inclination has a saturated combined force, and taking away the camber
thrust of the zero-slip result (itself near saturation) from it left a horizontal force
of up to 1.61 times the friction limit (80 deg, 0.6 m/s sideways; issue 21). The faded
``(fx, fy)`` is therefore kept inside the friction ellipse ``(Fx/Fx_max)^2 +
(Fy/Fy_max)^2 <= 1`` of the model's own limits (:meth:`.model.TireModel.slip_properties`),
or inside the ellipse through the model's own result where that lies outside (a
sliding factor above 1): scaled down along its direction, never up. The physical
argument is Coulomb's: removing a rolling effect cannot give the patch more grip than
friction; the moments are left as faded.
"""

from __future__ import annotations

from math import cos, hypot, pi
from typing import Any


def standstill_weight(speed: float, slip_speed_floor: float) -> float:
    """Return w(V) in [0, 1]: 1 at and above ``slip_speed_floor`` [m/s], 0 at rest."""
    if speed >= slip_speed_floor:
        return 1.0
    return 0.5 * (1.0 - cos(pi * speed / slip_speed_floor))


def fade_zero_slip(result: Any, zero_slip: Any, weight: float,
                   limits: tuple[float, float] | None = None) -> Any:
    """
    Return ``result`` with ``(1 - weight)`` of the zero-slip ``fx, fy, mx, mz`` removed.

    ``result`` and ``zero_slip`` are a model's results (NamedTuples with the SAE wrench
    fields) at the wheel's slips and at zero slip, same inclination and load. With
    ``limits`` = ``(Fx_max, Fy_max)`` [N] the faded ``(fx, fy)`` is scaled back into the
    friction ellipse (or the one through ``result``, if larger; module docstring).
    """
    k = 1.0 - weight
    fx, fy = result.fx - k * zero_slip.fx, result.fy - k * zero_slip.fy
    if limits is not None:
        lx, ly = limits
        if lx > 0.0 and ly > 0.0:
            n = hypot(fx / lx, fy / ly)
            bound = max(1.0, hypot(result.fx / lx, result.fy / ly))
            if n > bound:
                fx, fy = fx * (bound / n), fy * (bound / n)
    return result._replace(fx=fx, fy=fy, mx=result.mx - k * zero_slip.mx,
                           mz=result.mz - k * zero_slip.mz)


def friction_limits(model: Any, coefficients: Any, fz: float, road_friction_scale: float,
                    pressure: float | None, speed: float | None,
                    temperature: float | None) -> tuple[float, float] | None:
    """Return the model's ``(Fx_max, Fy_max)`` [N] at this operating point (None: no load)."""
    if not fz > 0.0:
        return None
    p = model.slip_properties(coefficients, fz, road_friction_scale, pressure, speed,
                              temperature)
    return float(p.longitudinal_friction), float(p.lateral_friction)


__all__ = ['fade_zero_slip', 'friction_limits', 'standstill_weight']
