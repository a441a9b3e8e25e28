"""Assembly and set reduction: cantilever, RBE2 links, masses, sizing derivatives, Goland."""

import numpy as np
import pytest
import scipy.sparse as sp
from pyNastran.bdf.bdf import BDF

from mdao_trim.model.grid_records import Cmass2, Conm2, Rbe2, Spc1, Suport
from mdao_trim.model.nastran.structure import read_structure
from mdao_trim.model.structure import Bar, Grid, Structure
from mdao_trim.physics.fem import assemble
from mdao_trim.physics.gset_matrices import rigid_body_matrix
from mdao_trim.physics.spline_flexibility import SplineFlexibility
from tests.snapshots import GOLAND_DECK, GOLAND_WEIGHT

E, G, A, I1, I2, J = 1.0e7, 1.0e6, 1.0, 2.0, 3.0, 2.39  # lbf/ft^2, ft^2, ft^4


@pytest.fixture(scope="module")
def goland():
    model = BDF(debug=False)
    model.read_bdf(str(GOLAND_DECK), xref=True)
    structure = read_structure(model)
    return structure, assemble(structure)


def beam(n, length, offset=(0.0, 0.0, 0.0), **kw):
    """Bars along y (v = +z) on grids 1..n+1, like the Goland wing."""
    grids = [Grid(i + 1, [0.0, length * i / n, 0.0]) for i in range(n + 1)]
    bars = [
        Bar(10 + i, i + 1, i + 2, [0, 0, 1.0], A, I1, I2, J, E, G, wa=offset, wb=offset)
        for i in range(n)
    ]
    return Structure(grids, bars, **kw)


def solve_tip(fem, load):
    f = np.zeros(fem.K_aa.shape[0])
    f[-6:] = load  # the tip grid is last in the a-set
    return np.linalg.solve(fem.K_aa.toarray(), f)[-6:]


def test_cantilever_through_the_set_reduction():
    length, p, t = 20.0, 100.0, 50.0
    fem = assemble(beam(5, length, spc1=[Spc1(1, (1, 2, 3, 4, 5, 6), (1,))]))
    assert fem.K_aa.shape == (30, 30)
    tip = solve_tip(fem, [0, 0, p, 0, 0, 0])
    assert tip[2] == pytest.approx(p * length**3 / (3 * E * I1), rel=1e-10)
    tip = solve_tip(fem, [p, 0, 0, 0, 0, 0])
    assert tip[0] == pytest.approx(p * length**3 / (3 * E * I2), rel=1e-10)
    tip = solve_tip(fem, [0, 0, 0, 0, t, 0])
    assert tip[4] == pytest.approx(t * length / (G * J), rel=1e-10)
    tip = solve_tip(fem, [0, p, 0, 0, 0, 0])
    assert tip[1] == pytest.approx(p * length / (E * A), rel=1e-10)


def test_offset_bar_equals_bar_on_offset_points_with_rbe2_links():
    """Explicit construction: bar between the offset points, RBE2 (123456) to the grids."""
    w = np.array([0.6, 0.0, 0.2])
    with_offsets = assemble(beam(1, 2.5, offset=w), check_singular=False)
    grids = [Grid(1, [0, 0, 0]), Grid(2, [0, 2.5, 0]), Grid(3, w), Grid(4, w + [0, 2.5, 0])]
    bars = [Bar(7, 3, 4, [0, 0, 1.0], A, I1, I2, J, E, G)]
    links = [Rbe2(1, 1, (1, 2, 3, 4, 5, 6), (3,)), Rbe2(2, 2, (1, 2, 3, 4, 5, 6), (4,))]
    explicit = assemble(Structure(grids, bars, rbe2=links), check_singular=False)
    assert explicit.a_dofs.tolist() == with_offsets.a_dofs.tolist()
    k1, k2 = with_offsets.K_aa.toarray(), explicit.K_aa.toarray()
    assert np.allclose(k1, k2, rtol=0, atol=1e-10 * abs(k1).max())


