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
#: Rows of scratch the kernel writes its temporaries into.
_WORK_ROWS = 24
#: Scratch blocks kept from call to call: fresh temporaries cost more in page faults (the
#: allocator hands 64 kB blocks back to the system) than in arithmetic. A call takes one
#: and gives it back; list.pop and list.append are atomic, so no two threads share one.
_POOL: list[np.ndarray] = []


def _take_work(size: int) -> np.ndarray:
    try:
        block = _POOL.pop()
    except IndexError:
        return np.empty((_WORK_ROWS, size))
    return block if block.shape[1] >= size else np.empty((_WORK_ROWS, size))


def _evaluate_array(c: Coefficients, kappa: Any, alpha: Any, gamma: Any, fz: Any,
                    road: float, dp: float, du: float, dt: float) -> TireForces:
    arrays = [np.asarray(v, dtype=float) for v in (kappa, alpha, gamma, fz)]
    shape = np.broadcast_shapes(*(a.shape for a in arrays))
    size = math.prod(shape)
    flat = [a.reshape(-1) if a.shape == shape else
            (np.full(1, a.reshape(-1)[0]) if a.size == 1 else
             np.broadcast_to(a, shape).reshape(-1)) for a in arrays]
    good = all(math.isfinite(v) for v in (road, dp, du, dt))
    # one array a float output, the kernel writes its results into them (one block of all
    # 18 would come from mmap at a lower N than the arrays, page faults and all)
    out = [np.zeros(size) if name == 'my' else np.empty(size) for name in FLOAT_FIELDS]
    clamped, above = np.empty(size, dtype=bool), np.empty(size, dtype=bool)
    work = _take_work(min(size, CHUNK))
    with np.errstate(all='ignore'):
        if 0 < size <= CHUNK:  # one chunk: the whole arrays, no slices
            _kernel(c, *flat, size, road, dp, du, dt, good, out, clamped, above,
                    work[:, :size])
        for lo in range(0, size if size > CHUNK else 0, CHUNK):
            hi = min(lo + CHUNK, size)
            part = [a if a.size == 1 else a[lo:hi] for a in flat]
            _kernel(c, *part, hi - lo, road, dp, du, dt, good, [v[lo:hi] for v in out],
                    clamped[lo:hi], above[lo:hi], work[:, :hi - lo])
    if len(_POOL) < 4:
        _POOL.append(work)
    if len(shape) != 1:
        out = [v.reshape(shape) for v in out]
        clamped, above = clamped.reshape(shape), above.reshape(shape)
    return TireForces(*out, clamped, above)  # out holds FLOAT_FIELDS, the fields in order


