"""The paper's BWB studies on the representative BWB: the qualitative results of Tables 2 and
4 and Figs 6 and 7 (the numbers belong to our model, not the paper's)."""

import numpy as np
import pytest

from mdao_trim.studies import bwb, run_study

pytestmark = pytest.mark.verification

OUTBOARD = ("OUTBD1", "OUTBD2", "OUTBD3", "OUTBD4")


def _spanwise_centroid(result):
    model = bwb.manoeuvre().model
    wing = np.flatnonzero(np.abs(model.strip_dihedral) < 0.5)  # not the winglet
    load = np.asarray(result.span_load)[wing] * model.strip_area[wing]
    return np.sum(load * model.strip_le[wing, 1]) / np.sum(load)


def test_linear_model_trim_equals_the_sol144_trim():
    case, linear = bwb.bwb(), bwb.manoeuvre()
    x = np.array([case.trim_case.fixed_values[n] for n in linear.design_names])
    trim = dict(zip(linear.variables, linear.trim_values()(x), strict=True))
    sol144 = {v["label"]: v["value"] for v in case.trim_variables()}
    for name in ("ANGLEA", "ELEV"):
        assert trim[name] == pytest.approx(sol144[name], rel=1e-9)


def test_min_control_power_saturates_all_four_outboard_flaps():
    """Tables 2 / 4: at minimum sum |HM| (no stall and no HM limit) all four outboard flaps
    run to their upper bound. The paper's Table 2 (present results; ANN+GA and
    derivatives+GA also put the outboard flaps at or near 37.42): AoA 8.37, elevator 2.23,
    INBD1 -9.12, INBD2 -19.81, OUTBD1-4 37.42, rudder 17.82 deg, sum |HM| 2.13e6 lb-in; its
    Case II (Table 4, |delta| <= 30): OUTBD1-4 at 30.00, INBD1 -11.20, INBD2 -13.17.

    Here Case I puts both inboard flaps trailing edge up, as the paper; in Case II INBD1 is up
    but INBD2 goes to +30 (down), unlike the paper's. The trimmed elevator and the rudder
    carry almost no hinge moment (the L1 optimum nulls them)."""
    case_i, case_ii = bwb.control_power()
    names = case_i.flap_names
    for case, bound in ((case_i, 37.42), (case_ii, 30.0)):
        flaps = dict(zip(names, case.flaps_deg, strict=True))
        for name in OUTBOARD:
            assert flaps[name] == pytest.approx(bound)
            assert f"X[{name}] upper" in case.active_constraints
        assert -3.0 <= case.alpha_deg <= 10.0
        hm = dict(zip(bwb.manoeuvre().model.control_names, case.hinge_moments, strict=True))
        assert abs(hm["ELEV"]) < 1e-3 * case.sum_abs_HM
        assert abs(hm["RUDDER"]) < 1e-3 * case.sum_abs_HM
    flaps_i = dict(zip(names, case_i.flaps_deg, strict=True))
    assert flaps_i["INBD1"] < 0.0 and flaps_i["INBD2"] < 0.0
    assert dict(zip(names, case_ii.flaps_deg, strict=True))["INBD1"] < 0.0
    # the tighter bound costs control power
    assert case_ii.sum_abs_HM > case_i.sum_abs_HM


def test_min_wrbm_moves_the_lift_inboard():
    """Table 4, Fig 6: both minimum-WRBM schedules carry the lift further inboard than both
    minimum-control-power ones, and a lower stall limit (Case II) leaves a larger minimum
    WRBM than Case I (c_l,max 1.5). The two objectives conflict: the paper's minimum-WRBM
    schedule costs 4.1 times the minimum control power (8.65e6 vs 2.13e6 lb-in)."""
    controls = bwb.control_power()
    case_i, case_ii = bwb.wrbm()
    least_inboard = min(_spanwise_centroid(c) for c in controls)
    assert _spanwise_centroid(case_i) < _spanwise_centroid(case_ii) < 0.65 * least_inboard
    assert case_i.WRBM < case_ii.WRBM < min(c.WRBM for c in controls)
    assert any(c.startswith("c_l[") for c in case_ii.active_constraints)  # the limit binds
    assert case_i.sum_abs_HM > 4 * max(c.sum_abs_HM for c in controls)


def test_pareto_front_trades_control_power_for_wrbm():
    """Fig 7: at least 10 points; sum |HM| falls as the WRBM bound rises."""
    result = run_study("bwb-pareto")
    front = [c for c in result["cases"] if c["pareto"]]
    assert len(front) >= 10
    wrbm = np.array([c["WRBM"] for c in front])
    hm = np.array([c["sum_abs_HM"] for c in front])
    assert np.all(np.diff(wrbm) > 0) and np.all(np.diff(hm) < 0)
