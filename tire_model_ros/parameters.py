"""Tire parameters: the schema, validation, and YAML input and output.

A :class:`TireParameters` is an immutable, validated set of the physical parameters of
Salaani's model (``docs/salaani-model.md`` of the shared folder; equation numbers are the
paper's). Every quantity is in SI units: loads and forces in N, lengths in m, angles in
rad, stiffnesses in N/rad (cornering, camber) or N per unit slip (longitudinal).

Names are dotted paths below the ``tire`` key of a parameter file, for example
``friction.y.peak``. The same names with a ``tire.`` prefix are the ROS parameters of
the node (``tire.friction.y.peak``), and error messages use that spelling.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from dataclasses import dataclass
import difflib
import math
from pathlib import Path
from typing import Any

import yaml

PREFIX = 'tire.'

_SENSITIVE = ('cornering_stiffness', 'longitudinal_stiffness', 'trail', 'overturning_arm',
              'camber_stiffness')


class ParameterError(ValueError):
    """A parameter broke a rule; the message names the parameter, its value and the rule."""

    def __init__(self, name: str, value: Any, rule: str) -> None:
        self.name = PREFIX + name if name in FIELDS else name
        self.value = value
        self.rule = rule
        super().__init__(f'{self.name} = {value!r}: {rule}')


@dataclass(frozen=True)
class Field:
    """One parameter of the schema.

    ``kind`` is ``'str'``, ``'float'``, ``'floats'`` (fixed ``length``) or ``'choice'``.
    ``low``/``high`` bound a float (``strict`` makes them exclusive); ``required`` fields
    have no default.
    """

    name: str
    kind: str
    default: Any
    description: str
    low: float | None = None
    high: float | None = None
    strict: bool = False
    length: int = 0
    choices: tuple[str, ...] = ()
    required: bool = False

    def rule(self) -> str:
        """Human-readable rule for the value's range, e.g. ``'must be > 0'``."""
        lo, hi = self.low, self.high
        if lo is not None and hi is not None:
            op = '<' if self.strict else '<='
            return f'must satisfy {lo:g} {op} value {op} {hi:g}'
        if lo is not None:
            return f"must be {'>' if self.strict else '>='} {lo:g}"
        if hi is not None:
            return f"must be {'<' if self.strict else '<='} {hi:g}"
        return 'must be finite'

    def check(self, value: Any) -> Any:
        """Return the value normalised (floats, tuples) or raise :class:`ParameterError`."""
        if self.kind == 'str':
            if not isinstance(value, str):
                raise ParameterError(self.name, value, 'must be a string')
            return value
        if self.kind == 'choice':
            if value not in self.choices:
                raise ParameterError(self.name, value, f'must be one of {list(self.choices)}')
            return value
        if self.kind == 'floats':
            if isinstance(value, (str, bytes)) or not isinstance(value, Iterable):
                raise ParameterError(self.name, value,
                                     f'must be a list of {self.length} numbers')
            items = list(value)
            if len(items) != self.length:
                raise ParameterError(self.name, value,
                                     f'must have exactly {self.length} numbers, '
                                     f'has {len(items)}')
            return tuple(self._number(v, value) for v in items)
        return self._number(value, value)

    def _number(self, v: Any, shown: Any) -> float:
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            raise ParameterError(self.name, shown, 'must be a number')
        x = float(v)
        if not math.isfinite(x):
            raise ParameterError(self.name, shown, 'must be finite')
        lo, hi = self.low, self.high
        bad_lo = lo is not None and (x <= lo if self.strict else x < lo)
        bad_hi = hi is not None and (x >= hi if self.strict else x > hi)
        if bad_lo or bad_hi:
            raise ParameterError(self.name, shown, self.rule())
        return x


def _f(name: str, default: Any, description: str, **kw: Any) -> Field:
    return Field(name, 'float', default, description, **kw)


