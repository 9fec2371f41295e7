"""
The benchmark scripts run: each answers ``--help``, and the cheap ones run at a tiny size.

They are not tests of speed (the figures are in docs/benchmarks.md); this keeps a change
of the package's API from breaking a script unnoticed until someone measures again, as
happened once to ``wheel_state.py``. The DDS benchmarks are covered by the tests that
share their code (``test_node_memory.py`` runs ``node_throughput.py``'s source,
``test_parameter_fuzz.py`` runs ``parameter_fuzz.py``'s generator, ``test_state_fuzz.py``
``state_fuzz.py``'s).
"""

from pathlib import Path
import subprocess
import sys

import pytest

BENCHMARKS = Path(__file__).resolve().parents[2] / 'benchmarks'
PROGRAMS = sorted(p.name for p in BENCHMARKS.glob('*.py')
                  if 'def main(' in p.read_text())


def _run(*args, timeout=120):
    return subprocess.run([sys.executable, *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, cwd=BENCHMARKS.parent)


def test_every_benchmark_program_is_listed():
    assert {'core_batch.py', 'node_throughput.py', 'wheel_state.py', 'replay_speed.py',
            'serving_loop.py', 'fit_memory.py', 'fit_round_trip.py',
            'parameter_fuzz.py', 'state_fuzz.py', 'fleet.py'} <= set(PROGRAMS), PROGRAMS


@pytest.mark.parametrize('name', PROGRAMS)
def test_help_answers_without_starting(name):
    res = _run(BENCHMARKS / name, '--help', timeout=60)
    assert res.returncode == 0, res.stderr
    assert res.stdout.startswith('usage:'), res.stdout[:200]


@pytest.mark.parametrize('name, args, expect', [
    ('wheel_state.py', ['--number', '20'], 'all of it, transient slip on'),
    ('road_lookup.py', ['--number', '20', '--repeat', '1'], 'map look-up a state'),
    ('serving_loop.py', ['--number', '20'], 'WheelService.on_kinematics'),
    ('replay_speed.py', ['--seconds', '1'], 'input messages/s'),
    ('replay_speed.py', ['--seconds', '1', '--input', 'state'], 'input messages/s'),
    ('fit_memory.py', ['--rows', '2000,4000', '--no-refine'], 'growth from the first size'),
])
def test_a_tiny_run_prints_its_figures(name, args, expect):
    res = _run(BENCHMARKS / name, *args)
    assert res.returncode == 0, res.stderr[-2000:]
    assert expect in res.stdout, res.stdout[-2000:]
    assert 'nan' not in res.stdout.lower().replace('nanosec', ''), res.stdout[-2000:]
