"""A junction lets a vehicle cross only while its exit lane has room for it (exit room),
and nobody through the conflict areas a vehicle stands in (the standing reservation).

The heavy grid with ``planner.packed_gap`` (docs/measured.md, "The heavy grid, 240 s"):
the queue of J01 stood on J02's exit lane J022J01_0 (the first car 6.7 m in, all at
rest). J02's planner still let ``S22J02__J002W0.0`` cross onto it: a plan past the
junction's entry is free flow (crossing, exit ramp, tail), and the vehicles on the exit
lane belong to the next junction's planner, which J02's never saw. It stopped inside J02
(``:J02_8_0``) behind the queue, held there by the filter, while J02 planned it as leaving
and let ``S02J00__J222E2.1`` cross past it: 2.60 m, 18 footprint-overlap steps. With
``planner.exit_room`` (off by default: docs/measured.md) the planner node passes every
vehicle on a junction's outgoing lanes (``update(exits=...)``), and a vehicle whose exit
lane has no room for it to stand clear of the junction, behind that queue and the vehicles
of the junction bound for the lane ahead of it, gets the safe plan (stop before the entry)
until there is room.

The same pair also shows the second rule, the standing reservation
(``planner.standing_reservation``): standing in J02, S22J02__J002W0.0 was "already
crossing" (planned at ``max(v, 1 m/s)``), a plan that said it would leave its area with
J012J02_0>J022J12_0, and J02 placed the crosser's slot after that. While a vehicle stands
inside the junction nobody is scheduled through the areas it is in.

Set-up: the shipped grid3x3 network's J02 (the heavy grid's network is the same grid),
default planner settings with both rules on; the vehicles come from S2 and turn left onto J022J01_0.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner import ExitVehicle, ProfileStatus, ScheduleError
from planner.parameters import PlannerParams as _Params
from planner.scheduler import CrossingPlanner, VehicleState

NET = Path(__file__).resolve().parents[2] / "sumo_scenarios" / "grid3x3" / "grid3x3.net.xml"
LEFT = "S22J02_0>J022J01_0"  # the held vehicle's movement (S22J02__J002W0.0's at J02)
EXIT = "J022J01_0"
OTHER_EXIT = "J022J12_0"  # S22J02_0's through movement leaves here
L_PLUS_GAP = 7.3  # m: vehicle_length + standstill_gap (the defaults)
# reference points of a queue standing packed from 6.7 m in (the front of the last car)
QUEUE = (6.7 - 2.4 + 2 * L_PLUS_GAP, 6.7 - 2.4 + L_PLUS_GAP, 6.7 - 2.4)
TOL = 1e-9


def PlannerParams(**changes):  # the rules under test on (both are off by default)
    return _Params(**{"exit_room": True, "standing_reservation": True, **changes})


@pytest.fixture(scope="module")
def geometry():
    return read_junction(
        NET,
        "J02",
        vehicle_width=1.8,
        lateral_margin=3.7,
        vehicle_length=4.8,
        reference_to_front=2.4,
    )


def _standing(positions, lane=EXIT, v=0.0):
    return [ExitVehicle(f"Q{i}", lane, p, v) for i, p in enumerate(positions)]


def _stop(plan) -> float:
    profile = plan.trajectory.profile
    return profile.position_at(profile.end)


def test_a_vehicle_is_held_before_its_entry_while_its_exit_lane_is_full(geometry):
    """The spillback: the queue stands 6.7 m into the exit lane, so the vehicle stops
    before the junction instead of getting a crossing plan (main's plan, with no exits)."""
    planner = CrossingPlanner(geometry, PlannerParams())
    route = planner.route(LEFT)
    start = route.entry - 2.4
    state = VehicleState("A", LEFT, route.movement.junction_entry - 2.4 - 60.0, 10.0)
    update = planner.update(0.0, [state], exits=_standing(QUEUE))
    plan = planner.plans["A"]
    assert update.blocked == ("A",)
    assert plan.status == ProfileStatus.HOLD
    assert _stop(plan) <= start + TOL
    # main's rule: the same vehicle crosses onto the standing queue
    free = CrossingPlanner(geometry, PlannerParams())
    free.update(0.0, [state])
    assert free.plans["A"].status != ProfileStatus.HOLD
    assert free.plans["A"].arrival_time < 10.0


def test_the_held_vehicle_keeps_its_plan_and_crosses_once_the_queue_moves_on(geometry):
    """Held, the same plan object while it follows it (no plan message at every step);
    with the queue gone it gets a crossing plan at the next update."""
    planner = CrossingPlanner(geometry, PlannerParams())
    route = planner.route(LEFT)
    s0 = route.movement.junction_entry - 2.4 - 60.0
    planner.update(0.0, [VehicleState("A", LEFT, s0, 10.0)], exits=_standing(QUEUE))
    held = planner.plans["A"]
    smooth, v, _ = held.trajectory.profile.evaluate(0.1)
    s1 = float(np.interp(float(smooth), route.smooth_s, route.raw_s))  # on its plan
    state = VehicleState("A", LEFT, s1, float(v))
    again = planner.update(0.1, [state], exits=_standing(QUEUE))
    assert again.plans == () and again.blocked == ("A",)
    assert planner.plans["A"] is held
    gone = planner.update(0.2, [state], exits=[])
    assert gone.blocked == ()
    assert planner.plans["A"].status != ProfileStatus.HOLD


def test_the_room_counts_the_vehicles_bound_for_the_lane_ahead(geometry):
    """One car standing 15 m in leaves room for one more: the first of two vehicles
    bound for the lane crosses, the second is held."""
    planner = CrossingPlanner(geometry, PlannerParams())
    entry = planner.route(LEFT).movement.junction_entry - 2.4
    states = [
        VehicleState("A", LEFT, entry - 40.0, 10.0),
        VehicleState("B", LEFT, entry - 60.0, 10.0),
    ]
    update = planner.update(0.0, states, exits=_standing([15.0]))
    assert update.blocked == ("B",)
    assert planner.plans["A"].status != ProfileStatus.HOLD
    assert planner.plans["B"].status == ProfileStatus.HOLD


def test_a_queue_on_another_exit_lane_holds_nobody(geometry):
    """Only the vehicle's own exit lane counts: the same queue on the through movement's
    exit lane leaves the left turn's plan as without exits, bit for bit."""
    states = [VehicleState("A", LEFT, 150.0, 10.0)]
    with_exits = CrossingPlanner(geometry, PlannerParams())
    with_exits.update(0.0, states, exits=_standing(QUEUE, lane=OTHER_EXIT))
    without = CrossingPlanner(geometry, PlannerParams())
    without.update(0.0, states)
    a, b = with_exits.plans["A"], without.plans["A"]
    assert a.arrival_time == b.arrival_time
    assert np.array_equal(a.trajectory.profile.coefficients, b.trajectory.profile.coefficients)


def test_moving_traffic_ahead_of_any_queue_leaves_room(geometry):
    """Vehicles leaving at speed do not count (free flow: the shipped demands); the same
    cars at rest do."""
    planner = CrossingPlanner(geometry, PlannerParams())
    state = VehicleState("A", LEFT, 150.0, 10.0)
    moving = planner.update(0.0, [state], exits=_standing(QUEUE, v=10.0))
    assert moving.blocked == ()
    off = CrossingPlanner(geometry, PlannerParams(exit_room=False))
    assert off.update(0.0, [state], exits=_standing(QUEUE)).blocked == ()


def test_both_rules_are_off_by_default():
    """Off by default: on the heavy grid the exit-room rule's abrupt holds ran a follower
    into its leader (docs/measured.md, "The heavy grid, 240 s")."""
    assert not _Params().exit_room and not _Params().standing_reservation


def test_an_exit_vehicle_on_a_lane_the_junction_does_not_leave_by_is_refused(geometry):
    planner = CrossingPlanner(geometry, PlannerParams())
    with pytest.raises(ScheduleError, match=r"J012J02_0.*expected an outgoing lane of junction"):
        planner.update(0.0, [], exits=[ExitVehicle("Q", "J012J02_0", 10.0, 0.0)])
    with pytest.raises(ScheduleError, match="position"):
        ExitVehicle("Q", EXIT, float("nan"), 0.0)


# -- the standing reservation ------------------------------------------------------------

CROSSER = "J012J02_0>J022J12_0"  # S02J00__J222E2.1's movement at J02
AREA = f"{CROSSER}|{LEFT}"  # their crossing area: the last 15 m of the left turn
CLEAR = "J122J02_0>J022E0_0"  # a movement sharing no area the stander is in


def _raw(route, smooth: float) -> float:
    return float(np.interp(smooth, route.smooth_s, route.raw_s))


def _stander(planner, v=0.0):
    """S22J02__J002W0.0: at rest in its left turn, its front 3 m before the exit."""
    route = planner.route(LEFT)
    assert AREA in route.conflicts
    return VehicleState("S", LEFT, _raw(route, route.exit - 3.0 - 2.4), v)


def test_nobody_is_scheduled_through_the_area_a_vehicle_stands_in(geometry):
    """The spillback's pair: with S22J02__J002W0.0 standing inside J02 its "already
    crossing" plan (1 m/s) said it would leave, and J02 let S02J00__J222E2.1 cross
    through their area. With the standing reservation the crosser holds before its entry;
    with it off it gets main's crossing plan."""
    on = CrossingPlanner(geometry, PlannerParams())
    crosser = VehicleState("C", CROSSER, on.route(CROSSER).entry - 2.4 - 40.0, 10.0)
    update = on.update(0.0, [_stander(on), crosser])
    assert update.standing == ("C",)
    assert on.plans["C"].status == ProfileStatus.HOLD
    assert _stop(on.plans["C"]) <= on.route(CROSSER).entry - 2.4 + TOL
    off = CrossingPlanner(geometry, PlannerParams(standing_reservation=False))
    off.update(0.0, [_stander(off), crosser])
    assert off.plans["C"].status != ProfileStatus.HOLD
    assert math.isfinite(off.plans["C"].arrival_time)


def test_the_standing_reservation_holds_only_the_areas_it_is_in_and_ends_when_it_moves(
    geometry,
):
    planner = CrossingPlanner(geometry, PlannerParams())
    clear = VehicleState("K", CLEAR, planner.route(CLEAR).entry - 2.4 - 40.0, 10.0)
    assert planner.update(0.0, [_stander(planner), clear]).standing == ()
    assert planner.plans["K"].status != ProfileStatus.HOLD
    moving = CrossingPlanner(geometry, PlannerParams())
    crosser = VehicleState("C", CROSSER, moving.route(CROSSER).entry - 2.4 - 40.0, 10.0)
    assert moving.update(0.0, [_stander(moving, v=2.0), crosser]).standing == ()
    assert moving.plans["C"].status != ProfileStatus.HOLD
