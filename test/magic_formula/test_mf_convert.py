"""
``tire-model convert``: Salaani's parameters of a .tir tire, and the fit report of it.

The fitter is fed by the Magic Formula's pure-slip sweeps (no noise); the combined-slip
sweeps are held out and the report's combined table is the Salaani tire's error on them,
computed here again from the two models.
"""

import math
import re
import shlex

from conftest import ROOT
from fixtures import mf_data as D
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset, load_tire, TireParameters
from tire_model_ros.cli.main import main as cli
from tire_model_ros.fitting.conversion import conversion_program, convert, sweeps
from tire_model_ros.fitting.flat_track import Program
from tire_model_ros.fitting.report import channel_errors

FSAE = D.tir_path('FSAE_Defaults')


@pytest.fixture(scope='module')
def converted(tmp_path_factory):
    out = tmp_path_factory.mktemp('convert')
    yaml_path, report = out / 'fsae.yaml', out / 'fsae.md'
    assert cli(['convert', str(FSAE), '-o', str(yaml_path), '--report', str(report),
                '--no-refine']) == 0
    return yaml_path, report


def test_the_sweeps_are_the_source_model():
    source = load_tire(FSAE)
    program = conversion_program(source)
    lo, hi = source.load_range
    assert program.loads[0] == pytest.approx(max(lo, 0.1 * hi)) and program.loads[-1] == hi
    m = sweeps(source, program)
    out = evaluate(source, m.kappa, m.alpha, m.gamma, m.fz)
    for channel in ('fx', 'fy', 'mz'):
        np.testing.assert_array_equal(getattr(m, channel), getattr(out, channel))
    assert m.mx is None and not np.any(out.mx)   # FSAE_Defaults has no Mx coefficients
    assert m.combined_mask().any() and (~m.combined_mask()).any()
    assert np.degrees(np.max(m.alpha)) == pytest.approx(30.0)


def test_convert_writes_a_salaani_tire_the_node_loads(converted):
    yaml_path, _ = converted
    tire = TireParameters.from_yaml(yaml_path)
    source = load_tire(FSAE)
    assert tire.model_name == 'salaani' and tire.name == 'fsae'
    assert tire['geometry.unloaded_radius'] == source['geometry.unloaded_radius']
    assert tire['geometry.vertical_stiffness'] == source['geometry.vertical_stiffness']
    assert tire['rolling_resistance.c0'] == 0.0
    # the Salaani tire reproduces the source's pure-slip forces where it was fitted
    fz = 0.5 * sum(source.load_range)
    alpha = np.radians(np.linspace(-10.0, 10.0, 21))
    a = evaluate(tire, 0.0, alpha, 0.0, fz)
    b = evaluate(source, 0.0, alpha, 0.0, fz)
    peak = np.max(np.abs(b.fy))
    assert np.sqrt(np.mean((a.fy - b.fy) ** 2)) < 0.05 * peak
    assert np.all(np.sign(a.fy[alpha > 0.01]) == np.sign(b.fy[alpha > 0.01]))


def test_the_report_gives_the_combined_slip_prediction(converted):
    yaml_path, report = converted
    text = report.read_text()
    assert text.startswith('# Conversion report: FSAE_Defaults (magic_formula) to Salaani')
    assert '## Pure slip (the rows fitted)' in text
    assert '## Combined slip (held out, predicted)' in text
    # the table's figures are the two models' difference on the held-out rows
    tire, source = TireParameters.from_yaml(yaml_path), load_tire(FSAE)
    levels = next(line for line in text.splitlines() if line.startswith('- load levels: '))
    loads = tuple(float(f) for f in levels.split(': ')[1].rstrip(' N').split(', '))
    assert len(loads) == 5 and loads[-1] < source.load_range[1]   # K_xk < 0 at FZMAX
    assert 'lowered: the fitter refused the sweeps there' in text
    m = sweeps(source, Program(loads, alpha_max=math.radians(30.0)))
    held = m.subset(m.combined_mask())
    stats = {s.channel: s for s in channel_errors(tire, held)}
    out = evaluate(tire, held.kappa, held.alpha, held.gamma, held.fz)
    for channel in ('fx', 'fy', 'mz'):
        err = getattr(out, channel) - getattr(held, channel)
        rms = math.sqrt(float(np.mean(err * err)))
        assert stats[channel].rms == pytest.approx(rms, rel=1e-12)
        peak = float(np.max(np.abs(getattr(held, channel))))
        assert f'{rms / peak:.4%}' in text.split('## Combined slip')[1].split('##')[0]


