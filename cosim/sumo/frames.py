"""Conversion between SUMO's vehicle frame and ours; the only module that does it.

Both use the network's Cartesian coordinates (x east, y north, metres). They differ in
the point of the vehicle and in the angle:

* **SUMO** reports (and ``moveToXY`` takes) the position of the *front bumper*
  ``(x_f, y_f)`` and the angle ``theta`` in **degrees, clockwise from north**
  (north 0, east 90, south 180, west 270), in [0, 360).
* **Ours** (tracker, planner, cbf) is the vehicle's *reference point*, the centre of
  gravity ``(x, y)``, which lies ``front_offset`` metres behind the front bumper along
  the heading (the scenarios use 2.4 m, half the 4.8 m length), and the heading
  ``psi`` in **radians, counter-clockwise from east** (the x axis), in (-pi, pi].

The unit vector of the heading is ``(sin theta, cos theta) = (cos psi, sin psi)``, hence::

    psi   = wrap_pi(pi/2 - theta * pi/180)          wrap_pi to (-pi, pi]
    theta = wrap_360(90 - psi * 180/pi)             wrap_360 to [0, 360)
    x     = x_f - front_offset * cos(psi)
    y     = y_f - front_offset * sin(psi)

and the inverse ``x_f = x + front_offset cos psi``, ``y_f = y + front_offset sin psi``.

Every function accepts scalars or arrays (broadcast with numpy rules); a scalar input
gives a Python ``float``, an array input a float64 array.
"""

from __future__ import annotations

import math

import numpy as np
import numpy.typing as npt

__all__ = [
    "front_to_reference",
    "heading_to_sumo_angle",
    "reference_pose_to_sumo",
    "reference_to_front",
    "sumo_angle_to_heading",
    "sumo_pose_to_reference",
    "wrap_360",
    "wrap_pi",
]

FloatOrArray = float | npt.NDArray[np.float64]

TWO_PI = 2.0 * math.pi
FULL_TURN_DEG = 360.0


def _out(value: npt.NDArray[np.float64]) -> FloatOrArray:
    return float(value) if value.ndim == 0 else value


