"""planner._spline against scipy, and planner.path against its former scipy implementation.

planner._spline replaces ``scipy.interpolate.CubicSpline`` and
``scipy.ndimage.gaussian_filter1d`` so that the planner no longer imports scipy; it
follows scipy's formulation, so the two agree to rounding. scipy stays a dependency
of the project, and these tests use it as the reference.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from scipy.interpolate import CubicSpline
from scipy.ndimage import gaussian_filter1d

from cosim.sumo.junction import read_junction
from planner._spline import cubic_spline, evaluate_spline, gaussian_filter_nearest
from planner.geometry import polyline_lengths
from planner.parameters import PlannerParams
from planner.path import smooth_path

SCIPY_TOL = 1e-12  # relative to the scale of the compared quantity (rounding: ~1e-15)
SCENARIOS = Path(__file__).resolve().parents[2] / "sumo_scenarios"
NETWORKS = ("four_way", "four_way_dense", "four_way_mixed")
BOUNDARIES = ("natural", "clamped", "natural-clamped", "clamped-natural")


def random_knots(rng: np.random.Generator, n: int) -> np.ndarray:
    """Uneven breaks: steps log-uniform in [0.05, 20] (the refit mixes 0.5 m and 20 m)."""
    return np.concatenate(([rng.uniform(-10.0, 10.0)], np.exp(rng.uniform(-3.0, 3.0, n - 1))))


def spline_pair(
    x: np.ndarray, y: np.ndarray, boundary: str, start: np.ndarray, end: np.ndarray
) -> tuple[tuple[np.ndarray, np.ndarray], CubicSpline]:
    """Ours and scipy's spline through ``(x, y)`` with the named end conditions."""
    start_kind, _, end_kind = boundary.partition("-")
    end_kind = end_kind or start_kind
    ours = cubic_spline(
        x,
        y,
        start_slope=start if start_kind == "clamped" else None,
        end_slope=end if end_kind == "clamped" else None,
    )
    bc = tuple(
        (1, slope) if kind == "clamped" else "natural"
        for kind, slope in ((start_kind, start), (end_kind, end))
    )
    return ours, CubicSpline(x, y, bc_type=bc)


def assert_same_spline(ours: tuple[np.ndarray, np.ndarray], reference: CubicSpline) -> None:
    """Same breaks; values and derivatives 0-2 agree within SCIPY_TOL of their scale.

    The scale of derivative ``k >= 1`` is ``max |y^(k)| + max |y^(k-1)| / h_min``: a
    rounding error in the knot slopes, relative to their size, changes ``y''`` by about
    that over the shortest piece (scipy's pivoted LU and our Thomas sweep round
    differently; on the path-like curve ours is the closer to the exact solution).
    """
    breaks, coefficients = ours
    np.testing.assert_array_equal(breaks, reference.x)
    assert coefficients.shape == reference.c.shape
    span = breaks[-1] - breaks[0]
    shortest = np.diff(breaks).min()
    middles = np.linspace(breaks[0], breaks[-1], 997)
    outside = np.array([breaks[0] - 0.01 * span, breaks[-1] + 0.01 * span])
    x = np.concatenate((breaks, middles, outside))
    expected = [reference(x, order) for order in range(3)]
    for order in range(3):
        got = evaluate_spline(breaks, coefficients, x, order)
        assert got.shape == expected[order].shape
        scale = np.abs(expected[order]).max()
        if order:
            scale += np.abs(expected[order - 1]).max() / shortest
        assert np.abs(got - expected[order]).max() <= SCIPY_TOL * scale, f"derivative {order}"


@pytest.mark.parametrize("boundary", BOUNDARIES)
@pytest.mark.parametrize("n", [2, 3, 4, 7, 60])
@pytest.mark.parametrize("seed", range(5))
def test_cubic_spline_matches_scipy_on_random_data(boundary: str, n: int, seed: int) -> None:
    rng = np.random.default_rng(seed)
    x = np.cumsum(random_knots(rng, n))
    y = rng.normal(scale=10.0, size=(n, 2))
    start, end = rng.normal(size=2), rng.normal(size=2)
    ours, reference = spline_pair(x, y, boundary, start, end)
    assert_same_spline(ours, reference)


@pytest.mark.parametrize("boundary", ["natural", "clamped"])
def test_cubic_spline_matches_scipy_on_one_dimensional_values(boundary: str) -> None:
    rng = np.random.default_rng(7)
    x = np.cumsum(random_knots(rng, 25))
    y = rng.normal(size=25)
    ours, reference = spline_pair(x, y, boundary, np.array(0.3), np.array(-1.2))
    assert ours[1].shape == (4, 24)
    assert_same_spline(ours, reference)


