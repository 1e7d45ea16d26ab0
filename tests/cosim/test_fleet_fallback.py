"""A neighbour whose filter took the fallback gets no share of a pair row.

The pair row between two automated vehicles is split by authority (docs/safety_filter.md
section 5): each takes its share and counts on the other for the rest. A vehicle squeezed
between a follower and its own leader goes INFEASIBLE and its fallback brakes at full
jerk, so it does not take its share; in four_way_mixed (seeds 1 and 3) the follower
behind it then stopped 4.90-4.96 m away (before the seen-copy rule of section 5). The
sim marks such vehicles in ``World.fallback`` (their last step took the fallback) and
fleets treat them as not cooperating: the follower takes the whole correction, as behind
a SUMO-driven car.

The scene: an automated leader the fleet knows only through the snapshot (another
fleet's vehicle) brakes at 4 m/s^2 from 10 m/s, 9 m ahead of the fleet's follower,
which tracks a constant 10 m/s reference.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cbf import FilterParams, SafetyFilter
from cosim.bus import messages as msg
from cosim.control.fleet import Fleet, Snapshot, Vehicle, extrapolate, straight_trajectory
from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, TrackerParams

DT_CTRL_S = 0.01
SUBSTEPS = 10
DT_SUMO_S = DT_CTRL_S * SUBSTEPS
SPEED_MPS = 10.0
GAP_M = 9.0
LEADER_DECEL = -4.0  # m/s^2, held until the leader stops
STEPS = 40  # 4 s: both at rest by then
D_MIN_M = FilterParams().d_min
# the follower alone keeps the barrier's d_min + margin up to the plant's overshoot
# (docs/safety_filter.md section 9: "up to 0.05 m inside the barrier's 5.1 m")
OVERSHOOT_TOL_M = 0.05
# how much harder (more negative jerk) the follower must brake in the first step its
# filter acts when it takes the whole correction rather than its authority share [m/s^3]
FIRST_STEP_JERK_GAIN = 1.0
# how much closer the follower ends behind the unflagged leader than behind the flagged one [m]
FLAG_GAIN_M = 0.02


def make_fleet() -> Fleet:
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TrackerParams(horizon=0.3, alpha=20.0), InputLimits())
    fleet = Fleet(kernel, SafetyFilter(FilterParams()), DT_CTRL_S, SUBSTEPS)
    X0 = np.array([0.0, 0.0, 0.0, SPEED_MPS, 0.0, 0.0])
    plan = straight_trajectory(SPEED_MPS, duration=20.0)
    fleet.add(Vehicle("follower", X0, np.zeros(2), np.zeros(2), plan, 0))
    return fleet


def leader_at(k: int) -> tuple[np.ndarray, np.ndarray]:
    """The leader's state after k SUMO steps of braking at LEADER_DECEL (then at rest)."""
    X0 = np.array([[GAP_M, 0.0, 0.0, SPEED_MPS, 0.0, 0.0]])
    U0 = np.array([[LEADER_DECEL, 0.0]])
    X = extrapolate(X0, U0, k * DT_SUMO_S)[0]
    U = np.array([LEADER_DECEL if X[3] > 0.0 else 0.0, 0.0])
    return X, U


def drive(flag_fallback: bool):
    """Follower's steps and the gap after each; the leader flagged in World.fallback or not."""
    fleet = make_fleet()
    steps, gaps = [], []
    for k in range(STEPS):
        XL, UL = leader_at(k)
        Xf = fleet.vehicles["follower"]
        world = Snapshot(
            np.array([Xf.X, XL]),
            np.array([Xf.U, UL]),
            np.array([True, True]),
            {"follower": 0, "leader": 1},
            np.array([False, flag_fallback]) if flag_fallback else None,
        )
        (step,) = fleet.step(k * DT_SUMO_S, world)
        steps.append(step)
        XL1, _ = leader_at(k + 1)
        gaps.append(math.hypot(XL1[0] - step.X[0], XL1[1] - step.X[1]))
    return steps, np.array(gaps)


def test_a_follower_behind_a_leader_in_the_fallback_takes_the_whole_correction() -> None:
    shared, shared_gaps = drive(flag_fallback=False)
    alone, alone_gaps = drive(flag_fallback=True)
    first = next(k for k, s in enumerate(shared) if s.active)
    assert alone[first].active
    # the leader flagged: the follower brakes harder from the first step its filter acts
    assert alone[first].udot[0] <= shared[first].udot[0] - FIRST_STEP_JERK_GAIN
    # and keeps d_min + margin alone; counting on a leader that never helps ends closer.
    # Since each vehicle owns all of its deviation from the copy others see
    # (docs/safety_filter.md section 5), what is left of the leader's share here is small:
    # 5.31 against 5.36 m (before that rule: 4.94 m)
    assert alone_gaps.min() >= D_MIN_M + FilterParams().margin - OVERSHOOT_TOL_M
    assert shared_gaps.min() <= alone_gaps.min() - FLAG_GAIN_M


def test_snapshot_cooperative_is_automated_without_the_fallback() -> None:
    automated = np.array([True, True, False])
    plain = Snapshot(np.zeros((3, 6)), np.zeros((3, 2)), automated, {})
    assert plain.cooperative.tolist() == [True, True, False]
    flagged = Snapshot(np.zeros((3, 6)), np.zeros((3, 2)), automated, {}, np.array([1, 0, 0], bool))
    assert flagged.cooperative.tolist() == [False, True, False]


def world(n: int, fallback: list[bool]) -> msg.World:
    return msg.World(
        schema=msg.SCHEMA,
        run="r",
        step=3,
        t=0.3,
        ids=[f"v{i}" for i in range(n)],
        automated=msg.pack([True] * n, msg.FLAG),
        controlled=msg.pack([True] * n, msg.FLAG),
        X=msg.pack([0.0] * (6 * n)),
        U=msg.pack([0.0] * (2 * n)),
        movement=[""] * n,
        s=msg.pack([math.nan] * n),
        fallback=msg.pack(fallback, msg.FLAG),
    )


def test_world_fallback_is_empty_or_one_flag_per_vehicle() -> None:
    decoded = msg.decode(msg.World, msg.encode(world(2, [False, True])))
    assert msg.flags(decoded.fallback).tolist() == [False, True]
    assert msg.decode(msg.World, msg.encode(world(2, []))).fallback == b""
    with pytest.raises(ValueError, match="fallback"):
        world(2, [True])
