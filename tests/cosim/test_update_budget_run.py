"""The planner's update budget in a run: an overrun is an event of the record and the held
vehicles stop before the junction until they are planned (docs/planner.md, "Update budget").

A four-way built with netconvert (tests/cosim/netlib.py), twelve flows starting at t = 0,
so several vehicles join in one step; ``planner.update_budget = 1e-9`` s puts every update
that plans one vehicle over the budget.
"""

from __future__ import annotations

import json
from pathlib import Path

from cosim.cli.main import main
from cosim.report.recorder import read_table
from tests.cosim import netlib

RUN_S = 30.0
TINY_BUDGET_S = 1e-9

EXIT_OK = 0


def _run(tmp_path: Path, setting: str) -> tuple[dict, Path]:
    """``cosim run`` of the netconvert four-way with one planner setting; its report,
    asserted passed, and its run folder."""
    folder = netlib.four_way(tmp_path / "x", "priority")
    out = tmp_path / "run"
    code = main(
        ["run", str(folder), "--until", f"{RUN_S:g}", "--out", str(out), "--quiet",
         "--set", setting]
    )  # fmt: skip
    report = json.loads((out / "report.json").read_text(encoding="utf-8"))
    assert code == EXIT_OK and report["pass"], report["reasons"]
    return report, out


def test_an_update_over_its_budget_is_recorded_and_holds_vehicles_before_the_entry(
    tmp_path: Path,
) -> None:
    report, out = _run(tmp_path, f"planner.update_budget={TINY_BUDGET_S:g}")
    assert report["collisions"]["count"] == 0
    events = read_table(out, "events").to_pylist()
    overruns = [e for e in events if e["kind"] == "planner_overrun"]
    assert len(overruns) >= 3, overruns
    held = {
        vid
        for e in overruns
        for vid in e["detail"].split("held (stop before the entry): ")[1].split(";")[0].split()
        if vid != "-"
    }
    assert len(held) >= 3
    plans = [e for e in events if e["kind"] == "plan"]
    vehicles = read_table(out, "vehicles", ["t", "id", "lane"]).to_pylist()
    for vid in held:
        mine = [e for e in plans if e["vehicle"] == vid]
        holds = [e["t"] for e in mine if "hold" in e["detail"]]
        assert holds, vid
        # planned for real at a later update (the held first in FCFS order each time)
        released = [e["t"] for e in mine if "hold" not in e["detail"] and e["t"] > holds[0]]
        assert released, (vid, mine)
        # between the hold and its plan the vehicle stays off the junction's internal lanes
        inside = [
            r["t"] for r in vehicles
            if r["id"] == vid and holds[0] <= r["t"] < released[0] and r["lane"].startswith(":")
        ]  # fmt: skip
        assert not inside, (vid, inside[:3])


TINY_CAP_CHECKS = 1


def test_a_hold_of_the_check_cap_names_the_cap_not_the_budget(tmp_path: Path) -> None:
    """The same junction with ``planner.search_checks = 1``: the safe plans the cap makes
    are recorded as the cap's (the planner node named the update budget for every safe
    plan, cap's included, until 2026-12-21)."""
    _, out = _run(tmp_path, f"planner.search_checks={TINY_CAP_CHECKS}")
    holds = [
        e["detail"]
        for e in read_table(out, "events").to_pylist()
        if e["kind"] == "plan" and "hold" in e["detail"]
    ]
    assert holds, "the cap held no vehicle"
    assert all("check cap" in d and "budget" not in d for d in holds), holds
