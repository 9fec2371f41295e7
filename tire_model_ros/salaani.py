"""Salaani's analytical tire forces and moments (eq 38, 42, 52-57, 61, 68), ROS-free.

Axes and signs are the paper's (SAE J670 tire axes: x forward, y right, z down):

* ``kappa = (u - R*omega)/u``: positive when braking, 1 for a locked wheel (eq 3);
* ``alpha = atan(v/u)``: positive when the wheel moves to its right (eq 4) [rad];
* ``gamma``: positive when the wheel top leans to the right (+y) [rad];
* ``fz``: the normal load, positive when the tire is pressed on the road [N].

Outputs ``fx, fy, mx, mz`` are the road's force [N] and moment [N m] on the tire at the
contact point in those axes; ``my`` is 0 (no rolling resistance in the paper) and ``fz``
echoes the normal load. Convert to ISO 8855 / REP 103 with :mod:`.conventions`.

Implementation: with ``c = cos(alpha)``, ``s = sin(alpha)``, ``q = 1 - kappa`` the adhesion
potential rate of eq 38 is ``sigma = N/w`` with
``N = |(C_kappa*kappa*c/mu_px, C_alpha*s/mu_py)|`` and ``w = c*q*Fz``. Eq 42, 52-54 and 56
are written in the normalised pair ``(N, w)/hypot(N, w)``, which is algebraically the
paper's expressions multiplied through by ``w``: zero slip (sigma = 0), the locked wheel
(kappa = 1) and |alpha| = pi/2 (sigma = inf) are then ordinary points, computed exactly,
with no division by zero.

Domain rule for inputs outside the physical range (counted in ``clamped``): kappa is
clipped to ``[KAPPA_MIN, 1]``, the effective slip angle ``alpha - ply_steer`` and gamma to
``[-pi/2, pi/2]``, the load to ``FZ_MAX``. ``fz <= 0`` (wheel off the ground) gives zero in
every field. A non-finite input gives NaN in every float field of that element only.
"""

from __future__ import annotations

import math
from typing import Any, NamedTuple

import numpy as np

from .load_laws import Coefficients, laws, laws_scalar
from .parameters import TireParameters

#: Lower clip of kappa: at -1e6 the theoretical slip kappa/(1 - kappa) is within 1e-6 of
#: its limit -1 (wheel spinning from standstill), so nothing physical is lost.
KAPPA_MIN = -1.0e6
#: Upper clip of the normal load [N].
FZ_MAX = 1.0e9
HALF_PI = 0.5 * math.pi
_4PI = 4.0 / math.pi
_2PI = 2.0 / math.pi
#: Below this sigma, f_s uses its series (the closed form cancels to ~eps/sigma^2 there);
#: above its inverse, the exact symmetry f_s(sigma) = 1 - f_s(1/sigma) and the same series.
_SERIES_SIGMA = 1e-2


class TireForces(NamedTuple):
    """Forces, moments and the physical quantities behind them (floats or arrays).

    Forces in N and moments in N m, SAE axes (see the module docstring).
    """

    fx: Any                      #: longitudinal force, eq 53 [N]
    fy: Any                      #: lateral force Fy0 + Fy_gamma, eq 54 + 68 [N]
    fz: Any                      #: the normal load used [N] (0 off the ground)
    mx: Any                      #: overturning moment, eq 57 [N m]
    my: Any                      #: rolling-resistance moment: 0, not in the model [N m]
    mz: Any                      #: aligning moment, eq 56 [N m]
    fy0: Any                     #: lateral force from slip alone, eq 54 [N]
    sigma: Any                   #: adhesion potential rate, eq 38 [-] (inf when locked)
    sliding_fraction: Any        #: share of the patch that slides, 1 - 1/(sigma^2+1) [-]
    mu_peak_x: Any               #: longitudinal peak friction used [-]
    mu_peak_y: Any               #: lateral peak friction used [-]
    mu_sliding_x: Any            #: longitudinal sliding friction, eq 61 [-]
    mu_sliding_y: Any            #: lateral sliding friction, eq 61 [-]
    cornering_stiffness: Any     #: C_alpha used [N/rad]
    longitudinal_stiffness: Any  #: C_kappa used [N]
    camber_stiffness: Any        #: C_gamma used [N/rad]
    trail: Any                   #: pneumatic trail t_z used [m]
    overturning_arm: Any         #: t_x used [m]
    clamped: Any                 #: True where an input was outside the domain (bool)
    above_load_range: Any        #: True where Fz > load_range max: laws held (bool)


