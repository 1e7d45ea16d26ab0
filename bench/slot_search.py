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
untimed bench. The compiled checks (``planner/check_kernels.py``) are loaded before the
run and their one-off load printed apart (a tree without them skips it). The load average
at the start and the end. ``PLANNER_BENCH_TREE=DIR`` times
the planner of source tree DIR instead (a baseline). ``--set planner.KEY=VALUE`` (repeated)
overrides the scenario's planner settings, e.g. ``--set planner.search_checks=0`` (the
check cap off); the spacing + barrier checks per update (``CrossingPlanner.counts``) and
the vehicles the cap held are printed with the updates.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
# PLANNER_BENCH_TREE: time another source tree's planner (a baseline) with this script
sys.path.insert(0, os.environ.get("PLANNER_BENCH_TREE", str(ROOT)))

from bench.planner_incremental import replay  # noqa: E402
from cosim.runtime.junctions import scenario_junction  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from planner import scheduler  # noqa: E402

PARTS = ("plan_profile", "stop_and_go_profiles", "_spacing_ok", "_barrier_ok")


def relevant(route, reservations) -> int:
    """Reservations that share a conflict area or a lane relation with ``route``'s movement."""
    incoming, outgoing = route.movement.incoming.id, route.movement.outgoing.id
    n = 0
    for other in reservations:
        if (
            other.incoming in (incoming, *route.parallel)
            or other.outgoing in (outgoing, *route.parallel_exits)
            or any(cid in route.conflicts for cid in other.occupancies)
        ):
            n += 1
    return n


# the cost model's terms: per search, the count and its name
TERMS = (
    ("_barrier_ok calls", "barrier checks"),
    ("barrier samples", "barrier samples"),
    ("_spacing_ok calls", "spacing checks"),
    ("stop_and_go_profiles calls", "stop-and-go calls"),
    ("plan_profile calls", "candidate arrivals"),
    ("relevant", "relevant reservations"),
)


def cost_model(searches: list[dict[str, float]]) -> dict[str, object]:
    """Least squares of a search's CPU time [ms] on the counts of ``TERMS`` (and a constant).

    Per term: its coefficient [ms per unit], the share of the searches' summed time it
    accounts for (coefficient x summed count / summed time), its mean and max per search.
    """
    if len(searches) < len(TERMS) + 2:
        return {}
    y = np.array([1e3 * s["total"] for s in searches])
    x = np.array([[1.0] + [s[key] for key, _ in TERMS] for s in searches])
    coef, *_ = np.linalg.lstsq(x, y, rcond=None)
    fit = x @ coef
    r2 = 1.0 - float(((y - fit) ** 2).sum() / max(((y - y.mean()) ** 2).sum(), 1e-30))
    terms = {"constant": {"ms": float(coef[0]), "share": float(coef[0] * len(y) / y.sum())}}
    for k, (_, name) in enumerate(TERMS, start=1):
        col = x[:, k]
        terms[name] = {
            "ms": float(coef[k]),
            "share": float(coef[k] * col.sum() / y.sum()),
            "mean": float(col.mean()),
            "max": float(col.max()),
        }
    return {"r2": r2, "terms": terms}


