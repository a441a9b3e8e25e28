"""CQUAD8 and CTRIA6: the isoparametric quadratic shells (flat), vectorized over elements.

Nodes in card order: corners G1..G4 (G1..G3), then the mid-side grids G5..G8 (G4..G6) of the
sides G1-G2, G2-G3, ... Element DOF order as `shell`: grid 1 [T1 T2 T3 R1 R2 R3], grid 2, ...
in basic; in element axes the membrane (u, v), the rotations (beta_x, beta_y) = (theta_y,
-theta_x) and w, each on the shape functions of the 8-node serendipity quadrilateral or the
6-node triangle (the Reissner-Mindlin isoparametric shell).

NASTRAN documents neither element's integration, and its runs within reach measure these
rules (`RULES`) only in part:

- CTRIA6 membrane: the linear-strain triangle, exact by the 3-point rule, gives MSC's
  displacements of pyNastran's coord_sys_new.bdf (8 CTRIA6 in plane stress) to 4.5e-8 (the
  op2's single precision): verified.
- Bending and transverse shear: CQUAD8 3 x 3 bending with 2 x 2 shear, CTRIA6 3 points for
  both. On MSC's flat_plate_metallic.bdf (a thick plate, t / side 3, of CQUAD4, CTRIA3,
  CQUAD8, CTRIA6 and CQUADR / CTRIAR, the last two run here as CQUAD4 / CTRIA3) the bending
  subcase's CQUAD4 moments come within 0.08 % (Mx + My) and 0.3 % (Mx My - Mxy^2) of the
  largest, its CTRIA3's next to the CTRIA6 within 1 % and 1.6 %; 2 x 2 or 3 x 3 everywhere,
  or 1 shear point on CTRIA6, are 2 - 30 % off.
- CQUAD8 membrane: 3 x 3, no spurious mode. On NX's flat_plate_composite.bdf (PCOMP plate of
  CQUAD4 and CQUAD8) the CQUAD4 membrane forces are 4.8 % off (Nx + Ny; 2 x 2 would give
  2.0 % with one zero-energy mode per element), its bending 5 %: not NASTRAN's element.
- No drilling stiffness: NASTRAN's K6ROT is a CQUAD4 / CTRIA3 parameter, and MSC's
  coord_sys_new.f06 has R3 = 0 at every grid (AUTOSPC removed the singular rotation).

Element axes: CTRIA6 x from G1 to G2, CQUAD8 those of CQUAD4 on its corners (x along the
bisector of the diagonals); the material angle THETA from the G1 -> G2 side. Only flat
elements (`curved`): grids within `FLAT_RTOL` of the corners' mean plane are projected on it,
rigid links carrying the small offsets (as CQUAD4's warp).
"""

from __future__ import annotations

import numpy as np

from mdao_trim.physics.laminate import real_or_complex, rotate_section
from mdao_trim.physics.shell import plane_map, quad4_frame, to_basic, tria3_frame
from mdao_trim.physics.shell_plane import plane_rows

_G3 = np.sqrt(0.6)
_W3 = np.array([5.0, 8.0, 5.0]) / 9.0
_P3 = np.array([-_G3, 0.0, _G3])
_G2 = 1.0 / np.sqrt(3.0)


def _tensor(points, weights):
    xi, eta = np.meshgrid(points, points, indexing="ij")
    w = np.outer(weights, weights)
    return np.column_stack([xi.ravel(), eta.ravel()]), w.ravel()


QUAD_3X3 = _tensor(_P3, _W3)
QUAD_2X2 = _tensor(np.array([-_G2, _G2]), np.ones(2))
TRIA_3 = (np.array([[1 / 6, 1 / 6], [2 / 3, 1 / 6], [1 / 6, 2 / 3]]), np.full(3, 1 / 6))
_A6, _B6 = 0.445948490915965, 0.091576213509771  # Dunavant's degree-4 triangle rule
_W6 = np.array([0.223381589678011] * 3 + [0.109951743655322] * 3) / 2.0
TRIA_6 = (np.array([[_A6, _A6], [1 - 2 * _A6, _A6], [_A6, 1 - 2 * _A6],
                    [_B6, _B6], [1 - 2 * _B6, _B6], [_B6, 1 - 2 * _B6]]), _W6)  # fmt: skip
