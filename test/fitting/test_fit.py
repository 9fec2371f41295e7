"""
tire-model fit: round trips on known tires, the report's numbers, and bad data.

The truth of a round trip is the preset the data were generated from, evaluated without
noise: the fitter never sees it. The report's numbers are recomputed here from the CSV
and the written parameter file with plain numpy.
"""

import csv
import math
import re

import numpy as np
import pytest
from tire_model_ros import evaluate, list_presets, load_preset, TireParameters
from tire_model_ros.cli.main import main
from tire_model_ros.fitting import refinement
from tire_model_ros.fitting.fit import fit
from tire_model_ros.fitting.flat_track import default_program, Program, synthesize
from tire_model_ros.fitting.measurements import DataError, Measurements, write_csv


def distinct_presets():
    seen, names = [], []
    for name in list_presets():
        p = load_preset(name)
        if not any(p.replace({'name': q.name, 'source': q['source']}) == q for q in seen):
            seen.append(p)
            names.append(name)
    return names


def worst_errors(truth, fitted, fz, kappa, alpha, gamma, level):
    """Per channel: max over load levels of (max |error| / |peak|) at that level."""
    a = evaluate(truth, kappa, alpha, gamma, fz)
    b = evaluate(fitted, kappa, alpha, gamma, fz)
    out = {}
    for c in ('fx', 'fy', 'mz', 'mx'):
        ta, tb = getattr(a, c), getattr(b, c)
        out[c] = max(np.max(np.abs(ta[level == i] - tb[level == i]))
                     / np.max(np.abs(ta[level == i])) for i in np.unique(level))
    return out


def clean_program(truth):
    """Return the test program at its nominal loads, split into pure and combined slip."""
    program = default_program(truth)
    fz, kappa, alpha, gamma = program.inputs()
    level = np.searchsorted(np.asarray(program.loads), fz)
    combined = (np.abs(kappa) > 1e-3) & (np.abs(alpha) > 1e-3)
    return [(fz[s], kappa[s], alpha[s], gamma[s], level[s]) for s in (~combined, combined)]


@pytest.fixture(scope='module')
def round_trips():
    cache = {}

    def get(name):
        if name not in cache:
            truth = load_preset(name)
            cache[name] = (truth, fit(synthesize(truth, seed=11), 'ratio'))
        return cache[name]
    return get


@pytest.mark.parametrize('name', distinct_presets())
def test_round_trip_recovers_forces_within_one_percent_of_peak(round_trips, name):
    truth, result = round_trips(name)
    assert result.refined
    pure, combined = clean_program(truth)
    for rows in (pure, combined):
        err = worst_errors(truth, result.params, *rows)
        assert err['fx'] < 0.01 and err['fy'] < 0.01, err


@pytest.mark.parametrize('name', distinct_presets())
def test_round_trip_recovers_pure_slip_moments(round_trips, name):
    truth, result = round_trips(name)
    err = worst_errors(truth, result.params, *clean_program(truth)[0])
    assert err['mz'] < 0.02 and err['mx'] < 0.05, err


def test_noise_free_data_give_back_the_tire_exactly():
    truth = load_preset('default')
    result = fit(synthesize(truth, noise=0.0, load_noise=0.0), 'ratio')
    p = result.params
    for name in ('friction.x.sliding_factor', 'friction.y.sliding_factor', 'ply_steer',
                 'aligning_moment.eccentricity'):
        assert p[name] == pytest.approx(truth[name], rel=1e-6), name
    loads = np.linspace(*default_program(truth).loads[::4], 7)
    zero = np.zeros_like(loads)
    a, b = evaluate(truth, zero, zero, zero, loads), evaluate(p, zero, zero, zero, loads)
    for field in ('mu_peak_x', 'mu_peak_y', 'cornering_stiffness', 'longitudinal_stiffness',
                  'trail', 'overturning_arm', 'camber_stiffness'):
        np.testing.assert_allclose(getattr(b, field), getattr(a, field), rtol=1e-6,
                                   err_msg=field)


def test_numpy_only_identification_without_scipy(monkeypatch):
    truth = load_preset('goodyear_p225_60r16')
    data = synthesize(truth, seed=3)
    monkeypatch.setattr(refinement, 'available', lambda: False)
    with pytest.raises(DataError, match='scipy'):
        fit(data, 'ratio', refine=True)
    result = fit(data, 'ratio')
    assert not result.refined
    assert any('scipy not installed' in n for n in result.notes)
    assert any('scipy not installed' in n for n in fit(data, 'auto').notes)
    for rows in clean_program(truth):
        err = worst_errors(truth, result.params, *rows)
        assert err['fx'] < 0.015 and err['fy'] < 0.015, err


