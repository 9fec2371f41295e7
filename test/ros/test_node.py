"""tire_force_node in its own process, driven over real DDS from the test process."""

import math
import signal
import time

from fixtures.ros_harness import call_parameters as _call  # noqa: F401
from fixtures.ros_harness import Driver, NodeProcess, write_params
from fixtures.ros_harness import get_parameters as _get
from fixtures.ros_harness import set_parameters as _set
import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
WHEELS = ['front_left', 'front_right']
S = 1_000_000_000


def start(ros, tmp_path, name, wheels=WHEELS, **params):
    params.setdefault('wheels', wheels)
    params.setdefault('qos', {'input': {'reliability': 'reliable'}})
    params.setdefault('diagnostics_period', 0.2)
    # each node in its own namespace: nodes of other tests may still be running
    proc = NodeProcess(write_params(tmp_path / f'{name}.yaml', name, name, **params), name,
                       namespace=name)
    driver = Driver(*ros, wheels, namespace=name)
    return proc, driver


def expected(tire, convention, kappa, alpha, gamma, fz):
    out = evaluate(tire, *slips_to_sae(convention, kappa, alpha, gamma), fz)
    force, torque = wrench_from_sae(convention, out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return (*force, *torque)


def values(msg):
    f, t = msg.wrench.force, msg.wrench.torque
    return (f.x, f.y, f.z, t.x, t.y, t.z)


@pytest.fixture(scope='module')
def iso_node(ros, tmp_path_factory):
    proc, driver = start(ros, tmp_path_factory.mktemp('iso'), 'tire_force_node',
                         wheels=WHEELS + ['rear_left'])
    driver.name = 'tire_force_node'
    driver.wait_matched()
    yield proc, driver
    assert proc.stop() == 0, proc.output()


@pytest.mark.parametrize('convention', ['iso', 'sae'])
def test_wrenches_equal_the_core_model(ros, tmp_path, convention):
    tire = load_preset('continental_p265_70r17')
    proc, drv = start(ros, tmp_path, f'tires_{convention}', axis_convention=convention,
                      tire_preset='continental_p265_70r17',
                      frame_id_template='{node}/{wheel}_contact')
    try:
        drv.wait_matched()
        rng = np.random.default_rng(11)
        sent = []
        for i in range(40):
            wheel = WHEELS[i % 2]
            stamp = 100 * S + i * 10_000_000
            if i % 8 < 2:
                fz = float(rng.uniform(500, 9000))
                drv.set_load(wheel, stamp - 1, fz)
                loads = getattr(drv, 'loads', {})
                loads[wheel] = fz
                drv.loads = loads
            k, a, g = (float(x) for x in rng.uniform([-0.3, -0.3, -0.05], [0.3, 0.3, 0.05]))
            drv.send_kinematics(wheel, stamp, k, a, g)
            sent.append((wheel, stamp, expected(tire, convention, k, a, g, drv.loads[wheel])))
        for wheel, stamp, want in sent:
            msg = drv.wrench_at(wheel, stamp)
            assert msg is not None, (wheel, stamp)
            assert msg.header.frame_id == f'tires_{convention}/{wheel}_contact'
            np.testing.assert_allclose(values(msg), want, rtol=1e-13, atol=1e-12)
    finally:
        assert proc.stop() == 0, proc.output()


def test_iso_signs_and_zero_wrench_off_the_ground(iso_node):
    _, drv = iso_node
    stamp = 200 * S
    drv.set_load('front_left', stamp - 1, 4000.0)
    # the wheel moves to its left (ISO alpha > 0) and brakes (ISO kappa < 0)
    drv.send_kinematics('front_left', stamp, -0.05, 0.05)
    msg = drv.wrench_at('front_left', stamp)
    fx, fy, fz, _, _, mz = values(msg)
    assert fx < 0 and fy < 0 and fz == 4000.0 and mz > 0
    assert msg.header.frame_id == 'tire_force_node/front_left_tire'  # its namespace
    drv.set_load('front_left', stamp + 1, -50.0)
    drv.send_kinematics('front_left', stamp + 2, 0.2, 0.2, 0.1)
    assert values(drv.wrench_at('front_left', stamp + 2)) == (0.0,) * 6


def test_staleness_first_load_and_bad_input_isolated(iso_node):
    _, drv = iso_node
    t = 300 * S
    # rear_left has never had a load: no wrench
    drv.send_kinematics('rear_left', t, 0.0, 0.01)
    drv.set_load('front_left', t, 3000.0)
    drv.set_load('front_right', t, 3000.0)
    drv.send_kinematics('front_left', t + 150_000_000, 0.0, 0.02)   # 0.15 s: stale
    drv.send_kinematics('front_left', t + 1, math.nan, 0.02)         # rejected
    drv.send_kinematics('front_right', t + 1, 0.0, 0.02)             # unaffected
    drv.send_kinematics('front_left', t + 50_000_000, 0.0, 0.02)    # 0.05 s: fresh
    drv.send_load('front_left', t + 60_000_000, math.inf)            # rejected, old stays
    drv.send_load('front_left', t + 60_000_001, math.nan)            # rejected, old stays
    time.sleep(0.3)  # give the two bad loads the time to overtake (cannot be observed)
    drv.send_kinematics('front_left', t + 70_000_000, 0.0, 0.03)
    assert drv.wrench_at('front_right', t + 1) is not None
    assert drv.wrench_at('front_left', t + 70_000_000).wrench.force.z == 3000.0
    assert drv.wrench_at('front_left', t + 50_000_000) is not None
    got = drv.stamps('front_left')
    assert t + 150_000_000 not in got and t + 1 not in got
    assert drv.wrench_at('rear_left', t, timeout=0.5) is None


def test_diagnostics_report_each_wheel(iso_node):
    _, drv = iso_node
    t = 400 * S
    now = time.monotonic()
    drv.send_kinematics('front_right', t, math.inf, 0.0)
    drv.set_load('front_left', t, 3000.0)
    drv.send_kinematics('front_left', t + 500_000_000, 0.0, 0.0)  # stale

    def ours(level, age=None):
        def match(st):
            values = {kv.key: kv.value for kv in st.values}
            return st.level == level and (age is None or values['last_load_age_s'] == age)
        return match
    bad = drv.status_after('tire_force_node: front_right', now, ours(b'\x02'))
    assert bad is not None and 'rejected' in bad.message
    stale = drv.status_after('tire_force_node: front_left', now, ours(b'\x01', '0.500000'))
    assert stale is not None and 'stale' in stale.message
    keys = {kv.key: kv.value for kv in stale.values}
    for key in ('kinematics_in', 'loads_in', 'wrenches_out', 'rejected', 'clamped', 'stale',
                'last_load_age_s', 'compute_time_us', 'tire', 'side'):
        assert key in keys
    assert keys['side'] == 'left' and float(keys['last_load_age_s']) == pytest.approx(0.5)
    # the driver's publishers and subscription, matched as the node sees them
    assert all(int(keys[k]) >= 1 for k in ('kinematics_publishers', 'load_publishers',
                                           'wrench_subscribers'))
    names = {s.name for _, arr in drv.diagnostics[-3:] for s in arr.status}
    assert {f'tire_force_node: {w}' for w in WHEELS + ['rear_left']} <= names


def test_serialized_inputs_of_other_encodings_and_garbage(iso_node):
    """
    Check that the node reads its inputs from the serialized bytes.

    Big-endian CDR and XCDR2 give the same wrench as the usual little-endian CDR, bytes
    that are no message are rejected with the reason, and the other wheels keep being
    served.
    """
    import struct
    _, drv = iso_node
    t = 500 * S
    tire = load_preset('default')
    drv.set_load('front_left', t, 3500.0)
    drv.set_load('front_right', t, 3500.0)
    sec, nanosec = divmod(t + 1, S)

    def encoded(order, align, encapsulation, kappa, alpha, gamma, nanosec):
        body = struct.pack(order + 'iII', sec, nanosec, 3) + b'fl\x00'
        body += bytes(-len(body) % align)
        return encapsulation + body + struct.pack(order + '3d', kappa, alpha, gamma)
    drv.kin['front_left'].publish(encoded('>', 8, b'\x00\x00\x00\x00', -0.04, 0.06, 0.01,
                                          nanosec))
    drv.kin['front_left'].publish(encoded('<', 4, b'\x00\x07\x00\x00', 0.03, -0.02, 0.0,
                                          nanosec + 1))
    now = time.monotonic()
    drv.kin['front_left'].publish(b'\x00\x01\x00\x00garbage')
    drv.load_pub['front_left'].publish(b'\x00\x01')
    drv.send_kinematics('front_right', t + 3, 0.0, 0.02)
    for stamp, slips in ((t + 1, (-0.04, 0.06, 0.01)), (t + 2, (0.03, -0.02, 0.0))):
        msg = drv.wrench_at('front_left', stamp)
        assert msg is not None and msg.header.frame_id == 'tire_force_node/front_left_tire'
        assert values(msg) == pytest.approx(expected(tire, 'iso', *slips, 3500.0), rel=1e-13)
    assert drv.wrench_at('front_right', t + 3).wrench.force.z == 3500.0
    bad = drv.status_after('tire_force_node: front_left', now,
                           lambda st: 'cannot deserialize' in st.message)
    assert bad is not None and bad.level == b'\x02', bad
    keys = {kv.key: kv.value for kv in bad.values}
    assert int(keys['rejected']) >= 2 and keys['last_load_n'] == '3500'


def test_runtime_reconfiguration(ros, tmp_path):
    name = 'tires_reconf'
    proc, drv = start(ros, tmp_path, name)
    tire = load_preset('default')
    try:
        drv.wait_matched()
        t = 500 * S
        drv.set_load('front_left', t, 5000.0)

        def output(stamp, alpha=0.1):
            drv.send_kinematics('front_left', stamp, 0.0, alpha)
            return values(drv.wrench_at('front_left', stamp))

        base = output(t + 1)
        assert base == pytest.approx(expected(tire, 'iso', 0.0, 0.1, 0.0, 5000.0), rel=1e-13)
        # valid change: the next output follows the new peak friction
        (res,) = _set(ros, name, {'tire.friction.y.peak': 1.0})
        assert res.successful, res.reason
        changed = output(t + 2)
        want = expected(tire.replace({'friction.y.peak': 1.0}), 'iso', 0.0, 0.1, 0.0, 5000.0)
        assert changed == pytest.approx(want, rel=1e-13) and changed != base
        # invalid change: rejected with name, value and rule; output unchanged
        (res,) = _set(ros, name, {'tire.friction.y.peak': -1.0})
        assert not res.successful
        assert 'tire.friction.y.peak' in res.reason and '-1.0' in res.reason
        assert 'must satisfy 0 < value < 10' in res.reason
        assert output(t + 3) == changed
        (res,) = _set(ros, name, {'max_load_age': 'soon'})
        assert not res.successful and 'max_load_age' in res.reason
        (res,) = _set(ros, name, {'tire.aligning_moment.trail': [1e-9]})
        assert not res.successful and 'exactly 2 numbers' in res.reason
        # atomic: one bad value rejects the whole set
        (res,) = _set(ros, name, {'tire.friction.y.peak': 1.1,
                                  'tire.friction.y.sliding_factor': 5.0}, atomic=True)
        assert not res.successful and 'sliding_factor' in res.reason
        assert _get(ros, name, ['tire.friction.y.peak']) == [1.0]
        assert output(t + 4) == changed
        # atomic: all good values take effect together
        (res,) = _set(ros, name, {'tire.friction.y.peak': 1.1, 'road_friction_scale': 0.5,
                                  'axis_convention': 'sae'}, atomic=True)
        assert res.successful, res.reason
        want = expected(tire.replace({'friction.y.peak': 1.1}), 'sae', 0.0, 0.1, 0.0, 5000.0)
        out = evaluate(tire.replace({'friction.y.peak': 1.1}), 0.0, 0.1, 0.0, 5000.0,
                       road_friction_scale=0.5)
        got = output(t + 5)
        assert got[1] == pytest.approx(out.fy, rel=1e-13) and got[2] == -5000.0
        assert want != got  # the road scale applied too
        # parameters we do not own are not rejected
        (res,) = _set(ros, name, {'use_sim_time': True})
        assert res.successful
        assert output(t + 6) == got  # stamps, not the clock, drive the node
    finally:
        assert proc.stop() == 0, proc.output()


def test_read_only_parameters_cannot_change(ros, tmp_path):
    name = 'tires_ro'
    proc, drv = start(ros, tmp_path, name)
    try:
        drv.wait_matched()
        (res,) = _set(ros, name, {'wheels': ['a', 'b']})
        assert not res.successful and 'read-only' in res.reason
    finally:
        assert proc.stop() == 0, proc.output()


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
@pytest.mark.parametrize('executor', ['events', 'single'])
def test_clean_shutdown(ros, tmp_path, sig, executor):
    name = f'tires_{executor}_{int(sig)}'
    proc, drv = start(ros, tmp_path, name, executor=executor)
    drv.wait_matched()
    t = 600 * S
    assert drv.set_load('front_left', t, 3000.0)  # serving with this executor
    start_t = time.monotonic()
    rc = proc.stop(sig)
    assert rc == 0, proc.output()
    assert time.monotonic() - start_t < 5.0
    out = proc.output()
    assert 'Traceback' not in out and 'Error' not in out, out


@pytest.mark.parametrize('params, message', [
    ({'tire': {'friction': {'y': {'peak': -1.0}}}},
     'tire.friction.y.peak = -1.0: must satisfy 0 < value < 10'),
    ({'tire': {'friction': {'y': {'peek': 1.0}}}}, 'did you mean tire.friction.y.peak?'),
    ({'tire_preset': 'michelin'}, 'unknown preset'),
    ({'wheel_sides': ['left']}, 'wheel_sides'),
    ({'axis_convention': 'nwu'}, "axis_convention = 'nwu'"),
    ({'max_load_age': -1}, 'max_load_age = -1'),
])
def test_invalid_startup_configuration_exits_cleanly(tmp_path, params, message):
    params.setdefault('wheels', WHEELS)
    proc = NodeProcess(write_params(tmp_path / 'bad.yaml', 'tire_force_node', **params))
    rc = proc.proc.wait(30)
    out = proc.output()
    proc.stop()
    assert rc == 2 and message in out, out
    assert 'Traceback' not in out


def test_passenger_car_params_file_configures_two_nodes(ros):
    """config/passenger_car.yaml: front and rear nodes from one file, default input QoS."""
    from conftest import ROOT
    config = ROOT / 'config' / 'passenger_car.yaml'
    rear = NodeProcess(config, 'rear_tires', namespace='car')
    front = NodeProcess(config, 'front_tires', namespace='car')
    try:
        # best-effort subscriptions (the default) receive from reliable publishers
        drv = Driver(*ros, ['front_left', 'rear_right'], namespace='car', reliable=True)
        drv.wait_matched()
        assert _get(ros, 'car/rear_tires', ['tire.friction.y.peak']) == [1.0735582]
        assert _get(ros, 'car/front_tires', ['tire.friction.y.peak']) == [1.192842481344]
        drv.set_load('rear_right', S, 4000.0)
        drv.send_kinematics('rear_right', S + 1, 0.0, -1.5)
        rear_tire = load_preset('goodyear_p225_60r16').replace({'friction.y.peak': 1.0735582})
        want = expected(rear_tire, 'iso', 0.0, -1.5, 0.0, 4000.0)
        assert values(drv.wrench_at('rear_right', S + 1)) == pytest.approx(want, rel=1e-13)
    finally:
        assert rear.stop() == 0 and front.stop() == 0


@pytest.mark.parametrize('kind', ['events', 'single'])
def test_spin_returns_when_the_context_dies_under_it(kind):
    """The race of a signal between ok() and the spin: no error, just a return."""
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.experimental import EventsExecutor
    from tire_model_ros.ros.runtime import spin_until_shutdown
    context = Context()
    rclpy.init(context=context)
    node = rclpy.create_node('dying', context=context)
    executor = {'events': EventsExecutor, 'single': SingleThreadedExecutor}[kind](
        context=context)
    try:
        executor.add_node(node)
        context.shutdown()  # as the signal handler does
        real_ok = rclpy.ok
        calls = []

        def ok_once(*args, **kwargs):  # ok() said yes just before the signal landed
            calls.append(1)
            return len(calls) == 1 or real_ok(context=context)
        rclpy.ok = ok_once
        try:
            spin_until_shutdown(executor)
        finally:
            rclpy.ok = real_ok
        assert calls  # the spin ran after ok() said yes, and ended without an error
    finally:
        executor.shutdown()  # else its __del__ at interpreter exit prints a traceback
        node.destroy_node()


def test_a_fitted_tire_file_is_served_as_is(ros, tmp_path):
    """tire-model fit writes a file the node loads unchanged (tire_file)."""
    from tire_model_ros import TireParameters
    from tire_model_ros.cli.main import main
    from tire_model_ros.fitting.flat_track import synthesize
    from tire_model_ros.fitting.measurements import write_csv
    write_csv(synthesize(load_preset('bridgestone_p225_40r18'), seed=1), tmp_path / 'd.csv')
    fitted = tmp_path / 'fitted.yaml'
    assert main(['fit', str(tmp_path / 'd.csv'), '-o', str(fitted), '--no-refine']) == 0
    tire = TireParameters.from_yaml(fitted)
    proc, drv = start(ros, tmp_path, 'fitted_tires', tire_file=str(fitted))
    try:
        drv.wait_matched()
        stamp = 400 * S
        drv.set_load('front_left', stamp - 1, 3500.0)
        drv.send_kinematics('front_left', stamp, 0.04, -0.06, 0.01)
        msg = drv.wrench_at('front_left', stamp)
        assert msg is not None
        np.testing.assert_allclose(values(msg), expected(tire, 'iso', 0.04, -0.06, 0.01,
                                                         3500.0), rtol=1e-13, atol=1e-12)
    finally:
        assert proc.stop() == 0, proc.output()
