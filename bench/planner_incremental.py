"""The incremental planner against its cache-free reference, the planner alone, side by side.

    python bench/planner_incremental.py [--scenario four_way_dense] [--seconds 150]
                                        [--repeat 3] [--json]

The scenario's demand is replayed as in ``bench/policy_cost.py`` (perfect tracking, the
departure guard, the planner called every SUMO step) into ``CrossingPlanner`` (the
default, ``incremental=True``), and every update's inputs are given at once to a second
planner built with ``incremental=False``: the two updates of a step run one after the
other (in turn one first, the other first), so both see the same load. Checked: every
update's plans are the same bit for bit (profile breaks and coefficients, every field).

``--baseline DIR|COMMIT`` (``bench/source_tree.py``) replays the same demand with a second
source tree's planner, side by side: every repeat runs this script once for the baseline
and once for this tree (in turn one first), each in a fresh process with that tree first
on ``sys.path`` (``PLANNER_BENCH_TREE``), and compares a digest of every update's plans and
releases of the incremental planner (same plans bit for bit across the trees) and the CPU
time per update (mean, p99, max; medians over repeats; ratio baseline / this tree).
Printed per planner: the median over repeats of the mean and p99 CPU time per update
[ms], the ratio reference / incremental of the mean (per repeat, and the median), and the
pair evaluations of the open plans' re-check per update (``CrossingPlanner.counts``:
mean, p99, max; the same every repeat). The load average is printed at the start and the
end; the last line with ``--json`` is one JSON object.
"""

from __future__ import annotations

import argparse
import dataclasses
import hashlib
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# the tree whose planner is measured: this one, or a baseline's (--baseline runs this
# script again in a fresh process with PLANNER_BENCH_TREE set)
sys.path.insert(0, os.environ.get("PLANNER_BENCH_TREE", str(ROOT)))

from bench.policy_cost import INSERTION_S, _demand, insertion_clear  # noqa: E402
from cosim.runtime.junctions import scenario_junction  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from planner import CrossingPlanner, VehicleState  # noqa: E402


def _to_raw(route, s: float) -> float:
    """Raw arc length [m] of smooth ``s`` [m]: the inverse of ``MovementRoute.to_smooth``,
    linear beyond the table as it is (``np.interp`` alone would hold a vehicle past the
    exit at the table's end, its plan running on: a deviation and a re-plan every step)."""
    if s <= route.smooth_s[0]:
        return float(route.raw_s[0] + (s - route.smooth_s[0]))
    if s >= route.smooth_s[-1]:
        return float(route.raw_s[-1] + (s - route.smooth_s[-1]))
    return float(np.interp(s, route.smooth_s, route.raw_s))


def _same(a, b) -> bool:
    fields = [f.name for f in dataclasses.fields(a) if f.name != "trajectory"]
    pa, pb = a.trajectory.profile, b.trajectory.profile
    return (
        all(getattr(a, f) == getattr(b, f) for f in fields)
        and np.array_equal(pa.breaks, pb.breaks)
        and np.array_equal(pa.coefficients, pb.coefficients)
    )


def _digest(update, digest) -> None:
    """Feed every plan field (floats as hex) and profile array of ``update`` to ``digest``."""
    digest.update(repr(update.released).encode())
    for plan in update.plans:
        for f in dataclasses.fields(plan):
            value = getattr(plan, f.name)
            if f.name == "trajectory":
                digest.update(value.profile.breaks.tobytes())
                digest.update(value.profile.coefficients.tobytes())
            elif isinstance(value, float):
                digest.update(value.hex().encode())
            else:
                digest.update(repr(value).encode())


