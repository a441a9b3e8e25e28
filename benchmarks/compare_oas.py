"""mdao_trim against OpenAeroStruct and against one dense LU of the AIC, on the same wing.

The wing of ``_wings.py`` (rectangular, semi-span 20 ft, chord 6 ft, M 0.7, q 322 psf =
15417 Pa, EI 2.365e7 lbf ft^2, GJ 2.39e6 lbf ft^2) at matched VLM meshes (OAS "panels" = its
spanwise x chordwise panels of the half wing = our boxes). For each size, every run a cold
start (new model, problem, set-up: nothing cached), the median of ``--repeats`` runs after a
warm-up (`_timing.WARMUP_S`: at least one run and 0.5 s, the same rule for both codes), one
BLAS thread, the garbage collector off during a timed run (as ``timeit``):

* aero: rigid analysis (ours: ``RigidAeroPoint``; OAS: ``Geometry`` + ``AeroPoint``);
* aeroelastic: model to converged analysis (ours: from the parsed deck, i.e. the plain-data
  model, the beam, splines, AIC and aeroelastic matrices, ``FlapSchedulePoint`` set-up and
  run; OAS: mesh generation, ``AerostructGeometry`` + ``AerostructPoint``, tube spar);
* read: ours only, parsing the deck (pyNastran and our reader), timed apart and printed: OAS
  has no input file, its mesh is generated in Python;
* totals: ``compute_totals`` of CL, CD and a structural output (ours: WRBM; OAS: the KS
  failure) w.r.t. 20 shape variables (ours: the flap rotations; OAS: ``twist_cp``) and 10
  sizing variables (ours: EI1 of the 10 bars; OAS: ``thickness_cp``);
* loop: the use a sizing or study loop repeats, one more design point of a problem set up
  once (parsed model, operators, set-up reused; nothing rebuilt that the design does not
  change): new shape and sizing variables (ours: flaps +-0.05 rad, EI1 x U(0.9, 1.1); OAS:
  twist_cp +-3 deg, thickness_cp x U(0.9, 1.1); one seeded sequence), ``run_model`` and the
  same totals; OAS warm-starts its coupled solve from the previous point, as in a loop;
* floor: one bare ``scipy.linalg.lu_factor`` of a random matrix of the AIC's size.

OAS is geometrically nonlinear (its coupled solve iterates) and we are linear by design, as
in the paper; the question answered, trimmed elastic loads and their derivatives, is the same.
OAS runs with its two coupled-solver set-ups, NonlinearBlockGS + LinearBlockGS ("lbgs") and
its default NonlinearBlockGS + DirectSolver ("direct"), up to ``--oas-max-boxes`` and
``--direct-max-boxes``; the faster of the two is the one compared.

Run: ``python benchmarks/compare_oas.py [--max-boxes N] [--repeats 5] [--json OUT.json]``.
OpenAeroStruct is the optional ``bench`` extra (``pip install -e ".[bench]"``); without it
only our side and the floor are timed.
"""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from _wings import one_blas_thread  # noqa: E402

one_blas_thread()  # before numpy is imported

import argparse  # noqa: E402
import json  # noqa: E402
import tempfile  # noqa: E402

import numpy as np  # noqa: E402
import openmdao.api as om  # noqa: E402
from _timing import lu_floor, median_analysis_and_totals, median_time  # noqa: E402
from _wings import (  # noqa: E402
    MACH,
    N_BARS,
    Q_PSF,
    WALL,
    oas_aero_problem,
    oas_aerostruct_problem,
    rectangular_wing,
    write_wing_deck,
)

from mdao_trim.groups.flap_schedule import FlapSchedulePoint  # noqa: E402
from mdao_trim.groups.rigid_aero import RigidAeroPoint  # noqa: E402
from mdao_trim.model.nastran import read_deck  # noqa: E402
from mdao_trim.sol144 import Sol144Case  # noqa: E402

SIZES = (100, 160, 320, 640, 1000, 2000, 4000)
CD0 = 6.1e-3  # section profile drag; cd2 = 0.38 cd0 as in the paper (Eq 39)
KEYS = ("ours_aero_s", "oas_aero_s", "ours_read_s", "ours_aeroelastic_s", "oas_aeroelastic_s")
KEYS += ("ours_totals_s", "oas_totals_s", "ours_loop_s", "oas_loop_s", "floor_lu_s")
FLAP_RAD, TWIST_DEG, SIZING_SPREAD = 0.05, 3.0, 0.1  # the loop's design changes


