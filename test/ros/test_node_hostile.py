"""
tire_force_node against what users and hostile clients send it (issues 13 and 14), over DDS.

One node serves most checks (module scope): it runs in the namespace ``car1`` with sim time
and wheels named as users name them. Every request it is sent must be answered (accepted,
or rejected with a reason that names the parameter), it must stay up, and it must go on
serving. Start-up checks run their own short-lived processes.
"""

import math
import os
import signal
import subprocess
import time

from conftest import ROOT
from fixtures.param_client import describe, get_params, param_msg, set_params, types
from fixtures.ros_harness import Driver, NodeProcess, write_params
import pytest
from tire_model_ros import evaluate, load_preset
from tire_model_ros.core.conventions import slips_to_sae, wrench_from_sae
import yaml

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
S = 1_000_000_000
NS, NAME = 'car1', 'hostile'
FQN = f'/{NS}/{NAME}'
#: wheels as users name them (issue 13, item 10), and the side each name tells
WHEELS = {'fl': 'left', 'rr': 'right', 'front': 'center'}
DOUBLE, INTEGER, DOUBLE_ARRAY = 3, 2, 8


@pytest.fixture(scope='module')
def served(ros, tmp_path_factory):
    """Start the module's node and a driver of its wheels; the node must end with status 0."""
    path = write_params(tmp_path_factory.mktemp('hostile') / 'p.yaml', NAME, NS,
                        wheels=list(WHEELS), use_sim_time=True, diagnostics_period=0.2,
                        qos={'input': {'reliability': 'reliable'}})
    proc = NodeProcess(path, NAME, namespace=NS)
    drv = Driver(*ros, list(WHEELS), namespace=NS)
    drv.wait_matched()
    yield proc, drv
    alive = proc.proc.poll() is None
    rc = proc.stop()
    out = proc.output()
    assert alive and rc == 0, out
    assert 'Traceback' not in out, out


def expected(tire, kappa, alpha, gamma, fz):
    out = evaluate(tire, *slips_to_sae('iso', kappa, alpha, gamma), fz)
    force, torque = wrench_from_sae('iso', out.fx, out.fy, out.fz, out.mx, out.my, out.mz)
    return (*force, *torque)


def values(msg):
    f, t = msg.wrench.force, msg.wrench.torque
    return (f.x, f.y, f.z, t.x, t.y, t.z)


class Stamps:
    """Fresh message stamps for each check: a node keeps the latest load of each wheel."""

    t = 1000 * S

    @classmethod
    def fresh(cls, step=10 * S):
        cls.t += step
        return cls.t


def serves(drv, wheel='fl', tire=None, fz=4000.0):
    """Check the node serves ``wheel`` as the core model says: load, then kinematics."""
    t = Stamps.fresh()
    drv.set_load(wheel, t, fz)
    drv.send_kinematics(wheel, t + 1, 0.01, 0.03)
    msg = drv.wrench_at(wheel, t + 1)
    assert msg is not None, f'no wrench for {wheel}'
    if tire is not None:
        assert values(msg) == pytest.approx(expected(tire, 0.01, 0.03, 0.0, fz), rel=1e-12)
    return msg


def alive(proc):
    assert proc.proc.poll() is None, proc.output()


def rejected(result, *names):
    assert not result.successful, result
    assert result.reason.strip(), result
    for name in names:
        assert name in result.reason, result.reason


def keys(status):
    return {kv.key: kv.value for kv in status.values}


# -- issue 13, items 9 and 10: names of wheels and frames ----------------------------------
def test_usual_wheel_names_serve_with_their_sides_and_namespaced_frames(served):
    proc, drv = served
    tire = load_preset('default')
    now = time.monotonic()
    for wheel in WHEELS:
        msg = serves(drv, wheel, tire)
        # the default frame id distinguishes namespaced nodes, as TF users expect
        assert msg.header.frame_id == f'{NS}/{wheel}_tire'
    for wheel, side in WHEELS.items():
        st = drv.status_after(f'{NAME}: {wheel}', now)
        assert st is not None and keys(st)['side'] == side, (wheel, st)