def replay(scenario, geometry, seconds: float) -> dict[str, object]:
    params = scenario.planner
    planners = {
        "incremental": CrossingPlanner(geometry, params),
        "reference": CrossingPlanner(geometry, params, incremental=False),
    }
    lead = planners["incremental"]
    dt = scenario.run.dt_sumo
    pending = [
        (t, vid, geometry.movement_for(f"{edges[0]}_{lane}", edges[1:]).id)
        for t, vid, edges, lane in _demand(scenario, seconds)
    ]
    brake = -params.a_min
    history: dict[str, object] = {}
    costs: dict[str, list[float]] = {name: [] for name in planners}
    evaluated: dict[str, list[int]] = {name: [] for name in planners}
    pairs: list[int] = []
    identical = True
    digest = hashlib.sha256()
    for k in range(round(seconds / dt) + 1):
        t = round(k * dt, 6)
        states = []
        for vid, plan in history.items():
            route = lead.routes[plan.movement_id]
            s = float(plan.trajectory.arc_length(t))
            if s > route.exit + scenario.control_zone.release_distance:
                continue
            raw = _to_raw(route, s)
            v = max(0.0, float(plan.trajectory.speed(t)))
            states.append(VehicleState(vid, plan.movement_id, raw, v))
        waiting = []
        for item in pending:
            due, vid, movement_id = item
            if due > t + 1e-9:
                waiting.append(item)
                continue
            if insertion_clear(lead.routes, movement_id, states, params, brake):
                states.append(VehicleState(vid, movement_id, INSERTION_S, params.v_max))
            else:
                waiting.append(item)
        pending = waiting
        updates = {}
        # in turn first and second (the first of two calls pays for what the second finds
        # warm in the processor's caches)
        for name in sorted(planners, reverse=k % 2 == 1):
            planner = planners[name]
            start = time.process_time()
            updates[name] = planner.update(t, states)
            costs[name].append(time.process_time() - start)
            evaluated[name].append(planner.counts.evaluated)
        pairs.append(lead.counts.pairs)
        a, b = updates["incremental"], updates["reference"]
        identical &= a.released == b.released and len(a.plans) == len(b.plans)
        identical &= all(_same(x, y) for x, y in zip(a.plans, b.plans, strict=False))
        _digest(a, digest)
        for plan in a.plans:
            history[plan.vehicle_id] = plan
        for vid in a.released:
            history.pop(vid, None)
    out: dict[str, object] = {
        "identical": identical,
        "updates": len(pairs),
        "digest": digest.hexdigest(),
    }
    for name in planners:
        ms = 1e3 * np.asarray(costs[name])
        n = np.asarray(evaluated[name])
        out[name] = {
            "update_ms_mean": float(ms.mean()),
            "update_ms_p99": float(np.percentile(ms, 99)),
            "update_ms_max": float(ms.max()),
            "evaluated_mean": float(n.mean()),
            "evaluated_p99": float(np.percentile(n, 99)),
            "evaluated_max": int(n.max()),
        }
    out["pairs_mean"] = float(np.mean(pairs))
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=150.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--baseline", help="a source tree (folder or commit) to compare with")
    args = parser.parse_args(argv)
    print(f"load average at start: {os.getloadavg()}", flush=True)
    if args.baseline is not None:
        return _against(args)
    scenario = load_scenario(args.scenario)
    geometry = scenario_junction(scenario)
    runs = [replay(scenario, geometry, args.seconds) for _ in range(args.repeat)]
    result: dict[str, object] = {
        "scenario": args.scenario,
        "seconds": args.seconds,
        "identical": all(r["identical"] for r in runs),
        "updates": runs[0]["updates"],
        "digests": sorted({str(r["digest"]) for r in runs}),
    }
    ratios = [
        r["reference"]["update_ms_mean"] / r["incremental"]["update_ms_mean"]  # type: ignore[index]
        for r in runs
    ]
    for name in ("incremental", "reference"):
        keys = runs[0][name].keys()  # type: ignore[union-attr]
        result[name] = {k: statistics.median(r[name][k] for r in runs) for k in keys}  # type: ignore[index]
    result["ratio_reference_to_incremental"] = statistics.median(ratios)
    result["ratios"] = ratios
    print(
        f"{args.scenario} {args.seconds:g} s, {result['updates']} updates, plans identical: "
        f"{'yes' if result['identical'] else 'NO'}"
    )
    for name in ("incremental", "reference"):
        r = result[name]
        print(
            f"{name}: update mean {r['update_ms_mean']:.2f} ms, p99 {r['update_ms_p99']:.1f} ms; "  # type: ignore[index]
            f"pairs evaluated per update mean {r['evaluated_mean']:.1f}, p99 "  # type: ignore[index]
            f"{r['evaluated_p99']:.0f}, max {r['evaluated_max']:.0f}"  # type: ignore[index]
        )
    print(
        f"reference / incremental mean update time: {result['ratio_reference_to_incremental']:.2f} "
        f"(per repeat {', '.join(f'{x:.2f}' for x in ratios)}); re-check pairs per update "
        f"{runs[0]['pairs_mean']:.1f} (mean, incremental)"
    )
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0 if result["identical"] else 1


def _against(args) -> int:
    """``--baseline``: this script once per tree and repeat, in fresh processes."""
    from bench.source_tree import baseline_tree

    trees = {"baseline": baseline_tree(args.baseline), "this tree": ROOT}
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    for k in range(args.repeat):
        for name in sorted(trees, reverse=k % 2 == 1):
            env = {**os.environ, "PLANNER_BENCH_TREE": str(trees[name])}
            command = [sys.executable, __file__, "--scenario", args.scenario]
            command += ["--seconds", f"{args.seconds:g}", "--repeat", "1", "--json"]
            done = subprocess.run(command, env=env, capture_output=True, text=True, check=False)
            if not done.stdout.strip():
                raise SystemExit(f"{name} ({trees[name]}): no output; stderr:\n{done.stderr}")
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
    digests = {name: {d for r in runs[name] for d in r["digests"]} for name in trees}
    same = len(digests["baseline"]) == 1 and digests["baseline"] == digests["this tree"]
    print(
        f"{args.scenario} {args.seconds:g} s, {runs['this tree'][0]['updates']} updates, "
        f"{args.repeat} repeats per tree; plans of every update the same in both trees: "
        f"{'yes' if same else 'NO'}"
    )
    result: dict[str, object] = {"scenario": args.scenario, "seconds": args.seconds}
    result["same_plans"] = same
    for planner in ("incremental", "reference"):
        figures = {}
        for name in trees:
            figures[name] = {
                key: statistics.median(r[planner][key] for r in runs[name])
                for key in ("update_ms_mean", "update_ms_p99", "update_ms_max")
            }
        ratios = [
            b[planner]["update_ms_mean"] / n[planner]["update_ms_mean"]
            for b, n in zip(runs["baseline"], runs["this tree"], strict=True)
        ]
        b, n = figures["baseline"], figures["this tree"]
        print(
            f"{planner}: CPU per update mean {b['update_ms_mean']:.3f} -> "
            f"{n['update_ms_mean']:.3f} ms, p99 {b['update_ms_p99']:.2f} -> "
            f"{n['update_ms_p99']:.2f} ms, max {b['update_ms_max']:.1f} -> "
            f"{n['update_ms_max']:.1f} ms (baseline -> this tree, medians); baseline / this "
            f"tree of the mean {statistics.median(ratios):.2f} (per repeat "
            f"{', '.join(f'{x:.2f}' for x in ratios)})"
        )
        result[planner] = {**figures, "ratios": ratios}
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0 if same else 1


if __name__ == "__main__":
    raise SystemExit(main())