def test_rbe2_chain_and_mass_rigid_body_properties():
    """CONM2 (offset + inertia), CMASS2 and an RBE2 chain 1 -> 2 -> 3; weight check."""
    grids = [Grid(1, [0, 0, 0]), Grid(2, [1.0, 0, 0]), Grid(3, [1.0, 2.0, 0.5])]
    c, jc, m = np.array([0.2, -0.1, 0.3]), np.diag([1.0, 2.0, 3.0]), 4.0
    jc[0, 1] = jc[1, 0] = -0.25
    s = Structure(
        grids,
        conm2=[Conm2(5, 3, m, c, jc)],
        cmass2=[Cmass2(6, 2, 5, 7.0)],
        rbe2=[Rbe2(1, 1, (1, 2, 3, 4, 5, 6), (2,)), Rbe2(2, 2, (1, 2, 3, 4, 5, 6), (3,))],
        wtmass=0.5,
    )
    fem = assemble(s)
    cg = grids[2].xyz + c
    expected = np.zeros((6, 6))
    expected[:3, :3] = m * np.eye(3)
    expected[:3, 3:] = -m * np.array([[0, -cg[2], cg[1]], [cg[2], 0, -cg[0]], [-cg[1], cg[0], 0]])
    expected[3:, :3] = expected[:3, 3:].T
    expected[3:, 3:] = jc + m * (cg @ cg * np.eye(3) - np.outer(cg, cg))
    expected[4, 4] += 7.0
    d = rigid_body_matrix(s)
    assert np.allclose(d.T @ fem.M_gg @ d / s.wtmass, expected)
    # No elastic element: AUTOSPC removes the 6 independent DOF and the a-set is empty.
    assert fem.K_aa.shape == (0, 0) and len(fem.autospc) == 6


def test_sizing_jacobian_is_exact_and_vjp_matches(goland):
    structure, fem = goland
    rng = np.random.default_rng(0)
    u, psi = rng.standard_normal((2, fem.K_aa.shape[0]))
    jac = fem.sizing_jacobian(u)
    assert jac.shape == (fem.K_aa.shape[0], 4 * len(fem.bar_ids))
    assert np.allclose((fem.stiffness_aa(fem.sizing) - fem.K_aa).toarray(), 0.0)
    for e, k in [(0, 1), (3, 2), (7, 3), (10, 0)]:
        step = np.zeros_like(fem.sizing)
        step[e, k] = 0.01 * fem.sizing[e, k]
        dk = (fem.stiffness_aa(fem.sizing + step) - fem.K_aa) @ u / step[e, k]
        col = jac[:, 4 * e + k].toarray().ravel()
        assert np.allclose(col, dk, rtol=1e-7, atol=1e-7 * abs(dk).max())
    assert np.allclose(fem.sizing_vjp(psi, u).ravel(), jac.T @ psi)
    rows, cols = fem.sizing_jacobian_pattern()
    dense = np.zeros(jac.shape)
    dense[rows, cols] = fem.sizing_jacobian_values(u, (rows, cols))
    assert np.array_equal(dense, jac.toarray())
    assert len(set(zip(rows, cols, strict=True))) == len(rows)
    # the dense forms equal the sparse ones
    dense_jac, scale = fem.sizing_jacobian(u, dense=True), abs(jac).max()
    np.testing.assert_allclose(dense_jac, jac.toarray(), atol=1e-14 * scale)
    k = fem.stiffness_aa(fem.sizing)
    np.testing.assert_array_equal(fem.stiffness_aa(fem.sizing, dense=True), k.toarray())


