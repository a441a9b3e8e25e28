"""The finite plate spline (SPLINE1 / SPLINE4 METH = FPS): unit tests, and freedlm.bdf.

freedlm.bdf (NX) and freedlm_msc.bdf (MSC) have 12 SPLINE4 METH FPS (NELEM = MELEM = 10) and
6 IPS. Their rigid splined derivatives are the box loads of each trim variable carried by the
splines to the SET1 grids and summed on the six rigid motions about the AEROS reference point
(RCSID 100 axes); the harness below builds them from the package's lattice, structure and
`vlm.load_coefficients` with `fps_matrices` for the FPS cards.
"""

import json

import numpy as np
import pytest

from mdao_trim.model.nastran import read_cards
from mdao_trim.model.nastran.aero import read_aero
from mdao_trim.model.nastran.structure import read_structure
from mdao_trim.physics import vlm
from mdao_trim.physics.gset_matrices import rigid_body_matrix
from mdao_trim.physics.lattice import VortexLattice
from mdao_trim.physics.spline_fps import fps_matrices
from mdao_trim.physics.spline_matrices import box_transfer, ips_matrices
from tests.optional import needs_shared, shared_model

COEFFICIENTS = vlm.COEFFICIENT_NAMES
RIGID_BODY = ("ANGLEA", "SIDES", "ROLL", "PITCH", "YAW")


def cloud(seed=0, n=25):
    rng = np.random.default_rng(seed)
    return rng.uniform(0.0, [10.0, 30.0], (n, 2)), rng.uniform([-1.0, -1.0], [11.0, 31.0], (40, 2))


# --- unit tests -------------------------------------------------------------------------


def test_planes_are_reproduced_exactly():
    """w = a + b x + c y costs no bending energy and meets every constraint: the plate is that
    plane everywhere, its slope b (rigid motions reproduced, inside and outside the cloud)."""
    points, evals = cloud()
    g_w, g_dwdx = fps_matrices(points, evals, 10, 10)
    for a, b, c in ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (0.3, -1.7, 2.2)):
        plane = a + b * points[:, 0] + c * points[:, 1]
        expected = a + b * evals[:, 0] + c * evals[:, 1]
        assert np.abs(g_w @ plane - expected).max() < 1e-9
        assert np.abs(g_dwdx @ plane - b).max() < 1e-9


def test_passes_through_the_points():
    """DZ = 0: w at a structural point is that point's displacement (G_w at the points = I)."""
    points, _ = cloud(1, 18)
    g_w, _ = fps_matrices(points, points, 8, 6)
    assert np.abs(g_w - np.eye(len(points))).max() < 1e-9


def test_translation_scaling_and_mirror_invariance():
    """The spline depends on the geometry only: shifted and scaled coordinates give the same
    G_w (G_dwdx divided by the scale); mirrored in x, G_w is unchanged and G_dwdx changes
    sign (the mesh is mirrored with the points)."""
    points, evals = cloud(2)
    g_w, g_dwdx = fps_matrices(points, evals, 10, 12)
    shift, factor = np.array([100.0, -40.0]), 3.0
    g_w2, g_dwdx2 = fps_matrices(factor * points + shift, factor * evals + shift, 10, 12)
    assert np.abs(g_w2 - g_w).max() < 1e-8
    assert np.abs(factor * g_dwdx2 - g_dwdx).max() < 1e-8
    mirror = np.array([-1.0, 1.0])
    g_w3, g_dwdx3 = fps_matrices(points * mirror, evals * mirror, 10, 12)
    assert np.abs(g_w3 - g_w).max() < 1e-8
    assert np.abs(g_dwdx3 + g_dwdx).max() < 1e-8


def test_a_finite_plate_is_not_the_infinite_one_but_tends_to_it():
    """On the bare bounding box the free edges change the interpolant (0.35 off IPS per unit
    displacement); on a plate three times the cloud, refined, 0.065 (and less finer still:
    0.016 at 5 x the cloud and 200 x 200 elements, too slow for a unit test)."""
    rng = np.random.default_rng(1)
    points, evals = rng.uniform(0.0, 1.0, (12, 2)), rng.uniform(0.2, 0.8, (30, 2))
    g_ips, _ = ips_matrices(points, evals)
    bare, _ = fps_matrices(points, evals, 40, 40)
    grown, _ = fps_matrices(points, evals, 60, 60, margin=1.0)
    assert 0.3 < np.abs(bare - g_ips).max() < 0.4
    assert np.abs(grown - g_ips).max() < 0.07


