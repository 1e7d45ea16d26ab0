"""The sim node's own work per SUMO step, by part, from in-process timers.

    python bench/sim_parts.py [--scenario four_way] [--seconds 120] [--out DIR] [--json]

Runs ``cosim run`` (embedded) in this process with a wall-clock timer around each part
of :meth:`cosim.runtime.sim_node.SimNode.step` and of the launcher's loop, and prints
the mean milliseconds per SUMO step of each part. Parts are exclusive: the planner is
taken out of the world snapshot, the embedded fleet's pump out of the wait, the world
encode out of the publish; "rest of the step" is what the step spent outside every
timed part (its own lines: sorting ids, the expected set, the lane column). A timer
costs about a microsecond a call, so a part called once per step is overstated by
that much. Figures are wall time on a shared machine: compare parts within one run.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

import libsumo  # noqa: E402

from cosim.bus import messages  # noqa: E402
from cosim.cli import main as cosim_main  # noqa: E402
from cosim.report.recorder import Recorder  # noqa: E402
from cosim.runtime import launcher  # noqa: E402
from cosim.runtime.fleet_node import FleetNode  # noqa: E402
from cosim.runtime.planner_node import PlannerNode  # noqa: E402
from cosim.runtime.sim_node import SimNode  # noqa: E402
from cosim.runtime.zone import ZoneMembership  # noqa: E402
from cosim.sumo import bridge  # noqa: E402
from cosim.sumo.departures import DepartureGuard  # noqa: E402

TOTAL: dict[str, float] = defaultdict(float)
_stack: list[str] = []

# (label, owner, attribute[, only within this part]): each timed; a nested timed part
# is taken out of its parent
PARTS: list[tuple[Any, ...]] = [
    ("SUMO `simulationStep`", libsumo, "simulationStep"),
    ("departure guard (`DepartureGuard.release`)", DepartureGuard, "release"),
    ("SUMO: read the step (subscriptions, departures)", bridge.SumoBridge, "step"),
    ("fleet liveliness (`_fleet_events`)", SimNode, "_fleet_events"),
    ("arrivals, departures (`_track`)", SimNode, "_track"),
    ("plant states from SUMO (`_observe`)", SimNode, "_observe"),
    ("zone view (`_zone_view`)", SimNode, "_zone_view"),
    ("zone decisions (`ZoneMembership.decide`)", ZoneMembership, "decide"),
    ("zone changes applied (`_apply`)", SimNode, "_apply"),
    ("world snapshot message (`_world`)", SimNode, "_world"),
    ("planner (`PlannerNode.handle`)", PlannerNode, "handle"),
    ("world encode (`messages.encode`)", messages, "encode", "world put and watch feed (`_publish`)"),
    ("world put and watch feed (`_publish`)", SimNode, "_publish"),
    ("embedded fleet (`FleetNode.pump`)", FleetNode, "pump"),
    ("done decode (`messages.decode`)", messages, "decode", "collect: gate, wait (`_collect`)"),
    ("collect: gate, wait (`_collect`)", SimNode, "_collect"),
    ("write-back to SUMO (`_write_back`)", SimNode, "_write_back"),
    ("record columns (`_record`)", SimNode, "_record"),
    ("safety monitor (`_monitor`)", SimNode, "_monitor"),
    ("recorder append (`Recorder.vehicles`)", Recorder, "vehicles"),
    ("recorder step row and Parquet parts (`Recorder.step`)", Recorder, "step"),
    ("deadlock watchdog (`watch_for_deadlock`)", launcher, "watch_for_deadlock"),
]
STEP = "the stepping loop (`SimNode.step` + watchdog)"
SIM_OWN = (
    "SUMO: read the step (subscriptions, departures)",
    "fleet liveliness (`_fleet_events`)",
    "arrivals, departures (`_track`)",
    "plant states from SUMO (`_observe`)",
    "zone view (`_zone_view`)",
    "zone decisions (`ZoneMembership.decide`)",
    "zone changes applied (`_apply`)",
    "world snapshot message (`_world`)",
    "world encode (`messages.encode`)",
    "world put and watch feed (`_publish`)",
    "departure guard (`DepartureGuard.release`)",
    "done decode (`messages.decode`)",
    "collect: gate, wait (`_collect`)",
    "record columns (`_record`)",
    "safety monitor (`_monitor`)",
    "recorder append (`Recorder.vehicles`)",
    "recorder step row and Parquet parts (`Recorder.step`)",
    "deadlock watchdog (`watch_for_deadlock`)",
    "rest of the step",
)


def timed(label: str, fn: Callable[..., Any], within: str | None) -> Callable[..., Any]:
    clock = time.perf_counter

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        if within is not None and (not _stack or _stack[-1] != within):
            return fn(*args, **kwargs)
        _stack.append(label)
        t0 = clock()
        try:
            return fn(*args, **kwargs)
        finally:
            dt = clock() - t0
            _stack.pop()
            TOTAL[label] += dt
            if _stack:
                TOTAL[_stack[-1]] -= dt  # exclusive: the parent keeps only its own time

    return wrapper


def install() -> None:
    for label, owner, attr, *within in PARTS:
        setattr(owner, attr, timed(label, getattr(owner, attr), within[0] if within else None))
    step = SimNode.step

    def whole(self: SimNode) -> dict:
        t0 = time.perf_counter()
        _stack.append("rest of the step")
        try:
            return step(self)
        finally:
            _stack.pop()
            dt = time.perf_counter() - t0
            TOTAL[STEP] += dt
            TOTAL["rest of the step"] += dt
            TOTAL["steps"] += 1

    SimNode.step = whole  # type: ignore[method-assign]
    watch = launcher.watch_for_deadlock

    def watched(sim: SimNode, dog: Any) -> Any:
        t0 = time.perf_counter()
        try:
            return watch(sim, dog)
        finally:
            TOTAL[STEP] += time.perf_counter() - t0

    launcher.watch_for_deadlock = watched


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--out", type=Path, default=None, help="run folder (default: a temporary one)")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    out = args.out or Path(tempfile.mkdtemp(prefix="sim_parts_")) / "run"
    install()
    load0 = os.getloadavg()[0]
    cosim_main(["run", args.scenario, "--until", str(args.seconds), "--quiet", "--out", str(out)])
    load1 = os.getloadavg()[0]
    n = TOTAL.pop("steps")
    ms = {k: 1e3 * v / n for k, v in TOTAL.items()}
    own = sum(ms.get(k, 0.0) for k in SIM_OWN)
    print(
        f"{args.scenario} {args.seconds:g} s, {n:.0f} steps, load average {load0:.1f} -> "
        f"{load1:.1f}; mean ms per SUMO step"
    )
    print("| part | ms per step |\n|---|---|")
    print(f"| {STEP} | {ms[STEP]:.3f} |")
    for label in [part[0] for part in PARTS] + ["rest of the step"]:
        print(f"| {label} | {ms.get(label, 0.0):.3f} |")
    print(f"| the sim's own work (all but SUMO's step, the planner, the fleet) | {own:.3f} |")
    if args.json:
        print(json.dumps({"ms_per_step": ms, "sim_own_ms": own, "steps": n, "run": str(out)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
