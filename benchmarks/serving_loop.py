#!/usr/bin/env python3
"""
The per-message cost of serving, in a warm loop: the core's scalar call and one wheel.

Usage: ``python benchmarks/serving_loop.py [--number 50000]`` prints the best of nine
timings of ``evaluate`` on floats (the Goodyear preset, one combined-slip point) and of
``WheelService.on_kinematics`` on one wheel of the node's default service (the load
taken once), in microseconds per call, and the wrench the service gave, so that two trees
can be compared output for output. It runs in this tree or in the tree before the
serving layer had its folder (commit 369b63d, where ``build_service`` lived in
``node_config``): the before-and-after figures of docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
import timeit

from tire_model_ros import evaluate, load_preset

try:
    from tire_model_ros.serving.assembly import build_service
except ImportError:  # the tree before issue 12
    from tire_model_ros.node_config import build_service


def main() -> None:
    """Time both loops and print microseconds per call."""
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--number', type=int, default=50000, help='calls per timing')
    n = ap.parse_args().number
    tire = load_preset('goodyear_p225_60r16')
    service = build_service({})
    wheel = next(iter(service.channels.values()))
    service.on_load(wheel, 1, 4000.0)
    outcome, wrench = service.on_kinematics(wheel, 2, 0.05, 0.03, 0.01)
    print(f'served: {outcome}, wrench {wrench}')
    cases = {
        'evaluate, one point (floats)': lambda: evaluate(tire, 0.05, 0.03, 0.01, 4000.0),
        'WheelService.on_kinematics':
            lambda: service.on_kinematics(wheel, 2, 0.05, 0.03, 0.01),
    }
    for name, fn in cases.items():
        best = min(timeit.repeat(fn, number=n, repeat=9)) / n
        print(f'{name:32s} {best * 1e6:6.2f} us')


if __name__ == '__main__':
    main()
