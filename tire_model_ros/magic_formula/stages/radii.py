"""
The radii: effective rolling radius and wheel spin, loaded radius, contact patch.

Effective rolling radius Re and spin omega = (1 + kappa) Vx / Re by MFeval's
fixed-point iteration (paper eqs. 1, 5, 7; book 2.5); the MF 5.2 / 6.1 loaded radius
from the quadratic load-deflection law (book A3.3), the MF 6.2 one by MFeval's secant
method on the MF-Tyre/MF-Swift 6.2 vertical force law; the contact patch (paper eqs.
9, 10; MF 5.2: MF-Tyre manual).  Float forms beside array forms; the array
iterations freeze each element at its own stopping point, so the iteration count of
an element does not depend on its neighbours.
"""

from math import atan, cbrt, sqrt, tan
from typing import NamedTuple

import numpy as np

from .common import pick
from .inputs import OMEGA_ENV

MATLAB_EPS = 2.220446049250313e-16   # added to a given omega, as MFeval does
RE_TOL = 1e-9           # MFeval's Re convergence tolerance [m]
RE_ITER = 100
SECANT_ITER = 18        # MFeval's solve_secant: calls 3..20
PFZ_MIN = 1e-3          # least pressure factor 1 + PFZ1 dpi of the vertical stiffness


class Rolling(NamedTuple):
    """The vertical stiffness and the rolling state."""

    p_fz: float         # pressure factor of the vertical stiffness (paper 5) [-]
    cz: float           # vertical stiffness [N/m]
    om: float           # wheel spin [rad/s]
    romega: float       # free radius at the spin (paper 1) [m]
    re: float           # effective rolling radius (paper 7) [m]


_ROLLING = pick('UNLOADED_RADIUS LONGVL FNOMIN VERTICAL_STIFFNESS PFZ1 BREFF DREFF FREFF '
                'Q_RE0 Q_V1')


def rolling(co, om_in: float, ukappa: float, vx: float, uFz: float, dpi: float) -> tuple:
    """Return the stiffness, spin and effective rolling radius (floats)."""
    (R0, LONGVL, FNOMIN, VERTICAL_STIFFNESS, PFZ1, BREFF, DREFF, FREFF, Q_RE0,
     Q_V1) = co.picked[_ROLLING]
    p_fz = 1.0 + PFZ1 * dpi                                        # (paper 5)
    if p_fz < PFZ_MIN:      # envelope: a stiffness that pressure would make <= 0
        p_fz = PFZ_MIN
    cz = VERTICAL_STIFFNESS * p_fz
    fz_r = uFz / FNOMIN
    re_defl = (FNOMIN / cz) * (DREFF * atan(BREFF * fz_r) + FREFF * fz_r)
    c_w = R0 / LONGVL
    if om_in != 0.0:
        om = om_in + MATLAB_EPS
        w = om * c_w
        romega = R0 * (Q_RE0 + Q_V1 * (w * w))
        return p_fz, cz, om, romega, romega - re_defl              # Rolling
    # (paper 1, 7): Re = R0 (Q_RE0 + Q_V1 (omega c_w)^2) - re_defl = A + B omega^2
    wv = ukappa * vx + vx                                          # (1 + kappa) Vx
    A = R0 * Q_RE0 - re_defl
    B = R0 * Q_V1 * c_w * c_w
    re = R0 * 0.965
    re_old = R0
    om = 0.0
    n = 0
    d = re_old - re
    while (d > RE_TOL or d < -RE_TOL) and n < RE_ITER:       # |d| > RE_TOL, no call
        re_old = re
        om = wv / re if re != 0.0 else 0.0
        if om > OMEGA_ENV or om < -OMEGA_ENV:
            om = OMEGA_ENV if om > 0.0 else -OMEGA_ENV
        re = A + B * (om * om)
        d = re_old - re
        n += 1
    w = om * c_w
    return p_fz, cz, om, R0 * (Q_RE0 + Q_V1 * (w * w)), re         # Rolling


_LOADED = pick('mf62 UNLOADED_RADIUS LONGVL FNOMIN Q_V2 Q_FZ2 Q_FCX Q_FCY Q_FCY2 Q_CAM1 '
               'Q_CAM2 Q_CAM3 Q_FYS1 Q_FYS2 Q_FYS3 q_fz1 rtw fz_tol')