def _wrap_pi(angle: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    wrapped = math.pi - np.mod(math.pi - angle, TWO_PI)
    # np.mod can round up to exactly 2 pi for tiny negative inputs: keep (-pi, pi].
    return np.where(wrapped <= -math.pi, wrapped + TWO_PI, wrapped)


def _wrap_360(angle_deg: npt.NDArray[np.float64]) -> npt.NDArray[np.float64]:
    wrapped = np.mod(angle_deg, FULL_TURN_DEG)
    # np.mod can round up to exactly 360 for tiny negative inputs: keep [0, 360).
    return np.where(wrapped >= FULL_TURN_DEG, wrapped - FULL_TURN_DEG, wrapped)


def wrap_pi(angle: npt.ArrayLike) -> FloatOrArray:
    """Wrap an angle [rad] to (-pi, pi]."""
    return _out(_wrap_pi(np.asarray(angle, dtype=np.float64)))


def wrap_360(angle_deg: npt.ArrayLike) -> FloatOrArray:
    """Wrap an angle [deg] to [0, 360)."""
    return _out(_wrap_360(np.asarray(angle_deg, dtype=np.float64)))


def sumo_angle_to_heading(angle_deg: npt.ArrayLike) -> FloatOrArray:
    """SUMO angle [deg, clockwise from north] to heading psi [rad, CCW from east].

    Parameters
    ----------
    angle_deg : float or array
        SUMO angle [deg]; any real value (not necessarily in [0, 360)).

    Returns
    -------
    float or array
        ``psi = pi/2 - angle_deg * pi/180`` wrapped to (-pi, pi] [rad].
    """
    theta = np.asarray(angle_deg, dtype=np.float64)
    return _out(_wrap_pi(0.5 * math.pi - np.deg2rad(theta)))


def heading_to_sumo_angle(psi: npt.ArrayLike) -> FloatOrArray:
    """Heading psi [rad, CCW from east] to SUMO angle [deg, clockwise from north].

    Parameters
    ----------
    psi : float or array
        Heading [rad]; any real value.

    Returns
    -------
    float or array
        ``90 - psi * 180/pi`` wrapped to [0, 360) [deg].
    """
    heading = np.asarray(psi, dtype=np.float64)
    return _out(_wrap_360(90.0 - np.rad2deg(heading)))


def front_to_reference(
    x_front: npt.ArrayLike, y_front: npt.ArrayLike, psi: npt.ArrayLike, front_offset: npt.ArrayLike
) -> tuple[FloatOrArray, FloatOrArray]:
    """Front-bumper position to reference point (centre of gravity).

    Parameters
    ----------
    x_front, y_front : float or array
        Front-bumper position [m].
    psi : float or array
        Heading [rad, CCW from east].
    front_offset : float or array
        Distance from the reference point forward to the front bumper [m].

    Returns
    -------
    x, y : float or array
        ``(x_front - front_offset cos psi, y_front - front_offset sin psi)`` [m].
    """
    heading = np.asarray(psi, dtype=np.float64)
    offset = np.asarray(front_offset, dtype=np.float64)
    x = np.asarray(x_front, dtype=np.float64) - offset * np.cos(heading)
    y = np.asarray(y_front, dtype=np.float64) - offset * np.sin(heading)
    return _out(x), _out(y)


def reference_to_front(
    x: npt.ArrayLike, y: npt.ArrayLike, psi: npt.ArrayLike, front_offset: npt.ArrayLike
) -> tuple[FloatOrArray, FloatOrArray]:
    """Reference point (centre of gravity) to front-bumper position.

    Parameters
    ----------
    x, y : float or array
        Reference-point position [m].
    psi : float or array
        Heading [rad, CCW from east].
    front_offset : float or array
        Distance from the reference point forward to the front bumper [m].

    Returns
    -------
    x_front, y_front : float or array
        ``(x + front_offset cos psi, y + front_offset sin psi)`` [m].
    """
    heading = np.asarray(psi, dtype=np.float64)
    offset = np.asarray(front_offset, dtype=np.float64)
    x_front = np.asarray(x, dtype=np.float64) + offset * np.cos(heading)
    y_front = np.asarray(y, dtype=np.float64) + offset * np.sin(heading)
    return _out(x_front), _out(y_front)


def sumo_pose_to_reference(
    x_front: npt.ArrayLike,
    y_front: npt.ArrayLike,
    angle_deg: npt.ArrayLike,
    front_offset: npt.ArrayLike,
) -> tuple[FloatOrArray, FloatOrArray, FloatOrArray]:
    """SUMO pose (front bumper, degrees from north) to ours (reference point, psi).

    Parameters
    ----------
    x_front, y_front : float or array
        Front-bumper position [m] (``vehicle.getPosition``).
    angle_deg : float or array
        SUMO angle [deg, clockwise from north] (``vehicle.getAngle``).
    front_offset : float or array
        Distance from the reference point forward to the front bumper [m].

    Returns
    -------
    x, y, psi : float or array
        Reference point [m] and heading [rad, CCW from east, in (-pi, pi]].
    """
    psi = sumo_angle_to_heading(angle_deg)
    x, y = front_to_reference(x_front, y_front, psi, front_offset)
    return x, y, psi


def reference_pose_to_sumo(
    x: npt.ArrayLike, y: npt.ArrayLike, psi: npt.ArrayLike, front_offset: npt.ArrayLike
) -> tuple[FloatOrArray, FloatOrArray, FloatOrArray]:
    """Our pose (reference point, psi) to SUMO's (front bumper, degrees from north).

    Parameters
    ----------
    x, y : float or array
        Reference-point position [m].
    psi : float or array
        Heading [rad, CCW from east].
    front_offset : float or array
        Distance from the reference point forward to the front bumper [m].

    Returns
    -------
    x_front, y_front, angle_deg : float or array
        Front-bumper position [m] and SUMO angle [deg, in [0, 360)], as
        ``vehicle.moveToXY`` takes them.
    """
    x_front, y_front = reference_to_front(x, y, psi, front_offset)
    return x_front, y_front, heading_to_sumo_angle(psi)
