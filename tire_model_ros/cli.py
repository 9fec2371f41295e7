"""The ``tire-model`` command line: evaluate a tire over slip sweeps; bag tools.

Example::

    tire-model eval --tire config/tires/goodyear_p225_60r16.yaml --fz 4000 --alpha-deg 0:12:1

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
import sys

import numpy as np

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
    return parser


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
