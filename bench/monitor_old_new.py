"""The safety monitor of an older tree against this tree's, on a recorded run's steps.

    python bench/monitor_old_new.py RUN_DIR --old DIR|COMMIT [--passes 3]

Every step of ``RUN_DIR``'s ``record/vehicles`` (centres, headings, footprints, automated
flags, as the sim hands them over: the sizes one (M, 2) array, lengths and widths its
columns) goes through the old tree's ``cosim/runtime/monitor.py`` (loaded as a module of
its own) and this tree's :meth:`~cosim.runtime.monitor.SafetyMonitor.check`, each with its
own monitor, alternating which goes first. Their figures are compared at every step and
their tallies at the end (exit 1 names the first difference). Printed: the median and mean
CPU microseconds per step (``time.thread_time``) of each, over ``--passes`` passes.
"""

from __future__ import annotations

import argparse
import importlib.util
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.source_tree import baseline_tree  # noqa: E402
from cosim.report.recorder import read_table  # noqa: E402
from cosim.runtime import monitor as new_mod  # noqa: E402

D_MIN_M = 5.0  # the envelope's d_min of the shipped scenarios
COLUMNS = ["step", "id", "x", "y", "psi", "automated", "length", "width"]


def steps_of(run_dir: Path) -> list[tuple]:
    t = read_table(run_dir, "vehicles", COLUMNS)
    step = t["step"].to_numpy()
    cols = {c: t[c].to_numpy(zero_copy_only=False) for c in COLUMNS if c != "id"}
    ids = t["id"].to_pylist()
    out = []
    bounds = np.flatnonzero(np.diff(step)) + 1
    for a, b in zip(np.r_[0, bounds], np.r_[bounds, step.size], strict=True):
        X = np.zeros((b - a, 6))
        X[:, 0], X[:, 1], X[:, 2] = cols["x"][a:b], cols["y"][a:b], cols["psi"][a:b]
        sizes = np.stack([cols["length"][a:b], cols["width"][a:b]], axis=1)
        out.append((int(step[a]), ids[a:b], X, cols["automated"][a:b] > 0, sizes))
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--old", required=True, help="a folder or a commit (bench/source_tree.py)")
    p.add_argument("--passes", type=int, default=3)
    args = p.parse_args()
    path = baseline_tree(args.old) / "cosim" / "runtime" / "monitor.py"
    spec = importlib.util.spec_from_file_location("monitor_old", path)
    assert spec is not None and spec.loader is not None
    old_mod = importlib.util.module_from_spec(spec)
    sys.modules["monitor_old"] = old_mod  # its dataclasses look their module up
    spec.loader.exec_module(old_mod)
    steps = steps_of(args.run_dir)
    times: dict[str, list[float]] = {"old": [], "new": []}
    for _ in range(args.passes):
        monitors = {"old": old_mod.SafetyMonitor(D_MIN_M), "new": new_mod.SafetyMonitor(D_MIN_M)}
        for k, ids, X, automated, sizes in steps:
            got = {}
            for name in ("old", "new") if k % 2 == 0 else ("new", "old"):
                t0 = time.thread_time()
                got[name] = monitors[name].check(
                    k, 0.1 * k, ids, X, automated, sizes[:, 0], sizes[:, 1]
                )
                times[name].append(time.thread_time() - t0)
            a, b = got["old"], got["new"]
            bits = [np.float64(x.min_distance).tobytes() for x in (a, b)]
            if (a.pair, a.overlaps) != (b.pair, b.overlaps) or bits[0] != bits[1]:
                print(f"step {k}: {a} != {b}", file=sys.stderr)
                return 1
        if vars(monitors["old"].tally) != vars(monitors["new"].tally):
            print("the tallies differ", file=sys.stderr)
            return 1
    n = np.array([len(s[1]) for s in steps])
    print(
        f"{len(steps)} steps of {args.run_dir.name} x {args.passes} passes, {n.mean():.1f} "
        "vehicles on average; figures and tallies identical"
    )
    print("| `SafetyMonitor.check` | median [CPU us per step] | mean |\n|---|---|---|")
    for name, t in times.items():
        us = np.array(t) * 1e6
        print(f"| {name} | {statistics.median(us.tolist()):.1f} | {us.mean():.1f} |")
    ratio = statistics.median(times["new"]) / statistics.median(times["old"])
    print(f"new / old: median {ratio:.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
