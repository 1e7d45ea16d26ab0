"""SUMO-driven vehicles in the schedule: queues, the network's right of way, circular waits.

Each case is a situation from the four_way_mixed 600 s run in which an automated
vehicle waited for a SUMO-driven one that was itself waiting for it (docs/planner.md,
"SUMO-driven vehicles").
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from planner.scheduler import CrossingPlanner, VehicleState
from tests.planner.conftest import NET

NO_WAIT_S = 1.0  # s: an automated vehicle nobody blocks arrives within this of its earliest
TIME_TOL_S = 1e-6


def _planner(shared_planner) -> CrossingPlanner:
    planner = CrossingPlanner.__new__(CrossingPlanner)
    planner.__dict__.update(shared_planner.__dict__)
    planner._plans = {}
    planner._next_order = 0
    return planner


def _response_bits(net) -> dict[int, str]:
    root = ET.parse(net).getroot()
    junction = next(j for j in root.iter("junction") if j.get("id") == "C")
    return {int(r.get("index")): r.get("response") for r in junction.iter("request")}


def test_right_of_way_is_the_networks_request_response(geometry):
    """yields holds (a, b) exactly when bit b of link a's ``response`` is set.

    Link indices as SUMO numbers them: the junction's incoming lanes in ``incLanes``
    order, each lane's connections in file order.
    """
    root = ET.parse(NET).getroot()
    junction = next(j for j in root.iter("junction") if j.get("id") == "C")
    by_lane: dict[str, list[str]] = {}
    for conn in root.iter("connection"):
        if conn.get("via") and not conn.get("from").startswith(":"):
            lane = f"{conn.get('from')}_{conn.get('fromLane')}"
            by_lane.setdefault(lane, []).append(f"{lane}>{conn.get('to')}_{conn.get('toLane')}")
    order = [m for lane in junction.get("incLanes").split() for m in by_lane.get(lane, [])]
    index = {movement: i for i, movement in enumerate(order)}
    assert set(index) == {m.id for m in geometry.movements}
    response = _response_bits(NET)
    expected = {
        (a, b)
        for a, ia in index.items()
        for b, ib in index.items()
        if response[ia][-(ib + 1)] == "1"
    }
    assert geometry.yields == expected
    # the N-S road is the major one: E-W through traffic yields to it, not the reverse
    assert ("E2C_0>C2W_0", "N2C_0>C2S_0") in geometry.yields
    assert ("N2C_0>C2S_0", "E2C_0>C2W_0") not in geometry.yields
    assert not any(a == "N2C_0>C2S_0" for a, _ in geometry.yields)


def test_a_human_queued_behind_does_not_hold_its_leader(shared_planner):
    """W_E_1.2 (automated, stopped first in line) and W_N_1.2 (SUMO-driven, behind it)."""
    planner = _planner(shared_planner)
    leader = VehicleState("a", "W2C_1>C2E_1", 222.0, 0.0)
    follower = VehicleState("h", "W2C_1>C2N_1", 214.0, 0.0)
    (plan,) = planner.update(0.0, [leader], [follower]).plans
    assert plan.delay <= NO_WAIT_S


def test_a_queued_human_is_expected_after_its_automated_leader(shared_planner):
    """Regression (four_way_mixed, seed 42, 600 s, 2026-12-14: gridlock from t = 150 s,
    14 of 82 automated vehicles through, RTF 0.5): a SUMO-driven vehicle stopped in a
    queue 100 m out held every conflicting movement with "full acceleration from now"
    windows that moved on with time, while its own automated leader waited for those
    movements."""
    planner = _planner(shared_planner)
    leader = VehicleState("a", "W2C_1>C2E_1", 150.0, 0.0)
    follower = VehicleState("h", "W2C_1>C2N_1", 140.0, 0.0)
    (plan,) = planner.update(0.0, [leader], [follower]).plans
    smooth = {"a": planner.route(leader.movement_id).to_smooth(leader.s)}
    (slot,) = planner._human_slots(0.0, [follower], smooth)
    release = plan.arrival_time + planner.params.vehicle_length / plan.crossing_speed
    assert slot.arrival[0] >= release - TIME_TOL_S
    assert min(window[0] for window in slot.occupancies.values()) >= release - TIME_TOL_S
    # without the leader the same human could be there at full acceleration from now
    (alone,) = _planner(shared_planner)._human_slots(0.0, [follower], {})
    assert alone.arrival[0] < release - 0.5


def test_a_human_waiting_at_its_stop_line_keeps_its_window(shared_planner):
    """Whatever the right of way, a stopped human's window holds the crossing movement.

    Not relaxed for a human that must yield (tried: four_way_mixed seeds 42, 1, 2 gave 5,
    1335 and 0 collision steps, the last a gridlock, against 0, 0, 0 without;
    docs/planner.md).
    """
    planner = _planner(shared_planner)
    human = VehicleState("h", "N2C_0>C2S_0", 227.9, 0.0)
    mover = VehicleState("a", "E2C_0>C2W_0", 150.0, 10.0)
    (plan,) = planner.update(0.0, [mover], [human]).plans
    (slot,) = planner._human_slots(
        0.0, [human], {"a": planner.route(mover.movement_id).to_smooth(mover.s)}
    )
    shared = [o for o in plan.occupancies if o.conflict_id in slot.occupancies]
    assert shared, "the two movements share a conflict area"
    for occupancy in shared:
        late = slot.occupancies[occupancy.conflict_id][1]
        assert occupancy.t_in >= late + planner.params.clearance_time - TIME_TOL_S


def test_a_human_faster_than_human_v_max_is_not_assumed_to_slow_down(shared_planner):
    """Regression (four_way_mixed, seed 42, settings S, 2026-12-21; docs/efficiency.md,
    "four_way_mixed's infeasible substeps with settings S, traced"): S_W_1.4, SUMO-driven,
    drove at 16.8 m/s, its speedFactor above the 13.89 m/s limit, and 4-6 of the 40-46
    SUMO-driven cars of a run drive faster than ``human_v_max`` = 16 m/s (up to 19.4
    m/s). The window's earliest entry clamped the observed speed to ``human_v_max``, as if
    the car slowed down at once, so it came later than the car could arrive by holding its
    speed (S_W_1.4: 363.58 s at its insertion against 362.94 s)."""
    planner = _planner(shared_planner)
    speed = 1.2 * planner.params.human_v_max
    human = VehicleState("h", "S2C_1>C2W_1", 20.0, speed)
    (slot,) = planner._human_slots(0.0, [human], {})
    route = planner.route(human.movement_id)
    at_entry = route.entry - planner.params.reference_to_front
    holding = (at_entry - route.to_smooth(human.s)) / speed
    assert slot.arrival[0] <= holding + TIME_TOL_S
    for cid, (c_in, _) in route.conflicts.items():
        if cid in slot.occupancies:
            start = c_in - planner.params.reference_to_front
            assert (
                slot.occupancies[cid][0] <= (start - route.to_smooth(human.s)) / speed + TIME_TOL_S
            )
    # a car below human_v_max keeps the full-acceleration bound (earlier than holding)
    slow = VehicleState("h", "S2C_1>C2W_1", 20.0, 10.0)
    (slot,) = planner._human_slots(0.0, [slow], {})
    assert slot.arrival[0] < (at_entry - route.to_smooth(slow.s)) / 10.0 - 1.0
