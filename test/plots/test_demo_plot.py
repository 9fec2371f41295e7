"""
The MuJoCo demo's PNG: the data each panel plots (issue 22, item 2.4).

The deflection panel plots the carcass deflection its label names, Fx / k_x in mm,
bounded by the friction the road gives (not the transient-slip state sigma kappa',
which reached -115 mm on a stop); a parked car's trajectory is drawn in mm with tick
labels that do not run together; the figure's title sits above the subplots' titles.
The figure is taken from matplotlib before it is closed and its lines read back.
"""

from dataclasses import replace

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.mujoco_car import CarParameters
from tire_model_ros.demo.mujoco_run import rest_time, simulate
from tire_model_ros.demo.tire_estimates import with_geometry
from tire_model_ros.demo.wrench_sources import InProcessWrenchSource

mujoco = pytest.importorskip('mujoco')
matplotlib = pytest.importorskip('matplotlib')

TIRE = with_geometry(load_preset('goodyear_p225_60r16'))
KX = TIRE['transient.longitudinal_stiffness']


def figure_of(h, tmp_path, monkeypatch, name):
    """Draw the demo's PNG of run ``h``; return the figure (kept open) and the PNG."""
    import matplotlib.pyplot as plt
    from tire_model_ros.plots.demo_plot import write_mujoco_plot
    kept = []
    monkeypatch.setattr(plt, 'close', kept.append)
    path = tmp_path / f'{name}.png'
    write_mujoco_plot(h, str(path), name, rest_time(h), TIRE)
    assert path.stat().st_size > 10_000 and len(kept) == 1
    return kept[0]


def run(name, duration):
    m = replace(md.MANEUVERS[name](), duration=duration)
    return simulate(m, InProcessWrenchSource(TIRE), 1e-3, params=CarParameters.for_tire(TIRE))


def test_the_deflection_panel_plots_fx_over_the_carcass_stiffness(tmp_path, monkeypatch):
    h = run('braking_lockup', 5.0)        # slides to a stop, then stands
    fig = figure_of(h, tmp_path, monkeypatch, 'braking_lockup')
    panel = fig.axes[7]                                  # third row, middle
    assert 'Fx / k_x [mm]' in panel.get_ylabel()
    lines = panel.get_lines()
    assert len(lines) == 4
    for i, line in enumerate(lines):
        np.testing.assert_allclose(line.get_ydata(), 1e3 * h['fx'][:, i] / KX, rtol=1e-12)
    plotted = 1e-3 * np.array([line.get_ydata() for line in lines]).T     # (n, 4) [m]
    # a deflection the road can hold: at most mu_peak Fz / k_x at every sample
    ok = h['fz'] > 0
    mu = evaluate(TIRE, h['kappa'][ok], h['alpha'][ok], 0.0, h['fz'][ok]).mu_peak_x
    assert np.all(np.abs(plotted[ok]) <= 1.05 * mu * h['fz'][ok] / KX)
    # ... where the transient state sigma kappa' of the sliding stop is far beyond it
    assert np.nanmax(np.abs(h['carcass_u'])) > 3 * np.abs(plotted).max()


def test_a_parked_cars_trajectory_is_in_mm_and_the_title_clears_the_subplots(
        tmp_path, monkeypatch):
    h = run('park_on_grade', 1.5)
    fig = figure_of(h, tmp_path, monkeypatch, 'park_on_grade')
    trajectory = fig.axes[0]
    assert trajectory.get_xlabel() == 'x [mm]' and trajectory.get_ylabel().startswith('y [mm]')
    np.testing.assert_allclose(trajectory.get_lines()[0].get_xdata(), 1e3 * h['x'])
    # parked, the two agree: the carcass is the spring that holds the car on the grade
    late = h['t'] > 1.0
    plotted = 1e-3 * np.array([line.get_ydata() for line in fig.axes[7].get_lines()]).T
    np.testing.assert_allclose(plotted[late], h['carcass_u'][late], rtol=0.03)
    fig.canvas.draw()
    renderer = fig.canvas.get_renderer()
    labels = [t.get_window_extent(renderer) for t in trajectory.get_xticklabels()
              if t.get_text()]
    assert len(labels) >= 2
    for a, b in zip(labels, labels[1:]):
        assert a.x1 < b.x0, 'the x tick labels run together'
    top = fig._suptitle.get_window_extent(renderer)
    for ax in fig.axes:
        assert ax.title.get_window_extent(renderer).y1 <= top.y0, ax.get_title()
