"""Shell wing-box sizing with cruise and 2.5 g flap schedules (SLSQP or IPOPT), JSON and plots.

``python run_scripts/size_shell_wing.py --driver slsqp|ipopt --json OUT.json [--plots DIR]``

The problem is `mdao_trim.studies.shell_wing.shell_sizing_problem`: the PSHELL T of the
generated wing box's skins and spars and both points' 20 flaps, minimum mass under von Mises
(KS) limits of every part at both points, |HM|, the 2.5 g tip deflection and divergence.
"""

import sys
import time
from pathlib import Path

from mdao_trim.optimize.driver_results import driver_summary
from mdao_trim.optimize.ipopt_driver import make_driver
from mdao_trim.plots import plot_shell_sizing
from mdao_trim.studies.shell_wing import (
    ACTIVE_TOL,
    DRIVER_TOL,
    PARTS,
    POINTS,
    shell_sizing_problem,
)

sys.path.insert(0, str(Path(__file__).parent))
from _sizing_cli import run_sizing, sizing_parser  # noqa: E402  (the scripts' shared CLI)


def solve(driver_name):
    """Run the sizing problem; return the JSON dictionary of the entry point."""
    start = time.perf_counter()
    problem = shell_sizing_problem(make_driver(driver_name, tol=DRIVER_TOL[driver_name]))
    sizing = problem.model.wing.sizing
    start_mass = float(sizing.structural_weight(sizing.values))
    problem.run_driver()
    x = problem.get_val("property_sizing")
    wall_s = time.perf_counter() - start
    out = driver_summary(problem, driver_name, wall_s, ACTIVE_TOL) | {
        "mass_kg": float(problem.get_val("structural_mass")[0]),
        "start_mass_kg": start_mass,
        "objective": float(problem.get_val("objective.equivalent_mass")[0]),
        "thickness_mm": {
            part: [
                float(1e3 * x[i]) for i, v in enumerate(sizing.variables) if v.pid // 1000 == block
            ]
            for part, block in PARTS.items()
        },  # fmt: skip
        "flaps_deg": {
            name: [float(v) for v in problem.get_val(f"points_{name}.flap_rotations", units="deg")]
            for name in POINTS
        },
        "ks_failure": {  # the largest of each part's property aggregates
            name: {
                part: float(problem.get_val(f"points_{name}.{part}_failure.ks_failure").max())
                for part in PARTS
            }
            for name in POINTS
        },  # fmt: skip
        "tip_deflection_m": float(problem.get_val("points_maneuver.tip_deflection")[0]),
        "inverse_q_divergence_per_Pa": float(problem.get_val("inverse_q_divergence")[0]),
        "cruise_CD": float(problem.get_val("points_cruise.CD")[0]),
        "maneuver_WRBM_Nm": float(problem.get_val("points_maneuver.WRBM")[0]),
    }
    out["active_stress_constraints"] = [c for c in out["active_constraints"] if "failure" in c]
    problem.cleanup()
    return out


def main(argv=None):
    parser = sizing_parser(__doc__)
    parser.add_argument("--plots", help="folder for shell_sizing.png")
    args = parser.parse_args(argv)
    keys = ("driver", "converged", "mass_kg", "objective")
    out, status = run_sizing(parser, args, lambda a: solve(a.driver), keys)
    if args.plots:
        plot_shell_sizing(out, args.plots)
    return status


if __name__ == "__main__":
    raise SystemExit(main())
