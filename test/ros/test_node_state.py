"""
tire_force_node with ``input: state``: wheel states (nav_msgs/Odometry) in, wrenches out.

The expected wrench is derived here from the geometry of a rolling wheel, independently
of the package's kinematics: the contact point where the wheel plane's downward radial
line meets the road, the slips of Salaani's definitions at the contact point's velocity,
the core model at those slips, and the wrench carried to the wheel centre by rigid-body
statics.
"""

import math
import time

from fixtures.ros_harness import NodeProcess, set_parameters, write_params
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.io.cdr import OdometryWriter

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
S = 1_000_000_000
UP = np.array([0.0, 0.0, 1.0])


def rotation(q):
    """Return the matrix (world <- link) of the quaternion (x, y, z, w), normalised."""
    x, y, z, w = np.asarray(q, dtype=float) / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def yaw_roll(yaw, roll):
    """Return the quaternion of a yaw about world z followed by a roll about the heading."""
    cy, sy, cr, sr = math.cos(yaw / 2), math.sin(yaw / 2), math.cos(roll / 2), math.sin(roll / 2)
    # q_yaw * q_roll, (x, y, z, w)
    return (cy * sr, sy * sr, sy * cr, cy * cr)


def by_hand(tire, position, q, v_link, w_link, frame='wheel', floor=1.0):
    """
    Return the wrench at the wheel centre and the slips, derived from the wheel's geometry.

    Spin axis +y of the link; road z = 0; Re = R0 - delta / 3; load C_z delta + D_z
    d(delta)/dt; SAE slips kappa = (Vx - omega Re) / Vx, alpha = atan(-Vy / Vx)
    (ISO velocities, Vx above the slip-speed floor).
    """
    r0 = tire['geometry.unloaded_radius']
    cz, dz = tire['geometry.vertical_stiffness'], tire['geometry.vertical_damping']
    rot = rotation(q)
    axis = rot @ np.array([0.0, 1.0, 0.0])
    heading = np.cross(axis, UP)
    heading /= np.linalg.norm(heading)
    left = np.cross(UP, heading)
    gamma = math.asin(axis @ UP)                  # top leaning right: positive
    in_plane_up = UP - (UP @ axis) * axis
    down = -in_plane_up / np.linalg.norm(in_plane_up)
    centre = np.asarray(position, dtype=float)
    radius = centre[2] / -down[2]                 # along the wheel plane to the road
    lever = radius * down                         # contact point minus centre
    deflection = r0 - radius
    v = rot @ np.asarray(v_link, dtype=float)
    vx, vy = v @ heading, v @ left
    assert vx >= floor
    # the height changes at v_z; the loaded radius with it (no camber rate here)
    rate = -v[2] / math.cos(gamma)
    fz = cz * deflection + dz * rate
    omega = w_link[1]
    re = r0 - deflection / 3.0
    kappa, alpha = (vx - omega * re) / vx, math.atan(-vy / vx)
    out = evaluate(tire, kappa, alpha, gamma, fz, speed=abs(vx))
    force = out.fx * heading - out.fy * left + out.fz * UP       # ISO: y left, z up
    moment = out.mx * heading - out.my * left - out.mz * UP
    moment = moment + np.cross(lever, force)
    if frame == 'wheel':
        force, moment = rot.T @ force, rot.T @ moment
    return np.concatenate([force, moment]), (kappa, alpha, gamma, fz, deflection)


