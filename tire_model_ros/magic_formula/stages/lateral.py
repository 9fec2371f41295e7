"""
Pure lateral slip (Pacejka 2012, eqs. 4.E19-4.E30; MF 5.2 terms from the MF-Tyre manual).

The float form :func:`fy0` beside the array form :func:`fy0_array`, and Fy0 at zero
inclination for the aligning moment (4.E32, 4.E74; MFeval's ``sub0`` call),
:func:`fy0_g0` beside :func:`fy0_g0_array`.
"""

from math import atan, sin
from typing import NamedTuple

import numpy as np

from . import common as k
from . import turn_slip
from .common import EPSILON, pick
from .inputs import Basic, Operating


class Lateral(NamedTuple):
    """Pure lateral slip and what Fy0 at gamma = 0, Mz and combined slip reuse."""

    Fy0: float          # (4.E19) [N]
    muy: float          # (4.E23), 0 at zero load [-]
    Kya: float          # (4.E25) [N/rad]
    SHy: float          # (4.E27) [rad]
    SVy: float          # (4.E29) [N]
    By: float           # (4.E26)
    Cy: float           # (4.E21)
    zeta2: float        # turn-slip reduction of Fy (1 without turn slip)
    zeta3: float        # turn-slip reduction of K_ya (1 without turn slip)
    SHyp: float         # turn-slip lateral shift (0 without turn slip)
    shy_0: float        # SHy without the camber terms
    svy_0: float        # SVy without the camber terms
    pky_p: float        # 1 + PPY1 dpi
    fz_n: float         # Fz / Fz0'
    pky2_p: float       # 1 + PPY2 dpi
    pey_0: float        # PEY1 + PEY2 dfz
    muy_p: float        # mu_y without the camber factor and LMUY*


_FY0 = pick('mf52 limits LCY LEY LKY LHY LVY LKYC fz0p PCY1 PDY1 PDY2 PDY3 '
            'PEY1 PEY2 PEY3 PEY4 PEY5 PKY1 PKY2 PKY3 PKY4 PKY5 PKY6 PKY7 PHY1 PHY2 PHY3 '
            'PVY1 PVY2 PVY3 PVY4 PPY1 PPY2 PPY3 PPY4 PPY5')