def test_frame_id_template_with_namespace_node_and_wheel(served, ros):
    proc, drv = served
    try:
        (res,) = set_params(ros, FQN, [('frame_id_template', '{namespace}{node}/{wheel}')])
        assert res.successful, res.reason
        assert serves(drv).header.frame_id == f'{NS}/{NAME}/fl'
    finally:
        (res,) = set_params(ros, FQN, [('frame_id_template', '{namespace}{wheel}_tire')])
        assert res.successful, res.reason
    assert serves(drv).header.frame_id == f'{NS}/fl_tire'


# -- issue 13, items 4 and 5; issue 14, item 13: names and types ---------------------------
@pytest.mark.parametrize('name, meant', [
    ('tire.friction.y.peek', 'tire.friction.y.peak'),
    ('max_load_agee', 'max_load_age'),
    ('axis_conventon', 'axis_convention'),
])
def test_an_unknown_name_at_runtime_gets_a_did_you_mean(served, ros, name, meant):
    proc, drv = served
    (res,) = set_params(ros, FQN, [(name, 1.1 if name.startswith('tire') else 0.2)])
    rejected(res, name, f'did you mean {meant}?')
    (res,) = set_params(ros, FQN, [(name, 1.1), ('tire.friction.y.peak', 1.1)], atomic=True)
    rejected(res, name)
    alive(proc)


def test_an_integer_for_a_double_parameter_stays_a_double(served, ros):
    proc, drv = served
    tire = load_preset('default')
    name, array = 'tire.friction.y.peak', 'tire.camber.stiffness'
    try:
        (res,) = set_params(ros, FQN, [param_msg(name, 2)])            # INTEGER on the wire
        assert res.successful, res.reason
        (res,) = set_params(ros, FQN, [param_msg(array, [1, 0])])     # INTEGER_ARRAY
        assert res.successful, res.reason
        got = get_params(ros, FQN, [name, array])
        assert got[name] == (DOUBLE, 2.0)
        assert got[array] == (DOUBLE_ARRAY, [1.0, 0.0])
        assert types(ros, FQN, [name, array]) == [DOUBLE, DOUBLE_ARRAY]
        # the descriptor keeps describing the double it always was
        desc = describe(ros, FQN, [name])[0]
        assert desc.name == name and '0 < value < 10' in desc.additional_constraints
        want = tire.replace({'friction.y.peak': 2.0, 'camber.stiffness': [1.0, 0.0]})
        serves(drv, tire=want)
    finally:
        (res,) = set_params(ros, FQN, [(name, tire['friction.y.peak']),
                                       (array, list(tire['camber.stiffness']))], atomic=True)
        assert res.successful, res.reason
    serves(drv, tire=tire)


def test_requests_no_parameter_api_can_make_are_answered(served, ros):
    """A type byte that is no ROS type, an empty name, NOT_SET: rejected with a reason."""
    proc, drv = served
    peak = get_params(ros, FQN, ['tire.friction.y.peak'])['tire.friction.y.peak']
    for msg, words in ((param_msg('tire.friction.y.peak', 1.0, type_byte=42), ('type', '42')),
                       (param_msg('tire.friction.y.peak', 1.0, type_byte=255), ('255',)),
                       (param_msg('', 1.0), ('name',)),
                       (param_msg('', 'x', type_byte=200), ()),
                       (param_msg('tire.friction.y.peak', None), ('NOT_SET',))):
        (res,) = set_params(ros, FQN, [msg])
        rejected(res, *words)
        (res,) = set_params(ros, FQN, [msg, ('tire.friction.y.peak', 1.05)], atomic=True)
        rejected(res)
        alive(proc)
    assert get_params(ros, FQN, ['tire.friction.y.peak'])['tire.friction.y.peak'] == peak
    # the empty name was not declared either
    assert get_params(ros, FQN, ['']) == {}
    serves(drv, tire=load_preset('default'))


def test_rclpy_own_rejections_name_the_parameter(served, ros):
    proc, drv = served
    (res,) = set_params(ros, FQN, [('use_sim_time', 'yes')])   # a bool parameter of rclpy
    rejected(res, 'use_sim_time')
    (res,) = set_params(ros, FQN, [('wheels', ['a', 'b'])])
    rejected(res, 'wheels', 'read-only')
    alive(proc)


