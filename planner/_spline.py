"""Cubic interpolating spline and 1-D Gaussian filter in plain numpy.

:mod:`planner.path` needs a C2 cubic spline with natural or first-derivative
("clamped") end conditions and a Gaussian moving average. scipy has both
(``scipy.interpolate.CubicSpline``, ``scipy.ndimage.gaussian_filter1d``), but
importing them pulls in most of scipy and costs about half a second per process.
These replacements follow scipy's formulation (the same linear system for the
knot slopes, the same Hermite-to-power-basis conversion, the same evaluation and
filter summation order), so they agree with scipy to rounding; the tests in
``tests/planner/test_spline.py`` compare the two.

Coefficients use scipy's ``PPoly`` layout: ``c[k, i, ...]`` multiplies
``(x - x[i]) ** (3 - k)`` on the piece ``x[i] <= x < x[i + 1]``.
"""

from __future__ import annotations

import numpy as np
import numpy.typing as npt


def cubic_spline(
    x: npt.ArrayLike,
    y: npt.ArrayLike,
    start_slope: npt.ArrayLike | None = None,
    end_slope: npt.ArrayLike | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """C2 cubic spline through ``(x[i], y[i])``.

    Parameters
    ----------
    x : array_like, shape (n,)
        Strictly increasing, finite breakpoints, ``n >= 2``.
    y : array_like, shape (n, ...)
        Finite values; trailing axes are interpolated independently.
    start_slope, end_slope : array_like, shape y.shape[1:], optional
        First derivative ``dy/dx`` at ``x[0]`` / ``x[-1]`` ("clamped" end); ``None``
        (default) gives a natural end (zero second derivative).

    Returns
    -------
    breaks : ndarray, shape (n,)
        ``x`` as float64.
    coefficients : ndarray, shape (4, n - 1) + y.shape[1:]
        Power-basis coefficients per piece, highest power first.

    Raises
    ------
    ValueError
        If the shapes do not match, ``n < 2``, a value is not finite or ``x`` is not
        strictly increasing.
    """
    breaks = np.asarray(x, dtype=np.float64)
    values = np.asarray(y, dtype=np.float64)
    if breaks.ndim != 1 or breaks.size < 2:
        raise ValueError(f"x: shape {breaks.shape}: expected (n,) with n >= 2")
    if values.ndim < 1 or values.shape[0] != breaks.size:
        raise ValueError(f"y: shape {values.shape}: expected ({breaks.size}, ...)")
    if not (np.all(np.isfinite(breaks)) and np.all(np.isfinite(values))):
        raise ValueError("x, y: expected finite values")
    dx = np.diff(breaks)
    if np.any(dx <= 0.0):
        raise ValueError("x: expected a strictly increasing sequence")
    n = breaks.size
    tail = values.shape[1:]
    dxr = dx.reshape((n - 1,) + (1,) * len(tail))
    slope = np.diff(values, axis=0) / dxr

    # Knot slopes s solve lower[i] s[i-1] + diag[i] s[i] + upper[i] s[i+1] = rhs[i]
    # (scipy's system: interior rows from C2 continuity, end rows from the end condition).
    lower = np.zeros(n)
    diag = np.zeros(n)
    upper = np.zeros(n)
    rhs = np.empty((n, *tail))
    diag[1:-1] = 2.0 * (dx[:-1] + dx[1:])
    upper[1:-1] = dx[:-1]
    lower[1:-1] = dx[1:]
    rhs[1:-1] = 3.0 * (dxr[1:] * slope[:-1] + dxr[:-1] * slope[1:])
    if start_slope is None:
        diag[0], upper[0] = 2.0 * dx[0], dx[0]
        rhs[0] = 3.0 * (values[1] - values[0])
    else:
        diag[0], upper[0] = 1.0, 0.0
        rhs[0] = _end_value("start_slope", start_slope, tail)
    if end_slope is None:
        diag[-1], lower[-1] = 2.0 * dx[-1], dx[-1]
        rhs[-1] = 3.0 * (values[-1] - values[-2])
    else:
        diag[-1], lower[-1] = 1.0, 0.0
        rhs[-1] = _end_value("end_slope", end_slope, tail)
    s = _solve_tridiagonal(lower, diag, upper, rhs)

    # Hermite data (y, s) to power basis, as scipy's CubicHermiteSpline.
    t = (s[:-1] + s[1:] - 2.0 * slope) / dxr
    coefficients = np.stack((t / dxr, (slope - s[:-1]) / dxr - t, s[:-1], values[:-1]))
    return breaks, coefficients


def _end_value(name: str, value: npt.ArrayLike, shape: tuple[int, ...]) -> np.ndarray:
    array = np.asarray(value, dtype=np.float64)
    if array.shape != shape:
        raise ValueError(f"{name}: shape {array.shape}: expected {shape}")
    if not np.all(np.isfinite(array)):
        raise ValueError(f"{name}: expected finite values")
    return array


def _solve_tridiagonal(
    lower: np.ndarray, diag: np.ndarray, upper: np.ndarray, rhs: np.ndarray
) -> np.ndarray:
    """Thomas algorithm (no pivoting: the spline systems are diagonally dominant).

    ``lower[0]`` and ``upper[-1]`` are ignored; ``rhs`` may have trailing axes, each
    solved on its own. The recurrences run on Python floats (same IEEE arithmetic as
    numpy, without the per-element array overhead).
    """
    n = diag.size
    a, b, c = lower.tolist(), diag.tolist(), upper.tolist()
    ratio = [0.0] * n
    pivot = [0.0] * n
    pivot[0] = b[0]
    ratio[0] = c[0] / b[0]
    for i in range(1, n):
        pivot[i] = b[i] - a[i] * ratio[i - 1]
        ratio[i] = c[i] / pivot[i]
    columns = rhs.reshape(n, -1).T.tolist()
    for d in columns:
        d[0] = d[0] / pivot[0]
        for i in range(1, n):
            d[i] = (d[i] - a[i] * d[i - 1]) / pivot[i]
        for i in range(n - 2, -1, -1):
            d[i] = d[i] - ratio[i] * d[i + 1]
    return np.array(columns, dtype=np.float64).T.reshape(rhs.shape)


def evaluate_spline(
    breaks: np.ndarray, coefficients: np.ndarray, x: npt.ArrayLike, order: int = 0
) -> np.ndarray:
    """Value or derivative of a piecewise cubic at ``x``.

    Parameters
    ----------
    breaks : ndarray, shape (n,)
        Strictly increasing breakpoints.
    coefficients : ndarray, shape (4, n - 1, ...)
        Power-basis coefficients, highest power first (as :func:`cubic_spline`).
    x : array_like
        Evaluation points; outside ``[breaks[0], breaks[-1]]`` the end pieces are
        extrapolated (as scipy's ``PPoly`` with ``extrapolate=True``).
    order : {0, 1, 2}
        Derivative order.

    Returns
    -------
    ndarray, shape x.shape + coefficients.shape[2:]
    """
    if order not in (0, 1, 2):
        raise ValueError(f"order = {order!r}: expected 0, 1 or 2")
    points = np.asarray(x, dtype=np.float64)
    flat = points.ravel()
    index = np.clip(np.searchsorted(breaks, flat, side="right") - 1, 0, breaks.size - 2)
    tail = coefficients.shape[2:]
    h = (flat - breaks[index]).reshape((flat.size,) + (1,) * len(tail))
    c3, c2, c1, c0 = (coefficients[k, index] for k in range(4))
    # Lowest power first, powers built by repeated products: scipy's summation order.
    if order == 0:
        h2 = h * h
        value = c0 + c1 * h + c2 * h2 + c3 * (h2 * h)
    elif order == 1:
        value = c1 + (c2 * h) * 2.0 + (c3 * (h * h)) * 3.0
    else:
        value = c2 * 2.0 + (c3 * h) * 6.0
    return value.reshape(points.shape + tail)


def gaussian_filter_nearest(values: npt.ArrayLike, sigma: float) -> np.ndarray:
    """Gaussian moving average along axis 0, edges extended by repeating the end value.

    Same as ``scipy.ndimage.gaussian_filter1d(values, sigma, axis=0, mode="nearest")``
    with its default ``truncate=4.0``: kernel radius ``int(4 * sigma + 0.5)``, weights
    ``exp(-x^2 / (2 sigma^2))`` normalised to sum 1.

    Parameters
    ----------
    values : array_like, shape (n, ...)
        Samples; trailing axes are filtered independently.
    sigma : float
        Standard deviation of the kernel [samples], positive.

    Returns
    -------
    ndarray, shape values.shape, float64
    """
    data = np.asarray(values, dtype=np.float64)
    sigma = float(sigma)
    if not sigma > 0.0:
        raise ValueError(f"sigma = {sigma!r}: expected a positive number")
    if data.ndim < 1 or data.shape[0] == 0:
        raise ValueError(f"values: shape {data.shape}: expected (n, ...) with n >= 1")
    radius = int(4.0 * sigma + 0.5)
    offsets = np.arange(-radius, radius + 1)
    weights = np.exp(-0.5 / (sigma * sigma) * offsets**2)
    weights = weights / weights.sum()
    n = data.shape[0]
    padded = np.concatenate(
        (np.repeat(data[:1], radius, axis=0), data, np.repeat(data[-1:], radius, axis=0))
    )
    # Centre term first, then the symmetric pairs from the outermost inwards (scipy's order).
    out = padded[radius : radius + n] * weights[radius]
    for j in range(radius, 0, -1):
        out = (
            out
            + (padded[radius - j : radius - j + n] + padded[radius + j : radius + j + n])
            * (weights[radius - j])
        )
    return out
