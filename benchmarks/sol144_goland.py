"""SOL 144 equivalent on the Goland deck: time per step, against one dense LU of the AIC size.

Steps, each run a cold start (a new deck, lattice, FE model and aeroelastic; nothing cached):
read (``read_deck``), then through `Sol144Case`'s operators: lattice (AIC build and LU), FE
(assembly and set reduction), splines (on their own DOF), aeroelastic (the coupling on the
a-set and ``StaticAeroelastic``: rigid strengths, spline flexibilities), trim, stability
derivatives (rigid, restrained, unrestrained columns) and hinge moment derivatives. Each
time is the median of ``--repeats`` runs after one warm-up run, and is printed with its ratio
to one ``scipy.linalg.lu_factor`` of a random matrix of the AIC's size (740 for Goland)
measured in the same run. ``--profile`` prints the cProfile hot spots of one run.

Run: ``python benchmarks/sol144_goland.py [--deck PATH] [--repeats 5] [--profile]``.
Targets: the whole SOL 144 equivalent under 0.5 s on one core and within 5x the LU.
"""

import os

for _var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ[_var] = "1"  # one core, set before numpy is imported

import argparse  # noqa: E402
import cProfile  # noqa: E402
import pstats  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
from _timing import lu_floor  # noqa: E402

from mdao_trim.data import CASES  # noqa: E402
from mdao_trim.model.nastran import read_deck  # noqa: E402
from mdao_trim.sol144 import Sol144Case  # noqa: E402

GOLAND = CASES["goland"]
STEPS = ("read", "lattice", "fe", "splines", "aeroelastic", "trim", "derivatives", "hinge")
TOTAL_TARGET_S = 0.5
RATIO_TARGET = 5.0


def run_once(path):
    """One cold SOL 144 run of ``path``; returns ({step: seconds}, Sol144Case)."""
    times = {}
    clock = time.perf_counter

    start = clock()
    deck = read_deck(path)
    case = Sol144Case(deck, deck.trim_case(deck.subcases[0].trim_id))
    times["read"] = clock() - start

    start = clock()
    case.lattice.lu  # noqa: B018  (AIC build and factorization)
    times["lattice"] = clock() - start

    start = clock()
    case.fe  # noqa: B018
    times["fe"] = clock() - start

    start = clock()
    case.splines  # noqa: B018
    times["splines"] = clock() - start

    start = clock()
    case.aeroelastic  # noqa: B018  (the coupling on the a-set and the operators)
    times["aeroelastic"] = clock() - start

    start = clock()
    case.trimmed  # noqa: B018
    times["trim"] = clock() - start

    start = clock()
    case.stability_derivatives()
    times["derivatives"] = clock() - start

    start = clock()
    case.hinge_moment_derivatives()
    times["hinge"] = clock() - start
    return times, case


def measure(path, repeats):
    """Median step times (s) over ``repeats`` cold runs after a warm-up, and the LU floor."""
    _, case = run_once(path)  # warm-up (imports, pyNastran caches, BLAS)
    n_boxes = case.deck.aero.n_boxes
    runs = [run_once(path)[0] for _ in range(repeats)]
    medians = {s: float(np.median([r[s] for r in runs])) for s in STEPS}
    medians["total"] = float(np.median([sum(r.values()) for r in runs]))
    return medians, lu_floor(n_boxes, 2 * repeats + 1), n_boxes


def print_table(medians, floor, n_boxes):
    print(f"Goland SOL 144 equivalent, {n_boxes} boxes, 1 BLAS thread")
    print(f"  lu_factor({n_boxes} x {n_boxes}) = {1e3 * floor:.2f} ms")
    print(f"  {'step':<12} {'ms':>9} {'x LU':>8}")
    for step in (*STEPS, "total"):
        print(f"  {step:<12} {1e3 * medians[step]:>9.2f} {medians[step] / floor:>8.1f}")
    total, ratio = medians["total"], medians["total"] / floor
    print(f"  target total < {TOTAL_TARGET_S} s: {'met' if total < TOTAL_TARGET_S else 'NOT met'}")
    print(f"  target total < {RATIO_TARGET:g} x LU: {'met' if ratio < RATIO_TARGET else 'NOT met'}")


def profile(path, top=15):
    """cProfile one cold run (after a warm-up); print the ``top`` functions by own time."""
    run_once(path)
    profiler = cProfile.Profile()
    profiler.enable()
    run_once(path)
    profiler.disable()
    stats = pstats.Stats(profiler)
    stats.sort_stats("tottime").print_stats(top)
    stats.sort_stats("cumulative").print_stats(top)


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--deck", type=Path, default=GOLAND)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--profile", action="store_true", help="print cProfile hot spots")
    args = parser.parse_args(argv)
    print_table(*measure(args.deck, args.repeats))
    if args.profile:
        profile(args.deck)


if __name__ == "__main__":
    main()
