"""The report's handovers: between junction planners and between fleets, kept apart.

A hand-built record (the recorder's own tables): two vehicles handed between junctions,
one of them with its reference moved by a known jump at the handover, and fleet
handovers by region and by a fault; and a vehicle re-planned from where it is two steps
after a smooth handover, whose step back is the window's figure, not the handover's. The
slow corridor3 run's test checks the figures of a real run (tests/cosim/test_district_run.py).
"""

from __future__ import annotations

import numpy as np
import pytest

from cosim.report.handovers import fleet_reason, handover_figures
from cosim.report.recorder import VEHICLE_NUMBERS, VEHICLE_STRINGS, Recorder, read_table

DT = 0.1  # s
V = 10.0  # m/s: the references move V DT a step
JUMP_M = 0.8  # m: the made-up jump of one vehicle's reference at its handover
REPLAN_BACK_M = 2.4  # m: a held vehicle's reference stepping back to it (heavy grid: 2-2.9 m)
SMOOTH_TOL_M = 1e-9  # m: the second difference of a reference moving at constant speed
COL = {name: j for j, name in enumerate(VEHICLE_NUMBERS)}


def _record(
    tmp_path, jump_step: int, revisions: dict[int, int] | None = None, back_step: int = 100
) -> Recorder:
    """Vehicles a and b at V; b's reference JUMP_M ahead from row ``jump_step + 1`` on and
    REPLAN_BACK_M back from row ``back_step + 1`` on; ``revisions``: b's plan revision from
    each row given on (0 before)."""
    rec = Recorder(tmp_path)
    revision = 0
    ids = ["a", "b"]
    for k in range(20):
        numbers = np.zeros((2, len(VEHICLE_NUMBERS)))
        numbers[:, COL["step"]] = k
        numbers[:, COL["t"]] = k * DT
        numbers[:, COL["controlled"]] = 1
        revision = (revisions or {}).get(k, revision)
        numbers[1, COL["plan_revision"]] = revision
        for i in range(2):
            x = V * DT * k
            if i == 1 and k >= jump_step + 1:  # b's new plan starts JUMP_M ahead
                x += JUMP_M
            if i == 1 and k >= back_step + 1:  # b re-planned from where it is, behind
                x -= REPLAN_BACK_M
            numbers[i, COL["ref_x"]] = x
            numbers[i, COL["ref_y"]] = 10.0 * i
        strings = {name: ["" for _ in ids] for name in VEHICLE_STRINGS}
        strings["id"] = ids
        rec.vehicle_rows(numbers, strings)
    return rec


def test_junction_and_fleet_handovers_are_counted_apart_with_the_reference_jump(tmp_path):
    rec = _record(tmp_path, jump_step=10)
    rec.event(5, 0.5, "a", "junction", "J0 -> J1 (m1)")
    rec.event(5, 0.5, "a", "plan_handoff", "J0 -> J1 reference gap 2e-09 m speed gap 0 m/s")
    rec.event(10, 1.0, "b", "junction", "J1 -> J2 (m2)")
    # a planner process names the plan left "-": the pair is the junction event's
    rec.event(10, 1.0, "b", "plan_handoff", "- -> J2 reference gap 0.8 m speed gap 0.5 m/s")
    rec.event(5, 0.5, "a", "handover", "fleet-1 -> fleet-2 (region J1)")
    rec.event(12, 1.2, "b", "handover", "fleet-2 -> fleet-1 (fleet-2 gone)")
    rec.event(13, 1.3, "b", "handover", "fleet-1 -> fleet-2 (fleet-1 missed step 13)")
    rec.close()
    h = handover_figures(read_table(tmp_path, "events"), tmp_path)
    j, f = h["junctions"], h["fleets"]
    assert j["count"] == 2 and j["plan_handoffs"] == 2
    assert set(j["pairs"]) == {"J0 -> J1", "J1 -> J2"}  # not "- -> J2"
    assert j["pairs"]["J0 -> J1"]["max_reference_jump_m"] < SMOOTH_TOL_M
    assert j["pairs"]["J1 -> J2"]["max_reference_jump_m"] == pytest.approx(JUMP_M, abs=1e-9)
    assert j["max_reference_jump_m"] == pytest.approx(JUMP_M, abs=1e-9)
    assert j["worst_jump"] == {"vehicle": "b", "step": 10, "pair": "J1 -> J2"}
    assert j["max_reference_gap_m"] == pytest.approx(0.8)
    assert j["pairs"]["J0 -> J1"]["max_reference_gap_m"] == pytest.approx(2e-9)
    assert j["max_speed_gap_m_s"] == pytest.approx(0.5)
    assert f["count"] == 3
    assert f["by_reason"] == {"fleet gone": 1, "missed deadline": 1, "region": 1}
    assert f["pairs"] == {"fleet-1 -> fleet-2": 2, "fleet-2 -> fleet-1": 1}


