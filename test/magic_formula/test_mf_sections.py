"""
A ``.tir`` file that lacks whole force sections, and what the reader's warnings say.

Issue 21 item 6: the first 9 kB of a real MF 6.2 file (no longitudinal, lateral or
aligning section) loaded and gave the example tyre's forces; it is refused in one line
naming the section. A file without the optional Mx/My sections (real Pac2002 files)
loads with a warning naming the section. ``[VERTICAL] Q_FZ1`` and Adams' ``QFZ1`` are
known names. The warnings reach every command (``eval`` on stderr), and ``--describe``
never tells its reader to run ``--describe`` (issue 22 item 2.13).
"""

import re
import shutil
import subprocess
import sys

from conftest import ROOT
import pytest
from tire_model_ros import load_tire, ParameterError

TIR = ROOT / 'test' / 'data' / 'magic_formula' / 'tir'
CHRONO = ROOT / 'test' / 'data' / 'magic_formula' / 'chrono'


def run(*args):
    exe = shutil.which('tire-model') or shutil.which('tire-model', path=str(
        __import__('pathlib').Path(sys.executable).parent))
    return subprocess.run([exe, *args], capture_output=True, text=True, timeout=60)


@pytest.fixture()
def truncated(tmp_path):
    path = tmp_path / 'trunc.tir'
    path.write_bytes((TIR / 'MagicFormula62_Parameters.tir').read_bytes()[:9000])
    return path


def test_a_file_without_its_force_sections_is_refused(truncated):
    with pytest.raises(ParameterError, match=r'\[LONGITUDINAL_COEFFICIENTS\] is missing'):
        load_tire(str(truncated))
    out = run('eval', '--tire', str(truncated), '--fz', '3000', '--alpha-deg', '3')
    assert out.returncode == 2 and out.stdout == ''
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and '[LONGITUDINAL_COEFFICIENTS] is missing' in lines[0]
    assert '[LATERAL_COEFFICIENTS]' in lines[0] and '[ALIGNING_COEFFICIENTS]' in lines[0]


@pytest.mark.parametrize('section', ['LONGITUDINAL_COEFFICIENTS', 'LATERAL_COEFFICIENTS',
                                     'ALIGNING_COEFFICIENTS'])
def test_each_required_section_is_named(tmp_path, section):
    text = (TIR / 'MagicFormula61_Parameters.tir').read_text()
    start = text.index(f'[{section}]')
    end = re.compile(r'^\s*\[', re.M).search(text, start + 1).start()   # next header
    path = tmp_path / 'cut.tir'
    path.write_text(text[:start] + text[end:])
    with pytest.raises(ParameterError, match=rf'\[{section}\] is missing:'):
        load_tire(str(path))


def test_the_optional_sections_default_with_a_warning():
    tire = load_tire(str(CHRONO / 'sedan__tire__Sedan_Pac02Tire.tir'))
    assert any('[OVERTURNING_COEFFICIENTS] is missing' in w for w in tire.warnings)
    full = load_tire(str(TIR / 'MagicFormula61_Parameters.tir'))
    assert not any('is missing' in w for w in full.warnings)


def test_q_fz1_and_qfz1_are_known_names(tmp_path):
    text = (TIR / 'MagicFormula61_Parameters.tir').read_text()
    path = tmp_path / 'qfz.tir'
    path.write_text(text.replace('[VERTICAL]', '[VERTICAL]\nQ_FZ1 = 11.0\nQFZ1 = 12.0', 1))
    tire = load_tire(str(path))
    assert not [w for w in tire.warnings if 'FZ1' in w], tire.warnings


def test_warnings_reach_eval_and_describe_points_at_its_own_line():
    path = str(TIR / 'MagicFormula52_Parameters.tir')
    table = run('eval', '--tire', path, '--fz', '3000')
    assert table.returncode == 0
    assert 'warning: ' in table.stderr and 'coefficients are not in the file' in table.stderr
    described = run('eval', '--tire', path, '--describe')
    warnings = [w for w in described.stdout.splitlines() if w.startswith('warning:')]
    assert warnings and not [w for w in warnings if '--describe' in w]
    assert any("the 'defaulted' line above" in w for w in warnings)
    assert described.stderr == ''
