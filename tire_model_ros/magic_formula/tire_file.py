"""
A ``.tir`` file as a parameter set: the reader the registry calls for the suffix ``.tir``.

:func:`read_tire_file` reads the file (:func:`.tir.read_tir`: sections, comments, quotes,
line ends, FITTYP, UNITS, defaults), maps it onto the model's schema (:func:`values_of`)
and builds the :class:`~tire_model_ros.core.parameters.TireParameters`, checked as every
parameter set is. Every failure is a one-line :class:`~tire_model_ros.core.errors.
ParameterError` naming the file: a file that is not a tyre property file, a value outside
its field's range, a degenerate set.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .model import MODEL
from .schema import COMMON_NAMES, OWN, TYRESIDES
from .tir import read_tir, TirError, TirFile
from ..core.errors import format_value, ParameterError
from ..core.parameters import TireParameters

#: Unknown keys named one by one in the tire's notes (the node logs each note).
MAX_UNKNOWN_NOTED = 20


def values_of(tir: TirFile, path: str | Path) -> dict[str, Any]:
    """Return the schema values of a read .tir file (``file.*``: what the reader found)."""
    p = tir.parameters
    values: dict[str, Any] = {name: p[name] for name in OWN}
    for name, common in COMMON_NAMES.items():
        values[common] = p[name]
    notes = list(tir.warnings)
    notes += [f'unknown key {u} (not used)' for u in tir.unknown[:MAX_UNKNOWN_NOTED]]
    if tir.unknown_count > MAX_UNKNOWN_NOTED:
        notes.append(f'{tir.unknown_count - MAX_UNKNOWN_NOTED} more unknown keys (not used)')
    if tir.use_mode is not None:
        notes.append(f'USE_MODE = {tir.use_mode} (the MF-Tyre switch of the file) is not '
                     'interpreted: the model evaluates tire.evaluation_mode (MFeval useMode)')
    side = tir.tyreside if tir.tyreside in TYRESIDES else 'UNKNOWN'
    schema_names = {**{n: n for n in OWN}, **COMMON_NAMES}
    values.update({
        'name': Path(path).stem, 'source': str(path), 'FITTYP': tir.fittyp, 'TYRESIDE': side,
        'file.defaulted': [schema_names[n] for n in tir.defaulted if n in schema_names],
        'file.notes': notes})
    return values


def read_tire_file(path: str | Path) -> TireParameters:
    """Read a .tir file into a checked parameter set of the Magic Formula model."""
    try:
        tir = read_tir(path)
    except TirError as exc:
        raise ParameterError('tire', str(path), str(exc).removeprefix(
            f'{Path(path).name}: ').removeprefix(f'{path}: ')) from None
    try:
        return TireParameters(values_of(tir, path), MODEL)
    except ParameterError as exc:
        raise ParameterError(exc.name, exc.value, f'{exc.rule} (in {path}'
                             f'{_units_note(tir, exc.name, exc.value)})') from None


def _units_note(tir: TirFile, name: str, value: Any) -> str:
    """Say which [UNITS] turned the file's value into ``value`` (SI), if any did."""
    key = name.removeprefix('tire.')
    written = next((entries[key] for section, entries in tir.sections.items()
                    if section != 'UNITS' and key in entries), None)
    if not isinstance(written, float) or written == value or not tir.units:
        return ''
    units = ', '.join(f'{k} = {v!r}' for k, v in tir.units.items())
    return (f': the file writes {key} = {written:g}, which its [UNITS] ({units}) make '
            f'{format_value(value)} in SI; check the units')
