"""Timing helpers shared by the benchmarks: medians of cold runs, the dense-LU floor, stages
with the peak resident memory after each, and cProfile / per-function timers.

Import after the BLAS thread count is set (``_wings.one_blas_thread``): numpy is imported here.
"""

import gc
import resource
import time
from contextlib import contextmanager
from pathlib import Path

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


WARMUP_S = 0.5
"""Untimed repeats first: at least one, and at least this long. In a fresh process on this VM
the first ~10 design points of a small model run 40 - 70 % slower than the rest (a loop of
100 boxes: 9 - 10 ms, then 5.5 ms, with the same work; the heap's first pages and the huge
pages the kernel collapses in the background), which a single warm-up left in the median of
the first size measured. Every code gets the same rule: a 1 s OpenAeroStruct point is warmed
up once, a 6 ms loop point ~80 times."""


def _warm_up(call):
    """Run ``call()`` at least once and for at least `WARMUP_S` seconds."""
    start = time.perf_counter()
    call()
    while time.perf_counter() - start < WARMUP_S:
        call()


def median_time(func, repeats):
    """Median wall time of ``func()`` over ``repeats`` calls after the `_warm_up`."""
    _warm_up(func)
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
    The repeats follow the `_warm_up`.
    """

    def run():
        argument = prepare() if prepare else None
        with NoGarbageCollection():
            start = time.perf_counter()
            problem = analysis(argument) if prepare else analysis()
            middle = time.perf_counter()
            totals(problem)
            end = time.perf_counter()
        return middle - start, end - middle

    _warm_up(run)
    runs = [run() for _ in range(repeats)]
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


def peak_rss_gb() -> float:
    """This program's maximum resident set size so far [GB]: VmHWM of /proc/self/status, the
    high-water mark of its own address space (new at exec), where Linux has it; else
    ``ru_maxrss``, which keeps the high-water mark of a parent across fork and exec (a child
    of a large process would report the parent's size)."""
    status = Path("/proc/self/status")
    if status.exists():
        for line in status.read_text().splitlines():
            if line.startswith("VmHWM:"):
                return float(line.split()[1]) / 1e6  # kB
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1e6


@contextmanager
def profiling(path):
    """cProfile what runs inside into ``path`` (nothing when it is None)."""
    if not path:
        yield
        return
    import cProfile

    profiler = cProfile.Profile()
    profiler.enable()
    try:
        yield
    finally:
        profiler.disable()
        profiler.dump_stats(path)


class Stages:
    """Seconds and the peak RSS after each named stage, in order."""

    def __init__(self):
        self.rows: list[tuple[str, float, float]] = []

    @contextmanager
    def __call__(self, name):
        start = time.perf_counter()
        yield
        self.rows.append((name, time.perf_counter() - start, peak_rss_gb()))

    def table(self, first=0) -> str:
        """The stages and the total of those from ``first`` on."""
        lines = [f"  {'stage':<34} {'s':>8} {'peak RSS GB':>12}"]
        lines += [f"  {n:<34} {t:8.2f} {m:12.2f}" for n, t, m in self.rows]
        total = sum(t for _, t, _ in self.rows[first:])
        label = f"total from {self.rows[first][0].split()[0]}" if self.rows else "total"
        lines.append(f"  {label:<34} {total:8.2f} {peak_rss_gb():12.2f}")
        return "\n".join(lines)


@contextmanager
def timed_attribute(module, name, seconds: dict):
    """Add the time spent in ``module.name`` to ``seconds[name]`` while in the block."""
    original = getattr(module, name)

    def wrapper(*args, **kwargs):
        start = time.perf_counter()
        try:
            return original(*args, **kwargs)
        finally:
            seconds[name] = seconds.get(name, 0.0) + time.perf_counter() - start

    setattr(module, name, wrapper)
    try:
        yield
    finally:
        setattr(module, name, original)