def test_bad_input_is_named():
    points, evals = cloud()
    with pytest.raises(ValueError, match="NELEM = 0"):
        fps_matrices(points, evals, 0, 10)
    with pytest.raises(ValueError, match="collinear"):
        fps_matrices(np.column_stack([np.arange(5.0), np.arange(5.0)]), evals, 4, 4)
    with pytest.raises(ValueError, match="GRID 7 and 9"):
        fps_matrices(np.array([[0, 0], [1, 0], [0, 1], [1, 0]]), evals, 4, 4, [5, 7, 8, 9])
    crowded = np.random.default_rng(3).uniform(0.0, 0.1, (40, 2))
    with pytest.raises(ValueError, match="raise NELEM and MELEM"):
        fps_matrices(np.vstack([crowded, [[1.0, 1.0]]]), evals * 0.1, 2, 2)


# --- freedlm.bdf: the rigid splined derivatives ------------------------------------------


class Freedom:
    """Box loads per trim variable, the structure and the splines of one freedom deck."""

    def __init__(self, deck):
        bdf, _ = read_cards(shared_model(f"freedom/{deck}.bdf"))
        self.aero, self.splines, _ = read_aero(bdf)
        bdf.cross_reference()
        self.structure = read_structure(bdf)
        reference = json.loads(shared_model(f"freedom/{deck}_reference.json").read_text())
        self.table = reference["subcases"]["1"]["stability_derivatives"]
        lattice = VortexLattice(self.aero, reference["subcases"]["1"]["aero_reference"]["mach"])
        names = self.aero.control_names
        self.variables = [v for v in self.table["trim_variables"] if v in (*RIGID_BODY, *names)]
        incidence = np.column_stack([
            lattice.rigid_incidence(v) if v in RIGID_BODY
            else lattice.control_incidence.toarray()[:, names.index(v)]
            for v in self.variables
        ])  # fmt: skip
        strengths = lattice.solve(incidence)
        self.unsplined = lattice.coefficients @ strengths
        # box normal force per dynamic pressure per unit trim variable
        self.box_force = vlm.box_load_factors(self.aero)[:, None] * strengths
        self.rigid = rigid_body_matrix(self.structure, self.aero.reference.point).reshape(-1, 6, 6)

    def nastran(self, column):
        values = self.table["values"]
        return np.array([[values[v][c][column] for v in self.variables] for c in COEFFICIENTS])

    def splined(self, fps=fps_matrices):
        """(6, n_variables) coefficients of the spline loads on the structure's rigid motions."""
        xyz = np.array([g.xyz for g in self.structure.grids])
        resultants = np.zeros((6, len(self.variables)))
        for spec in self.splines:
            boxes = self.aero.box_index(spec.box_ids)
            panel = self.aero.panels[self.aero.box_panel[boxes[0]]]
            index = np.array([self.structure.grid_index[g] for g in spec.grid_ids])
            axes = np.array([[1.0, 0.0, 0.0], panel.span_direction])
            points = (xyz[index] - panel.le_root) @ axes.T
            centres = (self.aero.centre[boxes] - panel.le_root) @ axes.T
            if spec.kind == "FPS":
                g_w, g_dwdx = fps(points, centres, spec.nelem, spec.melem)
            else:
                g_w, g_dwdx = ips_matrices(points, centres)
            _, _, g_force = box_transfer(g_w, g_dwdx, self.aero.chord[boxes])
            # normal load on each grid, and the grid's normal motion in each rigid motion
            normal_motion = np.einsum("k,ikj->ij", panel.normal, self.rigid[index, :3, :])
            resultants += normal_motion.T @ (g_force @ self.box_force[boxes])
        return vlm.load_coefficients(self.aero.reference, resultants)

    def error(self, ours, column="rigid_splined"):
        """|ours - NASTRAN| / max(|NASTRAN|, 5 % of the largest |value| of its coefficient)."""
        theirs = self.nastran(column)
        floor = 0.05 * np.abs(theirs).max(axis=1, keepdims=True)
        scale = np.maximum(np.abs(theirs), floor)
        return np.divide(np.abs(ours - theirs), scale, out=np.zeros_like(scale), where=scale > 0)