def test_output_safety(converted, tmp_path, capsys):
    yaml_path, report = converted
    before = yaml_path.read_bytes()
    assert cli(['convert', str(FSAE), '-o', str(yaml_path), '--no-refine']) == 2
    assert 'exists; pass --force' in capsys.readouterr().err
    assert yaml_path.read_bytes() == before
    salaani = tmp_path / 'salaani.yaml'
    load_preset('default').to_yaml(salaani)
    text = salaani.read_text()
    assert cli(['convert', str(salaani), '-o', str(salaani), '--force']) == 2
    assert 'is the input tire' in capsys.readouterr().err
    assert salaani.read_text() == text
    copy = tmp_path / 'src.tir'
    copy.write_bytes(FSAE.read_bytes())
    assert cli(['convert', str(copy), '-o', str(copy), '--force']) == 2
    assert 'would be read as a Magic Formula file' in capsys.readouterr().err
    assert cli(['convert', str(copy), '-o', str(tmp_path / 'x.tir')]) == 2
    assert 'would be read as a Magic Formula file' in capsys.readouterr().err
    out = tmp_path / 'same.yaml'
    assert cli(['convert', str(copy), '-o', str(out), '--report', str(out)]) == 2
    assert 'the same file' in capsys.readouterr().err
    assert copy.read_bytes() == FSAE.read_bytes() and not out.exists()
    assert cli(['convert', str(tmp_path / 'none.tir'), '-o', str(out)]) == 2
    assert not out.exists() and not list(tmp_path.glob('.same.yaml.*'))


def test_a_salaani_tire_converts_to_itself():
    """The round trip: a Salaani preset's own sweeps give back its pure-slip behaviour."""
    source = load_preset('default')
    result = convert(source, form='auto', refine=False, name='again')
    stats = {s.channel: s for s in channel_errors(result.params, result.pure)}
    assert stats['fy'].rms_fraction < 0.01 and stats['fx'].rms_fraction < 0.01


def _report_rms(path):
    """Return the report's RMS/peak [%] per channel: (pure fx, fy, mz), (combined ...)."""
    text = path.read_text()
    pure, combined = text.split('## Combined slip')[:2]
    combined = combined.split('\n## ')[0]

    def rms(section):
        rows = {m[1]: float(m[2]) for m in re.finditer(
            r'^\| (fx|fy|mz) \|(?:[^|]*\|){4} ([0-9.]+)% \|', section, re.M)}
        return [rows[c] for c in ('fx', 'fy', 'mz')]
    return rms(pure.split('## Pure slip')[-1]), rms(combined)


def _agrees(shown, measured):
    """Tell whether a README figure is the measured one, rounded as the README rounds."""
    digits = len(shown.split('.')[1]) if '.' in shown else 0
    return abs(float(shown) - measured) <= 0.5 * 10 ** -digits + 0.02 * measured


def test_the_readme_conversion_table_is_what_its_command_gives(tmp_path):
    """Issue 22, item 2.6: the table's command and the quick start's --no-refine figures."""
    readme = (ROOT / 'README.md').read_text()
    flat = re.sub(r'\s+', ' ', readme)
    command = re.search(r'report of `(tire-model convert TIRE\.tir [^`]+)`', flat)[1]
    num = r'(\d+(?:\.\d+)?) / (\d+(?:\.\d+)?) / (\d+(?:\.\d+)?)'
    row = re.search(rf'^\| PacejkaBook_Defaults \| {num} \| {num} \|', readme, re.M)
    no_refine = re.search(rf'`--no-refine`[^|]*?PacejkaBook_Defaults {num} \| {num}', flat)
    assert row and no_refine, 'the README lost its PacejkaBook figures'
    quick = next(line for line in readme.splitlines()
                 if line.startswith('tire-model convert') and 'PacejkaBook' in line)
    assert '--no-refine' in quick, quick
    tir = D.tir_path('PacejkaBook_Defaults')
    argv = shlex.split(command.replace('TIRE.tir', str(tir)).replace(
        'tire.yaml', str(tmp_path / 'r.yaml')).replace('tire.md', str(tmp_path / 'r.md')))
    assert argv[:2] == ['tire-model', 'convert'] and '--no-refine' not in argv, argv
    assert cli(argv[1:]) == 0
    assert cli(['convert', str(tir), '-o', str(tmp_path / 'n.yaml'), '--report',
                str(tmp_path / 'n.md'), '--no-refine']) == 0
    for shown, report in ((row.groups(), tmp_path / 'r.md'),
                          (no_refine.groups(), tmp_path / 'n.md')):
        pure, combined = _report_rms(report)
        measured = pure + combined
        assert all(map(_agrees, shown, measured)), (report.name, shown, measured)


def test_outputs_get_the_usual_mode(converted):
    """Issue 23, item 9: convert wrote its outputs with mode 0600 (the temporary's)."""
    import os
    import stat
    mask = os.umask(0)
    os.umask(mask)
    for path in converted:
        assert stat.S_IMODE(path.stat().st_mode) == 0o666 & ~mask, path


def test_a_missing_output_directory_is_refused_first(tmp_path, capsys, monkeypatch):
    """
    A missing output directory is refused before any computation, naming the output.

    Issue 23, item 9: it was reported only after the whole computation, naming a
    temporary file (``/nonexistent/.x.yaml.ulty50fj.tmp``).
    """
    import tire_model_ros.fitting.conversion as conversion

    def no_computation(*args, **kwargs):
        raise AssertionError('computed before checking the outputs')
    monkeypatch.setattr(conversion, 'convert', no_computation)
    out = tmp_path / 'nonexistent' / 'x.yaml'
    assert cli(['convert', str(FSAE), '-o', str(out), '--no-refine']) == 2
    err = capsys.readouterr().err
    assert f'-o {out}: the directory {out.parent} does not exist' in err
    assert '.tmp' not in err