def ours_aero(n_boxes):
    """Cold rigid analysis: model, lattice (AIC + LU), problem set-up and run."""
    point = RigidAeroPoint(model=rectangular_wing(n_boxes), mach=MACH, induced_drag=None)
    problem = om.Problem(point, reports=False)  # the point is the model: no wrapper group
    problem.setup()
    problem.set_val("alpha", 0.05)
    problem.set_val("dynamic_pressure", Q_PSF)
    problem.run_model()
    return problem


def ours_read(path):
    """The deck parsed into the plain-data model (``read_deck``)."""
    return read_deck(path)


def ours_aeroelastic(deck):
    """Cold aeroelastic analysis of a parsed deck: AIC, FE, splines, operators, set-up, run."""
    case = Sol144Case.from_parsed(deck)
    model = case.lattice.model
    strips = list(range(model.n_strips))
    point = FlapSchedulePoint(case=case, wing_strips=strips, cd0=CD0, cd2=0.38 * CD0)
    problem = om.Problem(point, reports=False)
    problem.setup()
    problem.run_model()
    return problem


def ours_totals(problem):
    return problem.compute_totals(["CL", "CD", "WRBM"], ["flap_rotations", "EI1"])


def ours_new_design(problem, rng):
    """A loop's next design: flap rotations and the bars' EI1 (the flaps alone would leave
    the stiffness factorization as it is)."""
    flaps = problem.get_val("flap_rotations")
    problem.set_val("flap_rotations", rng.uniform(-FLAP_RAD, FLAP_RAD, flaps.shape))
    ei1 = problem.model.options["case"].fe.sizing[:, 1]
    problem.set_val("EI1", ei1 * rng.uniform(1 - SIZING_SPREAD, 1 + SIZING_SPREAD, ei1.shape))


def median_loop(problem, new_design, totals, repeats):
    """Median (analysis, totals) seconds of one more design point of the set-up ``problem``:
    ``new_design(problem, rng)``, ``run_model`` and ``totals`` (after `_timing.WARMUP_S` of
    untimed points)."""
    rng = np.random.default_rng(0)

    def analysis():
        new_design(problem, rng)
        problem.run_model()
        return problem

    return median_analysis_and_totals(analysis, totals, repeats)


def measure_ours(n_boxes, repeats, directory):
    deck = write_wing_deck(directory, n_boxes)
    boxes = rectangular_wing(n_boxes).n_boxes
    aero = median_time(lambda: ours_aero(n_boxes), repeats)
    read = median_time(lambda: ours_read(deck), repeats)
    aeroelastic, totals = median_analysis_and_totals(
        ours_aeroelastic, ours_totals, repeats, prepare=lambda: ours_read(deck)
    )
    loop = median_loop(ours_aeroelastic(ours_read(deck)), ours_new_design, ours_totals, repeats)
    floor = lu_floor(boxes, repeats)
    return boxes, {
        "ours_aero_s": aero,
        "ours_read_s": read,
        "ours_aeroelastic_s": aeroelastic,
        "ours_totals_s": totals,
        "ours_loop_s": sum(loop),
        "floor_lu_s": floor,
    }


OAS_KEYS = ("oas_aero_s", "oas_aeroelastic_s", "oas_totals_s", "oas_loop_s")


def oas_new_design(problem, rng):
    """A loop's next OAS design: twist_cp and the spar's thickness_cp."""
    twist = problem.get_val("wing.twist_cp")
    problem.set_val("wing.twist_cp", rng.uniform(-TWIST_DEG, TWIST_DEG, twist.shape))
    thickness = np.full(N_BARS, WALL)
    spread = rng.uniform(1 - SIZING_SPREAD, 1 + SIZING_SPREAD, thickness.shape)
    problem.set_val("wing.thickness_cp", thickness * spread)


