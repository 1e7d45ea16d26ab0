"""Scale of the district: wall ms per SUMO step against active automated vehicles on the grid.

Measured in one run of this script, each simulation in its own process:

* a heavy ``grid3x3`` demand made by the project's own generator for this bench only
  (``python -m sumo_scenarios.district -s grid3x3 --per-entry VEH_PER_H --demand-end S
  --into DIR``, seeded as the shipped grid): every one of the 12 entries at
  ``--per-entry`` veh/h (default 1000: the grid fills to 400 active automated vehicles
  and more within a few simulated minutes; the shipped grid has 100 veh/h per entry);
* ``cosim run`` of it embedded (one process) and with ``--fleets N`` fleet processes,
  each ``--repeat`` times, the repeats of both side by side;
* wall ms per SUMO step binned around 50, 100, 150, 200 and 400 active automated vehicles
  (a step counts for bin n when the record's ``controlled`` is within 10 % of n; median of
  the bin's steps, then median over the repeats; a bin no step reached says so);
* the marginal cost per active vehicle up to 200: the least-squares slope of ms per step
  against active vehicles over the steps with 1 to 200 of them, and the difference of
  the 200 and 50 bins over 150;
* the embedded RTF at 150 active vehicles: ``dt_sumo`` over the 150 bin's ms per step;
* the same on CPU time, estimated: each step's wall ms times its run's CPU share (the
  process's user + system seconds over its wall seconds). On a shared machine a step's
  wall time is mostly waiting for a core; the record has no per-step CPU time, so the
  share of the whole run stands for every step's (embedded only: with fleets the work
  is in other processes). Reported beside the wall figures, never instead of them;
* ``--long-seconds S`` (0 skips): peak RSS of a ``cosim run grid3x3 --until S`` (the
  shipped demand) under ``nice /usr/bin/time -v`` ("Maximum resident set size").

Targets (issue 19), each reported met / not met / not measured: marginal cost at most
0.1 ms per automated vehicle per SUMO step up to 200; embedded RTF at least 10 with 150
active; peak RSS of a 3600 s grid run under 2 GiB.

``--baseline DIR|COMMIT`` runs a second source tree (``bench/source_tree.py``) on the same
demand, each repeat the baseline then this tree (the same machine load). Each tree gets
its own copy of the heavy grid, made by its own generator, so each runs with its own
shipped ``grid3x3/scenario.toml`` (the settings are part of what is compared); the
bench stops unless the two route files are the same bytes.

    python bench/scale.py [--seconds 240] [--per-entry 1000] [--fleets 2] [--repeat 1]
                          [--long-seconds 0] [--baseline DIR|COMMIT] [--json]

With ``--json`` the last line is one JSON object: ``ms_per_sumo_step`` (``embedded`` and
``fleets``: bin as a string -> median ms), ``max_active``, ``marginal_ms_per_vehicle``,
``marginal_ms_per_vehicle_50_200``, ``rtf_at_150``, ``peak_rss_mib``, ``targets`` and,
with ``--baseline``, ``baseline`` (the same figures of that tree).
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.cosim_rtf import run_cosim, step_costs  # noqa: E402
from bench.source_tree import baseline_tree  # noqa: E402

BINS = (50, 100, 150, 200, 400)
BIN_HALF_WIDTH = 0.1  # a step counts for bin n when |active - n| <= 10 % of n
MARGINAL_UP_TO = 200  # vehicles: the range of the marginal-cost target
TARGET_MARGINAL_MS = 0.1  # ms per automated vehicle per SUMO step, up to 200
TARGET_RTF_150 = 10.0  # embedded, 150 active automated vehicles
TARGET_RSS_MIB = 2048.0  # a 3600 s grid run
DT_SUMO_MS = 100.0  # the grid's SUMO step (cosim/scenario/defaults.toml run.dt_sumo)
WARMUP_S = 2.0  # simulated seconds of the untimed first run of each tree (numba's cache)
_RSS = re.compile(r"Maximum resident set size \(kbytes\): (\d+)")


def heavy_grid(folder: Path, per_entry: float, seconds: float, root: Path = ROOT) -> Path:
    """The bench's grid3x3 copy with ``per_entry`` veh/h on each entry (the generator's of
    the source tree ``root``, with that tree's shipped scenario.toml)."""
    subprocess.run(
        [sys.executable, "-m", "sumo_scenarios.district", "-s", "grid3x3",
         "--per-entry", f"{per_entry:g}", "--demand-end", f"{seconds:g}", "--into", str(folder)],
        cwd=root, check=True, env=dict(os.environ, PYTHONPATH=str(root)),
    )  # fmt: skip
    return folder


def same_demand(grids: list[Path]) -> None:
    """Stop unless every tree's heavy grid has the same route file (the same demand)."""
    routes = [(g / "grid3x3.rou.xml").read_bytes() for g in grids]
    if any(r != routes[0] for r in routes[1:]):
        raise SystemExit(
            f"the trees' heavy grids differ in their route files ({', '.join(map(str, grids))}):"
            " expected the same demand in every tree"
        )


