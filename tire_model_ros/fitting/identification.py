"""
Identify the physical parameters from pure-slip measurements (numpy only).

This is the paper's section "Defining Tire Physical Parameters" (the model page's
"Parameter identification"), in three steps:

1. **Per load level and direction**, a least-squares fit of the pure-slip force law. In
   pure lateral slip eq 54 reduces to ``-Fy0/Fz = sign(alpha) (mu_p f_a(sigma) +
   mu_s f_s(sigma))`` with ``sigma = C_alpha |tan alpha| / (mu_p Fz)`` (eq 38), and in
   pure longitudinal slip eq 53 to the same with ``sigma = C_kappa |kappa| /
   (mu_p Fz (1 - kappa))``; eq 61 gives ``mu_s = mu_p eps_s (1 - D S)``, ``S = |sin alpha|``
   or ``min(1, |kappa|)``. For a fixed ratio ``rho = C/mu_p`` the law is linear in
   ``mu_p``, ``mu_p eps_s`` and ``mu_p eps_s D``, so a one-dimensional search over ``rho``
   with a linear solve at each step finds the exact least-squares peak friction,
   stiffness, sliding factor and decay of that load (variable projection). The sliding
   factor is then shared by all loads (one per direction, as the schema has it) and the
   loads refitted. Ply steer comes first, from the zero crossing of Fy at small slip.
2. **Load laws** through the per-load values: eq 58/59 (quadratic in ln load), eq 60
   (quadratic in load), eq 62/63 or the 2007 ratio form (cornering stiffness), eq 64
   (straight line in log-log).
3. **Moment arms and camber**: the model is linear in the trail coefficients and the
   eccentricity (eq 56, 65), in the overturning arm (eq 57, 66) and in the camber
   stiffness (eq 67, 68) once the forces are known, so these are linear least squares over
   all pure-slip rows, with basis functions evaluated by the model itself.

:mod:`.refinement` then optionally adjusts everything at once (scipy).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
import math
from typing import Any

import numpy as np

from .measurements import DataError, Measurements
from ..core.errors import ParameterError
from ..core.evaluation import evaluate
from ..core.parameters import TireParameters
from ..salaani.functions import adhesion_function, sliding_function
from ..salaani.schema import SCHEMA

FIELDS = SCHEMA.by_name

FORMS = ('log', 'ratio')
#: At least this many load levels: each load law has up to three coefficients.
MIN_LEVELS = 3
#: A sweep must reach this sigma (point D of Fig 12: half the patch slides), or its peak
#: friction is an extrapolation.
MIN_SIGMA = 1.0
#: Search range of rho = stiffness / peak friction [N].
RHO_RANGE = (1e1, 1e9)
#: Grid points of the rho search (0.9 % apart): the least-squares valley in rho can be
#: a few per cent wide.
RHO_GRID = 2001
#: Design values (rho points x rows x columns) of one block of the grid search: 4e6
#: doubles, 32 MB.
GRID_BLOCK_VALUES = 4_000_000
#: Each direction needs this many rows at a load level.
MIN_ROWS = 8
#: C_alpha_m is sought up to this multiple of the largest per-load cornering stiffness:
#: eq 63 and the ratio form are bounded laws, and a saturation far beyond the data turns
#: them into unbounded polynomials in disguise.
SATURATION_LIMIT = 3.0


@dataclass(frozen=True)
class LevelFit:
    """Pure-slip parameters of one direction at one load level (step 1)."""

    load: float          #: median load of the level [N]
    rows: int            #: rows fitted
    mu_peak: float       #: peak friction mu_p [-]
    stiffness: float     #: C_alpha [N/rad] or C_kappa [N]
    decay: float         #: friction decay D_mu [-] (with the shared sliding factor)
    sigma_max: float     #: largest sigma the sweep reached [-]
    rms: float           #: RMS residual of F/Fz [-]


@dataclass
class Identification:
    """What the numpy steps found, before any global refinement."""

    params: TireParameters
    form: str
    lateral: list[LevelFit]
    longitudinal: list[LevelFit]
    camber: list[tuple[float, float]]   #: (load, C_gamma) per level with camber rows
    trail: list[tuple[float, float]]    #: (load, t_z) per level with Mz rows
    notes: list[str] = field(default_factory=list)
    #: parameters taken from the base tire (no data for them): not to be refined
    from_base: tuple[str, ...] = ()


# -- step 1: one direction at one load ----------------------------------------------------
def _unit_sigma(kind: str, slip: np.ndarray, fz: np.ndarray) -> np.ndarray:
    """Sigma / rho for pure slip of ``kind`` ('y': slip angle, 'x': slip ratio)."""
    if kind == 'y':
        return np.abs(np.tan(slip)) / fz
    with np.errstate(divide='ignore'):
        return np.where(slip >= 1.0, np.inf, np.abs(slip) / ((1.0 - slip) * fz))


def _combined_slip(kind: str, slip: np.ndarray) -> np.ndarray:
    """S of eq 61 in pure slip."""
    return np.abs(np.sin(slip)) if kind == 'y' else np.minimum(np.abs(slip), 1.0)


def _columns(sig: np.ndarray, s: np.ndarray, eps: float | None) -> np.ndarray:
    """
    Design columns (last axis) of the pure-slip law at sigma ``sig`` (any shape).

    Coefficients (mu_p, mu_p eps_s, mu_p eps_s D), or (mu_p, mu_p eps_s D) with ``eps``.
    """
    fa, fs = adhesion_function(sig), sliding_function(sig)
    cols = (fa, fs, -s * fs) if eps is None else (fa + eps * fs, -s * fs)
    return np.stack(cols, axis=-1)


def _solve(rho: float, u: np.ndarray, s: np.ndarray, g: np.ndarray,
           eps: float | None) -> tuple[float, np.ndarray]:
    design = _columns(rho * u, s, eps)
    coef, *_ = np.linalg.lstsq(design, g, rcond=None)
    resid = g - design @ coef
    return float(resid @ resid), coef


def _grid_costs(rhos: np.ndarray, u: np.ndarray, s: np.ndarray, g: np.ndarray,
                eps: float | None) -> np.ndarray:
    """
    Residual sum of squares of :func:`_solve` at each rho, by batched normal equations.

    The grid is taken in blocks of about :data:`GRID_BLOCK_VALUES` design values, so that
    memory grows with the rows of one sweep, not with rows times grid points.
    """
    block = max(1, GRID_BLOCK_VALUES // max(1, u.size * 3))
    return np.concatenate([_grid_block(rhos[i:i + block], u, s, g, eps)
                           for i in range(0, rhos.size, block)])


def _grid_block(rhos: np.ndarray, u: np.ndarray, s: np.ndarray, g: np.ndarray,
                eps: float | None) -> np.ndarray:
    x = _columns(rhos[:, None] * u[None, :], s, eps)   # (rho, row, column)
    xtx = np.einsum('gri,grj->gij', x, x)
    xtg = np.einsum('gri,r->gi', x, g)
    # a tiny ridge keeps the nearly collinear columns solvable; the ranking is all we need
    xtx += 1e-12 * np.trace(xtx, axis1=1, axis2=2)[:, None, None] * np.eye(x.shape[-1])
    coef = np.linalg.solve(xtx, xtg[..., None])[..., 0]
    resid = g[None, :] - np.einsum('gri,gi->gr', x, coef)
    return np.einsum('gr,gr->g', resid, resid)


def _golden(fun: Callable[[float], float], lo: float, hi: float, steps: int = 60) -> float:
    """Minimise a unimodal ``fun`` on [lo, hi] by golden-section search."""
    ratio = (math.sqrt(5.0) - 1.0) / 2.0
    a, b = lo, hi
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = fun(c), fun(d)
    for _ in range(steps):
        if fc < fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = fun(c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = fun(d)
    return 0.5 * (a + b)


def _refine_on_grid(fun: Callable[[float], float], grid: np.ndarray, i: int) -> float:
    """Minimise ``fun`` between the neighbours of ``grid[i]``, in the log of the argument."""
    lo, hi = math.log(grid[max(i - 1, 0)]), math.log(grid[min(i + 1, grid.size - 1)])
    return math.exp(_golden(lambda x: fun(math.exp(x)), lo, hi))


def fit_level(kind: str, slip: np.ndarray, fz: np.ndarray, force: np.ndarray,
              eps: float | None = None) -> tuple[float, float, float, float, float, float]:
    """
    Least-squares fit of the pure-slip law at one load (module docstring, step 1).

    ``kind`` is ``'y'`` (``slip`` = effective slip angle [rad], ``force`` = Fy0 [N]) or
    ``'x'`` (``slip`` = kappa, ``force`` = Fx [N]); SAE axes. With ``eps`` given the
    sliding factor is held at it. Returns ``(mu_p, C, eps_s, D, sigma_max, rms)``.
    """
    u = _unit_sigma(kind, slip, fz)
    s = _combined_slip(kind, slip)
    g = -force / fz * np.sign(slip)
    grid = np.geomspace(*RHO_RANGE, RHO_GRID)
    costs = _grid_costs(grid, u, s, g, eps)
    # the cost over rho can have several valleys, some narrower than the grid step:
    # refine around each local minimum of the grid, keep the best
    padded = np.concatenate(([np.inf], costs, [np.inf]))
    minima = np.flatnonzero((costs <= padded[:-2]) & (costs <= padded[2:]))
    best = None
    for i in minima[np.argsort(costs[minima])][:6]:
        rho_i = _refine_on_grid(lambda r: _solve(r, u, s, g, eps)[0], grid, i)
        found = _solve(rho_i, u, s, g, eps)
        if best is None or found[0] < best[1][0]:
            best = (rho_i, found)
    rho, (cost, coef) = best
    mu = float(coef[0])
    if eps is None:
        a, b = float(coef[1]), float(coef[2])
        eps_s = a / mu if mu > 0 else 1.0
        decay = b / a if a != 0 else 0.0
    else:
        eps_s = eps
        decay = float(coef[1]) / (mu * eps) if mu > 0 else 0.0
    finite = np.isfinite(u)
    sig_max = math.inf if not finite.all() else float(rho * np.max(u))
    return mu, rho * mu, eps_s, decay, sig_max, math.sqrt(cost / g.size)


# -- steps 2 and 3 -------------------------------------------------------------------------
def _ply_steer(m: Measurements, level: np.ndarray, levels: np.ndarray) -> float:
    """Slip angle of zero lateral force at zero inclination, averaged over the levels."""
    rows = m.lateral_mask() & m.upright_mask()
    est, weights = [], []
    for i in range(levels.size):
        sel = rows & (level == i)
        if sel.sum() < MIN_ROWS:
            continue
        fy, a = m.fy[sel], m.alpha[sel]
        near = np.abs(fy) < 0.3 * np.max(np.abs(fy))
        if near.sum() < 3 or np.ptp(a[near]) <= 0:
            continue
        slope, icept = np.polyfit(a[near], fy[near], 1)
        if slope < 0:
            est.append(-icept / slope)
            weights.append(near.sum())
    return float(np.average(est, weights=weights)) if est else 0.0


def _sweeps(kind: str, m: Measurements, level: np.ndarray,
            levels: np.ndarray) -> list[tuple[int, np.ndarray]]:
    """(level index, rows) of each level with a usable pure-slip sweep of ``kind``."""
    rows = (m.lateral_mask() & m.upright_mask() if kind == 'y'
            else m.longitudinal_mask() & m.upright_mask() & (m.kappa != 0.0))
    picks = []
    for i in range(levels.size):
        sel = rows & (level == i)
        if sel.sum() >= MIN_ROWS:
            picks.append((i, sel))
    return picks


def _direction(kind: str, m: Measurements, level: np.ndarray, levels: np.ndarray,
               ply: float, notes: list[str]) -> tuple[list[LevelFit], float]:
    label = 'lateral (slip-angle)' if kind == 'y' else 'longitudinal (slip-ratio)'
    picks = _sweeps(kind, m, level, levels)
    if len(picks) < MIN_LEVELS:
        hint = ('; or pass --base TIRE to take the longitudinal parameters from a known '
                'tire' if kind == 'x' else '')
        raise DataError(f'{m.source}: {label} sweeps at zero inclination found at '
                        f'{len(picks)} load level(s) with >= {MIN_ROWS} rows; at least '
                        f'{MIN_LEVELS} are needed for the load laws (levels found: '
                        f'{", ".join(f"{f:.0f} N" for f in levels)}){hint}')

    def data(sel: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        if kind == 'y':
            return m.alpha[sel] - ply, m.fz[sel], m.fy[sel]
        return m.kappa[sel], m.fz[sel], m.fx[sel]

    first = [fit_level(kind, *data(sel)) for _, sel in picks]
    low = [(levels[i], f[4]) for (i, _), f in zip(picks, first) if f[4] < MIN_SIGMA]
    if low:
        where = ', '.join(f'{fz:.0f} N (sigma {s:.2f})' for fz, s in low)
        raise DataError(f'{m.source}: the {label} sweeps do not reach saturation at {where}:'
                        f' sigma must reach {MIN_SIGMA:g} (half the contact patch sliding)'
                        ' for the peak friction to be measured; extend the sweep')
    bad = [levels[i] for (i, _), f in zip(picks, first) if not (f[0] > 0 and f[1] > 0)]
    if bad:
        at = ', '.join(f'{float(fz):.0f}' for fz in bad)   # not [np.float64(1800.0)]
        raise DataError(f'{m.source}: the {label} sweeps at {at} N give no positive peak '
                        'friction and stiffness: check the force signs and the axes '
                        '(--convention)')
    weights = np.array([sel.sum() for _, sel in picks], dtype=float)
    eps = float(np.clip(np.average([f[2] for f in first], weights=weights), 0.5, 2.0))
    out = []
    for i, sel in picks:
        mu, c, _, decay, sig_max, rms = fit_level(kind, *data(sel), eps=eps)
        out.append(LevelFit(float(levels[i]), int(sel.sum()), mu, c, decay, sig_max, rms))
    notes.append(f'{label}: sliding factor eps_s{kind} = {eps:.4f} (row-weighted mean of '
                 f'the per-load values {", ".join(f"{f[2]:.3f}" for f in first)})')
    return out, eps


def _peak_law(fits: list[LevelFit], fz0: float) -> tuple[float, float, float]:
    """(mu_p0, eta1, eta2) of eq 58/59 through the per-load peaks."""
    lnr = np.log([f.load / fz0 for f in fits])
    deg = 2 if len(fits) >= 3 else 1
    coef = np.polyfit(lnr, np.log([f.mu_peak for f in fits]), deg)
    eta1 = float(coef[0]) if deg == 2 else 0.0
    return float(math.exp(coef[-1])), eta1, float(coef[-2])


def _decay_law(fits: list[LevelFit]) -> list[float]:
    coef = np.polyfit([f.load for f in fits], [f.decay for f in fits], min(2, len(fits) - 1))
    return [0.0] * (3 - coef.size) + [float(c) for c in coef]


def _log_space_fit(design: np.ndarray, ca: np.ndarray, cm: float) -> np.ndarray:
    """
    Coefficients of ln(1 - C/C_m) = design @ coef, weighted as errors in C.

    An error dx in the exponent moves C by (C_m - C) dx, so each equation is weighted by
    C_m - C: without it, the points nearest saturation (where the logarithm is steepest)
    would dominate and a noisy top load could throw the law into another basin.
    """
    w = cm - ca
    coef, *_ = np.linalg.lstsq(design * w[:, None], np.log1p(-ca / cm) * w, rcond=None)
    return coef


def _ratio_law(fz: np.ndarray, ca: np.ndarray, fz_ref: float) -> tuple[float, float, float]:
    """(C_alpha_m, c1, c2) of 1 - exp(c1 r^2 + c2 r), r = Fz/fz_ref, by a search on C_m."""
    r = fz / fz_ref
    design = np.column_stack((r * r, r))

    def solve(cm: float) -> tuple[float, np.ndarray]:
        coef = _log_space_fit(design, ca, cm)
        pred = -cm * np.expm1(design @ coef)
        return float(np.sum((pred - ca) ** 2)), coef

    top = float(np.max(ca))
    grid = top * (1.0 + np.geomspace(1e-3, SATURATION_LIMIT - 1.0, 121))
    i = int(np.argmin([solve(c)[0] for c in grid]))
    cm = _refine_on_grid(lambda c: solve(c)[0], grid, i)
    coef = solve(cm)[1]
    return cm, float(coef[0]), float(coef[1])


def _log_law(fz: np.ndarray, ca: np.ndarray) -> tuple[float, float, float, float]:
    """
    (C_alpha_m, Fz_C_alpha_m, C1, C2) of eq 63 by a search on C_m and Fz_C_alpha_m.

    Eq 63 is zero at Fz_C_alpha_m and rises above it, so Fz_C_alpha_m is sought below the
    lowest load. C1 is fitted from four load levels on (three fix a straight line in L).
    """
    quadratic = fz.size >= 4

    def solve(cm: float, fref: float) -> tuple[float, np.ndarray]:
        lam = np.log(fz / fref)
        design = np.column_stack((lam * lam, lam)) if quadratic else lam[:, None]
        coef = _log_space_fit(design, ca, cm)
        pred = -cm * np.expm1(design @ coef)
        if not quadratic:
            coef = np.array([0.0, coef[0]])
        return float(np.sum((pred - ca) ** 2)), coef

    top, fmin = float(np.max(ca)), float(np.min(fz))
    cms = top * (1.0 + np.geomspace(1e-3, SATURATION_LIMIT - 1.0, 61))
    frefs = fmin * np.geomspace(1e-3, 0.98, 61)
    best = min((solve(c, f)[0], c, f) for c in cms for f in frefs)
    _, cm, fref = best
    for _ in range(3):  # alternate one-dimensional refinements
        cm = math.exp(_golden(lambda x, f=fref: solve(math.exp(x), f)[0],
                              math.log(top * 1.0001), math.log(top * SATURATION_LIMIT),
                              50))
        fref = math.exp(_golden(lambda x, c=cm: solve(c, math.exp(x))[0],
                                math.log(fmin * 1e-3), math.log(fmin * 0.999), 50))
    coef = solve(cm, fref)[1]
    return cm, fref, float(coef[0]), float(coef[1])


def _design(params: TireParameters, m: Measurements, rows: np.ndarray, target: str,
            name: str, units: list[float],
            indices: list[int] | None = None) -> tuple[np.ndarray, np.ndarray]:
    """
    Output ``target`` with parameter ``name`` zeroed, and the columns of its derivative.

    Column j is the change of ``target`` when coefficient ``indices[j]`` (default j) of
    ``name`` goes from 0 to ``units[j]``, divided by ``units[j]``: the model is exactly
    linear in the coefficients this is used for (camber stiffness, trail, eccentricity,
    overturning arm), so this is the derivative, evaluated by the model itself.
    """
    field = FIELDS[name]
    vector = field.kind == 'floats'
    base = params.replace({name: [0.0] * field.length if vector else 0.0})
    args = (m.kappa[rows], m.alpha[rows], m.gamma[rows], m.fz[rows])
    zero = getattr(evaluate(base, *args), target)
    cols = []
    for j, unit in zip(indices or range(len(units)), units):
        value = [unit if i == j else 0.0 for i in range(field.length)] if vector else unit
        cols.append((getattr(evaluate(base.replace({name: value}), *args), target) - zero)
                    / unit)
    return zero, np.column_stack(cols)


def _solve_linear(design: np.ndarray, target: np.ndarray) -> np.ndarray:
    coef, *_ = np.linalg.lstsq(design, target, rcond=None)
    return coef


def identify(m: Measurements, form: str = 'ratio', name: str = 'fitted',
             base: TireParameters | None = None) -> Identification:
    """
    Run steps 1-3 (module docstring) on the pure-slip rows of ``m``.

    ``form`` is the cornering-stiffness law: ``'log'`` (eq 63) or ``'ratio'`` (2007).
    ``base`` supplies what the data do not determine (:func:`_from_base`) instead of an
    error (no slip-ratio sweeps) or zeros (no camber sweeps, no moment columns).
    Raises DataError when the data cannot determine the parameters.
    """
    if form not in FORMS:
        raise ValueError(f'form {form!r}: must be one of {list(FORMS)}')
    notes: list[str] = []
    levels, level = m.load_levels()
    if levels.size < MIN_LEVELS:
        raise DataError(f'{m.source}: {levels.size} load level(s) '
                        f'({", ".join(f"{f:.0f} N" for f in levels)}); the load laws need '
                        f'at least {MIN_LEVELS}')
    ply = _ply_steer(m, level, levels)
    lat, eps_y = _direction('y', m, level, levels, ply, notes)
    lon_from_base = base is not None and len(_sweeps('x', m, level, levels)) < MIN_LEVELS
    lon, eps_x = ([], 1.0) if lon_from_base else _direction('x', m, level, levels, ply,
                                                            notes)
    fz0 = min(f.load for f in lat + lon)
    values: dict[str, Any] = {
        'name': name,
        'source': f'tire-model fit of {m.source}',
        'load_range': [float(np.min(m.fz)), float(np.max(m.fz))],
        'friction.nominal_load': fz0,
        'friction.load_floor': fz0,
        'ply_steer': float(np.clip(ply, -0.1, 0.1)),
        'cornering_stiffness.form': form,
    }
    for d, fits in (('x', lon), ('y', lat)):
        if not fits:
            continue
        mu0, eta1, eta2 = _peak_law(fits, fz0)
        values.update({f'friction.{d}.peak': mu0, f'friction.{d}.eta1': eta1,
                       f'friction.{d}.eta2': eta2, f'friction.{d}.decay': _decay_law(fits)})
    values['friction.x.sliding_factor'] = eps_x
    values['friction.y.sliding_factor'] = eps_y
    fz_lat = np.array([f.load for f in lat])
    ca = np.array([f.stiffness for f in lat])
    if form == 'ratio':
        fz_ref = float(np.max(fz_lat))
        cm, c1, c2 = _ratio_law(fz_lat, ca, fz_ref)
    else:
        cm, fz_ref, c1, c2 = _log_law(fz_lat, ca)
    values.update({'cornering_stiffness.saturation': cm,
                   'cornering_stiffness.reference_load': fz_ref,
                   'cornering_stiffness.c1': c1, 'cornering_stiffness.c2': c2})
    if lon:
        fz_lon = np.array([f.load for f in lon])
        slope, icept = np.polyfit(np.log(fz_lon / fz0), np.log([f.stiffness for f in lon]),
                                  1)
        values.update({'longitudinal_stiffness.reference': float(math.exp(icept)),
                       'longitudinal_stiffness.reference_load': fz0,
                       'longitudinal_stiffness.exponent': float(np.clip(slope, 0.0, 5.0))})
    values.update({'aligning_moment.trail': [0.0, 0.0], 'aligning_moment.eccentricity': 0.0,
                   'overturning_moment.arm': [0.0, 0.0, 0.0], 'camber.stiffness': [0.0, 0.0]})
    taken: list[str] = []
    if base is not None:
        missing = {'longitudinal': lon_from_base, 'camber': m.camber_mask().sum() < MIN_ROWS,
                   'aligning': m.mz is None, 'overturning': m.mx is None}
        taken = _from_base(values, base, fz0, [k for k, v in missing.items() if v], notes)
    try:
        params = TireParameters.from_dict(values)
    except ParameterError as exc:
        raise DataError(f'{m.source}: the identified parameters are not valid ({exc}); '
                        'the data do not follow the model') from exc
    params, camber, trail = _moments_and_camber(params, m, level, levels, notes,
                                                skip=set(taken))
    return Identification(params, form, lat, lon, camber, trail, notes, tuple(taken))


#: Parameters each missing kind of data leaves to the base tire.
BASE_GROUPS = {
    'longitudinal': ('friction.x.peak', 'friction.x.eta1', 'friction.x.eta2',
                     'friction.x.decay', 'friction.x.sliding_factor',
                     'longitudinal_stiffness.reference',
                     'longitudinal_stiffness.reference_load',
                     'longitudinal_stiffness.exponent'),
    'camber': ('camber.stiffness',),
    'aligning': ('aligning_moment.trail', 'aligning_moment.eccentricity',
                 'aligning_moment.m0', 'aligning_moment.m1'),
    'overturning': ('overturning_moment.arm',),
}


def _from_base(values: dict[str, Any], base: TireParameters, fz0: float,
               groups: list[str], notes: list[str]) -> list[str]:
    """
    Copy the parameters of ``groups`` from ``base`` into ``values``; their names.

    The base's longitudinal peak-friction law is re-expressed about this file's nominal
    load Fz0: with c = ln(Fz0/Fz0_base), eq 59 is unchanged above both load floors when
    mu0 becomes mu0 exp(eta2 c + eta1 c^2) and eta2 becomes eta2 + 2 eta1 c.
    """
    taken: list[str] = []
    for group in groups:
        for name in BASE_GROUPS[group]:
            value = base[name]
            values[name] = list(value) if isinstance(value, tuple) else value
            taken.append(name)
        notes.append(f'no data for the {group} parameters: taken from the base tire '
                     f'{base.name} ({", ".join(BASE_GROUPS[group])})')
    if 'longitudinal' in groups:
        c = math.log(fz0 / base['friction.nominal_load'])
        eta1, eta2 = base['friction.x.eta1'], base['friction.x.eta2']
        values['friction.x.peak'] = base['friction.x.peak'] * math.exp(eta2 * c + eta1 * c * c)
        values['friction.x.eta2'] = eta2 + 2.0 * eta1 * c
    return taken


def _moments_and_camber(params: TireParameters, m: Measurements, level: np.ndarray,
                        levels: np.ndarray, notes: list[str],
                        skip: set[str] = frozenset()) -> tuple[
                            TireParameters, list[tuple[float, float]],
                            list[tuple[float, float]]]:
    """
    Step 3: camber stiffness, trail and eccentricity, overturning arm (and per level).

    Parameters in ``skip`` came from a base tire and are left as they are.
    """
    lateral = m.lateral_mask()
    scale = float(np.max(levels))  # units of the polynomial coefficients at the top load
    camber_rows = m.camber_mask()
    camber: list[tuple[float, float]] = []
    if 'camber.stiffness' in skip:
        pass  # from the base tire
    elif camber_rows.sum() >= MIN_ROWS:
        zero, x = _design(params, m, camber_rows, 'fy', 'camber.stiffness',
                          [1e3 / scale, 1e3 / scale ** 2])
        coef = _solve_linear(x, m.fy[camber_rows] - zero)
        params = params.replace({'camber.stiffness': [float(c) for c in coef]})
        for i, load in enumerate(levels):
            sel = camber_rows & (level == i)
            if sel.sum() >= 3:  # C_gamma = cg1 * Fz at this level alone
                zero, x = _design(params, m, sel, 'fy', 'camber.stiffness', [1.0 / load])
                camber.append((float(load), float(_solve_linear(x, m.fy[sel] - zero)[0])
                               * float(load)))
    else:
        notes.append('no lateral sweeps at non-zero inclination: camber stiffness set to 0')
    trail: list[tuple[float, float]] = []
    if 'aligning_moment.trail' in skip:
        pass  # from the base tire
    elif m.mz is not None:
        # eq 56 is linear in (tz1, tz2) and eps_x jointly: trail and eccentricity together
        no_ecc = params.replace({'aligning_moment.eccentricity': 0.0})
        zero, xt = _design(no_ecc, m, lateral, 'mz', 'aligning_moment.trail',
                           [1e-3 / scale ** 2, 1e-3 / scale])
        _, xe = _design(no_ecc.replace({'aligning_moment.trail': [0.0, 0.0]}), m, lateral,
                        'mz', 'aligning_moment.eccentricity', [1e-3])
        sol = _solve_linear(np.column_stack((xt, xe)), m.mz[lateral] - zero)
        if not 0.0 <= sol[2] <= 0.05:
            sol = np.append(_solve_linear(xt, m.mz[lateral] - zero), 0.0)
            notes.append('eccentricity fitted outside [0, 0.05] m: held at 0')
        params = params.replace({'aligning_moment.trail': [float(sol[0]), float(sol[1])],
                                 'aligning_moment.eccentricity': float(sol[2])})
        for i, load in enumerate(levels):
            sel = lateral & (level == i)
            if sel.sum() >= 3:  # t_z = tz2 * Fz at this level alone, eccentricity held
                zero, x = _design(params, m, sel, 'mz', 'aligning_moment.trail',
                                  [1e-3 / load], indices=[1])
                tz2 = _solve_linear(x, m.mz[sel] - zero)[0]
                trail.append((float(load), float(tz2) * float(load)))
    else:
        notes.append('no mz column: trail and eccentricity set to 0 (no aligning moment)')
    if 'overturning_moment.arm' in skip:
        pass  # from the base tire
    elif m.mx is not None:
        zero, x = _design(params, m, lateral, 'mx', 'overturning_moment.arm',
                          [1e-3 / scale ** 2, 1e-3 / scale, 1e-3])
        coef = _solve_linear(x, m.mx[lateral] - zero)
        params = params.replace({'overturning_moment.arm': [float(c) for c in coef]})
    else:
        notes.append('no mx column: overturning arm set to 0 (no overturning moment)')
    return params, camber, trail
