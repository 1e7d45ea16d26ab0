"""The compiled fleet kernel equals the single-vehicle reference implementation."""

from __future__ import annotations

import subprocess
import sys
import textwrap

import numpy as np
import pytest
from tracker_testlib import MISMATCHED, REPO, bench_cases, random_input, random_state

from tracker import bicycle, closed_loop, integrators, laws
from tracker.bicycle import IVX
from tracker.damped_inverse import damped_solve
from tracker.errors import ParameterError
from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, Law, Sensitivity, TrackerParams

MATCH_TOL = 1.0e-9  # kernel vs reference: max |a - b| / (1 + |b|), SI units
BATCH_TOL = 1.0e-13  # N-in-one-call vs single calls (same compiled code)
LOOP_STEPS = 200
LIMIT_EPS = 1.0e-9  # roundoff allowed on a bound [m/s^2, rad, m/s^3, rad/s]
DT_S = 0.01
DEPARTED_MPS = 0.5  # speed that shows a from-rest loop got going
SUBPROCESS_TIMEOUT_S = 120

PLANT = BicycleParams()
PRED = MISMATCHED  # plant != predictor everywhere below
LIM = InputLimits()
# every regime: standstill, kinematic, both blend edges, inside the band, dynamic
SPEEDS_MPS = (0.0, 0.3, PRED.v_blend_low, 1.5, PRED.v_blend_high, 2.0, 6.0, 25.0)
LAWS = list(Law)
SENSITIVITIES = list(Sensitivity)


def enum_id(value: object) -> str | None:
    return value.name.lower() if isinstance(value, Law | Sensitivity) else None


def close(a, b) -> float:
    a, b = np.asarray(a, float), np.asarray(b, float)
    return float(np.max(np.abs(a - b) / (1.0 + np.abs(b))))


def fleet(seed: int, n_per_speed: int = 3):
    """States in every regime, inputs, and reference targets at t + T."""
    rng = np.random.default_rng(seed)
    X, U, R, Rd = [], [], [], []
    for vx in SPEEDS_MPS:
        for _ in range(n_per_speed):
            x = random_state(rng, vx)
            X.append(x)
            U.append(random_input(rng))
            heading = np.array([np.cos(x[2]), np.sin(x[2])])
            R.append(x[:2] + (vx + 1.0) * 0.1 * heading + rng.normal(0.0, 0.5, 2))
            Rd.append(vx * heading + rng.normal(0.0, 1.0, 2))
    return np.array(X), np.array(U), np.array(R), np.array(Rd)


@pytest.mark.parametrize(("T", "h"), [(0.08, 0.01), (1.0, 0.01), (0.3, 0.025)])
@pytest.mark.parametrize("sensitivity", SENSITIVITIES, ids=enum_id)
@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_rates_equal_the_reference_law(
    law: Law, sensitivity: Sensitivity, T: float, h: float
) -> None:
    tp = TrackerParams(
        law=law, sensitivity=sensitivity, horizon=T, predictor_step=h, newton_iterations=3
    )
    kernel = FleetKernel(PLANT, PRED, tp, LIM)
    X, U, R, Rd = fleet(seed=int(law) * 10 + int(sensitivity))
    out = kernel.rates(X, U, R, Rd, DT_S)
    for i in range(len(X)):
        udot, pred = laws.nominal_rate(X[i], U[i], R[i], Rd[i], PRED, tp, LIM, DT_S)
        _, sigma = damped_solve(pred.dg_du, np.zeros(2), tp)
        assert close(out.udot[i], udot) < MATCH_TOL, (i, X[i], U[i])
        assert close(out.g[i], pred.g) < MATCH_TOL, (i, X[i], U[i])
        assert close(out.J[i], pred.dg_du) < MATCH_TOL, (i, X[i], U[i])
        assert close(out.sigma_min[i], sigma) < MATCH_TOL, (i, X[i], U[i])