class StateDriver:
    """Publishes serialized wheel states; collects wrenches and diagnostics."""

    def __init__(self, ros, namespace, wheels):
        from diagnostic_msgs.msg import DiagnosticArray
        from geometry_msgs.msg import WrenchStamped
        from nav_msgs.msg import Odometry
        from rclpy.qos import QoSProfile, ReliabilityPolicy
        self.node, self.executor = ros
        qos = QoSProfile(depth=5000, reliability=ReliabilityPolicy.RELIABLE)
        self.pubs = {w: self.node.create_publisher(Odometry, f'/{namespace}/{w}/state', qos)
                     for w in wheels}
        self.wrenches = {w: [] for w in wheels}
        self.subs = [self.node.create_subscription(
            WrenchStamped, f'/{namespace}/{w}/wrench',
            lambda m, w=w: self.wrenches[w].append(m), qos) for w in wheels]
        self.diagnostics = []
        self.node.create_subscription(DiagnosticArray, '/diagnostics',
                                      lambda m: self.diagnostics.append(m), 100)
        self.writers = {}

    def spin_until(self, predicate, timeout=10.0):
        end = time.monotonic() + timeout
        while time.monotonic() < end and not predicate():
            self.executor.spin_once(timeout_sec=0.01)
        return predicate()

    def wait_matched(self):
        assert self.spin_until(lambda: all(p.get_subscription_count() for p in self.pubs.values())
                               and all(s.get_publisher_count() for s in self.subs), 20.0)

    def send(self, wheel, stamp_ns, position, q, v, w, frame='world', child=None):
        child = child or f'{wheel}_link'
        writer = self.writers.get((frame, child))
        if writer is None:
            writer = self.writers[frame, child] = OdometryWriter(frame, child)
        sec, nsec = divmod(stamp_ns, S)
        self.pubs[wheel].publish(writer(sec, nsec, position, q, v, w))

    def wrench_at(self, wheel, stamp_ns, timeout=30.0):
        def find():
            for m in self.wrenches[wheel]:
                if m.header.stamp.sec * S + m.header.stamp.nanosec == stamp_ns:
                    return m
            return None
        self.spin_until(lambda: find() is not None, timeout)
        return find()

    def status(self, node_name, wheel, match, timeout=30.0):
        def find():
            for arr in reversed(self.diagnostics):
                for st in arr.status:
                    if st.name == f'{node_name}: {wheel}' and match(st):
                        return {kv.key: kv.value for kv in st.values} | {'message': st.message}
            return None
        self.spin_until(lambda: find() is not None, timeout)
        return find()


def values(msg):
    f, t = msg.wrench.force, msg.wrench.torque
    return np.array([f.x, f.y, f.z, t.x, t.y, t.z])


def start(ros, tmp_path, name, wheels, **params):
    params = {'input': 'state', 'wheels': wheels, 'diagnostics_period': 0.2,
              'qos': {'input': {'reliability': 'reliable'}}, **params}
    proc = NodeProcess(write_params(tmp_path / f'{name}.yaml', name, name, **params), name,
                       namespace=name)
    drv = StateDriver(ros, name, wheels)
    drv.wait_matched()
    # Matched on our side is not matched on the node's: a wrench the node writes before
    # its writer has discovered our reader is lost (volatile). Its diagnostics arriving
    # (a reader we announced after the wrench readers) says its side has matched too.
    assert drv.spin_until(lambda: any(st.name.startswith(f'{name}: ') for arr in drv.diagnostics
                                      for st in arr.status), 20.0)
    return proc, drv


def rolling_state(tire, yaw=0.3, camber=0.02, speed=15.0, side_speed=-0.4, slip=0.05,
                  load=4200.0, vz=-0.02):
    """Return a wheel state at a yaw and camber, braking, sliding right, compressing."""
    r0, cz = tire['geometry.unloaded_radius'], tire['geometry.vertical_stiffness']
    q = yaw_roll(yaw, camber)
    rot = rotation(q)
    axis = rot @ np.array([0.0, 1.0, 0.0])
    heading = np.cross(axis, UP) / np.linalg.norm(np.cross(axis, UP))
    left = np.cross(UP, heading)
    deflection = load / cz
    height = (r0 - deflection) * math.cos(camber)
    v_world = speed * heading + side_speed * left + vz * UP
    re = r0 - deflection / 3.0
    omega = speed * (1.0 - slip) / re             # SAE kappa = slip
    return (5.0, -2.0, height), q, tuple(rot.T @ v_world), (0.0, omega, 0.0)