def fy0(co, tan_a: float, Fz: float, red, dpi: float, dfz: float, dpi2: float,
        LMUY_s: float, sgn_vx: float, reverse: bool, a_s: float, g_s: float, g_s2: float,
        spin) -> tuple:
    """
    Return Fy0 and its parts (floats); ``spin`` None without turn slip.

    ``tan_a`` .. ``g_s2``: the fields of :class:`.inputs.Operating` and
    :class:`.inputs.Basic` of the same names.
    """
    (mf52, limits, LCY, LEY, LKY, LHY, LVY, LKYC, fz0p, PCY1, PDY1, PDY2, PDY3, PEY1,
     PEY2, PEY3, PEY4, PEY5, PKY1, PKY2, PKY3, PKY4, PKY5, PKY6, PKY7, PHY1, PHY2, PHY3,
     PVY1, PVY2, PVY3, PVY4, PPY1, PPY2, PPY3, PPY4, PPY5) = co.picked[_FY0]
    Cy = PCY1 * LCY                                                # (4.E21)
    pky_p = 1.0 + PPY1 * dpi
    fz_n = Fz / fz0p
    pky2_p = 1.0 + PPY2 * dpi
    Kya = (PKY1 * fz0p * pky_p * (1.0 - PKY3 * abs(g_s))
           * sin(PKY4 * atan(fz_n / ((PKY2 + PKY5 * g_s2) * pky2_p))) * LKY)   # (4.E25)
    pvy34 = Fz * (PVY3 + PVY4 * dfz)
    SVyg = pvy34 * g_s * LKYC * LMUY_s                             # (4.E28)
    zeta2 = zeta3 = 1.0
    SHyp = 0.0
    if spin is not None:
        zeta2, zeta3 = turn_slip.zeta2_zeta3(co, tan_a, dfz, spin.phi)   # (4.77)-(4.79)
        Kya = Kya * zeta3
        SVyg = SVyg * zeta2
    if mf52:
        Kya0 = PKY1 * fz0p * sin(PKY4 * atan(Fz / (PKY2 * fz0p))) * LKYC
        Kyg0 = (PHY3 * Kya0 + pvy34) * LKYC
    else:
        Kyg0 = Fz * (PKY6 + PKY7 * dfz) * (1.0 + PPY5 * dpi) * LKYC  # (4.E30)
    shy_0 = (PHY1 + PHY2 * dfz) * LHY
    if mf52:
        SHy = shy_0 + PHY3 * g_s * LKYC
    elif spin is not None:
        SHyp = turn_slip.lateral_shift(co, dfz, sgn_vx, spin, zeta3, pky_p, fz_n,
                                       pky2_p, Kyg0)
        zeta4 = 1.0 + SHyp - SVyg / (Kya + (EPSILON if Kya >= 0.0 else -EPSILON))  # (4.84)
        SHy = shy_0 + zeta4 - 1.0                                  # (4.E27), zeta0 = 0
    else:                                                          # (4.E27), zeta = 1
        SHy = (shy_0 + (Kyg0 * g_s - SVyg) / (Kya + (EPSILON if Kya >= 0.0 else -EPSILON))
               + 1.0) - 1.0
    svy_0 = Fz * (PVY1 + PVY2 * dfz) * LVY * LMUY_s
    if spin is not None:
        svy_0 = svy_0 * zeta2
    SVy = svy_0 + SVyg                                             # (4.E29)
    if red is not None:
        SVy = SVy * red
        SHy = SHy * red
    alphay = a_s + SHy                                             # (4.E20)
    muy_p = (PDY1 + PDY2 * dfz) * (1.0 + PPY3 * dpi + PPY4 * dpi2)
    muy = muy_p * (1.0 - PDY3 * g_s2) * LMUY_s                     # (4.E23)
    Dy = muy * Fz                                                  # (4.E22)
    if spin is not None:
        Dy = Dy * zeta2
    pey_0 = PEY1 + PEY2 * dfz
    Ey = (pey_0 * (1.0 + PEY5 * g_s2 - (PEY3 + PEY4 * g_s) * (1.0 if alphay >= 0.0 else -1.0))
          * LEY)                                                   # (4.E24)
    if limits and Ey > 1.0:
        Ey = 1.0
    By = Kya / (Cy * Dy + (EPSILON if Dy >= 0.0 else -EPSILON))    # (4.E26)
    u = By * alphay
    Fy0 = Dy * sin(Cy * atan(u - Ey * (u - atan(u)))) + SVy        # (4.E19)
    if reverse and co.alpha_star:
        Fy0 = -Fy0
    return (Fy0, 0.0 if Fz == 0.0 else muy, Kya, SHy, SVy, By, Cy, zeta2, zeta3,  # Lateral
            SHyp, shy_0, svy_0, pky_p, fz_n, pky2_p, pey_0, muy_p)


_FY0_G0 = pick('limits fz0p LEY LKY PEY3 PKY1 PKY2 PKY4')


