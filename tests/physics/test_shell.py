"""CQUAD4 / CTRIA3 kernels: symmetry, rigid-body modes, patch tests, frame invariances."""

import numpy as np
import pytest

from mdao_trim.physics import laminate
from mdao_trim.physics.beam import skew
from mdao_trim.physics.shell import (
    fiber_stress,
    mcid_theta,
    quad4_center_strains,
    quad4_frame,
    quad4_stiffness,
    tria3_frame,
    tria3_stiffness,
    tria3_strains,
    von_mises,
)
from mdao_trim.physics.shell_plane import FIELD_DOF, qm6_matrix
from mdao_trim.physics.shell_shear import tria3_shear

E, NU, T = 7.0e10, 0.3, 2.0e-3  # Pa, -, m
Q, G = laminate.isotropic(E, NU)
# MacNeal-Harder patch (0.24 x 0.12) with four interior grids; quads and a triangulation
PATCH = np.array(
    [
        [0, 0],
        [0.24, 0],
        [0.24, 0.12],
        [0, 0.12],
        [0.04, 0.02],
        [0.18, 0.03],
        [0.16, 0.08],
        [0.08, 0.08],
    ]
)
QUADS = np.array([[0, 1, 5, 4], [1, 2, 6, 5], [2, 3, 7, 6], [3, 0, 4, 7], [4, 5, 6, 7]])
TRIAS = np.array([t for q in QUADS for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])])


def rotation(axis, angle):
    """Rotation matrix (3, 3) about a unit axis."""
    k = skew(np.asarray(axis, dtype=float) / np.linalg.norm(axis))
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * k @ k


ROT = rotation([1.0, -2.0, 0.7], 0.9)


def kernel(nodes):
    return quad4_stiffness if nodes == 4 else tria3_stiffness


def section(shear=True, zoffs=0.0):
    """Isotropic plate (6, 6), (2, 2); zoffs couples membrane and bending."""
    return laminate.pshell(T, Q, Q, 1.0, G if shear else None, 5.0 / 6.0, zoffs)


def composite():
    """Unsymmetric MAT8 laminate [0/45/90], the coupling B non-zero."""
    q, g = laminate.orthotropic(1.4e11, 9.0e9, 0.3, 5.0e9, 5.0e9, 3.0e9)
    return laminate.laminate(
        np.full(3, 1e-3), np.radians([0.0, 45.0, 90.0]), np.stack([q] * 3), np.stack([g] * 3)
    )


def stiffness(xyz, sec, k6rot=100.0, theta=None):
    n = len(xyz)
    abd, s = (np.broadcast_to(a, (n,) + a.shape) for a in sec)
    return kernel(xyz.shape[1])(xyz, abd, s, k6rot, theta)


def distorted(nodes):
    """A distorted flat element (1, nodes, 3) in a rotated plane."""
    xy = np.array([[0.0, 0.0], [1.3, 0.2], [1.1, 0.9], [-0.2, 1.1]])[:nodes]
    return (np.column_stack([xy, np.zeros(nodes)]) @ ROT.T + [0.4, -1.0, 2.0])[None]


@pytest.mark.parametrize("nodes", [4, 3])
@pytest.mark.parametrize("sec", [section(), section(False, 1e-3), composite()])
def test_symmetric_with_six_rigid_body_modes(nodes, sec):
    """K = K^T; the 6 rigid motions (about any point) are in its null space and nothing else."""
    xyz = distorted(nodes)
    k = stiffness(xyz, sec)[0]
    assert np.abs(k - k.T).max() <= 1e-14 * np.abs(k).max()  # measured 1.6e-16
    rigid = np.zeros((6 * nodes, 6))
    for a, x in enumerate(xyz[0]):
        rigid[6 * a : 6 * a + 3, :3] = np.eye(3)
        rigid[6 * a : 6 * a + 3, 3:] = -skew(x)
        rigid[6 * a + 3 : 6 * a + 6, 3:] = np.eye(3)
    assert np.abs(k @ rigid).max() <= 1e-14 * np.abs(k).max()  # measured 1.1e-15
    eig = np.linalg.eigvalsh(k)
    # measured: the 6th 1e-16 of the largest, the 7th (drilling) 3e-8
    assert np.sum(eig < 1e-12 * eig[-1]) == 6
    # without K6ROT the normal rotations of the grids have no stiffness
    eig = np.linalg.eigvalsh(stiffness(xyz, sec, k6rot=0.0)[0])
    assert np.sum(eig < 1e-12 * eig[-1]) == 6 + nodes


