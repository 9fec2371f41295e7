"""``tire-model eval``: forces and moments over slip sweeps, as a table, CSV or JSON."""

from __future__ import annotations

import argparse
import csv
import io
import json
import sys

import numpy as np

from .common import parse_range, range_help, tire_argument
from ..core import conventions
from ..core.errors import ParameterError
from ..core.evaluation import evaluate
from ..core.model import DESCRIBED_ABOVE, SEE_DESCRIBE
from ..core.parameters import TireParameters
from ..core.presets import DEFAULT_PRESET, load_preset
from ..transient.relaxation import carcass_source

DESCRIPTION = ('Print the forces and moments of a tire at every combination of the given '
               'loads, slip ratios, slip angles and inclinations. Inputs outside the '
               "model's domain are clipped by its rule (a slip ratio above 1 is the locked "
               'wheel) and marked clamped; loads above the load range the parameters were '
               'identified over are marked above_load_range.')
COLUMNS = ('fz', 'kappa', 'alpha_deg', 'gamma_deg', 'Fx', 'Fy', 'Fz', 'Mx', 'My', 'Mz')
#: model quantities printed after the wrench when the model's result has them
EXTRAS = ('sliding_fraction',)
FLAGS = ('clamped', 'above_load_range')
#: Most rows one call prints (the sweeps' product).
MAX_ROWS = 1_000_000
#: The range options (their values may start with a minus).
RANGES = ('--fz', '--kappa', '--alpha-deg', '--gamma-deg')


def add_arguments(ev: argparse.ArgumentParser) -> None:
    """Add the options of ``eval``."""
    tire = ev.add_mutually_exclusive_group()
    tire.add_argument('--tire', metavar='FILE',
                      help='tire file: a parameter file (YAML) or a Magic Formula .tir file')
    tire.add_argument('--preset', default=None,
                      help=f'shipped preset name, instead of --tire (no tire given: '
                      f'{DEFAULT_PRESET})')
    ev.add_argument('--fz', type=parse_range, default='4000',
                    help=f"normal load(s) [N]: {range_help('2000:8000:2000')}")
    ev.add_argument('--kappa', type=parse_range, default='0',
                    help='longitudinal slip(s) [-], in --convention: '
                    f"{range_help('-0.2:0.2:0.05')}")
    ev.add_argument('--alpha-deg', type=parse_range, default='0',
                    help=f"slip angle(s) [deg], in --convention: {range_help('-12:12:1')}")
    ev.add_argument('--gamma-deg', type=parse_range, default='0',
                    help=f'inclination(s) [deg], top leaning right positive: '
                    f"{range_help('-4,0,4')}")
    ev.add_argument('--road-friction-scale', type=float, default=1.0,
                    help='road friction / test-surface friction [-]')
    ev.add_argument('--speed', type=float, default=None,
                    help='forward speed of the wheel centre [m/s], negative in reverse '
                    "(default: the tire's reference)")
    ev.add_argument('--pressure', type=float, default=None,
                    help="inflation pressure [Pa] (default: the tire's reference)")
    ev.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the slips read and the forces printed: sae (SAE J670, '
                    'the paper) or iso (ISO 8855, REP 103)')
    ev.add_argument('--format', choices=('table', 'csv', 'json'), default='table',
                    help='output format')
    ev.add_argument('--describe', action='store_true',
                    help='describe the tire instead: its model, source, load range, what the '
                    "model reports about it (a .tir file's version, evaluation mode and "
                    'defaulted coefficients) and its warnings')


