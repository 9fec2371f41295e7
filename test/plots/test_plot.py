"""tire-model plot and curves: the files exist and what they show is the model."""

import csv
import math

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.cli.main import main
from tire_model_ros.fitting.flat_track import synthesize
from tire_model_ros.fitting.measurements import write_csv
from tire_model_ros.plots.curves import curves, figures
from tire_model_ros.plots.figures import render

pytest.importorskip('matplotlib')


def expected(fig, c, convention):
    """Return the plotted (x, y) of curve ``c``, computed here from the model's outputs."""
    flip = -1.0 if convention == 'iso' else 1.0
    out = evaluate(c.params, c.kappa, c.alpha, c.gamma, c.fz)
    alpha, kappa = flip * np.degrees(c.alpha), flip * c.kappa
    fx, fy, mz, mx = out.fx, flip * out.fy, flip * out.mz, out.mx
    if fig.startswith('load_'):
        # the zero-slip slopes of Salaani's eq 53-56: (4/pi) C_alpha, (4/pi) C_kappa, and
        # Mz/(-Fy) -> pi t_z / (4 m0^2); the arm is eq 57's t_x
        m0 = c.params['aligning_moment.m0']
        quantity = {'mu_px': out.mu_peak_x, 'mu_py': out.mu_peak_y,
                    'C_alpha': 4 / math.pi * out.cornering_stiffness,
                    'C_kappa': 4 / math.pi * out.longitudinal_stiffness,
                    't_z': 1e3 * math.pi / (4 * m0 * m0) * out.trail,
                    't_x': 1e3 * out.overturning_arm}
        return c.fz, quantity[c.series.split()[0]]
    return {'fy_alpha': (alpha, fy), 'fx_kappa': (kappa, fx), 'mz_alpha': (alpha, mz),
            'mz_fy': (fy, mz), 'mx_fy': (fy, mx), 'fy_kappa': (kappa, fy),
            'fx_alpha': (alpha, fx), 'friction_ellipse': (fx, fy)}[fig]


class Tagged:
    """A curve with the parameters it was drawn from."""

    def __init__(self, curve, params):
        self.__dict__.update(curve.__dict__)
        self.params = params


@pytest.mark.parametrize('convention', ['sae', 'iso'])
def test_plotted_lines_are_the_model(convention):
    tire, other = load_preset('goodyear_p225_60r16'), load_preset('bridgestone_p225_40r18')
    figs = render(tire, convention, compare=other)
    model = curves(tire, convention=convention)
    loads = sorted({float(c.fz[0]) for c in model if c.figure == 'fy_alpha'})
    second = curves(other, loads, convention=convention)  # drawn at the first tire's loads
    assert set(figs) == set(figures(convention))
    for name, fig in figs.items():
        ax = fig.axes[0]
        for gid, params, items in (('model', tire, model), ('compare', other, second)):
            lines = [ln for ln in ax.get_lines() if ln.get_gid() == gid]
            mine = [c for c in items if c.figure == name]
            assert len(lines) == len(mine) > 0, name
            for line, c in zip(lines, mine):
                x, y = expected(name, Tagged(c, params), convention)
                np.testing.assert_allclose(line.get_xdata(), x, rtol=1e-12, atol=1e-9)
                # the stiffnesses and the trail are slopes at zero slip, the formulas above
                # at the curve's centre alpha = ply_steer: up to 1e-3 apart
                rtol = 2e-3 if name.startswith('load_') else 1e-12
                np.testing.assert_allclose(line.get_ydata(), y, rtol=rtol, atol=1e-9)
                assert np.all(np.isfinite(y))
        assert ax.get_title() and '[' in ax.get_xlabel() and '[' in ax.get_ylabel()
        assert ax.get_legend() is not None