def patch_error(elements, field, sec, rot=ROT):
    """Solve the patch's interior grids for the boundary values of ``field``; max error."""
    xyz = np.column_stack([PATCH, np.zeros(len(PATCH))]) @ rot.T
    ke = stiffness(xyz[elements], sec)
    k = np.zeros((6 * len(PATCH),) * 2)
    for e, c in enumerate(elements):
        d = (6 * c[:, None] + np.arange(6)).ravel()
        k[np.ix_(d, d)] += ke[e]
    local = np.array([field(x, y) for x, y in PATCH])  # (u, v, w, rx, ry, rz) in the plane
    u = np.concatenate([local[:, :3] @ rot.T, local[:, 3:] @ rot.T], axis=1).ravel()
    inner, outer = np.arange(24, 48), np.arange(24)
    solved = np.linalg.solve(k[np.ix_(inner, inner)], -k[np.ix_(inner, outer)] @ u[outer])
    return np.abs(solved - u[inner]).max() / np.abs(u).max()


def membrane(x, y):
    """Constant strain ex = 1e-3, ey = -4e-4, gxy = 6e-4, the rotation about z consistent."""
    return [1e-3 * x + 3e-4 * y, 3e-4 * x - 4e-4 * y, 0.0, 0.0, 0.0, 0.0]


def bending(x, y):
    """Constant curvature: w = (2 x^2 + 3 x y - y^2) 1e-3 / 2, rx = w,y, ry = -w,x."""
    w = 1e-3 * (2 * x * x + 3 * x * y - y * y) / 2
    return [0.0, 0.0, w, 1e-3 * (1.5 * x - y), -1e-3 * (2 * x + 1.5 * y), 0.0]


@pytest.mark.parametrize("elements", [QUADS, TRIAS], ids=["quad4", "tria3"])
@pytest.mark.parametrize("shear", [True, False], ids=["mindlin", "kirchhoff"])
def test_patch_tests_are_exact(elements, shear):
    """Constant membrane strain and constant curvature on the distorted patch (rotated plane).

    Measured errors 4e-12 .. 2.7e-10 of the largest displacement.
    """
    assert patch_error(elements, membrane, section(shear)) < 1e-9
    assert patch_error(elements, bending, section(shear)) < 1e-9


@pytest.mark.parametrize("sec", [section(), composite()], ids=["isotropic", "composite"])
def test_quad4_invariant_to_node_order_rotation(sec):
    """G2 G3 G4 G1 describes the same element (THETA follows the new G1 -> G2 side)."""
    xyz = distorted(4)
    side = lambda p: p[0, 1] - p[0, 0]  # noqa: E731
    shifted = np.roll(xyz, -1, axis=1)
    turn = np.arctan2(
        np.cross(side(xyz), side(shifted)) @ quad4_frame(xyz)[0][0, 2], side(xyz) @ side(shifted)
    )
    k = stiffness(xyz, sec, theta=np.array([0.3]))[0]
    k_shifted = stiffness(shifted, sec, theta=np.array([0.3 - turn]))[0]
    order = np.roll(np.arange(24).reshape(4, 6), -1, axis=0).ravel()
    assert np.abs(k[np.ix_(order, order)] - k_shifted).max() <= 1e-14 * np.abs(k).max()  # 3e-16


@pytest.mark.parametrize("nodes", [4, 3])
def test_element_turned_in_space_turns_its_stiffness(nodes):
    """K(R x) = R6 K(x) R6^T for a rigid rotation R of the element (here from the x-y plane)."""
    xy = distorted(nodes) @ ROT  # back in the x-y plane
    sec = composite()
    k_flat = stiffness(xy, sec, theta=np.array([0.2]))[0]
    k = stiffness(xy @ ROT.T, sec, theta=np.array([0.2]))[0]
    r = np.kron(np.eye(2 * nodes), ROT)
    assert np.abs(k - r @ k_flat @ r.T).max() <= 1e-14 * np.abs(k).max()  # measured 5e-16


