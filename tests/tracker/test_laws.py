"""NR flow laws: memoryless map, linear plant, compensated, standstill, static and flat laws."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import replace

import numpy as np
import pytest
from scipy.linalg import expm
from tracker_testlib import bench_cases

from tracker import closed_loop, kinematic, laws, predictor
from tracker.bicycle import IVX
from tracker.damped_inverse import damped_solve
from tracker.fleet_kernel import FleetKernel
from tracker.kinematic import KinematicParams
from tracker.params import (
    HOLD_ACCEL_MPS2,
    STEER_HOLD_TAU_S,
    BicycleParams,
    InputLimits,
    Law,
    TrackerParams,
)
from tracker.reference import Reference

P = BicycleParams()
LIM = InputLimits()
LIMIT_EPS = 1.0e-9  # roundoff allowed on a bound [m/s^2, rad, m/s^3, rad/s]

# ---- (a) memoryless plant y = g(u) -------------------------------------------------

MEMORYLESS_ALPHA = 10.0  # 1/s
MEMORYLESS_DT_S = 2.0e-4  # Euler step of the input ODE (alpha dt = 0.002)
REGULATION_TOL = 1.0e-6  # |r - g(u)| after 20 time constants [output units]
EXP_DECAY_REL_TOL = 0.02  # |e(t)| against |e(0)| exp(-alpha t), relative
TRANSIENT_S = 1.0  # 10 time constants
RAMP_TOL = 2.0e-4  # slack on the bound sup|rdot| / alpha [output units]
# The memoryless "predictor" needs no horizon; T = 1 s and unit input scales make the
# damped inverse's normalisation the identity up to a factor 2 (no damping here).
MEMORYLESS_TP = TrackerParams(
    law=Law.BASIC,
    alpha=MEMORYLESS_ALPHA,
    horizon=1.0,
    predictor_step=1.0,
    a_scale=1.0,
    delta_scale=1.0,
)


def g_map(u: np.ndarray) -> np.ndarray:
    return np.array([u[0] + 0.3 * math.sin(u[1]), u[1] + 0.1 * u[0] ** 2])


def g_jac(u: np.ndarray) -> np.ndarray:
    return np.array([[1.0, 0.3 * math.cos(u[1])], [0.2 * u[0], 1.0]])


def run_memoryless(r, rdot, t_end: float, u0=(0.0, 0.0)) -> tuple[np.ndarray, np.ndarray]:
    """Euler-integrate udot = flow_rate(...) and return times and e = r - g(u)."""
    tp, dt = MEMORYLESS_TP, MEMORYLESS_DT_S
    n = round(t_end / dt)
    u = np.array(u0, dtype=float)
    ts = dt * np.arange(n + 1)
    errors = np.empty((n + 1, 2))
    zero = np.zeros(2)
    for k, t in enumerate(ts):
        rt = r(t)
        errors[k] = rt - g_map(u)
        if k == n:
            break
        _, sigma = damped_solve(g_jac(u), zero, tp)
        assert sigma > tp.damping_sigma  # the undamped Newton flow is under test
        u = u + dt * laws.flow_rate(g_map(u), g_jac(u), zero, rt, rdot(t), tp)
    return ts, errors


def test_memoryless_basic_flow_regulates_a_constant_reference() -> None:
    r0 = np.array([1.2, -0.7])
    ts, e = run_memoryless(lambda t: r0, lambda t: np.zeros(2), 2.0)
    norm = np.linalg.norm(e, axis=1)
    assert norm[-1] < REGULATION_TOL
    # and it does so as the Newton flow says: e' = -alpha e
    early = ts <= TRANSIENT_S / 2
    predicted = norm[0] * np.exp(-MEMORYLESS_ALPHA * ts[early])
    np.testing.assert_allclose(norm[early], predicted, rtol=EXP_DECAY_REL_TOL)


def test_memoryless_basic_flow_lags_a_ramp_by_at_most_rdot_over_alpha() -> None:
    r0, c = np.array([0.5, -0.3]), np.array([0.8, -0.5])
    ts, e = run_memoryless(lambda t: r0 + c * t, lambda t: c, 4.0)
    after = ts >= TRANSIENT_S
    bound = np.linalg.norm(c) / MEMORYLESS_ALPHA
    assert np.max(np.linalg.norm(e[after], axis=1)) <= bound + RAMP_TOL
    # the bound is attained: the steady lag of the basic flow is rdot / alpha
    np.testing.assert_allclose(e[-1], c / MEMORYLESS_ALPHA, rtol=0, atol=RAMP_TOL)


def test_memoryless_basic_flow_bound_holds_on_a_curved_reference() -> None:
    def r(t):
        return np.array([1.0 + math.sin(2.0 * t), 0.5 * math.cos(3.0 * t)])

    def rdot(t):
        return np.array([2.0 * math.cos(2.0 * t), -1.5 * math.sin(3.0 * t)])

    ts, e = run_memoryless(r, rdot, 5.0)
    sup_rdot = max(np.linalg.norm(rdot(t)) for t in ts)
    after = ts >= TRANSIENT_S
    assert np.max(np.linalg.norm(e[after], axis=1)) <= sup_rdot / MEMORYLESS_ALPHA + RAMP_TOL


# ---- (b) linear plant: 2-D double integrator p'' = u ------------------------------
#
# Exact held-input predictor: g = p + T pdot + (T^2/2) u, J = (T^2/2) I. With a
# constant reference r and e = r - p, each axis of the basic flow reads
#     u' = alpha (2/T^2) (e - T e' + (T^2/2) e''),   e''' = -u'
# i.e. e''' + alpha e'' + (2 alpha / T) e' + (2 alpha / T^2) e = 0, whose Routh-Hurwitz
# condition alpha (2 alpha / T) > 2 alpha / T^2 is alpha T > 1.

LINEAR_DT_S = 2.0e-3  # RK4 step of the closed loop
MODE_DECAY = 5.0  # wait exp(-5) of the non-dominant mode before measuring the envelope
LINEAR_TRAJ_TOL_M = 1.0e-8  # simulated vs closed-form (expm) position error
RATE_REL_TOL = 0.01  # observed envelope rate vs predicted spectral abscissa
POLY_TOL = 1.0e-9  # characteristic polynomial coefficients (relative)
ROOT_TOL = 1.0e-9  # 1/s, telling the dominant pair from the other root


def closed_loop_matrix(alpha: float, T: float) -> np.ndarray:
    """Per-axis closed loop in (e, e', e'') coordinates."""
    return np.array(
        [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [-2.0 * alpha / T**2, -2.0 * alpha / T, -alpha]]
    )


def simulate_double_integrator(alpha: float, T: float, t_end: float):
    tp = TrackerParams(
        law=Law.BASIC, alpha=alpha, horizon=T, predictor_step=T, a_scale=1.0, delta_scale=1.0
    )
    r = np.array([2.0, -1.0])
    J = 0.5 * T * T * np.eye(2)

    def rhs(z):
        p, v, u = z[0:2], z[2:4], z[4:6]
        g = p + T * v + 0.5 * T * T * u
        _, sigma = damped_solve(J, np.zeros(2), tp)
        assert sigma > tp.damping_sigma
        return np.concatenate([v, u, laws.flow_rate(g, J, v + T * u, r, np.zeros(2), tp)])

    z = np.zeros(6)
    z[2:4] = [0.5, 0.3]  # initial velocity
    z[4:6] = [0.2, -0.4]  # initial input
    n = round(t_end / LINEAR_DT_S)
    Z = np.empty((n + 1, 6))
    Z[0] = z
    h = LINEAR_DT_S
    for k in range(n):
        k1 = rhs(z)
        k2 = rhs(z + 0.5 * h * k1)
        k3 = rhs(z + 0.5 * h * k2)
        k4 = rhs(z + h * k3)
        z = z + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        Z[k + 1] = z
    t = h * np.arange(n + 1)
    e = r - Z[:, 0:2]
    # closed form: (e, e', e'') = expm(A t) (e0, e0', e0''), e' = -v, e'' = -u
    E0 = np.stack([r - Z[0, 0:2], -Z[0, 2:4], -Z[0, 4:6]])
    return t, e, E0


def envelope_rate(t: np.ndarray, e: np.ndarray, period: float, t_from: float) -> float:
    """Growth rate of max |e| over one oscillation period, sampled a period apart.

    Once the non-dominant modes have died out, ``max |e|`` over ``[s, s + P]`` is
    ``exp(sigma s)`` times a P-periodic function of ``s``, so sampling it at
    ``s_j = t_from + j P`` removes the ripple and the slope is sigma.
    """
    norm = np.linalg.norm(e, axis=1)
    dt = t[1] - t[0]
    w = round(period / dt)
    starts = np.arange(np.searchsorted(t, t_from), len(t) - w, w)
    assert len(starts) >= 3, "simulate longer: fewer than three envelope samples"
    peaks = np.array([norm[s : s + w].max() for s in starts])
    return float(np.polyfit(t[starts], np.log(peaks), 1)[0])


def test_characteristic_polynomial_of_the_linear_loop() -> None:
    for alpha, T in ((10.0, 0.5), (1.0, 0.5), (100.0, 0.08)):
        coeffs = np.poly(closed_loop_matrix(alpha, T))
        expected = [1.0, alpha, 2.0 * alpha / T, 2.0 * alpha / T**2]
        np.testing.assert_allclose(coeffs, expected, rtol=POLY_TOL)


@pytest.mark.parametrize(
    ("alpha", "T", "t_end"),
    [(10.0, 0.5, 9.0), (4.0, 0.5, 10.0), (1.0, 0.5, 13.0)],
    ids=["fast", "slow", "unstable-alphaT<1"],
)
def test_linear_plant_converges_as_predicted(alpha: float, T: float, t_end: float) -> None:
    A = closed_loop_matrix(alpha, T)
    roots = np.roots([1.0, alpha, 2.0 * alpha / T, 2.0 * alpha / T**2])
    sigma = float(np.max(roots.real))
    assert (sigma < 0.0) == (alpha * T > 1.0)  # Routh-Hurwitz
    t, e, E0 = simulate_double_integrator(alpha, T, t_end)

    # the simulated loop is the predicted linear system ...
    for k in range(0, len(t), 250):
        predicted = (expm(A * t[k]) @ E0)[0]
        np.testing.assert_allclose(
            e[k], predicted, rtol=0, atol=LINEAR_TRAJ_TOL_M * max(1.0, np.abs(predicted).max())
        )
    # ... and its error envelope decays (or grows) at the predicted rate
    dominant = roots[np.argmax(roots.real)]
    assert abs(dominant.imag) > 0.0  # an oscillating pair dominates in all three cases
    period = 2.0 * math.pi / abs(dominant.imag)
    others = roots[np.abs(roots.real - sigma) > ROOT_TOL]  # all but the dominant pair
    gap = sigma - np.max(others.real)
    assert gap > 0.0
    rate = envelope_rate(t, e, period, t_from=MODE_DECAY / gap)
    assert rate == pytest.approx(sigma, rel=RATE_REL_TOL)


# ---- (c) compensated law on the bicycle: e_p' = -alpha e_p -------------------------

COMP_ALPHA = 5.0  # 1/s
COMP_DT_S = 1.0e-3  # alpha dt = 0.005 << 1
COMP_HORIZON_S = 0.3  # long enough for the steering authority to keep rates unsaturated
COMP_DURATION_S = 0.6  # three time constants
EP_REL_TOL = 0.02  # |e_p - e_p(0) exp(-alpha t)| / (|e_p(0)| exp(-alpha t))
UNSATURATED_TOL = 1.0e-12  # applied vs nominal rate [m/s^3, rad/s]


def circle(v: float, radius: float, t_end: float) -> Reference:
    return Reference.from_function(
        lambda t: (radius * np.sin(v * t / radius), radius * (1.0 - np.cos(v * t / radius))),
        t_end,
        0.01,
    )


def run_predicted_residual(law: Law) -> tuple[np.ndarray, np.ndarray, bool]:
    tp = TrackerParams(law=law, alpha=COMP_ALPHA, horizon=COMP_HORIZON_S, predictor_step=0.01)
    v, radius = 10.0, 40.0
    ref = circle(v, radius, 5.0)
    kernel = FleetKernel(P, P, tp, LIM)
    x0 = closed_loop.initial_state(ref, 0.0, start_at_rest=False)
    u = closed_loop.initial_input(x0, ref, 0.0, P, tp, LIM)[None]
    x = x0[None].copy()
    x[0, :2] += [-0.1, 0.1]  # initial offset from the reference [m]
    ts = COMP_DT_S * np.arange(round(COMP_DURATION_S / COMP_DT_S) + 1)
    ep = np.empty((len(ts), 2))
    unsaturated = True
    for k, t in enumerate(ts):
        tT = np.array([t + tp.horizon])
        rT, rdT = ref.position(tT), ref.velocity(tT)
        nominal = kernel.rates(x, u, rT, rdT, COMP_DT_S)
        ep[k] = rT[0] - nominal.g[0]
        assert nominal.sigma_min[0] > tp.damping_sigma  # no damping at cruise speed
        res = kernel.step(x, u, rT, rdT, COMP_DT_S)
        unsaturated &= bool(np.max(np.abs(res.udot - nominal.udot)) < UNSATURATED_TOL)
        x, u = res.X, res.U
    return ts, ep, unsaturated


def test_compensated_law_gives_exponential_predicted_residual() -> None:
    ts, ep, unsaturated = run_predicted_residual(Law.COMPENSATED)
    assert unsaturated
    predicted = np.outer(np.exp(-COMP_ALPHA * ts), ep[0])
    rel = np.linalg.norm(ep - predicted, axis=1) / np.linalg.norm(predicted, axis=1)
    assert np.max(rel) < EP_REL_TOL


def test_basic_law_does_not_give_the_compensated_residual() -> None:
    # Guard that the previous test can fail: without feed-forward the residual of the
    # same run is dominated by the drift term and does not follow exp(-alpha t).
    ts, ep, _ = run_predicted_residual(Law.BASIC)
    predicted = np.outer(np.exp(-COMP_ALPHA * ts), ep[0])
    rel = np.linalg.norm(ep - predicted, axis=1) / np.linalg.norm(predicted, axis=1)
    assert np.max(rel) > 10 * EP_REL_TOL


# ---- (d) standstill -----------------------------------------------------------------

START_TRACK_TOL_M = 0.02  # position error peak, departing from rest
STOP_TOL_M = 0.05  # distance of the rest position from the stop point
STOP_SPEED_TOL_MPS = 1.0e-3  # speed at the end of a stop
REST_STEER_RATE_TOL = 1.0e-9  # rad/s, steering rate while held at rest
STOP_GO_TRACK_TOL_M = 0.05  # position error peak over a stop-and-go cycle
REST_DELTA_TOL_RAD = 1.0e-3  # steering angle after 15 s at rest
HOLD_ACCEL_TOL_MPS2 = 0.05  # acceleration input after 2 s at rest, against the hold value
CONTROL_DT_S = 0.01
CRUISE_REACHED_MPS = 7.0  # the references below cruise at 8 m/s after departing


def assert_inputs_within_limits(res: closed_loop.TrackResult, lim: InputLimits) -> None:
    assert np.all(np.isfinite(res.X)) and np.all(np.isfinite(res.U))
    a, delta = res.U[:, 0], res.U[:, 1]
    assert np.all(a >= lim.a_min - LIMIT_EPS) and np.all(a <= lim.a_max + LIMIT_EPS)
    assert np.all(np.abs(delta) <= lim.delta_max + LIMIT_EPS)
    rates = np.diff(res.U, axis=0) / np.diff(res.t)[:, None]
    assert np.all(np.abs(rates[:, 0]) <= lim.jerk_max * (1 + LIMIT_EPS))
    assert np.all(np.abs(rates[:, 1]) <= lim.delta_rate_max * (1 + LIMIT_EPS))


def test_standstill_start_on_a_departing_reference() -> None:
    ref = bench_cases().intersection_turn()
    res = closed_loop.run(ref, P, P, TrackerParams(), LIM, start_at_rest=True)
    assert res.X[0, IVX] == 0.0
    assert np.all(res.X[:, IVX] >= 0.0)  # never reverses
    assert res.X[-1, IVX] > CRUISE_REACHED_MPS  # it did start
    assert np.max(res.position) < START_TRACK_TOL_M
    assert_inputs_within_limits(res, LIM)


def speed_profile(t: np.ndarray, phases: list[tuple[float, float, float]]) -> np.ndarray:
    """Piecewise cosine speed profile; phases = (duration [s], v_start, v_end) [m/s]."""
    v = np.full_like(t, phases[-1][2])
    t0 = 0.0
    for duration, va, vb in phases:
        m = (t >= t0) & (t < t0 + duration)
        v[m] = va + (vb - va) * 0.5 * (1.0 - np.cos(math.pi * (t[m] - t0) / duration))
        t0 += duration
    return v


def arc_reference(phases, radius: float, t_end: float) -> tuple[Reference, Callable]:
    """Reference along a circle of ``radius`` with the given speed profile."""
    tg = np.linspace(0.0, t_end + 1.0, 200001)
    vg = speed_profile(tg, phases)
    sg = np.concatenate([[0.0], np.cumsum(0.5 * (vg[1:] + vg[:-1]) * np.diff(tg))])

    def at(t):
        s = np.interp(t, tg, sg)
        return radius * np.sin(s / radius), radius * (1.0 - np.cos(s / radius))

    return Reference.from_function(at, t_end, 0.02), at


def test_standstill_stop_at_a_point() -> None:
    decel_s = 4.0
    ref, at = arc_reference([(decel_s, 8.0, 0.0), (20.0, 0.0, 0.0)], 30.0, 10.0)
    stop = np.array(at(decel_s + 1.0))
    res = closed_loop.run(ref, P, P, TrackerParams(), LIM)
    assert_inputs_within_limits(res, LIM)
    assert np.all(res.X[:, IVX] >= 0.0)
    assert np.linalg.norm(res.X[-1, :2] - stop) < STOP_TOL_M
    assert res.X[-1, IVX] < STOP_SPEED_TOL_MPS
    at_rest = res.t >= decel_s + 1.0
    assert np.all(res.X[at_rest, IVX] < STOP_SPEED_TOL_MPS)
    # at rest the wheel is not held against the limit: it relaxes to straight ahead
    # (tracker.laws.standstill_rate), never faster than delta / STEER_HOLD_TAU_S
    delta = res.U[at_rest, 1]
    steer_rate = np.abs(np.diff(delta)) / CONTROL_DT_S
    assert np.all(steer_rate <= np.abs(delta[:-1]) / STEER_HOLD_TAU_S * (1 + LIMIT_EPS))
    assert abs(delta[-1]) < REST_DELTA_TOL_RAD


def test_standstill_stop_and_go() -> None:
    phases = [(4.0, 8.0, 0.0), (3.0, 0.0, 0.0), (4.0, 0.0, 8.0), (20.0, 8.0, 8.0)]
    ref, _ = arc_reference(phases, 30.0, 16.0)
    res = closed_loop.run(ref, P, P, TrackerParams(), LIM)
    assert_inputs_within_limits(res, LIM)
    assert np.all(res.X[:, IVX] >= 0.0)
    waiting = (res.t > 4.5) & (res.t < 7.0)
    assert np.all(res.X[waiting, IVX] == 0.0)
    assert res.X[-1, IVX] > CRUISE_REACHED_MPS  # it started again
    assert np.max(res.position) < STOP_GO_TRACK_TOL_M


def test_at_rest_with_a_reference_behind_it_stays_put() -> None:
    psi = 0.3
    kernel = FleetKernel(P, P, TrackerParams(), LIM)
    x, u = np.array([[0.0, 0.0, psi, 0.0, 0.0, 0.0]]), np.zeros((1, 2))
    behind = -2.0 * np.array([[math.cos(psi), math.sin(psi)]])
    for _ in range(200):
        res = kernel.step(x, u, behind, np.zeros((1, 2)), CONTROL_DT_S)
        x, u = res.X, res.U
        assert x[0, IVX] == 0.0
    np.testing.assert_array_equal(x[0, :3], [0.0, 0.0, psi])
    # brakes, does not reverse, and does not wind the brake to a_min
    assert u[0, 0] == pytest.approx(HOLD_ACCEL_MPS2, abs=HOLD_ACCEL_TOL_MPS2)


@pytest.mark.parametrize("law", [Law.BASIC, Law.COMPENSATED], ids=["basic", "compensated"])
def test_damped_inverse_keeps_the_rate_finite_at_rest(law: Law) -> None:
    tp = TrackerParams(law=law)
    x, u = np.array([0.0, 0.0, 0.3, 0.0, 0.0, 0.0]), np.zeros(2)
    target = np.array([0.0, 1.0])  # a metre to the side
    pred = predictor.predict(x, u, P, tp)
    assert np.linalg.matrix_rank(pred.dg_du) < 2  # the plain inverse does not exist
    udot, _ = laws.nominal_rate(x, u, target, np.zeros(2), P, tp, LIM, CONTROL_DT_S)
    assert np.all(np.isfinite(udot))
    assert abs(udot[1]) < REST_STEER_RATE_TOL  # no steering at rest
    assert udot[0] > 0.0  # but it does ask to move (the target is partly ahead)


DAMPED_TOL = 1.0e-12  # relative agreement of damped_solve with its closed form
# sigma_min comes from the eigenvalues of J^T J (cancellation ~ eps_mach / sigma): fine
# for comparing with damping_sigma = 0.05, not to relative precision at 1e-6
SIGMA_ABS_TOL = 1.0e-9
EDGE_PROBE = 1.0e-9  # relative offset either side of damping_sigma
EDGE_CONTINUITY_TOL = 1.0e-6  # relative jump of the steering gain across damping_sigma


def test_damped_inverse_is_the_plain_inverse_when_well_conditioned() -> None:
    tp = TrackerParams()
    x, u = np.array([0.0, 0.0, 0.4, 10.0, 0.1, 0.05]), np.array([0.5, 0.05])
    J = predictor.predict(x, u, P, tp).dg_du
    e = np.array([0.3, -0.2])
    step, sigma = damped_solve(J, e, tp)
    assert sigma > tp.damping_sigma
    np.testing.assert_allclose(step, np.linalg.solve(J, e), rtol=DAMPED_TOL)


def test_damped_inverse_steering_gain_goes_to_zero_with_the_steering_column() -> None:
    # J_n = diag(1, eps) in the normalised coordinates of tracker.damped_inverse: the
    # plain inverse's steering gain 1 / eps blows up, the damped one eps / (eps^2 + lambda)
    # goes to zero, and the damping ramps in continuously at eps = damping_sigma.
    tp = TrackerParams()
    norm = 0.5 * tp.horizon**2
    d2 = tp.delta_scale / tp.a_scale
    e = np.array([0.0, 1.0])

    def steer(eps: float) -> float:
        J = norm * np.array([[1.0, 0.0], [0.0, eps / d2]])
        step, sigma = damped_solve(J, e, tp)
        assert sigma == pytest.approx(min(eps, 1.0), abs=SIGMA_ABS_TOL)
        return float(step[1])

    for eps in (0.03, 1.0e-3, 1.0e-6):
        lam = tp.damping_lambda * (1.0 - (eps / tp.damping_sigma) ** 2)
        assert steer(eps) == pytest.approx(d2 * eps / ((eps**2 + lam) * norm), rel=DAMPED_TOL)
    gains = [abs(steer(eps)) for eps in (1.0e-2, 1.0e-4, 1.0e-6, 0.0)]
    assert gains == sorted(gains, reverse=True) and gains[-1] == 0.0
    edge = tp.damping_sigma
    below, above = edge * (1 - EDGE_PROBE), edge * (1 + EDGE_PROBE)
    assert steer(below) == pytest.approx(steer(above), rel=EDGE_CONTINUITY_TOL)


def test_static_law_at_rest_stays_finite_and_in_bounds() -> None:
    # The static law re-linearises at its iterates: once an iterate accelerates, the
    # steering column is no longer zero, so (unlike one damped flow step) it may steer.
    tp = TrackerParams(law=Law.STATIC)
    x, u = np.array([0.0, 0.0, 0.3, 0.0, 0.0, 0.0]), np.zeros(2)
    udot, _ = laws.nominal_rate(x, u, np.array([0.0, 1.0]), np.zeros(2), P, tp, LIM, CONTROL_DT_S)
    u_star = u + CONTROL_DT_S * udot
    assert np.all(np.isfinite(u_star))
    assert LIM.a_min <= u_star[0] <= LIM.a_max
    assert abs(u_star[1]) <= LIM.delta_max


# ---- (e) static law ---------------------------------------------------------------

STATIC_TOL_M = 1.0e-6  # |g(x, u*) - r(t+T)| after the Newton iterations [m]
STATIC_INPUT_TOL = 1.0e-5  # |u* - u_true| [m/s^2, rad]
STATIC_LANE_CHANGE_TOL_M = 0.08  # half the published 0.16 m lateral peak at 15 m/s


@pytest.mark.parametrize("T", [0.08, 0.5])
def test_static_law_solves_g_equal_r_when_reachable(T: float) -> None:
    tp = TrackerParams(law=Law.STATIC, horizon=T, newton_iterations=6)
    x = np.array([3.0, -1.0, 0.4, 10.0, 0.1, 0.05])
    u_true = np.array([1.2, 0.06])
    r_T = predictor.predict(x, u_true, P, tp).g
    u0 = np.array([-0.5, -0.02])
    udot, pred0 = laws.nominal_rate(x, u0, r_T, np.zeros(2), P, tp, LIM, CONTROL_DT_S)
    u_star = u0 + CONTROL_DT_S * udot
    assert np.linalg.norm(pred0.g - r_T) > 100 * STATIC_TOL_M  # it had work to do
    assert np.linalg.norm(predictor.predict(x, u_star, P, tp).g - r_T) < STATIC_TOL_M
    np.testing.assert_allclose(u_star, u_true, rtol=0, atol=STATIC_INPUT_TOL)


def test_static_law_projects_an_unreachable_target_onto_the_bounds() -> None:
    tp = TrackerParams(law=Law.STATIC, newton_iterations=4)
    x = np.array([0.0, 0.0, 0.0, 10.0, 0.0, 0.0])
    far_ahead = np.array([50.0, 0.0])  # needs far more than a_max within T
    udot, _ = laws.nominal_rate(x, np.zeros(2), far_ahead, np.zeros(2), P, tp, LIM, CONTROL_DT_S)
    u_star = CONTROL_DT_S * udot
    assert u_star[0] == pytest.approx(LIM.a_max)
    assert abs(u_star[1]) <= LIM.delta_max


def test_static_law_closed_loop_tracks_a_lane_change() -> None:
    tp = replace(TrackerParams(), law=Law.STATIC)
    res = closed_loop.run(bench_cases().lane_change(15.0), P, P, tp, LIM)
    assert_inputs_within_limits(res, LIM)
    assert res.metrics()["lateral_error_peak_m"] < STATIC_LANE_CHANGE_TOL_M


# ---- (f) flat law of the kinematic bicycle ---------------------------------------

FLAT_ACCEL_TOL = 1.0e-9  # m/s^2, reconstructed flat input vs w


def test_flat_static_law_realises_the_flat_input() -> None:
    # u = gamma(z, w) must reproduce pddot = w, w = (2/T^2)(r(t+T) - p - T pdot), so that
    # the held-input prediction p + T pdot + (T^2/2) w lands on r(t+T).
    kp = KinematicParams()
    T = 0.5
    x = np.array([1.0, 2.0, 0.6, 5.0])
    c, s = math.cos(x[2]), math.sin(x[2])
    pdot = x[3] * np.array([c, s])
    r_T = x[:2] + T * pdot + np.array([0.05, 0.1])  # a small, reachable correction
    w = 2.0 / T**2 * (r_T - x[:2] - T * pdot)
    a, delta = kinematic.flat_static_law(x, r_T, T, kp, LIM)
    assert LIM.a_min < a < LIM.a_max and abs(delta) < LIM.delta_max  # unsaturated
    psidot = x[3] * math.tan(delta) / kp.wheelbase
    pddot = a * np.array([c, s]) + x[3] * psidot * np.array([-s, c])
    np.testing.assert_allclose(pddot, w, rtol=0, atol=FLAT_ACCEL_TOL)
    np.testing.assert_allclose(
        x[:2] + T * pdot + 0.5 * T * T * pddot, r_T, rtol=0, atol=FLAT_ACCEL_TOL
    )


def test_flat_static_law_below_v_min_drives_along_the_heading() -> None:
    kp = KinematicParams()
    x = np.array([0.0, 0.0, 0.3, 0.0])
    a, delta = kinematic.flat_static_law(x, np.array([0.0, 2.0]), 1.0, kp, LIM)
    assert delta == 0.0
    assert a == pytest.approx(2.0 * 2.0 * math.sin(0.3))