def _kernel(c: Coefficients, k0: np.ndarray, a0: np.ndarray, g0: np.ndarray,
            f0: np.ndarray, n_pts: int, road: float, dp: float, du: float, dt: float,
            good: bool, dest: list[np.ndarray], clamped: np.ndarray, above: np.ndarray,
            work: np.ndarray) -> None:
    # The equations of point.point on one chunk; the outputs go to the arrays of ``dest``
    # (ROW gives each field's place) and the flags to ``clamped`` and ``above``, the
    # temporaries to the rows of ``work``. Guards are arithmetic rather than
    # np.where (x + (x == 0) is x, or 1 where x is 0); the rare series regimes of f_s and
    # the edge |alpha| = pi/2 are patched on their subsets only.
    k0, a0, g0, f0 = (np.full(n_pts, v[0]) if v.size == 1 else v for v in (k0, a0, g0, f0))
    (ae, s, co, q, kc, slip, xs, ys, xa, ya, big_n, w, r, n, ww, fr, ww2, fs, gad, dm, t1,
     t2, t3, t4) = work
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
        k, g = k0, g0
        np.subtract(a0, c.ply, out=ae)
        np.copyto(fzs, f0)
        clamped[:] = False
        on = finite = None
    else:
        finite = np.isfinite(k0) & np.isfinite(a0) & np.isfinite(g0) & np.isfinite(f0)
        if not good:
            finite[:] = False
        on = finite & (f0 > 0.0)
        k = np.minimum(np.maximum(k0, KAPPA_MIN), 1.0)
        a = a0 - c.ply
        np.minimum(np.maximum(a, -HALF_PI), HALF_PI, out=ae)
        g = np.minimum(np.maximum(g0, -HALF_PI), HALF_PI)
        np.not_equal(k, k0, out=clamped)
        clamped |= (ae != a) | (g != g0) | (f0 > FZ_MAX)
        clamped &= on
        np.minimum(f0, FZ_MAX, out=fzs)
        fzs[~on] = 1.0
    law = laws_array(c, fzs, road, dp, du, dt,
                     (dest[ROW['mu_peak_x']], dest[ROW['mu_peak_y']], t1, t2,
                      dest[ROW['cornering_stiffness']], dest[ROW['longitudinal_stiffness']],
                      dest[ROW['trail']], dest[ROW['overturning_arm']],
                      dest[ROW['camber_stiffness']]), (t3, t4, fr))
    mux, muy, ca, ck = law.mu_px, law.mu_py, law.c_alpha, law.c_kappa
    # sin and cos through tan: numpy has SIMD tan for doubles but calls libm sin and cos
    # one by one (10x the time); |ae| <= pi/2 keeps cos = 1/sqrt(1 + tan^2) >= 0, within
    # 2 ulp of cos and sin (the edge |ae| = pi/2 is patched exactly below)
    np.tan(ae, out=s)
    np.multiply(s, s, out=co)
    co += 1.0
    np.sqrt(co, out=co)
    np.divide(1.0, co, out=co)
    s *= co
    if not clean:
        edge = np.abs(ae) >= HALF_PI
        if edge.any():
            co[edge] = 0.0
            s[edge] = np.sign(ae[edge])
    np.subtract(1.0, k, out=q)
    np.multiply(k, co, out=kc)
    np.multiply(s, s, out=slip)
    slip += np.multiply(kc, kc, out=t3)
    np.sqrt(slip, out=slip)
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
    cks = np.subtract(ca, ck, out=xs)
    cks *= slip
    cks += ck
    np.multiply(ca, s, out=ys)
    np.multiply(ck, kc, out=xa)
    xa /= mux
    np.divide(ys, muy, out=ya)
    np.multiply(xa, xa, out=big_n)
    big_n += np.multiply(ya, ya, out=t1)
    np.sqrt(big_n, out=big_n)
    np.multiply(co, q, out=w)
    w *= fzs
    np.multiply(big_n, big_n, out=r)
    r += np.multiply(w, w, out=t1)
    np.sqrt(r, out=r)
    # The masks below are built only where a reduction says they may hold: a clean chunk
    # has no NaN, so its minimum bounds every element.
    if not clean or r.min() < _UNDERFLOW:
        tiny = r < _UNDERFLOW  # squares may have underflowed: hypot, as the scalar path
        if tiny.any():
            big_n[tiny] = np.hypot(xa[tiny], ya[tiny])
            r[tiny] = np.hypot(big_n[tiny], w[tiny])
    dead = r == 0.0 if not clean or r.min() == 0.0 else None  # no stiffness: no force
    rs = r if dead is None else r + dead
    np.divide(big_n, rs, out=n)  # divisions, not a reciprocal: 1/r overflows for denormal loads
    np.divide(w, rs, out=ww)
    np.divide(fzs, rs, out=fr)
    n2 = np.multiply(n, n, out=dest[ROW['sliding_fraction']])
    np.multiply(ww, ww, out=ww2)
    np.arctan2(big_n, w, out=fs)
    np.multiply(n, ww, out=t1)
    t1 *= np.subtract(ww2, n2, out=t2)
    fs -= t1
    fs *= TWO_OVER_PI
    small = big_n < np.multiply(w, SERIES_SIGMA, out=t1)
    large = w < np.multiply(big_n, SERIES_SIGMA, out=t2)
    if small.any():
        fs[small] = fs_series(big_n[small] / w[small])
    if large.any():
        fs[large] = 1.0 - fs_series(w[large] / big_n[large])
    ww3 = np.multiply(ww2, ww, out=ww)
    np.multiply(ww3, fr, out=gad)
    np.multiply(n2, c.m1, out=dm)
    dm += np.multiply(ww2, c.m0, out=t1)
    if dead is not None:
        dm += dead
    align = np.multiply(law.trail, ys, out=t3)
    align *= ww3
    align *= np.multiply(q, fr, out=t1)
    align /= np.multiply(dm, dm, out=t1)
    # eq 48 direction; where the squares could underflow, rescale the pair to max-norm 1
    # first, as the scalar path does everywhere (it changes nothing elsewhere)
    xs *= kc
    ys_u = ys
    xm, ym = np.multiply(xs, mu_sy, out=t1), np.multiply(ys_u, mu_sx, out=t2)
    den = np.multiply(xm, xm, out=dm)
    den += np.multiply(ym, ym, out=t4)
    np.sqrt(den, out=den)
    if not clean or den.min() < _UNDERFLOW:
        low = den < _UNDERFLOW
        if low.any():
            ys_u = ys.copy()
            m = np.maximum(np.abs(xs[low]), np.abs(ys_u[low]))
            m += m == 0.0
            xs[low] /= m
            ys_u[low] /= m
            den[low] = np.hypot(xs[low] * mu_sy[low], ys_u[low] * mu_sx[low])
        den += den == 0.0
    ks = np.multiply(mu_sx, mu_sy, out=t1)
    ks /= den
    slide = np.multiply(fzs, fs, out=t2)
    slide *= ks
    fx = np.multiply(ck, kc, out=dest[ROW['fx']])
    fx *= gad
    fx *= -FOUR_OVER_PI
    fx -= np.multiply(slide, xs, out=t1)
    fy0 = np.multiply(ca, s, out=dest[ROW['fy0']])
    fy0 *= gad
    fy0 *= -FOUR_OVER_PI
    fy0 -= np.multiply(slide, ys_u, out=t1)
    fy = np.subtract(1.0, fs, out=dest[ROW['fy']])
    fy *= g
    fy *= law.c_gamma
    fy += fy0
    np.multiply(law.arm, fy0, out=dest[ROW['mx']])
    # my: 0, no rolling resistance in the model (the zeros come with its allocation)
    mz = np.multiply(fs, c.ecc, out=dest[ROW['mz']])
    mz *= fy0
    mz += align
    sig = np.divide(big_n, w, out=dest[ROW['sigma']])
    if dead is not None and dead.any():
        sig[dead] = 0.0
    np.greater(fzs, c.load_max, out=above)
    if not clean:
        off, bad = ~on, ~finite
        for v in dest:
            v[off] = 0.0
            v[bad] = np.nan
        above &= on