def test_mcid_theta_is_the_projected_axis_angle():
    """An MCID x axis along G1 -> G2 is THETA 0; turned 30 deg in the plane, 30 deg."""
    xyz = distorted(4)
    side = xyz[0, 1] - xyz[0, 0]
    normal = quad4_frame(xyz)[0][0, 2]
    assert mcid_theta(xyz, side[None]) == pytest.approx([0.0], abs=1e-12)
    turned = rotation(normal, np.radians(30.0)) @ side + 5.0 * normal  # off-plane part ignored
    assert np.degrees(mcid_theta(xyz, turned[None])) == pytest.approx([30.0])


def strip_tip(nodes, sec, load, length=0.4, width=0.05, n=4):
    """Tip deflection of a strip one element wide (n QUAD4 or 2n CTRIA3) clamped at x = 0,
    under a total tip moment M_y = -1 (``load`` "moment") or force F_z = 1 ("force")."""
    x = np.linspace(0.0, length, n + 1)
    grid = np.array([[xi, y, 0.0] for xi in x for y in (0.0, width)])
    cells = [[2 * i, 2 * i + 2, 2 * i + 3, 2 * i + 1] for i in range(n)]
    elems = np.array(
        cells
        if nodes == 4
        else [[a, b, c] for a, b, c, _ in cells] + [[a, c, d] for a, _, c, d in cells]
    )
    ke = stiffness(grid[elems], sec)
    k = np.zeros((6 * len(grid),) * 2)
    for e, c in enumerate(elems):
        d = (6 * c[:, None] + np.arange(6)).ravel()
        k[np.ix_(d, d)] += ke[e]
    free = np.arange(12, 6 * len(grid))
    dof = 4 if load == "moment" else 2
    f = np.zeros(6 * len(grid))
    f[[6 * (2 * n) + dof, 6 * (2 * n + 1) + dof]] = 0.5 * (-1.0 if load == "moment" else 1.0)
    u = np.linalg.solve(k[np.ix_(free, free)], f[free])
    return u[6 * (2 * n) - 12 + 2]


def beam_tip(load, t, length=0.4, width=0.05):
    """The Timoshenko beam's tip deflection of `strip_tip` (nu = 0)."""
    inertia = width * t**3 / 12
    if load == "moment":
        return 0.5 * length**2 / (E * inertia)
    return length**3 / (3 * E * inertia) + length / (5 / 6 * E / 2 * width * t)


def strip_section(t):
    q, g = laminate.isotropic(E, 0.0)
    return laminate.pshell(t, q, q, 1.0, g, 5.0 / 6.0)


def test_cantilever_strip_under_tip_moment_and_force():
    """Strip of 4 QUAD4 one element wide, nu = 0: the beam answers at the tip.

    Pure bending is the patch test; under the tip force the residual bending flexibility
    makes the strip exactly a Timoshenko beam, PL^3/3EI + PL/kGA (measured 3e-12; the
    bilinear rotations alone would be too stiff).
    """
    for load in ("moment", "force"):
        tip = strip_tip(4, strip_section(T), load)
        assert tip == pytest.approx(beam_tip(load, T), rel=3e-11), load


@pytest.mark.parametrize("thickness", [T, 20 * T], ids=["thin", "thick"])
def test_tria3_cantilever_strip_is_near_timoshenko(thickness):
    """8 CTRIA3 in the same strip: the tip moment exact (patch test), the tip force within
    3e-3 of the Timoshenko beam (measured 2.3e-4 thin, t/L 0.005, and 3.6e-4 at t/L 0.1;
    without the residual bending flexibility 1.6e-2, with MIN3 (c = 3.6) 1.2e-2)."""
    sec = strip_section(thickness)
    moment = strip_tip(3, sec, "moment")
    assert moment == pytest.approx(beam_tip("moment", thickness), rel=1e-9)
    assert strip_tip(3, sec, "force") == pytest.approx(beam_tip("force", thickness), rel=3e-3)


def test_tria3_thin_limit_is_blank_mid3():
    """Blank MID3 (rigid in shear) is the limit of a stiffening shear: the residual bending
    flexibility alone remains, finite, no locking. A thick plate (t/a 0.2): its shear
    stiffness 26 % off the thin one, x 1e6 it is 3.5e-7 away (converging as 1 / shear)."""
    xy = tria3_frame(distorted(3))[1]
    abd, shear = laminate.pshell(0.2, Q, Q, 1.0, G, 5.0 / 6.0)
    d = abd[None, 3:, 3:]
    thin = tria3_shear(xy, d, np.zeros((1, 2, 2)))[0]
    size = np.abs(thin).max()
    assert np.abs(tria3_shear(xy, d, shear[None])[0] - thin).max() > 0.2 * size
    assert np.abs(tria3_shear(xy, d, 1e6 * shear[None])[0] - thin).max() < 1e-6 * size