def bins(costs: np.ndarray) -> dict[str, float | None]:
    """Median wall ms per step of each bin of active vehicles."""
    out = {}
    for n in BINS:
        sel = np.abs(costs[:, 0] - n) <= BIN_HALF_WIDTH * n
        out[str(n)] = float(np.median(costs[sel, 1])) if sel.any() else None
    return out


def figures(runs: list[Path], cpu_share: list[float] | None = None) -> dict:
    """Per run: bins, slope up to :data:`MARGINAL_UP_TO`, most active; then medians over
    runs. With ``cpu_share`` (one per run) each step's wall ms is scaled by its run's."""
    per = []
    for i, run in enumerate(runs):
        costs = step_costs([run])
        if cpu_share is not None:
            costs[:, 1] *= cpu_share[i]
        low = costs[(costs[:, 0] > 0) & (costs[:, 0] <= MARGINAL_UP_TO)]
        slope = float(np.polyfit(low[:, 0], low[:, 1], 1)[0]) if len(low) > 10 else None
        per.append({"bins": bins(costs), "slope": slope, "max_active": int(costs[:, 0].max())})
    table: dict[str, float | None] = {}
    for n in BINS:
        values = [p["bins"][str(n)] for p in per if p["bins"][str(n)] is not None]
        table[str(n)] = statistics.median(values) if values else None
    slopes = [p["slope"] for p in per if p["slope"] is not None]
    lo, hi = table["50"], table["200"]
    return {
        "ms_per_sumo_step": table,
        "ms_per_sumo_step_runs": [p["bins"] for p in per],
        "max_active": max(p["max_active"] for p in per),
        "marginal_ms_per_vehicle": statistics.median(slopes) if slopes else None,
        "marginal_ms_per_vehicle_50_200": None if lo is None or hi is None else (hi - lo) / 150,
    }


def peak_rss_mib(seconds: float, out: Path) -> float:
    """Peak RSS [MiB] of ``cosim run grid3x3 --until seconds`` under nice /usr/bin/time -v."""
    done = subprocess.run(
        ["nice", "-n", "10", "/usr/bin/time", "-v", sys.executable, "-m", "cosim", "run",
         "grid3x3", "--until", f"{seconds:g}", "--out", str(out), "--quiet"],
        cwd=ROOT, env=dict(os.environ, PYTHONPATH=str(ROOT)), capture_output=True, text=True,
        check=False,
    )  # fmt: skip
    match = _RSS.search(done.stderr)
    if match is None:
        raise SystemExit(f"/usr/bin/time -v printed no peak RSS:\n{done.stderr[-2000:]}")
    return int(match.group(1)) / 1024.0


def _met(value: float | None, ok: bool) -> str:
    return "not measured" if value is None else ("met" if ok else "not met")


def targets(embedded: dict, rss: float | None) -> dict:
    slope, diff = embedded["marginal_ms_per_vehicle"], embedded["marginal_ms_per_vehicle_50_200"]
    known = [x for x in (slope, diff) if x is not None]
    worst = max(known) if known else None  # the target holds only if both estimates meet it
    ms150 = embedded["ms_per_sumo_step"]["150"]
    rtf150 = DT_SUMO_MS / ms150 if ms150 else None
    return {
        "marginal_ms_per_vehicle_up_to_200": {
            "target": f"<= {TARGET_MARGINAL_MS}",
            "value": worst,
            "verdict": _met(worst, worst is not None and worst <= TARGET_MARGINAL_MS),
        },
        "rtf_embedded_at_150": {
            "target": f">= {TARGET_RTF_150:g}",
            "value": rtf150,
            "verdict": _met(rtf150, rtf150 is not None and rtf150 >= TARGET_RTF_150),
        },
        "peak_rss_mib_3600_s": {
            "target": f"< {TARGET_RSS_MIB:g}",
            "value": rss,
            "verdict": _met(rss, rss is not None and rss < TARGET_RSS_MIB),
        },
    }


