"""
The command line against what users type and what hostile files hold (issues 13 and 14).

Every bad input ends with one line on stderr and status 2, never a traceback; outputs
never overwrite inputs or each other; flags and clipped inputs show in every format; help
answers without starting anything. The tools run as the installed console scripts.
"""

import csv
import io
import json
import math
from pathlib import Path
import shutil
import subprocess
import sys

from conftest import ROOT
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.fitting.flat_track import synthesize
from tire_model_ros.fitting.measurements import Measurements, write_csv
import yaml

BIN = Path(sys.executable).parent
TIRE = ROOT / 'config' / 'tires' / 'default.yaml'


def run(*args, exe='tire-model', timeout=60):
    """
    Run a program: ``tire-model`` in this process (its main), the nodes as processes.

    In process, the exit status is main's return or SystemExit's code (argparse), and the
    signal handlers main installs are put back afterwards.
    """
    if exe != 'tire-model':
        path = shutil.which(exe, path=str(BIN))
        return subprocess.run([path, *map(str, args)], capture_output=True, text=True,
                              timeout=timeout)
    import contextlib
    import signal

    from tire_model_ros.cli.main import main
    out, err = io.StringIO(), io.StringIO()
    handlers = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                rc = main([str(a) for a in args])
            except SystemExit as exc:
                rc = exc.code if isinstance(exc.code, int) else (0 if exc.code is None else 2)
    finally:
        for sig, handler in handlers.items():
            signal.signal(sig, handler)
    return subprocess.CompletedProcess(['tire-model', *args], rc, out.getvalue(),
                                       err.getvalue())


def one_line_error(res):
    """Return the one line of a refusal (argparse's usage lines before it aside)."""
    assert res.returncode == 2, (res.returncode, res.stdout, res.stderr)
    lines = [x for x in res.stderr.splitlines() if x.strip()]
    if lines and lines[0].startswith('usage:'):   # argparse: usage, then one error line
        lines = [x for x in lines if x.startswith('tire-model ')]
    assert len(lines) == 1, res.stderr
    assert 'Traceback' not in res.stderr
    return lines[0]


# -- issue 13, item 12: help answers and starts nothing ----------------------------------------
VERBS = [[], ['eval'], ['fit'], ['flat-track'], ['plot'], ['curves'], ['bag'],
         ['bag', 'replay'], ['bag', 'play'], ['bag', 'record'], ['bag', 'compare'],
         ['bag', 'scenario']]


@pytest.mark.parametrize('words', VERBS, ids=lambda w: ' '.join(w) or 'tire-model')
def test_help_of_every_verb(words):
    res = run(*words, '--help')
    assert res.returncode == 0 and res.stdout.startswith('usage: tire-model'), res
    assert res.stderr == ''


@pytest.mark.parametrize('exe', ['tire_force_node', 'vehicle_sim_node'])
@pytest.mark.parametrize('flag', ['--help', '-h'])
def test_help_of_the_nodes_prints_usage_and_exits_without_starting(exe, flag):
    res = run(flag, exe=exe, timeout=30)   # a started node would never exit by itself
    assert res.returncode == 0, res
    assert res.stdout.startswith(f'usage: {exe}') and 'example' in res.stdout, res.stdout
    assert 'parameters' in res.stdout


# -- issue 13, item 16: every option and positional says what it is --------------------------
def _parsers():
    import argparse

    from tire_model_ros.cli.main import build_parser
    todo, out = [('tire-model', build_parser())], []
    while todo:
        name, parser = todo.pop()
        out.append((name, parser))
        for action in parser._actions:
            if isinstance(action, argparse._SubParsersAction):
                todo += [(f'{name} {verb}', sub) for verb, sub in action.choices.items()]
    return out


def test_every_option_and_positional_has_a_help_line():
    import argparse
    missing = []
    for name, parser in _parsers():
        if parser.description in (None, ''):
            missing.append(f'{name}: no description')
        for action in parser._actions:
            if isinstance(action, (argparse._HelpAction, argparse._SubParsersAction)):
                continue
            if not (action.help or '').strip():
                missing.append(f'{name} {action.option_strings or action.dest}')
    assert not missing, missing


