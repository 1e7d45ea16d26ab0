"""Lockstep overhead of distributed fleets against the embedded run, same scenario and seed.

For 0 (embedded), 1, 2 and 4 fleet processes, in one run of this script and
interleaved over ``--repeat`` rounds, run ``four_way`` for ``--seconds`` simulated
seconds and read each run's per-step record:

* overhead per SUMO step = median over steps of (wall ms per step, distributed)
  minus the same for the embedded run of the same round (the co-simulation work
  is identical: same vehicles, same trajectories);
* RTF = simulated seconds / wall seconds of the stepping loop (start-up excluded,
  it is reported apart);
* the split of a distributed step (medians): ``wait_ms`` is the sim waiting for
  the fleets' answers, the rest is the sim's own work (SUMO, snapshot, planner,
  write-back, record).

    python bench/lockstep.py [--seconds 120] [--repeat 3] [--fleets 0,1,2,4] [--json]
    python bench/lockstep.py --tree /path/to/checkout-a --tree /path/to/checkout-b

``--secure`` adds, for each distributed fleet count, the same run over TLS with
mutual authentication and the generated ACL (``--secure DIR`` with certificates
made once by ``cosim certs``), interleaved in the same rounds; the table then has
a row ``N tls`` per count, and ``tls_overhead_ms_per_step`` is the median over
rounds of the per-step difference of the TLS run to the plain TCP run of the same
round and fleet count.

    python bench/lockstep.py --fleets 2 --secure [--seconds 60] [--repeat 3]

``--tree`` runs each given source tree (a checkout of this repository, run with
this interpreter) in the same interleaved rounds, so two versions are compared
side by side on the same (shared, noisy) machine state.

With ``--json`` the last line is one JSON object with ``overhead_ms_per_step``
and ``rtf`` mapping the fleet count as a string ("0" = embedded) to medians over
the rounds, plus ``rtf_ratio_to_embedded``; with several trees, one such object
per tree under ``trees``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.recorder import read_table  # noqa: E402

FLEETS = (0, 1, 2, 4)


def one_run(tree: Path, fleets: int, seconds: float, out: Path, certs: Path | None = None) -> dict:
    """Per-step wall and wait ms and the stepping loop's simulated/wall ratio of one run."""
    secure = ["--secure", str(certs)] if certs is not None else []
    subprocess.run(
        [
            sys.executable,
            "-m",
            "cosim",
            "run",
            "four_way",
            "--quiet",
            "--until",
            str(seconds),
            "--out",
            str(out),
            "--fleets",
            str(fleets),
            *secure,
        ],
        cwd=tree,
        check=False,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    steps = read_table(out, "steps")
    wall_ms = steps["wall_ms"].to_numpy()
    return {
        "wall_ms": wall_ms,
        "wait_ms": steps["wait_ms"].to_numpy(),
        "rtf": seconds / (wall_ms.sum() / 1e3),
    }


def summary(fleets, overhead, rtf, wait, own) -> dict:
    return {
        "overhead_ms_per_step": {str(n): statistics.median(overhead[n]) for n in fleets},
        "rtf": {str(n): statistics.median(rtf[n]) for n in fleets},
        "rtf_ratio_to_embedded": {
            str(n): statistics.median(rtf[n]) / statistics.median(rtf[0]) for n in fleets
        },
        "median_wait_ms": {str(n): statistics.median(wait[n]) for n in fleets},
        "median_own_ms": {str(n): statistics.median(own[n]) for n in fleets},
        "rounds": {
            "overhead_ms_per_step": {str(n): overhead[n] for n in fleets},
            "rtf": {str(n): rtf[n] for n in fleets},
        },
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument(
        "--fleets",
        default=",".join(map(str, FLEETS)),
        help="comma-separated fleet counts; 0 (embedded) is always run",
    )
    p.add_argument(
        "--tree",
        action="append",
        type=Path,
        help="source tree to run (repeatable; default: this checkout)",
    )
    p.add_argument("--secure", action="store_true", help="also run each fleet count over TLS")
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    fleets = tuple(sorted({0, *(int(n) for n in args.fleets.split(","))}))
    trees = [t.resolve() for t in (args.tree or [ROOT])]
    tmp = Path(tempfile.mkdtemp(prefix="lockstep_"))
    certs = None
    tls: dict = {}  # (tree, fleets) -> {"overhead": [...], "rtf": [...], "wait": [...]}
    if args.secure:
        certs = tmp / "certs"
        subprocess.run(
            [sys.executable, "-m", "cosim", "certs", str(certs), "--fleets", str(max(fleets))],
            cwd=trees[0],
            check=True,
            stdout=subprocess.DEVNULL,
        )
    data = {
        t: {k: {n: [] for n in fleets} for k in ("overhead", "rtf", "wait", "own")} for t in trees
    }
    for r in range(args.repeat):
        for ti, tree in enumerate(trees):
            d = data[tree]
            base = None
            for n in fleets:
                res = one_run(tree, n, args.seconds, tmp / f"t{ti}-r{r}-f{n}")
                wall_ms = res["wall_ms"]
                d["rtf"][n].append(res["rtf"])
                d["wait"][n].append(float(np.median(res["wait_ms"])))
                d["own"][n].append(float(np.median(wall_ms - res["wait_ms"])))
                if n == 0:
                    base = wall_ms
                m = min(len(base), len(wall_ms))
                d["overhead"][n].append(float(np.median(wall_ms[:m] - base[:m])))
                if certs is None or n == 0:
                    continue
                sec = one_run(tree, n, args.seconds, tmp / f"t{ti}-r{r}-f{n}-tls", certs)
                t = tls.setdefault((tree, n), {"overhead": [], "rtf": [], "wait": [], "tls": []})
                m = min(len(base), len(sec["wall_ms"]))
                t["overhead"].append(float(np.median(sec["wall_ms"][:m] - base[:m])))
                m = min(len(wall_ms), len(sec["wall_ms"]))
                t["tls"].append(float(np.median(sec["wall_ms"][:m] - wall_ms[:m])))
                t["rtf"].append(sec["rtf"])
                t["wait"].append(float(np.median(sec["wait_ms"])))
    results = {
        str(t): summary(
            fleets, data[t]["overhead"], data[t]["rtf"], data[t]["wait"], data[t]["own"]
        )
        for t in trees
    }
    print(
        f"four_way {args.seconds:g} s, {args.repeat} interleaved rounds (medians); "
        f"{os.cpu_count()} cores shared by the sim and every fleet process"
    )
    for tree in trees:
        res = results[str(tree)]
        if len(trees) > 1:
            print(f"tree {tree}")
        print(
            "  fleets | overhead ms / SUMO step | RTF (stepping loop) | RTF / embedded "
            "| wait ms | own ms"
        )
        for n in fleets:
            k = str(n)
            print(
                f"  {n:6d} | {res['overhead_ms_per_step'][k]:23.3f} | {res['rtf'][k]:19.1f} | "
                f"{res['rtf_ratio_to_embedded'][k]:14.2f} | {res['median_wait_ms'][k]:7.2f} | "
                f"{res['median_own_ms'][k]:6.2f}"
            )
            t = tls.get((tree, n))
            if t is None:
                continue
            rtf = statistics.median(t["rtf"])
            print(
                f"  {k + ' tls':>6} | {statistics.median(t['overhead']):23.3f} | {rtf:19.1f} | "
                f"{rtf / res['rtf']['0']:14.2f} | {statistics.median(t['wait']):7.2f} |"
            )
            res.setdefault("tls_overhead_ms_per_step", {})[k] = statistics.median(t["tls"])
            res.setdefault("tls_rtf", {})[k] = rtf
            res.setdefault("tls_rounds", {})[k] = t["tls"]
        if "tls_overhead_ms_per_step" in res:
            print(
                "  TLS against plain TCP, ms per SUMO step (median of per-step differences, "
                "rounds): "
                + ", ".join(
                    f"{k} fleets {v:.3f} ({', '.join(f'{x:.3f}' for x in res['tls_rounds'][k])})"
                    for k, v in res["tls_overhead_ms_per_step"].items()
                )
            )
    common = {"seconds": args.seconds, "cpu_count": os.cpu_count(), "run_folders": str(tmp)}
    if args.json:
        if len(trees) == 1:
            print(json.dumps({**results[str(trees[0])], **common}))
        else:
            print(json.dumps({"trees": results, **common}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
