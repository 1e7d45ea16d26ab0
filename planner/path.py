"""Smooth arc-length-parameterised path along a movement's centreline.

Construction (ours):

1. resample the concatenated lane polyline every ``sample_spacing`` metres;
2. round its corners with a Gaussian moving average of standard deviation
   ``smoothing_length / 2`` metres (the ends are padded by straight extension along
   the end tangents, so the end points and end headings are kept);
3. interpolate the smoothed samples with a C2 cubic spline in the chord length,
   integrate its true arc length, and re-fit ``x(s), y(s)`` on a subset of knots
   (dense where the path curves, sparse on straights) with ``s`` the arc length.

The result is C2 (curvature continuous), ``|r'(s)| = 1`` to within about 1e-4,
and compact: a breakpoint vector and a (4, n, 2) coefficient array (scipy PPoly
layout, highest power first). Beyond both ends the path continues as the straight
line along the end tangent.

Heading ``psi`` is in radians counter-clockwise from the +x (east) axis; curvature
``kappa`` is in 1/m, positive when turning left.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from planner._spline import cubic_spline, evaluate_spline, gaussian_filter_nearest
from planner.errors import TrajectoryError
from planner.geometry import polyline_lengths
from planner.validation import require_points, require_positive


def _evaluate(
    breaks: np.ndarray, coefficients: np.ndarray, s: np.ndarray, order: int
) -> np.ndarray:
    """Derivative ``order`` (0-2) of the piecewise cubic at ``s``, linear outside the breaks."""
    inside = np.clip(s, breaks[0], breaks[-1])
    index = np.clip(np.searchsorted(breaks, inside, side="right") - 1, 0, len(breaks) - 2)
    h = (inside - breaks[index])[:, None]
    c3, c2, c1, c0 = (coefficients[k, index] for k in range(4))
    if order == 0:
        value = ((c3 * h + c2) * h + c1) * h + c0
        beyond = (s - inside)[:, None]
        if np.any(beyond):
            tangent = (3.0 * c3 * h + 2.0 * c2) * h + c1
            value = value + tangent * beyond
        return value
    if order == 1:
        return (3.0 * c3 * h + 2.0 * c2) * h + c1
    second = 6.0 * c3 * h + 2.0 * c2
    outside = (s < breaks[0]) | (s > breaks[-1])
    second[outside] = 0.0
    return second


@dataclass(frozen=True)
class SmoothPath:
    """C2 planar path ``r(s) = (x(s), y(s))`` with ``s`` the arc length [m].

    Parameters
    ----------
    breaks : ndarray, shape (n + 1,)
        Strictly increasing arc-length breakpoints [m], ``breaks[0] == 0``.
    coefficients : ndarray, shape (4, n, 2)
        Cubic coefficients per piece and coordinate, highest power first
        (``x = c[0] h^3 + c[1] h^2 + c[2] h + c[3]``, ``h = s - breaks[i]``).
    """

    breaks: np.ndarray
    coefficients: np.ndarray

    def __post_init__(self) -> None:
        breaks = np.array(self.breaks, dtype=np.float64)
        coefficients = np.array(self.coefficients, dtype=np.float64)
        if breaks.ndim != 1 or breaks.size < 2 or np.any(np.diff(breaks) <= 0.0):
            raise TrajectoryError(
                f"SmoothPath.breaks: shape {breaks.shape}: expected >= 2 strictly increasing values"
            )
        if coefficients.shape != (4, breaks.size - 1, 2):
            raise TrajectoryError(
                f"SmoothPath.coefficients: shape {coefficients.shape}: expected "
                f"(4, {breaks.size - 1}, 2)"
            )
        if not (np.all(np.isfinite(breaks)) and np.all(np.isfinite(coefficients))):
            raise TrajectoryError("SmoothPath: expected finite breaks and coefficients")
        breaks.setflags(write=False)
        coefficients.setflags(write=False)
        object.__setattr__(self, "breaks", breaks)
        object.__setattr__(self, "coefficients", coefficients)

    @property
    def length(self) -> float:
        """Arc length of the spline part [m] (the path extends straight beyond it)."""
        return float(self.breaks[-1] - self.breaks[0])

    def point(self, s: np.ndarray | float) -> np.ndarray:
        """Position ``r(s)`` [m], shape ``s.shape + (2,)``."""
        flat = np.atleast_1d(np.asarray(s, dtype=np.float64))
        return _evaluate(self.breaks, self.coefficients, flat.ravel(), 0).reshape(*np.shape(s), 2)

    def tangent(self, s: np.ndarray | float) -> np.ndarray:
        """Derivative ``r'(s)`` (unit to about 1e-4), shape ``s.shape + (2,)``."""
        flat = np.atleast_1d(np.asarray(s, dtype=np.float64))
        return _evaluate(self.breaks, self.coefficients, flat.ravel(), 1).reshape(*np.shape(s), 2)

    def second_derivative(self, s: np.ndarray | float) -> np.ndarray:
        """``r''(s)`` [1/m], zero beyond the ends, shape ``s.shape + (2,)``."""
        flat = np.atleast_1d(np.asarray(s, dtype=np.float64))
        return _evaluate(self.breaks, self.coefficients, flat.ravel(), 2).reshape(*np.shape(s), 2)

    def heading(self, s: np.ndarray | float) -> np.ndarray:
        """Heading ``psi(s)`` [rad], counter-clockwise from east."""
        d = self.tangent(s)
        return np.arctan2(d[..., 1], d[..., 0])

    def curvature(self, s: np.ndarray | float) -> np.ndarray:
        """Signed curvature ``kappa(s)`` [1/m], positive to the left."""
        d1 = self.tangent(s)
        d2 = self.second_derivative(s)
        cross = d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]
        return cross / np.hypot(d1[..., 0], d1[..., 1]) ** 3

    def max_abs_curvature(self, start: float, end: float, step: float = 0.25) -> float:
        """Largest ``|kappa|`` [1/m] on ``[start, end]`` sampled every ``step`` metres."""
        samples = np.arange(start, end + step, step)
        return float(np.max(np.abs(self.curvature(samples)))) if samples.size else 0.0


