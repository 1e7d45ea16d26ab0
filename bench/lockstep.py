"""Lockstep overhead of distributed fleets against the embedded run, same scenario and seed.

For 0 (embedded), 1, 2 and 4 fleet processes, in one run of this script and
interleaved over ``--repeat`` rounds, run ``four_way`` for ``--seconds`` simulated
seconds and read each run's per-step record:

* overhead per SUMO step = median over steps of (wall ms per step, distributed)
  minus the same for the embedded run of the same round (the co-simulation work
  is identical: same vehicles, same trajectories);
* RTF = simulated seconds / wall seconds of the stepping loop (start-up excluded,
  it is reported apart).

    python bench/lockstep.py [--seconds 120] [--repeat 3] [--json]

With ``--json`` the last line is one JSON object with ``overhead_ms_per_step``
and ``rtf`` mapping the fleet count as a string ("0" = embedded) to medians over
the rounds, plus ``rtf_ratio_to_embedded``.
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

from cosim.recorder import read_table  # noqa: E402

FLEETS = (0, 1, 2, 4)


def one_run(fleets: int, seconds: float, out: Path) -> tuple[np.ndarray, float]:
    """Per-step wall ms and the stepping loop's simulated/wall ratio of one run."""
    subprocess.run(
        [sys.executable, "-m", "cosim", "run", "four_way", "--quiet", "--until", str(seconds),
         "--out", str(out), "--fleets", str(fleets)],
        cwd=ROOT, check=False, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )
    steps = read_table(out, "steps")
    wall_ms = steps["wall_ms"].to_numpy()
    return wall_ms, seconds / (wall_ms.sum() / 1e3)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    tmp = Path(tempfile.mkdtemp(prefix="lockstep_"))
    overhead: dict[int, list[float]] = {n: [] for n in FLEETS}
    rtf: dict[int, list[float]] = {n: [] for n in FLEETS}
    for r in range(args.repeat):
        base = None
        for n in FLEETS:
            wall_ms, ratio = one_run(n, args.seconds, tmp / f"r{r}-f{n}")
            rtf[n].append(ratio)
            if n == 0:
                base = wall_ms
            m = min(len(base), len(wall_ms))
            overhead[n].append(float(np.median(wall_ms[:m] - base[:m])))
    result = {
        "overhead_ms_per_step": {str(n): statistics.median(v) for n, v in overhead.items()},
        "rtf": {str(n): statistics.median(v) for n, v in rtf.items()},
        "rtf_ratio_to_embedded": {
            str(n): statistics.median(rtf[n]) / statistics.median(rtf[0]) for n in FLEETS
        },
        "rounds": {"overhead_ms_per_step": {str(n): v for n, v in overhead.items()},
                   "rtf": {str(n): v for n, v in rtf.items()}},
        "seconds": args.seconds,
        "cpu_count": os.cpu_count(),
        "run_folders": str(tmp),
    }
    print(f"four_way {args.seconds:g} s, {args.repeat} interleaved rounds (medians); "
          f"{os.cpu_count()} cores shared by the sim and every fleet process")
    print("  fleets | overhead ms / SUMO step | RTF (stepping loop) | RTF / embedded")
    for n in FLEETS:
        print(f"  {n:6d} | {result['overhead_ms_per_step'][str(n)]:23.3f} | "
              f"{result['rtf'][str(n)]:19.1f} | {result['rtf_ratio_to_embedded'][str(n)]:.2f}")
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
