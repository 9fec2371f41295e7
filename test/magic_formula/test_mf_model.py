"""
The Magic Formula as a model of the registry: .tir files as tire files, the schema, the rules.

A ``.tir`` path is a tire file like a YAML one (``load_tire``, ``TireParameters.from_file``);
every coefficient is a ``tire.*`` field with a finite range; the rules across coefficients
refuse degenerate sets with one line naming the coefficient, its value and the rule, and
warn about unusual ones; a file that is not a ``.tir`` is one line, never a traceback.
"""

import io
import json
import math

from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, list_models, load_tire, ParameterError, TireParameters
from tire_model_ros.cli.main import main as cli
from tire_model_ros.core.common_parameters import COMMON_FIELDS
from tire_model_ros.magic_formula import MODEL, read_tir
import yaml

MF61 = D.tir_path('MagicFormula61_Parameters')
CHRONO = sorted(D.CHRONO.glob('*.tir'))


@pytest.fixture(scope='module')
def mf61():
    return load_tire(MF61)


def test_a_tir_path_is_a_tire_file(mf61):
    assert 'magic_formula' in list_models()
    assert mf61.model_name == 'magic_formula' and mf61.model is MODEL
    assert mf61.name == 'MagicFormula61_Parameters' and mf61['source'] == str(MF61)
    assert TireParameters.from_file(MF61) == mf61
    assert MODEL.handles_low_speed
    assert mf61.load_range == (mf61['FZMIN'], mf61['FZMAX'])


def test_the_file_values_are_the_fields(mf61):
    tir = read_tir(MF61)
    p = tir.parameters
    for name in ('FNOMIN', 'PDY1', 'PKY1', 'QSY1', 'LMUY', 'FZMAX', 'Q_RA1'):
        assert mf61[name] == p[name]
    # the common geometry fields hold the file's radius, stiffness and damping
    assert mf61['geometry.unloaded_radius'] == p['UNLOADED_RADIUS'] == 0.3943
    assert mf61['geometry.vertical_stiffness'] == p['VERTICAL_STIFFNESS']
    assert mf61['geometry.vertical_damping'] == p['VERTICAL_DAMPING']
    assert mf61['FITTYP'] == 61 and mf61['TYRESIDE'] == 'RIGHT' and not mf61['mirror']
    assert 'UNLOADED_RADIUS' not in MODEL.schema and 'PDY1' in MODEL.schema


def test_the_suffix_is_read_in_any_case(mf61, tmp_path):
    upper = tmp_path / 'TYRE.TIR'
    upper.write_bytes(MF61.read_bytes())
    assert load_tire(upper).coefficients == mf61.coefficients


def test_yaml_round_trip(mf61, tmp_path):
    path = tmp_path / 'mf61.yaml'
    mf61.to_yaml(path)
    again = TireParameters.from_yaml(path)
    assert again == mf61
    a = evaluate(mf61, np.array([0.05, -0.1]), 0.03, 0.01, 5000.0)
    b = evaluate(again, np.array([0.05, -0.1]), 0.03, 0.01, 5000.0)
    assert all(np.array_equal(x, y) for x, y in zip(a, b))
    assert yaml.safe_load(path.read_text())['tire']['model'] == 'magic_formula'


def test_every_numeric_field_has_a_finite_range():
    fields = [f for f in MODEL.schema if f.numeric]
    assert len(MODEL.schema) > 200
    for f in fields:
        assert f.low is not None and f.high is not None, f.name
        assert math.isfinite(f.low) and math.isfinite(f.high), f.name
    common = {f.name for f in COMMON_FIELDS}
    assert common <= set(MODEL.schema.names())


@pytest.mark.parametrize('name,value,rule', [
    ('PDY1', 1e9, 'must satisfy -10000 <= value <= 10000'),
    ('FNOMIN', 0.0, 'must satisfy 1 <= value <= 1e6'),
    ('PDY1', 'abc', 'must be a number'),
    ('PDY1', float('nan'), 'must be finite'),
    ('QSY7', -1.0, 'must satisfy 0 <= value <= 5'),
])
def test_a_coefficient_change_is_checked(mf61, name, value, rule):
    with pytest.raises(ParameterError) as info:
        mf61.replace({name: value})
    assert info.value.name == f'tire.{name}' and rule in str(info.value)
    assert '\n' not in str(info.value)


