"""Linear statics (SOL 101) of the generated shell wing box at scale: time and memory by stage.

The issue's target: the wing box of ``make_wingbox.py`` at 100,000 DOF, assembly +
factorization + 100 right-hand sides in under 60 s and 4 GB on a 2-core machine. One run
writes the deck into a temporary folder and times, in the same process: the deck write,
`read_static`, `StaticSystem` (sparse g-set K and M), the set reduction (`sets.reduce_sets`:
RBE3, SPC, AUTOSPC) with the factorization of K_aa (SuperLU, and the rcond estimate that
checks it), the tip-load subcase and 100 random right-hand sides through that factorization.
Printed: seconds per stage, the process's peak resident set size (VmHWM, `peak_rss_gb`) after each,
n_dof, n_a and the nonzeros of K_aa and of its factors, and the equilibrium of the solutions;
``--tracemalloc`` adds the tracemalloc peak (every numpy / scipy array) from `StaticSystem`
on, ``--json`` writes it all (tests/test_static_scale.py asserts on it). Nothing is asserted
here, and no time anywhere.

``--solvers`` then factors the same K_aa (scaled to a unit diagonal by powers of two, as
`autospc.SparseFactorization` does) with scipy's SuperLU (the options used, COLAMD, and
scipy's defaults) and each optional solver that imports (CHOLMOD via scikit-sparse, PARDISO
via pypardiso, MUMPS via python-mumps): factor + 100 solves, the best of ``--repeats``, and
the ratio to the SuperLU used. ``--save-kaa K.npz`` keeps that matrix; ``--kaa K.npz`` compares
on it alone (numpy and scipy only: for a throw-away environment with the optional solvers).
docs/scale.md has the numbers.

Run ``python benchmarks/static_wingbox.py [--dof 100000] [--rhs 100] [--solvers]
[--tracemalloc] [--json OUT.json] [--profile OUT.prof] [--save-kaa K.npz]``, or
``python benchmarks/static_wingbox.py --kaa K.npz`` for the solvers alone.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
import tracemalloc
from pathlib import Path

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE))
from _timing import Stages, peak_rss_gb, profiling, timed_attribute  # noqa: E402


def run_static(path, n_rhs=100, stages=None, seed=0, trace=False) -> dict:
    """Read, assemble, reduce, factor and solve the SOL 101 deck ``path``; what was measured.

    Returns a dict: the `StaticSystem`, its `Factored`, K_aa, sizes and nonzeros, the tip-load
    solution, the random loads ``p`` (n_g, n_rhs) and their displacements and SPC forces, and
    ``inner``: seconds inside ``reduce_sets``, ``factor_stiffness``, ``_splu`` and ``_rcond``;
    ``traced_peak_gb``: with ``trace``, the tracemalloc peak from `StaticSystem` on (the read
    makes no arrays to speak of, and tracing its million small objects triples its time).
    """
    from mdao_trim.model.nastran.static import read_static
    from mdao_trim.physics import autospc, static_solution
    from mdao_trim.physics.static_solution import StaticSystem

    stages = stages or Stages()
    inner: dict = {}
    with stages("read_static (pyNastran + records)"):
        deck = read_static(path)
    if trace:
        tracemalloc.start()
    with stages("StaticSystem (sparse K_gg, M_gg)"):
        system = StaticSystem(deck.structure)
    case = deck.subcases[0]
    with (
        timed_attribute(static_solution, "reduce_sets", inner),
        timed_attribute(static_solution, "factor_stiffness", inner),
        timed_attribute(autospc, "_splu", inner),
        timed_attribute(autospc, "_rcond", inner),
        stages("reduce_sets + factor_stiffness"),
    ):
        fac = system.factored(case.spc)
    with stages("tip-load subcase (1 RHS)"):
        (tip,) = system.solve([case])
    rng = np.random.default_rng(seed)
    p = rng.standard_normal((system.grids.n_dof, n_rhs))
    with stages(f"{n_rhs} random right-hand sides"):
        u, q = system.displacements(fac, p)
    traced = tracemalloc.get_traced_memory()[1] / 1e9 if trace else None
    tracemalloc.stop()
    k_aa = fac.reduction.a.K_aa
    return {
        "system": system, "factored": fac, "K_aa": k_aa, "tip": tip, "case": case,
        "p": p, "u": u, "q": q, "inner": inner, "n_dof": system.grids.n_dof,
        "n_a": k_aa.shape[0], "nnz_K_gg": system.K_gg.nnz, "nnz_K_aa": k_aa.nnz,
        "nnz_LU": fac.k_ll.lu.nnz, "rcond": fac.k_ll.rcond, "traced_peak_gb": traced,
    }  # fmt: skip


def balance(system, p, q) -> tuple[np.ndarray, np.ndarray]:
    """Force and moment (about the origin) residual of loads ``p`` and SPC forces ``q`` (n_g,
    k), each over the sum of the loads' |force| (times the largest |x| for the moment), (k,)."""
    t = system.T_cd
    p, q = (np.asarray(v).reshape(len(v), -1) if t is None else t @ v for v in (p, q))
    xyz = system.grids.xyz[:, :, None]
    f_p, f_q = (v.reshape(-1, 6, v.shape[1]) for v in (p, q))
    force = (f_p[:, :3] + f_q[:, :3]).sum(axis=0)
    moment = (np.cross(xyz, f_p[:, :3] + f_q[:, :3], axis=1) + f_p[:, 3:] + f_q[:, 3:]).sum(0)
    scale = np.linalg.norm(f_p[:, :3], axis=1).sum(axis=0)
    reach = np.abs(system.grids.xyz).max()
    return np.linalg.norm(force, axis=0) / scale, np.linalg.norm(moment, axis=0) / (scale * reach)


