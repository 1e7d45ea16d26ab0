"""Same-movement followers without the conflict areas (``follower_areas = false``).

The default rule (defaults.toml; four_way and four_way_dense ship ``false``) keeps a
vehicle out of every conflict area its leader on the same movement
occupies, plus ``clearance_time``, on top of the headway: in four_way_dense at 13.89 m/s
followers on W2C_0>C2E_0 enter 2.09 s apart whatever ``headway_time`` is (1.5 s + 7.3 m / v
would be 2.03 s, 1.0 s would be 1.53 s): the longest area (E2C_1>C2S_1's, 1.49 s of
footprint occupancy) + 0.6 s, found by this test's audit while tuning the headway. On one
path the headway at the entry and the exit gap (``planner.reservations.same_path_leader``)
are enough: a time gap of at least ``gap_time`` at every point, a centre distance of at
least ``headway_time * v + 7.3 m``, against the safety filter's barrier distance 5.1 m.

Set-up: four_way_dense's own planner settings and network (``load_scenario``), one update
with a platoon of QUEUE vehicles at v_max 18 m apart on one lane (closer than any of the
headways), or a leader moving off at 3 m/s 10 m before the entry with followers at v_max
closing on it, perfect tracking. Every consecutive pair is sampled over the whole of both plans
(approach, crossing, exit ramp, tail) against the filter's braking-aware barrier
(``planner.scheduler.barrier_violations``, the scenario's ``[cbf]`` barrier).

The barrier audit has no broken variant that fails it: with ``headway_time = 0`` and
``standstill_gap = 0`` (an equal-speed gap of one vehicle length, 4.8 m) the pairs of both
cases, and of the platoon held behind a crossing vehicle, stayed 6.4 m or more apart (the
approach's braking-aware spacing check and the exit ramps' catch-up term keep them apart):
for the 5 m rule the headway is not the binding guard. What can fail is the entry gap:
``gap_time`` exactly with ``follower_areas = false``, 2.09 s with main's rule.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import read_junction
from planner.reservations import gap_time
from planner.scheduler import CrossingPlanner, VehicleState, barrier_violations
from tests.planner.test_planned_spacing import _raw

AREA_GAP_S = 2.09  # s: main's same-movement entry gap at 13.89 m/s (longest area + 0.6 s)
SAMPLE_S = 0.05  # s: sampling step of the audit
ENTRY_GAP_TOL_S = 0.05  # s: planned entry gap may exceed gap_time by the slot search's step
QUEUE_LANE = "W2C_0>C2E_0"  # through, lane 0 of the west approach
QUEUE = 6
V_QUEUE = 13.89  # m/s: v_max, the lane's speed
STAND_M = 18.0  # m: 1.3 s at v_max, closer than either headway's gap (1.53 s, 2.03 s)
FIRST_OUT_M = 60.0  # m: the first vehicle's reference distance to the junction entry
SLOW_QUEUE = 4
SLOW_V = 3.0  # m/s: the leader moving off ...
SLOW_OUT_M = 10.0  # m: ... this far before the entry
FAST_GAP_M = 30.0  # m: its followers at v_max, this far apart


def _planner(**changes) -> CrossingPlanner:
    scenario = load_scenario("four_way_dense")
    p = replace(scenario.planner, **changes)
    geometry = read_junction(
        scenario.files.net,
        scenario.control_zone.junction,
        p.vehicle_width,
        p.lateral_margin,
        lateral_clearance=scenario.envelope.lateral_clearance,
    )
    return CrossingPlanner(geometry, p)


def _platoon(planner: CrossingPlanner) -> list[VehicleState]:
    """A platoon closer than the headway: QUEUE vehicles at V_QUEUE, STAND_M apart."""
    route = planner.routes[QUEUE_LANE]
    front = route.entry - planner.params.reference_to_front - FIRST_OUT_M
    return [
        VehicleState(f"q{k}", QUEUE_LANE, float(_raw(route, front - k * STAND_M)), V_QUEUE)
        for k in range(QUEUE)
    ]


def _slow_leader(planner: CrossingPlanner) -> list[VehicleState]:
    """A leader moving off close to the entry and fast followers closing on it."""
    route = planner.routes[QUEUE_LANE]
    front = route.entry - planner.params.reference_to_front
    lead = VehicleState("q0", QUEUE_LANE, float(_raw(route, front - SLOW_OUT_M)), SLOW_V)
    return [lead] + [
        VehicleState(
            f"q{k}", QUEUE_LANE, float(_raw(route, front - SLOW_OUT_M - k * FAST_GAP_M)), V_QUEUE
        )
        for k in range(1, SLOW_QUEUE)
    ]


def _audit(planner: CrossingPlanner, case=_platoon):
    """(pairs with a sample outside the filter's barrier; entry gaps against gap_time)."""
    states = case(planner)
    plans = {p.vehicle_id: p for p in planner.update(0.0, states).plans}
    n = len(states)
    assert len(plans) == n
    barrier = planner.params.barrier
    bad = []
    for k in range(n - 1):
        a, b = plans[f"q{k}"].trajectory, plans[f"q{k + 1}"].trajectory
        times = np.arange(0.0, min(a.end, b.end), SAMPLE_S)
        pa, pb = a.position(times), b.position(times)
        va, vb = a.velocity(times), b.velocity(times)
        ea = np.column_stack([np.cos(a.heading(times)), np.sin(a.heading(times))])
        eb = np.column_stack([np.cos(b.heading(times)), np.sin(b.heading(times))])
        hit = barrier_violations(pa, va, ea, pb, vb, eb, barrier)
        if np.any(hit):
            bad.append((k, float(times[hit][0])))
    gaps = []
    for k in range(n - 1):
        lead, follow = plans[f"q{k}"], plans[f"q{k + 1}"]
        need = gap_time(planner.params, lead.crossing_speed, follow.crossing_speed)
        gaps.append((follow.arrival_time - lead.arrival_time, need))
    return bad, gaps


def test_main_rule_spaces_same_movement_followers_by_the_areas_not_the_headway():
    for headway in (1.0, 1.5):
        bad, gaps = _audit(_planner(headway_time=headway, follower_areas=True))
        assert not bad, bad
        assert all(abs(g - AREA_GAP_S) <= ENTRY_GAP_TOL_S for g, _ in gaps), (headway, gaps)


@pytest.mark.parametrize("headway", [1.0, 1.5])
def test_followers_at_the_headway_stay_inside_the_filters_barrier(headway):
    bad, gaps = _audit(_planner(headway_time=headway, follower_areas=False))
    assert not bad, bad
    assert len(gaps) == QUEUE - 1
    # the headway binds: every entry gap is gap_time, within the slot search's resolution
    assert all(abs(g - need) <= ENTRY_GAP_TOL_S for g, need in gaps), gaps


@pytest.mark.parametrize("headway", [1.0, 1.5])
def test_fast_followers_behind_a_slow_leader_stay_inside_the_filters_barrier(headway):
    planner = _planner(headway_time=headway, follower_areas=False)
    bad, gaps = _audit(planner, _slow_leader)
    assert not bad, bad
    assert all(g >= need - 1e-6 for g, need in gaps), gaps
