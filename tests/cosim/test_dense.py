"""four_way_dense (2000 veh/h, more than the FCFS schedule clears): the demand waits
outside the network instead of being inserted where the automated stack cannot keep 5 m."""

from __future__ import annotations

import json

import pytest

from tests.cosim.scenario_run import run_scenario

RUN_S = "300"  # simulated seconds: queues reach the network boundary from about 150 s
# total demand [veh/h]: more than the schedule clears. The shipped file's 2000 veh/h was,
# until the backup crossing barrier became the default: with it nobody is held in 300 s
# nor in 600 s (docs/efficiency.md, "The backup barrier on the shipped scenarios")
DEMAND = "3000"
BESIDE_MIN_M = 3.1  # centres of two cars on lanes beside each other (3.2 m apart)
pytestmark = pytest.mark.slow


def test_dense_demand_waits_outside_instead_of_violating_the_spacing(tmp_path) -> None:
    """Regression (four_way_dense, seed 42, 300 s, before the departure guard): 1225-1455
    steps below 5 m, min 3.20 m; 13 of 32 spacing episodes, 87 % of the pair-steps below
    5 m, started at most 1.1 s after SUMO inserted one of the two within 13 m of the edge
    start, next to or right behind a queue that had grown back to the network boundary
    (3.20-4.57 m, up to 773 steps each). SUMO checks an insertion against the leader on
    its own lane with its own car following (decel 6 m/s^2), not against the parallel
    lane 3.2 m away nor against the planner's 3 m/s^2. With the guard: 0 steps below 5 m,
    min 5.35 m (2026-12-14). Since the relation rule (issue 16, ordinary roads) two cars
    3.2 m apart on lanes beside each other are allowed: the guard holds what the rule
    forbids, and the run has no episode at all (600 s: 48 held, 0 episodes). With the
    backup crossing barrier as the default (bval18) the shipped 2000 veh/h no longer
    exceeds what the schedule clears (0 held in 300 s and in 600 s; h1 held 3 in 600 s), so
    the demand is raised to 3000 veh/h, the same generator's draw: 22 held, 0 episodes,
    min 3.19 m (2026-12-21)."""
    out = tmp_path / "dense"
    proc, report = run_scenario(out, "four_way_dense", RUN_S, "--demand", DEMAND)
    assert proc.returncode == 0, report["reasons"]
    assert "deadlock" not in json.loads((out / "manifest.json").read_text())  # watchdog quiet
    assert report["collisions"]["count"] == 0
    assert report["relation"]["episodes"]["count"] == 0
    assert report["min_distance_m"] >= BESIDE_MIN_M  # two lanes 3.2 m apart, no closer
    entry = report["traffic"]["entry"]
    assert entry["held"] > 0  # the guard acted: the demand exceeds what the schedule clears
    held = json.loads((out / "departures.json").read_text())
    assert len(held["held_s"]) == entry["held"]