def test_auto_form_keeps_the_smaller_cost():
    result = fit(synthesize(load_preset('continental_p265_70r17'), seed=5), 'auto')
    assert set(result.costs) == {'log', 'ratio'}
    assert result.form == min(result.costs, key=result.costs.get)
    assert result.params['cornering_stiffness.form'] == result.form


# -- the report, checked independently ---------------------------------------------------
def read_table(report, heading):
    """Rows of the first table after ``heading``: channel -> list of cell strings."""
    section = report.split(heading, 1)[1].split('\n## ', 1)[0]
    rows = {}
    for line in section.splitlines():
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) == 7 and cells[0] in ('fx', 'fy', 'mz', 'mx'):
            rows[cells[0]] = cells
    return rows


def number(cell):
    return float(re.match(r'[-+0-9.e]+', cell).group(0))


def check_table(rows, params, data, mask):
    """Recompute RMS, max, peak and fractions of each channel with plain numpy."""
    out = evaluate(params, data['kappa'][mask], data['alpha'][mask], data['gamma'][mask],
                   data['fz'][mask])
    assert set(rows) == {c for c in ('fx', 'fy', 'mz', 'mx') if c in data}
    for c, cells in rows.items():
        err = getattr(out, c) - data[c][mask]
        rms, big = math.sqrt(np.mean(err ** 2)), np.max(np.abs(err))
        peak = np.max(np.abs(data[c][mask]))
        assert int(cells[1]) == mask.sum()
        assert number(cells[2]) == pytest.approx(rms, rel=1e-3)
        assert number(cells[3]) == pytest.approx(big, rel=1e-3)
        assert number(cells[4]) == pytest.approx(peak, rel=1e-3)
        assert number(cells[5]) / 100 == pytest.approx(rms / peak, rel=1e-3)
        assert number(cells[6]) / 100 == pytest.approx(big / peak, rel=1e-3)


def read_columns(path):
    with open(path) as handle:
        rows = list(csv.DictReader(handle))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


@pytest.mark.parametrize('form', ['auto', 'log'])
def test_report_numbers_are_right(tmp_path, capsys, form):
    """Also: fitting the 2008 log form to data of a 2007 ratio-form tire works and says so."""
    truth = load_preset('goodyear_p225_60r16')
    write_csv(synthesize(truth, seed=2), tmp_path / 'data.csv')
    out, report = tmp_path / 'tire.yaml', tmp_path / 'fit.md'
    assert main(['fit', str(tmp_path / 'data.csv'), '-o', str(out), '--form', form,
                 '--report', str(report)]) == 0
    params = TireParameters.from_yaml(out)  # what the node loads
    text = report.read_text()
    if form == 'log':
        assert params['cornering_stiffness.form'] == 'log'
        assert '- cornering-stiffness form: log' in text
        err = worst_errors(truth, params, *clean_program(truth)[0])
        assert 0.002 < err['fy'] < 0.03  # a different law: visible, and bounded
    data = read_columns(tmp_path / 'data.csv')
    pure = (np.abs(data['kappa']) < 1e-3) | (np.abs(data['alpha']) < 1e-3)
    check_table(read_table(text, '## Pure slip'), params, data, pure)
    check_table(read_table(text, '## Combined slip'), params, data, ~pure)
    assert f'{pure.sum()} pure-slip rows' in text
    assert f'{(~pure).sum()} combined-slip rows' in text
    printed = capsys.readouterr().out
    assert 'pure slip: fx RMS' in printed


def test_iso_file_gives_the_same_tire(tmp_path):
    data = synthesize(load_preset('bridgestone_p225_40r18'), seed=4)
    write_csv(data, tmp_path / 'sae.csv', 'sae')
    write_csv(data, tmp_path / 'iso.csv', 'iso')
    for conv in ('sae', 'iso'):
        assert main(['fit', str(tmp_path / f'{conv}.csv'), '-o', str(tmp_path / f'{conv}.yaml'),
                     '--convention', conv, '--form', 'ratio', '--no-refine',
                     '--name', 'x']) == 0
    a = TireParameters.from_yaml(tmp_path / 'sae.yaml').to_flat()
    b = TireParameters.from_yaml(tmp_path / 'iso.yaml').to_flat()
    for key in a:
        if key != 'source':
            assert np.allclose(a[key], b[key], rtol=1e-9, atol=0) if not isinstance(
                a[key], str) else a[key] == b[key], key


