"""The blocked search (issue 19): a slot search no candidate can pass tries none.

The heavy grid (docs/measured.md, "The slot searches in queues, cut exactly"): the safety
filter packs queues to its 5.1 m (d_min + margin) where the planner's spacing check asks
``vehicle_length + standstill_gap`` = 7.3 m from the first sample on, so a follower
re-planned in such a queue failed every candidate at the first sample: 4 crossing speeds
x 80 candidate arrivals x up to 13 approaches, 4160 spacing checks, before its best effort
(the first candidate at the top speed). On the grid's recorded snapshots (120 s) 311 of
the 1427 searches gave their best effort, 300 of them failing every check at the first
sample; they made 792 517 of the 807 196 spacing checks and most of the searches' CPU
time. The bound (``CrossingPlanner._search_blocked``) proves from the leaders' samples that every
approach fails within the first candidate's samples and returns the first candidate at
once. It rests on the approaches' floor (``approach_floor``: every approach starts at the
vehicle's position exactly, at a speed within ``START_SPEED_MARGIN`` of its own, and brakes
no harder than ``a_min``), which the first test holds the profile makers to; the others hold
the plans to the reference's (``incremental=False``, which tries every candidate) bit for bit
on packed queues, and keep the bound out of the cap's allowance (the cap counts the checks).
"""

from __future__ import annotations

import math
import random
from dataclasses import replace

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from planner import check_kernels
from planner.parameters import PlannerParams
from planner.scheduler import (
    SPACING_SAMPLE,
    CrossingPlanner,
    VehicleState,
    approach_floor,
)
from planner.speed_profile import (
    Bounds,
    ProfileStatus,
    plan_profile,
    stop_and_go_profiles,
)
from tests.planner.test_barrier_batch import _revisions
from tests.planner.test_policy import shipped_geometry

SEEDS = range(8)  # random packed queues
UPDATES = 6  # per case: the first plans everyone, the others re-plan lagging vehicles
STEP_S = 0.5  # s between updates
LAG_M = (2.2, 4.0)  # m: a held vehicle's lag behind its plan (replan_deviation is 2 m)
GAPS_M = (4.6, 9.5)  # m: bumper-to-reference gaps in a queue, around 7.3 m
PARAMS = PlannerParams()
BOUNDS = Bounds(PARAMS.v_max, PARAMS.a_min, PARAMS.a_max)
_speed = st.one_of(
    st.just(0.0),
    st.floats(0.0, 1e-8),  # at rest but for a rounding: the approach may start at rest
    st.floats(0.0, PARAMS.v_max),
)


@settings(max_examples=400, deadline=None)
@given(
    t0=st.floats(-1e3, 1e5),
    s0=st.floats(-50.0, 500.0),
    v0=_speed,
    duration=st.floats(0.05, 130.0),
    distance=st.floats(0.0, 300.0),
    v1=st.floats(1.0, PARAMS.v_max),
    stop=st.one_of(st.just(float("inf")), st.floats(-5.0, 300.0)),
)
def test_every_approach_stays_above_the_floor_the_bound_reads(
    t0, s0, v0, duration, distance, v1, stop
):
    """What ``_search_blocked`` reads: on the spacing check's samples (to a sample past the
    arrival), every approach a search checks (the candidate's profile and its stop-and-wait
    alternatives) is at or above :func:`approach_floor` in position and speed, in the
    compiled loops and in numpy, and at its first sample exactly at ``s0``. Held with no
    slack beyond the floor's own (``POSITION_SLACK`` is the bound's further margin)."""
    t1 = t0 + duration
    if not t1 > t0:
        return
    result = plan_profile(t0, s0, v0, t1, s0 + distance, v1, BOUNDS, s0 + stop)
    approaches = [] if result.status == ProfileStatus.INFEASIBLE else [result]
    approaches += list(stop_and_go_profiles(t0, s0, v0, t1, s0 + distance, v1, BOUNDS, s0 + stop))
    n = math.ceil((t1 - t0) / SPACING_SAMPLE - 1e-9) + 2
    times = t0 + SPACING_SAMPLE * np.arange(n)
    low_position, low_speed = approach_floor(s0, v0, times - t0, BOUNDS)
    for approach in approaches:
        profile = approach.profile
        s, v, _ = profile.evaluate(times)
        compiled = check_kernels.profile_samples(times, profile.breaks, profile.coefficients)
        for position, speed in ((s, v), compiled):
            assert position[0] == s0, (position[0], s0)
            assert np.all(position >= low_position), (np.min(position - low_position), profile)
            assert np.all(speed >= low_speed), (np.min(speed - low_speed), profile)


class _Counting(CrossingPlanner):
    """The planner under test, counting the searches the bound decided and the others."""

    blocked = 0
    searched = 0

    def _search_blocked(self, t, s, v, t_a, leaders) -> bool:
        verdict = super()._search_blocked(t, s, v, t_a, leaders)
        if verdict:
            type(self).blocked += 1
        elif leaders.profiles:
            type(self).searched += 1
        return verdict


