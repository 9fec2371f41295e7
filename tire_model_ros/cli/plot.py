"""``tire-model plot`` (PNG figures) and ``tire-model curves`` (their data as CSV)."""

from __future__ import annotations

import argparse
from pathlib import Path
import sys

import numpy as np

from .common import check_outputs, OutputError, parse_range, range_help, tire_argument, TIRE_HELP
from ..core import conventions
from ..core.errors import ParameterError

DESCRIPTIONS = {
    'plot': ('Draw the characteristic curves of a tire as PNG figures, the counterparts of '
             "the paper's Figs 14-39: forces and moments against slip at several loads, "
             'combined slip, the friction ellipse and the load laws. The directory is '
             'created if needed; figures of the same names in it are replaced.'),
    'curves': ('Write the data of the plot figures as CSV: every plotted point with the model '
               'inputs it was evaluated at.'),
}


def add_arguments(pl: argparse.ArgumentParser, command: str) -> None:
    """Add the options of ``plot`` or ``curves`` (``command``)."""
    pl.add_argument('tire', help=f'tire: {TIRE_HELP}')
    pl.add_argument('-o', '--output', required=True,
                    help='directory for the PNGs' if command == 'plot' else 'CSV file to write')
    pl.add_argument('--fz', type=parse_range, default=None,
                    help=f"loads of the pure-slip curves [N], > 0: {range_help('2000,4000,6000')} "
                    '(default: '
                    "four across the tire's load range)")
    pl.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the figures (and of --data): sae or iso')
    if command == 'plot':
        pl.add_argument('--data', metavar='CSV',
                        help='measurement CSV to overlay (in --convention)')
        pl.add_argument('--compare', metavar='TIRE',
                        help=f'second tire to overlay, dashed: {TIRE_HELP}')
    else:
        pl.add_argument('--force', action='store_true', help='overwrite an existing CSV')


def main(args: argparse.Namespace) -> int:
    """Run ``plot`` or ``curves``; returns the exit status."""
    from ..fitting.measurements import DataError, read_csv
    if args.fz is not None and not np.all(args.fz > 0):
        print(f'tire-model {args.command}: --fz {", ".join(f"{v:g}" for v in args.fz)}: '
              'loads must be > 0 N', file=sys.stderr)
        return 2
    try:
        params = tire_argument(args.tire)
        loads = list(args.fz) if args.fz is not None else None
        if args.command == 'curves':
            from ..plots.curves import curves, write_csv
            check_outputs({'-o': args.output}, {}, args.force)
            write_csv(curves(params, loads, args.convention), args.output, args.convention)
            print(f'{args.output}: curves of {params.name}')
            return 0
        if Path(args.output).exists() and not Path(args.output).is_dir():
            raise OutputError(f'-o {args.output}: is a file; plot writes a directory')
        from ..plots.figures import render, save
        data = read_csv(args.data, args.convention) if args.data else None
        other = tire_argument(args.compare) if args.compare else None
        paths = save(render(params, args.convention, data, other, loads), args.output)
    except BrokenPipeError:   # stdout closed by its reader: the entry point ends quietly
        raise
    except (DataError, ParameterError, OSError, ImportError, OutputError) as exc:
        print(f'tire-model {args.command}: {exc}', file=sys.stderr)
        return 2
    print(f'{args.output}: {len(paths)} figures ({", ".join(p.name for p in paths)})')
    return 0