def test_advance_equals_rk4_of_the_plant() -> None:
    kernel = FleetKernel(PLANT, PRED, TrackerParams(), LIM)
    X, U, _, _ = fleet(seed=3)
    rng = np.random.default_rng(4)
    Udot = rng.normal(0.0, 5.0, U.shape)
    # rolling slowly under hard braking: RK4 would end the step below vx = 0 (the clip)
    X[:3, IVX] = [0.005, 0.01, 0.02]
    U[:3, 0] = LIM.a_min
    Udot[:3, 0] = -LIM.jerk_max
    X1, U1 = kernel.advance(X, U, Udot, DT_S)
    np.testing.assert_array_equal(X1[:3, IVX], 0.0)
    for i in range(len(X)):
        expected = integrators.rk4(
            bicycle.dynamics, X[i], U[i], PLANT, DT_S, udot=Udot[i], clip_speed=IVX
        )
        assert close(X1[i], expected) < MATCH_TOL, (i, X[i])
        assert close(U1[i], U[i] + DT_S * Udot[i]) < MATCH_TOL
    assert np.all(X1[:, IVX] >= 0.0)


def test_limit_equals_the_reference_saturation() -> None:
    kernel = FleetKernel(PLANT, PRED, TrackerParams(), LIM)
    rng = np.random.default_rng(5)
    n = 400
    U = np.column_stack([rng.uniform(-7.0, 4.0, n), rng.uniform(-0.6, 0.6, n)])
    Udot = np.column_stack([rng.normal(0.0, 100.0, n), rng.normal(0.0, 5.0, n)])
    out = kernel.limit(U, Udot, DT_S)
    for i in range(n):
        assert close(out[i], laws.limit_rate(U[i], Udot[i], LIM, DT_S)) < MATCH_TOL


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_n_vehicles_in_one_call_equal_n_single_calls(law: Law) -> None:
    tp = TrackerParams(law=law)
    kernel = FleetKernel(PLANT, PRED, tp, LIM)
    X, U, R, Rd = fleet(seed=6)
    many = kernel.rates(X, U, R, Rd, DT_S)
    stepped = kernel.step(X, U, R, Rd, DT_S)
    for i in range(len(X)):
        sl = slice(i, i + 1)
        one = kernel.rates(X[sl], U[sl], R[sl], Rd[sl], DT_S)
        assert close(many.udot[i], one.udot[0]) < BATCH_TOL
        assert close(many.g[i], one.g[0]) < BATCH_TOL
        assert close(many.J[i], one.J[0]) < BATCH_TOL
        s1 = kernel.step(X[sl], U[sl], R[sl], Rd[sl], DT_S)
        assert close(stepped.X[i], s1.X[0]) < BATCH_TOL
        assert close(stepped.U[i], s1.U[0]) < BATCH_TOL


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_step_is_rates_then_limit_then_advance(law: Law) -> None:
    kernel = FleetKernel(PLANT, PRED, TrackerParams(law=law), LIM)
    X, U, R, Rd = fleet(seed=7)
    fused = kernel.step(X, U, R, Rd, DT_S)
    rates = kernel.rates(X, U, R, Rd, DT_S)
    udot = kernel.limit(U, rates.udot, DT_S)
    X1, U1 = kernel.advance(X, U, udot, DT_S)
    assert close(fused.udot, udot) < BATCH_TOL
    assert close(fused.X, X1) < BATCH_TOL
    assert close(fused.U, U1) < BATCH_TOL
    assert close(fused.g, rates.g) < BATCH_TOL


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_parallel_equals_serial(law: Law) -> None:
    tp = TrackerParams(law=law)
    serial = FleetKernel(PLANT, PRED, tp, LIM, parallel=False)
    parallel = FleetKernel(PLANT, PRED, tp, LIM, parallel=True)
    X, U, R, Rd = fleet(seed=8, n_per_speed=25)
    a = serial.step(X, U, R, Rd, DT_S)
    b = parallel.step(X, U, R, Rd, DT_S)
    for name in ("X", "U", "udot", "g", "J", "sigma_min"):
        assert close(getattr(b, name), getattr(a, name)) < BATCH_TOL, name


