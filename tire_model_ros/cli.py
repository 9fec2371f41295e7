"""The ``tire-model`` command line: evaluate, fit and plot a tire; bag tools.

Examples::

    tire-model eval --tire config/tires/goodyear_p225_60r16.yaml --fz 4000 --alpha-deg 0:12:1
    tire-model fit flat_track.csv -o my_tire.yaml --report fit.md
    tire-model plot my_tire.yaml -o plots/ --data flat_track.csv

A range is ``start:stop:step`` (stop included) or a comma list; every combination of the
given sweeps is printed. ``--convention iso`` reads slips and prints forces in ISO 8855 /
REP 103 axes instead of the paper's SAE axes.
"""

from __future__ import annotations

import argparse
from collections.abc import Sequence
import csv
import io
import json
import math
import os
from pathlib import Path
import sys

import numpy as np
import yaml

from . import conventions
from .parameters import ParameterError, TireParameters
from .presets import DEFAULT_PRESET, load_preset
from .salaani import evaluate

COLUMNS = ('fz', 'kappa', 'alpha_deg', 'gamma_deg', 'Fx', 'Fy', 'Fz', 'Mx', 'My', 'Mz',
           'sliding_fraction')


def parse_range(text: str) -> np.ndarray:
    """``'a:b:s'`` (b included) or ``'x,y,z'`` or ``'x'`` as a float array."""
    try:
        if ':' in text:
            parts = [float(p) for p in text.split(':')]
            if len(parts) != 3 or parts[2] <= 0 or not all(map(math.isfinite, parts)):
                raise ValueError
            start, stop, step = parts
            count = int(math.floor((stop - start) / step + 1e-9)) + 1
            if count < 1 or count > 100000:
                raise ValueError
            return start + step * np.arange(count)
        values = np.array([float(p) for p in text.split(',')])
        if not np.all(np.isfinite(values)):
            raise ValueError
        return values
    except ValueError:
        raise argparse.ArgumentTypeError(
            f'{text!r}: expected start:stop:step (step > 0) or a comma list of finite '
            'numbers') from None


def _table(params: TireParameters, args: argparse.Namespace) -> list[dict[str, float]]:
    fz, kappa, alpha_deg, gamma_deg = np.meshgrid(args.fz, args.kappa, args.alpha_deg,
                                                  args.gamma_deg, indexing='ij')
    fz, kappa, alpha_deg, gamma_deg = (a.ravel() for a in (fz, kappa, alpha_deg, gamma_deg))
    k, a, g = conventions.slips_to_sae(args.convention, kappa, np.radians(alpha_deg),
                                       np.radians(gamma_deg))
    out = evaluate(params, k, a, g, fz, road_friction_scale=args.road_friction_scale)
    force, torque = conventions.wrench_from_sae(args.convention, out.fx, out.fy, out.fz,
                                                out.mx, out.my, out.mz)
    columns = (fz, kappa, alpha_deg, gamma_deg, *force, *torque, out.sliding_fraction)
    # + 0.0 turns the -0.0 of the sign conventions into 0.0
    return [dict(zip(COLUMNS, (float(c[i]) + 0.0 for c in columns))) for i in range(fz.size)]


def _format(rows: list[dict[str, float]], fmt: str) -> str:
    if fmt == 'json':
        return json.dumps(rows, indent=1)
    if fmt == 'csv':
        buf = io.StringIO()
        writer = csv.DictWriter(buf, fieldnames=COLUMNS, lineterminator='\n')
        writer.writeheader()
        writer.writerows({k: f'{v:.10g}' for k, v in r.items()} for r in rows)
        return buf.getvalue()
    widths = [max(11, len(c)) + 1 for c in COLUMNS]
    head = ''.join(f'{c:>{w}}' for c, w in zip(COLUMNS, widths))
    lines = [head] + [''.join(f'{r[c]:{w}.4g}' for c, w in zip(COLUMNS, widths))
                      for r in rows]
    return '\n'.join(lines) + '\n'


