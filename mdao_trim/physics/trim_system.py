"""Solves of the trim Jacobian on the spline DOF, forward and transposed, with one K_ll factor.

The Jacobian of the residual of `TrimBlocks` in the states (u_l, the FREE trim variables x_f)
is bordered:

    J = [[T, A], [C, H]],   T = K_ll - q B_l^T Q_ss B_l,   C = q H_s B_l,

with ``A = (q X_1 + X_0)_l`` and ``H = q H_x + H_0`` on the FREE columns. T is the sparse K_ll
plus a term of rank n_s, so its inverse is the Woodbury update

    T^-1 v = w + q K_ll^-1 B_l^T Q_ss S^-1 B_l w,   w = K_ll^-1 v,   S = I - q F_R Q_ss,

(F_R = B_l K_ll^-1 B_l^T, `SplineFlexibility`), and ``T^-T`` is the same with ``S^-T`` and
``Q_ss^T`` (K_ll and F_R are symmetric). The border is eliminated by its Schur complement
``H - C T^-1 A`` (n_f x n_f), whose transpose serves the transposed solve. A solve costs two
K_ll solves per right-hand side, or one when the right-hand side is a spline load B_l^T h:
then ``B_l w = F_R h`` needs no solve and ``T^-1 B_l^T h = K_ll^-1 B_l^T (h + q t)``. The
adjoints of outputs that see the structure through the splines only (forces, moments, hinge
moments, WRBM: `ElasticStrength`) are such loads; `SplineLoads` recognizes them by a
least-squares h on the basis rows of the spline DOF (those of `SplineFlexibility`), whose
residual is round-off (set up once per B_l: a sizing or q change keeps it). Nothing formed
grows with the structure but n_l x n_f. S is singular at restrained divergence: the guard
names it.
"""

import numpy as np
from scipy.linalg import cho_factor, cho_solve

from mdao_trim.physics.conditioning import Factorization
from mdao_trim.physics.spline_flexibility import spline_basis

SPAN_RTOL = 1e-12
"""A right-hand side within this of B_l^T h (max norm, relative to its largest entry) is
solved as the spline load h: measured 4.8e-15 (wing box), 1.7e-15 (30k wing box), 4.9e-16
(Goland) on loads B_l^T h."""


