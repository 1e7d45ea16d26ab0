"""The ``phase`` policy (``planner.policy = "phase"``): compatible movements as one group.

Set-up as in test_policy.py (the shipped four_way junction, the scenarios' conflict
threshold, automated vehicles only). The ordering cases put L on W2C_0 (through) and a
conflicting through vehicle B on N2C_0 in the same update, then O on E2C_0 (through,
opposing L: no conflict area between them) seen 0.5 s later. FCFS serves B between L and
O; the phase policy serves O with L, then B.
"""

from __future__ import annotations

import logging

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings

from cosim.scenario.loader import load_scenario
from planner.errors import ParameterError
from planner.parameters import PlannerParams
from planner.policy import PhasePolicy
from planner.scheduler import SPACING_SAMPLE, CrossingPlanner, VehicleState, _Crossers
from planner.scheduler import logger as scheduler_logger
from planner.speed_profile import SpeedProfile
from tests.planner.test_planned_spacing import (
    D_MIN_M,
    SPACING_TOL_M,
    _closest_pairs,
    _pairs_that_can_meet,
    _simulate,
)
from tests.planner.test_policy import (  # noqa: F401  (fixtures)
    THROUGH_N,
    THROUGH_W,
    V_MAX,
    _assert_areas_and_headways,
    _fresh,
    _state,
    arrivals,
    built,
    geometry,
)

CHECK_LEAD_S = 0.5  # s: plans this close to their entry are left out of the audit

THROUGH_E = "E2C_0>C2W_0"
RIGHT_W = "W2C_0>C2S_0"
LEFT_W = "W2C_1>C2N_1"
LEFT_E = "E2C_1>C2S_1"


@pytest.fixture(scope="module")
def phase(built):  # noqa: F811
    return _fresh(built["fcfs"], policy="phase")


def _case(planner: CrossingPlanner, opposing: int = 1) -> dict[str, float]:
    """L (W through) and B (N through) at t = 0, then O<k> (E through) every 0.5 s, 25 m
    apart. Returns every vehicle's final planned arrival [s]."""
    planner.update(
        0.0,
        [VehicleState("L", THROUGH_W, 150.0, V_MAX), VehicleState("B", THROUGH_N, 140.0, V_MAX)],
    )
    t = 0.0
    for k in range(opposing):
        t += 0.5
        states = [_state(planner, vid, t) for vid in planner.plans]
        states.append(VehicleState(f"O{k}", THROUGH_E, 150.0 - 25.0 * k + 6.9 * t, V_MAX))
        planner.update(t, states)
    return {vid: plan.arrival_time for vid, plan in planner.plans.items()}


def test_compatibility_comes_from_the_conflict_areas(phase):
    """Opposing throughs and a through with the right turn of its own lane are compatible;
    a through and the crossing through, or a left turn and the opposing through, are not."""
    policy = PhasePolicy(phase.params)
    routes = phase.routes
    assert policy.compatible(routes, THROUGH_W, THROUGH_E)
    assert policy.compatible(routes, THROUGH_W, RIGHT_W)  # same incoming lane: followers
    assert policy.compatible(routes, LEFT_W, LEFT_E)
    assert not policy.compatible(routes, THROUGH_W, THROUGH_N)
    assert not policy.compatible(routes, LEFT_W, THROUGH_E)


def test_fcfs_serves_the_crossing_stream_between_opposing_vehicles(built):  # noqa: F811
    arrival = _case(_fresh(built["fcfs"]))
    assert arrival["L"] < arrival["B"] < arrival["O0"]


def test_phase_serves_the_opposing_vehicle_with_its_group(phase):
    """O0 joins L's group (no conflict area with W through), so it crosses before B, who
    was re-planned once behind it; every check of the scheduler still holds."""
    planner = _fresh(phase)
    arrival = _case(planner)
    assert arrival["L"] < arrival["B"] and arrival["O0"] < arrival["B"], arrival
    assert planner.plans["B"].revision >= 1
    _assert_areas_and_headways(planner, list(planner.plans.values()))


def test_phase_size_cap_bounds_how_many_pass(phase):
    """``phase_size = 2``: L and O0 form the group, O1.. open a later group behind B."""
    planner = _fresh(phase, phase_size=2)
    arrival = _case(planner, opposing=4)
    passed = [v for v in arrival if v.startswith("O") and arrival[v] < arrival["B"]]
    assert passed == ["O0"], arrival


def test_phase_window_caps_the_wait(phase):
    """``phase_window`` shorter than O0's lag behind L: O0 cannot join, FCFS order."""
    planner = _fresh(phase, phase_window=0.2)
    arrival = _case(planner)
    assert arrival["L"] < arrival["B"] < arrival["O0"], arrival


def test_phase_never_serves_a_vehicle_before_its_leader_on_the_lane(phase):
    """A W through F behind a W right turn R on the same lane, a conflicting N through B
    seen with R: F may join R's group only behind R (the spacing check plans against
    leaders only), so the lane order is kept."""
    planner = _fresh(phase)
    planner.update(
        0.0, [VehicleState("R", RIGHT_W, 150.0, V_MAX), VehicleState("B", THROUGH_N, 140.0, V_MAX)]
    )
    states = [_state(planner, vid, 0.5) for vid in planner.plans]
    states.append(VehicleState("F", THROUGH_W, 130.0, V_MAX))
    planner.update(0.5, states)
    arrival = {vid: plan.arrival_time for vid, plan in planner.plans.items()}
    assert arrival["R"] < arrival["F"], arrival
    _assert_areas_and_headways(planner, list(planner.plans.values()))


