"""Where the planner's slot searches spend their time, on the planner-alone replay.

    python bench/slot_search.py [--scenario four_way_dense] [--seconds 150] [--json]

Replays the scenario's demand as ``bench/planner_incremental.py`` does and times, in the
incremental planner only (CPU time, ``time.process_time``, no profiler), every
``_schedule`` call and the parts of its searches: the approach profiles
(``plan_profile`` and the stop-and-wait alternatives), the spacing checks
(``_spacing_ok``) and the barrier checks (``_barrier_ok``). Printed: the searches, the
candidate arrivals per search (mean, p99, max: every ``plan_profile`` call of a search),
the checks per search, the CPU time per search (mean, p99, max) and per part, and each
part's share of the searches' time; and the share of the updates' time in ``_schedule``.
The timers add a few microseconds per call: compare parts with each other, not with the
untimed bench. The load average at the start and the end. ``PLANNER_BENCH_TREE=DIR`` times
the planner of source tree DIR instead (a baseline).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# PLANNER_BENCH_TREE: time another source tree's planner (a baseline) with this script
sys.path.insert(0, os.environ.get("PLANNER_BENCH_TREE", str(ROOT)))

from bench.planner_incremental import replay  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from cosim.sumo.junction import read_junction  # noqa: E402
from planner import scheduler  # noqa: E402

PARTS = ("plan_profile", "stop_and_go_profiles", "_spacing_ok", "_barrier_ok")


def timed(scenario_name: str, seconds: float) -> dict[str, object]:
    cls = scheduler.CrossingPlanner
    saved = {
        "update": cls.update,
        "_schedule": cls._schedule,
        "_spacing_ok": cls._spacing_ok,
        "_barrier_ok": cls._barrier_ok,
        "plan_profile": scheduler.plan_profile,
        "stop_and_go_profiles": scheduler.stop_and_go_profiles,
    }
    searches: list[dict[str, float]] = []
    active: list[dict[str, float] | None] = [None]
    update_time = [0.0]

    def timed_generator(name, fn):
        # a generator: its work is done at each next(), timed one by one
        def wrapper(*args, **kwargs):
            current = active[0]
            if current is None:
                yield from fn(*args, **kwargs)
                return
            current[name + " calls"] += 1
            iterator = fn(*args, **kwargs)
            while True:
                start = time.process_time()
                try:
                    item = next(iterator)
                except StopIteration:
                    current[name] += time.process_time() - start
                    return
                current[name] += time.process_time() - start
                yield item

        return wrapper

    def part(name, fn, method):
        def wrapper(*args, **kwargs):
            current = active[0]
            if current is None or (method and not args[0].incremental):
                return fn(*args, **kwargs)
            start = time.process_time()
            try:
                return fn(*args, **kwargs)
            finally:
                current[name] += time.process_time() - start
                current[name + " calls"] += 1

        return wrapper

    def schedule(self, *args, **kwargs):
        if not self.incremental:
            return saved["_schedule"](self, *args, **kwargs)
        current = {k: 0.0 for name in PARTS for k in (name, name + " calls")}
        active[0] = current
        start = time.process_time()
        try:
            return saved["_schedule"](self, *args, **kwargs)
        finally:
            current["total"] = time.process_time() - start
            active[0] = None
            searches.append(current)

    def update(self, *args, **kwargs):
        if not self.incremental:
            return saved["update"](self, *args, **kwargs)
        start = time.process_time()
        try:
            return saved["update"](self, *args, **kwargs)
        finally:
            update_time[0] += time.process_time() - start

    cls.update, cls._schedule = update, schedule
    cls._spacing_ok = part("_spacing_ok", saved["_spacing_ok"], True)
    cls._barrier_ok = part("_barrier_ok", saved["_barrier_ok"], True)
    scheduler.plan_profile = part("plan_profile", saved["plan_profile"], False)
    scheduler.stop_and_go_profiles = timed_generator(
        "stop_and_go_profiles", saved["stop_and_go_profiles"]
    )
    try:
        scenario = load_scenario(scenario_name)
        p = scenario.planner
        geometry = read_junction(
            scenario.files.net,
            scenario.control_zone.junction,
            p.vehicle_width,
            p.lateral_margin,
            lateral_clearance=scenario.envelope.lateral_clearance,
        )
        replay(scenario, geometry, seconds)
    finally:
        cls.update, cls._schedule = saved["update"], saved["_schedule"]
        cls._spacing_ok, cls._barrier_ok = saved["_spacing_ok"], saved["_barrier_ok"]
        scheduler.plan_profile = saved["plan_profile"]
        scheduler.stop_and_go_profiles = saved["stop_and_go_profiles"]

    def stats(values) -> dict[str, float]:
        a = np.asarray(values, dtype=float)
        if a.size == 0:
            return {"mean": 0.0, "p99": 0.0, "max": 0.0}
        return {"mean": float(a.mean()), "p99": float(np.percentile(a, 99)), "max": float(a.max())}

    total = sum(s["total"] for s in searches)
    out: dict[str, object] = {
        "scenario": scenario_name,
        "seconds": seconds,
        "searches": len(searches),
        "candidates": stats([s["plan_profile calls"] for s in searches]),
        "search_ms": stats([1e3 * s["total"] for s in searches]),
        "schedule_share_of_updates": total / update_time[0] if update_time[0] else 0.0,
    }
    for name in PARTS:
        spent = sum(s[name] for s in searches)
        out[name] = {
            "calls_per_search": stats([s[name + " calls"] for s in searches]),
            "us_per_call": 1e6 * spent / max(1.0, sum(s[name + " calls"] for s in searches)),
            "share": spent / total if total else 0.0,
        }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=150.0)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    print(f"load average at start: {os.getloadavg()}", flush=True)
    r = timed(args.scenario, args.seconds)
    c, m = r["candidates"], r["search_ms"]
    print(
        f"{r['scenario']} {r['seconds']:g} s: {r['searches']} searches (_schedule), "
        f"{100 * r['schedule_share_of_updates']:.0f} % of the updates' CPU time; candidate "  # type: ignore[operator]
        f"arrivals per search mean {c['mean']:.1f}, p99 {c['p99']:.0f}, max {c['max']:.0f}; "  # type: ignore[index]
        f"CPU per search mean {m['mean']:.2f} ms, p99 {m['p99']:.1f}, max {m['max']:.1f}"  # type: ignore[index]
    )
    for name in PARTS:
        f = r[name]
        k = f["calls_per_search"]  # type: ignore[index]
        print(
            f"  {name}: {k['mean']:.1f} calls per search (max {k['max']:.0f}), "
            f"{f['us_per_call']:.0f} us per call, {100 * f['share']:.0f} % of the searches"  # type: ignore[index]
        )
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(r))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
