"""
``python -m tire_model_ros.demo.road_files MANEUVER DIR``: write a demo maneuver's road.

The tire node's files of the road (:func:`.roads.write_road`: ``heights.npy``,
``friction.npy``, ``road.yaml``) go into DIR, and ``road.yaml``'s path is printed ('' for
a maneuver without a road): ``scripts/demo.sh`` hands it to the tire nodes and the car.
"""

from __future__ import annotations

import sys

from .mujoco_drivers import MANEUVERS
from .roads import write_road


def main(argv: list[str] | None = None) -> int:
    """Write a maneuver's road files into DIR; print road.yaml's path."""
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2 or args[0] in ('-h', '--help'):
        print('usage: python -m tire_model_ros.demo.road_files MANEUVER DIR\n\nWrite the road '
              "of a MuJoCo demo maneuver (the tire node's files and road.yaml) into DIR "
              "and print road.yaml's path; '' for a maneuver without a road.")
        return 0 if args and args[0] in ('-h', '--help') else 2
    if args[0] not in MANEUVERS:
        print(f'maneuver = {args[0]!r}: must be one of {sorted(MANEUVERS)}', file=sys.stderr)
        return 2
    road = MANEUVERS[args[0]]().road
    print(write_road(road, args[1]) if road is not None else '')
    return 0


if __name__ == '__main__':
    sys.exit(main())
