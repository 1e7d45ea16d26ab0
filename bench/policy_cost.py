"""Cost per update and schedule of the planner's policies, the planner alone, side by side.

    python bench/policy_cost.py [--scenario four_way_dense] [--seconds 120] [--repeat 3]
                                [--policies fcfs,platoon] [--demand VEH_PER_H]
                                [--set KEY=VALUE ...] [--drop-head-on] [--json]

The scenario's demand (its route file, departures due before ``--seconds``) is replayed
into a :class:`planner.CrossingPlanner` with perfect tracking: every vehicle is where its
latest plan says, the planner is called every SUMO step (``run.dt_sumo``) as in
``cosim run``, and a departure enters at the edge start only when it could stop behind the
vehicles ahead on its lane and the parallel lane (cosim's departure guard, docs/cosim.md),
otherwise it is held. No SUMO, no tracker, no filter: the schedule alone.

Each repeat runs every policy once, in turn, in this process (same load); printed per
policy: the median over repeats of the mean and p99 CPU time per update [ms], the vehicles
whose planned front entered the junction before the end (per hour), their mean wait before
insertion [s] and planned delay [s] (over the last plans that have a slot; the vehicles
held before the entry at the end, whose safe plan has none, are counted apart), the mean
entry delay of every vehicle due (its planned front at the junction entry, or the end if
it is not there, minus its due time and the free-flow time from the edge start at
``v_max``: a lower bound of the total delay, the wait before insertion included); how the
left turns were served (the share of left-turn entries with the opposing left turn
entering within ``PAIR_WITHIN``, and the mean and median head wait of a left-turner,
``left_turn_service``); and the ratios of each policy's mean update cost to the first
policy's, per repeat and their median. The last line with ``--json`` is one JSON object.
``--drop-head-on`` (NOT SAFE, an experiment, with ``cbf.crossing_barrier=backup``): the
barrier check accepts the opposing head-on samples (``bench/head_on.py``).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import statistics
import sys
import time
import xml.etree.ElementTree as ET
from dataclasses import replace
from pathlib import Path
from tempfile import mkdtemp

import numpy as np

from cosim.cli.run import parse_sets
from cosim.errors import ScenarioError
from cosim.runtime.junctions import scenario_junction
from cosim.scenario.demand import with_demand
from cosim.scenario.loader import load_scenario
from planner import CrossingPlanner, VehicleState
from planner.policy import opposing_left_turns

INSERTION_S = 2.5  # m: raw arc length of the reference point at the edge start
GUARD_GAP = 2.5  # m: standstill gap of the departure guard
PAIR_WITHIN = 1.0  # s: two opposing left turns whose entries are this close crossed together


def left_turn_service(routes, movement_of, reached, inserted, free) -> dict[str, float]:
    """How the left turns were served: the share of left-turn entries with an opposing
    left turn (``planner.policy.opposing_left_turns``) entering within ``PAIR_WITHIN``, and
    the head wait of every left-turner that entered: its entry minus the later of the
    previous entry from its incoming lane and its own free-flow entry (insertion + free
    travel), i.e. the time it stood or crawled at the head of its lane."""
    partners = opposing_left_turns(routes)
    entries: dict[str, list[float]] = {}
    lanes: dict[str, list[tuple[float, str]]] = {}
    for vid, t in reached.items():
        entries.setdefault(movement_of[vid], []).append(t)
        lanes.setdefault(routes[movement_of[vid]].movement.incoming.id, []).append((t, vid))
    previous: dict[str, float] = {}
    for queue in lanes.values():
        queue.sort()
        for (t0, _), (_, vid) in itertools.pairwise(queue):
            previous[vid] = t0
    lefts = [v for v in reached if movement_of[v] in partners]
    paired = 0
    waits = []
    for vid in lefts:
        t = reached[vid]
        others = [x for m in partners[movement_of[vid]] for x in entries.get(m, ())]
        paired += any(abs(x - t) <= PAIR_WITHIN for x in others)
        waits.append(t - max(previous.get(vid, -np.inf), inserted[vid] + free[vid]))
    return {
        "left_entries": len(lefts),
        "left_paired_share": paired / len(lefts) if lefts else 0.0,
        "left_head_wait_mean_s": float(np.mean(waits)) if waits else 0.0,
        "left_head_wait_median_s": float(np.median(waits)) if waits else 0.0,
    }


def insertion_clear(routes, movement_id: str, states, params, brake: float) -> bool:
    """The departure guard of a replay: no vehicle on the entry's lane (or a parallel one)
    within a vehicle, the guard's gap and a braking distance from v_max of the insertion."""
    route = routes[movement_id]
    lanes = {route.movement.incoming.id, *route.parallel}
    need = params.vehicle_length + GUARD_GAP + params.v_max**2 / (2.0 * brake)
    return all(
        routes[o.movement_id].movement.incoming.id not in lanes or o.s - INSERTION_S >= need
        for o in states
    )


