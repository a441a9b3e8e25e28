"""The reduction g -> n -> f -> a, AUTOSPC and the sparse factorization's mechanism check.

Small synthetic frames, plates and trusses against dense computations (a Lagrange-multiplier
solve of the unreduced equations, the Schur complement, Guyan's T^T M T), and the HA144F
stick model (RBAR, MPC, SPC1, OMIT1) read with pyNastran.
"""

import numpy as np
import pytest
import scipy.sparse as sp

from mdao_trim.physics import laminate
from mdao_trim.physics.autospc import SparseFactorization, factor_stiffness
from mdao_trim.physics.beam import bar_lumped_mass, bar_unit_stiffness, point_mass, rigid_offset
from mdao_trim.physics.conditioning import Factorization, IllConditionedError, stiffness_scaling
from mdao_trim.physics.constraints import (
    mpc,
    rbe2,
)
from mdao_trim.physics.grid_table import GridTable
from mdao_trim.physics.rbe3 import rbe3
from mdao_trim.physics.sets import (
    reduce_sets,
    spc_set,
)
from mdao_trim.physics.shell import quad4_stiffness
from mdao_trim.physics.solid_hexa20 import HEX8_EDGES
from tests.physics import ha144f_harness

STIFFNESS = np.array([7.0e3, 40.0, 25.0, 30.0])  # EA, EI1, EI2, GJ


def assemble(n_dof, dofs, blocks):
    """Sparse sum of element blocks (n_e, k, k) on g-set DOF (n_e, k)."""
    rows = np.repeat(dofs[:, :, None], dofs.shape[1], axis=2)
    cols = np.repeat(dofs[:, None, :], dofs.shape[1], axis=1)
    return sp.csr_matrix((blocks.ravel(), (rows.ravel(), cols.ravel())), shape=(n_dof,) * 2)


def bars(grids, ends, sizing=STIFFNESS, mass=0.3):
    """K_gg and lumped M_gg of bars between grid indices ``ends`` (n, 2)."""
    ends = np.asarray(ends)
    xa, xb = grids.xyz[ends[:, 0]], grids.xyz[ends[:, 1]]
    axis = xb - xa
    v = np.where(
        np.abs(axis[:, 2:]) < 0.9 * np.linalg.norm(axis, axis=1)[:, None],
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 0.0],
    )
    unit = bar_unit_stiffness(xa, xb, v, np.zeros(3), np.zeros(3))
    dofs = (6 * ends[:, :, None] + np.arange(6)).reshape(-1, 12)
    k = assemble(grids.n_dof, dofs, np.einsum("k,ekij->eij", sizing, unit))
    m = assemble(
        grids.n_dof,
        dofs,
        bar_lumped_mass(xa, xb, np.zeros(3), np.zeros(3), np.full(len(ends), mass)),
    )
    return k, m


def frame():
    """A 3D frame of 8 grids with RBE2, RBE3 and MPC; grid 9 hangs on the RBE3 only."""
    xyz = [
        [0, 0, 0],
        [2, 0, 0],
        [2, 2, 0],
        [0, 2, 0],
        [0, 0, 2],
        [2, 0, 2],
        [2, 2, 2.5],
        [0.5, 2, 2],
        [1, 1, 0.2],
        [2.5, 2.5, 3],
    ]
    grids = GridTable(np.arange(1, 11), xyz)
    ends = [*HEX8_EDGES, (0, 2)]  # the cube's edges and one face diagonal
    k, m = bars(grids, ends)
    cons = [
        rbe3(grids, 1, 9, "123456", [(1.0, "123", [1, 2, 3]), (2.0, "123", [4])]),
        rbe2(grids, 2, 9, "123456", [10]),  # chained on the RBE3 reference
        mpc(grids, 3, [(5, 3, 1.0), (6, 3, -0.5), (8, 2, 0.25)]),
    ]
    return grids, k, m, cons


