"""
Scalar path == array path, robustness (finite, NaN isolation, zero load), structure.

Equality: each float field of :func:`~tire_model_ros.magic_formula.point` and
:func:`~tire_model_ros.magic_formula.array` agrees to 1e-12 relative, the reference
magnitude being the larger of the value and the field's natural scale (FNOMIN for forces
and stiffnesses, FNOMIN R0 for moments, R0 for lengths, 1 for friction, slips and angles,
LONGVL / R0 for omega), so that results that are a cancellation of large terms (Mx near
zero, say) are compared at the resolution of their terms.
"""

import math

from fixtures import mf_data as D
from hypothesis import given, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros import load_tire
import tire_model_ros.magic_formula as mf
from tire_model_ros.magic_formula import vectorised
from tire_model_ros.magic_formula.results import FLOAT_FIELDS

TYRES = {stem: load_tire(D.tir_path(stem)) for stem in D.TYRES}
MODES = (111, 121, 211, 221)
_FORCES = ('fx', 'fy', 'fz', 'fx0', 'fy0', 'cornering_stiffness', 'longitudinal_stiffness')
_MOMENTS = ('mx', 'my', 'mz', 'residual_torque')
_LENGTHS = ('pneumatic_trail', 'effective_rolling_radius', 'loaded_radius', 'deflection',
            'contact_length', 'contact_width')


def _scale(co, field):
    if field in _FORCES:
        return co.FNOMIN
    if field in _MOMENTS:
        return co.FNOMIN * co.UNLOADED_RADIUS
    if field in _LENGTHS:
        return co.UNLOADED_RADIUS
    if field == 'omega':
        return co.LONGVL / co.UNLOADED_RADIUS
    return 1.0


def assert_same(co, s, a, label='', rel=1e-12):
    """Assert a scalar result ``s`` equals one element ``a`` of an array result."""
    for field in FLOAT_FIELDS:
        x = getattr(s, field)
        y = float(getattr(a, field))
        if math.isnan(x) or math.isnan(y):
            assert math.isnan(x) and math.isnan(y), (label, field, x, y)
            continue
        tol = rel * max(abs(x), abs(y), _scale(co, field))
        assert abs(x - y) <= tol, (label, field, x, y)
    assert bool(s.clamped) == bool(a.clamped), (label, 'clamped')
    assert bool(s.above_load_range) == bool(a.above_load_range), (label, 'above')


def element(result, i):
    return mf.MagicFormulaForces(*(np.reshape(f, -1)[i] for f in result))


def _coefficients():
    out = []
    for name, tire in TYRES.items():
        for mode in MODES:
            out.append((name, mode, False,
                        tire.replace({'evaluation_mode': mode}).coefficients))
        out.append((name, 111, True, tire.replace({'mirror': True}).coefficients))
    return out


COEFFICIENTS = _coefficients()
_CO_IDS = [f"{n}-{m}{'-mirror' if r else ''}" for n, m, r, _ in COEFFICIENTS]

# --- strategies -------------------------------------------------------------------
_slip = st.one_of(st.floats(-1.5, 1.5), st.sampled_from([0.0, -0.0, 1e-9, -1.0, 1.0]))
_alpha = st.one_of(st.floats(-math.pi / 2, math.pi / 2), st.sampled_from([0.0, 1e-9]))
_gamma = st.floats(-0.6, 0.6)
_load = st.one_of(st.floats(-500.0, 3.0), st.sampled_from([0.0, -0.0, 1e-6, 0.02]))
_mu = st.one_of(st.floats(0.0, 2.0), st.just(1.0))
_pres = st.one_of(st.none(), st.floats(-1.0, 2.0), st.just(0.0))
_speed = st.one_of(st.none(), st.floats(-60.0, 60.0),
                   st.sampled_from([0.0, -0.0, 1e-6, -1e-6, 0.5, 1.0, -1.0]))
