"""
mujoco_sim_node: --help, parameters, the in-process mode, the lockstep over DDS, signals.

The DDS runs use a stand-in for the tire node's ``input: state`` mode
(fixtures/state_tire_stub.py: io.cdr.read_odometry + wheel.wheel_state in the test
process), since that mode of the node is written elsewhere.
"""

import signal
import subprocess
import sys
import time

from fixtures.demo_output import figures
import pytest
from tire_model_ros import load_preset
from tire_model_ros.core.wheels import FOUR_WHEELS
from tire_model_ros.demo import mujoco_drivers as md
from tire_model_ros.demo.tire_estimates import with_geometry, with_transient

pytest.importorskip('mujoco')
pytest.importorskip('rclpy')

NODE = [sys.executable, '-m', 'tire_model_ros.demo.mujoco_sim_node']
TIRE = with_geometry(load_preset('default')).replace({
    'transient.longitudinal_stiffness': 0.0, 'transient.lateral_stiffness': 0.0})
HIDE_MUJOCO = 'import sys; sys.modules["mujoco"] = None\n'


def run_node(*params, timeout=120):
    args = NODE + ['--ros-args'] + [x for p in params for x in ('-p', p)]
    return subprocess.run(args, capture_output=True, text=True, timeout=timeout)


def in_process(maneuver, duration, tire=TIRE):
    """Run in this process: the node's summary of the same run (steady tire by default)."""
    from dataclasses import replace

    from tire_model_ros.demo.mujoco_car import CarParameters
    from tire_model_ros.demo.mujoco_run import simulate, summary
    from tire_model_ros.demo.wrench_sources import InProcessWrenchSource
    m = replace(md.MANEUVERS[maneuver](), duration=duration)
    h = simulate(m, InProcessWrenchSource(tire), 1e-3, params=CarParameters.for_tire(tire))
    return summary(h, m)


def test_help_answers_without_starting_even_without_mujoco():
    code = HIDE_MUJOCO + ('from tire_model_ros.demo.mujoco_sim_node import main\n'
                          'sys.exit(main(["mujoco_sim_node", "--help"]))\n')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.startswith('usage: mujoco_sim_node')
    for word in ('wrench_source', 'in_process', 'braking_in_turn', 'wheel_drop', 'bag',
                 'stop_and_hold', 'park_on_grade', 'transient (default true)'):
        assert word in out.stdout
    assert out.stderr == ''


def test_without_mujoco_a_run_fails_with_one_line():
    code = HIDE_MUJOCO + ('from tire_model_ros.demo.mujoco_sim_node import main\n'
                          'sys.exit(main(["x", "--ros-args", "-p", '
                          '"wrench_source:=in_process"]))\n')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 2
    assert out.stderr.strip().splitlines() == [
        'mujoco_sim_node: the MuJoCo car needs the mujoco package: pip install mujoco (or '
        'pip install tire_model_ros[sim])']


@pytest.mark.parametrize('param, message', [
    ('maneuver:=slalom', "maneuver = 'slalom': must be one of"),
    ('wrench_source:=udp', "wrench_source = 'udp'"),
    ('dt:=0.5', 'dt = 0.5: must satisfy 0 < dt <= 0.01'),
    ('bag:=out/run.bag', 'give its name without a .bag suffix'),
    ('tire:=no_such_tire', 'no_such_tire'),
    ('transient:=maybe', 'transient'),
])
def test_bad_parameters_exit_2(param, message):
    out = run_node('wrench_source:=in_process', param)
    assert out.returncode == 2 and message in out.stderr, out.stderr
    assert 'Traceback' not in out.stderr


def test_in_process_run_prints_the_summary_and_writes_bag_and_plot(tmp_path):
    from tire_model_ros.io.bags import read_messages
    from tire_model_ros.io.cdr import decode_odometry_many, decode_stamped
    bag, png = tmp_path / 'run', tmp_path / 'run.png'
    out = run_node('wrench_source:=in_process', 'maneuver:=braking', 'duration:=0.8',
                   f'bag:={bag}', f'plot:={png}')
    assert out.returncode == 0, out.stdout + out.stderr
    got, want = figures(out.stdout), in_process('braking', 0.8, with_transient(TIRE))
    assert set(want) <= set(got)
    for key, value in want.items():
        assert got[key] == pytest.approx(value, abs=1e-4), key
    assert png.stat().st_size > 10_000
    topics = {}
    for topic, msgtype, stamp, raw in read_messages(bag):
        topics.setdefault((topic, msgtype), []).append((stamp, raw))
    assert {t for t, _ in topics} == {f'/{w}/{k}' for w in FOUR_WHEELS
                                      for k in ('state', 'wrench')} | {'/odom'}
    assert all(len(v) == 800 for v in topics.values())
    stamps, states, frames = decode_odometry_many(
        [raw for _, raw in topics['/front_left/state', 'nav_msgs/msg/Odometry']])
    assert frames[0] == ('odom', 'front_left_wheel')
    assert stamps[0] == 1_000_000_000 and stamps[-1] == 1_799_000_000
    assert states[0, 0] == pytest.approx(1.2) and states[0, 7] == pytest.approx(25.0)
    first = topics['/front_left/wrench', 'geometry_msgs/msg/WrenchStamped'][0][1]
    assert decode_stamped(first, 6)[1][2] == pytest.approx(4087.5, rel=1e-4)   # Fz, world


@pytest.mark.parametrize('maneuver, duration, transient', [
    ('park_on_grade', 1.2, 'true'), ('stop_and_hold', 5.5, 'false')])
