"""
The model on numpy arrays: the array path of the Salaani model.

:func:`array` evaluates the same equations as the scalar path (:mod:`.point`) on arrays
that broadcast, in chunks of :data:`CHUNK` points so that the temporaries stay in the CPU
cache. A test holds both paths equal to 1e-12.

Conventions and domain rules: see :mod:`tire_model_ros.salaani`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from .coefficients import Coefficients, offsets
from .forces import FLOAT_FIELDS, ROW, TireForces
from .functions import FOUR_OVER_PI, fs_series, HALF_PI, SERIES_SIGMA, TWO_OVER_PI
from .load_laws import laws_array
from .point import FZ_MAX, KAPPA_MIN


def array(co: Coefficients, kappa: Any, alpha: Any, gamma: Any, fz: Any,
          road_friction_scale: float, pressure: float | None, speed: float | None,
          temperature: float | None) -> TireForces:
    """
    Evaluate the model on arrays that broadcast, in SAE axes and SI units.

    The operating point (``pressure`` [Pa], ``speed`` [m/s], ``temperature`` [K]; None:
    the tire's reference) is one value for all points. Returns :class:`.forces.TireForces`
    of arrays of the broadcast shape.
    """
    dp, du, dt = offsets(co, pressure, speed, temperature)
    return _evaluate_array(co, kappa, alpha, gamma, fz, float(road_friction_scale), dp, du,
                           dt)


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
    out = np.empty((len(FLOAT_FIELDS), size))
    clamped, above = np.empty(size, dtype=bool), np.empty(size, dtype=bool)
    with np.errstate(all='ignore'):
        for lo in range(0, size, CHUNK):
            hi = min(lo + CHUNK, size)
            part = [a if a.size == 1 else a[lo:hi] for a in flat]
            clamped[lo:hi], above[lo:hi] = _kernel(c, *part, hi - lo, road, dp, du, dt, good,
                                                   out[:, lo:hi])
    return TireForces(**{name: out[ROW[name]].reshape(shape) for name in FLOAT_FIELDS},
                      clamped=clamped.reshape(shape), above_load_range=above.reshape(shape))


def _kernel(c: Coefficients, k0: np.ndarray, a0: np.ndarray, g0: np.ndarray,
            f0: np.ndarray, n_pts: int, road: float, dp: float, du: float, dt: float,
            good: bool, dest: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    # The equations of point.point on one chunk; the outputs go to the rows of ``dest``
    # (ROW gives each field's row). Guards are arithmetic rather than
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
    fzs = dest[ROW['fz']]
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
    law = laws_array(c, fzs, road, dp, du, dt)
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
    mu_sx = np.multiply(law.decay_x, slip, out=dest[ROW['mu_sliding_x']])
    np.subtract(1.0, mu_sx, out=mu_sx)
    mu_sx *= mux
    mu_sx *= c.epsx
    np.maximum(mu_sx, 0.0, out=mu_sx)
    mu_sy = np.multiply(law.decay_y, slip, out=dest[ROW['mu_sliding_y']])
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
    n2, ww2 = np.multiply(n, n, out=dest[ROW['sliding_fraction']]), ww * ww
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
    fx = np.multiply(ck, kc, out=dest[ROW['fx']])
    fx *= gad
    fx *= -FOUR_OVER_PI
    fx -= slide * xs
    fy0 = np.multiply(ca, s, out=dest[ROW['fy0']])
    fy0 *= gad
    fy0 *= -FOUR_OVER_PI
    fy0 -= slide * ys_u
    fy = np.subtract(1.0, fs, out=dest[ROW['fy']])
    fy *= g
    fy *= law.c_gamma
    fy += fy0
    np.multiply(law.arm, fy0, out=dest[ROW['mx']])
    dest[ROW['my']] = 0.0
    mz = np.multiply(fs, c.ecc, out=dest[ROW['mz']])
    mz *= fy0
    mz += align
    sig = np.divide(big_n, w, out=dest[ROW['sigma']])
    if dead.any():
        sig[dead] = 0.0
    for name, v in (('mu_peak_x', mux), ('mu_peak_y', muy), ('cornering_stiffness', ca),
                    ('longitudinal_stiffness', ck), ('camber_stiffness', law.c_gamma),
                    ('trail', law.trail), ('overturning_arm', law.arm)):
        dest[ROW[name]] = v
    above = fzs > c.load_max
    if not clean:
        dest[:, ~on] = 0.0
        dest[:, ~finite] = np.nan
        above &= on
    return clamped, above