def path_like_samples() -> tuple[np.ndarray, np.ndarray]:
    """Arc length and points of a straight, a 10 m-radius left turn and a straight.

    Knots every 0.5 m on the turn and every 20 m on the straights, as the refit picks.
    """
    radius = 10.0
    turn = 0.5 * np.pi * radius
    s = np.concatenate((np.arange(0.0, 60.0, 20.0), 60.0 + np.arange(0.0, turn, 0.5)))
    s = np.concatenate((s, 60.0 + turn + np.arange(0.0, 61.0, 20.0)))
    angle = np.clip(s - 60.0, 0.0, turn) / radius
    x = np.where(s < 60.0, s, 60.0 + radius * np.sin(angle))
    y = radius * (1.0 - np.cos(angle)) + np.maximum(s - 60.0 - turn, 0.0)
    return s, np.column_stack((x, y))


@pytest.mark.parametrize("boundary", ["natural", "clamped"])
def test_cubic_spline_matches_scipy_on_a_path_like_curve(boundary: str) -> None:
    s, points = path_like_samples()
    ours, reference = spline_pair(s, points, boundary, np.array([1.0, 0.0]), np.array([0.0, 1.0]))
    assert_same_spline(ours, reference)


def test_evaluate_spline_matches_scipy_ppoly_on_the_same_coefficients() -> None:
    rng = np.random.default_rng(11)
    x = np.cumsum(random_knots(rng, 40))
    reference = CubicSpline(x, rng.normal(size=(40, 2)))  # any coefficients will do
    points = rng.uniform(x[0] - 1.0, x[-1] + 1.0, size=(50, 3))
    for order in range(3):
        expected = reference(points, order)
        got = evaluate_spline(reference.x, reference.c, points, order)
        assert got.shape == (*points.shape, 2)
        assert np.abs(got - expected).max() <= SCIPY_TOL * np.abs(expected).max()


def test_cubic_spline_rejects_what_scipy_rejects() -> None:
    with pytest.raises(ValueError, match="strictly increasing"):
        cubic_spline([0.0, 1.0, 1.0], np.zeros((3, 2)))
    with pytest.raises(ValueError, match="n >= 2"):
        cubic_spline([0.0], np.zeros((1, 2)))
    with pytest.raises(ValueError, match="finite"):
        cubic_spline([0.0, 1.0], [0.0, np.nan])
    with pytest.raises(ValueError, match="start_slope"):
        cubic_spline([0.0, 1.0], np.zeros((2, 2)), start_slope=[1.0])


@pytest.mark.parametrize(
    ("n", "sigma"), [(1, 0.7), (5, 4.0), (30, 0.2), (30, 2.5), (200, 8.0), (57, 13.3)]
)
def test_gaussian_filter_matches_scipy(n: int, sigma: float) -> None:
    rng = np.random.default_rng(n)
    values = np.cumsum(rng.normal(size=(n, 2)), axis=0) + 50.0
    expected = gaussian_filter1d(values, sigma, axis=0, mode="nearest")
    got = gaussian_filter_nearest(values, sigma)
    assert got.shape == expected.shape
    assert np.abs(got - expected).max() <= SCIPY_TOL * np.abs(expected).max()
    one_column = gaussian_filter_nearest(values[:, 0], sigma)
    assert np.abs(one_column - expected[:, 0]).max() <= SCIPY_TOL * np.abs(expected).max()


