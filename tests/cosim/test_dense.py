"""four_way_dense (2000 veh/h, more than the FCFS schedule clears): the demand waits
outside the network instead of being inserted where the automated stack cannot keep 5 m."""

from __future__ import annotations

import json

import pytest

from tests.cosim.scenario_run import run_scenario

RUN_S = "300"  # simulated seconds: queues reach the network boundary from about 150 s
pytestmark = pytest.mark.slow


def test_dense_demand_waits_outside_instead_of_violating_the_spacing(tmp_path) -> None:
    out = tmp_path / "dense"
    proc, report = run_scenario(out, "four_way_dense", RUN_S)
    assert proc.returncode == 0, report["reasons"]
    assert report["collisions"]["count"] == 0
    assert report["spacing_violations"] == 0 and report["min_distance_m"] >= 5.0
    entry = report["traffic"]["entry"]
    assert entry["held"] > 0  # the guard acted: the demand exceeds what the schedule clears
    held = json.loads((out / "departures.json").read_text())
    assert len(held["held_s"]) == entry["held"]