def test_tria3_invariant_to_node_order_rotation():
    """G2 G3 G1 describes the same isotropic triangle (measured 5e-16). With an anisotropic
    D it is not exactly: the residual flexibility scales with D11, D22 of the G1 -> G2 axes
    (the composite differs by 3.5e-6 of K)."""
    xyz = distorted(3)
    k = stiffness(xyz, section())[0]
    order = np.roll(np.arange(18).reshape(3, 6), -1, axis=0).ravel()
    k_shifted = stiffness(np.roll(xyz, -1, axis=1), section())[0]
    assert np.abs(k[np.ix_(order, order)] - k_shifted).max() <= 1e-14 * np.abs(k).max()


@pytest.mark.parametrize("nodes", [4, 3])
def test_strain_recovery_of_constant_fields(nodes):
    """A constant strain plus constant curvature field in a turned element comes back exactly;
    the fibre stress and von Mises follow."""
    xyz = distorted(nodes)
    local = (xyz[0] - xyz[0].mean(axis=0)) @ ROT  # plane coordinates (z = 0)
    fields = np.array([membrane(x, y) for x, y, _ in local]) + np.array(
        [bending(x, y) for x, y, _ in local]
    )
    u = np.concatenate([fields[:, :3] @ ROT.T, fields[:, 3:] @ ROT.T], axis=1)[None]
    strains = (quad4_center_strains if nodes == 4 else tria3_strains)(xyz, u)[0]
    # the element x axis is not the plane's x: compare invariants of the strain tensors
    expected = np.array([1e-3, -4e-4, 6e-4, -2e-3, 1e-3, -3e-3])  # ex ey gxy, kx ky kxy
    for part in (slice(0, 3), slice(3, 6)):
        e, f = strains[part], expected[part]
        assert e[0] + e[1] == pytest.approx(f[0] + f[1], rel=1e-9)
        assert e[0] * e[1] - e[2] ** 2 / 4 == pytest.approx(f[0] * f[1] - f[2] ** 2 / 4, rel=1e-9)
    stress = fiber_stress(strains[None], Q[None], np.array([T / 2]))
    assert von_mises(stress) == pytest.approx(
        von_mises(fiber_stress(expected[None], Q[None], np.array([T / 2])))
    )


def test_von_mises():
    """Uniaxial |s|, pure shear sqrt(3) t."""
    assert von_mises(np.array([[-5.0, 0.0, 0.0], [0.0, 0.0, 2.0]])) == pytest.approx(
        [5.0, 2 * 3**0.5]
    )


@pytest.mark.parametrize("complex_section", [False, True])
def test_qm6_field_blocks_are_the_full_strain_rows_product(complex_section):
    """`qm6_matrix` sums R^T X R per pair of fields; it equals sum_p rows^T abd rows det J of
    its own 6 x 24 strain rows, with a membrane-bending coupling B (a ZOFFS, an unsymmetric
    laminate) and for a complex section (the complex steps of the sizing's derivatives)."""
    rng = np.random.default_rng(3)
    xy = PATCH[QUADS] + 0.01 * rng.standard_normal((len(QUADS), 4, 2))
    half = rng.standard_normal((2, len(QUADS), 6, 6))
    abd = half[0] @ np.swapaxes(half[0], 1, 2)
    if complex_section:
        abd = abd + 1j * (half[1] @ np.swapaxes(half[1], 1, 2))
    k, points = qm6_matrix(xy, abd)
    full = sum((np.swapaxes(r, 1, 2) @ (abd @ r)) * det[:, None, None] for r, det in points)
    for part in (np.real, np.imag) if complex_section else (np.real,):
        scale = np.abs(part(full)).max()
        assert np.abs(part(k) - part(full)).max() <= 1.5e-15 * scale  # measured 1.8e-16
        assert np.abs(part(k)[:, FIELD_DOF[0][:, None], FIELD_DOF[1]]).max() > 1e-3 * scale