def smooth_path(
    polyline: np.ndarray,
    smoothing_length: float = 4.0,
    sample_spacing: float = 0.5,
    straight_knot_spacing: float = 20.0,
    curvature_threshold: float = 1e-3,
) -> SmoothPath:
    """Build a :class:`SmoothPath` from a centreline polyline.

    Parameters
    ----------
    polyline : array_like, shape (n, 2)
        Centreline vertices [m].
    smoothing_length : float
        Corner-rounding length [m]: twice the Gaussian kernel's standard deviation.
    sample_spacing : float
        Resampling step and knot spacing on curved parts [m].
    straight_knot_spacing : float
        Knot spacing on straight parts [m].
    curvature_threshold : float
        ``|kappa|`` [1/m] above which a sample counts as curved (dense knots within
        ``3 * smoothing_length`` of it).

    Returns
    -------
    SmoothPath
    """
    points = require_points(SmoothPath, "polyline", polyline, TrajectoryError)
    require_positive(SmoothPath, "smoothing_length", smoothing_length, TrajectoryError)
    require_positive(SmoothPath, "sample_spacing", sample_spacing, TrajectoryError)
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
    smoothed = gaussian_filter_nearest(padded, sigma)[pad:-pad]
    chord = polyline_lengths(smoothed)
    chord_breaks, chord_coefficients = cubic_spline(chord, smoothed)  # natural ends
    fine = np.linspace(0.0, chord[-1], 4 * count)
    speed = np.hypot(*evaluate_spline(chord_breaks, chord_coefficients, fine, 1).T)
    arc = np.concatenate(([0.0], np.cumsum(0.5 * (speed[1:] + speed[:-1]) * np.diff(fine))))
    arc_at_samples = np.interp(chord, fine, arc)
    d1 = evaluate_spline(chord_breaks, chord_coefficients, chord, 1)
    d2 = evaluate_spline(chord_breaks, chord_coefficients, chord, 2)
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
    breaks, coefficients = cubic_spline(
        arc_at_samples[knots], smoothed[knots], start_slope=start_tangent, end_slope=end_tangent
    )
    return SmoothPath(breaks=breaks, coefficients=coefficients)