def build_parser() -> argparse.ArgumentParser:
    """Build the argument parser of ``tire-model``."""
    parser = argparse.ArgumentParser(prog='tire-model', description=__doc__.split('\n')[0])
    sub = parser.add_subparsers(dest='command', required=True)
    ev = sub.add_parser('eval', help='print forces and moments over slip sweeps')
    ev.add_argument('--tire', help='tire parameter file (YAML)')
    ev.add_argument('--preset', default=None,
                    help=f'shipped preset name instead of --tire (default {DEFAULT_PRESET})')
    ev.add_argument('--fz', type=parse_range, default=parse_range('4000'),
                    help='normal load(s) [N] (default 4000)')
    ev.add_argument('--kappa', type=parse_range, default=parse_range('0'),
                    help='longitudinal slip(s) [-] (default 0)')
    ev.add_argument('--alpha-deg', type=parse_range, default=parse_range('0'),
                    help='slip angle(s) [deg] (default 0)')
    ev.add_argument('--gamma-deg', type=parse_range, default=parse_range('0'),
                    help='inclination(s) [deg] (default 0)')
    ev.add_argument('--road-friction-scale', type=float, default=1.0,
                    help='road friction / test-surface friction (default 1)')
    ev.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the slips read and the forces printed (default sae)')
    ev.add_argument('--format', choices=('table', 'csv', 'json'), default='table')
    _add_bag_commands(sub)
    _add_fit_commands(sub)
    return parser


def _add_fit_commands(sub: argparse._SubParsersAction) -> None:
    ft = sub.add_parser('fit', help='identify a parameter file from pure-slip measurements',
                        description='Fit the model to a CSV of force-and-moment measurements'
                        ' (header fz,kappa,alpha,gamma,fx,fy[,mz,mx]; N, -, rad, rad, N, N,'
                        ' N m, N m). Rows with both kappa and alpha non-zero are held out '
                        'for validation.')
    ft.add_argument('data', help='measurement CSV')
    ft.add_argument('-o', '--output', required=True, help='parameter file to write (YAML)')
    ft.add_argument('--form', choices=('log', 'ratio', 'auto'), default='auto',
                    help='cornering-stiffness law: log (eq 63), ratio (2007) or auto (the '
                    'better of both; default)')
    ft.add_argument('--report', help='write the fit report (Markdown) here')
    ft.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae',
                    help='axes of the CSV (default sae)')
    ft.add_argument('--name', help='tire name in the file (default: the output file stem)')
    refine = ft.add_mutually_exclusive_group()
    refine.add_argument('--refine', action='store_true', default=None,
                        help='require the global refinement (scipy); default: refine if '
                        'scipy is installed')
    refine.add_argument('--no-refine', dest='refine', action='store_false',
                        help='skip it: per-load least squares and load-law fits only')
    ft.add_argument('--drop-bad-rows', action='store_true',
                    help='drop rows with non-finite values or fz <= 0 instead of failing')
    ft.add_argument('--base', metavar='TIRE',
                    help='parameter file or preset that supplies what the data cannot '
                    'determine: the longitudinal parameters without slip-ratio sweeps, '
                    'camber without inclined sweeps, moments without their columns')
    fl = sub.add_parser('flat-track', help='synthetic flat-track measurements of a tire',
                        description='Run a tire through a flat-track test program (slip-angle,'
                        ' camber and slip-ratio sweeps at several loads, and combined-slip '
                        'sweeps) and write the measurements, with noise, as the CSV that '
                        '"tire-model fit" reads.')
    fl.add_argument('tire', help='parameter file (YAML) or a preset name')
    fl.add_argument('-o', '--output', required=True, help='CSV file to write')
    fl.add_argument('--noise', type=float, default=0.005,
                    help="noise std as a fraction of each channel's peak (default 0.005)")
    fl.add_argument('--levels', type=int, default=5, help='load levels (default 5)')
    fl.add_argument('--seed', type=int, default=0)
    fl.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae')
    for cmd, helptext in (('plot', 'PNG figures of a parameter file'),
                          ('curves', 'the data of the plot figures as CSV')):
        pl = sub.add_parser(cmd, help=helptext)
        pl.add_argument('tire', help='parameter file (YAML) or a preset name')
        pl.add_argument('-o', '--output', required=True,
                        help='directory for the PNGs' if cmd == 'plot' else 'CSV file')
        pl.add_argument('--fz', type=parse_range, help='loads of the pure-slip curves [N]')
        pl.add_argument('--convention', choices=conventions.CONVENTIONS, default='sae')
        if cmd == 'plot':
            pl.add_argument('--data', help='measurement CSV to overlay (in --convention)')
            pl.add_argument('--compare', help='second parameter file to overlay, dashed')