def fy0_g0(co, Fz: float, red, LMUY_s: float, reverse: bool, a_s: float, g_s: float,
           y: tuple, spin) -> float:
    """
    Return Fy0 at gamma* = 0, for the MF 6.1 / 6.2 aligning moment (float).

    ``Fz`` .. ``g_s``: the fields of :class:`.inputs.Operating` and :class:`.inputs.Basic`
    of the same names.
    """
    if g_s == 0.0:
        return y[0]                                                # Fy0
    limits, fz0p, LEY, LKY, PEY3, PKY1, PKY2, PKY4 = co.picked[_FY0_G0]
    _, _, _, _, _, _, Cy, zeta2, zeta3, SHyp, shy_0, svy_0, pky_p, fz_n, pky2_p, pey_0, muy_p = y
    Kya_g0 = (PKY1 * fz0p * pky_p * sin(PKY4 * atan(fz_n / (PKY2 * pky2_p))) * LKY)
    if spin is not None:
        Kya_g0 = Kya_g0 * zeta3
        SHy_g0 = shy_0 + (1.0 + SHyp) - 1.0                   # zeta4 at gamma = 0
    else:
        SHy_g0 = (shy_0 + 1.0) - 1.0                             # (4.E27) at gamma* = 0
    SVy_g0 = svy_0
    if red is not None:
        SVy_g0 = SVy_g0 * red
        SHy_g0 = SHy_g0 * red
    alphay_g0 = a_s + SHy_g0
    Dy_g0 = muy_p * LMUY_s * Fz
    if spin is not None:
        Dy_g0 = Dy_g0 * zeta2
    Ey_g0 = pey_0 * (1.0 - PEY3 * (1.0 if alphay_g0 >= 0.0 else -1.0)) * LEY
    if limits and Ey_g0 > 1.0:
        Ey_g0 = 1.0
    By_g0 = Kya_g0 / (Cy * Dy_g0 + (EPSILON if Dy_g0 >= 0.0 else -EPSILON))
    u = By_g0 * alphay_g0
    Fy0_g0 = Dy_g0 * sin(Cy * atan(u - Ey_g0 * (u - atan(u)))) + SVy_g0
    return -Fy0_g0 if reverse and co.alpha_star else Fy0_g0


def fy0_array(co, x: Operating, b: Basic, spin, fz_zero) -> Lateral:
    """Return Fy0 and its parts per element (see :func:`fy0`)."""
    dfz = b.dfz
    dpi = b.dpi
    g_s = b.g_s
    g_s2 = b.g_s2
    Fz = x.Fz
    fz0p = co.fz0p
    LKYC = co.LKYC
    Cy = co.PCY1 * co.LCY                                       # (4.E21)
    pky_p = 1.0 + co.PPY1 * dpi
    fz_n = Fz / fz0p
    pky2_p = 1.0 + co.PPY2 * dpi
    ky_sin = np.arctan(fz_n / ((co.PKY2 + co.PKY5 * g_s2) * pky2_p))
    ky_sin *= 0.5 * co.PKY4
    k.sin_of_double(ky_sin)
    Kya = (co.PKY1 * fz0p * pky_p * co.LKY) * (1.0 - co.PKY3 * np.abs(g_s)) * ky_sin  # (4.E25)
    pvy34 = Fz * (co.PVY3 + co.PVY4 * dfz)
    SVyg = pvy34 * g_s * (LKYC * b.LMUY_s)                      # (4.E28)
    zeta2 = zeta3 = 1.0
    SHyp = 0.0
    if spin is not None:
        zeta2, zeta3 = turn_slip.zeta2_zeta3_array(co, x.tan_a, dfz, spin.phi)
        Kya = Kya * zeta3
        SVyg = SVyg * zeta2
    if co.mf52:
        Kya0 = co.PKY1 * fz0p * k.sin(co.PKY4 * np.arctan(Fz / (co.PKY2 * fz0p))) * LKYC
        Kyg0 = (co.PHY3 * Kya0 + pvy34) * LKYC
    else:
        Kyg0 = Fz * (co.PKY6 + co.PKY7 * dfz) * ((1.0 + co.PPY5 * dpi) * LKYC)   # (4.E30)
    shy_0 = (co.PHY1 + co.PHY2 * dfz) * co.LHY
    if co.mf52:
        SHy = shy_0 + (co.PHY3 * LKYC) * g_s
    else:                                                       # (4.E27), zeta = 1
        SHy = (shy_0 + (Kyg0 * g_s - SVyg) / k.plus_eps(Kya) + 1.0) - 1.0
    if spin is not None and not co.mf52:
        SHyp = turn_slip.lateral_shift_array(co, b, spin, zeta3, pky_p, fz_n, pky2_p, Kyg0)
        zeta4 = 1.0 + SHyp - SVyg / k.plus_eps(Kya)             # (4.84)
        SHy = np.where(x.ts, shy_0 + zeta4 - 1.0, SHy)          # (4.E27), zeta0 = 0
    svy_0 = Fz * (co.PVY1 + co.PVY2 * dfz) * (co.LVY * b.LMUY_s)
    if spin is not None:
        svy_0 = svy_0 * zeta2
    SVy = svy_0 + SVyg                                          # (4.E29)
    if x.red is not None:
        SVy = SVy * x.red
        SHy = SHy * x.red
    alphay = b.a_s + SHy                                        # (4.E20)
    muy_p = (co.PDY1 + co.PDY2 * dfz) * (1.0 + co.PPY3 * dpi + co.PPY4 * b.dpi2)
    muy = muy_p * (1.0 - co.PDY3 * g_s2) * b.LMUY_s             # (4.E23)
    Dy = muy * Fz                                               # (4.E22)
    if spin is not None:
        Dy = Dy * zeta2
    pey_0 = co.PEY1 + co.PEY2 * dfz
    sgn_ay = np.copysign(1.0, alphay)                           # sign(-0) only differs
    Ey = pey_0 * (1.0 + co.PEY5 * g_s2 - (co.PEY3 + co.PEY4 * g_s) * sgn_ay) * co.LEY  # (4.E24)
    if co.limits:
        Ey = np.minimum(Ey, 1.0)
    By = Kya / k.plus_eps(Cy * Dy)                              # (4.E26)
    Fy0 = k.mf_shape(By, Ey, Cy, alphay, k.sin_of_double)       # (4.E19)
    Fy0 *= Dy
    Fy0 += SVy
    if co.alpha_star and k.any_true(b.reverse):
        Fy0 = k.where(b.reverse, -Fy0, Fy0)
    if fz_zero is not None:
        muy = np.where(fz_zero, 0.0, muy)
    return Lateral(Fy0, muy, Kya, SHy, SVy, By, Cy, zeta2, zeta3, SHyp, shy_0, svy_0, pky_p,
                   fz_n, pky2_p, pey_0, muy_p)