@settings(max_examples=15, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(arrivals=arrivals)
def test_phase_plans_keep_areas_headways_and_d_min(phase, arrivals):
    """Random arrivals under the phase policy, perfect tracking: conflict areas, same-lane
    headways and d_min hold as under FCFS (the policy only orders)."""
    planner = _fresh(phase)
    run = _simulate(planner, arrivals)
    finals = [history[-1] for history in run.history.values()]
    _assert_areas_and_headways(planner, finals)
    close = [
        c
        for c in _closest_pairs(run, _pairs_that_can_meet(planner))
        if c[0] < D_MIN_M - SPACING_TOL_M
    ]
    assert not close, close


@pytest.mark.parametrize(
    ("changes", "named"),
    [
        ({"policy": "phases"}, "fcfs, platoon, phase"),
        ({"phase_size": 0}, "phase_size = 0: expected an integer >= 1"),
        ({"phase_size": 1.5}, "phase_size = 1.5: expected an integer >= 1"),
        ({"phase_window": 0.0}, "phase_window"),
    ],
)
def test_bad_phase_parameters_are_named(changes, named):
    with pytest.raises(ParameterError, match=named):
        PlannerParams(**changes)


def test_phase_is_selectable_in_scenario_toml():
    scenario = load_scenario("four_way_dense", {"planner.policy": "phase", "planner.phase_size": 5})
    assert scenario.planner.policy == "phase"
    assert scenario.planner.phase_size == 5


def test_phase_does_not_pass_a_vehicle_that_cannot_give_up_its_slot(phase):
    """With B within its braking distance + ``phase_margin`` of its entry when O0 is seen
    (a margin of 100 m: B is ~90 m out at 13.89 m/s), O0 is not placed ahead of B and B
    keeps its first plan: a re-plan there would need more braking than it has (the
    co-simulation's story: docs/efficiency.md, "The phase policy")."""
    planner = _fresh(phase, phase_margin=100.0)
    route = planner.routes[THROUGH_N]
    assert route.entry - planner.params.reference_to_front - 140.0 < 100.0 + V_MAX**2 / 6.0
    arrival = _case(planner)
    assert arrival["L"] < arrival["B"] < arrival["O0"], arrival
    assert planner.plans["B"].revision == 0


def _inconsistent(planner: CrossingPlanner, t: float, skip: set[str]) -> list[str]:
    """Plans with an approach left that fail the spacing or barrier check against every
    other current plan (as perfect tracking has them at ``t``); the plans of ``skip`` are
    neither checked nor checked against."""
    plans = {vid: plan for vid, plan in planner.plans.items() if vid not in skip}
    smooth = {vid: float(p.trajectory.arc_length(t)) for vid, p in plans.items()}
    slots = {vid: planner._slot(p, smooth[vid]) for vid, p in plans.items()}
    bad = []
    for vid, plan in plans.items():
        if plan.arrival_time <= t + CHECK_LEAD_S:
            continue
        others = [slot for other, slot in slots.items() if other != vid]
        profile = plan.trajectory.profile
        k = int(np.searchsorted(profile.breaks, plan.arrival_time - 1e-9))
        approach = SpeedProfile(profile.breaks[: k + 1], profile.coefficients[:, :k])
        route = planner.routes[plan.movement_id]
        # the spacing grid t + k SPACING_SAMPLE ends one sample past the arrival, where the
        # approach is extrapolated and the leader may be on another movement: kept short of
        # it, since this grid is not the one the plan was checked on
        spacing = planner._spacing_ok(
            route, smooth[vid], approach, others, t, plan.arrival_time - SPACING_SAMPLE
        )
        crossers = _Crossers(planner, route, others, t)
        barrier = planner._barrier_ok(
            t, route, plan.arrival_time, plan.crossing_speed, approach, crossers
        )
        if not (spacing and barrier):
            bad.append(vid)
    return bad


@settings(
    max_examples=15, deadline=None, derandomize=True, suppress_health_check=[HealthCheck.too_slow]
)
@given(arrivals=arrivals)
def test_phase_plans_agree_with_each_other_after_every_update(phase, arrivals):
    """After every update each plan passes the spacing and barrier checks against every
    other plan, not only against those it was scheduled after: a vehicle re-planned ahead
    of open plans made against its old plan has them re-checked (``recheck_behind``).
    Best efforts (no feasible slot: they ignore the checks by design, and are logged) are
    left out, and so are the checks against them."""
    planner = _fresh(phase)
    found: list[tuple[float, list[str]]] = []
    update = planner.update
    best_effort: set[tuple[str, int]] = set()  # plans that ignore the checks by design
    logged: list[str] = []

    class _Log(logging.Handler):
        def emit(self, record: logging.LogRecord) -> None:
            if "best effort" in record.getMessage():
                logged.append(str(record.args[0]))  # type: ignore[index]

    def audited(t, automated, human=()):
        logged.clear()
        result = update(t, automated, human)
        best_effort.update(
            (p.vehicle_id, p.revision) for p in result.plans if p.vehicle_id in logged
        )
        skip = {v for v, p in planner.plans.items() if (v, p.revision) in best_effort}
        bad = _inconsistent(planner, t, skip)
        if bad:
            found.append((t, bad))
        return result

    handler = _Log()
    scheduler_logger.addHandler(handler)
    level = scheduler_logger.level
    scheduler_logger.setLevel(logging.INFO)
    planner.update = audited  # type: ignore[method-assign]
    try:
        _simulate(planner, arrivals)
    finally:
        scheduler_logger.removeHandler(handler)
        scheduler_logger.setLevel(level)
    assert not found, found
