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


def test_the_left_turn_measure_pairs_opposing_left_turns_and_times_the_head_wait() -> None:
    """Two opposing left-turners entering 0.6 s apart are a pair, a perpendicular one is
    not; a left-turner's head wait runs from the later of its lane leader's entry and its
    free-flow arrival (insertion + 230.4 m / 13.89 m/s = 16.6 s)."""
    free = lane_service.APPROACH_M / lane_service.V_LIMIT_MPS
    entry = {"S_W_1.0": 40.0, "N_E_1.0": 40.6, "E_S_1.0": 60.0, "S_N_1.1": 30.0}
    inserted = {"S_W_1.0": 10.0, "N_E_1.0": 20.0, "E_S_1.0": 30.0, "S_N_1.1": 5.0}
    left = lane_service.left_turn_service(entry, inserted)
    assert left["entries"] == 3
    assert left["paired_share"] == pytest.approx(2 / 3)
    # S_W_1.0 behind S_N_1.1 (30.0 s) and free at 26.6 s; N_E_1.0 free at 36.6 s; E_S_1.0
    # free at 46.6 s
    waits = sorted([40.0 - 30.0, 40.6 - (20.0 + free), 60.0 - (30.0 + free)])
    assert left["head_wait_median_s"] == pytest.approx(waits[1])
    assert left["head_wait_mean_s"] == pytest.approx(sum(waits) / 3)
