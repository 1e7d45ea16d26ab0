"""Zone membership (cosim/runtime/zone.py): where a vehicle is, and who controls it.

Plain values only: a synthetic junction (runtime_testlib), no SUMO, no bus.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest
from runtime_testlib import APPROACH_M, junction

from cosim.runtime.roster import FleetRoster
from cosim.runtime.zone import (
    END_MARGIN_M,
    Fallback,
    Handover,
    Join,
    Release,
    ZoneLocator,
    ZoneMembership,
    ZoneVehicle,
)

RADIUS_M = 50.0  # zone start before the junction entry (front bumper)
RELEASE_M = 20.0  # zone end after the junction exit (reference point)
FRONT_M = 1.0  # reference point to front bumper
ARC_TOL_M = 1e-9  # arc lengths are sums of a few lane lengths: exact to rounding
EDGE_M = 1e-6  # a step across a zone boundary

GEOMETRY = junction()
STRAIGHT = GEOMETRY.movement("W_0>E_0")
LEFT = GEOMETRY.movement("W_0>N_0")
ZONE_START_S = APPROACH_M - RADIUS_M - FRONT_M  # reference point's s where the zone starts
ZONE_END_S = STRAIGHT.junction_exit + RELEASE_M


def locator(release: float = RELEASE_M) -> ZoneLocator:
    return ZoneLocator(GEOMETRY, RADIUS_M, release, FRONT_M)


def roster(*fleets: str, unresponsive: tuple[str, ...] = ()) -> FleetRoster:
    r = FleetRoster()
    r.liveliness([(f, True) for f in fleets], lambda fleet: [])
    r.unresponsive.update(unresponsive)
    return r


def vehicle(vid: str, **changes: Any) -> ZoneVehicle:
    """An automated, uncontrolled vehicle inside the zone on the straight movement."""
    inside = ZoneVehicle(vid, True, False, False, "", STRAIGHT, ZONE_START_S + 10.0, True)
    return inside._replace(**changes)


# --- where: movement, arc length, zone ------------------------------------------------
def test_a_controlled_vehicle_keeps_its_movement() -> None:
    """Breaks if a controlled vehicle's movement is looked up again: its route says left
    here, so it would switch to the left turn mid-plan."""
    zone = locator()
    route = ("W", "N")
    assert zone.movement(route, "W_0", STRAIGHT, fixed=True) is STRAIGHT
    assert zone.movement(route, "W_0", STRAIGHT, fixed=False) is LEFT


def test_the_movement_follows_the_route_ahead_and_survives_an_unknown_lane() -> None:
    """Breaks if the route ahead is not what decides between the two movements from W_0,
    or if a lane on no movement (SUMO's lane off the path) forgets the known movement."""
    zone = locator()
    assert zone.movement(("W", "E"), "W_0", None, fixed=False) is STRAIGHT
    assert zone.movement(("S", "W", "N"), "W_0", None, fixed=False) is LEFT
    assert zone.movement(("W", "N"), "X_0", STRAIGHT, fixed=False) is STRAIGHT
    assert zone.movement(("W", "N"), "X_0", None, fixed=False) is None


def test_arc_length_on_the_path_and_projected_off_it() -> None:
    """Breaks if the front-to-reference offset is not subtracted on the path, or if a
    lane off the path (GeometryError) is not replaced by the projection of the centre."""
    zone = locator()
    xy = np.array([-20.0, 3.0])  # 80 m along the approach, 3 m to the side
    assert zone.arc_length(STRAIGHT, "W_0", 50.0, xy) == pytest.approx(
        50.0 - FRONT_M, abs=ARC_TOL_M
    )
    assert zone.arc_length(STRAIGHT, "X_0", 50.0, xy) == pytest.approx(80.0, abs=ARC_TOL_M)


def test_the_zone_spans_radius_before_entry_to_release_after_exit() -> None:
    """Breaks if the start is measured at the reference point instead of the front
    bumper, or if either end moves."""
    zone = locator()
    assert not zone.contains(STRAIGHT, ZONE_START_S - EDGE_M)
    assert zone.contains(STRAIGHT, ZONE_START_S)
    assert zone.contains(STRAIGHT, ZONE_END_S)
    assert not zone.contains(STRAIGHT, ZONE_END_S + EDGE_M)


def test_the_zone_ends_before_the_exit_lane_does() -> None:
    """Breaks if a long release distance lets the zone reach the end of the exit lane
    (a vehicle placed there by moveToXY would never arrive)."""
    zone = locator(release=1000.0)
    end = STRAIGHT.length - FRONT_M - END_MARGIN_M
    assert zone.contains(STRAIGHT, end)
    assert not zone.contains(STRAIGHT, end + EDGE_M)


# --- who: joins ------------------------------------------------------------------------
def test_a_vehicle_entering_the_zone_joins_the_least_loaded_fleet() -> None:
    """Breaks if the assignment ignores the load."""
    changes = ZoneMembership(roster("fleet-1", "fleet-2")).decide(
        [vehicle("a")], {"fleet-1": 2, "fleet-2": 1}, {}
    )
    assert changes.changes == (Join("a", STRAIGHT.id, "fleet-2"),)
    assert changes.controlled == (True,)
    assert changes.movement == (STRAIGHT.id,)


def test_equal_loads_go_to_the_fleet_seen_first() -> None:
    """Breaks if ties are broken by name (fleet-a sorts first but appeared second)."""
    changes = ZoneMembership(roster("fleet-b", "fleet-a")).decide([vehicle("a")], {}, {})
    assert changes.joins == (Join("a", STRAIGHT.id, "fleet-b"),)


def test_each_join_counts_in_the_load_the_next_one_sees() -> None:
    """Breaks if the load is taken once per step: both would go to fleet-1."""
    changes = ZoneMembership(roster("fleet-1", "fleet-2")).decide(
        [vehicle("a"), vehicle("b"), vehicle("c")], {}, {}
    )
    assert [j.fleet for j in changes.joins] == ["fleet-1", "fleet-2", "fleet-1"]


def test_unresponsive_fleets_take_no_vehicle_and_without_a_fleet_nothing_joins() -> None:
    """Breaks if an unresponsive fleet is assigned, or if a vehicle is marked controlled
    (or put in the planner's scope) without a fleet."""
    one = ZoneMembership(roster("fleet-1", "fleet-2", unresponsive=("fleet-1",)))
    assert one.decide([vehicle("a")], {}, {}).joins[0].fleet == "fleet-2"
    none = ZoneMembership(roster("fleet-1", unresponsive=("fleet-1",))).decide(
        [vehicle("a")], {}, {}
    )
    assert none.changes == ()
    assert none.controlled == (False,)
    assert none.movement == ("",)
    assert math.isnan(none.s[0])


def test_only_never_controlled_automated_vehicles_inside_the_zone_join() -> None:
    """Breaks if a released vehicle rejoins, a SUMO-driven one is taken, or one outside
    the zone joins; the SUMO-driven one in the zone stays in the planner's scope."""
    s = ZONE_START_S + 5.0
    changes = ZoneMembership(roster("fleet-1")).decide(
        [
            vehicle("released", released=True),
            vehicle("human", automated=False, s=s),
            vehicle("outside", in_zone=False, s=ZONE_START_S - 5.0),
        ],
        {},
        {},
    )
    assert changes.changes == ()
    assert changes.movement == ("", STRAIGHT.id, "")
    assert changes.s[1] == s


# --- who: releases ----------------------------------------------------------------------
def test_a_controlled_vehicle_past_the_zone_is_released_and_frees_its_fleet() -> None:
    """Breaks if a vehicle out of the zone past the entry stays controlled, if one out
    of the zone before the entry is released, or if the release does not free a slot of
    its fleet for a vehicle joining later in the same step (without it, the tie would go
    to fleet-1, seen first)."""
    past = ZONE_END_S + 1.0
    changes = ZoneMembership(roster("fleet-1", "fleet-2")).decide(
        [
            vehicle("a", controlled=True, fleet="fleet-2", in_zone=False, s=past),
            vehicle("b", controlled=True, fleet="fleet-1", in_zone=False, s=ZONE_START_S - 1.0),
            vehicle("c"),
        ],
        {"fleet-1": 1, "fleet-2": 1},
        {},
    )
    assert changes.changes == (Release("a", past), Join("c", STRAIGHT.id, "fleet-2"))
    assert changes.releases == (Release("a", past),)
    assert changes.controlled == (False, True, True)
    assert changes.movement == ("", "", STRAIGHT.id)


# --- who: handovers and fallbacks -------------------------------------------------------
def test_a_pending_vehicle_goes_to_another_fleet_or_back_to_its_own_if_alone() -> None:
    """Breaks if a handover may pick the fleet the vehicle leaves while another is usable,
    or refuses it when it is the only usable one; the pending table is left to the caller."""
    pending = {"a": "no valid state from fleet-1 at step 3"}
    two = ZoneMembership(roster("fleet-1", "fleet-2")).decide(
        [vehicle("a", controlled=True, fleet="fleet-1")], {"fleet-1": 1}, pending
    )
    assert two.changes == (Handover("a", STRAIGHT.id, "fleet-1", "fleet-2", pending["a"]),)
    alone = ZoneMembership(roster("fleet-1")).decide(
        [vehicle("a", controlled=True, fleet="fleet-1")], {"fleet-1": 1}, pending
    )
    assert alone.handovers == (Handover("a", STRAIGHT.id, "fleet-1", "fleet-1", pending["a"]),)
    assert pending == {"a": "no valid state from fleet-1 at step 3"}


def test_a_lost_fleets_vehicles_go_to_another_fleet_then_back_to_sumo() -> None:
    """Breaks if a fleet going down does not make its vehicles pending handover, if they
    are not handed to the live fleet, or if, with no fleet left, they stay controlled
    instead of falling back to SUMO."""
    r = roster("fleet-1", "fleet-2")
    membership = ZoneMembership(r)
    owner = {"a": "fleet-1", "b": "fleet-2"}
    r.liveliness([("fleet-1", False)], lambda f: [v for v, o in owner.items() if o == f])
    assert r.pending == {"a": "fleet-1 gone"}
    cars = [vehicle(v, controlled=True, fleet=owner[v]) for v in ("a", "b")]
    first = membership.decide(cars, {"fleet-1": 1, "fleet-2": 1}, r.pending)
    assert first.changes == (Handover("a", STRAIGHT.id, "fleet-1", "fleet-2", "fleet-1 gone"),)
    del r.pending["a"]
    r.liveliness([("fleet-2", False)], lambda f: ["a", "b"] if f == "fleet-2" else [])
    cars = [vehicle(v, controlled=True, fleet="fleet-2") for v in ("a", "b")]
    second = membership.decide(cars, {"fleet-2": 2}, r.pending)
    assert second.fallbacks == (Fallback("a", "fleet-2 gone"), Fallback("b", "fleet-2 gone"))
    assert second.controlled == (False, False)
    assert second.movement == ("", "")


# --- who: regions ------------------------------------------------------------------------
# the two movements as if they led into two junctions, A and B, of two fleets' regions
REGION_JUNCTION = {STRAIGHT.id: "A", LEFT.id: "B"}
REGIONS = {"A": "fleet-1", "B": "fleet-2"}


def regional(*unresponsive: str) -> ZoneMembership:
    r = FleetRoster(REGIONS)
    r.liveliness([(f, True) for f in ("fleet-1", "fleet-2", "fleet-3")], lambda fleet: [])
    r.unresponsive.update(unresponsive)
    return ZoneMembership(r, REGION_JUNCTION.__getitem__)


def test_a_vehicle_joins_the_fleet_of_its_junctions_region_whatever_the_load() -> None:
    """Breaks if the regions are ignored (the least loaded, fleet-3, would take both), or
    if a region whose fleet is unresponsive still gets the vehicle."""
    load = {"fleet-1": 5, "fleet-2": 5}
    changes = regional().decide([vehicle("a"), vehicle("b", movement=LEFT)], load, {})
    assert changes.joins == (Join("a", STRAIGHT.id, "fleet-1"), Join("b", LEFT.id, "fleet-2"))
    fallback = regional("fleet-1").decide([vehicle("a")], load, {})
    assert fallback.joins == (Join("a", STRAIGHT.id, "fleet-3"),)


def test_a_controlled_vehicle_is_handed_to_the_fleet_of_the_region_it_moved_into() -> None:
    """Breaks if a vehicle now on another region's junction stays with its fleet, if one
    already with its region's fleet is handed over, if the handover's load is not counted
    (the joining vehicle c of no region would then go to fleet-2, not fleet-3), or if a
    vehicle is handed to an unresponsive region fleet."""
    cars = [
        vehicle("a", controlled=True, fleet="fleet-1", movement=LEFT),
        vehicle("b", controlled=True, fleet="fleet-1"),
    ]
    changes = regional().decide(cars, {"fleet-1": 2, "fleet-2": 0, "fleet-3": 1}, {})
    assert changes.changes == (Handover("a", LEFT.id, "fleet-1", "fleet-2", "region B"),)
    assert changes.controlled == (True, True)
    stays = regional("fleet-2").decide(cars, {"fleet-1": 2}, {})
    assert stays.changes == ()


def test_a_pending_vehicle_goes_to_its_regions_fleet_unless_it_leaves_that_one() -> None:
    """Breaks if a pending handover ignores the region, or gives the vehicle back to the
    fleet it must leave while another is usable."""
    pending = {"a": "fleet-3 gone", "b": "no valid state from fleet-2 at step 3"}
    cars = [
        vehicle("a", controlled=True, fleet="fleet-3", movement=LEFT),
        vehicle("b", controlled=True, fleet="fleet-2", movement=LEFT),
    ]
    changes = regional().decide(cars, {"fleet-1": 0, "fleet-2": 3, "fleet-3": 3}, pending)
    assert changes.handovers == (
        Handover("a", LEFT.id, "fleet-3", "fleet-2", "fleet-3 gone"),
        Handover("b", LEFT.id, "fleet-2", "fleet-1", pending["b"]),
    )