def _load_tire(spec: str) -> TireParameters:
    if spec.endswith(('.yaml', '.yml')) or '/' in spec:
        return TireParameters.from_yaml(spec)
    return load_preset(spec)


def _fit(args: argparse.Namespace) -> int:
    from .fit_report import channel_errors, markdown
    from .fitting import fit
    from .measurements import DataError, read_csv
    try:
        data = read_csv(args.data, args.convention, args.drop_bad_rows)
        name = args.name or Path(args.output).stem
        base = _load_tire(args.base) if args.base else None
        result = fit(data, args.form, args.refine, name, base)
        text = result.params.to_yaml()
        # the file must load as the node will load it: validate the text itself
        TireParameters.from_dict(yaml.safe_load(text)['tire'])
        tmp = Path(f'{args.output}.tmp')
        tmp.write_text(text)
        os.replace(tmp, args.output)
        report = markdown(result, args.data, args.output, args.convention)
        if args.report:
            Path(args.report).write_text(report)
    except (DataError, ParameterError, OSError) as exc:
        print(f'tire-model fit: {exc}', file=sys.stderr)
        return 2
    print(f'{args.output}: {result.params.name}, {result.form} form, '
          f'{len(result.pure)} pure-slip rows fitted, {len(result.held_out)} held out')
    for title, rows in (('pure slip', result.pure), ('combined (held out)', result.held_out)):
        stats = channel_errors(result.params, rows)
        if stats:
            parts = [f'{s.channel} RMS {s.rms_fraction:.2%} max {s.max_fraction:.2%}'
                     for s in stats]
            print(f'  {title}: ' + ', '.join(parts) + ' of peak')
    if args.report:
        print(f'  report: {args.report}')
    return 0


def _flat_track(args: argparse.Namespace) -> int:
    from .flat_track import default_program, synthesize
    from .measurements import write_csv
    if not (math.isfinite(args.noise) and 0.0 <= args.noise <= 0.5) or args.levels < 1:
        print(f'tire-model flat-track: --noise {args.noise} must be in [0, 0.5] and '
              f'--levels {args.levels} >= 1', file=sys.stderr)
        return 2
    try:
        params = _load_tire(args.tire)
        data = synthesize(params, default_program(params, args.levels), noise=args.noise,
                          seed=args.seed)
        write_csv(data, args.output, args.convention)
    except (ParameterError, OSError) as exc:
        print(f'tire-model flat-track: {exc}', file=sys.stderr)
        return 2
    print(f'{args.output}: {len(data)} rows of {params.name} ({args.convention} axes)')
    return 0


def _plot(args: argparse.Namespace) -> int:
    from .measurements import DataError, read_csv
    try:
        params = _load_tire(args.tire)
        loads = list(args.fz) if args.fz is not None else None
        if args.command == 'curves':
            from .curves import curves, write_csv
            write_csv(curves(params, loads, args.convention), args.output, args.convention)
            print(f'{args.output}: curves of {params.name}')
            return 0
        from .plots import render, save
        data = read_csv(args.data, args.convention) if args.data else None
        other = _load_tire(args.compare) if args.compare else None
        paths = save(render(params, args.convention, data, other, loads), args.output)
    except (DataError, ParameterError, OSError, ImportError) as exc:
        print(f'tire-model {args.command}: {exc}', file=sys.stderr)
        return 2
    print(f'{args.output}: {len(paths)} figures ({", ".join(p.name for p in paths)})')
    return 0


