"""flake8 over the package: ament_flake8 in a ROS install, plain flake8 elsewhere."""

import subprocess
import sys

from conftest import ROOT
import pytest


@pytest.mark.flake8
@pytest.mark.linter
def test_flake8():
    try:
        from ament_flake8.main import main_with_errors
    except ImportError:
        res = subprocess.run([sys.executable, '-m', 'flake8', 'tire_model_ros', 'test',
                              'scripts', 'benchmarks', 'launch', 'setup.py'],
                             cwd=ROOT, capture_output=True, text=True)
        assert res.returncode == 0, res.stdout + res.stderr
        return
    rc, errors = main_with_errors(argv=[str(ROOT / d) for d in
                                        ('tire_model_ros', 'test', 'scripts', 'launch')])
    assert rc == 0, f'Found {len(errors)} code style errors / warnings:\n' + '\n'.join(errors)
