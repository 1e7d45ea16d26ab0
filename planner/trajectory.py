"""Time-parameterised reference ``r(t) = path(s(t))`` and its fleet-wide evaluation.

A :class:`Trajectory` composes a :class:`~planner.path.SmoothPath` (geometry,
arc length ``s``) with a :class:`~planner.speed_profile.SpeedProfile` (``s(t)``)::

    r(t)     = p(s(t))                              [m]
    rdot(t)  = p'(s(t)) v(t)                        [m/s]
    rddot(t) = p'(s) a(t) + p''(s) v(t)^2           [m/s^2]

It is defined for every ``t``: past the profile's last breakpoint the speed is held
and past the path's end the path continues straight along its end tangent, so a
tracker may look ``horizon`` seconds beyond :attr:`Trajectory.end`; before the
first breakpoint the initial speed is extrapolated backwards.

The compact form (:meth:`Trajectory.to_arrays`) is four float64 arrays (path
breaks and coefficients, profile breaks and coefficients) and is what a plan
message carries. :class:`TrajectoryBatch` stacks many trajectories and evaluates
them in one vectorised pass.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import cast

import numpy as np

from planner.errors import TrajectoryError
from planner.path import SmoothPath
from planner.speed_profile import SpeedProfile


@dataclass(frozen=True)
class Trajectory:
    """Reference trajectory of one vehicle.

    Parameters
    ----------
    path : SmoothPath
    profile : SpeedProfile
    """

    path: SmoothPath
    profile: SpeedProfile

    def __post_init__(self) -> None:
        if not isinstance(self.path, SmoothPath) or not isinstance(self.profile, SpeedProfile):
            raise TrajectoryError(
                f"Trajectory(path={type(self.path).__name__}, "
                f"profile={type(self.profile).__name__}): "
                "expected a SmoothPath and a SpeedProfile"
            )

    @property
    def start(self) -> float:
        """First time of the planned profile [s]."""
        return self.profile.start

    @property
    def end(self) -> float:
        """Last time of the planned profile [s]; valid beyond it by extrapolation."""
        return self.profile.end

    def arc_length(self, t: np.ndarray | float) -> np.ndarray:
        """Arc length ``s(t)`` [m]."""
        return self.profile.position(t)

    def speed(self, t: np.ndarray | float) -> np.ndarray:
        """Speed ``v(t)`` [m/s]."""
        return self.profile.speed(t)

    def position(self, t: np.ndarray | float) -> np.ndarray:
        """``r(t)`` [m], shape ``t.shape + (2,)``."""
        return self.path.point(self.profile.position(t))

    def velocity(self, t: np.ndarray | float) -> np.ndarray:
        """``rdot(t)`` [m/s], shape ``t.shape + (2,)``."""
        s, v, _ = self.profile.evaluate(t)
        return self.path.tangent(s) * np.asarray(v)[..., None]

    def acceleration(self, t: np.ndarray | float) -> np.ndarray:
        """``rddot(t)`` [m/s^2], shape ``t.shape + (2,)``."""
        s, v, a = self.profile.evaluate(t)
        v = np.asarray(v)[..., None]
        return (
            self.path.tangent(s) * np.asarray(a)[..., None] + self.path.second_derivative(s) * v**2
        )

    def heading(self, t: np.ndarray | float) -> np.ndarray:
        """Path heading ``psi(s(t))`` [rad], counter-clockwise from east."""
        return self.path.heading(self.profile.position(t))

    def curvature(self, t: np.ndarray | float) -> np.ndarray:
        """Path curvature ``kappa(s(t))`` [1/m]."""
        return self.path.curvature(self.profile.position(t))

    def to_arrays(self) -> dict[str, np.ndarray]:
        """Compact form: ``path_breaks`` (n+1,), ``path_coefficients`` (4, n, 2),
        ``profile_breaks`` (m+1,), ``profile_coefficients`` (4, m)."""
        return {
            "path_breaks": np.array(self.path.breaks),
            "path_coefficients": np.array(self.path.coefficients),
            "profile_breaks": np.array(self.profile.breaks),
            "profile_coefficients": np.array(self.profile.coefficients),
        }

    @classmethod
    def from_arrays(cls, arrays: Mapping[str, object]) -> Trajectory:
        """Inverse of :meth:`to_arrays` (accepts nested lists, e.g. a decoded message)."""
        missing = {"path_breaks", "path_coefficients", "profile_breaks", "profile_coefficients"}
        missing -= set(arrays)
        if missing:
            raise TrajectoryError(f"Trajectory.from_arrays: missing keys {sorted(missing)}")
        # The constructors validate shape and values; the casts only inform the type checker.
        a = cast(Mapping[str, np.ndarray], arrays)
        return cls(
            SmoothPath(a["path_breaks"], a["path_coefficients"]),
            SpeedProfile(a["profile_breaks"], a["profile_coefficients"]),
        )


_ROW_OFFSET = 1.0e7  # separates rows in the flattened batch search [s] and [m]


def _pad(rows: Sequence[np.ndarray], width: int, fill: float) -> np.ndarray:
    out = np.full((len(rows), width, *rows[0].shape[1:]), fill)
    for k, row in enumerate(rows):
        out[k, : row.shape[0]] = row
    return out


class TrajectoryBatch:
    """Many trajectories stacked for vectorised evaluation (one row per vehicle).

    Parameters
    ----------
    trajectories : sequence of Trajectory
        Row ``k`` is ``trajectories[k]``. Times and arc lengths must stay below
        1e6 s / 1e6 m (the rows are separated by an offset of 1e7 in one search).
    """

    def __init__(self, trajectories: Sequence[Trajectory]) -> None:
        if not trajectories:
            raise TrajectoryError("TrajectoryBatch: expected at least one trajectory")
        self.size = len(trajectories)
        self._profiles = self._stack(
            [t.profile.breaks for t in trajectories],
            [t.profile.coefficients.T for t in trajectories],
        )
        self._paths = self._stack(
            [t.path.breaks for t in trajectories],
            [t.path.coefficients.transpose(1, 0, 2) for t in trajectories],
        )

    @staticmethod
    def _stack(breaks: list[np.ndarray], pieces: list[np.ndarray]):
        rows = np.arange(len(breaks))
        first = np.array([b[0] for b in breaks])
        last = np.array([b[-1] for b in breaks])
        flat_breaks = np.concatenate([b[:-1] + k * _ROW_OFFSET for k, b in enumerate(breaks)])
        # each piece's own start and end (the last piece of a row never ends)
        piece_starts = np.concatenate([b[:-1] for b in breaks])
        piece_ends = np.concatenate([np.append(b[1:-1], np.inf) for b in breaks])
        flat_pieces = np.concatenate(pieces)
        starts = np.concatenate(([0], np.cumsum([p.shape[0] for p in pieces])))
        return rows, first, last, flat_breaks, piece_starts, piece_ends, flat_pieces, starts

    def _locate(self, stack, values: np.ndarray):
        rows, first, last, flat_breaks, piece_starts, piece_ends, flat_pieces, starts = stack
        inside = np.clip(values, first[:, None], last[:, None])
        flat = (inside + rows[:, None] * _ROW_OFFSET).ravel()
        index = np.searchsorted(flat_breaks, flat, side="right") - 1
        index = np.clip(index.reshape(values.shape), starts[:-1, None], starts[1:, None] - 1)
        # The offset search rounds at the row's offset (ulp(k 1e7) is up to 6e-8 for
        # k = 50), so near a break it can pick the neighbouring piece: the piece is
        # checked and h taken against the unshifted breaks, so a row's values do not
        # depend on its place in the batch (the fleet's references did, by 6e-8 m).
        up = piece_ends[index] <= inside
        down = piece_starts[index] > inside
        while up.any() or down.any():
            index = index + up - down
            up = piece_ends[index] <= inside
            down = piece_starts[index] > inside
        h = inside - piece_starts[index]
        return inside, index, h, flat_pieces[index]

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities at times ``t`` [s], shape (size, k) or (k,) broadcast.

        Returns
        -------
        position, velocity : ndarray, shape (size, k, 2)
            [m] and [m/s].
        """
        times = np.broadcast_to(np.asarray(t, dtype=np.float64), (self.size, np.shape(t)[-1]))
        inside, _, h, c = self._locate(self._profiles, times)
        s = ((c[..., 0] * h + c[..., 1]) * h + c[..., 2]) * h + c[..., 3]
        v = (3.0 * c[..., 0] * h + 2.0 * c[..., 1]) * h + c[..., 2]
        s = s + v * (times - inside)
        s_in, _, hs, p = self._locate(self._paths, s)
        hs = hs[..., None]
        point = ((p[..., 0, :] * hs + p[..., 1, :]) * hs + p[..., 2, :]) * hs + p[..., 3, :]
        tangent = (3.0 * p[..., 0, :] * hs + 2.0 * p[..., 1, :]) * hs + p[..., 2, :]
        point = point + tangent * (s - s_in)[..., None]
        return point, tangent * v[..., None]


__all__ = ["Trajectory", "TrajectoryBatch"]