_FLOAT_FIELDS = TireForces._fields[:-2]


def _fs_series(sig: Any) -> Any:
    # f_s = (2/pi) * sum_k (-1)^(k+1) ((2k+1) - 1/(2k+1)) sigma^(2k+1), k >= 1
    x = sig * sig
    return _2PI * sig * x * (8.0 / 3.0 - x * (24.0 / 5.0 - x * (48.0 / 7.0
                                                                - x * (80.0 / 9.0))))


def _fs_pair(big_n: Any, w: Any) -> Any:
    """f_s(N/w) for arrays N, w >= 0 (not both 0): atan form, series at both ends."""
    r = np.hypot(big_n, w)
    r = np.where(r > 0.0, r, 1.0)
    n, ww = big_n / r, w / r
    small = big_n < _SERIES_SIGMA * w
    large = w < _SERIES_SIGMA * big_n
    sig = np.where(small, big_n / np.where(small, w, 1.0), 0.0)
    inv = np.where(large, w / np.where(large, big_n, 1.0), 0.0)
    closed = _2PI * (np.arctan2(big_n, w) - n * ww * (ww * ww - n * n))
    return np.where(small, _fs_series(sig), np.where(large, 1.0 - _fs_series(inv), closed))


def adhesion_function(sigma: Any) -> Any:
    """f_a(sigma) = (4/pi) sigma/(sigma^2 + 1)^2 (eq 42); sigma >= 0, inf allowed."""
    sig = np.asarray(sigma, dtype=float)
    with np.errstate(invalid='ignore', divide='ignore', over='ignore'):
        inv = np.where(np.isinf(sig), 0.0, 1.0 / (sig * sig + 1.0))
        out = _4PI * np.where(np.isinf(sig), 0.0, sig) * inv * inv
    return float(out) if out.ndim == 0 else out


def sliding_function(sigma: Any) -> Any:
    """f_s(sigma) of eq 52 in its stable atan form; sigma >= 0, inf allowed (f_s = 1)."""
    sig = np.asarray(sigma, dtype=float)
    big = np.isinf(sig)
    out = _fs_pair(np.where(big, 1.0, sig), np.where(big, 0.0, 1.0))
    return float(out) if out.ndim == 0 else out


def evaluate(params: TireParameters, kappa: Any, alpha: Any, gamma: Any, fz: Any, *,
             road_friction_scale: float = 1.0, pressure: float | None = None,
             speed: float | None = None, temperature: float | None = None) -> TireForces:
    """Compute forces and moments of the Salaani model in SAE axes, SI units.

    Args:
        params: the tire.
        kappa: longitudinal slip (u - R*omega)/u [-], positive when braking.
        alpha: slip angle atan(v/u) [rad], positive when the wheel moves to its right.
        gamma: inclination [rad], positive with the wheel top leaning right.
        fz: normal load [N], positive pressing the tire on the road.
        road_friction_scale: multiplies both peak frictions (wet road, ice) [-].
        pressure: inflation pressure [Pa] for the eq 1 sensitivities (None: reference).
        speed: forward speed [m/s] for the eq 1-2 sensitivities (None: reference).
        temperature: tire temperature [K] for the eq 1 sensitivities (None: reference).

    The four inputs broadcast like numpy arrays. Python or numpy float scalars take a
    plain-``math`` path and give floats; anything else gives arrays.
    """
    c = params._compiled or params.compiled()
    if pressure is None and speed is None and temperature is None:
        dp = du = dt = 0.0
    else:
        dp, du, dt = c.offsets(pressure, speed, temperature)
    road = float(road_friction_scale)
    if (type(kappa) in _SCALARS and type(alpha) in _SCALARS and type(gamma) in _SCALARS
            and type(fz) in _SCALARS) or (
            isinstance(kappa, (float, int)) and isinstance(alpha, (float, int))
            and isinstance(gamma, (float, int)) and isinstance(fz, (float, int))):
        return _evaluate_scalar(c, float(kappa), float(alpha), float(gamma), float(fz),
                                road, dp, du, dt)
    return _evaluate_array(c, kappa, alpha, gamma, fz, road, dp, du, dt)


