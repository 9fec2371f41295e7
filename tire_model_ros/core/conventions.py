"""
Axis conventions: SAE J670 (the paper) and ISO 8855 / ROS REP 103.

REP 103 and ISO 8855 tire axes are x forward, y left, z up: the SAE axes (x forward,
y right, z down) turned 180 degrees about x. For slips and inclination:

========== =============================================== ================================
quantity   ISO 8855 / REP 103 (``iso``)                    SAE J670 (``sae``, the model)
========== =============================================== ================================
kappa      (R*omega - u)/u, positive when driving          (u - R*omega)/u, positive braking
alpha      atan(v_y/v_x), positive moving to the left      atan(v/u), v to the right
gamma      rotation about x, top leaning right positive    same number
========== =============================================== ================================

Outputs: the ISO force is ``(Fx, -Fy, +load)`` (road on tire, z up) and the ISO moment
``(Mx, -My, -Mz)`` of the model's SAE values; in SAE the force is ``(Fx, Fy, -load)``
(the J670 normal force points down the z axis as a negative number) and the moments
are the model's.
"""

from __future__ import annotations

from typing import Any

CONVENTIONS = ('iso', 'sae')
#: The sides of a vehicle a wheel can be on; a tire mirrors between left and right.
SIDES = ('left', 'right', 'center')


def check(convention: str) -> str:
    """Return ``convention`` if known, else raise ValueError naming the choices."""
    if convention not in CONVENTIONS:
        raise ValueError(f'axis convention {convention!r}: must be one of {list(CONVENTIONS)}')
    return convention


def lateral_sign(convention: str) -> float:
    """
    Factor between SAE values and ``convention`` values of kappa, alpha, Fy, My, Mz.

    The same factor converts both ways: -1 for ``iso`` (the axes turned 180 degrees about
    x), 1 for ``sae``. Gamma, Fx and Mx are the same number in both; for the normal force
    see :func:`wrench_from_sae`.
    """
    return -1.0 if check(convention) == 'iso' else 1.0


def slips_to_sae(convention: str, kappa: Any, alpha: Any, gamma: Any) -> tuple[Any, Any, Any]:
    """Slips and inclination given in ``convention``, as the model (SAE) takes them."""
    s = lateral_sign(convention)
    return s * kappa, s * alpha, gamma


def wrench_from_sae(convention: str, fx: Any, fy: Any, load: Any, mx: Any, my: Any,
                    mz: Any) -> tuple[tuple[Any, Any, Any], tuple[Any, Any, Any]]:
    """
    Express the model's SAE forces and moments as (force, torque) in ``convention``.

    ``load`` is the normal load (positive pressing on the road), as the model echoes it.
    """
    s = lateral_sign(convention)
    return (fx, s * fy, -s * load), (mx, s * my, s * mz)


def side_sign(side: str) -> float:
    """Return +1 for a left wheel, -1 for a right one, 0 in the center (ValueError else)."""
    sign = {'left': 1.0, 'right': -1.0, 'center': 0.0}.get(side)
    if sign is None:
        raise ValueError(f'side = {side!r}: must be one of {", ".join(SIDES)}')
    return sign
