"""The sim node's own work per SUMO step, by part, from in-process timers.

    python bench/sim_parts.py [--scenario four_way] [--seconds 120] [--out DIR] [--json]
    python bench/sim_parts.py --tree BEFORE --tree AFTER [--repeat 3] [--seconds 120]

Runs ``cosim run`` (embedded) in this process with a wall-clock timer around each part
of :meth:`cosim.runtime.sim_node.SimNode.step` and of the launcher's loop, and prints
the mean milliseconds per SUMO step of each part. Parts are exclusive: the planner is
taken out of the world snapshot, the embedded fleet's pump out of the wait, the world
encode out of the publish; "rest of the step" is what the step spent outside every
timed part (its own lines: sorting ids, the expected set, the lane column). A timer
costs about a microsecond a call, so a part called once per step is overstated by
that much. Figures are wall time on a shared machine: compare parts within one run.

With ``--tree`` (repeatable) each round runs this script once per source tree (a
checkout or ``git archive`` export of this repository: its ``cosim`` is timed), the
trees one after the other, for ``--repeat`` rounds; printed are the medians over the
rounds per part and tree and the ratio of each tree to the first.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(os.environ.get("SIM_PARTS_TREE") or Path(__file__).resolve().parent.parent)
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
    (
        "world encode (`messages.encode`)",
        messages,
        "encode",
        "world put and watch feed (`_publish`)",
    ),
    ("world put and watch feed (`_publish`)", SimNode, "_publish"),
    ("embedded fleet (`FleetNode.pump`)", FleetNode, "pump"),
    ("done decode (`messages.decode`)", messages, "decode", "collect: gate, wait (`_collect`)"),
    ("collect: gate, wait (`_collect`)", SimNode, "_collect"),
    ("write-back to SUMO (`_write_back`)", SimNode, "_write_back"),
    ("record columns (`_record`)", SimNode, "_record"),
    ("safety monitor (`_monitor`)", SimNode, "_monitor"),
    ("recorder append (`Recorder.vehicles`)", Recorder, "vehicles"),
    ("recorder append (`Recorder.vehicle_rows`, since 1ac7dcc)", Recorder, "vehicle_rows"),
    ("recorder step row and Parquet parts (`Recorder.step`)", Recorder, "step"),
    ("deadlock watchdog (`watch_for_deadlock`)", launcher, "watch_for_deadlock"),
]
STEP = "the stepping loop (`SimNode.step` + watchdog)"
SIM_OWN_LABEL = "the sim's own work (all but SUMO's `simulationStep`, the planner, the fleet)"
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
    "write-back to SUMO (`_write_back`)",
    "record columns (`_record`)",
    "safety monitor (`_monitor`)",
    "recorder append (`Recorder.vehicles`)",
    "recorder append (`Recorder.vehicle_rows`, since 1ac7dcc)",
    "recorder step row and Parquet parts (`Recorder.step`)",
    "deadlock watchdog (`watch_for_deadlock`)",
    "rest of the step",
)


# wall time by default; ``--clock cpu``: the main thread's CPU time, which other jobs on
# a loaded machine inflate far less (Zenoh's own threads are not in it)
CLOCK: Callable[[], float] = time.perf_counter


def timed(label: str, fn: Callable[..., Any], within: str | None) -> Callable[..., Any]:
    clock = CLOCK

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
        if not hasattr(owner, attr):  # a tree without this part
            continue
        setattr(owner, attr, timed(label, getattr(owner, attr), within[0] if within else None))
    step = SimNode.step

    def whole(self: SimNode) -> dict:
        t0 = CLOCK()
        _stack.append("rest of the step")
        try:
            return step(self)
        finally:
            _stack.pop()
            dt = CLOCK() - t0
            TOTAL[STEP] += dt
            TOTAL["rest of the step"] += dt
            TOTAL["steps"] += 1

    SimNode.step = whole  # type: ignore[method-assign]
    watch = launcher.watch_for_deadlock

    def watched(sim: SimNode, dog: Any) -> Any:
        t0 = CLOCK()
        try:
            return watch(sim, dog)
        finally:
            TOTAL[STEP] += CLOCK() - t0

    launcher.watch_for_deadlock = watched


def side_by_side(args: argparse.Namespace) -> int:
    """Rounds of one run per tree (module docstring); the medians and ratios."""
    trees = [t.resolve() for t in args.tree]
    base = args.out or Path(tempfile.mkdtemp(prefix="sim_parts_"))
    load0 = os.getloadavg()[0]
    runs: dict[Path, list[dict]] = {t: [] for t in trees}
    for r in range(args.repeat):
        for i, tree in enumerate(trees):
            out = base / f"r{r}-t{i}"
            cmd = [sys.executable, __file__, "--scenario", args.scenario, "--seconds",
                   str(args.seconds), "--out", str(out), "--json",
                   "--clock", args.clock]  # fmt: skip
            env = {**os.environ, "SIM_PARTS_TREE": str(tree), "PYTHONPATH": str(tree)}
            done = subprocess.run(
                cmd, check=False, cwd=tree, env=env, capture_output=True, text=True
            )
            if done.returncode != 0:
                raise SystemExit(f"{tree}: the run failed:\n{done.stderr[-2000:]}")
            runs[tree].append(json.loads(done.stdout.strip().splitlines()[-1]))
    load1 = os.getloadavg()[0]
    labels = [STEP, *(part[0] for part in PARTS), "rest of the step", "sim_own"]

    def med(tree: Path, label: str) -> float:
        if label == "sim_own":
            return statistics.median(x["sim_own_ms"] for x in runs[tree])
        return statistics.median(x["ms_per_step"].get(label, 0.0) for x in runs[tree])

    print(
        f"{args.scenario} {args.seconds:g} s, {args.repeat} rounds (the trees one after the "
        f"other), load average {load0:.1f} -> {load1:.1f}; median over rounds of the mean "
        "ms per SUMO step"
    )
    print("| part | " + " | ".join(t.name for t in trees) + " | ratio to the first |")
    print("|---|" + "---|" * len(trees) + "---|")
    for label in labels:
        values = [med(t, label) for t in trees]
        ratio = ", ".join(f"{v / values[0]:.2f}" if values[0] > 0 else "-" for v in values[1:])
        name = SIM_OWN_LABEL if label == "sim_own" else label
        print(f"| {name} | " + " | ".join(f"{v:.3f}" for v in values) + f" | {ratio} |")
    if args.json:
        print(json.dumps({str(t): runs[t] for t in trees}))
    return 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--out", type=Path, default=None, help="run folder (default: a temporary one)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--tree", action="append", type=Path, help="source tree (repeatable)")
    p.add_argument("--repeat", type=int, default=3, help="rounds with --tree")
    p.add_argument("--clock", choices=("wall", "cpu"), default="wall", help="what a part's time is")
    args = p.parse_args()
    if args.clock == "cpu":
        globals()["CLOCK"] = time.thread_time
    if args.tree:
        return side_by_side(args)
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
    print(f"| {SIM_OWN_LABEL} | {own:.3f} |")
    if args.json:
        print(json.dumps({"ms_per_step": ms, "sim_own_ms": own, "steps": n, "run": str(out)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
