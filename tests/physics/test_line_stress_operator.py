"""Line-element sizing stresses: the stress tables' longitudinal stresses as one matrix."""

from types import SimpleNamespace

import numpy as np
import openmdao.api as om
import pytest
import scipy.sparse as sp

from mdao_trim.components.shell_stress import LineStress
from mdao_trim.model.aero import UnitSystem
from mdao_trim.physics.line_stress_operator import LineStresses
from mdao_trim.physics.property_fields import parse_variables
from mdao_trim.physics.property_sizing import PropertySizing
from mdao_trim.physics.stress_recovery import basic_displacements, stress_tables
from mdao_trim.static_analysis import StaticCase
from tests.optional import needs_shared, shared_model
from tests.physics.test_property_sizing_bars import _read


def _expected(tables):
    """{(element, point): longitudinal stress} of NASTRAN's line-element stress tables."""
    out = {}
    for name in ("crod_stress", "conrod_stress"):
        for r in tables.get(name, {"rows": []})["rows"]:
            out[r["id"][0], 1] = r["axial"]
    for r in tables.get("cbar_stress", {"rows": []})["rows"]:
        for k, key in enumerate(f"s{i}{end}" for end in "ab" for i in range(1, 5)):
            out[r["id"][0], k + 1] = r["axial"] + r[key]
    station = {}
    for r in tables.get("cbeam_stress", {"rows": []})["rows"]:
        eid = r["id"][0]
        base = 4 * station.get(eid, 0)
        station[eid] = station.get(eid, 0) + 1
        for k, key in enumerate(("sxc", "sxd", "sxe", "sxf")):
            out[eid, base + k + 1] = r[key]
    return out


@pytest.fixture(scope="module")
def deck():
    case = StaticCase.from_deck(shared_model("structures/static_solid_shell_bar.bdf"))
    s = case.deck.structure
    u_g = case.solutions[0].displacements
    u = basic_displacements(s, u_g).ravel()
    op = LineStresses(s, SimpleNamespace(T_ga=sp.identity(u.size, format="csr")))
    return op, u, _expected(stress_tables(s, u_g))


@needs_shared
def test_line_stresses_are_the_stress_tables(deck):
    """CROD, CBAR (8 points) and CBEAM (4 points per station) of static_solid_shell_bar.bdf
    (NX) from the probed matrix, against the tables of the same displacements: measured 1.5e-16
    of the largest."""
    op, u, expected = deck
    assert {tuple(r) for r in op.rows} == set(expected)
    ref = np.array([expected[tuple(r)] for r in op.rows])
    assert np.abs(op.stresses(u) - ref).max() <= 1.5e-15 * np.abs(ref).max()


@needs_shared
def test_line_stresses_refuse_what_is_not_there():
    s = StaticCase.from_deck(shared_model("structures/TestStressTemp.bdf")).deck.structure
    fe = SimpleNamespace(T_ga=sp.identity(6 * len(s.grids), format="csr"))
    with pytest.raises(ValueError, match="no CROD, CONROD, CBAR, CBEAM elements"):
        LineStresses(s, fe)
    with pytest.raises(ValueError, match="choose among"):
        LineStresses(s, fe, cards=("CQUAD4",))


def test_trimmed_stringer_stresses_of_the_wing_box():
    """The generated wing box's 248 plain CBARs (stringers, fuselage stick) in its trimmed
    elastic deformation: ``R u_a`` through T_ga (RBE2, RBE3, SUPORT) equals the tables of
    ``mdao-trim sol144 --stresses`` (`sol144_results.trimmed_stresses`): measured 8.4e-15 of
    the largest."""
    from mdao_trim.sol144_results import trimmed_stresses
    from mdao_trim.studies.shell_wing import wingbox_case

    case = wingbox_case()
    op = LineStresses(case.structure, case.fe)
    expected = _expected(trimmed_stresses(case)[0])
    ref = np.array([expected[tuple(r)] for r in op.rows])
    assert len(ref) == 8 * 248
    assert np.abs(op.stresses(case.trimmed[1]) - ref).max() <= 8.4e-14 * np.abs(ref).max()


def test_sizing_that_moves_the_stresses_is_refused(tmp_path):
    """PBARL / PBEAML DIMi (the recovery points move) and the PBAR fields of a shear-flexible
    bar (K1, K2: 6.1e-3 at a given deformation, test_bar_recovery) change the line stresses
    that R keeps: refused, naming the field, by `LineStresses` and by `LineStress`'s set-up.
    A PBAR of blank K1, K2 passes (1.6e-16), and so does a PBARL whose elements are not in
    the stresses. (PBAR 90 without its I12, which makes NASTRAN ignore K1, K2.)"""
    s, fe = _read(tmp_path, edit=lambda properties: setattr(properties[90], "i12", 0.0))
    assert s.properties[90]["K1"] == 0.8
    op = LineStresses(s, fe)
    op.check_sizing(parse_variables(s, [("PBAR", 91, f) for f in ("A", "I1", "I2", "J")])[0])
    refused = {
        ("PBARL", 10, "DIM1"): "PBARL 10 DIM1 sized: .* recovery points C..F move",
        ("PBEAML", 50, "DIM2"): "PBEAML 50 DIM2 sized: .* recovery points C..F move",
        ("PBAR", 90, "J"): "PBAR 90 J sized: .* shear-flexible",
    }
    for variable, match in refused.items():
        with pytest.raises(ValueError, match=match):
            op.check_sizing(parse_variables(s, [variable])[0])
    LineStresses(s, fe, cards=("CBEAM",)).check_sizing(
        parse_variables(s, [("PBARL", 10, "DIM1")])[0]
    )
    sizing = PropertySizing(s, fe, [("PBARL", 11, "DIM2")])
    component = LineStress(stresses=op, l=fe.l, units=UnitSystem("m", "N"), property_sizing=sizing)
    problem = om.Problem(reports=False)
    problem.model.add_subsystem("line", component)
    with pytest.raises(ValueError, match="PBARL 11 DIM2 sized"):
        problem.setup()
