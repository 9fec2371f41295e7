"""
``tire-model fit``: measured pure-slip data in, a validated parameter file out.

:func:`fit` runs :func:`.identification.identify` (numpy) and, when scipy is installed,
:func:`.refinement.refine`, for one cornering-stiffness form or for both (``'auto'``
keeps the one with the smaller pure-slip residual). Combined-slip rows never enter the
fit: they are returned for validation (:mod:`.fit_report`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from . import refinement
from .identification import FORMS, Identification, identify, SATURATION_LIMIT
from .measurements import DataError, Measurements
from ..core.parameters import TireParameters
from ..salaani.physical_range import restrict


@dataclass
class FitResult:
    """A fitted tire and how it was obtained."""

    params: TireParameters
    form: str
    identification: Identification
    refined: bool
    pure: Measurements          #: the rows fitted
    held_out: Measurements      #: the combined-slip rows, for validation
    costs: dict[str, float] = field(default_factory=dict)  #: form -> pure-slip cost
    notes: list[str] = field(default_factory=list)


def fit(m: Measurements, form: str = 'auto', refine: bool | None = None,
        name: str = 'fitted', base: TireParameters | None = None) -> FitResult:
    """
    Fit the model to the pure-slip rows of ``m``.

    ``form``: ``'log'`` (eq 63), ``'ratio'`` (2007) or ``'auto'`` (both, the better kept).
    ``refine``: True needs scipy; None refines if scipy is installed; False never does.
    ``base``: a tire that supplies what the data do not determine (no slip-ratio
    sweeps, no inclined sweeps, no moment columns); those parameters are not refined.
    The cost compared between forms is 0.5 * sum of squared residuals, each a fraction of
    its channel's peak at its load (:func:`.refinement.residual_scales`).
    """
    if form not in FORMS + ('auto',):
        raise ValueError(f'form {form!r}: must be one of {list(FORMS) + ["auto"]}')
    have_scipy = refinement.available()
    if refine and not have_scipy:
        raise DataError('refinement needs scipy: pip install scipy (or the fit extra, '
                        'pip install tire_model_ros[fit]), or pass --no-refine')
    do_refine = have_scipy if refine is None else bool(refine)
    pure = m.subset(~m.combined_mask())
    held = m.subset(m.combined_mask())
    results = []
    for f in (FORMS if form == 'auto' else (form,)):
        ident = identify(pure, f, name, base)
        params = ident.params
        notes = list(ident.notes)
        if do_refine:
            c_max = SATURATION_LIMIT * max(lf.stiffness for lf in ident.lateral)
            ref = refinement.refine(params, pure, c_max, fixed=ident.from_base)
            if ref.cost_after <= ref.cost_before:
                params = ref.params
            notes.append(f'{f} form: global refinement, cost {ref.cost_before:.5g} -> '
                         f'{ref.cost_after:.5g} in {ref.evaluations} evaluations '
                         f'({ref.message})')
        results.append((cost(params, pure), f, params, ident, notes))
    costs = {f: c for c, f, *_ in results}
    _, f, params, ident, notes = min(results, key=lambda r: r[0])
    if refine is None and not have_scipy:
        notes.append('scipy not installed: no global refinement (per-load least squares '
                     'and load-law fits only); pip install scipy to refine')
    if form == 'auto':
        notes.append('form auto: ' + ', '.join(f'{k} cost {v:.5g}' for k, v in costs.items())
                     + f'; kept {f}')
    params, note = restrict(params)   # the preset rule: no load range without sliding
    if note:
        notes.append(note)
    return FitResult(params, f, ident, do_refine, pure, held, costs, notes)


def cost(params: TireParameters, m: Measurements) -> float:
    """0.5 * sum of squared residuals as fractions of each channel's peak at its load."""
    r = refinement.residuals(params, m)
    total = 0.5 * float(r @ r)
    return total if np.isfinite(total) else float('inf')