def test_a_cornering_stiffness_of_the_wrong_sign_is_warned(mf61):
    changed = mf61.replace({'PKY1': 15.0})
    assert any(w.startswith('tire.PKY1 = 15.0') and 'opposes the slip angle' in w
               for w in changed.warnings)


def test_a_misspelt_coefficient_has_a_did_you_mean(mf61):
    with pytest.raises(ParameterError, match='tire.PDY11.*did you mean tire.PDY1'):
        mf61.replace({'PDY11': 1.0})


@pytest.mark.parametrize('change,name,words', [
    ({'FZMIN': 20000.0}, 'tire.FZMIN', 'must be <= FZMAX = 18000: an empty load range'),
    ({'ALPMIN': 1.0}, 'tire.ALPMIN', 'must be <= ALPMAX = 0.96: an empty slip angle'),
    ({'PRESMIN': 5e5}, 'tire.PRESMIN', 'an empty pressure range'),
    ({'geometry.unloaded_radius': 0.0}, 'tire.geometry.unloaded_radius',
     'needs the .tir UNLOADED_RADIUS'),
    ({'geometry.vertical_stiffness': 0.0}, 'tire.geometry.vertical_stiffness',
     'VERTICAL_STIFFNESS'),
    ({'Q_FZ2': 1e4}, 'tire.Q_FZ2', 'no real Q_FZ1'),
    ({'PCY1': 0.0}, 'tire.PCY1', 'the shape factor C = 0 must be > 0 (4.E21)'),
    ({'QCZ1': -1.0}, 'tire.QCZ1', '4.E41'),
    ({'PDY2': -0.9}, 'tire.PDY1', 'the peak friction mu_y (4.E23) vanishes'),
    ({'PDX1': 0.0, 'PDX2': 0.0}, 'tire.PDX1', 'mu_x'),
    ({'PKY5': -10.0}, 'tire.PKY2', '4.E25 divides by it'),
    ({'PPY2': -5.0, 'PRESMIN': 1e5}, 'tire.PPY2', 'the load of the K_ya peak'),
    ({'PPX3': -4.0, 'PRESMIN': 1e5, 'PRESMAX': 4e5}, 'tire.PPX3', 'mu_x'),
    ({'rolling_resistance.c0': 0.01}, 'tire.rolling_resistance.c0',
     'its rolling resistance is its own My'),
    ({'FITTYP': 7}, 'tire.FITTYP', 'must be one of 5, 6, 21'),
    ({'evaluation_mode': 113}, 'tire.evaluation_mode', 'the units digit must be 1 or 2'),
    ({'evaluation_mode': 131}, 'tire.evaluation_mode', 'the tens digit must be 1'),
])
def test_degenerate_sets_are_refused(mf61, change, name, words):
    with pytest.raises(ParameterError) as info:
        mf61.replace(change)
    assert info.value.name == name, str(info.value)
    assert words in str(info.value) and '\n' not in str(info.value)


def test_several_problems_are_one_line_naming_each(mf61):
    with pytest.raises(ParameterError) as info:
        mf61.replace({'PCX1': 0.0, 'PCY1': 0.0, 'QCZ1': 0.0})
    text = str(info.value)
    assert text.startswith('tire.PCX1 = 0.0') and '(and 2 more: tire.PCY1 = 0.0' in text
    assert 'tire.QCZ1' in text and '\n' not in text


def test_unusual_sets_are_warned():
    mf52 = load_tire(D.tir_path('MagicFormula52_Parameters'))
    assert any(w.startswith('tire.PEX1') and 'Ex reaches 1.711 > 1 at Fz = 20470 N' in w
               for w in mf52.warnings)
    assert any('coefficients are not in the file' in w for w in mf52.warnings)
    hmmwv = load_tire(D.CHRONO / 'hmmwv__tire__HMMWV_Pac02Tire.tir')
    text = '\n'.join(hmmwv.warnings)
    assert 'FITTYP missing: taken as MF 5.2' in text
    assert 'unknown key [LONGITUDINAL_COEFFICIENTS] PTX4 (line 123), did you mean PTX3?' in text
    assert 'tire.PKX1' in text and 'K_xk (4.E15) is <= 0' in text