def _raw(route, smooth: float) -> float:
    return float(np.interp(smooth, route.smooth_s, route.raw_s))


def _queues(planner: CrossingPlanner, rng: random.Random) -> list[VehicleState]:
    """Queues on every incoming lane, packed around the spacing check's 7.3 m, moving
    slowly or at rest (some at a speed of a rounding above rest)."""
    lanes: dict[str, list[str]] = {}
    for mid, route in sorted(planner.routes.items()):
        lanes.setdefault(route.movement.incoming.id, []).append(mid)
    states = []
    for lane, movements in lanes.items():
        s = planner.routes[movements[0]].entry - rng.uniform(3.0, 25.0)
        for i in range(rng.randint(1, 5)):
            v = rng.choice((0.0, 1e-10, rng.uniform(0.0, 3.0), rng.uniform(3.0, 9.0)))
            mid = rng.choice(movements)
            states.append(VehicleState(f"{lane}.{i}", mid, _raw(planner.routes[mid], s), v))
            s -= rng.uniform(*GAPS_M)
    return states


def _run(planner: CrossingPlanner, seed: int) -> tuple[list[tuple], int]:
    """Plans of a packed start, then updates where the filter holds some vehicles back
    (``LAG_M`` behind their plans: re-planned inside the packed queue); the revisions and
    the checks the searches spent."""
    rng = random.Random(seed)
    states = _queues(planner, rng)
    history: dict[str, list] = {}
    checks = 0
    t = 0.0
    for k in range(UPDATES):
        update = planner.update(t, states)
        checks += planner.counts.checks
        for plan in update.plans:
            history.setdefault(plan.vehicle_id, []).append(plan)
        t = round(t + STEP_S, 6)
        moved = []
        for state in states:
            plan = history[state.vehicle_id][-1]
            route = planner.routes[plan.movement_id]
            s, v, _ = plan.trajectory.profile.evaluate(t)
            s, v = float(s), max(float(v), 0.0)
            if k % 2 == 0 and rng.random() < 0.4:
                s -= rng.uniform(*LAG_M)  # held back by the filter behind its leader
                v *= rng.uniform(0.0, 0.5)
            if s < route.exit:
                moved.append(VehicleState(state.vehicle_id, plan.movement_id, _raw(route, s), v))
        states = moved

    class _Runs:
        pass

    run = _Runs()
    run.history = history  # type: ignore[attr-defined]
    return _revisions(run), checks


@pytest.fixture(scope="module")
def geometry():
    return shipped_geometry()


def test_blocked_searches_give_the_references_plans_bit_for_bit(geometry):
    _Counting.blocked = _Counting.searched = 0
    spent = reference_spent = 0
    for seed in SEEDS:
        fast, checks = _run(_Counting(geometry, replace(PARAMS)), seed)
        reference, reference_checks = _run(
            CrossingPlanner(geometry, replace(PARAMS), incremental=False), seed
        )
        assert len(fast) == len(reference), seed
        for a, b in zip(fast, reference, strict=True):
            assert a == b, (seed, a[:8], b[:8])
        spent += checks
        reference_spent += reference_checks
    # both outcomes of the bound, many times: packed followers and free ones
    assert _Counting.blocked >= 20 and _Counting.searched >= 20
    # the checks the blocked searches did not make (4160 at most each)
    assert spent < reference_spent


class _Allowance(CrossingPlanner):
    """Counts the searches under a finite allowance of checks that the leaders' first
    sample blocks, and whether the bound decided any of them."""

    under_allowance = 0
    decided_under_allowance = 0

    def _search_blocked(self, t, s, v, t_a, leaders) -> bool:
        verdict = super()._search_blocked(t, s, v, t_a, leaders)
        if math.isfinite(self._checks_left):
            n = math.ceil((t_a - t) / SPACING_SAMPLE - 1e-9) + 1
            if leaders.blocked(s, v, n, self.bounds, self._closing_scale):
                type(self).under_allowance += 1
                type(self).decided_under_allowance += verdict
        return verdict


def test_the_bound_stays_out_of_the_cap_s_allowance(geometry):
    """With ``search_checks`` on, a search spends checks the cap counts (and holds the
    vehicle when they run out), so under an allowance the bound is off and the blocked
    searches make their checks; the plans are the reference's. (A vehicle that cannot stop
    is searched to the end with no allowance, the pool already spent: the bound may
    decide that search.)"""
    _Allowance.under_allowance = _Allowance.decided_under_allowance = 0
    params = replace(PARAMS, search_checks=30)
    for seed in SEEDS[:3]:
        fast, _ = _run(_Allowance(geometry, params), seed)
        reference, _ = _run(CrossingPlanner(geometry, replace(params), incremental=False), seed)
        assert fast == reference, seed
    assert _Allowance.under_allowance > 0 and _Allowance.decided_under_allowance == 0
