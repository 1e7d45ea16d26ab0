"""The stepping loop's per-vehicle Python that issue 20's loop work changed, old against new.

    python bench/loop_parts.py [--scenario four_way] [--vehicles 10] [--repeat 7]

In one process, alternating: each part's previous code (kept where it still is: the
fleet node's message structs, ``Movement.arc_length``, ``np.interp``, a frozen
dataclass; the planner's checks by taking their slow path) and its code now, on the
same inputs built from the scenario's first controlled junction, the results checked
equal first. Printed per part: the median over ``--repeat`` rounds of the
microseconds per SUMO step for ``--vehicles`` vehicles (a part made once per vehicle
and step is timed for all of them), and the ratio new / old. The main thread's CPU
time of a loop of calls (``time.thread_time``: other jobs on a loaded machine inflate
it far less than wall time); compare the columns only.
"""

from __future__ import annotations

import argparse
import math
import statistics
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.bus import messages as msg  # noqa: E402
from cosim.control.fleet import StepColumns  # noqa: E402
from cosim.runtime.fleet_node import done_message, done_payload  # noqa: E402
from cosim.runtime.junctions import scenario_junction  # noqa: E402
from cosim.runtime.zone import END_MARGIN_M, ZoneLocator, ZoneVehicle  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from planner import CrossingPlanner, VehicleState  # noqa: E402
from planner.routes import MovementRoute  # noqa: E402

N_STATUS = 5


@dataclass(frozen=True)
class OldZoneVehicle:
    """``ZoneVehicle`` as it was (a frozen dataclass)."""

    id: str
    automated: bool
    controlled: bool
    released: bool
    fleet: str
    movement: object
    s: float
    in_zone: bool


def old_to_smooth(route: MovementRoute, s: float) -> float:
    """``MovementRoute.to_smooth`` as it was (``np.interp`` on one value)."""
    if s <= route.raw_s[0]:
        return float(route.smooth_s[0] + (s - route.raw_s[0]))
    if s >= route.raw_s[-1]:
        return float(route.smooth_s[-1] + (s - route.raw_s[-1]))
    return float(np.interp(s, route.raw_s, route.smooth_s))


def old_zone(zone: ZoneLocator, movement, lane: str, lane_pos: float) -> tuple[float, bool]:
    """``ZoneLocator.arc_length`` and ``contains`` as they were."""
    s = movement.arc_length(lane, lane_pos) - zone.front_offset
    release = min(
        movement.junction_exit + zone.release_distance,
        movement.length - zone.front_offset - END_MARGIN_M,
    )
    inside = (s + zone.front_offset >= movement.junction_entry - zone.radius) and s <= release
    return s, inside


def columns(n: int, rng: np.random.Generator) -> StepColumns:
    """A fleet step's outputs for ``n`` vehicles (finite states, some filter counts)."""
    return StepColumns(
        tuple(f"v{i:02d}" for i in range(n)),
        rng.normal(size=(n, 6)),
        rng.normal(size=(n, 2)),
        rng.normal(size=(n, 2)),
        [int(r) for r in rng.integers(0, 3, n)],
        rng.normal(size=(n, 2)),
        rng.normal(size=(n, 3)),
        rng.integers(0, 10, size=(N_STATUS, n)).astype(np.int64),
        np.vstack([rng.random(n), np.zeros(n), np.full(n, math.inf), rng.random(n) * 9]),
        2.5,
        1.1,
    )


