"""The incremental planner (``CrossingPlanner(incremental=True)``, the default) against its
cache-free reference (``incremental=False``): the same plans bit for bit at every update of
a recorded sequence, and a bounded number of pair evaluations per update in queues.

The sequence: four_way_dense's demand (its route file, departures before ``SECONDS``) on
its junction and planner parameters, with the insertion guard of ``bench/policy_cost.py``;
every vehicle is where its latest plan puts it (perfect tracking), except that every
``LAG_EVERY`` steps one vehicle is reported ``LAG_M`` behind its plan (more than
``replan_deviation``: it is re-planned from there), and every ``HUMAN_EVERY``-th departure is
SUMO-driven, driven here at ``HUMAN_SPEED`` with a stop of ``HUMAN_STOP_S`` before the
entry. The incremental planner is driven by it and every update's inputs recorded; the
reference planner is given the recorded inputs.
"""

from __future__ import annotations

import dataclasses
import random
import xml.etree.ElementTree as ET
from dataclasses import replace

import numpy as np
import pytest

from cosim.runtime.junctions import scenario_junction
from cosim.scenario.loader import load_scenario
from planner import CrossingPlanner, VehicleState
from planner.signals import SignalTimes

SECONDS = 90.0  # s of demand replayed
LAG_EVERY = 23  # steps between two vehicles reported behind their plans
LAG_M = 2.6  # m behind the plan: past replan_deviation (2 m)
HUMAN_EVERY = 4  # every 4th departure is SUMO-driven
HUMAN_SPEED = 9.0  # m/s
HUMAN_STOP_S = 4.0  # s at rest before the entry
HUMAN_STOP_BEFORE_M = 6.0  # m before the entry (front) where it stops
INSERTION_S = 2.5  # m: raw arc length of the reference point at the edge start
GUARD_GAP_M = 2.5  # m: standstill gap of the departure guard
RELEASE_BEYOND_M = 10.0  # m past the exit a vehicle is no longer passed in
# the reference re-checks every pair at every update; the cache must save most of that in
# the queued part of the sequence (measured: 330 of 35447 pairs, 0.9 %)
EVALUATED_SHARE_MAX = 0.05
REPLANS_MIN = 10  # the sequence must re-plan open plans
STEADY_UPDATES_MIN = 20  # updates with nothing new to check must occur, and cost no pair


def _to_raw(route, s: float) -> float:
    """Raw arc length [m] of smooth ``s`` [m]: the inverse of ``MovementRoute.to_smooth``,
    linear beyond the table as it is (``np.interp`` alone would hold a vehicle past the
    exit at the table's end, its plan running on: a deviation and a re-plan every step)."""
    if s <= route.smooth_s[0]:
        return float(route.raw_s[0] + (s - route.smooth_s[0]))
    if s >= route.smooth_s[-1]:
        return float(route.raw_s[-1] + (s - route.smooth_s[-1]))
    return float(np.interp(s, route.smooth_s, route.raw_s))


@pytest.fixture(scope="module")
def dense():
    scenario = load_scenario("four_way_dense")
    geometry = scenario_junction(scenario)
    root = ET.parse(scenario.files.routes).getroot()
    routes = {r.get("id"): r.get("edges").split() for r in root.iter("route")}
    demand = []
    for v in root.iter("vehicle"):
        depart = float(v.get("depart"))
        if depart < SECONDS:
            edges = routes[v.get("route")]
            movement = geometry.movement_for(f"{edges[0]}_{v.get('departLane')}", edges[1:])
            demand.append((depart, v.get("id"), movement.id))
    return scenario, geometry, demand


