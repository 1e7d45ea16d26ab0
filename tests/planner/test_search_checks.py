"""The slot search's check cap (``PlannerParams.search_checks``).

Per update the searches spend at most ``C`` spacing + barrier checks together, plus at
most ``max(C, CANDIDATE_CHECKS)`` of the vehicle the cap has held longest; a search that
reaches its allowance stops and its vehicle, if it can stop before the entry within
``a_min``, gets the safe plan (status ``HOLD``) and resumes its search at the next update
where it stood. One that cannot stop is searched to the end.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planner import CrossingPlanner, ProfileStatus, VehicleState
from planner.errors import ParameterError
from planner.parameters import PlannerParams
from planner.scheduler import (
    CANDIDATE_CHECKS,
    GO_FRACTION,
    HOLD_MARGIN,
    MIN_CROSSING_SPEED,
    SLOWDOWN_FACTORS,
    reachable_crossing_speed,
)
from tests.planner.plans_testlib import assert_same_plans
from tests.planner.test_update_budget import ACCEL_TOL, ARRIVALS, DT_S, SAMPLE_S, STOP_TOL_M

NEVER_REACHED = 10**9  # a cap no search of these tests comes near
TINY_CAP = 4  # checks per update: most searches of the queue below reach it
# the long queue: a vehicle every STREAM_GAP_S s on each of these lanes (crossing and
# turning streams, about 8 600 veh/h in all) for STREAM_S s, then nothing until END_S
STREAM = (
    "N2C_0>C2S_0",
    "E2C_0>C2W_0",
    "S2C_1>C2W_1",
    "W2C_1>C2N_1",
    "W2C_0>C2E_0",
    "S2C_0>C2N_0",
)
STREAM_GAP_S = 2.5
STREAM_S = 15.0
END_S = 100.0
INSERT_S_M = 100.0  # raw arc length of an arrival (131 m before the entry)
INSERT_ROOM_M = 40.0  # an arrival waits while a vehicle of its lane is closer (it can stop behind)
RELEASE_M = 20.0  # past the exit: leaves the planner's zone


def _planner(shared_planner: CrossingPlanner, cap: int) -> CrossingPlanner:
    params = dataclasses.replace(shared_planner.params, search_checks=cap)
    return CrossingPlanner(shared_planner.geometry, params)


def _followed(planner: CrossingPlanner, t: float) -> list[VehicleState]:
    """Every planned vehicle where its plan puts it at ``t`` (perfect tracking), those
    past the exit by RELEASE_M left out."""
    states = []
    for vid, plan in planner.plans.items():
        s = float(plan.trajectory.arc_length(t))
        if s > planner.routes[plan.movement_id].exit + RELEASE_M:
            continue
        states.append(VehicleState(vid, plan.movement_id, s, float(plan.trajectory.speed(t))))
    return states


def _queue(planner: CrossingPlanner):
    """The long queue of STREAM, every update's result and counts."""
    due = [
        (round(k * STREAM_GAP_S, 6), f"{lane}#{k}", lane)
        for k in range(int(STREAM_S / STREAM_GAP_S) + 1)
        for lane in STREAM
    ]
    out = []
    for k in range(round(END_S / DT_S) + 1):
        t = round(k * DT_S, 6)
        states = _followed(planner, t)
        waiting = []
        for item in due:
            at, vid, lane = item
            clear = all(
                s.movement_id.split(">")[0] != lane.split(">")[0]
                or s.s > INSERT_S_M + INSERT_ROOM_M
                for s in states
            )
            if at <= t + 1e-9 and clear:
                states.append(VehicleState(vid, lane, INSERT_S_M, 13.0))
            else:
                waiting.append(item)
        due = waiting
        update = planner.update(t, states)
        out.append((t, update, planner.counts, {v: p.status for v, p in planner.plans.items()}))
    assert not due, "every arrival of the stream joined"
    return out