def test_state_in_wrench_out_equals_the_geometry_by_hand(ros, tmp_path):
    tire = load_preset('default')
    name = 'state_node'
    proc, drv = start(ros, tmp_path, name, ['fl', 'rr'])
    try:
        pos, q, v, w = rolling_state(tire)
        want, (kappa, alpha, gamma, fz, deflection) = by_hand(tire, pos, q, v, w, 'wheel')
        assert kappa == pytest.approx(0.05, rel=1e-9) and alpha > 0 and fz > 4200.0
        drv.send('fl', 10 * S, pos, q, v, w)
        msg = drv.wrench_at('fl', 10 * S)
        assert msg is not None, proc.output()
        assert msg.header.frame_id == 'fl_link'      # the link frame: the state's child
        np.testing.assert_allclose(values(msg), want, rtol=1e-9, atol=1e-7)
        # signs a vehicle engineer checks: braking pushes back, sliding right pushes left
        force_world = rotation(q) @ values(msg)[:3]
        heading = np.array([math.cos(0.3), math.sin(0.3), 0.0])
        assert force_world @ heading < 0 and np.cross(UP, heading) @ force_world > 0
        report = drv.status(name, 'fl', lambda st: 'serving' in st.message)
        assert report is not None
        # diagnostics give the slips in the node's axis_convention (ISO: driving positive)
        assert report['axis_convention'] == 'iso'
        assert float(report['slip_ratio']) == pytest.approx(-kappa, rel=1e-5)
        assert float(report['slip_angle_rad']) == pytest.approx(-alpha, rel=1e-5)
        assert float(report['load_n']) == pytest.approx(fz, rel=1e-5)
        assert float(report['deflection_m']) == pytest.approx(deflection, rel=1e-5)
        assert float(report['speed_mps']) == pytest.approx(15.0, rel=1e-5)
        assert report['side'] == 'left' and 'state_publishers' in report
        # the world frame at runtime: the state's header frame, world axes
        (res,) = set_parameters(ros, name, {'wrench_frame': 'world'})
        assert res.successful, res.reason
        drv.send('fl', 11 * S, pos, q, v, w, frame='odom')
        msg = drv.wrench_at('fl', 11 * S)
        assert msg.header.frame_id == 'odom'
        want_world, _ = by_hand(tire, pos, q, v, w, 'world')
        np.testing.assert_allclose(values(msg), want_world, rtol=1e-9, atol=1e-7)
        # a right wheel with the same state: the same tire, conicity 0, the same wrench
        drv.send('rr', 12 * S, pos, q, v, w)
        np.testing.assert_allclose(values(drv.wrench_at('rr', 12 * S)), want_world,
                                   rtol=1e-9, atol=1e-7)
        # a bad value of a state setting is refused with its rule; the old one stays
        (res,) = set_parameters(ros, name, {'spin_axis': 'y'})
        assert not res.successful and 'spin_axis' in res.reason
        (res,) = set_parameters(ros, name, {'slip_speed_floor': 0.0})
        assert not res.successful and 'slip_speed_floor' in res.reason
    finally:
        assert proc.stop() == 0, proc.output()


