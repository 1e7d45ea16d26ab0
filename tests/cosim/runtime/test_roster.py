"""Fleet roster (cosim/runtime/roster.py): live and unresponsive fleets, assignment,
liveliness, deadline misses and pending handovers. Plain values, no bus."""

from __future__ import annotations

from cosim.runtime.roster import FleetEvent, FleetRoster


def nobody(fleet: str) -> list[str]:
    return []


def test_fleets_come_up_in_order_and_other_nodes_are_ignored() -> None:
    """Breaks if a node that is not a fleet (sim, planner) joins the roster, if a second
    token of a live fleet is recorded again, or if the order of appearance is lost."""
    r = FleetRoster()
    events = r.liveliness(
        [("fleet-2", True), ("sim", True), ("fleet-1", True), ("fleet-2", True)], nobody
    )
    assert events == [FleetEvent("fleet_up", "fleet-2"), FleetEvent("fleet_up", "fleet-1")]
    assert r.live == ["fleet-2", "fleet-1"]


def test_a_fleet_going_down_leaves_its_vehicles_pending_handover() -> None:
    """Breaks if the lost fleet stays live or usable, if its vehicles are not pending,
    or if another fleet's vehicles are."""
    r = FleetRoster()
    owner = {"a": "fleet-1", "b": "fleet-2", "c": "fleet-1"}
    r.liveliness([("fleet-1", True), ("fleet-2", True)], nobody)
    events = r.liveliness([("fleet-1", False)], lambda f: [v for v, o in owner.items() if o == f])
    assert events == [FleetEvent("fleet_down", "fleet-1")]
    assert r.live == ["fleet-2"]
    assert r.pending == {"a": "fleet-1 gone", "c": "fleet-1 gone"}
    assert r.liveliness([("fleet-1", False)], nobody) == []  # already gone


def test_assignment_takes_the_fewest_vehicles_then_the_first_seen() -> None:
    """Breaks if the load is ignored, if ties go by name instead of appearance, or if a
    fleet absent from the load is not counted as empty."""
    r = FleetRoster()
    r.liveliness([("fleet-b", True), ("fleet-a", True), ("fleet-c", True)], nobody)
    assert r.assign({"fleet-b": 3, "fleet-a": 1, "fleet-c": 2}) == "fleet-a"
    assert r.assign({"fleet-b": 1, "fleet-a": 1, "fleet-c": 1}) == "fleet-b"
    assert r.assign({"fleet-b": 1, "fleet-a": 1}) == "fleet-c"


def test_the_excluded_fleet_is_chosen_only_when_it_is_the_only_usable_one() -> None:
    """Breaks if a handover may go back to the fleet it leaves while another is usable,
    if it may not when that one is alone, or if an excluded unusable fleet is chosen."""
    r = FleetRoster()
    r.liveliness([("fleet-1", True), ("fleet-2", True)], nobody)
    assert r.assign({"fleet-2": 5}, exclude="fleet-1") == "fleet-2"
    r.unresponsive.add("fleet-2")
    assert r.assign({}, exclude="fleet-1") == "fleet-1"
    r.unresponsive.add("fleet-1")
    assert r.assign({}, exclude="fleet-1") is None
    assert r.assign({}) is None


def test_a_deadline_miss_makes_a_fleet_unresponsive_until_it_answers() -> None:
    """Breaks if a late fleet keeps taking vehicles, if misses are counted per fleet
    instead of per step, if a fleet that answers again is not usable, or if an answer
    of a responsive fleet is recorded as fleet_back."""
    r = FleetRoster()
    r.liveliness([("fleet-1", True), ("fleet-2", True)], nobody)
    events = r.missed({"fleet-2", "fleet-1"})
    assert events == [
        FleetEvent("deadline_miss", "fleet-1"),
        FleetEvent("deadline_miss", "fleet-2"),
    ]
    assert r.deadline_misses == 1
    assert r.usable() == []
    assert r.answered("fleet-2") == FleetEvent("fleet_back", "fleet-2")
    assert r.usable() == ["fleet-2"]
    assert r.answered("fleet-2") is None


def test_a_fleet_coming_back_up_is_usable_again() -> None:
    """Breaks if a fleet that went down while unresponsive comes back still unresponsive."""
    r = FleetRoster()
    r.liveliness([("fleet-1", True)], nobody)
    r.missed({"fleet-1"})
    r.liveliness([("fleet-1", False), ("fleet-1", True)], nobody)
    assert r.usable() == ["fleet-1"]


def test_vehicles_without_a_state_are_pending_with_why_and_the_first_reason_stays() -> None:
    """Breaks if the three reasons (answered without it, missed the step, gone) are
    confused, or if a later reason overwrites the one already pending."""
    r = FleetRoster()
    r.liveliness([("fleet-1", True), ("fleet-2", True)], nobody)
    r.pending["d"] = "fleet-2 gone"
    missing = {"a": "fleet-1", "b": "fleet-2", "c": "fleet-3", "d": "fleet-1"}
    r.unanswered(7, missing, answered={"fleet-1"})
    assert r.pending == {
        "a": "no valid state from fleet-1 at step 7",
        "b": "fleet-2 missed step 7",
        "c": "fleet-3 gone",
        "d": "fleet-2 gone",
    }