def measure_oas(n_boxes, repeats, direct):
    """OAS times of the faster coupled-solver set-up (LinearBlockGS, and DirectSolver when
    ``direct``), cold and in a loop; None values when OpenAeroStruct is not installed."""
    try:
        import openaerostruct  # noqa: F401
    except ImportError:
        return dict.fromkeys(OAS_KEYS)

    def aero():
        oas_aero_problem(n_boxes).run_model()

    def analysis(use_direct):
        problem = oas_aerostruct_problem(n_boxes, use_direct)
        problem.run_model()
        return problem

    def totals(problem):
        of = ["point.CL", "point.CD", "point.wing_perf.failure"]
        return problem.compute_totals(of, ["wing.twist_cp", "wing.thickness_cp"])

    setups = [False, True] if direct else [False]
    cold = [median_analysis_and_totals(lambda d=d: analysis(d), totals, repeats) for d in setups]
    loop = [median_loop(analysis(d), oas_new_design, totals, repeats) for d in setups]
    names = ("lbgs", "direct")
    return {
        "oas_aero_s": median_time(aero, repeats),
        "oas_aeroelastic_s": min(cold, key=sum)[0],
        "oas_totals_s": min(cold, key=sum)[1],
        "oas_loop_s": min(sum(t) for t in loop),
        "oas_setups": {n: list(c) + list(t) for n, c, t in zip(names, cold, loop, strict=False)},
    }


def _fmt(value, ratio=False):
    if value is None:
        return f"{'-':>8}"
    return f"{value:8.0f}" if ratio and value >= 10 else f"{value:8.3g}"


def speed_ups(row):
    """(OAS / ours cold, OAS / ours in a loop, aero OAS / ours): None without OAS."""
    if row["oas_aeroelastic_s"] is None:
        return None, None, None
    cold = (row["oas_aeroelastic_s"] + row["oas_totals_s"]) / (
        row["ours_aeroelastic_s"] + row["ours_totals_s"]
    )
    return cold, row["oas_loop_s"] / row["ours_loop_s"], row["oas_aero_s"] / row["ours_aero_s"]


def print_table(rows):
    print("Rectangular Goland-like wing, M 0.7, q 322 psf; median s, 1 BLAS thread")
    print("OAS: geometrically nonlinear, iterated coupling; ours: linear by design (the paper's")
    print("point). Both give elastic loads and their derivatives. 'elastic' = aeroelastic")
    print("analysis, cold (model to converged trim; ours from the parsed deck, its parsing")
    print("('read') apart); 'totals' its totals; 'loop' = analysis + totals of one more design")
    print("point of a set-up problem; OAS = the faster of its LinearBlockGS / DirectSolver.")
    head = ("boxes", "aero", "OAS aero", "read", "elastic", "OAS el.", "totals", "OAS tot")
    head += ("loop", "OAS loop", "LU", "OAS/cold", "OAS/loop", "OAS/aero", "el+tot/LU")
    print(" ".join(f"{h:>8}" for h in head))
    for row in rows:
        cells = [f"{row['boxes']:8d}"] + [_fmt(row[k]) for k in KEYS]
        ours = row["ours_aeroelastic_s"] + row["ours_totals_s"]
        ratios = (*speed_ups(row), ours / row["floor_lu_s"])
        print(" ".join(cells + [_fmt(r, ratio=True) for r in ratios]))
    matched = [speed_ups(row) for row in rows if row["oas_aeroelastic_s"] is not None]
    for k, use in enumerate(("cold", "loop")):
        if matched:
            worst = min(m[k] for m in matched)
            verdict = "met" if worst >= 100 else "NOT met"
            print(f">= 100x OpenAeroStruct at every matched size, {use}: {verdict} ({worst:.0f}x)")


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--max-boxes", type=int, default=4000)
    parser.add_argument("--oas-max-boxes", type=int, default=320)
    parser.add_argument("--direct-max-boxes", type=int, default=100)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--json", type=Path, help="write the rows to this file")
    args = parser.parse_args(argv)
    rows = []
    with tempfile.TemporaryDirectory() as directory:
        for n in (n for n in SIZES if n <= args.max_boxes):
            boxes, row = measure_ours(n, args.repeats, directory)
            oas = dict.fromkeys(OAS_KEYS)
            if n <= args.oas_max_boxes:
                oas = measure_oas(n, args.repeats, n <= args.direct_max_boxes)
            rows.append({"boxes": boxes, **row, **oas})
            print(f"  measured {boxes} boxes", flush=True)
    print_table(rows)
    if args.json:
        args.json.write_text(json.dumps({"rows": rows}, indent=1))
    return rows


if __name__ == "__main__":
    main()
