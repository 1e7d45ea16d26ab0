"""The predictor's Euler step: where forward Euler on the bicycle stays stable.

The predictor integrates the held-input bicycle by forward Euler (``tracker.predictor``),
whose map has the Jacobian ``I + h A``. The lateral modes (``vy``, ``omega``) are
stiff just above the low-speed blend: at ``v_blend_high`` the tyre modes are about
``-(Cf + Cr) / (m vx)`` and ``-(lf^2 Cf + lr^2 Cr) / (Iz vx)``, 53 and 64 1/s for the
default car, so ``h |lambda|`` passes 2 (Euler's stability bound) between 0.025 and
0.03 s. A predictor step beyond it amplifies a lateral disturbance at every Euler step
of the horizon (docs/tracker.md, "Predictor step").
"""

from __future__ import annotations

import numpy as np
import pytest

from tracker.bicycle import jacobians
from tracker.params import BicycleParams

P = BicycleParams()
SPEEDS_MPS = np.linspace(0.05, 30.0, 1200)  # standstill to motorway, the blend band inside
STEERING_RAD = (0.0, 0.3)
RADIUS_TOL = 1.0e-12  # roundoff on a spectral radius of exactly 1 (the integrators)
STABLE_STEPS_S = (0.01, 0.015, 0.02, 0.025)
UNSTABLE_STEP_S = 0.03
UNSTABLE_RADIUS = 1.05  # measured 1.106 at vx = 1.86 m/s


def euler_radius(h: float, p: BicycleParams = P) -> tuple[float, float]:
    """Largest spectral radius of the Euler map's Jacobian ``I + h A`` over straight-line
    states at ``SPEEDS_MPS`` and ``STEERING_RAD``, and the speed where it occurs."""
    worst, at = 0.0, 0.0
    for vx in SPEEDS_MPS:
        for delta in STEERING_RAD:
            A, _ = jacobians(np.array([0.0, 0.0, 0.0, vx, 0.0, 0.0]), np.array([0.0, delta]), p)
            r = float(np.max(np.abs(np.linalg.eigvals(np.eye(6) + h * A))))
            if r > worst:
                worst, at = r, float(vx)
    return worst, at


@pytest.mark.parametrize("h", STABLE_STEPS_S)
def test_euler_predictor_is_stable_at_every_speed(h: float) -> None:
    radius, at = euler_radius(h)
    assert radius <= 1.0 + RADIUS_TOL, (h, radius, at)


def test_euler_predictor_is_unstable_just_above_the_blend_at_a_30_ms_step() -> None:
    """The bound bites: at 0.03 s the stiff lateral mode just above the blend leaves
    Euler's stability region (so a coarser step is not a free result change)."""
    radius, at = euler_radius(UNSTABLE_STEP_S)
    assert radius > UNSTABLE_RADIUS, radius
    assert P.v_blend_low < at <= P.v_blend_high, at
