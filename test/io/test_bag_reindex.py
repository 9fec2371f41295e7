"""``tire-model bag reindex`` recovers a bag cut anywhere, as a crashed recorder leaves it."""

import pytest
from tire_model_ros.io.bag_reindex import reindex
from tire_model_ros.io.bags import BagError, BagWriter, read_messages

TOPIC, TYPE = '/w/wrench', 'geometry_msgs/msg/WrenchStamped'


def _raw(k):
    from tire_model_ros.io.cdr import WrenchStampedWriter
    return WrenchStampedWriter('w')(k, 0, float(k), 0.0, 0.0, 0.0, 0.0, 0.0)


def _bag(path, n=3000, flush_every=500):
    with BagWriter(path) as writer:
        writer.ensure(TOPIC, TYPE)
        for k in range(n):
            writer.write(TOPIC, TYPE, k * 1_000_000, _raw(k))
            if (k + 1) % flush_every == 0:
                writer.flush()
    return path / f'{path.name}.mcap'


@pytest.mark.parametrize('keep', [1.0, 0.9, 0.6, 0.3])
def test_a_bag_cut_anywhere_gives_back_its_complete_chunks(tmp_path, keep):
    bag = tmp_path / 'b'
    storage = _bag(bag)
    data = storage.read_bytes()
    storage.write_bytes(data[:int(len(data) * keep)])   # a crash during the writes
    (bag / 'metadata.yaml').unlink()
    n = reindex(bag)
    got = list(read_messages(bag))
    assert len(got) == n > 0
    # a prefix of what was written, whole chunks of 500 (all of it when nothing was cut)
    assert [log for _, _, log, _ in got] == [k * 1_000_000 for k in range(n)]
    assert [bytes(r) for _, _, _, r in got] == [_raw(k) for k in range(n)]
    assert n == 3000 if keep == 1.0 else n % 500 == 0


def test_a_folder_without_a_readable_message_is_refused(tmp_path):
    bag = tmp_path / 'b'
    storage = _bag(bag)
    storage.write_bytes(storage.read_bytes()[:40])
    with pytest.raises(BagError, match='no readable message'):
        reindex(bag)
    with pytest.raises(BagError, match='one .mcap file'):
        reindex(tmp_path / 'none')
