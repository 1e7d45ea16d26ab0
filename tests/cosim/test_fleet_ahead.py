"""The tracker's reference is never far behind the vehicle (``hold_reference_ahead``).

A vehicle the safety filter pushes ahead of its plan had its NR reference behind it;
aiming at a point behind steered it round until it left its lane (four_way_mixed
600 s, t = 336-340 s). The clamp moves the substep references forward to at most
``AHEAD_CAP`` behind the predicted position; the step's reported reference is kept.
"""

from __future__ import annotations

import math

import numpy as np

from cbf import FilterParams, SafetyFilter
from cosim.control.fleet import AHEAD_CAP, Fleet, Snapshot, Vehicle, hold_reference_ahead
from tests.cosim.test_fleet_speedpath import DT_CTRL_S, DT_SUMO_S, SUBSTEPS, line, snapshot
from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, TrackerParams

HORIZON_S = 0.3
EXACT_TOL_M = 1e-9
LANE_KEEP_TOL_M = 0.05  # m: lateral error while the vehicle falls back onto its plan
CONVERGED_M = 0.05  # m: back on the plan
CONVERGE_S = 6.0
# the incident's scene: the automated vehicle creeps along its plan at 0.4 m/s, a
# SUMO-driven one starts 7.7 m behind on the parallel lane (3.2 m beside) and
# accelerates at 2.6 m/s^2 to 12 m/s; the filter escapes forward at full acceleration
CREEP_MPS = 0.4
HUMAN_GAP_M = 7.7
LANE_OFFSET_M = 3.2
HUMAN_ACCEL = 2.6
HUMAN_TOP_MPS = 12.0
ESCAPE_S = 4.0
PUSHED_AHEAD_M = 1.5  # the vehicle got at least this far ahead of its plan (the situation)


def _arrays(ahead_m: float, speed: float = 10.0, lateral_m: float = 0.2):
    n = SUBSTEPS
    times = np.arange(n + 1) * DT_CTRL_S
    R = np.zeros((1, n + 1, 2))
    R[0, :, 0] = speed * (times + HORIZON_S)
    R[0, :, 1] = lateral_m
    R[0, n, 0] = speed * times[n]
    Rdot = np.zeros((1, n + 1, 2))
    Rdot[0, :, 0] = speed
    X = np.zeros((1, 6))
    X[0, 0] = ahead_m
    X[0, 3] = speed
    return X, R, Rdot


def test_far_ahead_the_substep_references_move_up_to_the_cap():
    X, R, Rdot = _arrays(ahead_m=2.0)
    before = R.copy()
    hold_reference_ahead(X, R, Rdot, HORIZON_S, np.zeros(1))
    predicted = X[0, 0] + X[0, 3] * HORIZON_S
    assert (
        predicted - R[0, 0, 0] == AHEAD_CAP or abs(predicted - R[0, 0, 0] - AHEAD_CAP) < EXACT_TOL_M
    )
    assert np.allclose(R[0, :-1, 0] - before[0, :-1, 0], 2.0 - AHEAD_CAP, atol=EXACT_TOL_M)
    assert np.array_equal(R[0, :, 1], before[0, :, 1]), "the lateral reference is kept"
    assert np.array_equal(R[0, -1], before[0, -1]), "the reported reference is kept"


def test_behind_or_near_nothing_moves():
    for ahead in (-2.0, 0.5 * AHEAD_CAP):
        X, R, Rdot = _arrays(ahead_m=ahead)
        before = R.copy()
        hold_reference_ahead(X, R, Rdot, HORIZON_S, np.zeros(1))
        assert np.array_equal(R, before), ahead


def test_a_reference_at_rest_moves_along_its_path_heading():
    X, R, Rdot = _arrays(ahead_m=2.0, speed=0.0)
    X[0, 3] = 0.0
    before = R.copy()
    hold_reference_ahead(X, R, Rdot, HORIZON_S, np.zeros(1))
    assert np.allclose(R[0, :-1, 0] - before[0, :-1, 0], 2.0 - AHEAD_CAP, atol=EXACT_TOL_M)


def test_a_vehicle_ahead_of_its_plan_falls_back_onto_it_in_its_lane():
    """3 m ahead with a 0.05 rad heading error: it slows onto the plan and keeps its lane."""
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TrackerParams(horizon=HORIZON_S, alpha=20.0), InputLimits())
    fleet = Fleet(kernel, None, DT_CTRL_S, SUBSTEPS)
    trajectory = line(0.0, 0.0, 0.0, 10.0)
    X0 = np.array([3.0, 0.0, 0.05, 10.0, 0.0, 0.0])
    fleet.add(Vehicle("a", X0, np.zeros(2), np.zeros(2), trajectory, 0))
    steps = round(CONVERGE_S / DT_SUMO_S)
    worst_lateral = 0.0
    for k in range(steps):
        (s,) = fleet.step(k * DT_SUMO_S, Snapshot.empty())
        worst_lateral = max(worst_lateral, abs(s.error[1]))
    assert worst_lateral <= LANE_KEEP_TOL_M + 3.0 * math.sin(0.05)
    assert s.error[0] <= CONVERGED_M


def test_pushed_ahead_by_the_filter_it_keeps_its_lane():
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TrackerParams(horizon=HORIZON_S, alpha=20.0), InputLimits())
    fleet = Fleet(kernel, SafetyFilter(FilterParams()), DT_CTRL_S, SUBSTEPS)
    trajectory = line(0.0, 0.0, 0.0, CREEP_MPS, duration=60.0)
    X0 = np.array([0.0, 0.0, 0.0, CREEP_MPS, 0.0, 0.0])
    fleet.add(Vehicle("a", X0, np.zeros(2), np.zeros(2), trajectory, 0))
    hx, hv = -HUMAN_GAP_M, CREEP_MPS
    worst_lateral, most_ahead = 0.0, 0.0
    for k in range(round(ESCAPE_S / DT_SUMO_S)):
        accel = HUMAN_ACCEL if hv < HUMAN_TOP_MPS else 0.0
        human = (np.array([hx, -LANE_OFFSET_M, 0.0, hv, 0.0, 0.0]), np.array([accel, 0.0]))
        ego = fleet.vehicles["a"]
        world = snapshot({"a": (ego.X.copy(), ego.U.copy()), "h": human}, {"a"})
        (s,) = fleet.step(k * DT_SUMO_S, world)
        hx += hv * DT_SUMO_S + 0.5 * accel * DT_SUMO_S**2
        hv = min(HUMAN_TOP_MPS, hv + accel * DT_SUMO_S)
        worst_lateral = max(worst_lateral, abs(s.error[1]))
        most_ahead = max(most_ahead, s.error[2])
    assert most_ahead >= PUSHED_AHEAD_M, "the filter pushed the vehicle ahead of its plan"
    assert worst_lateral <= LANE_KEEP_TOL_M  # without the clamp: 11 m, heading 2.65 rad