@pytest.fixture(scope="module", params=["freedlm", "freedlm_msc"])
def freedom(request):
    return Freedom(request.param)


@needs_shared
@pytest.mark.verification
def test_freedom_reads_twelve_fps_splines(freedom):
    fps = [s for s in freedom.splines if s.kind == "FPS"]
    assert len(fps) == 12 and {(s.nelem, s.melem) for s in fps} == {(10, 10)}
    assert sorted(s.spline_id for s in freedom.splines if s.kind == "IPS") == [
        14, 16, 28, 29, 30, 31
    ]  # fmt: skip


@needs_shared
@pytest.mark.verification
def test_freedom_unsplined_columns_are_the_package_box_loads(freedom):
    """The harness's box loads are NASTRAN's: rigid_unsplined to 3.3e-7 (e.g. ANGLEA CMY
    -2.504639, PITCH CMY -29.26379, RUDDER CMZ 8.246034E-02)."""
    assert freedom.error(freedom.unsplined, "rigid_unsplined").max() < 4e-7


@needs_shared
@pytest.mark.verification
def test_freedom_rigid_splined_columns(freedom):
    """Every trim variable and coefficient of rigid_splined within 0.05 % (of max(|value|,
    5 % of the largest |value| of its coefficient)); measured 1.21e-4 for both decks, with
    FPS and with IPS in place of FPS alike: both reproduce rigid motions, so their splined
    columns are the box loads, and the error is NASTRAN's FPS signature itself: ANGLEA CMY
    -2.504525 (splined) against -2.504639 (box loads), PITCH CMY -29.26372 / -29.26379,
    RUDDER CMZ 8.245037E-02 / 8.246034E-02 (the largest, 1.21e-4), ROLL CMZ 6.739657E-03 /
    6.740324E-03. CX, CY, CZ and CMX agree to the printed digits."""
    ours = freedom.splined()
    error = freedom.error(ours)
    assert error.max() < 5e-4
    assert error.max() < 1.3e-4
    # the splined columns are the box loads (rigid motions reproduced), to round-off
    assert np.abs(ours - freedom.unsplined).max() < 1e-9 * np.abs(freedom.unsplined).max()
    # IPS in place of FPS: the same columns
    assert np.abs(freedom.splined(lambda p, c, n, m: ips_matrices(p, c)) - ours).max() < 1e-9
    # what NASTRAN's FPS does and ours does not: the forces and rolling moments agree to
    # the print, the pitching (horizontal panels) and yawing (fin) moments do not
    nastran = freedom.nastran("rigid_splined")
    rows = {c: i for i, c in enumerate(COEFFICIENTS)}
    for coefficient in ("CX", "CY", "CZ", "CMX"):
        assert error[rows[coefficient]].max() < 2e-6, coefficient
    column = freedom.variables.index("ANGLEA")
    assert nastran[rows["CMY"], column] - ours[rows["CMY"], column] == pytest.approx(
        -2.504525 + 2.504639, abs=3e-6
    )


# --- freedlm.bdf: the FPS signature spline by spline (monitor points) ---------------------

# NASTRAN's rigid-air structural monitor (AECOMP on the spline's SET1) minus its aerodynamic
# monitor (AECOMP on its AELIST), at the MONPNT1 point, NX run: a couple about the panel's
# span axis [lbf in], with the forces and the moment about x equal to the print.
NX_FPS_COUPLE = {
    2: 1.062, 3: 0.05292, 7: -0.02609, 8: -0.1986, 9: 0.248, 10: 1.532, 17: -0.001325,
    18: 0.0255, 19: 0.0026, 26: 0.1403, 27: -0.01861,
}  # fmt: skip