def _add_bag_commands(sub: argparse._SubParsersAction) -> None:
    bag = sub.add_parser('bag', help='bag tools: replay, play, record, compare, maneuver')
    cmds = bag.add_subparsers(dest='bag_command', required=True)
    rp = cmds.add_parser('replay', help='compute offline what the node would publish')
    rp.add_argument('input')
    rp.add_argument('output')
    rp.add_argument('--params', help='ROS params file of the node (default: its defaults)')
    rp.add_argument('--node', default='tire_force_node', help='node name in the params file')
    rp.add_argument('--namespace', default='', help='namespace of the node')
    rp.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    pl = cmds.add_parser('play', help='publish a bag at its recorded timing')
    pl.add_argument('input')
    pl.add_argument('--rate', type=float, default=1.0)
    pl.add_argument('--clock', action='store_true', help='also publish /clock')
    pl.add_argument('--topics', nargs='+')
    pl.add_argument('--wait-for-subscribers', type=float, default=5.0, metavar='S',
                    help='wait up to S seconds for subscribers first (default 5)')
    rc = cmds.add_parser('record', help='record live topics into a new bag')
    rc.add_argument('output')
    rc.add_argument('--topics', nargs='+', required=True)
    rc.add_argument('--duration', type=float, help='seconds (default: until Ctrl-C)')
    rc.add_argument('--count', type=int, help='stop after this many messages')
    rc.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    cp = cmds.add_parser('compare', help='compare two bags message by message')
    cp.add_argument('a')
    cp.add_argument('b')
    cp.add_argument('--topics', nargs='+')
    cp.add_argument('--atol', type=float, default=1e-9)
    cp.add_argument('--rtol', type=float, default=1e-9)
    mv = cmds.add_parser('maneuver', help='write a synthetic input bag for four wheels')
    mv.add_argument('name', help='one of: ' + ', '.join(_maneuver_names()))
    mv.add_argument('output')
    mv.add_argument('--storage', choices=('mcap', 'sqlite3'), default='mcap')
    mv.add_argument('--namespace', default='')


def _maneuver_names() -> list[str]:
    from .maneuvers import MANEUVERS
    return sorted(MANEUVERS)


def _bag(args: argparse.Namespace) -> int:
    from .bagio import BagError
    try:
        if args.bag_command == 'replay':
            from .node_config import load_params_file
            from .replay import replay
            values = load_params_file(args.params, args.node) if args.params else {}
            res = replay(args.input, args.output, values, args.node, args.namespace,
                         args.storage)
            out = sum(c['wrenches_out'] for c in res.counts.values())
            print(f'{args.output}: {out} wrenches from {res.messages_in} input messages')
            for wheel, c in res.counts.items():
                print(f'  {wheel}: ' + ', '.join(f'{k} {v}' for k, v in c.items()))
        elif args.bag_command == 'play':
            from .bag_live import play
            n = play(args.input, args.rate, args.clock, args.topics,
                     args.wait_for_subscribers)
            print(f'published {n} messages')
        elif args.bag_command == 'record':
            from .bag_live import record
            n = record(args.output, args.topics, args.duration, args.count, args.storage,
                       on_ready=lambda: print('ready', flush=True))
            print(f'{args.output}: {n} messages')
        elif args.bag_command == 'compare':
            from .bag_compare import compare, format_report
            reports = compare(args.a, args.b, args.topics, args.atol, args.rtol)
            print(format_report(reports, args.atol, args.rtol))
            return 0 if all(r.ok for r in reports.values()) else 1
        else:
            from .maneuvers import write_maneuver
            n = write_maneuver(args.name, args.output, args.storage, args.namespace)
            print(f'{args.output}: {n} messages')
    except (BagError, ParameterError, ValueError, FileNotFoundError) as exc:
        print(f'tire-model bag {args.bag_command}: {exc}', file=sys.stderr)
        return 2
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of ``tire-model``; returns the exit status."""
    args = build_parser().parse_args(argv)
    if args.command == 'bag':
        return _bag(args)
    if args.command == 'fit':
        return _fit(args)
    if args.command in ('plot', 'curves'):
        return _plot(args)
    if args.command == 'flat-track':
        return _flat_track(args)
    if not (math.isfinite(args.road_friction_scale) and args.road_friction_scale > 0):
        print(f'tire-model: --road-friction-scale {args.road_friction_scale}: must be a '
              'finite number > 0', file=sys.stderr)
        return 2
    try:
        params = (TireParameters.from_yaml(args.tire) if args.tire
                  else load_preset(args.preset or DEFAULT_PRESET))
    except (ParameterError, FileNotFoundError) as exc:
        print(f'tire-model: {exc}', file=sys.stderr)
        return 2
    sys.stdout.write(_format(_table(params, args), args.format))
    return 0


if __name__ == '__main__':
    sys.exit(main())
