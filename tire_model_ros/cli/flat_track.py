"""``tire-model flat-track``: synthetic flat-track measurements of a tire, as a CSV."""

from __future__ import annotations

import argparse
import math
import sys

from .common import check_outputs, OutputError, tire_argument, TIRE_HELP
from ..core import conventions
from ..core.errors import ParameterError

DESCRIPTION = ('Run a tire through a flat-track test program (slip-angle, camber and '
               'slip-ratio sweeps at several loads, and combined-slip sweeps) and write the '
               'measurements, with noise, as the CSV that "tire-model fit" reads.')


def add_arguments(fl: argparse.ArgumentParser) -> None:
    """Add the options of ``flat-track``."""
    fl.add_argument('tire', help=f'tire: {TIRE_HELP}')
    fl.add_argument('-o', '--output', required=True, help='CSV file to write')
    fl.add_argument('--noise', type=float, default=0.005,
                    help="noise std as a fraction of each channel's peak at its load, "
                    '0 to 0.5 [-]')
    fl.add_argument('--levels', type=int, default=5, help='load levels of the program, >= 1')
    fl.add_argument('--seed', type=int, default=0, help='seed of the noise generator')
    fl.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the CSV: sae or iso')
    fl.add_argument('--force', action='store_true', help='overwrite an existing CSV')


def main(args: argparse.Namespace) -> int:
    """Run ``flat-track``; returns the exit status."""
    from ..fitting.flat_track import default_program, synthesize
    from ..fitting.measurements import write_csv
    problems = []
    if not (math.isfinite(args.noise) and 0.0 <= args.noise <= 0.5):
        problems.append(f'--noise {args.noise:g}: must be between 0 and 0.5')
    if not 1 <= args.levels <= 100:
        problems.append(f'--levels {args.levels}: must be between 1 and 100')
    for problem in problems:
        print(f'tire-model flat-track: {problem}', file=sys.stderr)
    if problems:
        return 2
    try:
        check_outputs({'-o': args.output}, {}, args.force)
        params = tire_argument(args.tire)
        data = synthesize(params, default_program(params, args.levels), noise=args.noise,
                          seed=args.seed)
        write_csv(data, args.output, args.convention)
    except BrokenPipeError:   # stdout closed by its reader: the entry point ends quietly
        raise
    except (ParameterError, OSError, OutputError) as exc:
        print(f'tire-model flat-track: {exc}', file=sys.stderr)
        return 2
    print(f'{args.output}: {len(data)} rows of {params.name} ({args.convention} axes)')
    return 0
