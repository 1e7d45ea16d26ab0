"""Published tracking figures (docs/tracker.md) against ours, side by side.

Usage::

    python bench/tracker_figures.py [--json] [--law L --alpha A --horizon T]
                                    [--sensitivity full|frozen]

Every row uses the same tracker tuning (the package default unless overridden);
the geometry of each case is defined in ``bench/tracker_cases.py`` and printed
below the table. Ratio = ours / published (goal: <= GOAL_RATIO = 0.5).

Exit status: 0 when every row with a published figure meets the goal (ratio <= 0.5),
1 when one does not (or its figure is not finite); the rows that miss it are printed
with their ratio.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import asdict, replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import tracker_cases as cases

from tracker import closed_loop
from tracker.kinematic import KinematicParams
from tracker.params import BicycleParams, InputLimits, TrackerParams

SETTLE_S = 3.0  # "after about 3 s" (2004.10226)
GOAL_RATIO = 0.5  # ours / published: the goal of the issue (at or below half the figure)


def rows(tp: TrackerParams) -> list[dict]:
    plant, lim = BicycleParams(), InputLimits()
    out = []
    for kmh, pub in ((15, 0.02), (25, 0.05), (35, 0.08)):
        m = closed_loop.run(cases.closed_curve(kmh / 3.6), plant, plant, tp, lim).metrics()
        out.append(
            dict(
                case=f"closed curve {kmh} km/h",
                measure="lateral error peak [m]",
                published=pub,
                ours=m["lateral_error_peak_m"],
                source="1811.08033",
            )
        )
    for v, pub in ((10, 0.07), (15, 0.16), (19, 0.25)):
        m = closed_loop.run(cases.lane_change(v), plant, plant, tp, lim).metrics()
        out.append(
            dict(
                case=f"lane change {v} m/s",
                measure="lateral error peak [m]",
                published=pub,
                ours=m["lateral_error_peak_m"],
                source="1811.08033",
            )
        )
    m = closed_loop.run(
        cases.intersection_turn(),
        plant,
        plant.scaled(mass=2.0),
        tp,
        lim,
        settle=SETTLE_S,
        start_at_rest=True,
    ).metrics()
    out.append(
        dict(
            case="intersection, predictor mass +100 %, initial transient",
            measure="position error peak [m]",
            published=0.06,
            ours=m["position_error_peak_m"],
            source="2004.10226",
        )
    )
    out.append(
        dict(
            case="intersection, predictor mass +100 %, after 3 s",
            measure="position error peak after 3 s [m]",
            published=0.02,
            ours=m["position_error_peak_after_settle_m"],
            source="2004.10226",
        )
    )
    kin = KinematicParams(wheelbase=0.33, lr=0.17)
    ref = cases.kinematic_sinusoid()
    for T in (0.5, 5.0, 10.0):
        m = closed_loop.run_flat(ref, kin, T, lim).metrics()
        out.append(
            dict(
                case=f"kinematic sinusoid, flat law, T = {T:g} s",
                measure="position error peak [m]",
                published=0.03 if T == 0.5 else None,
                ours=m["position_error_peak_m"],
                source="2508.12694",
                note=f"a peak {m['input_peak']['a']:.3f} m/s^2, delta rate peak "
                f"{m['input_rate_peak']['delta']:.4f} rad/s",
            )
        )
    for r in out:
        r["ratio"] = r["ours"] / r["published"] if r.get("published") else None
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="last line: one JSON object")
    ap.add_argument("--law", default=None)
    ap.add_argument("--alpha", type=float, default=None)
    ap.add_argument("--horizon", type=float, default=None)
    ap.add_argument("--sensitivity", choices=("full", "frozen"), default=None)
    args = ap.parse_args(argv)
    tp = TrackerParams()
    over = {
        k: v
        for k, v in (
            ("law", args.law),
            ("alpha", args.alpha),
            ("horizon", args.horizon),
            ("sensitivity", args.sensitivity),
        )
        if v is not None
    }
    tp = replace(tp, **over)
    table = rows(tp)
    print(
        f"tracker: law={tp.law.name.lower()} alpha={tp.alpha:g} 1/s T={tp.horizon:g} s "
        f"predictor step={tp.predictor_step:g} s sensitivity={tp.sensitivity.name.lower()} "
        f"dt_ctrl=0.01 s; plant {asdict(BicycleParams())}"
    )
    print(f"{'case':58s} {'published':>10s} {'ours':>10s} {'ratio':>7s}")
    for r in table:
        pub = f"{r['published']:.3f}" if r["published"] else "-"
        ratio = f"{r['ratio']:.2f}" if r["ratio"] is not None else "-"
        print(
            f"{r['case']:58s} {pub:>10s} {r['ours']:>10.4f} {ratio:>7s}  "
            f"[{r['source']}] {r.get('note', '')}"
        )
    rated = [r for r in table if r["ratio"] is not None]
    worst = max((r["ratio"] for r in rated), key=lambda x: x if math.isfinite(x) else math.inf)
    missed = [r for r in rated if not (math.isfinite(r["ratio"]) and r["ratio"] <= GOAL_RATIO)]
    print(f"worst ratio ours/published: {worst:.2f} (goal <= {GOAL_RATIO:g})")
    for r in missed:
        print(
            f"GOAL NOT MET: {r['case']}: ours {r['ours']:.4f} / published {r['published']:.3f}"
            f" = ratio {r['ratio']:.2f} > {GOAL_RATIO:g}"
        )
    print("geometry:", " ".join(cases.__doc__.split()))
    if args.json:
        print(
            json.dumps(
                {
                    "tracker": {
                        "law": tp.law.name.lower(),
                        "alpha": tp.alpha,
                        "horizon_s": tp.horizon,
                    },
                    "rows": table,
                    "worst_ratio": worst,
                    "goal_ratio": GOAL_RATIO,
                    "goal_met": not missed,
                }
            )
        )
    return 0 if not missed else 1


if __name__ == "__main__":
    raise SystemExit(main())
