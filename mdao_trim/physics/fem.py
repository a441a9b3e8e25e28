"""Sparse assembly of K and M and the NASTRAN set reduction g -> n -> f -> a = l + r.

g-set: 6 DOF per grid in the order of ``Structure.grids``, index 6 * grid_index + comp - 1,
basic coordinates. RBE2 dependent DOF (m-set) are eliminated by the rigid-link transform
u_m = G_mn u_n; SPC1 DOF are removed (zero displacement); DOF left with no stiffness are
removed as NASTRAN's AUTOSPC does; what remains is the a-set (no OMIT/ASET), split into the
SUPORT set r and the rest l. K and M are reduced as T^T K T with ``u_g = T_ga u_a``, formed
dense (the a-set is solved dense downstream) and stored sparse.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property
from types import SimpleNamespace

import numpy as np
import scipy.sparse as sp

from mdao_trim.model.structure import Structure
from mdao_trim.physics import mechanism
from mdao_trim.physics.autospc import SparseFactorization
from mdao_trim.physics.gset_matrices import bar_arrays, gather, stick_mass, stick_stiffness
from mdao_trim.physics.rigid_links import rbe2_transform

AUTOSPC_EPS = 1e-12
"""A DOF whose stiffness diagonal is below this times the largest diagonal of its kind
(translation or rotation) has no stiffness and is removed by AUTOSPC."""


@dataclass
class FEModel:
    """Assembled and reduced finite-element model.

    Attributes
    ----------
    grid_ids : ndarray (n_grid,)
        Grid ids in g-set order.
    K_gg, M_gg : scipy.sparse.csr_matrix (n_g, n_g)
        Stiffness (force/length, force, force*length) and mass (WTMASS applied) on the g-set.
    T_ga : scipy.sparse.csr_matrix (n_g, n_a)
        ``u_g = T_ga u_a``; a spline G_kg on g-set DOF reduces to ``G_kg @ T_ga`` and g-set
        forces to ``T_ga.T @ F_g``.
    a_dofs : ndarray (n_a, 2)
        (grid id, component 1-6) of each a-set DOF; ``a_to_g`` is its g-set index.
    r, l : ndarray of int
        Indices of the SUPORT (r-set) and the remaining (l-set) DOF within the a-set.
    autospc : ndarray (n, 2)
        (grid id, component) removed by AUTOSPC.
    K_aa, M_aa : scipy.sparse.csc_matrix (n_a, n_a)
        Reduced stiffness and mass.
    bar_ids : ndarray (n_bar,)
        Bar ids, the row order of ``sizing``.
    sizing : ndarray (n_bar, 4)
        EA, EI1, EI2, GJ of each bar (see ``mdao_trim.physics.beam.SIZING``).
    unit : ndarray (n_bar, 4, 12, 12)
        Unit element stiffness matrices (g-set basic, at the grids) of each bar.
    edofs : ndarray (n_bar, 12)
        g-set DOF of each bar.
    bar_pids : ndarray (n_bar,)
        Property id of each bar (-1 if unknown), for messages.
    bar_mass : ndarray (n_bar,)
        Mass per length of each bar, RHO A + NSM (input mass units).
    T_cd : scipy.sparse.csr_matrix or None
        ``u_basic = T_cd u_cd`` on the g-set when grids have CD systems (the a-set is in
        them, `fem_general`); None when every grid is in basic.
    sparse : bool
        Factor K_ll sparse (`fem_general`'s models) rather than dense (the stick's, whose
        singularity messages name its bars).
    condensation : condensation.Condensation or None
        The o-set condensation (OMIT / ASET) to make again at a sized stiffness; None
        without an o-set.
    """

    grid_ids: np.ndarray
    K_gg: sp.csr_matrix
    M_gg: sp.csr_matrix
    T_ga: sp.csr_matrix
    a_dofs: np.ndarray
    a_to_g: np.ndarray
    r: np.ndarray
    l: np.ndarray
    autospc: np.ndarray
    K_aa: sp.csc_matrix
    M_aa: sp.csc_matrix
    bar_ids: np.ndarray
    sizing: np.ndarray
    unit: np.ndarray
    edofs: np.ndarray
    bar_pids: np.ndarray
    bar_mass: np.ndarray
    T_cd: sp.csr_matrix | None = None
    sparse: bool = False
    condensation: object | None = None

    def a_set_components(self, u_g: np.ndarray) -> np.ndarray:
        """The a-set components (CD systems) of g-set displacements in basic, (n_g, ...)."""
        u = u_g if self.T_cd is None else self.T_cd.T @ u_g
        return u[self.a_to_g]

    @cached_property
    def _t_ga_dense(self) -> np.ndarray:
        return self.T_ga.toarray()

    @cached_property
    def k_ll(self):
        """Checked factorization of the nominal K_ll (`factor_ll`)."""
        return self.factor_ll(self.K_aa)

    def factor_ll(self, k_aa):
        """Checked factorization of the K_ll of ``k_aa`` (dense, or sparse if ``sparse``),
        with ``solve``; IllConditionedError naming a mechanism."""
        if self.sparse:
            return SparseFactorization(
                sp.csc_matrix(k_aa)[self.l][:, self.l],
                "K_ll",
                lambda: mechanism.dof_labels(self.a_dofs[self.l]),
                hint=mechanism.stiffness_hint(self),
            )
        k = k_aa if isinstance(k_aa, np.ndarray) else k_aa.toarray()
        return mechanism.factor(self, k[np.ix_(self.l, self.l)], "K_ll", self.l)

    def stiffness_aa(self, sizing: np.ndarray, dense: bool = False):
        """a-set stiffness for new sizing variables (n_bar, 4); the sets stay as built.

        K is linear in the sizing, so ``stiffness_aa(w)`` is also the directional derivative
        sum_ek w_ek dK_aa/ds_ek for any weights w. Sparse (csc), or an ndarray if ``dense``.
        """
        n_g = self.K_gg.shape[0]
        blocks = np.einsum("ek,ekij->eij", sizing, self.unit).ravel()
        # summed dense, as T_ga is: a sparse assembly of a stick costs more than its product
        k_gg = _scatter_sum(self._block_index, blocks, n_g * n_g).reshape(n_g, n_g)
        t_ag = self._t_ag  # T_ga^T K T_ga as two sparse-dense products (k_gg is symmetric)
        k_aa = t_ag @ (t_ag @ k_gg).T
        return k_aa if dense else sp.csc_matrix(k_aa)

    @cached_property
    def _t_ag(self) -> sp.csr_matrix:
        return self.T_ga.T.tocsr()

    @cached_property
    def _block_index(self) -> np.ndarray:
        """Flat g-set index (row * n_g + column) of every entry of the bars' 12 x 12 blocks."""
        n_g = self.K_gg.shape[0]
        return (self.edofs[:, :, None] * n_g + self.edofs[:, None, :]).ravel()

    def sizing_jacobian(self, u_a: np.ndarray, dense: bool = False):
        """d(K_aa u_a)/d sizing, (n_a, 4 n_bar); column 4 * bar_index + k.

        Column (e, k) is ``T_ga^T K_unit[e, k] T_ga u_a``: exact, since K is linear in sizing.
        Sparse (csr), or an ndarray if ``dense``.
        """
        u_e = (self.T_ga @ u_a)[self.edofs]
        f = np.einsum("ekij,ej->eki", self.unit, u_e)
        n_bar = len(self.bar_ids)
        rows = np.repeat(self.edofs[:, None, :], 4, axis=1)
        cols = np.broadcast_to(np.arange(4 * n_bar).reshape(n_bar, 4, 1), rows.shape)
        shape = (self.K_gg.shape[0], 4 * n_bar)
        if dense:
            g = np.zeros(shape, dtype=f.dtype)
            np.add.at(g, (rows.ravel(), cols.ravel()), f.ravel())
            return self._t_ga_dense.T @ g
        g = sp.csr_matrix((f.ravel(), (rows.ravel(), cols.ravel())), shape=shape)
        return (self.T_ga.T @ g).tocsr()

    def sizing_jacobian_pattern(self) -> tuple[np.ndarray, np.ndarray]:
        """Fixed (rows, cols) of d(K_aa u_a)/d sizing, whatever u_a (for declare_partials).

        Rows of column (e, k) are the a-set DOF that the grids of bar e depend on, ascending.
        """
        t = self.T_ga.tocsr()
        n_a = t.shape[1]
        # the stored entries of T_ga in the rows of each bar's g-set DOF
        counts = np.diff(t.indptr)[self.edofs].ravel()
        first = np.repeat(t.indptr[self.edofs].ravel() - np.cumsum(counts) + counts, counts)
        bars = np.repeat(np.arange(self.edofs.size) // 12, counts)
        pairs = np.unique(bars * n_a + t.indices[first + np.arange(counts.sum())])
        cols = 4 * np.tile(pairs // n_a, 4) + np.repeat(np.arange(4), pairs.size)
        rows = np.tile(pairs % n_a, 4)
        order = np.lexsort((rows, cols))
        return rows[order], cols[order]

    def sizing_jacobian_values(self, u_a: np.ndarray, pattern) -> np.ndarray:
        """Values of `sizing_jacobian` at ``pattern = sizing_jacobian_pattern()``."""
        return np.asarray(self.sizing_jacobian(u_a)[pattern[0], pattern[1]]).ravel()

    def sizing_vjp(self, psi_a: np.ndarray, u_a: np.ndarray) -> np.ndarray:
        """Adjoint product psi^T d(K_aa u_a)/d sizing, shape (n_bar, 4)."""
        u_e = (self.T_ga @ u_a)[self.edofs]
        p_e = (self.T_ga @ psi_a)[self.edofs]
        return np.einsum("ei,ekij,ej->ek", p_e, self.unit, u_e)


def _scatter_sum(index, values, size) -> np.ndarray:
    """``out[index] += values`` over repeated indices, (size,); complex values too (a complex
    step through the sizing)."""
    if np.iscomplexobj(values):
        return _scatter_sum(index, values.real, size) + 1j * _scatter_sum(index, values.imag, size)
    return np.bincount(index, values, minlength=size)


def assemble(structure: Structure, check_singular: bool = True) -> FEModel:
    """Assemble K, M on the g-set and reduce them to the a-set.

    Parameters
    ----------
    structure : Structure
        The model; its grid order defines the g-set.
    check_singular : bool
        Raise if K_ll is singular (a static or trim solution needs it nonsingular), naming
        the mechanism (`mdao_trim.physics.mechanism`); False for free-free models.

    Raises
    ------
    ValueError
        SPC or SUPORT on an RBE2 dependent DOF, SUPORT on a constrained or AUTOSPC'd DOF,
        or a singular l-set stiffness (a mechanism, or rigid-body modes the SUPORT DOF do
        not remove).
    """
    s = structure
    _refuse_beyond_sticks(s)
    xyz = gather(s.grids, "xyz", 3)
    unit, edofs, sizing, m_bars, pids, mass = bar_arrays(s, xyz)
    bar_ids = np.array([b.id for b in s.bars], dtype=int)
    k_gg = stick_stiffness(unit, edofs, sizing, s.n_dof)
    m_gg = stick_mass(s, m_bars, edofs)
    t_gn, n_set = rbe2_transform(s, xyz)
    spc = [s.dof(g, c) for c1 in s.spc1 for g in c1.grids for c in c1.components]
    spc = np.unique(np.array(spc, dtype=int))
    bad = spc[~np.isin(spc, n_set)]
    if bad.size:
        raise ValueError(
            f"SPC1 constrains RBE2 dependent DOF {dof_pairs(s, bad)}; constrain "
            "the independent grid instead"
        )
    free = ~np.isin(n_set, spc)
    f_set, t_gf = n_set[free], t_gn[:, free]
    kt = k_gg @ t_gf
    diag = np.einsum("gf,gf->f", t_gf, kt)  # of K_ff = T_gf^T K_gg T_gf
    rot = f_set % 6 >= 3
    ref = np.where(rot, diag[rot].max(initial=0.0), diag[~rot].max(initial=0.0))
    dead = diag <= AUTOSPC_EPS * ref
    keep = np.flatnonzero(~dead)
    a_to_g = f_set[keep]
    a_pos = np.full(s.n_dof, -1)
    a_pos[a_to_g] = np.arange(a_to_g.size)
    sup = np.array([s.dof(p.grid, c) for p in s.suport for c in p.components], dtype=int)
    r = a_pos[sup]
    if np.any(r < 0):
        bars = SimpleNamespace(bar_ids=bar_ids, bar_pids=pids, sizing=sizing, edofs=edofs)
        raise mechanism.suport_error(dof_pairs(s, sup[r < 0]), sup[r < 0], spc, n_set, bars)
    t_ga = sp.csr_matrix(t_gf[:, keep])
    k_aa = t_ga.T @ kt[:, keep]
    l = np.delete(np.arange(a_to_g.size), r)
    fem = FEModel(
        grid_ids=np.array([g.id for g in s.grids]),
        K_gg=k_gg,
        M_gg=m_gg,
        T_ga=t_ga,
        a_dofs=dof_pairs(s, a_to_g, as_array=True),
        a_to_g=a_to_g,
        r=r,
        l=l,
        autospc=dof_pairs(s, f_set[dead], as_array=True),
        K_aa=sp.csc_matrix(k_aa),
        M_aa=sp.csc_matrix(t_ga.T @ (m_gg @ t_gf[:, keep])),
        bar_ids=bar_ids,
        sizing=sizing,
        unit=unit,
        edofs=edofs,
        bar_pids=pids,
        bar_mass=mass,
    )
    if check_singular and len(l):
        fem.k_ll  # noqa: B018  (factored and checked now, reused by the rigid-body modes)
    return fem


def is_stick(s: Structure) -> bool:
    """Whether `assemble` takes the structure: CBAR/PBAR sticks, CONM2, CMASS2 and RBE2 on
    grids with CD = 0 (the sizable stick); `fem_general.assemble_structure` takes any."""
    cards = ("conm1", "rbar", "rbe1", "rbe3", "rrod", "mpc", "omit", "aset", "k2gg", "m2gg")
    cards += ("genel",)
    return not (
        s.elements or any(getattr(s, k) for k in cards) or any(g.axes is not None for g in s.grids)
    )


def _refuse_beyond_sticks(s: Structure):
    if not is_stick(s):
        raise ValueError(
            "fem.assemble takes CBAR/PBAR sticks, CONM2, CMASS2 and RBE2 on grids with CD = 0; "
            "assemble this structure with mdao_trim.physics.fem_general.assemble_structure"
        )


def dof_pairs(s: Structure, g_dofs, as_array: bool = False):
    """(grid id, component) pairs of g-set indices."""
    ids = np.array([g.id for g in s.grids], dtype=int)
    g_dofs = np.asarray(g_dofs, dtype=int)
    pairs = np.column_stack([ids[g_dofs // 6], g_dofs % 6 + 1]).reshape(-1, 2)
    return pairs if as_array else [tuple(p) for p in pairs.tolist()]
