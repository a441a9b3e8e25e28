"""SUBCOM / SUBSEQ subcase combinations (`model.nastran.combinations`, `static_analysis.combined`)
against MSC's v10112 demonstration deck, the QRG's rules, and what is refused."""

import json
from pathlib import Path

import numpy as np
import pytest

from mdao_trim.model.nastran import read_deck
from mdao_trim.model.nastran.static import read_static
from mdao_trim.static_analysis import StaticCase

DATA = Path(__file__).parents[1] / "data" / "static"
V10112 = DATA / "subcom_v10112"
STRIP = (DATA / "strip.bdf").read_text()


@pytest.fixture(scope="module")
def v10112():
    case = StaticCase.from_deck(V10112 / "v10112.bdf")
    msc = json.loads((V10112 / "msc_results.json").read_text())["subcases"]
    return case, case.results(), msc


@pytest.mark.verification
def test_v10112_matches_msc(v10112):
    """Displacements of SUBCASE 10, 20 and SUBCOM 30, 40 to 1.6e-7 of each largest (test
    1e-6); the ply stresses to 2.2e-7 of each subcase's largest (the op2's single precision),
    SUBCOM 30's with its TEMP(LOAD) of -200 taken out; HILL failure indices (MSC prints 6
    digits: 0.805737, 0.978196 of SUBCOM 30; 0.031324, 0.983196 of 40) to 1e-6."""
    case, results, msc = v10112
    assert [s.subcase.id for s in case.solutions] == [10, 20, 30, 40]
    for sid, ref in msc.items():
        ours = results["subcases"][sid]
        u = np.array([ours["displacements"][g][:3] for g in ref["displacements"]])
        d = np.array([v[:3] for v in ref["displacements"].values()])
        assert np.abs(u - d).max() <= 1e-6 * np.abs(d).max(), sid
        rows = ours["stresses"]["cquad4_composite_stress"]["rows"]
        s = np.array([[r["o11"], r["o22"], r["t12"]] for r in rows])
        s_ref = np.array([r[2:5] for r in ref["ply_stresses"]])
        assert np.abs(s - s_ref).max() <= 1e-6 * np.abs(s_ref).max(), sid
        key = "failure_index_for_ply (direct stress/strain)"
        fi = np.array([r[key] for r in ours["failure_indices"]["cquad4_composite_force"]["rows"]])
        assert np.abs(fi - np.array([r[2] for r in ref["failure_indices"]])).max() < 1e-6, sid


def test_v10112_labels_stay_with_their_subcases(v10112):
    """pyNastran reads a SUBCOM's statements into the SUBCASE before it: split out, SUBCASE 20
    keeps its own label and has no temperature; each SUBCOM its label and terms."""
    case, _, _ = v10112
    by_id = {s.subcase.id: s.subcase for s in case.solutions}
    assert by_id[20].label == "COEFFICIENTS OF NX/T ; NX= 12. FOR T=12."
    assert by_id[20].load.temperature is None
    combos = {c.id: c for c in case.deck.combinations}
    assert combos[30].terms == [(10, -200.0), (20, 3400.0)]
    assert combos[40].terms == [(20, 5320.0)]  # the last subcase before it
    assert combos[30].label.startswith("HILL FAILURE IN INNER LAYER")


def _strip(tmp_path, case_control):
    """The strip deck with LOAD 10 (its tip FORCE) and a second load set 11 (twice it), and
    the given subcase blocks."""
    text = STRIP.replace("SUBCASE 1\n   LABEL = TIP LOAD\n   SPC = 1\n   LOAD = 10\n", case_control)
    text = text.replace("ENDDATA", "LOAD    11      2.      1.      10\nENDDATA")
    path = tmp_path / "strip.bdf"
    path.write_text(text)
    return path


