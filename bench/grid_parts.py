"""CPU ms per SUMO step by part of one ``cosim run``, against active automated vehicles.

    python -m sumo_scenarios.district -s grid3x3 --per-entry 1200 --demand-end 200 --into DIR
    python bench/grid_parts.py DIR --until 160 [--set KEY=VALUE ...] [--out FOLDER] [--json]

Runs ``cosim run`` in this process with a timer around each function named in
:data:`PARTS` (its module, class, name): the main thread's CPU time
(``time.thread_time``) spent inside it, summed per SUMO step. On a shared machine a
step's wall time is mostly waiting for a core; the main thread's CPU time is not (the
embedded run does SUMO, the planners, the in-process fleet and the record in that
thread). Each planner's update is timed under its junction's id.

Prints, per bin of active automated vehicles (the step's ``controlled``, within 10 %
of 50 / 100 / 150 / 200), the median, the mean and the p90 CPU ms of each part (a part
that runs in few steps, a slot search, has median 0), and each part's
least-squares slope in ms per active vehicle over the steps with 1 to 200 of them
(how it grows). Parts nest: an indented row is inside the row above it; "step" is
the whole of ``SimNode.step``; "garbage collection" is the CPU time of the collector's
passes (``gc.callbacks``), wherever they fell. Then the tail: per bin, each part's mean
over the bin's steps whose whole step took more than :data:`TAIL_TIMES` times the bin's
median (which part the long steps are). ``--set`` passes scenario settings to the run
(``cosim run --set``). A function a part names that is imported by name into
another module is timed there too (every module attribute that is the function).
With ``--json`` the last line is one JSON object of the same figures.
"""

from __future__ import annotations

import argparse
import functools
import gc
import importlib
import json
import os
import statistics
import sys
import time
from collections import defaultdict
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

BINS = (50, 100, 150, 200)
BIN_HALF_WIDTH = 0.1
SLOPE_UP_TO = 200
TAIL_TIMES = 5.0  # a step of the tail: its whole step's CPU over this times the bin's median
GC_LABEL = "garbage collection"

# (label, module, class or "", function); indentation of the label: nesting
PARTS: list[tuple[str, str, str, str]] = [
    ("step", "cosim.runtime.sim_node", "SimNode", "step"),
    ("  SUMO step", "cosim.sumo.bridge", "SumoBridge", "step"),
    ("  track departures, arrivals", "cosim.runtime.sim_node", "SimNode", "_track"),
    ("  observe (states, SUMO poses)", "cosim.runtime.sim_node", "SimNode", "_observe"),
    ("  zone view (incl. junction handovers)", "cosim.runtime.sim_node", "SimNode", "_zone_view"),
    ("    of which junction handovers", "cosim.runtime.sim_node", "SimNode", "_junction_handover"),
    ("  zone decisions", "cosim.runtime.zone", "ZoneMembership", "decide"),
    ("  fleet load", "cosim.runtime.sim_node", "SimNode", "_load"),
    ("  apply changes", "cosim.runtime.sim_node", "SimNode", "_apply"),
    ("  world snapshot (incl. planners)", "cosim.runtime.sim_node", "SimNode", "_world"),
    ("    planners (PlannerNode.handle)", "cosim.runtime.planner_node", "PlannerNode", "handle"),
    ("      planner handoff entry states", "cosim.runtime.planner_node", "PlannerNode",
     "_entry_state"),
    ("      planner previous plans", "cosim.runtime.planner_node", "PlannerNode", "_previous"),
    ("      plan publish (encode, put, event)", "cosim.runtime.planner_node", "PlannerNode",
     "_publish"),
    ("      planner updates, all", "planner.scheduler", "CrossingPlanner", "update"),
    ("        slot searches (_schedule)", "planner.scheduler", "CrossingPlanner", "_schedule"),
    ("        re-checks (_recheck)", "planner.scheduler", "CrossingPlanner", "_recheck"),
    ("  publish (encode, put, watch)", "cosim.runtime.sim_node", "SimNode", "_publish"),
    ("  collect (wait: fleet pumped here)", "cosim.runtime.sim_node", "SimNode", "_collect"),
    ("    fleet node step", "cosim.runtime.fleet_node", "FleetNode", "step"),
    ("      world decode", "cosim.bus.messages", "", "decode"),
    ("      fleet step_columns", "cosim.control.fleet", "Fleet", "step_columns"),
    ("        references", "cosim.control.fleet", "Fleet", "_references_and_arc_lengths"),
    ("        beside rows", "cosim.control.relations", "", "beside_rows"),
    ("        fused substeps", "cosim.control.fleet", "Fleet", "_fused_substeps"),
    ("      done message", "cosim.runtime.fleet_node", "", "done_message"),
    ("      done payload (columns, encode)", "cosim.runtime.fleet_node", "", "done_payload"),
    ("      world snapshot (the fleet's view)", "cosim.runtime.fleet_node", "", "world_snapshot"),
    ("    gate admit", "cosim.runtime.gate", "StateGate", "admit"),
    ("  write back (moveToXY)", "cosim.runtime.sim_node", "SimNode", "_write_back"),
    ("  record rows", "cosim.runtime.sim_node", "SimNode", "_record"),
    ("  recorder append", "cosim.report.recorder", "Recorder", "vehicle_rows"),
    ("  monitor", "cosim.runtime.sim_node", "SimNode", "_monitor"),
]  # fmt: skip