def test_goland_weight_check(goland, goland_reference):
    structure, fem = goland
    wc = goland_reference["weight_check"]
    mo = rigid_body_matrix(structure) @ np.eye(6)
    mo = mo.T @ fem.M_gg @ mo / structure.wtmass
    ref = np.array(wc["MO"])
    # the f06's 7 digits (967446.2: half a unit is 5e-8 of the largest); measured 5.2e-8
    assert np.allclose(mo, ref, rtol=0, atol=5e-7 * abs(ref).max())
    mass = mo[0, 0]
    assert mass == pytest.approx(GOLAND_WEIGHT, rel=1e-12)  # RHO * A * L = 359.98 * 20
    # c.g. seen by the mass in each direction, as the f06 prints it (own axis printed 0).
    cg_dir = {
        "X": (0.0, -mo[0, 5] / mass, mo[0, 4] / mass),
        "Y": (mo[1, 5] / mass, 0.0, -mo[1, 3] / mass),
        "Z": (-mo[2, 4] / mass, mo[2, 3] / mass, 0.0),
    }
    for axis, (x, y, z) in cg_dir.items():
        printed = wc["mass_axis_system"][axis]
        # measured 1.8e-15
        assert [x, y, z] == pytest.approx([printed[k] for k in ("x_cg", "y_cg", "z_cg")], abs=1e-12)
    assert cg_dir["Z"][0] == pytest.approx(0.6, rel=1e-12)  # the offset line, not x = 0
    cg = np.array([cg_dir["Y"][0], cg_dir["Z"][1], cg_dir["X"][2]])
    i_s = mo[3:, 3:] - mass * (cg @ cg * np.eye(3) - np.outer(cg, cg))
    # the f06's 16201.21: half a unit is 3.1e-7; measured 2.0e-7
    assert np.allclose(np.diag(i_s), np.diag(wc["I_S"]), rtol=1e-6)
    assert i_s[1, 1] == pytest.approx(16201.21, rel=1e-9)  # CMASS2 only; bar mass on its c.g.
    assert fem.M_gg.sum() > 0 and np.allclose((fem.M_gg - fem.M_gg.T).data, 0.0)


def test_goland_a_set_and_rigid_body_modes(goland):
    structure, fem = goland
    k = fem.K_aa
    assert k.shape == (86, 86)  # 43 grids * 6 - 28 RBE2 * 3 - SPC1 4 - AUTOSPC 84
    assert abs(k - k.T).max() <= 1e-12 * abs(k).max()
    deps = {g for r in structure.rbe2 for g in r.dependent}
    assert {tuple(p) for p in fem.autospc} == {(g, c) for g in deps for c in (1, 2, 6)}
    assert fem.a_dofs[fem.r].tolist() == [[200, 3], [200, 5]]
    assert not {(1, c) for c in (1, 2, 4, 6)} & {tuple(p) for p in fem.a_dofs}
    k_ll = k[fem.l][:, fem.l].toarray()
    eig = np.linalg.eigvalsh(k_ll)
    # Nonsingular once the SUPORT DOF are removed: the fuselage bars (E = 1e10) make the
    # condition number 4e8, still far from round-off.
    assert eig.min() > 3e3 and eig.min() > 1e-10 * eig.max()
    assert np.linalg.matrix_rank(k.toarray(), tol=1e-9 * abs(k).max()) == 84
    flexibility = SplineFlexibility(
        fem.k_ll, k[fem.l][:, fem.r], fem.M_aa, sp.csr_matrix((0, k.shape[0])), fem.l, fem.r
    )
    d_a = flexibility.D_a
    d = d_a[fem.l]
    rigid = rigid_body_matrix(structure, ref=structure.xyz(200))[fem.a_to_g]
    # SUPORT TZ = 1 is a plunge, RY = 1 a pitch about grid 200 (x = 0.6).
    assert np.allclose(d, rigid[fem.l][:, [2, 4]], rtol=0, atol=1e-10)
    assert np.allclose(rigid[fem.r][:, [2, 4]], np.eye(2))
    assert np.allclose(d_a, rigid[:, [2, 4]], rtol=0, atol=1e-10)
    assert abs(k @ d_a).max() < 1e-9 * abs(k).max()  # rigid modes give zero a-set forces
    tip = list(fem.a_dofs[fem.l].tolist()).index([17, 3])
    assert d[tip].tolist() == pytest.approx([1.0, 0.6])