def test_a_combination_is_the_sum_of_its_subcases(tmp_path):
    """SUBCOM 3 = 1.5 x 1 - 0.25 x 2 (its SUBSEQ continued on a second line) on the strip:
    displacements, SPC forces, applied load and the grid point force balance are the factors'
    sum of the subcases' (linear), to round-off."""
    blocks = ("SUBCASE 1\n SPC = 1\n LOAD = 10\nSUBCASE 2\n SPC = 1\n LOAD = 11\n"
              "SUBCOM 3\n LABEL = BOTH\n SUBSEQ = 1.5,\n -0.25\n GPFORCE = ALL\n")  # fmt: skip
    case = StaticCase.from_deck(_strip(tmp_path, blocks))
    one, two, three = case.solutions
    assert three.subcase.id == 3 and three.subcase.label == "BOTH"
    for name in ("displacements", "spc_forces", "load"):
        expected = 1.5 * getattr(one, name) - 0.25 * getattr(two, name)
        assert np.abs(getattr(three, name) - expected).max() <= 1e-14 * np.abs(expected).max()
    rows = {tuple(r[:3]): np.array(r[3:]) for r in case.grid_point_forces(three).rows()}
    single = {tuple(r[:3]): np.array(r[3:]) for r in case.grid_point_forces(one).rows()}
    for key, value in single.items():  # 1.5 x 1 - 0.25 x (2 x 1) = subcase 1
        assert np.abs(rows[key] - value).max() <= 5e-10 * max(1.0, np.abs(value).max())  # 8.5e-11


def test_a_plot_section_ends_the_last_combination(tmp_path):
    """OUTPUT(POST) after the last SUBCOM (the pyNastran repository's a101x.dat, refused as
    "SUBCOM 3: cannot read 'OUTPUT(POST)'" before) starts the post-processing section: its
    SET and SURFACE are not the combination's."""
    blocks = ("SUBCASE 1\n SPC = 1\n LOAD = 10\nSUBCASE 2\n SPC = 1\n LOAD = 11\n"
              "SUBCOM 3\n SUBSEQ = 1., 1.\nOUTPUT(POST)\nSET 9 = ALL\n"
              "SURFACE 1 SET 9 NORMAL Z\n")  # fmt: skip
    case = StaticCase.from_deck(_strip(tmp_path, blocks))
    one, two, three = case.solutions
    assert case.deck.combinations[0].terms == [(1, 1.0), (2, 1.0)]
    # factors of 1: the combination is the plain sum, to the last bit (measured 0)
    np.testing.assert_array_equal(three.displacements, one.displacements + two.displacements)


@pytest.mark.parametrize(
    "blocks, match",
    [("SUBCASE 1\n SPC = 1\n LOAD = 10\nSUBCOM 2\n SUBSEQ = 1., 2.\n",
      "SUBSEQ has 2 factors, but only 1 static subcases precede it"),
     ("SUBCASE 1\n SPC = 1\n LOAD = 10\nSUBCOM 2\n LABEL = NONE\n", "SUBCOM 2: no SUBSEQ"),
     ("SUBCASE 1\n SPC = 1\n LOAD = 10\nSUBCOM 2\n SUBSEQ = 1.\n LOAD = 10\n",
      "SUBCOM 2: LOAD is not supported in a combination"),
     ("SUBCASE 1\n SPC = 1\n LOAD = 10\nSYMCOM 2\n SYMSEQ = 1.\n",
      "SYMCOM 2: symmetry combinations are not supported")],
)  # fmt: skip
def test_bad_combinations_are_named(tmp_path, blocks, match):
    with pytest.raises(ValueError, match=match):
        read_static(_strip(tmp_path, blocks))


def test_thermal_terms_without_temp_load_warn(tmp_path):
    """A SUBCOM of a thermal subcase without its own TEMP(LOAD): its stresses take no thermal
    strain out, as NASTRAN computes them; said once."""
    text = (
        (V10112 / "v10112.bdf")
        .read_text()
        .replace("TEMP(LOAD)=31  $ REQUIRED, SEE AM SECT:2.13\n", "")
    )
    path = tmp_path / "v.bdf"
    path.write_text(text)
    with pytest.warns(UserWarning, match=r"SUBCOM 30 combines the thermal subcases \[10\]"):
        StaticCase.from_deck(path).solutions  # noqa: B018


def test_sol144_refuses_combinations(tmp_path):
    """A static aeroelastic deck with a SUBCOM is refused, naming it (trims do not combine)."""
    from mdao_trim.data import CASES

    text = (
        CASES["goland"].read_text().replace("BEGIN BULK", "SUBCOM 9\n SUBSEQ = 1.\nBEGIN BULK", 1)
    )
    path = tmp_path / "goland.bdf"
    path.write_text(text)
    with pytest.raises(ValueError, match="SUBCOM 9: subcase combinations are not supported"):
        read_deck(path)
