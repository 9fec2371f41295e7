"""
The benchmark's numba candidate compiles the scalar path itself and gives its results.

``benchmarks/numba_candidate.py`` jit-compiles :func:`tire_model_ros.salaani.point.point`
as it stands: a change to the scalar path that numba cannot type (an attribute of an
object, a Python-only call) breaks the measurement silently unless a test compiles it.
"""

from pathlib import Path
import sys

import numpy as np
import pytest
from tire_model_ros import evaluate, load_preset

numba = pytest.importorskip('numba')
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / 'benchmarks'))
import numba_candidate  # noqa: E402, I100


@pytest.mark.parametrize('preset', ['goodyear_p225_60r16', 'continental_p265_70r17',
                                    'bridgestone_p255_35r18'])
def test_the_compiled_scalar_path_matches_the_numpy_path(preset):
    tire = load_preset(preset)
    rng = np.random.default_rng(3)
    n = 400
    kappa, alpha = rng.uniform(-0.4, 0.4, n), rng.uniform(-0.4, 0.4, n)
    gamma, fz = rng.uniform(-0.05, 0.05, n), rng.uniform(300.0, 12000.0, n)
    fz[:3] = (0.0, -5.0, 2e5)  # no load, a negative one, beyond FZ_MAX
    got = numba_candidate.evaluate(tire, kappa, alpha, gamma, fz, speed=25.0)
    want = evaluate(tire, kappa, alpha, gamma, fz, speed=25.0)
    for name in ('fx', 'fy', 'mx', 'mz', 'my', 'mu_x', 'mu_y'):
        if not hasattr(want, name):
            continue
        np.testing.assert_allclose(getattr(got, name), getattr(want, name), rtol=1e-12,
                                   atol=1e-9, err_msg=name)
    np.testing.assert_array_equal(got.clamped, want.clamped)
    np.testing.assert_array_equal(got.above_load_range, want.above_load_range)
