"""Our linear static results against a NASTRAN f06's (``mdao-trim static --compare``).

`compare_static` takes our `StaticCase.results` layout and `read_static_f06`'s, and compares
every number both have in the subcases both have, as `f06_compare` does for SOL 144 (its
`Comparison`, `Table`, `Row`). Each difference is relative to a scale of NASTRAN's numbers:

- a displacement or SPC force component: the largest |value| of its kind in that table of the
  subcase (translations T1-T3 or rotations R1-R3; forces or moments), so that round-off on a
  component near zero is not a relative error (the measure of docs/nastran_decks.md);
- a grid point force balance row (matched by grid, element, source): likewise, the largest
  force or moment of the subcase's balance.

- an element stress (the tables of `f06_stresses`, matched by element, grid or ply, fibre
  row): the largest |stress| of its table in the subcase (the angles, fibre distances and
  margins are not compared).

NASTRAN prints SPC forces of the constrained grids only, and the balance of the grids GPFORCE
asks for: only those are compared.
"""

import numpy as np

from mdao_trim.f06_compare import Comparison, Table
from mdao_trim.f06_compare_tables import Missing

_NAMES = ("T1", "T2", "T3", "R1", "R2", "R3")


def _scales(vectors):
    """(largest |translation| or force, largest |rotation| or moment) of 6-vectors."""
    v = np.abs(np.asarray(list(vectors), dtype=float).reshape(-1, 6))
    return (v[:, :3].max(initial=0.0) or 1.0), (v[:, 3:].max(initial=0.0) or 1.0)


def _vectors(table, ours, nastran, missing):
    missing.keys("grids", {g: 0 for g in ours if g in nastran}, nastran)
    scale = _scales(nastran.values())
    for grid in (g for g in nastran if g in ours):
        for k, (o, n) in enumerate(zip(ours[grid], nastran[grid], strict=True)):
            table.add(f"{grid} {_NAMES[k]}", o, n, scale[k // 3])


def _balance(table, ours, nastran, missing):
    o, n = ({(r[0], r[1], r[2]): r[3:] for r in rows} for rows in (ours, nastran))
    grids = {k[0] for k in n}
    missing.keys("rows", {k: 0 for k in o if k[0] in grids}, n)
    scale = _scales(n.values())
    for key in (k for k in n if k in o):
        for i, (a, b) in enumerate(zip(o[key], n[key], strict=True)):
            table.add(f"{key[0]} {key[1]} {key[2]} {_NAMES[i]}", a, b, scale[i // 3])


_NOT_STRESSES = ("fiber_distance", "angle")


def _stresses(ours, nastran, missing):
    """Every table both have: `_stress_table` of each."""
    missing.keys("tables", ours, nastran)
    return [(name, ours[name]["rows"], nastran[name]) for name in nastran if name in ours]


def _keyed(name, rows) -> dict:
    """Our rows of a stress table by the f06 reader's keys: shells (element, grid, fibre
    row), composites (element, ply), beams and solids (element, grid), bars and rods
    (element,)."""
    out, seen = {}, {}
    for row in rows:
        ident = tuple(row["id"])
        if name in ("cquad4_stress", "ctria3_stress"):
            k = seen[ident] = seen.get(ident, -1) + 1
            ident = (*ident, k)
        out[ident] = row
    return out


def _stress_table(table, name, ours, nastran, missing):
    o = _keyed(name, ours)
    missing.keys("rows", {k: 0 for k in o}, nastran)
    columns = {c for row in nastran.values() for c in row} - set(_NOT_STRESSES)
    scale = max((abs(v) for row in nastran.values() for c, v in row.items() if c in columns),
                default=0.0) or 1.0  # fmt: skip
    for key in (k for k in nastran if k in o):
        for column in sorted(columns & set(nastran[key]) & set(o[key])):
            where = " ".join(map(str, key))
            table.add(f"{where} {column}", o[key][column], nastran[key][column], scale)


_COMPARE = {"displacements": _vectors, "spc_forces": _vectors, "grid_point_forces": _balance}


def compare_static(ours, nastran):
    """Compare our static results with an f06's (module docstring); returns a `Comparison`
    (its `format` and `passes` as `f06_compare`'s)."""
    out = Comparison()
    mine, theirs = ours.get("subcases", {}), nastran.get("subcases", {})
    top = Missing("results", out.not_compared)
    top.keys("subcases", mine, theirs)
    top.close()
    for sid in (s for s in theirs if s in mine):
        if "stresses" in theirs[sid]:
            name = f"subcase {sid} stresses"
            missing = Missing(name, out.not_compared)
            both = _stresses(mine[sid].get("stresses", {}), theirs[sid]["stresses"], missing)
            for table_name, o, n in both:
                table, rows = (
                    Table(f"subcase {sid} {table_name}"),
                    Missing(table_name, out.not_compared),
                )
                _stress_table(table, table_name, o, n, rows)
                rows.close()
                out.tables.append(table)
            missing.close()
        for key, function in _COMPARE.items():
            if key not in theirs[sid]:
                continue
            name = f"subcase {sid} {key}"
            ref, our = theirs[sid][key], mine[sid].get(key)
            if our is None:
                out.not_compared.append(f"{name}: NASTRAN only")
                continue
            if key == "grid_point_forces":
                our = our["rows"]
            table, missing = Table(name), Missing(name, out.not_compared)
            function(table, our, ref, missing)
            missing.close()
            out.tables.append(table)
    return out
