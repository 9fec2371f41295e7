"""
Fuzz of tire_force_node's wheel-state input over DDS, at CI size (issue 23).

Random Odometry, stamps, frame ids, glitches and runtime ``.tir`` swaps (FIFO, device,
directory, truncated, binary, thousands of unknown keys) against a node with a Magic
Formula tire. Seeded: the same seed replays a failure. The long run by hand is
``benchmarks/state_fuzz.py``; its figures are in docs/benchmarks.md.
"""

from fixtures.state_fuzz import run
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
#: states per wheel, per executor (the default, events, gets most)
STATES = {'events': 600, 'single': 300}


@pytest.mark.parametrize('executor, seed', [('events', 2323), ('single', 2324)])
def test_the_node_stays_up_answers_every_swap_and_publishes_finite_wrenches(
        ros, tmp_path, executor, seed):
    n = STATES[executor]
    figures = run(ros, tmp_path, n, seed, executor=executor, swap_every=25)
    assert figures.problems == [], '\n'.join(figures.problems[:10])
    assert figures.deaths == 0 and figures.unanswered == 0 and figures.empty_reasons == 0
    assert figures.states == 2 * n and figures.glitches > 0
    # both outcomes of a swap happened, and the data path ran all along
    assert figures.swaps_accepted > 0 and figures.swaps_rejected > 0, figures
    assert figures.wrenches > n // 4 and figures.non_finite == 0, figures
    assert figures.served_at_end and figures.diagnostics > 0, figures
