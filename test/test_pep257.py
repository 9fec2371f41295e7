"""Docstring style: ament_pep257 in a ROS install, plain pydocstyle elsewhere."""

import subprocess
import sys

from conftest import ROOT
import pytest


@pytest.mark.linter
@pytest.mark.pep257
def test_pep257():
    try:
        from ament_pep257.main import main
    except ImportError:
        res = subprocess.run([sys.executable, '-m', 'pydocstyle', 'tire_model_ros'],
                             cwd=ROOT, capture_output=True, text=True)
        assert res.returncode == 0, res.stdout + res.stderr
        return
    assert main(argv=[str(ROOT / 'tire_model_ros')]) == 0, 'Found code style errors / warnings'
