"""
One file-opening rule for every reader (issue 23, item 1).

A FIFO named as a tire file used to hang ``tire-model eval`` (and the node's runtime
``tire_file``) until someone wrote into it. Every reader now opens without blocking and
refuses anything that is not a regular file, at once, naming it. The checks run in a
subprocess with a timeout, so that a regression fails instead of hanging the suite.
"""

import os
from pathlib import Path
import subprocess
import sys

import pytest

BIN = Path(sys.executable).parent
READERS = {
    'yaml': ('from tire_model_ros.core.parameters import TireParameters\n'
             'TireParameters.from_file(PATH)'),
    'tir': 'from tire_model_ros import load_tire\nload_tire(PATH)',
    'csv': 'from tire_model_ros.fitting.measurements import read_csv\nread_csv(PATH)',
}
SUFFIX = {'yaml': '.yaml', 'tir': '.tir', 'csv': '.csv'}


def _clean_env():
    env = dict(os.environ)
    for name in ('_ROS_WHEELS_BOOTSTRAP_COMPLETE', 'LD_LIBRARY_PATH'):
        env.pop(name, None)
    return env


@pytest.mark.parametrize('kind', sorted(READERS))
def test_every_reader_refuses_a_fifo_at_once(tmp_path, kind):
    fifo = tmp_path / f'fifo{SUFFIX[kind]}'
    os.mkfifo(fifo)
    code = (f'PATH = {str(fifo)!r}\n' + READERS[kind].replace('\n', '\ntry:\n    ', 1)
            + '\nexcept Exception as exc:\n    print(type(exc).__name__, exc)\n')
    res = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60, env=_clean_env())
    assert res.returncode == 0, res.stderr
    assert 'not a regular file (a FIFO)' in res.stdout
    assert str(fifo) in res.stdout


def test_eval_with_a_fifo_tire_returns_with_one_line(tmp_path):
    fifo = tmp_path / 'fifo.tir'
    os.mkfifo(fifo)
    res = subprocess.run([str(BIN / 'tire-model'), 'eval', '--tire', str(fifo), '--fz',
                          '4000'], capture_output=True, text=True, timeout=60,
                         env=_clean_env())
    assert res.returncode == 2
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and 'not a regular file (a FIFO)' in lines[0], res.stderr
    assert 'Traceback' not in res.stderr


def test_a_device_and_a_directory_are_refused(tmp_path):
    from tire_model_ros.magic_formula import read_tir, TirError
    with pytest.raises(TirError, match=r'not a regular file \(a device\)'):
        read_tir('/dev/zero')
    with pytest.raises(TirError, match='Is a directory'):
        read_tir(tmp_path)


def test_a_regular_file_reads_as_before(tmp_path):
    from tire_model_ros.core.files import FileRefused, read_regular_file
    path = tmp_path / 'x.txt'
    path.write_bytes(b'abc')
    assert read_regular_file(path, 3) == b'abc'
    with pytest.raises(FileRefused, match='more than the 2 byte limit'):
        read_regular_file(path, 2)


def test_a_process_ended_at_once_mid_write_leaves_no_temporary(tmp_path):
    """
    A signal ends a program at once (ros/shutdown.end_process): no stray temporary.

    The signal is made to land between the write of the temporary and its rename.
    """
    code = ('import os, sys\n'
            'from tire_model_ros.core import files\n'
            'from tire_model_ros.ros.shutdown import end_process\n'
            'os.replace = lambda a, b: end_process(0)\n'
            f'files.write_atomically({str(tmp_path / "x.yaml")!r}, "tire: {{}}\\n" * 1000)\n'
            'sys.exit(3)\n')
    res = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60, env=_clean_env())
    assert res.returncode == 0, res.stderr
    assert list(tmp_path.iterdir()) == []
