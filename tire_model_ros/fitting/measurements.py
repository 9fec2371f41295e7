"""
Force-and-moment measurements: reading, checking and sorting a flat-track data set.

A measurement file is a CSV with the header ``fz,kappa,alpha,gamma,fx,fy,mz,mx`` (any
order; ``mz`` and ``mx`` may be missing): normal load [N], longitudinal slip [-], slip
angle [rad], inclination [rad], forces [N] and moments [N m] of the road on the tire. The
axes are SAE J670 (the paper's; ``kappa`` positive when braking) unless the file is read
with ``convention='iso'`` (ISO 8855 / REP 103, as the node publishes); either way a
:class:`Measurements` holds SAE values, ready for the model.

Rows are sorted into the paper's test kinds: pure lateral slip (kappa zero), pure
longitudinal slip (alpha zero), and combined slip (both non-zero), which the fitter holds
out for validation. "Zero" means within ``ZERO_KAPPA`` and ``ZERO_ALPHA``, because a
measured slip is never exactly zero.
"""

from __future__ import annotations

from collections.abc import Iterable
import csv
from dataclasses import dataclass
import io
import math
from pathlib import Path

import numpy as np

from ..core import conventions
from ..core.files import FileRefused, read_regular_file, write_atomically

REQUIRED = ('fz', 'kappa', 'alpha', 'gamma', 'fx', 'fy')
OPTIONAL = ('mz', 'mx')
COLUMNS = REQUIRED + OPTIONAL
#: |kappa| below this counts as no longitudinal slip [-]
ZERO_KAPPA = 1e-3
#: |alpha| below this counts as no slip angle [rad] (about 0.06 deg)
ZERO_ALPHA = 1e-3
#: |gamma| below this counts as no inclination [rad]
ZERO_GAMMA = 1e-3
#: Most rows a measurement file may have.
MAX_ROWS = 2_000_000
#: Largest measurement file read [bytes] (MAX_ROWS rows of about 100 characters).
MAX_CSV_BYTES = 256 * 1024 * 1024
#: Loads closer than this ratio belong to one load level of the test.
LOAD_LEVEL_GAP = 1.08


class DataError(ValueError):
    """The measurements cannot be used; the message says why and what to change."""


@dataclass(frozen=True)
class Measurements:
    """Measured rows in SAE axes, SI units; ``mz``/``mx`` are None when not measured."""

    fz: np.ndarray
    kappa: np.ndarray
    alpha: np.ndarray
    gamma: np.ndarray
    fx: np.ndarray
    fy: np.ndarray
    mz: np.ndarray | None
    mx: np.ndarray | None
    source: str = ''
    dropped: int = 0   #: rows dropped because a value was not finite or fz <= 0

    def __len__(self) -> int:
        return int(self.fz.size)

    def subset(self, mask: np.ndarray) -> Measurements:
        """Return the rows where ``mask`` is true."""
        def pick(a: np.ndarray | None) -> np.ndarray | None:
            return None if a is None else a[mask]

        return Measurements(self.fz[mask], self.kappa[mask], self.alpha[mask],
                            self.gamma[mask], self.fx[mask], self.fy[mask], pick(self.mz),
                            pick(self.mx), self.source, self.dropped)

    def channels(self) -> dict[str, np.ndarray]:
        """Return the measured outputs present, by name (``fx``, ``fy``, ``mz``, ``mx``)."""
        out = {'fx': self.fx, 'fy': self.fy}
        for name in OPTIONAL:
            value = getattr(self, name)
            if value is not None:
                out[name] = value
        return out

    # -- the kinds of test ----------------------------------------------------------------
    def lateral_mask(self) -> np.ndarray:
        """Select pure lateral slip rows: no longitudinal slip (any inclination)."""
        return np.abs(self.kappa) < ZERO_KAPPA

    def longitudinal_mask(self) -> np.ndarray:
        """Select pure longitudinal slip rows: no slip angle."""
        return np.abs(self.alpha) < ZERO_ALPHA

    def combined_mask(self) -> np.ndarray:
        """Select combined-slip rows (both slips non-zero), held out of the fit."""
        return ~(self.lateral_mask() | self.longitudinal_mask())

    def upright_mask(self) -> np.ndarray:
        """Select the rows at zero inclination."""
        return np.abs(self.gamma) < ZERO_GAMMA

    def camber_mask(self) -> np.ndarray:
        """Select the pure lateral slip rows at non-zero inclination (camber sweeps)."""
        return self.lateral_mask() & ~self.upright_mask()

    def load_levels(self) -> tuple[np.ndarray, np.ndarray]:
        """Return the load levels [N] (median of each) and each row's level index."""
        return load_levels(self.fz)


