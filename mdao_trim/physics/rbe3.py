"""RBE3, NASTRAN's interpolation element, as a `Constraint` ``u_m = G u_n`` on g-set DOF.

The reference grid's REFC components follow the weighted least-squares rigid-body fit of the
independent grids' components. With q the 6 rigid-body DOF at the reference grid and, for each
independent DOF (grid j, component c in Ci), h_jc the row c of the rigid link from the
reference to grid j (`beam.rigid_offset` of x_j - x_ref), the fit minimizes

    sum_jc w_jc (u_jc - h_jc . q)^2,  so  q = A^-1 B u,  A = sum w h h^T,  B = [w_jc h_jc],

and G is the REFC rows of A^-1 B: the fit is over all six q whatever REFC asks, so a reference
off the weighted centre moves with the fitted rotation too, and G^T spreads a reference load in
equilibrium. Weights: WTi on translations, WTi Lc^2 on rotations, Lc the average distance of the
independent grids from their weighted centre (NASTRAN's length scale; it matters only when some
Ci has rotations). A fit that leaves a REFC component undetermined (collinear grids with
translations only, and a rotation about their line asked) is an error naming the element;
components neither fixed nor asked are harmless (the minimum-norm fit). UM moves the
dependency to other DOF of the element's equations ``u_ref - G u_ind = 0``.
"""

from __future__ import annotations

import numpy as np

from mdao_trim.physics.beam import rigid_offset
from mdao_trim.physics.constraints import Constraint
from mdao_trim.physics.grid_table import GridTable, components

#: eigenvalues of the scaled normal matrix below this times the largest are null directions
_NULL = 1e-10
#: a REFC component whose part of a null direction exceeds this is not fixed by the fit
_FREE = 1e-6
_NAMES = ("T1", "T2", "T3", "R1", "R2", "R3")


def rbe3(grids: GridTable, eid, refgrid, refc, groups, um=(), lc=None) -> Constraint:
    """The constraint rows of an RBE3.

    Parameters
    ----------
    grids : GridTable
    eid, refgrid : int
        Element id and REFGRID.
    refc : str or int
        REFC, components of the reference grid (dependent by default).
    groups : sequence of (float, str or int, sequence of int)
        (WTi, Ci, [Gi,1, Gi,2, ...]) of each weight group.
    um : sequence of (int, str or int)
        (GMi, CMi) pairs of the UM field: DOF made dependent in place of REFC; as many as
        REFC has components, each a REFC component or an independent DOF of the element.
    lc : float, optional
        Length scale of the rotational weights (default: the average distance of the
        independent grids from their weighted centre; 1 if they coincide).

    Raises
    ------
    ValueError
        Naming the element: a fit that does not fix REFC, bad weights, components or UM.
    """
    what = f"RBE3 {eid}"
    refc = components(refc, f"{what} REFC")
    ref = grids.index([refgrid], what)[0]
    weight, comp, grid, at = [], [], [], []  # per independent DOF, and the grids of each group
    for i, (wt, ci, gij) in enumerate(groups):
        ci, gij = components(ci, f"{what} C{i + 1}"), grids.index(gij, what)
        if not (np.isfinite(wt) and wt > 0.0) or not ci.size or not gij.size:
            raise ValueError(f"{what}: group {i + 1} needs WT{i + 1} > 0, components and grids")
        weight.append(np.full(ci.size * gij.size, float(wt)))
        comp.append(np.tile(ci, gij.size))
        grid.append(np.repeat(gij, ci.size))
        at.append(np.column_stack([np.full(gij.size, float(wt)), gij]))
    if not refc.size or not weight:
        raise ValueError(f"{what}: needs REFC components and at least one group of grids")
    weight, comp, grid, at = (np.concatenate(v) for v in (weight, comp, grid, at))
    if ref in grid:
        raise ValueError(f"{what}: REFGRID {refgrid} is also one of its independent grids")
    xyz = grids.xyz
    length = _length_scale(xyz[at[:, 1].astype(int)], at[:, 0]) if lc is None else float(lc)
    links = grids.rotation(grid) @ rigid_offset(xyz[grid] - xyz[ref])  # in the grids' CD
    h = links[np.arange(grid.size), comp - 1]  # (p, 6)
    w = weight * np.where(comp > 3, length**2, 1.0)
    # rotations of q times Lc: the normal matrix free of units for the rank test
    s = np.r_[np.ones(3), np.full(3, 1.0 / length)]
    lam, vec = np.linalg.eigh(s[:, None] * (h.T @ (w[:, None] * h)) * s)
    null = lam <= _NULL * lam[-1]
    free = np.linalg.norm(vec[np.ix_(refc - 1, null)], axis=1) > _FREE
    if free.any():
        names = ", ".join(f"{c} ({_NAMES[c - 1]})" for c in refc[free])
        raise ValueError(
            f"{what}: the independent grids' components do not fix REFC component(s) {names} "
            f"of grid {refgrid}: their weighted rigid-body fit is singular there (e.g. collinear "
            "grids with translations only leave the rotation about their line free); add "
            "components to Ci (rotations) or grids, or drop those from REFC"
        )
    v = vec[:, ~null] * s[:, None]
    fit = v @ ((v.T @ (h.T * w)) / lam[~null, None])  # (6, p): q = fit u
    n, inv = np.unique(6 * grid + comp - 1, return_inverse=True)
    g = np.zeros((refc.size, n.size))
    fit = grids.rotation([ref])[0] @ fit  # REFC in the reference grid's CD system
    np.add.at(g.T, inv, fit[refc - 1].T)  # a DOF listed in two groups: both columns
    m = 6 * ref + refc - 1
    if len(um):
        um = np.concatenate([grids.dofs([gm], components(cm, f"{what} UM"), what) for gm, cm in um])
        return _move_dependency(what, grids, m, n, g, um)
    return Constraint(what, m, n, g)


def _length_scale(points, weights) -> float:
    """Average distance of the points from their weighted centre; 1 where they coincide."""
    centre = weights @ points / weights.sum()
    lc = np.linalg.norm(points - centre, axis=1).mean()
    return lc if lc > 0.0 else 1.0


def _move_dependency(what, grids, m, n, g, um) -> Constraint:
    """The element's equations ``[I, -G] [u_m; u_n] = 0`` solved for the UM DOF instead."""
    dofs = np.concatenate([m, n])  # distinct: REFGRID is not an independent grid
    eqs = np.hstack([np.eye(m.size), -g])
    place = {d: i for i, d in enumerate(dofs.tolist())}
    if um.size != m.size or np.unique(um).size != um.size or not set(um.tolist()) <= place.keys():
        raise ValueError(
            f"{what}: UM must list {m.size} distinct DOF (one per REFC component) of the "
            f"element, REFC components or independent components; got "
            f"{', '.join(grids.labels(um))}"
        )
    at = np.array([place[d] for d in um.tolist()])
    rest = np.setdiff1d(np.arange(dofs.size), at)
    e_m = eqs[:, at]
    # equations scaled to unit rows, so the test is free of units
    scale = 1.0 / np.abs(eqs).max(axis=1)
    if np.linalg.cond(scale[:, None] * e_m) > 1e12:
        raise ValueError(
            f"{what}: the UM DOF {', '.join(grids.labels(um))} cannot be solved from the "
            "element's equations (their coefficients are singular); choose DOF the REFC "
            "components depend on"
        )
    return Constraint(what, um, dofs[rest], -np.linalg.solve(e_m, eqs[:, rest]))
