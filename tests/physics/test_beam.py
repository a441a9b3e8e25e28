"""CBAR element matrices: closed-form cantilever answers, rigid-body modes, offsets, mass."""

import numpy as np
import pytest

from mdao_trim.physics.beam import (
    bar_frame,
    bar_lumped_mass,
    bar_unit_stiffness,
    point_mass,
    rigid_offset,
    skew,
)

E, G = 7.0e10, 2.6e10  # Pa
A, I1, I2, J = 3.0e-3, 2.0e-6, 5.0e-6, 1.5e-6  # m^2, m^4
SIZING = np.array([E * A, E * I1, E * I2, G * J])


def chain(points, v):
    """Stiffness of bars joining consecutive points, 6 DOF per point (basic axes)."""
    n, wa, wb = len(points), np.zeros(3), np.zeros(3)
    k = np.zeros((6 * n, 6 * n))
    for i in range(n - 1):
        unit = bar_unit_stiffness(points[i], points[i + 1], v, wa, wb)
        k[6 * i : 6 * i + 12, 6 * i : 6 * i + 12] += np.einsum("k,kij->ij", SIZING, unit)
    return k


def cantilever_tip(points, v, load):
    """Tip displacement (6,) of a chain clamped at the first point under a tip load (6,)."""
    k = chain(points, v)
    f = np.zeros(k.shape[0])
    f[-6:] = load
    return np.linalg.solve(k[6:, 6:], f[6:])[-6:]


@pytest.mark.parametrize("n_elem", [1, 4])
def test_cantilever_along_x_both_planes_torsion_axial(n_elem):
    """Bar along x with v = +y: element y = basic y (plane 1, I1), z = basic z (I2)."""
    length, p, t = 2.5, 1.0e3, 40.0  # m, N, N m
    pts = np.column_stack([np.linspace(0, length, n_elem + 1), np.zeros((n_elem + 1, 2))])
    v = np.array([0.0, 1.0, 0.0])
    tip = cantilever_tip(pts, v, [0, p, 0, 0, 0, 0])
    assert tip[1] == pytest.approx(p * length**3 / (3 * E * I1), rel=1e-10)
    assert tip[5] == pytest.approx(p * length**2 / (2 * E * I1), rel=1e-10)
    tip = cantilever_tip(pts, v, [0, 0, p, 0, 0, 0])
    assert tip[2] == pytest.approx(p * length**3 / (3 * E * I2), rel=1e-10)
    # Bending up in z rotates the tip about -y.
    assert tip[4] == pytest.approx(-p * length**2 / (2 * E * I2), rel=1e-10)
    tip = cantilever_tip(pts, v, [0, 0, 0, t, 0, 0])
    assert tip[3] == pytest.approx(t * length / (G * J), rel=1e-10)
    tip = cantilever_tip(pts, v, [p, 0, 0, 0, 0, 0])
    assert tip[0] == pytest.approx(p * length / (E * A), rel=1e-10)


def test_orientation_vector_selects_plane_1():
    """Goland-like bar along y with v = +z: element y = basic z, so vertical bending uses I1."""
    length, p = 20.0, 500.0
    pts = np.column_stack([np.zeros(9), np.linspace(0, length, 9), np.zeros(9)])
    tip = cantilever_tip(pts, np.array([0.0, 0.0, 1.0]), [0, 0, p, 0, 0, 0])
    assert tip[2] == pytest.approx(p * length**3 / (3 * E * I1), rel=1e-10)
    tip = cantilever_tip(pts, np.array([0.0, 0.0, 1.0]), [p, 0, 0, 0, 0, 0])
    assert tip[0] == pytest.approx(p * length**3 / (3 * E * I2), rel=1e-10)
    # y is the part of v normal to the bar axis, z = x cross y.
    length_, rot = bar_frame(pts[0], pts[1], np.array([0.3, 0.5, 2.0]))
    y = np.array([0.3, 0.0, 2.0]) / np.hypot(0.3, 2.0)
    assert np.allclose(rot, [[0, 1, 0], y, np.cross([0, 1, 0], y)])
    assert length_ == pytest.approx(2.5)


def test_skew_cantilever_matches_rotated_answer():
    """A bar along an arbitrary direction: the answer in element axes is unchanged."""
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    v = np.array([0.2, -0.4, 1.0])
    length, p = 3.0, 200.0
    pts = np.outer(np.linspace(0, length, 4), axis)
    _, rot = bar_frame(pts[0], pts[-1], v)
    tip = cantilever_tip(pts, v, np.r_[p * rot[2], 0, 0, 0])
    assert rot[2] @ tip[:3] == pytest.approx(p * length**3 / (3 * E * I2), rel=1e-10)
    assert np.linalg.norm(np.cross(rot[2], tip[:3])) < 1e-10 * np.linalg.norm(tip[:3])


def rigid_modes(points):
    return np.vstack([rigid_offset(x) for x in points])


def test_rigid_body_modes_give_zero_forces_with_offsets():
    xa, xb = np.array([0.1, -0.3, 0.2]), np.array([1.4, 2.0, -0.7])
    wa, wb = np.array([0.6, 0.1, -0.2]), np.array([-0.3, 0.4, 0.5])
    k = np.einsum("k,kij->ij", SIZING, bar_unit_stiffness(xa, xb, [0, 0, 1.0], wa, wb))
    d = rigid_modes([xa, xb])
    assert np.abs(k @ d).max() < 1e-12 * np.abs(k).max()
    assert np.allclose(k, k.T, rtol=0, atol=1e-12 * np.abs(k).max())
    assert np.linalg.matrix_rank(k, tol=1e-9 * np.abs(k).max()) == 6


