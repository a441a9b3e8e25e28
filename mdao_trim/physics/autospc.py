"""AUTOSPC (NASTRAN's grid point singularity processing) and a checked sparse factorization.

`grid_point_singularities` examines, at every grid, the 3x3 translational and rotational
diagonal blocks of a stiffness after MPC elimination (K_nn; components already SPC'd are left
out of the block). Each eigenvalue over the block's largest is a stiffness ratio; a ratio below
PARAM EPZERO (default 1e-8) is a singular direction, constrained at the component most aligned
with its eigenvector (NASTRAN's FAILED DIRECTION; two singular directions at two distinct
components, a block with no stiffness at all three). `Singularities.table` prints NASTRAN's
GRID POINT SINGULARITY TABLE (ratios below PARAM EPPRT; '*' on those constrained).

AUTOSPC sees one grid at a time: a mechanism spread over several (a pinned joint, a free body)
passes it, and the factorization of K_ll must catch it. `SparseFactorization` is the sparse
counterpart of `conditioning.Factorization`: SuperLU factors of the Jacobi-scaled matrix (powers
of two, exact), the Hager-Higham estimate of the inverse's 1-norm (LAPACK gecon's estimator, on
sparse solves) for rcond, and `conditioning.ill_conditioned` for the message naming the grids
and components of the near-null vector.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from functools import partial

import numpy as np
import scipy.sparse as sp
import scipy.sparse.linalg as spla

from mdao_trim.physics.conditioning import (
    dof_labels,
    ill_conditioned,
    stiffness_scaling,
    threshold,
)

EPZERO = 1e-8
"""PARAM EPZERO: a direction whose stiffness ratio is below this is constrained by AUTOSPC."""
EPPRT = 1e-8
"""PARAM EPPRT: ratios below this are printed in the singularity table."""
NULL_BLOCK = 1e-12
"""A grid's 3x3 block whose largest |entry| is below this times the largest diagonal of its
kind (translation, rotation) in the model has no stiffness: roundoff, not a direction (an
addition to NASTRAN's test, which scales each block by its own largest eigenvalue only)."""
_NAMES = ("T1", "T2", "T3", "R1", "R2", "R3")


@dataclass(frozen=True, eq=False)
class Singularities:
    """Grid point singularities: one row per failed direction, ascending grid and component.

    Attributes
    ----------
    grid, component : ndarray of int
        Grid id and failed component (1-6).
    dofs : ndarray of int
        Its g-set DOF.
    ratio : ndarray
        Stiffness ratio (eigenvalue over the largest of its 3x3 block; 0 for a null block).
    constrained : ndarray of bool
        ``ratio < epzero``: AUTOSPC constrains it.
    """

    grid: np.ndarray
    component: np.ndarray
    dofs: np.ndarray
    ratio: np.ndarray
    constrained: np.ndarray
    epzero: float = EPZERO
    epprt: float = EPPRT

    def reasons(self) -> list[str]:
        """Why each constrained DOF is, e.g. ``"grid 5 R3: stiffness ratio 0.0e+00 of its
        rotational 3x3 block < EPZERO 1e-08"``."""
        return [
            f"grid {g} {_NAMES[c - 1]}: stiffness ratio {r:.1e} of its "
            f"{'translational' if c <= 3 else 'rotational'} 3x3 block < EPZERO {self.epzero:g}"
            for g, c, r, k in zip(
                self.grid, self.component, self.ratio, self.constrained, strict=True
            )
            if k
        ]

    def table(self) -> str:
        """NASTRAN's GRID POINT SINGULARITY TABLE (USET columns reduced to F -> SB)."""
        lines = [
            "G R I D   P O I N T   S I N G U L A R I T Y   T A B L E",
            "   POINT    TYPE   FAILED      STIFFNESS    OLD USET   NEW USET",
            "    ID            DIRECTION      RATIO",
        ]
        show = (self.ratio < self.epprt) | self.constrained
        for g, c, r, k in zip(
            self.grid[show],
            self.component[show],
            self.ratio[show],
            self.constrained[show],
            strict=True,
        ):
            new = "SB   *" if k else "F"
            lines.append(f"{g:8d}      G   {c:6d}      {r:11.2E}       F        {new}")
        return "\n".join(lines)


def grid_point_singularities(
    k, dofs, grid_ids, exclude=(), epzero: float = EPZERO, epprt: float = EPPRT
) -> Singularities:
    """The singular directions of each grid's 3x3 diagonal blocks of a stiffness.

    Parameters
    ----------
    k : sparse matrix (n, n)
        Stiffness on the DOF ``dofs`` (K_nn after MPC elimination), any units.
    dofs : ndarray (n,) of int
        g-set DOF (6 * grid index + component - 1) of its rows and columns.
    grid_ids : ndarray (n_grid,)
        Grid ids in g-set order.
    exclude : ndarray of int
        g-set DOF already constrained (SPC, GRID PS): left out of the blocks.
    epzero, epprt : float
        PARAM EPZERO (constrain) and EPPRT (print) thresholds on the stiffness ratio.
    """
    grid_ids = np.asarray(grid_ids, dtype=int)
    n_grid = grid_ids.size
    pos = np.full(6 * n_grid, -1)
    pos[np.asarray(dofs, dtype=int)] = np.arange(len(dofs))
    pos[np.asarray(exclude, dtype=int)] = -1
    idx = pos.reshape(n_grid, 2, 3)  # (grid, translation / rotation, component)
    live = idx >= 0
    rows, cols = np.broadcast_arrays(idx[..., :, None], idx[..., None, :])
    both = (rows >= 0) & (cols >= 0)
    blocks = np.zeros((n_grid, 2, 3, 3))
    blocks[both] = np.asarray(sp.csr_matrix(k)[rows[both], cols[both]]).ravel()
    top = np.abs(blocks).max(axis=(-2, -1))
    diag = np.diagonal(blocks, axis1=-2, axis2=-1).copy()
    kind_max = np.abs(np.where(live, diag, 0.0)).max(axis=(0, 2), initial=0.0)
    null = top <= NULL_BLOCK * kind_max
    # a component left out is decoupled at the block's largest diagonal: never singular
    fill = np.where(null, 1.0, np.abs(diag).max(axis=-1))
    blocks[null] = 0.0
    i = np.arange(3)
    blocks[..., i, i] = np.where(live, np.where(null[..., None], 0.0, diag), fill[..., None])
    lam, vec = np.linalg.eigh(blocks)
    ratio = np.where(
        lam[..., -1:] > 0.0, lam / np.where(lam[..., -1:] > 0, lam[..., -1:], 1.0), 0.0
    )
    ratio[null], vec[null] = np.where(live[null], 0.0, 1.0), np.eye(3)  # null: every axis
    cut = max(epzero, epprt)
    found = []
    for g, kind in zip(*np.nonzero((ratio < cut).any(axis=-1)), strict=True):
        taken = []
        for j in np.flatnonzero(ratio[g, kind] < cut):  # ascending eigenvalues
            score = np.where(live[g, kind], np.abs(vec[g, kind, :, j]), -1.0)
            score[taken] = -1.0
            c = int(np.argmax(score))  # the component most aligned with the direction
            taken.append(c)
            found.append((g, 3 * kind + c, ratio[g, kind, j]))
    found.sort()
    g, c, r = (
        (np.array(v).reshape(-1) for v in zip(*found, strict=True))
        if found
        else (np.zeros(0, dtype=int), np.zeros(0, dtype=int), np.zeros(0))
    )
    g, c = g.astype(int), c.astype(int)
    return Singularities(grid_ids[g], c + 1, 6 * g + c, r.astype(float), r < epzero, epzero, epprt)


class SparseFactorization:
    """Sparse LU factors of a stiffness whose rcond leaves its solutions some digits.

    Parameters
    ----------
    matrix : sparse matrix (n, n)
        Real, square (a stiffness: positive diagonal, symmetric structure).
    what : str
        The matrix in messages, e.g. ``"K_ll"``.
    labels, elements, hint, mode
        As `conditioning.Factorization`'s (labels: one per column, or a callable).
    scale : bool
        Factor ``D A D`` with D the powers of two nearest ``diag(A)^-1/2`` (exact; as
        `conditioning.stiffness_scaling`), so that rcond is free of the length unit.

    Attributes
    ----------
    rcond : float
        Reciprocal 1-norm condition number estimate of the (scaled) matrix: 1 / (||A||_1
        times the Hager-Higham estimate of ||A^-1||_1); 0 for an exactly singular one.
    lu : scipy.sparse.linalg.SuperLU or None
    solves : SolveCount
        The `solve` calls so far, their right-hand sides and seconds (the rcond estimate's
        own solves not counted): where a run's time goes after the factorization.
    """

    def __init__(
        self, matrix, what, labels=None, elements=None, hint="", scale=True, mode="the mechanism"
    ):
        a = sp.csc_matrix(matrix, dtype=float)
        n = a.shape[0]
        self.rows = self.cols = np.ones(n)
        if scale and n:
            self.rows, self.cols = stiffness_scaling(a, diagonal=a.diagonal())
            a = sp.csc_matrix(sp.diags(self.rows) @ a @ sp.diags(self.cols))
        self.lu = _splu(a)
        self.solves = SolveCount()
        norm = abs(a).sum(axis=0).max() if n else 0.0
        self.rcond = 0.0 if self.lu is None else _rcond(self.lu, n, norm)
        if not self.rcond >= threshold(n):
            null_vector = partial(_null_vector, self.lu, a)
            raise ill_conditioned(what, self.rcond, n, null_vector, labels, elements, hint, mode)
        # a (as large as K_ll) is not kept: only the message of a mechanism needs it

    def solve(self, rhs, trans=False):
        """``A^-1 rhs`` (``trans``: ``A^-T rhs``) of the unscaled matrix A; rhs (n,) or (n, k)."""
        start = time.perf_counter()
        first, last = (self.cols, self.rows) if trans else (self.rows, self.cols)
        b = np.asarray(rhs, dtype=float)
        shape = (-1,) + (1,) * (b.ndim - 1)
        # Fortran order, SuperLU's own: its copy of the scaled rhs is then a plain one
        b = np.multiply(first.reshape(shape), b, order="F")
        x = self.lu.solve(b, trans="T" if trans else "N")
        del b  # the solve returns its own copy
        x *= last.reshape(shape)
        self.solves.add(1 if x.ndim == 1 else x.shape[1], time.perf_counter() - start)
        return x


@dataclass
class SolveCount:
    """Solves of one factorization: calls, right-hand sides, seconds."""

    calls: int = 0
    columns: int = 0
    seconds: float = 0.0

    def add(self, columns: int, seconds: float):
        self.calls, self.columns = self.calls + 1, self.columns + columns
        self.seconds += seconds


def factor_stiffness(k, dofs, grid_ids, what="K_ll", elements=None, hint="") -> SparseFactorization:
    """`SparseFactorization` of a stiffness on the g-set DOF ``dofs`` of grids ``grid_ids``,
    its unknowns labelled ``"grid 9 T3"`` in the message of a mechanism."""
    dofs = np.asarray(dofs, dtype=int)
    grid_ids = np.asarray(grid_ids, dtype=int)

    def labels():
        return dof_labels(np.column_stack([grid_ids[dofs // 6], dofs % 6 + 1]))

    hint = hint or (
        "AUTOSPC constrains single grids only: a mechanism over several grids (a "
        "pinned joint, a free part) needs SPC, SUPORT or the missing element"
    )
    return SparseFactorization(k, what, labels, elements, hint)


def _null_vector(lu, a):
    """|entries| of a unit near-null vector of ``a`` (two inverse iterations with its factors
    ``lu``; an exactly singular one, None, is shifted by sqrt(eps) on its unit diagonal)."""
    if lu is None:
        shift = np.sqrt(np.finfo(float).eps)
        lu = _splu(a + shift * sp.eye(a.shape[0], format="csc"))
    x = np.random.default_rng(0).standard_normal(a.shape[0])
    for _ in range(2):
        x = lu.solve(x)
        x = x / np.linalg.norm(x)
    return np.abs(np.nan_to_num(x))


def _splu(a):
    """SuperLU factors in symmetric mode (a stiffness), None if a pivot is exactly zero."""
    try:
        return spla.splu(
            a, permc_spec="MMD_AT_PLUS_A", diag_pivot_thresh=0.1, options={"SymmetricMode": True}
        )
    except RuntimeError:  # "Factor is exactly singular"
        return None


def _rcond(lu, n, norm):
    """1 / (||A||_1 est(||A^-1||_1)): Hager's iteration with Higham's extra vector (dlacn2)."""
    if not n:
        return np.inf
    x = np.full(n, 1.0 / n)
    est = 0.0
    for step in range(5):
        y = lu.solve(x)
        new = np.abs(y).sum()
        if step and new <= est:
            break
        est = new
        z = lu.solve(np.where(y >= 0.0, 1.0, -1.0), trans="T")
        j = int(np.argmax(np.abs(z)))
        if step and abs(z[j]) <= z @ x:
            break
        x = np.zeros(n)
        x[j] = 1.0
    alt = (-1.0) ** np.arange(n) * (1.0 + np.arange(n) / max(n - 1, 1))
    est = max(est, 2.0 * np.abs(lu.solve(alt)).sum() / (3.0 * n))
    return 1.0 / (norm * est) if est > 0 and np.isfinite(est) else 0.0
