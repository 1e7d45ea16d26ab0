r"""The Newton-Raphson flow laws (reference implementation, one vehicle).

Notation of docs/tracker.md: prediction ``g(x, u)``, reference ``r``, horizon ``T``,
predicted residual ``e_p = r(t + T) - g(x, u)``, ``J = dg/du`` (damped inverse,
:mod:`tracker.damped_inverse`).

Basic flow (DNRC) [arXiv 1708.04117, 1910.00693]::

    udot = alpha J^{-1} e_p

Compensated flow: feed-forward of the reference rate and of the drift, so that
``e_p' = -alpha e_p`` holds exactly when plant and predictor agree::

    udot = J^{-1} ( alpha e_p + rdot(t + T) - (dg/dx) f(x, u) )

Static limit (SNRC, alpha -> infinity): solve ``g(x, u*) = r(t + T)`` by a few
warm-started projected Newton iterations (u clipped to its bounds after each);
the input then moves towards ``u*`` at the largest rate the limits allow,
``udot = (u* - u) / dt``.

Standstill anti-windup (ours, :func:`standstill_rate`; docs/tracker.md). At rest
``dg/ddelta`` vanishes and a braking ``a`` has no effect (no reversing), so the
integrator above would hold or drive both inputs against their bounds without
effect. The law's rate is therefore blended, with C1 smoothstep weights ``S`` of
the speed, into regulators::

    delta' = w rd_NR + (1 - w) (-delta / tau_s),            w = S(vx / v_blend_low)
    a'     = ra_NR + h max(0, (a_hold - a) / tau_a - ra_NR), h = 1 - S(vx / v_hold)

Steering goes to the straight-ahead angle at rest; the brake may not be driven
below ``a_hold`` at rest and a wound brake relaxes to it; starting (raising ``a``)
is never slowed. Above ``v_blend_low`` and ``v_hold`` the law is untouched.

Input limits (:func:`limit_rate`): the rate is clipped to the jerk and steering
rate bounds, then to the box that keeps ``u + dt udot`` inside the input bounds
(so the integrator never winds up beyond a bound).
"""

from __future__ import annotations

import numpy as np

from tracker.damped_inverse import damped_solve
from tracker.params import (
    HOLD_ACCEL_MPS2,
    HOLD_SPEED_MPS,
    HOLD_TAU_S,
    STEER_HOLD_TAU_S,
    BicycleParams,
    InputLimits,
    Law,
    TrackerParams,
)
from tracker.predictor import Prediction, predict


def clip_input(u: np.ndarray, lim: InputLimits) -> np.ndarray:
    """Clip ``u = (a, delta)`` to the input bounds."""
    return np.array(
        [min(max(u[0], lim.a_min), lim.a_max), min(max(u[1], -lim.delta_max), lim.delta_max)]
    )


def limit_rate(u: np.ndarray, udot: np.ndarray, lim: InputLimits, dt: float) -> np.ndarray:
    """Saturate the input rate: rate bounds first, then the box keeping u in bounds."""
    ra = min(max(udot[0], -lim.jerk_max), lim.jerk_max)
    rd = min(max(udot[1], -lim.delta_rate_max), lim.delta_rate_max)
    ra = min(max(ra, (lim.a_min - u[0]) / dt), (lim.a_max - u[0]) / dt)
    rd = min(max(rd, (-lim.delta_max - u[1]) / dt), (lim.delta_max - u[1]) / dt)
    return np.array([ra, rd])


def smoothstep(s: float) -> float:
    """C1 smoothstep: 0 for ``s <= 0``, 1 for ``s >= 1``, ``s^2 (3 - 2 s)`` in between."""
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 1.0
    return s * s * (3.0 - 2.0 * s)


