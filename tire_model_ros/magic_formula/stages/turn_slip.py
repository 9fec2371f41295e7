"""
Turn slip (Pacejka 2012, secs. 4.3.3-4.3.4, as MFeval 4.3.1 computes them).

The spin phi of eq. 4.76 from the turn slip phi_t and the camber spin
(epsilon_gamma, 4.90); the reductions zeta1 of Fx (4.105, 4.106), zeta2, zeta3 of Fy
(4.77-4.79); the lateral shift SHyp (4.80-4.89, zeta0 = 0); zeta5 of the trail
(4.91), zeta6 of the residual torque (4.102); the spin moment Drp from the moment at
vanishing speed Mzp_inf and the parking torque (4.94-4.99) and Cr = zeta7 from Mzp90
(4.103).  Where MFeval divides by zero or takes acos of a ratio > 1 the shift, Drp and
zeta7 are 0 (see :mod:`..scalar`).  Called only where a turn slip is given: without
it every zeta is exactly 1 and nothing here runs.  Float forms beside array forms.
"""

from math import acos, atan, sin, sqrt
from typing import NamedTuple

import numpy as np

from . import common as k
from .common import EPSILON, HALF_PI, new, pick, TWO_OVER_PI
from .inputs import Basic, Operating


class Spin(NamedTuple):
    """The camber-spin factor and the spin (book 4.76, 4.90)."""

    eps_g: float        # epsilon_gamma (4.90) [-]
    phi: float          # spin phi (4.76) [1/m]


_SPIN = pick('VXLOW PECP1 PECP2')


def spin(co, x: tuple, b: tuple, om: float) -> Spin:
    """
    Return epsilon_gamma and phi (book 4.75, 4.76 as MFeval: V_c' = VXLOW sign(Vx) below VXLOW).

    phi = -phit - (1 - epsilon_gamma) omega sin(gamma) / V_c' (floats).
    """
    VXLOW, PECP1, PECP2 = co.picked[_SPIN]
    _, _, gamma, _, _, _, _, _, vx, _, _, om_in, phit, _, _, _, _ = x
    _, dfz, _, _, avx, vcy, _, _, _, _, _, _, _, _, _ = b
    eps_g = PECP1 * (1.0 + PECP2 * dfz)                            # (4.90)
    vc_p = sqrt(vx * vx + vcy * vcy)
    if avx < VXLOW:
        vc_p = -VXLOW if vx < 0.0 else VXLOW
    om_t = om_in if om_in != 0.0 else om
    phi = -phit - ((1.0 - eps_g) * om_t * sin(gamma) / vc_p if vc_p != 0.0 else 0.0)
    return new(Spin, (eps_g, phi))


_ZETA1 = pick('UNLOADED_RADIUS PDXP1 PDXP2 PDXP3')


def zeta1(co, kappa: float, dfz: float, phi: float) -> float:
    """Return the reduction zeta1 of Fx (4.105, 4.106; cos(atan) as 1/sqrt(1 + x^2))."""
    R0, PDXP1, PDXP2, PDXP3 = co.picked[_ZETA1]
    Bxp = PDXP1 * (1.0 + PDXP2 * dfz) / sqrt(1.0 + (PDXP3 * kappa) ** 2)     # (4.106)
    return 1.0 / sqrt(1.0 + (Bxp * R0 * phi) ** 2)                 # (4.105)


_ZETA23 = pick('UNLOADED_RADIUS PKYP1 PDYP1 PDYP2 PDYP3 PDYP4')


def zeta2_zeta3(co, tan_a: float, dfz: float, phi: float) -> tuple[float, float]:
    """Return the reductions (zeta2, zeta3) of Fy (4.77-4.79)."""
    R0, PKYP1, PDYP1, PDYP2, PDYP3, PDYP4 = co.picked[_ZETA23]
    zeta3 = 1.0 / sqrt(1.0 + (PKYP1 * R0 * R0 * phi * phi) ** 2)   # (4.79), cos(atan)
    Byp = PDYP1 * (1.0 + PDYP2 * dfz) / sqrt(1.0 + (PDYP3 * tan_a) ** 2)    # (4.78)
    rphi = R0 * abs(phi)
    return 1.0 / sqrt(1.0 + (Byp * (rphi + PDYP4 * sqrt(rphi))) ** 2), zeta3   # (4.77)


_SHIFT = pick('limits UNLOADED_RADIUS PKY1 PKY2 PKY4 LKY fz0p PHYP1 PHYP2 PHYP3 PHYP4')


