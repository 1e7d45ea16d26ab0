"""Safety monitor of the sim node: each step's spacing and footprint overlaps.

Per step: the closest pair among the pairs :func:`cosim.safety.footprint.pair_distances`
selects (those involving an automated vehicle), the pairs closer than ``d_min``, and
the pairs whose footprints (rectangles ``length`` x ``width`` about the centre,
rotated by ``psi``) overlap. Running figures of the run go into a
:class:`SafetyTally`. No bus, no SUMO here.

The same figures as :func:`cosim.safety.footprint.pair_distances` and
:func:`~cosim.safety.footprint.overlapping` give (tests/cosim/runtime/test_monitor.py
checks it bit for bit), at less cost per step: the pair indices are kept per vehicle
count, and the few pairs near enough to touch are tested by the separating axes in
plain floats (the numpy path's fixed cost of some forty array calls was most of the
monitor's time in a queue). From :data:`BAND_VEHICLES` vehicles on (a district), only the
pairs within a reach along both axes are computed (:func:`band_pairs`; every pair when
none is that close): the pairs left out are farther apart than anything the step's
figures look at.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from cosim.safety.footprint import overlapping

SCALAR_PAIRS = 8  # up to this many near pairs, the separating-axis test in plain floats
# from this many vehicles on, only the pairs within BAND_MIN_M (or farther, for long
# footprints) along both axes are computed (a district has hundreds of vehicles: every pair
# of 400 is 80 000 distances a step, the band's a few thousand); below it every pair
BAND_VEHICLES = 96
BAND_MIN_M = 10.0  # m: at least d_min, and the widest reach of two footprints' half diagonals


def _pairs(
    m: int, cache: dict[int, tuple[np.ndarray, np.ndarray]]
) -> tuple[np.ndarray, np.ndarray]:
    found = cache.get(m)
    if found is None:
        found = cache[m] = np.triu_indices(m, 1)
    return found


def band_pairs(X: np.ndarray, reach: float) -> tuple[np.ndarray, np.ndarray]:
    """Pairs ``(i, j)``, ``i < j``, of rows of ``X`` (centres in its first two columns [m])
    with ``|x_i - x_j| <= reach`` and ``|y_i - y_j| <= reach``, in the order of
    :func:`numpy.triu_indices` (by ``i``, then ``j``): a superset of the pairs closer than
    ``reach``, found from the rows sorted by ``x``."""
    m = X.shape[0]
    order = np.argsort(X[:, 0], kind="stable")
    xs = X[order, 0]
    hi = np.searchsorted(xs, xs + reach, side="right")  # rows order[k+1:hi[k]] within reach
    counts = hi - np.arange(m) - 1
    total = int(counts.sum())
    if total == 0:
        empty = np.zeros(0, dtype=np.intp)
        return empty, empty
    first = np.repeat(np.arange(m), counts)
    starts = np.cumsum(counts) - counts
    second = np.arange(total) - np.repeat(starts, counts) + first + 1
    a, b = order[first], order[second]
    i, j = np.minimum(a, b), np.maximum(a, b)
    keep = np.abs(X[i, 1] - X[j, 1]) <= reach
    i, j = i[keep], j[keep]
    by = np.argsort(i * m + j, kind="stable")
    return i[by], j[by]


def _corners(
    x: float, y: float, psi: float, length: float, width: float
) -> list[tuple[float, float]]:
    """The rectangle's corners as :func:`cosim.safety.footprint.corners` computes them."""
    c, s = math.cos(psi), math.sin(psi)
    hl, hw = 0.5 * length, 0.5 * width
    return [
        (x + c * lx - s * ly, y + s * lx + c * ly)
        for lx, ly in ((hl, hw), (-hl, hw), (-hl, -hw), (hl, -hw))
    ]


def overlap_pair(
    a: tuple[float, float, float, float, float], b: tuple[float, float, float, float, float]
) -> bool:
    """Whether footprints ``a`` and ``b``, each ``(x, y, psi, length, width)``, intersect:
    :func:`cosim.safety.footprint.overlapping`'s separating-axis test for one pair."""
    A, B = _corners(*a), _corners(*b)
    for psi in (a[2], b[2]):
        c, s = math.cos(psi), math.sin(psi)
        for ax, ay in ((c, s), (-s, c)):
            pa = [px * ax + py * ay for px, py in A]
            pb = [px * ax + py * ay for px, py in B]
            if max(pa) < min(pb) or max(pb) < min(pa):
                return False
    return True


@dataclass
class SafetyTally:
    """Running safety figures of the run.

    ``min_where`` is ``(step, t, a, b, x_a, y_a)`` of the smallest distance so far,
    ``overlaps`` holds ``(step, t, a, b)``, ``sumo_collisions``
    ``(step, t, collider, victim, type)``.
    """

    d_min: float
    min_distance: float = math.inf
    min_where: tuple[int, float, str, str, float, float] | tuple[()] = ()
    violation_steps: int = 0
    violation_pairs: set[tuple[str, str]] = field(default_factory=set)
    overlaps: list[tuple[int, float, str, str]] = field(default_factory=list)
    sumo_collisions: list[tuple[int, float, str, str, str]] = field(default_factory=list)


