"""The tire-model command line, run as the installed console script."""

import csv
import io
import json
import math
import shutil
import subprocess
import sys

from conftest import ROOT
import pytest
from tire_model_ros import evaluate, load_preset


def run(*args):
    exe = shutil.which('tire-model') or shutil.which('tire-model', path=str(
        __import__('pathlib').Path(sys.executable).parent))
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=60)


def test_eval_csv_matches_library():
    res = run('eval', '--tire', str(ROOT / 'config/tires/goodyear_p225_60r16.yaml'),
              '--fz', '3000,6000', '--alpha-deg', '0:4:2', '--kappa', '0.05',
              '--format', 'csv')
    assert res.returncode == 0, res.stderr
    rows = list(csv.DictReader(io.StringIO(res.stdout)))
    assert len(rows) == 6
    tire = load_preset('goodyear_p225_60r16')
    for row in rows:
        out = evaluate(tire, float(row['kappa']), math.radians(float(row['alpha_deg'])), 0.0,
                       float(row['fz']))
        assert float(row['Fy']) == pytest.approx(out.fy, rel=1e-9, abs=1e-9)
        assert float(row['Mz']) == pytest.approx(out.mz, rel=1e-9, abs=1e-9)
        assert float(row['Fz']) == -float(row['fz'])  # SAE normal force points down z


def test_eval_iso_json_flips_lateral_sign():
    sae = json.loads(run('eval', '--alpha-deg', '3', '--format', 'json').stdout)[0]
    iso = json.loads(run('eval', '--alpha-deg', '-3', '--convention', 'iso',
                         '--format', 'json').stdout)[0]
    assert iso['Fy'] == pytest.approx(-sae['Fy']) and iso['Mz'] == pytest.approx(-sae['Mz'])
    assert iso['Fz'] == 4000.0


def test_eval_table_default_preset():
    res = run('eval', '--alpha-deg', '0:12:1')
    assert res.returncode == 0 and len(res.stdout.splitlines()) == 14
    assert 'nan' not in res.stdout and 'inf' not in res.stdout


@pytest.mark.parametrize('args, message', [
    (['eval', '--alpha-deg', '0:12'], 'expected start:stop:step'),
    (['eval', '--fz', 'nan'], 'finite'),
    (['eval', '--tire', '/nonexistent.yaml'], 'cannot read file'),
    (['eval', '--preset', 'michelin'], 'unknown preset'),
    (['eval', '--road-friction-scale', '-1'],
     'road_friction_scale = -1.0: must satisfy 0 < value < 10'),
])
def test_bad_arguments_give_clear_errors(args, message):
    res = run(*args)
    assert res.returncode == 2 and message in res.stderr
    assert 'Traceback' not in res.stderr
