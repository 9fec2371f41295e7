#!/usr/bin/env python3
"""
Benchmark the core model: batch and scalar paths, a bare-numpy reference, a peer.

Usage: ``python benchmarks/core_batch.py [--repeat 7] [--magic-formula-only]
[--turn-slip-only]`` (prints Markdown tables)

1. batch evaluation of every output at N = 1e3 ... 1e6 random combined-slip points at
   random loads (the Goodyear preset), in ns per point and points per second;
2. the bare-numpy reference of ``reference_numpy.py`` on the same points, with the ratio;
3. the ``pacejka`` package (PyPI, a simplified Magic Formula: pure-slip Fx and Fy with a
   friction circle, no moments, no load laws beyond D) on the same points, if installed;
4. the scalar path: microseconds per single-wheel call of the public API, next to the same
   formula in plain ``math`` code;
5. peak memory (tracemalloc) of evaluating N = 1e6 points, in doubles per point, the
   outputs (18 float fields and 2 flags) included;
6. the numba candidate for an accelerated path (``numba_candidate.py``), if installed;
7. the Magic Formula (the MFeval MF 6.1 example tyre, every one of its 23 float outputs)
   beside Salaani's model on the same points, batch (N = 1e2 ... 1e6, Fz spread over 0.2
   to 1.8 FNOMIN) and scalar, next to the published MFeval.jl figures (Julia, full MF 6.1:
   0.57-0.78 us per evaluation in batches of 100-10,000, 0.88 us single). Each batch
   result is checked against the scalar path first (the same outputs, computed);
8. the cost of turn slip in the Magic Formula (the same tyre and points, a turn slip
   phi in [-0.5, 0.5] 1/m at every point against none), batch and scalar, on and off
   interleaved; each batch with turn slip checked against the scalar path first.

Times are medians of ``--repeat`` runs, our path and the reference interleaved so that
both see the same machine. Every result is checked against the reference first.
"""

from __future__ import annotations

import argparse
import math
import os
from pathlib import Path
import platform
import sys
import timeit
import tracemalloc

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

import numba_candidate as accel  # noqa: E402
import numpy as np  # noqa: E402
from reference_numpy import reference_forces, reference_forces_math  # noqa: E402
from tire_model_ros import evaluate, load_preset, load_tire  # noqa: E402

#: The MF 6.1 example tyre of MFeval (the conformance tests' reference data).
MF_TIRE = (Path(__file__).resolve().parents[1] / 'test' / 'data' / 'magic_formula' / 'tir'
           / 'MagicFormula61_Parameters.tir')
#: MFeval.jl's published cost per evaluation [ns]: batches of 100-10,000, and single.
MFEVAL_JL_BATCH, MFEVAL_JL_SINGLE = (570.0, 780.0), 880.0


def points(n: int, seed: int = 0) -> tuple[np.ndarray, ...]:
    """Random combined-slip points: kappa, alpha, gamma, Fz (SAE, SI)."""
    rng = np.random.default_rng(seed)
    return (rng.uniform(-0.3, 0.3, n), rng.uniform(-0.3, 0.3, n),
            rng.uniform(-0.05, 0.05, n), rng.uniform(1500.0, 9000.0, n))