_SCALARS = frozenset((float, int))
_ZERO = TireForces(*([0.0] * len(_FLOAT_FIELDS)), False, False)
_NAN = TireForces(*([math.nan] * len(_FLOAT_FIELDS)), False, False)


def _evaluate_scalar(c: Coefficients, kappa: float, alpha: float, gamma: float, fz: float,
                     road: float, dp: float, du: float, dt: float) -> TireForces:
    # The same equations as _evaluate_array, in plain floats. Conditional expressions
    # replace min()/max() and tuple.__new__ the NamedTuple call: this is the per-message
    # path of the node (a test holds it equal to the array path to 1e-12).
    isfinite = math.isfinite
    if not (isfinite(kappa) and isfinite(alpha) and isfinite(gamma) and isfinite(fz)
            and isfinite(road) and isfinite(dp) and isfinite(du) and isfinite(dt)):
        return _NAN
    if fz <= 0.0:
        return _ZERO
    k = 1.0 if kappa > 1.0 else (KAPPA_MIN if kappa < KAPPA_MIN else kappa)
    a = alpha - c.ply
    ae = HALF_PI if a > HALF_PI else (-HALF_PI if a < -HALF_PI else a)
    g = HALF_PI if gamma > HALF_PI else (-HALF_PI if gamma < -HALF_PI else gamma)
    clamped = k != kappa or ae != a or g != gamma or fz > FZ_MAX
    if fz > FZ_MAX:
        fz = FZ_MAX
    mux, muy, decay_x, decay_y, ca, ck, trail, arm, cg = laws_scalar(c, fz, road, dp, du, dt)
    if ae == HALF_PI or ae == -HALF_PI:
        s, co = (1.0 if ae > 0.0 else -1.0), 0.0
    else:
        s, co = math.sin(ae), math.cos(ae)
    q = 1.0 - k
    kc = k * co
    slip = math.hypot(s, kc)
    if slip > 1.0:
        slip = 1.0
    mu_sx = mux * (1.0 - decay_x * slip) * c.epsx
    mu_sy = muy * (1.0 - decay_y * slip) * c.epsy
    mu_sx = mu_sx if mu_sx > 0.0 else 0.0
    mu_sy = mu_sy if mu_sy > 0.0 else 0.0
    cks = ck + (ca - ck) * slip
    big_n = math.hypot(ck * kc / mux, ca * s / muy)
    w = co * q * fz
    r = math.hypot(big_n, w)
    if r > 0.0:
        n, ww = big_n / r, w / r
        sig = big_n / w if w > 0.0 else math.inf
        if big_n < _SERIES_SIGMA * w:
            fs = _fs_series(sig)
        elif w < _SERIES_SIGMA * big_n:
            fs = 1.0 - _fs_series(w / big_n)
        else:
            fs = _2PI * (math.atan2(big_n, w) - n * ww * (ww * ww - n * n))
        ww3 = ww * ww * ww
        gad = ww3 * fz / r
        dm = c.m1 * n * n + c.m0 * ww * ww
        align = trail * ca * s * ww3 * (q * fz / r) / (dm * dm)
    else:  # no stiffness at all: the model has no force to give
        n = sig = fs = gad = align = 0.0
    # eq 48 direction: (mu_sx*u_x, mu_sy*u_y) = (X, Y)*mu_sx*mu_sy/|(X*mu_sy, Y*mu_sx)|,
    # (X, Y) scaled to max-norm 1 first so that no tiny slip can overflow the ratio.
    x_s, y_s = cks * kc, ca * s
    m = abs(x_s) if abs(x_s) > abs(y_s) else abs(y_s)
    if m > 0.0:
        x_s, y_s = x_s / m, y_s / m
    den = math.hypot(x_s * mu_sy, y_s * mu_sx)
    ks = mu_sx * mu_sy / den if den > 0.0 else 0.0
    fx = -_4PI * ck * kc * gad - fz * fs * x_s * ks
    fy0 = -_4PI * ca * s * gad - fz * fs * y_s * ks
    fy = fy0 + cg * g * (1.0 - fs)
    mz = align + fy0 * c.ecc * fs
    return tuple.__new__(TireForces, (
        fx, fy, fz, arm * fy0, 0.0, mz, fy0, sig, n * n, mux, muy, mu_sx, mu_sy, ca, ck, cg,
        trail, arm, clamped, fz > c.load_max))


