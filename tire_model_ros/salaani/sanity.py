"""
The physical sense of a Salaani parameter set over its load range.

Each parameter can be valid on its own while the set is not: a cornering-stiffness law
that is zero where the tire is used (eq 63 is 0 at and below its reference load), a peak
friction of 0.001 at the top load, a trail of 30 m (millimetres written as metres). The
laws are evaluated on a grid of loads across ``load_range`` at the reference operating
point, and:

* **errors** (the set is refused): a cornering stiffness that vanishes; peak frictions
  outside [0.05, 5]; slip stiffnesses per unit load, trails, arms and camber stiffnesses
  whose magnitude no road tire has, each with the wrong unit it looks like; a decay that
  makes the sliding friction negative beyond recovery (D < -1) or absurd (D > 5);
* **warnings** (the set is used, the node and the tools report them): a decay above 1
  somewhere in the range (the sliding friction of the locked wheel clamps to 0 there: the
  published Continental P265/70R17 does this above 10 kN, beyond the top its preset's
  range now ends at, :mod:`.physical_range`), a negative trail (the aligning
  moment reverses at small slip) and a negative camber stiffness (clipped to 0).
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import numpy as np

from .coefficients import compile_coefficients
from .load_laws import laws_array
from ..core.errors import ParameterError

#: Loads of the grid the laws are checked on, log-spaced over the load range.
GRID = 129
#: Peak friction a road tire can have, with margin [-].
MU_RANGE = (0.05, 5.0)
#: Slip stiffness per unit load a road tire can have, with margin [1/rad] and [-].
C_ALPHA_PER_LOAD = (0.5, 200.0)
C_KAPPA_PER_LOAD = (0.5, 500.0)
#: Largest pneumatic trail and overturning arm [m], camber stiffness per load [1/rad].
MAX_ARM = 0.5
MAX_CAMBER_PER_LOAD = 50.0
#: Smallest largest load [N]: a load range below this is in kN.
MIN_TOP_LOAD = 50.0


def _grid(values: Mapping[str, Any]) -> np.ndarray:
    lo, hi = values['load_range']
    return np.geomspace(max(lo, 1e-3 * hi), hi, GRID)


def _law_error(law: str, names: tuple[str, ...], values: Mapping[str, Any], rule: str
               ) -> ParameterError:
    if len(names) == 1:
        return ParameterError(f'tire.{names[0]}', values[names[0]], rule)
    shown = {name.rsplit('.', 1)[-1]: values[name] for name in names}
    return ParameterError(f'tire.{law}', shown, rule)


def _where(fz: np.ndarray, bad: np.ndarray) -> str:
    lo, hi = fz[bad].min(), fz[bad].max()
    return f'Fz = {lo:.0f} N' if lo == hi else f'Fz = {lo:.0f} to {hi:.0f} N'


def check(values: Mapping[str, Any]) -> None:
    """Raise :class:`ParameterError` if a law leaves the physical range in ``load_range``."""
    lo, hi = values['load_range']
    if hi < MIN_TOP_LOAD:
        raise ParameterError('tire.load_range', list(values['load_range']),
                             f'a largest load below {MIN_TOP_LOAD:g} N: loads must be in N '
                             '(these look like kN)')
    fz0 = values['friction.nominal_load']
    if not hi / 1e3 <= fz0 <= 1e3 * hi:
        raise ParameterError('tire.friction.nominal_load', fz0,
                             f'must lie within a factor 1000 of load_range [{lo:g}, {hi:g}] '
                             'N: loads must all be in N')
    fz = _grid(values)
    law = laws_array(compile_coefficients(values), fz.copy())
    for d, mu in (('x', law.mu_px), ('y', law.mu_py)):
        bad = ~((mu >= MU_RANGE[0]) & (mu <= MU_RANGE[1]))   # NaN is bad too
        if bad.any():
            raise _law_error(f'friction.{d}', (f'friction.{d}.peak', f'friction.{d}.eta1',
                                               f'friction.{d}.eta2', 'friction.nominal_load'),
                             values, f'eq 59 gives a peak friction of {mu[bad][0]:.3g} at '
                             f'{_where(fz, bad)} inside load_range [{lo:g}, {hi:g}] N; a '
                             f'road tire has {MU_RANGE[0]:g} to {MU_RANGE[1]:g}')
    ca_names = ('cornering_stiffness.form', 'cornering_stiffness.saturation',
                'cornering_stiffness.reference_load', 'cornering_stiffness.c1',
                'cornering_stiffness.c2')
    ca = law.c_alpha / fz
    if (~(law.c_alpha > 0.0)).any():
        bad = ~(law.c_alpha > 0.0)
        hint = (' (eq 63 is 0 at and below reference_load: for the log form it must lie '
                'below the load range)' if values['cornering_stiffness.form'] == 'log' else '')
        raise _law_error('cornering_stiffness', ca_names, values,
                         f'the law gives no cornering stiffness (C_alpha = 0) at '
                         f'{_where(fz, bad)}, inside load_range [{lo:g}, {hi:g}] N{hint}')
    _per_load('cornering_stiffness', ca_names, values, fz, ca, C_ALPHA_PER_LOAD, 'N/rad',
              'C_alpha')
    ck_names = ('longitudinal_stiffness.reference', 'longitudinal_stiffness.reference_load',
                'longitudinal_stiffness.exponent')
    _per_load('longitudinal_stiffness', ck_names, values, fz, law.c_kappa / fz,
              C_KAPPA_PER_LOAD, 'N', 'C_kappa')
    for d, decay in (('x', law.decay_x), ('y', law.decay_y)):
        bad = ~((decay >= -1.0) & (decay <= 5.0))
        if bad.any():
            raise _law_error(f'friction.{d}.decay', (f'friction.{d}.decay',), values,
                             f'eq 60 gives D = {decay[bad][0]:.3g} at {_where(fz, bad)}; the '
                             'sliding friction mu_p (1 - D S) eps_s needs -1 <= D <= 5 '
                             '(above 1 it clamps to 0 at full sliding)')
    for name, arm, what in (('aligning_moment.trail', law.trail, 'pneumatic trail t_z'),
                            ('overturning_moment.arm', law.arm, 'overturning arm t_x')):
        bad = ~(np.abs(arm) <= MAX_ARM)
        if bad.any():
            raise _law_error(name, (name,), values,
                             f'the {what} reaches {arm[bad][0]:.3g} m at {_where(fz, bad)}: '
                             f'no tire has more than {MAX_ARM:g} m (these look like mm)')
    cg1, cg2 = values['camber.stiffness']
    cg = (cg2 * fz + cg1) * fz
    bad = ~(np.abs(cg / fz) <= MAX_CAMBER_PER_LOAD)
    if bad.any():
        raise _law_error('camber.stiffness', ('camber.stiffness',), values,
                         f'eq 67 gives {cg[bad][0] / fz[bad][0]:.3g} N/rad per N of load at '
                         f'{_where(fz, bad)}: road tires have about 1 (in N/deg this would '
                         'be 57 times smaller)')


def _per_load(law: str, names: tuple[str, ...], values: Mapping[str, Any], fz: np.ndarray,
              per_load: np.ndarray, bounds: tuple[float, float], unit: str,
              symbol: str) -> None:
    low, high = bounds
    bad = ~((per_load >= low) & (per_load <= high))   # NaN is bad too
    if bad.any():
        i = int(np.flatnonzero(bad)[0])
        hint = ('kN instead of N, or per degree instead of per rad' if per_load[i] < low
                else 'a load in kN against a stiffness in N' if per_load[i] > high
                else 'a reference load no tire has: the law is not a number there')
        raise _law_error(law, names, values,
                         f'{symbol} = {per_load[i] * fz[i]:.4g} {unit} at Fz = {fz[i]:.0f} N is '
                         f'{per_load[i]:.3g} per N of load; road tires have {low:g} to '
                         f'{high:g} (this looks like {hint})')


def warnings(values: Mapping[str, Any]) -> list[str]:
    """Return what is physical but unusual about a set that :func:`check` accepts."""
    fz = _grid(values)
    law = laws_array(compile_coefficients(values), fz.copy())
    out = []
    for d, decay in (('x', law.decay_x), ('y', law.decay_y)):
        bad = decay > 1.0
        if bad.any():
            out.append(f'tire.friction.{d}.decay: D = {decay[bad].max():.3g} > 1 at '
                       f'{_where(fz, bad)}: the sliding friction of the locked wheel clamps '
                       'to 0 there')
    bad = law.trail < 0.0
    if bad.any():
        out.append(f'tire.aligning_moment.trail: t_z < 0 at {_where(fz, bad)}: the aligning '
                   'moment reverses at small slip there')
    cg1, cg2 = values['camber.stiffness']
    cg = (cg2 * fz + cg1) * fz
    bad = cg < 0.0
    if bad.any():
        out.append(f'tire.camber.stiffness: C_gamma < 0 at {_where(fz, bad)}: the model holds '
                   'it at 0 there')
    return out
