"""The scheduler checks crossing plans against the barrier in its parameters, not a copy."""

from __future__ import annotations

import math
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


PLANT_DT_S = 1e-3  # s: integration step of the plant to its steady turn
STEADY_S = 8.0  # s: the lateral transients (time constant about 0.1 s) are over long before
SIDESLIP_TOL_RAD = 2e-3  # the steady state's model against the plant: a few percent of beta


@pytest.mark.parametrize(("speed", "steer"), [(8.43, 0.18), (6.2, 0.28), (13.89, 0.04)])
def test_the_sideslip_model_is_the_plants_steady_turn(speed, steer) -> None:
    """The body heading the planner gates on trails the path tangent by the plant's own
    steady-state sideslip: the shipped four_way plant (tracker.bicycle, linear tyres)
    held at a constant steering angle settles into a turn whose velocity direction at the
    centre of gravity leads the heading by ``kappa (lr - m lf v^2 / (Cr L))``. Fails if
    the model's sign or its speed term is wrong (at 8.43 m/s the speed term is a third
    of beta)."""
    from cosim.scenario.loader import load_scenario, sideslip_of
    from tracker.bicycle import dynamics

    plant = load_scenario("four_way").plant
    barrier = FilterBarrier(**sideslip_of(plant))
    x = np.array([0.0, 0.0, 0.0, speed, 0.0, 0.0])
    u = np.array([0.0, steer])
    for _ in range(round(STEADY_S / PLANT_DT_S)):  # RK4, a = 0 holds vx up to omega vy
        k1 = dynamics(x, u, plant)
        k2 = dynamics(x + 0.5 * PLANT_DT_S * k1, u, plant)
        k3 = dynamics(x + 0.5 * PLANT_DT_S * k2, u, plant)
        k4 = dynamics(x + PLANT_DT_S * k3, u, plant)
        x = x + PLANT_DT_S / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4)
    vx, vy, omega = x[3], x[4], x[5]
    v = math.hypot(vx, vy)
    kappa = omega / v  # the velocity direction turns at omega in a steady turn
    beta = math.atan2(vy, vx)
    model = kappa * (barrier.sideslip_length - barrier.sideslip_understeer * v * v)
    assert beta > 0.0  # a left turn: the velocity points left of the body
    assert model == pytest.approx(beta, abs=SIDESLIP_TOL_RAD)


# four_way, demand seed 3 (1000 veh/h), t = 53.1 s, from the run's record: the plans of
# the left turn S_W_1.0 and of W_E_0.0 approaching eastbound on W2C_0 beside the left
# turn's exit lane (reference positions; velocities by central differences over 0.2 s).
LEFT_MOVEMENT = "S2C_1>C2W_1"
LEFT_S_M = 245.115  # raw arc length of the reference point on its movement
LEFT_REF_M = (-1.8149, -5.4099)
LEFT_REF_V = (-4.8192, 6.9067)  # 8.42 m/s, tangent at 124.9 degrees
THROUGH_REF_M = (-41.8214, -4.8)
THROUGH_REF_V = (10.4329, 0.0)
RECORDED_LAG_DEG = 4.1  # the recorded body heading 120.8 degrees against the tangent
LAG_TOL_DEG = 1.0  # the steady-state model against a turn still tightening


def test_a_turning_vehicle_is_gated_on_its_body_heading(geometry) -> None:
    """four_way, demand seed 3 (``cosim baseline four_way --demand 1000 --demand-seed 3``,
    main 3280767): the safety filter braked the left turn S_W_1.0 mid-turn at 8.43 m/s
    (10 of 10 substeps infeasible at t = 53.0 s, -4.5 m/s^2) and W_E_0.0 behind it. On
    the two plans the braking-aware barrier h1 fell below 0 at t = 53.1 s (-0.5 m/s),
    the sample at which the left turn's path tangent (124.9 degrees against the other's 0)
    had just entered the opposing cone's 1.0 rad gate, so the planner took the cone there
    and accepted the pair. The filter gates on the body heading, which trails the tangent
    by the sideslip (120.8 degrees recorded): for the filter the gate was still shut and
    the braking row acted. With the body heading the planner's check rejects that sample.
    Fails if the gate is taken on the tangent again, or the sideslip's sign is turned."""
    from cosim.scenario.loader import load_scenario, sideslip_of
    from planner.scheduler import body_headings

    vehicle = load_scenario("four_way").predictor
    barrier = FilterBarrier(distance=5.1, **sideslip_of(vehicle))
    route = CrossingPlanner(geometry, PlannerParams(lateral_margin=3.7)).route(LEFT_MOVEMENT)
    p_a, v_a = np.array([LEFT_REF_M]), np.array([LEFT_REF_V])
    p_b, v_b = np.array([THROUGH_REF_M]), np.array([THROUGH_REF_V])
    speed = np.hypot(v_a[:, 0], v_a[:, 1])
    e_a = v_a / speed[:, None]
    e_b = v_b / np.hypot(v_b[:, 0], v_b[:, 1])[:, None]
    s = np.array([route.to_smooth(LEFT_S_M)])
    body = body_headings(route.path, s, e_a, speed, barrier)
    lag = math.degrees(math.atan2(e_a[0, 1], e_a[0, 0]) - math.atan2(body[0, 1], body[0, 0]))
    assert lag == pytest.approx(RECORDED_LAG_DEG, abs=LAG_TOL_DEG)
    assert not barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, barrier)[0]
    assert barrier_violations(p_a, v_a, body, p_b, v_b, e_b, barrier)[0]
