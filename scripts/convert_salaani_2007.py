#!/usr/bin/env python3
"""
Convert the published SAE 2007-01-0816 tire parameters (US units) to SI presets.

Usage: ``python3 scripts/convert_salaani_2007.py [DATA.yaml] [OUT_DIR]``, by default
``data/salaani-2007-tire-parameters.yaml`` into ``config/tires/``. Writes one file per
tire and ``default.yaml`` (the Goodyear P225/60R16). The readings of the data file's
header are applied: the trail sign is flipped (the author's code carries t < 0),
m0 = pi/4, the ratio form of the cornering-stiffness law, and the peak-friction law floored
at its nominal load.

The published data give no geometry. ``geometry.*`` (an extension of the paper, needed by
the wheel-state input) is set from estimates, each named in ``GEOMETRY``: the unloaded
radius from the ISO metric size code, ``R0 = rim / 2 + aspect * width`` (the real free
radius is a few millimetres larger: tread growth and inflation); the vertical stiffness
from the range typical of radial passenger-car tires at normal pressure, 2-3e5 N/m
(Rhyne, Tire Science and Technology 33(3), 2005, gives the master curve behind such
figures), stiffer for a lower profile; the vertical damping 500 N s/m, an order of
magnitude of a tire's structural damping. They are estimates, not measurements.

Nor do the data give carcass stiffnesses (their one related number, ``relaxation``, is the
author's code's ``beta``, with no unit or load). ``transient.*`` (transient slip, an
extension) is set from ``TRANSIENT``: estimates anchored on the MF-Tyre 6.2 example of a
205/60 passenger tire, ``LONGITUDINAL_STIFFNESS`` 3.82e5 and ``LATERAL_STIFFNESS`` 1.58e5
N/m at ``FNOMIN`` 4000 N (NiekvanRossem/TyreDyn, ``tyres_example/test_file.tir``), stiffer
for the low-profile tires, at ``reference_load`` 4000 N with no load law. They give
relaxation lengths of 0.7-1.1 R0 (kappa) and 1.2-1.4 R0 (alpha) at the nominal loads,
inside the range of published example files (docs/model.md).
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path
import sys

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from tire_model_ros import TireParameters  # noqa: E402
from tire_model_ros.salaani.physical_range import DECAY_MAX, decay_top  # noqa: E402
import yaml  # noqa: E402

LBF = 4.4482216152605  # N per lbf
FT = 0.3048            # m per ft
DEFAULT = 'goodyear_p225_60r16'
ROOT = Path(__file__).resolve().parents[1]
INCH = 0.0254          # m per inch
#: tire -> ((section width [mm], aspect ratio [%], rim diameter [in]), C_z [N/m], D_z [N s/m])
GEOMETRY = {
    'goodyear_p225_60r16': ((225, 60, 16), 2.3e5, 500.0),
    'bridgestone_p255_35r18': ((255, 35, 18), 2.8e5, 500.0),
    'bridgestone_p225_40r18': ((225, 40, 18), 2.7e5, 500.0),
    'continental_p265_70r17': ((265, 70, 17), 2.6e5, 500.0),
}


#: tire -> (k_x, k_y) carcass stiffnesses at 4000 N [N/m] (see the docstring)
TRANSIENT = {
    'goodyear_p225_60r16': (4.0e5, 1.6e5),
    'bridgestone_p255_35r18': (5.0e5, 2.4e5),
    'bridgestone_p225_40r18': (4.8e5, 2.2e5),
    'continental_p265_70r17': (4.5e5, 1.8e5),
}


def transient(name: str) -> dict:
    """Return the estimated ``transient`` mapping of a published tire (see the docstring)."""
    kx, ky = TRANSIENT[name]
    return {'longitudinal_stiffness': kx, 'lateral_stiffness': ky, 'reference_load': 4000.0,
            'load_exponent': 0.0}


def geometry(name: str) -> dict:
    """Return the estimated ``geometry`` mapping of a published tire (see the docstring)."""
    (width, aspect, rim), cz, dz = GEOMETRY[name]
    radius = rim * INCH / 2 + aspect / 100 * width / 1000
    return {'unloaded_radius': round(radius, 6), 'vertical_stiffness': cz,
            'vertical_damping': dz}


def to_si(name: str, t: dict) -> dict:
    """Return the parameter mapping (below ``tire:``) of one published tire, in SI."""
    lo = min(t['fz0'], t['fz_c_kappa_m']) * LBF
    decays = ([t['dx1'] / LBF**2, t['dx2'] / LBF, t['dx3']],
              [t['dy1'] / LBF**2, t['dy2'] / LBF, t['dy3']])
    hi = decay_top(decays, lo, t['fz_max'] * LBF)
    top = ('max the tested fz_max' if hi == t['fz_max'] * LBF else
           f'max {hi:.0f} N, where the published decay law reaches D = {DECAY_MAX} (the '
           f'tested fz_max, {t["fz_max"] * LBF:.0f} N, has D > 1: no sliding friction; '
           'tire_model_ros.salaani.physical_range)')
    return {
        'model': 'salaani',
        'name': name,
        'source': ('SAE 2007-01-0816 appendix B (Salaani), converted to SI by '
                   f'scripts/convert_salaani_2007.py; test surface mu = {t["mu_test"]}; '
                   'load_range min is the lowest reference load of the fits (the tested '
                   f'minimum is not published), {top}; geometry and '
                   'transient: estimates (R0 from the size code, C_z and D_z typical values, '
                   'carcass stiffnesses after an MF-Tyre 6.2 example), see the script'),
        'load_range': [lo, hi],
        'friction': {
            'nominal_load': t['fz0'] * LBF,
            'load_floor': t['fz0'] * LBF,
            'x': {'peak': t['mu_x0'], 'eta1': t['eta_x1'], 'eta2': t['eta_x2'],
                  'decay': [t['dx1'] / LBF**2, t['dx2'] / LBF, t['dx3']],
                  'sliding_factor': t['eps_sx']},
            'y': {'peak': t['mu_y0'], 'eta1': t['eta_y1'], 'eta2': t['eta_y2'],
                  'decay': [t['dy1'] / LBF**2, t['dy2'] / LBF, t['dy3']],
                  'sliding_factor': t['eps_sy']},
        },
        'cornering_stiffness': {'form': 'ratio', 'saturation': t['c_alpha_m'] * LBF,
                                'reference_load': t['fz_c_alpha_m'] * LBF,
                                'c1': t['c1'], 'c2': t['c2']},
        'longitudinal_stiffness': {'reference': t['c_kappa_m'] * LBF,
                                   'reference_load': t['fz_c_kappa_m'] * LBF,
                                   'exponent': t['n']},
        'aligning_moment': {'trail': [-t['tz1'] * FT / LBF**2, -t['tz2'] * FT / LBF],
                            'm0': math.pi / 4, 'm1': t['m1'],
                            'eccentricity': t['eps_x'] * FT},
        'overturning_moment': {'arm': [t['tx1'] * FT / LBF**2, t['tx2'] * FT / LBF,
                                       t['tx3'] * FT]},
        'camber': {'stiffness': [t['cg1'], t['cg2'] / LBF]},
        'ply_steer': t['plysteer'],
        'geometry': geometry(name),
        'transient': transient(name),
    }


def main(argv: list[str]) -> int:
    """Write the presets; returns the exit status."""
    parser = argparse.ArgumentParser(description=__doc__.strip().splitlines()[0])
    parser.add_argument('data', nargs='?', type=Path,
                        default=ROOT / 'data' / 'salaani-2007-tire-parameters.yaml',
                        help='the published data (default data/salaani-2007-tire-parameters.yaml)')
    parser.add_argument('out', nargs='?', type=Path, default=ROOT / 'config' / 'tires',
                        help='directory of the presets (default config/tires)')
    args = parser.parse_args(argv[1:])
    src, out = args.data, args.out
    out.mkdir(parents=True, exist_ok=True)
    tires = yaml.safe_load(src.read_text())['tires']
    header = ('# Generated by scripts/convert_salaani_2007.py from '
              f'{src.name}; do not edit by hand.\n')
    for name, data in tires.items():
        params = TireParameters.from_dict(to_si(name, data))  # validates
        (out / f'{name}.yaml').write_text(header + params.to_yaml())
        if name == DEFAULT:
            default = params.replace({'name': 'default',
                                      'source': f'alias of {DEFAULT}; ' + params['source']})
            (out / 'default.yaml').write_text(header + default.to_yaml())
        print(f'wrote {out / name}.yaml')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
