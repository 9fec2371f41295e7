"""
The node's memory stays flat under overload (issue 14, item 7).

Three sources publish the four wheels' loads and kinematics as fast as they can
(``benchmarks/node_throughput.py``'s own source, reliable writers), more than the node can
serve, for ``FLOOD`` seconds; the node runs with its defaults (best-effort input, the
events executor). The node's resident memory, read from ``/proc``, must not grow by more
than ``GROWTH_LIMIT`` after the first seconds: every queue in its path is bounded (its
input history is ``keep_all`` with a bounded depth, which makes the reliable writers wait
instead of the executor's event queue growing). With the old unbounded path the same
flood grew the node by about 13 MB a second (69 MB to 341 MB in 22 s, measured with
``-p qos.input.history:=keep_last``, the old default; 79-80 MB with the new one).
"""

import json
import os
from pathlib import Path
import subprocess
import sys
import time

from fixtures.ros_harness import NodeProcess
import pytest

pytestmark = pytest.mark.ros
pytest.importorskip('rclpy')

ROOT = Path(__file__).resolve().parents[2]
FLOOD = 12.0          # s of overload
WARM_UP = 3.0         # s before the baseline is taken (the DDS history fills)
GROWTH_LIMIT = 25.0   # MB
SOURCES = 3
#: extra node arguments (empty: the node's defaults; the check of this test against the
#: old default was run with ['-p', 'qos.input.history:=keep_last'])
EXTRA: list = []


def rss_mb(pid: int) -> float:
    for line in Path(f'/proc/{pid}/status').read_text().splitlines():
        if line.startswith('VmRSS:'):
            return int(line.split()[1]) / 1024.0
    raise AssertionError('no VmRSS')


def test_the_node_memory_stays_flat_when_the_input_outruns_it(tmp_path):
    node = NodeProcess(extra=['-p', 'max_load_age:=0.0', *EXTRA])
    results = [tmp_path / f'source{i}.json' for i in range(SOURCES)]
    sources = [subprocess.Popen(
        [sys.executable, str(ROOT / 'benchmarks' / 'node_throughput.py'), 'source',
         str(result), '0.0', str(FLOOD)], stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL, env=dict(os.environ)) for result in results]
    try:
        samples = []
        end = time.monotonic() + FLOOD + 90.0
        while any(s.poll() is None for s in sources) and time.monotonic() < end:
            assert node.proc.poll() is None, node.output()
            samples.append((time.time(), rss_mb(node.proc.pid)))
            time.sleep(0.1)
        assert [s.wait(timeout=30) for s in sources] == [0] * SOURCES
        assert all(r.exists() for r in results), 'a source never published'
    finally:
        for s in sources:
            s.kill()
        code = node.stop()
    assert code == 0, node.output()
    # each source writes its result when its flood ends (it waits for the node first):
    # the interval all of them flooded
    ends = [r.stat().st_mtime for r in results]
    starts = [e - json.loads(r.read_text())['seconds'] for e, r in zip(ends, results)]
    flood_start, flood_end = max(starts), min(ends)
    flood = [rss for t, rss in samples if flood_start + WARM_UP <= t <= flood_end]
    assert len(flood) > 20, samples
    baseline, peak = flood[0], max(flood)
    assert peak - baseline < GROWTH_LIMIT, (baseline, peak, flood[::10])