def timed(
    scenario_name: str, seconds: float, cosim: bool = False, overrides: tuple[str, ...] = ()
) -> dict[str, object]:
    cls = scheduler.CrossingPlanner
    saved = {
        "update": cls.update,
        "_schedule": cls._schedule,
        "_spacing_ok": cls._spacing_ok,
        "_barrier_ok": cls._barrier_ok,
        "_search": cls._search,
        "plan_profile": scheduler.plan_profile,
        "stop_and_go_profiles": scheduler.stop_and_go_profiles,
    }
    searches: list[dict[str, float]] = []
    active: list[dict[str, float] | None] = [None]
    update_time = [0.0]
    updates: list[tuple[float, int]] = []  # per update: CPU time [s], searches in it
    checks: list[tuple[int, int]] = []  # per update: its searches' checks, vehicles capped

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

    def search(self, t, state, s, route, v_cross, earliest, reservations, *rest):
        current = active[0]
        if current is not None and self.incremental:
            # what a search could touch: every reservation, those sharing a conflict area
            # or a lane relation with the candidate's movement (the only ones that add a
            # forbidden interval, a lower bound, a leader or a crosser)
            current["reservations"] = max(current["reservations"], len(reservations))
            current["relevant"] = max(current["relevant"], relevant(route, reservations))
            current["speeds"] += 1
        return saved["_search"](self, t, state, s, route, v_cross, earliest, reservations, *rest)

    def barrier(self, t, route, t_a, v_cross, approach, crossers):
        current = active[0]
        if current is None or not self.incremental:
            return saved["_barrier_ok"](self, t, route, t_a, v_cross, approach, crossers)
        start = time.process_time()
        try:
            return saved["_barrier_ok"](self, t, route, t_a, v_cross, approach, crossers)
        finally:
            current["_barrier_ok"] += time.process_time() - start
            current["_barrier_ok calls"] += 1
            current["crossers"] = max(current["crossers"], len(crossers.others))
            hit = crossers.samples.get((t_a, v_cross))
            if hit is not None and hit[2] is not None:
                current["barrier samples"] += len(hit[2])

    def schedule(self, *args, **kwargs):
        if not self.incremental:
            return saved["_schedule"](self, *args, **kwargs)
        current = {k: 0.0 for name in PARTS for k in (name, name + " calls")}
        current.update(
            {k: 0.0 for k in ("reservations", "relevant", "crossers", "barrier samples", "speeds")}
        )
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
        before = len(searches)
        start = time.process_time()
        result = None
        try:
            result = saved["update"](self, *args, **kwargs)
            return result
        finally:
            spent = time.process_time() - start
            update_time[0] += spent
            updates.append((spent, len(searches) - before))
            # a baseline tree may have neither
            checks.append((getattr(self.counts, "checks", 0), len(getattr(result, "capped", ()))))

    cls.update, cls._schedule = update, schedule
    cls._spacing_ok = part("_spacing_ok", saved["_spacing_ok"], True)
    cls._barrier_ok = barrier
    cls._search = search
    scheduler.plan_profile = part("plan_profile", saved["plan_profile"], False)
    scheduler.stop_and_go_profiles = timed_generator(
        "stop_and_go_profiles", saved["stop_and_go_profiles"]
    )
    warm_s = None
    try:
        # untimed: numba's one-off load of the planner's compiled checks (a tree that has
        # them), which the first search of a process pays (printed apart)
        from planner import check_kernels

        start = time.perf_counter()
        check_kernels.warm()
        warm_s = time.perf_counter() - start
    except ImportError:
        pass
    try:
        pairs = dict(item.split("=", 1) for item in overrides)
        scenario = load_scenario(scenario_name, pairs)
        geometry = scenario_junction(scenario)
        if cosim:
            from cosim.cli.main import main as cosim_main

            out_dir = Path(tempfile.mkdtemp(prefix="slotbound_search_"))
            run = ["run", scenario_name, "--until", f"{seconds:g}", "--quiet", "--no-html"]
            for item in overrides:
                run += ["--set", item]
            cosim_main([*run, "--out", str(out_dir / "run")])
        else:
            replay(scenario, geometry, seconds)
    finally:
        cls.update, cls._schedule = saved["update"], saved["_schedule"]
        cls._spacing_ok, cls._barrier_ok = saved["_spacing_ok"], saved["_barrier_ok"]
        cls._search = saved["_search"]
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
    out["model"] = cost_model(searches)
    # the slowest updates: how many searches they held
    spent = np.array([u[0] for u in updates]) * 1e3
    count = np.array([u[1] for u in updates])
    if spent.size:
        cut = float(np.percentile(spent, 99))
        slow = spent >= cut
        out["updates"] = {
            "n": int(spent.size),
            "ms": stats(spent),
            "median_ms": float(np.median(spent)),
            "searches_per_update": stats(count),
            "slow_searches_mean": float(count[slow].mean()),
            "slow_searches_max": int(count[slow].max()),
            "slow_without_search": int((count[slow] == 0).sum()),
            "slow_n": int(slow.sum()),
        }
        k = np.array([c[0] for c in checks], dtype=float)
        out["checks"] = {
            "per_update": stats(k),
            "slow_mean": float(k[slow].mean()),
            "capped": int(sum(c[1] for c in checks)),
            "updates_capping": int(sum(1 for c in checks if c[1])),
        }
    out["overrides"] = list(overrides)
    out["kernel_load_s"] = warm_s
    return out


def show(r: dict) -> None:
    c, m = r["candidates"], r["search_ms"]
    print(
        f"{r['scenario']} {r['seconds']:g} s ({r['driver']}): {r['searches']} searches "
        f"(_schedule), {100 * r['schedule_share_of_updates']:.0f} % of the updates' CPU time; "
        f"candidate arrivals per search mean {c['mean']:.1f}, p99 {c['p99']:.0f}, max "
        f"{c['max']:.0f}; CPU per search mean {m['mean']:.2f} ms, p99 {m['p99']:.1f}, max "
        f"{m['max']:.1f}"
    )
    for name in PARTS:
        f = r[name]
        k = f["calls_per_search"]
        print(
            f"  {name}: {k['mean']:.1f} calls per search (max {k['max']:.0f}), "
            f"{f['us_per_call']:.0f} us per call, {100 * f['share']:.0f} % of the searches"
        )
    if r.get("kernel_load_s") is not None:
        print(
            f"  the compiled checks' one-off load before the run (untimed above): "
            f"{r['kernel_load_s']:.2f} s wall"
        )
    model = r.get("model")
    if model:
        print(f"  cost model, search CPU [ms] by least squares (R^2 {model['r2']:.2f}):")
        for name, term in model["terms"].items():
            extra = (
                f", per search mean {term['mean']:.1f}, max {term['max']:.0f}"
                if "mean" in term
                else ""
            )
            print(
                f"    {name}: {term['ms']:.4f} ms each, {100 * term['share']:.0f} % of the "
                f"searches' time{extra}"
            )
    u = r.get("updates")
    if u:
        print(
            f"  updates: {u['n']}, CPU median {u['median_ms']:.2f} ms, p99 {u['ms']['p99']:.1f}, "
            f"max {u['ms']['max']:.1f}; searches per update mean "
            f"{u['searches_per_update']['mean']:.2f}, max {u['searches_per_update']['max']:.0f}; "
            f"the {u['slow_n']} updates at or above the p99 held {u['slow_searches_mean']:.1f} "
            f"searches on average (max {u['slow_searches_max']}), {u['slow_without_search']} "
            "none"
        )
    c = r.get("checks")
    if c:
        k = c["per_update"]
        print(
            f"  checks per update mean {k['mean']:.2f}, p99 {k['p99']:.0f}, max {k['max']:.0f} "
            f"(the slow updates' mean {c['slow_mean']:.1f}); the cap held {c['capped']} "
            f"vehicle-updates in {c['updates_capping']} updates"
            + (f" ({', '.join(r['overrides'])})" if r.get("overrides") else "")
        )


