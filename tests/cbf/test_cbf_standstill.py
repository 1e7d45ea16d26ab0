"""Standstill rule: a car at rest on its brakes inside the barrier HOLDs, never INFEASIBLE.

Two cars stopped 5.07 m apart (inside d_min + margin = 5.1 m, outside d_min) is
what every closed-loop deadlock ends in. Before the rule the row of each car was
``0 . v >= b > 0`` (no authority at rest) and the QP infeasible.
"""

from __future__ import annotations

import numpy as np
import pytest

from cbf import FilterParams, FilterStatus, SafetyFilter

GAP_INSIDE_M = 5.07  # inside d_min + margin (5.1 m), outside d_min (5 m)
BRAKE_MPS2 = -2.0  # the parked cars' acceleration command
PUSH_MPS3 = 30.0  # the tracker's saturated nominal jerk (it wants to catch up)
ROLL_MPS = 0.05  # below the default standstill_speed (0.1 m/s)
RATE_TOL = 1e-9  # [m/s^3]


def parked(gap=GAP_INSIDE_M, speed0=0.0, heading1=np.pi):
    """Car 0 at the origin facing +x, car 1 ahead of it at ``gap`` [m]."""
    X = np.array([[0.0, 0.0, 0.0, speed0, 0.0, 0.0], [gap, 0.0, heading1, 0.0, 0.0, 0.0]])
    U = np.full((2, 2), 0.0)
    U[:, 0] = BRAKE_MPS2
    Phi = np.array([[PUSH_MPS3, 0.0], [PUSH_MPS3, 0.0]])
    return X, U, Phi


@pytest.mark.parametrize("backend", ["fast", "reference"])
def test_two_cars_at_rest_inside_the_barrier_hold_and_are_not_infeasible(backend):
    X, U, Phi = parked()
    res = SafetyFilter(backend=backend).filter(X, U, Phi)
    assert list(res.status) == [FilterStatus.HOLD, FilterStatus.HOLD]
    assert res.count(FilterStatus.INFEASIBLE) == 0 and np.all(res.slack == 0.0)
    gamma = FilterParams().gamma_input
    # the hold row adot <= -gamma a: the brake is released at most asymptotically,
    # a never crosses 0, so neither car starts rolling towards the other
    assert np.all(res.udot[:, 0] <= -gamma * U[:, 0] + RATE_TOL)
    assert np.all(res.udot[:, 0] < PUSH_MPS3)
    assert np.all(res.udot[:, 1] == 0.0)


def test_holding_keeps_the_command_below_zero_over_many_steps():
    X, U, Phi = parked()
    flt = SafetyFilter()
    dt = 0.01
    for _ in range(500):
        res = flt.filter(X, U, Phi)
        U = U + dt * res.udot
        assert np.all(res.status == FilterStatus.HOLD)
    assert np.all(U[:, 0] < 0.0)


def test_a_car_whose_neighbour_is_behind_may_drive_off():
    X, U, Phi = parked(heading1=0.0)  # car 1 faces away: car 0 is behind it
    res = SafetyFilter().filter(X, U, Phi)
    # car 1 (ahead, driving off opens the gap): row neutral, nominal passes
    assert res.status[1] == FilterStatus.HOLD
    np.testing.assert_allclose(res.udot[1], Phi[1] + res.v[1])
    assert res.udot[1, 0] == pytest.approx(min(PUSH_MPS3, 10.0 * (3.0 - BRAKE_MPS2)))
    # car 0 (behind, driving off closes the gap): held
    assert res.udot[0, 0] <= -FilterParams().gamma_input * BRAKE_MPS2 + RATE_TOL


def test_a_car_still_rolling_inside_the_barrier_brakes():
    X, U, Phi = parked(speed0=ROLL_MPS)
    res = SafetyFilter().filter(X, U, Phi)
    assert res.status[0] == FilterStatus.HOLD
    a_hold = 0.5 * FilterParams().bounds.a_min  # brake towards a_min / 2
    expected = max(-30.0, -FilterParams().gamma_input * (BRAKE_MPS2 - a_hold))
    assert res.udot[0, 0] == pytest.approx(expected, abs=RATE_TOL)


def test_outside_the_barrier_a_parked_car_is_free():
    X, U, Phi = parked(gap=8.0)
    res = SafetyFilter().filter(X, U, Phi)
    assert np.all(res.status == FilterStatus.INACTIVE)
    np.testing.assert_array_equal(res.udot, Phi)


def test_without_the_standstill_band_the_inside_rule_still_brakes():
    """standstill_speed = 0: the moving model for a car rolling at 0.05 m/s.

    Its braking (a = -2 m/s^2) counts as separation in the moving model although
    the car will stop, not reverse. This blind spot let the head-on pair creep
    below 5 m in a long run; it used to be closed only by the band (the test then
    asserted INACTIVE here). The inside rule now closes it without the band: the
    pair is inside d_min + margin and forward motion closes the gap, so the car
    brakes towards a_min / 2 whatever the band says.
    """
    X, U, Phi = parked(speed0=ROLL_MPS)
    Phi[0, 0] = 0.0
    res = SafetyFilter(FilterParams(standstill_speed=0.0)).filter(X, U, Phi)
    assert res.udot[0, 0] < 0.0
    banded = SafetyFilter().filter(X, U, Phi)
    assert banded.status[0] == FilterStatus.HOLD and banded.udot[0, 0] < 0.0
