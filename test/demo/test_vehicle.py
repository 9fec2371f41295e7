"""Physical sense of the closed loop: the vehicle with the tire node's own serving code."""

import math

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.core.load_transfer import G
from tire_model_ros.core.wheels import FOUR_WHEELS as WHEELS
from tire_model_ros.demo.drivers import simulate, step_steer, straight_braking, summary
from tire_model_ros.demo.vehicle import VehicleParameters
from tire_model_ros.serving.assembly import build_service

P = VehicleParameters()


def tire_node_rules(overrides=None):
    """Wrenches as tire_force_node computes them (its WheelService), in process."""
    svc = build_service({'max_load_age': 0.0, **(overrides or {})})

    def wrenches(t, kappa, alpha, gamma, fz):
        out = np.zeros((4, 6))
        stamp = int(round(t * 1e9))
        for i, w in enumerate(WHEELS):
            ch = svc.channels[w]
            svc.on_load(ch, stamp, float(fz[i]))
            _, res = svc.on_kinematics(ch, stamp, float(kappa[i]), float(alpha[i]),
                                       float(gamma[i]))
            out[i] = res
        return out
    return wrenches


def test_straight_braking_bounded_by_friction_and_locks_only_above_it():
    tire = load_preset('default')
    static = np.array([P.mass * G * (P.wheelbase - P.cg_to_front) / P.wheelbase / 2] * 2
                      + [P.mass * G * P.cg_to_front / P.wheelbase / 2] * 2)
    mu_max = float(np.max(evaluate(tire, 0.0, 0.0, 0.0, np.linspace(1000, 8000, 50)).mu_peak_x))
    soft = simulate(P, straight_braking(False), tire_node_rules())
    hard = simulate(P, straight_braking(True), tire_node_rules())
    for log in (soft, hard):
        assert np.max(-log['ax']) <= mu_max * G * (1 + 1e-9)
    # moderate torque (below mu * Fz * R at every wheel): no wheel locks before the stop
    assert np.all(900.0 < mu_max * static[:2] * P.wheel_radius)
    rolling = soft['u'] > 1.0
    assert np.all(soft['omega'][rolling] > 0.5)
    # torque above the available friction torque: the wheels lock, decel ~ sliding mu g
    assert np.any(hard['omega'][:, 0] == 0.0)
    locked = np.all(hard['omega'] == 0.0, axis=1) & (hard['u'] > 3.0)
    mu_s = evaluate(tire, 1.0, 0.0, 0.0, static).mu_sliding_x
    assert np.mean(-hard['ax'][locked]) == pytest.approx(np.mean(mu_s) * G, rel=0.08)
    assert summary(hard)['distance_m'] < summary(soft)['distance_m']


def test_steady_cornering_matches_the_linear_bicycle_model():
    """
    Compare a small steer (a_y ~ 0.7 m/s^2) with the linear bicycle model.

    Axle cornering stiffnesses 2 (4/pi) C_alpha at the static loads, and each axle's
    force acting its pneumatic trail (4/pi) t_z behind the axle (the tires' aligning
    moments). No ply steer, so no offset. Tolerance 2 %: drive slip and load transfer are
    outside the model.
    """
    steer = 0.005
    log = simulate(P, step_steer(steer), tire_node_rules({'tire.ply_steer': 0.0}))
    tire = load_preset('default').replace({'ply_steer': 0.0})
    a, b = P.cg_to_front, P.wheelbase - P.cg_to_front
    axle = {}
    for name, fz in (('f', P.mass * G * b / P.wheelbase / 2),
                     ('r', P.mass * G * a / P.wheelbase / 2)):
        small = evaluate(tire, 0.0, 1e-5, 0.0, fz)
        axle[name] = (2 * 4 / math.pi * small.cornering_stiffness, -small.mz / small.fy0)
    (c_f, t_f), (c_r, t_r) = axle['f'], axle['r']
    tail = log['t'] > 3.0
    u, r = np.mean(log['u'][tail]), np.mean(log['r'][tail])
    # unknowns v, r: lateral balance and yaw balance with ISO slip angles
    #   Fy_f = c_f (delta - (v + a r)/u), Fy_r = c_r (b r - v)/u
    m = P.mass
    lhs = np.array([[-c_f / u - c_r / u, -c_f * a / u + c_r * b / u - m * u],
                    [-(a - t_f) * c_f / u + (b + t_r) * c_r / u,
                     -(a - t_f) * c_f * a / u - (b + t_r) * c_r * b / u]])
    rhs = np.array([-c_f * steer, -(a - t_f) * c_f * steer])
    v_pred, r_pred = np.linalg.solve(lhs, rhs)
    assert r == pytest.approx(r_pred, rel=0.02)
    assert np.mean(log['v'][tail]) == pytest.approx(v_pred, rel=0.05, abs=1e-3)
    assert np.max(np.abs(log['ay'][tail])) < 1.0


