"""Presets: shipped, valid, and converted to SI correctly from the published US units."""

import subprocess
import sys

from conftest import ROOT
import numpy as np
import pytest
from tire_model_ros import DEFAULT_PRESET, evaluate, list_presets, load_preset, TireParameters
import yaml

LBF = 4.44822  # N per lbf, to the precision the issue states
FT_LBF = 1.35582  # N m per ft lbf
DATA = ROOT / 'data' / 'salaani-2007-tire-parameters.yaml'
NAMES = ['goodyear_p225_60r16', 'bridgestone_p255_35r18', 'bridgestone_p225_40r18',
         'continental_p265_70r17']


def us_unit_tire(t):
    """Return the published tire in its own US units, read straight from the data file."""
    return TireParameters.from_dict({
        'load_range': [0.0, t['fz_max']],
        'friction': {'nominal_load': t['fz0'], 'load_floor': t['fz0'],
                     'x': {'peak': t['mu_x0'], 'eta1': t['eta_x1'], 'eta2': t['eta_x2'],
                           'decay': [t['dx1'], t['dx2'], t['dx3']],
                           'sliding_factor': t['eps_sx']},
                     'y': {'peak': t['mu_y0'], 'eta1': t['eta_y1'], 'eta2': t['eta_y2'],
                           'decay': [t['dy1'], t['dy2'], t['dy3']],
                           'sliding_factor': t['eps_sy']}},
        'cornering_stiffness': {'form': 'ratio', 'saturation': t['c_alpha_m'],
                                'reference_load': t['fz_c_alpha_m'], 'c1': t['c1'],
                                'c2': t['c2']},
        'longitudinal_stiffness': {'reference': t['c_kappa_m'],
                                   'reference_load': t['fz_c_kappa_m'], 'exponent': t['n']},
        'aligning_moment': {'trail': [-t['tz1'], -t['tz2']], 'm1': t['m1'],
                            'eccentricity': 0.0},
        'overturning_moment': {'arm': [t['tx1'], t['tx2'], t['tx3']]},
        'camber': {'stiffness': [t['cg1'], t['cg2']]},
        'ply_steer': t['plysteer'],
    }), t['eps_x']


@pytest.mark.parametrize('name', NAMES)
def test_si_preset_equals_us_model_times_unit_factors(name):
    raw = yaml.safe_load(DATA.read_text())['tires'][name]
    us, eps_x_ft = us_unit_tire(raw)
    # eccentricity is a length (ft), which the US model's schema bound (m) cannot hold
    # for every unit system; compare it separately below, the rest exactly.
    # the load range may end below the tested fz_max (physical_range): the unit
    # conversion of the laws is checked over the whole tested range
    si = load_preset(name)
    si = si.replace({'aligning_moment.eccentricity': 0.0,
                     'load_range': [si.load_range[0], raw['fz_max'] * 4.4482216152605]})
    rng = np.random.default_rng(3)
    kappa = rng.uniform(-0.5, 1.0, 400)
    alpha = rng.uniform(-0.6, 0.6, 400)
    gamma = rng.uniform(-0.1, 0.1, 400)
    fz_n = rng.uniform(500.0, raw['fz_max'] * 4.448, 400)
    a = evaluate(si, kappa, alpha, gamma, fz_n)
    b = evaluate(us, kappa, alpha, gamma, fz_n / 4.4482216152605)
    for f in ('fx', 'fy', 'fz'):
        np.testing.assert_allclose(getattr(a, f), getattr(b, f) * LBF, rtol=2e-6, atol=1e-9)
    for m in ('mx', 'mz'):
        np.testing.assert_allclose(getattr(a, m), getattr(b, m) * FT_LBF, rtol=2e-6,
                                   atol=1e-9)
    assert load_preset(name)['aligning_moment.eccentricity'] == pytest.approx(
        eps_x_ft * 0.3048, rel=1e-15)


def test_presets_shipped_and_default():
    assert set(NAMES) | {DEFAULT_PRESET} == set(list_presets())
    default, goodyear = load_preset(), load_preset('goodyear_p225_60r16')
    assert default.replace({'name': 'x', 'source': ''}) == goodyear.replace(
        {'name': 'x', 'source': ''})


def test_conversion_script_reproduces_shipped_presets(tmp_path):
    subprocess.run([sys.executable, str(ROOT / 'scripts' / 'convert_salaani_2007.py'),
                    str(DATA), str(tmp_path)], check=True, capture_output=True)
    for name in NAMES + ['default']:
        shipped = (ROOT / 'config' / 'tires' / f'{name}.yaml').read_text()
        assert (tmp_path / f'{name}.yaml').read_text() == shipped, name


def test_unknown_preset_names_known_ones():
    with pytest.raises(Exception, match='unknown preset.*goodyear_p225_60r16'):
        load_preset('michelin')


@pytest.mark.parametrize('name', NAMES)
def test_every_preset_keeps_its_sliding_friction_inside_its_load_range(name):
    """D <= 0.75 over the range: a locked wheel keeps a quarter of its peak (issue 21)."""
    tire = load_preset(name)
    lo, hi = tire.load_range
    fz = np.linspace(lo, hi, 1001)
    for d in 'xy':
        d1, d2, d3 = tire[f'friction.{d}.decay']
        assert ((d1 * fz + d2) * fz + d3).max() <= 0.75 + 1e-9, d


def test_the_continental_brakes_at_any_load():
    """Was Fx = -162 N at 10 kN and 0 N at 12 kN (D = 1.43 at the old top, 13.3 kN)."""
    out = subprocess.run([sys.executable, '-m', 'tire_model_ros.cli.main', 'eval', '--preset',
                          'continental_p265_70r17', '--fz', '7000,10000,12000', '--kappa',
                          '1.0', '--format', 'json'], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    rows = yaml.safe_load(out.stdout)
    assert [r['fz'] for r in rows] == [7000.0, 10000.0, 12000.0]
    for r in rows:
        assert -r['Fx'] > 0.2 * r['fz'], r          # SAE: braking force backwards
