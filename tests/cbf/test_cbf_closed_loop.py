"""Closed loops with the real tracker (FleetKernel) and plant, no SUMO.

Each case is run twice: without the filter it violates the 5 m spacing (so the
test proves the filter's effect), with the filter it keeps it, and the filter is
inactive (output equals the tracker's nominal rate) while the vehicles are far
apart. "Reach the goal or stop safely": at the end every vehicle is within
``GOAL_TOL_M`` of its goal or at rest.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from cbf_scenarios import CASES, head_on, simulate

from cbf import FilterStatus

D_MIN_M = 5.0
SPACING_TOL_M = 0.05  # allowed undershoot of d_min in closed loop (model mismatch)
GOAL_TOL_M = 2.0  # distance to the goal counted as "reached"
STOP_SPEED_TOL_MPS = 0.05  # speed counted as "at rest"
BRAKE_BUDGET_MPS2 = 4.0  # FilterParams.braking_decel
FAR_MARGIN_M = 25.0  # "far": every pair has this much room beyond its braking distance [m]
RATE_EQ_TOL = 1e-12  # equality of filtered and nominal rates [m/s^3, rad/s]
MAX_INFEASIBLE_STEPS = 0  # vehicle-steps with the fallback per case (was 37-46 % at rest)
LONG_HOLD_S = 60.0  # a long head-on run: the held pair must not creep
CREEP_TOL_M = 1e-3  # allowed change of the held distance over the long run [m]
STANDSTILL_MPS = 0.1  # FilterParams.standstill_speed


@pytest.fixture(scope="module", params=CASES, ids=lambda mk: mk.__name__)
def runs(request):
    case = request.param()
    return case, simulate(case, use_filter=False), simulate(case, use_filter=True)


def test_without_filter_the_spacing_is_violated(runs):
    _, unfiltered, _ = runs
    assert unfiltered.min_distance() < D_MIN_M - 1.0


def test_with_filter_the_spacing_is_kept(runs):
    _, _, filtered = runs
    assert filtered.min_distance() >= D_MIN_M - SPACING_TOL_M


def test_vehicles_reach_their_goals_or_stop_safely(runs):
    case, _, filtered = runs
    tracked = np.flatnonzero(case.tracked)
    final = filtered.X[-1, tracked]
    at_goal = np.linalg.norm(final[:, :2] - case.goal()[tracked], axis=1) <= GOAL_TOL_M
    at_rest = np.abs(final[:, 3]) <= STOP_SPEED_TOL_MPS
    assert np.all(at_goal | at_rest)
    assert np.isfinite(filtered.X).all()


def test_filter_is_inactive_while_far_apart(runs):
    case, _, filtered = runs
    X = filtered.X[:-1]
    c, s = np.cos(X[..., 2]), np.sin(X[..., 2])
    vel = np.stack([c * X[..., 3] - s * X[..., 4], s * X[..., 3] + c * X[..., 4]], axis=-1)
    dp = X[:, :, None, :2] - X[:, None, :, :2]
    dv = vel[:, :, None] - vel[:, None, :]
    r = np.linalg.norm(dp, axis=-1)
    n = case.n
    r[:, np.arange(n), np.arange(n)] = np.inf
    closing = np.maximum(-(dp * dv).sum(axis=-1) / r, 0.0)
    room = r - D_MIN_M - closing**2 / (2 * BRAKE_BUDGET_MPS2)
    far = room.reshape(room.shape[0], -1).min(axis=1) > FAR_MARGIN_M
    assert far[:50].all()  # every case starts far apart
    approach = np.cumprod(far).astype(bool)  # far, before the first encounter
    for k in np.flatnonzero(approach):
        res = filtered.results[k]
        assert np.all(res.status == FilterStatus.INACTIVE)
        assert np.abs(res.udot - filtered.nominal[k]).max() <= RATE_EQ_TOL
    k_spacing = filtered.results[0].neighbours.shape[1]
    for k in np.flatnonzero(far):  # later far phases: input barriers may act, spacing not
        assert not filtered.results[k].active[:, :k_spacing].any()


def test_filter_acts_and_reports(runs):
    _, _, filtered = runs
    statuses = np.concatenate([r.status for r in filtered.results])
    assert np.count_nonzero(statuses == FilterStatus.ACTIVE) > 0
    assert np.count_nonzero(statuses == FilterStatus.INVALID_INPUT) == 0
    for r in filtered.results:
        assert np.isfinite(r.udot).all() and np.isfinite(r.slack).all()


def test_no_fallback_in_closed_loop_and_waiting_is_hold(runs):
    """Waiting at rest inside the barrier is HOLD (counted apart), never INFEASIBLE."""
    case, _, filtered = runs
    tracked = np.flatnonzero(case.tracked)
    statuses = np.concatenate([r.status for r in filtered.results])
    assert np.count_nonzero(statuses == FilterStatus.INFEASIBLE) <= MAX_INFEASIBLE_STEPS
    for k, r in enumerate(filtered.results):
        held = tracked[r.status == FilterStatus.HOLD]
        # HOLD only for cars at (or within standstill_speed of) rest, braking
        assert np.all(filtered.X[k, held, 3] <= STANDSTILL_MPS)
        assert np.all(filtered.U[k, held, 0] < 0.0)
        assert np.all(r.slack == 0.0)


def test_a_held_pair_does_not_creep():
    """Regression: two cars stopped head-on chattered near vx = 0 and crept to 4.95 m.

    Each car's model counted the other's braking at a few mm/s as reversing, so
    each in turn accelerated; over 80 s the gap shrank from 5.10 m to 4.95 m.
    """
    case = dataclasses.replace(head_on(), duration=LONG_HOLD_S)
    run = simulate(case, use_filter=True)
    d = run.distances()[:, 0, 1]
    assert d.min() >= D_MIN_M - SPACING_TOL_M
    settled = run.t >= LONG_HOLD_S / 2
    assert d[settled].max() - d[settled].min() <= CREEP_TOL_M