def checks(r) -> dict:
    """The tip load's mean T3 at its loaded grids and the equilibrium of every solution."""
    system, tip = r["system"], r["tip"]
    dofs = 6 * system.grids.index(r["case"].load.grids, "FORCE") + 2
    tip_f, tip_m = balance(system, tip.load, tip.spc_forces)
    rand_f, rand_m = balance(system, r["p"], r["q"])
    return {"tip_T3": float(tip.displacements[dofs].mean()), "tip_force_balance": float(tip_f[0]),
            "tip_moment_balance": float(tip_m[0]), "random_force_balance": float(rand_f.max()),
            "random_moment_balance": float(rand_m.max())}  # fmt: skip


def unit_diagonal(k) -> sp.csc_matrix:
    """``D K D`` with D the powers of two nearest diag(K)^-1/2 (exact scaling)."""
    d = np.exp2(np.round(-0.5 * np.log2(k.diagonal())))
    return sp.csc_matrix(sp.diags(d) @ k @ sp.diags(d))


def _superlu(**options):
    def factor(a):
        lu = spla.splu(a, **options)
        return lu.solve, lu.L.nnz + lu.U.nnz

    return factor


def _cholmod(a):
    from sksparse.cholmod import cholesky

    f = cholesky(sp.csc_matrix(a))
    return f, f.L().nnz


def _pardiso(a):
    import pypardiso

    s = pypardiso.PyPardisoSolver(mtype=2)  # real symmetric positive definite
    upper = sp.triu(a, format="csr")
    s.factorize(upper)
    return (lambda b: s.solve(upper, b)), int(s.iparm[17])  # nonzeros in the factors


def _mumps(a):
    import mumps

    ctx = mumps.Context()
    ctx.set_matrix(sp.coo_matrix(a), symmetric=True)
    ctx.factor()
    return ctx.solve, int(ctx.factor_stats.nonzeros)


_THREADS = ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS")
SYM = {"SymmetricMode": True}
SOLVERS = {
    "SuperLU MMD_AT_PLUS_A sym (used)": _superlu(
        permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.1, options=SYM
    ),
    "SuperLU COLAMD sym": _superlu(permc_spec="COLAMD", diag_pivot_thresh=0.1, options=SYM),
    "SuperLU scipy defaults (COLAMD)": _superlu(),
    "CHOLMOD (scikit-sparse)": _cholmod,
    "PARDISO (pypardiso, MKL)": _pardiso,
    "MUMPS (python-mumps)": _mumps,
}


