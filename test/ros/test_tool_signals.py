"""
The tools end quietly on SIGINT and SIGTERM while they wait over DDS (issue 13, items 13 and 14).

``bag record`` and ``bag play`` interrupted while they wait for the other side end with
status 130 (documented) and one line; ``vehicle_sim_node`` interrupted while it waits for
tire nodes ends with status 0. The test waits until the tool's endpoints are visible in
the graph, so the signal lands in the wait.
"""

from pathlib import Path
import shutil
import signal
import subprocess
import sys
import time

from conftest import ROOT
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
BIN = Path(sys.executable).parent


@pytest.fixture(scope='module')
def graph():
    rclpy.init()
    node = rclpy.create_node('test_tool_signals')
    yield node
    node.destroy_node()
    rclpy.try_shutdown()


def _start(*args, exe='tire-model'):
    return subprocess.Popen([shutil.which(exe, path=str(BIN)), *map(str, args)],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _until(node, predicate, timeout=30.0):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        rclpy.spin_once(node, timeout_sec=0.05)
    return False


def _stop(proc, sig):
    try:
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=30)
    finally:
        proc.kill()
    return proc.returncode, out, err


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_bag_record_interrupted_while_waiting_for_publishers(graph, tmp_path, sig):
    bag = tmp_path / 'rec'
    proc = _start('bag', 'record', bag, '--topics', '/nobody/front_left/wrench', '--wait', 60)
    assert _until(graph, lambda: 'tire_model_bag_record' in graph.get_node_names())
    rc, out, err = _stop(proc, sig)
    assert rc == 130, err
    assert len(err.splitlines()) == 1 and 'interrupted' in err and 'Traceback' not in err
    assert not bag.exists()


def test_bag_record_gives_up_after_its_wait(tmp_path):
    bag = tmp_path / 'rec'
    res = subprocess.run([shutil.which('tire-model', path=str(BIN)), 'bag', 'record', str(bag),
                          '--topics', '/nobody/x', '--wait', '0.5'], capture_output=True,
                         text=True, timeout=60)
    assert res.returncode == 2
    lines = res.stderr.splitlines()
    assert len(lines) == 1 and '--wait' in lines[0] and '/nobody/x' in lines[0], lines
    assert not bag.exists()


def test_bag_record_help_documents_the_wait():
    res = subprocess.run([shutil.which('tire-model', path=str(BIN)), 'bag', 'record', '-h'],
                         capture_output=True, text=True, timeout=60)
    text = ' '.join(res.stdout.split())
    assert '--wait S' in text and '(default: 10.0)' in text and '--duration' in text


def test_bag_play_interrupted_while_waiting_for_subscribers(graph, sig=signal.SIGTERM):
    topic = '/front_left/kinematics'
    proc = _start('bag', 'play', ROOT / 'test' / 'data' / 'step_steer.input', '--topics',
                  topic, '--wait-for-subscribers', 60)
    assert _until(graph, lambda: graph.count_publishers(topic) > 0)
    rc, out, err = _stop(proc, sig)
    assert rc == 130, err
    assert len(err.splitlines()) == 1 and 'interrupted' in err and 'Traceback' not in err
    assert 'published' not in out


def test_vehicle_sim_node_interrupted_while_waiting_for_tire_nodes(graph, sig=signal.SIGTERM):
    proc = _start('--ros-args', '-p', 'tire_namespace:=nobody', exe='vehicle_sim_node')
    assert _until(graph, lambda: graph.count_publishers('/nobody/front_left/kinematics') > 0)
    rc, out, err = _stop(proc, sig)
    assert rc == 0, err
    assert len(err.splitlines()) <= 1 and 'Traceback' not in err + out, err


# -- a signal during the start-up imports --------------------------------------------------

def _loading_rclpy(pid: int) -> bool:
    """Tell whether the process has begun to load rclpy (its extension is mapped)."""
    try:
        return '_rclpy_pybind11' in Path(f'/proc/{pid}/maps').read_text()
    except OSError:
        return False


@pytest.mark.parametrize('exe', ['tire_force_node', 'vehicle_sim_node'])
@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_during_the_start_up_imports_ends_quietly(exe, sig):
    """
    A signal as the program imports rclpy ends it with status 0 and no traceback.

    The entry point makes SIGINT and SIGTERM quiet before it imports the program
    (``cli/entry.py``); the signal is sent the moment rclpy's extension is mapped into
    the process, i.e. in the middle of the program's imports (or, on a fast machine,
    just after them, where the program's own handling answers alike).
    """
    proc = _start(exe=exe)
    try:
        end = time.monotonic() + 60.0
        while not _loading_rclpy(proc.pid) and proc.poll() is None:
            assert time.monotonic() < end, 'rclpy was never loaded'
            time.sleep(0.001)
        code, out, err = _stop(proc, sig)
    finally:
        proc.kill()
    assert 'Traceback' not in err and 'KeyboardInterrupt' not in err, err
    assert code == 0, (code, err)
    assert len(err.strip().splitlines()) <= 1, err


def test_the_quiet_handler_is_what_keeps_the_imports_quiet():
    """Without the entry point's handler the same signal in an import is a traceback."""
    code = ('import os, signal\n'
            'from tire_model_ros.ros.shutdown import exit_on_signal\n'
            '{install}'
            'os.kill(os.getpid(), signal.SIGINT)\n'
            'import rclpy\n')
    quiet = subprocess.run([sys.executable, '-c', code.format(install='exit_on_signal()\n')],
                           capture_output=True, text=True, timeout=60)
    loud = subprocess.run([sys.executable, '-c', code.format(install='')],
                          capture_output=True, text=True, timeout=60)
    assert (quiet.returncode, quiet.stderr) == (0, ''), quiet.stderr
    assert loud.returncode != 0 and 'KeyboardInterrupt' in loud.stderr, loud.stderr
