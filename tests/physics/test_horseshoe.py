"""The horseshoe kernel against Biot-Savart, with shared and separate corners."""

import numpy as np

from mdao_trim.physics.horseshoe import corner_normalwash, horseshoe_normalwash, shared_corners


def _segment_velocity(p, x1, x2):
    """Biot-Savart velocity (m, 3) of a unit vortex segment x1 -> x2 at points p; nothing on
    its line."""
    r1, r2 = p - x1, p - x2
    c = np.cross(r1, r2)
    c2 = np.einsum("ij,ij->i", c, c)
    r0 = x2 - x1
    n1, n2 = np.linalg.norm(r1, axis=1), np.linalg.norm(r2, axis=1)
    scale = (r1 @ r0 / n1 - r2 @ r0 / n2) / (4.0 * np.pi)
    on_line = c2 <= 1e-20 * (n1 * n2) ** 2
    return np.where(on_line[:, None], 0.0, c * (scale / np.where(on_line, 1.0, c2))[:, None])


def test_horseshoe_kernel_is_biot_savart_with_shared_corners():
    """The AIC kernel against Biot-Savart of the three legs (trailing legs to +x as segments
    of 1e7 lengths), with points on a bound and on a trailing line (nothing from that line),
    for a strip of spanwise neighbours given as shared corners and as separate horseshoes."""
    rng = np.random.default_rng(5)
    span = np.column_stack([0.1 * rng.standard_normal(6), np.arange(6.0), np.zeros(6)])
    a, b = span[:-1], span[1:]  # 5 neighbours: each b is the next a
    points = rng.standard_normal((7, 3)) + [0.5, 2.0, 0.3]
    points[5] = 0.5 * (a[2] + b[2])  # on the bound leg of horseshoe 2
    points[6] = b[3] + [3.0, 0.0, 0.0]  # on the trailing line of horseshoe 3's b (4's a)
    normal = rng.standard_normal((7, 3))
    normal /= np.linalg.norm(normal, axis=1)[:, None]
    far = np.array([1e7, 0.0, 0.0])
    expected = np.column_stack(
        [
            -np.einsum(
                "ij,ij->i",
                _segment_velocity(points, ak + far, ak)
                + _segment_velocity(points, ak, bk)
                + _segment_velocity(points, bk, bk + far),
                normal,
            )
            for ak, bk in zip(a, b, strict=True)
        ]
    )
    corners, shift = shared_corners(a, b)
    assert shift == 1 and corners.shape == (6, 3)
    shared = corner_normalwash(points, normal, corners, 5, 0, shift)
    separate = horseshoe_normalwash(points, normal, a, b)
    assert np.array_equal(shared, separate)  # the same arithmetic per pair
    # measured 5.1e-12 relative, 6.0e-15 of the largest (the 1e7 legs' ends)
    np.testing.assert_allclose(shared, expected, rtol=5e-11, atol=6e-14 * np.abs(expected).max())
    assert shared_corners(a[::-1], b[::-1]) is None  # no b is a later a