def test_the_reduction_solves_the_constrained_equations_of_a_frame():
    grids, k, m, cons = frame()
    spc = spc_set(grids, [("SPC1 1", 1, "123456", 0.0), ("SPC 2", 2, "3", 0.01)])
    omit = grids.dofs([3, 4], range(1, 7), "OMIT1")[:-2]  # grid 3 all, grid 4 T1-R1
    red = reduce_sets(k, m, grids, cons, spc, omit=omit)
    assert red.singularities.constrained.sum() == 0
    p_g = np.random.default_rng(3).standard_normal(grids.n_dof)
    p_a = red.a.load(red.f.load(red.mpcs.T_gn.T @ p_g))
    u_a = np.linalg.solve(red.a.K_aa.toarray(), p_a)
    u_g = red.recover(u_a, red.f.load(red.mpcs.T_gn.T @ p_g))
    # dense reference: the g-set equations with the element rows u_m - G u_n = 0 (chains not
    # substituted) and the SPCs as Lagrange multipliers
    rows = [np.eye(grids.n_dof)[c.m] - _spread(c, grids.n_dof) for c in cons]
    rows.append(np.eye(grids.n_dof)[spc.dofs])
    c = np.vstack(rows)
    rhs = np.r_[p_g, np.zeros(c.shape[0] - spc.dofs.size), spc.values]
    kkt = np.block([[k.toarray(), c.T], [c, np.zeros((c.shape[0],) * 2)]])
    u_ref = np.linalg.solve(kkt, rhs)[: grids.n_dof]
    np.testing.assert_allclose(u_g, u_ref, rtol=0, atol=1e-10 * np.abs(u_ref).max())


def _spread(c, n):
    g = np.zeros((c.m.size, n))
    g[:, c.n] = c.g
    return g


def test_each_stage_equals_its_dense_computation():
    grids, k, m, cons = frame()
    spc = spc_set(grids, [("SPC1 1", 1, "123456", 0.0)])
    omit = grids.dofs([3, 6], [1, 2, 3, 4, 5, 6], "OMIT1")
    red = reduce_sets(k, m, grids, cons, spc, omit=omit)
    t = red.mpcs.T_gn.toarray()
    k_nn, m_nn = t.T @ k.toarray() @ t, t.T @ m.toarray() @ t
    np.testing.assert_allclose(red.n.K_nn.toarray(), k_nn, atol=1e-9)
    f, s = red.f.f, red.f.s
    np.testing.assert_allclose(red.f.K_ff.toarray(), k_nn[np.ix_(f, f)], atol=1e-9)
    np.testing.assert_allclose(red.f.K_fs.toarray(), k_nn[np.ix_(f, s)], atol=1e-9)
    k_ff, m_ff = k_nn[np.ix_(f, f)], m_nn[np.ix_(f, f)]
    a, o = red.a.a, red.a.o
    t_oa = -np.linalg.solve(k_ff[np.ix_(o, o)], k_ff[np.ix_(o, a)])
    schur = k_ff[np.ix_(a, a)] + k_ff[np.ix_(a, o)] @ t_oa
    np.testing.assert_allclose(red.a.T_oa.toarray(), t_oa, rtol=0, atol=1e-12)
    np.testing.assert_allclose(red.a.K_aa.toarray(), schur, rtol=0, atol=1e-9 * np.abs(schur).max())
    guyan = np.zeros((f.size, a.size))
    guyan[a, np.arange(a.size)], guyan[o] = 1.0, t_oa
    np.testing.assert_allclose(red.a.M_aa.toarray(), guyan.T @ m_ff @ guyan, atol=1e-12)
    np.testing.assert_allclose(red.T_ga.toarray(), t[:, f] @ guyan, atol=1e-12)


