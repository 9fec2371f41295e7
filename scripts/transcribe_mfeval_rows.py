#!/usr/bin/env python3
"""
Write MFeval golden rows copied from the Open-Grid pages into the test reference files.

Usage: ``scripts/transcribe_mfeval_rows.py PAGES_DIR [OUT_DIR]``.

``PAGES_DIR`` holds one ``<tyre>.txt`` per MFeval example tyre: lines copied verbatim
from ``data/validation/mf62/golden/example_<tyre>_mfeval.csv`` of
Konstantinos-Chatzistavrou/Open-Grid (30 columns each, as published), read page by page
with the search tool's ``read_file``. Each line is matched to its case of
``test/data/magic_formula/mf62_cases.csv`` by its inputs (Fz, kappa, alpha, gamma, Vx and
phit, which MFeval echoes as phit cos(alpha) with the limits on), exactly one case a
line, and the 17 columns the model exposes are written to
``OUT_DIR/<tyre>_turnslip.csv`` with the published text of each value unchanged (no
number is retyped or rounded). Nothing is written unless every line finds its case.
"""

import csv
import math
from pathlib import Path
import sys

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / 'test' / 'data' / 'magic_formula'
SOURCE = ('Konstantinos-Chatzistavrou/Open-Grid data/validation/mf62/golden/'
          'example_{tyre}_mfeval.csv @ 6c25dfde20b8ef28064806bed1e1953ea5d77e8f')
#: the 30 columns of an Open-Grid golden file
ALL = ('Fx Fy Fz Mx My Mz kappa alpha gamma phit Vx P Re rho two_a t mux muy omega Rl '
       'two_b Mzr Cx Cy Cz Kya sigmax sigmay instKya Kxk').split()
#: the columns of the transcribed files (the model's outputs)
KEPT = ('Fx Fy Mx My Mz Re rho two_a t mux muy omega Rl two_b Mzr Kya Kxk').split()


def tir_value(path: Path, key: str) -> float:
    """Return a numeric value of a .tir file (the first ``KEY = value`` line)."""
    for line in path.read_text().splitlines():
        left, _, right = line.partition('=')
        if left.strip().upper() == key:
            return float(right.split('$')[0].strip().strip("'"))
    raise KeyError(f'{path.name}: no {key}')


def close(a: float, b: float) -> bool:
    """Return whether two inputs are the same number up to the file's 17 digits."""
    return abs(a - b) <= 1e-12 * max(1.0, abs(a), abs(b))


def main(argv: list[str]) -> int:
    """Transcribe every ``<tyre>.txt`` of the pages directory."""
    if len(argv) not in (2, 3) or argv[1] in ('-h', '--help'):
        print(__doc__.strip())
        return 0 if len(argv) == 2 else 2
    pages, out_dir = Path(argv[1]), Path(argv[2]) if len(argv) == 3 else DATA / 'golden'
    with (DATA / 'mf62_cases.csv').open(newline='') as handle:
        cases = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(handle)]
    for page in sorted(pages.glob('*.txt')):
        tyre = page.stem
        tir = DATA / 'tir' / f'{tyre}.tir'
        fnomin, longvl = tir_value(tir, 'FNOMIN'), tir_value(tir, 'LONGVL')
        rows = {}
        for number, line in enumerate(page.read_text().split('\n'), 1):
            if not line.strip():
                continue
            cells = line.strip().split(',')
            if len(cells) != len(ALL):
                raise SystemExit(f'{page}:{number}: {len(cells)} columns, not {len(ALL)}')
            v = dict(zip(ALL, cells))
            x = {k: float(v[k]) for k in ('Fz', 'kappa', 'alpha', 'gamma', 'phit', 'Vx')}
            found = [i for i, c in enumerate(cases)
                     if close(x['Fz'], c['fz_rel'] * fnomin) and close(x['kappa'], c['kappa'])
                     and close(x['alpha'], c['alpha']) and close(x['gamma'], c['gamma'])
                     and close(x['Vx'], c['vx_rel'] * longvl)
                     and c['phit'] != 0.0
                     and close(x['phit'], c['phit'] * math.cos(c['alpha']))]
            if len(found) != 1 or found[0] in rows:
                raise SystemExit(f'{page}:{number}: matches cases {found}')
            rows[found[0]] = [v[k] for k in KEPT]
        target = out_dir / f'{tyre}_turnslip.csv'
        with target.open('w') as handle:
            handle.write(f'# MFeval 4.3.1 output, the turn-slip cases, for {tyre}.tir on '
                         '../mf62_cases.csv\n')
            handle.write(f'# source: {SOURCE.format(tyre=tyre)}\n')
            handle.write('# rows copied verbatim from the published file by '
                         'scripts/transcribe_mfeval_rows.py (see SOURCES.md); 17 of the 30 '
                         'columns\n')
            handle.write('row,' + ','.join(KEPT) + '\n')
            for case in sorted(rows):
                handle.write(f'{case},' + ','.join(rows[case]) + '\n')
        print(f'{target}: cases {min(rows)}-{max(rows)} ({len(rows)} rows)')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv))