def _schema() -> tuple[Field, ...]:
    fields = [
        Field('name', 'str', 'unnamed', 'Tire name (informational).'),
        Field('source', 'str', '', 'Where the parameters come from (informational).'),
        Field('load_range', 'floats', None,
              '[min, max] normal loads the parameters were identified over [N]. Load laws '
              'are held at their value at max above it (no extrapolation of the fits).',
              length=2, required=True),
        _f('friction.nominal_load', None, 'Fz0 of the peak-friction law, eq 59 [N].',
           low=0.0, strict=True, required=True),
        _f('friction.load_floor', 0.0,
           'The peak-friction law (eq 59) is evaluated at max(Fz, load_floor) [N]; 0 = off.',
           low=0.0),
        _f('friction.road_scale', 1.0,
           'Multiplies both peak (and so sliding) frictions: road mu / test-surface mu [-].',
           low=0.0, strict=True, high=10.0),
    ]
    for d, axis in (('x', 'longitudinal'), ('y', 'lateral')):
        p = f'friction.{d}.'
        fields += [
            _f(p + 'peak', None, f'mu_p{d}0: {axis} peak friction at nominal_load, eq 59 [-].',
               low=0.0, strict=True, high=10.0, required=True),
            _f(p + 'eta1', 0.0, f'eta_{d}1: quadratic log-load exponent of eq 59 [-].'),
            _f(p + 'eta2', 0.0, f'eta_{d}2: linear log-load exponent of eq 59 [-].'),
            Field(p + 'decay', 'floats', (0.0, 0.0, 0.0),
                  f'[d1, d2, d3]: {axis} friction decay D = d1*Fz^2 + d2*Fz + d3, eq 60 '
                  '[1/N^2, 1/N, -].', length=3),
            _f(p + 'sliding_factor', 1.0,
               f'eps_s{d}: {axis} sliding-friction factor of eq 61 [-].',
               low=0.0, strict=True, high=2.0),
        ]
    fields += [
        Field('cornering_stiffness.form', 'choice', 'log',
              'C_alpha load law: log = eq 63 (2008), ratio = 1 - exp(c1*r^2 + c2*r), '
              'r = Fz/reference_load (2007).', choices=('log', 'ratio')),
        _f('cornering_stiffness.saturation', None, 'C_alpha_m: saturation value [N/rad].',
           low=0.0, strict=True, required=True),
        _f('cornering_stiffness.reference_load', None, 'Fz_C_alpha_m [N].',
           low=0.0, strict=True, required=True),
        _f('cornering_stiffness.c1', None, 'C1 of the cornering-stiffness law [-].',
           required=True),
        _f('cornering_stiffness.c2', None, 'C2 of the cornering-stiffness law [-].',
           required=True),
        _f('longitudinal_stiffness.reference', None,
           'C_kappa_m: longitudinal slip stiffness at reference_load, eq 64 [N].',
           low=0.0, strict=True, required=True),
        _f('longitudinal_stiffness.reference_load', None, 'Fz_C_kappa_m of eq 64 [N].',
           low=0.0, strict=True, required=True),
        _f('longitudinal_stiffness.exponent', 1.0, 'n of eq 64 [-].', low=0.0, high=5.0),
        Field('aligning_moment.trail', 'floats', None,
              '[tz1, tz2]: pneumatic trail t_z = tz1*Fz^2 + tz2*Fz, eq 65 [m/N^2, m/N].',
              length=2, required=True),
        _f('aligning_moment.m0', math.pi / 4,
           "m0 of eq 56 [-]; pi/4 (the author's code) makes Mz/(-Fy) -> (4/pi) t_z.",
           low=0.0, strict=True, high=10.0),
        _f('aligning_moment.m1', 0.6, 'm1 of eq 56 [-].', low=0.0, strict=True, high=10.0),
        _f('aligning_moment.eccentricity', 0.0,
           'eps_x of eq 56: sliding-force eccentricity [m] (paper: <= 0.01 ft).',
           low=0.0, high=0.05),
        Field('overturning_moment.arm', 'floats', (0.0, 0.0, 0.0),
              '[tx1, tx2, tx3]: arm t_x = tx1*Fz^2 + tx2*Fz + tx3, eq 66/57 '
              '[m/N^2, m/N, m].', length=3),
        Field('camber.stiffness', 'floats', (0.0, 0.0),
              '[cg1, cg2]: camber stiffness C_gamma = cg1*Fz + cg2*Fz^2, eq 67 '
              '[1/rad, 1/(N rad)].', length=2),
        _f('ply_steer', 0.0, 'Ply steer as a slip-angle offset, alpha - ply_steer [rad].',
           low=-0.1, high=0.1),
        _f('operating_point.reference.pressure', 0.0, 'Reference inflation pressure [Pa].',
           low=0.0),
        _f('operating_point.reference.speed', 0.0, 'Reference speed [m/s].', low=0.0),
        _f('operating_point.reference.temperature', 0.0, 'Reference temperature [K].',
           low=0.0),
    ]
    units = {'cornering_stiffness': 'N/rad', 'longitudinal_stiffness': 'N',
             'trail': 'm', 'overturning_arm': 'm', 'camber_stiffness': 'N/rad',
             'friction': '-'}
    for var, per in (('pressure', 'Pa'), ('speed', 'm/s'), ('temperature', 'K')):
        names = _SENSITIVE + (('friction',) if var == 'speed' else ())
        for q in names:
            fields.append(_f(f'operating_point.{var}.{q}', 0.0,
                             f'd({q})/d({var}), eq 1-2 [{units[q]} per {per}].'))
    return tuple(fields)


