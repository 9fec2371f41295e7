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

from .load_laws import Coefficients, laws
from .parameters import TireParameters
from .point import (
    FOUR_OVER_PI,
    FZ_MAX,
    HALF_PI,
    KAPPA_MIN,
    SERIES_SIGMA,
    TWO_OVER_PI,
    fs_series,
    point,
)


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


def _fs_pair(big_n: Any, w: Any) -> Any:
    """f_s(N/w) for arrays N, w >= 0 (not both 0): atan form, series at both ends."""
    r = np.hypot(big_n, w)
    r = np.where(r > 0.0, r, 1.0)
    n, ww = big_n / r, w / r
    small = big_n < SERIES_SIGMA * w
    large = w < SERIES_SIGMA * big_n
    sig = np.where(small, big_n / np.where(small, w, 1.0), 0.0)
    inv = np.where(large, w / np.where(large, big_n, 1.0), 0.0)
    closed = TWO_OVER_PI * (np.arctan2(big_n, w) - n * ww * (ww * ww - n * n))
    return np.where(small, fs_series(sig), np.where(large, 1.0 - fs_series(inv), closed))


def adhesion_function(sigma: Any) -> Any:
    """f_a(sigma) = (4/pi) sigma/(sigma^2 + 1)^2 (eq 42); sigma >= 0, inf allowed."""
    sig = np.asarray(sigma, dtype=float)
    with np.errstate(invalid='ignore', divide='ignore', over='ignore'):
        inv = np.where(np.isinf(sig), 0.0, 1.0 / (sig * sig + 1.0))
        out = FOUR_OVER_PI * np.where(np.isinf(sig), 0.0, sig) * inv * inv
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
        return tuple.__new__(TireForces, point(c.point, float(kappa), float(alpha),
                                               float(gamma), float(fz), road, dp, du, dt))
    return _evaluate_array(c, kappa, alpha, gamma, fz, road, dp, du, dt)


_SCALARS = frozenset((float, int))


#: Points evaluated at a time: the temporaries of a chunk stay in the CPU cache, and peak
#: memory is the outputs plus a fixed amount, whatever N.
CHUNK = 8192
#: Below this, sqrt(x*x + y*y) may have lost digits to underflow (squares < 1e-280).
_UNDERFLOW = 1e-140


def _evaluate_array(c: Coefficients, kappa: Any, alpha: Any, gamma: Any, fz: Any,
                    road: float, dp: float, du: float, dt: float) -> TireForces:
    arrays = [np.asarray(v, dtype=float) for v in (kappa, alpha, gamma, fz)]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    size = math.prod(shape)
    flat = [a.reshape(-1) if a.shape == shape else
            (np.full(1, a.reshape(-1)[0]) if a.size == 1 else
             np.broadcast_to(a, shape).reshape(-1)) for a in arrays]
    good = all(math.isfinite(v) for v in (road, dp, du, dt))
    # one block for the float outputs: the kernel writes its results into its rows
    out = np.empty((len(_FLOAT_FIELDS), size))
    clamped, above = np.empty(size, dtype=bool), np.empty(size, dtype=bool)
    with np.errstate(all='ignore'):
        for lo in range(0, size, CHUNK):
            hi = min(lo + CHUNK, size)
            part = [a if a.size == 1 else a[lo:hi] for a in flat]
            clamped[lo:hi], above[lo:hi] = _kernel(c, *part, hi - lo, road, dp, du, dt, good,
                                                   out[:, lo:hi])
    return TireForces(*(o.reshape(shape) for o in out), clamped.reshape(shape),
                      above.reshape(shape))