class Timers:
    """Per-step sums of the main thread's CPU seconds in each part."""

    def __init__(self) -> None:
        self.acc: dict[str, float] = defaultdict(float)
        self.depth: dict[str, int] = defaultdict(int)
        self.rows: list[tuple[int, float, dict[str, float]]] = []
        self.gc_start: float | None = None

    def wrap(self, label: str, fn):
        @functools.wraps(fn)
        def timed(*args, **kwargs):
            if self.depth[label]:  # recursion or a nested call: counted once, outermost
                return fn(*args, **kwargs)
            self.depth[label] += 1
            t0 = time.thread_time()
            try:
                return fn(*args, **kwargs)
            finally:
                self.acc[label] += time.thread_time() - t0
                self.depth[label] -= 1

        return timed

    def gc_callback(self, phase: str, info: dict) -> None:
        if phase == "start":
            self.gc_start = time.thread_time()
        elif phase == "stop" and self.gc_start is not None:
            self.acc[GC_LABEL] += time.thread_time() - self.gc_start
            self.gc_start = None

    def wrap_update(self, fn):
        @functools.wraps(fn)
        def timed(planner, *args, **kwargs):
            label = f"        junction {planner.geometry.junction_id}"
            t0 = time.thread_time()
            try:
                return fn(planner, *args, **kwargs)
            finally:
                self.acc[label] += time.thread_time() - t0

        return timed

    def wrap_step(self, fn):
        @functools.wraps(fn)
        def timed(node, *args, **kwargs):
            w0 = time.perf_counter()
            row = fn(node, *args, **kwargs)
            self.acc["wall"] = time.perf_counter() - w0
            self.rows.append((int(row["controlled"]), float(row["vehicles"]), dict(self.acc)))
            self.acc.clear()
            return row

        return timed


def install(timers: Timers) -> None:
    """Put the timers around every part (and every module attribute that is a part's
    function, where it was imported by name)."""
    for label, module, cls, name in PARTS:
        mod = importlib.import_module(module)
        owner = getattr(mod, cls) if cls else mod
        original = getattr(owner, name)
        timed = timers.wrap(label, original)
        if cls == "CrossingPlanner" and name == "update":
            timed = timers.wrap(label, timers.wrap_update(original))
        if cls == "SimNode" and name == "step":
            timed = timers.wrap_step(timers.wrap(label, original))
        setattr(owner, name, timed)
        if not cls:
            for other in list(sys.modules.values()):
                if getattr(other, name, None) is original:
                    setattr(other, name, timed)


