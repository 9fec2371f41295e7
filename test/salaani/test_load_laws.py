"""
The float and the array form of each load law (eq 59-67, eq 1-2) agree, law by law.

:mod:`tire_model_ros.salaani.load_laws` writes every law twice, once a path: ``laws`` for
one load in plain ``math`` (the scalar path) and ``laws_array`` on arrays. They may differ
in the last bits only: the float form takes the peak-friction logarithm as ``log(a / b)``,
the array form as ``log(a) - log(b)``, and numpy's transcendental functions may round
otherwise than ``math``'s. The tolerance is ``REL`` of the law's value plus ``REL`` of the
law's largest magnitude over the loads drawn (for the laws that cross or touch zero).
"""

import ast
import inspect
import math
import textwrap

import numpy as np
import pytest
from tire_model_ros.salaani.coefficients import Coefficients, LAW_FIELDS, LAW_LOAD_MIN, SENS_FIELDS
from tire_model_ros.salaani.load_laws import laws, laws_array, LoadLaws

#: relative tolerance between the two forms of a law
REL = 1e-12


def _variants(presets):
    """Each preset, and the Goodyear tire with the branches the presets do not take."""
    gy = presets['goodyear_p225_60r16']
    out = dict(presets)
    out['log form'] = gy.replace({'cornering_stiffness.form': 'log',
                                  'cornering_stiffness.reference_load': 1000.0,
                                  'cornering_stiffness.c1': -0.3,
                                  'cornering_stiffness.c2': -1.2})
    out['sensitivities'] = gy.replace({
        'operating_point.pressure.cornering_stiffness': 0.05,
        'operating_point.pressure.longitudinal_stiffness': 0.3,
        'operating_point.temperature.trail': -1e-4,
        'operating_point.temperature.overturning_arm': 1e-5,
        'operating_point.speed.camber_stiffness': -2.0,
        'operating_point.speed.friction': -0.002})
    out['no load floor'] = gy.replace({'friction.load_floor': 0.0, 'friction.x.eta1': -0.02,
                                       'friction.y.eta1': -0.03})
    return out


def _loads(co, rng):
    """Random loads over the whole double range, dense around each law's break points."""
    spread = 10.0 ** rng.uniform(-320.0, 9.0, 400)
    inside = rng.uniform(10.0, 1.5 * co.load_max, 400)
    edges = [LAW_LOAD_MIN, co.load_max, co.load_floor, co.fz_ca, co.fz_ck, co.fz0]
    near = [e * (1.0 + d) for e in edges if e > 0.0 for d in (-1e-9, 0.0, 1e-9)]
    return np.concatenate([spread, inside, near, [5e-324, 1e-300, 1e9]])


@pytest.mark.parametrize('law', LoadLaws._fields)
def test_float_and_array_forms_of_each_law_agree(presets, law):
    rng = np.random.default_rng(sum(map(ord, law)))
    i = LoadLaws._fields.index(law)
    for name, tire in _variants(presets).items():
        co = tire.coefficients
        fz = _loads(co, rng)
        for road, dp, du, dt in ((1.0, 0.0, 0.0, 0.0), (0.4, 2e4, -15.0, 30.0),
                                 (1.7, -5e4, 25.0, -20.0)):
            arr = getattr(laws_array(co, fz.copy(), road, dp, du, dt), law)
            one = np.array([laws(co.law_flat, float(f), road, dp, du, dt)[i] for f in fz])
            arr = np.broadcast_to(arr, fz.shape)
            assert np.all(np.isfinite(one)) and np.all(np.isfinite(arr)), (law, name)
            tol = REL * np.abs(one) + REL * np.max(np.abs(one))
            bad = np.abs(arr - one) > tol
            assert not bad.any(), (f'{law} of {name} at road {road}, dp {dp}, du {du}, '
                                   f'dT {dt}: float {one[bad][:3].tolist()} '
                                   f'array {arr[bad][:3].tolist()} at '
                                   f'Fz {fz[bad][:3].tolist()} N')


def test_float_form_reads_and_writes_by_field_name(presets):
    """Its positional unpacking and result are the named coefficients and LoadLaws."""
    tree = ast.parse(textwrap.dedent(inspect.getsource(laws)))
    unpacks = {ast.unparse(n.value): tuple(t.id for t in n.targets[0].elts)
               for n in ast.walk(tree)
               if isinstance(n, ast.Assign) and isinstance(n.targets[0], ast.Tuple)}
    assert unpacks['law_flat'] == LAW_FIELDS and unpacks['sens'] == SENS_FIELDS
    returned = tree.body[0].body[-1].value.elts
    assert tuple(e.id for e in returned) == ('mux', 'muy', 'dx', 'dy', 'ca', 'ck', 'tz',
                                             'tx', 'cg')
    assert len(returned) == len(LoadLaws._fields)
    for tire in _variants(presets).values():
        co = tire.coefficients
        named = {**co._asdict(), **co.guards._asdict(),
                 'sens': tuple(getattr(co, f) for f in SENS_FIELDS)}
        assert co.law_flat == tuple(named[f] for f in LAW_FIELDS)
        assert set(SENS_FIELDS) <= set(Coefficients._fields)


def test_float_form_is_the_scalar_paths_laws(presets):
    """The scalar path reports the float form's laws: no law is written in point.py."""
    from tire_model_ros import evaluate
    tire = presets['goodyear_p225_60r16']
    for fz in (800.0, 4000.0, 2.5 * tire['load_range'][1]):
        out = evaluate(tire, 0.05, 0.1, 0.0, fz, road_friction_scale=0.8)
        law = LoadLaws(*laws(tire.coefficients.law_flat, fz, 0.8))
        assert (out.mu_peak_x, out.mu_peak_y, out.cornering_stiffness,
                out.longitudinal_stiffness, out.trail, out.overturning_arm,
                out.camber_stiffness) == (law.mu_px, law.mu_py, law.c_alpha, law.c_kappa,
                                          law.trail, law.arm, law.c_gamma)
        assert math.isfinite(law.decay_x) and math.isfinite(law.decay_y)
