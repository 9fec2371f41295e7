"""
What a parameter value typed by a person most likely meant, for the node's messages.

ROS 2 reads parameter values (``ros2 param set``, ``-p name:=value``, params files) as
YAML 1.1, which has two surprises. ``1.6e5`` is a string: a YAML 1.1 float needs a dot and
a signed exponent (``1.6e+5``). And ``y``, ``n``, ``yes``, ``no``, ``on`` and ``off`` are
booleans: ``-p spin_axis:=y`` gives ``True``. :func:`explained` adds the reason and what to
type to a :class:`ParameterError` with such a value. :func:`setting_warnings` names values
that pass their rule but look like another unit than the parameter's (a pressure in bar
where Pa are wanted), as the tire files' unit check does for their coefficients.
"""

from __future__ import annotations

from collections.abc import Mapping
import re
from typing import Any

from ..core.errors import ParameterError

#: A number as a person types it (what YAML 1.2 and ``float()`` read as one).
_NUMBER = re.compile(r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?')
#: The words YAML 1.1 reads as booleans (lower case; it takes the capitalised ones too).
_BOOLEAN_WORDS = {True: 'y, yes, on, true', False: 'n, no, off, false'}
#: Units a pressure typed in Pa may really be in, by the largest value that fits them:
#: road tires run at 1.5e5 to 4e5 Pa (1.5 to 4 bar, 22 to 58 psi, 150 to 400 kPa).
_PRESSURE_UNITS = ((10.0, 'bar', 1e5), (100.0, 'psi', 6894.757293168361),
                   (1000.0, 'kPa', 1e3))


def yaml_number(text: str) -> str:
    """Return ``text`` (a number) as YAML 1.1 reads a float: ``1.6e5`` -> ``1.6e+5``."""
    mantissa, _, exponent = text.strip().lower().partition('e')
    if '.' not in mantissa:
        mantissa += '.0'
    if not exponent:
        return mantissa
    sign = '' if exponent[0] in '+-' else '+'
    return f'{mantissa}e{sign}{exponent}'


def explained(exc: ParameterError) -> str:
    """Return the error's message, with the YAML 1.1 reason and fix where one applies."""
    value, text = exc.value, str(exc)
    if (isinstance(value, str) and _NUMBER.fullmatch(value.strip())
            and 'number' in exc.rule):
        return (f'{text} (ROS reads parameter values as YAML 1.1, where {value} is a '
                'string: a float needs a dot and a signed exponent; type '
                f'{yaml_number(value)})')
    if isinstance(value, bool) and ('one of' in exc.rule or 'string' in exc.rule):
        choices = re.findall(r"'([^']*)'", exc.rule)
        meant = next((c for c in choices if c.lstrip('+-').lower()
                      in _BOOLEAN_WORDS[value].split(', ')), None)
        fix = (f'type {meant} (-p {exc.name}:={meant}; in a params file {exc.name}: '
               f"'{meant}')" if meant else
               f"quote the value (-p \"{exc.name}:='...'\"; in a params file "
               f"{exc.name}: '...')")
        return (f'{text} (ROS reads parameter values as YAML 1.1, where '
                f'{_BOOLEAN_WORDS[value]} are {str(value).lower()}: {fix})')
    return text


def setting_warnings(settings: Mapping[str, Any]) -> list[str]:
    """Return what looks like a wrong unit among the node's settings (``pressure``)."""
    out = []
    pressure = settings.get('pressure') or 0.0
    if 0.0 < pressure < _PRESSURE_UNITS[-1][0]:
        top, unit, pascal = next(u for u in _PRESSURE_UNITS if pressure < u[0])
        out.append(f'pressure = {pressure:g} Pa: no tire runs at that (road tires: 1.5e5 '
                   f'to 4e5 Pa); this looks like {unit} ({pressure:g} {unit} = '
                   f'{pressure * pascal:.6g} Pa): give the pressure in Pa, or 0 for the '
                   "tire's reference (a Magic Formula tire clips it to its PRESMIN)")
    return out


__all__ = ['explained', 'setting_warnings', 'yaml_number']