def plate(tilt=0.0, k6rot=0.0):
    """2 x 2 CQUAD4 on a unit square, turned by ``tilt`` about x; grids 1-9, 1-3 at x = 0."""
    x, y = np.meshgrid(np.linspace(0, 1, 3), np.linspace(0, 1, 3), indexing="ij")
    c, s = np.cos(tilt), np.sin(tilt)
    xyz = np.column_stack([x.ravel(), c * y.ravel(), s * y.ravel()])
    grids = GridTable(np.arange(1, 10), xyz)
    quads = np.array([[0, 3, 4, 1], [1, 4, 5, 2], [3, 6, 7, 4], [4, 7, 8, 5]])
    q, g = laminate.isotropic(7.0e10, 0.3)
    abd, shear = laminate.pshell(0.01, q, q, 1.0, g, 5.0 / 6.0)
    ke = quad4_stiffness(
        xyz[quads], np.broadcast_to(abd, (4, 6, 6)), np.broadcast_to(shear, (4, 2, 2)), k6rot
    )
    k = assemble(grids.n_dof, (6 * quads[:, :, None] + np.arange(6)).reshape(4, 24), ke)
    return grids, k, spc_set(grids, [("SPC1 1", g, "123456", 0.0) for g in (1, 2, 3)])


@pytest.mark.parametrize("tilt", [0.0, np.pi / 6])
def test_autospc_constrains_the_drilling_rotation_of_a_plate(tilt):
    grids, k, spc = plate(tilt)
    red = reduce_sets(k, None, grids, spc=spc)
    sing = red.singularities
    assert sing.grid.tolist() == list(range(4, 10)) and (sing.component == 6).all()
    assert sing.constrained.all() and (sing.ratio < 1e-14).all()
    assert sing.reasons()[0].startswith("grid 4 R3: stiffness ratio")
    assert "rotational 3x3 block < EPZERO 1e-08" in sing.reasons()[0]
    assert factor_stiffness(red.a.K_aa, red.a.a_set, grids.ids).rcond > 1e-6
    # without AUTOSPC the factorization names the drilling rotations
    bare = reduce_sets(k, None, grids, spc=spc, autospc=False)
    with pytest.raises(IllConditionedError, match=r"K_ll is singular .* involves grid \d R[23]"):
        factor_stiffness(bare.a.K_aa, bare.a.a_set, grids.ids)


def test_a_plate_with_k6rot_has_no_singularity():
    grids, k, spc = plate(k6rot=100.0)
    sing = reduce_sets(k, None, grids, spc=spc).singularities
    assert sing.grid.size == 0


def truss(planar):
    """Rods (EA only) on a square (planar) or a tetrahedron; grid 1 held in translation."""
    xyz = (
        [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]]
        if planar
        else [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, 1]]
    )
    ends = (
        [(0, 1), (1, 2), (2, 3), (3, 0), (0, 2)]
        if planar
        else [(0, 1), (1, 2), (2, 0), (0, 3), (1, 3), (2, 3)]
    )
    grids = GridTable([1, 2, 3, 4], xyz)
    k, _ = bars(grids, ends, sizing=np.array([1.0e4, 0.0, 0.0, 0.0]))
    return grids, k, spc_set(grids, [("SPC1 1", 1, "123", 0.0)])


def test_autospc_constrains_the_rotations_of_a_truss_and_its_plane_normal():
    grids, k, spc = truss(planar=False)
    sing = reduce_sets(k, None, grids, spc=spc).singularities
    assert sing.grid.tolist() == [1, 1, 1, 2, 2, 2, 3, 3, 3, 4, 4, 4]
    assert sing.component.tolist() == [4, 5, 6] * 4 and not sing.ratio.any()
    grids, k, spc = truss(planar=True)
    red = reduce_sets(k, None, grids, spc=spc)
    sing = red.singularities
    assert sing.component.tolist() == [4, 5, 6] + [3, 4, 5, 6] * 3  # grid 1 T3 is SPC'd
    table = sing.table().splitlines()
    assert table[0] == "G R I D   P O I N T   S I N G U L A R I T Y   T A B L E"
    assert table[6].split() == ["2", "G", "3", "0.00E+00", "F", "SB", "*"]
    # the plane truss is still a mechanism: it turns about grid 1 in its plane
    with pytest.raises(IllConditionedError, match=r"K_ll is singular.*grid \d T[12]"):
        factor_stiffness(red.a.K_aa, red.a.a_set, grids.ids)