def test_bad_states_are_rejected_and_standstill_is_served(ros, tmp_path):
    tire = load_preset('default')
    name = 'state_bad'
    proc, drv = start(ros, tmp_path, name, ['front_left'], wrench_frame='world')
    try:
        pos, q, v, w = rolling_state(tire)
        bad = [(pos, q, (math.nan, 0.0, 0.0), w),        # non-finite velocity
               (pos, (0.0, 0.0, 0.0, 0.0), v, w),        # no rotation
               ((0.0, 0.0, 0.3), yaw_roll(0.0, math.pi / 2), v, w),   # lying flat
               ((0.0, 0.0, 1e300), q, v, w)]             # airborne far away: a zero wrench
        for k, state in enumerate(bad):
            drv.send('front_left', (20 + k) * S, *state)
        # standstill on the road at the static deflection: finite, no push from ply steer
        r0, cz = tire['geometry.unloaded_radius'], tire['geometry.vertical_stiffness']
        rest = ((0.0, 0.0, r0 - 4000.0 / cz), (0.0, 0.0, 0.0, 1.0), (0.0, 0.0, 0.0),
                (0.0, 0.0, 0.0))
        drv.send('front_left', 30 * S, *rest)
        msg = drv.wrench_at('front_left', 30 * S)
        assert msg is not None, proc.output()
        got = values(msg)
        assert got[2] == pytest.approx(4000.0, rel=1e-9)
        assert abs(got[0]) < 1e-9 and abs(got[1]) < 1e-9
        assert drv.wrench_at('front_left', 23 * S) is not None       # airborne: served
        assert np.all(values(drv.wrench_at('front_left', 23 * S)) == 0.0)
        stamps = {m.header.stamp.sec for m in drv.wrenches['front_left']}
        assert not stamps & {20, 21, 22}
        report = drv.status(name, 'front_left', lambda st: st.level == b'\x02')
        assert report is not None and int(report['rejected']) >= 3
        assert 'state rejected' in report['last_problem']
        assert int(report['airborne']) >= 1
        assert proc.proc.poll() is None
    finally:
        assert proc.stop() == 0, proc.output()


def test_transient_slip_builds_the_force_over_the_relaxation_length(ros, tmp_path):
    """
    A step in side slip at 15 m/s: the lateral force follows 1 - exp(-s / sigma_alpha).

    The default preset has transient slip (k_y = 1.6e5 N/m); sigma_alpha = C_Falpha / k_y
    with C_Falpha the slope of the steady-state Fy at zero slip, measured here by a
    central difference of ``evaluate``.
    """
    tire = load_preset('default')
    name = 'state_transient'
    proc, drv = start(ros, tmp_path, name, ['fl'], wrench_frame='world')
    try:
        straight = rolling_state(tire, yaw=0.0, camber=0.0, side_speed=0.0, slip=0.0, vz=0.0)
        sliding = rolling_state(tire, yaw=0.0, camber=0.0, side_speed=-0.15, slip=0.0, vz=0.0)
        _, (_, _, _, fz, _) = by_hand(tire, *straight, 'world')
        drv.send('fl', 50 * S, *straight)
        base = values(drv.wrench_at('fl', 50 * S))[1]
        steps = [50 * S + k * 5_000_000 for k in range(1, 41)]   # 5 ms, 0.075 m each
        for stamp in steps:
            drv.send('fl', stamp, *sliding)
        got = [values(drv.wrench_at('fl', stamp))[1] - base for stamp in steps]
        steady = by_hand(tire, *sliding, 'world')[0][1] - base
        h = 1e-5
        slope = (evaluate(tire, 0.0, h, 0.0, fz).fy - evaluate(tire, 0.0, -h, 0.0, fz).fy) / (
            2 * h)
        sigma = -slope / tire['transient.lateral_stiffness']
        for k, value in enumerate(got, start=1):
            s_rolled = 15.0 * 0.005 * k
            assert value == pytest.approx(steady * (1 - math.exp(-s_rolled / sigma)),
                                          rel=0.02, abs=0.01 * abs(steady)), k
        assert 0.15 < got[0] / steady < 0.25                          # no jump to the full force
    finally:
        assert proc.stop() == 0, proc.output()


def test_state_needs_the_tire_geometry(tmp_path):
    import subprocess

    from fixtures.ros_harness import executable
    tire = tmp_path / 'flat.yaml'
    preset = load_preset('default').replace({'geometry.vertical_stiffness': 0.0})
    tire.write_text(preset.to_yaml())
    params = write_params(tmp_path / 'p.yaml', 'tire_force_node', input='state',
                          tire_file=str(tire))
    run = subprocess.run([executable('tire_force_node'), '--ros-args', '--params-file',
                          str(params)], capture_output=True, text=True, timeout=60)
    assert run.returncode == 2
    assert 'tire.geometry.vertical_stiffness' in run.stderr and 'Traceback' not in run.stderr


