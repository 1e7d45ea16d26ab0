"""Held-input predictor: its sensitivities are the derivatives of the discrete map."""

from __future__ import annotations

import math

import numpy as np
import pytest
from tracker_testlib import central_jacobian

from tracker import bicycle, predictor
from tracker.bicycle import IVX
from tracker.params import BicycleParams, Sensitivity, TrackerParams

FD_REL_STEP = 1.0e-6  # relative central-difference step (dimensionless)
SENS_REL_TOL = 1.0e-5  # max |analytic - FD| / max |FD| of dg/du and dg/dx
PRODUCT_TOL_MPS = 1.0e-12  # |dg_dx @ f - dg_dx_f| [m/s]
FLOW_STEPS_S = (0.02, 0.01, 0.005, 0.0025)  # predictor steps h for the O(h) check
FLOW_ORDER_TOL = 0.15  # |observed order - 1| of the flow-identity defect
FLOW_TOL_MPS = 1.0e-3  # flow-identity defect at the finest h [m/s]
FROZEN_HORIZONS_S = (0.16, 0.08, 0.04, 0.02)
FROZEN_ORDER_TOL = 0.3  # |observed order - 1| of the FROZEN-FULL gap in T
FROZEN_REL_TOL = 0.01  # FROZEN vs FULL relative gap of dg/du at T = 0.02 s
STANDSTILL_TOL_M = 1.0e-12  # exact-arithmetic identities at rest [m]

P = BicycleParams()

# States near the origin (so that finite differences of g do not cancel ~100 m) in
# every regime, with inputs that keep vx > 0 over the horizon (away from the clamp).
STATES = {
    "dynamic": (np.array([1.0, -2.0, 0.7, 12.0, 0.3, 0.25]), np.array([0.8, 0.1])),
    "dynamic-braking": (np.array([-3.0, 1.0, -2.0, 8.0, -0.2, -0.15]), np.array([-4.0, -0.2])),
    "blend": (np.array([0.5, 0.5, 2.5, 1.5, 0.05, 0.1]), np.array([0.5, 0.3])),
    "crosses-blend": (np.array([0.0, 0.0, 0.0, 0.9, 0.0, 0.05]), np.array([2.5, 0.2])),
    "kinematic": (np.array([2.0, 1.0, -0.5, 0.5, 0.01, 0.05]), np.array([-0.5, 0.4])),
    "from-rest-accelerating": (np.array([0.0, 0.0, 1.0, 0.0, 0.0, 0.0]), np.array([1.0, 0.2])),
}
# a central difference in vx at vx = 0 would straddle the no-reversing clip
MOVING = [name for name, (x, _) in STATES.items() if x[IVX] > 0.0]
HORIZONS_S = (0.08, 0.5)
# (horizon, predictor step): the published-figure default and the four_way family's
# horizon at coarser steps (fewer Euler steps: the sensitivities stay exact derivatives)
COARSE_S = ((0.3, 0.02), (0.3, 0.025))


def tracker(T: float, h: float = 0.01, sensitivity: Sensitivity = Sensitivity.FULL):
    return TrackerParams(horizon=T, predictor_step=min(h, T), sensitivity=sensitivity)


def rel_err(a: np.ndarray, b: np.ndarray) -> float:
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


@pytest.mark.parametrize(("T", "h"), [(T, 0.01) for T in HORIZONS_S] + list(COARSE_S))
@pytest.mark.parametrize("state", STATES)
def test_full_dg_du_is_the_derivative_of_g(state: str, T: float, h: float) -> None:
    x, u = STATES[state]
    tp = tracker(T, h)
    J = predictor.predict(x, u, P, tp).dg_du
    J_fd = central_jacobian(lambda v: predictor.predict(x, v, P, tp).g, u, FD_REL_STEP)
    assert rel_err(J, J_fd) < SENS_REL_TOL


@pytest.mark.parametrize(("T", "h"), [(T, 0.01) for T in HORIZONS_S] + list(COARSE_S))
@pytest.mark.parametrize("state", MOVING)
def test_dg_dx_is_the_derivative_of_g(state: str, T: float, h: float) -> None:
    x, u = STATES[state]
    tp = tracker(T, h)
    D = predictor.predict(x, u, P, tp, with_dg_dx=True).dg_dx
    D_fd = central_jacobian(lambda z: predictor.predict(z, u, P, tp).g, x, FD_REL_STEP)
    assert D.shape == (2, 6)
    assert rel_err(D, D_fd) < SENS_REL_TOL


