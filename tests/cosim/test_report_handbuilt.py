"""``cosim report`` on a hand-built run folder whose every figure is known by hand.

The real runs of ``test_report_recompute.py`` have little to count (40 s of four_way:
no filter activity, no hold, no infeasible substep, no pair below 5 m), so a report
that counted those wrong would still agree with them. Here a run folder is written the
way ``cosim run`` writes one (``config.json`` = the resolved four_way scenario,
``manifest.json``, the Parquet record by :class:`cosim.report.recorder.Recorder`) with
six SUMO steps (dt = 0.1 s, 10 control substeps) of four vehicles:

* A, B automated and controlled (heading 0, 4.8 x 1.8 m); H, H2 SUMO-driven, heading
  90 deg;

====  ===========  ============  ==========  ==========  =============================
step  A            B             H           H2          below 5 m / overlap
====  ===========  ============  ==========  ==========  =============================
0     (0, 0)       (20, 0)       (0, 10)     (0, 30)     -
1     (0, 0)       (4, 0)        (0, 10)     (0, 30)     A-B 4.0 m, overlap (nose/tail)
2     (0, 0)       (4.9, 0)      (0, 10)     (0, 30)     A-B 4.9 m, 0.1 m apart
3     (0, 0)       (30, 0)       (3, 3)      (3, 4)      A-H 4.243 m, overlap (corner);
                                                         A-H2 exactly 5.0 m (not below);
                                                         H-H2 overlap, both SUMO-driven
4     (0, 0)       (30, 0)       (0, 20)     (0, 30)     -
5     (0, 0)       (0, 4.5)      (0, 20)     (0, 30)     A-B 4.5 m side by side
====  ===========  ============  ==========  ==========  =============================

so: minimum 4.0 m (step 1, A-B); 4 steps below d_min = 5 m (1, 2, 3, 5; 0.4 s), 3 of
them automated pairs and 1 with a SUMO-driven vehicle; 3 episodes (A-B steps 1-2, A-H
step 3 with onset "crossing", A-B step 5); 2 footprint overlaps (A-B at step 1, A-H at
step 3; the H-H2 overlap involves no automated vehicle); the run fails.

Filter columns (B's step 0 row has plan_revision -1, "no published step", and carries
large values that must not be counted): see ``FILTER`` below and the sums in the tests.

Broken variants tried (each failed here, then reverted):

* ``cosim/report/spacing.py``: the overlap check given heading 0 for every vehicle
  (``np.zeros(b - a)`` for ``cols["psi"][a:b]``): 1 overlap listed instead of 2
  (``test_footprint_overlaps_and_the_verdict``);
* the same file, overlaps checked only for pairs of two automated vehicles: A-H missed;
* ``cosim/report/metrics.py``: the filter figures over every controlled row instead of
  the rows with ``plan_revision >= 0``: ``assert 120 == 110`` (vehicle-substeps).
"""

from __future__ import annotations

import json
import math

import pytest

from cosim.cli.main import main
from cosim.report.recorder import VEHICLE_SCHEMA, Recorder
from cosim.report.run_folder import manifest, write_json
from cosim.scenario.loader import load_scenario

EXIT_OK = 0
DT_S = 0.1  # four_way's dt_sumo
SUBSTEPS = 10  # four_way's dt_sumo / dt_ctrl
D_MIN_M = 5.0
T0_S = 10.0  # time of step 0
DIST_TOL_M = 1e-12
FRACTION_TOL = 1e-12
TIME_TOL_S = 1e-9
RMS_TOL_M = 1e-12
HALF_PI = math.pi / 2

# (x, y) per step of A, B, H, H2 (the table of the module docstring)
POSITIONS = {
    "A": [(0, 0)] * 6,
    "B": [(20, 0), (4, 0), (4.9, 0), (30, 0), (30, 0), (0, 4.5)],
    "H": [(0, 10), (0, 10), (0, 10), (3, 3), (0, 20), (0, 20)],
    "H2": [(0, 30), (0, 30), (0, 30), (3, 4), (0, 30), (0, 30)],
}
HEADING = {"A": 0.0, "B": 0.0, "H": HALF_PI, "H2": HALF_PI}
AUTOMATED = {"A": True, "B": True, "H": False, "H2": False}