def test_a_pinned_joint_passes_autospc_and_the_factorization_names_it():
    grids = GridTable([1, 2, 3, 4], [[0, 0, 0], [1, 0, 0], [1, 0, 0], [2, 0, 0]])
    k, m = bars(grids, [(0, 1), (2, 3)])
    pin = rbe2(grids, 5, 2, "123", [3])  # translations only: the outer bar turns freely
    red = reduce_sets(k, m, grids, [pin], spc_set(grids, [("SPC1 1", 1, "123456", 0.0)]))
    assert red.singularities.grid.size == 0
    with pytest.raises(IllConditionedError) as err:
        factor_stiffness(red.a.K_aa, red.a.a_set, grids.ids)
    text = str(err.value)
    assert "K_ll is singular to working precision" in text
    assert "the mechanism involves grid 4 T2" in text or "the mechanism involves grid 3 R" in text
    assert "AUTOSPC constrains single grids only" in text


def test_the_sparse_rcond_estimate_agrees_with_lapack():
    grids, k, m, cons = frame()
    red = reduce_sets(k, m, grids, cons, spc_set(grids, [("SPC1 1", 1, "123456", 0.0)]))
    k_aa = red.a.K_aa
    sparse = SparseFactorization(k_aa, "K_aa")
    dense = Factorization(k_aa.toarray(), "K_aa", scale=stiffness_scaling(k_aa.toarray()))
    assert sparse.rcond == pytest.approx(dense.rcond, rel=0.5)
    assert sparse.solves.calls == 0  # the estimate's own solves are not counted
    b = np.arange(k_aa.shape[0], dtype=float)
    np.testing.assert_allclose(sparse.solve(b), dense.solve(b), rtol=1e-10)
    np.testing.assert_allclose(sparse.solve(b, trans=True), dense.solve(b, trans=1), rtol=1e-10)
    both = np.column_stack([b, -b])
    np.testing.assert_allclose(sparse.solve(both)[:, 1], -dense.solve(b), rtol=1e-10)
    assert (sparse.solves.calls, sparse.solves.columns) == (3, 4) and sparse.solves.seconds > 0


def ha144f():
    """K_gg (CBAR), M_gg (CONM2), the cards and the grids of HA144F."""
    model, grids = ha144f_harness.read()
    cbars = [e for e in model.elements.values() if e.type == "CBAR"]
    ends = np.array([grids.index([e.ga, e.gb], "CBAR") for e in cbars])
    sizing = np.array(
        [
            (
                e.pid_ref.mid_ref.e * e.pid_ref.A,
                e.pid_ref.mid_ref.e * e.pid_ref.i1,
                e.pid_ref.mid_ref.e * e.pid_ref.i2,
                e.pid_ref.mid_ref.g * e.pid_ref.j,
            )
            for e in cbars
        ]
    )
    v = np.array([e.x for e in cbars])  # X1-X3 (no G0), CD = 0: basic
    xa, xb = grids.xyz[ends[:, 0]], grids.xyz[ends[:, 1]]
    unit = bar_unit_stiffness(xa, xb, v, np.zeros(3), np.zeros(3))
    dofs = (6 * ends[:, :, None] + np.arange(6)).reshape(-1, 12)
    k = assemble(grids.n_dof, dofs, np.einsum("ek,ekij->eij", sizing, unit))
    conm2 = list(model.masses.values())
    at = 6 * grids.index([c.nid for c in conm2], "CONM2")[:, None] + np.arange(6)
    blocks = point_mass(
        np.array([c.mass for c in conm2]), np.zeros((len(conm2), 3)), np.zeros((len(conm2), 3, 3))
    )
    m = assemble(grids.n_dof, at, blocks * model.wtmass)
    return model, grids, k, m