_omega = st.one_of(st.none(), st.floats(-300.0, 300.0), st.just(0.0))
_case = st.tuples(_slip, _alpha, _gamma, _load, _mu, _pres, _speed, _omega)


def _scalar_args(co, case):
    k, a, g, fz_rel, mu, p_rel, v, om = case
    pressure = None if p_rel is None else p_rel * co.NOMPRES
    return (k, a, g, fz_rel * co.FNOMIN if fz_rel > 1e-3 or fz_rel <= 0.0 else fz_rel,
            mu, pressure, v, om)


@pytest.mark.parametrize('index', range(len(COEFFICIENTS)), ids=_CO_IDS)
@settings(max_examples=20, deadline=None)
@given(cases=st.lists(_case, min_size=1, max_size=10))
def test_scalar_equals_array(index, cases):
    """A batch evaluated by the array path equals element-by-element scalar calls."""
    _, _, _, co = COEFFICIENTS[index]
    args = [_scalar_args(co, c) for c in cases]
    singles = [mf.point(co, *a[:7], omega=a[7]) for a in args]
    cols = list(zip(*args))
    arrays = [np.array(c, dtype=float) for c in cols[:5]]
    pressure = np.array([0.0 if p is None else p for p in cols[5]])
    speed = np.array([co.LONGVL if v is None else v for v in cols[6]])
    omega = np.array([0.0 if w is None else w for w in cols[7]])
    batch = mf.array(co, *arrays, pressure, speed, omega=omega)
    for i, s in enumerate(singles):
        assert_same(co, s, element(batch, i), args[i])


@pytest.mark.parametrize('index', range(len(COEFFICIENTS)), ids=_CO_IDS)
@settings(max_examples=12, deadline=None)
@given(cases=st.lists(_case, min_size=1, max_size=6))
def test_uniform_parameters_equal_scalar(index, cases):
    """Uniform (scalar) friction, pressure, speed and omega give the scalar results."""
    _, _, _, co = COEFFICIENTS[index]
    args = [_scalar_args(co, c) for c in cases]
    mu, pressure, speed, omega = args[0][4:]
    cols = list(zip(*args))
    batch = mf.array(co, *(np.array(c, dtype=float) for c in cols[:4]), mu, pressure, speed,
                     omega=omega)
    for i, a in enumerate(args):
        s = mf.point(co, *a[:4], mu, pressure, speed, omega=omega)
        assert_same(co, s, element(batch, i), a)


EDGE = [
    (0.0, 0.0, 0.0, 1.0), (1e6, 0.0, 0.0, 1.0), (-1e6, 0.0, 0.0, 1.0), (1e7, 0.3, 0.1, 1.0),
    (0.1, math.pi / 2, 0.0, 1.0), (0.1, -math.pi / 2, 0.0, 1.0), (0.0, 2.0, 0.0, 1.0),
    (0.0, 0.1, math.pi / 2, 1.0), (0.0, 0.1, -3.0, 1.0), (-1.0, 0.0, 0.0, 1.0),
    (1.0, 0.2, 0.0, 1.0), (0.05, 0.05, 0.0, 0.0), (0.05, 0.05, 0.0, -0.0),
    (0.05, 0.05, 0.0, -1.0), (0.05, 0.05, 0.0, 1e-9), (0.05, 0.05, 0.0, 200.0),
    (0.05, 0.05, 0.0, 1e6), (1e300, -1e300, 1e300, 1e300),
]
SPEEDS = [None, 0.0, -0.0, 1e-12, 0.3, 1.0, -1.0, -30.0, 1e300, -1e300]
PRESSURES = [None, 0.0, -5.0, 1.0, 1e300]


