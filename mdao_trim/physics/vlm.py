"""Steady vortex-lattice aerodynamics (the zero-frequency doublet lattice of NASTRAN).

A horseshoe vortex is bound on each box's 1/4-chord line with trailing legs to +x infinity; the
normalwash is imposed at the 3/4-chord point at mid-span. Compressibility enters by the
Prandtl-Glauert stretch x -> x / beta. With the vortex strength written per unit free-stream
speed, ``G = Gamma / V`` [length], the boundary condition reads ``D @ G = alpha`` where
``alpha`` is the box incidence [rad] (positive for more lift) and ``D`` [1/length] the
normalwash-influence (AIC) matrix of Eq 14.

Box loads follow from Kutta-Joukowski: the force of box i is ``q * 2 G_i * width_i`` along its
normal (Eq 15: ``dCp = 2 G / chord``), acting at the middle of the bound vortex. All outputs are
linear maps of G, returned as matrices so that OpenMDAO components can use them as partials.
"""

import numpy as np
import scipy.sparse as sp

from mdao_trim.model.limits import check_mach
from mdao_trim.physics.horseshoe import corner_normalwash, horseshoe_normalwash, shared_corners

_MIRROR = np.array([1.0, -1.0, 1.0])  # the XZ-plane image


def prandtl_glauert_beta(mach):
    """Compressibility factor sqrt(1 - M^2); the kernel is subsonic only (`check_mach`)."""
    check_mach(mach)
    return np.sqrt(1.0 - mach**2)


def _strip_translation(strips, a, b, points, normal):
    """(n_strips, n_chord, t) if a group's boxes are strips of identical boxes, else None.

    Regular means: the boxes (with strip indices ``strips``) run strip by strip with the same
    number in each, strip s is strip 0 moved by ``s * t`` (one translation, to rounding) and
    every strip has the same normals. Then the influence of box (s', c') at point (s, c)
    depends on s - s' only.
    """
    n_strips = np.unique(strips).size
    if n_strips < 2 or strips.size % n_strips:
        return None
    n_chord = strips.size // n_strips
    if np.any(strips.reshape(n_strips, n_chord) != strips[::n_chord, None]):
        return None
    xyz = np.stack([a, b, points]).reshape(3, n_strips, n_chord, 3)
    t = (xyz[0, -1, 0] - xyz[0, 0, 0]) / (n_strips - 1)
    moved = xyz[:, :1] + np.arange(n_strips)[:, None, None] * t
    normal = normal.reshape(n_strips, n_chord, 3)
    tol = 1e-12 * (np.ptp(xyz.reshape(-1, 3), axis=0).max() + 1.0)
    if np.abs(xyz - moved).max() > tol or np.abs(normal - normal[:1]).max() > 1e-14:
        return None
    return n_strips, n_chord, t


def _chunked_block(a, b, points, normal, image, chunk, direct=True):
    """AIC block of one group (its stretched geometry), ``chunk`` collocation points at a time.

    ``image``: +1 symmetric, -1 antisymmetric XZ-plane images, 0 none. With ``direct`` False
    only the mirror images' part. Horseshoes that share corners (`horseshoe.shared_corners`) share
    their per-corner terms.
    """
    n = a.shape[0]
    shared = shared_corners(a, b)
    corners, shift = shared if shared is not None else (np.concatenate([a, b]), n)
    # the image of a -> b is b' -> a', so that its lift mirrors the original's
    mirrored = corners * _MIRROR
    block = np.zeros((points.shape[0], n))
    for start in range(0, points.shape[0], chunk):
        rows = slice(start, start + chunk)
        if direct:
            block[rows] = corner_normalwash(points[rows], normal[rows], corners, n, 0, shift)
        if image:
            block[rows] += image * corner_normalwash(
                points[rows], normal[rows], mirrored, n, shift, 0
            )
    return block


