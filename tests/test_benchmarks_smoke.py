"""Smoke tests of the benchmarks at their smallest size: they run and print; no timing asserts."""

import importlib.util
import json
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))

import aircraft_scale  # noqa: E402
import compare_oas  # noqa: E402
import scaling  # noqa: E402
import sol144_goland  # noqa: E402
from _wings import rectangular_wing, write_wing_deck  # noqa: E402

from mdao_trim.sol144 import Sol144Case  # noqa: E402


def test_wing_deck_matches_the_aero_builder(tmp_path):
    case = Sol144Case.from_deck(write_wing_deck(tmp_path, 100))
    model = rectangular_wing(100)
    np.testing.assert_allclose(case.lattice.model.collocation, model.collocation, atol=1e-12)
    assert case.trim_case.free_names == ["ANGLEA"]
    assert len(case.fe.bar_ids) == 10
    assert case.aeroelastic.divergence_pressure() > case.q


def test_compare_ours_and_floor_at_the_smallest_size(tmp_path, capsys):
    out = tmp_path / "rows.json"
    argv = ["--max-boxes", "100", "--oas-max-boxes", "0", "--repeats", "1", "--json", str(out)]
    compare_oas.main(argv)
    (row,) = json.loads(out.read_text())["rows"]
    assert row["boxes"] == 100 and row["oas_totals_s"] is None
    timed = ("ours_aero_s", "ours_read_s", "ours_aeroelastic_s", "floor_lu_s")
    assert all(row[k] > 0 for k in timed)
    assert "el+tot/LU" in capsys.readouterr().out


def test_compare_openaerostruct_at_the_smallest_size():
    reason = "OpenAeroStruct is the optional 'bench' extra: pip install -e '.[bench]' to run it"
    pytest.importorskip("openaerostruct", reason=reason)
    times = compare_oas.measure_oas(100, repeats=1, direct=False)
    assert times["oas_aeroelastic_s"] > 0 and times["oas_totals_s"] > 0


def test_sol144_goland_steps(capsys):
    sol144_goland.main(["--repeats", "1"])
    out = capsys.readouterr().out
    assert "740 boxes" in out and "target total < 5 x LU" in out
    assert all(f"  {step:<12}" in out for step in sol144_goland.STEPS)


def test_scaling_at_the_smallest_sizes(monkeypatch, capsys):
    monkeypatch.setattr(scaling, "K_SHAPE", (20, 5))
    by_boxes, by_flaps = scaling.main(["--max-boxes", "250", "--max-flaps", "10", "--repeats", "1"])
    assert [row[0] for row in by_boxes] == [240] and [row[0] for row in by_flaps] == [5, 10]
    assert "one flap adds" in capsys.readouterr().out


@pytest.mark.parametrize("defaults", [False, True])
def test_aircraft_scale_at_the_smallest_size(tmp_path, capsys, monkeypatch, defaults):
    monkeypatch.delenv(
        "OPENMDAO_USE_MPI", raising=False
    )  # the tests' own; the child sets it as the CLI does
    out = tmp_path / "rows.json"
    argv = ["--cases", "wingbox", "--max-dof", "2000", "--json", str(out)]
    aircraft_scale.main(argv + (["--openmdao-defaults"] if defaults else []))
    printed = capsys.readouterr().out
    assert ("OPENMDAO_USE_MPI=0" in printed) != defaults and "tot/fl" in printed
    (row,) = json.loads(out.read_text())["rows"]
    if not defaults:  # the child's OpenMDAO imported no MPI
        assert row["mpi4py_imported"] is False
    elif importlib.util.find_spec("mpi4py"):  # OpenMDAO's own default imports it
        assert row["mpi4py_imported"] is True
    assert row["case"] == "wingbox-2k" and row["boxes"] == 2000
    assert row["n_flaps"] == 20 and row["n_sizing"] == 100
    timed = ("read_s", "factor_s", "aero_s", "totals_s", "floor_s", "eval_s")
    assert all(row[k] > 0 for k in timed) and row["peak_mb"] > row["rss_before_read_mb"]
    # the K_ll factor's solves: derivatives, trim, 23 adjoints, flexibility blocks
    assert row["solve_calls"] > 23 and row["solve_columns"] > row["solve_calls"]
    assert 0.0 < row["solve_s"] < row["total_s"] and row["import_s"] > 0.0
    assert "the K_ll factor and its" not in printed  # only at >= 30,000 requested DOF


def test_scaling_fits_an_aircraft_power_law(tmp_path):
    sizes = [(1e4, 2e3), (3e4, 2e3), (1e5, 2e3), (3e4, 8e2)]
    rows = [{"case": f"c{i}", "dof": n, "boxes": b, "dof_requested": n,
             "total_s": 2.0 * (n / 1e5) ** 1.5 * (b / 2e3) ** 0.5, "totals_s": None}
            for i, (n, b) in enumerate(sizes)]  # fmt: skip
    path = tmp_path / "rows.json"
    path.write_text(json.dumps({"rows": rows}))
    fits = scaling.fit_aircraft(path)
    np.testing.assert_allclose(fits["total_s"], (2.0, 1.5, 0.5), rtol=1e-10)
    assert "totals_s" not in fits


def test_repeated_runs_give_medians_and_the_worst_peak():
    """`_aircraft_table.median_row`: times are medians, the ratio the median of each run's
    own total / floor (with the runs' range), the peak the largest; a failed run is left out."""
    from _aircraft_table import median_row

    runs = [
        {"case": "c", "total_s": t, "floor_s": f, "ratio": t / f, "peak_mb": p, "boxes": 8}
        for t, f, p in ((3.0, 1.0, 400.0), (4.0, 1.0, 420.0), (6.0, 3.0, 410.0))
    ] + [{"case": "c", "note": "child failed"}]
    row = median_row(runs)
    assert row["total_s"] == 4.0 and row["floor_s"] == 1.0 and row["boxes"] == 8
    assert isinstance(row["boxes"], int)
    assert row["ratio"] == 3.0 and row["ratio_range"] == [2.0, 4.0]  # 3, 4, 2
    assert row["peak_mb"] == 420.0 and row["repeats"] == 3
    assert median_row([{"case": "c", "note": "child failed"}])["note"] == "child failed"
