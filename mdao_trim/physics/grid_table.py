"""The g-set DOF numbering: grid ids, positions and displacement systems in g-set order.

g-set DOF ``6 * grid index + component - 1`` (components 1-6, T1..R3), grids in the order of
`GridTable`; the constraints (`constraints`, `rbe3`), the set reduction (`sets`) and the
static solution (`static_solution`) number their rows with it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from mdao_trim.model.grid_records import parse_components

_NAMES = ("T1", "T2", "T3", "R1", "R2", "R3")


@dataclass(frozen=True, eq=False)
class GridTable:
    """Grid ids and positions (basic, length) in g-set order: the DOF numbering used here.

    ``axes`` (n, 3, 3), optional: rows, each grid's displacement system (CD) axes in basic;
    the g-set components are in those systems (None: all basic).
    """

    ids: np.ndarray
    xyz: np.ndarray
    axes: np.ndarray | None = None

    def __post_init__(self):
        ids = np.asarray(self.ids, dtype=int).reshape(-1)
        order = np.argsort(ids, kind="stable")
        dup = ids[order][1:][np.diff(ids[order]) == 0]
        if dup.size:
            raise ValueError(f"GRID ids {sorted(set(dup.tolist()))} are defined more than once")
        object.__setattr__(self, "ids", ids)
        object.__setattr__(self, "xyz", np.asarray(self.xyz, dtype=float).reshape(ids.size, 3))
        object.__setattr__(self, "_order", order)

    @classmethod
    def from_structure(cls, structure) -> GridTable:
        """The grids of a `mdao_trim.model.structure.Structure`, in its order."""
        grids = structure.grids
        axes = None
        if any(g.axes is not None for g in grids):
            axes = np.array([np.eye(3) if g.axes is None else g.axes for g in grids])
        return cls([g.id for g in grids], [g.xyz for g in grids], axes)

    def rotation(self, index) -> np.ndarray:
        """(k, 6, 6) ``u_cd = R u_basic`` of the grids at positions ``index``."""
        index = np.asarray(index, dtype=int).reshape(-1)
        r = np.zeros((index.size, 6, 6))
        r[:, :3, :3] = r[:, 3:, 3:] = np.eye(3) if self.axes is None else self.axes[index]
        return r

    @property
    def n_dof(self) -> int:
        return 6 * self.ids.size

    def index(self, grids, what: str) -> np.ndarray:
        """Positions of grid ids; ValueError naming ``what`` for ids that do not exist."""
        grids = np.asarray(grids, dtype=int).reshape(-1)
        known = self.ids[self._order]
        at = np.searchsorted(known, grids)
        found = at < known.size
        found[found] = known[at[found]] == grids[found]
        if not found.all():
            raise ValueError(
                f"{what} references grid(s) {sorted(set(grids[~found].tolist()))} that do not "
                "exist; add the GRID cards or fix the grid ids"
            )
        return self._order[at]

    def dofs(self, grids, comps, what: str) -> np.ndarray:
        """g-set DOF of components ``comps`` (1-6) of each grid, grid-major."""
        return (6 * self.index(grids, what)[:, None] + np.asarray(comps, dtype=int) - 1).ravel()

    def pairs(self, dofs) -> np.ndarray:
        """(grid id, component 1-6) of g-set DOF, shape (n, 2)."""
        dofs = np.asarray(dofs, dtype=int).reshape(-1)
        return np.column_stack([self.ids[dofs // 6], dofs % 6 + 1])

    def labels(self, dofs) -> list[str]:
        """``"grid 89 T1"`` of each g-set DOF."""
        return [f"grid {g} {_NAMES[c - 1]}" for g, c in self.pairs(dofs).tolist()]


def components(value, what: str) -> np.ndarray:
    """Components 1-6 of a NASTRAN field ("1246", 1246, (1, 2, 4, 6)), sorted; blank: none."""
    if value is None or (isinstance(value, str) and not value.strip()):
        return np.zeros(0, dtype=int)
    if not isinstance(value, str | int | np.integer) and len(value) == 0:
        return np.zeros(0, dtype=int)
    return np.array(parse_components(value, what), dtype=int)
