"""The late-arrival window (``planner.exit_window``) in place of the safe plan of a vehicle
the exit-room rule holds.

The heavy grid with both rules and ``packed_gap`` off (docs/measured.md, "The heavy grid
with the exit-room rule and the standing reservation"): on E12J12_0 ``E12J12__J222E2.2``,
at 7.3 m/s 160 m before J12's entry, was held (its exit lane short of room) with the safe
plan, a constant deceleration to a stop behind its held leader. A safe plan is no crossing
plan: its reservation is a stop that never arrives, so its follower ``E12J12__J022E0.1``
(10.7 m behind at 10.3 m/s, bound for another lane and not held) found no slot behind it
and got the search's best effort, which ignores the leader; the filter was infeasible on
both and SUMO recorded a collision. With the window the held vehicle gets an ordinary
crossing plan that arrives no earlier than ``exit_window`` from now, made again while it
is held, and its follower is searched behind it as behind any leader.

Set-up: the shipped grid3x3 network's J02 (the heavy grid's network), the queue of
test_exit_room.py standing 6.7 m into the left turn's exit lane; the held vehicle turns
left, its follower goes straight on from the same lane.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner import ExitVehicle, ProfileStatus
from planner.parameters import ParameterError, PlannerParams
from planner.scheduler import CrossingPlanner, VehicleState

NET = Path(__file__).resolve().parents[2] / "sumo_scenarios" / "grid3x3" / "grid3x3.net.xml"
LEFT = "S22J02_0>J022J01_0"  # the held vehicle's movement
THROUGH = "S22J02_0>J022J12_0"  # its follower's: another exit lane, not held
EXIT = "J022J01_0"
L_PLUS_GAP = 7.3  # m: vehicle_length + standstill_gap (the defaults)
QUEUE = (6.7 - 2.4 + 2 * L_PLUS_GAP, 6.7 - 2.4 + L_PLUS_GAP, 6.7 - 2.4)
WINDOW = 8.0  # s
SPACING_TOL = 0.05  # m: the spacing check samples every 0.1 s
TOL = 1e-9


def _params(window: float) -> PlannerParams:
    return PlannerParams(exit_room=True, standing_reservation=True, exit_window=window)


@pytest.fixture(scope="module")
def geometry():
    return read_junction(
        NET, "J02", vehicle_width=1.8, lateral_margin=3.7, vehicle_length=4.8,
        reference_to_front=2.4,
    )  # fmt: skip


def _queue():
    return [ExitVehicle(f"Q{i}", EXIT, p, 0.0) for i, p in enumerate(QUEUE)]


def _pair(planner):
    """The held vehicle A 40 m before its entry at 10 m/s, its follower B 10.7 m behind
    at 10.3 m/s (the heavy grid's pair, nearer the junction)."""
    entry = planner.route(LEFT).movement.junction_entry - 2.4
    return [
        VehicleState("A", LEFT, entry - 40.0, 10.0),
        VehicleState("B", THROUGH, entry - 40.0 - 10.7, 10.3),
    ]


def _approach_gap(planner) -> float:
    """Least gap [m] between A's and B's planned reference points while A is before its
    entry (the two share the lane up to it)."""
    a, b = planner.plans["A"], planner.plans["B"]
    route = planner.route(LEFT)
    start = route.to_smooth(route.entry - 2.4)
    times = np.arange(0.0, 40.0, 0.1)
    sa = a.trajectory.profile.position(times)
    sb = b.trajectory.profile.position(times)
    before = sa <= start
    assert before.any()
    return float(np.min((sa - sb)[before]))


def test_the_follower_of_a_held_vehicle_is_searched_behind_its_window(geometry):
    """Regression (the heavy grid's collision, module docstring). With the safe plan
    (``exit_window = 0``) the follower's plan is the best effort and runs through the held
    vehicle's stop; with the window the held vehicle has a crossing plan that arrives no
    earlier than the window, within the planner's deceleration bound, and the follower's
    feasible plan keeps the queue spacing behind it."""
    hold = CrossingPlanner(geometry, _params(0.0))
    update = hold.update(0.0, _pair(hold), exits=_queue())
    assert update.blocked == ("A",)
    assert hold.plans["A"].status == ProfileStatus.HOLD
    assert hold.plans["B"].status == ProfileStatus.INFEASIBLE  # the best effort
    assert _approach_gap(hold) < 0.0  # it drives through the held vehicle

    window = CrossingPlanner(geometry, _params(WINDOW))
    update = window.update(0.0, _pair(window), exits=_queue())
    a, b = window.plans["A"], window.plans["B"]
    assert update.blocked == ("A",)
    assert a.status in (ProfileStatus.OPTIMAL, ProfileStatus.FALLBACK)
    assert a.arrival_time >= WINDOW - TOL
    times = np.arange(0.0, a.arrival_time, 0.05)
    assert a.trajectory.profile.evaluate(times)[2].min() >= window.params.a_min - TOL
    assert b.status in (ProfileStatus.OPTIMAL, ProfileStatus.FALLBACK)
    assert b.arrival_time > a.arrival_time
    assert _approach_gap(window) >= L_PLUS_GAP - SPACING_TOL


def test_a_held_vehicle_waits_before_its_entry_and_crosses_once_the_queue_moves_on(geometry):
    """Closed loop, both vehicles driving their plans at 0.1 s: while the queue stands (25 s)
    the held vehicle's reference never reaches its entry, it gets a new plan only when
    its window is made again (a handful of plan messages, not one per step), the follower
    stays at least the queue spacing behind it on the shared lane, and once the queue is
    gone both cross."""
    planner = CrossingPlanner(geometry, _params(WINDOW))
    routes = {"A": planner.route(LEFT), "B": planner.route(THROUGH)}
    start = routes["A"].to_smooth(routes["A"].entry - 2.4)
    smooth = {s.vehicle_id: routes[s.vehicle_id].to_smooth(s.s) for s in _pair(planner)}
    speed = {s.vehicle_id: s.v for s in _pair(planner)}
    dt, standing, messages, nearest, gaps = 0.1, 25.0, 0, -np.inf, []
    for k in range(700):
        t = k * dt
        states = [
            VehicleState(vid, LEFT if vid == "A" else THROUGH,
                         float(np.interp(x, routes[vid].smooth_s, routes[vid].raw_s)), speed[vid])
            for vid, x in smooth.items()
            if x < routes[vid].to_smooth(routes[vid].exit)
        ]  # fmt: skip
        if not states:
            break
        update = planner.update(t, states, exits=_queue() if t < standing else [])
        messages += len(update.plans)
        if t < standing:
            assert update.blocked == ("A",)
            nearest = max(nearest, smooth["A"])
        if smooth["A"] < start:
            gaps.append(smooth["A"] - smooth["B"])
        for vid in (state.vehicle_id for state in states):
            position, v, _ = planner.plans[vid].trajectory.profile.evaluate(t + dt)
            smooth[vid], speed[vid] = float(position), float(v)
    assert nearest < start
    assert messages <= 12, messages  # 250 steps held
    assert min(gaps) >= L_PLUS_GAP - SPACING_TOL
    assert not states  # both crossed and left the zone


def test_the_window_is_off_by_default_and_refuses_a_negative_length():
    assert PlannerParams().exit_window == 0.0
    with pytest.raises(ParameterError, match="exit_window"):
        PlannerParams(exit_window=-1.0)