def test_the_standstill_maneuvers_print_their_creep(maneuver, duration, transient):
    """Selectable by name; transient:=false is the steady-state tire."""
    out = run_node('wrench_source:=in_process', f'maneuver:={maneuver}',
                   f'duration:={duration}', f'transient:={transient}')
    assert out.returncode == 0, out.stdout + out.stderr
    tire = with_transient(TIRE) if transient == 'true' else TIRE
    got, want = figures(out.stdout), in_process(maneuver, duration, tire)
    assert 'creep_m' in want and set(want) <= set(got)
    for key, value in want.items():
        assert got[key] == pytest.approx(value, abs=1e-4), key


@pytest.fixture
def ros_node():
    import rclpy
    context = rclpy.Context()
    rclpy.init(context=context)
    node = rclpy.create_node('mujoco_sim_test', context=context)
    yield node
    node.destroy_node()
    rclpy.try_shutdown(context=context)


def _wait_for(node, predicate, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.05)
    return False


@pytest.mark.ros
@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_ends_the_run_with_status_0_and_its_summary(sig, ros_node):
    proc = subprocess.Popen(NODE + ['--ros-args', '-p', 'wrench_source:=in_process', '-p',
                                    'maneuver:=constant_radius'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert _wait_for(ros_node, lambda: ros_node.count_publishers('/clock') > 0)
        time.sleep(0.5)
        proc.send_signal(sig)
        stdout, stderr = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 0, stderr
    assert 'Traceback' not in stderr and '(stopped by a signal)' in stdout
    assert 0.0 < figures(stdout)['duration_s'] < 20.0


@pytest.mark.ros
def test_a_signal_while_waiting_for_tire_nodes_ends_with_status_0(ros_node):
    proc = subprocess.Popen(NODE + ['--ros-args', '-p', 'tire_namespace:=nobody'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert _wait_for(ros_node,
                         lambda: ros_node.count_publishers('/nobody/front_left/state') > 0)
        proc.send_signal(signal.SIGTERM)
        stdout, stderr = proc.communicate(timeout=30)
    finally:
        proc.kill()
    assert proc.returncode == 0 and 'Traceback' not in stderr
    assert 'stopped before the first step' in stderr


@pytest.mark.ros
def test_over_dds_the_run_equals_the_in_process_run(tmp_path):
    """Front tires answer in their wheel frames, rear tires in the world frame."""
    from fixtures.state_tire_stub import StateTireStub
    from tire_model_ros.io.bags import read_messages
    frames = {'front_left': 'wheel', 'front_right': 'wheel', 'rear_left': 'world',
              'rear_right': 'world'}
    stub = StateTireStub(TIRE, FOUR_WHEELS, frames, namespace='sim')
    steady = tmp_path / 'steady.yaml'     # the stub's tire: the sim node's stabiliser too
    steady.write_text(TIRE.to_yaml())
    try:
        out = run_node('tire_namespace:=sim', 'maneuver:=braking_in_turn', 'duration:=0.4',
                       f'bag:={tmp_path / "dds"}', f'tire:={steady}')
    finally:
        stub.stop()
    assert out.returncode == 0, out.stdout + out.stderr
    got, want = figures(out.stdout), in_process('braking_in_turn', 0.4)
    for key, value in want.items():
        assert got[key] == pytest.approx(value, abs=1e-4), key
    assert "wrench frames: ['front_left_wheel', 'front_right_wheel', 'odom']" in out.stdout
    assert all(n >= 400 for n in stub.served.values())
    wrench_frames = {}
    for topic, _, _, raw in read_messages(tmp_path / 'dds'):
        if topic.endswith('/wrench'):
            length = int.from_bytes(raw[12:16], 'little')
            wrench_frames.setdefault(topic, set()).add(raw[16:16 + length - 1].decode())
    assert wrench_frames == {'/sim/front_left/wrench': {'front_left_wheel'},
                             '/sim/front_right/wrench': {'front_right_wheel'},
                             '/sim/rear_left/wrench': {'odom'},
                             '/sim/rear_right/wrench': {'odom'}}


@pytest.mark.ros
def test_a_wrench_in_an_unknown_frame_ends_with_status_4():
    from fixtures.state_tire_stub import StateTireStub
    frames = dict.fromkeys(FOUR_WHEELS, 'world')
    stub = StateTireStub(TIRE, FOUR_WHEELS, frames, namespace='odd',
                         frame_override='base_link')
    try:
        out = run_node('tire_namespace:=odd', 'duration:=0.05')
    finally:
        stub.stop()
    assert out.returncode == 4, out.stdout + out.stderr
    assert "header.frame_id = 'base_link': must be the world frame 'odom'" in out.stderr


@pytest.mark.parametrize('exe', ['mujoco_sim_node', 'vehicle_sim_node'])
def test_a_misspelt_parameter_is_refused_with_a_suggestion(exe):
    """Rclpy drops an override of an undeclared name silently: the demos refuse it."""
    from fixtures.ros_harness import executable
    run = subprocess.run([executable(exe), '--ros-args', '-p', 'manuever:=braking', '-p',
                          'wrench_source:=in_process'], capture_output=True, text=True,
                         timeout=60)
    assert run.returncode == 2, run.stdout + run.stderr
    assert "manuever = 'braking'" in run.stderr and 'did you mean maneuver?' in run.stderr
    assert 'Traceback' not in run.stderr


def test_an_integer_for_a_float_parameter_is_taken():
    out = run_node('wrench_source:=in_process', 'maneuver:=braking', 'duration:=1',
                   'transient:=false')
    assert out.returncode == 0, out.stderr
    assert figures(out.stdout)['duration_s'] == 1.0
