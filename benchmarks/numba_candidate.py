"""
The measured candidate for an accelerated path: numba, benchmark only.

:func:`evaluate` compiles :func:`tire_model_ros.salaani.point.point` (the scalar path itself)
into a parallel loop over the points. Measured on this 2-core machine it is 1.1-1.3x the
numpy path at N = 1e5 and slower at 1e6: the model is dominated by transcendental
functions (sin, cos, atan2, exp, log, hypot), which numpy evaluates with SIMD and a
scalar compiled loop calls one by one. The issue's rule keeps an accelerated path only
at >= 2x, so this one stays here as a measurement; ``core_batch.py`` reports it.
"""

from __future__ import annotations

import collections
import math
import types
from typing import Any

import numpy as np
from tire_model_ros import evaluate as numpy_evaluate
from tire_model_ros import TireForces, TireParameters
from tire_model_ros.salaani.forces import FLOAT_FIELDS, NAN, ZERO
from tire_model_ros.salaani.functions import fs_series
from tire_model_ros.salaani.load_laws import laws
from tire_model_ros.salaani.point import point

try:  # not a dependency of the package
    import numba
except ImportError:
    numba = None

_N_FLOAT = len(FLOAT_FIELDS)
_Flat = collections.namedtuple('_Flat', 'flat')
#: the array path's guards, which the scalar path unpacks but does not read
_Logs = collections.namedtuple('_Logs', 'ln_fz_ca ln_fz_ck')
_kernel = None


def backend() -> str | None:
    """Return ``'numba'`` if numba is installed, else None (numpy fallback)."""
    return None if numba is None else 'numba'


def _compile():
    global _kernel
    if _kernel is None:
        # The same code object as the scalar path, with its helpers bound to jitted copies:
        # the result is built as a plain tuple (its fields in TireForces order), which is
        # what tuple.__new__(TireForces, ...) does in CPython.
        scope = dict(point.__globals__, fs_series=numba.njit(fs_series, nogil=True),
                     laws=numba.njit(laws, nogil=True),
                     _new=numba.njit(lambda cls, values: values, nogil=True),
                     NAN=tuple(NAN), ZERO=tuple(ZERO), TireForces=None)
        scalar = numba.njit(types.FunctionType(point.__code__, scope, 'point'), nogil=True)

        @numba.njit(nogil=True)
        def one(flat, law, sens, k, a, g, f, road, pressure, speed, temperature):
            # the scalar path reads co.flat only: flat tuples of plain numbers cross into
            # the parallel loop, the nested and named tuples around them are built inside
            co = _Flat(flat + (law + (sens,), _Logs(0.0, 0.0)))
            return scalar(co, k, a, g, f, road, pressure, speed, temperature)

        @numba.njit(parallel=True, nogil=True)
        def run(co, law, sens, k, a, g, f, road, pressure, speed, temperature, out, flags):
            for i in numba.prange(k.size):
                r = one(co, law, sens, k[i], a[i], g[i], f[i], road, pressure, speed,
                        temperature)
                out[0, i] = r[0]
                out[1, i] = r[1]
                out[2, i] = r[2]
                out[3, i] = r[3]
                out[4, i] = r[4]
                out[5, i] = r[5]
                out[6, i] = r[6]
                out[7, i] = r[7]
                out[8, i] = r[8]
                out[9, i] = r[9]
                out[10, i] = r[10]
                out[11, i] = r[11]
                out[12, i] = r[12]
                out[13, i] = r[13]
                out[14, i] = r[14]
                out[15, i] = r[15]
                out[16, i] = r[16]
                out[17, i] = r[17]
                flags[0, i] = r[18]
                flags[1, i] = r[19]
        _kernel = run
    return _kernel


def evaluate(params: TireParameters, kappa: Any, alpha: Any, gamma: Any, fz: Any, *,
             road_friction_scale: float = 1.0, pressure: float | None = None,
             speed: float | None = None, temperature: float | None = None) -> TireForces:
    """Evaluate like :func:`tire_model_ros.evaluate`, compiled where numba is installed."""
    if backend() is None:
        return numpy_evaluate(params, kappa, alpha, gamma, fz,
                              road_friction_scale=road_friction_scale, pressure=pressure,
                              speed=speed, temperature=temperature)
    c = params.coefficients
    reference = (c.p_ref, c.u_ref, c.t_ref)  # None means the reference: the same values
    given = (pressure, speed, temperature)
    op = [float(r if v is None else v) for v, r in zip(given, reference)]
    arrays = np.broadcast_arrays(*(np.asarray(v, dtype=float)
                                   for v in (kappa, alpha, gamma, fz)))
    shape = arrays[0].shape
    flat = [np.ascontiguousarray(a).reshape(-1) for a in arrays]
    size = math.prod(shape)
    out = np.empty((_N_FLOAT, size))
    flags = np.empty((2, size), dtype=np.bool_)
    # the last item of co.flat (the array path's guards) the scalar path does not read;
    # law_flat before it, whose last item is a tuple, goes in two flat tuples
    _compile()(c.flat[:-2], c.law_flat[:-1], c.law_flat[-1], *flat,
               float(road_friction_scale), *op, out, flags)
    return TireForces(**{name: row.reshape(shape) for name, row in zip(FLOAT_FIELDS, out)},
                      clamped=flags[0].reshape(shape), above_load_range=flags[1].reshape(shape))
