"""The planner's per-update time budget (``PlannerParams.update_budget``).

Past the budget, every vehicle still due a (re-)plan gets the safe plan: constant
deceleration within ``a_min`` to a stop ``HOLD_MARGIN`` before the junction entry, status
``HOLD``, reported in ``PlannerUpdate.overrun``. The first vehicle due is always planned,
so a held vehicle is planned at a later update in its FCFS place.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from planner import CrossingPlanner, ProfileStatus, VehicleState
from planner.scheduler import HOLD_MARGIN
from tests.planner.plans_testlib import assert_same_plans

TINY_BUDGET_S = 1e-12  # any update that plans one vehicle is past it
GENEROUS_BUDGET_S = 1e3  # no update of these tests comes near it
DT_S = 0.1  # the planner's step (dt_sumo)
SAMPLE_S = 0.05  # sampling step of the profile checks
STOP_TOL_M = 1e-9  # slack on "stops before the entry"
ACCEL_TOL = 1e-9  # m/s^2, slack on the braking bound
# one vehicle per approach lane, 60-100 m before the entry at 10-13 m/s: every one can stop
ARRIVALS = (
    ("a", "S2C_1>C2W_1", 90.0, 13.0),
    ("b", "N2C_0>C2S_0", 95.0, 12.0),
    ("c", "E2C_0>C2N_0", 80.0, 11.0),
    ("d", "W2C_1>C2N_1", 70.0, 10.0),
    ("e", "N2C_1>C2E_1", 100.0, 13.0),
)


def _planner(shared_planner: CrossingPlanner, budget: float, clock=None) -> CrossingPlanner:
    params = dataclasses.replace(shared_planner.params, update_budget=budget)
    if clock is None:
        return CrossingPlanner(shared_planner.geometry, params)
    return CrossingPlanner(shared_planner.geometry, params, clock=clock)


def _states(planner: CrossingPlanner, t: float, first: bool) -> list[VehicleState]:
    """Every vehicle where its current plan puts it at ``t`` (perfect tracking)."""
    if first:
        return [VehicleState(v, m, s, speed) for v, m, s, speed in ARRIVALS]
    states = []
    for vid, plan in planner.plans.items():
        s = float(plan.trajectory.arc_length(t))
        states.append(VehicleState(vid, plan.movement_id, s, float(plan.trajectory.speed(t))))
    return states


def _run(planner: CrossingPlanner, steps: int):
    updates = []
    for k in range(steps):
        t = k * DT_S
        updates.append(planner.update(t, _states(planner, t, k == 0)))
    return updates


def test_a_tiny_budget_plans_one_vehicle_and_stops_the_rest_before_the_entry(shared_planner):
    planner = _planner(shared_planner, TINY_BUDGET_S)
    update = planner.update(0.0, [VehicleState(*a) for a in ARRIVALS])
    overrun = update.overrun
    assert overrun is not None
    assert overrun.budget == TINY_BUDGET_S and overrun.elapsed > TINY_BUDGET_S
    assert overrun.scheduled == 1
    assert len(overrun.held) == len(ARRIVALS) - 1 and overrun.kept == ()
    by_id = {p.vehicle_id: p for p in update.plans}
    assert len(by_id) == len(ARRIVALS)
    planned = [p for p in update.plans if p.status != ProfileStatus.HOLD]
    assert len(planned) == 1 and planned[0].vehicle_id not in overrun.held
    a_min = planner.params.a_min
    for vid in overrun.held:
        plan = by_id[vid]
        assert plan.status == ProfileStatus.HOLD and plan.occupancies == ()
        route = planner.routes[plan.movement_id]
        stop = route.entry - planner.params.reference_to_front - HOLD_MARGIN
        times = np.arange(0.0, 60.0, SAMPLE_S)
        s, v, a = plan.trajectory.profile.evaluate(times)
        assert np.all(s <= stop + STOP_TOL_M), vid
        assert np.all(a >= a_min - ACCEL_TOL), vid
        assert np.all(v >= 0.0) and v[-1] == 0.0, vid
        assert s[-1] == pytest.approx(stop, abs=1e-6)  # the stop is at the line, not short


def test_held_vehicles_are_planned_one_per_update_in_fcfs_order(shared_planner):
    planner = _planner(shared_planner, TINY_BUDGET_S)
    updates = _run(planner, len(ARRIVALS) + 1)
    held_counts = [len(u.overrun.held) if u.overrun else 0 for u in updates]
    assert held_counts == [4, 3, 2, 1, 0, 0]
    assert all(p.status != ProfileStatus.HOLD for p in planner.plans.values())
    orders = [p.order for p in sorted(planner.plans.values(), key=lambda p: p.order)]
    assert orders == list(range(len(ARRIVALS)))


def test_a_generous_budget_gives_the_same_plans_bit_for_bit(shared_planner):
    free = _run(_planner(shared_planner, 0.0), 30)
    budgeted = _run(_planner(shared_planner, GENEROUS_BUDGET_S), 30)
    assert all(u.overrun is None for u in budgeted)
    assert_same_plans(free, budgeted)


def test_the_budget_is_measured_on_the_clock_between_vehicles(shared_planner):
    """A clock that advances 1 s at every reading, budget 2.5 s: read at the start, then
    before every vehicle after the first; the reading 3 s past the start is over, so
    three vehicles are planned and the rest held."""
    ticks = iter(range(1000))
    planner = _planner(shared_planner, 2.5, clock=lambda: float(next(ticks)))
    update = planner.update(0.0, [VehicleState(*a) for a in ARRIVALS])
    assert update.overrun is not None
    assert update.overrun.scheduled == 3 and update.overrun.elapsed == 3.0
    assert len(update.overrun.held) == len(ARRIVALS) - 3


def test_a_vehicle_that_cannot_stop_before_the_entry_is_planned_anyway(shared_planner):
    """Over the budget, a newcomer that needs more than |a_min| to stop is scheduled (the
    budget yields to safety) and listed in ``kept``; one that can stop is held."""
    planner = _planner(shared_planner, TINY_BUDGET_S)
    planner.update(0.0, [VehicleState("first", "N2C_0>C2S_0", 95.0, 12.0)])
    start = planner.routes["E2C_0>C2N_0"].entry - planner.params.reference_to_front
    # "first" 10 m off its plan: re-planned first; then the newcomers, nearest first.
    # "close": 13 m/s with 20 m to go needs 4.2 m/s^2 > |a_min| = 3 to stop
    update = planner.update(
        DT_S,
        [
            VehicleState("first", "N2C_0>C2S_0", 85.0, 12.0),
            VehicleState("close", "E2C_0>C2N_0", start - 20.0, 13.0),
            VehicleState("far", "S2C_1>C2W_1", 30.0, 13.0),
        ],
    )
    assert update.overrun is not None
    assert update.overrun.kept == ("close",) and update.overrun.held == ("far",)
    assert update.overrun.scheduled == 2
    statuses = {p.vehicle_id: p.status for p in update.plans}
    assert statuses["close"] != ProfileStatus.HOLD
    assert statuses["far"] == ProfileStatus.HOLD


BEHIND_M = 3.0  # how far the filter held the last vehicle back (replan_deviation is 2 m)
REBASE_TOL_M = 1e-9  # a re-based safe plan starts where its vehicle is


def test_an_already_held_vehicle_off_its_safe_plan_gets_one_from_where_it_is(shared_planner):
    """Past the budget an already held vehicle keeps its safe plan while it is on it, and
    gets a safe plan from its state once it is off it: a kept plan runs on ahead of a
    vehicle the filter holds back (the check cap's case, tests/planner/
    test_search_checks.py, found by four_way at 3500 veh/h, where a 35 m reference lead
    kept the filter infeasible for whole steps)."""
    planner = _planner(shared_planner, TINY_BUDGET_S)
    planner.update(0.0, _states(planner, 0.0, True))
    first = planner.plans
    held = [p for p in first.values() if p.status == ProfileStatus.HOLD]
    last = max(held, key=lambda p: p.order)
    t = DT_S
    states = []
    for vid, plan in first.items():
        s = float(plan.trajectory.arc_length(t)) - (BEHIND_M if plan is last else 0.0)
        states.append(VehicleState(vid, plan.movement_id, s, float(plan.trajectory.speed(t))))
    update = planner.update(t, states)
    assert update.overrun is not None and last.vehicle_id in update.overrun.held
    on_plan = [p for p in held if p is not last and p.vehicle_id in update.overrun.held]
    assert on_plan and all(planner.plans[p.vehicle_id] is p for p in on_plan)
    plan = planner.plans[last.vehicle_id]
    route = planner.routes[plan.movement_id]
    state = next(s for s in states if s.vehicle_id == last.vehicle_id)
    assert plan.status == ProfileStatus.HOLD and plan.revision == last.revision + 1
    s, v, _ = plan.trajectory.profile.evaluate(np.array([t]))
    assert abs(s[0] - route.to_smooth(state.s)) < REBASE_TOL_M
    assert abs(v[0] - state.v) < REBASE_TOL_M
    stop = route.entry - planner.params.reference_to_front - HOLD_MARGIN
    s, _, a = plan.trajectory.profile.evaluate(np.arange(t, t + 60.0, SAMPLE_S))
    assert np.all(s <= stop + STOP_TOL_M) and np.all(a >= planner.params.a_min - ACCEL_TOL)