def per_call(fn: Callable[[], object], calls: int) -> float:
    t0 = time.thread_time()
    for _ in range(calls):
        fn()
    return (time.thread_time() - t0) / calls * 1e6


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--vehicles", type=int, default=10)
    p.add_argument("--repeat", type=int, default=7)
    p.add_argument("--calls", type=int, default=2000)
    args = p.parse_args()
    n, rng = args.vehicles, np.random.default_rng(20)
    scenario = load_scenario(args.scenario)
    sp = scenario.planner
    junction = scenario.control_zone.ids[0]
    geometry = scenario_junction(scenario, junction)
    cz = scenario.control_zone
    zone = ZoneLocator(geometry, cz.radius, cz.release_distance, sp.reference_to_front)
    planner = CrossingPlanner(geometry, sp)
    movements = list(geometry.movements)
    # n vehicles spread over the movements' lanes, and over their routes' tables
    where = []
    for i in range(n):
        m = movements[i % len(movements)]
        lane = m.lanes[i % len(m.lanes)]
        where.append((m, lane.id, float(rng.uniform(0.0, lane.length))))
    routes = [planner.routes[m.id] for m, _, _ in where]
    smooth_at = [float(rng.uniform(r.raw_s[0], r.raw_s[-1])) for r in routes]
    cols = columns(n, rng)

    assert done_payload("r", 7, 0.8, "f", cols) == msg.encode(done_message("r", 7, 0.8, "f", cols))
    for m, lane, pos in where:
        s = zone.arc_length(m, lane, pos, np.zeros(2))
        assert (s, zone.contains(m, s)) == old_zone(zone, m, lane, pos)
    for r, s in zip(routes, smooth_at, strict=True):
        assert r.to_smooth(s) == old_to_smooth(r, s)

    def zone_old() -> None:
        for m, lane, pos in where:
            old_zone(zone, m, lane, pos)

    def zone_new() -> None:
        for m, lane, pos in where:
            zone.contains(m, zone.arc_length(m, lane, pos, np.zeros(0)))

    def smooth_old() -> None:
        for r, s in zip(routes, smooth_at, strict=True):
            old_to_smooth(r, s)

    def smooth_new() -> None:
        for r, s in zip(routes, smooth_at, strict=True):
            r.to_smooth(s)

    states = [(f"v{i}", movements[i % len(movements)].id, 12.5 + i, 7.25) for i in range(n)]

    def states_old() -> None:  # the checks' slow path: what every state took before
        for vid, mid, s, v in states:
            VehicleState(vid, mid, np.float64(s), np.float64(v))

    def states_new() -> None:
        for vid, mid, s, v in states:
            VehicleState(vid, mid, s, v)

    def zv_old() -> None:
        for _ in range(n):
            OldZoneVehicle("v", True, True, False, "f", None, 1.0, True)

    def zv_new() -> None:
        for _ in range(n):
            ZoneVehicle("v", True, True, False, "f", None, 1.0, True)

    parts: list[tuple[str, Callable[[], object], Callable[[], object]]] = [
        (
            "fleet's answer: `done_message` + encode -> `done_payload`",
            lambda: msg.encode(done_message("r", 7, 0.8, "f", cols)),
            lambda: done_payload("r", 7, 0.8, "f", cols),
        ),
        ("zone: arc length and zone test per vehicle", zone_old, zone_new),
        ("zone: `ZoneVehicle` per vehicle", zv_old, zv_new),
        ("planner: `to_smooth` per vehicle", smooth_old, smooth_new),
        ("planner: `VehicleState` per vehicle", states_old, states_new),
    ]
    times: dict[str, tuple[list[float], list[float]]] = {name: ([], []) for name, _, _ in parts}
    for _ in range(args.repeat):
        for name, old, new in parts:
            times[name][0].append(per_call(old, args.calls))
            times[name][1].append(per_call(new, args.calls))
    print(
        f"{args.scenario}, {n} vehicles, medians of {args.repeat} rounds of {args.calls} calls "
        "(old and new alternating in one process); CPU us per SUMO step"
    )
    print("| part | old [us] | new [us] | new / old |\n|---|---|---|---|")
    total_old = total_new = 0.0
    for name, _, _ in parts:
        a, b = (statistics.median(x) for x in times[name])
        total_old, total_new = total_old + a, total_new + b
        print(f"| {name} | {a:.1f} | {b:.1f} | {b / a:.2f} |")
    print(f"| all of them | {total_old:.1f} | {total_new:.1f} | {total_new / total_old:.2f} |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
