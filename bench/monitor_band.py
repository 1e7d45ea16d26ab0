"""The safety monitor on a recorded district's steps: every pair against the band's pairs.

    python bench/monitor_band.py RUN_DIR [--steps 20] [--repeat 5]

For each bin of vehicles in the step (within 10 % of 100 / 150 / 200 / 300), up to
``--steps`` recorded steps of ``RUN_DIR`` (its ``record/vehicles``: centres, headings,
footprints, automated flags) go through :meth:`cosim.runtime.monitor.SafetyMonitor.check`
twice, side by side, ``--repeat`` times: with every pair (``BAND_VEHICLES`` above the
step's count) and with the band's pairs (:func:`cosim.runtime.monitor.band_pairs`).
Prints the median CPU ms per step of each (``time.thread_time``), their ratio, and
whether the figures were the same (closest pair, its distance's bits, violations,
overlaps, the tally); exit 1 if any differed.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow.compute as pc

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.recorder import iter_parts  # noqa: E402
from cosim.runtime import monitor as mon  # noqa: E402

BINS = (100, 150, 200, 300)
D_MIN_M = 5.0  # the envelope's d_min of the shipped scenarios
COLUMNS = ["step", "id", "x", "y", "psi", "automated", "length", "width"]


def steps_of(run_dir: Path, per_bin: int) -> dict[int, list[dict]]:
    """Up to ``per_bin`` recorded steps per bin of vehicle count."""
    out: dict[int, list[dict]] = {n: [] for n in BINS}
    for part in iter_parts(run_dir, "vehicles", COLUMNS):
        steps = part["step"].to_numpy()
        for k in np.unique(steps):
            rows = part.filter(pc.equal(part["step"], int(k)))
            m = rows.num_rows
            for n in BINS:
                if abs(m - n) <= 0.1 * n and len(out[n]) < per_bin:
                    X = np.zeros((m, 6))
                    X[:, 0], X[:, 1], X[:, 2] = (rows[c].to_numpy() for c in ("x", "y", "psi"))
                    out[n].append(
                        {
                            "ids": rows["id"].to_pylist(),
                            "X": X,
                            "automated": rows["automated"].to_numpy(zero_copy_only=False) > 0,
                            "lengths": rows["length"].to_pylist(),
                            "widths": rows["width"].to_pylist(),
                        }
                    )
    return out


def timed(monitor: mon.SafetyMonitor, k: int, s: dict, band: int):
    mon.BAND_VEHICLES = band
    t0 = time.thread_time()
    got = monitor.check(k, 0.1 * k, s["ids"], s["X"], s["automated"], s["lengths"], s["widths"])
    return got, 1e3 * (time.thread_time() - t0)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--steps", type=int, default=20)
    p.add_argument("--repeat", type=int, default=5)
    args = p.parse_args()
    if args.steps < 1 or args.repeat < 1:
        p.error("expected --steps >= 1 and --repeat >= 1")
    if not (args.run_dir / "record" / "vehicles").is_dir():
        p.error(f"{args.run_dir}: no record/vehicles (expected a cosim run folder)")
    band_default = mon.BAND_VEHICLES
    same = True
    print("| vehicles | steps | every pair CPU ms | band CPU ms | ratio | same figures |")
    print("| --- | --- | --- | --- | --- | --- |")
    for n, steps in steps_of(args.run_dir, args.steps).items():
        if not steps:
            print(f"| {n} | 0 | - | - | - | - |")
            continue
        full_ms, band_ms = [], []
        equal = True
        for _ in range(args.repeat):
            full, band = mon.SafetyMonitor(D_MIN_M), mon.SafetyMonitor(D_MIN_M)
            per_full, per_band = [], []
            for k, s in enumerate(steps):
                a, ta = timed(full, k, s, 10**9)
                b, tb = timed(band, k, s, band_default)
                per_full.append(ta)
                per_band.append(tb)
                equal &= a == b and repr(a.min_distance) == repr(b.min_distance)
            equal &= full.tally == band.tally
            full_ms.append(statistics.median(per_full))
            band_ms.append(statistics.median(per_band))
        f, b = statistics.median(full_ms), statistics.median(band_ms)
        same &= equal
        print(f"| {n} | {len(steps)} | {f:.3f} | {b:.3f} | {b / f:.2f} | {equal} |")
    mon.BAND_VEHICLES = band_default
    print(f"load average {os.getloadavg()}, {os.cpu_count()} cores")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