def _regular_block(a, b, points, normal, image, chunk, regular, out):
    """AIC block of a regular group: one kernel row per strip offset, then scattered.

    The direct influence depends on s - s'; the mirror image's on s + s' when the strips
    are moved along y only (no sweep or dihedral of the strip sequence), else it is computed
    for every pair. (4 n_strips - 2) n_chord^2 kernel calls instead of 2 n^2.
    """
    n_strips, n_chord, t = regular
    a0, b0, p0, n0 = a[:n_chord], b[:n_chord], points[:n_chord], normal[:n_chord]

    def kernel(offsets, a_h, b_h):
        """(n_chord, offsets, n_chord): strip-0 horseshoes at the strip-0 points + m t."""
        p = (p0[None] + offsets[:, None, None] * t).reshape(-1, 3)
        block = horseshoe_normalwash(p, np.tile(n0, (offsets.size, 1)), a_h, b_h)
        return block.reshape(offsets.size, n_chord, n_chord).transpose(1, 0, 2)

    # column j holds s - s' = n_strips - 1 - j, so strip s reads a contiguous run of j
    direct = kernel(np.arange(n_strips - 1, -n_strips, -1.0), a0, b0)
    along_y = max(abs(t[0]), abs(t[2])) <= 1e-12 * abs(t[1])
    mirrored = None
    if image and along_y:  # column m holds s + s' = m
        mirrored = image * kernel(np.arange(2 * n_strips - 1.0), b0 * _MIRROR, a0 * _MIRROR)
    for s in range(n_strips):
        rows = out[s * n_chord : (s + 1) * n_chord].reshape(n_chord, n_strips, n_chord)
        np.copyto(rows, direct[:, n_strips - 1 - s : 2 * n_strips - 1 - s])
        if mirrored is not None:
            rows += mirrored[:, s : s + n_strips]
    if image and not along_y:
        out += _chunked_block(a, b, points, normal, image, chunk, direct=False)


def image_sign(reference, symmetry=None) -> float:
    """+1 (symmetric), -1 (antisymmetric) or 0 (no image) for a subcase's XZ symmetry.

    ``symmetry``: the case-control AESYMXZ, which overrides AEROS SYMXZ as in NASTRAN; None:
    AEROS SYMXZ (symmetric images for a half model, none for a full one).
    """
    if symmetry is None:
        return 1.0 if reference is not None and reference.symmetric_xz else 0.0
    signs = {"SYMMETRIC": 1.0, "ANTISYMMETRIC": -1.0, "ASYMMETRIC": 0.0}
    if symmetry not in signs:
        raise ValueError(f"AESYMXZ = {symmetry!r} is not one of {sorted(signs)}")
    return signs[symmetry]


def aic_matrix(model, mach, chunk=32, image=None):
    """Normalwash influence matrix D [1/length] with ``D @ G = incidence`` (Eq 14).

    Includes the XZ-plane mirror images of a half model (``image``: `image_sign`, by default
    the symmetric images of a half model) and NASTRAN's interference groups
    (boxes of different groups do not see each other, so only same-group blocks are
    computed). A group of identical strips repeated by one translation (a CAERO1 with
    uniform span division) is built from one kernel row per strip offset; other groups row
    chunk by row chunk (``chunk`` collocation points), so that the vectorized kernel's
    temporaries stay small.
    """
    beta = prandtl_glauert_beta(mach)
    stretch = np.array([1.0 / beta, 1.0, 1.0])
    a, b = model.bound_a * stretch, model.bound_b * stretch
    image = image_sign(model.reference) if image is None else image
    points = model.collocation * stretch
    matrix = np.zeros((model.n_boxes, model.n_boxes))
    for group in np.unique(model.box_group):
        members = np.flatnonzero(model.box_group == group)
        geometry = a[members], b[members], points[members], model.normal[members]
        regular = _strip_translation(model.box_strip[members], *geometry)
        contiguous = members.size == members[-1] + 1 - members[0]
        if contiguous:  # filled in place
            block = matrix[members[0] : members[-1] + 1, members[0] : members[-1] + 1]
        else:  # a group split across the panel list
            block = np.empty((members.size, members.size))
        if regular is None:
            block[...] = _chunked_block(*geometry, image, chunk)
        else:
            _regular_block(*geometry, image, chunk, regular, out=block)
        if not contiguous:
            matrix[np.ix_(members, members)] = block
    return matrix


def box_load_factors(model):
    """Box normal force per dynamic pressure per unit G: ``2 * width`` [length], shape (n,),
    times the box's DMI WKK force weight when the deck gives one."""
    wkk = getattr(model, "corrections", None)
    wkk = None if wkk is None else wkk.wkk
    return 2.0 * model.width * (1.0 if wkk is None else wkk)


def box_set_moment_matrix(model, box_indices, origin, axis):
    """Row (n_boxes,): moment about ``axis`` through ``origin`` of the boxes' forces per q per
    unit G [length**2], zero outside ``box_indices`` (hinge moments, wing-root bending).

    Right-hand rule about the unit ``axis``; each box force acts at its force point.
    """
    boxes = np.asarray(box_indices, dtype=int)
    row = np.zeros(model.n_boxes)
    row[boxes] = _box_moments(model, boxes, origin, axis)
    return row


def root_bending_row(model, strips, origin=(0.0, 0.0, 0.0)):
    """Row (n_boxes,) of the wing-root bending moment per q per unit G (Eq 6, 24).

    The moment about the x axis through ``origin`` of the forces of the boxes of ``strips``:
    dihedral and vertical surfaces enter through the cross product (Eq 6's distance from the
    root axis).
    """
    boxes = np.concatenate([model.strip_boxes[s] for s in strips])
    return box_set_moment_matrix(model, boxes, origin, (1.0, 0.0, 0.0))


