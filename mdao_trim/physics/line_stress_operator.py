"""Line-element stresses for sizing constraints: the longitudinal stress of CROD / CONROD
(axial), CBAR (axial plus bending at C, D, E, F of ends A and B; `Structure.bars` included)
and CBEAM (at C, D, E, F of every printed station), as one sparse matrix of the a-set
displacements.

The values are `stress_recovery`'s (the recovery of ``mdao-trim static``, checked against
NASTRAN there), which is linear in the displacements: the matrix is recovered column by
column by probing unit displacements, many at once. Grids are coloured so that no element
has two grids of one colour; a probe moves one component of every grid of one colour, and
each element's stresses then come from its single moved grid. The probes are 6 x the
colours (a stringer chain needs 2 or 3), each one call of the recovery.

At fixed displacements these stresses do not depend on PROD A or PBAR A, I1, I2, J (the
recovery points C..F are the PBAR's own): the sizing moves them through the displacements.
They do depend on PBARL / PBEAML DIMi (the points move with the dimensions) and on the PBAR
fields of a shear-flexible bar (K1, K2 given: its end moments follow EI / (K G A)), which R
does not follow: `LineStresses.check_sizing` refuses those sizings of its elements.
"""

from __future__ import annotations

import numpy as np
import scipy.sparse as sp

from mdao_trim.physics.stress_recovery import table_parts

LINE_CARDS = ("CROD", "CONROD", "CBAR", "CBEAM")
_BAR_POINTS = ("s1", "s2", "s3", "s4")


def _longitudinal(table, headers, values):
    """(n_rows per element, values (n, rows)) of the longitudinal stresses of a table part."""
    h = {name: i for i, name in enumerate(headers)}
    if table in ("crod_stress", "conrod_stress"):
        return values[:, [h["axial"]]]
    if table == "cbar_stress":
        axial = values[:, [h["axial"]]]
        ends = [values[:, [h[f"{p}{end}"] for p in _BAR_POINTS]] for end in "ab"]
        return np.hstack([axial + e for e in ends])
    return values[:, [h[k] for k in ("sxc", "sxd", "sxe", "sxf")]]  # cbeam, per station row


class LineStresses:
    """Longitudinal stresses of the line elements of ``structure`` per a-set displacement.

    Parameters
    ----------
    structure : Structure
    fe : FEModel
        Its ``T_ga`` (basic g-set per a-set displacement).
    cards : sequence of str
        Among `LINE_CARDS`.

    Attributes
    ----------
    rows : ndarray (n_rows, 2)
        (element id, point): CROD 1; CBAR 1..4 = C..F at end A, 5..8 at end B; CBEAM
        4 (station - 1) + 1..4.
    R : scipy.sparse.csr_matrix (n_rows, n_a)
        Stresses [force/length**2] per a-set displacement: ``sigma = R u_a``.
    """

    def __init__(self, structure, fe, cards=LINE_CARDS):
        unknown = sorted(set(cards) - set(LINE_CARDS))
        if unknown:
            raise ValueError(f"line stresses of {unknown}: choose among {LINE_CARDS}")
        n_grid = len(structure.grids)
        elements = _element_grids(structure, cards)
        if not elements:
            raise ValueError(f"the structure has no {', '.join(cards)} elements")
        colour = _colours(elements, n_grid)
        blocks, pattern = [], None
        for c in range(colour.max() + 1):
            moved = colour == c
            for comp in range(6):
                u = np.zeros((n_grid, 6))
                u[moved, comp] = 1.0
                parts = list(table_parts(structure, u, cards))
                ids, values = _rows(parts)
                if pattern is None:
                    pattern = ids
                blocks.append((c, comp, values))
        self.rows = pattern
        self._pids, self._shear_flexible = _properties(structure, cards)
        self.R = _assemble(structure, blocks, colour, cards, len(pattern)) @ fe.T_ga
        self.R = sp.csr_matrix(self.R)

    def stresses(self, u_a) -> np.ndarray:
        """Longitudinal stresses (n_rows,) of a-set displacements ``u_a``."""
        return self.R @ u_a

    def check_sizing(self, variables):
        """Raise ValueError if a sizing variable (`property_fields.Variable`, e.g. of
        `PropertySizing.variables`) moves the stresses of these elements at a given
        deformation: R is the deck's, so their derivatives would miss that term."""
        for v in variables:
            if v.pid not in self._pids:
                continue
            if v.card in ("PBARL", "PBEAML"):
                why = "the recovery points C..F move with the dimensions"
            elif v.card == "PBAR" and v.pid in self._shear_flexible:
                why = "the bar is shear-flexible (K1, K2 given): its end moments follow it"
            else:
                continue
            raise ValueError(
                f"line stresses with {v.name} sized: at a given deformation {why}, and the "
                "line stresses keep the deck's; size it without stress constraints on its "
                "elements (leave their card out of the line stresses) or fix that field"
            )