SCHEMA: tuple[Field, ...] = _schema()
FIELDS: dict[str, Field] = {f.name: f for f in SCHEMA}


def _flatten(mapping: Mapping[str, Any], prefix: str = '') -> Iterator[tuple[str, Any]]:
    for key, value in mapping.items():
        if not isinstance(key, str):
            raise ParameterError(prefix + str(key), value, 'keys must be strings')
        name = prefix + key
        if isinstance(value, Mapping) and name not in FIELDS:
            yield from _flatten(value, name + '.')
        else:
            yield name, value


def _strip(name: str) -> str:
    return name[len(PREFIX):] if name.startswith(PREFIX) else name


def _unknown(name: str, value: Any) -> ParameterError:
    close = difflib.get_close_matches(name, FIELDS, n=1, cutoff=0.6)
    hint = f'; did you mean {PREFIX}{close[0]}?' if close else ''
    return ParameterError(PREFIX + name, value, 'unknown parameter' + hint)


def read_yaml(path: str | Path, what: str) -> Any:
    """Load a YAML file; ParameterError naming ``what``, the file and the problem."""
    path = Path(path)
    try:
        return yaml.safe_load(path.read_text())
    except OSError as exc:
        raise ParameterError(what, str(path), f'cannot read file: {exc.strerror}') from exc
    except yaml.YAMLError as exc:
        raise ParameterError(what, str(path), f'not valid YAML: {exc}') from exc


class _Section:
    """Attribute view of one level of the parameter tree (``params.friction.x.peak``)."""

    __slots__ = ('_values', '_prefix')

    def __init__(self, values: Mapping[str, Any], prefix: str) -> None:
        self._values = values
        self._prefix = prefix

    def __getattr__(self, attr: str) -> Any:
        name = self._prefix + attr
        if name in self._values:
            return self._values[name]
        if any(k.startswith(name + '.') for k in self._values):
            return _Section(self._values, name + '.')
        raise AttributeError(f'no parameter {PREFIX}{name}')


