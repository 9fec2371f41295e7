"""``tire-model convert``: Salaani's physical parameters of a .tir (or any) tire."""

from __future__ import annotations

import argparse
from pathlib import Path
import sys

from .common import (
    add_fit_options,
    check_outputs,
    OutputError,
    tire_argument,
    write_parameter_file,
)
from ..core.errors import ParameterError

DESCRIPTION = ("Identify the parameters of Salaani's physical model from another tire's "
               'pure-slip sweeps (a Magic Formula .tir file, or any tire file or preset): '
               'the flat-track program of tire-model flat-track, run on the tire without '
               'noise over its load range, fitted as tire-model fit fits measurements. The '
               "combined-slip sweeps are held out: the report gives the Salaani tire's "
               'error on them per channel (RMS and max, % of peak). The parameter file is '
               'validated as the node loads it and written only if the fit succeeds; an '
               'existing file is replaced only with --force, and never the input.')


def add_arguments(cv: argparse.ArgumentParser) -> None:
    """Add the options of ``convert``."""
    cv.add_argument('tire', help='the tire to convert: a .tir file, a parameter file or a '
                    'preset name')
    cv.add_argument('-o', '--output', required=True,
                    help='Salaani parameter file to write (YAML)')
    cv.add_argument('--report', metavar='FILE', help='also write the conversion report '
                    '(Markdown)')
    cv.add_argument('--name', help='tire name in the file (default: the output file stem)')
    cv.add_argument('--levels', type=int, default=5,
                    help='load levels of the sweeps over the load range (at least 3)')
    add_fit_options(cv)
    cv.add_argument('--force', action='store_true',
                    help='replace existing output files (never the input)')


def main(args: argparse.Namespace) -> int:
    """Run ``convert``; returns the exit status."""
    import numpy as np

    from ..fitting.conversion import conversion_markdown, convert
    from ..fitting.measurements import DataError
    from ..fitting.report import channel_errors
    if not 3 <= args.levels <= 50:
        print(f'tire-model convert: --levels {args.levels}: must be 3 to 50 (the load laws '
              'need 3 levels)', file=sys.stderr)
        return 2
    try:
        if Path(args.output).suffix.lower() == '.tir':
            raise OutputError(f'-o {args.output}: a .tir name would be read as a Magic '
                              'Formula file; the output is YAML (.yaml)')
        source_file = args.tire if Path(args.tire).is_file() else None
        check_outputs({'-o': args.output, '--report': args.report}, {'tire': source_file},
                      args.force)
        source = tire_argument(args.tire)
        name = args.name or Path(args.output).stem
        result = convert(source, args.form, args.refine, name, args.levels)
        report = conversion_markdown(result, source, args.tire, args.output)
        write_parameter_file(result.params, args.output, args.report, report)
    except BrokenPipeError:   # stdout closed by its reader: the entry point ends quietly
        raise
    except (DataError, ParameterError, OSError, OutputError) as exc:
        print(f'tire-model convert: {exc}', file=sys.stderr)
        return 2
    except (np.linalg.LinAlgError, FloatingPointError, ValueError) as exc:
        print(f'tire-model convert: {args.tire}: its sweeps cannot be fitted ({exc})',
              file=sys.stderr)
        return 2
    print(f'{args.output}: {result.params.name}, Salaani parameters of {source.name} '
          f'({source.model_name}), {result.form} form')
    for title, rows in (('pure slip (fitted)', result.pure),
                        ('combined slip (predicted)', result.held_out)):
        parts = [f'{s.channel} RMS {s.rms_fraction:.2%} max {s.max_fraction:.2%}'
                 for s in channel_errors(result.params, rows) if s.excited]
        print(f'  {title}: ' + ', '.join(parts) + ' of peak')
    for line in result.params.warnings:
        print(f'  warning: {line}')
    if args.report:
        print(f'  report: {args.report}')
    return 0
