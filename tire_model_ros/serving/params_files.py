"""
ROS params files, read as rcl reads them, free of ROS.

The offline replay reads a node's params file with :func:`load_params_file`, so it is
configured exactly as the node given that file.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path
import re
from typing import Any

from .node_parameters import DEFAULT_NODE_NAME
from ..core.errors import ParameterError
from ..core.yaml_files import read_yaml


def _flatten(mapping: Mapping[str, Any], prefix: str = '') -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in mapping.items():
        name = f'{prefix}{key}'
        if isinstance(value, Mapping):
            out.update(_flatten(value, name + '.'))
        else:
            out[name] = value
    return out


def fully_qualified(node_name: str, namespace: str = '') -> str:
    """Return ``/namespace/node_name`` (a name already starting with ``/`` is kept)."""
    if node_name.startswith('/'):
        return node_name
    ns = namespace.strip('/')
    return f'/{ns}/{node_name}' if ns else f'/{node_name}'


def _matches(key: str, fqn: str) -> bool:
    """
    Tell whether a params-file section ``key`` applies to the node ``fqn``, as in rcl.

    A key without a leading ``/`` is taken from the root; ``*`` stands for one name token
    and ``**`` for any number of them (none included).
    """
    pattern = key if key.startswith('/') else '/' + key
    regex = ''.join('(?:/[^/]+)*' if token == '**' else '/[^/]+' if token == '*'
                    else '/' + re.escape(token) for token in pattern.strip('/').split('/'))
    return re.fullmatch(regex, fqn) is not None


def sections_for(data: Mapping[str, Any], fqn: str) -> list[str]:
    """
    Return the keys of ``data`` whose ``ros__parameters`` apply to node ``fqn``.

    In the order they apply: the most general first (``/**``), the node's own name last,
    so that a more specific section overrides a more general one.
    """
    keys = [k for k, v in data.items() if isinstance(k, str) and isinstance(v, Mapping)
            and isinstance(v.get('ros__parameters'), Mapping) and _matches(k, fqn)]
    return sorted(keys, key=lambda k: (-k.count('**'), -k.count('*')))


def read_params_file(path: str | Path) -> Mapping[str, Any]:
    """Read a params file: a mapping of node names (ParameterError otherwise)."""
    data = read_yaml(path, 'params_file')
    if not isinstance(data, Mapping):
        raise ParameterError('params_file', str(path), 'must be a mapping of node names')
    return data


#: How a user picks the node a params file configures: the node's remap, the replay's option.
NODE_REMAP = '--ros-args -r __node:={}'
REPLAY_NODE = '--node {}'


def section_nodes(data: Mapping[str, Any]) -> list[str]:
    """Return the node names the sections of a params file name (no wildcards), in order."""
    out = []
    for key in data:
        name = str(key).rstrip('/').rsplit('/', 1)[-1]
        if name and '*' not in name and name not in out:
            out.append(name)
    return out


def no_section_error(path: str | Path, data: Mapping[str, Any], fqn: str,
                     pick: str = NODE_REMAP) -> ParameterError:
    """
    Return the error for a params file with no section for node ``fqn``.

    When the file names other nodes, the fix is first to be one of them (``pick``, with
    ``{}`` for the name: the node's remap or the replay's ``--node``), then to rename.
    """
    base = fqn.rsplit('/', 1)[-1]
    nodes = section_nodes(data)
    be = ('; to be one of its nodes, pass ' + ' or '.join(pick.format(n) for n in nodes)
          if nodes else '')
    return ParameterError('params_file', str(path),
                          f'has no section for node {fqn} (sections: '
                          f'{", ".join(map(str, data)) or "none"}){be}; or name the node as '
                          f"'{fqn}:' or '/**/{base}:', or use '/**:' for every node")


def load_params_file(path: str | Path, node_name: str = DEFAULT_NODE_NAME,
                     namespace: str = '', pick: str = NODE_REMAP) -> dict[str, Any]:
    """
    Read the flat parameters a ROS params file gives the node ``node_name``.

    Sections apply as rcl applies them (:func:`sections_for`). ParameterError if the file
    has none for the node; its fix names ``pick`` (:func:`no_section_error`).
    """
    data = read_params_file(path)
    fqn = fully_qualified(node_name, namespace)
    keys = sections_for(data, fqn)
    if not keys:
        raise no_section_error(path, data, fqn, pick)
    values: dict[str, Any] = {}
    for key in keys:
        values.update(_flatten(data[key]['ros__parameters']))
    return values
