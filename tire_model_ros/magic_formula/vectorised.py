"""
Vectorised Magic Formula evaluation: numpy arrays, broadcast inputs.

Same model, axes and conventions as :mod:`magic_formula.scalar` (see its docstring
for the equations, their sources, the SAE <-> ISO-W conversion and MFeval's rules);
every element gives what :func:`magic_formula.scalar.point` gives for it (a test
holds the two paths equal to 1e-12 relative).  The per-element branches of the
scalar path become masks; the Re and MF 6.2 loaded-radius iterations run until every
element has converged, each element being frozen at its own stopping point, so the
iteration count of an element does not depend on its neighbours.

Performance notes:

* the inputs are broadcast together and evaluated in chunks of :data:`CHUNK`
  elements so that the temporaries stay in the processor cache;
* ``road_friction_scale``, ``pressure``, ``speed`` and ``omega`` are usually the
  same for a whole batch: when one of them is a scalar (or a size-1 array) it stays
  a Python float, and everything that depends only on it costs nothing per element;
* terms whose coefficients are zero in the file are skipped where skipping gives
  bit-identical results (e.g. Gxa0 = 1 when RHX1 = 0);
* intermediate arrays are updated in place where that does not hurt readability.
"""

import math

import numpy as np

from . import scalar as _scalar
from .coefficients import Coefficients, EPSILON
from .results import MagicFormulaForces

#: Largest chunk evaluated at once (tuned for ~2 MB of level-2 cache per core).
CHUNK = 12288

_HALF_PI = math.pi / 2
_TWO_OVER_PI = 2 / math.pi
_N_FIELDS = len(MagicFormulaForces._fields)
_N_FLOAT = _N_FIELDS - 2