# Per-step filter columns of the controlled vehicles A and B, steps 0..5.
FILTER = {
    "A": {
        "plan_revision": [0, 0, 0, 1, 1, 1],
        "cbf_active": [0, 10, 4, 7, 0, 0],
        "cbf_hold": [0, 0, 0, 0, 10, 10],
        "cbf_infeasible": [0, 2, 0, 0, 0, 0],
        "cbf_invalid": [0, 0, 0, 1, 0, 0],
        "cbf_intervention": [0.0, 0.8, 0.3, 0.5, 0.0, 0.0],
        "cbf_slack": [0.0, 0.1, 0.0, 0.0, 0.0, 0.0],
        "err_pos": [0.1, 0.2, 0.3, 0.4, 0.5, 0.6],
    },
    "B": {  # step 0: not yet published (plan_revision -1); its values must not count
        "plan_revision": [-1, 0, 0, 0, 0, 0],
        "cbf_active": [3, 10, 2, 0, 0, 5],
        "cbf_hold": [5, 0, 0, 0, 0, 0],
        "cbf_infeasible": [9, 3, 1, 0, 0, 0],
        "cbf_invalid": [4, 0, 0, 0, 0, 0],
        "cbf_intervention": [99.0, 1.5, 0.2, 0.0, 0.0, 0.7],
        "cbf_slack": [7.0, 0.0, 0.25, 0.0, 0.0, 0.0],
        "err_pos": [math.nan, 0.05, 0.1, 0.2, 0.3, 0.4],
    },
}

# Expected figures, by hand from the tables above.
MIN_DISTANCE_M = 4.0  # step 1, A-B
VIOLATION_STEPS = 4  # steps 1, 2, 3, 5
AUTOMATED_PAIR_STEPS = 3  # 1, 2, 5
WITH_SUMO_DRIVEN_STEPS = 1  # 3
TIME_BELOW_S = VIOLATION_STEPS * DT_S
OVERLAPS = [(1, ["A", "B"]), (3, ["A", "H"])]
PUBLISHED_ROWS = 6 + 5  # A's six rows, B's five with plan_revision >= 0
VEHICLE_SUBSTEPS = PUBLISHED_ROWS * SUBSTEPS  # 110
ACTIVE_SUBSTEPS = (10 + 4 + 7) + (10 + 2 + 5)  # 38 (B's 3 at step 0 excluded)
ROWS_WITH_ACTIVE = 3 + 3  # A steps 1-3, B steps 1, 2, 5
HOLD_SUBSTEPS = 20  # A steps 4, 5 (B's 5 at step 0 excluded)
INFEASIBLE_SUBSTEPS = 2 + 3 + 1  # 6 (B's 9 excluded)
INVALID_SUBSTEPS = 1  # (B's 4 excluded)
INTERVENTION_MAX = 1.5  # B step 1 (B's 99 at step 0 excluded)
SLACK_MAX = 0.25  # B step 2 (B's 7 excluded)
# Tracking (every controlled row, published or not): rows with no active row and no
# hold: A step 0 (0.1), B steps 3, 4 (0.2, 0.3); B's step 0 was active (3 substeps).
FILTER_INACTIVE_RMS_M = math.sqrt((0.1**2 + 0.2**2 + 0.3**2) / 3)
A_POSITION_RMS_M = math.sqrt(sum(e * e for e in (0.1, 0.2, 0.3, 0.4, 0.5, 0.6)) / 6)
B_POSITION_RMS_M = math.sqrt(sum(e * e for e in (0.05, 0.1, 0.2, 0.3, 0.4)) / 5)  # NaN skipped


