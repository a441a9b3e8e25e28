"""CBAR extras (physics/beam_timoshenko.py): reduction to beam.py, Timoshenko cantilever, I12,
pin flags, coupled mass (the forces and stresses: test_bar_recovery.py)."""

import numpy as np
import pytest

from mdao_trim.physics import beam_timoshenko as bt
from mdao_trim.physics.bar_recovery import cbar_forces
from mdao_trim.physics.beam import bar_lumped_mass, bar_transform, bar_unit_stiffness, rigid_offset

E, G = 7.0e10, 2.6e10  # Pa
A, I1, I2, J = 3.0e-3, 2.0e-6, 5.0e-6, 1.5e-6  # m^2, m^4
RNG = np.random.default_rng(12)


def random_bars(n):
    """n bars with arbitrary ends, orientation vectors and offsets (basic)."""
    xa, xb = RNG.normal(size=(n, 3)), RNG.normal(size=(n, 3)) + [2.0, 0, 0]
    return (
        xa,
        xb,
        RNG.normal(size=(n, 3)),
        0.3 * RNG.normal(size=(n, 3)),
        0.3 * RNG.normal(size=(n, 3)),
    )


def rigid_modes(xa, xb):
    """(n, 12, 6) grid motions of the 6 rigid-body modes about the origin."""
    return np.concatenate([rigid_offset(xa), rigid_offset(xb)], axis=-2)


def test_plain_cbar_equals_beam_py():
    """PA = PB = blank, K1 = K2 = blank, I12 = 0: beam.py's matrices to 1e-14 of the largest
    term (the Goland bars must not move); the lumped mass is beam.py's."""
    xa, xb, v, wa, wb = random_bars(50)
    a, i1, i2, j = (x * RNG.uniform(0.5, 2.0, 50) for x in (A, I1, I2, J))
    sizing = np.stack([E * a, E * i1, E * i2, G * j], -1)
    k0 = np.einsum("nk,nkij->nij", sizing, bar_unit_stiffness(xa, xb, v, wa, wb))
    k = bt.cbar_stiffness(xa, xb, v, wa, wb, bt.BarProperties(E, G, a, i1, i2, j), pa="", pb=0)
    assert np.abs(k - k0).max() <= 1e-14 * np.abs(k0).max()
    m = bt.cbar_mass(xa, xb, v, wa, wb, 2.7e3 * a, wtmass=0.5)
    assert np.array_equal(m, bar_lumped_mass(xa, xb, wa, wb, 2.7e3 * a, 0.5))


def test_symmetric_with_rigid_body_modes_in_the_null_space():
    """Shear, I12, offsets and pin flags: K = K^T, K D = 0 for the 6 rigid modes, and each
    released (independent) DOF removes one from the rank."""
    xa, xb, v, wa, wb = random_bars(4)
    p = bt.BarProperties(E, G, A, I1, I2, J, I12=1.2e-6, K1=0.8, K2=0.6)
    pins = [("", ""), ("56", ""), ("", "4"), ("6", "5")]
    k = bt.cbar_stiffness(xa, xb, v, wa, wb, p, [a for a, _ in pins], [b for _, b in pins])
    scale = np.abs(k).max(axis=(1, 2))[:, None, None]
    assert np.all(np.abs(k - np.swapaxes(k, 1, 2)) <= 1e-13 * scale)
    assert np.all(np.abs(k @ rigid_modes(xa, xb)) <= 1e-11 * scale)
    ranks = [np.linalg.matrix_rank(ki, tol=1e-10 * np.abs(ki).max()) for ki in k]
    assert ranks == [6, 4, 5, 4]


def cantilever_tip(p, length, load, n_elem=1, pa=None):
    """Tip displacement (6,) of bars along x (v = +y) clamped at x = 0 under a tip load (6,)."""
    x = np.linspace(0.0, length, n_elem + 1)
    pts = np.column_stack([x, np.zeros((n_elem + 1, 2))])
    k = np.zeros((6 * n_elem + 6,) * 2)
    ke = bt.cbar_stiffness(pts[:-1], pts[1:], [0, 1.0, 0], np.zeros(3), np.zeros(3), p, pa)
    for i in range(n_elem):
        k[6 * i : 6 * i + 12, 6 * i : 6 * i + 12] += ke[i]
    return np.linalg.solve(k[6:, 6:], np.r_[np.zeros(6 * n_elem - 6), load])[-6:]


