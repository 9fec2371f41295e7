"""
Fuzz of tire_force_node's parameter interface over DDS, at CI size (issue 14).

Seeded: a failure names the request, and the same seed replays it. The long run by hand
is ``benchmarks/parameter_fuzz.py``.
"""

from fixtures.param_fuzz import run
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
REQUESTS = 600


@pytest.fixture(scope='module')
def ros():
    from rclpy.executors import SingleThreadedExecutor
    rclpy.init()
    node = rclpy.create_node('test_parameter_fuzz')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    yield node, executor
    executor.shutdown()
    node.destroy_node()
    rclpy.try_shutdown()


@pytest.mark.parametrize('seed', [1314])
def test_every_request_is_answered_the_node_stays_up_and_publishes_finite_wrenches(
        ros, tmp_path, seed):
    figures = run(ros, tmp_path, REQUESTS, seed)
    assert figures.problems == [], '\n'.join(figures.problems[:10])
    assert figures.deaths == 0 and figures.unanswered == 0 and figures.empty_reasons == 0
    assert figures.requests == REQUESTS
    # the fuzz did reach both outcomes, and the data path ran all along
    assert figures.accepted > REQUESTS // 20 and figures.rejected > REQUESTS // 4, figures
    assert figures.wrenches > REQUESTS // 2 and figures.non_finite == 0, figures