def report(label: str, r: dict) -> None:
    print(f"{label}: most active automated vehicles {r['max_active']}")
    print("  active automated vehicles | ms per SUMO step (median of the bin, of the repeats)")
    for n, ms in r["ms_per_sumo_step"].items():
        print(f"  {n:>25} | {'no steps' if ms is None else f'{ms:.2f}'}")
    slope, diff = r["marginal_ms_per_vehicle"], r["marginal_ms_per_vehicle_50_200"]
    print(
        f"  marginal cost per active vehicle up to {MARGINAL_UP_TO}: slope "
        f"{'n/a' if slope is None else f'{slope:.3f}'} ms, 50 -> 200 bins "
        f"{'n/a' if diff is None else f'{diff:.3f}'} ms per SUMO step"
    )


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=240.0, help="simulated s per run")
    p.add_argument("--per-entry", type=float, default=1000.0, help="veh/h on each entry")
    p.add_argument("--fleets", type=int, default=2, help="fleet processes (0: embedded only)")
    p.add_argument("--repeat", type=int, default=1)
    p.add_argument("--long-seconds", type=float, default=0.0, help="the RSS run (0 skips)")
    p.add_argument("--no-scale", action="store_true", help="only the RSS run")
    p.add_argument(
        "--no-embedded", action="store_true", help="only the runs with fleets (--fleets N)"
    )
    p.add_argument("--baseline", default=None, help="another source tree: a folder or a commit")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    if args.seconds <= 0 or args.repeat < 1 or args.fleets < 0 or args.long_seconds < 0:
        p.error("expected --seconds > 0, --repeat >= 1, --fleets >= 0, --long-seconds >= 0")
    tmp = Path(tempfile.mkdtemp(prefix="scale_"))
    trees = {"this tree": ROOT}
    if args.baseline is not None:
        trees = {"baseline": baseline_tree(args.baseline), "this tree": ROOT}
    modes: dict[str, tuple[str, ...]] = {} if args.no_embedded else {"embedded": ()}
    if args.fleets:
        modes["fleets"] = ("--fleets", str(args.fleets))
    results: dict[str, dict] = {label: {} for label in trees}
    if not args.no_scale:
        grids = [
            heavy_grid(tmp / f"grid_heavy-{t}", args.per_entry, args.seconds, root)
            for t, root in enumerate(trees.values())
        ]
        same_demand(grids)
        for t, root in enumerate(trees.values()):
            run_cosim(str(grids[t]), WARMUP_S, tmp / f"warmup-{t}", root=root)
        runs: dict[tuple[str, str], list[Path]] = {}
        shares: dict[tuple[str, str], list[float]] = {}
        for r in range(args.repeat):
            for mode, extra in modes.items():
                for t, (label, root) in enumerate(trees.items()):
                    wall, out, _, cpu = run_cosim(
                        str(grids[t]), args.seconds, tmp / f"{mode}-{t}-{r}", extra, root=root
                    )
                    runs.setdefault((label, mode), []).append(out)
                    shares.setdefault((label, mode), []).append(cpu / wall)
        for (label, mode), folders in runs.items():
            results[label][mode] = figures(folders)
            results[label][mode]["cpu_share_runs"] = shares[(label, mode)]
            if mode == "embedded":
                results[label]["embedded_cpu_estimate"] = figures(folders, shares[(label, mode)])
    rss = peak_rss_mib(args.long_seconds, tmp / "grid-long") if args.long_seconds else None
    this = results["this tree"]
    result = {
        "ms_per_sumo_step": {m: r["ms_per_sumo_step"] for m, r in this.items()},
        "figures": this,
        "max_active": {m: r["max_active"] for m, r in this.items()},
        "marginal_ms_per_vehicle": this.get("embedded", {}).get("marginal_ms_per_vehicle"),
        "marginal_ms_per_vehicle_50_200": this.get("embedded", {}).get(
            "marginal_ms_per_vehicle_50_200"
        ),
        "peak_rss_mib": rss,
        "long_seconds": args.long_seconds,
        "seconds": args.seconds,
        "per_entry_veh_per_h": args.per_entry,
        "fleets": args.fleets,
        "repeat": args.repeat,
        "cpu_count": os.cpu_count(),
        "load_average": os.getloadavg(),
        "run_folders": str(tmp),
    }
    empty = {"marginal_ms_per_vehicle": None, "marginal_ms_per_vehicle_50_200": None}
    result["targets"] = targets(
        this.get("embedded", {**empty, "ms_per_sumo_step": {"150": None}}), rss
    )
    result["targets_cpu_estimate"] = targets(
        this.get("embedded_cpu_estimate", {**empty, "ms_per_sumo_step": {"150": None}}), rss
    )
    t150 = result["targets"]["rtf_embedded_at_150"]["value"]
    result["rtf_at_150"] = t150
    if args.baseline is not None:
        result["baseline"] = {"tree": str(args.baseline), "figures": results["baseline"]}
    for label, by_mode in results.items():
        for mode, r in by_mode.items():
            report(f"{label}, {mode}", r)
    if args.baseline is not None:
        for mode in modes:
            b = results["baseline"].get(mode, {}).get("ms_per_sumo_step", {})
            n = this.get(mode, {}).get("ms_per_sumo_step", {})
            ratios = {k: n[k] / b[k] for k in n if n.get(k) and b.get(k)}
            print(f"{mode}: this tree / baseline ms per step {ratios}")
    print(f"peak RSS of the {args.long_seconds:g} s grid3x3 run: "
          f"{'skipped' if rss is None else f'{rss:.0f} MiB'}")  # fmt: skip
    for kind in ("targets", "targets_cpu_estimate"):
        for name, t in result[kind].items():
            value = "n/a" if t["value"] is None else f"{t['value']:.3g}"
            print(f"{kind} {name} {t['target']}: {value} ({t['verdict']})")
    print(f"load average {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
