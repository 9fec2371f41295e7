"""
The moments: overturning Mx, rolling resistance My, aligning Mz.

Mx from the MF-Tyre 6.1 equation manual (= draft paper eq. 49); My from paper eq. A48
(MF 5.2: the MF-Tyre manual) with MFeval's low-load and low-speed rules; Mz from the
pneumatic trail and residual torque (4.E31-4.E47; Dt paper A60, Bt paper A58) under
combined slip (4.E71-4.E78; paper A54-A56), with the turn-slip spin moment where a turn
slip is given.  Float forms beside array forms.
"""

from math import atan, cos, sin, sqrt, tan
from typing import NamedTuple

import numpy as np

from . import common as k
from . import turn_slip
from .combined import CombinedY
from .common import EPSILON, HALF_PI, pick, TWO_OVER_PI
from .inputs import Basic, Operating
from .lateral import Lateral

_MX = pick('UNLOADED_RADIUS FNOMIN FZMIN LVMX LMX QSX1 QSX2 QSX3 QSX4 QSX5 QSX6 QSX7 QSX8 '
           'QSX9 QSX10 QSX11 QSX12 QSX13 QSX14 PPMX1')


def mx(co, gamma: float, Fz: float, dpi: float, Fy: float) -> float:
    """Return the overturning moment Mx [N m] (ISO-W, float)."""
    (R0, FNOMIN, FZMIN, LVMX, LMX, QSX1, QSX2, QSX3, QSX4, QSX5, QSX6, QSX7, QSX8, QSX9,
     QSX10, QSX11, QSX12, QSX13, QSX14, PPMX1) = co.picked[_MX]
    Fz_x = Fz
    if Fz_x < FZMIN:                                               # MFeval low-load rule
        r = Fz_x / FZMIN
        Fz_x = Fz_x * (r * r)
    fy_n = Fy / FNOMIN
    fz_xn = Fz_x / FNOMIN
    q6 = QSX6 * fz_xn
    return (R0 * Fz_x * LMX * (
        QSX1 * LVMX - QSX2 * gamma * (1.0 + PPMX1 * dpi) + QSX3 * fy_n
        + QSX4 * cos(QSX5 * atan(q6 * q6)) * sin(QSX7 * gamma + QSX8 * atan(QSX9 * fy_n))
        + QSX10 * atan(QSX11 * fz_xn) * gamma)
        + R0 * LMX * (Fy * (QSX13 + QSX14 * abs(gamma)) - Fz_x * QSX12 * gamma * abs(gamma)))


_MY = pick('mf52 UNLOADED_RADIUS LONGVL VXLOW NOMPRES FNOMIN FZMIN LMY QSY1 QSY2 QSY3 QSY4 '
           'QSY5 QSY6 QSY7 QSY8')


def my(co, uFz: float, ukappa: float, vx: float, p: float, avx: float, gamma2: float,
       reverse: bool, Fx: float) -> float:
    """Return the rolling resistance moment My [N m] (ISO-W, float)."""
    (mf52, R0, LONGVL, VXLOW, NOMPRES, FNOMIN, FZMIN, LMY, QSY1, QSY2, QSY3, QSY4, QSY5,
     QSY6, QSY7, QSY8) = co.picked[_MY]
    Fz_y = uFz
    if Fz_y < FZMIN:                                               # MFeval low-load rule
        Fz_y = Fz_y * (Fz_y / FZMIN)
    v_n = vx / LONGVL
    v_n2 = v_n * v_n
    if mf52:
        My = -R0 * Fz_y * LMY * (QSY1 + QSY2 * (Fx / FNOMIN) + QSY3 * abs(v_n)
                                 + QSY4 * (v_n2 * v_n2))
    else:
        fz_yn = Fz_y / FNOMIN
        My = (-R0 * FNOMIN * LMY * (QSY1 + QSY2 * (Fx / FNOMIN) + QSY3 * abs(v_n)
                                    + QSY4 * (v_n2 * v_n2) + (QSY5 + QSY6 * fz_yn) * gamma2)
              * ((fz_yn ** QSY7 if fz_yn > 0.0 else 0.0) * (p / NOMPRES) ** QSY8))
    if reverse:
        My = -My
    if vx == 0.0:
        return 0.0
    hi = VXLOW / avx - 1.0                                       # MFeval low-speed My
    lo = -1.0 - VXLOW - hi
    if lo <= ukappa <= hi:
        My = My * sin((HALF_PI * (ukappa + 1.0)) / (hi + 1.0))
    return -My if ukappa < lo else My


