"""The scenario's junctions read once, the run's way (cosim/runtime/junctions.py)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.errors import ScenarioError
from cosim.runtime.junctions import read_arguments, scenario_junction, scenario_junctions
from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import read_junction
from tests.cosim import netlib


def test_the_read_takes_the_footprint_and_the_rules_clearance(tmp_path: Path) -> None:
    """On the skewed four-way a turning car's corners widen the corridors: a read without
    the footprint (as five planner benches did before this module) finds other conflict
    areas than the run's. The shared read is the launcher's, argument for argument."""
    skewed = netlib.NETWORKS["skewed_four_way"](tmp_path / "skewed")
    scenario = load_scenario(skewed)
    args = read_arguments(scenario)
    assert args == {
        "vehicle_width": scenario.planner.vehicle_width,
        "lateral_margin": scenario.planner.lateral_margin,
        "lateral_clearance": scenario.envelope.lateral_clearance,
        "vehicle_length": scenario.planner.vehicle_length,
        "reference_to_front": scenario.planner.reference_to_front,
    }
    shared = scenario_junction(scenario)
    assert shared is read_junction(scenario.files.net, "C", **args)  # the memo: one read
    narrow = read_junction(
        scenario.files.net,
        "C",
        scenario.planner.vehicle_width,
        scenario.planner.lateral_margin,
        lateral_clearance=scenario.envelope.lateral_clearance,
    )
    assert [repr(c) for c in shared.conflicts] != [repr(c) for c in narrow.conflicts]


def test_every_junction_of_a_district_in_the_scenarios_order() -> None:
    grid = load_scenario("grid3x3")
    read = scenario_junctions(grid)
    assert [g.junction_id for g in read] == list(grid.control_zone.ids)
    assert len(read) == 9


def test_a_junction_the_scenario_does_not_control_is_refused() -> None:
    with pytest.raises(ScenarioError, match=r"'X'.*expected one of .*C"):
        scenario_junction(load_scenario("four_way"), "X")
