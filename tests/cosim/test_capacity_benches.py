"""``bench/lane_service.py`` and ``bench/network_bound.py``: the movement of a four-way id
and the route copy whose drivers ignore every junction foe (the benches' own rules; their
figures are read off real runs, docs/efficiency.md)."""

from __future__ import annotations

import xml.etree.ElementTree as ET

import pytest

from bench import lane_service, network_bound
from cosim.scenario.loader import SCENARIO_ROOT


@pytest.mark.parametrize(
    ("vehicle", "kind", "lane"),
    [
        ("S_N_1.10", "T", "S1"),
        ("S_W_1.3", "L", "S1"),  # right-hand traffic: northbound turning west is a left
        ("S_E_0.2", "R", "S0"),
        ("N_E_1.12", "L", "N1"),
        ("E_S_1.0", "L", "E1"),
        ("W_N_1.7", "L", "W1"),
        ("W_S_0.0", "R", "W0"),
    ],
)
def test_a_four_way_id_names_its_movement_and_lane(vehicle, kind, lane) -> None:
    assert lane_service.kind(vehicle) == kind
    assert lane_service.lane_of(vehicle) == lane


def test_the_left_turns_are_the_shipped_routes_lane_1_movements() -> None:
    """The generator puts left turns on lane 1 and right turns on lane 0: the bench's
    kinds agree with the shipped route file for every vehicle."""
    routes = SCENARIO_ROOT / "four_way" / "four_way.rou.xml"
    for v in ET.parse(routes).getroot().iter("vehicle"):
        k = lane_service.kind(v.get("id"))
        if k == "L":
            assert v.get("departLane") == "1"
        elif k == "R":
            assert v.get("departLane") == "0"


def test_the_copy_ignores_every_junction_foe_and_keeps_the_vehicles(tmp_path) -> None:
    routes = SCENARIO_ROOT / "four_way" / "four_way.rou.xml"
    out = network_bound.without_conflicts(routes, tmp_path / "r.rou.xml")
    before, after = ET.parse(routes).getroot(), ET.parse(out).getroot()
    types = list(after.iter("vType"))
    assert types and all(t.get(k) == v for t in types for k, v in network_bound.IGNORE_FOES.items())
    assert [v.attrib for v in after.iter("vehicle")] == [v.attrib for v in before.iter("vehicle")]
