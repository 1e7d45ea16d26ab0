"""A leader re-planned after its follower: the follower's plan is checked against the new one.

A follower's slot search checks its approach against its leader's plan of that moment. When
the leader is re-planned later (the filter held it behind its plan, by more than
``replan_deviation``), its new plan starts from where it is, behind the old one. Before, an
open follower plan was re-checked only for its arrival (the headway, ``_recheck``), so it
kept running into the leader's new plan until the follower itself fell off it: in
test_held_queue.py's queue (three vehicles 5.5 m apart, inside the 7.3 m standstill gap,
held by the filter to 1 m/s) the middle vehicle's searched plan of 2.6 s came to 1.91 m of
its leader's plan re-made at 2.9 s. (The backup barrier's 4000 veh/h chain on the south
approach had the same shape with safe plans, which queue18 already makes again:
docs/efficiency.md, "A follower planned against its leader's old plan".) Now a follower
whose plan fails the spacing check against a leader's plan made in the update (the gap
there is kept, as for a safe plan) is searched again in the same update, keeping that
gap; if no slot keeps it, it gets the safe plan instead of the best effort, which ignores
the leader.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner.parameters import PlannerParams
from planner.scheduler import CrossingPlanner, ProfileStatus, VehicleState
from tests.planner.conftest import NET

WEST = "W2C_0>C2E_0"  # the queue's movement
CROSSING = ("N2C_0>C2S_0", "S2C_0>C2N_0")  # the streams that keep the junction busy
SEARCH_CHECKS = 30  # the shipped four_way cap (scenario.toml)
STREAM = 10  # vehicles per crossing stream
STREAM_SPACING_M = 12.0
STREAM_SPEED = 10.0  # m/s
QUEUE_BEFORE_ENTRY_M = 60.0
QUEUE_GAP_M = 5.5  # m: centre distance in the queue, inside the 7.3 m standstill gap
QUEUE_SPEED = 2.0  # m/s at the first update
HELD_SPEED = 1.0  # m/s: the queue as the filter holds it, slower than its plans
STEP_S = 0.1
STEPS = 50  # 5 s: the leader is re-planned at 2.9 s
SAFE_STEPS = 75  # 7.5 s: the last vehicle finds no slot behind its leader at 7.1 s
SAMPLE_S = 0.05
GAP_TOL_M = 1e-6  # m: the spacing check's tolerance
NAMES = ("A", "L", "F")  # leader, middle, last


@pytest.fixture(scope="module")
def geometry():
    return read_junction(NET, "C", vehicle_width=1.8, lateral_margin=3.7)


def _least_gap(leader, follower, t: float) -> float:
    """Least gap between the two plans from ``t`` to the follower's arrival (the span its
    spacing check covers)."""
    end = follower.arrival_time if np.isfinite(follower.arrival_time) else t + 30.0
    times = np.arange(t, max(end, t + SAMPLE_S), SAMPLE_S)
    return float(
        np.min(
            leader.trajectory.profile.position(times) - follower.trajectory.profile.position(times)
        )
    )


def _run(geometry, steps: int):
    """The held queue of test_held_queue.py; yields (t, update, plans) per update."""
    planner = CrossingPlanner(geometry, PlannerParams(search_checks=SEARCH_CHECKS))
    west = planner.route(WEST)
    streams = [
        VehicleState(
            f"{m[0]}{i}", m, planner.route(m).entry - 10.0 - STREAM_SPACING_M * i, STREAM_SPEED
        )
        for m in CROSSING
        for i in range(STREAM)
    ]
    front = west.entry - QUEUE_BEFORE_ENTRY_M
    queue = [
        VehicleState(n, WEST, front - QUEUE_GAP_M * i, QUEUE_SPEED) for i, n in enumerate(NAMES)
    ]
    planner.update(0.0, streams + queue)
    plans = planner.plans
    for k in range(1, steps + 1):
        t = STEP_S * k
        crossing = []
        for state in streams:
            plan = plans.get(state.vehicle_id)
            if plan is not None:  # on its plan
                s, v, _ = plan.trajectory.profile.evaluate(t)
                crossing.append(
                    VehicleState(state.vehicle_id, state.movement_id, float(s), max(float(v), 0.0))
                )
        # the filter holds the queue behind its plans
        queue = [
            VehicleState(n, WEST, front + HELD_SPEED * t - QUEUE_GAP_M * i, HELD_SPEED)
            for i, n in enumerate(NAMES)
        ]
        update = planner.update(t, crossing + queue)
        plans = planner.plans
        yield t, update, plans


def test_a_searched_follower_keeps_behind_its_leaders_new_plan(geometry):
    """Every searched follower plan made before its leader's current plan keeps the queue's
    gap behind it (before: 1.91 m at 2.9 s): it was re-planned in the update that made the
    leader's plan."""
    after = 0  # follower plans re-made in the update that re-made their leader's
    for t, update, plans in _run(geometry, STEPS):
        changed = {p.vehicle_id for p in update.plans}
        for leader, follower in itertools.pairwise(NAMES):
            mine, theirs = plans[follower], plans[leader]
            if mine.status == ProfileStatus.HOLD:
                continue  # a safe plan: test_held_queue.py
            if mine.planned_at <= theirs.planned_at:
                gap = _least_gap(theirs, mine, t)
                assert gap >= QUEUE_GAP_M - GAP_TOL_M, (t, follower, gap)
            after += leader in changed and follower in update.closed_in
    assert after  # the leader was re-planned after a searched follower (else: nothing checked)


def test_a_follower_without_a_slot_behind_its_leaders_new_plan_gets_the_safe_plan(geometry):
    """A follower re-planned for its leader's new plan keeps the gap behind it: at 7.1 s the
    last vehicle finds no slot that keeps it behind its leader's new safe plan and gets the
    safe plan (the best effort it got before this fallback ignores the leader: a plan
    through the junction 199 m past its stopping leader's)."""
    held = 0
    for t, update, plans in _run(geometry, SAFE_STEPS):
        for follower in update.closed_in:
            leader = NAMES[NAMES.index(follower) - 1]
            gap = _least_gap(plans[leader], plans[follower], t)
            assert gap >= QUEUE_GAP_M - GAP_TOL_M, (t, follower, gap)
            held += plans[follower].status == ProfileStatus.HOLD
    assert held  # some follower found no slot (else: the fallback is not exercised)