def _table(params: TireParameters, args: argparse.Namespace) -> list[dict[str, object]]:
    fz, kappa, alpha_deg, gamma_deg = np.meshgrid(args.fz, args.kappa, args.alpha_deg,
                                                  args.gamma_deg, indexing='ij')
    fz, kappa, alpha_deg, gamma_deg = (a.ravel() for a in (fz, kappa, alpha_deg, gamma_deg))
    k, a, g = conventions.slips_to_sae(args.convention, kappa, np.radians(alpha_deg),
                                       np.radians(gamma_deg))
    out = evaluate(params, k, a, g, fz, road_friction_scale=args.road_friction_scale,
                   pressure=args.pressure, speed=args.speed)
    force, torque = conventions.wrench_from_sae(args.convention, out.fx, out.fy, out.fz,
                                                out.mx, out.my, out.mz)
    extras = [name for name in EXTRAS if name in out._fields]
    names = COLUMNS + tuple(extras)
    columns = (fz, kappa, alpha_deg, gamma_deg, *force, *torque,
               *(getattr(out, name) for name in extras))
    flags = [np.broadcast_to(getattr(out, f), fz.shape) for f in FLAGS]
    # + 0.0 turns the -0.0 of the sign conventions into 0.0
    return [{**dict(zip(names, (float(c[i]) + 0.0 for c in columns))),
             **{f: bool(v[i]) for f, v in zip(FLAGS, flags)}} for i in range(fz.size)]


def _format(rows: list[dict[str, object]], fmt: str) -> str:
    if fmt == 'json':
        return json.dumps(rows, indent=1)
    names = list(rows[0]) if rows else [*COLUMNS, *FLAGS]
    if fmt == 'csv':
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=names, lineterminator='\n')
        writer.writeheader()
        writer.writerows({k: (str(v).lower() if isinstance(v, bool) else f'{v:.10g}')
                          for k, v in r.items()} for r in rows)
        return buf.getvalue()
    values = [n for n in names if n not in FLAGS]
    widths = [max(11, len(c)) + 1 for c in values]
    head = ''.join(f'{c:>{w}}' for c, w in zip(values, widths)) + '  flags'
    lines = [head]
    for r in rows:
        marks = ', '.join(f for f in FLAGS if r[f]) or '-'
        lines.append(''.join(f'{r[c]:{w}.4g}' for c, w in zip(values, widths)) + f'  {marks}')
    if any(r['clamped'] for r in rows):
        lines.append("clamped: an input was outside the model's domain and was clipped "
                     '(the row shows the input as given)')
    if any(r['above_load_range'] for r in rows):
        lines.append('above_load_range: the load is above the range the parameters were '
                     'identified over; the load laws are held at its top')
    return '\n'.join(lines) + '\n'


def describe(params: TireParameters) -> str:
    """Return what ``--describe`` prints about a tire: one ``label: text`` line each."""
    lo, hi = params.load_range
    lines = [('tire', params.name), ('model', f'{params.model_name}: {params.model.title}'),
             ('source', str(params['source']) if 'source' in params.model.schema else ''),
             ('load range', f'{lo:g} to {hi:g} N'),
             ('parameters', f'{len(params.model.schema)} (tire.*)'), *params.describe()]
    if all(label != 'carcass' for label, _ in lines):   # the model has no carcass line
        lines.append(('carcass', carcass_source(params)))
    text = [f'{label}: {value}' for label, value in lines if value]
    text += [f'warning: {w.replace(SEE_DESCRIBE, DESCRIBED_ABOVE)}' for w in params.warnings
             ] or ['warnings: none']
    return '\n'.join(text) + '\n'


def main(args: argparse.Namespace) -> int:
    """Run ``eval``; returns the exit status."""
    if args.describe:
        try:
            params = (tire_argument(args.tire, warn=False) if args.tire
                      else load_preset(args.preset or DEFAULT_PRESET))
        except (ParameterError, FileNotFoundError) as exc:
            print(f'tire-model eval: {exc}', file=sys.stderr)
            return 2
        sys.stdout.write(describe(params))
        return 0
    count = args.fz.size * args.kappa.size * args.alpha_deg.size * args.gamma_deg.size
    if count > MAX_ROWS:
        print(f'tire-model eval: the sweeps give {count} rows; at most {MAX_ROWS} (split '
              'the sweeps into several calls)', file=sys.stderr)
        return 2
    try:
        params = (tire_argument(args.tire) if args.tire
                  else load_preset(args.preset or DEFAULT_PRESET))
        text = _format(_table(params, args), args.format)
    except (ParameterError, FileNotFoundError) as exc:
        print(f'tire-model eval: {exc}', file=sys.stderr)
        return 2
    sys.stdout.write(text)
    return 0
