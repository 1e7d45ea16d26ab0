"""The quiet update's test of its plans in one compiled call
(``CrossingPlanner._quiet_compiled``, ``planner.check_kernels.quiet_unchanged``, issue 19):
the same verdict as the Python test (``_quiet_update`` handed the smooth arc lengths) on
every update of four_way_dense's queues and on states moved to the test's edges (a vehicle
at ``replan_deviation`` off its plan, at the braking distance of its commitment, tied with
another on its lane, before and past its route's table), and the arrays it reads of the
quiet key's plans made again for every new key (a re-planned vehicle on its new plan is
quiet again, and the arrays are the new plans').
"""

from __future__ import annotations

import math
import random

import numpy as np

from planner import CrossingPlanner, VehicleState
from tests.planner.test_incremental import _record, dense  # noqa: F401  (the fixture)
from tests.planner.test_quiet_update import (
    CROSSING,
    MOVEMENT,
    _on_plan,
    _raw,
    _steady,
    _step,
)

EDGE_VARIANTS = 6  # moved copies of each update's states with a quiet key
VERDICTS_MIN = 200  # each verdict (quiet, not quiet) must be met at least this often


def _verdicts(planner: CrossingPlanner, t: float, automated: list[VehicleState]):
    """(the compiled test's verdict, the Python test's) on ``automated`` at ``t``."""
    states = {st.vehicle_id: st for st in automated}
    smooth = {v: planner.routes[st.movement_id].to_smooth(st.s) for v, st in states.items()}
    compiled = planner._quiet_update(t, automated, (), states, None) is not None
    python = planner._quiet_update(t, automated, (), states, smooth) is not None
    return compiled, python


def _moved(planner: CrossingPlanner, t: float, automated, rng: random.Random):
    """``automated`` with one vehicle moved to an edge of the quiet test."""
    out = list(automated)
    k = rng.randrange(len(out))
    st = out[k]
    plan = planner._plans.get(st.vehicle_id)
    if plan is None:
        return out
    route = planner.routes[st.movement_id]
    params = planner.params
    at = plan.trajectory.profile.position_at(t)
    kind = rng.randrange(5)
    s, v = st.s, st.v
    if kind == 0:  # at replan_deviation off its plan, give or take a few ulps
        side = rng.choice((-1.0, 1.0))
        target = at + side * params.replan_deviation
        s = float(np.interp(target, route.smooth_s, route.raw_s))
        s = s + rng.randint(-3, 3) * math.ulp(s)
    elif kind == 1:  # at the braking distance of its commitment
        start = route.entry - params.reference_to_front
        gap = start - route.to_smooth(s) - params.commit_margin
        if gap > 0.0:
            v = math.sqrt(gap * 2.0 * -params.a_min)
            v = max(0.0, v + rng.randint(-3, 3) * math.ulp(v))
    elif kind == 2:  # tied with another vehicle of its lane
        same = [o for o in out if o.movement_id.split(">")[0] == st.movement_id.split(">")[0]]
        other = rng.choice(same)
        if other.movement_id == st.movement_id:
            s = other.s
    elif kind == 3:  # on a break of its route's raw -> smooth table
        j = int(np.searchsorted(route.raw_s, s))
        if 0 < j < route.raw_s.size:
            s = float(route.raw_s[j])
    else:  # before or past the table (the linear continuation)
        s = float(route.raw_s[0] - rng.random()) if rng.random() < 0.5 else float(
            route.raw_s[-1] + rng.random()
        )  # fmt: skip
    out[k] = VehicleState(st.vehicle_id, st.movement_id, s, v)
    return out


def test_the_compiled_quiet_test_gives_the_python_verdict(dense) -> None:  # noqa: F811
    """Every update of the dense queues with lagging vehicles, and EDGE_VARIANTS moved
    copies of each one with a quiet key: the compiled and the Python test agree, and both
    verdicts occur often (so the comparison can fail)."""
    scenario, geometry, demand = dense
    recorded = _record(CrossingPlanner(geometry, scenario.planner), scenario, demand,
                       humans=False, lags=True)  # fmt: skip
    planner = CrossingPlanner(geometry, scenario.planner)
    assert planner.compiled and not planner._parallel
    rng = random.Random(19)
    seen = {True: 0, False: 0}
    for t, automated, human, _, _, _ in recorded:
        if planner._quiet is not None and automated:
            for states in [automated] + [
                _moved(planner, t, automated, rng) for _ in range(EDGE_VARIANTS)
            ]:
                compiled, python = _verdicts(planner, t, states)
                assert compiled == python, (t, states)
                seen[python] += 1
        planner.update(t, automated, human)
    assert min(seen.values()) >= VERDICTS_MIN, seen