def test_ha144f_reduces_with_rbar_mpc_spc1_and_omit1():
    model, grids, k, m = ha144f()
    cons = ha144f_harness.rigid_and_mpc(model, grids)
    spc = spc_set(
        grids,
        [(f"SPC1 {s.conid}", g, s.components, 0.0) for s in model.spcs[1] for g in s.node_ids],
    )
    omit = np.concatenate(
        [grids.dofs(o.node_ids, [int(c) for c in o.components], "OMIT1") for o in model.omits]
    )
    red = reduce_sets(k, m, grids, cons, spc, omit=omit)
    sizes = [
        grids.n_dof,
        red.mpcs.m_set.size,
        red.mpcs.n_set.size,
        red.f.s_set.size,
        red.f.f_set.size,
        red.a.o_set.size,
        red.a.a_set.size,
    ]
    assert sizes == [192, 72, 120, 1, 119, 5, 114] and red.singularities.grid.size == 0
    # rigid motions about grid 90 that its SPC1 (T1) allows and the MPCs keep: stress-free
    centre = grids.xyz[grids.index([90], "")[0]]
    d_g = rigid_offset(grids.xyz - centre).reshape(-1, 6)[:, [1, 2, 5]]
    d_a = d_g[red.a.a_set]
    force = red.a.K_aa @ d_a
    assert np.abs(force).max() < 1e-9 * abs(red.a.K_aa).max()
    np.testing.assert_allclose(red.T_ga @ d_a, d_g, rtol=0, atol=1e-12)
    # K_ll: the a-set without SUPORT 90 23456 factors
    sup = grids.dofs([90], [2, 3, 4, 5, 6], "SUPORT")
    l = ~np.isin(red.a.a_set, sup)
    assert factor_stiffness(red.a.K_aa[l][:, l], red.a.a_set[l], grids.ids).rcond > 1e-10
    # total mass: the CONM2 (16100 lb, WTMASS 0.031081) moved rigidly, on the g- and a-set
    total = d_g[:, 0] @ (m @ d_g[:, 0])
    assert total == pytest.approx(0.031081 * 16100.0)
    assert d_a[:, 0] @ (red.a.M_aa @ d_a[:, 0]) == pytest.approx(total, rel=1e-12)


def test_aset_keeps_its_dofs_and_omits_the_rest():
    grids, k, m, cons = frame()
    spc = spc_set(grids, [("SPC1 1", 1, "123456", 0.0)])
    aset = grids.dofs([2, 7], range(1, 7), "ASET1")
    red = reduce_sets(k, m, grids, cons, spc, aset=aset)
    assert red.a.a_set.tolist() == aset.tolist()
    full = reduce_sets(k, m, grids, cons, spc)
    kff = full.a.K_aa.toarray()
    a = np.searchsorted(full.a.a_set, aset)
    o = np.setdiff1d(np.arange(kff.shape[0]), a)
    schur = kff[np.ix_(a, a)] - kff[np.ix_(a, o)] @ np.linalg.solve(
        kff[np.ix_(o, o)], kff[np.ix_(o, a)]
    )
    np.testing.assert_allclose(red.a.K_aa.toarray(), schur, rtol=0, atol=1e-9 * np.abs(schur).max())
    with pytest.raises(ValueError, match=r"grid 2 T1 are in both ASET and OMIT"):
        reduce_sets(k, m, grids, cons, spc, omit=aset[:1], aset=aset)
    with pytest.raises(ValueError, match=r"OMIT/ASET DOF grid 1 T1 are not free"):
        reduce_sets(k, m, grids, cons, spc, aset=grids.dofs([1], [1], "ASET"))
