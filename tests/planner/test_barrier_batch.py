"""The barrier check in one evaluation per candidate, the others' motions cached: the
same plans bit for bit as the check of one pair at a time (issue 20).

In four_way_dense (300 s, cProfile) ``_barrier_ok`` was 51 of the scheduler's 58 s: per
candidate arrival (every retry, crossing speed and stop-and-wait alternative) it sampled
the candidate's and every crosser's motion through numpy on short arrays, one pair at a
time, and the crossers' motions again for every candidate. The reference below is that
loop, as it was at a3967d8; the planner under test must agree with it on every plan
revision of dense seeded bursts (perfect tracking).
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from planner.parameters import FilterBarrier, PlannerParams
from planner.reservations import crossing_offsets
from planner.scheduler import (
    BARRIER_LEAD,
    BARRIER_SAMPLE,
    CrossingPlanner,
    _motion,
    barrier_violations,
)
from planner.speed_profile import pieces_to_profile
from planner.trajectory import Trajectory
from tests.planner.test_planned_spacing import LATERAL_CLEARANCE_M, _simulate
from tests.planner.test_policy import SCENARIO_LATERAL_MARGIN_M, _dense_arrivals, shipped_geometry


class _PairByPair(CrossingPlanner):
    """The barrier check of a3967d8: one pair at a time, nothing cached."""

    def _barrier_ok(self, t, route, t_a, v_cross, approach, crossers) -> bool:
        if not crossers.others:
            return True
        start = route.entry - self.params.reference_to_front
        offsets, _ = crossing_offsets(route, self.params, v_cross)
        profile = approach.then(
            pieces_to_profile(t_a, start, self._crossing_tail(route, t_a, v_cross))
        )
        mine = Trajectory(route.path, profile)
        for theirs, shared, t_in, t_out in crossers.others:
            c_in = min(t_a + offsets[cid][0] for cid in shared)
            c_out = max(t_a + offsets[cid][1] for cid in shared)
            lo = max(t, min(c_in, t_in) - BARRIER_LEAD)
            hi = min(c_out, t_out)
            if hi <= lo:
                continue
            times = lo + BARRIER_SAMPLE * np.arange(math.ceil((hi - lo) / BARRIER_SAMPLE) + 1)
            p_a, v_a, e_a = _motion(mine, times, self.params.barrier)
            p_b, v_b, e_b = _motion(theirs, times, self.params.barrier)
            if np.any(barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, self.params.barrier)):
                return False
        return True


class _Counting(CrossingPlanner):
    """The planner under test, counting the cache's hits and the rejected candidates (so
    the test sees both paths used)."""

    hits = 0
    rejected = 0

    def _barrier_ok(self, *args) -> bool:
        ok = super()._barrier_ok(*args)
        type(self).rejected += not ok
        return ok

    def _their_motion(self, t, theirs, lo, n):
        before = len(self._motions) if self._motions_t == t else 0
        out = super()._their_motion(t, theirs, lo, n)
        if len(self._motions) == before:
            type(self).hits += 1
        return out


@pytest.fixture(scope="module")
def geometry():
    return shipped_geometry()


def _revisions(run) -> list[tuple]:
    """Every plan revision: its figures and its trajectory's arrays, exactly."""
    rows = []
    for vid in sorted(run.history):
        for p in run.history[vid]:
            prof = p.trajectory.profile
            rows.append(
                (
                    vid, p.revision, p.order, p.planned_at, p.arrival_time, p.exit_time,
                    p.crossing_speed, p.status, prof.breaks.tobytes(), prof.coefficients.tobytes(),
                )
            )  # fmt: skip
    return rows


@pytest.mark.parametrize(("seed", "count", "span"), [(3, 40, 20.0), (18, 40, 30.0)])
def test_batched_barrier_check_plans_equal_the_pair_by_pair_check(geometry, seed, count, span):
    from cosim.scenario.loader import sideslip_of
    from tracker.params import BicycleParams

    # the shipped vehicle's body-heading model: the turns' gates on the curvature too
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=LATERAL_CLEARANCE_M,
        insertion_room=False,
        barrier=FilterBarrier(**sideslip_of(BicycleParams())),
    )
    arrivals = _dense_arrivals(seed, count, span=span)
    reference = _revisions(_simulate(_PairByPair(geometry, params), arrivals))
    _Counting.hits = _Counting.rejected = 0
    fast = _revisions(_simulate(_Counting(geometry, replace(params)), arrivals))
    assert len(fast) == len(reference)
    for a, b in zip(fast, reference, strict=True):
        assert a == b, (a[:8], b[:8])
    assert _Counting.rejected > 0  # the barrier turned candidates down: queues, not free flow
    assert _Counting.hits > 0  # candidates did reuse the others' cached motions
