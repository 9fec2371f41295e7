"""
The layers of the package, read off its import graph.

Every import of every module (at module level and inside functions) is resolved to the
module it names. A module may import its own layer and the layers below it, never a
sibling layer or one above; the layers above the models reach a model only through the
registry; nothing below the rclpy layer imports rclpy; and the graph has no cycle.
"""

import ast
from pathlib import Path

from conftest import ROOT
import pytest

PACKAGE = ROOT / 'tire_model_ros'
#: layer (first folder below the package) -> rank; imports go to lower ranks only
RANKS = {'core': 0, 'salaani': 1, 'magic_formula': 1, 'io': 1, 'wheel': 1, 'transient': 2,
         'serving': 3, 'ros': 4, 'fitting': 5, 'plots': 6, 'demo': 7, 'cli': 8}
MODELS = ('salaani', 'magic_formula')
#: layers that may import a model folder directly (the fitter identifies Salaani's model)
MAY_IMPORT_MODELS = ('fitting',)
ROS = ('rclpy', 'geometry_msgs', 'diagnostic_msgs', 'rcl_interfaces', 'nav_msgs',
       'rosgraph_msgs', 'std_msgs', 'builtin_interfaces')
ROS_LAYERS = ('ros', 'demo', 'cli')   # cli reaches rclpy only through ros (lazily)


def _modules():
    for path in sorted(PACKAGE.rglob('*.py')):
        rel = path.relative_to(ROOT).with_suffix('')
        parts = list(rel.parts)
        if parts[-1] == '__init__':
            parts.pop()
            is_pkg = True
        else:
            is_pkg = False
        yield '.'.join(parts), path, is_pkg


def _imports(name, path, is_pkg):
    """Return the modules (absolute names) that the module ``name`` imports."""
    tree = ast.parse(path.read_text())
    package = name if is_pkg else name.rpartition('.')[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split('.')
                base = base[:len(base) - node.level + 1]
                mod = '.'.join(base + ([node.module] if node.module else []))
            else:
                mod = node.module
            out.add(mod)
            for alias in node.names:  # 'from . import x' may name a submodule
                out.add(f'{mod}.{alias.name}')
    return out


MODULES = {name: (path, is_pkg) for name, path, is_pkg in _modules()}
GRAPH = {name: {m for m in _imports(name, *MODULES[name]) if m in MODULES}
         for name in MODULES}
EXTERNAL = {name: {m.split('.')[0] for m in _imports(name, *MODULES[name])
                   if not m.startswith('tire_model_ros')} for name in MODULES}


def _layer(module):
    parts = module.split('.')
    return parts[1] if len(parts) > 1 else None   # None: the package root (the API)


def test_every_module_belongs_to_a_layer():
    for module in MODULES:
        layer = _layer(module)
        assert layer is None or layer in RANKS, f'{module}: not in a known layer'


@pytest.mark.parametrize('module', sorted(m for m in MODULES if _layer(m)))
def test_imports_point_downwards(module):
    layer = _layer(module)
    for target in GRAPH[module]:
        other = _layer(target)
        assert other is not None, f'{module} imports the package root {target}'
        assert other == layer or RANKS[other] < RANKS[layer], (
            f'{module} ({layer}, rank {RANKS[layer]}) imports {target} ({other}, rank '
            f'{RANKS[other]}): only its own layer and lower ones')
        if other in MODELS and other != layer:
            assert layer in MAY_IMPORT_MODELS, (
                f'{module} imports the model module {target}: go through the registry')


@pytest.mark.parametrize('module', sorted(m for m in MODULES if _layer(m)))
def test_rclpy_only_in_the_ros_layers(module):
    if _layer(module) in ROS_LAYERS:
        return
    assert not (EXTERNAL[module] & set(ROS)), (
        f'{module} imports {sorted(EXTERNAL[module] & set(ROS))}')


def test_the_core_imports_numpy_and_yaml_only():
    allowed = {'numpy', 'yaml', '__future__', 'collections', 'dataclasses', 'difflib',
               'math', 'os', 'pathlib', 'typing', 'ament_index_python', 'abc', 're',
               'tempfile', 'importlib', 'stat', 'array'}
    for module in MODULES:
        if _layer(module) in ('core',) + MODELS:
            assert EXTERNAL[module] <= allowed, (module, EXTERNAL[module] - allowed)


def test_the_node_holds_no_physics():
    node = GRAPH['tire_model_ros.ros.node']
    assert not any(_layer(m) in MODELS for m in node)
    assert 'tire_model_ros.core.evaluation' not in node


def test_no_import_cycles():
    """Depth-first search for a back edge; the error names the cycle."""
    state = {}
    stack = []

    def visit(m):
        state[m] = 'open'
        stack.append(m)
        for n in sorted(GRAPH[m]):
            if n == m or _is_parent(n, m):
                continue  # a module importing its own package runs it first: no cycle
            if state.get(n) == 'open':
                cycle = stack[stack.index(n):] + [n]
                raise AssertionError('import cycle: ' + ' -> '.join(cycle))
            if n not in state:
                visit(n)
        stack.pop()
        state[m] = 'done'

    for m in sorted(MODULES):
        if m not in state:
            visit(m)


def _is_parent(pkg, module):
    return module.startswith(pkg + '.')


def test_the_graph_is_not_empty():
    """Guard the checks above against an import walker that finds nothing."""
    assert len(MODULES) > 40
    assert 'tire_model_ros.core.parameters' in GRAPH['tire_model_ros.serving.assembly']
    assert 'tire_model_ros.serving.assembly' in GRAPH['tire_model_ros.ros.node']
    assert Path(MODULES['tire_model_ros.core.schema'][0]).name == 'schema.py'


def _rclpy_node_private_names():
    """Return the private attributes and methods rclpy's Node defines (from its source)."""
    import importlib.util
    spec = importlib.util.find_spec('rclpy.node')
    if spec is None or spec.origin is None:
        pytest.skip('rclpy is not installed')
    tree = ast.parse(Path(spec.origin).read_text())
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                and node.value.id == 'self' and node.attr.startswith('_') \
                and not node.attr.startswith('__'):
            names.add(node.attr)
        elif isinstance(node, ast.FunctionDef) and node.name.startswith('_') \
                and not node.name.startswith('__'):
            names.add(node.name)
    return names


def test_the_node_uses_no_private_attribute_of_rclpy():
    """
    The tire node subclasses rclpy's Node: it neither reads nor sets rclpy's internals.

    Reading one (``_parameter_overrides``) ties the node to one rclpy release; setting one
    by accident (a helper named like an rclpy internal) breaks rclpy silently.
    """
    private = _rclpy_node_private_names()
    assert '_parameter_overrides' in private, 'rclpy.node is no longer as this test reads it'
    used = set()
    for path in (ROOT / 'tire_model_ros' / 'ros').glob('*.py'):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) \
                    and node.value.id == 'self' and node.attr in private:
                used.add(f'{path.name}: self.{node.attr}')
    assert not used, sorted(used)
