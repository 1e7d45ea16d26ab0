"""four_way_mixed (30 % SUMO-driven): no circular wait between automated and SUMO-driven
vehicles, no collision, no two automated vehicles closer than 5 m.

Before the planner's rules for SUMO-driven vehicles (docs/planner.md, "SUMO-driven
vehicles: no circular waits") this run gridlocked from t = 150 s: at 220 s 17 of 51
automated vehicles were through, 34 under control at once. Steps below 5 m with a
SUMO-driven car beside an automated one on lanes 3.2 m apart remain (docs/scenarios.md):
the any-pair rule fails the run on those alone (139 steps, seed 42, 300 s, 2026-12-20);
the relation rule (docs/reports.md, "The relation rule") relates them as beside, 1.4 m
apart, no episode, and passes it (exit 0).
"""

from __future__ import annotations

import pytest

from tests.cosim.scenario_run import run_scenario

RUN_S = "300"  # simulated seconds; the old gridlock set in at 150 s
THROUGH_SHARE_MIN = 0.6  # automated vehicles through / inserted (0.71 measured, 0.33 gridlocked)
CONTROLLED_MAX = 25  # most automated vehicles under control at once (19 measured)
pytestmark = pytest.mark.slow


def test_mixed_traffic_flows_without_collisions(tmp_path) -> None:
    out = tmp_path / "mixed"
    proc, report = run_scenario(out, "four_way_mixed", RUN_S)
    assert report["complete"], proc.stderr[-2000:]
    assert report["collisions"]["count"] == 0
    assert report["spacing_violations_by_pair"]["automated_pairs"] == 0
    assert report["rule"] == "relation" and report["relation"]["lanes"]
    assert report["relation"]["episodes"]["by_responsibility"]["automated"] == 0
    assert report["pass"] and proc.returncode == 0, report["reasons"]
    assert report["any_pair"]["pass"] == (report["spacing_violations"] == 0)
    vehicles = report["vehicles"]
    assert vehicles["automated_completed"] >= THROUGH_SHARE_MIN * vehicles["automated"]
    assert vehicles["max_controlled_at_once"] <= CONTROLLED_MAX