def lateral_shift(co, dfz: float, sgn_vx: float, s: Spin, zeta3: float, pky_p: float,
                  fz_n: float, pky2_p: float, Kyg0: float) -> float:
    """
    Return the lateral shift SHyp of the spin (4.80-4.89).

    Kya0 at gamma = 0, K_yRp0 = Kyg0 / (1 - epsilon_gamma); MFeval's NaN (a zero DHyp,
    e.g. at Vx = 0) is 0 here.
    """
    limits, R0, PKY1, PKY2, PKY4, LKY, fz0p, PHYP1, PHYP2, PHYP3, PHYP4 = co.picked[_SHIFT]
    Kya0_t = PKY1 * fz0p * pky_p * sin(PKY4 * atan(fz_n / (PKY2 * pky2_p))) * zeta3 * LKY
    Kyao_p = Kya0_t + (EPSILON if Kya0_t >= 0.0 else -EPSILON)
    DHyp = (PHYP2 + PHYP3 * dfz) * sgn_vx                        # (4.86)
    den_t = PHYP1 * DHyp * Kyao_p * (1.0 - s.eps_g)
    if den_t == 0.0:
        return 0.0                                                 # MFeval: NaN
    u = Kyg0 / den_t * R0 * s.phi                                  # (4.88), (4.89)
    e_hyp = PHYP4 if not (limits and PHYP4 > 1.0) else 1.0         # (4.87)
    return DHyp * sin(PHYP1 * atan(u - e_hyp * (u - atan(u)))) * sgn_vx   # (4.80)


_TRAIL = pick('UNLOADED_RADIUS QDTP1 QBRP1')


def zeta5_zeta6(co, phi: float) -> tuple[float, float]:
    """Return the reductions zeta5 of the trail (4.91) and zeta6 of Br (4.102)."""
    R0, QDTP1, QBRP1 = co.picked[_TRAIL]
    return (1.0 / sqrt(1.0 + (QDTP1 * R0 * phi) ** 2),
            1.0 / sqrt(1.0 + (QBRP1 * R0 * phi) ** 2))


_MOMENT = pick('UNLOADED_RADIUS fz0p QDZ8 QDZ9 QDZ10 QDZ11 LKZC QCRP1 QCRP2 QDRP1 LMP')


def spin_moment(co, muy: float, Fz_m: float, dfz: float, gamma: float, eps_g: float,
                phit: float, Gyk: float) -> tuple[float, float]:
    """
    Return (Drp, the acos argument's zeta7 angle factor) of the spin moment.

    Drp and zeta7 as MFeval's equation-manual forms (4.94-4.99, 4.103): Mzp_inf (4.95),
    its K_zgr0; zeta7 is returned before its cos(. atan(Br alphar_eq)).
    """
    R0, fz0p, QDZ8, QDZ9, QDZ10, QDZ11, LKZC, QCRP1, QCRP2, QDRP1, LMP = co.picked[_MOMENT]
    Mzp_inf = QCRP1 * abs(muy) * R0 * Fz_m * sqrt(Fz_m / fz0p) * LMP   # (4.95)
    if Mzp_inf < 0.0:
        Mzp_inf = 1e-6
    DDrp = sin(HALF_PI * QDRP1)                                    # (4.94), CDrp = QDRP1
    Kzgr0 = Fz_m * R0 * (QDZ8 * QDZ9 * dfz + (QDZ10 + QDZ11 * dfz * abs(gamma))) * LKZC
    Drp = 0.0
    if DDrp != 0.0 and eps_g != 1.0 and Mzp_inf != 0.0:
        DDrp = Mzp_inf / DDrp
        BDrp = Kzgr0 / (QDRP1 * DDrp * (1.0 - eps_g))
        Drp = DDrp * sin(QDRP1 * atan(BDrp * R0 * phit))
    Mzp90 = Mzp_inf * TWO_OVER_PI * atan(QCRP2 * R0 * abs(phit)) * Gyk   # (4.103)
    ratio = Mzp90 / abs(Drp) if Drp != 0.0 else 2.0
    return Drp, (TWO_OVER_PI * acos(ratio) if -1.0 <= ratio <= 1.0 else 0.0)


def spin_array(co, x: Operating, b: Basic, om) -> Spin:
    """Return the spin per element; 0 where there is no turn slip (see :func:`spin`)."""
    VXLOW = co.VXLOW
    vx = x.vx
    eps_g = co.PECP1 * (1.0 + co.PECP2 * b.dfz)                 # (4.90)
    vc_p = np.sqrt(vx * vx + b.vcy * b.vcy)
    vc_p = np.where(b.avx < VXLOW, np.where(vx < 0.0, -VXLOW, VXLOW), vc_p)
    om_t = np.where(x.om_in != 0.0, x.om_in, om)
    turn = np.where(vc_p != 0.0, (1.0 - eps_g) * om_t * np.sin(x.gamma)
                    / np.where(vc_p != 0.0, vc_p, 1.0), 0.0)
    return Spin(eps_g, np.where(x.ts, -x.phit - turn, 0.0))


