"""
``bag record`` streams as it records: a crash loses at most the last chunk (issue 23, item 5).

A real recorder process records four state topics at 1 kHz each from a real source over
DDS, and is killed with SIGKILL while it records. It used to hold every message until
the end (no bag at all after ``kill -9``; its memory grew 3.3-3.7 MB/s). Now the file
grows while it records, its memory stays flat, and ``tire-model bag reindex`` makes the
killed bag readable with every message but those of the last flush period.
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
pytest.importorskip('rclpy')

ROOT = Path(__file__).resolve().parents[2]
TOPICS = [f'/{w}/state' for w in ('front_left', 'front_right', 'rear_left', 'rear_right')]
#: the recorder's flush period (ros/bag_live.FLUSH_PERIOD) and a margin for a loaded machine
LOST_AT_MOST = 0.5 + 1.0   # s
GROWTH_LIMIT = 10.0        # MB over the recording (3.3 MB/s before)


def _rss_mb(pid):
    for line in Path(f'/proc/{pid}/status').read_text().splitlines():
        if line.startswith('VmRSS:'):
            return int(line.split()[1]) / 1024.0
    raise AssertionError('no VmRSS')


def test_a_recorder_killed_while_it_records_leaves_a_bag_reindex_recovers(tmp_path):
    from tire_model_ros.io.bags import BagError, read_messages
    from tire_model_ros.io.cdr import read_odometry
    bag = tmp_path / 'crash'
    source = subprocess.Popen(
        [sys.executable, str(ROOT / 'benchmarks' / 'node_throughput.py'), 'state_source',
         str(tmp_path / 'source.json'), '1000', '120'], stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL, env=dict(os.environ))
    recorder = subprocess.Popen([executable('tire-model'), 'bag', 'record', str(bag),
                                 '--topics', *TOPICS, '--wait', '60'],
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert recorder.stdout.readline().strip() == 'ready', recorder.stderr.read()
        storage = bag / f'{bag.name}.mcap'
        sizes, rss = [], []
        end = time.monotonic() + 60.0
        while len(set(sizes)) < 12 and time.monotonic() < end:   # >= 11 flushes seen
            assert recorder.poll() is None, recorder.stderr.read()
            sizes.append(storage.stat().st_size if storage.exists() else 0)
            rss.append(_rss_mb(recorder.pid))
            time.sleep(0.1)   # the sampling period of the file size and the memory
        assert len(set(sizes)) >= 12, 'the bag file did not grow while recording'
        recorder.send_signal(signal.SIGKILL)
        killed_ns = time.time_ns()
        recorder.wait(timeout=30)
    finally:
        recorder.kill()
        source.kill()
        source.wait()
    assert not (bag / 'metadata.yaml').exists()
    with pytest.raises(BagError, match='tire-model bag reindex'):
        list(read_messages(bag))
    res = subprocess.run([executable('tire-model'), 'bag', 'reindex', str(bag)],
                         capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    messages = list(read_messages(bag))
    assert {t for t, _, _, _ in messages} == set(TOPICS)
    assert all(read_odometry(bytes(raw)) is not None for _, _, _, raw in messages)
    assert f'{len(messages)} messages recovered' in res.stdout
    last_ns = max(log for _, _, log, _ in messages)
    assert (killed_ns - last_ns) * 1e-9 < LOST_AT_MOST, (killed_ns - last_ns) * 1e-9
    settled = rss[len(rss) // 4:]
    assert max(settled) - settled[0] < GROWTH_LIMIT, (settled[0], max(settled))
