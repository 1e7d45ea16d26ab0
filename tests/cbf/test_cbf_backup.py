"""The backup-set barrier of a crossing pair (``cbf.barriers.backup_barrier``).

The barrier: the later vehicle brakes along its heading (acceleration to -A at jerk J),
the first may be anywhere on the ray ahead of its hardest braking (a_min at once); h_b is
the smallest distance over the manoeuvre minus d (docs/safety_filter.md, section 3).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cbf import FilterParams, FilterStatus, SafetyFilter
from cbf._kernel_core import brake_arc
from cbf.barriers import backup_barrier, backup_barrier_dot, brake_profile, crossing_roles

D_M = 5.1
A_MPS2 = 4.0
J_MPS3 = 20.0
A_FIRST_MPS2 = -6.0
A_MAX_MPS2 = 3.0
FD_STEP = 1.0e-6
GRAD_TOL = 1.0e-5  # relative agreement of the Danskin gradient and central differences
PROFILE_TOL_M = 1.0e-3  # brake_profile against a 1e-5 s integration
INVARIANCE_TOL_M = 1.0e-6
V_THROUGH = 13.89


def integrate(V, a, b, J, t_end, dt=1.0e-5):
    """Arc length of the backup manoeuvre by explicit integration (the specification)."""
    s, v, acc = 0.0, V, a
    for _ in range(round(t_end / dt)):
        if v <= 0.0 and acc <= 0.0:
            break
        step = min(J * dt, abs(acc + b)) if math.isfinite(J) else abs(acc + b)
        s += v * dt + 0.5 * acc * dt * dt
        v = max(v + acc * dt, 0.0)
        acc = acc - step if acc > -b else acc + step
    return s


@pytest.mark.parametrize(
    ("V", "a"), [(13.89, 0.0), (13.89, 3.0), (5.0, -5.5), (0.5, -1.0), (0.0, 0.5), (3.0, -4.0)]
)
def test_brake_profile_matches_integration(V, a):
    s, _, _, T = brake_profile(6.0, V, a, A_MPS2, J_MPS3)
    assert abs(float(s) - integrate(V, a, A_MPS2, J_MPS3, 6.0)) < PROFILE_TOL_M
    s_stop, _, _, _ = brake_profile(float(T), V, a, A_MPS2, J_MPS3)
    assert float(s_stop) == pytest.approx(float(s), abs=1e-12)


@settings(max_examples=100, deadline=None)
@given(st.floats(0.01, 20.0), st.floats(-5.5, 3.0), st.floats(0.0, 5.0))
def test_brake_profile_sensitivities_match_finite_differences(V, a, tau):
    """(V = 0 with a <= 0 is the standstill: no authority by definition, a one-sided kink.)"""
    s, ds_dV, ds_da, T = brake_profile(tau, V, a, A_MPS2, J_MPS3)
    # the compiled core (cbf._kernel_core.brake_arc) is the same function
    assert np.allclose(brake_arc(tau, V, a, A_MPS2, J_MPS3), (s, ds_dV, ds_da, T), atol=1e-12)
    h = 1.0e-6
    fd_V = (
        brake_profile(tau, V + h, a, A_MPS2, J_MPS3)[0]
        - brake_profile(tau, max(V - h, 0), a, A_MPS2, J_MPS3)[0]
    ) / (V + h - max(V - h, 0))
    fd_a = (
        brake_profile(tau, V, a + h, A_MPS2, J_MPS3)[0]
        - brake_profile(tau, V, a - h, A_MPS2, J_MPS3)[0]
    ) / (2 * h)
    assert abs(float(fd_V) - float(ds_dV)) < 1e-4 * (1 + abs(float(ds_dV)))
    assert abs(float(fd_a) - float(ds_da)) < 1e-4 * (1 + abs(float(ds_da)))


def barrier_of(x):
    return backup_barrier(tuple(x[:5]), tuple(x[5:]), D_M, A_MPS2, J_MPS3, A_FIRST_MPS2)


crossing_state = st.tuples(
    st.floats(-60.0, -8.0),  # the later's distance to the crossing point (negative)
    st.floats(-40.0, 30.0),  # the first's arc length past the point
    st.floats(0.6, 2.5),  # angle between the headings [rad]
    st.floats(1.0, 18.0),
    st.floats(-3.0, 2.5),
    st.floats(0.0, 18.0),
    st.floats(-3.0, 2.5),
)


def state(c):
    sl, sf, ang, Vl, al, Vf, af = c
    later = np.array([sl, 0.0, 0.0, Vl, al])
    first = np.array([sf * math.cos(ang), sf * math.sin(ang), ang, Vf, af])
    return np.concatenate([later, first])


@settings(max_examples=150, deadline=None)
@given(crossing_state)
def test_gradient_matches_finite_differences(c):
    x = state(c)
    _, _, gl, gf = barrier_of(x)
    grad = np.concatenate([gl[0], gf[0]])
    fd = np.array(
        [
            (barrier_of(x + FD_STEP * e)[0][0] - barrier_of(x - FD_STEP * e)[0][0]) / (2 * FD_STEP)
            for e in np.eye(10)
        ]
    )
    # Danskin holds where the minimiser is unique; a tie between two minima is a kink
    assert np.allclose(grad, fd, rtol=GRAD_TOL, atol=GRAD_TOL) or _is_kink(x)


def _is_kink(x):
    """True if h_b has a kink at x (one-sided derivatives differ along some coordinate), or
    the smallest distance is ~0 (|w| has no gradient there: deep inside, h_b ~ -d)."""
    h0 = barrier_of(x)[0][0]
    if h0 < -D_M + 0.5:
        return True
    for e in np.eye(10):
        up = (barrier_of(x + 1e-4 * e)[0][0] - h0) / 1e-4
        down = (h0 - barrier_of(x - 1e-4 * e)[0][0]) / 1e-4
        if abs(up - down) > 1e-3:
            return True
    return False


def advance(x, adot_l, adot_f, dt):
    """One explicit step of the two vehicles' model along their headings (psi fixed)."""
    y = x.copy()
    for k, adot in ((0, adot_l), (5, adot_f)):
        V, a = x[k + 3], x[k + 4]
        y[k] += math.cos(x[k + 2]) * V * dt
        y[k + 1] += math.sin(x[k + 2]) * V * dt
        y[k + 3] = V + a * dt
        y[k + 4] = a + adot * dt
    return y


