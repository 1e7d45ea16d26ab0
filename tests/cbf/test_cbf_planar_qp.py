"""The exact planar QP: closed-form projections, properties, agreement with cvxpy."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from cbf import PlanarQP, ReferenceQP

K = 8
SQRT_W = np.array([1.0, 100.0])  # default FilterParams weights: 1 and 1e4
ROW_TOL = 1e-8  # feasibility of the returned v in row units [m/s^3]
AGREE_TOL = 1e-6  # fast path vs cvxpy [m/s^3, rad/s]
BOX_LO = np.array([-30.0, -0.7])
BOX_HI = np.array([30.0, 0.7])


def neutral(k=K):
    return np.zeros((k, 2)), -np.ones(k)


def feasible(v, G, b, lo, hi, tol=ROW_TOL):
    return bool(
        np.all(G @ v >= b - tol * (1 + np.abs(b)))
        and np.all(v >= lo - tol)
        and np.all(v <= hi + tol)
    )


def test_single_row_is_the_closed_form_weighted_projection():
    G, b = neutral()
    G[3] = [-0.8, 25.0]
    b[3] = 4.0
    v = PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI).v
    Winv = 1.0 / SQRT_W**2
    expected = b[3] * Winv * G[3] / (G[3] @ (Winv * G[3]))
    np.testing.assert_allclose(v, expected, rtol=1e-12, atol=1e-14)


def test_row_satisfied_by_zero_leaves_the_nominal_untouched():
    G, b = neutral()
    G[0] = [-1.0, 3.0]
    b[0] = -0.5
    sol = PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI)
    assert sol.optimal and np.all(sol.v == 0.0) and not sol.multipliers.any()


def test_box_clips_a_projection_outside_it():
    G, b = neutral()
    G[0] = [-1.0, 0.0]
    b[0] = 50.0  # asks for 50 m/s^3 less jerk than the box allows
    assert not PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI).optimal
    b[0] = 20.0
    np.testing.assert_allclose(PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI).v, [-20, 0])


def test_zero_row_with_positive_rhs_is_infeasible():
    G, b = neutral()
    b[2] = 1e-3
    assert not PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI).optimal


finite = st.floats(-50, 50, allow_nan=False)
rows = st.lists(st.tuples(finite, finite, st.floats(-20, 20)), min_size=0, max_size=K)
box = st.tuples(st.floats(-30, 0), st.floats(0, 30), st.floats(-0.7, 0), st.floats(0, 0.7))


def build(rows_, box_):
    G, b = neutral()
    for k, (g0, g1, bk) in enumerate(rows_):
        G[k] = [g0, g1]
        b[k] = bk
    lo = np.array([box_[0], box_[2]])
    hi = np.array([box_[1], box_[3]])
    return G, b, lo, hi


@settings(max_examples=300, deadline=None)
@given(rows, box)
def test_output_satisfies_every_row(rows_, box_):
    G, b, lo, hi = build(rows_, box_)
    sol = PlanarQP(K, SQRT_W).solve(G, b, lo, hi)
    if sol.optimal:
        assert feasible(sol.v, G, b, lo, hi)


@settings(max_examples=300, deadline=None)
@given(rows, box)
def test_output_equals_nominal_when_nominal_is_safe(rows_, box_):
    G, b, lo, hi = build(rows_, box_)
    b = np.minimum(b, 0.0)  # v = 0 satisfies every row
    sol = PlanarQP(K, SQRT_W).solve(G, b, lo, hi)
    assert sol.optimal and np.all(sol.v == 0.0)


@settings(max_examples=300, deadline=None)
@given(rows, box)
# a row of norm 1e-12 in z units: constant in the first solve, violated by 5e-11 once
# re-based on the solution (hypothesis found it on a fresh clone)
@example(rows_=[(0.0, 1e-10, 0.0), (0.0, -2.0, 1.0)], box_=(0.0, 0.0, -0.5, 0.0))
def test_filtering_is_idempotent(rows_, box_):
    """Re-filtering the safe output (rows re-based on it) changes nothing."""
    G, b, lo, hi = build(rows_, box_)
    qp = PlanarQP(K, SQRT_W)
    sol = qp.solve(G, b, lo, hi)
    if not sol.optimal:
        return
    v = sol.v
    again = qp.solve(G, b - G @ v, lo - v, hi - v)
    assert again.optimal
    np.testing.assert_allclose(again.v, 0.0, atol=1e-9 * (1 + np.abs(v).max()))


def agree(G, b, lo, hi, ref, fast):
    s_ref = ref.solve(G, b, lo, hi)
    s_fast = fast.solve(G, b, lo, hi)
    assert s_ref.optimal == s_fast.optimal, (G, b, lo, hi)
    if s_ref.optimal:
        np.testing.assert_allclose(s_fast.v, s_ref.v, atol=AGREE_TOL, rtol=0)
    return s_ref.optimal


@pytest.fixture(scope="module")
def solvers():
    return ReferenceQP(K, SQRT_W), PlanarQP(K, SQRT_W)


def test_reference_problem_is_dpp(solvers):
    assert solvers[0].is_dpp()


def test_fast_path_agrees_with_cvxpy_on_random_cases(solvers):
    ref, fast = solvers
    rng = np.random.default_rng(3)
    n_opt = 0
    for _ in range(300):
        G, b = neutral()
        m = rng.integers(0, K + 1)
        G[:m] = rng.normal(size=(m, 2)) * [1.0, 30.0]
        b[:m] = rng.normal(size=m) * 5.0
        lo = -rng.uniform(0.5, 30, 2) * [1, 0.02]
        hi = rng.uniform(0.5, 30, 2) * [1, 0.02]
        n_opt += agree(G, b, lo, hi, ref, fast)
    assert n_opt > 100  # most random cases are feasible; both paths agree on the rest


def adversarial_cases():
    """Degenerate geometry: duplicates, parallels, vertices of three rows, scales."""
    cases = []
    G, b = neutral()
    G[0] = G[1] = G[2] = [-1.0, 0.5]
    b[0] = b[1] = b[2] = 3.0  # identical rows
    cases.append((G, b))
    G, b = neutral()
    G[0] = [-1.0, 0.5]
    b[0] = 3.0
    G[1] = [-2.0, 1.0]
    b[1] = 5.0  # parallel, weaker
    G[2] = [-1.0, 0.5]
    b[2] = 2.999999  # nearly identical
    cases.append((G, b))
    G, b = neutral()  # three rows through one point (-2, 0.01): LICQ fails at the vertex
    pt = np.array([-2.0, 0.01])
    for k, g in enumerate([[-1.0, 10.0], [-1.0, -10.0], [-1.0, 0.0]]):
        G[k] = g
        b[k] = np.dot(g, pt)
    cases.append((G, b))
    G, b = neutral()  # thin wedge: two nearly parallel active rows
    G[0] = [-1.0, 1e-4]
    b[0] = 2.0
    G[1] = [-1.0, -1e-4]
    b[1] = 2.0
    cases.append((G, b))
    G, b = neutral()  # mixed scales (steering authority ~ V^2 / L at 20 m/s)
    G[0] = [-1e-3, 150.0]
    b[0] = 1.0
    G[1] = [0.7, 140.0]
    b[1] = 0.5
    cases.append((G, b))
    G, b = neutral()  # row exactly at v = 0 (b = 0) and one barely positive
    G[0] = [-1.0, 0.0]
    b[0] = 0.0
    G[1] = [0.0, 1.0]
    b[1] = 1e-12
    cases.append((G, b))
    G, b = neutral()  # opposing rows: infeasible
    G[0] = [1.0, 0.0]
    b[0] = 1.0
    G[1] = [-1.0, 0.0]
    b[1] = 1.0
    cases.append((G, b))
    G, b = neutral()  # all K rows used, pointing around a circle
    ang = np.linspace(0, np.pi, K)
    G[:] = np.stack([np.cos(ang), 30 * np.sin(ang)], axis=1)
    b[:] = 0.2
    cases.append((G, b))
    return cases


@pytest.mark.parametrize("case", range(len(adversarial_cases())))
def test_fast_path_agrees_with_cvxpy_on_adversarial_cases(solvers, case):
    ref, fast = solvers
    G, b = adversarial_cases()[case]
    agree(G, b, BOX_LO, BOX_HI, ref, fast)
    agree(G, b, np.array([-2.5, -0.01]), np.array([30.0, 0.7]), ref, fast)  # tight box


def test_warm_start_gives_the_same_answer(solvers):
    _, fast = solvers
    cold = PlanarQP(K, SQRT_W)
    rng = np.random.default_rng(5)
    for _ in range(100):
        G, b = neutral()
        G[:4] = rng.normal(size=(4, 2)) * [1.0, 30.0]
        b[:4] = rng.normal(size=4) * 3.0
        warm_sol = fast.solve(G, b, BOX_LO, BOX_HI)
        cold_sol = PlanarQP(K, SQRT_W).solve(G, b, BOX_LO, BOX_HI)
        assert warm_sol.optimal == cold_sol.optimal
        np.testing.assert_allclose(warm_sol.v, cold_sol.v, atol=1e-12)
    assert cold is not fast
