#!/usr/bin/env python3
"""
Peak memory and wall time of ``tire-model fit`` as the data grow (issue 14, item 9).

Usage: ``python benchmarks/fit_memory.py [--rows 100000,1000000] [--tire NAME]
[--no-refine]``

Writes a synthetic flat-track CSV of each size (the flat-track program of the tire run
over and over, each repetition with its own noise, until the file has that many rows),
runs ``tire-model fit`` on it in a subprocess of its own, and prints, side by side, the
rows, the CSV's size, the peak resident memory of the fit's process (from the kernel's
accounting of that one child, ``wait4``) and its wall time, and the growth of memory and
time from the first size to each other one against the growth of the data.
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
import shutil
import subprocess
import sys
import tempfile
import time


def write_data(tire: str, rows: int, path: Path) -> int:
    """Write at least ``rows`` rows of flat-track measurements of ``tire``; return the count."""
    import numpy as np
    from tire_model_ros import load_preset
    from tire_model_ros.fitting.flat_track import default_program, synthesize
    from tire_model_ros.fitting.measurements import Measurements, write_csv
    params = load_preset(tire)
    program = default_program(params)
    parts, count, seed = [], 0, 0
    while count < rows:
        m = synthesize(params, program, noise=0.005, seed=seed)
        parts.append(m)
        count += len(m)
        seed += 1

    def cat(name):
        values = [getattr(p, name) for p in parts]
        return None if values[0] is None else np.concatenate(values)[:rows]
    data = Measurements(*(cat(n) for n in ('fz', 'kappa', 'alpha', 'gamma', 'fx', 'fy',
                                           'mz', 'mx')))
    write_csv(data, path)
    return len(data)


def measure(command: list[str]) -> tuple[int, float, float, int, str]:
    """Run ``command``; return its status, peak RSS [MiB], wall [s], CPU [s] and stderr."""
    start = time.monotonic()
    with tempfile.TemporaryFile('w+') as err:
        proc = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=err)
        _, status, usage = os.wait4(proc.pid, 0)
        wall = time.monotonic() - start
        proc.returncode = os.waitstatus_to_exitcode(status)
        err.seek(0)
        text = err.read()
    return (proc.returncode, usage.ru_maxrss / 1024, wall,
            usage.ru_utime + usage.ru_stime, text)


def main(argv: list[str] | None = None) -> int:
    """Measure the fit at each size and print the table."""
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[1],
                                     formatter_class=argparse.ArgumentDefaultsHelpFormatter)
    parser.add_argument('--rows', default='100000,1000000',
                        help='comma list of data sizes [rows]')
    parser.add_argument('--tire', default='default', help='preset the data come from')
    parser.add_argument('--no-refine', action='store_true',
                        help='fit without the global refinement (scipy)')
    args = parser.parse_args(argv)
    sizes = [int(float(x)) for x in args.rows.split(',')]
    exe = shutil.which('tire-model', path=str(Path(sys.executable).parent))
    if exe is None:
        parser.error('tire-model is not installed in this environment (pip install .)')
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for rows in sizes:
            data = Path(tmp) / f'flat_track_{rows}.csv'
            n = write_data(args.tire, rows, data)
            command = [exe, 'fit', str(data), '-o', str(Path(tmp) / f'fit_{rows}.yaml'),
                       '--force'] + (['--no-refine'] if args.no_refine else [])
            rc, peak, wall, cpu, err = measure(command)
            results.append((n, data.stat().st_size / 2 ** 20, peak, wall, cpu, rc))
            if rc != 0:
                print(f'fit of {n} rows: exit status {rc}: {err.strip()[-500:]}',
                      file=sys.stderr)
            data.unlink()
    print(f"tire-model fit{' --no-refine' if args.no_refine else ''}, data from the "
          f'{args.tire} preset, one process per size')
    print(f"{'rows':>10} {'CSV MiB':>8} {'peak RSS MiB':>13} {'wall s':>8} {'CPU s':>8} "
          f"{'status':>6}   growth from the first size: rows, peak RSS, wall time")
    n0, _, p0, w0, _, _ = results[0]
    for n, size, peak, wall, cpu, rc in results:
        growth = f'x{n / n0:.1f}, x{peak / p0:.1f}, x{wall / w0:.1f}'
        print(f'{n:>10} {size:>8.1f} {peak:>13.0f} {wall:>8.1f} {cpu:>8.1f} {rc:>6}   '
              f'{growth}')
    return 0 if all(r[-1] == 0 for r in results) else 1


if __name__ == '__main__':
    sys.exit(main())
