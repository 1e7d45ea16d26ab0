"""The crossing speed of a movement: lane speed, lateral acceleration and yaw rate caps."""

from __future__ import annotations

import math
import re
from dataclasses import replace

import pytest

from planner.errors import ParameterError
from planner.parameters import PlannerParams
from planner.routes import build_route

SPEED_TOL = 1e-9  # m/s: the caps are closed-form
RIGHT = "S2C_0>C2E_0"  # radius about 9.7 m on four_way
LEFT = "S2C_1>C2W_1"  # about 13.2 m
THROUGH = "S2C_0>C2N_0"


def _route(geometry, params: PlannerParams, movement_id: str):
    return build_route(geometry.movement(movement_id), geometry, params)


def _kappa(geometry, params: PlannerParams, movement_id: str) -> float:
    """Largest curvature [1/m] the lateral-acceleration cap used, from that cap alone."""
    alone = replace(params, v_max=100.0, yaw_rate_max=0.0)
    return params.lateral_accel_max / _route(geometry, alone, movement_id).v_cross ** 2


def test_yaw_rate_caps_the_tight_turn_and_not_the_wide_one(geometry) -> None:
    """With the shipped caps (5.5 m/s^2, 0.64 rad/s) the right turn is held by its yaw
    rate more than 1 m/s below its lateral-acceleration speed, the left turn (larger
    radius) within 0.2 m/s of it, a straight movement by neither. Fails if the yaw cap is
    dropped (the right turn would cross at sqrt(5.5 / kappa) = 7.3 m/s, where the filter
    brakes it: docs/efficiency.md) or taken as a lateral acceleration."""
    params = replace(PlannerParams(), lateral_accel_max=5.5, yaw_rate_max=0.64)
    k_right, k_left = _kappa(geometry, params, RIGHT), _kappa(geometry, params, LEFT)
    assert k_right > k_left > 0.0
    right = _route(geometry, params, RIGHT).v_cross
    left = _route(geometry, params, LEFT).v_cross
    assert right == pytest.approx(0.64 / k_right, abs=SPEED_TOL)
    assert right < math.sqrt(5.5 / k_right) - 1.0
    assert left == pytest.approx(min(math.sqrt(5.5 / k_left), 0.64 / k_left), abs=SPEED_TOL)
    assert math.sqrt(5.5 / k_left) - 0.2 < left < geometry.movement(LEFT).junction_speed
    assert _route(geometry, params, THROUGH).v_cross == pytest.approx(params.v_max)


def test_no_yaw_cap_when_zero(geometry) -> None:
    params = replace(PlannerParams(), lateral_accel_max=5.5, yaw_rate_max=0.0)
    k_right = _kappa(geometry, params, RIGHT)
    right = _route(geometry, params, RIGHT).v_cross
    assert right == pytest.approx(math.sqrt(5.5 / k_right), abs=SPEED_TOL)


@pytest.mark.parametrize("value", [-0.1, math.inf, math.nan])
def test_yaw_rate_max_is_validated(value: float) -> None:
    with pytest.raises(ParameterError, match=re.escape("PlannerParams.yaw_rate_max")):
        PlannerParams(yaw_rate_max=value)
