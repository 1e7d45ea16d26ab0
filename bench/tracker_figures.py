"""Published tracking figures (docs/tracker.md) against ours, side by side.

Usage::

    python bench/tracker_figures.py [--json] [--law L --alpha A --horizon T]
                                    [--sensitivity full|frozen] [--predictor-step H]

Every row uses the same tracker tuning (the package default unless overridden);
the geometry of each case is defined in ``bench/tracker_cases.py`` and printed
below the table. Ratio = ours / published (goal: <= GOAL_RATIO = 0.5).

Columns (the fair rows of issue 21): ``clean`` (the loop as before:
``tracker.closed_loop.run``), ``noise`` (position measurement noise, 2 cm standard
deviation on each axis, seed 0) and ``delay`` (a one-step actuation delay), the last
two in ``tracker.trial.run`` with the same NR law, start and input. The flat-law rows
(kinematic sinusoid) have no noise or delay column (their loop, ``run_flat``, has
neither).

Model mismatch, as the papers state it (/work/shared/NR_FLOW.md's table; the library
holds only the abstract and introduction of 1811.08033 and 2004.10226, so their
sections on the simulations could not be read): the predictor mass +100 % on
2004.10226's intersection, yaw inertia unchanged (the paper states the mass; scaling
the inertia with it, as this bench did before, added a mismatch nobody stated); the
1811.08033 rows keep plant = predictor (no mismatch stated).

The intersection's transient (2004.10226: "< 6 cm in the initial transient, < 2 cm
after about 3 s") starts at rest ``START_OFFSET_M`` = 6 cm left of the path, input
zero, all three columns in ``tracker.trial.run``. The paper's start error is not
known here; 6 cm is the largest its transient figure allows (a start further off
would already exceed the published peak). The peak over the transient then cannot
be compared (a start at 6 cm has a 6 cm peak by construction; it is printed as a
note), so the rows compare what the start leaves comparable: the settling time to
2 cm against "about 3 s" (``PUBLISHED_SETTLE_S``) and the peak after 3 s against
2 cm.

Exit status: 0 when every figure with a published counterpart meets the goal (ratio
<= 0.5) in every column, 1 when one does not (or is not finite); the misses are
printed with their ratio.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from dataclasses import asdict, replace
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import numpy as np
import tracker_cases as cases

from tracker import closed_loop, trial
from tracker.batch_law import NRLaw
from tracker.kinematic import KinematicParams
from tracker.params import BicycleParams, InputLimits, TrackerParams

SETTLE_S = 3.0  # "after about 3 s" (2004.10226)
PUBLISHED_SETTLE_S = 3.0  # s: "< 2 cm after about 3 s" read as a settling time to 2 cm
SETTLED_M = 0.02  # m, the published after-transient bound
START_OFFSET_M = 0.06  # m left of the path: the largest start the "< 6 cm" transient allows
GOAL_RATIO = 0.5  # ours / published: the goal of the issue (at or below half the figure)
NOISE_M = 0.02  # m, position noise std of the noise column (as bench/tracker_rivals.py)
DELAY_STEPS = 1  # control steps of actuation delay in the delay column
COLUMNS = ("clean", "noise", "delay")
# closed_loop metric -> tracker.trial metric, for the noise and delay columns
TRIAL_KEY = {
    "lateral_error_peak_m": "lateral_peak_m",
    "position_error_peak_m": "position_peak_m",
    "position_error_peak_after_settle_m": "position_peak_after_settle_m",
}


def perturbed(ref, plant, predictor, tp, lim, column, settle=3.0, start_at_rest=False) -> dict:
    """The clean row's loop with noise or delay (tracker.trial, same law, start, input)."""
    t0 = ref.t_start
    x0 = closed_loop.initial_state(ref, t0, start_at_rest)
    u0 = (
        np.zeros(2)
        if start_at_rest
        else np.clip(
            closed_loop.initial_input(x0, ref, t0, predictor, tp, lim),
            [lim.a_min, -lim.delta_max],
            [lim.a_max, lim.delta_max],
        )
    )
    r = trial.run(
        ref, plant, NRLaw(predictor, tp, lim), lim, x0, u0, settle=settle,
        noise_m=NOISE_M if column == "noise" else 0.0,
        delay_steps=DELAY_STEPS if column == "delay" else 0,
    )  # fmt: skip
    return r.metrics()


