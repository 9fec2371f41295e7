"""
Every tire parameter set the validation accepts gives finite output (issue 14, item 4).

Sets are drawn from the presets with one to all of their fields moved anywhere in the
field's own range: its edges, just inside them, and values spread over every magnitude.
A set the validation refuses must be refused with a ParameterError that names a tire
parameter (or a law of them); a set it accepts must give finite forces and moments at
every finite input, on the scalar and on the array path, at any accepted operating point.
Values outside a field's range (just beyond an edge, +-inf, NaN, 1e+-300, wrong types)
must be refused, naming that field.
"""

import math

from hypothesis import assume, given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
import pytest
from tire_model_ros import evaluate, list_presets, load_preset, ParameterError
from tire_model_ros.salaani.schema import SCHEMA

#: extreme values overflow inside the laws on the way to a finite (clipped) result
pytestmark = [pytest.mark.filterwarnings('ignore:overflow encountered:RuntimeWarning'),
              pytest.mark.filterwarnings('ignore:invalid value encountered:RuntimeWarning')]
PRESETS = {name: load_preset(name) for name in list_presets()}
NUMERIC = [f for f in SCHEMA if f.kind in ('float', 'floats')]
SETTINGS = settings(max_examples=200, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow, HealthCheck.filter_too_much])
finite = st.floats(allow_nan=False, allow_infinity=False)


def _values_in(low, high, strict):
    """Numbers in the closed or open interval: the edges, next to them, every magnitude."""
    lo = math.nextafter(low, math.inf) if strict else low
    hi = math.nextafter(high, -math.inf) if strict else high
    edges = [lo, hi, math.nextafter(lo, math.inf), math.nextafter(hi, -math.inf)]
    if lo <= 0.0 <= hi:
        edges += [0.0, 5e-324, -5e-324, 1e-300, -1e-300]
    inside = [v for v in edges if lo <= v <= hi]

    def magnitude(sign_exp):
        sign, exponent = sign_exp
        return sign * 10.0 ** exponent
    spread = st.tuples(st.sampled_from([-1.0, 1.0]), st.floats(-300.0, 9.0)).map(
        magnitude).filter(lambda v: lo <= v <= hi)
    return st.one_of(st.sampled_from(inside), st.floats(lo, hi), spread)


def _field_value(field):
    if field.kind == 'float':
        return _values_in(field.low, field.high, field.strict)
    return st.lists(_values_in(field.low, field.high, field.strict),
                    min_size=field.length, max_size=field.length)


@st.composite
def moved_sets(draw, max_fields=None):
    base = draw(st.sampled_from(sorted(PRESETS)))
    fields = draw(st.lists(st.sampled_from(NUMERIC), min_size=1,
                           max_size=max_fields or len(NUMERIC), unique_by=lambda f: f.name))
    changes = {f.name: draw(_field_value(f)) for f in fields}
    if draw(st.booleans()):
        changes['cornering_stiffness.form'] = draw(st.sampled_from(['log', 'ratio']))
    return PRESETS[base], changes


def _named_tire_parameter(exc):
    """Tell whether the error names a tire parameter or a law of them (tire.<section>)."""
    name = exc.name
    if not name.startswith('tire.'):
        return False
    stem = name[len('tire.'):]
    return stem in SCHEMA.by_name or any(f.startswith(stem + '.') for f in SCHEMA.by_name)


OUTPUTS = [f for f in evaluate(PRESETS['default'], 0.0, 0.0, 0.0, 1.0)._fields
           if f not in ('clamped', 'above_load_range')]


def _assert_finite(out, where):
    for name in OUTPUTS:
        value = np.asarray(getattr(out, name), dtype=float)
        if name == 'sigma':   # +inf is the locked wheel's combined slip, by definition
            assert not np.isnan(value).any() and (value >= 0).all(), (name, value, where)
        else:
            assert np.isfinite(value).all(), (name, value, where)


inputs = st.tuples(finite, finite, finite, finite)
physical = st.tuples(st.floats(-50.0, 1.0), st.floats(-1.6, 1.6), st.floats(-1.0, 1.0),
                     st.floats(0.0, 1e5))
operating = st.fixed_dictionaries({
    'road_friction_scale': st.one_of(st.sampled_from([math.nextafter(0.0, 1.0), 1.0,
                                                      math.nextafter(10.0, 0.0)]),
                                     st.floats(1e-300, 10.0, exclude_max=True)),
    'pressure': st.one_of(st.none(), st.sampled_from([0.0, 1e7]), st.floats(0.0, 1e7)),
    'speed': st.one_of(st.none(), st.sampled_from([-1000.0, 0.0, 1000.0]),
                       st.floats(-1000.0, 1000.0)),
    'temperature': st.one_of(st.none(), st.sampled_from([0.0, 1000.0]),
                             st.floats(0.0, 1000.0)),
})


@SETTINGS
@given(moved_sets(), st.lists(st.one_of(inputs, physical), min_size=1, max_size=8),
       operating)
def test_every_accepted_set_gives_finite_output_everywhere(tire_changes, rows, point):
    tire, changes = tire_changes
    try:
        moved = tire.replace(changes)
    except ParameterError as exc:
        assert _named_tire_parameter(exc), (str(exc), changes)
        assume(False)   # refused, and said which parameter: nothing more to check
    for row in rows:
        _assert_finite(evaluate(moved, *row, **point), (changes, row, point))
    arrays = [np.array(col) for col in zip(*rows)]
    _assert_finite(evaluate(moved, *arrays, **point), (changes, rows, point))


