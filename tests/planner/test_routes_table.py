"""The raw-to-smooth arc-length table of a route, computed for all raw points at once.

Issue 20, start-up: ``_raw_to_smooth`` was a Python loop calling ``np.hypot`` on the
401 samples of each raw point's window, 2.7 s of a profiled start-up (16 routes of
about 1000 raw points in four_way). :func:`reference` is that loop, kept here; the
table must be its table bit for bit, on every shipped junction and on shapes that make
the window matter (a hairpin whose other leg is nearer than the point's own part, a
lane shape longer than its smooth path, a straight line where samples tie).
"""

from __future__ import annotations

from dataclasses import dataclass
from types import SimpleNamespace

import numpy as np
import pytest

from cosim.runtime.junctions import scenario_junction
from cosim.scenario.loader import available_scenarios, load_scenario
from planner.geometry import polyline_lengths
from planner.path import SmoothPath, smooth_path
from planner.routes import MovementRoute, _raw_to_smooth


def reference(movement, path: SmoothPath) -> tuple[np.ndarray, np.ndarray]:
    """The per-point loop ``_raw_to_smooth`` was (planner/routes.py before issue 20)."""
    polyline = movement.polyline()
    cumulative = polyline_lengths(polyline)
    raw = np.arange(0.0, cumulative[-1], 0.5)
    raw = np.append(raw, cumulative[-1])
    points = np.column_stack([np.interp(raw, cumulative, polyline[:, k]) for k in range(2)])
    dense = np.arange(0.0, path.length + 0.05, 0.05)
    dense_points = path.point(dense)
    smooth = np.empty_like(raw)
    window = round(10.0 / 0.05)
    for k, (s_raw, point) in enumerate(zip(raw, points, strict=True)):
        centre = round(s_raw / 0.05)
        low, high = max(0, centre - window), min(dense.size, centre + window + 1)
        distance = np.hypot(*(dense_points[low:high] - point).T)
        smooth[k] = dense[low + int(np.argmin(distance))]
    return raw, np.maximum.accumulate(smooth)


@dataclass(frozen=True)
class Shape:
    """What ``_raw_to_smooth`` reads of a movement: its id and its lane-shape polyline."""

    id: str
    points: np.ndarray

    def polyline(self) -> np.ndarray:
        return self.points


def assert_same(movement, path: SmoothPath) -> None:
    raw, smooth = _raw_to_smooth(movement, path)
    raw_ref, smooth_ref = reference(movement, path)
    assert raw.dtype == raw_ref.dtype and smooth.dtype == smooth_ref.dtype
    np.testing.assert_array_equal(raw, raw_ref)
    mismatch = np.flatnonzero(smooth != smooth_ref)
    assert mismatch.size == 0, (
        f"{movement.id}: {mismatch.size} of {smooth.size} entries differ, first at raw "
        f"{raw[mismatch[0]]} m: {smooth[mismatch[0]]!r} against {smooth_ref[mismatch[0]]!r}"
    )


def junctions():
    """The first controlled junction of each shipped scenario (the others are alike)."""
    for name in available_scenarios():
        scenario = load_scenario(name)
        junction = scenario.control_zone.ids[0]
        yield pytest.param(scenario, junction, id=f"{name}-{junction}")


@pytest.mark.parametrize(("scenario", "junction"), list(junctions()))
def test_every_movement_of_the_shipped_junctions_gets_the_loops_table(scenario, junction):
    p = scenario.planner
    geometry = scenario_junction(scenario, junction)
    for movement in geometry.movements:
        path = smooth_path(
            movement.polyline(),
            smoothing_length=p.smoothing_length,
            sample_spacing=p.sample_spacing,
        )
        assert_same(movement, path)


def hairpin(radius: float) -> np.ndarray:
    """30 m in, a half circle of ``radius``, 30 m back beside the way in."""
    theta = np.linspace(-np.pi / 2, np.pi / 2, 40)
    arc = np.column_stack([30.0 + radius * np.cos(theta), radius * np.sin(theta)])
    return np.vstack([[[0.0, -radius]], arc, [[0.0, radius]]])


@pytest.mark.parametrize(
    ("name", "points", "smoothing"),
    [
        ("hairpin r=1.5 m: the other leg inside the window", hairpin(1.5), 2.0),
        ("hairpin r=0.4 m, strongly smoothed: shape longer than path", hairpin(0.4), 4.0),
        ("straight 40.3 m: raw points on samples, ties", np.array([[0.0, 0.0], [40.3, 0.0]]), 2.0),
        (
            "zigzag",
            np.column_stack([np.arange(0.0, 61.0, 3.0), 1.5 * (-1.0) ** np.arange(21)]),
            1.0,
        ),
    ],
)
def test_shapes_where_the_window_matters_get_the_loops_table(name, points, smoothing):
    path = smooth_path(points, smoothing_length=smoothing, sample_spacing=0.5)
    assert_same(Shape(name, points), path)


def test_a_lane_shape_beyond_the_window_of_its_path_is_refused():
    points = np.array([[0.0, 0.0], [50.0, 0.0]])
    short = smooth_path(np.array([[0.0, 0.0], [20.0, 0.0]]), smoothing_length=2.0)
    with pytest.raises(ValueError, match="longer than its smooth path"):
        _raw_to_smooth(Shape("too long", points), short)


def interp_reference(raw: np.ndarray, smooth: np.ndarray, s: float) -> float:
    """``MovementRoute.to_smooth`` as it was (planner/routes.py before issue 20's loop)."""
    if s <= raw[0]:
        return float(smooth[0] + (s - raw[0]))
    if s >= raw[-1]:
        return float(smooth[-1] + (s - raw[-1]))
    return float(np.interp(s, raw, smooth))


@pytest.mark.parametrize(("scenario", "junction"), list(junctions()))
def test_to_smooth_in_python_floats_is_np_interp_bit_for_bit(scenario, junction):
    """Issue 20, the stepping loop: ``to_smooth`` maps every planned vehicle at every
    update, and one ``np.interp`` call on one value cost about 3 us of the planner's
    per-step work; the Python version must give np.interp's bits at every point of the
    shipped tables: the knots, one ulp either side of them, midpoints and random
    points (and beyond the ends)."""
    p = scenario.planner
    geometry = scenario_junction(scenario, junction)
    rng = np.random.default_rng(20)
    for movement in geometry.movements:
        path = smooth_path(
            movement.polyline(),
            smoothing_length=p.smoothing_length,
            sample_spacing=p.sample_spacing,
        )
        raw, smooth = _raw_to_smooth(movement, path)
        route = SimpleNamespace(raw_s=raw, smooth_s=smooth)
        points = np.concatenate(
            [
                raw,
                np.nextafter(raw, np.inf),
                np.nextafter(raw, -np.inf),
                0.5 * (raw[1:] + raw[:-1]),
                rng.uniform(raw[0] - 5.0, raw[-1] + 5.0, 2000),
            ]
        )
        for s in points.tolist():
            got = MovementRoute.to_smooth(route, s)  # type: ignore[arg-type]
            want = interp_reference(raw, smooth, s)
            assert type(got) is float and got == want, (movement.id, s, got, want)