def transient(ref, plant, predictor, tp, lim, column) -> dict:
    """The intersection's transient run: at rest, ``START_OFFSET_M`` left of the path."""
    t0 = ref.t_start
    x0 = closed_loop.initial_state(ref, t0, start_at_rest=True)
    x0[0] -= START_OFFSET_M * math.sin(x0[2])
    x0[1] += START_OFFSET_M * math.cos(x0[2])
    r = trial.run(
        ref, plant, NRLaw(predictor, tp, lim), lim, x0, np.zeros(2), settle=SETTLE_S,
        noise_m=NOISE_M if column == "noise" else 0.0,
        delay_steps=DELAY_STEPS if column == "delay" else 0,
    )  # fmt: skip
    m = r.metrics()
    settled = trial.settling_time(r.t, r.position, SETTLED_M)
    m["settling_time_s"] = math.inf if settled is None else settled  # never: fails the goal
    m["transient_peak_m"] = float(np.max(r.position[r.t < t0 + SETTLE_S]))
    return m


def with_columns(row: dict, key: str, runs: dict) -> dict:
    """``row`` with the figure ``key`` of the noise and delay runs."""
    for col, m in runs.items():
        row[col] = m[TRIAL_KEY[key]]
    return row


def rows(tp: TrackerParams) -> list[dict]:
    plant, lim = BicycleParams(), InputLimits()
    out = []
    for kmh, pub in ((15, 0.02), (25, 0.05), (35, 0.08)):
        ref = cases.closed_curve(kmh / 3.6)
        m = closed_loop.run(ref, plant, plant, tp, lim).metrics()
        runs = {c: perturbed(ref, plant, plant, tp, lim, c) for c in COLUMNS[1:]}
        row = dict(
            case=f"closed curve {kmh} km/h",
            measure="lateral error peak [m]",
            published=pub,
            ours=m["lateral_error_peak_m"],
            source="1811.08033",
            mismatch="none",
        )
        out.append(with_columns(row, "lateral_error_peak_m", runs))
    for v, pub in ((10, 0.07), (15, 0.16), (19, 0.25)):
        ref = cases.lane_change(v)
        m = closed_loop.run(ref, plant, plant, tp, lim).metrics()
        runs = {c: perturbed(ref, plant, plant, tp, lim, c) for c in COLUMNS[1:]}
        row = dict(
            case=f"lane change {v} m/s",
            measure="lateral error peak [m]",
            published=pub,
            ours=m["lateral_error_peak_m"],
            source="1811.08033",
            mismatch="none",
        )
        out.append(with_columns(row, "lateral_error_peak_m", runs))
    ref = cases.intersection_turn()
    pred = plant.scaled(mass=2.0, inertia=1.0)
    tr = {c: transient(ref, plant, pred, tp, lim, c) for c in COLUMNS}
    common = dict(source="2004.10226", mismatch="predictor mass +100 % (yaw inertia unchanged)")
    row = dict(
        case=f"intersection, {START_OFFSET_M * 100:g} cm off at rest: settling to "
        f"{SETTLED_M * 100:g} cm",
        measure=f"time until the position error stays below {SETTLED_M:g} m [s]",
        published=PUBLISHED_SETTLE_S,
        ours=tr["clean"]["settling_time_s"],
        note="transient position peak (first 3 s): "
        + ", ".join(f"{c} {tr[c]['transient_peak_m']:.4f} m" for c in COLUMNS),
        **common,
    )
    out.append(row | {c: tr[c]["settling_time_s"] for c in COLUMNS[1:]})
    row = dict(
        case=f"intersection, {START_OFFSET_M * 100:g} cm off at rest: after 3 s",
        measure="position error peak after 3 s [m]",
        published=0.02,
        ours=tr["clean"]["position_peak_after_settle_m"],
        **common,
    )
    out.append(row | {c: tr[c]["position_peak_after_settle_m"] for c in COLUMNS[1:]})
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
                mismatch="none",
                note=f"a peak {m['input_peak']['a']:.3f} m/s^2, delta rate peak "
                f"{m['input_rate_peak']['delta']:.4f} rad/s",
            )
        )
    for r in out:
        pub = r.get("published")
        r["ratio"] = r["ours"] / pub if pub else None
        for col in COLUMNS[1:]:
            r.setdefault(col, None)
            r[f"ratio_{col}"] = r[col] / pub if pub and r[col] is not None else None
    return out


