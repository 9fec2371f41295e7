#!/usr/bin/env python3
"""
Per-state cost of the road under a wheel: the map look-up, and the state path with it.

Usage: ``python benchmarks/road_lookup.py [--number 20000] [--repeat 5]`` times, best of
``repeat`` (on a shared machine, many short repeats find its quiet moments), in pure
Python: ``Road.height`` (one bilinear look-up), ``Road.contact_plane`` (the plane under a
wheel: the look-ups a state makes, point contact, with the foot of the centre in the
centre's cell and in the next one; then with a 0.2 m enveloping window),
``WheelStateAdapter.inputs`` on a 1000 x 1000 height field (a 10 % ramp with bumps) and,
as the reference in the same run, on the flat road without a map (the path every state
took before the map; it must not grow).
"""

from __future__ import annotations

import argparse
import math
import timeit

import numpy as np
from tire_model_ros import load_preset
from tire_model_ros.wheel.road import Road
from tire_model_ros.wheel.wheel_state import WheelStateAdapter

TIRE = load_preset('default')


def main() -> None:
    """Time each step and print microseconds per state."""
    ap = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    ap.add_argument('--number', type=int, default=20000, help='calls per timing')
    ap.add_argument('--repeat', type=int, default=5, help='timings, the best is printed')
    args = ap.parse_args()
    n, repeat = args.number, args.repeat
    x = np.arange(1000) * 0.05
    xx, yy = np.meshgrid(x, x)
    heights = 0.1 * xx + 0.02 * np.sin(xx * 3.0) * np.cos(yy * 2.0)
    road = Road(heights, (0.0, 0.0), 0.05)
    enveloping = Road(heights, (0.0, 0.0), 0.05, enveloping_length=0.2)
    flat = WheelStateAdapter(TIRE, side='right', wrench_frame='world')
    on_map = WheelStateAdapter(TIRE, side='right', wrench_frame='world', road=road)
    half = 0.5 * 0.3
    q = (0.02 * math.cos(half), 0.02 * math.sin(half), math.sin(half), math.cos(half))
    state = ((20.0, 13.0, 2.322), q, (19.8, 0.6, -0.02), (0.1, 59.0, 0.3))
    flat_state = ((20.0, 13.0, 0.322), *state[1:])
    centre = state[0]
    edge = (20.04, 13.0, 2.322)        # the foot of the centre lies in the next cell
    cases = {
        'Road.height (one bilinear look-up)': lambda: road.height(20.0, 13.0),
        'Road.contact_plane (map look-up a state)': lambda: road.contact_plane(centre),
        'the same, its foot in the next cell': lambda: road.contact_plane(edge),
        'Road.contact_plane, enveloping 0.2 m': lambda: enveloping.contact_plane(
            centre, (0.955, 0.296)),
        'adapter.inputs on the map': lambda: on_map.inputs(*state),
        'reference: adapter.inputs, flat road': lambda: flat.inputs(*flat_state),
    }
    for name, fn in cases.items():
        best = min(timeit.repeat(fn, number=n, repeat=repeat)) / n
        print(f'{name:42s} {best * 1e6:6.2f} us')


if __name__ == '__main__':
    main()