def _kernel(c: Coefficients, k0: np.ndarray, a0: np.ndarray, g0: np.ndarray,
            f0: np.ndarray, n_pts: int, road: float, dp: float, du: float, dt: float,
            good: bool, dest: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    # The equations of point.point on one chunk; the outputs go to the rows of ``dest``
    # (in TireForces order). Guards are arithmetic rather than
    # np.where (x + (x == 0) is x, or 1 where x is 0); the rare series regimes of f_s and
    # the edge |alpha| = pi/2 are patched on their subsets only.
    k0, a0, g0, f0 = (np.full(n_pts, v[0]) if v.size == 1 else v for v in (k0, a0, g0, f0))
    # Eight reductions tell whether the chunk is clean: min/max are NaN or inf if any
    # element is, and bound every element. A clean chunk (the usual case) skips the
    # clipping, the masks and the |alpha| = pi/2 patch.
    lo_k, hi_k, lo_a, hi_a = k0.min(), k0.max(), a0.min() - c.ply, a0.max() - c.ply
    lo_g, hi_g, lo_f, hi_f = g0.min(), g0.max(), f0.min(), f0.max()
    clean = (good and KAPPA_MIN <= lo_k and hi_k <= 1.0 and -HALF_PI < lo_a
             and hi_a < HALF_PI and -HALF_PI <= lo_g and hi_g <= HALF_PI and 0.0 < lo_f
             and hi_f <= FZ_MAX)
    fzs = dest[2]
    if clean:
        k, ae, g = k0, a0 - c.ply, g0
        np.copyto(fzs, f0)
        clamped = np.zeros(n_pts, dtype=bool)
        on = finite = None
    else:
        finite = np.isfinite(k0) & np.isfinite(a0) & np.isfinite(g0) & np.isfinite(f0)
        if not good:
            finite[:] = False
        on = finite & (f0 > 0.0)
        k = np.minimum(np.maximum(k0, KAPPA_MIN), 1.0)
        a = a0 - c.ply
        ae = np.minimum(np.maximum(a, -HALF_PI), HALF_PI)
        g = np.minimum(np.maximum(g0, -HALF_PI), HALF_PI)
        clamped = (k != k0) | (ae != a) | (g != g0) | (f0 > FZ_MAX)
        clamped &= on
        np.minimum(f0, FZ_MAX, out=fzs)
        fzs[~on] = 1.0
    law = laws(c, fzs, road, dp, du, dt)
    mux, muy, ca, ck = law.mu_px, law.mu_py, law.c_alpha, law.c_kappa
    s = np.sin(ae)
    co = np.cos(ae)
    if not clean:
        edge = np.abs(ae) >= HALF_PI
        if edge.any():
            co[edge] = 0.0
            s[edge] = np.sign(ae[edge])
    q = 1.0 - k
    kc = k * co
    slip = np.sqrt(s * s + kc * kc)
    if not (clean and lo_k >= -1.0):  # |kappa| <= 1 keeps S <= 1 by itself
        np.minimum(slip, 1.0, out=slip)
    mu_sx = np.multiply(law.decay_x, slip, out=dest[11])
    np.subtract(1.0, mu_sx, out=mu_sx)
    mu_sx *= mux
    mu_sx *= c.epsx
    np.maximum(mu_sx, 0.0, out=mu_sx)
    mu_sy = np.multiply(law.decay_y, slip, out=dest[12])
    np.subtract(1.0, mu_sy, out=mu_sy)
    mu_sy *= muy
    mu_sy *= c.epsy
    np.maximum(mu_sy, 0.0, out=mu_sy)
    cks = ca - ck
    cks *= slip
    cks += ck
    ys = ca * s
    xa = ck * kc / mux
    ya = ys / muy
    big_n = np.sqrt(xa * xa + ya * ya)
    w = co * q
    w *= fzs
    r = np.sqrt(big_n * big_n + w * w)
    tiny = r < _UNDERFLOW  # squares may have underflowed: hypot there, as the scalar path
    if tiny.any():
        big_n[tiny] = np.hypot(xa[tiny], ya[tiny])
        r[tiny] = np.hypot(big_n[tiny], w[tiny])
    dead = r == 0.0  # no stiffness at all: no force
    rs = r + dead
    n = big_n / rs  # divisions, not a reciprocal: 1/r overflows for denormal loads
    ww = w / rs
    fr = fzs / rs
    n2, ww2 = np.multiply(n, n, out=dest[8]), ww * ww
    fs = np.arctan2(big_n, w)
    fs -= n * ww * (ww2 - n2)
    fs *= TWO_OVER_PI
    small = big_n < SERIES_SIGMA * w
    large = w < SERIES_SIGMA * big_n
    if small.any():
        fs[small] = fs_series(big_n[small] / w[small])
    if large.any():
        fs[large] = 1.0 - fs_series(w[large] / big_n[large])
    ww3 = ww2 * ww
    gad = ww3 * fr
    dm = c.m1 * n2 + c.m0 * ww2
    dm += dead
    align = law.trail * ys * ww3 * (q * fr) / (dm * dm)
    # eq 48 direction; where the squares could underflow, rescale the pair to max-norm 1
    # first, as the scalar path does everywhere (it changes nothing elsewhere)
    xs = cks * kc
    ys_u = ys.copy()
    xm, ym = xs * mu_sy, ys_u * mu_sx
    den = np.sqrt(xm * xm + ym * ym)
    low = den < _UNDERFLOW
    if low.any():
        m = np.maximum(np.abs(xs[low]), np.abs(ys_u[low]))
        m += m == 0.0
        xs[low] /= m
        ys_u[low] /= m
        den[low] = np.hypot(xs[low] * mu_sy[low], ys_u[low] * mu_sx[low])
    ks = mu_sx * mu_sy / (den + (den == 0.0))
    slide = fzs * fs * ks
    fx = np.multiply(ck, kc, out=dest[0])
    fx *= gad
    fx *= -FOUR_OVER_PI
    fx -= slide * xs
    fy0 = np.multiply(ca, s, out=dest[6])
    fy0 *= gad
    fy0 *= -FOUR_OVER_PI
    fy0 -= slide * ys_u
    fy = np.subtract(1.0, fs, out=dest[1])
    fy *= g
    fy *= law.c_gamma
    fy += fy0
    np.multiply(law.arm, fy0, out=dest[3])
    dest[4] = 0.0
    mz = np.multiply(fs, c.ecc, out=dest[5])
    mz *= fy0
    mz += align
    sig = np.divide(big_n, w, out=dest[7])
    if dead.any():
        sig[dead] = 0.0
    for row, v in ((9, mux), (10, muy), (13, ca), (14, ck), (15, law.c_gamma),
                   (16, law.trail), (17, law.arm)):
        dest[row] = v
    above = fzs > c.load_max
    if not clean:
        dest[:, ~on] = 0.0
        dest[:, ~finite] = np.nan
        above &= on
    return clamped, above