def test_curves_are_evaluated_where_their_labels_say():
    tire = load_preset('default')
    for c in curves(tire, loads=[3000.0, 6000.0], alphas_deg=[3.0], kappas=[0.1]):
        if c.series.startswith('Fz = '):
            assert np.all(c.fz == float(c.series.split()[2]))
        elif c.series.startswith('alpha = '):
            assert np.allclose(np.degrees(c.alpha), float(c.series.split()[2]))
            assert np.all(c.fz == 6000.0)  # the middle load
        elif c.series.startswith('kappa = '):
            assert np.allclose(c.kappa, float(c.series.split()[2]))
    pure = [c for c in curves(tire) if c.figure == 'fy_alpha']
    assert all(np.all(c.kappa == 0) and np.all(c.gamma == 0) for c in pure)
    assert max(np.max(np.abs(np.degrees(c.alpha))) for c in pure) == pytest.approx(15.0)


def test_measured_overlay_shows_the_measured_rows():
    tire = load_preset('default')
    data = synthesize(tire, seed=1)
    figs = render(tire, 'sae', data=data)
    dots = [ln for ln in figs['fy_alpha'].axes[0].get_lines() if ln.get_gid() == 'data']
    assert dots
    lateral = data.lateral_mask() & data.upright_mask()
    measured = set(zip(np.degrees(data.alpha[lateral]).round(9), data.fy[lateral].round(6)))
    shown = {(round(x, 9), round(y, 6)) for ln in dots for x, y in ln.get_xydata()}
    assert shown == measured
    ellipse = [ln for ln in figs['friction_ellipse'].axes[0].get_lines()
               if ln.get_gid() == 'data']
    assert ellipse  # combined-slip rows drawn with the curve of their slip angle


def test_cli_plot_writes_pngs(tmp_path):
    data = tmp_path / 'data.csv'
    write_csv(synthesize(load_preset('default'), seed=2), data)
    out = tmp_path / 'plots'
    assert main(['plot', 'default', '-o', str(out), '--data', str(data), '--compare',
                 'bridgestone_p225_40r18']) == 0
    pngs = sorted(out.glob('*.png'))
    assert [p.stem for p in pngs] == sorted(figures('sae'))
    for p in pngs:
        assert p.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n' and p.stat().st_size > 10000


def test_cli_curves_csv_is_the_model(tmp_path):
    path = tmp_path / 'c.csv'
    assert main(['curves', 'continental_p265_70r17', '-o', str(path), '--fz', '2000,5000',
                 '--convention', 'iso']) == 0
    tire = load_preset('continental_p265_70r17')
    rows = list(csv.DictReader(path.open()))
    assert {r['figure'] for r in rows} == set(figures('iso'))
    by = {}
    for r in rows:
        by.setdefault((r['figure'], r['series']), []).append(r)
    for (fig, series), items in by.items():
        c = type('C', (), {})()
        c.series, c.params = series, tire
        c.fz, c.kappa, c.alpha, c.gamma = (np.array([float(r[k]) for r in items]) for k in (
            'fz', 'kappa_sae', 'alpha_sae', 'gamma'))
        x, y = expected(fig, c, 'iso')
        np.testing.assert_allclose([float(r['x']) for r in items], x, rtol=1e-8, atol=1e-6)
        rtol = 2e-3 if fig.startswith('load_') else 1e-8
        np.testing.assert_allclose([float(r['y']) for r in items], y, rtol=rtol, atol=1e-6)
        assert items[0]['y_quantity'] == figures('iso')[fig].y_label


def test_cli_plot_bad_input_is_a_clear_error(tmp_path, capsys):
    assert main(['plot', str(tmp_path / 'none.yaml'), '-o', str(tmp_path / 'p')]) == 2
    assert 'cannot read file' in capsys.readouterr().err
    assert main(['plot', 'no_such_tire', '-o', str(tmp_path / 'p')]) == 2
    assert 'unknown preset' in capsys.readouterr().err
    assert not (tmp_path / 'p').exists()


def test_angles_are_shown_in_degrees():
    c = next(c for c in curves(load_preset('default')) if c.figure == 'fy_alpha')
    assert c.x[0] == pytest.approx(-15.0) and c.alpha[0] == pytest.approx(-math.radians(15))
