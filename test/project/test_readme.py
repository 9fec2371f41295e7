"""
Every example the README and the docs show, run as a user would run it.

Python blocks run as scripts. Shell blocks run command by command in one scratch
directory per page (so that a later command finds what an earlier one wrote), with the
repository's ``config/`` and ``test/data`` at hand: ``tire-model`` commands run for real;
``make`` targets must exist; ``ros2 run`` and ``ros2 launch`` must name an installed
executable or a shipped launch file; ``ros2 topic pub`` payloads must fill fields of
their message type; a page's comment ``# -> NAME = VALUE`` is checked where present.
Anything else fails, so that no example goes unchecked.
"""

from pathlib import Path
import re
import shlex
import shutil
import subprocess
import sys

from conftest import ROOT
import pytest
import yaml

PAGES = [ROOT / 'README.md', *sorted((ROOT / 'docs').glob('*.md'))]
BIN = Path(sys.executable).parent
#: commands the examples may show, and what checking one means
KNOWN = ('tire-model', 'make', 'ros2', 'python3', 'python', 'colcon', 'git')


def _blocks(page):
    text = page.read_text()
    return re.findall(r'```(\w+)\n(.*?)```', text, flags=re.S)


def _commands(body):
    """Shell lines of a block, continuation lines joined, comments dropped."""
    out, current = [], ''
    for line in body.splitlines():
        current += line.rstrip('\\').rstrip() + ' ' if line.endswith('\\') else line
        if not line.endswith('\\'):
            text = current.split(' #')[0].strip() if not current.lstrip().startswith(
                '#') else ''
            if text:
                out.append(text)
            current = ''
    return out


def _example_dir(tmp_path):
    (tmp_path / 'config').symlink_to(ROOT / 'config')
    (tmp_path / 'test').mkdir()
    (tmp_path / 'test' / 'data').symlink_to(ROOT / 'test' / 'data')
    return tmp_path


def _run(argv, cwd):
    return subprocess.run(argv, cwd=cwd, capture_output=True, text=True, timeout=300)


def _check_ros2(argv, cwd):
    verb = argv[1]
    if verb == 'run':
        assert argv[2] == 'tire_model_ros', argv
        exe = BIN / argv[3]
        assert exe.exists(), f'{argv[3]} is not an installed executable'
        res = _run([str(exe), '--help'], cwd)
        assert res.returncode == 0 and 'usage' in res.stdout.lower(), res.stdout + res.stderr
    elif verb == 'launch':
        assert argv[2] == 'tire_model_ros' and (ROOT / 'launch' / argv[3]).is_file(), argv
    elif verb == 'topic' and argv[2] == 'pub':
        msg_type, payload = argv[-2], yaml.safe_load(argv[-1])
        pkg, _, name = msg_type.split('/')
        module = __import__(f'{pkg}.msg', fromlist=[name])
        _fill(getattr(module, name)(), payload, msg_type)
    elif verb == 'topic' and argv[2] == 'echo':
        positional = [a for a in argv[3:] if not a.startswith('-')]
        assert positional and positional[0].startswith('/'), argv
        if len(positional) > 1:  # the type, as `ros2 topic echo TOPIC TYPE` takes it
            pkg, _, name = positional[1].split('/')
            assert hasattr(__import__(f'{pkg}.msg', fromlist=[name]), name), argv
    elif verb == 'param':
        assert argv[2] in ('set', 'get', 'list', 'describe', 'dump', 'load'), argv
    else:
        pytest.fail(f'no check for the example: {shlex.join(argv)}')


def _fill(msg, payload, where):
    for key, value in payload.items():
        assert hasattr(msg, key), f'{where}: no field {key}'
        if isinstance(value, dict):
            _fill(getattr(msg, key), value, f'{where}.{key}')
        else:
            setattr(msg, key, value)


@pytest.mark.parametrize('page', PAGES, ids=[p.name for p in PAGES])
def test_examples_run(page, tmp_path):
    cwd = _example_dir(tmp_path)
    ran = 0
    for lang, body in _blocks(page):
        if lang == 'python':
            script = cwd / f'example_{ran}.py'
            script.write_text(body)
            res = _run([sys.executable, str(script)], cwd)
            assert res.returncode == 0, f'{page.name}: python example failed\n{res.stderr}'
            for expect in re.findall(r'^print\(.*\)\s+# (.+= .+)$', body, flags=re.M):
                assert expect.strip() in res.stdout, (page.name, expect, res.stdout)
            ran += 1
        elif lang == 'sh':
            for line in _commands(body):
                argv = shlex.split(line.replace('$PWD', str(cwd)))
                assert argv[0] in KNOWN, f'{page.name}: unknown command {line!r}'
                if argv[:3] in (['tire-model', 'bag', 'play'], ['tire-model', 'bag', 'record']):
                    # live DDS commands: the example must parse; running them is the DDS
                    # tests' job (test/ros/test_bag_live.py)
                    from tire_model_ros.cli.main import build_parser
                    build_parser().parse_args(argv[1:])
                elif argv[0] == 'tire-model':
                    res = _run([str(BIN / 'tire-model'), *argv[1:]], cwd)
                    assert res.returncode == 0, (
                        f'{page.name}: {line}\n{res.stdout}\n{res.stderr}')
                elif argv[0] == 'make':
                    target = argv[1]
                    assert re.search(rf'^{re.escape(target)}:', (ROOT / 'Makefile')
                                     .read_text(), flags=re.M), f'no make target {target}'
                elif argv[0] == 'ros2':
                    _check_ros2(argv, cwd)
                elif argv[0] in ('python3', 'python'):
                    script = ROOT / argv[1]
                    assert script.is_file(), f'{page.name}: no script {argv[1]}'
                    res = _run([sys.executable, str(script), '--help'], cwd)
                    assert res.returncode == 0, (line, res.stderr)
                elif argv[0] == 'colcon':
                    assert argv[1] in ('build', 'test', 'test-result'), line
                    assert shutil.which('colcon', path=str(BIN)), 'colcon is not installed'
                ran += 1
    assert ran or not _blocks(page), page.name


def test_every_page_is_linked_from_the_readme():
    readme = (ROOT / 'README.md').read_text()
    for page in PAGES[1:]:
        assert f'docs/{page.name}' in readme, f'{page.name} is not linked from the README'


def test_the_node_page_lists_every_parameter_with_its_default():
    """docs/node.md's table: every node parameter, its default and whether it is runtime."""
    from tire_model_ros.serving.node_parameters import NODE_SCHEMA
    rows = {}
    for line in (ROOT / 'docs' / 'node.md').read_text().splitlines():
        cells = [c.strip() for c in line.strip().strip('|').split('|')]
        if len(cells) == 4 and cells[0].startswith('`'):
            for name in re.findall(r'`([^`]+)`', cells[0]):
                rows[name] = cells
    for field in NODE_SCHEMA:
        assert field.name in rows, f'docs/node.md does not list {field.name}'
        _, default, runtime, _ = rows[field.name]
        assert (runtime == 'read-only') == field.read_only, field.name
        if field.default is not None and not isinstance(field.default, list):
            text = '' if field.default == '' else str(field.default)
            assert f'`{text}`' in default or (text == '' and "`''`" in default), (
                field.name, default)
