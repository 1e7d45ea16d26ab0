"""The slot search's bounded work (issue 20): the same plans bit for bit as before.

In queues a slot search tries up to ``MAX_RETRIES`` candidate arrivals per crossing
speed, and each looked its arrival up with :func:`planner.reservations.earliest_allowed`,
which sorts every forbidden interval of the search (several per relevant reservation) and
sweeps them until the candidate stops moving: quadratic in the intervals at every
candidate (``bench/slot_search.py``'s least-squares fit on the planner-alone replay of
``four_way_dense`` gave each candidate arrival 0.8-3.4 ms beside its checks, depending on
the run: the fit's split is unstable, the term never small). The search
now merges the intervals once (:class:`planner.reservations.ForbiddenSet`) and bisects per
candidate; these tests hold it to the sweep: the same arrival for random interval sets,
and the same plan revisions on dense seeded bursts as a planner whose search sweeps.
"""

from __future__ import annotations

import random
from dataclasses import replace

import pytest

from planner import scheduler
from planner.parameters import PlannerParams
from planner.reservations import ForbiddenSet, earliest_allowed
from planner.scheduler import CrossingPlanner
from tests.planner.test_barrier_batch import _revisions
from tests.planner.test_planned_spacing import LATERAL_CLEARANCE_M, _simulate
from tests.planner.test_policy import SCENARIO_LATERAL_MARGIN_M, _dense_arrivals, shipped_geometry

CASES = 3000  # random interval sets (each with many look-ups)


def _intervals(rng: random.Random) -> list[tuple[float, float]]:
    """Forbidden intervals as the search makes them: many overlapping, some touching
    (a shared end), some nested, some empty or reversed, on a 0.05 s grid or anywhere."""
    out = []
    for _ in range(rng.randint(0, 40)):
        if rng.random() < 0.5:
            low = round(rng.uniform(-5.0, 60.0) / 0.05) * 0.05
            high = low + round(rng.uniform(-1.0, 6.0) / 0.05) * 0.05
        else:
            low = rng.uniform(-5.0, 60.0)
            high = low + rng.uniform(-1.0, 6.0)
        out.append((low, high))
        if out and rng.random() < 0.2:  # one that starts where another ends
            out.append((out[-1][1], out[-1][1] + rng.uniform(0.0, 3.0)))
        if rng.random() < 0.05:
            out.append(out[rng.randrange(len(out))])  # a duplicate
    return out


def test_forbidden_set_gives_the_sweeps_arrival_bit_for_bit():
    rng = random.Random(20)
    looked_up = moved = 0
    for _ in range(CASES):
        intervals = _intervals(rng)
        forbidden = ForbiddenSet(intervals)
        lowers = [rng.uniform(-6.0, 70.0) for _ in range(10)]
        lowers += [low for low, _ in intervals[:5]] + [high for _, high in intervals[:5]]
        for lower in lowers:
            expected = earliest_allowed(lower, intervals)
            got = forbidden.earliest(lower)
            assert got == expected and repr(got) == repr(expected), (lower, intervals)
            looked_up += 1
            moved += expected != lower
    # the cases exercised both outcomes: an allowed lower bound, and jumps out of chains
    assert moved > looked_up // 4 and looked_up - moved > looked_up // 4


class _Sweep:
    """The search's look-up as it was: ``earliest_allowed`` over the raw intervals."""

    def __init__(self, intervals):
        self.intervals = intervals

    def earliest(self, lower: float) -> float:
        return earliest_allowed(lower, self.intervals)


@pytest.fixture(scope="module")
def geometry():
    return shipped_geometry()


@pytest.mark.parametrize(("seed", "count", "span"), [(3, 40, 20.0), (18, 40, 30.0)])
def test_merged_forbidden_set_plans_equal_the_sweep(geometry, seed, count, span, monkeypatch):
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=LATERAL_CLEARANCE_M,
        insertion_room=False,
    )
    arrivals = _dense_arrivals(seed, count, span=span)
    fast = _revisions(_simulate(CrossingPlanner(geometry, params), arrivals))
    built = []

    class _Counted(_Sweep):
        def __init__(self, intervals):
            super().__init__(intervals)
            built.append(len(intervals))

    monkeypatch.setattr(scheduler, "ForbiddenSet", _Counted)
    reference = _revisions(_simulate(CrossingPlanner(geometry, replace(params)), arrivals))
    assert len(fast) == len(reference)
    for a, b in zip(fast, reference, strict=True):
        assert a == b, (a[:8], b[:8])
    # queues: searches over many intervals (the look-up the change is about)
    assert built and max(built) >= 20


class _AllSamples(CrossingPlanner):
    """The barrier check without its first look at the last rejecting crosser."""

    def _barrier_ok(self, t, route, t_a, v_cross, approach, crossers) -> bool:
        crossers.rejecting = None
        return super()._barrier_ok(t, route, t_a, v_cross, approach, crossers)


class _FirstLook(CrossingPlanner):
    """The planner under test, counting the checks the first look alone rejected (one
    evaluation of the barrier, ``evaluations`` counted by the test's wrapper)."""

    decided = 0
    evaluations = 0

    def _barrier_ok(self, t, route, t_a, v_cross, approach, crossers) -> bool:
        before = type(self).evaluations
        ok = super()._barrier_ok(t, route, t_a, v_cross, approach, crossers)
        type(self).decided += (
            (not ok)
            and crossers.rejecting is not None
            and (type(self).evaluations - before == 1)
            and len(crossers.samples[(t_a, v_cross)][0]) > 1
        )
        return ok


@pytest.mark.parametrize(("seed", "count", "span"), [(3, 40, 20.0), (18, 40, 30.0)])
def test_the_last_rejecting_crosser_first_gives_the_same_plans(
    geometry, seed, count, span, monkeypatch
):
    """The barrier check looks at the samples of the crosser that rejected the search's
    last candidate before all of them: on the planner-alone replay of ``four_way_dense``
    (300 s) that crosser rejected 2426 of 2649 rejected candidates again, and its grid
    held about a fifth of their samples. The verdict is the AND over per-sample values,
    so the plans must be the same bit for bit. On the numpy path (``compiled=False``),
    whose evaluations the test counts; the compiled loops' order of the samples is
    ``tests/planner/test_check_kernels.py``'s."""
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=LATERAL_CLEARANCE_M,
        insertion_room=False,
    )
    arrivals = _dense_arrivals(seed, count, span=span)
    _FirstLook.decided = _FirstLook.evaluations = 0
    violations = scheduler.barrier_violations

    def counted(*args):
        _FirstLook.evaluations += 1
        return violations(*args)

    monkeypatch.setattr(scheduler, "barrier_violations", counted)
    fast = _revisions(_simulate(_FirstLook(geometry, params, compiled=False), arrivals))
    reference = _revisions(
        _simulate(_AllSamples(geometry, replace(params), compiled=False), arrivals)
    )
    assert len(fast) == len(reference)
    for a, b in zip(fast, reference, strict=True):
        assert a == b, (a[:8], b[:8])
    # the first look alone rejected candidates that had more than one crosser to check
    assert _FirstLook.decided > 0
