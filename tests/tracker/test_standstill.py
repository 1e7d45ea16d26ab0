"""Standstill anti-windup of the NR rate law (tracker.laws.standstill_rate).

Regression for the co-simulation's wind-up at rest: a vehicle held at v = 0 by the
safety filter kept its steering at the limit (released, it swung sideways), and a
vehicle at rest with its reference a few millimetres behind it integrated the brake
to a_min. Both the reference law and the compiled kernel are exercised.

The run that showed it (``cosim run four_way``, seed 42, 600 s, 2026-12-14): N_S_0.9
stopped with ``delta`` at the 0.5 rad limit (wound while braking from 3.5 m/s with a
1.2 m lateral error) and held it 25 s at v = 0, and N_S_0.11 and others sat at
``a = -6 m/s^2`` for tens of seconds. Before the rule the tests below failed: steering
0.5 rad after 5 s held, an 11 cm crossing of the path when released, and the brake at
-6 m/s^2.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from tracker import laws
from tracker.bicycle import IVX
from tracker.fleet_kernel import FleetKernel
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

P = BicycleParams()
LIM = InputLimits()
DT_S = 0.01
# the four_way scenario's tuning (the run that showed the wind-up)
COSIM_TP = TrackerParams(horizon=0.3, alpha=20.0)
HOLD_S = 25.0  # held at rest by the (emulated) safety filter
SETTLE_S = 5.0  # after this much of the hold the steering must have unwound
RELEASE_S = 15.0
REF_SPEED_MPS = 4.0  # reference speed ahead of the held vehicle and after release
RELEASE_RAMP_S = 2.0  # cosine speed ramp of the reference after release
LATERAL0_M = 0.1  # lateral error of the held vehicle
HELD_DELTA_TOL_RAD = 0.05  # |delta| while held, after SETTLE_S (limit 0.5 rad)
OVERSHOOT_TOL_M = 0.03  # crossing of the path after release (the old law: 0.11 m)
EXCURSION_TOL_M = 0.01  # growth of the lateral error after release
BRAKE_HOLD_TOL_MPS2 = 0.05  # a against HOLD_ACCEL_MPS2 after a long stop
BRAKE_SETTLE_S = 5.0
AT_REST_MPS = 1.0e-12  # speed that counts as held at rest
CONTINUITY_RATIO = 0.6  # halving the speed step must (about) halve the largest rate jump
RATE_TOL = 1.0e-9  # relative agreement kernel / reference law
UNCHANGED_SPEED_MPS = 1.0  # at and above this speed the law is untouched (v_blend_low)


def release_reference(t_rel: float) -> tuple[np.ndarray, np.ndarray]:
    """Reference along y = 0 from x = 0, speed ramping to REF_SPEED_MPS (cosine)."""
    tr, v = RELEASE_RAMP_S, REF_SPEED_MPS
    if t_rel < tr:
        s = 0.5 * v * (t_rel - tr / math.pi * math.sin(math.pi * t_rel / tr))
        sd = 0.5 * v * (1.0 - math.cos(math.pi * t_rel / tr))
    else:
        s, sd = v * (t_rel - 0.5 * tr), v
    return np.array([[s, 0.0]]), np.array([[sd, 0.0]])


def held_then_released(delta0: float, a0: float) -> np.ndarray:
    """At rest at (0, LATERAL0_M) heading +x, the path is y = 0. For HOLD_S the
    reference runs ahead at REF_SPEED_MPS and a filter stand-in keeps a <= 0 (so the
    vehicle stays at rest); then the reference restarts beside the vehicle and the
    tracker's own rate is applied. Rows: t, x, y, vx, a, delta, released."""
    k = FleetKernel(P, P, COSIM_TP, LIM)
    x = np.array([[0.0, LATERAL0_M, 0.0, 0.0, 0.0, 0.0]])
    u = np.array([[a0, delta0]])
    T, n_hold = COSIM_TP.horizon, round(HOLD_S / DT_S)
    rows = []
    for i in range(n_hold + round(RELEASE_S / DT_S)):
        t = i * DT_S
        if i < n_hold:
            R = np.array([[REF_SPEED_MPS * (t + T), 0.0]])
            Rd = np.array([[REF_SPEED_MPS, 0.0]])
        else:
            R, Rd = release_reference(t + T - HOLD_S)
        udot = k.rates(x, u, R, Rd, DT_S).udot.copy()
        if i < n_hold:
            udot[0, 0] = min(udot[0, 0], -u[0, 0] / DT_S)  # the filter: a <= 0
        udot = k.limit(u, udot, DT_S)
        x, u = k.advance(x, u, udot, DT_S)
        rows.append((t + DT_S, x[0, 0], x[0, 1], x[0, IVX], u[0, 0], u[0, 1], i >= n_hold))
    return np.array(rows)


