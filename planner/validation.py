"""Small validators shared by the planner's frozen dataclasses.

Every failure names the class, the field, the offending value and what was expected.
"""

from __future__ import annotations

import math

import numpy as np


def require_finite(owner: object, name: str, value: object, error: type[Exception]) -> float:
    """Return ``value`` as float or raise ``error`` naming ``owner.name``."""
    if isinstance(value, bool) or not isinstance(value, int | float | np.floating | np.integer):
        raise error(f"{type(owner).__name__}.{name} = {value!r}: expected a finite number")
    if not math.isfinite(float(value)):
        raise error(f"{type(owner).__name__}.{name} = {value!r}: expected a finite number")
    return float(value)


def require_positive(owner: object, name: str, value: object, error: type[Exception]) -> float:
    """Return ``value`` as float or raise ``error`` unless it is finite and > 0."""
    number = require_finite(owner, name, value, error)
    if number <= 0.0:
        raise error(f"{type(owner).__name__}.{name} = {value!r}: expected a finite number > 0")
    return number


def require_non_negative(owner: object, name: str, value: object, error: type[Exception]) -> float:
    """Return ``value`` as float or raise ``error`` unless it is finite and >= 0."""
    number = require_finite(owner, name, value, error)
    if number < 0.0:
        raise error(f"{type(owner).__name__}.{name} = {value!r}: expected a finite number >= 0")
    return number


def require_text(owner: object, name: str, value: object, error: type[Exception]) -> str:
    """Return ``value`` or raise ``error`` unless it is a non-empty string."""
    if not isinstance(value, str) or not value:
        raise error(f"{type(owner).__name__}.{name} = {value!r}: expected a non-empty string")
    return value


def require_points(
    owner: object, name: str, value: object, error: type[Exception], minimum: int = 2
) -> np.ndarray:
    """Return ``value`` as a read-only (n, 2) float array with n >= ``minimum`` finite rows."""
    try:
        array = np.array(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise error(
            f"{type(owner).__name__}.{name} = {value!r}: expected an (n, 2) array of numbers"
        ) from None
    if array.ndim != 2 or array.shape[1] != 2 or array.shape[0] < minimum:
        raise error(
            f"{type(owner).__name__}.{name}: shape {array.shape}: "
            f"expected (n, 2) with n >= {minimum}"
        )
    if not np.all(np.isfinite(array)):
        raise error(f"{type(owner).__name__}.{name}: expected finite coordinates, got NaN/inf")
    array.setflags(write=False)
    return array
