"""
Transient slip and standstill in closed loop with the MuJoCo car (issue 16).

The wrench source is the package in process (InProcessWrenchSource: wheel.wheel_state +
transient.wheel_stage + the model), 1 ms steps, the Goodyear preset with the demo's
estimated geometry and carcass stiffnesses (demo.tire_estimates: k_x = 4e5, k_y = 1.6e5
N/m). Checked against physics: a parked car's tires are springs carrying the grade's
pull, F = k u; the car holds still where the steady-state tire creeps; a car braked to a
stop stays stopped; a run does not start with a force spike.
"""

import math

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.mujoco_run import simulate, summary
from tire_model_ros.demo.tire_estimates import with_geometry, with_transient
from tire_model_ros.demo.wrench_sources import InProcessWrenchSource, SpinJacobian
from tire_model_ros.transient.wheel_stage import TransientWheel
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

G = 9.81
STEADY = with_geometry(load_preset('goodyear_p225_60r16')).replace({
    'transient.longitudinal_stiffness': 0.0, 'transient.lateral_stiffness': 0.0})
TIRE = with_transient(STEADY)
KX = TIRE['transient.longitudinal_stiffness']


def test_the_demo_tire_has_the_estimated_carcass():
    assert (KX, TIRE['transient.lateral_stiffness']) == (4.0e5, 1.6e5)
    assert STEADY['transient.longitudinal_stiffness'] == 0.0      # the preset: steady
    assert with_transient(TIRE) is TIRE                            # given values are kept


def spin_torque(speed, omega, step):
    """Return -R_l Fx one step after rolling freely at ``speed``, now at ``omega``."""
    adapter = WheelStateAdapter(TIRE, wrench_frame='world')
    p, q = (0.0, 0.0, 0.32), (0.0, 0.0, 0.0, 1.0)
    tw = TransientWheel(TIRE)
    tw.before(adapter.inputs(p, q, (speed, 0.0, 0.0), (0.0, speed / 0.33, 0.0), load=4000.0),
              0.0)
    i = tw.before(adapter.inputs(p, q, (speed, 0.0, 0.0), (0.0, omega, 0.0), load=4000.0),
                  step)
    r = tw.after(i, TIRE.model.point(TIRE.coefficients, i.kappa, i.alpha, i.gamma, i.fz,
                                     1.0, None, i.speed, None))
    return -i.loaded_radius * r.fx, i, tw


def test_the_spin_stabiliser_is_the_slope_through_the_deflection():
    """The slope -dT_spin/d(omega) of one step, against a finite difference of the stage."""
    jac = SpinJacobian(TIRE)
    for speed, slip in ((0.0, 0.0), (0.4, 0.05), (3.0, 0.02), (20.0, 0.01)):
        omega = (1.0 - slip) * speed / 0.33
        for step in (1e-3, 1e-2):
            _, i, tw = spin_torque(speed, omega, step)
            h = 1e-6
            slope = -(spin_torque(speed, omega + h, step)[0]
                      - spin_torque(speed, omega - h, step)[0]) / (2 * h)
            assert jac(i, i.kappa, i.alpha, tw, step) == pytest.approx(slope, rel=0.02)


def run(maneuver, tire=TIRE):
    pytest.importorskip('mujoco')
    return simulate(maneuver, InProcessWrenchSource(tire), 1e-3)


def test_parked_on_a_ten_percent_grade_the_car_stays_put():
    """
    Brakes on, 10 % grade, 10 s: the tires are springs carrying m g sin(theta).

    Each tire's contact point deflects by u = Fx / k_x (the linear range: Fx is 9 % of
    its friction limit), the car settles on its springs within 1 s and then creeps less
    than 0.5 mm (the brake's viscous deadband, omega_s atanh(T/B): 0.05 mm over 9 s).
    """
    h = run(md.park_on_grade())
    s = summary(h)
    pull = 1500.0 * G * math.sin(math.atan(0.1))
    assert h['fx'][-1].sum() == pytest.approx(pull, rel=1e-3)       # uphill, ISO +x
    np.testing.assert_allclose(h['carcass_u'][-1], h['fx'][-1] / KX, rtol=0.03)
    assert s['creep_m'] < 0.006                                     # a few mm, settling
    assert s['creep_settled_m'] < 5e-4
    assert np.abs(h['u'][h['t'] > 1.0]).max() < 1e-3


