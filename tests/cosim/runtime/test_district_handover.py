"""Several controlled junctions: the district's movement lookup, the next junction's movement,
and the planner node's handover from one junction's planner to the next (no jump in the
reference). The bus is a recording stand-in (the node's layer above it); the junctions are
read from the shipped corridor3 network and the planners are the real CrossingPlanner."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.runtime.planner_node import PlannerNode
from cosim.runtime.zone import District, ZoneLocator
from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import read_junction
from planner import CrossingPlanner

SCENARIO = load_scenario("corridor3")
GEOMETRIES = [
    read_junction(
        SCENARIO.files.net,
        j,
        vehicle_width=SCENARIO.planner.vehicle_width,
        lateral_margin=SCENARIO.planner.lateral_margin,
    )
    for j in SCENARIO.control_zone.ids
]
DISTRICT = District(GEOMETRIES)
ROUTE = ("W2J0", "J02J1", "J12J2", "J22E")  # straight along the corridor
FIRST = "W2J0_0>J02J1_0"  # J0's through movement
SECOND = "J02J1_0>J12J2_0"  # J1's through movement
GAP_TOL_M = 1e-6  # m: the references meet (the projection of a point on a straight lane)
SPEED_TOL = 1e-9  # m/s
TRACKING_ERROR_M = 0.4  # m: the vehicle is off its reference when it is handed over
DT = 0.1  # s


class RecordingBus:
    """Keeps what the planner node publishes (the plans): key -> decoded messages."""

    def __init__(self) -> None:
        self.sent: list[tuple[str, msg.Plan]] = []

    def put(self, key: str, payload: bytes) -> None:
        self.sent.append((key, msg.decode(msg.Plan, payload)))


def test_district_finds_the_junction_a_lane_leads_into():
    assert DISTRICT.ids == ("J0", "J1", "J2")
    # the lane J0 -> J1 is J0's exit and J1's approach: it leads into J1
    found = DISTRICT.movement_for("J02J1_0", ["J12J2", "J22E"])
    assert found is not None and found.id == SECOND
    assert DISTRICT.junction_of(found.id) == "J1"
    assert DISTRICT.movement_for("W2J0_0", ["J02J1"]).id == FIRST
    assert DISTRICT.movement_for("J22E_0", []) is None  # the network's exit: no junction


def test_next_movement_only_past_the_junction():
    zone = ZoneLocator(DISTRICT, 250.0, 250.0, SCENARIO.planner.reference_to_front)
    first = DISTRICT.movement(FIRST)
    assert zone.next_movement(ROUTE, "W2J0_0", first) is None  # approaching J0
    inside = first.lanes[1].id  # J0's internal lane
    assert zone.next_movement(ROUTE, inside, first) is None
    nxt = zone.next_movement(ROUTE, "J02J1_0", first)
    assert nxt is not None and nxt.id == SECOND
    last = DISTRICT.movement("J12J2_0>J22E_0")
    assert zone.next_movement(ROUTE, "J22E_0", last) is None  # no junction after J2


def test_one_junction_district_is_the_junction():
    """A one-junction run wraps its junction in a District: same movements found."""
    four_way = load_scenario("four_way")
    geometry = read_junction(four_way.files.net, "C", 1.8, four_way.planner.lateral_margin)
    district = District([geometry])
    lanes = {lane.id for m in geometry.movements for lane in m.lanes}
    for lane in sorted(lanes):
        for ahead in (["C2N"], ["C2W"], []):
            a, b = geometry.movement_for(lane, ahead), district.movement_for(lane, ahead)
            assert (a.id if a else None) == (b.id if b else None), (lane, ahead)


def _world(step: int, t: float, vid: str, movement: str, s: float, xy, v: float) -> msg.World:
    return msg.World(
        schema=msg.SCHEMA,
        run="district",
        step=step,
        t=t,
        ids=[vid],
        automated=msg.pack([True], msg.FLAG),
        controlled=msg.pack([True], msg.FLAG),
        X=msg.pack([float(xy[0]), float(xy[1]), 0.0, v, 0.0, 0.0]),
        U=msg.pack([0.0, 0.0]),
        movement=[movement],
        s=msg.pack([s]),
    )


def test_a_vehicle_enters_the_next_planner_at_the_reference_of_the_plan_it_leaves():
    """Drive one vehicle along J0's plan (on its reference), hand it to J1 off its
    reference by TRACKING_ERROR_M: J1's plan starts where J0's reference is at that
    instant, with its speed (the exit profile of one meets the entry profile of the
    next), and the revisions keep increasing across the two planners."""
    bus = RecordingBus()
    events: list[tuple] = []
    node = PlannerNode(
        bus,  # type: ignore[arg-type]
        Keys("district"),
        [CrossingPlanner(g, SCENARIO.planner) for g in GEOMETRIES],
        on_event=lambda *e: events.append(e),
    )
    vid = "v"
    first = DISTRICT.movement(FIRST)
    second = DISTRICT.movement(SECOND)
    s_raw = 60.0  # m along W2J0
    revisions = node.handle(_world(0, 0.0, vid, FIRST, s_raw, first.polyline()[0], 13.89))
    plan0 = node.planners["J0"].plans[vid]
    # follow the plan until the reference point is 5 m into J02J1 (J0's exit lane)
    route0 = node.planners["J0"].route(FIRST)
    handover_smooth = route0.to_smooth(first.junction_exit + 5.0)
    step, t = 0, 0.0
    while float(plan0.trajectory.arc_length(t)) < handover_smooth:
        step, t = step + 1, round(t + DT, 9)
        assert step < 400, "the plan never left J0"
    xy = plan0.trajectory.position(t)
    v_ref = float(plan0.trajectory.speed(t))
    measured = xy + np.array([TRACKING_ERROR_M, 0.0])  # behind or ahead along the lane
    # the measured arc length on J1's movement, off by the tracking error: not used
    s_measured = second.arc_length("J02J1_0", 5.0) + TRACKING_ERROR_M
    before = len(bus.sent)
    new_revisions = node.handle(_world(step, t, vid, SECOND, s_measured, measured, v_ref + 0.5))
    assert vid not in node.planners["J0"].plans
    plan1 = node.planners["J1"].plans[vid]
    assert len(node.handoffs) == 1
    handoff = node.handoffs[0]
    assert (handoff.old, handoff.new) == ("J0", "J1")
    assert handoff.position_gap < GAP_TOL_M
    assert abs(handoff.speed_gap) < SPEED_TOL
    assert float(np.hypot(*(plan1.trajectory.position(t) - xy))) < GAP_TOL_M
    assert abs(float(plan1.trajectory.speed(t)) - v_ref) < SPEED_TOL
    # the published plan carries a revision above every revision of J0's plans
    assert new_revisions[vid] > revisions[vid]
    key, published = bus.sent[before]
    assert key == Keys("district").plan(vid)
    assert published.revision == new_revisions[vid]
    assert any(e[3] == "plan_handoff" for e in events)
    assert math.isfinite(plan1.arrival_time)


def test_a_planner_per_junction_is_required():
    with pytest.raises(ValueError, match="one planner per junction"):
        PlannerNode(
            RecordingBus(),  # type: ignore[arg-type]
            Keys("district"),
            [CrossingPlanner(GEOMETRIES[0], SCENARIO.planner)] * 2,
        )


def _queue_world() -> tuple[dict, list[str]]:
    """A world of J1's queue standing from the start of J02J1_0 (J0's exit lane, J1's
    approach) and a vehicle approaching J0 bound for it: its columns and lane column."""
    first = DISTRICT.movement(FIRST)
    second = DISTRICT.movement(SECOND)
    exit_lane = first.outgoing
    start, end = np.asarray(exit_lane.shape[0]), np.asarray(exit_lane.shape[-1])
    along = (end - start) / np.linalg.norm(end - start)
    # three cars at rest, the last one's rear 1 m into the lane; the approaching vehicle
    queue = [1.0 + 2.4 + 7.3 * k for k in range(3)]
    ids = ["v", "q0", "q1", "q2"]
    lanes = ["W2J0_0"] + [exit_lane.id] * 3
    xy = [first.polyline()[0]] + [start + p * along for p in queue]
    speeds = [13.89, 0.0, 0.0, 0.0]
    s = [60.0] + [second.arc_length(exit_lane.id, p + 2.4) - 2.4 for p in queue]
    columns = dict(
        schema=msg.SCHEMA,
        run="district",
        step=0,
        t=0.0,
        ids=ids,
        automated=msg.pack([True] * 4, msg.FLAG),
        controlled=msg.pack([True] * 4, msg.FLAG),
        X=msg.pack(
            [x for p, v in zip(xy, speeds, strict=True) for x in (p[0], p[1], 0.0, v, 0.0, 0.0)]
        ),
        U=msg.pack([0.0] * 8),
        movement=[FIRST, SECOND, SECOND, SECOND],
        s=msg.pack(s),
    )
    return columns, lanes


def test_the_node_passes_the_next_junctions_queue_to_the_junction_it_leaves():
    """The exit-room rule in the node (docs/planner.md, "Room on the exit lane"): J1's
    queue standing from the start of J02J1_0 (J0's exit lane, J1's approach; J1's
    vehicles, which J0's planner does not plan) reaches J0's planner from the world's lane
    column, and the vehicle approaching J0 gets the safe plan, with its reason in the
    event (the rule on; off by default). Without the lane column the node passes nothing
    and J0's plan is main's."""
    columns, lanes = _queue_world()
    plans = {}
    for lane_column in (lanes, []):
        events: list[tuple] = []
        node = PlannerNode(
            RecordingBus(),  # type: ignore[arg-type]
            Keys("district"),
            [CrossingPlanner(g, replace(SCENARIO.planner, exit_room=True)) for g in GEOMETRIES],
            on_event=lambda *e, into=events: into.append(e),
        )
        node.handle(msg.World(**columns, lane=lane_column))
        plans[bool(lane_column)] = node.planners["J0"].plans["v"]
        held = [e for e in events if e[2] == "v" and "exit lane full" in e[4]]
        assert len(held) == (1 if lane_column else 0)
        assert node.blocked == len(held)
    assert plans[True].status.name == "HOLD"
    assert plans[False].status.name != "HOLD"


def test_the_node_records_a_held_vehicles_late_arrival_window():
    """With ``planner.exit_window`` the same held vehicle gets a crossing plan arriving no
    earlier than the window (docs/planner.md, "The late-arrival window"), published and
    recorded as a ``window:`` event with its hold reason, and counted as held."""
    columns, lanes = _queue_world()
    events: list[tuple] = []
    params = replace(SCENARIO.planner, exit_room=True, exit_window=8.0)
    node = PlannerNode(
        RecordingBus(),  # type: ignore[arg-type]
        Keys("district"),
        [CrossingPlanner(g, params) for g in GEOMETRIES],
        on_event=lambda *e: events.append(e),
    )
    node.handle(msg.World(**columns, lane=lanes))
    plan = node.planners["J0"].plans["v"]
    assert plan.status.name != "HOLD"
    assert plan.arrival_time >= 8.0 - 1e-9
    window = [e for e in events if e[2] == "v" and "exit lane full" in e[4]]
    assert len(window) == 1 and " window: " in window[0][4]
    assert node.blocked == 1
