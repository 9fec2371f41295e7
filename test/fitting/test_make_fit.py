"""``make fit`` twice in a row: a make target may overwrite its own outputs (issue 22, 2.7)."""

from pathlib import Path
import subprocess
import sys

from conftest import ROOT

VENV = Path(sys.executable).parent.parent


def test_make_fit_runs_twice(tmp_path):
    """The target's commands, as make gives them, run twice in a scratch directory."""
    res = subprocess.run(['make', '-n', '-o', f'{VENV}/.installed-stamp', 'fit',
                          f'VENV={VENV}'], cwd=ROOT, capture_output=True, text=True,
                         timeout=60, check=True)
    commands = [c for c in res.stdout.replace('\\\n', ' ').splitlines()
                if 'tire-model' in c or c.startswith('mkdir')]
    assert sum('tire-model' in c for c in commands) == 3, commands
    for run in (1, 2):
        for command in commands:
            done = subprocess.run(['bash', '-c', command], cwd=tmp_path, capture_output=True,
                                  text=True, timeout=300)
            assert done.returncode == 0, (run, command, done.stderr)
    assert (tmp_path / 'out' / 'fitted.yaml').is_file()
    assert (tmp_path / 'out' / 'fit_plots').is_dir()
