"""
Tolerant reader for tyre property files (.tir, MF-Tyre / ADAMS format).

The format is line based::

    [SECTION]                       $ section header
    KEY          = value            $ trailing comment (also after '!')
    TYRESIDE     = 'LEFT'           $ strings in single or double quotes
    $ full-line comment             ! also a comment

The reader accepts CRLF, LF and CR line ends, keys in any case (stored upper case),
tables such as MF 5.2's ``[SHAPE]`` (skipped), and keys repeated across sections:
every section keeps its own entries (``MASS`` is a unit in ``[UNITS]`` and the tyre
mass in ``[INERTIA]``).  The model parameters are then gathered by name, converted to
SI from the ``[UNITS]`` section (:mod:`magic_formula.units`), and completed with the
defaults of :mod:`magic_formula.defaults`; what was defaulted, which keys are
unknown (with a did-you-mean suggestion) and every tolerance applied are reported.

FITTYP selects the Magic Formula version: 5, 6 and 21 are MF 5.2 (PAC2002), 61 is
MF 6.1 and 62 is MF 6.2.  A file without FITTYP is taken as MF 5.2 when its
PROPERTY_FILE_FORMAT names PAC2002 or MF_05 or when it has no MF 6 parameter, and as
MF 6.1 otherwise; the assumption is reported in ``warnings``.

Anything that is not a tyre property file (binary, empty, YAML, random text, too
large) raises :class:`TirError`, a ``ValueError`` with a one-line message.
"""

from collections.abc import Mapping
from dataclasses import dataclass, field
import difflib
import math
import os
import re
from typing import Union

from . import defaults as _defaults
from . import units as _units
from .sections import check_sections, MissingSection
from ..core.files import FileRefused, read_regular_file

Value = Union[float, str]

#: Largest file the reader accepts [bytes].
MAX_BYTES = 2 * 1024 * 1024
#: Unknown keys that get a did-you-mean search (the search is what a key costs) and
#: that ``TirFile.unknown`` lists; ``TirFile.unknown_count`` counts them all.
MAX_UNKNOWN_LISTED = 100
#: Warnings kept one line each; the rest are counted in one more line.
MAX_WARNINGS = 20

_SECTION_RE = re.compile(r'^\[\s*([A-Za-z0-9_][A-Za-z0-9_ \-]*?)\s*\]')
_KEY_RE = re.compile(r'^[A-Za-z_][A-Za-z0-9_]*$')
_NUMBER_ROW_RE = re.compile(r'^[-+0-9.eEdD\s,;]+$')
_FORTRAN_EXP_RE = re.compile(r'(?<=[0-9.])[dD](?=[-+]?[0-9])')
_MF52_FITTYP = (5, 6, 21)
_VERSIONS = {5: '5.2', 6: '5.2', 21: '5.2', 61: '6.1', 62: '6.2'}
_TYRESIDES = ('LEFT', 'RIGHT', 'UNKNOWN', 'SYMMETRIC')


class TirError(ValueError):
    """The input is not a usable tyre property file (one-line reason)."""


@dataclass(frozen=True)
class UnknownKey:
    """A key the reader does not know, kept in its section."""

    section: str
    key: str
    line: int
    suggestion: str | None

    def __str__(self) -> str:
        """Return e.g. ``[LATERAL_COEFFICIENTS] PDY11 (line 12), did you mean PDY1?``."""
        hint = f', did you mean {self.suggestion}?' if self.suggestion else ''
        return f'[{self.section}] {self.key} (line {self.line}){hint}'