def scipy_smooth_path(
    polyline: np.ndarray,
    smoothing_length: float = 4.0,
    sample_spacing: float = 0.5,
    straight_knot_spacing: float = 20.0,
    curvature_threshold: float = 1e-3,
) -> tuple[np.ndarray, np.ndarray]:
    """``planner.path.smooth_path`` as it was with scipy: breaks and coefficients.

    A frozen copy of the construction before planner._spline replaced scipy (input
    validation left out); a deliberate change to the construction must update it.
    """
    points = np.asarray(polyline, dtype=np.float64)
    cumulative = polyline_lengths(points)
    keep = np.concatenate(([True], np.diff(cumulative) > 1e-9))
    points, cumulative = points[keep], cumulative[keep]
    total = cumulative[-1]
    count = max(4, int(np.ceil(total / sample_spacing)) + 1)
    u = np.linspace(0.0, total, count)
    xy = np.column_stack([np.interp(u, cumulative, points[:, k]) for k in range(2)])
    sigma = 0.5 * smoothing_length / (total / (count - 1))
    pad = int(np.ceil(4.0 * sigma)) + 1
    start_dir = (points[1] - points[0]) / np.hypot(*(points[1] - points[0]))
    end_dir = (points[-1] - points[-2]) / np.hypot(*(points[-1] - points[-2]))
    step = total / (count - 1)
    before = xy[0] - start_dir * step * np.arange(pad, 0, -1)[:, None]
    after = xy[-1] + end_dir * step * np.arange(1, pad + 1)[:, None]
    padded = np.concatenate((before, xy, after))
    smoothed = gaussian_filter1d(padded, sigma, axis=0, mode="nearest")[pad:-pad]
    chord = polyline_lengths(smoothed)
    spline = CubicSpline(chord, smoothed, bc_type="natural")
    fine = np.linspace(0.0, chord[-1], 4 * count)
    speed = np.hypot(*spline(fine, 1).T)
    arc = np.concatenate(([0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(fine))))
    arc_at_samples = np.interp(chord, fine, arc)
    d1 = spline(chord, 1)
    d2 = spline(chord, 2)
    kappa = np.abs(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0]) / np.hypot(*d1.T) ** 3
    curved = kappa > curvature_threshold
    dense = np.zeros(count, dtype=bool)
    if np.any(curved):
        reach = int(np.ceil(3.0 * smoothing_length / step))
        for hot in np.flatnonzero(curved):
            dense[max(0, hot - reach) : hot + reach + 1] = True
    chosen = [0]
    for index in range(1, count - 1):
        spacing = sample_spacing if dense[index] else straight_knot_spacing
        if dense[index] or arc_at_samples[index] - arc_at_samples[chosen[-1]] >= spacing - 1e-9:
            chosen.append(index)
    chosen.append(count - 1)
    knots = np.array(chosen)
    start_tangent = d1[0] / np.hypot(*d1[0])
    end_tangent = d1[-1] / np.hypot(*d1[-1])
    refit = CubicSpline(
        arc_at_samples[knots],
        smoothed[knots],
        bc_type=((1, start_tangent), (1, end_tangent)),
    )
    return refit.x, refit.c


def assert_same_path(polyline: np.ndarray, params: PlannerParams) -> None:
    """smooth_path equals its scipy version: same knots, geometry within SCIPY_TOL."""
    options = {"smoothing_length": params.smoothing_length, "sample_spacing": params.sample_spacing}
    path = smooth_path(polyline, **options)
    breaks, coefficients = scipy_smooth_path(polyline, **options)
    assert path.breaks.shape == breaks.shape  # the same knots were chosen
    length = breaks[-1] - breaks[0]
    assert np.abs(path.breaks - breaks).max() <= SCIPY_TOL * length
    # Stop short of the end: beyond breaks[-1] second_derivative is 0, and the two
    # ends may differ by a rounding error.
    s = np.linspace(0.0, min(path.length, length) * (1.0 - 1e-9), 5001)
    points = evaluate_spline(breaks, coefficients, s, 0)
    assert np.abs(path.point(s) - points).max() <= SCIPY_TOL * np.abs(points).max()
    tangent = evaluate_spline(breaks, coefficients, s, 1)
    assert np.abs(path.tangent(s) - tangent).max() <= SCIPY_TOL  # |r'| ~ 1
    second = evaluate_spline(breaks, coefficients, s, 2)
    curvature_scale = max(np.abs(second).max(), 1.0 / params.smoothing_length)  # [1/m]
    assert np.abs(path.second_derivative(s) - second).max() <= SCIPY_TOL * curvature_scale


@pytest.mark.parametrize("network", NETWORKS)
def test_smooth_path_equals_its_scipy_version_on_every_movement(network: str) -> None:
    net = SCENARIOS / network / f"{network}.net.xml"
    geometry = read_junction(net, "C", vehicle_width=1.8, lateral_margin=0.4)
    assert geometry.movements
    for movement in geometry.movements:
        assert_same_path(movement.polyline(), PlannerParams())


@pytest.mark.parametrize(
    "polyline",
    [
        [[0.0, 0.0], [0.6, 0.0]],  # 4 samples, 2 knots
        [[0.0, 0.0], [3.0, 1.0]],
        [[0.0, 0.0], [15.0, 0.0], [15.0, 15.0]],  # a right-angled corner
        [[0.0, 0.0], [30.0, 0.0], [40.0, 10.0], [40.0, 40.0], [70.0, 45.0]],
    ],
    ids=["tiny", "short", "corner", "s-bend"],
)
def test_smooth_path_equals_its_scipy_version_on_synthetic_polylines(polyline) -> None:
    assert_same_path(np.array(polyline), PlannerParams())