@pytest.mark.parametrize('index', range(len(COEFFICIENTS)), ids=_CO_IDS)
def test_edge_cases_finite_and_equal(index):
    """
    Extreme but finite inputs: every float field finite, both paths equal.

    With the file's limits applied (use modes 1xx) the paths agree to 1e-12.  Without
    them (2xx) inputs such as p = 1000 NOMPRES or gamma = pi/2 drive MF terms like
    tan(alpha_r) (A54) near their poles, where the formula itself amplifies the
    ulp-level differences of libm and numpy's SIMD math: held to 1e-9 there.
    """
    _, mode, _, co = COEFFICIENTS[index]
    rel = 1e-12 if co.limits else 1e-9
    args = []
    for k, a, g, fz_rel in EDGE:
        for v in SPEEDS:
            for p in PRESSURES:
                for om in (None, 0.0, 50.0, -1e300):
                    args.append((k, a, g, fz_rel * co.FNOMIN, 1.0, p, v, om))
    for mu in (0.0, 1e-9, 1.0, 1e300):
        args.append((0.1, 0.1, 0.0, co.FNOMIN, mu, None, None, None))
    singles = [mf.point(co, *a[:7], omega=a[7]) for a in args]
    for a, s in zip(args, singles):
        assert all(math.isfinite(getattr(s, f)) for f in FLOAT_FIELDS), (a, s)
    cols = list(zip(*args))
    batch = mf.array(co, *(np.array(c, dtype=float) for c in cols[:5]),
                     np.array([0.0 if p is None else p for p in cols[5]]),
                     np.array([co.LONGVL if v is None else v for v in cols[6]]),
                     omega=np.array([0.0 if w is None else w for w in cols[7]]))
    for i, s in enumerate(singles):
        assert_same(co, s, element(batch, i), args[i], rel)


@pytest.mark.parametrize('index', range(len(COEFFICIENTS)), ids=_CO_IDS)
@settings(max_examples=50, deadline=None)
@given(st.tuples(*(st.floats(allow_nan=False, allow_infinity=False, width=64)
                   for _ in range(8))))
def test_any_finite_input_gives_finite_output(index, case):
    """
    No overflow, no NaN, no exception for any finite input.

    The two paths are also compared: to 1e-12 with the file's limits applied; with the
    limits off (2xx) the inputs reach alpha = gamma = pi/2 and loads of 100 FNOMIN,
    where MF terms such as tan(alpha_r) cancel at 1e9 times the result, so the
    comparison is only at 1e-6 of the field scale there.
    """
    _, _, _, co = COEFFICIENTS[index]
    k, a, g, fz, mu, p, v, om = case
    s = mf.point(co, k, a, g, fz, mu, p, v, omega=om)
    assert all(math.isfinite(getattr(s, f)) for f in FLOAT_FIELDS), (case, s)
    b = mf.array(co, k, a, g, fz, mu, p, v, omega=om)
    assert_same(co, s, element(b, 0), case, 1e-12 if co.limits else 1e-6)


@pytest.mark.parametrize('name', sorted(TYRES))
def test_nan_and_inf_are_isolated(name):
    co = TYRES[name].coefficients
    fz = co.FNOMIN
    kappa = np.array([0.05, np.nan, 0.05, 0.05, 0.05, 0.05, -0.02])
    alpha = np.array([0.02, 0.02, np.inf, 0.02, 0.02, 0.02, 0.01])
    gamma = np.array([0.0, 0.0, 0.0, -np.inf, 0.0, 0.0, 0.01])
    load = np.array([fz, fz, fz, fz, np.nan, fz, fz])
    speed = np.array([20.0, 20.0, 20.0, 20.0, 20.0, np.nan, 15.0])
    out = mf.array(co, kappa, alpha, gamma, load, 1.0, None, speed)
    for i in range(len(kappa)):
        e = element(out, i)
        if i in (1, 2, 3, 4, 5):
            assert all(math.isnan(getattr(e, f)) for f in FLOAT_FIELDS), i
            assert not e.clamped and not e.above_load_range
            s = mf.point(co, kappa[i], alpha[i], gamma[i], load[i], 1.0, None, speed[i])
            assert all(math.isnan(getattr(s, f)) for f in FLOAT_FIELDS), i
        else:
            s = mf.point(co, kappa[i], alpha[i], gamma[i], load[i], 1.0, None, speed[i])
            assert all(math.isfinite(getattr(s, f)) for f in FLOAT_FIELDS)
            assert_same(co, s, e, i)
    # a non-finite uniform parameter makes every element NaN
    out = mf.array(co, kappa, alpha, gamma, load, float('nan'))
    assert np.isnan(out.fx).all()


