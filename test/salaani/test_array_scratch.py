"""
The array path's reused scratch blocks: no two evaluations in flight share one.

:mod:`tire_model_ros.salaani.arrays` writes its temporaries into scratch blocks that calls
take from a pool and give back. numpy releases the GIL inside its loops, so evaluations in
two threads run interleaved: each must still give what it gives alone (the same code on
the same inputs: exact equality).
"""

import threading

import numpy as np
from tire_model_ros import evaluate
from tire_model_ros.salaani import arrays


def test_threads_evaluating_at_once_give_what_each_gives_alone(goodyear):
    rng = np.random.default_rng(5)
    n = arrays.CHUNK + 123  # two chunks, the second short
    ranges = ((-0.5, 0.5), (-0.4, 0.4), (-0.05, 0.05), (500.0, 9000.0))
    cases = [tuple(rng.uniform(lo, hi, n) for lo, hi in ranges) for _ in range(4)]
    alone = [evaluate(goodyear, *case) for case in cases]
    failures = []

    def run(i):
        for _ in range(15):
            got = evaluate(goodyear, *cases[i])
            for name in ('fx', 'fy', 'mz', 'sigma', 'mu_sliding_y'):
                if not np.array_equal(getattr(got, name), getattr(alone[i], name)):
                    failures.append((i, name))
    threads = [threading.Thread(target=run, args=(i,)) for i in range(len(cases))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert not failures
    assert len(arrays._POOL) <= 4  # the pool keeps at most four blocks


def test_a_short_call_after_a_long_one_and_back(goodyear):
    """A pooled block serves calls of any size: each gives what a fresh process would."""
    rng = np.random.default_rng(6)
    big = tuple(rng.uniform(-0.3, 0.3, arrays.CHUNK) for _ in range(3))
    fz = rng.uniform(500.0, 9000.0, arrays.CHUNK)
    first = evaluate(goodyear, *big, fz)
    short = evaluate(goodyear, big[0][:5], big[1][:5], big[2][:5], fz[:5])
    again = evaluate(goodyear, *big, fz)
    for name in ('fx', 'fy', 'mx', 'mz'):
        np.testing.assert_array_equal(getattr(first, name), getattr(again, name))
        np.testing.assert_array_equal(getattr(short, name), getattr(first, name)[:5])