def _properties(structure, cards):
    """(property ids of the elements of ``cards``, those of them on a shear-flexible PBAR)."""
    pids = {int(p) for b in structure.elements if b.card in cards for p in np.unique(b.pids)}
    if "CBAR" in cards:
        pids |= {b.pid for b in structure.bars}  # blank K1, K2 (plain bars)
    props = structure.properties
    flexible = {p for p in pids if p in props and props[p].card == "PBAR"
                and (props[p]["K1"] or props[p]["K2"])}  # fmt: skip
    return pids, flexible


def _element_grids(structure, cards):
    """Grid positions of each element of ``cards`` in `table_parts` order (and its rows)."""
    index = structure.grid_index
    out = []
    for batch in structure.elements:
        if batch.card in cards:
            for pid in np.unique(batch.pids):
                for grids in batch.grids[batch.pids == pid]:
                    out.append([index[g] for g in grids if g in index])
    if "CBAR" in cards:
        out += [[index[b.ga], index[b.gb]] for b in structure.bars]
    return out


def _colours(elements, n_grid) -> np.ndarray:
    """Greedy colouring of the grids: the grids of one element all differ."""
    neighbours = [set() for _ in range(n_grid)]
    for grids in elements:
        for g in grids:
            neighbours[g].update(h for h in grids if h != g)
    colour = np.full(n_grid, -1)
    for g in range(n_grid):
        if neighbours[g]:
            taken = {colour[h] for h in neighbours[g]}
            colour[g] = next(c for c in range(len(taken) + 1) if c not in taken)
    return colour


def _rows(parts):
    """(row ids (n_rows, 2), longitudinal stresses (n_rows,)) of table parts, in order."""
    ids, values = [], []
    for table, headers, eids, _, v in parts:
        s = _longitudinal(table, headers, np.asarray(v))
        per = s.shape[1]
        if table == "cbeam_stress":  # one row per station: points numbered on
            counts = np.unique(eids, return_counts=True)[1]
            point = np.concatenate([np.arange(k * per) + 1 for k in counts])
        else:
            point = np.tile(np.arange(1, per + 1), len(eids))
        ids.append(np.column_stack([np.repeat(eids, per), point]))
        values.append(s.ravel())
    return np.concatenate(ids), np.concatenate(values)


def _assemble(structure, blocks, colour, cards, n_rows):
    """R on the basic g-set from the probes: a row's value in probe (colour c, component j)
    belongs to the DOF j of its element's grid of colour c."""
    elements = _element_grids(structure, cards)
    per_element = []  # the row indices of each element, in order
    parts_rows = _row_counts(structure, cards)
    start = 0
    for k in parts_rows:
        per_element.append(np.arange(start, start + k))
        start += k
    rows, cols, vals = [], [], []
    for c, comp, values in blocks:
        for grids, r in zip(elements, per_element, strict=True):
            moved = [g for g in grids if colour[g] == c]
            if moved:
                rows.append(r)
                cols.append(np.full(r.size, 6 * moved[0] + comp))
                vals.append(values[r])
    rows, cols, vals = (np.concatenate(x) for x in (rows, cols, vals))
    keep = vals != 0.0
    shape = (n_rows, 6 * len(structure.grids))
    return sp.csr_matrix((vals[keep], (rows[keep], cols[keep])), shape=shape)


def _row_counts(structure, cards):
    """Rows of each element, in `_element_grids` order (from a zero-displacement pass)."""
    u = np.zeros((len(structure.grids), 6))
    counts = []
    for table, headers, eids, _, v in table_parts(structure, u, cards):
        per = _longitudinal(table, headers, np.asarray(v)).shape[1]
        counts += list(np.unique(eids, return_counts=True)[1] * per)
    return counts