def test_the_defaulted_coefficients_are_listed(mf61):
    defaulted = mf61['file.defaulted']
    assert defaulted and all(name in MODEL.schema for name in defaulted)
    tir = read_tir(MF61)
    assert 'Q_CAM1' in defaulted and 'Q_CAM1' in tir.defaulted   # MF 6.2 only
    assert 'PDY1' not in defaulted


def test_describe(mf61):
    lines = dict(MODEL.describe(mf61.to_flat()))
    assert lines['version'] == 'MF 6.1 (FITTYP 61)'
    assert lines['evaluation mode'].startswith('111 (limits and low-speed model on')
    assert lines['tyre side'] == 'RIGHT (mirror: no)'
    assert lines['defaulted'].startswith(f"{len(mf61['file.defaulted'])}: ")


@pytest.mark.parametrize('path', CHRONO, ids=[p.name for p in CHRONO])
def test_every_chrono_tir_loads(path):
    """Every .tir under projectchrono/chrono data/vehicle loads, checked, and evaluates."""
    tire = load_tire(path)
    assert tire['FITTYP'] in (5, 6, 21, 61, 62)
    fz = tire['FNOMIN']
    out = evaluate(tire, 0.05, 0.05, 0.01, fz, speed=15.0)
    assert all(math.isfinite(v) for v in out[:-2])
    assert out.fx < 0.0 and out.fy < 0.0      # braking, wheel moving to its right (SAE)


def test_chrono_files_present():
    assert len(CHRONO) == 15


@pytest.mark.parametrize('content', [
    b'', b'\x00\x01binary\xff', 'tire:\n  name: x\n', '{"FNOMIN": 4000}',
    'just some text\nof no kind\n', '[MODEL]\nFITTYP = 7\nFNOMIN = 4000\n',
    "[UNITS]\nANGLE = 'deg'\n[VERTICAL]\nFNOMIN = 4000\n",
])
def test_not_a_tir_file_is_one_line(tmp_path, content):
    path = tmp_path / 'bad.tir'
    path.write_bytes(content if isinstance(content, bytes) else content.encode())
    with pytest.raises(ParameterError) as info:
        load_tire(path)
    assert info.value.name == 'tire' and str(path) in str(info.value)
    assert '\n' not in str(info.value)


def test_a_missing_tir_file_is_one_line(tmp_path):
    with pytest.raises(ParameterError, match='cannot be read'):
        load_tire(tmp_path / 'none.tir')


def test_a_value_out_of_range_in_a_file_names_the_file(tmp_path):
    path = tmp_path / 'wide.tir'
    path.write_text(MF61.read_text().replace('=    1.0085 ', '=    20000 '))
    with pytest.raises(ParameterError) as info:
        load_tire(path)
    assert info.value.name == 'tire.PDY1' and f'(in {path})' in str(info.value)


def test_eval_of_a_bad_tir_exits_2_with_one_line(tmp_path, capsys):
    path = tmp_path / 'bad.tir'
    path.write_text('tire:\n  name: not a tir\n')
    assert cli(['eval', '--tire', str(path)]) == 2
    err = capsys.readouterr().err
    assert err.count('\n') == 1 and 'Traceback' not in err and 'bad.tir' in err


def test_eval_takes_a_tir(monkeypatch):
    out = io.StringIO()
    monkeypatch.setattr('sys.stdout', out)
    assert cli(['eval', '--tire', str(MF61), '--alpha-deg', '3', '--format', 'json']) == 0
    (row,) = json.loads(out.getvalue())
    tire = load_tire(MF61)
    ref = evaluate(tire, 0.0, math.radians(3.0), 0.0, 4000.0)
    assert row['Fy'] == pytest.approx(ref.fy, rel=1e-12)   # --convention sae, the default
    assert row['Fz'] == -4000.0   # SAE: z down, the road pushes up


def test_a_value_refused_after_unit_conversion_names_the_unit(tmp_path):
    """Issue 23, item 9: ``LENGTH = 'inch'`` was refused as ``INFLPRES = 4.03e8`` alone."""
    text = D.tir_path('MagicFormula62_Parameters').read_text()
    path = tmp_path / 'inch.tir'
    path.write_text(text.replace("'meter'", "'inch'", 1))
    with pytest.raises(ParameterError) as info:
        load_tire(path)
    message = str(info.value)
    assert message.startswith('tire.INFLPRES = ')
    assert 'the file writes INFLPRES = 260000' in message
    assert "LENGTH = 'inch'" in message and 'check the units' in message
