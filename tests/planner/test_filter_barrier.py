"""The scheduler checks crossing plans against the barrier in its parameters, not a copy."""

from __future__ import annotations

import re

import numpy as np
import pytest

from planner.errors import ParameterError
from planner.parameters import FilterBarrier, PlannerParams
from planner.scheduler import CrossingPlanner, VehicleState, barrier_violations
from planner.trajectory import Trajectory

SCENARIO_LATERAL_MARGIN_M = 3.7  # the shipped planner.lateral_margin (threshold 5.5 m)
PASS_SPEED_MPS = 13.89  # the scenarios' v_max, the insertion speed
START_S_M = 2.5  # reference point at insertion (2.4 m behind the front)
STRICT_DECEL_MPS2 = 2.5  # a barrier budgeting less braking than the default 4 m/s^2
BARRIER_SAMPLE_S = 0.1  # sampling step of the pair check
HORIZON_S = 40.0  # both vehicles are through the junction well before this
RESTING_GAP_M = 5.2  # between the default d = 5.1 m and a barrier of d = 5.3 m


@pytest.fixture(scope="module")
def geometry():
    from cosim.sumo.junction import read_junction
    from tests.planner.conftest import NET

    return read_junction(NET, "C", vehicle_width=1.8, lateral_margin=SCENARIO_LATERAL_MARGIN_M)


def _motion(trajectory: Trajectory, times: np.ndarray):
    s = trajectory.arc_length(times)
    tangent = trajectory.path.tangent(s)
    heading = tangent / np.hypot(tangent[:, :1], tangent[:, 1:])
    return trajectory.position(times), trajectory.velocity(times), heading


def _perpendicular_pair(geometry, barrier: FilterBarrier):
    """Plans of two through vehicles inserted together on perpendicular approaches."""
    params = PlannerParams(lateral_margin=SCENARIO_LATERAL_MARGIN_M, barrier=barrier)
    planner = CrossingPlanner(geometry, params)
    states = [
        VehicleState("a", "E2C_1>C2W_1", START_S_M, PASS_SPEED_MPS),
        VehicleState("b", "S2C_0>C2N_0", START_S_M, PASS_SPEED_MPS),
    ]
    return {p.vehicle_id: p for p in planner.update(0.0, states).plans}


def _violations(plans, barrier: FilterBarrier) -> int:
    times = np.arange(0.0, HORIZON_S, BARRIER_SAMPLE_S)
    pair = (*_motion(plans["a"].trajectory, times), *_motion(plans["b"].trajectory, times))
    return int(np.count_nonzero(barrier_violations(*pair, barrier)))


def test_the_schedule_follows_the_barrier_it_is_given(geometry):
    """A planner given a barrier that budgets less braking (A = 2.5 m/s^2) schedules the
    second crosser later, and its plans stay inside that barrier, while the default
    planner's plans leave it. Fails if the scheduler checks against a barrier of its own
    (the module constants it had before), whatever PlannerParams.barrier says: then
    `cosim run --set cbf.braking_decel=...` would leave the planner on the old set."""
    strict = FilterBarrier(braking_decel=STRICT_DECEL_MPS2)
    default_plans = _perpendicular_pair(geometry, FilterBarrier())
    strict_plans = _perpendicular_pair(geometry, strict)
    assert _violations(strict_plans, strict) == 0
    assert _violations(default_plans, strict) > 0
    assert strict_plans["b"].arrival_time > default_plans["b"].arrival_time


def test_barrier_violations_use_the_given_distance():
    """Two vehicles at rest 5.2 m apart are inside the default set (d = 5.1 m) and outside
    one with d = 5.3 m (cbf.margin = 0.3). Fails if barrier_violations ignores its
    barrier argument."""
    n = 3
    heading = np.tile([1.0, 0.0], (n, 1))
    still = np.zeros((n, 2))
    a = (still, still, heading)
    b = (np.tile([RESTING_GAP_M, 0.0], (n, 1)), still, heading)
    assert not np.any(barrier_violations(*a, *b))
    assert np.all(barrier_violations(*a, *b, FilterBarrier(distance=5.3)))


@pytest.mark.parametrize(
    ("field", "value"),
    [("distance", 0.0), ("braking_decel", -1.0), ("cone_heading_tol", 2.0), ("offset", np.nan)],
)
def test_bad_barrier_values_are_refused(field: str, value: float):
    """A barrier the filter could not have (d <= 0, A < 0, a cone gate beyond pi/2, NaN)
    is refused by name. Fails if FilterBarrier stops validating its fields."""
    with pytest.raises(ParameterError, match=re.escape(f"FilterBarrier.{field}")):
        FilterBarrier(**{field: value})


def test_planner_params_refuse_a_barrier_of_another_type():
    """Fails if PlannerParams.barrier accepts anything (a dict would fail deep in a run)."""
    with pytest.raises(ParameterError, match=re.escape("PlannerParams.barrier")):
        PlannerParams(barrier={"distance": 5.1})  # type: ignore[arg-type]
