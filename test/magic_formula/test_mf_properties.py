"""
Every coefficient set the checks accept gives finite outputs, everywhere.

Hypothesis draws coefficient sets: one of the five example tyres with a handful of its
coefficients replaced by values anywhere in their fields' ranges (often at the ends), in
any evaluation mode, mirrored or not. A set the schema or the rules refuse is discarded
(that refusal is the other half of the guarantee); a set they accept must give a finite
value in every float output, from both paths, at every finite operating point: slips up
to the numerical envelope and beyond, slip angles and inclinations past pi/2, loads from 0
to far above 100 FNOMIN, standstill, reverse, any pressure and road friction the
operating point accepts.
"""

import math

from fixtures import mf_data as D
from hypothesis import given, HealthCheck, settings
from hypothesis import strategies as st
import numpy as np
from tire_model_ros import load_tire, ParameterError
from tire_model_ros.magic_formula import MODEL
from tire_model_ros.magic_formula.results import FLOAT_FIELDS

BASES = [load_tire(D.tir_path(stem)).to_flat() for stem in D.TYRES]
NUMERIC = [f for f in MODEL.schema if f.kind == 'float']


@st.composite
def coefficient_sets(draw):
    """Return (the base tyre's index, the changed values)."""
    base = draw(st.sampled_from(range(len(BASES))))
    values = dict(BASES[base])
    changes = {}
    for field in draw(st.lists(st.sampled_from(NUMERIC), min_size=1, max_size=12,
                               unique_by=lambda f: f.name)):
        lo, hi = field.low, field.high
        if field.strict:
            lo, hi = math.nextafter(lo, math.inf), math.nextafter(hi, -math.inf)
        scaled = st.floats(-10.0, 10.0).map(
            lambda x, v=values[field.name], lo=lo, hi=hi: min(max(x * v, lo), hi))
        value = draw(st.one_of(
            st.floats(lo, hi), st.sampled_from([lo, hi, 0.0 if lo <= 0.0 <= hi else lo]),
            scaled))
        changes[field.name] = value
    changes['evaluation_mode'] = draw(st.sampled_from([111, 121, 211, 221]))
    changes['mirror'] = draw(st.booleans())
    return base, changes


def _inputs(p):
    fz0 = p['FNOMIN']
    k = [0.0, 0.05, -0.3, 1.0, -1.0, 3.0, 1e6, -1e7, 1e300]
    a = [0.0, 0.1, -0.4, 1.2, math.pi / 2, -2.0, 1e300]
    g = [0.0, 0.05, -0.3, math.pi / 2, 3.0, -1e300]
    f = [0.0, 1e-300, 1e-6, 0.02 * fz0, fz0, p['FZMAX'], 100.0 * fz0, 1e3 * fz0, 1e300]
    rows = []
    for i in range(max(map(len, (k, a, g, f))) * 3):
        rows.append((k[i % len(k)], a[(i * 5) % len(a)], g[(i * 7) % len(g)],
                     f[(i * 3) % len(f)]))
    return rows


OPERATING = [(1.0, None, None), (1.0, None, 0.0), (0.3, 1e5, -12.0), (10.0, 1e7, 1e-9),
             (1e-6, 1.0, 1000.0), (1.0, None, -1000.0), (2.0, 0.0, 0.4)]


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.filter_too_much,
                                                                  HealthCheck.too_slow])
@given(coefficient_sets(), st.lists(st.tuples(*(st.floats(-1e308, 1e308) for _ in range(4))),
                                    max_size=4))
def test_accepted_sets_give_finite_outputs(drawn, extra):
    base, changes = drawn
    values = {**BASES[base], **changes}
    try:
        tire = MODEL.schema.validate(values)
        MODEL.check(tire)
    except ParameterError:
        return  # refused: the checks' half of the guarantee
    co = MODEL.coefficients(tire)
    rows = _inputs(tire) + list(extra)
    k, a, g, f = (np.array(c) for c in zip(*rows))
    for road, pressure, speed in OPERATING:
        batch = MODEL.array(co, k, a, g, f, road, pressure, speed, None)
        for name in FLOAT_FIELDS:
            column = np.asarray(getattr(batch, name))
            bad = ~np.isfinite(column)
            assert not bad.any(), (D.TYRES[base], changes, name, road, pressure, speed,
                                   [rows[i] for i in np.flatnonzero(bad)][:3])
        for i in range(0, len(rows), 5):
            one = MODEL.point(co, *rows[i], road, pressure, speed, None)
            for name in FLOAT_FIELDS:
                assert math.isfinite(getattr(one, name)), (D.TYRES[base], changes, name,
                                                           rows[i], road, pressure, speed)


def test_a_pressure_range_below_a_kilopascal_is_refused():
    """Hypothesis found PRESMAX = 5e-324 accepted, then every force NaN (mode 111)."""
    tire = load_tire(D.tir_path('FSAE_Defaults'))
    try:
        tire.replace({'PRESMIN': 0.0, 'PRESMAX': 5e-324, 'evaluation_mode': 111})
    except ParameterError as exc:
        assert 'PRESMAX' in str(exc) and '5e-324' in str(exc) and '1000' in str(exc)
    else:
        raise AssertionError('PRESMAX = 5e-324 was accepted')
    assert tire.replace({'PRESMIN': 0.0, 'PRESMAX': 1e3})['PRESMAX'] == 1e3