def array(co: Coefficients, kappa, alpha, gamma, fz, road_friction_scale=1.0,
          pressure=None, speed=None, temperature=None, *, omega=None, turn_slip=None
          ) -> MagicFormulaForces:
    """
    Evaluate the steady-state Magic Formula on arrays (SAE axes, SI units).

    The inputs are those of :func:`.scalar.point`; each may be a float or an array, and
    they broadcast together (numpy's rules). Pressure elements <= 0 and omega elements
    equal to 0 mean "not given"; ``turn_slip`` elements equal to 0 (or None) mean no turn
    slip, bit for bit the result without it. Returns :class:`.results.MagicFormulaForces` of arrays
    of the broadcast shape (float64; the two flags bool), SAE axes. Never raises: a
    non-finite element gives NaN in every float field of that element only (and False
    flags); inputs that cannot be converted or broadcast give NaN fields of shape ().
    """
    del temperature
    try:
        slips = [np.asarray(v, dtype=np.float64) for v in (kappa, alpha, gamma, fz)]
        params = [np.asarray(default if v is None else v, dtype=np.float64)
                  for v, default in ((road_friction_scale, 1.0), (pressure, co.INFLPRES),
                                     (speed, co.LONGVL), (omega, 0.0), (turn_slip, 0.0))]
        shape = np.broadcast_shapes(*(a.shape for a in slips + params))
    except (TypeError, ValueError, OverflowError):
        return _nan_result(())
    n = math.prod(shape)
    flat = [np.broadcast_to(a, shape).reshape(-1) for a in slips]
    uniform = []
    for a in params:
        if a.size == 1:
            value = float(a.reshape(()))
            if not math.isfinite(value):
                return _nan_result(shape)
            uniform.append(value)
        else:
            uniform.append(np.broadcast_to(a, shape).reshape(-1))
    envelope = _outside_envelope(co, flat, uniform)
    values = np.empty((_N_FLOAT, n))
    flags = np.empty((2, n), dtype=bool)
    n_chunks = max(1, -(-n // CHUNK))
    size = -(-n // n_chunks)                    # equal chunks of at most CHUNK elements
    with np.errstate(all='ignore'):
        for start in range(0, n, size):
            stop = min(start + size, n)
            args = [a[start:stop] for a in flat]
            args += [u if isinstance(u, float) else u[start:stop] for u in uniform]
            try:
                _evaluate(co, envelope, *args, values[:, start:stop], flags[:, start:stop])
            except (ArithmeticError, ValueError):   # pathological coefficient sets
                values[:, start:stop] = np.nan
                flags[:, start:stop] = False
    fields = [values[i].reshape(shape) for i in range(_N_FLOAT)]
    return MagicFormulaForces(*fields, flags[0].reshape(shape), flags[1].reshape(shape))


def _nan_result(shape):
    """Return a result of NaN floats and False flags of the given shape."""
    nan = np.full(shape, np.nan)
    false = np.zeros(shape, dtype=bool)
    return MagicFormulaForces(*([nan] * _N_FLOAT), false, false)


def _outside_envelope(co, flat, uniform):
    """Tell, once per call, whether any input lies outside the numerical envelope."""
    k, a, g, fz = flat
    mu, p, vx, om, phit = uniform
    with np.errstate(invalid='ignore'):
        return (bool(np.any(np.abs(k) > _scalar._KAPPA_ENV))
                or bool(np.any(np.abs(a) > _HALF_PI))
                or bool(np.any(np.abs(g) > _HALF_PI))
                or bool(np.any(fz > _scalar._LOAD_ENV * co.FNOMIN))
                or bool(np.any(np.abs(vx) > _scalar._SPEED_ENV))
                or bool(np.any(p > _scalar._PRES_ENV * co.NOMPRES))
                or bool(np.any((p > 0.0) & (p < _scalar._PRES_MIN_ENV * co.NOMPRES)))
                or bool(np.any(np.abs(om) > _scalar._OMEGA_ENV))
                or bool(np.any(np.abs(phit) > _scalar._PHIT_ENV))
                or bool(np.any((mu < _scalar._MU_MIN) | (mu > _scalar._MU_MAX))))


def _where(cond, a, b):
    """Return np.where(cond, a, b), also for a plain bool condition (uniform inputs)."""
    if isinstance(cond, (bool, np.bool_)):
        return a if cond else b
    return np.where(cond, a, b)


def _any(cond):
    """Return True if a bool or any element of a bool array is True."""
    if isinstance(cond, np.ndarray):
        return np.count_nonzero(cond) > 0
    return bool(cond)


def _clip(x, lo, hi, clamped):
    """
    Clip x (float or array) to [lo, hi]; set ``clamped`` where it was outside.

    Returns x itself when nothing is outside (two reductions, cheaper than a clip).
    """
    if isinstance(x, float):
        if x < lo or x > hi:
            clamped[:] = True
            return lo if x < lo else hi
        return x
    if (lo == -np.inf or x.min() >= lo) and (hi == np.inf or x.max() <= hi):
        return x
    outside = (x < lo) | (x > hi)
    clamped |= outside
    return np.clip(x, lo, hi)


def _item(x, i):
    """Element i of an array, or the float itself."""
    return x if isinstance(x, float) else float(x[i])


def _sign(x):
    """MATLAB sign (-1, 0, 1) of a float or array."""
    if isinstance(x, float):
        return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)
    return np.sign(x)


def _plus_eps(x):
    """Return x + EPSILON sign(x), sign(0) = +1 (MFeval singularity guard, 4.E6a)."""
    if x.min() >= 0.0:
        return x + EPSILON
    if x.max() < 0.0:
        return x - EPSILON
    return x + np.where(x >= 0.0, EPSILON, -EPSILON)


def _sin_of_double(h):
    """
    Return sin(2 h) in place of h, by the half-angle formula 2 t / (1 + t^2).

    t = tan(h).  numpy's SIMD tan is several times faster than its sin/cos
    (libm), and the result agrees with math.sin to 2e-16 (absolute) for the
    arguments the model produces.
    """
    t = np.tan(h, out=h)
    d = t * t
    d += 1.0
    t /= d
    t *= 2.0
    return t


def _cos_of_double(h):
    """Return cos(2 h) in place of h, by the half-angle formula 2 / (1 + t^2) - 1."""
    t = np.tan(h, out=h)
    t *= t
    t += 1.0
    np.divide(2.0, t, out=t)
    t -= 1.0
    return t


def _sin(x):
    """sin(x) of an array (new array), see :func:`_sin_of_double`."""
    return _sin_of_double(np.multiply(x, 0.5))


def _cos(x):
    """cos(x) of an array (new array), see :func:`_cos_of_double`."""
    return _cos_of_double(np.multiply(x, 0.5))


def _mf(b, e, c, x, of_double):
    """
    Return trig(c atan(b x - e (b x - atan(b x)))): the Magic Formula shape.

    ``of_double`` is :func:`_sin_of_double` or :func:`_cos_of_double`.
    """
    u = np.multiply(b, x)
    v = np.arctan(u)
    np.subtract(u, v, out=v)
    np.multiply(v, e, out=v)
    np.subtract(u, v, out=v)
    np.arctan(v, out=v)
    np.multiply(v, 0.5 * c, out=v)
    return of_double(v)


def _inv_hypot1(x):
    """Return 1 / sqrt(1 + x^2) (= cos(atan(x)))."""
    y = np.multiply(x, x)
    y += 1.0
    np.sqrt(y, out=y)
    return np.divide(1.0, y, out=y)


def _evaluate(co, envelope, k_in, a_in, g_in, fz_in, mu, p, vx, om_in, ts_in, values,
              flags):
    """
    Evaluate one chunk; write the float fields to ``values``, flags to ``flags``.

    ``k_in`` .. ``fz_in`` are 1-D arrays; ``mu``, ``p``, ``vx``, ``om_in``, ``ts_in`` are
    Python floats (uniform over the batch) or 1-D arrays of the same length.
    """
    (mf52, mf62, limits, alpha_star, mirror, LONGVL, VXLOW, UNLOADED_RADIUS, WIDTH,
     ASPECT_RATIO, RIM_RADIUS, INFLPRES, NOMPRES, FNOMIN, VERTICAL_STIFFNESS, BREFF, DREFF,
     FREFF, Q_RE0, Q_V1, Q_V2, Q_FZ2, Q_FCX, Q_FCY, PFZ1, BOTTOM_OFFST, Q_FCY2, Q_CAM1, Q_CAM2,
     Q_CAM3, Q_FYS1, Q_FYS2, Q_FYS3, Q_RA1, Q_RA2, Q_RB1, Q_RB2, PRESMIN, PRESMAX, FZMIN,
     FZMAX, KPUMIN, KPUMAX, ALPMIN, ALPMAX, CAMMIN, CAMMAX, LFZO, LCX, LMUX, LEX, LKX, LHX,
     LVX, LCY, LMUY, LEY, LKY, LHY, LVY, LTR, LRES, LXAL, LYKA, LVYKA, LS, LKYC, LKZC, LVMX,
     LMX, LMY, PCX1, PDX1, PDX2, PDX3, PEX1, PEX2, PEX3, PEX4, PKX1, PKX2, PKX3, PHX1, PHX2,
     PVX1, PVX2, PPX1, PPX2, PPX3, PPX4, RBX1, RBX2, RBX3, RCX1, REX1, REX2, RHX1, QSX1, QSX2,
     QSX3, QSX4, QSX5, QSX6, QSX7, QSX8, QSX9, QSX10, QSX11, QSX12, QSX13, QSX14, PPMX1, PCY1,
     PDY1, PDY2, PDY3, PEY1, PEY2, PEY3, PEY4, PEY5, PKY1, PKY2, PKY3, PKY4, PKY5, PKY6, PKY7,
     PHY1, PHY2, PHY3, PVY1, PVY2, PVY3, PVY4, PPY1, PPY2, PPY3, PPY4, PPY5, RBY1, RBY2, RBY3,
     RBY4, RCY1, REY1, REY2, RHY1, RHY2, RVY1, RVY2, RVY3, RVY4, RVY5, RVY6, QSY1, QSY2, QSY3,
     QSY4, QSY5, QSY6, QSY7, QSY8, QBZ1, QBZ2, QBZ3, QBZ4, QBZ5, QBZ9, QBZ10, QCZ1, QDZ1, QDZ2,
     QDZ3, QDZ4, QDZ6, QDZ7, QDZ8, QDZ9, QDZ10, QDZ11, QEZ1, QEZ2, QEZ3, QEZ4, QEZ5, QHZ1,
     QHZ2, QHZ3, QHZ4, PPZ1, PPZ2, SSZ1, SSZ2, SSZ3, SSZ4, fz0p, q_fz1, q_a1, q_a2, rtw,
     fz_tol, PDXP1, PDXP2, PDXP3, PKYP1, PDYP1, PDYP2, PDYP3, PDYP4, PHYP1, PHYP2, PHYP3,
     PHYP4, PECP1, PECP2, QDTP1, QCRP1, QCRP2, QBRP1, QDRP1, LMP) = co
    R0 = UNLOADED_RADIUS

    # --- non-finite elements: evaluate benign values, report NaN at the end
    arrays = [x for x in (k_in, a_in, g_in, fz_in, mu, p, vx, om_in, ts_in)
              if not isinstance(x, float)]
    finite = np.isfinite(arrays[0])
    for x in arrays[1:]:
        finite &= np.isfinite(x)
    bad = None
    if not finite.all():
        bad = ~finite

        def benign(x, value):
            return x if isinstance(x, float) else np.where(bad, value, x)

        k_in, a_in, g_in, fz_in = (benign(k_in, 0.0), benign(a_in, 0.0),
                                   benign(g_in, 0.0), benign(fz_in, 0.0))
        mu, p, vx, om_in = (benign(mu, 1.0), benign(p, INFLPRES), benign(vx, LONGVL),
                            benign(om_in, 0.0))
        ts_in = benign(ts_in, 0.0)
    clamped = np.zeros(k_in.shape, dtype=bool)

    # --- model boundary: SAE -> ISO-W, optional mirror image, numerical envelope
    kappa = -k_in
    alpha = -a_in
    gamma = g_in
    # turn slip: ts the elements that have it (None: no element), phit ISO-W (MFeval's)
    ts = None
    if np.any(ts_in != 0.0):
        ts = np.broadcast_to(ts_in != 0.0, k_in.shape)
        phit = np.broadcast_to(-ts_in, k_in.shape)
        if mirror:
            phit = -phit
        if envelope:
            phit = _clip(phit, -_scalar._PHIT_ENV, _scalar._PHIT_ENV, clamped)
    if mirror:
        alpha = -alpha
        gamma = -gamma
    p = _where(p <= 0.0, INFLPRES, p)
    Fz = fz_in if fz_in.min() > 0.0 else np.where(fz_in > 0.0, fz_in, 0.0)   # MFeval: Fz<0 -> 0
    above = fz_in > FZMAX
    if envelope:
        Fz = _clip(Fz, -np.inf, _scalar._LOAD_ENV * FNOMIN, clamped)
        kappa = _clip(kappa, -_scalar._KAPPA_ENV, _scalar._KAPPA_ENV, clamped)
        alpha = _clip(alpha, -_HALF_PI, _HALF_PI, clamped)
        gamma = _clip(gamma, -_HALF_PI, _HALF_PI, clamped)
        vx = _clip(vx, -_scalar._SPEED_ENV, _scalar._SPEED_ENV, clamped)
        p = _clip(p, _scalar._PRES_MIN_ENV * NOMPRES, _scalar._PRES_ENV * NOMPRES, clamped)
        om_in = _clip(om_in, -_scalar._OMEGA_ENV, _scalar._OMEGA_ENV, clamped)
        mu = _clip(mu, _scalar._MU_MIN, _scalar._MU_MAX, clamped)
    uFz = Fz
    ukappa = kappa

    # --- limits and low-speed model (MFeval Solver.parseInputs)
    avx = np.abs(vx) if not isinstance(vx, float) else abs(vx)
    red = None                                  # low-speed smoothing factor
    Fz_low = Fz
    tan_a = np.tan(alpha)
    if limits:
        if ts is not None:                          # MFeval's turn-slip modifications
            phit = phit * np.cos(alpha)
            phit = np.where(avx <= VXLOW, phit * np.abs(vx / VXLOW), phit)
            phit = np.where(vx < 0.0, -phit, phit)
        low = avx <= VXLOW
        if _any(low):
            if isinstance(low, bool):
                red = 1.0 - 0.5 * (1.0 + math.cos(math.pi * (vx / VXLOW)))
                kappa = kappa * abs(vx / VXLOW)
            else:
                red = np.where(low, 1.0 - 0.5 * (1.0 + np.cos(np.pi * (vx / VXLOW))), 1.0)
                kappa = np.where(low, kappa * np.abs(vx / VXLOW), kappa)
        # |Vx| + |Vy| < VXLOW needs |Vx| < VXLOW: at speed nothing is reduced
        alpha_changed = False
        if (avx if isinstance(avx, float) else avx.min()) < VXLOW:
            speed_sum = np.abs(tan_a * vx)
            speed_sum += avx
            slow = speed_sum < VXLOW
            alpha_changed = _any(slow)
            if alpha_changed:
                alpha = np.where(slow, alpha * (speed_sum / VXLOW), alpha)
        if alpha.min() < ALPMIN or alpha.max() > ALPMAX:
            clamped |= (alpha < ALPMIN) | (alpha > ALPMAX)
            alpha = np.clip(alpha, ALPMIN, ALPMAX)
            alpha_changed = True
        if alpha_changed:
            tan_a = np.tan(alpha)
        gamma = _clip(gamma, CAMMIN, CAMMAX, clamped)
        Fz = _clip(Fz, -np.inf, FZMAX, clamped)
        Fz_low = _clip(Fz, FZMIN, np.inf, clamped)
        p = _clip(p, PRESMIN, PRESMAX, clamped)
        kappa = _clip(kappa, KPUMIN, KPUMAX, clamped)
    fz_zero = Fz == 0.0
    any_fz_zero = bool(fz_zero.any())

    # --- basic quantities (book 4.E1, 4.E2, 4.E3-4.E8; LMUV = 0, Amu = 1)
    dpi = (p - NOMPRES) / NOMPRES                               # (4.E2b)
    dfz = (Fz - fz0p) / fz0p                                    # (4.E2a)
    dpi2 = dpi * dpi
    dfz2 = dfz * dfz
    vcy = tan_a * avx                                           # (2.12), (4.E3)
    cos_ap = vx / (np.sqrt(vx * vx + vcy * vcy) + EPSILON)      # cos(4.E6), (4.E6a)
    LMUX_s = LMUX * mu                                          # (4.E7), (4.E8)
    LMUY_s = LMUY * mu
    sgn_vx = _sign(vx)
    reverse = vx < 0.0
    if alpha_star:
        a_s = tan_a * sgn_vx                                    # (4.E3)
        g_s = _sin(gamma)                                       # (4.E4)
    else:
        a_s = alpha
        g_s = gamma
    gamma2 = gamma * gamma
    g_s2 = g_s * g_s

    # --- effective rolling radius and wheel spin (paper eqs. 1, 5, 7; book 2.5)
    p_fz = 1.0 + PFZ1 * dpi                                     # (paper 5)
    # envelope: a stiffness that pressure would make <= 0 is held at 1e-3 of Cz0
    p_fz = (max(p_fz, _scalar._PFZ_MIN) if isinstance(p_fz, float)
            else np.maximum(p_fz, _scalar._PFZ_MIN))
    cz = VERTICAL_STIFFNESS * p_fz
    fz_r = uFz / FNOMIN
    re_defl = (FNOMIN / cz) * (DREFF * np.arctan(BREFF * fz_r) + FREFF * fz_r)
    om, romega, re = _rolling_radius(co, om_in, ukappa, vx, re_defl, fz_r.shape)

    # --- turn slip: the spin phi (book 4.75, 4.76 as MFeval, see the scalar path); 0 and
    # every zeta exactly 1 where there is no turn slip
    zeta2 = 1.0
    if ts is not None:
        eps_g = PECP1 * (1.0 + PECP2 * dfz)                     # (4.90)
        vc_p = np.sqrt(vx * vx + vcy * vcy)
        vc_p = np.where(avx < VXLOW, np.where(vx < 0.0, -VXLOW, VXLOW), vc_p)
        om_t = np.where(om_in != 0.0, om_in, om)
        spin = np.where(vc_p != 0.0, (1.0 - eps_g) * om_t * np.sin(gamma)
                        / np.where(vc_p != 0.0, vc_p, 1.0), 0.0)
        phi = np.where(ts, -phit - spin, 0.0)
        vc_p = om_t = spin = None

    # --- pure longitudinal slip (4.E9-4.E18)
    Cx = PCX1 * LCX                                             # (4.E11)
    mux = ((PDX1 + PDX2 * dfz) * ((1.0 + PPX3 * dpi + PPX4 * dpi2) * LMUX_s)
           * (1.0 - PDX3 * gamma2))                             # (4.E13)
    if any_fz_zero:
        mux = np.where(fz_zero, 0.0, mux)
    Dx = mux * Fz                                               # (4.E12)
    if ts is not None:
        Bxp = PDXP1 * (1.0 + PDXP2 * dfz) * _inv_hypot1(PDXP3 * kappa)   # (4.106)
        zeta1 = _inv_hypot1(Bxp * R0 * phi)                     # (4.105), cos(atan)
        Dx = Dx * zeta1
    e_kx = PKX3 * dfz                                           # envelope: e^100 at most
    if e_kx.max() > _scalar._EXP_LIMIT:
        e_kx = np.minimum(e_kx, _scalar._EXP_LIMIT)
    Kxk = (Fz * (PKX1 + PKX2 * dfz) * np.exp(e_kx)
           * ((1.0 + PPX1 * dpi + PPX2 * dpi2) * LKX))          # (4.E15)
    Bx = Kxk / _plus_eps(Cx * Dx)                               # (4.E16)
    SHx = (PHX1 + PHX2 * dfz) * LHX                             # (4.E17)
    SVx = Fz * (PVX1 + PVX2 * dfz) * (LVX * LMUX_s)             # (4.E18)
    if ts is not None:
        SVx = SVx * zeta1
        Bxp = zeta1 = None
    if red is not None:
        SVx = SVx * red
        SHx = SHx * red
    kx = kappa + SHx                                            # (4.E10)
    Ex = (PEX1 + PEX2 * dfz + PEX3 * dfz2) * LEX                # (4.E14)
    if PEX4 != 0.0:
        Ex = Ex * (1.0 - PEX4 * np.sign(kx))
    if limits:
        Ex = np.minimum(Ex, 1.0)
    Fx0 = np.multiply(_mf(Bx, Ex, Cx, kx, _sin_of_double), Dx, out=values[6])   # (4.E9)
    Fx0 += SVx
    if _any(reverse):
        np.copyto(Fx0, -Fx0, where=reverse)
    # what is dead is released as it dies: the chunk's temporaries then stay few (about
    # 50 arrays), so that glibc keeps their memory for the next call instead of giving it
    # back and page-faulting it in again (some 200 ns per point at N = 1e4 otherwise)
    e_kx = Bx = SHx = SVx = kx = Ex = Dx = None

    # --- pure lateral slip (4.E19-4.E30; MF 5.2 terms from the MF-Tyre manual)
    Cy = PCY1 * LCY                                             # (4.E21)
    pky_p = 1.0 + PPY1 * dpi
    fz_n = Fz / fz0p
    pky2_p = 1.0 + PPY2 * dpi
    ky_sin = np.arctan(fz_n / ((PKY2 + PKY5 * g_s2) * pky2_p))
    ky_sin *= 0.5 * PKY4
    _sin_of_double(ky_sin)
    Kya = (PKY1 * fz0p * pky_p * LKY) * (1.0 - PKY3 * np.abs(g_s)) * ky_sin   # (4.E25)
    pvy34 = Fz * (PVY3 + PVY4 * dfz)
    SVyg = pvy34 * g_s * (LKYC * LMUY_s)                        # (4.E28)
    if ts is not None:
        zeta3 = _inv_hypot1(PKYP1 * R0 * R0 * phi * phi)        # (4.79), cos(atan)
        Byp = PDYP1 * (1.0 + PDYP2 * dfz) * _inv_hypot1(PDYP3 * np.tan(alpha))  # (4.78)
        rphi = R0 * np.abs(phi)
        zeta2 = _inv_hypot1(Byp * (rphi + PDYP4 * np.sqrt(rphi)))   # (4.77)
        Kya = Kya * zeta3
        SVyg = SVyg * zeta2
        Byp = rphi = None
    if mf52:
        Kya0 = PKY1 * fz0p * _sin(PKY4 * np.arctan(Fz / (PKY2 * fz0p))) * LKYC
        Kyg0 = (PHY3 * Kya0 + pvy34) * LKYC
    else:
        Kyg0 = Fz * (PKY6 + PKY7 * dfz) * ((1.0 + PPY5 * dpi) * LKYC)   # (4.E30)
    shy_0 = (PHY1 + PHY2 * dfz) * LHY
    if mf52:
        SHy = shy_0 + (PHY3 * LKYC) * g_s
    else:                                                       # (4.E27), zeta = 1
        SHy = (shy_0 + (Kyg0 * g_s - SVyg) / _plus_eps(Kya) + 1.0) - 1.0
    if ts is not None and not mf52:
        # lateral shift of the spin (4.80-4.89), zeta0 = 0, zeta4 (4.83, 4.84)
        Kyao_p = _plus_eps(PKY1 * fz0p * pky_p * _sin(PKY4 * np.arctan(fz_n / (PKY2 * pky2_p)))
                           * zeta3 * LKY)
        DHyp = (PHYP2 + PHYP3 * dfz) * sgn_vx                   # (4.86)
        den_t = PHYP1 * DHyp * Kyao_p * (1.0 - eps_g)
        ok = den_t != 0.0
        u = Kyg0 / np.where(ok, den_t, 1.0) * R0 * phi          # (4.88), (4.89)
        e_hyp = min(PHYP4, 1.0) if limits else PHYP4            # (4.87)
        SHyp = np.where(ok, DHyp * _sin(PHYP1 * np.arctan(u - e_hyp * (u - np.arctan(u))))
                        * sgn_vx, 0.0)                          # (4.80); MFeval: NaN if not ok
        zeta4 = 1.0 + SHyp - SVyg / _plus_eps(Kya)
        SHy = np.where(ts, shy_0 + zeta4 - 1.0, SHy)            # (4.E27), zeta0 = 0
        Kyao_p = DHyp = den_t = ok = u = zeta4 = None
    svy_0 = Fz * (PVY1 + PVY2 * dfz) * (LVY * LMUY_s)
    if ts is not None:
        svy_0 = svy_0 * zeta2
    SVy = svy_0 + SVyg                                          # (4.E29)
    if red is not None:
        SVy = SVy * red
        SHy = SHy * red
    alphay = a_s + SHy                                          # (4.E20)
    muy_p = (PDY1 + PDY2 * dfz) * (1.0 + PPY3 * dpi + PPY4 * dpi2)
    muy = muy_p * (1.0 - PDY3 * g_s2) * LMUY_s                  # (4.E23)
    Dy = muy * Fz                                               # (4.E22)
    if ts is not None:
        Dy = Dy * zeta2
    pey_0 = PEY1 + PEY2 * dfz
    sgn_ay = np.copysign(1.0, alphay)                           # sign(-0) only differs
    Ey = pey_0 * (1.0 + PEY5 * g_s2 - (PEY3 + PEY4 * g_s) * sgn_ay) * LEY   # (4.E24)
    if limits:
        Ey = np.minimum(Ey, 1.0)
    By = Kya / _plus_eps(Cy * Dy)                               # (4.E26)
    Fy0 = _mf(By, Ey, Cy, alphay, _sin_of_double)               # (4.E19)
    Fy0 *= Dy
    Fy0 += SVy
    if alpha_star and _any(reverse):
        Fy0 = _where(reverse, -Fy0, Fy0)
    if any_fz_zero:
        muy = np.where(fz_zero, 0.0, muy)

    # Fy0 at gamma = 0 for the aligning moment (4.E32, 4.E74; MFeval sub0 call).  For
    # the elements where gamma* = 0 the expressions below reproduce Fy0 bit for bit.
    if mf52 or np.count_nonzero(g_s) == 0:
        Fy0_g0 = Fy0
    else:
        Kya_g0 = np.arctan(fz_n / (PKY2 * pky2_p))
        Kya_g0 *= 0.5 * PKY4
        _sin_of_double(Kya_g0)
        Kya_g0 *= PKY1 * fz0p * pky_p * LKY
        SHy_g0 = (shy_0 + 1.0) - 1.0                            # (4.E27) at gamma* = 0
        if ts is not None:
            Kya_g0 = Kya_g0 * zeta3
            SHy_g0 = np.where(ts, shy_0 + (1.0 + SHyp) - 1.0, SHy_g0)   # zeta4, gamma = 0
        SVy_g0 = svy_0
        if red is not None:
            SVy_g0 = SVy_g0 * red
            SHy_g0 = SHy_g0 * red
        alphay_g0 = a_s + SHy_g0
        Dy_g0 = muy_p * LMUY_s * Fz
        if ts is not None:
            Dy_g0 = Dy_g0 * zeta2
        Ey_g0 = pey_0 * (1.0 - PEY3 * np.copysign(1.0, alphay_g0)) * LEY
        if limits:
            Ey_g0 = np.minimum(Ey_g0, 1.0)
        By_g0 = Kya_g0 / _plus_eps(Cy * Dy_g0)
        Fy0_g0 = _mf(By_g0, Ey_g0, Cy, alphay_g0, _sin_of_double)
        Fy0_g0 *= Dy_g0
        Fy0_g0 += SVy_g0
        if alpha_star and _any(reverse):
            Fy0_g0 = _where(reverse, -Fy0_g0, Fy0_g0)
        Kya_g0 = SHy_g0 = SVy_g0 = alphay_g0 = Dy_g0 = Ey_g0 = By_g0 = None
    ky_sin = pvy34 = SVyg = Kyg0 = Kya0 = shy_0 = svy_0 = alphay = muy_p = Dy = None
    pey_0 = sgn_ay = Ey = fz_n = pky_p = pky2_p = tan_a = vcy = None

    # --- aligning moment coefficients (4.E31-4.E47; Dt paper A60, Bt paper A58)
    Fz_m = Fz
    if limits:
        Fz_m = np.where(fz_zero, 0.0, Fz_low) if any_fz_zero else Fz_low
    SHt = QHZ1 + QHZ2 * dfz + (QHZ3 + QHZ4 * dfz) * g_s         # (4.E35)
    Kya_p = _plus_eps(Kya)                                      # (4.E39)
    alphar = a_s + (SHy + SVy / Kya_p)                          # (4.E37), (4.E38)
    alphat = a_s + SHt                                          # (4.E34)
    Dt = ((QDZ1 + QDZ2 * dfz) * (1.0 + QDZ3 * gamma + QDZ4 * gamma2) * Fz_m
          * ((1.0 - PPZ1 * dpi) * (R0 / fz0p) * LTR))           # (A60)
    if ts is not None:
        Dt = Dt * _inv_hypot1(QDTP1 * R0 * phi)                 # (4.91), zeta5
    Bt = ((QBZ1 + QBZ2 * dfz + QBZ3 * dfz2) * (1.0 + QBZ4 * gamma + QBZ5 * np.abs(gamma))
          * (LKY / LMUY_s))                                     # (A58)
    Ct = QCZ1                                                   # (4.E41)
    Et = np.arctan(Bt * Ct * alphat)
    Et *= (QEZ4 + QEZ5 * g_s) * _TWO_OVER_PI
    Et += 1.0
    Et *= QEZ1 + QEZ2 * dfz + QEZ3 * dfz2                       # (4.E44)
    if limits:
        Et = np.minimum(Et, 1.0)
    Dr = ((Fz_m * ((QDZ6 + QDZ7 * dfz) * LRES
                   + ((QDZ8 + QDZ9 * dfz) * (1.0 + PPZ2 * dpi)
                      + (QDZ10 + QDZ11 * dfz) * np.abs(g_s)) * g_s * LKZC)
           * (R0 * LMUY_s * sgn_vx) * _cos(a_s) + 1.0) - 1.0)     # (4.E47), zeta8 = 1
    Br = QBZ9 * LKY / LMUY_s + QBZ10 * By * Cy                  # (4.E45)
    if ts is not None:
        # (4.E47) with zeta0 = 0, zeta2 (Drp added below); zeta6 (4.102); the moment at
        # vanishing speed Mzp_inf (4.95) and MFeval's K_zgr0 (see the scalar path)
        Dr = np.where(ts, Fz_m * R0 * (QDZ6 + QDZ7 * dfz) * LRES * zeta2 * LMUY_s * sgn_vx
                      * _cos(a_s), Dr)
        Br = Br * _inv_hypot1(QBRP1 * R0 * phi)
        Mzp_inf = QCRP1 * np.abs(muy) * R0 * Fz_m * np.sqrt(Fz_m / fz0p) * LMP
        Mzp_inf = np.where(Mzp_inf < 0.0, 1e-6, Mzp_inf)
        Kzgr0 = Fz_m * R0 * (QDZ8 * QDZ9 * dfz + (QDZ10 + QDZ11 * dfz * np.abs(gamma))) * LKZC
    SHt = SHy = SVy = dfz2 = By = Fz_m = sgn_vx = None

    # --- combined slip (4.E50-4.E67)
    Exa = REX1 + REX2 * dfz                                     # (4.E56)
    if limits:
        Exa = np.minimum(Exa, 1.0)
    Bxa = _inv_hypot1(RBX2 * kappa)                             # cos(atan(.)), (4.E54)
    Bxa *= (RBX1 + RBX3 * g_s2) * LXAL
    Gxa = _mf(Bxa, Exa, RCX1, a_s + RHX1, _cos_of_double)       # (4.E53), (4.E51)
    if RHX1 != 0.0:
        Gxa /= _mf(Bxa, Exa, RCX1, RHX1, _cos_of_double)        # (4.E52)
    Fx = np.multiply(Gxa, Fx0, out=values[0])                   # (4.E50)

    if RVY1 == 0.0 and RVY2 == 0.0 and RVY3 == 0.0:
        SVyk = None                                             # DVyk = 0
    else:
        DVyk = muy * Fz * (RVY1 + RVY2 * dfz + RVY3 * g_s) * _inv_hypot1(RVY4 * a_s)
        SVyk = np.arctan(RVY6 * kappa)                          # (4.E67), (4.E66)
        SVyk *= 0.5 * RVY5
        _sin_of_double(SVyk)
        SVyk *= DVyk
        SVyk *= LVYKA
    SHyk = RHY1 + RHY2 * dfz                                    # (4.E65)
    Eyk = REY1 + REY2 * dfz                                     # (4.E64)
    if limits:
        Eyk = np.minimum(Eyk, 1.0)
    Byk = _inv_hypot1(RBY2 * (a_s - RBY3))                      # (4.E62)
    Byk *= (RBY1 + RBY4 * g_s2) * LYKA
    Gyk = _mf(Byk, Eyk, RCY1, kappa + SHyk, _cos_of_double)     # (4.E61), (4.E59)
    if RHY1 != 0.0 or RHY2 != 0.0:
        Gyk /= _mf(Byk, Eyk, RCY1, SHyk, _cos_of_double)        # (4.E60)
    Fy = Gyk * Fy0                                              # (4.E58)
    SVyk_mz = SVyk                      # MFeval's Mz (MF 5.2) takes it without zeta2
    if SVyk is not None:
        if red is not None:
            SVyk = SVyk * red
        SVyk_mz = SVyk
        if ts is not None:
            SVyk = SVyk * zeta2                                 # (4.E67) zeta2
        Fy += SVyk
    Exa = Bxa = Gxa = DVyk = SHyk = Eyk = Byk = None

    # --- overturning moment (MF-Tyre 6.1 equation manual; = draft paper eq. 49)
    Fz_x = Fz
    if FZMIN > 0.0 and Fz.min() < FZMIN:                        # MFeval low-load rule
        r = Fz / FZMIN
        Fz_x = np.where(Fz < FZMIN, Fz * (r * r), Fz)
    fy_n = Fy / FNOMIN
    fz_xn = Fz_x / FNOMIN
    abs_g = np.abs(gamma)
    mx_in = QSX1 * LVMX - (QSX2 * (1.0 + PPMX1 * dpi)) * gamma + QSX3 * fy_n
    if QSX4 != 0.0:
        q6 = QSX6 * fz_xn
        mx_in = mx_in + (QSX4 * _cos(QSX5 * np.arctan(q6 * q6))
                         * _sin(QSX7 * gamma + QSX8 * np.arctan(QSX9 * fy_n)))
    if QSX10 != 0.0:
        mx_in = mx_in + QSX10 * np.arctan(QSX11 * fz_xn) * gamma
    Mx = (R0 * LMX) * Fz_x * mx_in
    if QSX12 != 0.0 or QSX13 != 0.0 or QSX14 != 0.0:
        Mx = Mx + (R0 * LMX) * (Fy * (QSX13 + QSX14 * abs_g) - Fz_x * QSX12 * gamma * abs_g)
    Fz_x = fz_xn = abs_g = mx_in = q6 = r = None

    # --- rolling resistance moment (paper A48; MF 5.2: MF-Tyre manual)
    Fz_y = uFz
    if FZMIN > 0.0 and uFz.min() < FZMIN:                       # MFeval low-load rule
        Fz_y = np.where(uFz < FZMIN, uFz * (uFz / FZMIN), uFz)
    v_n = vx / LONGVL
    v_n2 = v_n * v_n
    my_v = QSY1 + QSY3 * abs(v_n) + QSY4 * (v_n2 * v_n2)
    if mf52:
        my_in = my_v + QSY2 * (Fx / FNOMIN) if QSY2 != 0.0 else my_v
        My = (-R0 * LMY) * Fz_y * my_in
    else:
        fz_yn = Fz_y / FNOMIN
        my_in = my_v + QSY2 * (Fx / FNOMIN) if QSY2 != 0.0 else my_v
        if QSY5 != 0.0 or QSY6 != 0.0:
            my_in = my_in + (QSY5 + QSY6 * fz_yn) * gamma2
        scale = (-R0 * FNOMIN * LMY) * (p / NOMPRES) ** QSY8
        My = my_in * scale
        if QSY7 != 0.0:
            My = My * fz_yn ** QSY7
    if _any(reverse):
        My = _where(reverse, -My, My)
    standstill = vx == 0.0
    if not _any(standstill):                                    # MFeval low-speed My
        hi = VXLOW / avx - 1.0
        lo = -1.0 - VXLOW - hi
        band = (ukappa >= lo) & (ukappa <= hi)
        if bool(band.any()):
            My = My * np.where(band, np.sin((_HALF_PI * (ukappa + 1.0)) / (hi + 1.0)), 1.0)
        flip = ukappa < lo
        if bool(flip.any()):
            My = np.where(flip, -My, My)
    elif isinstance(standstill, bool):
        My = 0.0
    else:
        hi = VXLOW / np.where(standstill, 1.0, avx) - 1.0
        lo = -1.0 - VXLOW - hi
        band = (ukappa >= lo) & (ukappa <= hi)
        My = My * np.where(band, np.sin((_HALF_PI * (ukappa + 1.0)) / (hi + 1.0)), 1.0)
        My = np.where(ukappa < lo, -My, My)
        My = np.where(standstill, 0.0, My)
    Fz_y = v_n = v_n2 = my_v = my_in = fz_yn = scale = hi = lo = band = flip = None

    # --- aligning moment, combined slip (4.E71-4.E78; paper A54-A56)
    kk = Kxk / Kya_p
    kk *= kk
    kk *= kappa * kappa
    ta = np.tan(alphar)
    ta *= ta
    ta += kk
    np.sqrt(ta, out=ta)
    alphar_eq = np.arctan(ta, out=ta)
    alphar_eq *= np.sign(alphar)                                # (A54)
    ta = np.tan(alphat)
    ta *= ta
    ta += kk
    np.sqrt(ta, out=ta)
    alphat_eq = np.arctan(ta, out=ta)
    alphat_eq *= np.sign(alphat)                                # (A55)
    u = Br * alphar_eq
    if ts is not None:
        # spin moment Drp and Cr = zeta7 (4.94-4.99, 4.103, MFeval's forms; scalar path)
        s_dr = math.sin(_HALF_PI * QDRP1)
        ok = (Mzp_inf != 0.0) & (eps_g != 1.0) & (s_dr != 0.0)
        DDrp = Mzp_inf / (s_dr if s_dr != 0.0 else 1.0)
        BDrp = Kzgr0 / np.where(ok, QDRP1 * DDrp * (1.0 - eps_g), 1.0)
        Drp = np.where(ok, DDrp * _sin(QDRP1 * np.arctan(BDrp * R0 * phit)), 0.0)
        Mzp90 = Mzp_inf * _TWO_OVER_PI * np.arctan(QCRP2 * R0 * np.abs(phit)) * Gyk
        ratio = np.where(Drp != 0.0, Mzp90 / np.where(Drp != 0.0, np.abs(Drp), 1.0), 2.0)
        zeta7 = np.where(np.abs(ratio) <= 1.0,
                         _TWO_OVER_PI * np.arccos(np.clip(ratio, -1.0, 1.0)), 0.0)
        zeta7 = _cos(zeta7 * np.arctan(u))
        Mzr_t = ((Dr + (1.0 + Drp)) - 1.0) * zeta7              # (4.E47), (4.E75)
        spin = np.where(ts, Drp * zeta7, 0.0)                   # the spin moment's share
        s_dr = ok = DDrp = BDrp = Drp = Mzp90 = ratio = zeta7 = Mzp_inf = Kzgr0 = None
    u *= u
    u += 1.0
    np.sqrt(u, out=u)
    Mzr = np.divide(Dr, u, out=u)                               # (4.E75), Cr = 1
    if ts is not None:
        Mzr = np.where(ts, Mzr_t, Mzr)
        Mzr_t = None
    t = np.multiply(_mf(Bt, Et, Ct, alphat_eq, _cos_of_double), Dt,
                    out=values[15])                             # (4.E73)
    t *= cos_ap
    t *= LFZO                                                   # MFeval (TNO dteval)
    if red is not None:
        t *= red
        Mzr = Mzr * red
        if ts is not None:
            spin = spin * red
    if mf52:
        Mz = -t * (Fy - SVyk_mz) if SVyk is not None else -t * Fy   # MF-Tyre 5.2 manual
    else:
        Mz = -t * (Gyk * Fy0_g0)                                # (4.E71), (4.E72), (4.E74)
    Mz += Mzr
    if SSZ1 != 0.0 or SSZ2 != 0.0 or SSZ3 != 0.0 or SSZ4 != 0.0:
        s = R0 * (SSZ1 + SSZ2 * fy_n + (SSZ3 + SSZ4 * dfz) * gamma) * LS   # (A56)
        Mz += s * Fx
    if limits:
        muy = np.abs(muy)
    kk = ta = alphar_eq = alphat_eq = u = Kya_p = alphar = alphat = Bt = Et = Dt = Dr = None
    Br = Gyk = Fy0_g0 = SVyk = s = fy_n = cos_ap = None

    # --- loaded radius and deflection
    if mf62:
        Rl, rho, unsure = _loaded_radius_62(co, gamma, om, romega, p_fz, Fx, Fy, uFz)
        if any_fz_zero:
            rho = np.where(fz_zero, 1e-6, rho)
    else:
        # MF 5.2 / 6.1: Fz = (Q_FZ2 (rho/R0)^2 + Q_FZ1 rho/R0) * corrections (book A3.3)
        w = (Q_FCX * Fx) / FNOMIN
        v = (Q_FCY * Fy) / FNOMIN
        ext = (1.0 + Q_V2 * (R0 / LONGVL) * np.abs(om) - w * w - v * v) * (
            p_fz * FNOMIN)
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
        Rl = romega - rho
        if Rl.min() < 0.0:
            Rl = np.where(Rl > 0.0, Rl, 0.0)
        if any_fz_zero:
            rho = np.where(Fz_low == 0.0, 1e-6, rho)

    # --- contact patch (paper eqs. 9, 10; MF 5.2: MF-Tyre manual)
    fz_c = uFz
    bottom = R0 - uFz / cz - (RIM_RADIUS + BOTTOM_OFFST) < 0.0  # MFeval bottoming
    if _any(bottom):
        fz_c = np.where(bottom, np.maximum((R0 - RIM_RADIUS - BOTTOM_OFFST) * cz, 0.0), uFz)
    if mf52:
        f = fz_c / FNOMIN
        a_half = R0 * (q_a2 * f + q_a1 * np.sqrt(f))
        b_half = WIDTH / 2.0
    else:
        f = fz_c / (cz * R0)
        a_half = R0 * (Q_RA2 * f + Q_RA1 * np.sqrt(f))
        b_half = WIDTH * (Q_RB2 * f + Q_RB1 * np.cbrt(f))

    # --- ISO-W -> SAE, written into the output rows
    sign = 1.0 if mirror else -1.0
    np.multiply(Fy, sign, out=values[1])                        # values[0] is Fx
    values[2] = uFz
    np.multiply(Mx, -sign, out=values[3])
    np.negative(My, out=values[4])
    np.multiply(Mz, sign, out=values[5])
    np.multiply(Fy0, sign, out=values[7])                       # values[6] is Fx0
    if any_fz_zero:
        for i in (0, 1, 3, 4, 5, 6, 7):
            values[i][fz_zero] = 0.0
    np.negative(kappa, out=values[8])
    np.multiply(alpha, sign, out=values[9])
    np.multiply(gamma, -sign if mirror else 1.0, out=values[10])
    values[11] = mux
    values[12] = muy
    np.negative(Kya, out=values[13])
    values[14] = Kxk                                            # values[15] is t
    np.multiply(Mzr, sign, out=values[16])
    values[17] = re
    values[18] = Rl
    values[19] = rho
    np.multiply(a_half, 2.0, out=values[20])
    values[21] = 2.0 * b_half
    values[22] = om
    if ts is None:
        values[23] = 0.0
    else:
        np.multiply(spin, sign, out=values[23])
        if any_fz_zero:
            values[23][fz_zero] = 0.0
    flags[0] = clamped
    flags[1] = above
    if mf62:
        unsure |= uFz <= fz_tol
    if mf62 and np.count_nonzero(unsure):
        # In degenerate states (load below the solver tolerance 1e-6 FNOMIN, no
        # convergence, Rl outside (0, R_omega]) the MF 6.2 residual is nearly flat
        # where MFeval's secant stops, so the loaded radius it returns depends on
        # rounding: take it from the scalar path, which makes the two paths agree
        # exactly for these elements.
        for i in np.flatnonzero(unsure):
            s = _scalar.point(co, float(k_in[i]), float(a_in[i]), float(g_in[i]),
                              float(fz_in[i]), _item(mu, i), _item(p, i), _item(vx, i),
                              omega=_item(om_in, i), turn_slip=_item(ts_in, i))
            values[18, i] = s.loaded_radius
            values[19, i] = s.deflection
    if bad is not None:
        values[:, bad] = np.nan
        flags[:, bad] = False


def _rolling_radius(co, om_in, ukappa, vx, re_defl, shape):
    """
    Return (omega, R_omega, Re) by MFeval's fixed-point iteration, per element.

    Re = R_omega - re_defl with R_omega = R0 (Q_RE0 + Q_V1 (omega R0 / V0)^2) and
    omega = (1 + kappa) Vx / Re (paper eqs. 1 and 7), iterated from Re = 0.965 R0
    until |dRe| <= 1e-9 m (at most 100 steps); a given (non-zero) omega is used as
    is.  Each element stops at its own step, as in the scalar path.  The step is
    written Re = A + B omega^2 with A = R0 Q_RE0 - re_defl, B = R0 Q_V1 (R0/V0)^2.
    """
    R0 = co.UNLOADED_RADIUS
    c_w = R0 / co.LONGVL
    if isinstance(om_in, float) and om_in != 0.0:
        om = om_in + _scalar._MATLAB_EPS
        w = om * c_w
        romega = R0 * (co.Q_RE0 + co.Q_V1 * (w * w))
        return om, romega, romega - re_defl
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
    new = np.empty(shape)
    for _ in range(_scalar._RE_ITER):
        np.subtract(re_old, re, out=step)
        np.abs(step, out=step)
        active &= step > _scalar._RE_TOL
        n_active = np.count_nonzero(active)
        if n_active == 0:
            break
        everyone = n_active == active.size
        if everyone:
            re_old, re = re, re_old
            np.divide(wv, re_old, out=om)
        else:
            np.copyto(re_old, re, where=active)
            np.divide(wv, re_old, out=new)
            np.copyto(om, new, where=active)
        if careful:
            om[re_old == 0.0] = 0.0
            np.clip(om, -_scalar._OMEGA_ENV, _scalar._OMEGA_ENV, out=om)
        np.multiply(om, om, out=new)
        new *= B
        new += A
        if everyone:
            re, new = new, re
        else:
            np.copyto(re, new, where=active)
    if given is not None:
        om = np.where(given, om_in + _scalar._MATLAB_EPS, om)
    w = om * c_w
    romega = R0 * (co.Q_RE0 + co.Q_V1 * (w * w))
    if given is not None:
        re = np.where(given, romega - re_defl, re)
    return om, romega, re


def _loaded_radius_62(co, gamma, om, romega, p_fz, Fx, Fy, uFz):
    """
    MF 6.2 loaded radius and deflection by MFeval's secant method, per element.

    Returns (Rl, rho, unsure); ``unsure`` marks the elements whose secant did not
    meet its tolerance or ended outside 0 < Rl <= R_omega (degenerate states).
    """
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
    for _ in range(_scalar._SECANT_ITER):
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