@dataclass(frozen=True)
class StepSafety:
    """The safety figures of one step: the smallest distance [m] (infinity without a
    pair) and its pair ``"a|b"`` (``""`` without one), and the overlapping pairs."""

    min_distance: float
    pair: str
    overlaps: tuple[tuple[str, str], ...]


class SafetyMonitor:
    """Checks every step's spacing and footprints into :attr:`tally`.

    Parameters
    ----------
    d_min : float
        Spacing bound between centres [m] (the filter's ``d_min``).
    """

    def __init__(self, d_min: float) -> None:
        self.tally = SafetyTally(d_min)
        self._triu: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def collision(self, k: int, t: float, collider: str, victim: str, kind: str) -> None:
        """A collision SUMO reported at step ``k`` (time ``t`` [s])."""
        self.tally.sumo_collisions.append((k, t, collider, victim, kind))

    def check(
        self,
        k: int,
        t: float,
        ids: Sequence[str],
        X: np.ndarray,
        automated: np.ndarray,
        lengths: Sequence[float] | np.ndarray,
        widths: Sequence[float] | np.ndarray,
    ) -> StepSafety:
        """Step ``k``'s figures for the vehicles ``ids`` with states ``X`` (rows
        ``(x, y, psi, ...)``, centre [m], heading [rad]) and footprints ``lengths`` x
        ``widths`` [m]; ``automated`` flags the automated ones."""
        tally = self.tally
        if len(ids) < 2:
            return StepSafety(math.inf, "", ())
        length = np.asarray(lengths)  # only read
        width = np.asarray(widths)
        half_diagonal = 0.5 * np.hypot(length, width)
        found = None
        if len(ids) >= BAND_VEHICLES:
            found = self._band(X, automated, max(BAND_MIN_M, tally.d_min, 2 * half_diagonal.max()))
        if found is None:
            ii, jj = _pairs(len(ids), self._triu)  # pair_distances, with the indices kept
            # (count_nonzero, not ndarray.all: a reduction costs several array calls here)
            if np.count_nonzero(automated) < automated.size:  # else every pair is kept
                keep = automated[ii] | automated[jj]
                ii, jj = ii[keep], jj[keep]
            delta = X[ii, :2] - X[jj, :2]  # the centres' differences, both axes in one call
            d = np.hypot(delta[:, 0], delta[:, 1])
            if d.size == 0:
                return StepSafety(math.inf, "", ())
            p = int(d.argmin())
        else:
            ii, jj, d, p = found
        pair = f"{ids[ii[p]]}|{ids[jj[p]]}"
        if d[p] < tally.min_distance:
            tally.min_distance = float(d[p])
            tally.min_where = (
                k,
                t,
                ids[ii[p]],
                ids[jj[p]],
                float(X[ii[p], 0]),
                float(X[ii[p], 1]),
            )
        close = (d < tally.d_min).nonzero()[0]
        if close.size:
            tally.violation_steps += 1
            for q in close:
                tally.violation_pairs.add((ids[ii[q]], ids[jj[q]]))
        near = d < half_diagonal[ii] + half_diagonal[jj]  # farther apart, rectangles cannot touch
        hits: list[tuple[str, str]] = []
        pi, pj = ii[near], jj[near]
        if 0 < pi.size <= SCALAR_PAIRS:
            rows = X[:, :3].tolist()
            lw = list(zip(length.tolist(), width.tolist(), strict=True))
            hit_pairs = [
                (a, b)
                for a, b in zip(pi.tolist(), pj.tolist(), strict=True)
                if overlap_pair((*rows[a], *lw[a]), (*rows[b], *lw[b]))
            ]
        elif pi.size:
            hit = overlapping(X[:, :2], X[:, 2], length, width, pi, pj)
            hit_pairs = list(zip(pi[hit].tolist(), pj[hit].tolist(), strict=True))
        else:
            hit_pairs = []
        for a, b in hit_pairs:
            tally.overlaps.append((k, t, ids[a], ids[b]))
            hits.append((ids[a], ids[b]))
        return StepSafety(float(d[p]), pair, tuple(hits))

    @staticmethod
    def _band(
        X: np.ndarray, automated: np.ndarray, reach: float
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, int] | None:
        """The pairs with an automated vehicle within ``reach`` [m] along both axes
        (:func:`band_pairs`), their distances and the index of the closest, or None when
        none is within ``reach`` (then every pair is computed).

        The same figures as every pair: a pair left out is farther than ``reach``, so the
        closest pair (within ``reach``), the pairs below ``d_min`` and the pairs whose
        footprints may touch (``reach`` covers both) are among the band's, in the same
        order, with the same distances (the same ``hypot`` of the same differences)."""
        ii, jj = band_pairs(X, reach)
        keep = automated[ii] | automated[jj]
        ii, jj = ii[keep], jj[keep]
        if ii.size == 0:
            return None
        d = np.hypot(X[ii, 0] - X[jj, 0], X[ii, 1] - X[jj, 1])
        p = int(np.argmin(d))
        if not d[p] <= reach:
            return None
        return ii, jj, d, p