LOOPS = {
    # name: (reference builder, tracker, start at rest)
    "compensated-curve-mismatch": (
        lambda: bench_cases().closed_curve(25 / 3.6),
        TrackerParams(),
        False,
    ),
    "basic-frozen-from-rest": (
        lambda: bench_cases().intersection_turn(),
        TrackerParams(law=Law.BASIC, sensitivity=Sensitivity.FROZEN, alpha=30.0),
        True,
    ),
    "static-lane-change": (
        lambda: bench_cases().lane_change(15.0),
        TrackerParams(law=Law.STATIC, horizon=0.2),
        False,
    ),
}


@pytest.mark.parametrize("case", LOOPS)
def test_closed_loop_of_the_kernel_equals_the_reference_loop(case: str) -> None:
    make_ref, tp, at_rest = LOOPS[case]
    ref = make_ref()
    t = ref.t_start + DT_S * np.arange(LOOP_STEPS)
    if case == "static-lane-change":
        t = t + 2.0  # start just before the lateral shift
    RT, RdT = ref.position(t + tp.horizon), ref.velocity(t + tp.horizon)
    x = closed_loop.initial_state(ref, t[0], at_rest)
    x[:2] += [0.05, -0.08]  # start off the reference so that the loop has work to do
    u = np.zeros(2) if at_rest else np.array([0.2, 0.01])

    kernel = FleetKernel(PLANT, PRED, tp, LIM)
    xk, uk = x[None].copy(), u[None].copy()
    xr, ur = x.copy(), u.copy()
    for k in range(LOOP_STEPS):
        res = kernel.step(xk, uk, RT[k : k + 1], RdT[k : k + 1], DT_S)
        xk, uk = res.X, res.U
        udot, _ = laws.nominal_rate(xr, ur, RT[k], RdT[k], PRED, tp, LIM, DT_S)
        udot = laws.limit_rate(ur, udot, LIM, DT_S)
        xr = integrators.rk4(bicycle.dynamics, xr, ur, PLANT, DT_S, udot=udot, clip_speed=IVX)
        ur = ur + DT_S * udot
        assert close(xk[0], xr) < MATCH_TOL, (case, k)
        assert close(uk[0], ur) < MATCH_TOL, (case, k)
    if at_rest:
        assert xr[IVX] > DEPARTED_MPS  # the loop really left standstill