def _record(planner: CrossingPlanner, scenario, demand, *, humans: bool, lags: bool):
    """Drive ``planner`` over the sequence; returns ``[(t, automated, human, update, counts,
    plans before the update)]``."""
    params = planner.params
    dt = scenario.run.dt_sumo
    rng = random.Random(20)
    pending = list(demand)
    plans: dict[str, object] = {}
    people: dict[str, list] = {}  # id -> [movement, raw s, v, stopped until]
    brake = -params.a_min
    out = []
    for k in range(round(SECONDS / dt) + 1):
        t = round(k * dt, 6)
        automated = []
        lagging = rng.choice(sorted(plans)) if lags and plans and k % LAG_EVERY == 0 else None
        for vid, plan in plans.items():
            route = planner.routes[plan.movement_id]
            s = float(plan.trajectory.arc_length(t))
            if s > route.exit + RELEASE_BEYOND_M:
                continue
            if vid == lagging:
                s -= LAG_M
            raw = _to_raw(route, s)
            v = max(0.0, float(plan.trajectory.speed(t)))
            automated.append(VehicleState(vid, plan.movement_id, raw, v))
        human = []
        for vid, item in list(people.items()):
            movement, s, v, until = item
            route = planner.routes[movement]
            stop = route.entry - params.reference_to_front - HUMAN_STOP_BEFORE_M
            if until is None and s >= stop:
                item[3] = until = t + HUMAN_STOP_S
            if until is not None and t < until:
                item[2] = v = 0.0
            else:
                item[2] = v = HUMAN_SPEED
            item[1] = s = s + v * dt
            if route.to_smooth(s) > route.exit + RELEASE_BEYOND_M:
                del people[vid]
                continue
            human.append(VehicleState(vid, movement, s, v))
        waiting = []
        everyone = automated + human
        for item in pending:
            due, vid, movement = item
            if due > t + 1e-9:
                waiting.append(item)
                continue
            route = planner.routes[movement]
            lanes = {route.movement.incoming.id, *route.parallel}
            need = params.vehicle_length + GUARD_GAP_M + params.v_max**2 / (2.0 * brake)
            clear = all(
                planner.routes[o.movement_id].movement.incoming.id not in lanes
                or o.s - INSERTION_S >= need
                for o in everyone
            )
            if not clear:
                waiting.append(item)
            elif humans and int(vid.rsplit(".", 1)[-1]) % HUMAN_EVERY == 0:
                people[vid] = [movement, INSERTION_S, HUMAN_SPEED, None]
                human.append(VehicleState(vid, movement, INSERTION_S, HUMAN_SPEED))
            else:
                automated.append(VehicleState(vid, movement, INSERTION_S, params.v_max))
        pending = waiting
        before = planner.plans
        update = planner.update(t, automated, human)
        out.append((t, automated, human, update, planner.counts, before))
        for plan in update.plans:
            plans[plan.vehicle_id] = plan
        for vid in update.released:
            plans.pop(vid, None)
    return out


def _same_plan(a, b) -> bool:
    fields = [f.name for f in dataclasses.fields(a) if f.name != "trajectory"]
    if any(getattr(a, f) != getattr(b, f) for f in fields):
        return False
    pa, pb = a.trajectory.profile, b.trajectory.profile
    return (
        a.trajectory.path is b.trajectory.path
        and np.array_equal(pa.breaks, pb.breaks)
        and np.array_equal(pa.coefficients, pb.coefficients)
    )


def _replay_and_compare(incremental: CrossingPlanner, reference: CrossingPlanner, recorded):
    for t, automated, human, update, _, _ in recorded:
        expected = reference.update(t, automated, human)
        assert update.released == expected.released, t
        assert len(update.plans) == len(expected.plans), t
        for a, b in zip(update.plans, expected.plans, strict=True):
            assert _same_plan(a, b), (t, a.vehicle_id, b.vehicle_id)
        assert reference.counts.evaluated == reference.counts.pairs
    assert sorted(incremental.plans) == sorted(reference.plans)
    for vid, plan in incremental.plans.items():
        assert _same_plan(plan, reference.plans[vid]), vid


def _two(geometry, params) -> tuple[CrossingPlanner, CrossingPlanner]:
    a = CrossingPlanner(geometry, params)
    b = CrossingPlanner(geometry, params, incremental=False)
    assert a.incremental and not b.incremental
    return a, b


@pytest.mark.parametrize("policy", ["fcfs", "phase"])
def test_the_incremental_planner_makes_the_references_plans_bit_for_bit(dense, policy) -> None:
    """Humans, re-plans from lagging states and queues; FCFS (the shipped policy) and the
    phase policy (whose re-plans of open plans go through ``_still_clear``)."""
    scenario, geometry, demand = dense
    incremental, reference = _two(geometry, replace(scenario.planner, policy=policy))
    recorded = _record(incremental, scenario, demand, humans=True, lags=True)
    # re-plans happened, and SUMO-driven vehicles were there
    assert sum(p.revision > 0 for r in recorded for p in r[3].plans) >= REPLANS_MIN
    assert any(r[2] for r in recorded)
    _replay_and_compare(incremental, reference, recorded)