def test_moment_columns_may_be_missing(tmp_path):
    full = synthesize(load_preset('goodyear_p225_60r16'), seed=6)
    write_csv(Measurements(full.fz, full.kappa, full.alpha, full.gamma, full.fx, full.fy,
                           None, None), tmp_path / 'forces.csv')
    header = (tmp_path / 'forces.csv').read_text().splitlines()[0]
    assert header == 'fz,kappa,alpha,gamma,fx,fy'
    assert main(['fit', str(tmp_path / 'forces.csv'), '-o', str(tmp_path / 't.yaml'),
                 '--form', 'ratio', '--report', str(tmp_path / 'r.md')]) == 0
    p = TireParameters.from_yaml(tmp_path / 't.yaml')
    assert p['aligning_moment.trail'] == (0.0, 0.0)
    assert p['overturning_moment.arm'] == (0.0, 0.0, 0.0)
    text = (tmp_path / 'r.md').read_text()
    assert 'no mz column' in text and 'no mx column' in text
    assert '| mz |' not in text


# -- bad data: a clear message, exit 2, no file ------------------------------------------
def _csv(path, m, transform=None):
    write_csv(m, path)
    if transform:
        rows = list(csv.reader(path.open()))
        head, body = rows[0], rows[1:]
        head, body = transform(head, body)
        with path.open('w', newline='') as f:
            csv.writer(f, lineterminator='\n').writerows([head, *body])


def _scale(column, factor):
    def tf(head, body):
        j = head.index(column)
        for r in body:
            r[j] = repr(float(r[j]) * factor)
        return head, body
    return tf


def _nan_row(head, body):
    body[4][head.index('fy')] = 'nan'
    return head, body


@pytest.fixture(scope='module')
def sample():
    return synthesize(load_preset('goodyear_p225_60r16'), seed=8)


def _few_loads(m):
    levels, index = m.load_levels()
    return m.subset(index <= 1)


def _unsaturated(m):
    truth = load_preset('goodyear_p225_60r16')
    program = Program(default_program(truth).loads, alpha_max=math.radians(1.0),
                      kappa_min=-0.01, kappa_max=0.01)
    return synthesize(truth, program, seed=1)


@pytest.mark.parametrize('case, expected', [
    ('few_loads', '2 load level(s)'),
    ('unsaturated', 'do not reach saturation'),
    ('nan', 'non-finite value'),
    ('degrees', 'look like degrees'),
    ('kilonewtons', 'look like kN'),
    ('percent', 'not percent'),
    ('force_units', 'not in the same unit'),
    ('millimetres', 'N m (not N mm)'),
    ('missing_column', 'missing column(s) fy'),
    ('unknown_column', 'unknown column(s) speed'),
    ('wrong_axes', 'check the force signs'),
])
def test_bad_data_get_a_clear_message_and_no_file(tmp_path, capsys, sample, case, expected):
    path = tmp_path / 'bad.csv'
    m = sample
    transform = None
    if case == 'few_loads':
        m = _few_loads(sample)
    elif case == 'unsaturated':
        m = _unsaturated(sample)
    elif case == 'nan':
        transform = _nan_row
    elif case == 'degrees':
        transform = _scale('alpha', 180 / math.pi)
    elif case == 'kilonewtons':
        transform = _scale('fz', 1e-3)
    elif case == 'percent':
        transform = _scale('kappa', 100.0)
    elif case == 'force_units':
        transform = _scale('fy', 1e3)
    elif case == 'millimetres':
        transform = _scale('mz', 1e3)
    elif case == 'missing_column':
        def transform(head, body):
            j = head.index('fy')
            return head[:j] + head[j + 1:], [r[:j] + r[j + 1:] for r in body]
    elif case == 'unknown_column':
        def transform(head, body):
            return head + ['speed'], [r + ['20'] for r in body]
    elif case == 'wrong_axes':
        transform = _scale('kappa', -1.0)  # ISO slip ratios in a file read as SAE
    _csv(path, m, transform)
    out = tmp_path / 'tire.yaml'
    assert main(['fit', str(path), '-o', str(out), '--no-refine']) == 2
    err = capsys.readouterr().err
    assert expected in err, err
    assert err.startswith('tire-model fit: ') and err.count('\n') == 1
    assert 'np.' not in err and 'float64' not in err, err   # issue 23: np.float64(1800.0)
    assert not out.exists() and not (tmp_path / 'tire.yaml.tmp').exists()


def test_bad_rows_can_be_dropped_and_are_counted(tmp_path, sample):
    path = tmp_path / 'bad.csv'
    _csv(path, sample, _nan_row)
    report = tmp_path / 'r.md'
    assert main(['fit', str(path), '-o', str(tmp_path / 't.yaml'), '--drop-bad-rows',
                 '--no-refine', '--form', 'ratio', '--report', str(report)]) == 0
    assert f'{len(sample) - 1} rows used, 1 dropped' in report.read_text()


