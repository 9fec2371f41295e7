"""
The tire parameter container: one validated, immutable set of one model's parameters.

A :class:`TireParameters` holds the values of one tire model's schema
(:mod:`tire_model_ros.core.model`), checked field by field and across fields by the
model. Every quantity is in SI units. Names are dotted paths below the ``tire`` key of a
parameter file (``friction.y.peak``); with the ``tire.`` prefix they are the ROS
parameters of the node (``tire.friction.y.peak``), and error messages use that spelling.

A parameter file is YAML with one ``tire:`` mapping; its ``model:`` key names the model
(``salaani`` when absent).
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
from typing import Any

import yaml

from . import registry
from .errors import ParameterError
from .model import TireModel
from .yaml_files import read_yaml

PREFIX = 'tire.'
#: The model of a parameter set that does not name one.
DEFAULT_MODEL = 'salaani'
#: The key of a tire file that names the model (not a parameter of any model).
MODEL_KEY = 'model'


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
    """
    An immutable, validated parameter set of one tire model (SI units).

    Build one with :meth:`from_yaml`, :meth:`from_dict` or :func:`tire_model_ros.load_preset`;
    read values by dotted name (``p['friction.y.peak']``) or attribute
    (``p.friction.y.peak``); derive a changed copy with :meth:`replace`. ``model`` is the
    registered model (or its name) whose schema the values follow; ``coefficients`` are
    the model's coefficients of the set, prepared when it is built; ``warnings`` says what
    is physical but unusual about it (one line each).
    """

    __slots__ = ('model', 'coefficients', 'warnings', '_values', '_backward', '_mounted',
                 '_base')

    def __init__(self, values: Mapping[str, Any], model: str | TireModel = DEFAULT_MODEL
                 ) -> None:
        tire_model = registry.get(model) if isinstance(model, str) else model
        checked = tire_model.schema.validate(values)
        tire_model.check(checked)
        object.__setattr__(self, 'model', tire_model)
        object.__setattr__(self, '_values', checked)
        # the model's coefficients, prepared once: every evaluation reads them
        object.__setattr__(self, 'coefficients', tire_model.coefficients(checked))
        object.__setattr__(self, 'warnings', tuple(tire_model.warnings(checked)))
        object.__setattr__(self, '_backward', None)
        object.__setattr__(self, '_mounted', {})
        object.__setattr__(self, '_base', self)

    @property
    def backward_coefficients(self) -> Any:
        """Return the coefficients of the tire rolling backwards (prepared on first use)."""
        if self._backward is None:
            object.__setattr__(self, '_backward',
                               self.model.backward_coefficients(self._values))
        return self._backward

    def mounted(self, side: str) -> TireParameters:
        """
        Return the tire as mounted on a wheel of ``side`` (prepared on first use).

        ``side`` is ``'left'``, ``'right'`` or ``'center'``; the model's
        :meth:`.model.TireModel.mounted_changes` say what follows the side (the conicity,
        a Magic Formula tyre's mirror image by its ``TYRESIDE``). The set itself when
        nothing changes. A mounted set mounts from the set it came from, never twice.
        """
        base = self._base
        mounted = base._mounted.get(side)
        if mounted is None:
            changes = base.model.mounted_changes(base._values, side)   # ValueError: side
            mounted = base.replace(changes) if changes else base
            object.__setattr__(mounted, '_base', base)
            base._mounted[side] = mounted
        return mounted

    @property
    def mirrored(self) -> bool:
        """Return True if this set is the mirror image of the tire as read (a side's)."""
        return self.model.mirrored(self._values, self._base._values)

    def __setattr__(self, name: str, value: Any) -> None:
        raise AttributeError('TireParameters is immutable; use replace()')

    # -- construction ---------------------------------------------------------------------
    @classmethod
    def from_dict(cls, mapping: Mapping[str, Any], model: str | None = None
                  ) -> TireParameters:
        """
        Build from a mapping of parameters.

        Accepts the nested mapping (``{'tire': {...}}`` or the inner mapping), flat dotted
        names (``'tire.friction.y.peak'`` or ``'friction.y.peak'``), or a mix. A
        ``model`` key (or the ``model`` argument) names the model.
        """
        if not isinstance(mapping, Mapping):
            raise ParameterError('tire', mapping, 'must be a mapping of parameters')
        if set(mapping) == {'tire'} and isinstance(mapping['tire'], Mapping):
            mapping = mapping['tire']
        body = dict(mapping)
        named = body.pop(MODEL_KEY, None)
        if named is None:
            named = body.pop(PREFIX + MODEL_KEY, None)
        if named is not None and model is not None and named != model:
            raise ParameterError(PREFIX + MODEL_KEY, named, f'contradicts model {model!r}')
        tire_model = registry.get(model or named or DEFAULT_MODEL)
        schema = tire_model.schema
        flat = {schema.strip(name): value for name, value in schema.flatten(body)}
        return cls(flat, tire_model)

    @classmethod
    def from_file(cls, path: str | Path) -> TireParameters:
        """Read a tire file: YAML (``tire:`` at its root), or a kind a model registered."""
        path = Path(path)
        read = registry.reader(path.suffix)
        return cls.from_yaml(path) if read is None else read(path)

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
        schema = self.model.schema
        merged = dict(self._values)
        for name, value in schema.flatten(changes):
            merged[schema.strip(name)] = value
        return TireParameters(merged, self.model)

    # -- access ---------------------------------------------------------------------------
    def __getitem__(self, name: str) -> Any:
        return self._values[self.model.schema.strip(name)]

    def __getattr__(self, attr: str) -> Any:
        return _Section(self._values, '').__getattr__(attr)

    def __eq__(self, other: object) -> bool:
        return (isinstance(other, TireParameters) and other.model is self.model
                and other._values == self._values)

    def __hash__(self) -> int:
        return hash((self.model.name, tuple(sorted(self._values.items()))))

    def __repr__(self) -> str:
        return f"TireParameters(model={self.model.name!r}, name={self._values['name']!r})"

    @property
    def name(self) -> str:
        """Return the tire's name."""
        return self._values['name']

    @property
    def load_range(self) -> tuple[float, float]:
        """Return the [min, max] loads [N] the parameters were identified over."""
        return self.model.load_range(self._values)

    def describe(self) -> list[tuple[str, str]]:
        """Return the model's labelled lines about this set (a version, a mode, ...)."""
        return self.model.describe(self._values)

    @property
    def model_name(self) -> str:
        """Return the name of the tire model these parameters are for."""
        return self.model.name

    def to_flat(self) -> dict[str, Any]:
        """Dotted names (without the ``tire.`` prefix) to values; arrays as lists."""
        return {k: list(v) if isinstance(v, tuple) else v for k, v in self._values.items()}

    def to_dict(self) -> dict[str, Any]:
        """
        Return the nested mapping of the parameter file (what sits below ``tire:``).

        Its first key is ``model``.
        """
        out: dict[str, Any] = {MODEL_KEY: self.model.name}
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
