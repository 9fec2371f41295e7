"""
The planar demo's record of a run (issue 13, items 19 and 20).

The bag holds the vehicle's state as nav_msgs/Odometry beside every wheel's inputs and
wrench, stamped as they were exchanged; it is a folder without a ``.bag`` suffix; and the
start of a maneuver is not reported as its peak. Bags are read back with rosbags' own
deserializer, and the checks are kinematics and the circle's a_y = u^2 / R.
"""

from dataclasses import replace
import math
from pathlib import Path
import re
import shutil
import subprocess
import sys

from conftest import ROOT
import numpy as np
import pytest
from tire_model_ros.core.wheels import FOUR_WHEELS
from tire_model_ros.demo.drivers import braking_in_turn, constant_radius, simulate, summary
from tire_model_ros.demo.vehicle import VehicleParameters
from tire_model_ros.io.bags import bag_topics, read_messages, typestore
from tire_model_ros.io.demo_bags import write_vehicle_bag
from tire_model_ros.serving.assembly import build_service

S = 1_000_000_000


def node_rules(calls):
    """Wrenches as the tire node serves them (its WheelService), noting each call's time."""
    svc = build_service({'max_load_age': 0.0})

    def wrenches(t, kappa, alpha, gamma, fz):
        calls.append(t)
        out = np.zeros((4, 6))
        for i, w in enumerate(FOUR_WHEELS):
            ch = svc.channels[w]
            svc.on_load(ch, 0, float(fz[i]))
            out[i] = svc.on_kinematics(ch, 0, float(kappa[i]), float(alpha[i]),
                                       float(gamma[i]))[1]
        return out
    return wrenches


def test_the_demo_bag_records_the_vehicle_state_as_odometry(tmp_path):
    dt = 0.002
    calls = []
    log = simulate(VehicleParameters(), replace(braking_in_turn(), duration=2.0),
                   node_rules(calls), dt)
    n = write_vehicle_bag(str(tmp_path / 'run'), log)
    steps = len(calls)
    assert n == steps * 13   # 4 wheels x (kinematics, load, wrench) + odometry
    assert bag_topics(tmp_path / 'run')['/odom'] == 'nav_msgs/msg/Odometry'
    ts = typestore()
    odom, wrench_stamps = [], []
    for topic, msgtype, log_ns, raw in read_messages(tmp_path / 'run'):
        msg = ts.deserialize_cdr(raw, msgtype)
        stamp = msg.header.stamp.sec * S + msg.header.stamp.nanosec
        if topic == '/odom':
            assert log_ns == stamp
            odom.append((stamp, msg))
        elif topic == '/front_left/wrench':
            wrench_stamps.append(stamp)
    assert len(odom) == steps
    # each wheel message carries the stamp it was exchanged with: the step's start
    assert wrench_stamps == [round((t + 1.0) * S) for t in calls]
    # the state after each step: stamped one step later
    assert [s for s, _ in odom] == [round((t + dt + 1.0) * S) for t in calls]
    xs, ys, yaws, us, vs, rs = ([] for _ in range(6))
    for _, m in odom:
        assert m.header.frame_id == 'odom' and m.child_frame_id == 'base_link'
        q = m.pose.pose.orientation
        assert q.x == q.y == 0.0
        assert math.isclose(q.z * q.z + q.w * q.w, 1.0, rel_tol=1e-12)
        assert m.pose.pose.position.z == 0.0 and m.twist.twist.linear.z == 0.0
        xs.append(m.pose.pose.position.x)
        ys.append(m.pose.pose.position.y)
        yaws.append(2.0 * math.atan2(q.z, q.w))
        us.append(m.twist.twist.linear.x)
        vs.append(m.twist.twist.linear.y)
        rs.append(m.twist.twist.angular.z)
    xs, ys, yaws, us, vs, rs = map(np.array, (xs, ys, yaws, us, vs, rs))
    # kinematics: the path is the body velocity turned by the yaw, the yaw the yaw rate
    vx = us * np.cos(yaws) - vs * np.sin(yaws)
    vy = us * np.sin(yaws) + vs * np.cos(yaws)
    np.testing.assert_allclose(np.diff(xs) / dt, 0.5 * (vx[1:] + vx[:-1]), atol=0.05)
    np.testing.assert_allclose(np.diff(ys) / dt, 0.5 * (vy[1:] + vy[:-1]), atol=0.05)
    np.testing.assert_allclose(np.diff(np.unwrap(yaws)) / dt, 0.5 * (rs[1:] + rs[:-1]),
                               atol=2e-3)
    # the car turned left (steer > 0) and slowed down (braking from 1.5 s)
    assert rs[-1] > 0 and yaws[-1] > 0 and us[-1] < us[0]


@pytest.mark.ros
def test_a_bag_named_with_a_bag_suffix_is_refused():
    exe = shutil.which('vehicle_sim_node', path=str(Path(sys.executable).parent))
    res = subprocess.run([exe, '--ros-args', '-p', 'bag:=out/run.bag'], capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 2
    lines = res.stderr.splitlines()
    assert len(lines) == 1 and '.bag' in lines[0] and 'folder' in lines[0], lines


@pytest.mark.parametrize('script', ['demo.sh', 'demo_planar.sh'])
def test_the_demo_scripts_name_their_bags_without_a_suffix(script):
    text = (ROOT / 'scripts' / script).read_text()
    bags = re.findall(r'bag:="?([^" ]+)', text)
    assert bags, f'{script} records no bag'
    assert not any(b.rstrip('/').endswith('.bag') for b in bags), bags


def test_the_constant_radius_peak_is_the_circle_not_the_start():
    """
    a_y on a circle of radius R is u^2 / R: the reported peak is the run's, not a spike.

    The maneuver speeds up from 8 m/s on a 60 m radius; the peak lateral acceleration must
    lie within a few percent of max(u)^2 / R (the issue's start-up spike was 5.42 m/s^2
    against 4.04).
    """
    radius = 60.0
    log = simulate(VehicleParameters(), constant_radius(radius), node_rules([]), 0.004)
    peak = summary(log)['peak_lateral_acceleration_mps2']
    circle = float(np.max(log['u'])) ** 2 / radius
    assert peak == pytest.approx(circle, rel=0.05), (peak, circle)
