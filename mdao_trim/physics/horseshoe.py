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
    return _pairs(_corner_terms(points, normal, a), _corner_terms(points, normal, b), normal)


def corner_normalwash(points, normal, corners, n, start_a, start_b):
    """`horseshoe_normalwash` of the n horseshoes ``corners[start_a + k] -> corners[start_b
    + k]``: what depends on one corner (distance, trailing leg) is computed once per corner, so
    horseshoes that share corners (the spanwise neighbours of a strip, `shared_corners`) share
    it too. The same arithmetic per pair as for separate corners."""
    terms = _corner_terms(points, normal, corners)
    a, b = slice(start_a, start_a + n), slice(start_b, start_b + n)
    return _pairs([t[:, a] for t in terms], [t[:, b] for t in terms], normal)


def _corner_terms(points, normal, corners):
    """(r_x, r_y, r_z, |r|, |r|^2, 1 / |r|, trailing denominator, trailing leg) (m, k) each,
    r = point - corner: the trailing leg from a corner is ((r x x-hat) . n) / (|r| (|r| -
    r_x))."""
    rx, ry, rz = (points[:, k : k + 1] - corners[:, k] for k in range(3))
    length = np.sqrt(rx * rx + ry * ry + rz * rz)
    trail_den = length * (length - rx)
    with np.errstate(divide="ignore", invalid="ignore"):  # on the line: `_pairs` drops it
        trail = (rz * normal[:, 1:2] - ry * normal[:, 2:3]) / trail_den
    return rx, ry, rz, length, length * length, 1.0 / length, trail_den, trail


def _pairs(corner_a, corner_b, normal):
    """The normalwash of horseshoes from the `_corner_terms` of their corners a and b."""
    ax, ay, az, la, sa, ia, da, ta = corner_a
    bx, by, bz, lb, sb, ib, db, tb = corner_b
    nx, ny, nz = (normal[:, k : k + 1] for k in range(3))
    tiny = _EPS * (sa + sb)
    den = la * lb + ax * bx + ay * by + az * bz
    den[np.abs(den) <= tiny] = np.inf
    cross_n = (ay * bz - az * by) * nx + (az * bx - ax * bz) * ny + (ax * by - ay * bx) * nz
    bound = cross_n * (ia + ib) / den
    total = bound + ta
    total -= tb
    on_a, on_b = da <= tiny, db <= tiny
    hit = on_a | on_b  # a point on a trailing line: rare, so mended afterwards
    if hit.any():
        total[hit] = bound[hit] + np.where(on_a, 0.0, ta)[hit] - np.where(on_b, 0.0, tb)[hit]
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