def ratios(r: dict) -> list[tuple[str, float]]:
    """(column, ratio) of every figure of row ``r`` that has a published counterpart."""
    out = [("clean", r["ratio"])] if r["ratio"] is not None else []
    return out + [(c, r[f"ratio_{c}"]) for c in COLUMNS[1:] if r[f"ratio_{c}"] is not None]


def _finite_or_none(obj):
    """``obj`` with every non-finite float replaced by None (strict JSON)."""
    if isinstance(obj, dict):
        return {k: _finite_or_none(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_finite_or_none(v) for v in obj]
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    return obj


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="last line: one JSON object")
    ap.add_argument("--law", default=None)
    ap.add_argument("--alpha", type=float, default=None)
    ap.add_argument("--horizon", type=float, default=None)
    ap.add_argument("--sensitivity", choices=("full", "frozen"), default=None)
    ap.add_argument("--predictor-step", type=float, default=None, help="Euler step [s]")
    args = ap.parse_args(argv)
    tp = TrackerParams()
    over = {
        k: v
        for k, v in (
            ("law", args.law),
            ("alpha", args.alpha),
            ("horizon", args.horizon),
            ("sensitivity", args.sensitivity),
            ("predictor_step", args.predictor_step),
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
    print(
        f"{'case':56s} {'published':>9s} {'clean':>8s} {'ratio':>6s} {'noise':>8s} "
        f"{'ratio':>6s} {'delay':>8s} {'ratio':>6s}"
    )

    def cell(v, fmt):
        return format(v, fmt) if v is not None else "-"

    for r in table:
        print(
            f"{r['case']:56s} {cell(r['published'], '9.3f'):>9s} {r['ours']:8.4f} "
            f"{cell(r['ratio'], '6.2f'):>6s} {cell(r['noise'], '8.4f'):>8s} "
            f"{cell(r['ratio_noise'], '6.2f'):>6s} {cell(r['delay'], '8.4f'):>8s} "
            f"{cell(r['ratio_delay'], '6.2f'):>6s}  [{r['source']}; mismatch: {r['mismatch']}] "
            f"{r.get('note', '')}"
        )
    rated = [(r, col, x) for r in table for col, x in ratios(r)]
    worst = max((x for _, _, x in rated), key=lambda x: x if math.isfinite(x) else math.inf)
    missed = [(r, col, x) for r, col, x in rated if not (math.isfinite(x) and x <= GOAL_RATIO)]
    print(f"worst ratio ours/published (every column): {worst:.2f} (goal <= {GOAL_RATIO:g})")
    for r, col, x in missed:
        ours = r["ours"] if col == "clean" else r[col]
        print(
            f"GOAL NOT MET: {r['case']} ({col}): ours {ours:.4f} / published "
            f"{r['published']:.3f} = ratio {x:.2f} > {GOAL_RATIO:g}"
        )
    print("geometry:", " ".join(cases.__doc__.split()))
    if args.json:
        print(
            json.dumps(
                _finite_or_none(
                    {
                        "tracker": {
                            "law": tp.law.name.lower(),
                            "alpha": tp.alpha,
                            "horizon_s": tp.horizon,
                            "predictor_step_s": tp.predictor_step,
                            "sensitivity": tp.sensitivity.name.lower(),
                        },
                        "rows": table,
                        "columns": list(COLUMNS),
                        "noise_m": NOISE_M,
                        "delay_steps": DELAY_STEPS,
                        "worst_ratio": worst,
                        "goal_ratio": GOAL_RATIO,
                        "goal_met": not missed,
                    }
                )
            )
        )
    return 0 if not missed else 1


if __name__ == "__main__":
    raise SystemExit(main())