def test_a_handover_at_the_end_of_the_record_has_no_jump_rather_than_a_wrong_one(tmp_path):
    rec = _record(tmp_path, jump_step=100)  # no jump in the rows
    rec.event(19, 1.9, "a", "junction", "J0 -> J1 (m1)")  # rows 17..19 only: one difference
    rec.event(30, 3.0, "b", "junction", "J1 -> J2 (m2)")  # past the record: no rows
    rec.close()
    j = handover_figures(read_table(tmp_path, "events"), tmp_path)["junctions"]
    # a's new plan would first show in row 20: its own jump has no rows, the window's is smooth
    assert j["pairs"]["J0 -> J1"]["max_reference_jump_m"] is None
    assert j["max_window_jump_m"] < SMOOTH_TOL_M
    assert j["pairs"]["J1 -> J2"]["max_reference_jump_m"] is None
    assert j["jumps_not_separated"] == 0
    assert j["count"] == 2


def test_a_replan_near_a_smooth_handover_is_the_windows_jump_not_the_handovers(tmp_path):
    """The heavy grid's 2.9 m "jump at the J22 -> J12 handover" (docs/measured.md, 294116b):
    the handover was continuous (plan_handoff gap 1.3e-13 m); two steps later the new
    planner re-planned the vehicle, which the safety filter held 2.4 m behind its
    reference, from where it was (planner.replan_deviation), and that step back fell in
    the report's window k-2 .. k+3. Here b is handed over at step 10 (its new plan's
    revision 2 from row 11), smoothly, and re-planned 2.4 m back at step 12 (revision 3
    from row 13): the handover's own jump is smooth, the window holds the re-plan."""
    rec = _record(tmp_path, jump_step=100, revisions={0: 1, 11: 2, 13: 3}, back_step=12)
    rec.event(10, 1.0, "b", "junction", "J1 -> J2 (m2)")
    rec.event(10, 1.0, "b", "plan_handoff", "J1 -> J2 reference gap 1e-13 m speed gap 0 m/s")
    rec.close()
    j = handover_figures(read_table(tmp_path, "events"), tmp_path)["junctions"]
    assert j["max_reference_jump_m"] < SMOOTH_TOL_M
    assert j["pairs"]["J1 -> J2"]["max_reference_jump_m"] < SMOOTH_TOL_M
    assert j["max_window_jump_m"] == pytest.approx(REPLAN_BACK_M, abs=1e-9)
    assert j["worst_window_jump"] == {"vehicle": "b", "step": 10, "pair": "J1 -> J2"}
    assert j["window_replans"] == 1
    assert j["jumps_not_separated"] == 0


def test_a_handover_between_two_replans_is_not_separated_rather_than_misread(tmp_path):
    """Changes of plan on both sides of the handover's own (rows k-1 -> k and k+1 -> k+2):
    no second difference over the handover's rows comes from one plan, so no figure."""
    rec = _record(tmp_path, jump_step=100, revisions={10: 1, 11: 2, 12: 3}, back_step=11)
    rec.event(10, 1.0, "b", "junction", "J1 -> J2 (m2)")
    rec.close()
    j = handover_figures(read_table(tmp_path, "events"), tmp_path)["junctions"]
    assert j["max_reference_jump_m"] is None
    assert j["jumps_not_separated"] == 1
    assert j["window_replans"] == 1
    assert j["max_window_jump_m"] == pytest.approx(REPLAN_BACK_M, abs=1e-9)


@pytest.mark.parametrize(
    ("reason", "kind"),
    [
        ("region J11", "region"),
        ("fleet-3 gone", "fleet gone"),
        ("fleet-1 missed step 40", "missed deadline"),
        ("no valid state from fleet-2 at step 7", "invalid state"),
        ("something new", "other"),
    ],
)
def test_fleet_handover_reasons_are_sorted_into_kinds(reason, kind):
    assert fleet_reason(reason) == kind
