"""Safety monitor of the sim node: each step's spacing and footprint overlaps.

Per step: the closest pair among the pairs :func:`cosim.safety.footprint.pair_distances`
selects (those involving an automated vehicle), the pairs closer than ``d_min``, and
the pairs whose footprints (rectangles ``length`` x ``width`` about the centre,
rotated by ``psi``) overlap. Running figures of the run go into a
:class:`SafetyTally`. No bus, no SUMO here.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from cosim.safety.footprint import overlapping, pair_distances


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
        lengths: Sequence[float],
        widths: Sequence[float],
    ) -> StepSafety:
        """Step ``k``'s figures for the vehicles ``ids`` with states ``X`` (rows
        ``(x, y, psi, ...)``, centre [m], heading [rad]) and footprints ``lengths`` x
        ``widths`` [m]; ``automated`` flags the automated ones."""
        tally = self.tally
        if len(ids) < 2:
            return StepSafety(math.inf, "", ())
        ii, jj, d = pair_distances(X[:, :2], automated)
        if d.size == 0:
            return StepSafety(math.inf, "", ())
        p = int(np.argmin(d))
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
        close = d < tally.d_min
        if close.any():
            tally.violation_steps += 1
            for q in np.flatnonzero(close):
                tally.violation_pairs.add((ids[ii[q]], ids[jj[q]]))
        length = np.array(lengths)
        width = np.array(widths)
        half_diagonal = 0.5 * np.hypot(length, width)
        near = d < half_diagonal[ii] + half_diagonal[jj]  # farther apart, rectangles cannot touch
        hits: list[tuple[str, str]] = []
        if near.any():
            hit = overlapping(X[:, :2], X[:, 2], length, width, ii[near], jj[near])
            for a, b in zip(ii[near][hit], jj[near][hit], strict=True):
                tally.overlaps.append((k, t, ids[a], ids[b]))
                hits.append((ids[a], ids[b]))
        return StepSafety(float(d[p]), pair, tuple(hits))
