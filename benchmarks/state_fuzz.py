#!/usr/bin/env python3
"""
Fuzz tire_force_node's wheel-state input over DDS, for a long run by hand (issue 23).

Usage: ``python benchmarks/state_fuzz.py [--states N] [--seed S] [--executor K]
[--swap-every M]``

Starts a tire_force_node (``input: state``, two wheels, a Magic Formula ``.tir`` tire,
reliable input) and sends every wheel ``N`` seeded random ``nav_msgs/Odometry`` states:
wheel centres above, at and below the road, huge and non-finite numbers, quaternions of
any norm, random stamps (backwards, repeated, long pauses), frame ids (empty, unicode,
over 256 characters), one in ten a glitch (cut, corrupted or random bytes); every ``M``
states its ``tire_file`` is swapped at runtime to another ``.tir`` or to a hostile one
(FIFO, ``/dev/zero``, a directory, a missing, truncated, binary or NaN file, 12,000
unknown keys). Prints the states, glitches and swaps sent, swaps accepted and rejected,
unanswered requests and rejections without a reason, node deaths, the wrenches received
and how many held a non-finite number, the largest diagnostics message, whether the node
still served at the end, and its RSS before and after. The generator is the CI test's
(``test/fixtures/state_fuzz.py``; ``test/ros/test_state_fuzz.py`` runs 600 states per
wheel on the events and 300 on the single executor); run from the source checkout.
Exit status 0 if nothing was found, 1 otherwise, 130 if a signal ended it.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import random
import signal
import sys
import tempfile
import threading
import time

ROOT = Path(__file__).resolve().parents[1]


def main(argv: list[str] | None = None) -> int:
    """Run the fuzz and print its figures."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument('--states', type=int, default=20_000, help='states per wheel')
    parser.add_argument('--seed', type=int, default=23, help='seed of the generator')
    parser.add_argument('--executor', choices=('events', 'single'), default='events',
                        help="the node's executor")
    parser.add_argument('--swap-every', type=int, default=50,
                        help='states between two tire_file swaps (0: none)')
    args = parser.parse_args(argv)
    if args.states < 1 or args.swap_every < 0:
        parser.error('--states must be >= 1 and --swap-every >= 0')
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(1, 101)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    sys.path.insert(0, str(ROOT / 'test'))
    from fixtures.state_fuzz import run
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.signals import SignalHandlerOptions
    os.environ.setdefault('PYTEST_TMP', tempfile.mkdtemp(prefix='state_fuzz_'))
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    stopping = threading.Event()   # a signal ends the run between two states
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, frame: stopping.set())
    node = rclpy.create_node('state_fuzz')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    start = time.monotonic()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            f = run((node, executor), Path(tmp), args.states, args.seed,
                    executor=args.executor, swap_every=args.swap_every,
                    log=lambda line: print('  ' + line, flush=True), stop=stopping.is_set)
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    if stopping.is_set():
        print(f'state_fuzz: interrupted after {f.states} states (the node was stopped)',
              file=sys.stderr)
        return 130
    wall = time.monotonic() - start
    print(f'state fuzz of tire_force_node ({args.executor} executor), seed {args.seed}, '
          f"ROS_DOMAIN_ID {os.environ['ROS_DOMAIN_ID']}, {wall:.0f} s")
    for label, value in (
            ('states sent (all wheels)', f.states), ('of them glitches', f.glitches),
            ('tire_file swaps', f.swaps), ('swaps accepted', f.swaps_accepted),
            ('swaps rejected', f.swaps_rejected), ('requests unanswered', f.unanswered),
            ('rejections without a reason', f.empty_reasons), ('node deaths', f.deaths),
            ('wrenches received', f.wrenches), ('non-finite wrenches', f.non_finite),
            ('diagnostics messages', f.diagnostics),
            ('largest diagnostics message [bytes]', f.largest_diagnostics),
            ('still serving at the end', f.served_at_end),
            ('node RSS before [MiB]', f'{f.rss_before_kib / 1024:.1f}'),
            ('node RSS after [MiB]', f'{f.rss_after_kib / 1024:.1f}')):
        print(f'  {label}: {value}')
    for problem in f.problems[:20]:
        print(f'  problem: {problem}')
    return 1 if f.problems else 0


if __name__ == '__main__':
    sys.exit(main())
