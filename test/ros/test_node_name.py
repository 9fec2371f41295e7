"""Two nodes with one full name: each warns at start-up (issue 23, item 8)."""

from fixtures.ros_harness import NodeProcess
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')


def _wait_for(predicate, timeout=30.0):
    import time
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        if predicate():
            return True
        time.sleep(0.1)   # polling the nodes' logs
    return predicate()


def test_a_second_node_with_the_same_full_name_is_warned_about():
    first = NodeProcess(node_name='twin', namespace='item8')
    second = NodeProcess(node_name='twin', namespace='item8')
    try:
        warned = _wait_for(lambda: all('another node named /item8/twin is on the graph'
                                       in n.output() for n in (first, second)))
    finally:
        codes = [first.stop(), second.stop()]
    assert warned, (first.output(), second.output())
    assert codes == [0, 0]


def test_a_node_with_a_name_of_its_own_does_not_warn():
    import time
    node = NodeProcess(node_name='alone', namespace='item8b')
    try:
        assert _wait_for(lambda: 'serving' in node.output())
        time.sleep(5.5)   # a negative check: the whole window the node looks (10 x 0.5 s)
    finally:
        code = node.stop()
    assert code == 0 and 'another node named' not in node.output(), node.output()
