"""
What the stages share: picking coefficients by name, constants, array kernels.

:func:`pick` builds, once per stage, the C getter that hands a scalar stage the
coefficients it uses (one call, no attribute look-ups); the array stages read
``co.NAME`` directly, the cost being per chunk, not per element.  The array kernels
evaluate sin, cos and the Magic Formula shape with numpy's SIMD ``tan`` (several times
faster than its ``sin``/``cos``), in place where they can.
"""

from math import pi

import numpy as np

__all__ = ['EPSILON', 'HALF_PI', 'TWO_OVER_PI', 'pick', 'sign', 'where', 'any_true',
           'clip', 'plus_eps', 'sin_of_double', 'cos_of_double', 'sin', 'cos', 'mf_shape',
           'inv_hypot1', 'new']

#: Builds a NamedTuple from a tuple without its Python-level ``__new__`` (its argument
#: parsing costs ~0.3 us a call on the ~10 us scalar path; tuple.__new__ ~0.1 us).
new = tuple.__new__
#: MFeval's small constant against singularities (Pacejka 2012, eq. 4.E6a).
EPSILON = 1e-6
HALF_PI = pi / 2
TWO_OVER_PI = 2 / pi


_PICKS: list[tuple[str, ...]] = []


def pick(names: str) -> int:
    """
    Register the coefficients a scalar stage uses (space-separated names); return its key.

    :func:`..coefficients.compile_coefficients` stores the tuple of each stage's values
    once per tyre in ``co.picked`` (see :func:`picked`), so that the stage unpacks only
    its names in one step: ``PCX1, LCX = co.picked[_FX0]`` with ``_FX0 = pick('PCX1
    LCX')``.  A test holds the names unpacked equal to the names picked, in order, and
    to the coefficient names the stage reads.  The keys follow the import order of the
    stage modules, which ``stages/__init__.py`` fixes (importing this module imports
    them all, so that every stage has its key before a tyre is compiled).
    """
    _PICKS.append(tuple(names.split()))
    return len(_PICKS) - 1


def picked(co) -> tuple:
    """Return the values of every stage's picked coefficients, by key (see :func:`pick`)."""
    return tuple(tuple(getattr(co, name) for name in names) for names in _PICKS)


def where(cond, a, b):
    """Return a where cond holds, else b; cond an array or a plain bool (uniform inputs)."""
    if isinstance(cond, (bool, np.bool_)):
        return a if cond else b
    return np.where(cond, a, b)


def any_true(cond) -> bool:
    """Return True if a bool or any element of a bool array is True."""
    if isinstance(cond, np.ndarray):
        return np.count_nonzero(cond) > 0
    return bool(cond)


def clip(x, lo, hi, clamped):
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


def sign(x):
    """Return -1, 0 or 1 as MATLAB's sign does, of a float or array."""
    if isinstance(x, float):
        return 1.0 if x > 0.0 else (-1.0 if x < 0.0 else 0.0)
    return np.sign(x)


def plus_eps(x):
    """Return x + EPSILON sign(x), sign(0) = +1 (MFeval singularity guard, 4.E6a)."""
    if x.min() >= 0.0:
        return x + EPSILON
    if x.max() < 0.0:
        return x - EPSILON
    return x + np.where(x >= 0.0, EPSILON, -EPSILON)


def sin_of_double(h):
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


def cos_of_double(h):
    """Return cos(2 h) in place of h, by the half-angle formula 2 / (1 + t^2) - 1."""
    t = np.tan(h, out=h)
    t *= t
    t += 1.0
    np.divide(2.0, t, out=t)
    t -= 1.0
    return t


def sin(x):
    """Return the sine of an array (a new array), see :func:`sin_of_double`."""
    return sin_of_double(np.multiply(x, 0.5))


def cos(x):
    """Return the cosine of an array (a new array), see :func:`cos_of_double`."""
    return cos_of_double(np.multiply(x, 0.5))


def mf_shape(b, e, c, x, of_double):
    """
    Return trig(c atan(b x - e (b x - atan(b x)))): the Magic Formula shape.

    ``of_double`` is :func:`sin_of_double` or :func:`cos_of_double`.
    """
    u = np.multiply(b, x)
    v = np.arctan(u)
    np.subtract(u, v, out=v)
    np.multiply(v, e, out=v)
    np.subtract(u, v, out=v)
    np.arctan(v, out=v)
    np.multiply(v, 0.5 * c, out=v)
    return of_double(v)


def inv_hypot1(x):
    """Return 1 / sqrt(1 + x^2) (= cos(atan(x)))."""
    y = np.multiply(x, x)
    y += 1.0
    np.sqrt(y, out=y)
    return np.divide(1.0, y, out=y)
