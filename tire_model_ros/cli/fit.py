"""``tire-model fit``: pure-slip measurements in, a validated parameter file out."""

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
from ..core import conventions
from ..core.errors import ParameterError

DESCRIPTION = ('Fit the model to a CSV of force-and-moment measurements (header '
               'fz,kappa,alpha,gamma,fx,fy[,mz,mx]; N, -, rad, rad, N, N, N m, N m). Rows '
               'with both kappa and alpha non-zero are held out for validation. The '
               'parameter file is validated as the node loads it and written only if the '
               'fit succeeds; an existing file is replaced only with --force, and never an '
               'input.')


def add_arguments(ft: argparse.ArgumentParser) -> None:
    """Add the options of ``fit``."""
    ft.add_argument('data', help='measurement CSV')
    ft.add_argument('-o', '--output', required=True, help='parameter file to write (YAML)')
    ft.add_argument('--report', metavar='FILE', help='also write the fit report (Markdown)')
    ft.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the CSV: sae or iso')
    ft.add_argument('--name', help='tire name in the file (default: the output file stem)')
    add_fit_options(ft)
    ft.add_argument('--drop-bad-rows', action='store_true',
                    help='drop rows with non-finite values or fz <= 0 instead of failing')
    ft.add_argument('--base', metavar='TIRE',
                    help='parameter file or preset that supplies what the data cannot '
                    'determine: the longitudinal parameters without slip-ratio sweeps, '
                    'camber without inclined sweeps, moments without their columns')
    ft.add_argument('--force', action='store_true',
                    help='replace existing output files (never an input)')


def main(args: argparse.Namespace) -> int:
    """Run ``fit``; returns the exit status."""
    import numpy as np

    from ..fitting.fit import fit
    from ..fitting.measurements import DataError, read_csv
    from ..fitting.report import channel_errors, markdown
    try:
        check_outputs({'-o': args.output, '--report': args.report},
                      {'data': args.data, '--base': args.base}, args.force)
        data = read_csv(args.data, args.convention, args.drop_bad_rows)
        name = args.name or Path(args.output).stem
        base = tire_argument(args.base) if args.base else None
        result = fit(data, args.form, args.refine, name, base)
        report = markdown(result, args.data, args.output, args.convention)
        write_parameter_file(result.params, args.output, args.report, report)
    except BrokenPipeError:   # stdout closed by its reader: the entry point ends quietly
        raise
    except (DataError, ParameterError, OSError, OutputError) as exc:
        print(f'tire-model fit: {exc}', file=sys.stderr)
        return 2
    except (np.linalg.LinAlgError, FloatingPointError, ValueError) as exc:
        print(f'tire-model fit: {args.data}: the data cannot be fitted ({exc}); check the '
              'units and that the sweeps reach saturation', file=sys.stderr)
        return 2
    print(f'{args.output}: {result.params.name}, {result.form} form, '
          f'{len(result.pure)} pure-slip rows fitted, {len(result.held_out)} held out')
    for title, rows in (('pure slip', result.pure), ('combined (held out)', result.held_out)):
        stats = channel_errors(result.params, rows)
        parts = [f'{s.channel} RMS {s.rms_fraction:.2%} max {s.max_fraction:.2%}'
                 for s in stats if s.excited]
        if parts:
            print(f'  {title}: ' + ', '.join(parts) + ' of peak')
        quiet = [s.channel for s in stats if not s.excited]
        if quiet:
            print(f'  {title}: {", ".join(quiet)} not excited by these rows (no error given)')
    for note in result.notes:
        if 'base tire' in note or 'set to 0' in note or 'held at 0' in note:
            print(f'  note: {note}')
    for line in result.params.warnings:
        print(f'  warning: {line}')
    if args.report:
        print(f'  report: {args.report}')
    return 0
