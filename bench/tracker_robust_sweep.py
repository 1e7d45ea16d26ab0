"""T x alpha sweep of the compensated NR flow for robustness first, accuracy second.

Usage::

    python bench/tracker_robust_sweep.py [--json] [--horizons 0.3,0.5] [--alphas 5,10]
                                         [--predictor-step 0.025]

For each (T, alpha): the robustness family (``tracker.trial``: from rest, 2 m
lateral offset, 0.5 rad heading error, 50 % speed error) on every bench case
(closed curve 15/25/35 km/h, lane change 10/15/19 m/s, intersection turn; plant =
predictor), each run ``max(reference span, MIN_DURATION_S)`` long with the
reference extrapolated at its final velocity. A run passes when its position
error after ``SETTLE_S`` is at most ``PASS_M`` and the acceleration switched
between its bounds at most ``MAX_SWITCHES`` times. Accuracy: the worst ratio
ours / published of the on-reference lateral peaks (bench/tracker_figures.py's
first six rows). Prints a table; ``--json``: last line one JSON object.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import tracker_cases as cases

from tracker import closed_loop, trial
from tracker.batch_law import NRLaw
from tracker.params import BicycleParams, InputLimits, TrackerParams
from tracker.reference import Reference

SETTLE_S = 20.0  # s, settling time of the robustness family
MIN_DURATION_S = 40.0  # s
PASS_M = 0.05  # m, position error after SETTLE_S
MAX_SWITCHES = 2  # switches of a between its bounds (a limit cycle makes many)
PUBLISHED = {  # lateral peak [m] on the reference (1811.08033)
    "curve15": 0.02,
    "curve25": 0.05,
    "curve35": 0.08,
    "lane10": 0.07,
    "lane15": 0.16,
    "lane19": 0.25,
}


def bench_cases() -> dict[str, Reference]:
    """The published cases, extrapolated past their end at the final velocity."""
    refs = {f"curve{k}": cases.closed_curve(k / 3.6) for k in (15, 25, 35)}
    refs |= {f"lane{v}": cases.lane_change(float(v)) for v in (10, 15, 19)}
    refs["intersection"] = cases.intersection_turn()
    return {k: Reference(r.samples, extrapolate="hold-velocity") for k, r in refs.items()}


def family_run(law, ref: Reference, member: str, plant: BicycleParams, lim: InputLimits) -> dict:
    m = trial.run(
        ref,
        plant,
        law,
        lim,
        trial.family_start(ref, member),
        duration=max(ref.t_end - ref.t_start, MIN_DURATION_S),
        settle=SETTLE_S,
    ).metrics()
    after = m["position_peak_after_settle_m"]
    m["pass"] = bool(
        m["finite"]
        and after is not None
        and after <= PASS_M
        and m["saturated_switches"] <= MAX_SWITCHES
    )
    return m


def cell(tp: TrackerParams, refs: dict[str, Reference]) -> dict:
    plant, lim = BicycleParams(), InputLimits()
    law = NRLaw(plant, tp, lim)
    runs = {
        f"{c}/{mem}": family_run(law, r, mem, plant, lim)
        for c, r in refs.items()
        for mem in trial.FAMILY
    }
    ratios = {}
    for c, pub in PUBLISHED.items():
        r = refs[c]
        on = Reference(r.samples)  # on the reference, no extrapolation (as the figures bench)
        m = closed_loop.run(on, plant, plant, tp, lim).metrics()
        ratios[c] = m["lateral_error_peak_m"] / pub
    fails = [k for k, v in runs.items() if not v["pass"]]
    return {
        "alpha": tp.alpha,
        "horizon_s": tp.horizon,
        "passed": len(runs) - len(fails),
        "runs": len(runs),
        "failed": fails,
        "worst_after_settle_m": max(
            v["position_peak_after_settle_m"] or 0.0 for v in runs.values()
        ),
        "worst_switches": max(v["saturated_switches"] for v in runs.values()),
        "worst_ratio": max(ratios.values()),
        "ratios": ratios,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--horizons", default="0.08,0.2,0.3,0.5,0.7,1.0")
    ap.add_argument("--alphas", default="2,5,10,20,100")
    ap.add_argument("--law", default="compensated")
    ap.add_argument("--predictor-step", type=float, default=0.01, help="Euler step [s]")
    args = ap.parse_args(argv)
    refs = bench_cases()
    out = []
    print(
        f"robustness family x {len(refs)} cases; pass: position error after {SETTLE_S:g} s "
        f"<= {PASS_M * 100:g} cm, <= {MAX_SWITCHES} bound-to-bound switches of a; "
        f"predictor step {args.predictor_step:g} s"
    )
    print(
        f"{'T [s]':>6s} {'alpha':>6s} {'passed':>8s} {'worst after [m]':>16s} "
        f"{'switches':>9s} {'worst ratio':>12s}  failed"
    )
    for T in map(float, args.horizons.split(",")):
        for alpha in map(float, args.alphas.split(",")):
            tp = TrackerParams(
                law=args.law, horizon=T, alpha=alpha, predictor_step=args.predictor_step
            )
            c = cell(tp, refs)
            out.append(c)
            print(
                f"{T:6g} {alpha:6g} {c['passed']:>4d}/{c['runs']:<3d} "
                f"{c['worst_after_settle_m']:16.4f} {c['worst_switches']:9d} "
                f"{c['worst_ratio']:12.3f}  {' '.join(c['failed'][:6])}",
                flush=True,
            )
    if args.json:
        print(
            json.dumps(
                {
                    "settle_s": SETTLE_S,
                    "pass_m": PASS_M,
                    "max_switches": MAX_SWITCHES,
                    "law": args.law,
                    "predictor_step_s": args.predictor_step,
                    "cells": out,
                }
            )
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
