"""
Reading YAML files: tire files, params files, vehicle files.

One reader, so that every file gets the same checks and the same error: a
:class:`.errors.ParameterError` naming what the file was for, the file and the problem,
in one line. A parameter file is small: files larger than :data:`MAX_BYTES`, text that is
not UTF-8, nesting deeper than :data:`MAX_DEPTH` and aliases that would expand the
document beyond :data:`MAX_NODES` nodes (a "billion laughs") are refused before anything
is built from them.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import yaml

from .errors import ParameterError
from .files import FileRefused, read_regular_file

#: Largest YAML file read [bytes] (the shipped tire files are about 3 kB).
MAX_BYTES = 1_000_000
#: Most nodes a document may expand to, aliases counted as often as they are used.
MAX_NODES = 100_000
#: Deepest nesting of mappings and sequences.
MAX_DEPTH = 64


def _expanded_size(root: yaml.Node) -> int:
    """Nodes of the document with every alias expanded, and its depth (iteratively)."""
    sizes: dict[int, int] = {}
    stack: list[tuple[yaml.Node, int, bool]] = [(root, 1, False)]
    while stack:
        node, depth, done = stack.pop()
        if depth > MAX_DEPTH:
            raise ValueError(f'nested deeper than {MAX_DEPTH} levels')
        if id(node) in sizes:
            continue
        children = _children(node)
        if done or not children:
            total = 1 + sum(sizes[id(c)] for c in children)
            if total > MAX_NODES:
                raise ValueError(f'expands to more than {MAX_NODES} nodes through its '
                                 'aliases')
            sizes[id(node)] = total
            continue
        stack.append((node, depth, True))
        stack.extend((c, depth + 1, False) for c in children if id(c) not in sizes)
    return sizes[id(root)]


def _children(node: yaml.Node) -> list[yaml.Node]:
    if isinstance(node, yaml.SequenceNode):
        return list(node.value)
    if isinstance(node, yaml.MappingNode):
        return [n for pair in node.value for n in pair]
    return []


def parse_yaml(text: str, what: str, source: str) -> Any:
    """Parse YAML text with the limits above; ParameterError naming ``what`` and ``source``."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
        if root is None:
            return None
        _expanded_size(root)
        return yaml.safe_load(text)
    except yaml.YAMLError as exc:
        detail = ' '.join(str(exc).split())
        raise ParameterError(what, source, f'not valid YAML: {detail}') from None
    except (ValueError, RecursionError) as exc:
        reason = str(exc) if isinstance(exc, ValueError) else 'nested too deeply'
        raise ParameterError(what, source, f'refused: the YAML {reason}') from None


def read_yaml(path: str | Path, what: str) -> Any:
    """Load a YAML file; ParameterError naming ``what``, the file and the problem."""
    path = Path(path)
    try:
        data = read_regular_file(path, MAX_BYTES)
    except FileRefused as exc:
        rule = ('cannot read file: Is a directory' if exc.reason == 'Is a directory'
                else f'refused: {exc.reason}')
        raise ParameterError(what, str(path), rule) from None
    except OSError as exc:
        raise ParameterError(what, str(path),
                             f'cannot read file: {exc.strerror or exc}') from None
    if b'\x00' in data:
        raise ParameterError(what, str(path), 'not a text file (it holds NUL bytes: '
                             'binary, or UTF-16; save it as UTF-8)')
    try:
        text = data.decode('utf-8-sig')
    except UnicodeDecodeError as exc:
        raise ParameterError(what, str(path), f'not UTF-8 text (byte {exc.start}): save '
                             'it as UTF-8') from None
    return parse_yaml(text, what, str(path))