class TireParameters:
    """An immutable, validated parameter set of the Salaani tire model (SI units).

    Build one with :meth:`from_yaml`, :meth:`from_dict` or :func:`tire_model_ros.load_preset`;
    read values by dotted name (``p['friction.y.peak']``) or attribute
    (``p.friction.y.peak``); derive a changed copy with :meth:`replace`.
    """

    __slots__ = ('_values', '_compiled')

    def __init__(self, values: Mapping[str, Any]) -> None:
        checked = _validate(values)
        object.__setattr__(self, '_values', checked)
        object.__setattr__(self, '_compiled', None)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError('TireParameters is immutable; use replace()')

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any]) -> TireParameters:
        """Build from a mapping of parameters.

        Accepts the nested mapping (``{'tire': {...}}`` or the inner mapping), flat dotted
        names (``'tire.friction.y.peak'`` or ``'friction.y.peak'``), or a mix.
        """
        if not isinstance(mapping, Mapping):
            raise ParameterError('tire', mapping, 'must be a mapping of parameters')
        if set(mapping) == {'tire'} and isinstance(mapping['tire'], Mapping):
            mapping = mapping['tire']
        flat: dict[str, Any] = {}
        for name, value in _flatten(mapping):
            flat[_strip(name)] = value
        return cls(flat)

    @classmethod
    def from_yaml(cls, path: str | Path) -> TireParameters:
        """Read a parameter file (``tire:`` at its root)."""
        path = Path(path)
        data = read_yaml(path, 'tire')
        if not isinstance(data, Mapping) or 'tire' not in data:
            raise ParameterError('tire', str(path), "the file must have a 'tire:' mapping")
        return cls.from_dict(data['tire'])

    def replace(self, changes: Mapping[str, Any]) -> TireParameters:
        """Return a new validated set with ``changes`` (flat or nested names) applied."""
        merged = dict(self._values)
        for name, value in _flatten(changes):
            merged[_strip(name)] = value
        return TireParameters(merged)

    # -- access ---------------------------------------------------------------------------
    def __getitem__(self, name: str) -> Any:
        return self._values[_strip(name)]

    def __getattr__(self, attr: str) -> Any:
        return _Section(self._values, '').__getattr__(attr)

    def __eq__(self, other: object) -> bool:
        return isinstance(other, TireParameters) and other._values == self._values

    def __hash__(self) -> int:
        return hash(tuple(sorted(self._values.items())))

    def __repr__(self) -> str:
        return f"TireParameters(name={self._values['name']!r})"

    @property
    def name(self) -> str:
        """The tire's name."""
        return self._values['name']

    def to_flat(self) -> dict[str, Any]:
        """Dotted names (without the ``tire.`` prefix) to values; arrays as lists."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in self._values.items()}

    def to_dict(self) -> dict[str, Any]:
        """Return the nested mapping of the parameter file (what sits below ``tire:``)."""
        out: dict[str, Any] = {}
        for name, value in self.to_flat().items():
            node = out
            *parents, leaf = name.split('.')
            for p in parents:
                node = node.setdefault(p, {})
            node[leaf] = value
        return out

    def to_yaml(self, path: str | Path | None = None) -> str:
        """Return the parameter file as YAML text; also write it to ``path`` if given."""
        text = yaml.safe_dump({'tire': self.to_dict()}, sort_keys=False,
                              default_flow_style=None, width=100)
        if path is not None:
            Path(path).write_text(text)
        return text

    def compiled(self) -> Any:
        """Coefficients prepared for evaluation (computed once, cached)."""
        if self._compiled is None:
            from .load_laws import Coefficients
            object.__setattr__(self, '_compiled', Coefficients(self))
        return self._compiled


def _validate(values: Mapping[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, value in values.items():
        field = FIELDS.get(name)
        if field is None:
            raise _unknown(name, value)
        out[name] = field.check(value)
    for field in SCHEMA:
        if field.name not in out:
            if field.required:
                raise ParameterError(field.name, None, 'is required (no default)')
            out[field.name] = field.default
    for rule in _CROSS_RULES:
        rule(out)
    return {f.name: out[f.name] for f in SCHEMA}


def _load_range_rule(v: dict[str, Any]) -> None:
    lo, hi = v['load_range']
    if not 0.0 <= lo < hi:
        raise ParameterError('load_range', list(v['load_range']),
                             'must satisfy 0 <= min < max')


def _friction_limit_rule(v: dict[str, Any]) -> None:
    # Without a floor, eq 59 must keep mu*Fz -> 0 as Fz -> 0: exponent 1 + eta2 + eta1*L
    # must not go to -inf (eta1 > 0) or stay <= 0 (eta1 = 0, eta2 <= -1).
    if v['friction.load_floor'] > 0.0:
        return
    for d in ('x', 'y'):
        eta1, eta2 = v[f'friction.{d}.eta1'], v[f'friction.{d}.eta2']
        if eta1 > 0.0 or (eta1 == 0.0 and eta2 <= -1.0):
            raise ParameterError('friction.load_floor', 0.0,
                                 f'must be > 0 when friction.{d}.eta1 = {eta1:g} and '
                                 f'eta2 = {eta2:g}: eq 59 then makes mu*Fz grow without '
                                 'bound as the load goes to zero')


_CROSS_RULES: tuple[Callable[[dict[str, Any]], None], ...] = (
    _load_range_rule, _friction_limit_rule)