_MZ = pick('mf52 limits UNLOADED_RADIUS FNOMIN fz0p LFZO LTR LRES LS LKY LKZC QBZ1 QBZ2 QBZ3 '
           'QBZ4 QBZ5 QBZ9 QBZ10 QCZ1 QDZ1 QDZ2 QDZ3 QDZ4 QDZ6 QDZ7 QDZ8 QDZ9 QDZ10 QDZ11 QEZ1 '
           'QEZ2 QEZ3 QEZ4 QEZ5 QHZ1 QHZ2 QHZ3 QHZ4 PPZ1 PPZ2 SSZ1 SSZ2 SSZ3 SSZ4')


def mz(co, kappa: float, gamma: float, Fz: float, Fz_low: float, phit: float, red,
       dpi: float, dfz: float, dfz2: float, cos_ap: float, LMUY_s: float, sgn_vx: float,
       a_s: float, g_s: float, gamma2: float, muy: float, Kya: float, SHy: float,
       SVy: float, By: float, Cy: float, zeta2: float, Kxk: float, Fx: float, c: tuple,
       Fy0_g0: float, spin) -> tuple[float, float, float, float]:
    """
    Return (Mz, trail t, residual torque Mzr, spin moment) [N m, m] (ISO-W, floats).

    ``kappa`` .. ``zeta2``: the fields of :class:`.inputs.Operating`,
    :class:`.inputs.Basic` and :class:`.lateral.Lateral` of the same names; ``spin`` None
    without turn slip (the spin moment is then 0).
    """
    (mf52, limits, R0, FNOMIN, fz0p, LFZO, LTR, LRES, LS, LKY, LKZC, QBZ1, QBZ2, QBZ3, QBZ4,
     QBZ5, QBZ9, QBZ10, QCZ1, QDZ1, QDZ2, QDZ3, QDZ4, QDZ6, QDZ7, QDZ8, QDZ9, QDZ10, QDZ11,
     QEZ1, QEZ2, QEZ3, QEZ4, QEZ5, QHZ1, QHZ2, QHZ3, QHZ4, PPZ1, PPZ2, SSZ1, SSZ2, SSZ3,
     SSZ4) = co.picked[_MZ]
    Fy, Gyk, _, SVyk_mz = c
    # --- coefficients (4.E31-4.E47; Dt paper A60, Bt paper A58)
    if limits:
        Fz_m = Fz_low if Fz > 0.0 else 0.0
    else:
        Fz_m = Fz
    SHt = QHZ1 + QHZ2 * dfz + (QHZ3 + QHZ4 * dfz) * g_s            # (4.E35)
    Kya_p = Kya + (EPSILON if Kya >= 0.0 else -EPSILON)            # (4.E39)
    alphar = a_s + (SHy + SVy / Kya_p)                         # (4.E37), (4.E38)
    alphat = a_s + SHt                                             # (4.E34)
    Dt = ((QDZ1 + QDZ2 * dfz) * (1.0 - PPZ1 * dpi) * (1.0 + QDZ3 * gamma + QDZ4 * gamma2)
          * Fz_m * (R0 / fz0p) * LTR)                              # (A60)
    Bt = ((QBZ1 + QBZ2 * dfz + QBZ3 * dfz2) * (1.0 + QBZ4 * gamma + QBZ5 * abs(gamma))
          * LKY / LMUY_s)                                          # (A58)
    Ct = QCZ1                                                      # (4.E41)
    Et = (QEZ1 + QEZ2 * dfz + QEZ3 * dfz2) * (
        1.0 + (QEZ4 + QEZ5 * g_s) * TWO_OVER_PI * atan(Bt * Ct * alphat))   # (4.E44)
    if limits and Et > 1.0:
        Et = 1.0
    Br = QBZ9 * LKY / LMUY_s + QBZ10 * By * Cy                 # (4.E45)
    if spin is not None:   # (4.E47) with zeta0 = 0 and zeta2; zeta8 - 1 = Drp, below
        Dr = (Fz_m * R0 * (QDZ6 + QDZ7 * dfz) * LRES * zeta2 * LMUY_s * sgn_vx
              * cos(a_s))
        zeta5, zeta6 = turn_slip.zeta5_zeta6(co, spin.phi)         # (4.91), (4.102)
        Dt = Dt * zeta5
        Br = Br * zeta6
    else:
        Dr = ((Fz_m * R0 * ((QDZ6 + QDZ7 * dfz) * LRES
                            + ((QDZ8 + QDZ9 * dfz) * (1.0 + PPZ2 * dpi)
                               + (QDZ10 + QDZ11 * dfz) * abs(g_s)) * g_s * LKZC)
               * LMUY_s * sgn_vx * cos(a_s) + 1.0) - 1.0)          # (4.E47), zeta8 = 1
    # --- combined slip (4.E71-4.E78; paper A54-A56)
    kk = Kxk / Kya_p
    kk = kk * kk * (kappa * kappa)
    ta = tan(alphar)
    alphar_eq = atan(sqrt(ta * ta + kk))                           # (A54)
    if alphar <= 0.0:
        alphar_eq = -alphar_eq if alphar < 0.0 else 0.0 * alphar_eq
    ta = tan(alphat)
    alphat_eq = atan(sqrt(ta * ta + kk))                           # (A55)
    if alphat <= 0.0:
        alphat_eq = -alphat_eq if alphat < 0.0 else 0.0 * alphat_eq
    s = R0 * (SSZ1 + SSZ2 * (Fy / FNOMIN) + (SSZ3 + SSZ4 * dfz) * gamma) * LS   # (A56)
    u = Br * alphar_eq
    if spin is not None:   # spin moment (4.94-4.99, 4.103), Cr = zeta7
        Drp, zeta7 = turn_slip.spin_moment(co, muy, Fz_m, dfz, gamma, spin.eps_g, phit,
                                           Gyk)
        Dr = (Dr + (1.0 + Drp)) - 1.0                              # (4.E47), zeta8
        zeta7 = cos(zeta7 * atan(u))
        Mzr = Dr * zeta7                                           # (4.E75), Cr = zeta7
        Drp = Drp * zeta7                                          # its spin moment
    else:
        Mzr = Dr / sqrt(1.0 + u * u)                               # (4.E75), Cr = 1
        Drp = 0.0
    u = Bt * alphat_eq
    t = Dt * cos(Ct * atan(u - Et * (u - atan(u)))) * cos_ap       # (4.E73)
    t = t * LFZO                                                   # MFeval (TNO dteval)
    if red is not None:
        t = t * red
        Mzr = Mzr * red
        Drp = Drp * red
    if mf52:
        Mz = -t * (Fy - SVyk_mz) + Mzr + s * Fx                # MF-Tyre 5.2 manual
    else:
        Mz = -t * (Gyk * Fy0_g0) + Mzr + s * Fx                  # (4.E71), (4.E72), (4.E74)
    return Mz, t, Mzr, Drp


