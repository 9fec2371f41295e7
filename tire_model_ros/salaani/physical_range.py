"""
Where a Salaani parameter set's friction-decay laws are physical: the top of its load range.

The decay law (eq 60) is a quadratic fit, ``D = d1 Fz^2 + d2 Fz + d3``, and the sliding
friction of the locked wheel is ``mu_s = mu_p (1 - D) eps_s`` (eq 61, S = 1). A quadratic
fitted over the measured loads can climb past 1 near the top of the tested range, where
the fit has few points: the published Continental P265/70R17 (SAE 2007-01-0816 appendix
B) reaches D = 1.43 at its tested 13.3 kN, so a locked wheel gave Fx = -162 N at 10 kN
and 0 N at 12 kN. That is not a tire: the paper's own reading of the decay is "beyond the
lateral slip level where the tire reaches peak friction value, the tire enters sliding
mode" (its Fig. 18), a sliding level below the peak and above nothing.

The rule (an extension of the paper, applied to the presets, ``tire-model fit`` and
``tire-model convert``): the load range ends where either decay first exceeds
:data:`DECAY_MAX` = 0.75, i.e. where the locked wheel would keep less than a quarter of
its peak friction. The three other published tires stay at D <= 0.67 over their whole
tested ranges, so the rule leaves them as published; the Continental's range ends at
7.94 kN. Above the range the load laws are held at its top (the package's load-range
rule), so a heavier load still brakes with the top's sliding friction.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import numpy as np

#: The largest friction decay a preset or a fitted set is used at [-].
DECAY_MAX = 0.75
#: Loads of the search grid over the range, before the crossing is refined.
_GRID = 2049


def decay_top(decays: Sequence[Sequence[float]], lo: float, hi: float) -> float:
    """
    Return the largest load in ``[lo, hi]`` [N] up to which every decay is <= DECAY_MAX.

    ``decays`` are the ``(d1, d2, d3)`` of each direction (SI: N^-2, N^-1, -). ``hi``
    if no decay exceeds the limit in the range; ``lo`` if one does at ``lo`` already.
    The crossing is refined by bisection to a millinewton.
    """
    fz = np.linspace(lo, hi, _GRID)
    top = hi
    for d1, d2, d3 in decays:
        d = (d1 * fz + d2) * fz + d3
        over = np.nonzero(d > DECAY_MAX)[0]
        if over.size == 0:
            continue
        k = int(over[0])
        if k == 0:
            return float(lo)
        a, b = float(fz[k - 1]), float(fz[k])
        while b - a > 1e-3:
            m = 0.5 * (a + b)
            if (d1 * m + d2) * m + d3 > DECAY_MAX:
                b = m
            else:
                a = m
        top = min(top, a)
    return float(top)


def restrict(params: Any) -> tuple[Any, str | None]:
    """
    Return a Salaani set with its load range ended by :func:`decay_top`, and a note.

    ``params`` is a Salaani :class:`~tire_model_ros.core.parameters.TireParameters` (a
    fit's or a conversion's output); the note (None if nothing changed) says why the top
    of the range is lower than the data's.
    """
    lo, hi = params['load_range']
    top = decay_top([params['friction.x.decay'], params['friction.y.decay']], lo, hi)
    if not lo < top < hi:
        return params, None
    note = (f"load_range max {top:.0f} N, not the data's {hi:.0f} N: the fitted friction "
            f'decay exceeds {DECAY_MAX} above it (the locked wheel would keep under a '
            'quarter of its peak friction; tire_model_ros.salaani.physical_range)')
    return params.replace({'load_range': [lo, top]}), note


__all__ = ['DECAY_MAX', 'decay_top', 'restrict']
