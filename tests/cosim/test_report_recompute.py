"""report.json against figures recomputed here from the Parquet record with plain loops.

Independent of ``cosim/report.py``: rows as Python dicts, pairs by double loops,
sums by hand. The run is long enough (40 s of ``four_way``) for vehicles to meet
at the junction, so the filter and the tracking errors have something to show.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET

import pytest

from cosim.cli.main import main
from cosim.report.recorder import read_table

RUN_S = "40"
EXIT_OK, EXIT_FAILED = 0, 1
DIST_TOL_M = 1e-9
RMS_TOL_M = 1e-9
FRACTION_TOL = 1e-12
TIME_TOL_S = 1e-9


@pytest.fixture(scope="module")
def run(tmp_path_factory):
    out = tmp_path_factory.mktemp("recompute") / "four_way"
    code = main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet"])
    assert code in (EXIT_OK, EXIT_FAILED)
    assert main(["report", str(out), "--quiet", "--no-html"]) == EXIT_OK
    report = json.loads((out / "report.json").read_text())
    config = json.loads((out / "config.json").read_text())
    return out, report, config, read_table(out, "vehicles").to_pylist()


def test_min_distance_and_violation_steps(run) -> None:
    _, report, config, rows = run
    d_min = config["cbf"]["d_min"]
    by_step: dict[int, list[dict]] = {}
    for row in rows:
        by_step.setdefault(row["step"], []).append(row)
    best, below = math.inf, 0
    for step_rows in by_step.values():
        step_min = math.inf
        for i, a in enumerate(step_rows):
            for b in step_rows[i + 1 :]:
                if a["automated"] or b["automated"]:
                    step_min = min(step_min, math.hypot(a["x"] - b["x"], a["y"] - b["y"]))
        best = min(best, step_min)
        below += step_min < d_min
    assert report["min_distance_m"] == pytest.approx(best, abs=DIST_TOL_M)
    assert report["spacing_violations"] == below
    dt = config["run"]["dt_sumo"]
    assert report["time_below_d_min_s"] == pytest.approx(below * dt, abs=TIME_TOL_S)


def test_tracking_rms_of_the_most_controlled_vehicle(run) -> None:
    _, report, _, rows = run
    counts: dict[str, int] = {}
    for row in rows:
        if row["controlled"]:
            counts[row["id"]] = counts.get(row["id"], 0) + 1
    vid = max(sorted(counts), key=lambda v: counts[v])
    for column, name in (("err_pos", "position"), ("err_lat", "lateral")):
        total, n, peak = 0.0, 0, 0.0
        for row in rows:
            e = row[column]
            if row["id"] == vid and row["controlled"] and e is not None and math.isfinite(e):
                total += e * e
                n += 1
                peak = max(peak, abs(e))
        assert n > 0
        got = report["tracking"]["per_vehicle"][vid][name]
        assert got["samples"] == n
        assert got["rms"] == pytest.approx(math.sqrt(total / n), abs=RMS_TOL_M)
        assert got["peak"] == pytest.approx(peak, abs=RMS_TOL_M)


def test_tracking_without_the_filter_acting(run) -> None:
    """The tracker's own error: steps without filter activity, vehicles it never touched."""
    _, report, _, rows = run
    ctrl = [r for r in rows if r["controlled"]]
    acted = {r["id"] for r in ctrl if r["cbf_active"] > 0 or r["cbf_hold"] > 0}
    for key, keep in (
        ("filter_inactive", lambda r: r["cbf_active"] == 0 and r["cbf_hold"] == 0),
        ("never_filtered", lambda r: r["id"] not in acted),
    ):
        errors = [r["err_pos"] for r in ctrl if keep(r) and math.isfinite(r["err_pos"])]
        got = report["tracking"][key]
        got = got["errors"] if key == "never_filtered" else got
        assert got["position"]["samples"] == len(errors) > 0
        rms = math.sqrt(sum(e * e for e in errors) / len(errors))
        assert got["position"]["rms"] == pytest.approx(rms, abs=RMS_TOL_M)
    assert report["tracking"]["never_filtered"]["vehicles"] == len({r["id"] for r in ctrl} - acted)


def test_filter_active_fraction(run) -> None:
    _, report, config, rows = run
    substeps = round(config["run"]["dt_sumo"] / config["run"]["dt_ctrl"])
    active = tracked = hold = infeasible = 0
    for row in rows:
        if row["controlled"] and row["plan_revision"] >= 0:
            tracked += 1
            active += row["cbf_active"]
            hold += row["cbf_hold"]
            infeasible += row["cbf_infeasible"]
    assert tracked > 0
    assert report["cbf_active_fraction"] == pytest.approx(
        active / (tracked * substeps), abs=FRACTION_TOL
    )
    assert report["cbf"]["vehicle_substeps"] == tracked * substeps
    assert report["cbf"]["hold"] == hold
    assert report["cbf_infeasible"] == infeasible


def test_sumo_collisions_with_automated_vehicles(run) -> None:
    out, report, _, rows = run
    automated = {row["id"] for row in rows if row["automated"]}
    root = ET.parse(out / "collisions.xml").getroot()
    ours = [
        c
        for c in root.iter("collision")
        if c.get("collider") in automated or c.get("victim") in automated
    ]
    assert len(report["collisions"]["sumo"]) == len(ours)
    overlaps = sum(1 for _ in report["collisions"]["footprint"])
    assert report["collisions"]["count"] == len(ours) + overlaps