def test_four_wheels_at_1_khz_lose_nothing(ros, tmp_path):
    """4 wheels x 1 kHz for 2 s over DDS, reliable: every state answered, in order."""
    tire = load_preset('default')
    wheels = ['front_left', 'front_right', 'rear_left', 'rear_right']
    name = 'state_rate'
    # this test process publishes 4 kHz and takes the answers between sends: the node's
    # reliable writers must keep what it has not acknowledged yet (depth 100 is a burst of
    # 25 ms; a loaded CI machine can hold the test process longer)
    proc, drv = start(ros, tmp_path, name, wheels, wrench_frame='world',
                      qos={'input': {'reliability': 'reliable'}, 'output': {'depth': 5000}})
    try:
        n, period = 2000, 0.001
        states = [rolling_state(tire, yaw=0.01 * k, slip=0.01 * k) for k in range(4)]
        t0 = time.monotonic()
        for i in range(n):
            for k, wheel in enumerate(wheels):
                drv.send(wheel, 100 * S + i * 1_000_000, *states[k])
            drv.executor.spin_once(timeout_sec=0.0)
            lag = t0 + (i + 1) * period - time.monotonic()
            if lag > 0:
                time.sleep(lag)
        assert drv.spin_until(lambda: all(len(drv.wrenches[w]) >= n for w in wheels), 30.0), \
            {w: len(drv.wrenches[w]) for w in wheels}
        for k, wheel in enumerate(wheels):
            got = drv.wrenches[wheel]
            assert len(got) == n
            stamps = [m.header.stamp.sec * S + m.header.stamp.nanosec for m in got]
            assert stamps == sorted(stamps)
            want, _ = by_hand(tire, *states[k], 'world')
            np.testing.assert_allclose(values(got[-1]), want, rtol=1e-9, atol=1e-7)
    finally:
        assert proc.stop() == 0, proc.output()


def _fill(msg, payload):
    for key, value in payload.items():
        if isinstance(value, dict):
            _fill(getattr(msg, key), value)
        else:
            setattr(msg, key, type(getattr(msg, key))(value))


@pytest.mark.parametrize('page', ['README.md', 'docs/node.md'])
def test_the_worked_example_gives_what_the_page_says(ros, tmp_path, page):
    """The page's Odometry, published to a real node: the numbers its text quotes."""
    import re
    import shlex

    from conftest import ROOT
    from nav_msgs.msg import Odometry
    import yaml
    text = (ROOT / page).read_text()
    line = next(t for t in text.splitlines() if t.startswith('ros2 topic pub')
                and '/front_left/state' in t)
    msg = Odometry()
    _fill(msg, yaml.safe_load(shlex.split(line)[-1]))
    quoted = {k: float(v) for k, v in re.findall(
        r'`((?:force|torque)\.[xyz])` = (-?[0-9.]+) N', text)}
    assert {'force.y', 'force.z', 'torque.x', 'torque.z'} <= set(quoted), quoted
    name = f"state_{page.replace('/', '_').replace('.', '_')}"
    proc, drv = start(ros, tmp_path, name, ['front_left'])
    try:
        from rclpy.serialization import serialize_message
        drv.pubs['front_left'].publish(serialize_message(msg))
        got = drv.wrench_at('front_left', S)
        assert got is not None, proc.output()
        assert got.header.frame_id == 'front_left_wheel'
        for key, want in quoted.items():
            part, axis = key.split('.')
            value = getattr(getattr(got.wrench, part), axis)
            digits = len(str(want).split('.')[1]) if '.' in str(want) and not str(
                want).endswith('.0') else 0
            assert round(value, digits) == want, (key, value, want)
    finally:
        assert proc.stop() == 0, proc.output()
