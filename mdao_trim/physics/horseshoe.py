"""The horseshoe vortex kernel of the vortex lattice: the normalwash of unit horseshoes.

A horseshoe is bound from corner a to corner b with trailing legs to +x infinity; the
downwash -(v . n) it induces at a point is the closed form of Drela's AVL notes, projected on
the point's normal as it is built. `vlm.aic_matrix` assembles the AIC from it. Horseshoes that
share corners (the spanwise neighbours of a strip) share what depends on one corner only.
"""

import numpy as np

_EPS = 1e-10
"""A point within this (relative, squared) of a vortex line gets nothing from that line, as
NASTRAN's boxes on another's vortex line."""


def horseshoe_normalwash(points, normal, a, b):
    """Downwash -(v . n) at ``points`` (m, 3) with normals (m, 3) of unit horseshoes a -> b.

    Bound leg from a to b, trailing legs parallel to +x (closed form of Drela's AVL notes),
    projected on the normal as it is built so that no (m, n, 3) array is formed. A point on a
    vortex line gets nothing from that line, as NASTRAN does. Returns (m, n).
    """
    n = a.shape[0]
    return corner_normalwash(points, normal, np.concatenate([a, b]), n, 0, n)


def corner_normalwash(points, normal, corners, n, start_a, start_b):
    """`horseshoe_normalwash` of the n horseshoes ``corners[start_a + k] -> corners[start_b
    + k]``: what depends on one corner (distance, trailing leg) is computed once per corner, so
    horseshoes that share corners (the spanwise neighbours of a strip, `shared_corners`) share
    it too. The same arithmetic per pair as for separate corners."""
    rx, ry, rz = (points[:, k : k + 1] - corners[:, k] for k in range(3))
    nx, ny, nz = (normal[:, k : k + 1] for k in range(3))
    length = np.sqrt(rx * rx + ry * ry + rz * rz)
    square, inverse = length * length, 1.0 / length
    # trailing leg from each corner: ((r x x-hat) . n) / (|r| (|r| - r_x))
    trail_den = length * (length - rx)
    with np.errstate(divide="ignore", invalid="ignore"):
        trail = (rz * ny - ry * nz) / trail_den
    a, b = slice(start_a, start_a + n), slice(start_b, start_b + n)
    ax, ay, az, bx, by, bz = rx[:, a], ry[:, a], rz[:, a], rx[:, b], ry[:, b], rz[:, b]
    tiny = _EPS * (square[:, a] + square[:, b])
    den = length[:, a] * length[:, b] + ax * bx + ay * by + az * bz
    den[np.abs(den) <= tiny] = np.inf
    cross_n = (ay * bz - az * by) * nx + (az * bx - ax * bz) * ny + (ax * by - ay * bx) * nz
    bound = cross_n * (inverse[:, a] + inverse[:, b]) / den
    total = bound + trail[:, a]
    total -= trail[:, b]
    on_a, on_b = trail_den[:, a] <= tiny, trail_den[:, b] <= tiny
    hit = on_a | on_b  # a point on a trailing line: rare, so mended afterwards
    if hit.any():
        total[hit] = (
            bound[hit]
            + np.where(on_a, 0.0, trail[:, a])[hit]
            - np.where(on_b, 0.0, trail[:, b])[hit]
        )
    return total * (-0.25 / np.pi)


def shared_corners(a, b):
    """(corners (n + C, 3), C) if each horseshoe's b is the a of the one C later (a strip's
    boxes C to a strip, strips in spanwise order, as CAERO1 numbers them): then horseshoe k
    runs corners[k] -> corners[k + C]; else None."""
    n = a.shape[0]
    first = np.flatnonzero((a == b[0]).all(axis=1))
    shift = int(first[0]) if first.size else 0
    if shift == 0 or not np.array_equal(b[: n - shift], a[shift:]):
        return None
    return np.concatenate([a[:shift], b]), shift
