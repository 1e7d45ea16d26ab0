"""The planners of a district alone, on the world snapshots of a real run, side by side.

    python bench/planner_worlds.py record DIR --until 160 --worlds FILE
    python bench/planner_worlds.py replay DIR --worlds FILE [--repeat 3] [--until T]
                                   [--baseline COMMIT|DIR] [--profile OUT] [--json]

``record`` runs ``cosim run DIR --until T`` (embedded, in this process) and writes every
world snapshot the planner node is handed (``PlannerNode.handle``), encoded as on the
bus, to FILE. ``replay`` builds the scenario's planner node (one ``CrossingPlanner`` per
controlled junction, as ``cosim run`` does) and hands it the recorded snapshots in turn:
the planners see the run's observed states (open loop: the run's plans were made by the
recording tree), so two trees make the same plans exactly when their planners do. Printed:
a digest of every plan published (the encoded plan messages) and of the revisions the node
returns; per bin of active automated vehicles (within 10 % of 50 / 100 / 150 / 200), the
median and mean CPU ms per step (the main thread's ``time.thread_time``) of the whole
``PlannerNode.handle`` and of the nine updates, for the steps that publish no plan (no
slot search) and for the others; per junction its median update CPU in the 150 bin; and
the least-squares slope [ms per vehicle] of a step without plans over 1-200 active.
``--profile OUT`` writes a cProfile of one replay instead of timing it.

``--baseline`` replays the same file with a second source tree (``bench/source_tree.py``)
in fresh processes, the trees in turn (``--repeat`` each), and prints both trees'
figures side by side (medians over the repeats), with whether the digests agree.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import statistics
import struct
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# the tree whose planners are measured: this one, or a baseline's (--baseline runs this
# script again in a fresh process with PLANNER_BENCH_TREE set)
sys.path.insert(0, os.environ.get("PLANNER_BENCH_TREE", str(ROOT)))

BINS = (50, 100, 150, 200)
BIN_HALF_WIDTH = 0.1
SLOPE_UP_TO = 200


def record(scenario: str, until: float, worlds: Path) -> int:
    from cosim.bus import messages as msg
    from cosim.cli.main import main as cosim_main
    from cosim.runtime.planner_node import PlannerNode

    original = PlannerNode.handle
    with worlds.open("wb") as out:

        def handle(node, world):
            payload = msg.encode(world)
            out.write(struct.pack("<I", len(payload)))
            out.write(payload)
            return original(node, world)

        PlannerNode.handle = handle  # type: ignore[method-assign]
        folder = f"/tmp/planner_worlds_{os.getpid()}"
        return cosim_main(
            ["run", scenario, "--until", f"{until:g}", "--out", folder, "--quiet", "--no-html"]
        )


def _read(worlds: Path, until: float):
    from cosim.bus import messages as msg

    data = worlds.read_bytes()
    offset, out = 0, []
    while offset + 4 <= len(data):
        (n,) = struct.unpack_from("<I", data, offset)
        if offset + 4 + n > len(data):
            break  # a record still being written: its last snapshot is not whole yet
        world = msg.decode(msg.World, data[offset + 4 : offset + 4 + n])
        offset += 4 + n
        if world.t > until:
            break
        out.append(world)
    return out


def _node(scenario_name: str, published: list):
    from cosim.bus.keys import Keys
    from cosim.runtime.junctions import scenario_junction
    from cosim.runtime.planner_node import PlannerNode
    from cosim.scenario.loader import load_scenario
    from planner import CrossingPlanner

    scenario = load_scenario(scenario_name)
    p = scenario.planner
    geometries = [scenario_junction(scenario, junction) for junction in scenario.control_zone.ids]
    planners = [CrossingPlanner(g, p) for g in geometries]
    return PlannerNode(
        None,  # type: ignore[arg-type]
        Keys(scenario.name),
        planners,
        publish=lambda vid, payload: published.append((vid, payload)),
    )


def replay(scenario: str, worlds: Path, until: float, profile: str | None) -> dict:
    from cosim.bus import messages as msg
    from planner import check_kernels, scheduler

    check_kernels.warm()
    steps = _read(worlds, until)
    published: list[tuple[str, bytes]] = []
    node = _node(scenario, published)
    per_junction: dict[str, float] = {}
    update = scheduler.CrossingPlanner.update

    updates: list[tuple[int, bool, float]] = []  # per update: vehicles, quiet, CPU s

    def timed(planner, t, automated, human=(), exits=None):
        t0 = time.thread_time()
        result = update(planner, t, automated, human, exits)
        cpu = time.thread_time() - t0
        j = planner.geometry.junction_id
        per_junction[j] = per_junction.get(j, 0.0) + cpu
        quiet = not (result.plans or result.released)
        updates.append((len(automated) + len(human), quiet, cpu))
        return result

    scheduler.CrossingPlanner.update = timed  # type: ignore[method-assign]
    digest = hashlib.sha256()
    rows = []
    if profile is not None:
        import cProfile

        profiler = cProfile.Profile()
        profiler.enable()
    for world in steps:
        per_junction.clear()
        before = len(published)
        t0 = time.thread_time()
        revisions = node.handle(world)
        cpu = time.thread_time() - t0
        active = int(np.count_nonzero(msg.flags(world.automated) & msg.flags(world.controlled)))
        rows.append((active, len(published) - before, cpu, dict(per_junction)))
        for vid, payload in published[before:]:
            digest.update(vid.encode())
            digest.update(payload)
        digest.update(repr(sorted(revisions.items())).encode())
    if profile is not None:
        profiler.disable()
        profiler.dump_stats(profile)
    return {
        "digest": digest.hexdigest(),
        "steps": len(rows),
        **_figures(rows),
        "per_update": _per_update(updates),
    }


def _per_update(updates: list[tuple[int, bool, float]]) -> dict:
    """One planner's update against its vehicles: the least-squares fixed cost and cost per
    vehicle [ms] of the updates that publish nothing, and the mean of those that do."""
    n = np.array([u[0] for u in updates], dtype=float)
    quiet = np.array([u[1] for u in updates])
    cpu = np.array([1e3 * u[2] for u in updates])
    slope, fixed = np.polyfit(n[quiet], cpu[quiet], 1) if quiet.sum() > 10 else (None, None)
    return {
        "quiet_updates": int(quiet.sum()),
        "quiet_fixed_ms": None if fixed is None else float(fixed),
        "quiet_per_vehicle_ms": None if slope is None else float(slope),
        "quiet_mean_ms": float(cpu[quiet].mean()) if quiet.any() else None,
        "quiet_mean_vehicles": float(n[quiet].mean()) if quiet.any() else None,
        "planning_updates": int((~quiet).sum()),
        "planning_mean_ms": float(cpu[~quiet].mean()) if (~quiet).any() else None,
    }


def _figures(rows) -> dict:
    active = np.array([r[0] for r in rows], dtype=float)
    plans = np.array([r[1] for r in rows])
    handle = np.array([1e3 * r[2] for r in rows])
    updates = np.array([1e3 * sum(r[3].values()) for r in rows])
    out: dict = {"bins": {}, "plans_published": int(plans.sum())}
    for n in BINS:
        sel = np.abs(active - n) <= BIN_HALF_WIDTH * n
        cell: dict = {"steps": int(sel.sum())}
        for name, mask in (("quiet", sel & (plans == 0)), ("planning", sel & (plans > 0))):
            cell[name] = {
                "steps": int(mask.sum()),
                "handle_median": float(np.median(handle[mask])) if mask.any() else None,
                "handle_mean": float(np.mean(handle[mask])) if mask.any() else None,
                "updates_median": float(np.median(updates[mask])) if mask.any() else None,
            }
        cell["all_mean"] = float(np.mean(handle[sel])) if sel.any() else None
        if n == 150 and sel.any():
            quiet = np.flatnonzero(sel & (plans == 0))
            junctions = sorted({j for i in quiet for j in rows[i][3]})
            cell["junctions_quiet_median"] = {
                j: float(np.median([1e3 * rows[i][3].get(j, 0.0) for i in quiet]))
                for j in junctions
            }
        out["bins"][str(n)] = cell
    low = np.flatnonzero((active > 0) & (active <= SLOPE_UP_TO) & (plans == 0))
    out["slope_quiet_ms_per_vehicle"] = (
        float(np.polyfit(active[low], handle[low], 1)[0]) if low.size > 10 else None
    )
    out["cpu_s"] = float(handle.sum() / 1e3)
    return out


def _f(value, spec: str = ".2f") -> str:
    """``value`` formatted, "-" for a figure with too few steps (None)."""
    return "-" if value is None else format(value, spec)


def _print(name: str, r: dict) -> None:
    print(f"{name}: {r['steps']} steps, {r['plans_published']} plans, digest {r['digest'][:16]}")
    print(
        f"  PlannerNode.handle CPU {r['cpu_s']:.2f} s; slope of a step without plans "
        f"{_f(r['slope_quiet_ms_per_vehicle'], '.4f')} ms per vehicle"
    )
    u = r["per_update"]
    print(
        f"  one planner's update publishing nothing ({u['quiet_updates']}): "
        f"{_f(u['quiet_fixed_ms'], '.3f')} ms + {_f(u['quiet_per_vehicle_ms'], '.4f')} ms per "
        f"vehicle (mean {_f(u['quiet_mean_ms'], '.3f')} ms at {_f(u['quiet_mean_vehicles'], '.1f')}"
        f" vehicles); publishing ({u['planning_updates']}): mean {_f(u['planning_mean_ms'])} ms"
    )
    for n in BINS:
        c = r["bins"][str(n)]
        q, p = c["quiet"], c["planning"]
        if not c["steps"]:
            continue
        print(
            f"  {n:>3} active ({c['steps']} steps): no plan ({q['steps']}) handle median "
            f"{_f(q['handle_median'])} ms, updates {_f(q['updates_median'])}; plans "
            f"({p['steps']}) handle median {_f(p['handle_median'])}, mean "
            f"{_f(p['handle_mean'])}; all steps mean {_f(c['all_mean'])}"
        )


def _against(args) -> int:
    from bench.source_tree import baseline_tree

    trees = {"baseline": baseline_tree(args.baseline), "this tree": ROOT}
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    for k in range(args.repeat):
        for name in sorted(trees, reverse=k % 2 == 1):
            env = {**os.environ, "PLANNER_BENCH_TREE": str(trees[name])}
            command = [sys.executable, __file__, "replay", args.scenario, "--worlds"]
            command += [str(args.worlds), "--until", f"{args.until:g}", "--repeat", "1", "--json"]
            done = subprocess.run(command, env=env, capture_output=True, text=True, check=False)
            if not done.stdout.strip():
                raise SystemExit(f"{name} ({trees[name]}): no output; stderr:\n{done.stderr}")
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
    digests = {name: {r["digest"] for r in runs[name]} for name in trees}
    same = len(digests["baseline"]) == 1 and digests["baseline"] == digests["this tree"]
    print(f"plans of every step the same in both trees: {'yes' if same else 'NO'} {digests}")
    result: dict = {"same_plans": same, "trees": {}}
    for name in trees:
        med = _median_run(runs[name])
        result["trees"][name] = med
        _print(f"{name} (median of {len(runs[name])})", med)
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0 if same else 1


def _median_run(runs: list[dict]) -> dict:
    """Every figure the median over the runs (digest: the first run's)."""

    def med(values):
        if isinstance(values[0], dict):
            return {k: med([v[k] for v in values]) for k in values[0]}
        if values[0] is None or isinstance(values[0], (str, list)):
            return values[0]  # a digest or the list of a run's digests: the first run's
        return statistics.median(values)

    return med(runs)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("mode", choices=("record", "replay"))
    parser.add_argument("scenario", help="scenario name or folder (cosim run's)")
    parser.add_argument("--worlds", type=Path, required=True, help="the recorded snapshots")
    parser.add_argument("--until", type=float, default=160.0, help="simulated s")
    parser.add_argument("--repeat", type=int, default=1)
    parser.add_argument("--baseline", help="a source tree (folder or commit) to compare with")
    parser.add_argument("--profile", help="write a cProfile of one replay here")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.until <= 0 or args.repeat < 1:
        parser.error(f"--until {args.until}, --repeat {args.repeat}: expected > 0 and >= 1")
    print(f"load average at start: {os.getloadavg()}", flush=True)
    if args.mode == "record":
        return record(args.scenario, args.until, args.worlds)
    if not args.worlds.is_file():
        parser.error(f"--worlds {args.worlds}: no such file (make it with `record`)")
    if args.baseline is not None:
        return _against(args)
    runs = [
        replay(args.scenario, args.worlds, args.until, args.profile) for _ in range(args.repeat)
    ]
    result = _median_run(runs)
    result["digests"] = sorted({r["digest"] for r in runs})
    _print("this tree", result)
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0 if len(result["digests"]) == 1 else 1


if __name__ == "__main__":
    raise SystemExit(main())
