"""The shell wing-box sizing example: check_totals of the nested problem, SLSQP = IPOPT, JSON.

`mdao_trim.studies.shell_wing`: the PSHELL T of 120 skin and spar properties and both points'
20 flaps of the generated wing box (`mdao_trim/data/wingbox_sol144.bdf`), von Mises (KS),
|HM|, tip-deflection and divergence constraints.
"""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from mdao_trim.optimize.ipopt_driver import make_driver
from mdao_trim.studies.shell_wing import shell_sizing_problem
from tests.optional import needs_ipopt

ROOT = Path(__file__).resolve().parents[1]
KEYS = set(
    "driver converged mass_kg start_mass_kg objective iterations model_evals deriv_evals wall_s"
    " active_constraints active_stress_constraints thickness_mm flaps_deg ks_failure".split()
)


def test_check_totals_of_the_nested_problem():
    """Totals of the objective and every constraint (through the trim states, the shell
    stresses and the KS aggregates; forward mode, which "auto" picks: 160 design variables,
    293 responses) with respect to the 120 thicknesses and 40 flaps, against a central
    difference along a random direction (step 1e-6), at a design away from the start
    (thicknesses 0.7-1 x the deck's, flaps +-4 deg): measured 1.8e-7 of the largest (the
    thicknesses, through the stiffness and the trim's inertia: the difference's round-off,
    2.0e-6 at step 1e-7) and 2.8e-10 (the flaps); the issue asks 1e-5."""
    problem = shell_sizing_problem(make_driver("slsqp"))
    rng = np.random.default_rng(0)
    problem.set_val("points_maneuver.flap_rotations", np.radians(np.linspace(4, -4, 20)))
    problem.set_val("points_cruise.flap_rotations", np.radians(np.linspace(1, -1, 20)))
    x = problem.get_val("property_sizing")
    problem.set_val("property_sizing", x * rng.uniform(0.7, 1.0, x.size))
    problem.run_model()
    data = problem.check_totals(
        method="fd", form="central", step=1e-6, directional=True, out_stream=None
    )
    for (_, wrt), result in data.items():
        analytic = result["J_fwd"] if "J_fwd" in result else result["J_rev"]  # mode "auto"
        reference = np.abs(result["J_fd"]).max()
        assert reference > 0.0
        error = np.abs(analytic - result["J_fd"]).max() / reference
        assert error < (1.8e-6 if wrt == "property_sizing" else 2.8e-9), (wrt, error)


@pytest.mark.verification
@needs_ipopt
def test_slsqp_and_ipopt_same_mass(tmp_path):
    """Both drivers at once (70-180 s each, one core each), one-thread BLAS as in CI: the same
    mass to 1.3e-9 and objective to 2.2e-7 (measured; 1.5e-6 / 1.2e-6 and 2.1e-9 on other
    round-off paths of IPOPT, tol 1e-6, with earlier code); the issue asks 1e-4 of the weight:
    the test allows 10x the worst seen (1.6e-6). Active within ACTIVE_TOL 1e-5: 72 stress
    aggregates with SLSQP, 37 - 72 with IPOPT (its others a few 1e-6 inside;
    docs/sizing.md); the issue asks at least one."""
    script = ROOT / "run_scripts" / "size_shell_wing.py"
    runs = {}
    for driver in ("slsqp", "ipopt"):
        cmd = [sys.executable, str(script), "--driver", driver]
        cmd += ["--json", str(tmp_path / f"{driver}.json"), "--plots", str(tmp_path / driver)]
        runs[driver] = subprocess.Popen(cmd, cwd=tmp_path)
    results = {}
    for driver, run in runs.items():
        assert run.wait(timeout=1200) == 0, driver
        results[driver] = json.loads((tmp_path / f"{driver}.json").read_text())
        assert KEYS <= set(results[driver]) and results[driver]["converged"]
        assert (tmp_path / driver / "shell_sizing.png").stat().st_size > 10_000
    a, b = results["slsqp"], results["ipopt"]
    assert abs(a["mass_kg"] - b["mass_kg"]) <= 1.6e-5 * a["mass_kg"]  # 10x the measured
    assert abs(a["objective"] - b["objective"]) <= 1.2e-5 * a["objective"]
    assert a["mass_kg"] < 0.95 * a["start_mass_kg"]
    assert len(a["active_stress_constraints"]) == 72, a["active_stress_constraints"]
    assert len(b["active_stress_constraints"]) >= 1, b["active_constraints"]