def standstill_rate(x: np.ndarray, u: np.ndarray, udot: np.ndarray, p: BicycleParams) -> np.ndarray:
    """The law's rate with the standstill anti-windup applied (module docstring).

    Parameters
    ----------
    x, u : ndarray
        Plant state (6,) (``x[3]`` = vx [m/s]) and input ``(a, delta)`` (2,).
    udot : ndarray, shape (2,)
        Rate of the NR law [m/s^3, rad/s].
    p : BicycleParams
        Predictor's parameters (``v_blend_low`` sets the steering blend).

    Returns
    -------
    ndarray, shape (2,)
        ``udot`` unchanged above ``v_blend_low`` (steering) / ``HOLD_SPEED_MPS``
        (acceleration); at rest ``delta' = -delta / STEER_HOLD_TAU_S`` and
        ``a' >= (HOLD_ACCEL_MPS2 - a) / HOLD_TAU_S``.
    """
    v = max(float(x[3]), 0.0)
    w = smoothstep(v / p.v_blend_low)
    rd = w * udot[1] - (1.0 - w) * u[1] / STEER_HOLD_TAU_S
    h = 1.0 - smoothstep(v / HOLD_SPEED_MPS)
    lift = (HOLD_ACCEL_MPS2 - u[0]) / HOLD_TAU_S - udot[0]
    ra = udot[0] + h * lift if (h > 0.0 and lift > 0.0) else udot[0]
    return np.array([ra, rd])


def flow_rate(
    g: np.ndarray,
    J: np.ndarray,
    dg_dx_f: np.ndarray,
    r_T: np.ndarray,
    rdot_T: np.ndarray,
    tp: TrackerParams,
) -> np.ndarray:
    """Rate of the basic or compensated flow from a prediction, for any plant.

    Parameters
    ----------
    g : ndarray, shape (2,)
        Prediction ``g(x, u)``.
    J : ndarray, shape (2, 2)
        ``dg/du``.
    dg_dx_f : ndarray, shape (2,)
        ``(dg/dx) f(x, u)`` (ignored by the basic flow).
    r_T, rdot_T : ndarray, shape (2,)
        Reference and its rate at ``t + T``.
    tp : TrackerParams
        ``law`` (BASIC or COMPENSATED), ``alpha`` and the damping parameters.
    """
    if tp.law is Law.BASIC:
        step, _ = damped_solve(J, r_T - g, tp)
        return tp.alpha * step
    if tp.law is Law.COMPENSATED:
        step, _ = damped_solve(J, tp.alpha * (r_T - g) + rdot_T - dg_dx_f, tp)
        return step
    raise ValueError(f"flow_rate: law {tp.law.name} has no rate form; use nominal_rate")


def nominal_rate(
    x: np.ndarray,
    u: np.ndarray,
    r_T: np.ndarray,
    rdot_T: np.ndarray,
    p: BicycleParams,
    tp: TrackerParams,
    lim: InputLimits,
    dt: float,
) -> tuple[np.ndarray, Prediction]:
    """Unsaturated NR flow rate ``udot`` and the prediction it was computed from.

    Parameters
    ----------
    x, u : ndarray
        Current plant state (6,) and input (2,).
    r_T, rdot_T : ndarray, shape (2,)
        Reference position [m] and velocity [m/s] at ``t + T``.
    p : BicycleParams
        Predictor's model parameters.
    tp : TrackerParams
        Law and tuning.
    lim : InputLimits
        Input bounds (used by the static law's projected Newton iterations).
    dt : float
        Control step [s] (used by the static law only).

    Returns
    -------
    udot : ndarray, shape (2,)
        Rate [m/s^3, rad/s], with :func:`standstill_rate` applied, before
        :func:`limit_rate`.
    prediction : Prediction
        Prediction at the current ``(x, u)``.
    """
    pred = predict(x, u, p, tp)
    if tp.law is not Law.STATIC:
        udot = flow_rate(pred.g, pred.dg_du, pred.dg_dx_f, r_T, rdot_T, tp)
        return standstill_rate(x, u, udot, p), pred
    us = np.array(u, dtype=float)
    it_pred = pred
    for _ in range(tp.newton_iterations):
        step, _ = damped_solve(it_pred.dg_du, r_T - it_pred.g, tp)
        us = clip_input(us + step, lim)
        it_pred = predict(x, us, p, tp)
    return standstill_rate(x, u, (us - u) / dt, p), pred
