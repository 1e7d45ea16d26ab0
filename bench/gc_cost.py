"""The cyclic garbage collector's time in an embedded run, by generation.

    python bench/gc_cost.py [--scenario four_way_dense] [--seconds 150] [--out DIR]

Runs ``cosim run`` in this process with a ``gc.callbacks`` hook timing every collection
(the main thread's CPU time, ``time.thread_time``) and prints, per generation, the
collections, their total and mean milliseconds and the milliseconds per SUMO step, beside
the stepping loop's CPU milliseconds per step. Start-up and the report are in the
collections' totals too (a collection is not told apart by where it ran); the loop's
steps are counted around :meth:`cosim.runtime.sim_node.SimNode.step`.
"""

from __future__ import annotations

import argparse
import gc
import os
import sys
import tempfile
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.cli import main as cosim_main
from cosim.runtime.sim_node import SimNode


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way_dense")
    p.add_argument("--seconds", type=float, default=150.0)
    p.add_argument("--out", type=Path, default=None, help="run folder (default: a temporary one)")
    args = p.parse_args()
    total: dict[int, float] = defaultdict(float)
    count: dict[int, int] = defaultdict(int)
    started = [0.0]

    def on_gc(phase: str, info: dict[str, Any]) -> None:
        if phase == "start":
            started[0] = time.thread_time()
        else:
            g = info["generation"]
            total[g] += time.thread_time() - started[0]
            count[g] += 1

    steps, stepping = [0], [0.0]
    step = SimNode.step

    def timed(self: SimNode) -> dict:
        t0 = time.thread_time()
        try:
            return step(self)
        finally:
            stepping[0] += time.thread_time() - t0
            steps[0] += 1

    SimNode.step = timed  # type: ignore[method-assign]
    gc.callbacks.append(on_gc)
    out = args.out or Path(tempfile.mkdtemp(prefix="gc_cost_")) / "run"
    load0 = os.getloadavg()[0]
    argv = ["run", args.scenario, "--until", str(args.seconds), "--quiet", "--no-html"]
    cosim_main([*argv, "--out", str(out)])
    gc.callbacks.remove(on_gc)
    n = max(steps[0], 1)
    print(
        f"{args.scenario} {args.seconds:g} s, {steps[0]} steps, load average {load0:.1f} -> "
        f"{os.getloadavg()[0]:.1f}; the stepping loop {1e3 * stepping[0] / n:.3f} CPU ms per step"
    )
    print("| generation | collections | total [ms] | each [ms] | per SUMO step [ms] |")
    print("|---|---|---|---|---|")
    for g in sorted(total):
        each = 1e3 * total[g] / max(count[g], 1)
        print(
            f"| {g} | {count[g]} | {1e3 * total[g]:.1f} | {each:.3f} | {1e3 * total[g] / n:.3f} |"
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