def test_range_options_show_their_syntax():
    res = run('eval', '--help')
    text = ' '.join(res.stdout.split())
    for option in ('--kappa', '--alpha-deg', '--gamma-deg', '--fz'):
        assert option in text
    assert 'start:stop:step' in text and '[deg]' in text and '[N]' in text


# -- issue 13, item 15: negative ranges as users type them ---------------------------------
def test_negative_ranges_are_read_as_values():
    res = run('eval', '--kappa', '-0.2:0.2:0.05', '--alpha-deg', '-2', '--fz', '-100,4000',
              '--format', 'json')
    assert res.returncode == 0, res.stderr
    rows = json.loads(res.stdout)
    kappas = sorted({r['kappa'] for r in rows})
    assert kappas == pytest.approx([-0.2 + 0.05 * i for i in range(9)], abs=1e-12)
    assert {r['alpha_deg'] for r in rows} == {-2.0}
    assert {r['fz'] for r in rows} == {-100.0, 4000.0}
    # a negative load is a wheel in the air: no force
    assert all(r['Fx'] == r['Fy'] == 0.0 for r in rows if r['fz'] < 0)


# -- issue 13, item 6: flags in every format, contradictory options -----------------------------
def test_clipped_inputs_and_loads_above_the_range_are_flagged_in_every_format():
    hi = yaml.safe_load(TIRE.read_text())['tire']['load_range'][1]
    assert hi < 50000.0
    args = ['eval', '--preset', 'default', '--kappa', '0.1,2', '--fz', '4000,50000']
    want = {(0.1, 4000.0): (False, False), (2.0, 4000.0): (True, False),
            (0.1, 50000.0): (False, True), (2.0, 50000.0): (True, True)}
    rows = json.loads(run(*args, '--format', 'json').stdout)
    assert {(r['kappa'], r['fz']): (r['clamped'], r['above_load_range']) for r in rows} == want
    rows = list(csv.DictReader(io.StringIO(run(*args, '--format', 'csv').stdout)))
    assert {(float(r['kappa']), float(r['fz'])): (r['clamped'] == 'true',
                                                  r['above_load_range'] == 'true')
            for r in rows} == want
    table = run(*args).stdout.splitlines()
    body = [line for line in table[1:] if line[:1] == ' ']
    assert len(body) == 4
    for line in body:
        kappa, fz = float(line.split()[1]), float(line.split()[0])
        clamped, above = want[min(want, key=lambda k: abs(k[0] - kappa) + abs(k[1] - fz))]
        assert ('clamped' in line) == clamped and ('above_load_range' in line) == above, line
    assert any(line.startswith('clamped:') for line in table)
    assert any(line.startswith('above_load_range:') for line in table)
    # the locked wheel: kappa 2 gives what kappa 1 gives (the domain rule), marked
    locked = [r for r in rows if float(r['kappa']) == 2.0 and float(r['fz']) == 4000.0][0]
    assert float(locked['Fx']) == pytest.approx(evaluate(load_preset('default'), 1.0, 0.0, 0.0,
                                                         4000.0).fx, rel=1e-9)


def test_a_tire_file_and_a_preset_together_are_refused():
    line = one_line_error(run('eval', '--tire', TIRE, '--preset', 'continental_p265_70r17'))
    assert '--tire' in line and '--preset' in line


# -- issue 13, item 16: plot --fz=-100 ------------------------------------------------------
@pytest.mark.parametrize('verb', ['plot', 'curves'])
def test_plot_of_a_negative_load_is_refused_and_writes_nothing(tmp_path, verb):
    out = tmp_path / 'figs'
    line = one_line_error(run(verb, 'default', '-o', out, '--fz=-100'))
    assert '-100' in line
    assert not out.exists() or not any(out.iterdir())


# -- issue 13, item 17: one complaint per line --------------------------------------------
def test_two_bad_options_give_two_lines(tmp_path):
    res = run('flat-track', 'default', '-o', tmp_path / 'x.csv', '--noise', '0.9',
              '--levels', '0')
    assert res.returncode == 2
    lines = res.stderr.splitlines()
    assert len(lines) == 2 and '--noise 0.9' in lines[0] and '--levels 0' in lines[1], lines
    assert not (tmp_path / 'x.csv').exists()