@pytest.fixture(scope="module")
def capped_queue(shared_planner):
    planner = _planner(shared_planner, TINY_CAP)
    return planner, _queue(planner)


@pytest.mark.parametrize("value", [-1, 2.5, True, "10"])
def test_a_cap_that_is_not_a_count_is_refused_by_name(value):
    with pytest.raises(ParameterError, match=r"search_checks = .*expected an integer >= 0"):
        PlannerParams(search_checks=value)


def test_a_cap_never_reached_gives_the_same_plans_bit_for_bit(shared_planner):
    def run(cap: int):
        planner = _planner(shared_planner, cap)
        updates = []
        for k in range(30):
            t = k * DT_S
            states = [VehicleState(*a) for a in ARRIVALS] if k == 0 else _followed(planner, t)
            updates.append((planner.update(t, states), planner.counts.checks))
        return updates

    free, capped = run(0), run(NEVER_REACHED)
    assert sum(checks for _, checks in capped) > 0  # the searches were counted
    assert all(b.capped == () for b, _ in capped)
    assert_same_plans([a for a, _ in free], [b for b, _ in capped])


def test_every_update_of_a_long_queue_spends_at_most_the_bound(capped_queue):
    planner, updates = capped_queue
    bound = TINY_CAP + max(TINY_CAP, CANDIDATE_CHECKS)
    checks = [counts.checks for _, _, counts, _ in updates]
    assert max(checks) <= bound
    assert sum(len(u.capped) for _, u, _, _ in updates) > 0  # the cap did cut searches
    # and without it the same queue has updates far above the bound
    free = _queue(_planner(planner, 0))
    assert max(counts.checks for _, _, counts, _ in free) > 4 * bound


def test_no_vehicle_of_a_long_queue_is_held_for_ever(capped_queue):
    """Every vehicle the cap held gets a plan with a slot later, within a bounded number of
    updates, and at the end no plan is a safe plan."""
    planner, updates = capped_queue
    streak: dict[str, int] = {}
    longest = 0
    ever = set()
    for _, update, _, statuses in updates:
        for vid in update.capped:
            streak[vid] = streak.get(vid, 0) + 1
            ever.add(vid)
        for vid, status in statuses.items():
            if status != ProfileStatus.HOLD:
                longest = max(longest, streak.pop(vid, 0))
    assert len(ever) > 5
    assert not streak, f"still held at the end: {sorted(streak)}"
    # a resumed search's arrival is a Python float: the bus encodes no numpy scalar (the
    # first four_way_mixed run with the cap stopped on one)
    assert all(type(p.arrival_time) is float for _, u, _, _ in updates for p in u.plans)
    assert all(p.status != ProfileStatus.HOLD for p in planner.plans.values())
    # each held vehicle passes at least one candidate per update it is served first in;
    # a held vehicle waits at most for the ones held before it (about one per lane)
    assert longest < 10 * len(STREAM) * 4


def test_a_held_vehicle_stops_before_the_entry_within_its_braking_limit(capped_queue):
    planner, updates = capped_queue
    a_min = planner.params.a_min
    checked = 0
    for t, update, _, _ in updates:
        for plan in update.plans:
            if plan.status != ProfileStatus.HOLD:
                continue
            assert plan.vehicle_id in update.capped
            assert plan.occupancies == () and plan.arrival_time == np.inf
            route = planner.routes[plan.movement_id]
            stop = route.entry - planner.params.reference_to_front - HOLD_MARGIN
            times = np.arange(t, t + 60.0, SAMPLE_S)
            s, v, a = plan.trajectory.profile.evaluate(times)
            assert np.all(s <= stop + STOP_TOL_M), plan.vehicle_id
            assert np.all(a >= a_min - ACCEL_TOL), plan.vehicle_id
            assert np.all(v >= 0.0) and v[-1] == 0.0, plan.vehicle_id
            checked += 1
    assert checked > 5


