"""NASTRAN's grid point weight generator (PARAM GRDPNT): rigid-body mass properties.

``MO = D^T M_gg D / WTMASS`` with D the six unit rigid-body motions about the reference point
(basic axes, M_gg in basic), in the deck's input mass units as the f06 prints it; then, as the
f06 table does, the mass and centre of gravity seen by each basic direction (S = identity:
the translational mass is isotropic for every element here), the inertia I(S) about the c.g.
(off-diagonals printed as the products of inertia, the negated tensor entries), and its
principal inertias I(Q) with their directions Q (columns).
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from mdao_trim.physics.gset_matrices import rigid_body_matrix


class WeightTable(NamedTuple):
    """OUTPUT FROM GRID POINT WEIGHT GENERATOR (input mass units, length)."""

    reference: int  #: reference grid (0: the basic origin)
    MO: np.ndarray  #: (6, 6) rigid-body mass matrix about the reference point
    S: np.ndarray  #: (3, 3) mass axes (identity)
    mass: np.ndarray  #: (3,) mass in each direction X, Y, Z
    cg: np.ndarray  #: (3, 3) row i: (x, y, z) of the c.g. seen by direction i, basic
    IS: np.ndarray  #: (3, 3) inertia about the c.g. (diagonal; products off the diagonal)
    IQ: np.ndarray  #: (3,) principal inertias, descending
    Q: np.ndarray  #: (3, 3) columns: principal directions


def weight_table(structure, m_basic, reference: int = 0) -> WeightTable:
    """The weight generator table of a structure with g-set mass ``m_basic`` (basic axes).

    ``reference``: PARAM GRDPNT, a grid id, or 0 (or -1) for the basic origin.
    """
    ref = np.zeros(3) if reference <= 0 else structure.xyz(reference)
    d = rigid_body_matrix(structure, ref)
    mo = np.asarray(d.T @ (m_basic @ d)) / structure.wtmass
    mass = np.diag(mo)[:3].copy()
    inv = np.divide(1.0, mass, out=np.zeros(3), where=mass != 0)
    t = mo[:3, 3:]  # -sum m skew(r): row i is direction i's first moments
    cg = (
        np.array(
            [
                [0.0, -t[0, 2], t[0, 1]],
                [t[1, 2], 0.0, -t[1, 0]],
                [-t[2, 1], t[2, 0], 0.0],
            ]
        )
        * inv[:, None]
    )
    x, y, z = cg[1, 0], cg[0, 1], cg[0, 2]
    i_rr = mo[3:, 3:]
    shift = np.array(
        [
            [mass[1] * z**2 + mass[2] * y**2, -mass[2] * x * y, -mass[1] * x * z],
            [-mass[2] * x * y, mass[2] * x**2 + mass[0] * z**2, -mass[0] * y * z],
            [-mass[1] * x * z, -mass[0] * y * z, mass[0] * y**2 + mass[1] * x**2],
        ]
    )
    tensor = i_rr - shift
    values, vectors = np.linalg.eigh(tensor)
    order = np.argsort(values)[::-1]
    products = np.where(np.eye(3, dtype=bool), tensor, -tensor)
    return WeightTable(
        int(max(reference, 0)), mo, np.eye(3), mass, cg, products, values[order], vectors[:, order]
    )


def format_table(w: WeightTable) -> str:
    """The table as NASTRAN's f06 prints it."""

    def rows(m, indent="                      "):
        return [indent + "* " + " ".join(f"{v:13.6E}" for v in row) + " *" for row in m]

    lines = [
        "                           O U T P U T   F R O M   G R I D   P O I N T   W E I G H T   "
        "G E N E R A T O R",
        f"                                                     REFERENCE POINT = {w.reference:8d}",
        "                                                                M O",
        *rows(w.MO),
        "                                                                 S",
        *rows(w.S, " " * 43),
        "                               DIRECTION",
        "                          MASS AXIS SYSTEM (S)     MASS              X-C.G.        "
        "Y-C.G.        Z-C.G.",
    ]
    for name, m, c in zip("XYZ", w.mass, w.cg, strict=True):
        lines.append(f"{name:>35}{m:24.6E}{c[0]:18.6E}{c[1]:14.6E}{c[2]:14.6E}")
    lines += ["                                                                I(S)"]
    lines += rows(w.IS, " " * 43)
    lines += ["                                                                I(Q)"]
    lines += rows(np.diag(w.IQ), " " * 43)
    lines += ["                                                                 Q"]
    lines += rows(w.Q, " " * 43)
    return "\n".join(lines)
