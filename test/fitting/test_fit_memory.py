"""
The fitter's memory grows with the data, not faster (issue 14, item 9).

``tire-model fit`` on 106k rows took 1.24 GB and 1.06M rows exceeded 9 GB: the rho
search of the identification built its design for every grid point at once (grid points
x rows x columns), and the CSV was held as text before it was parsed. Now the grid is
taken in blocks of a bounded size, the rows are parsed as they are read, the refinement
thins the rows above a bound, and a file beyond ``MAX_ROWS`` is refused in one line. The
measured growth (``benchmarks/fit_memory.py``) is in docs/benchmarks.md; these tests hold
the mechanisms.
"""

import tracemalloc

import numpy as np
import pytest
from tire_model_ros.fitting import identification, measurements


def _sweep(rows: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    u = rng.uniform(1e-6, 1e-4, rows)         # slip over load, as identification uses it
    s = rng.uniform(0.0, 1.0, rows)
    g = rng.normal(1.0, 0.1, rows)
    return u, s, g


def test_the_rho_search_is_exact_in_blocks(monkeypatch):
    u, s, g = _sweep(300)
    rhos = np.geomspace(*identification.RHO_RANGE, 57)
    whole = identification._grid_block(rhos, u, s, g, None)
    monkeypatch.setattr(identification, 'GRID_BLOCK_VALUES', 300 * 3 * 5)   # 5 rhos a block
    blocked = identification._grid_costs(rhos, u, s, g, None)
    np.testing.assert_allclose(blocked, whole, rtol=1e-12)
    assert blocked.shape == rhos.shape


def test_the_rho_search_memory_does_not_grow_with_rows_times_grid():
    # all at once, 2001 grid points x 20000 rows x 3 columns are 960 MB per temporary
    rows = 20000
    u, s, g = _sweep(rows)
    rhos = np.geomspace(*identification.RHO_RANGE, identification.RHO_GRID)
    tracemalloc.start()
    try:
        costs = identification._grid_costs(rhos, u, s, g, None)
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert np.all(np.isfinite(costs))
    block_bytes = identification.GRID_BLOCK_VALUES * 8
    assert peak < 12 * block_bytes, f'peak {peak / 2**20:.0f} MiB'


def test_a_file_beyond_the_row_limit_is_refused_in_one_line(tmp_path, monkeypatch):
    monkeypatch.setattr(measurements, 'MAX_ROWS', 100)
    path = tmp_path / 'big.csv'
    row = '4000,0.01,0.02,0.0,300.0,-800.0\n'
    path.write_text('fz,kappa,alpha,gamma,fx,fy\n' + row * 101)
    with pytest.raises(measurements.DataError) as err:
        measurements.read_csv(path)
    message = str(err.value)
    assert '\n' not in message and 'more than 100 rows' in message, message
    path.write_text('fz,kappa,alpha,gamma,fx,fy\n' + row * 100)
    assert len(measurements.read_csv(path, drop_bad_rows=True).fz) == 100
