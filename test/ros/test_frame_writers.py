"""The node's cache of wrench writers per state frame id stays bounded (issue 23, item 7)."""

import pytest

pytest.importorskip('rclpy')

from tire_model_ros.ros.message_io import FrameWriters  # noqa: E402


@pytest.mark.parametrize('fast', [True, False])
def test_distinct_frame_ids_keep_the_cache_bounded_in_count_and_bytes(fast):
    cache = FrameWriters(fast, max_entries=256, max_bytes=64 * 1024)
    for k in range(3000):
        cache.get(f'{k:04d}' + 'x' * 252)            # 256-character ids, all distinct
        assert len(cache) <= 256 and cache.bytes <= 64 * 1024
    first = cache.get('link')
    assert cache.get('link') is first                # a repeated id reuses its writer
