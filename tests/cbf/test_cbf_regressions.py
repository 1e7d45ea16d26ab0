"""Regressions from the four_way co-simulation, reproduced without SUMO.

Closed loops with the real tracker and plant (``cbf_scenarios.simulate``):

1. standstill creep: a car nearly at rest inside the barrier, next to a stopped
   automated car on the parallel lane, with its reference far ahead, crept
   towards it through the barrier (4.96 m -> 3.20 m in the co-simulation);
2. lateral excursion: two cars on parallel lanes 3.2 m apart that must stagger
   were steered off their lanes by the filter;
3. passing traffic: two cars on opposing lanes 5.6 m apart braked hard although
   they pass at 5.6 m > d_min + margin.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from cbf_scenarios import Case, simulate

from cbf import FilterStatus

D_MIN_M = 5.0
SPACING_TOL_M = 0.05
LANE_TOL_M = 0.3  # allowed lateral deviation from the lane while staggering
CREEP_TOL_M = 1e-3  # allowed decrease of the distance inside the barrier
RATE_EQ_TOL = 1e-12


def creep_case() -> Case:
    """N_S_0.1 / N_S_1.2 of the four_way run: two southbound lanes at x = -6.0
    and -2.8 m; the ego rolls at 0.1 m/s, 4.9 m from the stopped car ahead-right;
    its reference runs 6 m ahead at 3 m/s (the tracker keeps pushing forward)."""
    return Case(
        "creep",
        np.array([[-6.0, 164.8], [-2.8, 161.1]]),
        np.array([[0.0, -3.0], [0.0, -1e-9]]),
        np.array([200.0, 0.0]),
        40.0,
        np.array([True, True]),
    )


@pytest.fixture(scope="module")
def creep():
    case = creep_case()
    run = simulate(
        case,
        True,
        speed0=np.array([0.1, 0.0]),
        accel0=np.array([-0.05, 0.1]),
        lead=np.array([6.0, 1.5]),
    )
    return case, run


def test_a_car_inside_the_barrier_does_not_creep_towards_its_neighbour(creep):
    _, run = creep
    d = run.distances()[:, 0, 1]
    assert d[0] < D_MIN_M + 0.1  # starts inside the barrier
    # the distance never falls below its start (minus the stopping roll at 0.1 m/s)
    assert d.min() >= d[0] - 0.01
    # and once the car is at rest it holds: no creep at all
    k = int(np.argmax(run.X[:, 0, 3] <= 0.0))
    assert d[k:].min() >= d[k] - CREEP_TOL_M
    # while the pair is inside the barrier the ego never gets going
    inside = d < D_MIN_M + 0.1
    assert run.X[inside, 0, 3].max() <= 0.1 + 1e-9


def test_the_creep_case_has_no_fallback_on_the_held_car(creep):
    _, run = creep
    status = np.array([r.status[0] for r in run.results])
    assert np.count_nonzero(status == FilterStatus.INFEASIBLE) == 0


def parallel_case() -> Case:
    """Eastbound lanes at y = 0 and y = -3.2 m; the car on the right lane starts
    12 m behind and its reference is 3 m/s faster: it would pass side by side."""
    return Case(
        "parallel",
        np.array([[0.0, 0.0], [-12.0, -3.2]]),
        np.array([[10.0, 0.0], [13.0, 0.0]]),
        np.array([250.0, 320.0]),
        8.0,  # later the front car, pushed ahead of its reference by its share,
        # meets the tracker's overshoot behaviour (docs/safety_filter.md, section 9)
        np.array([True, True]),
    )


@pytest.fixture(scope="module")
def parallel():
    case = parallel_case()
    return case, simulate(case, False), simulate(case, True)


def test_parallel_lanes_unfiltered_pass_side_by_side(parallel):
    _, unfiltered, _ = parallel
    assert unfiltered.min_distance() < 3.5


def test_parallel_lanes_stagger_by_braking_and_stay_on_their_lanes(parallel):
    case, _, filtered = parallel
    assert filtered.min_distance() >= D_MIN_M - SPACING_TOL_M
    lateral = filtered.X[:, :, 1] - case.start[None, :, 1]
    assert np.abs(lateral).max() <= LANE_TOL_M


def opposing_case(lateral: float) -> Case:
    """Two cars at 13.5 m/s towards each other (closing 27 m/s), lanes ``lateral`` apart."""
    return Case(
        "opposing",
        np.array([[-100.0, -0.5 * lateral], [100.0, 0.5 * lateral]]),
        np.array([[13.5, 0.0], [-13.5, 0.0]]),
        np.array([300.0, 300.0]),
        14.0,
        np.array([True, True]),
    )


def test_opposing_lanes_pass_without_braking():
    case = opposing_case(5.6)
    run = simulate(case, True)
    assert run.min_distance() >= 5.6 - 0.05
    np.testing.assert_allclose(run.applied, run.nominal, atol=RATE_EQ_TOL, rtol=0.0)
    # both pass at speed
    assert run.X[:, :, 3].min() >= 13.0


def test_head_on_on_one_lane_still_stops():
    case = opposing_case(0.0)
    run = simulate(case, True)
    assert run.min_distance() >= D_MIN_M - SPACING_TOL_M
    assert np.all(run.X[-1, :, 3] <= 0.05)


# --- turning car next to opposing through traffic (four_way, t = 232.8 s) -------------
#
# S_E_0.3 turns right out of S2C_0 at 4.9 m/s while N_S_1.4 comes through on the
# opposing inner lane at 13.9 m/s, 36 m away: their constant-velocity closest approach
# is > d_min (they pass). The heading difference had just left the old cone gate
# (|sin(dpsi)| = 0.1507 > 0.15 rad): the pair switched from the valid cone row
# (h1 = +0.76) to the braking-aware row (h1 = -3.93 m/s), the QP became infeasible
# for both and both fallbacks braked hard (the start of the t >= 233 s jam).
TURN_X = np.array(
    [
        [
            6.5187472082365145,
            -15.098588518465711,
            1.4194762127966152,
            4.925796131837772,
            -0.35683702242310505,
            -0.25408169520355517,
        ],
        [-2.8, 19.703999977032925, -1.5707963267948966, 13.89000000512225, 0.0, 0.0],
    ]
)
TURN_U = np.array([[-0.11691148456474487, -0.15264076796879986], [-1.4e-08, 0.0]])
TURN_PHI = np.array([[-0.19163426892023827, -0.11955102889745368], [-2.3e-08, 0.0]])
NOMINAL_TOL = 1e-9  # the passing pair's output equals its nominal rates


def test_a_turning_car_passing_opposing_traffic_keeps_the_cone_row():
    from cbf import FilterParams, SafetyFilter

    res = SafetyFilter(FilterParams()).filter(TURN_X, TURN_U, TURN_PHI)
    status = [FilterStatus(s) for s in res.status]
    assert FilterStatus.INFEASIBLE not in status
    assert np.all(res.h1[:, 0] > 0.0)
    np.testing.assert_allclose(res.udot, TURN_PHI, atol=NOMINAL_TOL)


# four_way (after the planner's parallel-lane rule), t = 410 s: E_W_1.7 stopped on
# E2C_1 4.81 m ahead-left of the stopped E_N_0.2 on the parallel lane E2C_0, both
# westbound; E_W_1.7 is 2 m behind its plan, its brake released to a = 1.0 m/s^2 and
# its tracker asks for +30 m/s^3. The pair row holds at the nominal rate but not
# within the jerk box (gamma (a_max - a) = 20 m/s^3): INFEASIBLE. The old fallback
# escaped forward only if the row was violated at v = 0 (b > 0), so it braked the
# leader, the one car whose forward motion opens the gap (30 s standstill lock
# at 4.8 m, 301 steps below 5 m).
LOCK_X = np.array(
    [
        [114.2606721916844, 2.799996278510468, 3.141589378304712, 0.0, 0.0, 0.0],
        [117.84515597739099, 6.000090725026396, 3.1415878258599843, 0.0, 0.0, 0.0],
    ]
)
LOCK_U = np.array([[1.0, 1.4420880285642367e-06], [-1.465833987852089e-16, 7.328935620976935e-05]])
LOCK_PHI = np.array([[30.0, 0.0], [0.0, 0.0]])
LOCK_TOP_JERK = 10.0 * (3.0 - 1.0)  # gamma_input (a_max - a) [m/s^3], the box's top
LOCK_RATE_TOL = 1e-9  # m/s^3, returned rate vs the box top (both backends)
REFERENCE_RATE_TOL = 1e-6  # m/s^3, cvxpy + Clarabel vs the exact solver (interior-point tolerance)


def test_a_leader_inside_the_barrier_escapes_forward_when_its_rate_is_out_of_the_box():
    from cbf import FilterParams, SafetyFilter

    res = SafetyFilter(FilterParams()).filter(LOCK_X, LOCK_U, LOCK_PHI)
    assert FilterStatus(res.status[0]) == FilterStatus.INFEASIBLE
    assert res.udot[0, 0] == pytest.approx(LOCK_TOP_JERK, abs=LOCK_RATE_TOL)
    ref = SafetyFilter(FilterParams(), backend="reference").filter(LOCK_X, LOCK_U, LOCK_PHI)
    np.testing.assert_allclose(ref.udot, res.udot, atol=REFERENCE_RATE_TOL)


# four_way (before the planner's parallel-lane rule), t = 392.8 s: E_N_0.2 braking at
# -6 m/s^2 at 4.0 m/s beside the stopped E_W_1.7 on the parallel lane, 4.30 m apart,
# deeper inside than d - z0 = 4.6 m. report.json showed a fallback slack of 2.5e5.
DEEP_X = np.array(
    [
        [
            134.15460884926966,
            6.0004909477440505,
            3.141885323943467,
            4.045730875589007,
            -0.0004887861539507799,
            -0.0003358580404479553,
        ],
        [
            131.28436797535255,
            2.7995454746257304,
            3.1413914611035003,
            0.008810372685001627,
            -1.0281784371400984e-06,
            -6.425605154096376e-07,
        ],
    ]
)
DEEP_U = np.array(
    [
        [-5.999983182773471, -0.00022894549402639145],
        [-0.0032507539714006946, -0.0008750342228814281],
    ]
)
DEEP_PHI = np.array(
    [[-0.00018685807254570364, -3.1548310627760584e-05], [-30.0, -0.03480251506489774]]
)
# a physical row violation: a few times the 60 m/s^3 jerk box (the old value was 1.6e5)
SLACK_PHYSICAL_MAX = 1.0e3  # m/s^3


def test_fallback_slack_deep_inside_the_barrier_is_on_a_physical_scale():
    from cbf import FilterParams, SafetyFilter

    res = SafetyFilter(FilterParams()).filter(DEEP_X, DEEP_U, DEEP_PHI)
    assert FilterStatus(res.status[0]) == FilterStatus.INFEASIBLE
    assert res.distance[0, 0] < FilterParams().d_min + FilterParams().margin - 0.5
    assert 0.0 < res.slack[0] < SLACK_PHYSICAL_MAX


# four_way_mixed seed 3, t = 315.5 s: the automated N_E_1.0 on N2C_1 at 3.51 m/s with the
# automated N_S_1.8 5.12 m behind closing at 0.53 m/s, and the automated N_S_1.7 stopped
# 61.6 m ahead on the same lane. The leader's QP is infeasible (its follower's row needs
# more jerk than gamma (a_max - a) allows). The old fallback braked at full jerk because
# one row (the car far ahead) wanted less jerk, though that row held at either end of
# the box; the follower ran into the braking leader (footprint overlap, 153 steps).
AHEAD_PSI = -0.5 * math.pi
CHAIN_X = np.array(
    [
        [-1.6, 250.0 - 69.86, AHEAD_PSI, 3.51, 0.0, 0.0],
        [-1.6, 250.0 - 64.74, AHEAD_PSI, 4.04, 0.0, 0.0],
        [-1.6, 250.0 - 131.5, AHEAD_PSI, 0.0, 0.0, 0.0],
    ]
)
CHAIN_U = np.array([[1.11, 0.0], [1.50, 0.0], [0.0, 0.0]])
CHAIN_TOP_JERK = 10.0 * (3.0 - 1.11)  # gamma_input (a_max - a) [m/s^3]


@pytest.mark.parametrize("backend", ["fast", "reference"])
def test_a_harmless_car_far_ahead_does_not_turn_the_escape_into_braking(backend):
    from cbf import FilterParams, SafetyFilter

    res = SafetyFilter(FilterParams(), backend=backend).filter(
        CHAIN_X, CHAIN_U, np.zeros((3, 2)), controlled=np.array([0])
    )
    assert FilterStatus(res.status[0]) == FilterStatus.INFEASIBLE
    assert res.udot[0, 0] == pytest.approx(CHAIN_TOP_JERK, abs=LOCK_RATE_TOL)
