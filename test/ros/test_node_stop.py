"""
A signal ends the node within 1 s, under a saturating source and during start-up (issue 23).

Item 3: with a source publishing as fast as it can, SIGTERM used to end the node with the
default events executor only when the source stopped (34.6 s later; 0.3 s with
``executor:=single``): ``spin_until_future_complete(timeout_sec=0.1)`` does not return
while events keep arriving. Item 4: SIGINT swept over the first second after the start
gave KeyboardInterrupt tracebacks (status -2), a swallowed signal (the node kept
serving) and, for pairs of signals, "ImportError: initialization failed".
"""

import os
from pathlib import Path
import signal
import subprocess
import sys
import time

from fixtures.ros_harness import executable
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')

ROOT = Path(__file__).resolve().parents[2]
#: what the issue asks: a signal ends the program within this [s]
LIMIT = 1.0


@pytest.fixture(scope='module')
def graph():
    rclpy.init()
    node = rclpy.create_node('test_node_stop')
    yield node
    node.destroy_node()
    rclpy.try_shutdown()


def _serving(graph, timeout=60.0):
    """Wait until a tire node's diagnostics report served wrenches."""
    from diagnostic_msgs.msg import DiagnosticArray
    seen = []
    sub = graph.create_subscription(
        DiagnosticArray, '/diagnostics',
        lambda m: seen.extend(s.message for s in m.status if s.message.startswith('serving')),
        10)
    try:
        end = time.monotonic() + timeout
        while not seen and time.monotonic() < end:
            rclpy.spin_once(graph, timeout_sec=0.05)
        return bool(seen)
    finally:
        graph.destroy_subscription(sub)


@pytest.mark.parametrize('mode', ['slips', 'state'])
@pytest.mark.parametrize('executor', ['events', 'single'])
def test_a_signal_ends_the_node_under_a_saturating_source(graph, tmp_path, mode, executor):
    node = subprocess.Popen(
        [executable('tire_force_node'), '--ros-args', '-p', f'input:={mode}', '-p',
         f'executor:={executor}', '-p', 'max_load_age:=0.0', '-p', 'diagnostics_period:=0.2'],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    role = 'state_source' if mode == 'state' else 'source'
    sources = [subprocess.Popen(
        [sys.executable, str(ROOT / 'benchmarks' / 'node_throughput.py'), role,
         str(tmp_path / f'source{i}.json'), '0', '120'], stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL, env=dict(os.environ)) for i in range(2)]
    try:
        assert _serving(graph), 'the node never served'
        assert all(s.poll() is None for s in sources), 'a source ended early'
        start = time.monotonic()
        node.send_signal(signal.SIGTERM)
        code = node.wait(timeout=60)
        took = time.monotonic() - start
        out = node.stdout.read()
    finally:
        node.kill()
        for s in sources:
            s.kill()
            s.wait()
    assert code == 0, out
    assert 'Traceback' not in out, out
    assert took < LIMIT, f'{took:.2f} s to end after SIGTERM'


#: SIGINT at these times after the start [s]: the interpreter, the imports, rclpy.init,
#: the node's construction, the first spins (the window the issue swept: 0.25-1.03 s)
OFFSETS = [0.25 + 0.08 * k for k in range(11)]
#: the second signal of a pair, this long after the first [s] (ros2 launch's Ctrl-C)
PAIRS = [(0.3, 0.02), (0.5, 0.1), (0.7, 0.3), (0.9, 0.05), (1.1, 0.2)]


def _signal_at(offsets, signals):
    proc = subprocess.Popen([executable('tire_force_node')], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    start = time.monotonic()
    first = None
    try:
        for at, sig in zip(offsets, signals):
            delay = start + at - time.monotonic()
            if delay > 0:
                time.sleep(delay)    # the sweep's own clock: the offsets are the test
            if proc.poll() is not None:
                break
            proc.send_signal(sig)
            first = time.monotonic() if first is None else first
        code = proc.wait(timeout=60)
        took = time.monotonic() - first if first is not None else 0.0
        return code, proc.stdout.read(), took
    finally:
        proc.kill()


def test_a_signal_swept_over_the_start_up_ends_the_node_quietly():
    results = [(at, *_signal_at([at], [signal.SIGINT])) for at in OFFSETS]
    bad = [(at, code, out, round(took, 2)) for at, code, out, took in results
           if code != 0 or 'Traceback' in out or 'Error' in out or took >= LIMIT]
    assert not bad, bad


def test_pairs_of_signals_during_the_start_up_end_the_node_quietly():
    results = [(at, gap, *_signal_at([at, at + gap], [signal.SIGINT, signal.SIGTERM]))
               for at, gap in PAIRS]
    bad = [(at, gap, code, out, round(took, 2)) for at, gap, code, out, took in results
           if code != 0 or 'Traceback' in out or 'Error' in out or took >= LIMIT]
    assert not bad, bad
