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
from .coefficients import Coefficients
from .results import MagicFormulaForces
from .stages import combined, inputs, lateral, longitudinal, moments, radii, turn_slip
from .stages.inputs import (
    KAPPA_ENV,
    LOAD_ENV,
    MU_MAX,
    MU_MIN,
    OMEGA_ENV,
    PHIT_ENV,
    PRES_ENV,
    PRES_MIN_ENV,
    SPEED_ENV,
)

#: Largest chunk evaluated at once (tuned for ~2 MB of level-2 cache per core).
CHUNK = 12288

_HALF_PI = math.pi / 2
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
        return (bool(np.any(np.abs(k) > KAPPA_ENV))
                or bool(np.any(np.abs(a) > _HALF_PI))
                or bool(np.any(np.abs(g) > _HALF_PI))
                or bool(np.any(fz > LOAD_ENV * co.FNOMIN))
                or bool(np.any(np.abs(vx) > SPEED_ENV))
                or bool(np.any(p > PRES_ENV * co.NOMPRES))
                or bool(np.any((p > 0.0) & (p < PRES_MIN_ENV * co.NOMPRES)))
                or bool(np.any(np.abs(om) > OMEGA_ENV))
                or bool(np.any(np.abs(phit) > PHIT_ENV))
                or bool(np.any((mu < MU_MIN) | (mu > MU_MAX))))


def _item(x, i):
    """Element i of an array, or the float itself."""
    return x if isinstance(x, float) else float(x[i])


def _evaluate(co, envelope, k_in, a_in, g_in, fz_in, mu, p, vx, om_in, ts_in, values,
              flags):
    """
    Evaluate one chunk; write the float fields to ``values``, flags to ``flags``.

    ``k_in`` .. ``fz_in`` are 1-D arrays; ``mu``, ``p``, ``vx``, ``om_in``, ``ts_in`` are
    Python floats (uniform over the batch) or 1-D arrays of the same length.
    """
    args, bad = _benign(co, (k_in, a_in, g_in, fz_in, mu, p, vx, om_in, ts_in))
    x = inputs.operating_point_array(co, envelope, *args)
    fz_zero = x.Fz == 0.0
    if not fz_zero.any():
        fz_zero = None
    b = inputs.basic_array(co, x)
    r = radii.rolling_array(co, x.om_in, x.ukappa, x.vx, x.uFz, b.dpi)
    spin = turn_slip.spin_array(co, x, b, r.om) if x.ts is not None else None
    lon = longitudinal.fx0_array(co, x, b, spin, fz_zero, values[6])
    y = lateral.fy0_array(co, x, b, spin, fz_zero)
    Fy0_g0 = lateral.fy0_g0_array(co, x, b, y, spin)
    m = moments.mz_coefficients_array(co, x, b, y, spin, fz_zero)
    Fx = combined.fx_array(co, x.kappa, b.dfz, b.a_s, b.g_s2, lon.Fx0,
                           values[0])
    c = combined.fy_array(co, x, b, y.Fy0, y.muy, y.zeta2, spin is not None)
    Mx = moments.mx_array(co, x.gamma, x.Fz, b.dpi, c.Fy)
    My = moments.my_array(co, x.uFz, x.ukappa, x.vx, x.p, b.avx, b.gamma2, b.reverse,
                          Fx)
    Mz, Mzr, turning = moments.mz_array(co, x, b, y, m, lon.Kxk, Fx, c, Fy0_g0, spin,
                                        values[15])
    Rl, rho, unsure = radii.loaded_array(co, x.gamma, r, Fx, c.Fy, x.uFz, x.Fz_low, fz_zero)
    length, width = radii.contact_patch_array(co, r.cz, x.uFz)

    # --- ISO-W -> SAE, written into the output rows (0 Fx, 6 Fx0 and 15 t already are)
    sign = 1.0 if co.mirror else -1.0
    np.multiply(c.Fy, sign, out=values[1])
    values[2] = x.uFz
    np.multiply(Mx, -sign, out=values[3])
    np.negative(My, out=values[4])
    np.multiply(Mz, sign, out=values[5])
    np.multiply(y.Fy0, sign, out=values[7])
    if fz_zero is not None:
        for i in (0, 1, 3, 4, 5, 6, 7):
            values[i][fz_zero] = 0.0
    np.negative(x.kappa, out=values[8])
    np.multiply(x.alpha, sign, out=values[9])
    np.multiply(x.gamma, -sign if co.mirror else 1.0, out=values[10])
    values[11] = lon.mux
    values[12] = np.abs(y.muy) if co.limits else y.muy
    np.negative(y.Kya, out=values[13])
    values[14] = lon.Kxk
    np.multiply(Mzr, sign, out=values[16])
    values[17] = r.re
    values[18] = Rl
    values[19] = rho
    values[20] = length
    values[21] = width
    values[22] = r.om
    if turning is None:
        values[23] = 0.0
    else:
        np.multiply(turning, sign, out=values[23])
        if fz_zero is not None:
            values[23][fz_zero] = 0.0
    flags[0] = x.clamped
    flags[1] = x.above
    if unsure is not None:
        _unsure_from_scalar(co, args, unsure | (x.uFz <= co.fz_tol), values)
    if bad is not None:
        values[:, bad] = np.nan
        flags[:, bad] = False


def _benign(co, args):
    """
    Return (args, bad): non-finite elements replaced by benign values, and their mask.

    The chunk is evaluated on the benign values and NaN is reported at the end; ``bad``
    is None when every element is finite.
    """
    finite = None
    for a in args:
        if not isinstance(a, float):
            finite = np.isfinite(a) if finite is None else finite & np.isfinite(a)
    if finite.all():
        return args, None
    bad = ~finite
    benign = (0.0, 0.0, 0.0, 0.0, 1.0, co.INFLPRES, co.LONGVL, 0.0, 0.0)
    return tuple(a if isinstance(a, float) else np.where(bad, value, a)
                 for a, value in zip(args, benign)), bad


def _unsure_from_scalar(co, args, unsure, values):
    """
    Take the MF 6.2 loaded radius and deflection of ``unsure`` elements from the scalar path.

    In degenerate states (load below the solver tolerance 1e-6 FNOMIN, no convergence,
    Rl outside (0, R_omega]) the MF 6.2 residual is nearly flat where MFeval's secant
    stops, so the loaded radius it returns depends on rounding: the scalar path's makes
    the two paths agree exactly for these elements.
    """
    k_in, a_in, g_in, fz_in, mu, p, vx, om_in, ts_in = args
    for i in np.flatnonzero(unsure):
        s = _scalar.point(co, float(k_in[i]), float(a_in[i]), float(g_in[i]),
                          float(fz_in[i]), _item(mu, i), _item(p, i), _item(vx, i),
                          omega=_item(om_in, i), turn_slip=_item(ts_in, i))
        values[18, i] = s.loaded_radius
        values[19, i] = s.deflection