# -- issue 14, item 1: values that killed the node -----------------------------------------
@pytest.mark.parametrize('name, value', [
    ('max_load_age', 1e300),
    ('max_load_age', math.inf),
    ('max_load_age', -0.1),
    ('diagnostics_period', 1e10),
    ('diagnostics_period', 1e300),
    ('diagnostics_period', 1e-300),
    ('diagnostics_period', 0.0),
    ('diagnostics_period', math.nan),
    ('frame_id_template', '{wheel.nope}'),
    ('frame_id_template', '{wheel[99]}'),
    ('frame_id_template', '{0}'),
    ('frame_id_template', '{'),
    ('frame_id_template', '{wheel:>999999999}'),
    ('road_friction_scale', 1e308),
    ('tire.longitudinal_stiffness.reference', 1e308),
    ('tire.aligning_moment.trail', [1e300, 0.0]),
    ('tire.overturning_moment.arm', [1e300, 0.0, 0.0]),
    ('tire.aligning_moment.m1', 1e-300),
    ('tire.cornering_stiffness.form', 'log'),
])
def test_values_that_killed_the_node_are_rejected_with_their_name(served, ros, name, value):
    proc, drv = served
    (res,) = set_params(ros, FQN, [(name, value)])
    rejected(res, name)
    # inside an atomic set with a valid change: all of it rejected, nothing changes
    (res,) = set_params(ros, FQN, [('tire.friction.y.peak', 1.05), (name, value)],
                        atomic=True)
    rejected(res, name)
    alive(proc)
    serves(drv, tire=load_preset('default'))


def _peak_rss_mib(pid):
    with open(f'/proc/{pid}/status') as status:
        line = next(x for x in status if x.startswith('VmHWM:'))
    return int(line.split()[1]) / 1024


@pytest.mark.parametrize('template', ['{wheel:>2000000000}', '{node:2000000000}',
                                      '{namespace!r:>2000000000}'])
def test_a_frame_id_template_is_refused_before_it_is_built(served, ros, template):
    """A format width asks str.format for a string of 2 GB: the node must not build it."""
    proc, drv = served
    (res,) = set_params(ros, FQN, [('frame_id_template', template)])
    rejected(res, 'frame_id_template')
    alive(proc)
    assert _peak_rss_mib(proc.proc.pid) < 1024, 'the node built the 2 GB frame id'
    assert serves(drv).header.frame_id == f'{NS}/fl_tire'


# -- issue 14, item 2: a negative sim-time clock --------------------------------------------
def test_a_negative_clock_is_ignored_counted_and_reported(served, ros):
    from rosgraph_msgs.msg import Clock
    proc, drv = served
    node, _ = ros
    pub = node.create_publisher(Clock, '/clock', 10)
    try:
        assert drv.spin_until(lambda: pub.get_subscription_count() > 0, 20.0)
        now = time.monotonic()
        for sec in (-1, -(2 ** 31)):
            msg = Clock()
            msg.clock.sec = sec
            pub.publish(msg)
        st = drv.status_after(f'{NAME}: fl', now,
                              lambda s: int(keys(s).get('clocks_rejected', '0')) >= 2)
        assert st is not None, 'no report counts the clocks with a negative stamp'
        alive(proc)
        ok = Clock()
        ok.clock.sec = 5
        pub.publish(ok)   # a valid clock after them is taken as usual
        serves(drv, tire=load_preset('default'))
    finally:
        node.destroy_publisher(pub)