def mx_array(co, gamma, Fz, dpi, Fy):
    """Return Mx per element (see :func:`mx`)."""
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    FZMIN = co.FZMIN
    Fz_x = Fz
    if FZMIN > 0.0 and Fz.min() < FZMIN:                        # MFeval low-load rule
        r = Fz / FZMIN
        Fz_x = np.where(Fz < FZMIN, Fz * (r * r), Fz)
    fy_n = Fy / FNOMIN
    fz_xn = Fz_x / FNOMIN
    abs_g = np.abs(gamma)
    mx_in = co.QSX1 * co.LVMX - (co.QSX2 * (1.0 + co.PPMX1 * dpi)) * gamma + co.QSX3 * fy_n
    if co.QSX4 != 0.0:
        q6 = co.QSX6 * fz_xn
        mx_in = mx_in + (co.QSX4 * k.cos(co.QSX5 * np.arctan(q6 * q6))
                         * k.sin(co.QSX7 * gamma + co.QSX8 * np.arctan(co.QSX9 * fy_n)))
    if co.QSX10 != 0.0:
        mx_in = mx_in + co.QSX10 * np.arctan(co.QSX11 * fz_xn) * gamma
    Mx = (R0 * co.LMX) * Fz_x * mx_in
    if co.QSX12 != 0.0 or co.QSX13 != 0.0 or co.QSX14 != 0.0:
        Mx = Mx + (R0 * co.LMX) * (Fy * (co.QSX13 + co.QSX14 * abs_g)
                                   - Fz_x * co.QSX12 * gamma * abs_g)
    return Mx