@settings(max_examples=100, deadline=None)
@given(crossing_state, st.floats(-20.0, 20.0), st.floats(-20.0, 20.0))
def test_time_derivative_matches_the_motion(c, adot_l, adot_f):
    x = state(c)
    h, _, gl, gf = barrier_of(x)
    rate = np.array(
        [
            [math.cos(x[2]) * x[3], math.sin(x[2]) * x[3], 0.0, x[4], adot_l],
            [math.cos(x[7]) * x[8], math.sin(x[7]) * x[8], 0.0, x[9], adot_f],
        ]
    )
    hdot = backup_barrier_dot(gl, gf, rate[:1], rate[1:])[0]
    dt = 1.0e-6
    fd = (barrier_of(advance(x, adot_l, adot_f, dt))[0][0] - h[0]) / dt
    assert abs(fd - hdot) < 1e-3 * (1.0 + abs(hdot)) or _is_kink(x)


@settings(max_examples=60, deadline=None)
@given(crossing_state, st.lists(st.floats(A_FIRST_MPS2, A_MAX_MPS2), min_size=8, max_size=8))
def test_the_set_is_invariant_under_the_backup_whatever_the_first_does(c, accels):
    """From h_b >= 0, the later applying its backup (jerk -J to -A) keeps d from the first
    whatever acceleration in [a_min, a_max] the first applies (piecewise constant, 0.5 s),
    and h_b stays >= 0 along the way (the set is forward invariant under the backup)."""
    x = state(c)
    h0 = barrier_of(x)[0][0]
    if h0 < 0.0:
        return
    dt = 0.005
    x[9] = accels[0]  # the first's acceleration is its own; any value in its limits
    for step in range(int(4.0 / dt)):
        target = accels[min(step * dt // 0.5, 7).__int__()]
        adot_l = -J_MPS3 if x[4] > -A_MPS2 else 0.0
        x = advance(x, adot_l, 0.0, dt)
        x[4] = max(x[4], -A_MPS2)
        x[9] = target if x[8] > 0.0 else 0.0
        x[3], x[8] = max(x[3], 0.0), max(x[8], 0.0)
        if x[3] == 0.0:
            x[4] = 0.0
        dist = math.hypot(x[0] - x[5], x[1] - x[6])
        assert dist >= D_M - INVARIANCE_TOL_M
        assert barrier_of(x)[0][0] >= -1e-3


def perpendicular_min(gap, v1, v2):
    """Smallest h_b over two perpendicular constant-speed approaches, the second at the
    crossing point ``gap`` [s] after the first; roles by :func:`crossing_roles`."""
    t = np.arange(-6.0, gap + 4.0, 0.01)
    one = (v1 * t, 0 * t, 0 * t, np.full_like(t, v1), 0 * t)
    two = (0 * t, v2 * (t - gap), np.full_like(t, math.pi / 2), np.full_like(t, v2), 0 * t)
    _, one_later = crossing_roles(
        np.stack([one[0], one[1]], -1), one[2], v1, np.stack([two[0], two[1]], -1), two[2], v2
    )
    later = tuple(np.where(one_later, a, b) for a, b in zip(one, two, strict=True))
    first = tuple(np.where(one_later, b, a) for a, b in zip(one, two, strict=True))
    return backup_barrier(later, first, D_M, A_MPS2, J_MPS3, A_FIRST_MPS2)[0].min()


def test_perpendicular_through_pair_needs_about_1_2_s():
    """The set's smallest arrival gap for two through vehicles at 13.89 m/s: 1.2 s (h1: 2.69 s;
    the conflict areas 1.39-1.74 s), bench/braking_budget.py's ``backup`` figure."""
    assert perpendicular_min(1.25, V_THROUGH, V_THROUGH) >= 0.0
    assert perpendicular_min(1.15, V_THROUGH, V_THROUGH) < 0.0


def test_the_filter_gives_the_row_to_the_later_vehicle_only():
    """Two automated vehicles converging perpendicularly at 13.89 m/s, 1.0 and 2.0 s from the
    point (h_b < 0 for the later): with the option on, the later brakes on its backup row
    and the first is left alone; with h1 the pair is deep inside and both are braked."""
    v = V_THROUGH
    X = np.array([[-1.0 * v, 0.0, 0.0, v, 0.0, 0.0], [0.0, -2.0 * v, math.pi / 2, v, 0.0, 0.0]])
    U = np.zeros((2, 2))
    Phi = np.zeros((2, 2))
    h = backup_barrier(
        (0.0, -2.0 * v, math.pi / 2, v, 0.0),
        (-v, 0.0, 0.0, v, 0.0),
        D_M,
        A_MPS2,
        J_MPS3,
        A_FIRST_MPS2,
    )[0]
    assert h[0] < 0.0
    res = SafetyFilter(FilterParams(crossing_barrier="backup")).filter(X, U, Phi)
    res_h1 = SafetyFilter(FilterParams()).filter(X, U, Phi)
    assert res.status[0] == FilterStatus.INACTIVE  # the first: nothing to do
    assert res.status[1] == FilterStatus.ACTIVE and res.udot[1, 0] < 0.0  # the later brakes
    assert all(s != FilterStatus.INACTIVE for s in res_h1.status)  # h1 brakes both


def test_bad_option_is_named():
    with pytest.raises(Exception, match="crossing_barrier"):
        FilterParams(crossing_barrier="tangent")
