"""The quiet update (``CrossingPlanner._quiet_update``): an update that would change nothing
and find every pair verdict cached returns without rebuilding the reservations and
re-checks. It must give the full update's plans bit for bit, and step aside whenever
something the pair keys read has changed since the update it was recorded from: a vehicle
off its plan, a plan that committed, an order on a lane that flipped, a vehicle that came
or went, a SUMO-driven vehicle, new parameters.

Each case is driven through two incremental planners, the one under test and a twin whose
quiet path is switched off (the full update at every step), and the results compared:
plans, releases and the counts of re-checked plans and pairs (a cached verdict costs no
evaluation in either).
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from cosim.sumo.junction import read_junction
from planner import CrossingPlanner, VehicleState
from planner.parameters import PlannerParams
from planner.signals import SignalTimes
from tests.planner.conftest import NET
from tests.planner.test_incremental import (  # noqa: F401  (the fixture)
    LAG_EVERY,
    _record,
    _replay_and_compare,
    _same_plan,
    _two,
    dense,
)
from tests.planner.test_scheduler import NARROW_CLEARANCE_M, SCENARIO_LATERAL_MARGIN_M

MOVEMENT = "W2C_0>C2E_0"  # through from the west
CROSSING = "S2C_0>C2N_0"  # through from the south
# the dense sequence is mostly queues moving as planned: most updates must be quiet
# (measured: 696 of the 901 updates of the 90 s sequence, 77 %)
QUIET_SHARE_MIN = 0.5


def _spied(planner: CrossingPlanner) -> list[bool]:
    """Whether each update of ``planner`` took the quiet path."""
    taken: list[bool] = []
    original = planner._quiet_update

    def spy(*args):
        result = original(*args)
        taken.append(result is not None)
        return result

    planner._quiet_update = spy  # type: ignore[method-assign]
    return taken


def _full_only(geometry, params) -> CrossingPlanner:
    planner = CrossingPlanner(geometry, params)
    planner._quiet_update = lambda *args: None  # type: ignore[method-assign]
    return planner


def _same_update(a, b, counts_a, counts_b) -> None:
    assert a.released == b.released
    assert len(a.plans) == len(b.plans)
    for x, y in zip(a.plans, b.plans, strict=True):
        assert _same_plan(x, y), (x.vehicle_id, y.vehicle_id)
    assert (counts_a.rechecked, counts_a.pairs) == (counts_b.rechecked, counts_b.pairs)


def test_quiet_updates_make_the_full_updates_plans_bit_for_bit(dense) -> None:  # noqa: F811
    """four_way_dense's queues with a lagging vehicle every ``LAG_EVERY`` steps (re-planned
    from where it is): against the full update at every step and the cache-free
    reference."""
    scenario, geometry, demand = dense
    planner = CrossingPlanner(geometry, scenario.planner)
    taken = _spied(planner)
    recorded = _record(planner, scenario, demand, humans=False, lags=True)
    assert len(taken) == len(recorded)
    assert sum(taken) >= QUIET_SHARE_MIN * len(taken), (sum(taken), len(taken))
    full = _full_only(geometry, scenario.planner)
    for t, automated, human, update, counts, _ in recorded:
        _same_update(update, full.update(t, automated, human), counts, full.counts)
    lagged = [k for k in range(len(recorded)) if k % LAG_EVERY == 0 and recorded[k][5]]
    assert lagged and not any(taken[k] for k in lagged)
    _, reference = _two(geometry, scenario.planner)
    _replay_and_compare(planner, reference, recorded)


def _raw(planner: CrossingPlanner, movement: str, s: float) -> float:
    route = planner.routes[movement]
    return float(np.interp(s, route.smooth_s, route.raw_s))


def _on_plan(planner, vid: str, t: float, ahead: float = 0.0, faster: float = 0.0):
    """``vid`` where its plan has it at ``t`` (``ahead`` m further, ``faster`` m/s more)."""
    plan = planner.plans[vid]
    s = float(plan.trajectory.arc_length(t)) + ahead
    v = float(plan.trajectory.speed(t)) + faster
    return VehicleState(vid, plan.movement_id, _raw(planner, plan.movement_id, s), v)


def _steady(geometry, params, start):
    """Both planners after three updates along their plans (the last one quiet)."""
    planner, full = CrossingPlanner(geometry, params), _full_only(geometry, params)
    taken = _spied(planner)
    for p in (planner, full):
        p.update(0.0, start)
        for k in (1, 2, 3):
            p.update(0.1 * k, [_on_plan(p, st.vehicle_id, 0.1 * k) for st in start])
    assert taken[-1], "the set-up's last update must be quiet"
    return planner, full, taken


def _step(planner, full, taken, t, states, human=()):
    update = planner.update(t, states, human)
    expected = full.update(t, states, human)
    _same_update(update, expected, planner.counts, full.counts)
    return update, taken[-1]


def _narrow():
    """four_way with a corridor wider than its lanes' spacing: lanes 0 and 1 of an approach
    are parallel lanes (``MovementRoute.parallel``), whose order the leader bound reads."""
    geometry = read_junction(
        NET,
        "C",
        vehicle_width=1.8,
        lateral_margin=SCENARIO_LATERAL_MARGIN_M,
        lateral_clearance=NARROW_CLEARANCE_M,
    )
    params = PlannerParams(
        lateral_margin=SCENARIO_LATERAL_MARGIN_M, lateral_clearance=NARROW_CLEARANCE_M
    )
    return geometry, params


@pytest.mark.parametrize("lanes", ["one lane", "parallel lanes"])
def test_the_quiet_update_steps_aside_when_the_order_on_a_lane_flips(
    geometry, params, lanes
) -> None:
    """``b`` planned right behind ``a``; then ``a`` reported 1 m behind its plan and ``b``
    1 m ahead of its own (both inside ``replan_deviation``): ``b`` is now ahead of ``a``, a
    pair key read by the leader bound (on one lane, or on a parallel lane closer than the
    corridor). The pair must be evaluated again."""
    first, second = MOVEMENT, MOVEMENT
    if lanes == "parallel lanes":
        geometry, params = _narrow()
        first, second = "E2C_1>C2W_1", "E2C_0>C2N_0"
    start = [VehicleState("a", first, 60.0, 12.0), VehicleState("b", second, 58.5, 12.0)]
    planner, full, taken = _steady(geometry, params, start)
    assert bool(planner.routes[second].parallel) == (lanes == "parallel lanes")
    t = 0.4
    states = [_on_plan(planner, "a", t, ahead=-1.0), _on_plan(planner, "b", t, ahead=1.0)]
    s_a = planner.routes[first].to_smooth(states[0].s)
    s_b = planner.routes[second].to_smooth(states[1].s)
    assert s_b > s_a  # the flip
    _, quiet = _step(planner, full, taken, t, states)
    assert not quiet
    assert planner.counts.evaluated == 1


def test_the_quiet_update_steps_aside_when_a_plan_commits(geometry, params) -> None:
    """``a`` is served first (nearer the entry, slow: not committed), ``b`` after it; then
    ``b`` is reported 9 m/s faster than planned: its braking distance now reaches the
    entry, so it is committed, its slot goes first among the checks and ``a``'s re-check
    meets a new pair."""
    start = [VehicleState("a", CROSSING, 200.0, 3.0), VehicleState("b", MOVEMENT, 170.0, 12.0)]
    planner, full, taken = _steady(geometry, params, start)
    t = 0.4
    states = [_on_plan(planner, "a", t), _on_plan(planner, "b", t, faster=9.0)]
    b, s_b = planner.plans["b"], planner.routes[MOVEMENT].to_smooth(states[1].s)
    assert not planner._committed(b, s_b, states[1].v - 9.0)
    assert planner._committed(b, s_b, states[1].v)
    _, quiet = _step(planner, full, taken, t, states)
    assert not quiet
    assert planner.counts.evaluated >= 1


def test_the_quiet_update_steps_aside_for_other_changes(geometry, params) -> None:
    """A deviation, an arrival, a departure, a SUMO-driven vehicle, new parameters and a
    light: each makes the full update run (and it re-plans, plans, releases or
    evaluates)."""
    start = [VehicleState("a", MOVEMENT, 60.0, 12.0), VehicleState("b", CROSSING, 40.0, 12.0)]
    # off the plan by more than replan_deviation: re-planned
    planner, full, taken = _steady(geometry, params, start)
    update, quiet = _step(
        planner, full, taken, 0.4, [_on_plan(planner, "a", 0.4, -2.6), _on_plan(planner, "b", 0.4)]
    )
    assert not quiet and [p.vehicle_id for p in update.plans] == ["a"]
    # a newcomer: planned
    planner, full, taken = _steady(geometry, params, start)
    states = [_on_plan(planner, v, 0.4) for v in ("a", "b")]
    update, quiet = _step(
        planner, full, taken, 0.4, [*states, VehicleState("c", CROSSING, 10.0, 12.0)]
    )
    assert not quiet and [p.vehicle_id for p in update.plans] == ["c"]
    # a departure: released
    planner, full, taken = _steady(geometry, params, start)
    update, quiet = _step(planner, full, taken, 0.4, [_on_plan(planner, "a", 0.4)])
    assert not quiet and update.released == ("b",)
    # a SUMO-driven vehicle: its windows are computed at every update
    planner, full, taken = _steady(geometry, params, start)
    states = [_on_plan(planner, v, 0.4) for v in ("a", "b")]
    _, quiet = _step(
        planner, full, taken, 0.4, states, [VehicleState("h", "N2C_0>C2S_0", 20.0, 10.0)]
    )
    assert not quiet
    # new parameters: the cached verdicts read them
    planner, full, taken = _steady(geometry, params, start)
    for p in (planner, full):
        p.params = replace(params, clearance_time=params.clearance_time + 0.5)
    states = [_on_plan(planner, v, 0.4) for v in ("a", "b")]
    _, quiet = _step(planner, full, taken, 0.4, states)
    assert not quiet and planner.counts.evaluated == full.counts.evaluated >= 1
    # a light to obey from now on: its red is part of every re-check
    planner, full, taken = _steady(geometry, params, start)
    light = SignalTimes(start=0.0, phases=((0.2, True), (60.0, False)))
    for p in (planner, full):
        p.obey_signals({MOVEMENT: light})
    update, quiet = _step(planner, full, taken, 0.4, [_on_plan(planner, v, 0.4) for v in "ab"])
    assert not quiet and [p.vehicle_id for p in update.plans] == ["a"]
    # and nothing changed: quiet, with the full update's counts
    planner, full, taken = _steady(geometry, params, start)
    update, quiet = _step(planner, full, taken, 0.4, [_on_plan(planner, v, 0.4) for v in "ab"])
    assert quiet and not update.plans and not update.released
