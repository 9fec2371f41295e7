"""
The normal load from the tire's deflection: a unilateral spring and damper.

``Fz = max(0, C_z delta + D_z d(delta)/dt)`` while the tire touches the road (deflection
``delta > 0``, :mod:`.kinematics`), and 0 when it is in the air. C_z and D_z are the
tire's ``geometry.vertical_stiffness`` [N/m] and ``geometry.vertical_damping`` [N s/m]
(:mod:`.common_parameters`).

This is an **extension** of Salaani's paper, which names the vertical stiffness C_z among
the tire's physical parameters but gives no law for the load. The law is the linear
point-contact (Kelvin-Voigt) model of the Magic Formula's simplest vertical model
(Pacejka, *Tire and Vehicle Dynamics*, 3rd ed., ch. 9 and 10: ``Fz = C_z rho + K_z
d(rho)/dt`` with rho the deflection) and of Chrono's TMeasy and Pac02 tires. The clip at
0 is this package's rule: a road can push but not pull, so a damper that would pull the
tire down while it rebounds (``D_z d(delta)/dt < -C_z delta``) gives no load. The load
is continuous at first contact (delta = 0 gives ``max(0, D_z d(delta)/dt)``, which is
D_z times the approach speed; with D_z = 0 it is exactly 0).

A wheel centre closer to the road than half the unloaded radius (deflection beyond
:data:`MAX_DEFLECTION_FRACTION` R0) is not a tire state but a fault: the section height
of a road tire is at most about 0.45 R0 (an 80 series on a 14-inch rim), so the rim would
be on the road, and the spring law (and ``Re = R0 - f delta``, negative for a centre
below the road) mean nothing there. :func:`deflection_fault` names it, and the wheel-state
path refuses such a state; so the effective rolling radius never goes below
``(1 - f / 2) R0 >= R0 / 2``. The limit is this package's rule (an extension).
"""

from __future__ import annotations

import math
from typing import Any

from ..core.errors import ParameterError

#: Deflection beyond which a wheel state is refused, as a fraction of R0 [-].
MAX_DEFLECTION_FRACTION = 0.5


def max_deflection(unloaded_radius: float) -> float:
    """Return the largest deflection [m] a wheel state may have (a fraction of R0 [m])."""
    return MAX_DEFLECTION_FRACTION * unloaded_radius


def deflection_fault(deflection: float, unloaded_radius: float, height: float) -> str | None:
    """
    Return why a deflection [m] is no tire state (the rim on the road), or None.

    ``height`` [m] is the wheel centre's height above the road (negative: below it).
    NaN is no fault here: the state's finiteness is checked before.
    """
    limit = max_deflection(unloaded_radius)
    if not deflection > limit:
        return None
    return (f'wheel centre {height:.4g} m above the road: deflection {deflection:.4g} m is '
            f'beyond {limit:.4g} m (half the unloaded radius {unloaded_radius:.4g} m: the '
            'rim would be on the road); state refused')


def vertical_load(deflection: float, deflection_rate: float, stiffness: float,
                  damping: float) -> float:
    """
    Return ``Fz = max(0, C_z delta + D_z d(delta)/dt)`` for ``delta > 0``, else 0 [N].

    ``deflection`` [m] and ``deflection_rate`` [m/s] (positive compressing) as
    the wheel-state adapter gives them (:mod:`.kinematics`); ``stiffness`` C_z [N/m] and
    ``damping`` D_z [N s/m].
    """
    if not deflection > 0.0:
        return 0.0
    fz = stiffness * deflection + damping * deflection_rate
    return fz if fz > 0.0 else 0.0


def static_deflection(load: float, stiffness: float) -> float:
    """Return the deflection ``Fz / C_z`` [m] at which a steady load ``Fz`` [N] rests."""
    return load / stiffness


def load_law(tire: Any) -> tuple[float, float]:
    """
    Return ``(C_z, D_z)`` of a tire for the load from the deflection.

    ``tire`` is a TireParameters (or a mapping of its checked values by dotted name). A
    stiffness of 0 means "not given" in a tire file and raises
    :class:`~.errors.ParameterError` naming ``tire.geometry.vertical_stiffness``.
    """
    cz = float(tire['geometry.vertical_stiffness'])
    dz = float(tire['geometry.vertical_damping'])
    if not (math.isfinite(cz) and cz > 0.0):
        raise ParameterError('tire.geometry.vertical_stiffness', cz,
                             'must be > 0 for the load from the deflection (0 = not given)')
    if not (math.isfinite(dz) and dz >= 0.0):
        raise ParameterError('tire.geometry.vertical_damping', dz, 'must be >= 0')
    return cz, dz
