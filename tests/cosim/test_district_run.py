"""corridor3 as a user runs it: three junctions, three planners, vehicles handed from one
junction's planner to the next with a continuous reference (slow: a real run)."""

from __future__ import annotations

import numpy as np
import pytest

from cosim.report.recorder import read_table
from tests.cosim.scenario_run import run_scenario

pytestmark = pytest.mark.slow

V_MAX = 13.89  # m/s, planner.v_max of the scenario
DT = 0.1  # s
# the reference moves at most v_max dt per step, plus the exit ramp's speed-up of a
# step; a plan entered at a different position would jump by metres
STEP_TOL_M = 0.05  # m
GAP_TOL_M = 1e-6  # m, reference gap at a handover (the plans' own record)
# m: the recorded reference's second difference around a handover, a dt^2 of smooth motion
# (at most 0.03 m on the heavy grid: docs/measured.md); a plan entered elsewhere, metres
JUMP_TOL_M = 0.1


def test_corridor3_hands_vehicles_between_junction_planners_without_a_jump(tmp_path):
    out = tmp_path / "c3"
    proc, report = run_scenario(out, "corridor3", "80")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert report["pass"], report["reasons"]
    junctions = report["junctions"]
    assert set(junctions) == {"J0", "J1", "J2"}
    handovers = sum(j["handovers_in"] for j in junctions.values())
    assert handovers >= 5, junctions  # 80 s of corridor3 hands over about ten
    assert sum(j["plan_handoffs"] for j in junctions.values()) == handovers
    for j in junctions.values():
        if j["plan_handoffs"]:
            assert j["max_reference_gap_m"] < GAP_TOL_M
    kinds = report["handovers"]  # the report's two kinds, apart
    assert kinds["junctions"]["count"] == handovers
    assert kinds["junctions"]["plan_handoffs"] == handovers
    assert sum(p["count"] for p in kinds["junctions"]["pairs"].values()) == handovers
    assert set(kinds["junctions"]["pairs"]) <= {"J0 -> J1", "J1 -> J2", "J1 -> J0", "J2 -> J1"}
    assert kinds["junctions"]["max_reference_gap_m"] < GAP_TOL_M
    assert kinds["junctions"]["max_reference_jump_m"] < JUMP_TOL_M
    assert kinds["fleets"]["count"] == 0  # embedded: one fleet, no fleet handovers
    events = read_table(out, "events")
    handed = {
        (v, s)
        for v, s, k in zip(
            events["vehicle"].to_pylist(),
            events["step"].to_pylist(),
            events["kind"].to_pylist(),
            strict=True,
        )
        if k == "junction"
    }
    vehicles = read_table(out, "vehicles", ["id", "step", "controlled", "ref_x", "ref_y"])
    ids = np.array(vehicles["id"].to_pylist())
    steps = vehicles["step"].to_numpy()
    ctrl = vehicles["controlled"].to_numpy(zero_copy_only=False)
    ref = np.column_stack([vehicles["ref_x"].to_numpy(), vehicles["ref_y"].to_numpy()])
    checked = 0
    for vid, step in sorted(handed):
        # the reference the fleet followed in the steps around the handover (ref of row k
        # is the one of step k-1's answer)
        rows = np.flatnonzero((ids == vid) & ctrl & (steps >= step - 3) & (steps <= step + 4))
        pts = ref[rows]
        pts = pts[np.all(np.isfinite(pts), axis=1)]
        assert len(pts) >= 5, (vid, step)
        jumps = np.hypot(*np.diff(pts, axis=0).T)
        assert jumps.max() <= V_MAX * DT + STEP_TOL_M, (vid, step, jumps)
        checked += 1
    assert checked == handovers
