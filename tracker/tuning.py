"""The default tuning of the tracker for ``cosim track`` and new scenarios.

Compensated NR flow, ``T = 0.3 s``, ``alpha = 20 1/s`` (the shipped scenarios'
tuning), behind the rejoin governor (:mod:`tracker.rejoin`). Chosen for robustness
first, accuracy second, from ``python bench/tracker_robust_sweep.py`` (docs/tracker.md,
"Safe default"):

- ``T = 0.08 s, alpha = 100`` (the published-figure tuning, still
  ``TrackerParams()``'s field defaults) diverges on the 35 km/h closed curve when it
  merely starts with a zero input on the reference (31 m), and fails most of the
  robustness family; no ``(T, alpha)`` with ``T <= 0.3 s`` passes the family on its
  own (bound-to-bound limit cycles of the acceleration, spins in the turns), and
  ``T >= 0.5 s`` converges but leaves 20-45 cm of prediction mismatch on the curves.
- ``T = 0.3 s, alpha = 20`` tracks every bench case within its published error
  (worst ratio 0.67, closed curve 15 km/h) and, with the rejoin governor, passes the
  whole family (position error after the settling time <= 5 cm, no limit cycle).
"""

from __future__ import annotations

from tracker.params import Law, TrackerParams
from tracker.rejoin import RejoinParams

DEFAULT_TRACKER = TrackerParams(law=Law.COMPENSATED, alpha=20.0, horizon=0.2)
DEFAULT_REJOIN = RejoinParams()