RULES = {
    "CQUAD8": {"membrane": QUAD_3X3, "bending": QUAD_3X3, "coupling": QUAD_3X3, "shear": QUAD_2X2},
    "CTRIA6": {"membrane": TRIA_3, "bending": TRIA_3, "coupling": TRIA_3, "shear": TRIA_3},
}
"""(points (p, 2), weights (p,)) of each card's membrane, bending, membrane-bending coupling
and transverse shear terms (see the module's docstring for what each was measured against)."""

_CORNER_XI = np.array([-1.0, 1.0, 1.0, -1.0])
_CORNER_ETA = np.array([-1.0, -1.0, 1.0, 1.0])


def quad8_shape(xi, eta):
    """Serendipity shape functions (8,) and their (xi, eta) derivatives (2, 8)."""
    a, b = _CORNER_XI, _CORNER_ETA
    corners = 0.25 * (1 + a * xi) * (1 + b * eta) * (a * xi + b * eta - 1)
    d_xi = 0.25 * a * (1 + b * eta) * (2 * a * xi + b * eta)
    d_eta = 0.25 * b * (1 + a * xi) * (a * xi + 2 * b * eta)
    # mid-sides of G1-G2 (eta -1), G2-G3 (xi +1), G3-G4 (eta +1), G4-G1 (xi -1)
    s, t = 1 - xi * xi, 1 - eta * eta
    mids = 0.5 * np.array([s * (1 - eta), t * (1 + xi), s * (1 + eta), t * (1 - xi)])
    m_xi = 0.5 * np.array([-2 * xi * (1 - eta), t, -2 * xi * (1 + eta), -t])
    m_eta = 0.5 * np.array([-s, -2 * eta * (1 + xi), s, -2 * eta * (1 - xi)])
    n = np.concatenate([corners, mids])
    return n, np.stack([np.concatenate([d_xi, m_xi]), np.concatenate([d_eta, m_eta])])


def tria6_shape(r, s):
    """Quadratic triangle shape functions (6,) and their (r, s) derivatives (2, 6), area
    coordinates L1 = 1 - r - s, L2 = r, L3 = s; mid-sides of G1-G2, G2-G3, G3-G1."""
    l1, l2, l3 = 1 - r - s, r, s
    n = np.array([l1 * (2 * l1 - 1), l2 * (2 * l2 - 1), l3 * (2 * l3 - 1),
                  4 * l1 * l2, 4 * l2 * l3, 4 * l3 * l1])  # fmt: skip
    d_l = np.array([[4 * l1 - 1, 0, 0], [0, 4 * l2 - 1, 0], [0, 0, 4 * l3 - 1],
                    [4 * l2, 4 * l1, 0], [0, 4 * l3, 4 * l2], [4 * l3, 0, 4 * l1]])  # fmt: skip
    # d/dr = d/dL2 - d/dL1, d/ds = d/dL3 - d/dL1
    return n, np.stack([d_l[:, 1] - d_l[:, 0], d_l[:, 2] - d_l[:, 0]])


SHAPES = {"CQUAD8": quad8_shape, "CTRIA6": tria6_shape}
CORNERS = {"CQUAD8": 4, "CTRIA6": 3}


def gradients(card, xy, point):
    """Cartesian derivatives (n, 2, m) of the shape functions, the functions (m,) and
    det J (n,) at the natural ``point`` of elements xy (n, m, 2) (`inverted` ones refused
    before: their J is singular or turned)."""
    n_shape, dn = SHAPES[card](*point)
    jac = np.einsum("ak,nkb->nab", dn, xy)
    det = jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0]
    return np.linalg.solve(jac, np.broadcast_to(dn, jac.shape[:1] + dn.shape)), n_shape, det