def test_a_vehicle_that_cannot_stop_before_the_entry_is_searched_to_the_end(shared_planner):
    """Cap 1: every search reaches it; "far" can stop and is held, "close" (13 m/s, 20 m
    to go: 4.2 m/s^2 > |a_min| = 3 to stop) is planned."""
    planner = _planner(shared_planner, 1)
    start = planner.routes["E2C_0>C2N_0"].entry - planner.params.reference_to_front
    update = planner.update(
        0.0,
        [
            VehicleState("close", "E2C_0>C2N_0", start - 20.0, 13.0),
            VehicleState("far", "S2C_1>C2W_1", 30.0, 13.0),
        ],
    )
    assert update.capped == ("far",)
    statuses = {p.vehicle_id: p.status for p in update.plans}
    assert statuses["close"] != ProfileStatus.HOLD
    assert statuses["far"] == ProfileStatus.HOLD
    assert planner.counts.checks > 1  # the search of "close" ran past the cap


RESUMED_ARRIVAL_S = 7.0  # where the cut search stood (an arrival [s])
BEHIND_M = 3.0  # how far the filter held the last vehicle back (replan_deviation is 2 m)
REBASE_TOL_M = 1e-9  # a re-based safe plan starts where its vehicle is


def test_a_held_vehicle_off_its_kept_safe_plan_gets_one_from_where_it_is(shared_planner):
    """A held vehicle that keeps its safe plan for lack of checks is re-based on its
    state once it is off that plan, and keeps it while it is on it.

    Found by the 600 s run of four_way at 3500 veh/h on demand seed 1 with
    ``cbf.braking_decel = 5`` (docs/efficiency.md, "The filter's braking budget"): its
    35.3 m tracking peak was N_S_1.29, held by the check cap from t = 589.1 s to the end
    of the run. The filter held it behind its queue's leader while its safe plan of
    589.1 s (a slow stop at the entry, 0.34 m/s^2) ran on ahead; the planner kept that
    plan at every update (no checks left, not the vehicle held longest), so the
    reference was 35 m ahead at 600 s, the tracker pulled forward against the filter,
    and the filter was infeasible for whole steps (N_S_1.29 and N_E_1.24 behind it).
    Cap 1 here: at the second update the vehicle held longest spends the update's
    checks and the others keep their safe plans; the last one is 3 m behind its own.
    """
    planner = _planner(shared_planner, 1)
    planner.update(0.0, [VehicleState(*a) for a in ARRIVALS])
    first = planner.plans
    assert all(p.status == ProfileStatus.HOLD for p in first.values())
    t = DT_S
    last = max(first.values(), key=lambda p: p.order)
    states = []
    for vid, plan in first.items():
        s = float(plan.trajectory.arc_length(t)) - (BEHIND_M if plan is last else 0.0)
        states.append(VehicleState(vid, plan.movement_id, s, float(plan.trajectory.speed(t))))
    update = planner.update(t, states)
    kept = [v for v in update.capped if v != last.vehicle_id and planner.plans[v] is first[v]]
    assert last.vehicle_id in update.capped and kept  # held, and others kept theirs
    state = next(s for s in states if s.vehicle_id == last.vehicle_id)
    plan = planner.plans[last.vehicle_id]
    route = planner.routes[plan.movement_id]
    assert plan.status == ProfileStatus.HOLD and plan.revision == last.revision + 1
    assert plan.order == last.order
    s, v, a = plan.trajectory.profile.evaluate(np.array([t]))
    assert abs(s[0] - route.to_smooth(state.s)) < REBASE_TOL_M
    assert abs(v[0] - state.v) < REBASE_TOL_M
    stop = route.entry - planner.params.reference_to_front - HOLD_MARGIN
    times = np.arange(t, t + 60.0, SAMPLE_S)
    s, v, a = plan.trajectory.profile.evaluate(times)
    assert np.all(s <= stop + STOP_TOL_M) and np.all(a >= planner.params.a_min - ACCEL_TOL)


FILTER_GAP_M = 5.5  # centre distance the filter holds a follower at (its barrier: 5.1 m)
CREEP_V = 3.0  # m/s: the follower's speed there