@dataclass(frozen=True)
class TirFile:
    """
    A parsed tyre property file.

    * ``name``: the file name (or ``'<string>'``);
    * ``sections``: every section as written, ``{SECTION: {KEY: value}}``, numbers as
      ``float`` in the file's units, strings without quotes;
    * ``parameters``: the model parameters by name in SI units (m, N, kg, s, Pa, rad),
      every parameter of :data:`.defaults.DEFAULTS` present (file value or default);
      ``FITTYP`` holds the declared or assumed code;
    * ``version``: ``'5.2'``, ``'6.1'`` or ``'6.2'``; ``fittyp_declared``: whether the
      file states FITTYP;
    * ``tyreside``: ``'LEFT'``, ``'RIGHT'``, ``'UNKNOWN'`` or ``'SYMMETRIC'`` (or what the
      file wrote, with a warning);
    * ``use_mode``: the file's USE_MODE (an ADAMS / MF-Tyre switch, kept for
      information; the evaluation mode is the model's ``evaluation_mode``);
    * ``units``: the ``[UNITS]`` entries as written;
    * ``unknown``: keys that are not known parameters, with suggestions (the first
      :data:`MAX_UNKNOWN_LISTED`); ``unknown_count``: how many there are in all;
    * ``defaulted``: parameters absent from the file, filled with defaults;
    * ``warnings``: every tolerance applied, one line each (the first
      :data:`MAX_WARNINGS`, then one line counting the others).
    """

    name: str
    sections: Mapping[str, Mapping[str, Value]]
    parameters: Mapping[str, Value]
    version: str
    fittyp_declared: bool
    tyreside: str
    use_mode: int | None
    units: Mapping[str, str]
    unknown: tuple[UnknownKey, ...] = field(default_factory=tuple)
    defaulted: tuple[str, ...] = field(default_factory=tuple)
    warnings: tuple[str, ...] = field(default_factory=tuple)
    unknown_count: int = 0

    @property
    def fittyp(self) -> int:
        """FITTYP code (declared, or assumed when the file has none)."""
        return int(self.parameters['FITTYP'])


def read_tir(path: Union[str, os.PathLike], *, max_bytes: int = MAX_BYTES) -> TirFile:
    """
    Read and parse a tyre property file (:class:`TirFile`).

    Files larger than ``max_bytes`` are refused. Raises :class:`TirError` (one line) if
    the file cannot be read or is not a tyre property file.
    """
    name = os.fspath(path)
    try:
        data = read_regular_file(name, max_bytes)   # the rule of every reader (core.files)
    except FileRefused as exc:
        raise TirError(f'{name}: refused: {exc.reason}') from None
    except (OSError, ValueError, TypeError) as exc:
        raise TirError(f'{name}: cannot be read ({_one_line(exc)})') from None
    return parse_tir(data, name=os.path.basename(name), max_bytes=max_bytes)


def parse_tir(data: Union[str, bytes], *, name: str = '<string>',
              max_bytes: int = MAX_BYTES) -> TirFile:
    """
    Parse the content of a tyre property file (:class:`TirFile`).

    ``data`` is ``bytes`` (UTF-8, or Latin-1 where it is not UTF-8) or ``str``; ``name``
    is what messages call it. Raises :class:`TirError` (one line) if the content is not a
    tyre property file; never another exception.
    """
    try:
        return _parse(data, name, max_bytes)
    except TirError:
        raise
    except Exception as exc:  # noqa: B902 - the reader never leaks another type
        raise TirError(f'{name}: not a readable tyre property file ({_one_line(exc)})') from None


def _one_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0] if text else type(exc).__name__