def _evaluate_array(c: Coefficients, kappa: Any, alpha: Any, gamma: Any, fz: Any,
                    road: float, dp: float, du: float, dt: float) -> TireForces:
    k0, a0, g0, f0 = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                           for v in (kappa, alpha, gamma, fz)))
    with np.errstate(all='ignore'):
        finite = np.isfinite(k0) & np.isfinite(a0) & np.isfinite(g0) & np.isfinite(f0)
        finite &= all(math.isfinite(v) for v in (road, dp, du, dt))
        on = finite & (f0 > 0.0)
        k = np.clip(k0, KAPPA_MIN, 1.0)
        a = a0 - c.ply
        ae = np.clip(a, -HALF_PI, HALF_PI)
        g = np.clip(g0, -HALF_PI, HALF_PI)
        clamped = on & ((k != k0) | (ae != a) | (g != g0) | (f0 > FZ_MAX))
        fzs = np.where(on, np.minimum(f0, FZ_MAX), 1.0)
        law = laws(c, fzs, road, dp, du, dt)
        mux, muy, ca, ck = law.mu_px, law.mu_py, law.c_alpha, law.c_kappa
        edge = np.abs(ae) >= HALF_PI
        s = np.where(edge, np.sign(ae), np.sin(ae))
        co = np.where(edge, 0.0, np.cos(ae))
        q = 1.0 - k
        kc = k * co
        slip = np.minimum(1.0, np.hypot(s, kc))
        mu_sx = np.maximum(0.0, mux * (1.0 - law.decay_x * slip) * c.epsx)
        mu_sy = np.maximum(0.0, muy * (1.0 - law.decay_y * slip) * c.epsy)
        cks = ck + (ca - ck) * slip
        big_n = np.hypot(ck * kc / mux, ca * s / muy)
        w = co * q * fzs
        r = np.hypot(big_n, w)
        live = r > 0.0
        rs = np.where(live, r, 1.0)
        n, ww = big_n / rs, w / rs
        sig = np.where(w > 0.0, big_n / np.where(w > 0.0, w, 1.0),
                       np.where(big_n > 0.0, np.inf, 0.0))
        fs = _fs_pair(big_n, w)
        ww3 = ww * ww * ww
        gad = ww3 * fzs / rs
        dm = np.where(live, c.m1 * n * n + c.m0 * ww * ww, 1.0)
        align = law.trail * ca * s * ww3 * (q * fzs / rs) / (dm * dm)
        x_s, y_s = cks * kc, ca * s
        m = np.maximum(np.abs(x_s), np.abs(y_s))
        m = np.where(m > 0.0, m, 1.0)
        x_s, y_s = x_s / m, y_s / m
        den = np.hypot(x_s * mu_sy, y_s * mu_sx)
        ks = np.where(den > 0.0, mu_sx * mu_sy / np.where(den > 0.0, den, 1.0), 0.0)
        fx = -_4PI * ck * kc * gad - fzs * fs * x_s * ks
        fy0 = -_4PI * ca * s * gad - fzs * fs * y_s * ks
        fy = fy0 + law.c_gamma * g * (1.0 - fs)
        mz = align + fy0 * c.ecc * fs
        values = (fx, fy, fzs, law.arm * fy0, np.zeros_like(fx), mz, fy0, sig, n * n, mux,
                  muy, mu_sx, mu_sy, ca, ck, law.c_gamma, law.trail, law.arm)
        out = [np.where(on, v, np.where(finite, 0.0, np.nan)) for v in values]
    return TireForces(*out, clamped, on & (fzs > c.load_max))