def side_by_side(args) -> int:
    """Each tree in turn in a fresh process, ``--repeat`` times; medians and ratios."""
    trees = {"baseline": str(Path(args.baseline).resolve()), "this tree": str(ROOT)}
    runs: dict[str, list[dict]] = {name: [] for name in trees}
    command = [sys.executable, str(Path(__file__).resolve()), "--json"]
    command += ["--scenario", args.scenario, "--seconds", f"{args.seconds:g}"]
    if args.cosim:
        command.append("--cosim")
    for item in args.set:
        command += ["--set", item]
    for _ in range(args.repeat):
        for name, tree in trees.items():
            env = dict(os.environ, PLANNER_BENCH_TREE=tree, PYTHONPATH=tree)
            done = subprocess.run(command, env=env, capture_output=True, text=True, check=True)
            runs[name].append(json.loads(done.stdout.strip().splitlines()[-1]))
    figures = {
        "CPU per search, mean [ms]": lambda r: r["search_ms"]["mean"],
        "CPU per search, p99 [ms]": lambda r: r["search_ms"]["p99"],
        "CPU per search, max [ms]": lambda r: r["search_ms"]["max"],
        "_barrier_ok calls per search": lambda r: r["_barrier_ok"]["calls_per_search"]["mean"],
        "_barrier_ok per call [us]": lambda r: r["_barrier_ok"]["us_per_call"],
        "_spacing_ok calls per search": lambda r: r["_spacing_ok"]["calls_per_search"]["mean"],
        "update CPU p99 [ms]": lambda r: r["updates"]["ms"]["p99"],
        "update CPU max [ms]": lambda r: r["updates"]["ms"]["max"],
    }
    same = all(
        a["searches"] == b["searches"]
        and a["candidates"] == b["candidates"]
        and a["plan_profile"]["calls_per_search"] == b["plan_profile"]["calls_per_search"]
        for a, b in zip(runs["baseline"], runs["this tree"], strict=True)
    )
    print(
        f"{args.scenario} {args.seconds:g} s, {args.repeat} repeat(s) per tree, in turn; "
        f"searches and candidates per search the same in both: {'yes' if same else 'NO'}"
    )
    out = {}
    for label, figure in figures.items():
        a = [figure(r) for r in runs["baseline"]]
        b = [figure(r) for r in runs["this tree"]]
        ma, mb = float(np.median(a)), float(np.median(b))
        ratios = ", ".join(f"{x / y:.2f}" for x, y in zip(a, b, strict=True) if y)
        out[label] = (ma, mb)
        print(
            f"  {label}: baseline {ma:.3f}, this tree {mb:.3f}, ratio "
            f"{ma / mb if mb else float('nan'):.2f} (repeats {ratios})"
        )
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps({"same": same, "figures": out, "runs": runs}))
    return 0 if same else 1


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=150.0)
    parser.add_argument(
        "--cosim",
        action="store_true",
        help="time the searches of a real `cosim run` (SUMO, tracker, filter) instead of "
        "the planner-alone replay",
    )
    parser.add_argument("--baseline", help="a source tree to time side by side with this one")
    parser.add_argument("--repeat", type=int, default=3, help="with --baseline: runs per tree")
    parser.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="planner.KEY=VALUE",
        help="override a planner setting of the scenario (repeatable)",
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    bad = [item for item in args.set if not item.startswith("planner.") or "=" not in item]
    if bad:
        parser.error(f"--set {bad[0]!r}: expected planner.KEY=VALUE")
    print(f"load average at start: {os.getloadavg()}", flush=True)
    if args.baseline:
        return side_by_side(args)
    r = timed(args.scenario, args.seconds, cosim=args.cosim, overrides=tuple(args.set))
    r["driver"] = "cosim run" if args.cosim else "planner-alone replay"
    show(r)
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(r))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