def figures(rows: list[tuple[int, float, dict[str, float]]]) -> dict:
    labels = [label for label, *_ in PARTS]
    extra = sorted({k for _, _, acc in rows for k in acc if k.strip().startswith("junction")})
    labels = [*labels[:15], *extra, *labels[15:], GC_LABEL]
    active = np.array([r[0] for r in rows], dtype=float)
    out: dict[str, dict] = {
        "bins": {},
        "means": {},
        "p90": {},
        "tail": {},
        "tail_steps": {},
        "slope_ms_per_vehicle": {},
        "steps": {},
    }
    for n in BINS:
        sel = np.flatnonzero(np.abs(active - n) <= BIN_HALF_WIDTH * n)
        out["steps"][str(n)] = int(sel.size)
        out["p90"][str(n)] = {
            label: (
                float(np.percentile([1e3 * rows[i][2].get(label, 0.0) for i in sel], 90))
                if sel.size
                else None
            )
            for label in [*labels, "wall"]
        }
        whole = [rows[i][2].get("step", 0.0) for i in sel]
        cut = TAIL_TIMES * statistics.median(whole) if sel.size else 0.0
        tail = [i for i, w in zip(sel, whole, strict=True) if w > cut]
        out["tail_steps"][str(n)] = len(tail)
        out["tail"][str(n)] = {
            label: (
                float(statistics.fmean(1e3 * rows[i][2].get(label, 0.0) for i in tail))
                if tail
                else None
            )
            for label in [*labels, "wall"]
        }
        out["bins"][str(n)] = {
            label: (
                float(statistics.median(1e3 * rows[i][2].get(label, 0.0) for i in sel))
                if sel.size
                else None
            )
            for label in [*labels, "wall"]
        }
        out["means"][str(n)] = {
            label: (
                float(statistics.fmean(1e3 * rows[i][2].get(label, 0.0) for i in sel))
                if sel.size
                else None
            )
            for label in [*labels, "wall"]
        }
    low = np.flatnonzero((active > 0) & (active <= SLOPE_UP_TO))
    for label in [*labels, "wall"]:
        y = np.array([1e3 * rows[i][2].get(label, 0.0) for i in low])
        slope = float(np.polyfit(active[low], y, 1)[0]) if low.size > 10 else None
        out["slope_ms_per_vehicle"][label] = slope
    out["labels"] = labels
    out["max_active"] = int(active.max()) if active.size else 0
    return out


def print_table(f: dict) -> None:
    head = " | ".join(f"{n} ({f['steps'][str(n)]} steps)" for n in BINS)
    print(
        f"| CPU ms per SUMO step, median / mean / p90 | {head} | slope ms/vehicle up to "
        f"{SLOPE_UP_TO} |"
    )
    print("| --- " * (len(BINS) + 2) + "|")
    for label in [*f["labels"], "wall"]:
        cells = []
        for n in BINS:
            v, mean, p90 = (f[k][str(n)][label] for k in ("bins", "means", "p90"))
            cells.append("-" if v is None else f"{v:.2f} / {mean:.2f} / {p90:.2f}")
        s = f["slope_ms_per_vehicle"][label]
        name = "wall ms of the step (not CPU)" if label == "wall" else label
        shown = name.replace("  ", "&nbsp;&nbsp;")
        print(f"| {shown} | {' | '.join(cells)} | {'-' if s is None else f'{s:.4f}'} |")
    head = " | ".join(f"{n} ({f['tail_steps'][str(n)]} steps)" for n in BINS)
    print(f"\nThe tail: mean CPU ms over the steps above {TAIL_TIMES:g} times the bin's median")
    print(f"| part | {head} |")
    print("| --- " * (len(BINS) + 1) + "|")
    for label in [*f["labels"], "wall"]:
        values = [f["tail"][str(n)][label] for n in BINS]
        if all(v is None or v < 0.5 for v in values):
            continue  # the parts of the tail worth reading
        cells = ["-" if v is None else f"{v:.1f}" for v in values]
        shown = label.replace("  ", "&nbsp;&nbsp;")
        print(f"| {shown} | {' | '.join(cells)} |")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("scenario", help="scenario name or folder (cosim run's)")
    p.add_argument("--until", type=float, default=160.0, help="simulated s")
    p.add_argument("--out", default=None, help="run folder (default: a new /tmp folder)")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="a scenario setting of the run (cosim run --set; repeatable)",
    )
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    if args.until <= 0:
        p.error(f"--until {args.until}: expected simulated seconds > 0")
    out = args.out or f"/tmp/grid_parts_{os.getpid()}"
    timers = Timers()
    install(timers)
    gc.callbacks.append(timers.gc_callback)
    from cosim.cli.main import main as cosim_main

    load0 = os.getloadavg()
    c0, w0 = time.process_time(), time.perf_counter()
    sets = [arg for kv in args.set for arg in ("--set", kv)]
    run = ["run", args.scenario, "--until", f"{args.until:g}", "--out", out, "--quiet"]
    code = cosim_main([*run, "--no-html", *sets])
    cpu, wall = time.process_time() - c0, time.perf_counter() - w0
    f = figures(timers.rows)
    print(
        f"cosim run {args.scenario} --until {args.until:g}: exit {code}, {len(timers.rows)} "
        f"steps, most active {f['max_active']}, process CPU {cpu:.0f} s over {wall:.0f} s wall"
        + (f"; {' '.join(args.set)}" if args.set else "")
    )
    print_table(f)
    load1 = os.getloadavg()
    print(f"load average before {load0}, after {load1}, {os.cpu_count()} cores")
    if args.json:
        doc = {**f, "cpu_s": cpu, "wall_s": wall, "load": [load0, load1], "out": out}
        print(json.dumps({**doc, "sets": args.set}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