def compare_solvers(k_aa, n_rhs=100, seed=0, names=None, repeats=3) -> list[dict]:
    """Factor + ``n_rhs`` solves of ``unit_diagonal(k_aa)`` by each solver that imports; the
    fastest of ``repeats`` (factor and solves separately), solvers interleaved per repeat."""
    a = unit_diagonal(k_aa)
    b = np.random.default_rng(seed).standard_normal((a.shape[0], n_rhs))
    found: dict = {}
    for rep in range(repeats):
        for name in names or SOLVERS:
            start = time.perf_counter()
            try:
                solve, nnz = SOLVERS[name](a)
            except ImportError as exc:
                if not rep:
                    print(f"  {name}: not installed ({exc})")
                continue
            mid = time.perf_counter()
            x = solve(b)
            end = time.perf_counter()
            res = float(np.linalg.norm(a @ x - b) / np.linalg.norm(b))
            old = found.setdefault(name, {"solver": name, "factor_s": np.inf, "solve_s": np.inf})
            old.update(factor_s=min(old["factor_s"], mid - start), nnz_factor=nnz,
                       solve_s=min(old["solve_s"], end - mid), residual=res)  # fmt: skip
            del solve, x
    rows = list(found.values())
    base = rows[0]["factor_s"] + rows[0]["solve_s"] if rows else 1.0
    threads = ", ".join(f"{v} {os.environ.get(v, '-')}" for v in _THREADS)
    print(f"  factor + {n_rhs} solves of K_aa (n {a.shape[0]:,}, nnz {a.nnz:,}), best of "
          f"{repeats}; {threads}; ratio to the first:")  # fmt: skip
    print(f"  {'solver':<34} {'factor s':>9} {'solves s':>9} {'ratio':>6} {'nnz factor':>12} "
          f"{'residual':>9}")  # fmt: skip
    for r in rows:
        ratio = (r["factor_s"] + r["solve_s"]) / base
        print(f"  {r['solver']:<34} {r['factor_s']:9.2f} {r['solve_s']:9.2f} {ratio:6.2f} "
              f"{r['nnz_factor']:12,} {r['residual']:9.1e}")  # fmt: skip
    return rows


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--dof", type=int, default=100_000, help="requested DOF (6 x grids)")
    parser.add_argument("--rhs", type=int, default=100, help="random right-hand sides")
    parser.add_argument("--solvers", action="store_true", help="compare sparse solvers on K_aa")
    parser.add_argument("--save-kaa", help="save K_aa (scipy.sparse.save_npz)")
    parser.add_argument("--kaa", help="compare solvers on this saved K_aa only")
    parser.add_argument("--repeats", type=int, default=3, help="solver comparison: best of")
    parser.add_argument("--profile", help="cProfile the run into this file")
    parser.add_argument("--tracemalloc", action="store_true", help="trace the arrays' peak")
    parser.add_argument("--json", help="write the measured numbers and checks to this file")
    args = parser.parse_args(argv)
    if args.kaa:
        return compare_solvers(sp.load_npz(args.kaa), args.rhs, repeats=args.repeats)
    sys.path.insert(0, str(HERE))
    from make_wingbox import summary_text, write_wingbox

    stages = Stages()
    with profiling(args.profile), tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "wingbox_sol101.bdf"
        with stages("write the deck (make_wingbox)"):
            summary = write_wingbox(path, args.dof, sol=101)
        r = run_static(path, args.rhs, stages, trace=args.tracemalloc)
    traced = r["traced_peak_gb"]
    print(summary_text(summary).splitlines()[1])
    print(f"  n_dof {r['n_dof']:,}, n_a {r['n_a']:,}; nnz K_gg {r['nnz_K_gg']:,}, K_aa "
          f"{r['nnz_K_aa']:,}, SuperLU L+U {r['nnz_LU']:,} ({r['nnz_LU'] / r['nnz_K_aa']:.1f} x "
          f"K_aa); rcond {r['rcond']:.1e}")  # fmt: skip
    print(stages.table(first=1))  # the deck write is not the solution
    inner = r["inner"]
    factor = inner["factor_stiffness"]
    print(f"  of which reduce_sets {inner['reduce_sets']:.2f} s, factor_stiffness {factor:.2f} s"
          f" (SuperLU {inner['_splu']:.2f}, rcond estimate {inner['_rcond']:.2f})")  # fmt: skip
    before, peak, dense = stages.rows[0][2], peak_rss_gb(), 8 * r["n_dof"] ** 2 / 1e9
    print(f"  peak RSS {peak:.2f} GB, {peak - before:.2f} GB over the deck write's; one dense "
          f"n_dof x n_dof matrix: {dense:,.0f} GB"
          + (f"; tracemalloc peak {traced:.2f} GB" if traced is not None else ""))  # fmt: skip
    c = checks(r)
    print(f"  tip load: mean T3 of the loaded grids {c['tip_T3']:.5f} m; equilibrium (force, "
          f"moment): tip {c['tip_force_balance']:.1e}, {c['tip_moment_balance']:.1e}, "
          f"{args.rhs} random loads <= {c['random_force_balance']:.1e}, "
          f"{c['random_moment_balance']:.1e}")  # fmt: skip
    if args.json:
        keys = ("n_dof", "n_a", "nnz_K_gg", "nnz_K_aa", "nnz_LU", "rcond", "traced_peak_gb")
        out = {k: r[k] for k in keys} | c | {"inner_s": inner, "stages": stages.rows}
        out |= {"rss_before_read_gb": before, "rss_peak_gb": peak}
        Path(args.json).write_text(json.dumps(out, indent=1))
    if args.save_kaa:
        sp.save_npz(args.save_kaa, r["K_aa"])
    if args.solvers:
        compare_solvers(r["K_aa"], args.rhs, repeats=args.repeats)
    return r


if __name__ == "__main__":
    main()