def loaded(co, gamma: float, r: tuple, Fx: float, Fy: float, uFz: float, Fz: float,
           Fz_low: float) -> tuple[float, float]:
    """Return (loaded radius Rl, deflection rho) [m] (floats)."""
    (mf62, R0, LONGVL, FNOMIN, Q_V2, Q_FZ2, Q_FCX, Q_FCY, Q_FCY2, Q_CAM1, Q_CAM2, Q_CAM3,
     Q_FYS1, Q_FYS2, Q_FYS3, q_fz1, rtw, fz_tol) = co.picked[_LOADED]
    p_fz, _, om, romega, _ = r
    if not mf62:
        # MF 5.2 / 6.1: Fz = (Q_FZ2 (rho/R0)^2 + Q_FZ1 rho/R0) * corrections (book A3.3)
        w = (Q_FCX * Fx) / FNOMIN
        v = (Q_FCY * Fy) / FNOMIN
        ext = (1.0 + Q_V2 * (R0 / LONGVL) * abs(om) - w * w - v * v) * (
            p_fz) * FNOMIN
        c = -(Fz_low / ext) if ext != 0.0 else 0.0
        disc = q_fz1 * q_fz1 - 4.0 * Q_FZ2 * c
        x = (-q_fz1 + sqrt(disc)) / (2.0 * Q_FZ2) if disc >= 0.0 and Q_FZ2 != 0.0 else 0.0
        rho = x * R0 if x * R0 > 0.0 else 0.0
        Rl = romega - rho if romega - rho > 0.0 else 0.0
        return Rl, (1e-6 if Fz_low == 0.0 else rho)
    # MF 6.2 vertical force law, solved for Rl by MFeval's secant method
    # (start 0.95 R0 and R0, stop at |residual| <= 1e-6 FNOMIN)
    speed_f = Q_V2 * (R0 / LONGVL) * abs(om)
    fx_f = (Q_FCX * Fx) / FNOMIN
    fx_f = fx_f * fx_f
    p_f = p_fz
    cam = abs(gamma)
    tan_g = abs(tan(gamma))
    den = (Q_CAM1 * romega + Q_CAM2 * (romega * romega)) * gamma
    den = den * den
    x0 = R0 * 0.95
    x1 = R0
    y0 = y1 = 0.0
    rho = 0.0
    for i in range(SECANT_ITER + 2):
        rl = x0 if i == 0 else (x1 if i == 1 else x1 - (x1 - x0) / (y1 - y0) * y1)
        q = rl / romega
        sfyg = (Q_FYS1 + Q_FYS2 * q + Q_FYS3 * (q * q)) * gamma
        rho_fr = romega - rl
        if rho_fr < 0.0:
            rho_fr = 0.0
        if den != 0.0:
            num = (Q_CAM1 * rl + Q_CAM2 * (rl * rl)) * gamma
            rho_g = num * num * (rtw / 8.0) * tan_g / den - Q_CAM3 * rho_fr * cam
        else:
            rho_g = 0.0
        rho = rho_fr + rho_g
        if not rho >= 1e-12:
            rho = 1e-12
        rr = rho / R0
        fy_f = rr ** Q_FCY2 * ((Q_FCY * (Fy - sfyg)) / FNOMIN)
        y = ((1.0 + speed_f - fx_f - fy_f * fy_f) * p_f
             * (q_fz1 * rr + Q_FZ2 * (rr * rr)) * FNOMIN - uFz)
        if i == 0:
            y0 = y
            continue
        if i == 1:
            y1 = y
            x = x1
            rho1 = rho
            if y1 == y0:
                break
            continue
        x = rl
        rho1 = rho
        if not abs(y) > fz_tol:
            break
        if abs(y1) < abs(y0):
            x0 = x1
            y0 = y1
        x1 = x
        y1 = y
        if y1 == y0:
            break
    return x, (1e-6 if Fz == 0.0 else rho1)


_PATCH = pick('mf52 UNLOADED_RADIUS RIM_RADIUS BOTTOM_OFFST FNOMIN WIDTH Q_RA1 Q_RA2 Q_RB1 '
              'Q_RB2 q_a1 q_a2')


def contact_patch(co, cz: float, uFz: float) -> tuple[float, float]:
    """Return the contact length 2a and width 2b [m] (floats)."""
    mf52, R0, RIM_RADIUS, BOTTOM_OFFST, FNOMIN, WIDTH, Q_RA1, Q_RA2, Q_RB1, Q_RB2, q_a1, \
        q_a2 = co.picked[_PATCH]
    fz_c = uFz
    if R0 - fz_c / cz - (RIM_RADIUS + BOTTOM_OFFST) < 0.0:        # MFeval bottoming
        fz_c = (R0 - RIM_RADIUS - BOTTOM_OFFST) * cz
        if fz_c < 0.0:
            fz_c = 0.0
    if mf52:
        f = fz_c / FNOMIN
        return 2.0 * (R0 * (q_a2 * f + q_a1 * sqrt(f))), 2.0 * (WIDTH / 2.0)
    f = fz_c / (cz * R0)
    return (2.0 * (R0 * (Q_RA2 * f + Q_RA1 * sqrt(f))),
            2.0 * (WIDTH * (Q_RB2 * f + Q_RB1 * cbrt(f))))