def test_unreadable_input_is_a_clear_error(tmp_path, capsys):
    assert main(['fit', str(tmp_path / 'absent.csv'), '-o', str(tmp_path / 't.yaml')]) == 2
    assert 'cannot read' in capsys.readouterr().err
    (tmp_path / 'empty.csv').write_text('')
    assert main(['fit', str(tmp_path / 'empty.csv'), '-o', str(tmp_path / 't.yaml')]) == 2
    assert 'empty file' in capsys.readouterr().err


def test_flat_track_command_writes_what_fit_reads(tmp_path, capsys):
    path = tmp_path / 'ft.csv'
    assert main(['flat-track', 'default', '-o', str(path), '--seed', '3', '--levels', '4',
                 '--convention', 'iso']) == 0
    tire = load_preset('default')
    want = synthesize(tire, default_program(tire, 4), seed=3)
    got = read_columns(path)
    np.testing.assert_allclose(got['fz'], want.fz, rtol=1e-11)
    np.testing.assert_allclose(got['kappa'], -want.kappa, rtol=1e-11)  # ISO slip ratio
    np.testing.assert_allclose(got['fy'], -want.fy, rtol=1e-11)        # ISO y is left
    assert main(['flat-track', 'default', '-o', str(path), '--noise', 'nan', '--force']) == 2
    assert '--noise nan: must be between 0 and 0.5' in capsys.readouterr().err
    # an existing output is replaced only with --force
    assert main(['flat-track', 'default', '-o', str(path)]) == 2
    assert 'exists; pass --force' in capsys.readouterr().err


def test_a_base_tire_supplies_what_the_data_cannot_determine(tmp_path, capsys):
    """Cornering data only (no slip-ratio sweeps, no Mz): the rest from a known tire."""
    truth, base = load_preset('goodyear_p225_60r16'), load_preset('bridgestone_p225_40r18')
    m = synthesize(truth, seed=9)
    lat = m.subset(m.lateral_mask())
    write_csv(Measurements(lat.fz, lat.kappa, lat.alpha, lat.gamma, lat.fx, lat.fy, None,
                           lat.mx), tmp_path / 'cornering.csv')
    out = tmp_path / 't.yaml'
    args = ['fit', str(tmp_path / 'cornering.csv'), '-o', str(out), '--form', 'ratio']
    assert main(args) == 2
    assert '--base TIRE' in capsys.readouterr().err and not out.exists()
    assert main(args + ['--base', 'bridgestone_p225_40r18', '--report',
                        str(tmp_path / 'r.md')]) == 0
    p = TireParameters.from_yaml(out)
    assert p['aligning_moment.trail'] == base['aligning_moment.trail']
    assert p['longitudinal_stiffness.exponent'] == base['longitudinal_stiffness.exponent']
    # the base's longitudinal behaviour, re-expressed about the fitted nominal load, is
    # unchanged where both files' laws apply (above both floors, below both maxima)
    fz = np.linspace(2500.0, 8800.0, 8)[:, None] * np.ones((1, 40))
    kappa = np.linspace(-0.3, 1.0, 40)[None, :] * np.ones((8, 1))
    # each at its own zero effective slip angle (ply steer is the data's)
    a = evaluate(base, kappa, np.full_like(kappa, base['ply_steer']), 0 * kappa, fz).fx
    b = evaluate(p, kappa, np.full_like(kappa, p['ply_steer']), 0 * kappa, fz).fx
    np.testing.assert_allclose(b, a, rtol=1e-9, atol=1e-9 * np.max(np.abs(a)))
    # the lateral behaviour is the data's
    err = worst_errors(truth, p, *clean_program(truth)[0])
    assert err['fy'] < 0.01, err
    text = (tmp_path / 'r.md').read_text()
    assert 'taken from the base tire bridgestone_p225_40r18' in text


def test_a_fit_ends_its_load_range_where_the_decay_leaves_no_sliding():
    """The preset rule for fit outputs: D <= 0.75 over the range, and a note says why."""
    published = load_preset('continental_p265_70r17')
    full = published.replace({'load_range': [published.load_range[0], 13349.11306739676]})
    result = fit(synthesize(full, seed=5), 'auto', refine=False)
    lo, hi = result.params.load_range
    assert hi < 13000.0
    assert any('friction decay exceeds 0.75' in n for n in result.notes)
    fz = np.linspace(lo, hi, 501)
    for d in 'xy':
        d1, d2, d3 = result.params[f'friction.{d}.decay']
        assert ((d1 * fz + d2) * fz + d3).max() <= 0.75 + 1e-9
