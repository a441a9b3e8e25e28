"""The rows of `aircraft_scale` as text: the medians of repeated runs, the table, and the
issue's targets against them (issue 15)."""

import numpy as np

COLUMNS = ("read_s", "assemble_s", "factor_s", "aero_s", "derivatives_s", "trim_s", "totals_s",
           "total_s", "floor_s")  # fmt: skip


def median_row(runs) -> dict:
    """One row of ``runs`` of a case (cold children): the median of each number, the ratio's
    the median of each run's own total / floor (both from the same process), with its range
    ``ratio_range`` and ``total_range``, and the largest peak; a failed run's note if every
    run failed."""
    good = [r for r in runs if "total_s" in r]
    if not good:
        return runs[0]
    row = dict(good[0])
    for key, value in good[0].items():
        if isinstance(value, (int, float)) and not isinstance(value, bool):
            median = float(np.median([r[key] for r in good]))
            row[key] = round(median) if isinstance(value, int) else median  # DOF, boxes
    row["ratio"] = float(np.median([r["total_s"] / r["floor_s"] for r in good]))
    row["peak_mb"] = max(r["peak_mb"] for r in good)  # memory: the worst run
    row["ratio_range"] = [min(r["ratio"] for r in good), max(r["ratio"] for r in good)]
    row["total_range"] = [min(r["total_s"] for r in good), max(r["total_s"] for r in good)]
    row["repeats"] = len(good)
    return row


def table(rows) -> str:
    """The rows as a text table: seconds by stage, ratio to the floor, memory against bound."""
    head = ["case", "dof", "boxes", *(c.removesuffix("_s") for c in COLUMNS), "tot/fl", "solves",
            "K/fl", "peak", "bound", "evals"]  # fmt: skip
    width = max(len(r["case"]) for r in rows) if rows else 4
    lines = [f"{head[0]:>{width}} " + " ".join(f"{h:>9}" for h in head[1:])]
    for r in rows:
        if "total_s" not in r:
            lines.append(f"{r['case']:>{width}} {r['note']}")
            continue
        cells = [r["case"], f"{r['dof']:,}", f"{r['boxes']:,}"]
        cells += ["-" if r[c] is None else f"{r[c]:.3g}" for c in COLUMNS]
        cells += [f"{r['ratio']:.2f}", *_solves(r), f"{r['peak_mb']:.0f}", f"{r['bound_mb']:.0f}",
                  f"{r['totals_evals']:.2f}" if "totals_evals" in r else "-"]  # fmt: skip
        lines.append(f"{cells[0]:>{width}} " + " ".join(f"{c:>9}" for c in cells[1:]))
    notes = [f"  {r['case']}: {r['note']}" for r in rows if "total_s" in r and "note" in r]
    return "\n".join(lines + notes)


def _solves(r) -> list[str]:
    """Seconds in K_ll solves during the stages, and (factor + those) / floor; "-" for a
    dense stick (no sparse factor)."""
    if r.get("solve_s") is None:
        return ["-", "-"]
    return [f"{r['solve_s']:.3g}", f"{(r['factor_s'] + r['solve_s']) / r['floor_s']:.2f}"]


def solve_share(r) -> str:
    """What the K_ll factor and its solves alone take of total / floor, in words."""
    k = (r["factor_s"] + r["solve_s"]) / r["floor_s"]
    return (f"  {r['case']}: the K_ll factor and its {r['solve_calls']} solves "
            f"({r['solve_columns']} right-hand sides, {r['solve_s']:.3g} s) are {k:.2f} x floor "
            f"of the {r['ratio']:.2f}, the rest {r['ratio'] - k:.2f}")  # fmt: skip


def targets(rows, boxes) -> list[str]:
    """The issue's targets on the generated cases of >= 30,000 requested DOF, with numbers
    (the end-to-end time on the 100,000-DOF case of ``boxes`` boxes)."""
    big = [r for r in rows if r.get("dof_requested", 0) >= 30_000 and "total_s" in r]
    out = []
    for r in big:
        ok = r["ratio"] <= 3 and r["peak_mb"] <= r["bound_mb"]
        spread = ""
        if r.get("repeats", 1) > 1:
            low, high = r["ratio_range"]
            spread = f" (runs {low:.2f} - {high:.2f})"
        out.append(f"  {r['case']}: total / floor {r['ratio']:.2f}{spread} (<= 3), peak "
                   f"{r['peak_mb']:.0f} MB (<= {r['bound_mb']:.0f}): "
                   f"{'met' if ok else 'NOT met'}")  # fmt: skip
        if r.get("solve_s") is not None:
            out.append(solve_share(r))
        if r["dof_requested"] == 100_000 and r["boxes"] == boxes:
            out.append(f"  {r['case']}: end to end {r['total_s']:.1f} s (< 120): "
                       f"{'met' if r['total_s'] < 120 else 'NOT met'}")  # fmt: skip
    evals = [(r["totals_evals"], r["case"]) for r in big if "totals_evals" in r]
    if evals:
        worst, case = max(evals)
        out.append(f"  totals <= 2 model evaluations: worst {worst:.2f} ({case}): "
                   f"{'met' if worst <= 2 else 'NOT met'}")  # fmt: skip
    return out