@pytest.mark.parametrize("sensitivity", list(Sensitivity), ids=lambda s: s.name.lower())
@pytest.mark.parametrize("state", STATES)
def test_drift_term_is_dg_dx_times_f(state: str, sensitivity: Sensitivity) -> None:
    x, u = STATES[state]
    pred = predictor.predict(x, u, P, tracker(0.5, sensitivity=sensitivity), with_dg_dx=True)
    assert np.max(np.abs(pred.dg_dx @ bicycle.dynamics(x, u, P) - pred.dg_dx_f)) < PRODUCT_TOL_MPS


def test_flow_identity_holds_to_first_order_in_the_step() -> None:
    # For the exact flow, (dg/dx) f(x, u) = C f(xi(T), u); Euler breaks it by O(h).
    x, u = STATES["dynamic"]
    T = 0.5
    defects = []
    for h in FLOW_STEPS_S:
        pred = predictor.predict(x, u, P, tracker(T, h))
        defects.append(np.linalg.norm(pred.dg_dx_f - bicycle.dynamics(pred.xi_end, u, P)[:2]))
    orders = [math.log2(defects[i] / defects[i + 1]) for i in range(len(defects) - 1)]
    for p in orders:
        assert abs(p - 1.0) < FLOW_ORDER_TOL, (defects, orders)
    assert defects[-1] < FLOW_TOL_MPS


def test_frozen_sensitivity_approaches_full_for_small_horizons() -> None:
    x, u = STATES["dynamic"]
    gaps = []
    for T in FROZEN_HORIZONS_S:
        full = predictor.predict(x, u, P, tracker(T)).dg_du
        frozen = predictor.predict(x, u, P, tracker(T, sensitivity=Sensitivity.FROZEN)).dg_du
        gaps.append(rel_err(frozen, full))
    orders = [math.log2(gaps[i] / gaps[i + 1]) for i in range(len(gaps) - 1)]
    for p in orders:
        assert abs(p - 1.0) < FROZEN_ORDER_TOL, (gaps, orders)
    assert gaps[-1] < FROZEN_REL_TOL


def test_frozen_and_full_share_the_prediction() -> None:
    x, u = STATES["dynamic"]
    full = predictor.predict(x, u, P, tracker(0.5))
    frozen = predictor.predict(x, u, P, tracker(0.5, sensitivity=Sensitivity.FROZEN))
    np.testing.assert_array_equal(full.g, frozen.g)
    np.testing.assert_array_equal(full.xi_end, frozen.xi_end)


def test_prediction_is_the_clipped_euler_map() -> None:
    x, u = np.array([0.0, 0.0, 0.3, 1.2, 0.0, 0.0]), np.array([-5.0, 0.1])
    tp = tracker(0.5)
    xi = x.copy()
    for _ in range(tp.n_predictor_steps):
        xi = xi + tp.horizon / tp.n_predictor_steps * bicycle.dynamics(xi, u, P)
        xi[IVX] = max(xi[IVX], 0.0)
    pred = predictor.predict(x, u, P, tp)
    np.testing.assert_array_equal(pred.xi_end, xi)
    assert pred.xi_end[IVX] == 0.0  # the predicted vehicle stopped and did not reverse


def test_standstill_braking_uses_the_unclamped_acceleration_sensitivity() -> None:
    # At rest with a braking input the prediction does not move (dead zone), and the
    # documented sensitivity is the unclamped one, h^2 n (n - 1) / 2 along the heading.
    psi = 0.9
    x, u = np.array([4.0, -1.0, psi, 0.0, 0.0, 0.0]), np.array([-2.0, 0.0])
    tp = tracker(0.08)
    n, h = tp.n_predictor_steps, tp.horizon / tp.n_predictor_steps
    pred = predictor.predict(x, u, P, tp)
    np.testing.assert_allclose(pred.g, x[:2], rtol=0, atol=STANDSTILL_TOL_M)
    expected = 0.5 * h * h * n * (n - 1) * np.array([math.cos(psi), math.sin(psi)])
    np.testing.assert_allclose(pred.dg_du[:, 0], expected, rtol=0, atol=STANDSTILL_TOL_M)
    # the steering column vanishes at rest: the Jacobian is singular
    np.testing.assert_allclose(pred.dg_du[:, 1], 0.0, rtol=0, atol=STANDSTILL_TOL_M)
    # and the true derivative towards harder braking is zero
    harder = predictor.predict(x, u - np.array([1.0e-3, 0.0]), P, tp).g
    np.testing.assert_allclose(harder, pred.g, rtol=0, atol=STANDSTILL_TOL_M)
