"""
The model at one point, in plain floats: the scalar path.

:func:`point` is the whole model (the load laws eq 59-67 and eq 1-2 through their float
form in :mod:`.load_laws`, forces and moments eq 38-57 and 68) for one wheel, written
with ``math`` functions, float arithmetic and tuples only (bound at module level: a
global name is one lookup, ``math.x`` two). Python runs it
as the scalar path of :func:`tire_model_ros.evaluate` and of the
node's per-message computation (no numpy overhead); the same source compiles unchanged
with numba (``benchmarks/numba_candidate.py`` measures that). The numpy array path
(:mod:`.arrays`) is its vectorised twin; a test holds them equal to 1e-12.

Conventions and domain rules: see :mod:`tire_model_ros.salaani`.
"""

from __future__ import annotations

from math import atan2, cos, hypot, inf, isfinite, sin

from .coefficients import Coefficients
from .forces import NAN, TireForces, ZERO
from .functions import FOUR_OVER_PI, fs_series, HALF_PI, SERIES_SIGMA, TWO_OVER_PI
from .load_laws import laws

#: Lower clip of kappa: at -1e6 the theoretical slip kappa/(1 - kappa) is within 1e-6 of
#: its limit -1 (wheel spinning from standstill), so nothing physical is lost.
KAPPA_MIN = -1.0e6
#: Upper clip of the normal load [N].
FZ_MAX = 1.0e9
_new = tuple.__new__


def point(co: Coefficients, kappa: float, alpha: float, gamma: float, fz: float,
          road_friction_scale: float, pressure: float | None, speed: float | None,
          temperature: float | None) -> TireForces:
    """
    Evaluate the model for one wheel state, in SAE axes and SI units.

    ``co`` is the tire's :class:`.coefficients.Coefficients`; ``pressure`` [Pa], ``speed``
    [m/s] and ``temperature`` [K] are the operating point of eq 1-2 (None: the tire's
    reference). Returns :class:`.forces.TireForces`. Conditional expressions stand for
    min()/max() (faster in CPython, and compiled alike by numba).
    """
    # the names of Coefficients._fields but the last, in order (a test holds them so)
    (load_max, fz0, load_floor, mux0, etax1, etax2, muy0, etay1, etay2, dx1, dx2, dx3,
     dy1, dy2, dy3, epsx, epsy, log_form, ca_m, fz_ca, c1, c2, ck_m, fz_ck, n_exp, tz1,
     tz2, m0, m1, ecc, tx1, tx2, tx3, cg1, cg2, ply, p_ref, u_ref, t_ref, mu_du, has_sens,
     s_ca_p, s_ca_u, s_ca_t, s_ck_p, s_ck_u, s_ck_t, s_tz_p, s_tz_u, s_tz_t, s_tx_p,
     s_tx_u, s_tx_t, s_cg_p, s_cg_u, s_cg_t, law_flat, guards) = co.flat
    dp = 0.0 if pressure is None else pressure - p_ref
    du = 0.0 if speed is None else speed - u_ref
    dt = 0.0 if temperature is None else temperature - t_ref
    road = road_friction_scale
    if not (isfinite(kappa) and isfinite(alpha) and isfinite(gamma) and isfinite(fz)
            and isfinite(road) and isfinite(dp) and isfinite(du) and isfinite(dt)):
        return NAN
    if fz <= 0.0:
        return ZERO
    # domain rule
    k = 1.0 if kappa > 1.0 else (KAPPA_MIN if kappa < KAPPA_MIN else kappa)
    a = alpha - ply
    ae = HALF_PI if a > HALF_PI else (-HALF_PI if a < -HALF_PI else a)
    g = HALF_PI if gamma > HALF_PI else (-HALF_PI if gamma < -HALF_PI else gamma)
    clamped = k != kappa or ae != a or g != gamma or fz > FZ_MAX
    if fz > FZ_MAX:
        fz = FZ_MAX
    # load laws, eq 59-67 and eq 1-2
    (mu_peak_x, mu_peak_y, decay_x, decay_y, ca, ck, trail, overturning_arm,
     cg) = laws(law_flat, fz, road, dp, du, dt)
    # slips: sigma = N/w (eq 38 times cos(alpha)(1 - kappa) Fz)
    if ae == HALF_PI or ae == -HALF_PI:
        s, co_a = (1.0 if ae > 0.0 else -1.0), 0.0
    else:
        s, co_a = sin(ae), cos(ae)
    q = 1.0 - k
    kc = k * co_a
    slip = hypot(s, kc)
    if slip > 1.0:
        slip = 1.0
    mu_sliding_x = mu_peak_x * (1.0 - decay_x * slip) * epsx  # eq 61
    mu_sliding_y = mu_peak_y * (1.0 - decay_y * slip) * epsy
    mu_sliding_x = mu_sliding_x if mu_sliding_x > 0.0 else 0.0
    mu_sliding_y = mu_sliding_y if mu_sliding_y > 0.0 else 0.0
    cks = ck + (ca - ck) * slip  # eq 47
    ys = ca * s
    big_n = hypot(ck * kc / mu_peak_x, ys / mu_peak_y)
    w = co_a * q * fz
    r = hypot(big_n, w)
    if r > 0.0:
        n, ww = big_n / r, w / r
        sigma = big_n / w if w > 0.0 else inf
        if big_n < SERIES_SIGMA * w:
            fs = fs_series(sigma)
        elif w < SERIES_SIGMA * big_n:
            fs = 1.0 - fs_series(w / big_n)
        else:  # eq 52, atan form
            fs = TWO_OVER_PI * (atan2(big_n, w) - n * ww * (ww * ww - n * n))
        ww3 = ww * ww * ww
        fr = fz / r
        gad = ww3 * fr  # (f_a/D_a)(1 - kappa) cos(alpha) / Fz, eq 42
        dm = m1 * n * n + m0 * ww * ww
        align = trail * ca * s * ww3 * (q * fr) / (dm * dm)  # eq 56, first term
    else:  # no stiffness at all: the model has no force to give
        n = sigma = fs = gad = align = 0.0
    # eq 48 direction: (mu_sx*u_x, mu_sy*u_y) = (X, Y)*mu_sx*mu_sy/|(X*mu_sy, Y*mu_sx)|,
    # (X, Y) scaled to max-norm 1 first so that no tiny slip can overflow the ratio.
    x_s, y_s = cks * kc, ys
    ax, ay = abs(x_s), abs(y_s)
    m = ax if ax > ay else ay
    if m > 0.0:
        x_s, y_s = x_s / m, y_s / m
    den = hypot(x_s * mu_sliding_y, y_s * mu_sliding_x)
    ks = mu_sliding_x * mu_sliding_y / den if den > 0.0 else 0.0
    fx = -FOUR_OVER_PI * ck * kc * gad - fz * fs * x_s * ks  # eq 53
    fy0 = -FOUR_OVER_PI * ca * s * gad - fz * fs * y_s * ks  # eq 54
    fy = fy0 + cg * g * (1.0 - fs)  # eq 68
    mz = align + fy0 * ecc * fs  # eq 56
    mx = overturning_arm * fy0  # eq 57
    my = 0.0  # no rolling resistance in the model
    sliding_fraction = n * n
    above_load_range = fz > load_max
    # the names of TireForces._fields in order, but ca, ck and cg for the stiffnesses (a
    # test holds them so)
    return _new(TireForces, (fx, fy, fz, mx, my, mz, fy0, sigma, sliding_fraction,
                             mu_peak_x, mu_peak_y, mu_sliding_x, mu_sliding_y, ca, ck, cg,
                             trail, overturning_arm, clamped, above_load_range))
