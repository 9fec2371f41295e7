"""
``tire-model bag``: replay, play, record, reindex, compare and write scenario bags.

Each sub-verb is a module with ``add_arguments(parser)`` and ``main(args) -> int``.
"""

from __future__ import annotations

import argparse
import sys

from . import compare, play, record, reindex, replay, scenario
from ..common import HelpFormatter

#: sub-verb -> (module, help, aliases)
VERBS = {
    'replay': (replay, 'compute offline what the node would publish', ()),
    'play': (play, 'publish a bag at its recorded timing', ()),
    'record': (record, 'record live topics into a new bag', ()),
    'reindex': (reindex, 'recover a bag whose recorder died (metadata.yaml, summary)', ()),
    'compare': (compare, 'compare two bags message by message', ()),
    'scenario': (scenario, 'write a synthetic input bag for four wheels', ('maneuver',)),
}


def add_arguments(bag: argparse.ArgumentParser) -> None:
    """Add the bag sub-verbs."""
    cmds = bag.add_subparsers(dest='bag_command', required=True)
    for name, (module, text, aliases) in VERBS.items():
        module.add_arguments(cmds.add_parser(name, help=text, description=text,
                                             aliases=list(aliases),
                                             formatter_class=HelpFormatter))


def main(args: argparse.Namespace) -> int:
    """Run one bag sub-verb; BagError and bad values print one line and give status 2."""
    from ...core.errors import ParameterError
    from ...io.bags import BagError
    verb = next(n for n, (_, _, al) in VERBS.items() if args.bag_command in (n, *al))
    try:
        return VERBS[verb][0].main(args)
    except (BagError, ParameterError, ValueError, FileNotFoundError) as exc:
        print(f'tire-model bag {args.bag_command}: {exc}', file=sys.stderr)
        return 2
