"""T x alpha sweep of the NR flow tracker on the closed curve and the lane change.

Usage::

    python bench/tracker_sweep.py [--out bench/out/tracker_sweep.png] [--json]

For each (law, T, alpha): peak lateral error, peak |a| and peak |delta| rate on
the closed curve at 35 km/h and the lane change at 19 m/s
(``bench/tracker_cases.py``). Diverged runs (error > 1 m) are marked. The plot
shows the trade-off docs/tracker.md ("T x alpha") describes: small T makes the prediction
faithful but needs a large alpha to stay stable.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

import tracker_cases as cases

from tracker import closed_loop
from tracker.params import BicycleParams, InputLimits, TrackerParams

HORIZONS = (0.05, 0.08, 0.1, 0.2, 0.3, 0.5, 1.0)
ALPHAS = (5.0, 10.0, 20.0, 50.0, 100.0, 200.0)
DIVERGED_M = 1.0


def sweep(law: str) -> dict:
    plant, lim = BicycleParams(), InputLimits()
    refs = {
        "closed curve 35 km/h": cases.closed_curve(35 / 3.6),
        "lane change 19 m/s": cases.lane_change(19.0),
    }
    out = {}
    for name, ref in refs.items():
        grid = np.full((len(HORIZONS), len(ALPHAS), 3), np.nan)
        for i, T in enumerate(HORIZONS):
            for j, alpha in enumerate(ALPHAS):
                tp = TrackerParams(law=law, horizon=T, alpha=alpha)
                m = closed_loop.run(ref, plant, plant, tp, lim).metrics()
                grid[i, j] = (
                    m["lateral_error_peak_m"],
                    m["input_peak"]["a"],
                    m["input_rate_peak"]["delta"],
                )
        out[name] = grid
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("bench/out/tracker_sweep.png"))
    ap.add_argument("--laws", default="basic,compensated")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    laws = args.laws.split(",")
    results = {law: sweep(law) for law in laws}
    fig, axes = plt.subplots(len(laws), 2, figsize=(12, 4.5 * len(laws)), squeeze=False)
    for row, law in enumerate(laws):
        for col, (name, grid) in enumerate(results[law].items()):
            print(f"\n{law}, {name}: peak lateral error [cm] (rows T [s], columns alpha [1/s])")
            print(f"{'T, alpha:':>10s}" + "".join(f"{a:>9g}" for a in ALPHAS))
            for i, T in enumerate(HORIZONS):
                cells = "".join(
                    f"{'div':>9s}" if grid[i, j, 0] > DIVERGED_M else f"{grid[i, j, 0] * 100:9.2f}"
                    for j in range(len(ALPHAS))
                )
                print(f"{T:>10g}{cells}")
            ax = axes[row, col]
            err = np.where(grid[:, :, 0] > DIVERGED_M, np.nan, grid[:, :, 0] * 100)
            for i, T in enumerate(HORIZONS):
                ax.semilogy(ALPHAS, err[i], "o-", label=f"T = {T:g} s")
            ax.set(
                xscale="log",
                xlabel="alpha [1/s]",
                ylabel="peak lateral error [cm]",
                title=f"{law}: {name} (missing = diverged)",
            )
            ax.legend(fontsize=8)
    fig.tight_layout()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(args.out, dpi=100)
    print(f"\nplot: {args.out}")
    if args.json:
        print(
            json.dumps(
                {
                    law: {
                        name: {
                            "horizons_s": HORIZONS,
                            "alphas": ALPHAS,
                            "lateral_peak_m": g[:, :, 0].tolist(),
                            "a_peak": g[:, :, 1].tolist(),
                            "delta_rate_peak": g[:, :, 2].tolist(),
                        }
                        for name, g in res.items()
                    }
                    for law, res in results.items()
                }
            )
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