def rolling_array(co, om_in, ukappa, vx, uFz, dpi) -> Rolling:
    """
    Return the stiffness, spin and effective rolling radius, per element.

    Re = R_omega - re_defl with R_omega = R0 (Q_RE0 + Q_V1 (omega R0 / V0)^2) and
    omega = (1 + kappa) Vx / Re (paper eqs. 1 and 7), iterated from Re = 0.965 R0
    until |dRe| <= 1e-9 m (at most 100 steps); a given (non-zero) omega is used as
    is.  Each element stops at its own step, as in the float form.  The step is
    written Re = A + B omega^2 with A = R0 Q_RE0 - re_defl, B = R0 Q_V1 (R0/V0)^2.
    """
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    p_fz = 1.0 + co.PFZ1 * dpi                                  # (paper 5)
    # envelope: a stiffness that pressure would make <= 0 is held at 1e-3 of Cz0
    p_fz = max(p_fz, PFZ_MIN) if isinstance(p_fz, float) else np.maximum(p_fz, PFZ_MIN)
    cz = co.VERTICAL_STIFFNESS * p_fz
    fz_r = uFz / FNOMIN
    re_defl = (FNOMIN / cz) * (co.DREFF * np.arctan(co.BREFF * fz_r) + co.FREFF * fz_r)
    shape = fz_r.shape
    c_w = R0 / co.LONGVL
    if isinstance(om_in, float) and om_in != 0.0:
        om = om_in + MATLAB_EPS
        w = om * c_w
        romega = R0 * (co.Q_RE0 + co.Q_V1 * (w * w))
        return Rolling(p_fz, cz, om, romega, romega - re_defl)
    wv = ukappa * vx + vx                                       # (1 + kappa) Vx
    if isinstance(wv, float):
        wv = np.full(shape, wv)
    A = R0 * co.Q_RE0 - re_defl
    B = R0 * co.Q_V1 * c_w * c_w
    # Plain loop when omega can neither exceed the envelope nor meet Re = 0
    careful = (co.Q_V1 < 0.0 or float(np.max(np.abs(wv))) > 1e7
               or float(np.min(A)) < 0.01)
    re = np.full(shape, R0 * 0.965)
    re_old = np.full(shape, R0)
    om = np.zeros(shape)
    given = None
    if not isinstance(om_in, float):
        given = om_in != 0.0
        if np.count_nonzero(given) == 0:
            given = None
    active = np.ones(shape, dtype=bool) if given is None else ~given
    step = np.empty(shape)
    new_re = np.empty(shape)
    for _ in range(RE_ITER):
        np.subtract(re_old, re, out=step)
        np.abs(step, out=step)
        active &= step > RE_TOL
        n_active = np.count_nonzero(active)
        if n_active == 0:
            break
        everyone = n_active == active.size
        if everyone:
            re_old, re = re, re_old
            np.divide(wv, re_old, out=om)
        else:
            np.copyto(re_old, re, where=active)
            np.divide(wv, re_old, out=new_re)
            np.copyto(om, new_re, where=active)
        if careful:
            om[re_old == 0.0] = 0.0
            np.clip(om, -OMEGA_ENV, OMEGA_ENV, out=om)
        np.multiply(om, om, out=new_re)
        new_re *= B
        new_re += A
        if everyone:
            re, new_re = new_re, re
        else:
            np.copyto(re, new_re, where=active)
    if given is not None:
        om = np.where(given, om_in + MATLAB_EPS, om)
    w = om * c_w
    romega = R0 * (co.Q_RE0 + co.Q_V1 * (w * w))
    if given is not None:
        re = np.where(given, romega - re_defl, re)
    return Rolling(p_fz, cz, om, romega, re)


def loaded_array(co, gamma, r: Rolling, Fx, Fy, uFz, Fz_low, fz_zero):
    """
    Return (Rl, rho, unsure) per element; ``unsure`` None, or (MF 6.2) a mask.

    ``unsure`` marks the elements whose secant did not meet its tolerance or ended
    outside 0 < Rl <= R_omega (degenerate states); ``fz_zero`` (None or a mask) the
    elements of zero load, whose deflection is 1e-6 m.
    """
    if co.mf62:
        Rl, rho, unsure = _loaded_radius_62(co, gamma, r.om, r.romega, r.p_fz, Fx, Fy, uFz)
        if fz_zero is not None:
            rho = np.where(fz_zero, 1e-6, rho)
        return Rl, rho, unsure
    # MF 5.2 / 6.1: Fz = (Q_FZ2 (rho/R0)^2 + Q_FZ1 rho/R0) * corrections (book A3.3)
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    Q_FZ2 = co.Q_FZ2
    q_fz1 = co.q_fz1
    w = (co.Q_FCX * Fx) / FNOMIN
    v = (co.Q_FCY * Fy) / FNOMIN
    ext = (1.0 + co.Q_V2 * (R0 / co.LONGVL) * np.abs(r.om) - w * w - v * v) * (
        r.p_fz * FNOMIN)
    c = -(Fz_low / ext)
    disc = q_fz1 * q_fz1 - 4.0 * Q_FZ2 * c
    if Q_FZ2 != 0.0:
        x = (np.sqrt(disc) - q_fz1) / (2.0 * Q_FZ2)
        x = np.where((disc >= 0.0) & (ext != 0.0), x, 0.0)
    else:
        x = np.zeros(disc.shape)
    rho = x * R0
    if rho.min() < 0.0:
        rho = np.where(rho > 0.0, rho, 0.0)
    Rl = r.romega - rho
    if Rl.min() < 0.0:
        Rl = np.where(Rl > 0.0, Rl, 0.0)
    if fz_zero is not None:
        rho = np.where(Fz_low == 0.0, 1e-6, rho)
    return Rl, rho, None


