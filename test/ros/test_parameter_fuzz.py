"""
Fuzz of tire_force_node's parameter interface over DDS, at CI size (issue 14).

Seeded: a failure names the request, and the same seed replays it. The long run by hand
is ``benchmarks/parameter_fuzz.py``.
"""

from pathlib import Path
import signal
import subprocess
import sys
import time

from fixtures.param_fuzz import run
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
#: requests per executor: the default (events) gets most
REQUESTS = {'events': 500, 'single': 250}


@pytest.mark.parametrize('executor, seed', [('events', 1314), ('single', 1315)])
def test_every_request_is_answered_the_node_stays_up_and_publishes_finite_wrenches(
        ros, tmp_path, executor, seed):
    n = REQUESTS[executor]
    figures = run(ros, tmp_path, n, seed, executor=executor)
    assert figures.problems == [], '\n'.join(figures.problems[:10])
    assert figures.deaths == 0 and figures.unanswered == 0 and figures.empty_reasons == 0
    assert figures.requests == n
    # the fuzz did reach both outcomes, and the data path ran all along
    assert figures.accepted > n // 20 and figures.rejected > n // 4, figures
    assert figures.wrenches > n // 2 and figures.non_finite == 0, figures


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_the_long_run_ends_on_a_signal_with_one_line_and_stops_its_node(sig):
    """``benchmarks/parameter_fuzz.py`` stopped by a signal: status 130, no node left."""
    bench = Path(__file__).resolve().parents[2] / 'benchmarks' / 'parameter_fuzz.py'
    proc = subprocess.Popen([sys.executable, str(bench), '--requests', '1000000'],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        end = time.monotonic() + 60.0
        while not _children(proc.pid) and proc.poll() is None:   # its node is up
            assert time.monotonic() < end, 'the fuzz never started its node'
            time.sleep(0.05)
        node = _children(proc.pid)[0]
        time.sleep(3.0)                # the fuzz under way
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, (proc.returncode, err)
    lines = err.strip().splitlines()
    assert len(lines) == 1 and 'interrupted after' in lines[0], err
    assert not Path(f'/proc/{node}').exists() or _zombie(node), 'the node was left running'


def _children(pid):
    found = []
    for entry in Path('/proc').iterdir():
        if entry.name.isdigit():
            try:
                fields = (entry / 'stat').read_text().rsplit(')', 1)[1].split()
            except OSError:
                continue
            if int(fields[1]) == pid and 'tire_force_node' in _cmdline(entry):
                found.append(int(entry.name))
    return found


def _cmdline(entry):
    try:
        return (entry / 'cmdline').read_bytes().decode(errors='replace')
    except OSError:
        return ''


def _zombie(pid):
    try:
        return Path(f'/proc/{pid}/stat').read_text().rsplit(')', 1)[1].split()[0] == 'Z'
    except OSError:
        return True
