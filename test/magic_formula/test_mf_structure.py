"""
Structure of the Magic Formula package: the stages, the names they unpack, function size.

* every function in ``magic_formula/`` (the stages, the pipelines, the reader) is under
  120 lines, measured with ``ast`` (issue 24);
* each scalar stage unpacks exactly the coefficients it picked (``pick``), in order, in
  one step, and reads no other coefficient name; each array stage reads its coefficients
  as ``co.NAME`` (a local alias only as ``NAME = co.NAME``);
* ``co.picked`` holds, for every key, the values of the named coefficients.
"""

import ast
from pathlib import Path
import pickle

from fixtures import mf_data as D
import pytest
from tire_model_ros import load_tire
import tire_model_ros.magic_formula as mf
from tire_model_ros.magic_formula.coefficients import Coefficients
from tire_model_ros.magic_formula.stages import common

PACKAGE = Path(mf.__file__).resolve().parent
STAGE_FILES = sorted((PACKAGE / 'stages').glob('*.py'))
FIELDS = set(Coefficients._fields)
MAX_LINES = 120
#: the one name a stage gives a coefficient: the book's R0 for UNLOADED_RADIUS
ALIASES = {'R0': 'UNLOADED_RADIUS'}


def _functions(tree):
    return [n for n in ast.walk(tree) if isinstance(n, ast.FunctionDef)]


def _picks(tree):
    """Return {key name: [coefficient names]} of the module's ``KEY = pick('...')``."""
    picks = {}
    for node in tree.body:
        if (isinstance(node, ast.Assign) and isinstance(node.value, ast.Call)
                and isinstance(node.value.func, ast.Name) and node.value.func.id == 'pick'):
            picks[node.targets[0].id] = node.value.args[0].value.split()
    return picks


def _picked_unpacks(fn):
    """Return [(key name, [target names])] of ``(...) = co.picked[KEY]`` in ``fn``."""
    found = []
    for node in ast.walk(fn):
        if (isinstance(node, ast.Assign) and isinstance(node.value, ast.Subscript)
                and isinstance(node.value.value, ast.Attribute)
                and node.value.value.attr == 'picked'):
            target = node.targets[0]
            names = [e.id for e in target.elts] if isinstance(target, ast.Tuple) \
                else [target.id]
            found.append((node.value.slice.id, names))
    return found


def _loaded(fn):
    return {n.id for n in ast.walk(fn) if isinstance(n, ast.Name)
            and isinstance(n.ctx, ast.Load)}


def test_longest_function_is_under_120_lines():
    lengths = {}
    for path in PACKAGE.rglob('*.py'):
        for fn in _functions(ast.parse(path.read_text())):
            lengths[f'{path.relative_to(PACKAGE)}:{fn.name}'] = fn.end_lineno - fn.lineno + 1
    name, longest = max(lengths.items(), key=lambda item: item[1])
    assert longest < MAX_LINES, f'{name} has {longest} lines (at most {MAX_LINES - 1})'


def _stage_functions():
    for path in STAGE_FILES:
        tree = ast.parse(path.read_text())
        for fn in tree.body:
            if isinstance(fn, ast.FunctionDef) and not fn.name.startswith('_'):
                yield path.stem, fn, _picks(tree)


STAGES = [(stem, fn.name) for stem, fn, _ in _stage_functions() if stem != 'common']


@pytest.mark.parametrize('stem,name', STAGES, ids=[f'{s}.{n}' for s, n in STAGES])
def test_stage_unpacks_only_the_coefficients_it_uses(stem, name):
    fn, picks = next((f, p) for s, f, p in _stage_functions() if (s, f.name) == (stem, name))
    unpacks = _picked_unpacks(fn)
    read = _loaded(fn) & FIELDS
    if name.endswith('_array'):
        assert not unpacks, f'{name}: an array stage reads co.NAME, it unpacks nothing'
        aliases = {n.targets[0].id for n in ast.walk(fn) if isinstance(n, ast.Assign)
                   and isinstance(n.targets[0], ast.Name) and isinstance(n.value, ast.Attribute)
                   and n.value.attr == n.targets[0].id}
        assert read <= aliases, f'{name} reads {sorted(read - aliases)} without co.'
        return
    assert len(unpacks) <= 1, f'{name} unpacks the coefficients more than once'
    unpacked = []
    for key, names in unpacks:
        names = [ALIASES.get(n, n) for n in names]
        assert names == picks[key], f'{name}: unpacks {names}, {key} picks {picks[key]}'
        unpacked = names
    assert set(unpacked) <= FIELDS
    loaded = {ALIASES.get(n, n) for n in _loaded(fn)}
    unused = [n for n in unpacked if n not in loaded]
    assert not unused, f'{name} unpacks {unused} and never reads them'
    assert read <= set(unpacked), f'{name} reads {sorted(read - set(unpacked))} unpacked'


@pytest.mark.parametrize('stem', D.TYRES)
def test_picked_holds_the_named_coefficients(stem):
    co = load_tire(D.tir_path(stem)).coefficients
    keys = {}
    for path in STAGE_FILES:
        module = __import__(f'tire_model_ros.magic_formula.stages.{path.stem}',
                            fromlist=['_'])
        for key, names in _picks(ast.parse(path.read_text())).items():
            keys[getattr(module, key)] = names
    assert sorted(keys) == list(range(len(co.picked))) == list(range(len(common._PICKS)))
    for key, names in keys.items():
        assert common._PICKS[key] == tuple(names)
        assert co.picked[key] == tuple(getattr(co, n) for n in names), names
    assert pickle.loads(pickle.dumps(co)) == co