def _decode(data: Union[str, bytes], name: str, max_bytes: int) -> str:
    if isinstance(data, (bytes, bytearray, memoryview)):
        data = bytes(data)
        if len(data) > max_bytes:
            raise TirError(f'{name}: file is {len(data)} bytes, larger than the '
                           f'{max_bytes} byte limit')
        if b'\x00' in data:
            raise TirError(f'{name}: binary file (contains NUL bytes), not a .tir')
        if data.startswith(b'\xef\xbb\xbf'):
            data = data[3:]
        try:
            text = data.decode('utf-8')
        except UnicodeDecodeError:
            text = data.decode('latin-1')
    elif isinstance(data, str):
        text = data
        if len(text) > max_bytes:
            raise TirError(f'{name}: text is {len(text)} characters, larger than the '
                           f'{max_bytes} limit')
        if '\x00' in text:
            raise TirError(f'{name}: binary content (contains NUL), not a .tir')
    else:
        raise TirError(f'{name}: expected str or bytes, got {type(data).__name__}')
    if not text.strip():
        raise TirError(f'{name}: empty file, not a .tir')
    control = sum(1 for c in text if ord(c) < 32 and c not in '\t\r\n\f\v')
    if control > max(2, len(text) // 100):
        raise TirError(f'{name}: binary file ({control} control characters), not a .tir')
    return text


def _parse_value(raw: str) -> tuple[Value | None, bool]:
    """Return (value, quoted) of the text after '=' (comment removed)."""
    raw = raw.strip()
    if raw[:1] in ("'", '"'):
        quote = raw[0]
        end = raw.find(quote, 1)
        if end > 0:
            return raw[1:end].strip(), True
        raw = raw[1:]
        for mark in ('$', '!'):
            cut = raw.find(mark)
            if cut >= 0:
                raw = raw[:cut]
        return raw.strip(), True
    for mark in ('$', '!'):
        cut = raw.find(mark)
        if cut >= 0:
            raw = raw[:cut]
    raw = raw.strip()
    if not raw:
        return None, False
    try:
        return float(_FORTRAN_EXP_RE.sub('e', raw)), False
    except ValueError:
        return raw, False


def _scan(text: str, warnings: list[str]):
    """
    Read the lines: return (sections, origin, order, bad line numbers, number of sections).

    ``origin`` maps (section, key) to its line, ``order`` lists (section, key, line) as
    read; the warnings of single lines are appended to ``warnings``.
    """
    sections: dict[str, dict[str, Value]] = {}
    origin: dict[tuple[str, str], int] = {}
    order: list[tuple[str, str, int]] = []
    section = ''
    n_sections = 0
    bad: list[int] = []
    for lineno, line in enumerate(text.splitlines(), start=1):
        s = line.strip()
        if not s or s[0] in '$!':
            continue
        if s[0] == '[':
            m = _SECTION_RE.match(s)
            if not m:
                bad.append(lineno)
                continue
            section = m.group(1).strip().upper().replace(' ', '_')
            sections.setdefault(section, {})
            n_sections += 1
            continue
        eq = s.find('=')
        if eq < 0:
            if s[0] == '{' or _NUMBER_ROW_RE.match(s):
                continue  # table header or row (e.g. MF 5.2 [SHAPE])
            bad.append(lineno)
            continue
        key = s[:eq].strip()
        if not _KEY_RE.match(key):
            bad.append(lineno)
            continue
        key = key.upper()
        value, _ = _parse_value(s[eq + 1:])
        if value is None:
            warnings.append(f'line {lineno}: {key} has no value, ignored')
            continue
        if section == '':
            warnings.append(f'line {lineno}: {key} is outside any [SECTION]')
        entries = sections.setdefault(section, {})
        if key in entries:
            warnings.append(f'line {lineno}: [{section}] {key} repeated, the last value '
                            'is used')
        entries[key] = value
        origin[(section, key)] = lineno
        order.append((section, key, lineno))
    return sections, origin, order, bad, n_sections


def _version(parameters: dict[str, Value], name: str, warnings: list[str]) -> tuple[int, bool]:
    """Return (FITTYP, whether the file declares it): declared, or assumed."""
    declared = 'FITTYP' in parameters
    if declared:
        code = parameters['FITTYP']
        if not isinstance(code, float) or code != int(code) or int(code) not in _VERSIONS:
            raise TirError(f'{name}: FITTYP = {code!r} is not supported (MF 5.2: 5, 6 or 21; '
                           'MF 6.1: 61; MF 6.2: 62)')
        return int(code), declared
    fmt = str(parameters.get('PROPERTY_FILE_FORMAT', '')).upper()
    has_mf6 = any(k in parameters for k in _defaults.MF6_ONLY)
    has_mf62 = any(k in parameters for k in _defaults.MF62_ONLY)
    if 'PAC2002' in fmt or 'MF_05' in fmt or 'MF05' in fmt or not has_mf6:
        warnings.append('FITTYP missing: taken as MF 5.2 / PAC2002 (FITTYP 6)')
        return 6, declared
    fittyp = 62 if has_mf62 else 61
    warnings.append(f'FITTYP missing: taken as MF {_VERSIONS[fittyp]} (FITTYP '
                    f'{fittyp}) from its parameters')
    return fittyp, declared


def _parse(data: Union[str, bytes], name: str, max_bytes: int) -> TirFile:
    text = _decode(data, name, max_bytes)
    warnings: list[str] = []
    sections, origin, order, bad, n_sections = _scan(text, warnings)
    n_entries = len(order)
    known_hits = sum(1 for (_, k, _) in order if k in _defaults.KNOWN_NAMES)
    if n_sections == 0 or n_entries == 0 or known_hits == 0:
        raise TirError(f'{name}: not a tyre property file (no [SECTION] with KEY = value '
                       'lines of Magic Formula parameters)')
    if len(bad) > max(5, (n_entries + len(bad)) // 5):
        raise TirError(f'{name}: not a tyre property file ({len(bad)} of '
                       f'{n_entries + len(bad)} lines are neither comments, [SECTION] nor '
                       f'KEY = value; first at line {bad[0]})')
    for lineno in bad[:10]:
        warnings.append(f'line {lineno}: not KEY = value, ignored')
    if len(bad) > 10:
        warnings.append(f'{len(bad) - 10} more lines ignored')

    units = {k: str(v) for k, v in sections.get('UNITS', {}).items()
             if k in _defaults.UNIT_KEYS}
    try:
        factors = _units.si_factors(units)
    except _units.UnitError as exc:
        raise TirError(f'{name}: {exc}') from None

    # Gather parameters by name.  [UNITS] holds unit names; MASS outside [UNITS]
    # is the tyre mass.  A key present in two other sections keeps the first.
    raw: dict[str, Value] = {}
    where: dict[str, str] = {}
    unknown: list[UnknownKey] = []
    unknown_count = 0
    known_list = sorted(_defaults.KNOWN_NAMES)
    for sec, key, lineno in order:
        if sec == 'UNITS' and key in _defaults.UNIT_KEYS:
            continue
        value = sections[sec][key]
        if key in raw and where[key] != sec:
            if raw[key] != value:
                warnings.append(f'{key} is in [{where[key]}] and [{sec}] with different '
                                f'values; the [{where[key]}] value is used')
            continue
        raw[key] = value
        where[key] = sec
        if key not in _defaults.KNOWN_NAMES:
            unknown_count += 1
            if len(unknown) < MAX_UNKNOWN_LISTED:   # bounded: the search is the cost
                match = difflib.get_close_matches(key, known_list, n=1, cutoff=0.75)
                unknown.append(UnknownKey(sec, key, lineno, match[0] if match else None))

    parameters: dict[str, Value] = {}
    for key, value in raw.items():
        expected = _defaults.DEFAULTS.get(key)
        if expected is not None and isinstance(expected[0], float):
            if not isinstance(value, float):
                raise TirError(f'{name}: line {origin[(where[key], key)]}: [{where[key]}] '
                               f'{key} = {value!r} is not a number')
            if not math.isfinite(value):
                raise TirError(f'{name}: line {origin[(where[key], key)]}: [{where[key]}] '
                               f'{key} = {value!r} is not finite')
        parameters[key] = _units.to_si(key, value, factors)

    fittyp, declared = _version(parameters, name, warnings)
    parameters['FITTYP'] = float(fittyp)

    try:
        warnings += check_sections(sections, raw)
    except MissingSection as exc:
        raise TirError(f'{name}: {exc}') from None
    defaulted = []
    for key, (value, _) in _defaults.DEFAULTS.items():
        if key not in parameters:
            parameters[key] = value
            defaulted.append(key)
    if 'FITTYP' in defaulted:
        defaulted.remove('FITTYP')

    side = str(parameters.get('TYRESIDE', 'LEFT')).strip().upper()
    if side not in _TYRESIDES:
        warnings.append(f'TYRESIDE = {side!r} not recognised, kept as written')
    parameters['TYRESIDE'] = side
    use_mode = parameters.get('USE_MODE')
    use_mode_int = None
    if isinstance(use_mode, float) and use_mode == int(use_mode):
        use_mode_int = int(use_mode)
    elif 'USE_MODE' in raw:
        warnings.append(f'USE_MODE = {use_mode!r} is not an integer, ignored')

    if len(warnings) > MAX_WARNINGS:
        more = len(warnings) - MAX_WARNINGS
        warnings = warnings[:MAX_WARNINGS] + [f'{more} more warnings like these']
    return TirFile(
        name=name,
        sections={k: dict(v) for k, v in sections.items()},
        parameters=parameters,
        version=_VERSIONS[fittyp],
        fittyp_declared=declared,
        tyreside=side,
        use_mode=use_mode_int if 'USE_MODE' in raw else None,
        units=units,
        unknown=tuple(unknown),
        defaulted=tuple(defaulted),
        warnings=tuple(warnings),
        unknown_count=unknown_count,
    )
