"""The incremental planner and its reference on a real run's updates, side by side.

    python bench/planner_shadow.py [--scenario four_way_dense] [--seconds 150] [--json]

Runs ``cosim run SCENARIO --until SECONDS`` in this process (embedded: real SUMO, tracker
and filter) with every ``CrossingPlanner`` shadowed by a second one built with
``incremental=False``: each update's inputs go to the run's planner (incremental, the
default) and then to its shadow, so both see the same load, and the two results are
compared (every plan field, profile breaks and coefficients bit for bit); the run goes on
with the incremental planner's plans. Printed: the updates, whether every one was
identical, the CPU time per update of each [ms] (mean, p99; ratio of the means; the two
calls of an update in turn one first, the other first), and the
(open plan, check) pairs evaluated per update by each (``CrossingPlanner.counts``: mean,
p99, max). The load average at the start and the end; the last line with ``--json`` is
one JSON object. The run folder is a temporary one.

``--baseline DIR`` runs the same in a fresh process for the source tree DIR and then for
this tree (``--repeat`` times, in turn), each tree first on ``sys.path``
(``PLANNER_BENCH_TREE``), and prints both trees' figures side by side with the ratio
baseline / this tree of the incremental planner's mean and p99 CPU time per update. The
two runs are separate co-simulations (their updates differ once a wall-time column or
the machine's load changes a run, not its plans: both trees' plans are compared with
their own reference in their own run).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# PLANNER_BENCH_TREE: run another source tree (a baseline) with this script
sys.path.insert(0, os.environ.get("PLANNER_BENCH_TREE", str(ROOT)))

from cosim.cli.main import main as cosim_main  # noqa: E402
from planner import scheduler  # noqa: E402


def _same(a, b) -> bool:
    fields = [f.name for f in dataclasses.fields(a) if f.name != "trajectory"]
    pa, pb = a.trajectory.profile, b.trajectory.profile
    return (
        all(getattr(a, f) == getattr(b, f) for f in fields)
        and np.array_equal(pa.breaks, pb.breaks)
        and np.array_equal(pa.coefficients, pb.coefficients)
    )


def shadowed(scenario: str, seconds: float) -> dict[str, object]:
    cls = scheduler.CrossingPlanner
    init, update, obey = cls.__init__, cls.update, cls.obey_signals
    costs: dict[str, list[float]] = {"incremental": [], "reference": []}
    evaluated: dict[str, list[int]] = {"incremental": [], "reference": []}
    identical = [True]

    def shadow_init(self, geometry, params=None, clock=time.perf_counter, incremental=True):
        init(self, geometry, params, clock, incremental)
        if incremental:
            self._shadow = cls(geometry, params, clock, incremental=False)

    def shadow_obey(self, signals):
        obey(self, signals)
        if self.incremental:
            obey(self._shadow, signals)

    def shadow_update(self, t, automated, human=()):
        if not self.incremental:
            return update(self, t, automated, human)
        # in turn first and second (the first of two calls pays for what the second
        # finds warm in the processor's caches)
        first = len(costs["incremental"]) % 2 == 0
        start = time.process_time()
        if first:
            mine = update(self, t, automated, human)
        else:
            theirs = update(self._shadow, t, automated, human)
        middle = time.process_time()
        if first:
            theirs = update(self._shadow, t, automated, human)
        else:
            mine = update(self, t, automated, human)
        end = time.process_time()
        costs["incremental"].append(middle - start if first else end - middle)
        costs["reference"].append(end - middle if first else middle - start)
        evaluated["incremental"].append(self.counts.evaluated)
        evaluated["reference"].append(self._shadow.counts.evaluated)
        identical[0] &= mine.released == theirs.released and len(mine.plans) == len(theirs.plans)
        identical[0] &= all(_same(a, b) for a, b in zip(mine.plans, theirs.plans, strict=False))
        return mine

    cls.__init__, cls.update, cls.obey_signals = shadow_init, shadow_update, shadow_obey
    try:
        out = Path(tempfile.mkdtemp(prefix="planner_shadow_"))
        code = cosim_main(
            [
                *("run", scenario, "--until", f"{seconds:g}", "--quiet", "--no-html"),
                *("--out", str(out / "run")),
            ]
        )
    finally:
        cls.__init__, cls.update, cls.obey_signals = init, update, obey
    result: dict[str, object] = {
        "scenario": scenario,
        "seconds": seconds,
        "exit": code,
        "updates": len(costs["incremental"]),
        "identical": identical[0],
    }
    for name, cost in costs.items():
        ms = 1e3 * np.asarray(cost)
        n = np.asarray(evaluated[name])
        result[name] = {
            "update_ms_mean": float(ms.mean()),
            "update_ms_p99": float(np.percentile(ms, 99)),
            "evaluated_mean": float(n.mean()),
            "evaluated_p99": float(np.percentile(n, 99)),
            "evaluated_max": int(n.max()),
        }
    return result


def side_by_side(args) -> int:
    trees = {"baseline": str(Path(args.baseline).resolve()), "this tree": str(ROOT)}
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    command = [sys.executable, str(Path(__file__).resolve()), "--json"]
    command += ["--scenario", args.scenario, "--seconds", f"{args.seconds:g}"]
    for _ in range(args.repeat):
        for name, tree in trees.items():
            env = dict(os.environ, PLANNER_BENCH_TREE=tree, PYTHONPATH=tree)
            done = subprocess.run(command, env=env, capture_output=True, text=True, check=False)
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
    identical = all(r["identical"] for rs in runs.values() for r in rs)
    print(
        f"{args.scenario} {args.seconds:g} s, {args.repeat} run(s) per tree in turn; every "
        f"update identical to its reference in every run: {'yes' if identical else 'NO'}"
    )
    for key in ("update_ms_mean", "update_ms_p99", "evaluated_mean"):
        a = float(np.median([r["incremental"][key] for r in runs["baseline"]]))
        b = float(np.median([r["incremental"][key] for r in runs["this tree"]]))
        print(f"  incremental {key}: baseline {a:.3f}, this tree {b:.3f}, ratio {a / b:.2f}")
    for name in trees:
        print(f"  {name}: updates per run {[r['updates'] for r in runs[name]]}")
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps({"identical": identical, "runs": runs}))
    return 0 if identical else 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=150.0)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--baseline", help="a source tree to run side by side with this one")
    parser.add_argument("--repeat", type=int, default=1, help="with --baseline: runs per tree")
    args = parser.parse_args(argv)
    print(f"load average at start: {os.getloadavg()}", flush=True)
    if args.baseline:
        return side_by_side(args)
    r = shadowed(args.scenario, args.seconds)
    print(
        f"{r['scenario']} {r['seconds']:g} s (exit {r['exit']}), {r['updates']} updates, "
        f"plans identical: {'yes' if r['identical'] else 'NO'}"
    )
    for name in ("incremental", "reference"):
        f = r[name]
        print(
            f"{name}: update mean {f['update_ms_mean']:.2f} ms, p99 {f['update_ms_p99']:.1f} ms; "  # type: ignore[index]
            f"pairs evaluated per update mean {f['evaluated_mean']:.1f}, p99 "  # type: ignore[index]
            f"{f['evaluated_p99']:.0f}, max {f['evaluated_max']:.0f}"  # type: ignore[index]
        )
    ratio = r["reference"]["update_ms_mean"] / r["incremental"]["update_ms_mean"]  # type: ignore[index]
    r["ratio_reference_to_incremental"] = ratio
    print(f"reference / incremental mean update time: {ratio:.2f}")
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(r))
    return 0 if r["identical"] else 1


if __name__ == "__main__":
    raise SystemExit(main())
