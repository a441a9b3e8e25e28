"""SOL 144 end-to-end cases on variants of the Goland deck: bad input and single-card edits.

Every variant is written into ``tmp_path`` by editing the text of the Goland deck
(`tests.goland_variants`), so a test shows the exact cards it changes. Bad input: each deck
gives one ValueError naming the problem, and nothing is written beside the deck. The other
edits (a CQUAD4 beside the sticks, q past divergence, an AELINK, a GRAV load) are checked
against a dense solve or the trim of the deck they stand for. The cantilever variants are in
`tests.test_sol144_cantilever`.
"""

import numpy as np
import pytest
from pyNastran.bdf.field_writer_8 import print_card_8

from mdao_trim.physics import vlm
from mdao_trim.physics.validity import PastDivergenceWarning
from mdao_trim.sol144 import Sol144Case
from tests.goland_variants import (
    FLAPS,
    SUPORT_CARD,
    SUPORT_CASE_CONTROL,
    _goland_text,
    _replace,
    _replace_trim,
    _write,
)

SPC_CARD = "SPC1    1       1246    1\n"


def _only_deck_written(tmp_path):
    assert sorted(p.name for p in tmp_path.iterdir()) == ["variant.bdf"]


def test_shell_structure_in_sol144_is_coupled(tmp_path):
    """A CQUAD4 beside Goland's sticks: the structure goes through the general assembly
    (`fem_general`) and the case has its elastic columns."""
    extra = (
        "CQUAD4  9001    9001    3       5       205     203\n"
        "PSHELL  9001    9001    .01\n"
        "MAT1    9001    1.+7            .3\n"
    )
    text = _replace(_goland_text(), "ENDDATA", extra + "ENDDATA")
    case = Sol144Case.from_deck(_write(tmp_path, text))
    assert case.fe.sizing.size == 0  # the general path: no stick sizing variables
    results = case.results()["subcases"]["1"]
    assert "not_computed" not in results
    assert "elastic_restrained" in results["stability_derivatives"]["columns"]


def test_slender_body_without_its_interference_data_is_named(tmp_path):
    # a slender body (fuselage) in front of the wing, its PAERO2 without LTH1 / THI1
    extra = print_card_8(["CAERO2", 300001, 300001, 0, 4, 4, None, None, 3, -5.0, 0.0, 0.0, 10.0])
    extra += print_card_8(["PAERO2", 300001, "Z", 1.0, 1.0])
    text = _replace(_goland_text(), "ENDDATA", extra + "ENDDATA")
    with pytest.raises(ValueError, match=r"PAERO2 300001: interference elements need LTH1"):
        Sol144Case.from_deck(_write(tmp_path, text))
    _only_deck_written(tmp_path)


def test_free_structure_without_suport_says_add_suport_or_clamp(tmp_path):
    text = _replace(_goland_text(), SUPORT_CASE_CONTROL, "")
    text = _replace(text, SUPORT_CARD, "")
    text = _replace(text, SPC_CARD, "")
    text = _replace(text, "SPC     = 1   $ SYMMETRIC CONSTRAINTS\n", "")
    case = Sol144Case.from_deck(_write(tmp_path, text))
    with pytest.raises(ValueError, match=r"(?s)free.*SUPORT.*clamp"):
        case.results()
    _only_deck_written(tmp_path)


def test_free_variables_not_matching_the_suport_dof(tmp_path):
    pairs = [("URDD3", 1.0)] + [(f"FLAP{k}", v) for k, v in enumerate(FLAPS, 1)]  # PITCH FREE
    case = Sol144Case.from_deck(_write(tmp_path, _replace_trim(_goland_text(), pairs=pairs)))
    assert case.trim_case.free_names == ["ELEV", "ANGLEA", "PITCH"]
    with pytest.raises(ValueError, match=r"3 FREE trim variables.*but 2 SUPORT degrees"):
        case.results()
    _only_deck_written(tmp_path)