def _demand(scenario, seconds: float):
    root = ET.parse(scenario.files.routes).getroot()
    routes = {r.get("id"): r.get("edges").split() for r in root.iter("route")}
    return [
        (float(v.get("depart")), v.get("id"), routes[v.get("route")], int(v.get("departLane")))
        for v in root.iter("vehicle")
        if float(v.get("depart")) < seconds
    ]


def planned_delays(plans) -> tuple[list[float], int]:
    """The planned delay of every plan that has a slot, and the number of plans without one.

    A vehicle held before the entry (the check cap's or the stale hold's safe plan,
    ``ProfileStatus.HOLD``) has no slot: its plan's arrival and earliest arrival are both
    ``inf`` and its ``delay`` is NaN, which made the mean NaN (``held_plans_at_end``
    counts them instead)."""
    delays, held = [], 0
    for plan in plans:
        if math.isfinite(plan.arrival_time) and math.isfinite(plan.earliest_arrival):
            delays.append(plan.delay)
        else:
            held += 1
    return delays, held


def replay(scenario, geometry, policy: str, seconds: float) -> dict[str, float]:
    params = replace(scenario.planner, policy=policy)
    planner = CrossingPlanner(geometry, params)
    dt = scenario.run.dt_sumo
    pending = [
        (t, vid, geometry.movement_for(f"{edges[0]}_{lane}", edges[1:]).id)
        for t, vid, edges, lane in _demand(scenario, seconds)
    ]
    brake = -params.a_min
    entered: dict[str, float] = {}
    inserted: dict[str, float] = {}
    movement_of = {vid: m for _, vid, m in pending}
    crossed: set[str] = set()
    reached: dict[str, float] = {}  # s: first step with the planned front past the entry
    due_at = {vid: t for t, vid, _ in pending}
    free = {
        vid: (planner.routes[m].entry - params.reference_to_front - INSERTION_S) / params.v_max
        for _, vid, m in pending
    }
    costs = []
    history: dict[str, object] = {}
    steps = round(seconds / dt)
    for k in range(steps + 1):
        t = round(k * dt, 6)
        states = []
        for vid, plan in history.items():
            route = planner.routes[plan.movement_id]
            s = float(plan.trajectory.arc_length(t))
            if s > route.exit + scenario.control_zone.release_distance:
                continue
            if s + params.reference_to_front >= route.entry:
                crossed.add(vid)
                reached.setdefault(vid, t)
            raw = float(np.interp(s, route.smooth_s, route.raw_s))
            v = max(0.0, float(plan.trajectory.speed(t)))
            states.append(VehicleState(vid, plan.movement_id, raw, v))
        waiting = []
        for item in pending:
            due, vid, movement_id = item
            if due > t + 1e-9:
                waiting.append(item)
                continue
            if insertion_clear(planner.routes, movement_id, states, params, brake):
                states.append(VehicleState(vid, movement_id, INSERTION_S, params.v_max))
                entered[vid] = t - due
                inserted[vid] = t
            else:
                waiting.append(item)
        pending = waiting
        start = time.process_time()
        update = planner.update(t, states)
        costs.append(time.process_time() - start)
        for plan in update.plans:
            history[plan.vehicle_id] = plan
        for vid in update.released:
            history.pop(vid, None)
    delays, held_plans = planned_delays(history.values())
    late = [reached.get(v, seconds) - due_at[v] - free[v] for v in due_at]
    ms = 1e3 * np.asarray(costs)
    return {
        "update_ms_mean": float(ms.mean()),
        "update_ms_p99": float(np.percentile(ms, 99)),
        "into_junction_veh_per_h": 3600.0 * len(crossed) / seconds,
        "held_mean_s": float(np.mean(list(entered.values()))) if entered else 0.0,
        "not_inserted": len(pending),
        "planned_delay_mean_s": float(np.mean(delays)) if delays else 0.0,
        "held_plans_at_end": held_plans,
        "entry_delay_mean_s": float(np.mean(late)) if late else 0.0,
        **left_turn_service(planner.routes, movement_of, reached, inserted, free),
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=120.0)
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--policies", default="fcfs,platoon")
    parser.add_argument(
        "--demand", type=float, help="total demand [veh/h]: the route file regenerated at it"
    )
    parser.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="a scenario setting"
    )
    parser.add_argument(
        "--drop-head-on",
        action="store_true",
        help="NOT SAFE, an experiment: the barrier check accepts the opposing head-on "
        "samples (bench/head_on.py); needs cbf.crossing_barrier=backup",
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    try:
        overrides: dict[str, object] = dict(parse_sets(args.set))  # typed by load_scenario
    except ScenarioError as exc:
        raise SystemExit(str(exc)) from None
    scenario = load_scenario(args.scenario, overrides)
    if args.demand is not None:
        scenario = with_demand(scenario, args.demand, Path(mkdtemp(prefix="policy_cost_")))
    geometry = scenario_junction(scenario)
    if args.drop_head_on:
        if scenario.planner.barrier.crossing != "backup":
            raise SystemExit("--drop-head-on: expected --set cbf.crossing_barrier=backup")
        sys.path.insert(0, str(Path(__file__).resolve().parent))
        import head_on

        head_on.drop_head_on()
    policies = args.policies.split(",")
    runs: dict[str, list[dict[str, float]]] = {name: [] for name in policies}
    for _ in range(args.repeat):
        for name in policies:
            runs[name].append(replay(scenario, geometry, name, args.seconds))
    base = policies[0]
    result: dict[str, object] = {"scenario": args.scenario, "seconds": args.seconds}
    for name in policies:
        keys = runs[name][0].keys()
        medians = {key: statistics.median(r[key] for r in runs[name]) for key in keys}
        ratios = [
            r["update_ms_mean"] / b["update_ms_mean"]
            for r, b in zip(runs[name], runs[base], strict=True)
        ]
        medians["cost_ratio_to_" + base] = statistics.median(ratios)
        medians["cost_ratios"] = ratios  # type: ignore[assignment]
        result[name] = medians
        print(
            f"{name}: update mean {medians['update_ms_mean']:.2f} ms, p99 "
            f"{medians['update_ms_p99']:.1f} ms (x{medians['cost_ratio_to_' + base]:.2f} of "
            f"{base}, per repeat {', '.join(f'{x:.2f}' for x in ratios)}); into the junction "
            f"{medians['into_junction_veh_per_h']:.0f} veh/h, held mean "
            f"{medians['held_mean_s']:.1f} s, not inserted {medians['not_inserted']:.0f}, "
            f"planned delay mean {medians['planned_delay_mean_s']:.1f} s (held at the end "
            f"{medians['held_plans_at_end']:.0f}), entry delay mean "
            f"{medians['entry_delay_mean_s']:.1f} s; left turns {medians['left_entries']:.0f}, "
            f"paired within {PAIR_WITHIN:.0f} s {medians['left_paired_share']:.2f}, head wait "
            f"mean / median {medians['left_head_wait_mean_s']:.1f} / "
            f"{medians['left_head_wait_median_s']:.1f} s"
        )
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