def _loaded_radius_62(co, gamma, om, romega, p_fz, Fx, Fy, uFz):
    """MF 6.2 loaded radius and deflection by MFeval's secant method, per element."""
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    shape = np.shape(Fx)
    speed_f = co.Q_V2 * (R0 / co.LONGVL) * np.abs(om)
    fx_f = (co.Q_FCX * Fx) / FNOMIN
    fx_f = fx_f * fx_f
    p_f = p_fz
    cam = np.abs(gamma)
    tan_g = np.abs(np.tan(gamma))
    den = (co.Q_CAM1 * romega + co.Q_CAM2 * (romega * romega)) * gamma
    den = den * den
    den_ok = den != 0.0
    den_safe = np.where(den_ok, den, 1.0)
    rtw8 = co.rtw / 8.0

    def residual(rl):
        q = rl / romega
        sfyg = (co.Q_FYS1 + co.Q_FYS2 * q + co.Q_FYS3 * (q * q)) * gamma
        rho_fr = np.maximum(romega - rl, 0.0)
        num = (co.Q_CAM1 * rl + co.Q_CAM2 * (rl * rl)) * gamma
        rho_g = np.where(den_ok, num * num * rtw8 * tan_g / den_safe
                         - co.Q_CAM3 * rho_fr * cam, 0.0)
        rho = rho_fr + rho_g
        rho = np.where(rho >= 1e-12, rho, 1e-12)
        rr = rho / R0
        fy_f = rr ** co.Q_FCY2 * ((co.Q_FCY * (Fy - sfyg)) / FNOMIN)
        y = ((1.0 + speed_f - fx_f - fy_f * fy_f) * p_f
             * (co.q_fz1 * rr + co.Q_FZ2 * (rr * rr)) * FNOMIN - uFz)
        return y, rho

    x0 = np.full(shape, R0 * 0.95)
    x1 = np.full(shape, R0)
    y0, _ = residual(x0)
    y1, rho1 = residual(x1)
    x = x1
    active = y1 != y0
    going = active
    for _ in range(SECANT_ITER):
        if not active.any():
            break
        rl = np.where(active, x1 - (x1 - x0) / np.where(active, y1 - y0, 1.0) * y1, x)
        y, rho = residual(rl)
        x = np.where(active, rl, x)
        rho1 = np.where(active, rho, rho1)
        going = active & (np.abs(y) > co.fz_tol)
        swap = going & (np.abs(y1) < np.abs(y0))
        x0 = np.where(swap, x1, x0)
        y0 = np.where(swap, y1, y0)
        x1 = np.where(going, x, x1)
        y1 = np.where(going, y, y1)
        active = going & (y1 != y0)
    unsure = going | (x <= 0.0) | (x > romega)
    return x, rho1, unsure


def contact_patch_array(co, cz, uFz):
    """Return the contact length 2a and width 2b [m] per element."""
    R0 = co.UNLOADED_RADIUS
    FNOMIN = co.FNOMIN
    fz_c = uFz
    bottom = R0 - uFz / cz - (co.RIM_RADIUS + co.BOTTOM_OFFST) < 0.0   # MFeval bottoming
    if np.count_nonzero(bottom):
        fz_c = np.where(bottom, np.maximum((R0 - co.RIM_RADIUS - co.BOTTOM_OFFST) * cz, 0.0),
                        uFz)
    if co.mf52:
        f = fz_c / FNOMIN
        a_half = R0 * (co.q_a2 * f + co.q_a1 * np.sqrt(f))
        b_half = co.WIDTH / 2.0
    else:
        f = fz_c / (cz * R0)
        a_half = R0 * (co.Q_RA2 * f + co.Q_RA1 * np.sqrt(f))
        b_half = co.WIDTH * (co.Q_RB2 * f + co.Q_RB1 * np.cbrt(f))
    return np.multiply(a_half, 2.0), 2.0 * b_half