# -- issue 14, items 8 and 12: tire files that are no tire file ------------------------------
def _bomb():
    lines = ['a0: &a0 [x, x, x, x, x, x, x, x, x]']
    lines += [f'a{i}: &a{i} [' + ', '.join([f'*a{i - 1}'] * 9) + ']' for i in range(1, 9)]
    return '\n'.join(lines + ['tire: *a8']) + '\n'


@pytest.mark.parametrize('kind, content', [
    ('binary', bytes(range(256)) * 4),
    ('utf16', TIRE.read_text().encode('utf-16')),
    ('nested', ('tire: ' + '[' * 3000 + ']' * 3000 + '\n').encode()),
    ('bomb', _bomb().encode()),
    ('oversized', TIRE.read_bytes() + b'#' * 20_000_000 + b'\n'),
    ('kn', TIRE.read_text().replace('load_range: [1061.2820727251008, 10239.80615832967]',
                                    'load_range: [1.06, 10.24]').encode()),
])
def test_eval_of_a_hostile_tire_file_is_one_line(tmp_path, kind, content):
    path = tmp_path / f'{kind}.yaml'
    path.write_bytes(content)
    line = one_line_error(run('eval', '--tire', path))
    assert str(path) in line or 'load_range' in line, line
    if kind == 'kn':
        assert 'kN' in line


# -- issue 14, items 4 and 12: inputs beyond a double, sweeps beyond memory -----------------------
@pytest.mark.parametrize('args, words', [
    (['--fz', '1' + '0' * 400], ['finite']),
    (['--kappa', '1e400'], ['finite']),
    (['--kappa', '0:1:1e-6'], ['at most']),
    (['--kappa', '0:1:0.001', '--alpha-deg', '0:10:0.01', '--fz', '1000:9000:100'],
     ['rows', 'at most']),
    (['--road-friction-scale', '1e308'], ['road_friction_scale']),
    (['--road-friction-scale', 'nan'], ['road_friction_scale']),
])
def test_inputs_beyond_what_can_be_computed_are_one_line(args, words):
    line = one_line_error(run('eval', *args))
    for word in words:
        assert word in line, line


# -- issue 14, items 10 and 12; issue 13, item 21: fit ---------------------------------------
@pytest.fixture(scope='module')
def flat_track(tmp_path_factory):
    path = tmp_path_factory.mktemp('fit') / 'data.csv'
    write_csv(synthesize(load_preset('bridgestone_p225_40r18'), seed=3), path)
    return path


def _fit(data, *more):
    return run('fit', data, '--no-refine', *more, timeout=120)


def test_fit_never_overwrites_its_input_or_its_other_output(tmp_path, flat_track):
    data = tmp_path / 'data.csv'
    shutil.copy(flat_track, data)
    text = data.read_text()
    one_line_error(_fit(data, '-o', data))
    one_line_error(_fit(data, '-o', data, '--force'))       # not even with --force
    assert data.read_text() == text
    same = tmp_path / 'x.yaml'
    line = one_line_error(_fit(data, '-o', same, '--report', same))
    assert '--report' in line and not same.exists()
    # a directory as the output: refused, and nothing left beside it
    folder = tmp_path / 'out'
    folder.mkdir()
    one_line_error(_fit(data, '-o', folder))
    assert sorted(p.name for p in tmp_path.iterdir()) == ['data.csv', 'out']
    assert not any(folder.iterdir())


def test_existing_outputs_are_replaced_only_with_force(tmp_path, flat_track):
    out, report = tmp_path / 't.yaml', tmp_path / 'r.md'
    out.write_text('mine\n')
    line = one_line_error(_fit(flat_track, '-o', out, '--report', report))
    assert 'exists' in line and '--force' in line
    assert out.read_text() == 'mine\n' and not report.exists()
    res = _fit(flat_track, '-o', out, '--report', report, '--force')
    assert res.returncode == 0, res.stderr
    assert out.read_text().startswith('tire:') and report.exists()
    assert sorted(p.name for p in tmp_path.iterdir()) == ['r.md', 't.yaml']   # no .tmp


