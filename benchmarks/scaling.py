"""Our cost against the number of boxes N and of control surfaces k, with fitted exponents.

On the wing of ``_wings.py``: the cold aeroelastic analysis (deck to converged trim,
``FlapSchedulePoint``) plus the totals of CL, CD and WRBM w.r.t. the k flap rotations and the
10 bar EI1, the median of ``--repeats`` runs after a warm-up, one BLAS thread, next to one
``scipy.linalg.lu_factor`` of the AIC's size. Sweeps: N up to ``--max-boxes`` (5,000) with 20
flaps, and k up to ``--max-flaps`` (100) at a fixed mesh of 200 x 10 boxes. Fitted: the
exponent p of time ~ N^p (the N >= 1,000 points, where the dense algebra dominates) and of
the LU; for k, the slope of time = a + b k and b / a, the cost of one more flap relative to
the whole run (each flap is one more right-hand side). Memory: the tracemalloc peak of one
run and the process's maximum resident set size.

``--aircraft JSON`` instead fits the rows of an ``aircraft_scale.py --json`` run (the generated
wing boxes): total_s and totals_s ~ c (DOF / 100,000)^p (boxes / 2,000)^q, least squares in
logs (q only when the boxes vary), each row's measured time beside the fitted one.

Run: ``python benchmarks/scaling.py [--max-boxes 5000] [--max-flaps 100] [--repeats 5]`` or
``python benchmarks/scaling.py --aircraft ROWS.json``.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _wings import one_blas_thread  # noqa: E402

one_blas_thread()  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import resource  # noqa: E402
import tempfile  # noqa: E402
import tracemalloc  # noqa: E402

import numpy as np  # noqa: E402
from _timing import lu_floor, median_analysis_and_totals  # noqa: E402
from _wings import rectangular_wing, write_wing_deck  # noqa: E402
from compare_oas import ours_aeroelastic, ours_read, ours_totals  # noqa: E402

BOXES = (250, 500, 1000, 2000, 3000, 5000)
FLAPS = (5, 10, 20, 50, 100)
K_SHAPE = (200, 10)  # strips x chordwise boxes of the k sweep: every k above divides 200


def run(deck, repeats):
    """Median seconds of analysis + totals, and the tracemalloc peak [MB] of one run."""
    analysis, totals = median_analysis_and_totals(
        lambda: ours_aeroelastic(ours_read(deck)), ours_totals, repeats
    )
    tracemalloc.start()
    ours_totals(ours_aeroelastic(ours_read(deck)))
    peak = tracemalloc.get_traced_memory()[1] / 2**20
    tracemalloc.stop()
    return analysis + totals, peak


def exponent(x, y):
    """Least-squares p of y ~ x^p."""
    return float(np.polyfit(np.log(x), np.log(y), 1)[0])


def sweep_boxes(sizes, repeats, directory):
    print(f"{'boxes':>6} {'time s':>9} {'LU s':>9} {'time/LU':>8} {'peak MB':>9}")
    rows = []
    for n in sizes:
        deck = write_wing_deck(directory, n)
        seconds, peak = run(deck, repeats)
        boxes = rectangular_wing(n).n_boxes
        floor = lu_floor(boxes, repeats)
        rows.append((boxes, seconds, floor, peak))
        print(f"{boxes:6d} {seconds:9.4f} {floor:9.4f} {seconds / floor:8.2f} {peak:9.1f}")
    n, t, lu, _ = np.array(rows).T
    big = n >= 1000
    if big.sum() >= 2:
        print(f"  time ~ N^{exponent(n[big], t[big]):.2f} for N >= 1,000 (LU: N^", end="")
        print(f"{exponent(n[big], lu[big]):.2f}); over all N: N^{exponent(n, t):.2f}")
    return rows


def sweep_flaps(flaps, repeats, directory):
    n_span, n_chord = K_SHAPE
    print(f"\n{n_span * n_chord} boxes ({n_span} x {n_chord}), k flaps")
    print(f"{'k':>6} {'time s':>9} {'peak MB':>9}")
    rows = []
    for k in flaps:
        seconds, peak = run(write_wing_deck(directory, 0, k, shape=K_SHAPE), repeats)
        rows.append((k, seconds, peak))
        print(f"{k:6d} {seconds:9.4f} {peak:9.1f}")
    k, t, _ = np.array(rows).T
    if k.size >= 2:
        slope, base = np.polyfit(k, t, 1)
        print(f"  time = {base:.4f} s + {1e3 * slope:.3f} ms x k: one flap adds {slope / base:.2%}")
        print(f"  of the k = 0 run; time ~ k^{exponent(k, t):.2f}")
    return rows


def fit_aircraft(path) -> dict:
    """Fit and print total_s and totals_s of the generated rows of an aircraft_scale JSON.

    Returns
    -------
    dict
        {key: (c [s], p, q)}: key ~ c (DOF / 1e5)^p (boxes / 2,000)^q; q is 0 when the rows
        have one box count, and a key with fewer rows than unknowns is left out.
    """
    rows = [r for r in json.loads(Path(path).read_text())["rows"] if "dof_requested" in r]
    fits = {}
    for key in ("total_s", "totals_s"):
        use = [r for r in rows if r.get(key)]
        dof, boxes = (np.log([r[k] / s for r in use]) for k, s in (("dof", 1e5), ("boxes", 2e3)))
        columns = [np.ones(len(use)), dof] + ([boxes] if len(set(boxes)) > 1 else [])
        if len(use) < len(columns):
            print(f"  {key}: {len(use)} generated rows, too few to fit")
            continue
        t = np.log([r[key] for r in use])
        coef = np.linalg.lstsq(np.column_stack(columns), t, rcond=None)[0]
        c, p, q = np.exp(coef[0]), coef[1], coef[2] if len(coef) > 2 else 0.0
        fits[key] = (float(c), float(p), float(q))
        print(f"  {key} ~ {c:.3g} s x (DOF / 100,000)^{p:.2f} x (boxes / 2,000)^{q:.2f}")
        fitted = np.exp(np.column_stack(columns) @ coef)
        for r, f in zip(use, fitted, strict=True):
            print(f"    {r['case']:<20} {r['dof']:>8,} DOF {r['boxes']:>6,} boxes: "
                  f"{r[key]:8.3f} s, fitted {f:8.3f} s")  # fmt: skip
    return fits


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-boxes", type=int, default=5000)
    parser.add_argument("--max-flaps", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--aircraft", help="fit the rows of this aircraft_scale.py JSON instead")
    args = parser.parse_args(argv)
    if args.aircraft:
        return fit_aircraft(args.aircraft)
    with tempfile.TemporaryDirectory() as directory:
        sizes = [n for n in BOXES if n <= args.max_boxes] or [min(BOXES)]
        by_boxes = sweep_boxes(sizes, args.repeats, directory)
        flaps = [k for k in FLAPS if k <= args.max_flaps] or [min(FLAPS)]
        by_flaps = sweep_flaps(flaps, args.repeats, directory)
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 2**10
    print(f"\nmaximum resident set size of the process: {rss:.0f} MB")
    return by_boxes, by_flaps


if __name__ == "__main__":
    main()