def test_q_above_divergence_is_solved_as_nastran_does_with_a_warning(tmp_path):
    """Past the restrained divergence pressure (436.8 lbf/ft^2) SOL 144 solves all the same
    (a free aircraft's restrained system may be far past it while it trims: the N2A BWB), so
    do we, with a warning naming q_D: the spline-DOF solution equals the dense a-set one of
    (K_ll - q B_l^T Q_ss B_l) u_l = q B_l^T L - F_l (measured 1.5e-13 on one machine, 1.7e-12
    on another: the dense system's condition, 3.5e5 diagonally scaled, lets its own LAPACK
    solve differ by up to eps x cond = 8e-11 between BLAS kernels), and a clamped wing
    there lifts against its incidence (restrained CZ per ANGLEA < 0). At q_D itself the
    system is singular and refused, naming the divergence pressure."""
    case = Sol144Case.from_deck(_write(tmp_path, _replace_trim(_goland_text(), q=500.0)))
    ae = case.aeroelastic
    with pytest.warns(PastDivergenceWarning, match=r"500 is at or above .*divergence .*436\.8"):
        elastic = ae.restrained(500.0)
    columns, b_l = ae.trim_variables, ae.B_l.toarray()
    k_ll = ae.fe.K_aa.toarray()[np.ix_(ae.l, ae.l)]
    rhs = 500.0 * b_l.T @ columns.spline_loads - np.asarray(columns.inertia)[ae.l]
    u_l = np.linalg.solve(k_ll - 500.0 * b_l.T @ ae.Q_ss @ b_l, rhs)
    dense = columns.strengths + ae.G_s @ (b_l @ u_l)
    assert np.abs(elastic - dense).max() < 1.7e-11 * np.abs(dense).max()
    cz = case.lattice.coefficients[vlm.COEFFICIENT_NAMES.index("CZ")]
    alpha = case.trim_case.names.index("ANGLEA")
    assert (cz @ elastic)[alpha] < 0.0 < (cz @ columns.strengths)[alpha]
    # told once per q and stiffness, not by every solve of the case
    assert np.isfinite(case.results()["subcases"]["1"]["trim_variables"][1]["value"])
    with pytest.warns(PastDivergenceWarning), pytest.raises(ValueError, match=r"divergence"):
        ae.restrained(ae.divergence_pressure())
    _only_deck_written(tmp_path)


def test_set1_naming_missing_grids(tmp_path):
    text = _goland_text()
    start = text.index("SET1    200")
    end = text.index("SPC1    1")
    grids = [401, 402, 403, 404, 405, 1401, 1402, 1403, 1404, 1405, 2401, 2402, 2403, 2404]
    text = text[:start] + print_card_8(["SET1", 200, *grids, 8888, 9999]) + text[end:]
    with pytest.raises(ValueError, match=r"SET1 200 names grids that do not exist: \[8888, 9999\]"):
        Sol144Case.from_deck(_write(tmp_path, text))
    _only_deck_written(tmp_path)


def test_aelink_surface_follows_minus_c_times_its_independent(tmp_path):
    """Goland with FLAP20 left out of the TRIM and linked to ELEV by AELINK C = -0.5: FLAP20 is
    LINKED at -C x ELEV (NASTRAN's printed sign, see TrimCase.linked), and fixing FLAP20 at that
    value instead gives the same ANGLEA and ELEV (the linked trim is that trim)."""
    text = _replace(_goland_text(), "FLAP19  .02284  FLAP20  .018716", "FLAP19  .02284")
    text = _replace(text, "ENDDATA", "AELINK  1       FLAP20  ELEV    -.5\nENDDATA")
    linked = {t["label"]: t for t in Sol144Case.from_deck(_write(tmp_path, text)).trim_variables()}
    assert linked["FLAP20"]["status"] == "LINKED"
    assert linked["FLAP20"]["value"] == pytest.approx(0.5 * linked["ELEV"]["value"], rel=1e-12)
    from pyNastran.bdf.field_writer_8 import print_float_8

    value = print_float_8(linked["FLAP20"]["value"])  # 8 characters: 4 digits (-4.019-3)
    text2 = _replace(_goland_text(), "FLAP20  .018716", f"FLAP20  {value:>8}")
    case = Sol144Case.from_deck(_write(tmp_path, text2))
    fixed = {t["label"]: t["value"] for t in case.trim_variables()}
    assert fixed["ELEV"] == pytest.approx(linked["ELEV"]["value"], rel=1.2e-5)  # 1.2e-6
    assert fixed["ANGLEA"] == pytest.approx(linked["ANGLEA"]["value"], rel=1.2e-5)  # 3.9e-7


def test_grav_load_in_the_trim_is_the_acceleration_of_urdd3(tmp_path):
    """A subcase LOAD enters the trim equations (NASTRAN's SOL 144): Goland trimmed with URDD3
    = 0 and a GRAV of 1 g downward (1 / AUNITS) is Goland at URDD3 = 1, ANGLEA and ELEV to
    1e-12 (measured 3e-16): the weight is the inertial load of 1 g."""
    base = {
        t["label"]: t["value"]
        for t in Sol144Case.from_deck(_write(tmp_path, _goland_text())).trim_variables()
    }
    g = 1.0 / 0.031081  # PARAM AUNITS of the Goland deck
    text = _replace(_goland_text(), "URDD3   1.  ", "URDD3   0.  ")
    text = _replace(text, "  TRIM = 1        $ HIGH SPEED LEVEL FLIGHT", "  TRIM = 1\n  LOAD = 77")
    text = _replace(text, "ENDDATA", f"GRAV,77,0,{g!r},0.,0.,-1.\nENDDATA")
    grav = {
        t["label"]: t["value"]
        for t in Sol144Case.from_deck(_write(tmp_path, text)).trim_variables()
    }
    assert grav["URDD3"] == 0.0
    for name in ("ANGLEA", "ELEV"):
        assert grav[name] == pytest.approx(base[name], rel=1e-12)