def test_input_limits_hold_in_closed_loop_under_an_aggressive_reference() -> None:
    # A tight circle far faster than the tyres allow, started off the reference: the
    # nominal rates want much more than the limits and every bound gets hit.
    lim = InputLimits()
    tp = TrackerParams()
    kernel = FleetKernel(PLANT, PLANT, tp, lim)
    v, radius = 14.0, 8.0
    n = 600
    t = DT_S * np.arange(n) + tp.horizon
    R = np.column_stack([radius * np.sin(v * t / radius), radius * (1 - np.cos(v * t / radius))])
    R[n // 2 :] = R[n // 2]  # and then it stops dead
    Rd = np.column_stack([v * np.cos(v * t / radius), v * np.sin(v * t / radius)])
    Rd[n // 2 :] = 0.0
    x, u = np.array([[-3.0, -2.0, 0.0, 8.0, 0.0, 0.0]]), np.zeros((1, 2))
    U = [u[0]]
    nominal_peak = np.zeros(2)
    for k in range(n):
        res = kernel.step(x, u, R[k : k + 1], Rd[k : k + 1], DT_S)
        nominal_peak = np.maximum(
            nominal_peak, np.abs(kernel.rates(x, u, R[k : k + 1], Rd[k : k + 1], DT_S).udot[0])
        )
        x, u = res.X, res.U
        assert np.all(np.isfinite(x)) and np.all(np.isfinite(u))
        assert x[0, IVX] >= 0.0
        U.append(u[0])
    U = np.array(U)
    rates = np.diff(U, axis=0) / DT_S
    assert np.all(U[:, 0] >= lim.a_min - LIMIT_EPS)
    assert np.all(U[:, 0] <= lim.a_max + LIMIT_EPS)
    assert np.all(np.abs(U[:, 1]) <= lim.delta_max + LIMIT_EPS)
    assert np.all(np.abs(rates[:, 0]) <= lim.jerk_max * (1 + LIMIT_EPS))
    assert np.all(np.abs(rates[:, 1]) <= lim.delta_rate_max * (1 + LIMIT_EPS))
    # the test is meaningful only if the limits were binding
    assert nominal_peak[0] > 2 * lim.jerk_max and nominal_peak[1] > 2 * lim.delta_rate_max
    assert np.max(np.abs(U[:, 1])) == pytest.approx(lim.delta_max)
    assert np.max(U[:, 0]) == pytest.approx(lim.a_max)
    assert np.min(U[:, 0]) == pytest.approx(lim.a_min)


@pytest.mark.parametrize("slot", [0, 3, 4])
def test_non_finite_state_shows_up_as_non_finite_output(slot: int) -> None:
    # the kernel's fastmath flags keep IEEE NaN semantics (see _kernel_core.FASTMATH)
    kernel = FleetKernel(PLANT, PRED, TrackerParams(), LIM)
    X = np.array([[0.0, 0.0, 0.0, 10.0, 0.0, 0.0]])
    X[0, slot] = np.nan
    U, R = np.zeros((1, 2)), np.array([[1.0, 0.0]])
    assert not np.all(np.isfinite(kernel.rates(X, U, R, np.zeros((1, 2)), DT_S).udot))
    assert not np.all(np.isfinite(kernel.advance(X, U, np.zeros((1, 2)), DT_S)[0]))
    assert not np.all(np.isfinite(kernel.step(X, U, R, np.zeros((1, 2)), DT_S).X))


def test_kernel_rejects_wrong_types_and_shapes() -> None:
    with pytest.raises(ParameterError, match="predictor"):
        FleetKernel(PLANT, TrackerParams(), TrackerParams(), LIM)  # type: ignore[arg-type]
    kernel = FleetKernel(PLANT, PLANT, TrackerParams(), LIM)
    X = np.zeros((2, 6))
    with pytest.raises(ParameterError, match=r"X: expected shape \(N, 6\)"):
        kernel.rates(np.zeros((2, 5)), np.zeros((2, 2)), np.zeros((2, 2)), np.zeros((2, 2)), DT_S)
    with pytest.raises(ParameterError, match="U"):
        kernel.step(X, np.zeros(2), np.zeros((2, 2)), np.zeros((2, 2)), DT_S)


# Run out of process: today the compiled loops index the shorter arrays out of bounds
# (reads garbage, and step/advance write past the end of their output).
_MISMATCHED_N = textwrap.dedent("""
    import numpy as np
    from tracker.errors import ParameterError
    from tracker.fleet_kernel import FleetKernel
    from tracker.params import BicycleParams, InputLimits, TrackerParams
    p = BicycleParams()
    k = FleetKernel(p, p, TrackerParams(), InputLimits())
    X = np.tile([0.0, 0.0, 0.0, 10.0, 0.0, 0.0], (3, 1))
    calls = {
        "rates": lambda: k.rates(X, np.zeros((2, 2)), np.ones((3, 2)), np.ones((3, 2)), 0.01),
        "limit": lambda: k.limit(np.zeros((3, 2)), np.zeros((2, 2)), 0.01),
    }
    for name, call in calls.items():
        try:
            call()
        except ParameterError:
            print(name, "raised")
        else:
            print(name, "accepted")
""")


def test_kernel_rejects_arrays_of_different_lengths() -> None:
    out = subprocess.run(
        [sys.executable, "-c", _MISMATCHED_N],
        capture_output=True,
        text=True,
        timeout=SUBPROCESS_TIMEOUT_S,
        cwd=REPO,
        check=False,
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["rates", "raised", "limit", "raised"]


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_fused_inner_loop_calls_equal_rates_limit_advance(law: Law) -> None:
    """nominal_into = limit(rates); limit_advance_into = limit then advance (in place)."""
    X, U, R, Rdot = fleet(seed=11)
    k = FleetKernel(PLANT, PRED, TrackerParams(law=law, horizon=0.3), LIM)
    nominal = np.empty_like(U)
    k.nominal_into(X, U, R, Rdot, DT_S, nominal)
    expected = k.limit(U, k.rates(X, U, R, Rdot, DT_S).udot, DT_S)
    assert np.max(np.abs(nominal - expected)) <= BATCH_TOL
    raw = nominal * 3.0  # beyond the rate bounds, so the fused limit must act
    X_ref, U_ref = k.advance(X, U, k.limit(U, raw, DT_S), DT_S)
    Xi, Ui, applied = X.copy(), U.copy(), raw.copy()
    k.limit_advance_into(Xi, Ui, applied, DT_S)
    assert np.max(np.abs(applied - k.limit(U, raw, DT_S))) <= BATCH_TOL
    assert close(Xi, X_ref) <= BATCH_TOL
    assert close(Ui, U_ref) <= BATCH_TOL


def extrapolated(Xs: np.ndarray, Us: np.ndarray, tau: float) -> np.ndarray:
    """Constant acceleration and yaw rate, speed clamped at zero (numpy, in the kernel's order)."""
    out = Xs.copy()
    if tau == 0.0:
        return out
    vx1 = np.maximum(Xs[:, 3] + Us[:, 0] * tau, 0.0)
    dist = 0.5 * (Xs[:, 3] + vx1) * tau
    psi_mid = Xs[:, 2] + 0.5 * Xs[:, 5] * tau
    c, s = np.cos(psi_mid), np.sin(psi_mid)
    out[:, 0] += dist * c - Xs[:, 4] * tau * s
    out[:, 1] += dist * s + Xs[:, 4] * tau * c
    out[:, 2] += Xs[:, 5] * tau
    out[:, 3] = vx1
    return out


def substep_references(R: np.ndarray, Rdot: np.ndarray, n_sub: int, seed: int):
    """(N, n_sub, 2) reference columns: the fleet's targets drifting a little per substep."""
    rng = np.random.default_rng(seed)
    drift = np.cumsum(rng.normal(0.0, 0.01, (R.shape[0], n_sub, 2)), axis=1)
    return np.ascontiguousarray(R[:, None] + drift), np.ascontiguousarray(Rdot[:, None] + drift)


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_filtered_substep_calls_equal_nominal_then_limit_advance(law: Law) -> None:
    """begin_substep_into = nominal_into + the filter's rows (snapshot extrapolated to
    the substep); end_substep_into = limit_advance_into + the tally: bit for bit."""
    X, U, R0, Rdot0 = fleet(seed=12)
    N, n_sub = X.shape[0], 4
    R, Rdot = substep_references(R0, Rdot0, n_sub, seed=13)
    Xs, Us, _, _ = fleet(seed=14, n_per_speed=1)
    Xs[:2, 3] = 0.0  # at rest and braking: the clamp at zero speed
    Us[:2, 0] = -3.0
    M = Xs.shape[0]
    k = FleetKernel(PLANT, PRED, TrackerParams(law=law, horizon=0.3), LIM)
    rng = np.random.default_rng(15)
    Xa, Ua = X.copy(), U.copy()  # fused calls
    Xb, Ub = X.copy(), U.copy()  # one call per piece
    phi, phi_b = np.empty((N, 2)), np.empty((N, 2))
    Xall, Uall, Phiall = np.empty((N + M, 6)), np.empty((N + M, 2)), np.full((N + M, 2), np.nan)
    counts = np.zeros((5, N), dtype=np.int64)
    summary = np.array([[-np.inf] * N, [-np.inf] * N, [np.inf] * N, [np.inf] * N])
    statuses, slacks, H1s, dists, interventions = [], [], [], [], []
    for j in range(n_sub):
        k.begin_substep_into(Xa, Ua, R, Rdot, j, DT_S, phi, Xs, Us, Xall, Uall, Phiall)
        k.nominal_into(Xb, Ub, R[:, j].copy(), Rdot[:, j].copy(), DT_S, phi_b)
        assert np.array_equal(phi, phi_b)
        assert np.array_equal(Xall[:N], Xb) and np.array_equal(Uall[:N], Ub)
        assert np.array_equal(Phiall[:N], phi_b) and np.all(Phiall[N:] == 0.0)
        assert np.array_equal(Xall[N:], extrapolated(Xs, Us, j * DT_S))
        assert np.array_equal(Uall[N:], Us)
        # a stand-in filter: some corrections, statuses, slacks and barrier rows
        udot = phi + rng.normal(0.0, 5.0, (N, 2))
        status = rng.integers(0, 5, N).astype(np.int8)
        slack, H1, dist = rng.uniform(0, 1, N), rng.normal(0, 3, (N, 8)), rng.uniform(5, 50, (N, 8))
        applied = udot.copy()
        k.end_substep_into(Xa, Ua, udot, phi, DT_S, status, slack, H1, dist, counts, summary)
        k.limit_advance_into(Xb, Ub, applied, DT_S)
        assert np.array_equal(udot, applied)
        assert np.array_equal(Xa, Xb) and np.array_equal(Ua, Ub)
        statuses.append(status)
        slacks.append(slack)
        H1s.append(H1.min(axis=1))
        dists.append(dist.min(axis=1))
        interventions.append(np.abs(applied - phi_b).max(axis=1))
    statuses = np.array(statuses)
    for code in range(5):
        assert np.array_equal(counts[code], (statuses == code).sum(axis=0))
    assert np.array_equal(summary[0], np.max(interventions, axis=0))
    assert np.array_equal(summary[1], np.max(slacks, axis=0))
    assert np.array_equal(summary[2], np.min(H1s, axis=0))
    assert np.array_equal(summary[3], np.min(dists, axis=0))


def test_substep_tally_keeps_nan_as_numpy_reductions_do() -> None:
    X, U, _, _ = fleet(seed=16, n_per_speed=1)
    N = X.shape[0]
    k = FleetKernel(PLANT, PRED, TrackerParams(), LIM)
    counts = np.zeros((5, N), dtype=np.int64)
    summary = np.array([[-np.inf] * N, [-np.inf] * N, [np.inf] * N, [np.inf] * N])
    phi = np.zeros((N, 2))
    H1, dist, slack = np.ones((N, 8)), np.ones((N, 8)), np.zeros(N)
    H1[0, 3] = dist[1, 0] = slack[2] = np.nan
    for _ in range(2):  # a NaN seen once stays
        udot = np.zeros((N, 2))
        k.end_substep_into(
            X.copy(),
            U.copy(),
            udot,
            phi,
            DT_S,
            np.zeros(N, np.int8),
            slack,
            H1,
            dist,
            counts,
            summary,
        )
        H1[0, 3] = dist[1, 0] = slack[2] = 1.0
    assert np.isnan(summary[2, 0]) and np.isnan(summary[3, 1]) and np.isnan(summary[1, 2])
    assert summary[2, 1] == 1.0 and summary[3, 0] == 1.0 and summary[1, 0] == 0.0


@pytest.mark.parametrize("law", LAWS, ids=enum_id)
def test_unfiltered_substeps_equal_the_loop_of_single_calls(law: Law) -> None:
    X, U, R0, Rdot0 = fleet(seed=17)
    N, n_sub = X.shape[0], 5
    R, Rdot = substep_references(R0, Rdot0, n_sub, seed=18)
    k = FleetKernel(PLANT, PRED, TrackerParams(law=law, horizon=0.3), LIM)
    Xa, Ua, udot_a = X.copy(), U.copy(), np.empty((N, 2))
    summary = np.full((4, N), -np.inf)
    k.substeps_into(Xa, Ua, R, Rdot, DT_S, n_sub, udot_a, summary)
    Xb, Ub, phi = X.copy(), U.copy(), np.empty((N, 2))
    worst = np.full(N, -np.inf)
    for j in range(n_sub):
        k.nominal_into(Xb, Ub, R[:, j].copy(), Rdot[:, j].copy(), DT_S, phi)
        udot = phi.copy()
        k.limit_advance_into(Xb, Ub, udot, DT_S)
        worst = np.maximum(worst, np.abs(udot - phi).max(axis=1))
    assert np.array_equal(Xa, Xb) and np.array_equal(Ua, Ub) and np.array_equal(udot_a, udot)
    assert np.array_equal(summary[0], worst)