def test_the_incremental_planner_obeys_a_light_as_the_reference_does(dense) -> None:
    """The light's red is one more factor of the re-check's AND (``SignalTimes``)."""
    scenario, geometry, demand = dense
    incremental, reference = _two(geometry, scenario.planner)
    light = SignalTimes(start=0.0, phases=((12.0, True), (9.0, False)))
    north = {m: light for m in incremental.routes if m.startswith("N2C")}
    incremental.obey_signals(north)
    reference.obey_signals(north)
    recorded = _record(incremental, scenario, demand, humans=False, lags=True)
    _replay_and_compare(incremental, reference, recorded)


def test_pair_evaluations_per_update_in_queues_are_bounded(dense) -> None:
    """The bound (docs/planner.md, "Incremental updates"): with FCFS an update evaluates
    at most

        R * H + |C| * (R + K) + F

    pairs, R open plans re-checked, H SUMO-driven windows, K checks, C the vehicles whose
    plan was made in this update or the previous one, or that committed (or, slowing
    down, ceased to be committed) in this one, F the (re-checked plan, automated check)
    pairs whose order along the lane (``other.s > s``) changed since the previous update.
    All automated and perfectly tracked here, so H = 0: an update with no new plan and no
    commitment evaluates no pair at all, where the reference evaluates every (open plan,
    check) pair.
    """
    scenario, geometry, demand = dense
    planner = CrossingPlanner(geometry, scenario.planner)
    recorded = _record(planner, scenario, demand, humans=False, lags=False)
    made_before: set[str] = set()
    committed_before: set[str] = set()
    s_before: dict[str, float] = {}
    steady = 0
    total = 0
    for t, automated, _, update, counts, before in recorded:
        smooth = {st.vehicle_id: planner.routes[st.movement_id].to_smooth(st.s) for st in automated}
        speed = {st.vehicle_id: st.v for st in automated}
        made = {p.vehicle_id for p in update.plans}
        committed = {
            vid
            for vid, plan in before.items()
            if vid in smooth and planner._committed(plan, smooth[vid], speed[vid])
        }
        changed = made | made_before | (committed ^ committed_before)
        maybe_open = [vid for vid in before if vid in smooth and vid not in committed]
        flips = sum(
            1
            for a in maybe_open
            for b in smooth
            if b != a
            and a in s_before
            and b in s_before
            and (smooth[b] > smooth[a]) != (s_before[b] > s_before[a])
        )
        bound = len(changed) * (counts.rechecked + len(smooth)) + flips
        assert counts.evaluated <= bound, (t, counts, len(changed), flips)
        if not changed and not flips and counts.rechecked:
            steady += 1
            assert counts.evaluated == 0, (t, counts)
        total += counts.evaluated
        made_before, committed_before, s_before = made, committed, smooth
    assert steady >= STEADY_UPDATES_MIN
    # the same updates without the cache: every (open plan, check) pair each time
    reference = CrossingPlanner(geometry, scenario.planner, incremental=False)
    reference_total = 0
    for t, automated, human, *_ in recorded:
        reference.update(t, automated, human)
        reference_total += reference.counts.evaluated
    assert total <= EVALUATED_SHARE_MAX * reference_total, (total, reference_total)


def test_a_pair_whose_order_on_the_lane_flips_is_checked_again(geometry, params) -> None:
    """The order along the lane is part of a pair's key (``other.s > s``). ``a`` is planned
    before ``b`` on the same lane; ``b``'s reservation checked against ``a``'s plan allows
    it while ``b`` is behind, and forbids it once ``b`` is reported ahead (``a`` must then
    follow it by the headway). In a run a check ahead on the lane is a committed vehicle or
    an earlier one in the order; here the re-check is called directly, one call per
    update, with the verdicts of the previous call."""
    movement = "W2C_0>C2E_0"
    results = {}
    for planner in _two(geometry, params):
        planner.update(0.0, [VehicleState("a", movement, 60.0, 12.0)])
        planner.update(0.1, [VehicleState("a", movement, 61.2, 12.0)])
        planner.update(
            0.2, [VehicleState("a", movement, 62.4, 12.0), VehicleState("b", movement, 40.0, 12.0)]
        )
        a, b = planner.plans["a"], planner.plans["b"]
        assert b.arrival_time > a.arrival_time
        s_a = planner.routes[movement].to_smooth(62.4)
        verdicts = []
        for s_b in (s_a - 10.0, s_a + 1.0):  # behind, then ahead
            found: dict = {}
            allowed = planner._recheck(
                0.3, a, s_a, [planner._slot(b, s_b)], [(b, False)], 0, found, [0, 0, 0]
            )
            planner._verdicts = found
            verdicts.append(allowed)
        results[planner.incremental] = verdicts
    assert results[False] == [True, False]
    assert results[True] == results[False]
