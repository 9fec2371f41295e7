"""
The MuJoCo demo's summary prints the figures that mean something for the maneuver.

Issue 22, item 2.2: a stopping distance counts from the brakes' application (not the
drive before it), a car that never braked to stop prints no stopping figures and no
mean deceleration, a straight run no peaks of a turn, and every figure is defined in
docs/demo.md. Runs in process, the steady-state tire, 1 ms steps.
"""

from dataclasses import replace
import re

from conftest import ROOT
import numpy as np
import pytest
from tire_model_ros import load_preset
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.mujoco_car import CarParameters
from tire_model_ros.demo.mujoco_run import FIGURES, simulate, summary
from tire_model_ros.demo.tire_estimates import with_geometry
from tire_model_ros.demo.wrench_sources import InProcessWrenchSource

# the demo modules import without mujoco (it is optional); the car needs it
pytest.importorskip('mujoco')

TIRE = with_geometry(load_preset('goodyear_p225_60r16'))
STOP = {'stopping_distance_m', 'stopping_time_s', 'mean_deceleration_mps2',
        'min_wheel_speed_radps'}
TURN = {'peak_lateral_acceleration_mps2', 'peak_yaw_rate_radps'}


def run(name, duration):
    m = replace(md.MANEUVERS[name](), duration=duration)
    h = simulate(m, InProcessWrenchSource(TIRE), 1e-3, params=CarParameters.for_tire(TIRE))
    return m, h, summary(h, m)


def test_every_figure_is_defined_in_docs_demo():
    text = (ROOT / 'docs' / 'demo.md').read_text()
    summary_section = text[text.index('**The summary**'):]
    for key in FIGURES:
        assert re.search(rf'`{key}`', summary_section), key


@pytest.mark.parametrize('name, duration', [('park_on_grade', 1.5), ('wheel_drop', 1.0),
                                            ('coast', 0.5), ('hold_on_grade', 1.0)])
def test_a_car_that_never_brakes_to_stop_prints_no_stop_and_no_turn(name, duration):
    _, _, s = run(name, duration)
    assert set(s) <= set(FIGURES)
    assert not set(s) & (STOP | TURN), s
    assert {'duration_s', 'distance_m', 'final_speed_mps'} <= set(s)


def test_stop_and_hold_counts_its_stop_from_the_brakes_not_from_the_start():
    m, h, s = run('stop_and_hold', 6.0)
    t, speed = h['t'], h['speed']
    start = np.searchsorted(t, m.brake_start)
    rest = start + np.argmax(speed[start:] < 0.01)
    steps = np.hypot(np.diff(h['x']), np.diff(h['y']))
    assert s['stopping_distance_m'] == pytest.approx(np.sum(steps[start:rest]))
    assert s['stopping_time_s'] == pytest.approx(t[rest] - t[start])
    # from about 7 m/s: a few metres, not the 15 m of the whole run
    assert 1.0 < s['stopping_distance_m'] < 0.5 * s['distance_m']
    assert s['mean_deceleration_mps2'] == pytest.approx(speed[start] / (t[rest] - t[start]),
                                                        rel=2e-3)
    assert not set(s) & TURN


def test_a_steered_run_prints_its_peaks_and_no_stop():
    _, _, s = run('step_steer', 1.5)
    assert TURN <= set(s) and not set(s) & STOP
    assert s['peak_lateral_acceleration_mps2'] > 1.0