def test_offsets_equal_rigid_links_to_a_bar_between_the_offset_points():
    """Build the rigid links by hand: u_end = u + theta x w (columns from np.cross)."""
    xa, xb = np.array([0.0, 0.0, 0.0]), np.array([0.0, 2.5, 0.0])
    wa = wb = np.array([0.6, 0.0, 0.1])
    v = np.array([0.0, 0.0, 1.0])
    k_off = np.einsum("k,kij->ij", SIZING, bar_unit_stiffness(xa, xb, v, wa, wb))
    k_plain = np.einsum(
        "k,kij->ij", SIZING, bar_unit_stiffness(xa + wa, xb + wb, v, np.zeros(3), np.zeros(3))
    )
    link = np.zeros((12, 12))
    for end, w in enumerate((wa, wb)):
        blk = np.eye(6)
        for j in range(3):
            blk[:3, 3 + j] = np.cross(np.eye(3)[j], w)
        link[6 * end : 6 * end + 6, 6 * end : 6 * end + 6] = blk
    assert np.allclose(k_off, link.T @ k_plain @ link, rtol=0, atol=1e-9 * np.abs(k_off).max())
    # Rotating grid A about y by theta moves end A by theta x w = (0.1, 0, -0.6) theta.
    u = np.zeros(12)
    u[4] = 1e-3
    u_end = np.zeros(12)
    u_end[[0, 2, 4]] = 0.1e-3, -0.6e-3, 1e-3
    assert np.allclose(k_off @ u, link.T @ (k_plain @ u_end))


def test_lumped_mass_at_offset_ends_times_wtmass():
    xa, xb = np.zeros(3), np.array([0.0, 2.5, 0.0])
    wa = wb = np.array([0.6, 0.0, 0.0])
    rho_a, nsm, wtmass = 359.98, 2.0, 0.031081  # input mass per length
    m = bar_lumped_mass(xa, xb, wa, wb, rho_a + nsm, wtmass)
    half = 0.5 * (rho_a + nsm) * 2.5 * wtmass
    expected = np.zeros((12, 12))
    expected[:6, :6] = expected[6:, 6:] = point_mass(half, wa)
    assert np.allclose(m, expected, rtol=1e-14)
    d = rigid_modes([xa, xb])
    rb = d.T @ m @ d
    assert rb[2, 2] == pytest.approx(2 * half, rel=1e-14)
    assert rb[2, 4] / rb[2, 2] == pytest.approx(-0.6)  # c.g. x = 0.6: M_z,ry = -m x
    assert rb[4, 4] == pytest.approx(2 * half * 0.36)  # no rotary inertia of the bar itself
    assert rb[3, 3] == pytest.approx(half * 2.5**2)


def test_point_mass_inertia_transfer():
    m, c = 3.0, np.array([0.5, -1.0, 2.0])
    jc = np.array([[2.0, -0.1, 0.2], [-0.1, 3.0, 0.3], [0.2, 0.3, 4.0]])
    mm = point_mass(m, c, jc)
    assert np.allclose(mm[:3, :3], m * np.eye(3))
    assert np.allclose(mm[:3, 3:], -m * skew(c))  # force = m (a + alpha x c)
    assert np.allclose(mm[3:, 3:], jc + m * (c @ c * np.eye(3) - np.outer(c, c)))


def test_batched_elements_equal_one_at_a_time():
    """Leading axes broadcast: a batch of bars gives each bar's own matrices."""
    rng = np.random.default_rng(3)
    xa, xb, v, wa, wb, c = rng.standard_normal((6, 5, 3))
    mpl, jc = rng.uniform(1.0, 2.0, 5), rng.standard_normal((5, 3, 3))
    length, rot = bar_frame(xa, xb, v)
    unit = bar_unit_stiffness(xa, xb, v, wa, wb)
    mass = bar_lumped_mass(xa, xb, wa, wb, mpl, 0.5)
    points = point_mass(mpl, c, jc)
    assert unit.shape == (5, 4, 12, 12) and mass.shape == (5, 12, 12)
    for e in range(5):
        one_length, one_rot = bar_frame(xa[e], xb[e], v[e])
        assert length[e] == pytest.approx(one_length, rel=1e-15)
        assert np.allclose(rot[e], one_rot, rtol=0, atol=1e-15)
        one = bar_unit_stiffness(xa[e], xb[e], v[e], wa[e], wb[e])
        assert np.allclose(unit[e], one, rtol=0, atol=1e-14 * abs(one).max())
        one = bar_lumped_mass(xa[e], xb[e], wa[e], wb[e], mpl[e], 0.5)
        assert np.allclose(mass[e], one, rtol=0, atol=1e-14 * abs(one).max())
        assert np.allclose(points[e], point_mass(mpl[e], c[e], jc[e]), rtol=1e-14)
        assert np.array_equal(rigid_offset(c)[e], rigid_offset(c[e]))
        assert np.array_equal(skew(c)[e], skew(c[e]))
    # a shared orientation vector broadcasts against the batch
    shared = bar_unit_stiffness(xa, xb, v[0], wa, wb)[2]
    assert np.allclose(shared, bar_unit_stiffness(xa[2], xb[2], v[0], wa[2], wb[2]))