def median_time(fn, n_calls: int, repeat: int) -> float:
    """Median seconds per call."""
    return sorted(timeit.repeat(fn, number=n_calls, repeat=repeat))[repeat // 2] / n_calls


def peer(tire):
    """Build a pacejka Tire with this tire's nominal stiffnesses and friction (None if absent)."""
    try:
        from pacejka import Tire
    except ImportError:
        return None
    fz0 = 4000.0
    out = evaluate(tire, 0.0, 0.0, 0.0, fz0)
    return Tire('peer', mu_peak=out.mu_peak_y,
                cornering_stiffness_per_rad=4 / math.pi * out.cornering_stiffness,
                longitudinal_stiffness=4 / math.pi * out.longitudinal_stiffness,
                load_sensitivity_n=0.9, f_z0=fz0)


def main() -> int:
    """Run the benchmark and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--repeat', type=int, default=7)
    parser.add_argument('--magic-formula-only', action='store_true',
                        help='only sections 7 and 8, the Magic Formula beside Salaani and '
                        'the cost of turn slip')
    parser.add_argument('--turn-slip-only', action='store_true',
                        help='only section 8, the cost of turn slip')
    args = parser.parse_args()
    tire = load_preset('goodyear_p225_60r16')
    if args.turn_slip_only:
        turn_slip_cost(args.repeat)
        return 0
    if args.magic_formula_only:
        magic_formula(tire, args.repeat)
        turn_slip_cost(args.repeat)
        return 0
    flat = tire.to_flat()
    mf = peer(tire)
    print(f'machine: {platform.processor() or platform.machine()}, {os.cpu_count()} CPUs, '
          f'Python {platform.python_version()}, numpy {np.__version__}; '
          f'numba candidate: {accel.backend() or "not installed"}\n')
    print('| N | ours [ns/pt] | points/s | reference [ns/pt] | ours/reference | '
          'numba candidate [ns/pt] | its speed-up | pacejka [ns/pt] |')
    print('|---|---|---|---|---|---|---|---|')
    ratios = {}
    for n in (10**3, 10**4, 10**5, 2 * 10**5, 10**6):
        k, a, g, f = points(n)
        ours, ref = evaluate(tire, k, a, g, f), reference_forces(flat, k, a, g, f)
        worst = max(np.max(np.abs(getattr(ours, q) - ref[i]) / f)
                    for i, q in ((0, 'fx'), (1, 'fy'), (3, 'mx'), (5, 'mz')))
        assert worst < 1e-12, f'ours and the reference differ by {worst:.1e} Fz'
        if accel.backend():
            fast = accel.evaluate(tire, k, a, g, f)  # compiles on the first call
            gap = max(np.max(np.abs(getattr(fast, q) - getattr(ours, q)) / f)
                      for q in ('fx', 'fy', 'mx', 'mz'))
            assert gap < 1e-12, f'the numba candidate differs by {gap:.1e} Fz'
        calls = max(1, 200000 // n)
        times = {'ours': [], 'ref': [], 'accel': [], 'peer': []}
        for _ in range(args.repeat):  # interleaved
            times['ours'].append(median_time(lambda: evaluate(tire, k, a, g, f), calls, 1))
            times['ref'].append(median_time(lambda: reference_forces(flat, k, a, g, f),
                                            calls, 1))
            if mf is not None:
                times['peer'].append(median_time(
                    lambda: mf.calculate_forces(f, a, k, alpha_unit='rad'), calls, 1))
        # the numba candidate after the others, not among them: its OpenMP threads keep
        # spinning on the second core after each call (ours measured 1.9x slower after it)
        for _ in range(args.repeat if accel.backend() else 0):
            times['accel'].append(median_time(lambda: accel.evaluate(tire, k, a, g, f),
                                              calls, 1))
        med = {key: sorted(v)[len(v) // 2] / n * 1e9 if v else math.nan
               for key, v in times.items()}
        acc = f"{med['accel']:.0f} | {med['ours'] / med['accel']:.1f}x" if times['accel'] \
            else 'n/a | n/a'
        print(f"| {n:.0e} | {med['ours']:.0f} | {1e9 / med['ours']:.2e} | {med['ref']:.0f} | "
              f"{med['ours'] / med['ref']:.2f} | {acc} | {med['peer']:.0f} |")
        ratios[n] = med['ours'] / med['ref']
    print('\nSalaani batch / bare numpy: ' + ', '.join(
        f'{r:.2f} at N = {n:.0e}' for n, r in ratios.items()) + ' (goal <= 0.8)')
    # scalar path
    one = (0.02, 0.03, 0.0, 4000.0)
    calls = 20000
    t_api = min(timeit.repeat(lambda: evaluate(tire, *one), number=calls, repeat=args.repeat))
    t_math = min(timeit.repeat(lambda: reference_forces_math(flat, *one), number=calls,
                               repeat=args.repeat))
    t_peer = math.nan
    if mf is not None:
        def peer_call():
            return mf.calculate_forces(one[3], one[1], one[0], alpha_unit='rad')
        t_peer = min(timeit.repeat(peer_call, number=calls, repeat=args.repeat)) / calls * 1e6
    print(f'\nscalar call (best of {args.repeat} x {calls}): public API '
          f'{t_api / calls * 1e6:.2f} us (all 20 outputs), plain math formula '
          f'{t_math / calls * 1e6:.2f} us (6 outputs), pacejka {t_peer:.2f} us (2 forces)')
    # peak memory at N = 1e6
    k, a, g, f = points(10**6)
    for name, fn in (('ours', lambda: evaluate(tire, k, a, g, f)),
                     ('reference', lambda: reference_forces(flat, k, a, g, f))):
        tracemalloc.start()
        result = fn()
        peak = tracemalloc.get_traced_memory()[1]
        tracemalloc.stop()
        del result
        print(f'peak memory, N = 1e6, {name}: {peak / 8e6:.1f} doubles per point '
              '(outputs included, inputs not)')
    print('\nWhat each computes: ours = Fx, Fy, Mx, Mz and 14 physical quantities with every '
          'load law, validation-free domain clipping and exact singular limits; reference = '
          'Fx, Fy, Mx, Mz by direct transcription; pacejka = pure-slip Fx, Fy scaled to a '
          'friction circle.')
    magic_formula(tire, args.repeat)
    return 0


def check_batch(mf, k, a, g, f, phi=None) -> None:
    """Assert that a batch gives the scalar path's outputs (every 50th point)."""
    batch = evaluate(mf, k, a, g, f, turn_slip=phi)
    for i in range(0, len(k), max(1, len(k) // 50)):
        one = evaluate(mf, float(k[i]), float(a[i]), float(g[i]), float(f[i]),
                       turn_slip=None if phi is None else float(phi[i]))
        for field in one._fields[:-2]:
            x, y = getattr(one, field), float(getattr(batch, field)[i])
            assert abs(x - y) <= 1e-9 * max(abs(x), 1.0), (field, x, y)


def magic_formula(salaani, repeat: int) -> None:
    """Print the Magic Formula's batch and scalar cost beside Salaani's (section 7)."""
    mf = load_tire(MF_TIRE)
    fz0 = mf['FNOMIN']
    print(f'\n## Magic Formula beside Salaani ({MF_TIRE.name}, MF 6.1, limits on, every '
          'output)\n')
    print('| N | MF [ns/pt] | Salaani [ns/pt] | MF / Salaani | MFeval.jl [ns/pt] | '
          'MFeval.jl / MF |')
    print('|---|---|---|---|---|---|')
    batch_ratio = {}
    for n in (10**2, 10**3, 10**4, 10**5, 10**6):
        k, a, g, f = points(n, seed=7)
        f = f * (fz0 / 5250.0)  # 1500-9000 N scaled to 0.29-1.7 FNOMIN
        check_batch(mf, k, a, g, f)
        calls = max(1, 200000 // n)
        t_mf, t_sa = [], []
        for _ in range(repeat):  # interleaved
            t_mf.append(median_time(lambda: evaluate(mf, k, a, g, f), calls, 1))
            t_sa.append(median_time(lambda: evaluate(salaani, k, a, g, f), calls, 1))
        m, s = (sorted(v)[len(v) // 2] / n * 1e9 for v in (t_mf, t_sa))
        anchor = (f'{MFEVAL_JL_BATCH[0]:.0f}-{MFEVAL_JL_BATCH[1]:.0f} | '
                  f'{MFEVAL_JL_BATCH[0] / m:.2f}-{MFEVAL_JL_BATCH[1] / m:.2f}'
                  if n <= 10**4 else '- | -')
        print(f'| {n:.0e} | {m:.0f} | {s:.0f} | {m / s:.2f} | {anchor} |')
        batch_ratio[n] = m / s
    one = (0.02, 0.03, 0.0, fz0)
    calls = 5000
    t_mf = min(timeit.repeat(lambda: evaluate(mf, *one), number=calls, repeat=repeat))
    t_sa = min(timeit.repeat(lambda: evaluate(salaani, *one), number=calls, repeat=repeat))
    print(f'\nscalar call (best of {repeat} x {calls}): Magic Formula '
          f'{t_mf / calls * 1e6:.2f} us (23 outputs), Salaani {t_sa / calls * 1e6:.2f} us, '
          f'MFeval.jl {MFEVAL_JL_SINGLE / 1e3:.2f} us; the goal for the batch path: '
          f'{MFEVAL_JL_BATCH[0] / 3:.0f} ns/pt (3x the MFeval.jl batch figure)')
    print(f'\nratios in this run (issue 27 goals <= 2.0): MF scalar / Salaani scalar '
          f'{t_mf / t_sa:.2f} | MF batch / Salaani batch {batch_ratio[10**4]:.2f} (N = 1e4), '
          f'{batch_ratio[10**5]:.2f} (N = 1e5), {batch_ratio[10**6]:.2f} (N = 1e6)')


def turn_slip_cost(repeat: int) -> None:
    """Print the cost of turn slip in the Magic Formula, batch and scalar (section 8)."""
    mf = load_tire(MF_TIRE)
    fz0 = mf['FNOMIN']
    print(f'\n## The cost of turn slip ({MF_TIRE.name}, MF 6.1, limits on, every output)\n')
    print('| N | off [ns/pt] | on [ns/pt] | on / off |')
    print('|---|---|---|---|')
    for n in (10**2, 10**3, 10**4, 10**5, 10**6):
        k, a, g, f = points(n, seed=7)
        f = f * (fz0 / 5250.0)
        phi = np.random.default_rng(11).uniform(-0.5, 0.5, n)
        check_batch(mf, k, a, g, f, phi)
        calls = max(1, 200000 // n)
        t_off, t_on = [], []
        for _ in range(repeat):  # interleaved
            t_off.append(median_time(lambda: evaluate(mf, k, a, g, f), calls, 1))
            t_on.append(median_time(lambda: evaluate(mf, k, a, g, f, turn_slip=phi), calls, 1))
        off, on = (sorted(v)[len(v) // 2] / n * 1e9 for v in (t_off, t_on))
        print(f'| {n:.0e} | {off:.0f} | {on:.0f} | {on / off:.2f} |')
    one = (0.02, 0.03, 0.01, fz0)
    calls = 5000
    t_off = min(timeit.repeat(lambda: evaluate(mf, *one), number=calls, repeat=repeat))
    t_on = min(timeit.repeat(lambda: evaluate(mf, *one, turn_slip=0.2), number=calls,
                             repeat=repeat))
    print(f'\nscalar call (best of {repeat} x {calls}): turn slip off '
          f'{t_off / calls * 1e6:.2f} us, on {t_on / calls * 1e6:.2f} us '
          f'({t_on / t_off:.2f} x)')


if __name__ == '__main__':
    sys.exit(main())
