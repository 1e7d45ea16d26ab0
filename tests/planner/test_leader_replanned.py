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
from planner.scheduler import ProfileStatus
from tests.planner.conftest import NET
from tests.planner.test_held_queue import (
    GAP_TOL_M,
    NAMES,
    QUEUE_GAP_M,
    STEPS,  # 5 s: the leader is re-planned at 2.9 s
    queue_updates,
)

SAFE_STEPS = 75  # 7.5 s: the last vehicle finds no slot behind its leader at 7.1 s
SAMPLE_S = 0.05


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
    """The held queue of test_held_queue.py; yields (t, update, plans) per update after the
    first."""
    for t, update, planner, _ in itertools.islice(queue_updates(geometry, steps), 1, None):
        yield t, update, planner.plans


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
