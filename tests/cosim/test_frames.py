"""cosim.sumo.frames: SUMO front bumper / degrees from north <-> reference point / psi."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from cosim.sumo.frames import (
    front_to_reference,
    heading_to_sumo_angle,
    reference_pose_to_sumo,
    reference_to_front,
    sumo_angle_to_heading,
    sumo_pose_to_reference,
    wrap_360,
    wrap_pi,
)

ANGLE_TOL_RAD = 1e-12
ANGLE_TOL_DEG = 1e-9
POSITION_TOL_M = 1e-9
FRONT_OFFSET_M = 2.4  # half of the scenarios' 4.8 m vehicle length
COORD_LIMIT_M = 1e4  # networks are at most a few km across
ANGLE_LIMIT_DEG = 1e4  # SUMO angles outside [0, 360) must still convert
HEADING_LIMIT_RAD = 100.0

# (SUMO angle [deg], psi [rad]) for the compass points and the diagonals.
COMPASS = [
    (0.0, math.pi / 2),  # north
    (45.0, math.pi / 4),  # north-east
    (90.0, 0.0),  # east
    (135.0, -math.pi / 4),  # south-east
    (180.0, -math.pi / 2),  # south
    (225.0, -3 * math.pi / 4),  # south-west
    (270.0, math.pi),  # west: +pi, not -pi, in (-pi, pi]
    (315.0, 3 * math.pi / 4),  # north-west
]

coords = st.floats(-COORD_LIMIT_M, COORD_LIMIT_M, allow_nan=False)
sumo_angles = st.floats(-ANGLE_LIMIT_DEG, ANGLE_LIMIT_DEG, allow_nan=False)
headings = st.floats(-HEADING_LIMIT_RAD, HEADING_LIMIT_RAD, allow_nan=False)
offsets = st.floats(0.0, 10.0, allow_nan=False)


def angle_diff_rad(a: float, b: float) -> float:
    """Smallest absolute difference of two angles [rad]."""
    return abs(math.remainder(a - b, 2 * math.pi))


def angle_diff_deg(a: float, b: float) -> float:
    """Smallest absolute difference of two angles [deg]."""
    return abs(math.remainder(a - b, 360.0))


@pytest.mark.parametrize(("angle_deg", "psi"), COMPASS)
def test_compass_points(angle_deg: float, psi: float) -> None:
    assert sumo_angle_to_heading(angle_deg) == pytest.approx(psi, abs=ANGLE_TOL_RAD)
    assert heading_to_sumo_angle(psi) == pytest.approx(angle_deg, abs=ANGLE_TOL_DEG)


def test_vectorised_matches_scalar() -> None:
    angles = np.array([a for a, _ in COMPASS])
    expected = np.array([p for _, p in COMPASS])
    got = sumo_angle_to_heading(angles)
    assert isinstance(got, np.ndarray) and got.shape == angles.shape
    np.testing.assert_allclose(got, expected, atol=ANGLE_TOL_RAD)
    back = heading_to_sumo_angle(expected)
    assert isinstance(back, np.ndarray)
    np.testing.assert_allclose(back, angles, atol=ANGLE_TOL_DEG)


def test_scalar_in_gives_float_out() -> None:
    assert type(sumo_angle_to_heading(90)) is float
    assert type(heading_to_sumo_angle(0.0)) is float
    x, y = front_to_reference(1.0, 2.0, 0.0, FRONT_OFFSET_M)
    assert type(x) is float and type(y) is float


@pytest.mark.parametrize(
    ("angle_deg", "psi"),
    [
        (360.0, math.pi / 2),  # a full turn is north again
        (-90.0, math.pi),  # = 270: west
        (450.0, 0.0),  # = 90: east
        (-1e-15, math.pi / 2),  # just below 0 deg is north, not out of range
        # clockwise degrees decrease psi: just before west is just above -pi ...
        (270.0 - 1e-9, -math.pi + math.radians(1e-9)),
        # ... and just past west wraps to just below +pi
        (270.0 + 1e-9, math.pi - math.radians(1e-9)),
    ],
)
def test_wrap_around_in_degrees(angle_deg: float, psi: float) -> None:
    got = sumo_angle_to_heading(angle_deg)
    assert -math.pi < got <= math.pi
    assert got == pytest.approx(psi, abs=ANGLE_TOL_RAD)


@pytest.mark.parametrize(
    ("psi", "angle_deg"),
    [
        (math.pi, 270.0),
        (-math.pi, 270.0),  # -pi and +pi are both west
        (math.pi / 2 + 1e-15, 0.0),  # just past north: 0, never 360
        (2 * math.pi, 90.0),
        (-5 * math.pi / 2, 180.0),
    ],
)
def test_wrap_around_in_radians(psi: float, angle_deg: float) -> None:
    got = heading_to_sumo_angle(psi)
    assert 0.0 <= got < 360.0
    assert angle_diff_deg(got, angle_deg) <= ANGLE_TOL_DEG


def test_wrap_helpers_at_the_boundaries() -> None:
    assert wrap_pi(-math.pi) == math.pi
    assert wrap_pi(math.pi) == math.pi
    assert wrap_pi(-1e-300) == pytest.approx(0.0, abs=ANGLE_TOL_RAD)
    just_past_pi = math.nextafter(math.pi, 4.0)  # np.mod would give -pi here
    assert -math.pi < wrap_pi(just_past_pi) <= math.pi
    assert wrap_360(360.0) == 0.0
    assert wrap_360(-1e-15) < 360.0  # np.mod would round this up to 360
    assert wrap_360(-90.0) == 270.0


@pytest.mark.parametrize(("angle_deg", "psi"), COMPASS)
def test_reference_point_is_behind_the_front_bumper(angle_deg: float, psi: float) -> None:
    x_front, y_front = 10.0, -20.0
    x, y, got_psi = sumo_pose_to_reference(x_front, y_front, angle_deg, FRONT_OFFSET_M)
    assert got_psi == pytest.approx(psi, abs=ANGLE_TOL_RAD)
    # The vector from the reference point to the front bumper points along the heading.
    forward = np.array([x_front - x, y_front - y])
    assert np.linalg.norm(forward) == pytest.approx(FRONT_OFFSET_M, abs=POSITION_TOL_M)
    np.testing.assert_allclose(
        forward / FRONT_OFFSET_M, [math.cos(psi), math.sin(psi)], atol=POSITION_TOL_M
    )


def test_known_pose_heading_north() -> None:
    # A vehicle heading north with its front bumper at (0, 10) has its centre at (0, 7.6).
    x, y, psi = sumo_pose_to_reference(0.0, 10.0, 0.0, FRONT_OFFSET_M)
    assert (x, y) == pytest.approx((0.0, 10.0 - FRONT_OFFSET_M), abs=POSITION_TOL_M)
    assert psi == pytest.approx(math.pi / 2, abs=ANGLE_TOL_RAD)
    x_front, y_front, angle = reference_pose_to_sumo(x, y, psi, FRONT_OFFSET_M)
    assert (x_front, y_front) == pytest.approx((0.0, 10.0), abs=POSITION_TOL_M)
    assert angle_diff_deg(angle, 0.0) <= ANGLE_TOL_DEG


def test_broadcast_offsets_and_arrays() -> None:
    x_front = np.array([0.0, 5.0, -3.0])
    y_front = np.array([1.0, 2.0, 3.0])
    angle = np.array([90.0, 180.0, 270.0])
    offset = np.array([1.0, 2.0, 3.0])
    x, y, psi = sumo_pose_to_reference(x_front, y_front, angle, offset)
    np.testing.assert_allclose(x, [-1.0, 5.0, 0.0], atol=POSITION_TOL_M)
    np.testing.assert_allclose(y, [1.0, 4.0, 3.0], atol=POSITION_TOL_M)
    np.testing.assert_allclose(psi, [0.0, -math.pi / 2, math.pi], atol=ANGLE_TOL_RAD)


@given(sumo_angles)
def test_round_trip_from_sumo_angle(angle_deg: float) -> None:
    psi = sumo_angle_to_heading(angle_deg)
    assert -math.pi < psi <= math.pi
    back = heading_to_sumo_angle(psi)
    assert 0.0 <= back < 360.0
    assert angle_diff_deg(back, angle_deg) <= ANGLE_TOL_DEG


@given(headings)
def test_round_trip_from_heading(psi: float) -> None:
    angle = heading_to_sumo_angle(psi)
    assert 0.0 <= angle < 360.0
    back = sumo_angle_to_heading(angle)
    assert -math.pi < back <= math.pi
    assert angle_diff_rad(back, psi) <= ANGLE_TOL_RAD


@given(coords, coords, sumo_angles, offsets)
def test_pose_round_trip_from_sumo(x_f: float, y_f: float, angle: float, offset: float) -> None:
    x, y, psi = sumo_pose_to_reference(x_f, y_f, angle, offset)
    x_f2, y_f2, angle2 = reference_pose_to_sumo(x, y, psi, offset)
    assert math.hypot(x_f2 - x_f, y_f2 - y_f) <= POSITION_TOL_M
    assert angle_diff_deg(angle2, angle) <= ANGLE_TOL_DEG


@given(coords, coords, headings, offsets)
def test_pose_round_trip_from_reference(x: float, y: float, psi: float, offset: float) -> None:
    x_f, y_f, angle = reference_pose_to_sumo(x, y, psi, offset)
    assert math.hypot(x_f - x, y_f - y) == pytest.approx(offset, abs=POSITION_TOL_M)
    x2, y2, psi2 = sumo_pose_to_reference(x_f, y_f, angle, offset)
    assert math.hypot(x2 - x, y2 - y) <= POSITION_TOL_M
    assert angle_diff_rad(psi2, psi) <= ANGLE_TOL_RAD


@given(coords, coords, headings, offsets)
def test_front_and_reference_are_inverse(x: float, y: float, psi: float, offset: float) -> None:
    x_f, y_f = reference_to_front(x, y, psi, offset)
    x2, y2 = front_to_reference(x_f, y_f, psi, offset)
    assert math.hypot(x2 - x, y2 - y) <= POSITION_TOL_M


def test_an_array_call_gives_the_bits_of_one_call_per_vehicle() -> None:
    """Breaks if converting many vehicles in one array call (the sim node's world
    snapshot does, for every SUMO-driven vehicle of a step) differs in any bit from
    one scalar call per vehicle, which is what the record was made with before: the
    frame functions must stay elementwise (no reduction, no length-dependent path)."""
    rng = np.random.default_rng(20)
    n = 2000
    xf, yf = rng.uniform(-500.0, 500.0, n), rng.uniform(-500.0, 500.0, n)
    angle = np.concatenate([rng.uniform(-720.0, 720.0, n - 4), [0.0, 90.0, 180.0, 359.999999]])
    offset = rng.choice([2.4, 0.5 * 4.8, 6.0], n)
    x, y, psi = sumo_pose_to_reference(xf, yf, angle, offset)
    prev = psi + rng.uniform(-0.3, 0.3, n)
    wrapped = wrap_pi(psi - prev)
    for i in range(0, n, 7):
        one = sumo_pose_to_reference(float(xf[i]), float(yf[i]), float(angle[i]), float(offset[i]))
        assert (x[i], y[i], psi[i]) == one  # exact
        assert wrapped[i] == wrap_pi(one[2] - float(prev[i]))