def inverted(card, xyz) -> np.ndarray:
    """(n,) whether an element's Jacobian is <= 0 at a point of its rules or a corner (grids
    out of order, a mid-side grid far off its side's middle; a bow-tie quad's axes are NaN)."""
    with np.errstate(invalid="ignore", divide="ignore"):
        _, xy, _ = frame(card, xyz)
    corners = [(-1, -1), (1, -1), (1, 1), (-1, 1)] if card == "CQUAD8" else [(0, 0), (1, 0), (0, 1)]
    points = np.vstack([RULES[card]["membrane"][0], RULES[card]["shear"][0], corners])
    bad = np.zeros(len(xy), dtype=bool)
    for point in points:
        dn = SHAPES[card](*point)[1]
        jac = np.einsum("ak,nkb->nab", dn, xy)
        bad |= ~(jac[:, 0, 0] * jac[:, 1, 1] - jac[:, 0, 1] * jac[:, 1, 0] > 0)
    return bad


def _field_map(m):
    """(5m, 6m) map of element DOF to (u, v) of every node, (beta_x, beta_y) (`shell.plane_map`),
    then w."""
    w = np.zeros((m, 6 * m))
    w[np.arange(m), 6 * np.arange(m) + 2] = 1.0
    return np.vstack([plane_map(m), w])


def local_stiffness(card, xy, abd, shear) -> np.ndarray:
    """Stiffness (n, 6m, 6m) in element axes of elements xy (n, m, 2) with sections ``abd``
    (n, 6, 6) and ``shear`` (n, 2, 2) in element axes."""
    n, m = xy.shape[:2]
    abd, shear = real_or_complex(abd), real_or_complex(shear)
    k = np.zeros((n, 5 * m, 5 * m), dtype=np.result_type(abd, shear))
    for part, fields in (("membrane", (0, 0)), ("bending", (1, 1)), ("coupling", (0, 1))):
        points, weights = RULES[card][part]
        for point, weight in zip(points, weights, strict=True):
            dndx, _, det = gradients(card, xy, point)
            rows = plane_rows(dndx)
            i, j = fields
            block = np.einsum("n,nia,nij,njb->nab", weight * det, rows,
                              abd[:, 3 * i : 3 * i + 3, 3 * j : 3 * j + 3], rows)  # fmt: skip
            a, b = slice(2 * m * i, 2 * m * (i + 1)), slice(2 * m * j, 2 * m * (j + 1))
            k[:, a, b] += block
            if i != j:
                k[:, b, a] += np.swapaxes(block, 1, 2)
    shear = _kirchhoff_penalty(card, xy, shear, abd)
    points, weights = RULES[card]["shear"]
    for point, weight in zip(points, weights, strict=True):
        dndx, shape, det = gradients(card, xy, point)
        g = np.zeros((n, 2, 5 * m))
        g[:, 0, 2 * m : 4 * m : 2] = shape  # gamma_xz = w,x + beta_x
        g[:, 1, 2 * m + 1 : 4 * m : 2] = shape  # gamma_yz = w,y + beta_y
        g[:, :, 4 * m :] = dndx
        k += np.einsum("n,nia,nij,njb->nab", weight * det, g, shear, g)
    p = _field_map(m)
    return p.T @ k @ p


KIRCHHOFF_PENALTY = 1.0e4
"""A section without transverse shear flexibility (PSHELL MID3 blank: "not included", the
QRG) is given this many times the bending stiffness D / area as its shear stiffness: the
Kirchhoff limit of these Mindlin elements (that of a plate 50 times thinner than its side),
locking-free with their reduced shear rules."""


def _kirchhoff_penalty(card, xy, shear, abd):
    """``shear`` with `KIRCHHOFF_PENALTY` (D / area) in place of the all-zero sections."""
    rigid = ~np.any(shear != 0, axis=(1, 2))
    if not rigid.any():
        return shear
    points, weights = RULES[card]["bending"]
    area = sum(w * gradients(card, xy, p)[2] for p, w in zip(points, weights, strict=True))
    d = 0.5 * (abd[:, 3, 3] + abd[:, 4, 4]).real
    out = shear.copy()
    out[rigid] = (KIRCHHOFF_PENALTY * d / area)[rigid, None, None] * np.eye(2)
    return out


