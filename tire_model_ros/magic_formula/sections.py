"""
The sections a ``.tir`` file must have for the Magic Formula to describe *its* tyre.

MFeval 4.3.1 (``readTIR.m``) starts from a complete default set, the TNO MF-Tyre 6.1
example tyre, and overwrites what the file defines (:mod:`.defaults`). Per parameter
that is MFeval's rule and this package's; per *section* it is not a default but another
tyre: a file cut after 9 kB (no longitudinal, lateral or aligning section) loaded and
gave Fy = -2472 N at 3 kN and 3 deg, the full file -4773 N, with 148 of its 215
coefficients silently the example tyre's (issue 21).

The rule, per force the model computes:

* **required** (the file is refused, in one line naming the section):
  ``[LONGITUDINAL_COEFFICIENTS]`` (Fx), ``[LATERAL_COEFFICIENTS]`` (Fy),
  ``[ALIGNING_COEFFICIENTS]`` (Mz). A section counts as present when its header is in the
  file or any of its principal coefficients is (a file that put them under another header still
  describes its own tyre);
* **defaulted with a warning**: ``[OVERTURNING_COEFFICIENTS]`` (Mx) and
  ``[ROLLING_COEFFICIENTS]`` (My), which real Pac2002 files omit (Chrono's Audi and
  Sedan tyres): their coefficients take MFeval's defaults, and the warning says so.

Everything else (dimensions, ranges, scaling factors, pressure terms) defaults per
parameter as MFeval does; ``--describe`` lists what was defaulted.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

#: Section name: (what it describes, its principal coefficients: shape, peak, stiffness).
REQUIRED = {
    'LONGITUDINAL_COEFFICIENTS': ('the longitudinal force Fx', ('PCX1', 'PDX1', 'PKX1')),
    'LATERAL_COEFFICIENTS': ('the lateral force Fy', ('PCY1', 'PDY1', 'PKY1')),
    'ALIGNING_COEFFICIENTS': ('the aligning torque Mz', ('QBZ1', 'QCZ1', 'QDZ1')),
}
OPTIONAL = {
    'OVERTURNING_COEFFICIENTS': ('the overturning moment Mx', ('QSX1', 'QSX2', 'QSX3')),
    'ROLLING_COEFFICIENTS': ('the rolling resistance moment My', ('QSY1', 'QSY2')),
}


class MissingSection(ValueError):
    """A force section the model needs is not in the file."""


def _present(section: str, principal: tuple[str, ...], sections: Mapping[str, object],
             keys: set[str]) -> bool:
    return section in sections or any(k in keys for k in principal)


def check_sections(sections: Mapping[str, object], keys: Iterable[str]) -> list[str]:
    """
    Refuse a file without a required force section; return warnings for optional ones.

    ``sections`` are the file's section names (upper case, as read), ``keys`` the
    parameter names the file defines. Raises :class:`MissingSection` naming the first
    missing required section (and the others); returns one warning per missing
    optional section.
    """
    keys = set(keys)
    missing = [s for s, (_, principal) in REQUIRED.items()
               if not _present(s, principal, sections, keys)]
    if missing:
        what = REQUIRED[missing[0]][0]
        more = (' (nor ' + ', '.join(f'[{s}]' for s in missing[1:]) + ')'
                if missing[1:] else '')
        raise MissingSection(f'[{missing[0]}] is missing{more}: the Magic Formula needs '
                             f'the coefficients of {what}; MFeval would evaluate its '
                             'example tyre in their place (a truncated file?)')
    return [f'[{s}] is missing: {what} takes the MFeval 4.3.1 defaults (the example tyre)'
            for s, (what, principal) in OPTIONAL.items()
            if not _present(s, principal, sections, keys)]


__all__ = ['MissingSection', 'OPTIONAL', 'REQUIRED', 'check_sections']
