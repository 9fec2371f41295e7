"""
The ``tire-model`` command line: evaluate, fit, convert and plot a tire; bag tools.

Examples::

    tire-model eval --tire config/tires/goodyear_p225_60r16.yaml --fz 4000 --alpha-deg 0:12:1
    tire-model fit flat_track.csv -o my_tire.yaml --report fit.md
    tire-model plot my_tire.yaml -o plots/ --data flat_track.csv
    tire-model convert tyre.tir -o tyre.yaml --report conversion.md

A range is ``start:stop:step`` (stop included) or a comma list; every combination of the
given sweeps is printed. ``--convention iso`` reads slips and prints forces in ISO 8855 /
REP 103 axes instead of the paper's SAE axes. Each verb is a module of this package with
``add_arguments(parser)`` and ``main(args) -> int``. Exit status: 0 done, 1 ``bag
compare`` found differences, 2 bad input (one line on stderr says why), 130 interrupted
(SIGINT or SIGTERM) before the verb was done.
"""

from __future__ import annotations

import argparse
from collections.abc import Callable, Sequence
from functools import partial
import signal
import sys

from . import bag, convert, fit, flat_track, plot
from . import eval as eval_verb
from .common import HelpFormatter, join_negative_values, OutputError

#: The options whose values may start with a minus (ranges of slips, loads).
RANGE_OPTIONS = ('--fz', '--kappa', '--alpha-deg', '--gamma-deg')


#: Every verb, in the order ``--help`` lists them: (add its arguments to a parser, run it,
#: its one-line help, its description; None: the help).
VERBS: dict[str, tuple[Callable[[argparse.ArgumentParser], None],
                       Callable[[argparse.Namespace], int], str, str | None]] = {
    'eval': (eval_verb.add_arguments, eval_verb.main,
             'print forces and moments over slip sweeps', eval_verb.DESCRIPTION),
    'bag': (bag.add_arguments, bag.main,
            'bag tools: replay, play, record, compare, scenario', None),
    'fit': (fit.add_arguments, fit.main,
            'identify a parameter file from pure-slip measurements', fit.DESCRIPTION),
    'flat-track': (flat_track.add_arguments, flat_track.main,
                   'synthetic flat-track measurements of a tire', flat_track.DESCRIPTION),
    'convert': (convert.add_arguments, convert.main,
                "Salaani's parameters of a .tir (or any) tire", convert.DESCRIPTION),
    'plot': (partial(plot.add_arguments, command='plot'), plot.main,
             "PNG figures of a tire (the paper's Figs 14-39)", plot.DESCRIPTIONS['plot']),
    'curves': (partial(plot.add_arguments, command='curves'), plot.main,
               'the data of the plot figures as CSV', plot.DESCRIPTIONS['curves']),
}


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of ``tire-model``: one subparser a verb of :data:`VERBS`."""
    parser = argparse.ArgumentParser(prog='tire-model', description=__doc__.split('\n')[1],
                                     formatter_class=HelpFormatter)
    sub = parser.add_subparsers(dest='command', required=True, metavar='COMMAND')
    for name, (add_arguments, _, text, description) in VERBS.items():
        add_arguments(sub.add_parser(name, help=text, description=description or text,
                                     formatter_class=HelpFormatter))
    return parser


def _interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``tire-model``; returns the exit status."""
    args = build_parser().parse_args(join_negative_values(
        sys.argv[1:] if argv is None else argv, RANGE_OPTIONS))
    if threading_main():
        signal.signal(signal.SIGTERM, _interrupt)  # SIGTERM ends a verb as Ctrl-C does
        signal.signal(signal.SIGINT, _interrupt)
    try:
        return VERBS[args.command][1](args)
    except OutputError as exc:
        print(f'tire-model {args.command}: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f'tire-model {args.command}: interrupted', file=sys.stderr)
        return 130


def threading_main() -> bool:
    """Tell whether this is the main thread (only it may install signal handlers)."""
    import threading
    return threading.current_thread() is threading.main_thread()


if __name__ == '__main__':
    sys.exit(main())
