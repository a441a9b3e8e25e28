"""CBAR forces and stresses (physics/bar_recovery.py): the fibre stress of a constant curvature
with I12; NASTRAN's CBAR of static_solid_shell_bar (NX 8.5)."""

import numpy as np
import pytest

from mdao_trim.physics import bar_recovery as bs
from mdao_trim.physics import beam_timoshenko as bt
from tests.optional import needs_shared
from tests.physics import line_harness as harness

E, G = 7.0e10, 2.6e10  # Pa
A, I1, I2, J = 3.0e-3, 2.0e-6, 5.0e-6, 1.5e-6  # m^2, m^4


def test_constant_curvature_gives_nastran_fibre_stress():
    """Nodal values of v = k1 x^2/2, w = k2 x^2/2 (R3 = v', R2 = -w') on an Euler-Bernoulli
    bar with I12: the recovered stress at (y, z) is -E (y k1 + z k2), whatever I12 is. Checks
    the I12 signs of the stiffness and of the stress formula together."""
    length, k1, k2, i12 = 1.3, 2.0e-3, -1.5e-3, 1.8e-6
    p = bt.BarProperties(E, G, A, I1, I2, J, I12=i12)
    xa, xb = np.zeros(3), np.array([length, 0.0, 0.0])
    u = np.zeros(12)
    u[6 + 1], u[6 + 5] = k1 * length**2 / 2, k1 * length
    u[6 + 2], u[6 + 4] = k2 * length**2 / 2, -k2 * length
    f = bs.cbar_forces(xa, xb, [0, 1.0, 0], np.zeros(3), np.zeros(3), p, u)
    pts = np.array([[0.05, 0.02], [-0.03, 0.04], [0.01, -0.06], [-0.02, -0.01]])
    s = bs.bar_stress(f, A, I1, I2, i12, pts)
    want = -E * (pts[:, 0] * k1 + pts[:, 1] * k2)
    assert s[:4] == pytest.approx(want, rel=1e-10) and s[7:11] == pytest.approx(want, rel=1e-10)
    assert f[0] == pytest.approx(f[2]) and f[4] == pytest.approx(0, abs=1e-9 * abs(f[0]))
    assert s[5] == pytest.approx(want.max()) and s[12] == pytest.approx(want.min())


def nastran_cbar():
    """CBAR 13 of static_solid_shell_bar: geometry, properties, NASTRAN's displacements."""
    model = harness.read(harness.SOLID_SHELL_BAR)
    ref = harness.reference(harness.SOLID_SHELL_BAR)
    elem = model.elements[13]
    prop, mat = elem.pid_ref, elem.pid_ref.mid_ref
    # pyNastran 1.3.4 reads a blank PBAR K1/K2 as 1e8; NASTRAN's blank is no shear flexibility.
    k1, k2 = (k if k < 1e8 else 0.0 for k in (prop.k1, prop.k2))
    p = bt.BarProperties(mat.e, mat.g, prop.A, prop.i1, prop.i2, prop.j, prop.i12, k1, k2)
    u = harness.basic_displacements(model, ref["displacements"], [elem.ga, elem.gb]).ravel()
    return harness.bar_geometry(model, elem), p, prop, u, ref


@pytest.mark.verification
@needs_shared
def test_cbar_of_static_solid_shell_bar_matches_nx():
    """NX 8.5's CBAR 13 driven by NASTRAN's displacements of its grids 19, 23: the f06 forces
    (moments, shears, axial, torque) to 2e-6 of the largest (measured 1.5e-7, the f06's 7
    digits) and the cbar_stress row to 5e-7 (3.1e-8; PBAR C..F blank: axial only)."""
    g, p, prop, u, ref = nastran_cbar()
    f = bs.cbar_forces(g["xa"], g["xb"], g["v"], g["wa"], g["wb"], p, u, g["pa"], g["pb"])
    nas = harness.f06_bar_forces(harness.SOLID_SHELL_BAR)[13]
    assert np.abs(f - nas).max() < 2e-6 * np.abs(nas).max()
    pts = np.array([[prop.c1, prop.c2], [prop.d1, prop.d2], [prop.e1, prop.e2], [prop.f1, prop.f2]])
    s = bs.bar_stress(f, prop.A, prop.i1, prop.i2, prop.i12, pts)
    row = ref["stresses"]["cbar_stress"]["rows"][0]
    want = np.array([row[k] for k in bs.BAR_STRESS])
    assert np.abs(s - want).max() < 5e-7 * np.abs(want).max()


def test_stresses_at_a_given_deformation_do_not_follow_the_section():
    """Why `LineStress` stays exact when PBAR A, I1, I2, I12, J are sized (docs/stresses.md):
    with blank K1, K2 the stresses of a given u are E eps and -E (y, z) kappa (1.6e-16 apart for
    other properties); a shear-flexible bar's are not (6.1e-3: the end moments follow EI/KGA)."""
    rng = np.random.default_rng(0)
    xa, xb, v = np.zeros(3), np.array([1.3, 0.2, 0.1]), np.array([0, 1.0, 0.3])
    u, pts = rng.standard_normal(12), 0.05 * rng.standard_normal((4, 2))

    def stresses(a, i1, i2, i12, j, k=0.0):
        p = bt.BarProperties(E, G, a, i1, i2, j, i12, k, k)
        f = bs.cbar_forces(xa, xb, v, np.zeros(3), np.zeros(3), p, u)
        return bs.bar_stress(f, a, i1, i2, i12, pts)

    for k, low, high in ((0.0, 0.0, 1.6e-15), (0.85, 6.1e-3, 6.2e-3)):
        base = stresses(A, I1, I2, 1e-7, J, k)
        other = stresses(2 * A, 1.5 * I1, 0.8 * I2, 2e-7, 2 * J, k)
        assert low <= np.abs(other - base).max() / np.abs(base).max() <= high
