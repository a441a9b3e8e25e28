"""Linear statics of the generated shell wing box at 100,000 DOF stays sparse, and is right.

The issue's scale requirement: the wing box of ``benchmarks/make_wingbox.py`` at 100,000 DOF
(SOL 101, clamped root, 10 kN tip load) through `read_static`, `StaticSystem`, one checked
sparse factorization and 100 right-hand sides in under 4 GB. The run is the benchmark
``benchmarks/static_wingbox.py`` in a child process (its peak resident set size is its own, and
nothing the suite allocated before counts), which writes what it measured to JSON; no time is
asserted (the benchmark prints the times).

Memory is checked two ways that catch a dense matrix: the growth of the child's peak RSS
(VmHWM, `_timing.peak_rss_gb`: every page touched, SuperLU's own factors included) and
the tracemalloc peak (every numpy / scipy array, even one allocated as zeros and never
touched). One dense
n_dof x n_dof float64 matrix at 100,260 DOF is 80 GB, 20 times the 4 GB bound (and more than
the 24 GB machine). About 25 s (read 4 s, assembly 7 s, reduction + factor 4 s, 100 right-hand
sides 4 s, tracing overhead).
"""

import sys

import numpy as np
import pytest
import scipy.sparse as sp

from tests.scale import BENCHMARKS, run_benchmark

N_DOF = 100_000
BOUND_GB = 4.0


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    """The benchmark's JSON of one 100k-DOF run (child process, one BLAS thread)."""
    out = tmp_path_factory.mktemp("static_scale") / "run.json"
    return run_benchmark("static_wingbox.py", ["--dof", N_DOF, "--rhs", 100], out)


def test_100k_dof_statics_memory_stays_sparse(run):
    assert run["n_dof"] >= N_DOF and run["n_a"] > 0.98 * run["n_dof"]
    dense_gb = 8 * run["n_dof"] ** 2 / 1e9
    assert dense_gb > 20 * BOUND_GB  # a dense K (or any n_dof x n_dof array) breaks the bound
    growth = run["rss_peak_gb"] - run["rss_before_read_gb"]
    assert growth < BOUND_GB, f"peak RSS grew {growth:.2f} GB (bound {BOUND_GB} GB)"
    assert run["traced_peak_gb"] < BOUND_GB, f"tracemalloc peak {run['traced_peak_gb']:.2f} GB"
    # sparse throughout: K_aa a few dozen entries per row, its factors an order more
    assert run["nnz_K_aa"] < 60 * run["n_a"] and run["nnz_LU"] < 30 * run["nnz_K_aa"]


def test_100k_dof_statics_tip_load_and_equilibrium(run):
    """The 10 kN (+z) tip load bends the tip up (about 63 mm on this wing box); the SPC forces
    balance the applied force and moment, of the tip load and of 100 random loads."""
    assert 0.01 < run["tip_T3"] < 0.5
    assert run["tip_force_balance"] < 1e-8 and run["tip_moment_balance"] < 1e-8
    assert run["random_force_balance"] < 1e-8 and run["random_moment_balance"] < 1e-8
    assert run["rcond"] > 1e-12  # the checked factorization: no mechanism


def test_solver_comparison_runs_on_a_small_stiffness(capsys):
    """The benchmark's ``--solvers`` part on a 1-D chain's stiffness: every SuperLU variant
    solves it (the optional solvers are absent from the test environment, or solve it too)."""
    sys.path.insert(0, str(BENCHMARKS))
    import static_wingbox

    n = 300
    k = sp.diags([-np.ones(n - 1), np.full(n, 2.0 + 1e-3), -np.ones(n - 1)], [-1, 0, 1]) * 1e6
    rows = static_wingbox.compare_solvers(sp.csr_matrix(k), n_rhs=3, repeats=1)
    superlu = [r for r in rows if r["solver"].startswith("SuperLU")]
    assert len(superlu) == 3 and rows[0]["solver"].endswith("(used)")
    assert all(r["residual"] < 1e-12 and r["nnz_factor"] >= n for r in rows)
    assert "ratio" in capsys.readouterr().out
