"""
A large tire file set at runtime is read aside: the wheels are not kept waiting (issue 23).

A 200 kB ``.tir`` of unknown keys used to block the node's executor for 17.6 s (3,000 of
3,559 states got no answer). A file above ``ros/tire_loading.SYNC_BYTES`` is now checked
in the on-set callback for what needs no parsing, accepted, and read on a worker thread;
the node goes on publishing (its diagnostics keep coming) until the new tire is swapped
in, and an invalid one puts the parameter back with the reason in the diagnostics.
"""

import time

from fixtures import mf_data as D
from fixtures.ros_harness import Driver, NodeProcess, set_parameters, write_params
import pytest

pytestmark = pytest.mark.ros
rclpy = pytest.importorskip('rclpy')
WHEELS = ['front_left']
NAME = 'aside'
TIR = D.tir_path('MagicFormula62_Parameters')


def _big(path, tail=''):
    text = TIR.read_text() + '[EXTRA]\n' + ''.join(f'X{k:06d} = 1\n' for k in range(140_000))
    path.write_text(text + tail)
    return path


def _last_change(drv, after, text, timeout=60.0):
    """Return the arrival times of the node's reports after ``after`` until one says ``text``."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        arrived = [t for t, arr in drv.diagnostics if t >= after
                   and any(st.name.startswith(f'{NAME}:') for st in arr.status)]
        found = [t for t, arr in drv.diagnostics if t >= after and any(
            kv.key == 'last_change' and text in kv.value for st in arr.status
            for kv in st.values)]
        if found:
            return [t for t in arrived if t < found[0]]
        drv.spin_until(lambda: False, 0.05)
    raise AssertionError(f'no report saying {text!r}')


def test_a_large_tire_file_is_read_aside_and_an_invalid_one_put_back(ros, tmp_path):
    params = write_params(tmp_path / 'p.yaml', NAME, NAME, wheels=WHEELS, tire_file=str(TIR),
                          diagnostics_period=0.1)
    proc = NodeProcess(params, NAME, namespace=NAME)
    try:
        drv = Driver(*ros, WHEELS, namespace=NAME)
        drv.wait_matched()
        big = _big(tmp_path / 'big.tir')
        (res,) = set_parameters(ros, f'{NAME}/{NAME}', {'tire_file': str(big)})
        answered = time.monotonic()
        assert res.successful, res.reason
        between = _last_change(drv, answered, f'tire re-based on {big}')
        # the executor went on while the file was read: reports came in between
        assert len(between) >= 2, between
        bad = _big(tmp_path / 'bad.tir', '[MODEL]\nFITTYP = 7\n')   # refused at the end
        (res,) = set_parameters(ros, f'{NAME}/{NAME}', {'tire_file': str(bad)})
        assert res.successful, res.reason
        _last_change(drv, time.monotonic(), 'rejected after reading the file')
        (value,) = _string_parameter(ros, 'tire_file')
        assert value == str(big)
        fifo = tmp_path / 'fifo.tir'
        import os
        os.mkfifo(fifo)
        (res,) = set_parameters(ros, f'{NAME}/{NAME}', {'tire_file': str(fifo)})
        assert not res.successful and 'not a regular file' in res.reason, res.reason
    finally:
        code = proc.stop()
    assert code == 0, proc.output()


def _string_parameter(ros, name):
    from fixtures.ros_harness import call_parameters
    answer = call_parameters(ros, f'{NAME}/{NAME}', lambda c: c.get_parameters([name]))
    return [v.string_value for v in answer.values]
