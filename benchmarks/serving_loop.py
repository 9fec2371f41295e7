#!/usr/bin/env python3
"""
The per-message cost of serving, in a warm loop: the core's scalar call and one wheel.

Usage: ``python benchmarks/serving_loop.py [--number 50000] [--tire PRESET_OR_FILE]``
prints the best of nine timings of ``evaluate`` on floats (the Goodyear preset, one
combined-slip point) and of ``WheelService.on_kinematics`` on one wheel of the node's
default service (the load taken once), in microseconds per call, and the wrench the
service gave, so that two trees can be compared output for output. Then
``WheelService.on_state`` on one wheel of an ``input: state`` service (the node's default
tire, whose preset has transient slip; ``--tire``: a preset or a tire file), stamps 1 ms
apart: once with the node benchmark's constant state (``node_throughput.py``'s: the load
repeats, so the per-load caches of the transient stage hit), once with the wheel centre
moving 0.1 um a state, up to 0.1 mm (a new load every state: every cache misses).
``--loop N [--moving]`` only runs N states through what the node does per state (read the
Odometry bytes, ``state_frame_id``, ``on_state``, write the WrenchStamped bytes) after 200
to warm up, and prints nothing: run under ``valgrind --tool=callgrind
--trace-children=yes`` with N = 0 and N = 1000, the difference of the instructions over
1000 is the instructions per state, a count the load of a shared machine does not move.
It runs in this tree or in the tree before the serving layer had its folder (commit
369b63d, where ``build_service`` lived in
``node_config``): the before-and-after figures of docs/benchmarks.md.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
import itertools
from pathlib import Path
import timeit
from typing import Any

from tire_model_ros import evaluate, load_preset

try:
    from tire_model_ros.serving.assembly import build_service
except ImportError:  # the tree before issue 12
    from tire_model_ros.node_config import build_service

#: the node benchmark's wheel state (node_throughput.py): 20 m/s, spinning, loaded
STATE = ((0.0, 0.0, 0.3208), (0.0, 0.0, 0.0, 1.0), (20.0, -0.5, 0.0), (0.0, 60.0, 0.0))


def main() -> None:
    """Time both loops and print microseconds per call."""
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--number', type=int, default=50000, help='calls per timing')
    ap.add_argument('--tire', default='',
                    help="the state service's tire: a preset or a tire file (default: the "
                    "node's)")
    ap.add_argument('--loop', type=int, default=None, metavar='N',
                    help='only run N states of the node path (for an instruction count)')
    ap.add_argument('--moving', action='store_true',
                    help='with --loop: the moving wheel (a new load each state)')
    args = ap.parse_args()
    if args.loop is not None:
        node_path(args.tire, args.moving)(200)
        node_path(args.tire, args.moving)(args.loop)
        return
    n = args.number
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
    cases.update(_state_cases(args.tire))
    for name, fn in cases.items():
        best = min(timeit.repeat(fn, number=n, repeat=9)) / n
        print(f'{name:40s} {best * 1e6:6.2f} us')


def _state_service(tire: str) -> Any:
    """Return an input: state service with ``tire`` (a preset, a file, '' the node's)."""
    spec = {} if not tire else ({'tire_file': tire} if Path(tire).exists() else
                                {'tire_preset': tire})
    return build_service({'input': 'state', **spec})


def node_path(tire: str, moving: bool) -> Callable[[int], None]:
    """Return ``run(n)``: n states, bytes in to bytes out, as the node's state callback."""
    from tire_model_ros.io import cdr
    service = _state_service(tire)
    wheel = next(iter(service.channels.values()))
    (px, py, pz), q, v, w = STATE
    write_state = cdr.OdometryWriter('world', 'wheel_link')
    raws = [write_state(5, 6, (px, py, pz + (1e-7 * k if moving else 0.0)), q, v, w)
            for k in range(1000)]
    writer = cdr.WrenchStampedWriter('wheel_link')

    def run(n: int) -> None:
        stamp = 1_000_000
        for k in range(n):
            m = cdr.read_odometry(raws[k % 1000])
            stamp += 1_000_000
            service.state_frame_id(wheel, m.frame_id, m.child_frame_id, stamp)
            _, wrench = service.on_state(wheel, stamp, m.position, m.orientation, m.linear,
                                         m.angular)
            writer(m.sec, m.nanosec, *wrench)

    return run


def _state_cases(tire: str) -> dict:
    """Return the on_state cases (none in a tree without input: state)."""
    try:
        service = _state_service(tire)
    except Exception:  # noqa: BLE001 - the tree before input: state
        return {}
    wheel = next(iter(service.channels.values()))
    (px, py, pz), q, v, w = STATE
    moving = [((px, py, pz + 1e-7 * k), q, v, w) for k in range(1000)]
    clock = itertools.count(1_000_000, 1_000_000)      # 1 ms apart [ns]
    print(f'served state: {service.on_state(wheel, next(clock), *STATE)}')

    def same() -> object:
        return service.on_state(wheel, next(clock), *STATE)

    states = itertools.cycle(moving)

    def varying() -> object:
        return service.on_state(wheel, next(clock), *next(states))

    return {'WheelService.on_state, the same state': same,
            'WheelService.on_state, a new load each': varying}


if __name__ == '__main__':
    main()