def test_flat_track_does_not_overwrite_without_force(tmp_path):
    out = tmp_path / 'd.csv'
    out.write_text('mine\n')
    line = one_line_error(run('flat-track', 'default', '-o', out))
    assert '--force' in line and out.read_text() == 'mine\n'
    assert run('flat-track', 'default', '-o', out, '--force').returncode == 0
    assert out.read_text().startswith('fz,') or 'fz' in out.read_text().splitlines()[0]


def test_a_csv_with_a_utf8_bom_is_read_as_without(tmp_path, flat_track):
    bom = tmp_path / 'bom.csv'
    bom.write_bytes(b'\xef\xbb\xbf' + flat_track.read_bytes())
    a, b = tmp_path / 'a.yaml', tmp_path / 'b.yaml'
    assert _fit(flat_track, '-o', a).returncode == 0
    res = _fit(bom, '-o', b)
    assert res.returncode == 0, res.stderr
    same = {'name': 'b', 'source': 'b'}
    assert yaml.safe_load(a.read_text())['tire'] | same == \
        yaml.safe_load(b.read_text())['tire'] | same


def _scaled_csv(tmp_path, flat_track, name, scale):
    rows = list(csv.DictReader(flat_track.open()))
    path = tmp_path / name
    with path.open('w', newline='') as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        for r in rows:
            writer.writerow({k: repr(float(v) * scale(k)) for k, v in r.items()})
    return path


@pytest.mark.parametrize('name, scale', [
    ('denormal.csv', lambda k: 5e-324 / 1e4),          # every value a denormal or zero
    ('huge.csv', lambda k: 1e300 if k in ('fz', 'fx', 'fy', 'mz', 'mx') else 1.0),
    ('kn.csv', lambda k: 1e-3 if k in ('fz', 'fx', 'fy') else 1.0),
])
def test_fit_of_data_no_tire_gives_is_one_line(tmp_path, flat_track, name, scale):
    path = _scaled_csv(tmp_path, flat_track, name, scale)
    out = tmp_path / 'o.yaml'
    one_line_error(_fit(path, '-o', out))
    assert not out.exists()


def test_fit_tells_on_the_terminal_what_came_from_the_base_and_what_was_not_excited(tmp_path):
    m = synthesize(load_preset('goodyear_p225_60r16'), seed=9)
    lat = m.subset(m.lateral_mask())
    data = tmp_path / 'cornering.csv'   # cornering only, no Mz column
    write_csv(Measurements(lat.fz, lat.kappa, lat.alpha, lat.gamma, lat.fx, lat.fy, None,
                           lat.mx), data)
    res = _fit(data, '-o', tmp_path / 't.yaml', '--form', 'ratio', '--base',
               'bridgestone_p225_40r18')
    assert res.returncode == 0, res.stderr
    out = res.stdout
    assert 'fx not excited' in out, out      # no slip-ratio sweep: no fx error of note
    assert 'fx RMS' not in out, out
    assert 'base tire' in out and 'bridgestone_p225_40r18' in out, out
    assert 'trail' in out or 'aligning' in out, out   # no Mz column: the trail is the base's


def test_a_log_form_fit_never_writes_a_law_that_vanishes_in_its_range(tmp_path):
    """
    Issue 13, item 1 for fit output: the default tire's data fitted with eq 63.

    Eq 63, C_alpha = C_m (1 - exp((c2 + c1 L) L)) with L = max(ln(Fz / Fz_ref), 0), is 0
    at and below Fz_ref: the file's law, evaluated here by hand, must be > 0 over its
    whole load range.
    """
    data = tmp_path / 'd.csv'
    write_csv(synthesize(load_preset('default'), seed=4), data)
    out = tmp_path / 'log.yaml'
    res = _fit(data, '-o', out, '--form', 'log')
    assert res.returncode == 0, res.stderr
    tire = yaml.safe_load(out.read_text())['tire']
    law = tire['cornering_stiffness']
    assert law['form'] == 'log'
    lo, hi = tire['load_range']
    for fz in [lo + (hi - lo) * i / 50 for i in range(51)]:
        big_l = max(math.log(fz / law['reference_load']), 0.0)
        c_alpha = law['saturation'] * -math.expm1((law['c2'] + law['c1'] * big_l) * big_l)
        assert c_alpha > 0.0, (fz, law)