def fy0_g0_array(co, x: Operating, b: Basic, y: Lateral, spin):
    """
    Return Fy0 at gamma* = 0 per element (see :func:`fy0_g0`).

    For the elements where gamma* = 0 the expressions reproduce Fy0 bit for bit.
    """
    if co.mf52 or np.count_nonzero(b.g_s) == 0:
        return y.Fy0
    Kya_g0 = np.arctan(y.fz_n / (co.PKY2 * y.pky2_p))
    Kya_g0 *= 0.5 * co.PKY4
    k.sin_of_double(Kya_g0)
    Kya_g0 *= co.PKY1 * co.fz0p * y.pky_p * co.LKY
    SHy_g0 = (y.shy_0 + 1.0) - 1.0                              # (4.E27) at gamma* = 0
    if spin is not None:
        Kya_g0 = Kya_g0 * y.zeta3
        SHy_g0 = np.where(x.ts, y.shy_0 + (1.0 + y.SHyp) - 1.0, SHy_g0)   # zeta4, gamma = 0
    SVy_g0 = y.svy_0
    if x.red is not None:
        SVy_g0 = SVy_g0 * x.red
        SHy_g0 = SHy_g0 * x.red
    alphay_g0 = b.a_s + SHy_g0
    Dy_g0 = y.muy_p * b.LMUY_s * x.Fz
    if spin is not None:
        Dy_g0 = Dy_g0 * y.zeta2
    Ey_g0 = y.pey_0 * (1.0 - co.PEY3 * np.copysign(1.0, alphay_g0)) * co.LEY
    if co.limits:
        Ey_g0 = np.minimum(Ey_g0, 1.0)
    By_g0 = Kya_g0 / k.plus_eps(y.Cy * Dy_g0)
    Fy0_g0 = k.mf_shape(By_g0, Ey_g0, y.Cy, alphay_g0, k.sin_of_double)
    Fy0_g0 *= Dy_g0
    Fy0_g0 += SVy_g0
    if co.alpha_star and k.any_true(b.reverse):
        Fy0_g0 = k.where(b.reverse, -Fy0_g0, Fy0_g0)
    return Fy0_g0
