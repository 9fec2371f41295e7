#!/usr/bin/env python3
"""
Fuzz tire_force_node's parameter interface over DDS, for a long run by hand (issue 14).

Usage: ``python benchmarks/parameter_fuzz.py [--requests N] [--seed S] [--executor K]``

Starts a tire_force_node (two wheels, reliable input) and sends it ``N`` seeded random
parameter requests: names valid, misspelt, empty or unicode, every ParameterType byte and
bytes that are none, every number parameter at the edges of its range and beyond, +-inf,
NaN, 1e+-300, integers, strings and arrays, in single and atomic sets, while every wheel
keeps getting loads and kinematics. A node that dies is counted and started again. Prints
the requests tried, accepted and rejected (one per parameter of a single set, one per
atomic set), unanswered requests and rejections without a reason, node deaths, the
wrenches received and how many held a non-finite number, and the node's RSS before and
after. The generator is the CI test's (``test/fixtures/param_fuzz.py``,
``test/ros/test_parameter_fuzz.py`` runs 500 on the events and 250 on the single
executor); run from the source checkout.
Exit status 0 if nothing was found, 1 otherwise.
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
    parser.add_argument('--requests', type=int, default=20_000, help='requests to send')
    parser.add_argument('--seed', type=int, default=14, help='seed of the generator')
    parser.add_argument('--executor', choices=('events', 'single'), default='events',
                        help="the node's executor")
    args = parser.parse_args(argv)
    if args.requests < 1:
        parser.error('--requests must be >= 1')
    os.environ.setdefault('ROS_DOMAIN_ID', str(random.Random(os.getpid()).randint(1, 101)))
    os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
    sys.path.insert(0, str(ROOT / 'test'))
    from fixtures.param_fuzz import run
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    os.environ.setdefault('PYTEST_TMP', tempfile.mkdtemp(prefix='parameter_fuzz_'))
    from rclpy.signals import SignalHandlerOptions
    rclpy.init(signal_handler_options=SignalHandlerOptions.NO)
    # SIGINT and SIGTERM end the run between two requests: a KeyboardInterrupt raised in
    # rclpy's callbacks is caught by its tasks, and SIGTERM's default would orphan the node
    stopping = threading.Event()
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, frame: stopping.set())
    node = rclpy.create_node('parameter_fuzz')
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    start = time.monotonic()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            figures = run((node, executor), Path(tmp), args.requests, args.seed, restart=True,
                          log=lambda line: print('  ' + line, flush=True),
                          executor=args.executor, stop=stopping.is_set)
    except KeyboardInterrupt:   # a signal before the handlers above, or during start-up
        stopping.set()
        figures = None
    finally:
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown()
    if stopping.is_set():
        done = f' after {figures.requests} requests' if figures else ''
        print(f'parameter_fuzz: interrupted{done} (the node was stopped)', file=sys.stderr)
        return 130
    wall = time.monotonic() - start
    print(f'parameter fuzz of tire_force_node ({args.executor} executor), seed {args.seed}, '
          f"ROS_DOMAIN_ID {os.environ['ROS_DOMAIN_ID']}, {wall:.0f} s")
    for label, value in (
            ('requests tried', figures.requests),
            ('results accepted', figures.accepted),
            ('results rejected', figures.rejected),
            ('requests unanswered', figures.unanswered),
            ('rejections without a reason', figures.empty_reasons),
            ('requests sent again (answer lost or late)', figures.retries),
            ('slowest answer [s]', f'{figures.slowest_s:.3f} ({figures.slowest_request})'),
            ('node deaths', figures.deaths),
            ('wrenches received', figures.wrenches),
            ('non-finite wrenches', figures.non_finite),
            ('node RSS before [MiB]', f'{figures.rss_before_kib / 1024:.1f}'),
            ('node RSS after [MiB]', f'{figures.rss_after_kib / 1024:.1f}')):
        print(f'  {label}: {value}')
    for problem in figures.problems[:20]:
        print(f'  problem: {problem}')
    return 1 if figures.problems else 0


if __name__ == '__main__':
    sys.exit(main())