# -- issue 14, item 5: a load from the future ------------------------------------------------
def test_a_load_stamped_in_the_future_is_stale(served):
    proc, drv = served
    t = Stamps.fresh()
    drv.set_load('rr', t, 3000.0)
    future = (2 ** 31 - 1) * S
    now = time.monotonic()
    drv.send_load('rr', future, 5000.0)   # sec = 2^31 - 1: 68 years ahead
    # the node has it (the two topics are not ordered: wait until it reports it)
    assert drv.status_after(f'{NAME}: rr', now, lambda s: keys(s)['last_load_n'] == '5000')
    now = time.monotonic()
    sent = [t + i * S // 10 for i in range(1, 6)]
    for stamp in sent:   # kinematics 0.1 to 0.5 s after the valid load: all stale
        drv.send_kinematics('rr', stamp, 0.0, 0.02)
    st = drv.status_after(f'{NAME}: rr', now, lambda s: 'future' in s.message)
    assert st is not None and st.level == b'\x01', st
    assert not any(drv.wrench_at('rr', stamp, timeout=0.2) for stamp in sent[:1])
    assert not set(sent) & set(drv.stamps('rr'))
    # a fresh load serves again
    serves(drv, 'rr', load_preset('default'))


# -- issue 13, item 18: diagnostics after an error ------------------------------------------
def test_diagnostics_say_serving_and_keep_the_last_problem_and_its_stamp(served):
    proc, drv = served
    t = Stamps.fresh()
    drv.set_load('front', t, 3500.0)
    bad = t + 7
    drv.send_kinematics('front', bad, math.nan, 0.0)
    # the rejection is reported first ...
    assert drv.status_after(f'{NAME}: front', time.monotonic(),
                            lambda s: keys(s)['last_problem_stamp_s'] == f'{bad / S:.9f}')
    # ... then a period of served wrenches says serving and keeps the problem as values
    deadline = time.monotonic() + 10.0
    stamp, st = t + 100, None
    while st is None and time.monotonic() < deadline:
        stamp += 1
        drv.send_kinematics('front', stamp, 0.0, 0.01)
        assert drv.wrench_at('front', stamp) is not None
        after = time.monotonic()
        st = drv.status_after(f'{NAME}: front', after,
                              lambda s: s.message.startswith('serving'), timeout=0.5)
    assert st is not None, 'no report says serving'
    assert st.level == b'\x00'
    values_ = keys(st)
    assert 'rejected' in values_['last_problem'] and 'nan' in values_['last_problem']
    assert values_['last_problem_stamp_s'] == f'{bad / S:.9f}'


# -- issue 13, item 11: tire_preset and tire_file at runtime ----------------------------------
def _file_tire(name):
    return yaml.safe_load((ROOT / 'config' / 'tires' / f'{name}.yaml').read_text())['tire']


def _flat(mapping, prefix='tire.'):
    out = {}
    for k, v in mapping.items():
        if isinstance(v, dict):
            out.update(_flat(v, f'{prefix}{k}.'))
        elif k != 'model':
            out[prefix + k] = v
    return out


def test_tire_preset_and_tire_file_rebase_every_tire_parameter(served, ros, tmp_path):
    proc, drv = served
    default = load_preset('default')
    names = sorted(_flat(_file_tire('continental_p265_70r17')))
    try:
        (res,) = set_params(ros, FQN, [('tire.friction.x.peak', 1.3)])   # dropped by a rebase
        assert res.successful, res.reason
        now = time.monotonic()
        (res,) = set_params(ros, FQN, [('tire_preset', 'continental_p265_70r17')])
        assert res.successful, res.reason
        want = _flat(_file_tire('continental_p265_70r17'))
        got = get_params(ros, FQN, names)
        for name in names:
            value = got[name][1]
            if isinstance(want[name], list):
                assert value == pytest.approx(want[name], rel=1e-15), name
            else:
                assert value == pytest.approx(want[name], rel=1e-15) if not isinstance(
                    value, str) else value == want[name], name
        serves(drv, tire=load_preset('continental_p265_70r17'))
        st = drv.status_after(f'{NAME}: fl', now,
                              lambda s: keys(s)['tire'] == 'continental_p265_70r17')
        assert st is not None and 'continental_p265_70r17' in keys(st)['last_change']
        # a base and a tire.* change together: the change on top of the new base, atomically
        (res,) = set_params(ros, FQN, [('tire_preset', 'bridgestone_p225_40r18'),
                                       ('tire.friction.y.peak', 0.9)], atomic=True)
        assert res.successful, res.reason
        serves(drv, tire=load_preset('bridgestone_p225_40r18').replace(
            {'friction.y.peak': 0.9}))
        # a file as the base
        raw = _file_tire('goodyear_p225_60r16')
        raw['name'] = 'my_tire'
        raw['friction']['x']['peak'] = 0.95
        path = tmp_path / 'my_tire.yaml'
        path.write_text(yaml.safe_dump({'tire': raw}))
        (res,) = set_params(ros, FQN, [('tire_file', str(path))])
        assert res.successful, res.reason
        assert get_params(ros, FQN, ['tire.friction.x.peak', 'tire.name']) == {
            'tire.friction.x.peak': (DOUBLE, 0.95), 'tire.name': (4, 'my_tire')}
        mine = load_preset('goodyear_p225_60r16').replace({'friction.x.peak': 0.95,
                                                           'name': 'my_tire'})
        serves(drv, tire=mine)
        # a base that cannot be had is rejected as a whole: nothing changes
        for bad in (('tire_file', str(tmp_path / 'none.yaml')), ('tire_preset', 'michelin')):
            (res,) = set_params(ros, FQN, [('tire_file', '')] * (bad[0] == 'tire_preset')
                                + [bad], atomic=True)
            rejected(res, bad[0])
            serves(drv, tire=mine)
        # files that never end or are no file: refused, nothing read forever
        for bad in ('/dev/zero', '/dev/urandom', str(tmp_path), '/proc/self/mem'):
            (res,) = set_params(ros, FQN, [('tire_file', bad)])
            rejected(res, 'tire_file')
            alive(proc)
        bad_law = dict(raw, cornering_stiffness=dict(raw['cornering_stiffness'], form='log',
                                                     reference_load=2e4))
        bad_path = tmp_path / 'bad_law.yaml'   # eq 63 zero over the whole load range
        bad_path.write_text(yaml.safe_dump({'tire': bad_law}))
        (res,) = set_params(ros, FQN, [('tire_file', str(bad_path))])
        rejected(res, 'tire.cornering_stiffness')
        serves(drv, tire=mine)
    finally:
        (res,) = set_params(ros, FQN, [('tire_file', ''), ('tire_preset', 'default')],
                            atomic=True)
        assert res.successful, res.reason
    assert get_params(ros, FQN, ['tire.friction.x.peak'])['tire.friction.x.peak'] == (
        DOUBLE, default['friction.x.peak'])
    serves(drv, tire=default)


def test_setting_tire_file_to_its_own_path_reads_the_edited_file(served, ros, tmp_path):
    """Issue 22, item 2.10: the same path again re-reads the file, runtime edits go."""
    proc, drv = served
    raw = _file_tire('goodyear_p225_60r16')
    raw['name'] = 'edited_on_disk'
    path = tmp_path / 'edited.yaml'
    path.write_text(yaml.safe_dump({'tire': raw}))
    base = load_preset('goodyear_p225_60r16').replace({'name': 'edited_on_disk'})
    try:
        (res,) = set_params(ros, FQN, [('tire_file', str(path))])
        assert res.successful, res.reason
        (res,) = set_params(ros, FQN, [('tire.friction.y.peak', 1.05)])   # a runtime edit
        assert res.successful, res.reason
        serves(drv, tire=base.replace({'friction.y.peak': 1.05}))
        raw['friction']['x']['peak'] = 0.9                                # the file edited
        path.write_text(yaml.safe_dump({'tire': raw}))
        (res,) = set_params(ros, FQN, [('tire_file', str(path))])
        assert res.successful, res.reason
        edited = base.replace({'friction.x.peak': 0.9})
        assert get_params(ros, FQN, ['tire.friction.x.peak', 'tire.friction.y.peak']) == {
            'tire.friction.x.peak': (DOUBLE, 0.9),
            'tire.friction.y.peak': (DOUBLE, edited['friction.y.peak'])}
        serves(drv, tire=edited)
    finally:
        (res,) = set_params(ros, FQN, [('tire_file', ''), ('tire_preset', 'default')],
                            atomic=True)
        assert res.successful, res.reason
    serves(drv, tire=load_preset('default'))


# -- start-up: params files that say something else than the user thinks ----------------------
def _startup(tmp_path, data, node='tire_force_node', namespace=''):
    path = tmp_path / 'params.yaml'
    path.write_text(yaml.safe_dump(data))
    return _exit_of(NodeProcess(path, node, namespace=namespace))


def _exit_of(proc):
    """Return the status and output of a node that must refuse to start (None: it started)."""
    try:
        rc = proc.proc.wait(30)
    except subprocess.TimeoutExpired:   # it started instead of refusing: stop it
        rc = None
    out = proc.output()
    proc.stop()
    return rc, out


def _section(params, key='tire_force_node'):
    return {key: {'ros__parameters': {'wheels': ['front_left'], **params}}}


@pytest.mark.parametrize('params, words', [
    # issue 13, item 2: misspelt node parameters
    ({'axis_conventon': 'sae'}, ['axis_conventon', 'did you mean axis_convention?']),
    ({'max_load_agee': 0.2}, ['max_load_agee', 'did you mean max_load_age?']),
    # issue 13, item 1 and 14/1 at start-up
    ({'tire': {'cornering_stiffness': {'form': 'log'}}},
     ['tire.cornering_stiffness', 'reference_load', 'C_alpha = 0']),
    ({'tire': {'load_range': [1.06, 10.24]}}, ['tire.load_range', 'kN']),
    ({'max_load_age': 1e300}, ['max_load_age = 1e+300']),
    ({'diagnostics_period': 1e-300}, ['diagnostics_period']),
    ({'frame_id_template': '{wheel.nope}'}, ['frame_id_template']),
    ({'wheels': []}, ['wheels = []']),
])
def test_startup_errors_stop_the_node_with_one_reason(tmp_path, params, words):
    rc, out = _startup(tmp_path, _section(params))
    assert rc == 2, out
    for word in words:
        assert word in out, out
    assert 'Traceback' not in out


@pytest.mark.parametrize('given, words', [
    ('[]', 'wheels = []: a ROS parameter cannot hold an empty list or null'),
    ('null', "wheels = 'null': must be a list"),   # rclpy reads it as a string
])
def test_an_untyped_value_on_the_command_line_stops_the_node_with_one_reason(given, words):
    """``-p wheels:=[]``: rclpy cannot type it; the node names it as typed and exits 2."""
    rc, out = _exit_of(NodeProcess(extra=['-p', f'wheels:={given}']))
    assert rc == 2, out
    assert words in out, out
    assert 'Traceback' not in out


def test_a_params_file_with_no_section_for_the_node_stops_it(tmp_path):
    """Issue 13, item 3: the launch file's node names, a file written for another node."""
    rc, out = _startup(tmp_path, _section({'axis_convention': 'sae'}), 'front_tires', 'car')
    assert rc == 2, out
    assert '/car/front_tires' in out and 'tire_force_node' in out and '/**' in out, out
    assert 'Traceback' not in out
    # issue 22, item 2.9: the first fix named is to start the node as the file's node
    assert 'pass --ros-args -r __node:=tire_force_node;' in out, out


@pytest.mark.parametrize('key', ['/**', 'car/front_tires', '/car/*'])
def test_sections_that_apply_start_the_node(ros, tmp_path, key):
    path = tmp_path / 'params.yaml'
    path.write_text(yaml.safe_dump(_section({'qos': {'input': {'reliability': 'reliable'}},
                                             'tire_preset': 'continental_p265_70r17'}, key)))
    proc = NodeProcess(path, 'front_tires', namespace='car')
    try:
        drv = Driver(*ros, ['front_left'], namespace='car')
        drv.wait_matched()
        drv.set_load('front_left', S, 4000.0)
        drv.send_kinematics('front_left', S + 1, 0.0, 0.05)
        msg = drv.wrench_at('front_left', S + 1)
        want = expected(load_preset('continental_p265_70r17'), 0.0, 0.05, 0.0, 4000.0)
        assert values(msg) == pytest.approx(want, rel=1e-12)
    finally:
        assert proc.stop() == 0, proc.output()


# -- issue 14, item 3: a second signal 5 ms after the first ------------------------------------
@pytest.mark.parametrize('first, second', [(signal.SIGTERM, signal.SIGINT),
                                           (signal.SIGINT, signal.SIGTERM)])
def test_two_signals_5_ms_apart_under_load_end_with_status_0(ros, tmp_path, first, second):
    name = f'sig_{int(first)}'
    path = write_params(tmp_path / 'p.yaml', name, name, wheels=['front_left'],
                        executor='events')
    proc = NodeProcess(path, name, namespace=name)
    drv = Driver(*ros, ['front_left'], namespace=name)
    drv.wait_matched()
    drv.set_load('front_left', S, 4000.0)
    stamp = S
    end = time.monotonic() + 0.5
    while time.monotonic() < end:   # the node busy with inputs when the signals come
        for _ in range(50):
            stamp += 1
            drv.send_kinematics('front_left', stamp, 0.0, 0.01)
        drv.executor.spin_once(timeout_sec=0)
    os.kill(proc.proc.pid, first)
    time.sleep(0.005)
    os.kill(proc.proc.pid, second)
    rc = proc.stop(timeout=20)
    out = proc.output()
    assert rc == 0, out
    assert 'terminate called' not in out and 'Traceback' not in out, out