def test_left_and_right_mirror_in_a_symmetric_maneuver():
    rules = {'tire.ply_steer': 0.0}
    left = simulate(P, step_steer(0.03), tire_node_rules(rules))
    right = simulate(P, step_steer(-0.03), tire_node_rules(rules))
    np.testing.assert_allclose(left['y'], -right['y'], atol=1e-9)
    np.testing.assert_allclose(left['r'], -right['r'], atol=1e-12)
    # the left wheels of one run are the right wheels of the other
    np.testing.assert_allclose(left['fy'][:, [0, 2]], -right['fy'][:, [1, 3]], atol=1e-6)
    np.testing.assert_allclose(left['fz'][:, [0, 2]], right['fz'][:, [1, 3]], atol=1e-6)
    assert left['fz'][-1, 1] > left['fz'][-1, 0]  # a left turn loads the right wheels


def test_vehicle_parameters_validated(tmp_path):
    with pytest.raises(ValueError, match='vehicle.mass = -1'):
        VehicleParameters(mass=-1)
    path = tmp_path / 'v.yaml'
    path.write_text('vehicle: {mass: 1400.0, wing: 2}')
    with pytest.raises(ValueError, match="unknown vehicle parameters \\['wing'\\]"):
        VehicleParameters.from_yaml(path)


@pytest.mark.ros
def test_closed_loop_over_dds_equals_the_in_process_loop(tmp_path):
    """
    Run tire nodes and vehicle node in separate processes, over DDS.

    The lockstep makes the DDS run the same computation as the in-process loop, step for
    step.
    """
    from pathlib import Path
    import shutil
    import subprocess
    import sys

    from conftest import ROOT
    from fixtures.ros_harness import NodeProcess
    from tire_model_ros.demo.drivers import braking_in_turn
    from tire_model_ros.io.bags import read_messages
    config = ROOT / 'config' / 'passenger_car.yaml'
    front = NodeProcess(config, 'front_tires', namespace='sim')
    rear = NodeProcess(config, 'rear_tires', namespace='sim')
    exe = shutil.which('vehicle_sim_node', path=str(Path(sys.executable).parent))
    try:
        res = subprocess.run(
            [exe, '--ros-args', '-p', 'maneuver:=braking_in_turn', '-p', 'duration:=2.0',
             '-p', 'tire_namespace:=sim', '-p', f'bag:={tmp_path / "run"}',
             '-p', f'vehicle_file:={ROOT / "config" / "vehicle.yaml"}'],
            capture_output=True, text=True, timeout=120)
    finally:
        assert front.stop() == 0 and rear.stop() == 0
    assert res.returncode == 0, res.stdout + res.stderr
    # the same maneuver in process, with the same two tire setups (front and rear files)
    values = {'max_load_age': 0.1}
    front_rules = tire_node_rules(values)
    rear_rules = tire_node_rules({**values, 'tire.friction.y.peak': 1.0735582})

    def both(t, k, a, g, f):
        out = front_rules(t, k, a, g, f)
        out[2:] = rear_rules(t, k, a, g, f)[2:]
        return out
    from dataclasses import replace
    log = simulate(VehicleParameters.from_yaml(ROOT / 'config' / 'vehicle.yaml'),
                   replace(braking_in_turn(), duration=2.0), both)
    s = summary(log)
    line = next(x for x in res.stdout.splitlines() if 'distance_m' in x)
    assert float(line.split(':')[1]) == pytest.approx(s['distance_m'], abs=1e-3)
    line = next(x for x in res.stdout.splitlines() if 'peak_yaw_rate' in x)
    assert float(line.split(':')[1]) == pytest.approx(s['peak_yaw_rate_radps'], abs=1e-3)
    wrenches = [raw for topic, _, _, raw in read_messages(tmp_path / 'run')
                if topic == '/front_left/wrench']
    assert len(wrenches) == len(log['t']) == 1000
    # the vehicle's state is in the bag as odometry, one a step, and ends where it ended
    from tire_model_ros.io.bags import typestore
    odom = [typestore().deserialize_cdr(raw, t) for topic, t, _, raw in
            read_messages(tmp_path / 'run') if topic == '/odom']
    assert len(odom) == 1000
    end = odom[-1].pose.pose.position
    assert math.hypot(end.x, end.y) == pytest.approx(s['distance_m'], rel=0.02)


@pytest.mark.ros
def test_the_demo_warns_about_tire_nodes_it_did_not_start(tmp_path):
    """Issue 13, item 8: a second front_tires in the same graph mixes its wrenches in."""
    from pathlib import Path
    import shutil
    import subprocess
    import sys
    import time

    from conftest import ROOT
    from fixtures.ros_harness import NodeProcess
    config = ROOT / 'config' / 'passenger_car.yaml'
    nodes = [NodeProcess(config, name, namespace='strangers')
             for name in ('front_tires', 'rear_tires', 'front_tires')]
    exe = shutil.which('vehicle_sim_node', path=str(Path(sys.executable).parent))
    try:
        # a run may start before the second front node is discovered: run until it is seen
        end = time.monotonic() + 30
        res = None
        while res is None or ('2 tire nodes answer front_left' not in res.stderr
                              and time.monotonic() < end):
            res = subprocess.run([exe, '--ros-args', '-p', 'maneuver:=step_steer', '-p',
                                  'duration:=0.02', '-p', 'tire_namespace:=strangers'],
                                 capture_output=True, text=True, timeout=120)
            assert res.returncode == 0, res.stdout + res.stderr
    finally:
        assert all(n.stop() == 0 for n in nodes)
    assert '2 tire nodes answer front_left/kinematics' in res.stderr, res.stderr
    assert 'ROS_DOMAIN_ID' in res.stderr