def frame(card, xyz) -> tuple[np.ndarray, np.ndarray]:
    """Element axes (n, 3, 3) (rows x, y, z in basic: the corners' CQUAD4 / CTRIA3 axes,
    `shell.quad4_frame`) and the grids projected on the plane through the corners' centroid
    (n, m, 2); distance of each grid from it (n, m)."""
    xyz = np.asarray(xyz, dtype=float)
    c = xyz[:, : CORNERS[card]]
    rot, _ = (quad4_frame if card == "CQUAD8" else tria3_frame)(c)
    local = np.einsum("nij,nkj->nki", rot, xyz - c.mean(axis=1, keepdims=True))
    return rot, local[..., :2], local[..., 2]


def stiffness(card, xyz, abd, shear, theta=None) -> np.ndarray:
    """Stiffness (n, 6m, 6m) in basic of CQUAD8s (m = 8) or CTRIA6s (m = 6).

    Parameters
    ----------
    card : {"CQUAD8", "CTRIA6"}
    xyz : ndarray (n, m, 3)
        Grid positions in basic (length), corners first.
    abd : ndarray (n, 6, 6)
        Section [[A, B], [B, D]] in material axes.
    shear : ndarray (n, 2, 2)
        Transverse shear stiffness in material axes (force/length).
    theta : ndarray (n,), optional
        Material angle from the G1 -> G2 side (rad).
    """
    rot, xy, _ = frame(card, xyz)
    side = xy[:, 1] - xy[:, 0]
    angle = np.arctan2(side[:, 1], side[:, 0])
    if theta is not None:
        angle = angle + np.asarray(theta, dtype=float)
    abd_e, shear_e = rotate_section(real_or_complex(abd), real_or_complex(shear), angle)
    return to_basic(local_stiffness(card, xy, abd_e, shear_e), rot)


def area_integrals(card, xyz) -> tuple[np.ndarray, np.ndarray]:
    """``int N_a N_b dA`` (n, m, m) and ``int N_a dA`` (n, m) on the plane rule (exact for
    the flat element's mass: degree 4 in xi, eta is within 3 x 3 Gauss; the triangle's
    consistent mass by the 3-point rule is not exact, so it takes a 6-point rule)."""
    _, xy, _ = frame(card, xyz)
    points, weights = _MASS_RULES[card]
    n, m = xy.shape[:2]
    nn, na = np.zeros((n, m, m)), np.zeros((n, m))
    for point, weight in zip(points, weights, strict=True):
        _, shape, det = gradients(card, xy, point)
        nn += weight * det[:, None, None] * np.outer(shape, shape)
        na += weight * det[:, None] * shape
    return nn, na


_MASS_RULES = {"CQUAD8": QUAD_3X3, "CTRIA6": TRIA_6}


FLAT_RTOL = 1e-3
"""A grid farther than this times the element's size (square root of its area) from the
corners' mean plane makes it curved, which is refused (`curved`)."""


def curved(card, xyz) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(curved (n,) bool, largest distance of a grid from the corners' mean plane (n,), that
    grid's node index (n,)) of elements xyz (n, m, 3): curved beyond `FLAT_RTOL`."""
    _, _, h = frame(card, xyz)
    nn, _ = area_integrals(card, xyz)
    far = np.abs(h).max(axis=1)
    return far > FLAT_RTOL * np.sqrt(nn.sum(axis=(1, 2))), far, np.abs(h).argmax(axis=1)


def offsets(card, xyz) -> np.ndarray:
    """(n, m, 3) basic offsets from each grid to its projection on the element plane (the
    warp of a nearly flat element, carried by rigid links as CQUAD4's)."""
    rot, _, h = frame(card, xyz)
    return -h[:, :, None] * rot[:, 2][:, None, :]


def lumped_mass(card, xyz, mass) -> np.ndarray:
    """Translational lumped mass (n, m): ``mass`` (n,) shared in proportion to the diagonal
    of the consistent mass (HRZ; a quadratic element's ``int N_a dA`` is zero or negative
    at its corners, so it cannot share as the linear shells' row sums)."""
    nn, _ = area_integrals(card, xyz)
    diag = np.einsum("naa->na", nn)
    return diag * (np.asarray(mass) / diag.sum(axis=1))[:, None]
