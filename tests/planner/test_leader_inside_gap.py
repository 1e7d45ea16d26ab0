"""A follower already inside the standstill gap of its leader is planned not to close in.

The heavy grid (docs/measured.md, "The heavy grid, 240 s"): in a queue the
safety filter packs to its 5.1 m (d_min + margin), the planner's spacing check asked
``vehicle_length + standstill_gap`` = 7.3 m from the first sample on, so no candidate of a
follower re-planned 5.1 m behind its leader passed, and the search gave its best effort,
which ignores the leader: its plan closed to 1.7 m of the leader's, the filter braked both
at its limits (infeasible rows on both) and they stopped 4.95 m apart (a following
episode, N02J20__J012S1.1 and W22J20__J102W1.0 at 183.7 s). With ``planner.packed_gap``
(off by default: docs/measured.md) a leader's plan already closer than the gap asks what
there is now, less the braking to its speed, so the follower's plan keeps it; off, the
follower's plan is main's.

Set-up: the shipped four_way junction, the default planner settings; three vehicles from
the north cross first, so the leader on the west approach 20 m before the entry at 4 m/s
slows for them; its follower 5.1 m behind at the same speed. Before the fix the follower's
plan came to 4.70 m of the leader's (below the 5 m spec).
"""

from __future__ import annotations

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner.parameters import PlannerParams
from planner.scheduler import CrossingPlanner, VehicleState
from tests.planner.conftest import NET

WEST = "W2C_0>C2E_0"  # the leader's and the follower's through movement
NORTH = "N2C_0>C2S_0"  # the crossing stream served first
GAP_M = 5.1  # m: the filter's packed gap (d_min 5 + margin 0.1), inside 7.3 m
SPEED = 4.0  # m/s, leader and follower
LEADER_BEFORE_ENTRY_M = 20.0
SAMPLE_S = 0.05  # s
HORIZON_S = 40.0  # s: past both arrivals
GAP_TOL_M = 1e-6  # m: the plans keep the gap there is (the spacing check's tolerance)


@pytest.fixture(scope="module")
def geometry():
    return read_junction(NET, "C", vehicle_width=1.8, lateral_margin=3.7)


def _plans(geometry, gap: float, follower_speed: float, packed_gap: bool = True):
    planner = CrossingPlanner(geometry, PlannerParams(packed_gap=packed_gap))
    entry = planner.route(WEST).entry
    states = [VehicleState(f"X{i}", NORTH, entry - 8.0 - 8.0 * i, 8.0) for i in range(3)]
    lead = entry - LEADER_BEFORE_ENTRY_M
    states += [
        VehicleState("L", WEST, lead, SPEED),
        VehicleState("F", WEST, lead - gap, follower_speed),
    ]
    planner.update(0.0, states)
    return planner.plans


def _least_gap(plans) -> float:
    t = np.arange(0.0, HORIZON_S, SAMPLE_S)
    leader = plans["L"].trajectory.profile.position(t)
    follower = plans["F"].trajectory.profile.position(t)
    return float(np.min(leader - follower))


def test_a_follower_packed_inside_the_gap_keeps_the_gap_it_has(geometry):
    plans = _plans(geometry, GAP_M, SPEED)
    assert plans["L"].delay > 0.0  # the leader slows for the crossing stream
    assert _least_gap(plans) >= GAP_M - GAP_TOL_M


def test_off_by_default_the_packed_follower_gets_mains_best_effort(geometry):
    """The default keeps main's plans: the follower's best effort closes below 5 m."""
    assert not PlannerParams().packed_gap
    plans = _plans(geometry, GAP_M, SPEED, packed_gap=False)
    assert _least_gap(plans) < 5.0


def test_a_follower_outside_the_gap_keeps_the_standstill_gap(geometry):
    """The usual case is as before: 7.3 m (vehicle_length + standstill_gap) kept."""
    params = PlannerParams()
    standstill = params.vehicle_length + params.standstill_gap
    plans = _plans(geometry, standstill + 1.0, SPEED)
    assert _least_gap(plans) >= standstill - GAP_TOL_M
