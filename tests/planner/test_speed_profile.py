"""Energy-optimal double-integrator profiles: closed form, optimality, bounds, fallback."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st
from scipy.integrate import quad

from planner.errors import TrajectoryError
from planner.speed_profile import (
    Bounds,
    ProfileStatus,
    SpeedProfile,
    cubic_cost,
    earliest_arrival,
    energy_optimal_coefficients,
    pieces_to_profile,
    plan_profile,
)

POSITION_TOL_M = 1e-6
SPEED_TOL_MPS = 1e-6
BOUND_TOL = 1e-6  # [m/s] and [m/s^2]
COST_REL_TOL = 1e-9
# The fallback family (ramp-cruise-ramp, stop-and-go at fixed fractions of the bounds)
# does not cover every slot just above the minimum time; the scheduler then retries a
# later slot. Slots at least this much above the minimum time must always be met.
FALLBACK_MARGIN_S = 1.0

BOUNDS = Bounds(v_max=13.89, a_min=-3.0, a_max=2.0)


def test_closed_form_meets_boundary_conditions_and_cost():
    T, D, v0, v1 = 12.0, 130.0, 13.0, 8.0
    c2, c3 = energy_optimal_coefficients(T, D, v0, v1)
    assert v0 * T + c2 * T**2 + c3 * T**3 == pytest.approx(D, abs=POSITION_TOL_M)
    assert v0 + 2 * c2 * T + 3 * c3 * T**2 == pytest.approx(v1, abs=SPEED_TOL_MPS)
    numeric, _ = quad(lambda t: (2 * c2 + 6 * c3 * t) ** 2, 0.0, T)
    assert cubic_cost(T, c2, c3) == pytest.approx(numeric, rel=COST_REL_TOL)


def test_free_terminal_speed_has_zero_final_acceleration():
    T = 10.0
    c2, c3 = energy_optimal_coefficients(T, 100.0, 12.0, None)
    assert 2 * c2 + 6 * c3 * T == pytest.approx(0.0, abs=1e-12)
    assert 12.0 * T + c2 * T**2 + c3 * T**3 == pytest.approx(100.0, abs=POSITION_TOL_M)


@settings(max_examples=60, deadline=None)
@given(
    T=st.floats(2.0, 30.0),
    D=st.floats(5.0, 200.0),
    v0=st.floats(0.0, 14.0),
    v1=st.floats(0.0, 14.0),
    k=st.integers(2, 5),
    eps=st.floats(-1.0, 1.0).filter(lambda x: abs(x) > 1e-3),
)
def test_cubic_beats_admissible_perturbations(T, D, v0, v1, k, eps):
    """Adding eta(t) = eps sin(k pi t / T)^2 (zero value and slope at both ends) costs more."""
    c2, c3 = energy_optimal_coefficients(T, D, v0, v1)
    w = k * np.pi / T

    def accel(t):
        # eta = eps sin^2(w t) -> eta'' = 2 eps w^2 cos(2 w t)
        return 2 * c2 + 6 * c3 * t + 2 * eps * w**2 * np.cos(2 * w * t)

    perturbed, _ = quad(lambda t: accel(t) ** 2, 0.0, T, limit=200)
    assert perturbed > cubic_cost(T, c2, c3)


@settings(max_examples=120, deadline=None)
@given(
    T=st.floats(3.0, 80.0),
    D=st.floats(100.0, 220.0),
    v0=st.floats(0.0, 13.89),
    v1=st.floats(2.0, 10.0),
)
@example(T=64.0, D=100.0, v0=13.0, v1=8.088264172008412)  # stop-and-go at exactly the ramp
def test_profile_meets_slot_within_bounds(T, D, v0, v1):
    """The scheduler's regime: >= 100 m to go (zone radius 150 m), crossing <= 10 m/s.

    Closer in, a latest feasible arrival exists (the vehicle can neither stop and
    restart nor slow enough); such requests return INFEASIBLE (see docs/planner.md).
    """
    if earliest_arrival(D, v0, v1, BOUNDS) + FALLBACK_MARGIN_S > T:
        return  # see FALLBACK_MARGIN_S
    if v1**2 - v0**2 > BOUNDS.a_max * D or v0**2 - v1**2 > -BOUNDS.a_min * D:
        return  # speed change needs more than half the bounds: only near-minimum times exist
    result = plan_profile(0.0, 0.0, v0, T, D, v1, BOUNDS)
    profile = result.profile
    if result.status == ProfileStatus.INFEASIBLE:
        pytest.fail(f"no feasible profile for T={T}, D={D}, v0={v0}, v1={v1}")
    s, v, a = profile.evaluate(np.linspace(0.0, T, 4001))
    assert s[0] == pytest.approx(0.0, abs=POSITION_TOL_M)
    assert s[-1] == pytest.approx(D, abs=1e-4)
    assert v[0] == pytest.approx(v0, abs=SPEED_TOL_MPS)
    assert v[-1] == pytest.approx(v1, abs=1e-4)
    assert v.min() >= -BOUND_TOL and v.max() <= BOUNDS.v_max + BOUND_TOL
    assert a.min() >= BOUNDS.a_min - BOUND_TOL and a.max() <= BOUNDS.a_max + BOUND_TOL
    assert np.all(np.diff(s) >= -POSITION_TOL_M)  # never drives backwards


def test_optimal_when_within_bounds_and_fallback_when_waiting():
    easy = plan_profile(0.0, 0.0, 13.0, 12.0, 130.0, 10.0, BOUNDS)
    assert easy.status == ProfileStatus.OPTIMAL
    c2, c3 = energy_optimal_coefficients(12.0, 130.0, 13.0, 10.0)
    assert easy.profile.coefficients[:, 0] == pytest.approx([c3, c2, 13.0, 0.0])
    wait = plan_profile(0.0, 0.0, 13.0, 60.0, 130.0, 10.0, BOUNDS)
    assert wait.status == ProfileStatus.FALLBACK
    assert wait.profile.speed(np.linspace(0, 60, 601)).min() == pytest.approx(0.0, abs=1e-9)


@pytest.mark.parametrize("v0", [0.0, 9.48947424970463e-22, 5.9e-18, 1e-9])
def test_at_rest_with_a_stop_limit_just_ahead_waits_and_goes(v0):
    """Regression (four_way_mixed seed 3, 600 s, E_W_0.8 at t = 220.7 s): stopped (the
    plant's speed 9.5e-22 m/s) 136.4 m before its start point, its queue limit 0.056 m
    ahead, slot 95.6 s later. The stop-and-go compared the start speed with exactly zero,
    "cruised" to its stop at 1e-21 m/s (a wait of 1e20 s) and found nothing; the
    best-effort cubic then ran the reference backwards (185 steps for E_W_0.8, 839 for
    N_S_1.9, 18 vehicles in that run). Vehicle-steps at rest more than 1 m from the
    reference with the filter passive: 1418 (17 vehicles) before REST_SPEED, 84 (5) after
    (2026-12-19)."""
    t0, s0, t1, s1, v1, limit = 220.7, 91.56885529398988, 316.2717696223971, 228.0, 13.89, 91.6247
    result = plan_profile(t0, s0, v0, t1, s1, v1, BOUNDS, stop_limit=limit)
    assert result.status == ProfileStatus.FALLBACK
    s, v, _ = result.profile.evaluate(np.linspace(t0, t1, 4001))
    assert v.min() >= -BOUND_TOL
    assert np.all(np.diff(s) >= -POSITION_TOL_M)  # never drives backwards
    stopped = s[v < 1e-9]
    assert stopped.size and stopped.max() <= limit + POSITION_TOL_M  # waits behind its limit
    assert s[-1] == pytest.approx(s1, abs=1e-4)
    assert v[-1] == pytest.approx(v1, abs=1e-4)


def test_stop_limit_moves_the_stop_back():
    free = plan_profile(0.0, 0.0, 13.0, 60.0, 130.0, 10.0, BOUNDS)
    limited = plan_profile(0.0, 0.0, 13.0, 60.0, 130.0, 10.0, BOUNDS, stop_limit=60.0)
    t = np.linspace(0.0, 60.0, 6001)
    stop_free = free.profile.position(t)[free.profile.speed(t) < 1e-9].max()
    stop_limited = limited.profile.position(t)[limited.profile.speed(t) < 1e-9].max()
    assert stop_limited <= 60.0 + POSITION_TOL_M < stop_free


def test_position_at_equals_position_bit_for_bit():
    """The scalar read the scheduler makes of every plan at every update (issue 20):
    the same binary64 value as the numpy evaluation, at random times, on every break and
    beyond both ends (the constant-speed continuation), on 200 random profiles."""
    rng = np.random.default_rng(20)
    checked = 0
    for _ in range(200):
        count = int(rng.integers(1, 6))
        pieces = [
            (rng.uniform(0.1, 5.0), rng.uniform(0.0, 14.0), rng.uniform(-3.0, 2.0))
            for _ in range(count)
        ]
        profile = pieces_to_profile(rng.uniform(0.0, 100.0), rng.uniform(-50.0, 100.0), pieces)
        times = np.concatenate(
            [
                rng.uniform(profile.start - 5.0, profile.end + 5.0, 50),
                profile.breaks,
                [np.nextafter(profile.start, -np.inf), np.nextafter(profile.end, np.inf)],
            ]
        )
        for t in times.tolist():
            assert profile.position_at(t) == float(profile.position(t)), (t, pieces)
            checked += 1
    assert checked > 10_000


@pytest.mark.parametrize("v1", [4.93, 6.22, 8.43])  # four_way's turn speeds, old and new
def test_the_earliest_arrival_is_feasible_at_any_clock(v1):
    """The scheduler's first candidate is ``t + earliest_arrival``, planned from ``t`` with
    the duration ``t_a - t`` recomputed from the clock. That came out an ulp short of the
    ramp-cruise-ramp's total for some clock values, no bracket was found, the candidate was
    infeasible and the vehicle was planned 0.5 s later (the retry step) with nobody else
    in the junction: 162 of 360 lone right turns on four_way (t in 0, 5, ..., 595 s,
    three start positions), 64 of 360 left turns; a lone right turn in the
    co-simulation lost 0.5 s more than another of the same movement. Fails if the
    fallback's bracket search goes back to an exact sign change."""
    distance = 225.0
    duration = earliest_arrival(distance, BOUNDS.v_max, v1, BOUNDS)
    late = 0
    for t0 in np.arange(0.0, 600.0, 0.7):
        t1 = float(t0) + duration
        result = plan_profile(float(t0), 3.0, BOUNDS.v_max, t1, 3.0 + distance, v1, BOUNDS)
        late += result.status == ProfileStatus.INFEASIBLE
        if result.status != ProfileStatus.INFEASIBLE:
            s, v, _ = result.profile.evaluate(np.array([t1]))
            assert s[0] == pytest.approx(3.0 + distance, abs=POSITION_TOL_M)
            assert v[0] == pytest.approx(v1, abs=SPEED_TOL_MPS)
    assert late == 0


_piece = st.tuples(
    st.floats(0.0, 30.0), st.floats(0.0, 20.0), st.floats(-4.0, 4.0)
)  # duration (some <= 1e-9: dropped), start speed, acceleration


@settings(max_examples=300, deadline=None)
@given(t0=st.floats(-1e3, 1e5), s0=st.floats(-50.0, 500.0), pieces=st.lists(_piece, max_size=6))
@example(t0=1e12, s0=0.0, pieces=[(2e-9, 1.0, 0.0)])  # 1e12 + 2e-9 == 1e12: not increasing
def test_pieces_to_profile_makes_what_the_checked_constructor_makes(t0, s0, pieces) -> None:
    """``pieces_to_profile`` builds its arrays without ``SpeedProfile.__post_init__`` when
    its own checks on the Python floats pass: the same breaks and coefficients (values,
    dtype, layout, read-only) as the constructor's, and the constructor's error otherwise."""
    kept = [p for p in pieces if p[0] > 1e-9]
    if not kept:
        with pytest.raises(TrajectoryError):
            pieces_to_profile(t0, s0, pieces)
        return
    breaks, rows, s = [t0], [], s0
    for duration, v, a in kept:  # pieces_to_profile's arithmetic, handed to the constructor
        rows.append((0.0, 0.5 * a, v, s))
        s += v * duration + 0.5 * a * duration**2
        breaks.append(breaks[-1] + duration)
    try:
        expected = SpeedProfile(np.array(breaks), np.array(rows).T)
    except TrajectoryError as error:
        with pytest.raises(TrajectoryError, match=str(error)[:20]):
            pieces_to_profile(t0, s0, pieces)
        return
    made = pieces_to_profile(t0, s0, pieces)
    for mine, theirs in (
        (made.breaks, expected.breaks),
        (made.coefficients, expected.coefficients),
    ):
        assert mine.dtype == theirs.dtype == np.float64
        # the layout numpy and numba see (a one-piece table's strides differ on its axis
        # of size 1, which no index steps along)
        assert mine.flags.c_contiguous == theirs.flags.c_contiguous
        assert mine.flags.f_contiguous == theirs.flags.f_contiguous
        assert not mine.flags.writeable
        assert np.array_equal(mine, theirs)
