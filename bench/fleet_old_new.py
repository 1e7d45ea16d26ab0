"""``Fleet.step_columns`` of an older ``cosim/control/fleet.py`` against this tree's, side by side.

    python bench/fleet_replay.py four_way 120 /tmp/fw120.pkl
    python bench/fleet_old_new.py /tmp/fw120.pkl --old DIR|COMMIT [--passes 3]

In one process: the old tree's ``cosim/control/fleet.py`` loaded as a module of its own
(everything it imports from this tree) and this tree's, each with its own fleet of the
recording's scenario, fed the same recorded steps (``bench/fleet_replay.py``). A step
whose vehicles and plan revisions are those of the step before continues from each
fleet's own states, as a running fleet does (the fleet node changes a vehicle only on
joins, leaves and plans); any other step puts both fleets in the recorded state
(``fleet_at``). Every output column of the two fleets is compared bit for bit at every
step (an exit status of 1 names the first that differs); the two calls alternate which
goes first, and each fleet has its own relation rule (its caches fill as in a run).
Printed: the main thread's CPU time (``time.thread_time``) per SUMO step
(a first pass untimed: the compiled kernels loaded), median and mean over the steps, the
least-squares slope over the steps with 10-40
vehicles, per fleet and their ratio; compare within one run.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.fleet_replay import fleet_at, load, make_replay_fleet  # noqa: E402
from bench.source_tree import baseline_tree  # noqa: E402
from cosim.control.relations import PairRule  # noqa: E402

RANGE = (10, 40)
FIELDS = ("ids", "X", "U", "udot", "revision", "reference", "error", "counts", "summary")


def old_fleet_module(tree: Path):  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location(
        "fleet_old", tree / "cosim" / "control" / "fleet.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["fleet_old"] = module  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def same_bits(a, b) -> bool:  # type: ignore[no-untyped-def]
    if isinstance(a, np.ndarray):
        return a.shape == b.shape and a.dtype == b.dtype and a.tobytes() == b.tobytes()
    return bool(a == b)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("recording", type=Path)
    p.add_argument("--old", required=True, help="a folder or a commit (bench/source_tree.py)")
    p.add_argument("--passes", type=int, default=3, help="passes over the recorded steps")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    old_mod = old_fleet_module(baseline_tree(args.old))
    rec = load(args.recording)
    template = make_replay_fleet(rec, True)

    def make(cls):  # type: ignore[no-untyped-def]
        r = template.rule  # each fleet its own rule: its caches fill as the keys come
        rule = None if r is None else PairRule(r.lanes, r.params, r.margin, r.braking_decel,
                                               r.barrier_offset)  # fmt: skip
        return cls(template.kernel, template.safety, template.dt, template.substeps, rule=rule)

    fleets = {"old": make(old_mod.Fleet), "new": make(type(template))}
    plans: dict[str, dict] = {"old": {}, "new": {}}  # each its own trajectories (their caches)
    times: dict[str, list[float]] = {"old": [], "new": []}
    counts: list[int] = []
    for pass_ in range(args.passes + 1):  # the first untimed: every kernel loaded
        prev: tuple | None = None
        for k, s in enumerate(rec.steps):
            key = (s.ids, s.revisions)
            for name, f in fleets.items():
                if key != prev:
                    fleet_at(f, rec, k, plans[name])
            prev = key
            order = ("old", "new") if k % 2 == 0 else ("new", "old")
            out = {}
            for name in order:
                t0 = time.thread_time()
                out[name] = fleets[name].step_columns(s.t0, s.world)
                if pass_:
                    times[name].append(time.thread_time() - t0)
            for field in FIELDS:
                if not same_bits(getattr(out["old"], field), getattr(out["new"], field)):
                    print(f"step {k} (t0 = {s.t0:.1f} s): {field} differs", file=sys.stderr)
                    return 1
            if pass_:
                counts.append(len(s.ids))
    n = np.array(counts, dtype=float)
    in_range = (n >= RANGE[0]) & (n <= RANGE[1])
    figures = {}
    for name, t in times.items():
        us = np.array(t) * 1e6
        slope = float(np.polyfit(n[in_range], us[in_range], 1)[0]) if in_range.sum() > 2 else None
        figures[name] = {
            "median_us": statistics.median(us.tolist()),
            "mean_us": float(us.mean()),
            "slope_us_per_vehicle": slope,
        }
    print(
        f"{len(rec.steps)} steps of {rec.seconds:.0f} s of {rec.scenario} x {args.passes} passes, "
        f"{n.mean():.1f} vehicles on average, {int(in_range.sum())} with 10-40; outputs identical"
    )
    print("| `Fleet.step_columns` | median [us per step] | mean | slope [us per vehicle] |")
    print("|---|---|---|---|")
    for name, fig in figures.items():
        slope = fig["slope_us_per_vehicle"]
        print(
            f"| {name} | {fig['median_us']:.1f} | {fig['mean_us']:.1f} | "
            f"{'-' if slope is None else f'{slope:.2f}'} |"
        )
    ratio = figures["new"]["median_us"] / figures["old"]["median_us"]
    print(f"new / old: median {ratio:.3f}")
    if args.json:
        print(json.dumps(figures))
    return 0


if __name__ == "__main__":
    sys.exit(main())
