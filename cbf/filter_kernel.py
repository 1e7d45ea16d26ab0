"""One fleet filter call in compiled code: rows, QPs, statuses, fallback.

One call of :func:`filter_fleet` does everything between the caller's arrays and
the result arrays, so the fast path costs one Python -> numba transition per
fleet, not per vehicle. :mod:`cbf.safety_filter` wraps it.

Statuses (``cbf.results.FilterStatus``):

* INACTIVE / ACTIVE: the QP was solved; the output equals / differs from the
  nominal.
* HOLD: the vehicle stands on its brakes and the standstill rule replaced at
  least one violated row it cannot influence (hold row ``adot <= -gamma a`` if
  driving off would close the gap, neutral otherwise); the QP was solved and
  the output satisfies every row. Not an emergency: the vehicle keeps standing.
* INFEASIBLE: fallback. Maximum braking (``max(-jerk_max, -gamma (a - a_min))``)
  unless every row violated at an end of the jerk box has its neighbour behind and
  one is violated by the braking (then escape forward); the steering rate is the
  tracker's, clipped into its box; ``slack`` is the largest row violation.
* INVALID_INPUT: non-finite ego data; jerk ``-jerk_max``, steering rate zero.

All outputs are finite always. The compiled code lives in
:mod:`cbf._kernel_core`.
"""

from __future__ import annotations

from cbf._kernel_core import (
    ACTIVE,
    HOLD,
    INACTIVE,
    INFEASIBLE,
    INVALID_INPUT,
    fallback,
    filter_fleet,
)

__all__ = ["ACTIVE", "HOLD", "INACTIVE", "INFEASIBLE", "INVALID_INPUT", "fallback", "filter_fleet"]