def load_levels(fz: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Group loads into levels: sorted loads split where one exceeds the last by 8 %."""
    order = np.argsort(fz)
    sorted_fz = fz[order]
    starts = np.concatenate(([True], sorted_fz[1:] > sorted_fz[:-1] * LOAD_LEVEL_GAP))
    group_sorted = np.cumsum(starts) - 1
    index = np.empty(fz.size, dtype=int)
    index[order] = group_sorted
    levels = np.array([np.median(fz[index == g]) for g in range(group_sorted[-1] + 1)])
    return levels, index


def read_csv(path: str | Path, convention: str = 'sae', drop_bad_rows: bool = False,
             check_units: bool = True) -> Measurements:
    """
    Read and check a measurement CSV (module docstring); DataError if unusable.

    Rows with a non-finite value or ``fz <= 0`` are an error naming the first of them,
    or dropped (and counted) with ``drop_bad_rows``.
    """
    path = Path(path)
    conventions.check(convention)
    try:
        text = read_regular_file(path, MAX_CSV_BYTES).decode('utf-8-sig')
        with io.StringIO(text, newline='') as handle:
            reader = csv.reader(handle)
            header = next(reader, None)
            if header is None:
                raise DataError(f'{path}: empty file; expected the header '
                                f'{",".join(COLUMNS)}')
            names = [h.strip().lower() for h in header]
            _check_header(path, names)
            table = _parse_rows(path, reader, names)
    except FileRefused as exc:
        raise DataError(f'{path}: refused: {exc.reason}') from None
    except OSError as exc:
        raise DataError(f'{path}: cannot read: {exc.strerror}') from exc
    except (UnicodeDecodeError, csv.Error) as exc:
        raise DataError(f'{path}: not a CSV text file: {exc}') from exc
    present = [c for c in COLUMNS if c in names]
    data = {c: table[:, j] for j, c in enumerate(present)}
    bad = ~np.all(np.isfinite(table), axis=1) | ~(data['fz'] > 0.0)
    if bad.any() and not drop_bad_rows:
        lines = [int(i) + 2 for i in np.flatnonzero(bad)[:5]]
        raise DataError(f'{path}: {int(bad.sum())} row(s) with a missing or non-finite '
                        f'value or fz <= 0 (file lines {lines}{"..." if bad.sum() > 5 else ""})'
                        '; fix them or pass --drop-bad-rows')
    keep = ~bad
    data = {c: v[keep] for c, v in data.items()}
    if not data['fz'].size:
        raise DataError(f'{path}: no usable rows')
    kappa, alpha, gamma = conventions.slips_to_sae(convention, data['kappa'], data['alpha'],
                                                   data['gamma'])
    fx, fy = data['fx'], data['fy']
    mz, mx = data.get('mz'), data.get('mx')
    sign = conventions.lateral_sign(convention)
    fy = sign * fy
    mz = None if mz is None else sign * mz
    m = Measurements(data['fz'], kappa, alpha, gamma, fx, fy, mz, mx, str(path),
                     int(bad.sum()))
    if check_units:
        check_magnitudes(m, convention)
    return m


def _check_header(path: Path, names: list[str]) -> None:
    missing = [c for c in REQUIRED if c not in names]
    if missing:
        raise DataError(f'{path}: missing column(s) {", ".join(missing)}; the header must '
                        f'name {",".join(REQUIRED)} (and optionally {",".join(OPTIONAL)})')
    unknown = [n for n in names if n not in COLUMNS]
    if unknown:
        raise DataError(f'{path}: unknown column(s) {", ".join(unknown)}; known: '
                        f'{",".join(COLUMNS)}')
    repeated = sorted({n for n in names if names.count(n) > 1})
    if repeated:
        raise DataError(f'{path}: column(s) {", ".join(repeated)} given twice')


def _parse_rows(path: Path, reader: Iterable[list[str]], names: list[str]) -> np.ndarray:
    """
    Parse the data rows into an (n, columns) array, in the order of :data:`COLUMNS`.

    The values are parsed as they are read, a block of rows at a time, so that memory grows
    with the numbers, not with the text; more than :data:`MAX_ROWS` rows are refused.
    """
    present = [c for c in COLUMNS if c in names]
    cols = [names.index(c) for c in present]
    blocks, block = [], []
    count = 0
    for i, row in enumerate(reader):
        if len(row) != len(names):
            raise DataError(f'{path}:{i + 2}: {len(row)} values for {len(names)} columns')
        values = []
        for j in cols:
            try:
                values.append(float(row[j]))
            except ValueError:
                values.append(math.nan)  # reported later with the non-finite rows
        block.append(values)
        count += 1
        if count > MAX_ROWS:
            raise DataError(f'{path}: more than {MAX_ROWS} rows; a fit needs far fewer '
                            '(thin the file, e.g. keep every n-th row of each sweep)')
        if len(block) == 65536:
            blocks.append(np.array(block, dtype=float))
            block = []
    if block or not blocks:
        blocks.append(np.array(block, dtype=float).reshape(-1, len(present)))
    return np.concatenate(blocks)


def check_magnitudes(m: Measurements, convention: str = 'sae') -> None:
    """Raise DataError where the magnitudes betray wrong units or axes."""
    problems = []
    a_max = float(np.max(np.abs(m.alpha)))
    if a_max > 0.5 * math.pi:
        problems.append(f'|alpha| reaches {a_max:g}: slip angles must be in rad '
                        '(these look like degrees)')
    g_max = float(np.max(np.abs(m.gamma)))
    if g_max > 0.35:
        problems.append(f'|gamma| reaches {g_max:g} rad ({math.degrees(g_max):.0f} deg): '
                        'inclinations must be in rad (these look like degrees)')
    k_max = float(np.max(m.kappa))
    if k_max > 1.0 + 1e-9:
        other = 'iso' if convention == 'sae' else 'sae'
        problems.append(f'kappa reaches {k_max:g} in SAE axes, above the locked wheel (1): '
                        f'slip ratios must be fractions, not percent, or the file is in '
                        f'{other} axes (--convention {other})')
    fz_med = float(np.median(m.fz))
    if fz_med < 50.0:
        problems.append(f'the median load is {fz_med:g}: loads must be in N (these look '
                        'like kN)')
    ratio = float(np.max(np.hypot(m.fx, m.fy) / m.fz))
    if ratio > 4.0:
        problems.append(f'|force|/fz reaches {ratio:.3g}, far above any tire friction: the '
                        'forces and the load are not in the same unit (N)')
    for name in OPTIONAL:
        value = getattr(m, name)
        if value is not None:
            arm = float(np.max(np.abs(value) / m.fz))
            if arm > 0.5:
                problems.append(f'|{name}|/fz reaches {arm:.3g} m, an impossible lever '
                                f'arm: {name} must be in N m (not N mm)')
    if problems:
        raise DataError(f'{m.source}: ' + '; '.join(problems))


def write_csv(m: Measurements, path: str | Path, convention: str = 'sae') -> None:
    """Write measurements as a CSV that :func:`read_csv` reads back (same convention)."""
    kappa, alpha, gamma = conventions.slips_to_sae(convention, m.kappa, m.alpha, m.gamma)
    sign = conventions.lateral_sign(convention)
    cols = {'fz': m.fz, 'kappa': kappa, 'alpha': alpha, 'gamma': gamma, 'fx': m.fx,
            'fy': sign * m.fy}
    if m.mz is not None:
        cols['mz'] = sign * m.mz
    if m.mx is not None:
        cols['mx'] = m.mx
    buf = io.StringIO()
    writer = csv.writer(buf, lineterminator='\n')
    writer.writerow(cols)
    writer.writerows(zip(*(np.char.mod('%.12g', v + 0.0) for v in cols.values())))
    write_atomically(path, buf.getvalue())