def my_array(co, uFz, ukappa, vx, p, avx, gamma2, reverse, Fx):
    """Return My per element (see :func:`my`)."""
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    FZMIN = co.FZMIN
    VXLOW = co.VXLOW
    QSY2 = co.QSY2
    Fz_y = uFz
    if FZMIN > 0.0 and uFz.min() < FZMIN:                       # MFeval low-load rule
        Fz_y = np.where(uFz < FZMIN, uFz * (uFz / FZMIN), uFz)
    v_n = vx / co.LONGVL
    v_n2 = v_n * v_n
    my_v = co.QSY1 + co.QSY3 * abs(v_n) + co.QSY4 * (v_n2 * v_n2)
    my_in = my_v + QSY2 * (Fx / FNOMIN) if QSY2 != 0.0 else my_v
    if co.mf52:
        My = (-R0 * co.LMY) * Fz_y * my_in
    else:
        fz_yn = Fz_y / FNOMIN
        if co.QSY5 != 0.0 or co.QSY6 != 0.0:
            my_in = my_in + (co.QSY5 + co.QSY6 * fz_yn) * gamma2
        My = my_in * ((-R0 * FNOMIN * co.LMY) * (p / co.NOMPRES) ** co.QSY8)
        if co.QSY7 != 0.0:
            My = My * fz_yn ** co.QSY7
    if k.any_true(reverse):
        My = k.where(reverse, -My, My)
    standstill = vx == 0.0
    if not k.any_true(standstill):                              # MFeval low-speed My
        hi = VXLOW / avx - 1.0
        lo = -1.0 - VXLOW - hi
        band = (ukappa >= lo) & (ukappa <= hi)
        if bool(band.any()):
            My = My * np.where(band, np.sin((HALF_PI * (ukappa + 1.0)) / (hi + 1.0)), 1.0)
        flip = ukappa < lo
        if bool(flip.any()):
            My = np.where(flip, -My, My)
        return My
    if isinstance(standstill, bool):
        return 0.0
    hi = VXLOW / np.where(standstill, 1.0, avx) - 1.0
    lo = -1.0 - VXLOW - hi
    band = (ukappa >= lo) & (ukappa <= hi)
    My = My * np.where(band, np.sin((HALF_PI * (ukappa + 1.0)) / (hi + 1.0)), 1.0)
    My = np.where(ukappa < lo, -My, My)
    return np.where(standstill, 0.0, My)


class MzCoefficients(NamedTuple):
    """The aligning-moment coefficients (4.E31-4.E47) of the array path."""

    Fz_m: object        # the aligning moment's load [N]
    Kya_p: object       # (4.E39)
    alphar: object      # (4.E37), (4.E38)
    alphat: object      # (4.E34)
    Dt: object          # (A60)
    Bt: object          # (A58)
    Et: object          # (4.E44)
    Dr: object          # (4.E47)
    Br: object          # (4.E45)


def mz_coefficients_array(co, x: Operating, b: Basic, y: Lateral, spin,
                          fz_zero) -> MzCoefficients:
    """Return the aligning-moment coefficients per element (see :func:`mz`)."""
    R0 = co.UNLOADED_RADIUS
    dfz = b.dfz
    g_s = b.g_s
    gamma = x.gamma
    LMUY_s = b.LMUY_s
    Fz_m = x.Fz
    if co.limits:
        Fz_m = np.where(fz_zero, 0.0, x.Fz_low) if fz_zero is not None else x.Fz_low
    SHt = co.QHZ1 + co.QHZ2 * dfz + (co.QHZ3 + co.QHZ4 * dfz) * g_s   # (4.E35)
    Kya_p = k.plus_eps(y.Kya)                                   # (4.E39)
    alphar = b.a_s + (y.SHy + y.SVy / Kya_p)                    # (4.E37), (4.E38)
    alphat = b.a_s + SHt                                        # (4.E34)
    Dt = ((co.QDZ1 + co.QDZ2 * dfz) * (1.0 + co.QDZ3 * gamma + co.QDZ4 * b.gamma2) * Fz_m
          * ((1.0 - co.PPZ1 * b.dpi) * (R0 / co.fz0p) * co.LTR))   # (A60)
    if spin is not None:
        Dt = Dt * k.inv_hypot1(co.QDTP1 * R0 * spin.phi)        # (4.91), zeta5
    Bt = ((co.QBZ1 + co.QBZ2 * dfz + co.QBZ3 * b.dfz2)
          * (1.0 + co.QBZ4 * gamma + co.QBZ5 * np.abs(gamma)) * (co.LKY / LMUY_s))   # (A58)
    Et = np.arctan(Bt * co.QCZ1 * alphat)
    Et *= (co.QEZ4 + co.QEZ5 * g_s) * TWO_OVER_PI
    Et += 1.0
    Et *= co.QEZ1 + co.QEZ2 * dfz + co.QEZ3 * b.dfz2            # (4.E44)
    if co.limits:
        Et = np.minimum(Et, 1.0)
    Dr = ((Fz_m * ((co.QDZ6 + co.QDZ7 * dfz) * co.LRES
                   + ((co.QDZ8 + co.QDZ9 * dfz) * (1.0 + co.PPZ2 * b.dpi)
                      + (co.QDZ10 + co.QDZ11 * dfz) * np.abs(g_s)) * g_s * co.LKZC)
           * (R0 * LMUY_s * b.sgn_vx) * k.cos(b.a_s) + 1.0) - 1.0)   # (4.E47), zeta8 = 1
    Br = co.QBZ9 * co.LKY / LMUY_s + co.QBZ10 * y.By * y.Cy     # (4.E45)
    if spin is not None:   # (4.E47) with zeta0 = 0, zeta2 (Drp added in mz_array); zeta6
        Dr = np.where(x.ts, Fz_m * R0 * (co.QDZ6 + co.QDZ7 * dfz) * co.LRES * y.zeta2 * LMUY_s
                      * b.sgn_vx * k.cos(b.a_s), Dr)
        Br = Br * k.inv_hypot1(co.QBRP1 * R0 * spin.phi)        # (4.102)
    return MzCoefficients(Fz_m, Kya_p, alphar, alphat, Dt, Bt, Et, Dr, Br)


