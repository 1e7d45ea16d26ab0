"""report.json against figures recomputed here from the Parquet record with plain loops.

Independent of ``cosim/report/``: rows as Python dicts, pairs by double loops,
sums by hand, footprint overlaps by polygon clipping (``footprint_testlib.py``).

Two runs: 40 s of ``four_way`` (vehicles meet at the junction, but the filter is
never active, nothing is held and no substep is infeasible, so those recomputations
compare zero with zero) and, marked slow, 90 s of ``four_way_dense`` (measured
2026-12-20, seed 42: filter active in 0.85 % of vehicle-substeps, 171 held and 61
infeasible substeps; about 3 min wall on 2 shared cores), where the test asserts that
there is activity before comparing it. Figures a real run never shows (pairs below
5 m, footprint overlaps) are checked on a hand-built record in
``test_report_handbuilt.py``.

Broken variant tried: ``cosim/report/metrics.py`` summing ``cbf_hold`` twice
(``int(hold.sum()) * 2``) passes the 40 s four_way run (0 = 0) and fails the dense run.
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET

import pytest
from footprint_testlib import footprints_overlap

from cosim.cli.main import main
from cosim.report.recorder import read_table

# (scenario, simulated seconds, whether the filter must have been active)
# four_way_dense's own turns and followers (planner.lateral_accel_max 5.5, headway_time 1.0
# ...) gave no infeasible substep in 90-150 s (2026-12-21), so a wrong infeasible count could
# agree by accident: the dense run takes the defaults' slower turns and followers, which give
# some beside active and held substeps; with the backup crossing barrier (the default
# since bval18) the same 90 s had 373 active substeps and no held or infeasible one
# (2026-12-21), so the run keeps h1
SLOW_TURNS = (
    "--set", "planner.lateral_accel_max=2.5", "--set", "planner.yaw_rate_max=0",
    "--set", "planner.exit_accel=1.5", "--set", "planner.headway_time=1.5",
    "--set", "planner.follower_areas=true", "--set", "cbf.crossing_barrier=h1",
)  # fmt: skip
RUNS = [
    pytest.param(("four_way", "40", False, ()), id="four_way_40s"),
    pytest.param(
        ("four_way_dense", "90", True, SLOW_TURNS), id="four_way_dense_90s", marks=pytest.mark.slow
    ),
]
EXIT_OK, EXIT_FAILED = 0, 1
DIST_TOL_M = 1e-9
RMS_TOL_M = 1e-9
FRACTION_TOL = 1e-12
TIME_TOL_S = 1e-9


@pytest.fixture(scope="module", params=RUNS)
def run(request, tmp_path_factory):
    scenario, run_s, active_expected, settings = request.param
    out = tmp_path_factory.mktemp("recompute") / scenario
    code = main(["run", scenario, "--until", run_s, "--out", str(out), "--quiet", *settings])
    assert code in (EXIT_OK, EXIT_FAILED)
    assert main(["report", str(out), "--quiet", "--no-html"]) == EXIT_OK
    report = json.loads((out / "report.json").read_text())
    config = json.loads((out / "config.json").read_text())
    return out, report, config, read_table(out, "vehicles").to_pylist(), active_expected


def test_min_distance_and_violation_steps(run) -> None:
    _, report, config, rows, _ = run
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
    _, report, _, rows, _ = run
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
    _, report, _, rows, _ = run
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
    _, report, config, rows, active_expected = run
    substeps = round(config["run"]["dt_sumo"] / config["run"]["dt_ctrl"])
    active = tracked = hold = infeasible = 0
    for row in rows:
        if row["controlled"] and row["plan_revision"] >= 0:
            tracked += 1
            active += row["cbf_active"]
            hold += row["cbf_hold"]
            infeasible += row["cbf_infeasible"]
    assert tracked > 0
    if active_expected:  # something to count: a wrong count cannot agree by accident
        assert active > 0 and hold > 0 and infeasible > 0, (active, hold, infeasible)
    assert report["cbf_active_fraction"] == pytest.approx(
        active / (tracked * substeps), abs=FRACTION_TOL
    )
    assert report["cbf"]["vehicle_substeps"] == tracked * substeps
    assert report["cbf"]["hold"] == hold
    assert report["cbf_infeasible"] == infeasible


def test_sumo_collisions_with_automated_vehicles(run) -> None:
    out, report, _, rows, _ = run
    automated = {row["id"] for row in rows if row["automated"]}
    root = ET.parse(out / "collisions.xml").getroot()
    ours = [
        c
        for c in root.iter("collision")
        if c.get("collider") in automated or c.get("victim") in automated
    ]
    assert len(report["collisions"]["sumo"]) == len(ours)
    overlaps = _footprint_overlaps(rows)
    got = sorted(
        (o["step"], tuple(sorted(o["vehicles"]))) for o in report["collisions"]["footprint"]
    )
    assert got == overlaps
    assert report["collisions"]["count"] == len(ours) + len(overlaps)


def _footprint_overlaps(rows) -> list[tuple[int, tuple[str, str]]]:
    """(step, pair) of every footprint overlap with an automated vehicle, by clipping.

    Only pairs closer than the sum of the half-diagonals are clipped (farther apart the
    rectangles cannot meet)."""
    by_step: dict[int, list[dict]] = {}
    for row in rows:
        by_step.setdefault(row["step"], []).append(row)
    found = []
    for step, step_rows in by_step.items():
        for i, a in enumerate(step_rows):
            for b in step_rows[i + 1 :]:
                if not (a["automated"] or b["automated"]):
                    continue
                reach = 0.5 * (
                    math.hypot(a["length"], a["width"]) + math.hypot(b["length"], b["width"])
                )
                if math.hypot(a["x"] - b["x"], a["y"] - b["y"]) >= reach:
                    continue
                pose_a = (a["x"], a["y"], a["psi"], a["length"], a["width"])
                pose_b = (b["x"], b["y"], b["psi"], b["length"], b["width"])
                if footprints_overlap(pose_a, pose_b):
                    found.append((step, tuple(sorted((a["id"], b["id"])))))
    return sorted(found)
