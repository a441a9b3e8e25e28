"""Timing helpers shared by the benchmarks: medians of cold runs, and the dense-LU floor.

Import after the BLAS thread count is set (``_wings.one_blas_thread``): numpy is imported here.
"""

import gc
import time

import numpy as np
import scipy.linalg as sla


class NoGarbageCollection:
    """Collect before a timed run and keep the collector off during it, as ``timeit`` does:
    a previous run's garbage, or the other code's objects in the process, are not this
    run's cost (every code is timed alike)."""

    def __enter__(self):
        gc.collect()
        gc.disable()

    def __exit__(self, *exc):
        gc.enable()


def median_time(func, repeats):
    """Median wall time of ``func()`` over ``repeats`` calls after one warm-up call."""
    func()
    times = []
    for _ in range(repeats):
        with NoGarbageCollection():
            start = time.perf_counter()
            func()
            times.append(time.perf_counter() - start)
    return float(np.median(times))


def median_analysis_and_totals(analysis, totals, repeats, prepare=None):
    """Median (analysis, totals) seconds, each repeat an analysis then its totals.

    With ``prepare``, each repeat runs ``analysis(prepare())`` and ``prepare`` is not timed.
    """
    runs = []
    for i in range(repeats + 1):  # the first run is the warm-up
        argument = prepare() if prepare else None
        with NoGarbageCollection():
            start = time.perf_counter()
            problem = analysis(argument) if prepare else analysis()
            middle = time.perf_counter()
            totals(problem)
            end = time.perf_counter()
        if i:
            runs.append((middle - start, end - middle))
    return tuple(float(v) for v in np.median(runs, axis=0))


def lu_floor(n, repeats):
    """Median time of one ``scipy.linalg.lu_factor`` of a random, diagonally dominant (n, n)
    matrix over ``repeats`` factorizations after a warm-up (a new copy each time). Not
    collected before each one as `median_time` is: the collection's walk through memory
    would leave the matrix out of cache (2.5x the 60 us of 100 x 100), and the floor is the
    LU alone."""
    matrix = np.random.default_rng(0).standard_normal((n, n)) + n * np.eye(n)
    times = []
    for _ in range(repeats + 1):
        start = time.perf_counter()
        sla.lu_factor(matrix, check_finite=False)
        times.append(time.perf_counter() - start)
    return float(np.median(times[1:]))
