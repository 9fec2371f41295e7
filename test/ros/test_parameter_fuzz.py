"""
Fuzz of tire_force_node's parameter interface over DDS, at CI size (issue 14).

Seeded: a failure names the request, and the same seed replays it. The long run by hand
is ``benchmarks/parameter_fuzz.py``.
"""

from fixtures.param_fuzz import run
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
#: requests per executor: the default (events) gets most
REQUESTS = {'events': 500, 'single': 250}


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