class TrimSystem:
    """Factored trim Jacobian at one q and stiffness.

    Parameters
    ----------
    blocks : TrimBlocks
    flexibility : SplineFlexibility
        Of the same stiffness (its K_ll factor and F_R).
    q : float
    free : list of int
        Columns of the FREE trim variables.
    labels : list of str
        The FREE variables in messages.
    spline_loads : SplineLoads, optional
        Of the same B_l, kept across systems (q and the sizing change, B_l does not).
    """

    def __init__(self, blocks, flexibility, q, free, labels, spline_loads=None):
        self.blocks, self.k_ll, self.q = blocks, flexibility.k_ll, q
        self.F_R = flexibility.F_R
        self.spline_loads = spline_loads or SplineLoads(blocks.b_l, spline_basis(blocks.b_l))
        n_s = blocks.Q_ss.shape[0]
        self.S = Factorization(
            np.eye(n_s) - q * flexibility.F_R @ blocks.Q_ss,
            "I - q F_R Q_ss (the restrained aeroelastic system on the spline DOF)",
            hint="q is at the restrained divergence dynamic pressure; lower q or stiffen",
        )
        self.A = np.asarray(blocks.F_l[:, free].toarray()) - q * (blocks.b_l.T @ blocks.L[:, free])
        self.H = q * blocks.H_x[:, free] + blocks.H_0[:, free]
        self._t_inv_a = self.t_solve(self.A)
        self._t_inv_c = None
        if free:
            schur = self.H - q * blocks.H_s @ (blocks.b_l @ self._t_inv_a)
            # rows are forces and moments, columns per radian, per g: equilibrate both
            rows = 1.0 / np.maximum(np.abs(schur).max(axis=1), np.finfo(float).tiny)
            cols = 1.0 / np.maximum(np.abs(rows[:, None] * schur).max(axis=0), np.finfo(float).tiny)
            self.schur = Factorization(
                schur,
                "the trim equations in the FREE variables",
                labels,
                hint="the FREE trim variables cannot balance the SUPORT (or lift and moment) "
                "equations: free variables that load the aircraft independently",
                scale=(rows, cols),
                mode="the dependence",
            )

    def t_solve(self, v, trans=False):
        """``T^-1 v`` (``trans``: ``T^-T v``), v (n_l,) or (n_l, m): two K_ll solves, or one
        for a spline load (`spline_load`), none for zeros (a reverse seed the states miss)."""
        if not np.any(v):
            return np.zeros(np.shape(v), dtype=np.result_type(v, float))
        h = self.spline_load(v)
        if h is not None:
            return self.t_solve_spline(h, trans)
        b_l, q_ss = self.blocks.b_l, self.blocks.Q_ss
        w = self.k_ll.solve(v)
        if trans:
            t = self.S.solve(q_ss.T @ (b_l @ w), trans=1)
        else:
            t = q_ss @ self.S.solve(b_l @ w)
        return w + self.q * self.k_ll.solve(b_l.T @ t)

    def t_solve_spline(self, h, trans=False):
        """``T^-1 B_l^T h`` (``trans``: ``T^-T``), h (n_s,) or (n_s, m): one K_ll solve."""
        b_l, q_ss, f_h = self.blocks.b_l, self.blocks.Q_ss, self.F_R @ h
        t = self.S.solve(q_ss.T @ f_h, trans=1) if trans else q_ss @ self.S.solve(f_h)
        return self.k_ll.solve(b_l.T @ (h + self.q * t))

    def spline_load(self, v):
        """h with ``B_l^T h = v`` to `SPAN_RTOL`, or None (`SplineLoads.coefficients`)."""
        return self.spline_loads.coefficients(v)

    def solve(self, r_l, r_b):
        """States (du (n_l,), dx_f (n_f,)) of ``J [du; dx_f] = [r_l; r_b]``."""
        a = self.t_solve(r_l)
        if not self.H.size:
            return a, np.zeros(0)
        d_free = self.schur.solve(r_b - self.q * self.blocks.H_s @ (self.blocks.b_l @ a))
        return a - self._t_inv_a @ d_free, d_free

    def solve_transpose(self, g_l, g_b):
        """Adjoint (y_l (n_l,), y_b (n_b,)) of ``J^T [y_l; y_b] = [g_l; g_b]``."""
        a = self.t_solve(g_l, trans=True)
        if not self.H.size:
            return a, np.zeros(0)
        if self._t_inv_c is None:  # T^-T C^T, once per factorization (reverse mode only)
            self._t_inv_c = self.t_solve_spline(self.q * self.blocks.H_s.T, trans=True)
        y_b = self.schur.solve(g_b - self.A.T @ a, trans=1)
        return a - self._t_inv_c @ y_b, y_b


class SplineLoads:
    """Recognizes spline loads ``v = B_l^T h`` and gives their h (B_l: sparse (n_s, n_l)).

    On the basis rows of `spline_flexibility.spline_basis` (``B_l = P B_b``, B_b of full row
    rank): ``h_b = (B_b B_b^T)^-1 B_b v`` by Cholesky (formed on first use), h = h_b on those
    rows and 0 elsewhere, since ``B_l^T h = B_b^T h_b``. Without an exact basis (B_l B_l^T
    singular) nothing is recognized.
    """

    def __init__(self, b_l, basis):
        self.b_l, self._rows, self._factor = b_l, basis[0], None
        self._b_b, self._b_l_t = b_l[self._rows], b_l.T.tocsr()  # B_l^T for the span check

    def coefficients(self, v):
        """h with ``B_l^T h = v`` to `SPAN_RTOL`, or None (v not a spline load, or not 1-D)."""
        v = np.asarray(v)
        if v.ndim != 1 or np.iscomplexobj(v) or not self._rows.size:
            return None
        b_b = self._b_b
        if self._factor is None:
            try:
                self._factor = cho_factor((b_b @ b_b.T).toarray())
            except np.linalg.LinAlgError:
                self._factor = False
        if self._factor is False:
            return None
        h = np.zeros(self.b_l.shape[0])
        h[self._rows] = cho_solve(self._factor, b_b @ v)
        return h if np.abs(self._b_l_t @ h - v).max() <= SPAN_RTOL * np.abs(v).max() else None
