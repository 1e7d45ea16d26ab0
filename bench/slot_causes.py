"""Which rule sets each vehicle's crossing slot: the planner alone, every first slot tagged.

    python bench/slot_causes.py [--scenario four_way_dense] [--seconds 300]
                                [--policy fcfs] [--demand VEH_PER_H] [--demand-seed N]
                                [--set KEY=VALUE] [--drop-head-on] [--json]

Replays the scenario's demand into the planner with perfect tracking (the replay of
``bench/policy_cost.py``: every vehicle where its plan says, the departure guard at the
edge start) and tags the first slot of every vehicle with what made it later than its
earliest reachable arrival:

* ``area``: it sits on the end of a conflict area's forbidden interval (the reservation of
  another vehicle plus ``clearance_time``); the area is named;
* ``headway``: the same-lane headway behind its leader's slot (``parallel``: a leader on a
  parallel lane inside the corridor);
* ``exit``: the exit gap on a shared outgoing lane;
* ``retry(barrier, last: K)`` / ``retry(spacing)``: none of these; earlier allowed
  candidates were rejected by the barrier check (the safety filter's set against
  crossers) or the spacing check (behind a leader's approach), the one that rejected more
  named; K is what rejected the barrier check's last rejected candidate: ``head_on`` when
  every rejected sample was an opposing head-on sample (``bench/head_on.py``: antiparallel
  within the opposing cone gate, closest approach below d), else ``other``;
* ``free``: no delay.

Printed: per tag the vehicles and their summed planned delay [s], the same for the
left-turners alone, the rejections of each check (the barrier's split into ``head_on`` and
``other``), and the planned entries (front at the junction entry): median gap over the second
half and mean delay. No SUMO, no tracker, no filter: the schedule's own rules only.
``--drop-head-on`` (NOT SAFE, an experiment, with ``cbf.crossing_barrier=backup``): the
barrier check accepts the head-on samples (``bench/head_on.py``).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import sys
from pathlib import Path
from tempfile import mkdtemp

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
import head_on
import policy_cost

from cosim.cli.run import parse_sets
from cosim.errors import ScenarioError
from cosim.runtime.junctions import scenario_junction
from cosim.scenario.demand import with_demand
from cosim.scenario.loader import load_scenario
from planner import scheduler
from planner.reservations import catch_up_time, crossing_offsets, gap_time, same_path_leader
from sumo_scenarios.demand import CONFIGS

TOL = 1e-6  # s: a slot "sits on" an interval end or bound this close


def tagged_intervals(route, params, v_cross, s, others):
    """:func:`planner.reservations.forbidden_arrivals` with the source of each bound."""
    offsets, exit_offset = crossing_offsets(route, params, v_cross)
    c = params.clearance_time
    incoming, outgoing = route.movement.incoming.id, route.movement.outgoing.id
    lower, lower_tag, items = -math.inf, None, []
    for o in others:
        if o.human and o.incoming == incoming and o.s < s:
            continue
        areas = params.follower_areas or not same_path_leader(route, o, s)
        for cid, (e, x) in offsets.items() if areas else ():
            w = o.occupancies.get(cid)
            if w is not None:
                items.append((w[0] - c - x, w[1] + c - e, f"area:{cid}"))
        if o.incoming == incoming and o.s > s:
            value = o.arrival[1] + gap_time(params, o.v_cross, v_cross)
            if value > lower:
                lower, lower_tag = value, "headway"
        elif o.s > s and o.incoming in route.parallel:
            value = o.arrival[1] + route.parallel[o.incoming] / max(o.v_cross, 0.5)
            if value > lower:
                lower, lower_tag = value, "parallel"
        if o.outgoing == outgoing or o.outgoing in route.parallel_exits:
            after = gap_time(params, o.v_cross, v_cross)
            after += catch_up_time(params, route.v_exit, o.v_cross, v_cross)
            before = gap_time(params, v_cross, o.v_cross)
            before += catch_up_time(params, route.v_exit, v_cross, o.v_cross)
            items.append(
                (
                    o.exit_time[0] - before - exit_offset,
                    o.exit_time[1] + after - exit_offset,
                    "exit",
                )
            )
    return lower, lower_tag, items


def instrument():
    """Wrap the scheduler's search and checks; returns the list the slots are logged into."""
    log: list[dict] = []
    cls = scheduler.CrossingPlanner
    search, spacing, barrier = cls._search, cls._spacing_ok, cls._barrier_ok

    def counting(check, name):
        def wrapped(self, *a, **k):
            head_on.LAST["kind"] = None
            ok = check(self, *a, **k)
            if not ok and getattr(self, "_slot_fails", None) is not None:
                self._slot_fails[name] += 1
                if name == "barrier":
                    kind = head_on.LAST["kind"] or "other"
                    self._slot_fails["barrier:" + kind] += 1
                    self._slot_last_barrier = kind
            return ok

        return wrapped

    def logged(self, t, state, s, route, v_cross, earliest, reservations, stop, *rest, **kw):
        self._slot_fails = collections.Counter()
        self._slot_last_barrier = None
        first, found = search(
            self, t, state, s, route, v_cross, earliest, reservations, stop, *rest, **kw
        )
        fails, self._slot_fails = self._slot_fails, None
        t_a = (found or first)[0]
        lower, lower_tag, items = tagged_intervals(route, self.params, v_cross, s, reservations)
        tag = "free"
        if t_a > earliest + TOL:
            ends = [name for _, high, name in items if abs(high - t_a) < TOL]
            if ends:
                tag = ends[0]
            elif lower_tag is not None and abs(lower - t_a) < TOL:
                tag = lower_tag
            elif fails:
                tag = "retry(" + max(("barrier", "spacing"), key=lambda k: fails[k]) + ")"
                if tag == "retry(barrier)":
                    # what rejected the last candidate before the slot: only head-on
                    # samples of an opposing pair (bench/head_on.py), or others
                    tag = f"retry(barrier, last: {self._slot_last_barrier or 'other'})"
            else:
                tag = "other"
        log.append(
            dict(
                vid=state.vehicle_id,
                movement=route.movement.id,
                t=t,
                t_a=t_a,
                earliest=earliest,
                tag=tag,
                fails=fails,
            )
        )
        return first, found

    cls._search = logged
    cls._spacing_ok = counting(spacing, "spacing")
    cls._barrier_ok = counting(barrier, "barrier")
    return log


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way_dense")
    parser.add_argument("--seconds", type=float, default=300.0)
    parser.add_argument("--policy", default="fcfs")
    parser.add_argument(
        "--demand", type=float, help="total demand [veh/h]: the route file regenerated at it"
    )
    parser.add_argument("--demand-seed", type=int, help="another draw of the scenario's demand")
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
    if args.demand_seed is not None or args.demand is not None:
        # the scenario's own flow unless --demand; its own draw unless --demand-seed
        flow = CONFIGS[scenario.name].veh_per_hour if args.demand is None else args.demand
        folder = Path(mkdtemp(prefix="slot_causes_"))
        scenario = with_demand(scenario, flow, folder, args.demand_seed)
    geometry = scenario_junction(scenario)
    if args.drop_head_on:
        if scenario.planner.barrier.crossing != "backup":
            raise SystemExit("--drop-head-on: expected --set cbf.crossing_barrier=backup")
        head_on.drop_head_on()
    else:
        head_on.classify()
    log = instrument()
    replay = policy_cost.replay(scenario, geometry, args.policy, args.seconds)
    due = {vid: t for t, vid, *_ in policy_cost._demand(scenario, args.seconds)}
    first: dict[str, dict] = {}
    for row in log:
        first.setdefault(row["vid"], row)
    count: collections.Counter = collections.Counter()
    delay: dict[str, float] = collections.defaultdict(float)
    fails: collections.Counter = collections.Counter()
    for row in first.values():
        count[row["tag"]] += 1
        delay[row["tag"]] += row["t_a"] - row["earliest"]
    for row in log:
        fails.update(row["fails"])
    # the left-turners' first slots (bench/braking_budget.py's kind: heading turned > 0.5 rad)
    lefts: collections.Counter = collections.Counter()
    left_delay: dict[str, float] = collections.defaultdict(float)
    routes = scheduler.CrossingPlanner(geometry, scenario.planner).routes
    for row in first.values():
        route = routes[row["movement"]]
        psi = route.path.heading(np.array([route.entry, route.exit]))
        if math.remainder(float(psi[1] - psi[0]), 2 * math.pi) > 0.5:
            lefts[row["tag"]] += 1
            left_delay[row["tag"]] += row["t_a"] - row["earliest"]
    ends = sorted(r["t_a"] for r in first.values() if r["t_a"] < args.seconds)
    gaps = np.diff(ends[len(ends) // 2 :])
    total = [r["t_a"] - r["earliest"] + (r["t"] - due[v]) for v, r in first.items()]
    result = {
        "scenario": scenario.name,
        "demand_veh_per_h": args.demand,
        "demand_seed": args.demand_seed,
        "seconds": args.seconds,
        "policy": args.policy,
        "vehicles": len(first),
        "by_rule": {k: {"vehicles": n, "planned_delay_s": delay[k]} for k, n in count.items()},
        "left_turns_by_rule": {
            k: {"vehicles": n, "planned_delay_s": left_delay[k]} for k, n in lefts.items()
        },
        "rejections": dict(fails),
        "entry_gap_median_s": float(np.median(gaps)) if gaps.size else None,
        "mean_delay_s": float(np.mean(total)) if total else None,
        "replay": replay,
    }
    print(f"{len(first)} vehicles; first slots by the rule that set them:")
    for k, n in count.most_common():
        print(f"  {k:32s} {n:4d} vehicles, {delay[k]:8.1f} s planned delay")
    print("left-turners' first slots:")
    for k, n in lefts.most_common():
        print(f"  {k:32s} {n:4d} vehicles, {left_delay[k]:8.1f} s planned delay")
    print(f"rejections: {dict(fails)}")
    print(
        f"planned entries: median gap (second half) {result['entry_gap_median_s']:.2f} s; "
        f"mean delay (hold + planned) {result['mean_delay_s']:.2f} s"
    )
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