def test_steering_held_at_rest_unwinds_and_the_release_does_not_swing() -> None:
    # wound to the limit towards the path, as N_S_0.9 in the four_way run
    log = held_then_released(delta0=-LIM.delta_max, a0=LIM.a_min)
    held, released = log[:, 6] == 0, log[:, 6] == 1
    assert np.max(np.abs(log[held, 3])) < AT_REST_MPS  # the stand-in filter did hold it
    late = held & (log[:, 0] > SETTLE_S)
    assert np.max(np.abs(log[late, 5])) < HELD_DELTA_TOL_RAD
    y = log[released, 2]
    assert -np.min(y) < OVERSHOOT_TOL_M  # does not swing across the path
    assert np.max(np.abs(y)) < LATERAL0_M + EXCURSION_TOL_M
    assert log[-1, 3] == pytest.approx(REF_SPEED_MPS, rel=0.01)  # and it did go


def test_brake_does_not_wind_up_at_rest_with_the_reference_just_behind() -> None:
    # N_S_0.11: stopped 5 mm past its stationary reference; the old law integrated
    # the unreachable residual to a = a_min.
    psi = 0.3
    heading = np.array([[math.cos(psi), math.sin(psi)]])
    k = FleetKernel(P, P, COSIM_TP, LIM)
    x, u = np.array([[0.0, 0.0, psi, 0.0, 0.0, 0.0]]), np.zeros((1, 2))
    behind = -0.005 * heading
    n = round(BRAKE_SETTLE_S / DT_S)
    for _ in range(n):
        res = k.step(x, u, behind, np.zeros((1, 2)), DT_S)
        x, u = res.X, res.U
        assert x[0, IVX] == 0.0
    np.testing.assert_array_equal(x[0, :3], [0.0, 0.0, psi])
    assert u[0, 0] == pytest.approx(HOLD_ACCEL_MPS2, abs=BRAKE_HOLD_TOL_MPS2)
    # a brake already wound to a_min relaxes to the holding value
    u = np.array([[LIM.a_min, 0.0]])
    for _ in range(n):
        res = k.step(x, u, behind, np.zeros((1, 2)), DT_S)
        x, u = res.X, res.U
    assert x[0, IVX] == 0.0
    assert u[0, 0] == pytest.approx(HOLD_ACCEL_MPS2, abs=BRAKE_HOLD_TOL_MPS2)


def test_starting_from_a_held_brake_is_not_slowed() -> None:
    # at rest the hold only ever raises the acceleration rate
    x = np.array([0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
    for a in (LIM.a_min, HOLD_ACCEL_MPS2, 0.0, 1.0):
        for ra in (-20.0, -1.0, 0.0, 5.0, 30.0):
            out = laws.standstill_rate(x, np.array([a, 0.0]), np.array([ra, 0.0]), P)
            assert out[0] >= ra
            if ra > 0.0 and a <= HOLD_ACCEL_MPS2:
                assert out[0] >= ra  # the NR's start is passed through or raised


@pytest.mark.parametrize("v", [UNCHANGED_SPEED_MPS, 2.0, 10.0])
def test_law_untouched_above_the_low_speed_blend(v: float) -> None:
    x = np.array([0.0, 0.0, 0.0, v, 0.0, 0.0])
    u, udot = np.array([-5.0, 0.3]), np.array([-7.0, 0.4])
    assert v >= max(P.v_blend_low, HOLD_SPEED_MPS)
    np.testing.assert_array_equal(laws.standstill_rate(x, u, udot, P), udot)


def test_weights_are_continuous_in_speed() -> None:
    # no jump of the rate anywhere in speed: the largest step between neighbouring
    # speeds shrinks with the speed step (the input itself is integrated anyway)
    u, udot = np.array([-4.0, 0.3]), np.array([-7.0, 0.4])

    def largest_jump(n: int) -> float:
        vs = np.linspace(0.0, 1.5 * P.v_blend_low, n)
        out = np.array(
            [laws.standstill_rate(np.array([0, 0, 0, v, 0, 0.0]), u, udot, P) for v in vs]
        )
        return float(np.max(np.abs(np.diff(out, axis=0))))

    assert largest_jump(4001) < CONTINUITY_RATIO * largest_jump(2001)
    at_rest = laws.standstill_rate(np.zeros(6), u, udot, P)
    np.testing.assert_allclose(
        at_rest, [(HOLD_ACCEL_MPS2 - u[0]) / HOLD_TAU_S, -u[1] / STEER_HOLD_TAU_S]
    )


@pytest.mark.parametrize("law", list(Law), ids=lambda v: v.name.lower())
def test_kernel_applies_the_same_standstill_rate(law: Law) -> None:
    tp = TrackerParams(law=law, horizon=0.3, alpha=20.0)
    k = FleetKernel(P, P, tp, LIM)
    rng = np.random.default_rng(5)
    for v in (0.0, 0.05, HOLD_SPEED_MPS, 0.5, 0.99, 1.5):
        x = np.array([rng.normal(), rng.normal(), 0.2, v, 0.0, 0.0])
        u = np.array([rng.uniform(-6, 3), rng.uniform(-0.5, 0.5)])
        r = x[:2] + rng.normal(0.0, 0.3, 2)
        ref, _ = laws.nominal_rate(x, u, r, np.zeros(2), P, tp, LIM, DT_S)
        out = k.rates(x[None], u[None], r[None], np.zeros((1, 2)), DT_S).udot[0]
        np.testing.assert_allclose(out, ref, rtol=RATE_TOL, atol=RATE_TOL)
