"""A queue the check cap holds: a held follower's safe plan never runs into its leader's plan.

four_way at 3500 veh/h, demand seed 1 (docs/efficiency.md, "The four following episodes"):
the check cap (`planner.search_checks` 30) held most vehicles of the approaches on the safe
plan (`_hold`: brake to a stop before the entry, or behind the leader's planned stop), made
once at the zone's edge. The filter then held them behind a queue crawling at 2 m/s, 10-45 m
behind those plans, and with no checks left the planner kept the plans for up to 35 s (a
held vehicle off its plan is "due", but the cap returned its old safe plan). A follower's
reference ran up to 6 m past its leader (N_W_0.11 behind N_S_0.23 at 332.3 s: reference at
163.4 m, the leader at 157.6 m); the filter alone kept them apart, down to 4.89 m, and three
more pairs of the east approach came to 4.82-4.99 m (the run failed the safety rule, 11423
infeasible filter substeps in 400 s). Now a held vehicle's safe plan is made again when its
vehicle is off it or a leader's plan changed in the update, and its braking keeps the gap
there is behind the leaders' plans.

Set-up: the shipped four_way junction, the shipped check cap; ten vehicles each from the
north and the south keep the junction busy, so the cap holds the west approach's queue of
three, 5.5 m apart at 2 m/s, 60 m before the entry. The filter then holds that queue to 1
m/s, behind its plans. Before the fix the follower's kept safe plan ran 8.9 m past its
leader's plan at the second update. (A follower the cap lets search gets a searched plan,
whose spacing is the spacing check's: tests/planner/test_leader_inside_gap.py.)
"""

from __future__ import annotations

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner.parameters import PlannerParams
from planner.scheduler import CrossingPlanner, ProfileStatus, VehicleState
from tests.planner.conftest import NET

WEST = "W2C_0>C2E_0"  # the held queue's movement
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
STEPS = 50  # 5 s
HORIZON_S = 30.0
SAMPLE_S = 0.05
GAP_TOL_M = 1e-6  # m: the spacing check's tolerance
DRIFT_M = HELD_SPEED * STEP_S  # m: how far a vehicle falls behind its plan in one step
# updates with a held follower: the cap holds the queue until its leader is re-planned at
# 2.9 s, then the followers' plans are searched again behind the leader's new plan
# (test_leader_replanned.py); before that rule the queue stayed held all 5 s
HELD_UPDATES_MIN = 25
NAMES = ("A", "L", "F")  # the queue: leader, middle, last


@pytest.fixture(scope="module")
def geometry():
    return read_junction(NET, "C", vehicle_width=1.8, lateral_margin=3.7)


def _least_gap(leader, follower, t: float) -> float:
    times = t + np.arange(0.0, HORIZON_S, SAMPLE_S)
    return float(
        np.min(
            leader.trajectory.profile.position(times) - follower.trajectory.profile.position(times)
        )
    )


def queue_updates(geometry, steps: int):
    """The held queue's updates: the crossing streams on their plans, the queue ``NAMES``
    held by the filter to ``HELD_SPEED``; yields ``(t, update, planner, queue)`` per update,
    the first at t = 0 (also test_leader_replanned.py's queue)."""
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
    yield 0.0, planner.update(0.0, streams + queue), planner, queue
    for k in range(1, steps + 1):
        t = STEP_S * k
        plans = planner.plans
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
        yield t, planner.update(t, crossing + queue), planner, queue


def test_a_held_follower_keeps_behind_its_leaders_plan(geometry):
    updates = queue_updates(geometry, STEPS)
    _, _, planner, _ = next(updates)
    west = planner.route(WEST)
    plans = planner.plans
    # the cap holds the whole queue (else this test would check nothing)
    assert all(plans[n].status == ProfileStatus.HOLD for n in NAMES)
    held_updates = 0
    for t, _, _, queue in updates:
        plans = planner.plans
        held = 0
        for leader, follower in (("A", "L"), ("L", "F")):
            if plans[follower].status != ProfileStatus.HOLD:
                continue  # a searched plan: the spacing check's (test_leader_inside_gap.py)
            held += 1
            gap = _least_gap(plans[leader], plans[follower], t)
            assert gap >= QUEUE_GAP_M - GAP_TOL_M, (t, follower)
        held_updates += held > 0
        for state in queue:
            lag = plans[state.vehicle_id].trajectory.profile.position_at(t) - west.to_smooth(
                state.s
            )
            assert abs(lag) <= planner.params.replan_deviation + DRIFT_M, (t, state.vehicle_id)
    assert held_updates >= HELD_UPDATES_MIN  # else the test checks few safe plans