def _row(vid: str, k: int) -> dict:
    x, y = POSITIONS[vid][k]
    row = {name: None for name in VEHICLE_SCHEMA.names}
    row.update(
        step=k,
        t=T0_S + k * DT_S,
        id=vid,
        automated=AUTOMATED[vid],
        controlled=AUTOMATED[vid],
        fleet="fleet-0" if AUTOMATED[vid] else "",
        movement="W2C_0>C2E_0",
        s=float(k),
        x=float(x),
        y=float(y),
        psi=HEADING[vid],
        vx=5.0,
        vy=0.0,
        omega=0.0,
        a=0.0,
        delta=0.0,
        jerk=0.0,
        steer_rate=0.0,
        length=4.8,
        width=1.8,
        plan_revision=-1,
        ref_x=float(x),
        ref_y=float(y),
        err_pos=math.nan,
        err_lat=math.nan,
        err_lon=math.nan,
        cbf_active=0,
        cbf_hold=0,
        cbf_infeasible=0,
        cbf_invalid=0,
        cbf_intervention=0.0,
        cbf_slack=0.0,
        cbf_barrier=math.nan,
        cbf_distance=math.nan,
        nr_us=1.0,
        qp_us=2.0,
    )
    if vid in FILTER:
        row.update({name: values[k] for name, values in FILTER[vid].items()})
        row["err_lat"] = row["err_lon"] = row["err_pos"]
    return row


@pytest.fixture(scope="module")
def report(tmp_path_factory) -> dict:
    out = tmp_path_factory.mktemp("handbuilt") / "run"
    out.mkdir()
    scenario = load_scenario("four_way")
    assert (scenario.run.dt_sumo, scenario.run.substeps, scenario.cbf.d_min) == (
        DT_S,
        SUBSTEPS,
        D_MIN_M,
    )
    write_json(out / "config.json", scenario.resolved())
    recorder = Recorder(out)
    for k in range(6):
        rows = [_row(vid, k) for vid in ("A", "B", "H", "H2")]
        recorder.vehicles({name: [r[name] for r in rows] for name in VEHICLE_SCHEMA.names})
        recorder.step(
            {
                "step": k,
                "t": T0_S + k * DT_S,
                "wall_ms": 20.0,
                "sumo_ms": 5.0,
                "wait_ms": 10.0,
                "vehicles": 4,
                "controlled": 2,
                "min_distance": math.nan,  # the report recomputes it from the vehicles
                "min_pair": "",
                "overlaps": 0,  # ditto: the step table's counts are not what is checked
            }
        )
    counts = recorder.close()
    man = manifest(scenario, "handbuilt", None)
    man.update(complete=True, record_rows=counts, wall_s=0.12)
    write_json(out / "manifest.json", man)
    assert main(["report", str(out), "--quiet", "--no-html"]) == EXIT_OK
    return json.loads((out / "report.json").read_text())


def test_minimum_distance_and_steps_below_d_min(report) -> None:
    assert report["d_min_m"] == D_MIN_M
    assert report["min_distance_m"] == pytest.approx(MIN_DISTANCE_M, abs=DIST_TOL_M)
    where = report["min_distance_where"]
    assert (where["step"], sorted(where["vehicles"])) == (1, ["A", "B"])
    assert report["spacing_violations"] == VIOLATION_STEPS
    assert report["spacing_violations_by_pair"] == {
        "automated_pairs": AUTOMATED_PAIR_STEPS,
        "with_sumo_driven": WITH_SUMO_DRIVEN_STEPS,
    }
    assert report["time_below_d_min_s"] == pytest.approx(TIME_BELOW_S, abs=TIME_TOL_S)


def test_spacing_episodes(report) -> None:
    episodes = report["spacing_episodes"]
    assert episodes["count"] == 3
    got = [
        (e["start_step"], sorted(e["vehicles"]), e["duration_steps"], e["onset"])
        for e in episodes["listed"]
    ]
    assert got == [
        (1, ["A", "B"], 2, None),
        (3, ["A", "H"], 1, "crossing"),
        (5, ["A", "B"], 1, None),
    ]
    mins = [e["min_distance_m"] for e in episodes["listed"]]
    assert mins == pytest.approx([4.0, math.hypot(3, 3), 4.5], abs=DIST_TOL_M)
    by_onset = episodes["sumo_driven_steps_by_onset"]
    assert by_onset["crossing"] == 1 and sum(by_onset.values()) == 1


