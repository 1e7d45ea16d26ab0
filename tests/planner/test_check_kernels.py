"""The slot search's compiled sample loops (``planner/check_kernels.py``) against numpy:
the same values, verdicts and plans bit for bit (issue 20).

On a quiet machine the co-simulation's p99 step in ``four_way_mixed`` was a step with an
ordinary slot search of 20-45 spacing and barrier checks (8-11 ms against a 1.2 ms median,
docs/measured.md "Issue 20's figures against a3967d8"); a barrier check was some hundred
numpy calls on arrays of a few hundred samples, and their fixed cost was most of it
(``bench/slot_search.py --cosim``: 58 % of a search's CPU in ``_barrier_ok``). The loops
run the reference's operations per sample in its order; the reference is the numpy path
of the same planner (``CrossingPlanner(compiled=False)``).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cosim.scenario.loader import sideslip_of
from planner import check_kernels
from planner.parameters import FilterBarrier, PlannerParams
from planner.scheduler import (
    CrossingPlanner,
    _candidate_motion,
    _motion,
    barrier_violations,
    body_headings,
)
from planner.speed_profile import pieces_to_profile
from planner.trajectory import Trajectory
from tests.planner.test_barrier_batch import _revisions
from tests.planner.test_planned_spacing import LATERAL_CLEARANCE_M, _simulate
from tests.planner.test_policy import SCENARIO_LATERAL_MARGIN_M, _dense_arrivals, shipped_geometry
from tracker.params import BicycleParams

# the shipped vehicle's body-heading model, so that the curvature's part is exercised
SHIPPED_BARRIER = FilterBarrier(**sideslip_of(BicycleParams()))


@pytest.fixture(scope="module")
def geometry():
    return shipped_geometry()


def _random_trajectory(rng, route, t0: float) -> Trajectory:
    """A stop-and-go-like profile of constant-acceleration pieces along ``route``."""
    pieces = [(rng.uniform(0.5, 4.0), rng.uniform(0.0, 12.0), rng.uniform(-3.0, 2.0))]
    for _ in range(int(rng.integers(1, 5))):
        duration, v, a = pieces[-1]
        v_end = max(v + a * duration, 0.0)
        pieces[-1] = (duration, v, (v_end - v) / duration)
        pieces.append((rng.uniform(0.5, 4.0), v_end, rng.uniform(-3.0, 2.0)))
    duration, v, a = pieces[-1]
    pieces[-1] = (duration, v, max(a, -v / duration))
    start = route.path.breaks[0] + rng.uniform(5.0, 40.0)
    return Trajectory(route.path, pieces_to_profile(t0, start, pieces))


def test_the_compiled_samples_equal_numpys_bit_for_bit(geometry):
    """Profile samples, positions, velocities, body headings and the first rejected sample
    of random pairs: each the numpy reference's value exactly (``==``, not a tolerance)."""
    planner = CrossingPlanner(geometry, PlannerParams(barrier=SHIPPED_BARRIER))
    constants, sideslip = planner._barrier_constants()
    assert sideslip[2]  # the sideslip model is on: the curvature's cube is exercised
    routes = [planner.routes[m] for m in sorted(planner.routes)]
    rng = np.random.default_rng(20)
    rejected = inside_pairs = 0
    for _ in range(200):
        a, b = rng.choice(len(routes), 2)
        mine = _random_trajectory(rng, routes[a], 0.0)
        theirs = _random_trajectory(rng, routes[b], 0.0)
        times = rng.uniform(0.0, 1.0) + 0.1 * np.arange(int(rng.integers(5, 300)))
        s, v, _ = mine.profile.evaluate(times)
        ks, kv = check_kernels.profile_samples(
            times, mine.profile.breaks, mine.profile.coefficients
        )
        assert np.array_equal(ks, s) and np.array_equal(kv, v)
        inside, point, tangent, speed, cross, norm = check_kernels.candidate_motion(
            times, mine.profile.breaks, mine.profile.coefficients, mine.path.breaks,
            mine.path.coefficients,
        )  # fmt: skip
        breaks = mine.path.breaks
        assert inside == (not np.any((s < breaks[0]) | (s > breaks[-1])))
        if not inside:
            continue
        inside_pairs += 1
        p_a, v_a, e_a = _candidate_motion(
            routes[a], mine, mine.profile, times, [times], SHIPPED_BARRIER
        )
        velocity, body = check_kernels.velocity_and_body(tangent, speed, cross, norm**3, sideslip)
        assert np.array_equal(point, p_a) and np.array_equal(velocity, v_a)
        assert np.array_equal(body, e_a)
        assert np.array_equal(body, body_headings(mine.path, s, tangent, v, SHIPPED_BARRIER))
        p_b, v_b, e_b = _motion(theirs, times, SHIPPED_BARRIER)
        bad = barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, SHIPPED_BARRIER)
        lo = int(rng.integers(0, times.size))
        hi = int(rng.integers(lo, times.size + 1))
        first = check_kernels.first_violation(
            point, tangent, speed, cross, norm**3, sideslip, p_b, v_b, e_b, constants, lo, hi
        )
        if np.any(bad[lo:hi]):
            assert first == lo + int(np.argmax(bad[lo:hi]))
        elif np.any(bad):
            assert first == int(np.argmax(bad))
        else:
            assert first == -1
        rejected += first >= 0
    assert inside_pairs > 100 and rejected > 10  # both verdicts, mostly inside the paths


class _Counting(CrossingPlanner):
    """The planner under test, counting the barrier verdicts the compiled loops gave."""

    compiled_verdicts = 0
    rejected = 0

    def _barrier_compiled(self, *args):
        verdict = super()._barrier_compiled(*args)
        type(self).compiled_verdicts += verdict is not None
        type(self).rejected += verdict is False
        return verdict


@pytest.mark.parametrize(("seed", "count", "span"), [(3, 40, 20.0), (18, 40, 30.0)])
def test_compiled_checks_plans_equal_the_numpy_checks(geometry, seed, count, span):
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=LATERAL_CLEARANCE_M,
        insertion_room=False,
        barrier=SHIPPED_BARRIER,
    )
    arrivals = _dense_arrivals(seed, count, span=span)
    reference = _revisions(_simulate(CrossingPlanner(geometry, params, compiled=False), arrivals))
    _Counting.compiled_verdicts = _Counting.rejected = 0
    fast = _revisions(_simulate(_Counting(geometry, replace(params)), arrivals))
    assert len(fast) == len(reference)
    for a, b in zip(fast, reference, strict=True):
        assert a == b, (a[:8], b[:8])
    assert _Counting.rejected > 0  # the compiled loops turned candidates down: queues
    assert _Counting.compiled_verdicts > _Counting.rejected  # and passed others


def test_the_reference_planner_does_not_load_the_kernels(geometry):
    """``compiled=False`` is the numpy path throughout (no kernel module on the planner)."""
    planner = CrossingPlanner(geometry, PlannerParams(), compiled=False)
    assert planner._kernels is None
    assert CrossingPlanner(geometry, PlannerParams())._kernels is check_kernels