def test_goland_free_structure_rigid_modes_give_zero_forces(goland):
    structure, fem = goland
    d = rigid_body_matrix(structure, ref=[3.0, -2.0, 1.0])
    assert abs(fem.K_gg @ d).max() < 1e-9 * abs(fem.K_gg).max()


def test_set_errors():
    fixed = [Spc1(1, (1, 2, 3, 4, 5, 6), (1,))]
    with pytest.raises(ValueError, match="K_ll is singular"):
        assemble(beam(2, 4.0))
    s = beam(2, 4.0, spc1=fixed, suport=[Suport(1, (3,))])
    with pytest.raises(ValueError, match=r"SUPORT DOF grid 1 T3 is constrained \(SPC1"):
        assemble(s)
    # no bending stiffness in plane 1 (v along z): the SUPORT T3 at the free end has none
    soft = Structure(
        [Grid(1, [0, 0, 0]), Grid(2, [0, 1.0, 0])],
        [Bar(1, 1, 2, [0, 0, 1.0], A, 0.0, I2, J, E, G, pid=7)],
        spc1=fixed,
        suport=[Suport(2, (3,))],
    )
    message = r"SUPORT DOF grid 2 T3 has no stiffness \(AUTOSPC; the bars at it: CBAR 1 \(PBAR 7:"
    with pytest.raises(ValueError, match=message + r" EI1 = 0\)\)"):
        assemble(soft)
    grids = [Grid(1, [0, 0, 0]), Grid(2, [0, 1.0, 0]), Grid(3, [1.0, 0, 0])]
    bars = [Bar(1, 1, 2, [0, 0, 1.0], A, I1, I2, J, E, G)]
    rbe = [Rbe2(5, 1, (3,), (3,))]
    with pytest.raises(ValueError, match=r"SPC1 constrains RBE2 dependent DOF \[\(3, 3\)\]"):
        assemble(Structure(grids, bars, rbe2=rbe, spc1=[Spc1(1, (3,), (3,))]))
    twice = rbe + [Rbe2(6, 2, (3, 4), (3,))]
    with pytest.raises(ValueError, match="already dependent in RBE2 5"):
        assemble(Structure(grids, bars, rbe2=twice))


def test_a_set_matrices_are_the_reduced_g_set_ones(goland):
    structure, fem = goland
    t = fem.T_ga
    for reduced, full in ((fem.K_aa, fem.K_gg), (fem.M_aa, fem.M_gg)):
        expected = (t.T @ full @ t).toarray()
        assert np.allclose(reduced.toarray(), expected, rtol=0, atol=1e-14 * abs(expected).max())
    # every column of T_ga is one a-set DOF: unit at its own g-set DOF
    assert np.array_equal(t.toarray()[fem.a_to_g], np.eye(len(fem.a_to_g)))


def test_sizing_jacobian_pattern_lists_the_a_set_dof_of_each_bar(goland):
    _, fem = goland
    rows, cols = fem.sizing_jacobian_pattern()
    t = fem.T_ga.toarray()
    expected_rows, expected_cols = [], []
    for e, dofs in enumerate(fem.edofs):
        a_dofs = np.flatnonzero(np.any(t[dofs] != 0.0, axis=0))
        expected_rows += [a_dofs] * 4
        expected_cols += [np.full(a_dofs.size, 4 * e + k) for k in range(4)]
    assert np.array_equal(rows, np.concatenate(expected_rows))
    assert np.array_equal(cols, np.concatenate(expected_cols))


def test_rbe2_closed_loop_is_an_error():
    grids = [Grid(1, [0, 0, 0]), Grid(2, [1.0, 0, 0]), Grid(3, [0, 1.0, 0])]
    bars = [Bar(1, 1, 3, [0, 0, 1.0], A, I1, I2, J, E, G)]
    loop = [Rbe2(1, 1, (1, 2, 3, 4, 5, 6), (2,)), Rbe2(2, 2, (1, 2, 3, 4, 5, 6), (1,))]
    with pytest.raises(ValueError, match="closed dependency loop"):
        assemble(Structure(grids, bars, rbe2=loop))