@pytest.mark.parametrize("n_elem", [1, 3])
def test_timoshenko_cantilever_both_planes(n_elem):
    """Tip force: P L^3 / (3 E I) + P L / (K G A), slope P L^2 / (2 E I); exact for any number
    of elements (measured 6e-15; the shear deflection is 44 % of the bending one in plane 1)."""
    length, load = 0.12, 1.0e3
    p = bt.BarProperties(E, G, A, I1, I2, J, K1=0.85, K2=0.6)
    tip = cantilever_tip(p, length, [0, load, 0, 0, 0, 0], n_elem)
    assert tip[1] == pytest.approx(
        load * length**3 / (3 * E * I1) + load * length / (0.85 * G * A), 1e-12
    )
    assert tip[5] == pytest.approx(load * length**2 / (2 * E * I1), 1e-12)
    tip = cantilever_tip(p, length, [0, 0, load, 0, 0, 0], n_elem)
    assert tip[2] == pytest.approx(
        load * length**3 / (3 * E * I2) + load * length / (0.6 * G * A), 1e-12
    )
    assert tip[4] == pytest.approx(-load * length**2 / (2 * E * I2), 1e-12)
    tip = cantilever_tip(p, length, [load, 0, 0, 40.0, 0, 0], n_elem)
    assert tip[0] == pytest.approx(load * length / (E * A), 1e-12)
    assert tip[3] == pytest.approx(40.0 * length / (G * J), 1e-12)


def test_product_of_inertia_couples_the_planes():
    """With I12 the tip deflection is (L^3/3) (E D)^-1 P + L S P: a force along y moves the tip
    along z too (D = [[I1, I12], [I12, I2]])."""
    length, load, i12 = 0.4, 1.0e3, 1.5e-6
    p = bt.BarProperties(E, G, A, I1, I2, J, I12=i12, K1=0.85, K2=0.6)
    tip = cantilever_tip(p, length, [0, load, 0, 0, 0, 0], 2)
    flex = length**3 / 3 * np.linalg.inv(E * np.array([[I1, i12], [i12, I2]]))
    want = flex @ [load, 0.0] + length / G / A * np.array([load / 0.85, 0.0])
    assert tip[1:3] == pytest.approx(want, rel=1e-12)


def test_pin_flags_release_exactly_the_given_dof():
    """PA = 6 (moment of plane 1 at end A): that end load is zero for any displacement, the
    other end loads are not; the pinned-clamped bar's stiffness at A in y is the cantilever's
    1 / (L^3 / (3 E I1) + L / (K1 G A)); releasing torsion at both ends leaves no NaN."""
    length = 0.7
    p = bt.BarProperties(E, G, A, I1, I2, J, K1=0.85, K2=0.6)
    k = bt.cbar_local_stiffness(length, p, pa="6")
    f = k @ RNG.normal(size=(12, 20))
    assert np.all(f[5] == 0.0) and np.all(np.abs(f[[1, 7, 11, 4, 10]]).min(axis=1) > 0)
    assert k[1, 1] == pytest.approx(1 / (length**3 / (3 * E * I1) + length / (0.85 * G * A)), 1e-12)
    forces = cbar_forces(np.zeros(3), [length, 0, 0], [0, 1.0, 0], np.zeros(3), np.zeros(3),
                            p, RNG.normal(size=12), pa="56", pb="4")  # fmt: skip
    assert forces[0] == 0.0 and forces[1] == 0.0 and forces[7] == 0.0  # M1A, M2A, torque
    k = bt.cbar_local_stiffness(length, p, pa="4", pb="4")
    assert np.all(np.isfinite(k)) and not k[[3, 9]].any() and not k[:, [3, 9]].any()


def test_coupled_mass_rigid_body_properties():
    """Consistent mass: rigid translation carries m L, a rigid rotation about end A the
    exact m L^3 / 3 (cubic lateral shape functions) and the torsional inertia polar * L; the
    pin flags' condensation keeps it symmetric."""
    xa, xb, v = np.zeros(3), np.array([0.0, 2.0, 0.0]), np.array([0.0, 0.0, 1.0])
    mu, polar = 3.0, 0.2
    m = bt.cbar_mass(xa, xb, v, np.zeros(3), np.zeros(3), mu, coupled=True, polar=polar)
    rb = rigid_modes(xa, xb)
    mr = rb.T @ m @ rb
    assert np.diag(mr)[:3] == pytest.approx([2 * mu] * 3)
    assert mr[3, 3] == pytest.approx(mu * 8 / 3) and mr[5, 5] == pytest.approx(mu * 8 / 3)
    assert mr[4, 4] == pytest.approx(polar * 2)
    assert mr[0, 5] == pytest.approx(-mu * 2)  # first moment m L^2 / 2 about end A
    length, gamma = bar_transform(xa, xb, v, np.zeros(3), np.zeros(3))
    released = (
        bt.cbar_local_stiffness(length, bt.BarProperties(E, G, A, I1, I2, J)),
        bt.pin_mask("6", ""),
    )
    mp = bt.cbar_mass(xa, xb, v, np.zeros(3), np.zeros(3), mu, coupled=True, released=released)
    assert np.allclose(mp, mp.T, rtol=0, atol=1e-14 * np.abs(mp).max())
    assert not (gamma @ mp @ gamma.T)[5].any()