def test_footprint_overlaps_and_the_verdict(report) -> None:
    """Two overlaps with an automated vehicle (the H-H2 overlap does not count, A-B 0.1 m
    apart at step 2 does not); no SUMO collision file, so the count is the overlaps."""
    got = [(o["step"], sorted(o["vehicles"])) for o in report["collisions"]["footprint"]]
    assert got == OVERLAPS
    assert report["collisions"]["sumo"] == []
    assert report["collisions"]["count"] == len(OVERLAPS)
    assert report["pass"] is False
    assert f"{len(OVERLAPS)} footprint overlap(s)" in report["reasons"]
    assert report["any_pair"]["pass"] is False
    assert any(
        r.startswith(f"{VIOLATION_STEPS} step(s) with a pair closer")
        for r in report["any_pair"]["reasons"]
    )


def test_without_lanes_the_relation_rule_is_the_any_pair_rule(report) -> None:
    """The folder has no lanes.json: every pair is unclassified, judged by the centre
    distance, and the automated vehicle is responsible for each of the 3 episodes (the
    any-pair rule, said in the note). Fails if a record without lanes passes under the
    relation rule, or its episodes are attributed to the SUMO-driven vehicle."""
    rel = report["relation"]
    assert report["rule"] == "relation" and rel["lanes"] is False
    assert "lanes.json" in rel["note"] and "any-pair" in rel["note"]
    assert rel["episodes"]["by_relation"]["unclassified"] == rel["episodes"]["count"] == 3
    assert rel["episodes"]["by_responsibility"] == {"automated": 3, "sumo_driven": 0}
    assert rel["pass"] is False and report["reasons"] == rel["reasons"]


def test_filter_activity_holds_and_infeasible_substeps(report) -> None:
    cbf = report["cbf"]
    assert cbf["substeps_per_step"] == SUBSTEPS
    assert cbf["vehicle_substeps"] == VEHICLE_SUBSTEPS
    assert cbf["active_fraction"] == pytest.approx(
        ACTIVE_SUBSTEPS / VEHICLE_SUBSTEPS, abs=FRACTION_TOL
    )
    assert report["cbf_active_fraction"] == cbf["active_fraction"]
    assert cbf["steps_with_active_row"] == ROWS_WITH_ACTIVE
    assert cbf["steps_with_active_row_fraction"] == pytest.approx(
        ROWS_WITH_ACTIVE / PUBLISHED_ROWS, abs=FRACTION_TOL
    )
    assert cbf["hold"] == HOLD_SUBSTEPS
    assert cbf["hold_fraction"] == pytest.approx(HOLD_SUBSTEPS / VEHICLE_SUBSTEPS, abs=FRACTION_TOL)
    assert cbf["infeasible"] == report["cbf_infeasible"] == INFEASIBLE_SUBSTEPS
    assert cbf["invalid_input"] == INVALID_SUBSTEPS
    assert cbf["fallbacks"] == INFEASIBLE_SUBSTEPS + INVALID_SUBSTEPS
    assert cbf["intervention_max"] == pytest.approx(INTERVENTION_MAX)
    assert cbf["slack_max"] == pytest.approx(SLACK_MAX)


def test_tracking_with_and_without_the_filter(report) -> None:
    tracking = report["tracking"]
    a, b = (tracking["per_vehicle"][v]["position"] for v in ("A", "B"))
    assert (a["samples"], b["samples"]) == (6, 5)
    assert a["rms"] == pytest.approx(A_POSITION_RMS_M, abs=RMS_TOL_M)
    assert b["rms"] == pytest.approx(B_POSITION_RMS_M, abs=RMS_TOL_M)
    assert (a["peak"], b["peak"]) == (pytest.approx(0.6), pytest.approx(0.4))
    inactive = tracking["filter_inactive"]["position"]
    assert inactive["samples"] == 3
    assert inactive["rms"] == pytest.approx(FILTER_INACTIVE_RMS_M, abs=RMS_TOL_M)
    assert tracking["never_filtered"]["vehicles"] == 0
    assert set(tracking["per_vehicle"]) == {"A", "B"}  # only controlled vehicles


def test_vehicle_counts(report) -> None:
    assert report["vehicles"]["automated"] == 2
    assert report["vehicles"]["sumo_driven"] == 2
    assert report["steps"] == 6
    assert report["simulated_s"] == pytest.approx(6 * DT_S, abs=TIME_TOL_S)
