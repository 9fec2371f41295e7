"""
``NPY_DISABLE_CPU_FEATURES`` really runs numpy as a lesser CPU would (issue 22, item 1).

CI runs the tests of stored floats (goldens, stored scenarios, replay, conformance) again
with numpy's SIMD level lowered (``make test-simd``). numpy ignores a name it does not know
without a word, so a misspelled level would make that leg a copy of the first: these tests
check that each level named is off, and that turning a level off changes the last bits of
numpy's transcendental functions on a CPU that has it (what a user's CPU does to them).
"""

import os
import platform
import subprocess
import sys

from fixtures.tolerances import SIMD_LEVELS
import numpy as np
import pytest

try:
    from numpy._core._multiarray_umath import __cpu_features__ as FEATURES
except ImportError:  # numpy < 2
    from numpy.core._multiarray_umath import __cpu_features__ as FEATURES

X86 = platform.machine().lower() in ('x86_64', 'amd64')
#: What the functions the models use give, bit for bit, on a vector that covers their
#: kernels' ranges; printed by a child process as hex.
PROBE = """
import numpy as np
x = np.linspace(-3.0, 3.0, 20001)
print(' '.join(f(x).tobytes().hex() for f in (np.exp, np.tanh, np.arctan, np.sin,
                                               lambda v: np.log(np.abs(v) + 0.1),
                                               lambda v: np.power(np.abs(v) + 0.1, 1.3))))
"""


def _probe(disabled):
    env = {k: v for k, v in os.environ.items() if k != 'NPY_DISABLE_CPU_FEATURES'}
    if disabled:
        env['NPY_DISABLE_CPU_FEATURES'] = disabled
    return subprocess.run([sys.executable, '-c', PROBE], env=env, capture_output=True,
                          text=True, timeout=120, check=True).stdout.split()


def test_every_level_named_in_npy_disable_cpu_features_is_off():
    named = os.environ.get('NPY_DISABLE_CPU_FEATURES', '').replace(',', ' ').split()
    if not named:
        pytest.skip('NPY_DISABLE_CPU_FEATURES is not set: this is the CPU as it is')
    for name in named:
        assert name in FEATURES, f'numpy knows no CPU feature {name!r}: it ignores it'
        assert not FEATURES[name], f'{name} is still on'


@pytest.mark.skipif(not X86, reason='the levels are x86-64 ones')
@pytest.mark.parametrize('level', SIMD_LEVELS)
def test_lowering_the_level_changes_the_last_bits_of_numpys_functions(level):
    if os.environ.get('NPY_DISABLE_CPU_FEATURES'):
        pytest.skip('this run already has a lowered level')
    if not FEATURES.get(level):
        pytest.skip(f'this CPU has no {level}')
    lowered = ' '.join(SIMD_LEVELS[:SIMD_LEVELS.index(level) + 1])
    here, there = _probe(''), _probe(lowered)
    assert len(here) == len(there) == 6
    assert here != there, f'without {lowered}, numpy computes the same bits: no other CPU'
    # ... and the same values at the suite's tolerance
    for a, b in zip(here, there):
        x, y = np.frombuffer(bytes.fromhex(a)), np.frombuffer(bytes.fromhex(b))
        np.testing.assert_allclose(x, y, rtol=1e-14, atol=1e-300)