def _equivalent_slip(angle, kk):
    """Return atan(sqrt(tan(angle)^2 + kk)) sign(angle) (paper A54, A55)."""
    ta = np.tan(angle)
    ta *= ta
    ta += kk
    np.sqrt(ta, out=ta)
    eq = np.arctan(ta, out=ta)
    eq *= np.sign(angle)
    return eq


def mz_array(co, x: Operating, b: Basic, y: Lateral, m: MzCoefficients, Kxk, Fx,
             c: CombinedY, Fy0_g0, spin, out):
    """
    Return (Mz, Mzr, spin moment) per element; the trail t is written to ``out``.

    The spin moment is None without turn slip (see :func:`mz`).
    """
    kk = Kxk / m.Kya_p
    kk *= kk
    kk *= x.kappa * x.kappa
    alphar_eq = _equivalent_slip(m.alphar, kk)                  # (A54)
    alphat_eq = _equivalent_slip(m.alphat, kk)                  # (A55)
    u = m.Br * alphar_eq
    turning = None
    if spin is not None:   # spin moment Drp and Cr = zeta7 (4.94-4.99, 4.103)
        Drp, zeta7 = turn_slip.spin_moment_array(co, y.muy, m.Fz_m, b.dfz, x.gamma,
                                                 spin.eps_g, x.phit, c.Gyk)
        zeta7 = k.cos(zeta7 * np.arctan(u))
        Mzr_t = ((m.Dr + (1.0 + Drp)) - 1.0) * zeta7            # (4.E47), (4.E75)
        turning = np.where(x.ts, Drp * zeta7, 0.0)              # the spin moment's share
    u *= u
    u += 1.0
    np.sqrt(u, out=u)
    Mzr = np.divide(m.Dr, u, out=u)                             # (4.E75), Cr = 1
    if spin is not None:
        Mzr = np.where(x.ts, Mzr_t, Mzr)
    t = np.multiply(k.mf_shape(m.Bt, m.Et, co.QCZ1, alphat_eq, k.cos_of_double), m.Dt,
                    out=out)                                    # (4.E73)
    t *= b.cos_ap
    t *= co.LFZO                                                # MFeval (TNO dteval)
    if x.red is not None:
        t *= x.red
        Mzr = Mzr * x.red
        if spin is not None:
            turning = turning * x.red
    if co.mf52:
        Mz = -t * (c.Fy - c.SVyk_mz) if c.SVyk is not None else -t * c.Fy   # MF-Tyre 5.2
    else:
        Mz = -t * (c.Gyk * Fy0_g0)                              # (4.E71), (4.E72), (4.E74)
    Mz += Mzr
    if co.SSZ1 != 0.0 or co.SSZ2 != 0.0 or co.SSZ3 != 0.0 or co.SSZ4 != 0.0:
        s = (co.UNLOADED_RADIUS * (co.SSZ1 + co.SSZ2 * (c.Fy / co.FNOMIN)
                                   + (co.SSZ3 + co.SSZ4 * b.dfz) * x.gamma) * co.LS)   # (A56)
        Mz += s * Fx
    return Mz, Mzr, turning
