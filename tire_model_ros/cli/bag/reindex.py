"""``tire-model bag reindex``: make a bag whose recorder died readable again."""

from __future__ import annotations

import argparse


def add_arguments(rx: argparse.ArgumentParser) -> None:
    """Add the options of ``bag reindex``."""
    rx.add_argument('bag', help='the rosbag2 folder (one .mcap file) to recover')


def main(args: argparse.Namespace) -> int:
    """Run ``bag reindex``: rewrite the bag from its readable records, with metadata.yaml."""
    from ...io.bag_reindex import reindex
    n = reindex(args.bag)
    print(f'{args.bag}: {n} messages recovered')
    return 0