def _box_moments(model, boxes, origins, axes):
    """Moment of each box's force per q per unit G about its axis through its origin.

    ``origins`` and ``axes`` are (3,) for all the boxes or (n, 3), one per box; axes need not
    be unit vectors.
    """
    axes = np.broadcast_to(np.asarray(axes, dtype=float), (boxes.size, 3))
    axes = axes / np.linalg.norm(axes, axis=1, keepdims=True)
    arms = np.cross(model.force_point[boxes] - np.asarray(origins, float), model.normal[boxes])
    return np.einsum("ij,ij->i", arms, axes) * box_load_factors(model)[boxes]


def coefficient_matrix(model, image=None):
    """Rows CX, CY, CZ, CMX, CMY, CMZ per unit G: (6, n_boxes) [1/length].

    The box forces summed about the reference point, normalized by `load_coefficients`.
    """
    load = box_load_factors(model)
    force = model.normal * load[:, None]
    moment = np.cross(model.force_point - model.reference.point, model.normal) * load[:, None]
    return load_coefficients(model.reference, np.vstack([force.T, moment.T]), image)


def load_coefficients(reference, resultants, image=None):
    """CX, CY, CZ, CMX, CMY, CMZ of force and moment resultants, (6, m).

    ``resultants`` (6, m) are forces and moments about the reference point per dynamic
    pressure, basic axes; the coefficients are in the reference (RCSID) axes. Forces over S;
    the pitching moment over S c, the rolling and yawing moments over S b (AEROS REFC and
    REFB, as NASTRAN: Goland's monitor-point CMX 1.904580E-02 is 5.887438E+04 lbf ft /
    (q S b)). A half model's rows of the other symmetry (``image`` +1: CY, CMX, CMZ; -1: CX,
    CZ, CMY) are zero, as NASTRAN prints them.
    """
    res = np.asarray(resultants, dtype=float)
    rows = np.concatenate([reference.axes @ res[:3], reference.axes @ res[3:]]) / reference.area
    rows[4] /= reference.chord
    rows[[3, 5]] /= reference.span
    image = image_sign(reference) if image is None else image
    if image:
        rows[[1, 3, 5] if image > 0 else [0, 2, 4]] = 0.0
    return rows


COEFFICIENT_NAMES = ("CX", "CY", "CZ", "CMX", "CMY", "CMZ")


def hinge_moment_matrix(model):
    """Sparse (n_controls, n_boxes): hinge moment per dynamic pressure per unit G [length**2].

    Moment of the box forces of each surface about its hinge axis (right-hand rule), i.e.
    NASTRAN's hinge moment about the y axis of the AESURF coordinate system. Divide by the
    surface's ref_chord * ref_area for the coefficient C_H.
    """
    shape = (len(model.controls), model.n_boxes)
    if not model.controls:
        return sp.csr_matrix(shape)
    boxes = [model.box_index(c.box_ids) for c in model.controls]
    rows = np.repeat(np.arange(shape[0]), [b.size for b in boxes])
    cols = np.concatenate(boxes)
    origin = np.array([c.hinge_origin for c in model.controls], dtype=float)
    axis = np.array([c.hinge_axis for c in model.controls], dtype=float)
    # all surfaces at once, each box about its own surface's hinge
    values = _box_moments(model, cols, origin[rows], axis[rows])
    matrix = sp.csr_matrix((values, (rows, cols)), shape=shape)
    matrix.eliminate_zeros()
    return matrix


def strip_normal_force_matrix(model, lift_only=False):
    """Sparse (n_strips, n_boxes): strip normal-force coefficient c_n per unit G (Eq 15-16).

    With ``lift_only`` the strip lift coefficient c_l (the +z part of the normal force; equal
    to c_n on a horizontal strip, zero on a vertical fin).
    """
    load = box_load_factors(model) / model.strip_area[model.box_strip]
    if lift_only:
        load = load * model.normal[:, 2]
    n = model.n_boxes
    return sp.csr_matrix((load, (model.box_strip, np.arange(n))), (model.n_strips, n))


def strip_moment_matrix(model):
    """Sparse (n_strips, n_boxes): strip pitching-moment coefficient about its 1/4-chord point.

    Positive nose up, over strip area times strip chord (NASTRAN MONCNCM ``moment_*``).
    """
    s = model.box_strip
    arm = -(model.force_point[:, 0] - model.strip_centre[s, 0]) * model.normal[:, 2]
    values = box_load_factors(model) * arm / (model.strip_area[s] * model.strip_chord[s])
    return sp.csr_matrix((values, (s, np.arange(model.n_boxes))), (model.n_strips, model.n_boxes))
