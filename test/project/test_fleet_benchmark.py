"""
``benchmarks/fleet.py`` runs (issue 27): a tiny search prints its table, exits 0.

And a signal stops it and every process it started, without a traceback.

Not a measurement (the figures are in docs/benchmarks.md): one-second windows, one node.
"""

import os
from pathlib import Path
import re
import signal
import subprocess
import sys
import time

from conftest import ROOT
import pytest

pytestmark = pytest.mark.ros
pytest.importorskip('rclpy')

FLEET = ROOT / 'benchmarks' / 'fleet.py'
NUM = r'(\d+(?:\.\d+)?)'
#: a row of the final table: model, N, wheels, wheels per core, states/s, lost of sent,
#: p99, node CPU per state, wheels per core of it, driver CPU per state (publishing), cores
ROW = re.compile(rf'^\| (Salaani, default preset|MF 6\.1 example tyre), transient on '
                 rf'\| (\d+) \| (\d+) \| {NUM} \| (\d+) \| (\d+) of (\d+) \| {NUM} \| {NUM} '
                 rf'\| {NUM} \| {NUM} \({NUM}\) \| {NUM}, {NUM} \|$', flags=re.M)


def test_a_quick_run_prints_every_trial_and_a_row_per_model_and_exits_0():
    res = subprocess.run([sys.executable, str(FLEET), '--quick', '1', '--max-nodes', '1'],
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout[-2000:] + res.stderr[-2000:]
    assert res.stdout.startswith('fleet: ') and 'ROS_DOMAIN_ID' in res.stdout.splitlines()[0]
    for model in ('salaani', 'mf61'):   # one trial each: --max-nodes 1
        lines = re.findall(rf'^{model} N=1 \(4 wheels\), 1 s: \d+ states/s answered .*$',
                           res.stdout, flags=re.M)
        assert len(lines) == 1, res.stdout
        assert 'CPU per state: nodes' in lines[0] and 'publishing' in lines[0], lines[0]
    rows = ROW.findall(res.stdout)
    assert [r[0] for r in rows] == ['Salaani, default preset', 'MF 6.1 example tyre'], \
        res.stdout
    for row in rows:
        n, wheels, per_core, answered_per_s, lost, sent = (float(x) for x in row[1:7])
        assert n in (0, 1) and wheels == 4 * n, row
        assert per_core == pytest.approx(wheels / len(os.sched_getaffinity(0)), abs=0.05), row
        assert (lost == 0) == (n == 1), row   # N = 1 is reported only without a loss
        # a loaded machine may answer nothing in time: the format is checked, not the speed
        assert 0 <= answered_per_s and 0 < sent and 0 <= lost <= sent, row
    assert 'nan' not in res.stdout.lower(), res.stdout[-2000:]


def _children(pid: int) -> dict[int, str]:
    """Process id -> command line of every live child of ``pid`` (Linux /proc)."""
    out = {}
    for d in Path('/proc').iterdir():
        if not d.name.isdigit():
            continue
        try:
            stat = (d / 'stat').read_text()
            cmdline = (d / 'cmdline').read_bytes().replace(b'\0', b' ').decode()
        except OSError:
            continue
        if int(stat.rsplit(')', 1)[1].split()[1]) == pid:
            out[int(d.name)] = cmdline
    return out


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_a_signal_stops_it_and_every_process_it_started(sig):
    proc = subprocess.Popen([sys.executable, str(FLEET), '--quick', '60', '--max-nodes', '1',
                             '--model', 'salaani'], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        end, children = time.monotonic() + 120, {}
        while time.monotonic() < end and proc.poll() is None:
            children.update(_children(proc.pid))
            if (any('tire_force_node' in c for c in children.values())
                    and any('_drive' in c for c in children.values())):
                break
            time.sleep(0.1)
        assert proc.poll() is None, proc.communicate()
        assert any('_drive' in c for c in children.values()), children
        proc.send_signal(sig)
        out, err = proc.communicate(timeout=60)
    finally:
        proc.kill()
    assert proc.returncode == 130, (out, err)
    assert 'Traceback' not in err and 'interrupted' in err, err
    assert len(err.splitlines()) == 1, err
    left = {pid: cmd for pid, cmd in children.items() if _alive(pid)}
    assert not left, left


def _alive(pid: int) -> bool:
    try:
        return ') Z ' not in Path(f'/proc/{pid}/stat').read_text()
    except OSError:
        return False