def zeta1_array(co, kappa, dfz, phi):
    """Return zeta1 per element (see :func:`zeta1`)."""
    Bxp = co.PDXP1 * (1.0 + co.PDXP2 * dfz) * k.inv_hypot1(co.PDXP3 * kappa)   # (4.106)
    return k.inv_hypot1(Bxp * co.UNLOADED_RADIUS * phi)         # (4.105), cos(atan)


def zeta2_zeta3_array(co, tan_a, dfz, phi):
    """Return (zeta2, zeta3) per element (see :func:`zeta2_zeta3`)."""
    R0 = co.UNLOADED_RADIUS
    zeta3 = k.inv_hypot1(co.PKYP1 * R0 * R0 * phi * phi)        # (4.79), cos(atan)
    Byp = co.PDYP1 * (1.0 + co.PDYP2 * dfz) * k.inv_hypot1(co.PDYP3 * tan_a)  # (4.78)
    rphi = R0 * np.abs(phi)
    return k.inv_hypot1(Byp * (rphi + co.PDYP4 * np.sqrt(rphi))), zeta3       # (4.77)


def lateral_shift_array(co, b: Basic, s: Spin, zeta3, pky_p, fz_n, pky2_p, Kyg0):
    """Return SHyp per element (see :func:`lateral_shift`)."""
    Kyao_p = k.plus_eps(co.PKY1 * co.fz0p * pky_p
                        * k.sin(co.PKY4 * np.arctan(fz_n / (co.PKY2 * pky2_p)))
                        * zeta3 * co.LKY)
    DHyp = (co.PHYP2 + co.PHYP3 * b.dfz) * b.sgn_vx             # (4.86)
    den_t = co.PHYP1 * DHyp * Kyao_p * (1.0 - s.eps_g)
    ok = den_t != 0.0
    u = Kyg0 / np.where(ok, den_t, 1.0) * co.UNLOADED_RADIUS * s.phi   # (4.88), (4.89)
    e_hyp = min(co.PHYP4, 1.0) if co.limits else co.PHYP4       # (4.87)
    return np.where(ok, DHyp * k.sin(co.PHYP1 * np.arctan(u - e_hyp * (u - np.arctan(u))))
                    * b.sgn_vx, 0.0)                            # (4.80); MFeval: NaN if not ok


def spin_moment_array(co, muy, Fz_m, dfz, gamma, eps_g, phit, Gyk):
    """Return (Drp, zeta7 angle factor) per element (see :func:`spin_moment`)."""
    R0 = co.UNLOADED_RADIUS
    QDRP1 = co.QDRP1
    Mzp_inf = co.QCRP1 * np.abs(muy) * R0 * Fz_m * np.sqrt(Fz_m / co.fz0p) * co.LMP
    Mzp_inf = np.where(Mzp_inf < 0.0, 1e-6, Mzp_inf)            # (4.95)
    Kzgr0 = Fz_m * R0 * (co.QDZ8 * co.QDZ9 * dfz
                         + (co.QDZ10 + co.QDZ11 * dfz * np.abs(gamma))) * co.LKZC
    s_dr = sin(HALF_PI * QDRP1)                                 # (4.94)
    ok = (Mzp_inf != 0.0) & (eps_g != 1.0) & (s_dr != 0.0)
    DDrp = Mzp_inf / (s_dr if s_dr != 0.0 else 1.0)
    BDrp = Kzgr0 / np.where(ok, QDRP1 * DDrp * (1.0 - eps_g), 1.0)
    Drp = np.where(ok, DDrp * k.sin(QDRP1 * np.arctan(BDrp * R0 * phit)), 0.0)
    Mzp90 = Mzp_inf * TWO_OVER_PI * np.arctan(co.QCRP2 * R0 * np.abs(phit)) * Gyk  # (4.103)
    ratio = np.where(Drp != 0.0, Mzp90 / np.where(Drp != 0.0, np.abs(Drp), 1.0), 2.0)
    return Drp, np.where(np.abs(ratio) <= 1.0,
                         TWO_OVER_PI * np.arccos(np.clip(ratio, -1.0, 1.0)), 0.0)