@needs_shared
@pytest.mark.verification
def test_freedom_fps_signature_per_spline():
    """At the trim of subcase 1 (its ANGLEA, ELEV_L/R, RUDDER, AILR_L/R, SIDES on the rigid
    lattice) the package's box loads are NASTRAN's aerodynamic monitors of each spline's
    AELIST (6 components, to 2e-6 of the largest), and the loads our splines put on the SET1
    grids are NASTRAN's structural monitors in force and in moment about x; NASTRAN's FPS
    adds a couple about the span axis (NX_FPS_COUPLE, e.g. 1.532 lbf in on 833 lbf for
    CAERO1 100001, 2e-3 of its box pitching couple) that our FPS, reproducing rigid motions,
    has not. The IPS spline 16 (no grid shared with another SET1) matches in all six. Spline
    15 is left out: its SET1 shares grids with the IPS 14."""
    freedom = Freedom("freedlm")
    bdf, _ = read_cards(shared_model("freedom/freedlm.bdf"))
    reference = json.loads(shared_model("freedom/freedlm_reference.json").read_text())
    case = reference["subcases"]["1"]
    monitors = {}  # one MONPNT1 per component: FX .. MZ of an AECOMP
    for kind in ("structural", "aerodynamic"):
        for m in case["monitor_points"][kind]:
            for c, v in m["values"].items():
                monitors.setdefault((kind, m["component"]), {})[c] = v["rigid_air"]
    trim = {t["label"]: t["value"] for t in case["trim_variables"]}
    box_force = freedom.box_force @ np.array([trim[v] for v in freedom.variables])
    box_force *= case["aero_reference"]["q"]
    points = {m.comp: np.asarray(m.xyz, float) for m in bdf.monitor_points}
    components = {
        (c.list_type, c.lists[0]): name
        for name, c in bdf.aecomps.items()
        if c.type == "AECOMP" and len(c.lists) == 1
    }
    xyz = np.array([g.xyz for g in freedom.structure.grids])

    def resultant(forces, normal, where, about):
        load = np.outer(forces, normal)
        return np.concatenate([load.sum(0), np.cross(where - about, load).sum(0)])

    for spec in freedom.splines:
        if spec.spline_id in (14, 15, 28, 29, 30, 31):  # SET1 sharing grids with another
            continue
        card = bdf.splines[spec.spline_id]
        aero_name = components[("AELIST", card.aelist)]
        struct_name = components[("SET1", card.setg)]
        about = points[aero_name]
        boxes = freedom.aero.box_index(spec.box_ids)
        panel = freedom.aero.panels[freedom.aero.box_panel[boxes[0]]]
        index = np.array([freedom.structure.grid_index[g] for g in spec.grid_ids])
        axes = np.array([[1.0, 0.0, 0.0], panel.span_direction])
        pts = (xyz[index] - panel.le_root) @ axes.T
        centres = (freedom.aero.centre[boxes] - panel.le_root) @ axes.T
        matrices = (
            fps_matrices(pts, centres, spec.nelem, spec.melem)
            if spec.kind == "FPS"
            else ips_matrices(pts, centres)
        )
        _, _, g_force = box_transfer(*matrices, freedom.aero.chord[boxes])
        ours_aero = resultant(
            box_force[boxes], panel.normal, freedom.aero.force_point[boxes], about
        )
        ours_struct = resultant(g_force @ box_force[boxes], panel.normal, xyz[index], about)
        nas_aero = np.array(
            [monitors["aerodynamic", aero_name].get(c, np.nan) for c in COEFFICIENTS]
        )
        nas_struct = np.array(
            [monitors["structural", struct_name].get(c, np.nan) for c in COEFFICIENTS]
        )
        big = np.nanmax(np.abs(nas_aero))
        assert np.nanmax(np.abs(ours_aero - nas_aero)) < 2e-6 * big, spec.spline_id
        assert np.abs(ours_struct - ours_aero).max() < 1e-9 * big  # rigid motions reproduced
        # forces and the moment about x: NASTRAN's structural monitor is the aerodynamic one
        assert np.nanmax(np.abs((nas_struct - ours_struct)[:4])) < 2e-6 * big, spec.spline_id
        couple = (np.nan_to_num(nas_struct - nas_aero))[3:] @ panel.span_direction
        if spec.kind == "FPS":
            assert couple == pytest.approx(NX_FPS_COUPLE[spec.spline_id], rel=2e-3, abs=1e-4)
        else:
            assert abs(couple) < 1e-6 * big
