"""The held-input predictor's accuracy and stability against its Euler step.

    python bench/predictor_step.py [--horizon 0.3] [--steps 0.01,0.015,0.02,0.025,0.03]

On ``STATES`` random states (speed 0-15 m/s, straight or on 15 / 30 m curves, steering
and acceleration to match, ``tracker.predictor.predict`` with the plant's parameters)
each step's prediction is compared with the exact flow of the same held-input model
(the same predictor at ``EXACT_STEP_S``): the position ``g`` [mm], ``dg/du`` (relative
to its largest entry) and the drift term ``(dg/dx) f`` [m/s], for the full and the
frozen sensitivity. Beside them the stability of the Euler map: the largest spectral
radius of ``I + h A`` over straight-line states from 0.05 to 30 m/s (above 1: a lateral
mode grows at every Euler step).
"""

from __future__ import annotations

import argparse
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from tracker.bicycle import jacobians
from tracker.params import BicycleParams, TrackerParams
from tracker.predictor import predict

STATES = 400
EXACT_STEP_S = 0.0005
SEED = 0


def states(rng: np.random.Generator) -> list[tuple[np.ndarray, np.ndarray]]:
    out = []
    for _ in range(STATES):
        vx = rng.uniform(0.0, 15.0)
        radius = rng.choice([1e9, 15.0, 30.0, -15.0])
        x = np.array(
            [0.0, 0.0, rng.uniform(-3, 3), vx, rng.normal(0, 0.05) * min(vx, 2), vx / radius]
        )
        u = np.array([rng.uniform(-4, 2), np.clip(2.8 / radius + rng.normal(0, 0.02), -0.5, 0.5)])
        out.append((x, u))
    return out


def euler_radius(h: float, p: BicycleParams) -> tuple[float, float]:
    worst, at = 0.0, 0.0
    for vx in np.linspace(0.05, 30.0, 1200):
        for delta in (0.0, 0.3):
            A, _ = jacobians(np.array([0.0, 0.0, 0.0, vx, 0.0, 0.0]), np.array([0.0, delta]), p)
            r = float(np.max(np.abs(np.linalg.eigvals(np.eye(6) + h * A))))
            if r > worst:
                worst, at = r, float(vx)
    return worst, at


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--horizon", type=float, default=0.3)
    ap.add_argument("--steps", default="0.01,0.015,0.02,0.025,0.03")
    args = ap.parse_args(argv)
    p = BicycleParams()
    base = TrackerParams(horizon=args.horizon)
    xs = states(np.random.default_rng(SEED))
    exact = [predict(x, u, p, replace(base, predictor_step=EXACT_STEP_S)) for x, u in xs]
    print(
        f"T = {args.horizon:g} s, {STATES} states; errors against the flow (Euler at "
        f"{EXACT_STEP_S * 1e3:g} ms); stability of the Euler map"
    )
    print(
        f"{'sensitivity':>11s}{'step':>7s}{'euler':>6s}{'g med mm':>10s}{'g max mm':>10s}"
        f"{'dg/du rel max':>15s}{'drift max m/s':>15s}{'radius':>8s}{'at m/s':>8s}"
    )
    for sens in ("full", "frozen"):
        for h in map(float, args.steps.split(",")):
            tp = replace(base, predictor_step=h, sensitivity=sens)
            eg, ej, ez = [], [], []
            for (x, u), r in zip(xs, exact, strict=True):
                q = predict(x, u, p, tp)
                eg.append(np.abs(q.g - r.g).max())
                ej.append(np.abs(q.dg_du - r.dg_du).max() / np.abs(r.dg_du).max())
                ez.append(np.abs(q.dg_dx_f - r.dg_dx_f).max())
            radius, at = euler_radius(tp.horizon / tp.n_predictor_steps, p)
            print(
                f"{sens:>11s}{h:7.3f}{tp.n_predictor_steps:6d}{np.median(eg) * 1e3:10.2f}"
                f"{max(eg) * 1e3:10.2f}{max(ej):15.3f}{max(ez):15.4f}{radius:8.3f}{at:8.2f}"
            )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
