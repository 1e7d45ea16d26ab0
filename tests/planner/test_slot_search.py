"""The slot search's shared work: the same plans bit for bit as the per-candidate code of
3686483 (issue 20).

On the planner-alone replay of ``four_way_dense`` (150 s, ``bench/slot_search.py``) the
slot searches were about half of the updates' CPU time and ``_barrier_ok`` over half of
the searches: per candidate it looked up the crossers' windows over the shared areas
(``crossing_offsets`` and a min/max per crosser) and sampled their motions again for every
stop-and-wait alternative of the same arrival, which sees the same grids; and every
update rebuilt each plan's occupancy table for its slot. The reference below is that code
as it was at 3686483; the planner under test (windows once per crossing speed, the
crossers' samples once per candidate arrival, one piece search for the candidate's point
and tangent, slot tables per plan) must agree with it on every plan revision of dense
seeded bursts (perfect tracking), and must have used the shared work.
"""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from planner.parameters import PlannerParams
from planner.reservations import Slot, crossing_offsets
from planner.scheduler import (
    BARRIER_LEAD,
    BARRIER_SAMPLE,
    CrossingPlanner,
    _motion,
    barrier_violations,
)
from planner.speed_profile import pieces_to_profile
from planner.trajectory import Trajectory
from tests.planner.test_barrier_batch import _revisions
from tests.planner.test_planned_spacing import LATERAL_CLEARANCE_M, _simulate
from tests.planner.test_policy import SCENARIO_LATERAL_MARGIN_M, _dense_arrivals, shipped_geometry


class _PerCandidate(CrossingPlanner):
    """``_barrier_ok`` and ``_slot`` of 3686483: everything per candidate, per update."""

    def _barrier_ok(self, t, route, t_a, v_cross, approach, crossers) -> bool:
        if not crossers.others:
            return True
        start = route.entry - self.params.reference_to_front
        offsets, _ = crossing_offsets(route, self.params, v_cross)
        profile = approach.then(
            pieces_to_profile(t_a, start, self._crossing_tail(route, t_a, v_cross))
        )
        mine = Trajectory(route.path, profile)
        grids: list[np.ndarray] = []
        theirs_at = []
        for theirs, shared, t_in, t_out in crossers.others:
            c_in = min(t_a + offsets[cid][0] for cid in shared)
            c_out = max(t_a + offsets[cid][1] for cid in shared)
            lo = max(t, min(c_in, t_in) - BARRIER_LEAD)
            hi = min(c_out, t_out)
            if hi <= lo:
                continue
            n = math.ceil((hi - lo) / BARRIER_SAMPLE) + 1
            grids.append(lo + BARRIER_SAMPLE * np.arange(n))
            theirs_at.append(self._their_motion(t, theirs, lo, n))
        if not grids:
            return True
        times = np.concatenate(grids)
        s_mine, speed, _ = profile.evaluate(times)
        breaks = route.path.breaks
        if np.any((s_mine < breaks[0]) | (s_mine > breaks[-1])):
            parts = [_motion(mine, g, self.params.barrier) for g in grids]
            p_a, v_a, e_a = (np.concatenate([m[k] for m in parts]) for k in range(3))
        else:
            tangent = route.path.tangent(s_mine)
            e_a = tangent / np.maximum(np.hypot(tangent[:, :1], tangent[:, 1:]), 1e-12)
            p_a, v_a = route.path.point(s_mine), e_a * np.asarray(speed)[:, None]
        p_b, v_b, e_b = (np.concatenate([m[k] for m in theirs_at]) for k in range(3))
        return not np.any(barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, self.params.barrier))

    def _slot(self, plan, s):
        route = self.routes[plan.movement_id]
        return Slot(
            vehicle_id=plan.vehicle_id,
            incoming=route.movement.incoming.id,
            outgoing=route.movement.outgoing.id,
            s=s,
            v_cross=plan.crossing_speed,
            arrival=(plan.arrival_time, plan.arrival_time),
            exit_time=(plan.exit_time, plan.exit_time),
            occupancies={o.conflict_id: (o.t_in, o.t_out) for o in plan.occupancies},
            profile=plan.trajectory.profile,
        )


class _Counting(CrossingPlanner):
    """The planner under test, counting the barrier checks that found their candidate's
    samples made (a stop-and-wait alternative of an arrival already checked), the
    rejected candidates and the slots built from a kept table."""

    shared = 0
    rejected = 0
    kept = 0

    def _barrier_ok(self, t, route, t_a, v_cross, approach, crossers) -> bool:
        type(self).shared += (t_a, v_cross) in crossers.samples
        ok = super()._barrier_ok(t, route, t_a, v_cross, approach, crossers)
        type(self).rejected += not ok
        return ok

    def _slot(self, plan, s):
        type(self).kept += id(plan) in self._slot_parts
        return super()._slot(plan, s)


@pytest.fixture(scope="module")
def geometry():
    return shipped_geometry()


@pytest.mark.parametrize(("seed", "count", "span"), [(3, 40, 20.0), (18, 40, 30.0)])
def test_shared_slot_search_work_plans_equal_the_per_candidate_code(geometry, seed, count, span):
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=LATERAL_CLEARANCE_M,
        insertion_room=False,
    )
    arrivals = _dense_arrivals(seed, count, span=span)
    reference = _revisions(_simulate(_PerCandidate(geometry, params), arrivals))
    _Counting.shared = _Counting.rejected = _Counting.kept = 0
    fast = _revisions(_simulate(_Counting(geometry, replace(params)), arrivals))
    assert len(fast) == len(reference)
    for a, b in zip(fast, reference, strict=True):
        assert a == b, (a[:8], b[:8])
    assert _Counting.rejected > 0  # the barrier turned candidates down: queues, not free flow
    assert _Counting.shared > 0  # stop-and-wait alternatives did share their arrival's samples
    assert _Counting.kept > 0  # slots were built from kept tables