@SETTINGS
@given(moved_sets(max_fields=2), physical)
def test_one_or_two_fields_at_their_edges(tire_changes, row):
    """The same with few fields moved: most such sets are accepted, so most are evaluated."""
    tire, changes = tire_changes
    try:
        moved = tire.replace(changes)
    except ParameterError as exc:
        assert _named_tire_parameter(exc), (str(exc), changes)
        return
    _assert_finite(evaluate(moved, *row), (changes, row))
    _assert_finite(evaluate(moved, *(np.array([v, v]) for v in row)), (changes, row))


def _beyond(field):
    """Values outside the field's range, or not numbers at all."""
    out = [math.nan, math.inf, -math.inf, 'abc', True, None]
    for edge, step in ((field.low, -math.inf), (field.high, math.inf)):
        if edge is None:
            continue
        out.append(edge if field.strict else math.nextafter(edge, step))
        out.append(edge - 1e-9 * max(1.0, abs(edge)) if step < 0
                   else edge + 1e-9 * max(1.0, abs(edge)))
        out.append(-1e300 if step < 0 else 1e300)
    return out


@pytest.mark.parametrize('field', NUMERIC, ids=lambda f: f.name)
def test_values_outside_a_fields_range_are_refused_naming_it(field):
    tire = PRESETS['default']
    for bad in _beyond(field):
        value = bad if field.kind == 'float' or isinstance(bad, str) or bad is None \
            else [bad] * field.length
        with pytest.raises(ParameterError) as err:
            tire.replace({field.name: value})
        assert err.value.name == field.label, (field.name, bad, str(err.value))
        assert str(err.value).startswith(f'{field.label} = '), str(err.value)


def _sections():
    out = {}
    for f in SCHEMA:
        if f.kind in ('float', 'floats') or f.name == 'cornering_stiffness.form':
            out.setdefault(f.name.rsplit('.', 1)[0] if '.' in f.name else f.name,
                           []).append(f)
    return out


def _edges(field, own):
    lo = math.nextafter(field.low, math.inf) if field.strict else field.low
    hi = math.nextafter(field.high, -math.inf) if field.strict else field.high
    return sorted({v for v in (lo, hi, 0.0, 1.0, own) if lo <= v <= hi})


SECTIONS = _sections()
INPUTS = [(0.0, 0.0, 0.0, 4000.0), (0.1, 0.1, 0.02, 4000.0), (1.0, -0.4, -0.1, 9000.0),
          (-0.3, 1.5, 0.3, 500.0), (0.05, -0.02, 0.0, 1e-3), (0.5, 0.5, 0.0, 1e5)]


@pytest.mark.parametrize('section', sorted(SECTIONS))
def test_joint_edges_of_each_law_are_refused_or_finite_on_both_paths(section):
    """
    Every field of one law at once at the edges of its range (and 0, 1, its own value).

    A law misbehaves at a combination of edges (a reference load next to 0 with an
    exponent of 0), which random sampling of single fields rarely reaches.
    """
    import itertools
    import random
    import warnings
    tire = PRESETS['default']
    dims = []
    for f in SECTIONS[section]:
        own = tire[f.name]
        if f.kind == 'choice':
            dims.append([(f.name, None, c) for c in f.choices])
        elif f.kind == 'float':
            dims.append([(f.name, None, v) for v in _edges(f, own)])
        else:
            dims += [[(f.name, i, v) for v in _edges(f, own[i])] for i in range(f.length)]
    combos = list(itertools.product(*dims))
    if len(combos) > 150:
        combos = random.Random(section).sample(combos, 150)
    # and each dimension alone at its edges, the others at the tire's own values
    own = [next(d for d in dim if d[2] == (tire[d[0]] if d[1] is None else
                                           tire[d[0]][d[1]])) for dim in dims]
    combos += [tuple(own[:j]) + (v,) + tuple(own[j + 1:])
               for j, dim in enumerate(dims) for v in dim]
    k, a, g, fz = (np.array(col) for col in zip(*INPUTS))
    accepted = 0
    for combo in combos:
        changes = {}
        for name, index, value in combo:
            if index is None:
                changes[name] = value
            else:
                changes.setdefault(name, list(tire[name]))[index] = value
        try:
            moved = tire.replace(changes)
        except ParameterError as exc:
            assert _named_tire_parameter(exc), (str(exc), changes)
            continue
        accepted += 1
        with warnings.catch_warnings():
            warnings.simplefilter('ignore', RuntimeWarning)
            arr = evaluate(moved, k, a, g, fz)
        _assert_finite(arr, changes)
        for i, row in enumerate(INPUTS):
            one = evaluate(moved, *row)
            _assert_finite(one, (changes, row))
            for name in OUTPUTS:
                x, y = getattr(one, name), float(getattr(arr, name)[i])
                assert x == y or math.isclose(x, y, rel_tol=1e-9, abs_tol=1e-9), (
                    name, x, y, changes, row)
    assert accepted, f'no set of section {section} was accepted'