def test_bad_inputs_never_raise():
    co = TYRES['MagicFormula61_Parameters'].coefficients
    for bad in ('abc', None, object(), [1, 2], complex(1, 2)):
        s = mf.point(co, bad, 0.0, 0.0, 4000.0)
        assert math.isnan(s.fx)
    for bad in ('abc', None, object(), complex(1, 2), [[1], [2, 3]]):
        a = mf.array(co, bad, 0.0, 0.0, 4000.0)
        assert np.isnan(a.fx).all()
    a = mf.array(co, np.zeros(3), np.zeros(4), 0.0, 4000.0)   # not broadcastable
    assert np.isnan(a.fx).all() and np.shape(a.fx) == ()


@pytest.mark.parametrize('name', sorted(TYRES))
@pytest.mark.parametrize('fz', [0.0, -0.0, -100.0, -1e300])
def test_zero_or_negative_load_gives_zero_forces(name, fz):
    co = TYRES[name].coefficients
    for s in (mf.point(co, 0.1, 0.1, 0.05, fz), element(mf.array(co, 0.1, 0.1, 0.05, fz), 0)):
        for field in ('fx', 'fy', 'fz', 'mx', 'my', 'mz', 'fx0', 'fy0'):
            assert getattr(s, field) == 0.0, field


def test_broadcasting_shapes():
    co = TYRES['MagicFormula61_Parameters'].coefficients
    k = np.linspace(-0.2, 0.2, 5)[:, None]
    a = np.linspace(-0.1, 0.1, 3)[None, :]
    out = mf.array(co, k, a, 0.0, co.FNOMIN, 1.0, None, np.full((5, 3), 20.0))
    assert out.fx.shape == (5, 3) and out.clamped.shape == (5, 3)
    s = mf.point(co, float(k[4, 0]), float(a[0, 2]), 0.0, co.FNOMIN, 1.0, None, 20.0)
    assert_same(co, s, mf.MagicFormulaForces(*(f[4, 2] for f in out)))
    scalar_out = mf.array(co, 0.1, 0.0, 0.0, 4000.0)
    assert np.shape(scalar_out.fx) == ()


def test_large_batch_spans_several_chunks():
    co = TYRES['MagicFormula62_Parameters'].coefficients
    n = vectorised.CHUNK * 2 + 17
    rng = np.random.default_rng(3)
    k = rng.uniform(-0.5, 0.5, n)
    a = rng.uniform(-0.3, 0.3, n)
    out = mf.array(co, k, a, 0.02, co.FNOMIN)
    for i in (0, vectorised.CHUNK - 1, vectorised.CHUNK, n - 1):
        assert_same(co, mf.point(co, k[i], a[i], 0.02, co.FNOMIN), element(out, i), i)


def test_temperature_is_ignored():
    co = TYRES['MagicFormula61_Parameters'].coefficients
    assert (mf.point(co, 0.1, 0.1, 0.0, 4000.0, 1.0, None, 20.0, 300.0)
            == mf.point(co, 0.1, 0.1, 0.0, 4000.0, 1.0, None, 20.0, None))


# --- structure ---------------------------------------------------------------------
def test_result_field_order():
    assert mf.MagicFormulaForces._fields[:6] == ('fx', 'fy', 'fz', 'mx', 'my', 'mz')
    assert mf.MagicFormulaForces._fields[-2:] == ('clamped', 'above_load_range')