def test_on_the_grade_the_steady_state_tire_creeps():
    """The contrast: at standstill the steady-state slips act as a damper, not a spring."""
    h = run(md.park_on_grade(duration=3.0), STEADY)
    late = h['t'] > 1.0
    assert np.all(h['u'][late] < -1e-3)                          # rolls back, > 1 mm/s
    assert summary(h)['creep_settled_m'] > 0.003


def test_braked_to_a_stop_the_car_stays_stopped():
    """Accelerate, brake to a full stop, 10 s standing: it rocks back once, then holds."""
    h = run(md.stop_and_hold())
    s = summary(h)
    t, u = h['t'], h['u']
    assert 6.5 < u.max() < 7.6 and np.all(np.isfinite(h['fx']))
    stop = np.argmax((t > 3.5) & (h['speed'] < 0.01))
    assert 4.0 < t[stop] < 5.5 and t[-1] - t[stop] > 9.5       # 10 s at a standstill
    braking = (t > 3.8) & (t < t[stop] - 0.1)
    mu = max(np.max(evaluate(TIRE, h['kappa'][braking], h['alpha'][braking], 0.0,
                             h['fz'][braking]).mu_peak_x), 1.0)
    assert -h['ax'][braking].mean() < mu * G                     # below the friction limit
    assert s['creep_m'] < 0.04                                   # rocks back on its springs
    assert s['creep_settled_m'] < 1e-3                           # then holds
    assert np.abs(u[t > t[stop] + 2.0]).max() < 1e-4
    assert np.abs(h['spin'][-1]).max() < 1e-3


@pytest.mark.parametrize('maneuver', [md.constant_radius(duration=3.0),
                                      md.step_steer(0.03, duration=1.5)])
def test_runs_start_without_a_force_spike(maneuver):
    """
    No lateral acceleration or tire force of the start-up exceeds the maneuver's own.

    constant_radius starts in its kinematic turn, step_steer straight; the tires start
    at the steady state of their first inputs (the first-step rule), so nothing jumps.
    """
    h = run(maneuver)
    ay, fy, start = np.abs(h['ay']), np.abs(h['fy']), h['t'] < 0.5
    assert ay[start].max() <= ay[~start].max() and fy[start].max() <= fy[~start].max()
    assert summary(h, settle_time=0.0)['peak_lateral_acceleration_mps2'] == \
        summary(h)['peak_lateral_acceleration_mps2']


@pytest.mark.parametrize('speed', [10.0, 20.0])
def test_in_a_step_steer_the_force_builds_over_the_relaxation_length(speed):
    """
    The front lateral force lags the steady-state tire's by about sigma_alpha / V.

    A first-order lag of time constant tau delays a ramp by tau; in closed loop (0.1 s
    smooth ramp, the yaw response feeding back on the slip angle) the delay of the 50 %
    crossing is measured at 0.55-0.75 tau: it must lie within 0.4-1.1 tau.
    """
    crossing = {}
    for tire in (STEADY, TIRE):
        h = run(md.step_steer(0.6 / speed, speed=speed, duration=0.9), tire)
        t, fy = h['t'], h['fy'][:, 0]
        crossing[tire is TIRE] = t[np.argmax(fy > 0.5 * fy[t < 0.8].max())]
    sigma = 4 / math.pi * evaluate(TIRE, 0.0, 0.0, 0.0, 4088.0).cornering_stiffness / 1.6e5
    assert 0.4 * sigma / speed <= crossing[True] - crossing[False] <= 1.1 * sigma / speed


def test_creep_is_counted_from_the_first_rest_after_driving():
    """A car that drove, stopped at 2 s and then creeps at 1 mm/s; a parked one likewise."""
    from tire_model_ros.demo.mujoco_run import History
    dt = 1e-3
    t = np.arange(0.0, 5.0, dt)
    speed = np.where(t < 1.0, 2.0 * t, np.where(t < 2.0 - dt / 2, 2.0, 1e-3))  # stops at 2 s
    for drove in (True, False):
        v = speed if drove else np.full(t.size, 1e-3)
        x = np.concatenate([[0.0], np.cumsum(v[:-1] * dt)])
        zeros = np.zeros(t.size)
        h = History('synthetic', dt, {'t': t, 'x': x, 'y': zeros, 'ay': zeros, 'r': zeros,
                                      'u': v, 'ax': zeros, 'speed': v, 'steer': zeros,
                                      'spin': np.zeros((t.size, 4))})
        s = summary(h)
        rest = 2.0 if drove else 0.0
        assert s['creep_m'] == pytest.approx(1e-3 * (5.0 - rest - dt), rel=1e-9)
        assert s['creep_settled_m'] == pytest.approx(1e-3 * (4.0 - rest - dt), rel=1e-9)
