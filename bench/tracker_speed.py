"""Tracker compute cost: microseconds per vehicle per control step.

Usage::

    python bench/tracker_speed.py [--json] [--repeats R]

Setting of the issue: T = 1 s, predictor step 0.01 s (100 Euler steps), the
sensitivity ODE included, compensated law, plant RK4 step included (one fused
``FleetKernel.step``). N vehicles in one call; each N is timed ``--repeats``
times over a block of steps and the median is reported per vehicle-step,
single-threaded (the default) and with numba threads (``parallel=True``), for
the FULL and FROZEN sensitivity variants. Published: 71 us per control step for
NR flow + input I-CBF (2408.11197), one vehicle.

Then the whole filtered fleet step, fused (every substep of a SUMO step in one
compiled call, ``cosim.control.fused_step``) and per substep (three compiled calls
per substep), on the inputs of every step of a ``--replay-seconds`` run of
``--replay-scenario`` recorded in this process (``bench/fleet_replay.py``: real
states, plans and snapshots, so the warm starts do not always hit), both paths
timed on each step alternately: median ms per SUMO step, us per vehicle and SUMO
step (wall and CPU), the compiled part's NR / QP split, the same times by the steps'
most severe filter outcome (inactive / active / hold / infeasible) beside the mix of
outcomes of the replayed vehicle-substeps. ``--replay-seconds 0`` skips it. The replay
relates the pairs by the scenario's relation rule as a run does (beside rows included).
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, Sensitivity, TrackerParams

PUBLISHED_US = 71.0
NS = (1, 10, 100, 1000)


def fleet(n: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    X = np.zeros((n, 6))
    X[:, 0] = rng.uniform(-100, 100, n)
    X[:, 1] = rng.uniform(-100, 100, n)
    X[:, 2] = rng.uniform(-np.pi, np.pi, n)
    X[:, 3] = rng.uniform(2.0, 15.0, n)
    X[:, 4] = rng.normal(0.0, 0.05, n)
    X[:, 5] = rng.normal(0.0, 0.05, n)
    U = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-0.05, 0.05, n)])
    head = np.column_stack([np.cos(X[:, 2]), np.sin(X[:, 2])])
    R = X[:, :2] + head * (X[:, 3:4] * 1.0) + rng.normal(0, 0.1, (n, 2))
    Rdot = head * X[:, 3:4]
    return X, U, R, Rdot


def time_per_vehicle_step(kernel: FleetKernel, n: int, repeats: int) -> float:
    X, U, R, Rdot = fleet(n)
    steps = max(1, 2000 // n)
    kernel.step(X, U, R, Rdot, 0.01)  # compile / warm up
    samples = []
    for _ in range(repeats):
        x, u = X, U
        t0 = time.perf_counter()
        for _ in range(steps):
            res = kernel.step(x, u, R, Rdot, 0.01)
            x, u = res.X, res.U
        samples.append((time.perf_counter() - t0) / (steps * n) * 1e6)
    return float(np.median(samples))


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--json", action="store_true", help="last line: one JSON object")
    ap.add_argument("--repeats", type=int, default=7)
    ap.add_argument("--replay-scenario", default="four_way_dense")
    ap.add_argument(
        "--replay-seconds", type=float, default=60.0, help="simulated s to record; 0 skips"
    )
    args = ap.parse_args(argv)
    p, lim = BicycleParams(), InputLimits()
    results: dict[str, dict[str, float]] = {}
    for sens in (Sensitivity.FULL, Sensitivity.FROZEN):
        tp = TrackerParams(horizon=1.0, predictor_step=0.01, sensitivity=sens)
        for parallel in (False, True):
            k = FleetKernel(p, p, tp, lim, parallel=parallel)
            key = f"{sens.name.lower()}{'_threads' if parallel else ''}"
            results[key] = {str(n): time_per_vehicle_step(k, n, args.repeats) for n in NS}
    print(
        "us per vehicle per control step (median of "
        f"{args.repeats}); T = 1 s, predictor step 0.01 s, sensitivity included"
    )
    print(
        f"{'variant':16s}"
        + "".join(f"{'N=' + str(n):>10s}" for n in NS)
        + f"{'vs 71us (N=10)':>16s}"
    )
    for key, row in results.items():
        print(
            f"{key:16s}"
            + "".join(f"{row[str(n)]:10.2f}" for n in NS)
            + f"{row['10'] / PUBLISHED_US:16.3f}"
        )
    target = max(results["full"][str(n)] for n in NS if n >= 10)
    print(
        f"target <= 8 us per vehicle-step for N >= 10 (single thread, full sensitivity): "
        f"worst {target:.2f} us -> {'met' if target <= 8.0 else 'NOT met'}"
    )
    replay = None
    if args.replay_seconds > 0:
        from bench.fleet_replay import print_replay, record, time_replay

        rec = record(args.replay_scenario, args.replay_seconds)
        replay = time_replay(rec, repeats=3)
        print_replay(replay, args.replay_scenario, args.replay_seconds)
    if args.json:
        print(
            json.dumps(
                {
                    "fleet_step_replayed": replay,
                    "us_per_vehicle_step": results["full"],
                    "variants": results,
                    "published_us_per_step": 71,
                    "setting": {
                        "horizon_s": 1.0,
                        "predictor_step_s": 0.01,
                        "law": "compensated",
                        "threads": "single unless *_threads",
                    },
                }
            )
        )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
