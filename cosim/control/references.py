"""The fleet's references in one compiled call: :class:`planner.TrajectoryBatch` evaluated.

A :class:`ReferenceBatch` stacks the piecewise cubics of the fleet's trajectories
once (when a plan changes), and :meth:`ReferenceBatch.evaluate` computes
``r(t)`` and ``rdot(t)`` for every vehicle and time in one compiled loop, with the
operations of :meth:`planner.TrajectoryBatch.evaluate` in its order and without
fastmath: the values are the same bit for bit (``tests/cosim/test_references.py``).
It replaces some twenty numpy calls on small arrays (about 0.35 ms of CPU a step for
a dozen vehicles) by one.

The piece of a row is found by bisection on that row's own breaks, so a row's
values never depend on the other rows (the batch's offset search is corrected to
the same piece: the piece with ``start <= t < end`` is unique).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numba import njit

from planner import Trajectory


@njit(cache=True)
def _locate(breaks, lo, hi, value):
    """(clipped value, piece, h) of ``value`` on the breaks ``breaks[lo:hi]`` of one row."""
    first = breaks[lo]
    last = breaks[hi - 1]
    # np.clip(v, first, last): max then min, a NaN passes through
    inside = value
    if inside < first:  # noqa: PLR1730 (not max: keeps a NaN as np.clip does)
        inside = first
    if inside > last:  # noqa: PLR1730
        inside = last
    # the last piece k (lo <= k <= hi - 2) with breaks[k] <= inside
    a, b = lo, hi - 2
    while a < b:
        mid = (a + b + 1) // 2
        if breaks[mid] <= inside:
            a = mid
        else:
            b = mid - 1
    return inside, a, inside - breaks[a]


@njit(cache=True)
def _evaluate(pb, pstart, pc, sb, sstart, sc, t, R, Rdot, S):
    """R, Rdot (N, k, 2) and the arc lengths S (N, k) at times t (k,); see
    ReferenceBatch.evaluate."""
    N = pstart.shape[0] - 1
    for i in range(N):
        for j in range(t.shape[0]):
            time = t[j]
            inside, q, h = _locate(pb, pstart[i], pstart[i + 1], time)
            q -= i  # pieces have one break fewer per row than the breaks
            c0, c1, c2, c3 = pc[q, 0], pc[q, 1], pc[q, 2], pc[q, 3]
            s = ((c0 * h + c1) * h + c2) * h + c3
            v = (3.0 * c0 * h + 2.0 * c1) * h + c2
            s = s + v * (time - inside)
            S[i, j] = s
            s_in, p, hs = _locate(sb, sstart[i], sstart[i + 1], s)
            p -= i
            for d in range(2):
                p0, p1, p2, p3 = sc[p, 0, d], sc[p, 1, d], sc[p, 2, d], sc[p, 3, d]
                point = ((p0 * hs + p1) * hs + p2) * hs + p3
                tangent = (3.0 * p0 * hs + 2.0 * p1) * hs + p2
                R[i, j, d] = point + tangent * (s - s_in)
                Rdot[i, j, d] = tangent * v


class _Blocks(NamedTuple):
    """One trajectory's rows of a :class:`ReferenceBatch`: its breaks, and its
    coefficients in the batch's layout (pieces first), contiguous."""

    trajectory: Trajectory
    profile_breaks: np.ndarray
    profile_rows: np.ndarray
    path_breaks: np.ndarray
    path_rows: np.ndarray


def _blocks_of(t: Trajectory) -> _Blocks:
    return _Blocks(
        t,
        t.profile.breaks,
        np.ascontiguousarray(t.profile.coefficients.T),
        t.path.breaks,
        np.ascontiguousarray(t.path.coefficients.transpose(1, 0, 2)),
    )


class ReferenceBatch:
    """The trajectories of a fleet stacked for one compiled evaluation (one row each).

    Parameters
    ----------
    trajectories : sequence of Trajectory
    """

    def __init__(
        self, trajectories: Sequence[Trajectory], blocks: dict[int, _Blocks] | None = None
    ) -> None:
        """``blocks``: each trajectory's stacked rows from an earlier batch, by ``id`` of the
        trajectory (updated in place to this batch's trajectories only). A trajectory is
        frozen with read-only arrays, and an entry holds its trajectory, so an ``id`` is
        not reused while its entry exists: the rows are those this batch would stack."""
        self.size = len(trajectories)
        if blocks is None:
            parts = [_blocks_of(t) for t in trajectories]
        else:
            parts = []
            for t in trajectories:
                found = blocks.get(id(t))
                if found is None or found.trajectory is not t:
                    found = _blocks_of(t)
                parts.append(found)
            blocks.clear()
            blocks.update((id(b.trajectory), b) for b in parts)
        profile_breaks = [b.profile_breaks for b in parts]
        path_breaks = [b.path_breaks for b in parts]
        self._pb = np.ascontiguousarray(np.concatenate(profile_breaks), dtype=np.float64)
        self._pstart = np.concatenate(([0], np.cumsum([b.size for b in profile_breaks])))
        self._pc = np.ascontiguousarray(
            np.concatenate([b.profile_rows for b in parts]), dtype=np.float64
        )
        self._sb = np.ascontiguousarray(np.concatenate(path_breaks), dtype=np.float64)
        self._sstart = np.concatenate(([0], np.cumsum([b.size for b in path_breaks])))
        self._sc = np.ascontiguousarray(
            np.concatenate([b.path_rows for b in parts]), dtype=np.float64
        )

    def evaluate(self, t: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions [m] and velocities [m/s] at times ``t`` (k,) [s]: two (size, k, 2) arrays,
        equal to :meth:`planner.TrajectoryBatch.evaluate`."""
        R, Rdot, _ = self.evaluate_with_arc_length(t)
        return R, Rdot

    def evaluate_with_arc_length(self, t: np.ndarray):
        """:meth:`evaluate` and the arc lengths ``s(t)`` [m], (size, k): each equal to the
        row's ``Trajectory.profile.position(t)`` bit for bit."""
        t = np.ascontiguousarray(t, dtype=np.float64)
        R = np.empty((self.size, t.shape[0], 2))
        Rdot = np.empty((self.size, t.shape[0], 2))
        S = np.empty((self.size, t.shape[0]))
        _evaluate(self._pb, self._pstart, self._pc, self._sb, self._sstart, self._sc, t, R, Rdot, S)
        return R, Rdot, S
