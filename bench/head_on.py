"""The opposing head-on samples of the planner's barrier check (issue 18, branch opp18).

A *head-on sample* of a pair is one the check judges with the braking-aware h1 because
the cone cannot take it: the body headings are antiparallel within the filter's opposing
cone gate (``cos < 0``, ``|sin| <= sin(cone_opposing_tol)``) and the constant-velocity
closest approach is below d (two vehicles on lanes 3.2 m apart, closing at up to
19.6 m/s). ``bench/braking_budget.py --pairs`` shows that these samples set the long gaps
of the left-turn pairs (up to 14.8 s): the first vehicle leaving the junction on the lane
beside the later one's approach.

:func:`classify` wraps ``planner.scheduler.barrier_violations`` so that every rejection is
logged as ``head_on`` (every rejected sample a head-on sample) or ``other``
(``bench/slot_causes.py``). :func:`drop_head_on` is the bound of the lever and is **NOT
SAFE**: the check then accepts every head-on sample, whatever the safety filter would do
with it (it is a bench-only monkeypatch, never a planner option).
"""

from __future__ import annotations

import math

import numpy as np

from planner import scheduler

_ORIGINAL = scheduler.barrier_violations
LAST: dict[str, object] = {"kind": None}  # the last rejecting call's kind


def head_on_mask(p_a, v_a, e_a, p_b, v_b, e_b, barrier) -> np.ndarray:
    """Samples whose headings are antiparallel within the opposing gate and whose
    constant-velocity closest approach is below d (bool array)."""
    d = barrier.distance
    cos_d = (e_a * e_b).sum(axis=1)
    sin_d = np.abs(e_a[:, 0] * e_b[:, 1] - e_a[:, 1] * e_b[:, 0])
    opposing = (cos_d < 0.0) & (sin_d <= math.sin(barrier.cone_opposing_tol))
    dp = p_a - p_b
    dv = v_a - v_b
    w = np.maximum(np.hypot(dv[:, 0], dv[:, 1]), 1e-12)
    along = (dp * dv).sum(axis=1) / w
    r2 = (dp * dp).sum(axis=1)
    miss2 = np.where(along < 0.0, np.maximum(r2 - along * along, 0.0), r2)
    return opposing & (miss2 < d * d)


def _classified(p_a, v_a, e_a, p_b, v_b, e_b, barrier=scheduler._DEFAULT_BARRIER):
    bad = _ORIGINAL(p_a, v_a, e_a, p_b, v_b, e_b, barrier)
    if np.any(bad):
        other = bad & ~head_on_mask(p_a, v_a, e_a, p_b, v_b, e_b, barrier)
        LAST["kind"] = "other" if np.any(other) else "head_on"
    return bad


def _dropped(p_a, v_a, e_a, p_b, v_b, e_b, barrier=scheduler._DEFAULT_BARRIER):
    bad = _ORIGINAL(p_a, v_a, e_a, p_b, v_b, e_b, barrier)
    if np.any(bad):
        bad = bad & ~head_on_mask(p_a, v_a, e_a, p_b, v_b, e_b, barrier)
        if np.any(bad):
            LAST["kind"] = "other"
    return bad


def classify() -> None:
    """Log the kind of every rejection in ``LAST`` (the check itself unchanged)."""
    scheduler.barrier_violations = _classified


def drop_head_on() -> None:
    """NOT SAFE (bench only): the check accepts every head-on sample."""
    scheduler.barrier_violations = _dropped