def test_a_held_follower_closer_than_the_queue_spacing_stops_within_its_braking_limit(
    shared_planner,
):
    """The re-based safe plan of a held vehicle the filter holds closer behind its
    leader's planned stop than the planner's queue spacing: the stop at ``|a_min|`` from
    where it is.

    In the queues of the 3500 veh/h run of the test above the filter held the followers
    5.1-5.5 m (centre distance) behind their leaders, nearer than the spacing a safe plan
    keeps behind a leader's planned stop: there no safe plan from the vehicle's state
    exists, and a re-base that fell back on the old plan would keep the plan that runs
    ahead of it.
    """
    planner = _planner(shared_planner, 1)
    lane = "N2C_0>C2S_0"
    planner.update(0.0, [VehicleState("lead", lane, 150.0, 10.0)])
    lead = planner.plans["lead"]
    assert lead.status == ProfileStatus.HOLD
    t = 20.0  # the leader is at rest at its planned stop
    route = planner.routes[lane]
    s_lead = float(lead.trajectory.arc_length(t))
    assert float(lead.trajectory.speed(t)) == 0.0
    reservations = [planner._any_slot(lead, route.to_smooth(s_lead))]
    follower = VehicleState("follower", lane, s_lead - FILTER_GAP_M, CREEP_V)
    s = route.to_smooth(follower.s)
    assert planner._hold(t, follower, s, 1, 1, reservations) is None  # past the queue's stop
    plan = planner._hold(t, follower, s, 1, 1, reservations, nearest=True)
    assert plan is not None and plan.status == ProfileStatus.HOLD
    a_min = planner.params.a_min
    times = np.arange(t, t + 10.0, SAMPLE_S)
    pos, v, a = plan.trajectory.profile.evaluate(times)
    assert abs(pos[0] - s) < REBASE_TOL_M and abs(v[0] - CREEP_V) < REBASE_TOL_M
    assert np.all(a >= a_min - ACCEL_TOL) and v[-1] == 0.0
    assert abs(pos[-1] - (s + CREEP_V**2 / (2.0 * -a_min))) < STOP_TOL_M
    stop = route.entry - planner.params.reference_to_front - HOLD_MARGIN
    assert pos[-1] <= stop + STOP_TOL_M


def test_a_search_resumed_at_a_speed_no_longer_tried_starts_again(shared_planner):
    """four_way_mixed, seed 12, the backup barrier the default (2026-12-22): at t = 195.9 s
    the check cap had cut E_S_1.1's search at its slowest crossing speed (resume index 3,
    factor 0.35); at the next update it stood 0.5 m before the entry at 0.01 m/s, the
    crossing speed it could still reach fell to the floor, so every slower factor was
    skipped, the resumed search tried nothing and the update failed its own assertion
    (the run ended with a traceback). Now it searches again from the start."""
    planner = _planner(shared_planner, NEVER_REACHED)
    route = planner.routes["E2C_1>C2S_1"]
    start = route.entry - planner.params.reference_to_front
    v = 0.012543328243874581
    # close enough that the reachable crossing speed is the floor (the run's 0.5 m)
    distance = 0.9 * (MIN_CROSSING_SPEED**2 - v * v) / (2.0 * GO_FRACTION * planner.params.a_max)
    state = VehicleState("E_S_1.1", "E2C_1>C2S_1", start - distance, v)
    assert reachable_crossing_speed(route.v_cross, v, distance, planner.params) == (
        MIN_CROSSING_SPEED
    )
    resume = (len(SLOWDOWN_FACTORS) - 1, RESUMED_ARRIVAL_S, 14)
    plan, _ = planner._schedule_found(0.0, state, state.s, 0, 0, [], resume)
    fresh, _ = planner._schedule_found(0.0, state, state.s, 0, 0, [])
    assert plan.movement_id == "E2C_1>C2S_1"
    assert plan.arrival_time == fresh.arrival_time