def test_the_compiled_arrays_are_made_again_for_a_new_key(geometry, params) -> None:
    """``a`` lags 2.6 m (over ``replan_deviation``) and is re-planned: a new plan object,
    a new quiet key at the next update that changes nothing, and the arrays of the key's
    plans made again. Were the old plan's profile kept, ``a`` on its new plan would read
    as off it (and ``b``'s arrays as someone else's): the update after must be quiet, its
    plans the full update's, and the arrays the new plans'."""
    start = [VehicleState("a", MOVEMENT, 60.0, 12.0), VehicleState("b", CROSSING, 40.0, 12.0)]
    planner, full, taken = _steady(geometry, params, start)
    _step(planner, full, taken, 0.4, [_on_plan(planner, v, 0.4) for v in "ab"])
    old = planner._quiet_packed
    assert taken[-1] and old is not None  # the arrays of the first key, in use
    old_a = planner.plans["a"]
    update, quiet = _step(
        planner, full, taken, 0.5, [_on_plan(planner, "a", 0.5, -2.6), _on_plan(planner, "b", 0.5)]
    )
    assert not quiet and [p.vehicle_id for p in update.plans] == ["a"]
    assert planner.plans["a"] is not old_a
    assert planner._quiet_packed is None
    # the first update on the new plan changes nothing: a new key; the next is quiet
    for t in (0.6, 0.7, 0.8):
        update, quiet = _step(planner, full, taken, t, [_on_plan(planner, v, t) for v in "ab"])
        assert not update.plans and not update.released
    assert quiet
    packed = planner._quiet_packed
    assert packed is not None and packed is not old
    existing = sorted(planner.plans.values(), key=lambda p: p.order)
    breaks = np.concatenate([p.trajectory.profile.breaks for p in existing])
    assert np.array_equal(packed[5], breaks)
    # on the old plan's position now, ``a`` is off its new plan: not quiet (re-planned)
    t = 0.9
    s_old = float(old_a.trajectory.arc_length(t))
    moved = VehicleState("a", MOVEMENT, _raw(planner, MOVEMENT, s_old), 12.0)
    new_at = planner.plans["a"].trajectory.profile.position_at(t)
    assert abs(new_at - planner.routes[MOVEMENT].to_smooth(moved.s)) > params.replan_deviation
    _, quiet = _step(planner, full, taken, t, [moved, _on_plan(planner, "b", t)])
    assert not quiet


def test_a_tie_on_a_lane_is_read_as_the_stable_sort_reads_it(geometry, params) -> None:
    """``b`` planned 1.5 m behind ``a`` on the same lane, then both reported at the same
    arc length (each within ``replan_deviation`` of its plan): the stable sort by arc
    length keeps ``a`` (first in FCFS order) first, where the key recorded ``b`` first
    (behind), so the order changed and the update is not quiet, in both tests. A moved
    vehicle of the recorded queues never ties (its leader is metres away: it is off its
    plan first), so this case is built."""
    start = [VehicleState("a", MOVEMENT, 60.0, 12.0), VehicleState("b", MOVEMENT, 58.5, 12.0)]
    planner, full, taken = _steady(geometry, params, start)
    t = 0.4
    at = [planner.plans[v].trajectory.profile.position_at(t) for v in "ab"]
    middle = _raw(planner, MOVEMENT, 0.5 * (at[0] + at[1]))
    states = [VehicleState(v, MOVEMENT, middle, 12.0) for v in "ab"]
    smooth = planner.routes[MOVEMENT].to_smooth(middle)
    assert all(abs(x - smooth) < params.replan_deviation for x in at)
    assert _verdicts(planner, t, states) == (False, False)
    _, quiet = _step(planner, full, taken, t, states)
    assert not quiet
