"""Per approach lane of a four-way co-simulation run: delay, service and the departure guard.

    python bench/lane_service.py RUN [RUN ...] [--json]

``RUN``: a ``cosim run`` folder, or a ``cosim baseline`` folder (its ``cosim`` column is
read); the route file is the run's own (``config.json`` ``files.routes``). From the
record (``record/vehicles``: the first step a vehicle is on an internal lane is its
junction entry), ``tripinfo.xml`` and the route file, per incoming lane (``S0`` = the
first edge ``S2C``, lane 0) and movement kind (``T`` through, ``L`` left, ``R`` right,
from the four-way routes' approach and exit):

* ``lanes``: vehicles due before the end, their mean total delay (time loss plus the
  wait before insertion; a vehicle never inserted counts its wait so far, one not
  through its time loss so far is left out: a lower bound), junction entries per hour
  over the second half of the run;
* ``gaps``: the time between consecutive junction entries from one lane (second half),
  by lane index and the leader's and the follower's kind (``1:T->L``: on a lane 1, a
  left-turner behind a through vehicle): count, mean, median;
* ``late``: per lane index, of the consecutive entries of the second half, the followers
  inserted too late to enter within ``LATE_S`` of their leader even at free flow (their
  insertion + the approach's length / its speed limit after the leader's entry + 2 s): a
  follower that was there in time waited for the schedule, not for the departure guard;
* ``left``: the left turns (whole run): the share of left-turn entries with a left-turner
  from the opposite approach entering within ``PAIR_WITHIN`` (the two cross together), and
  a left-turner's head wait, its entry minus the later of the previous entry from its lane
  and its insertion + the approach's length / its speed limit (the time it stood or
  crawled at the head of its lane): mean and median;
* ``guard``: while the departure guard holds a vehicle for a lane, the held
  vehicle-seconds, the vehicles on that lane (mean) and its last vehicle's distance
  from the lane's start (mean; the lane empty counts its length).

No simulation: it reads what the run wrote.
"""

from __future__ import annotations

import argparse
import collections
import itertools
import json
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pyarrow.dataset as ds

OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
LEFT_OF = {"S": "W", "N": "E", "E": "S", "W": "N"}  # right-hand traffic: S->W turns left
HOLD_STEP = 0.1  # s: a vehicle inserted later than this after its depart was held
LATE_S = 2.0  # s: a follower that could not enter this soon after its leader was late
APPROACH_M = 230.4  # m: the four-way approach edges' length
V_LIMIT_MPS = 13.89  # m/s: their speed limit
PAIR_WITHIN = 1.0  # s: opposing left turns entering this close crossed together


def left_turn_service(entry: dict[str, float], inserted: dict[str, float]) -> dict:
    """``left`` of the module docstring, from the junction entries and insertions."""
    lefts = [v for v in entry if kind(v) == "L"]
    by_origin: dict[str, list[float]] = collections.defaultdict(list)
    for vid in lefts:
        by_origin[vid.split("_")[0]].append(entry[vid])
    queues: dict[str, list[tuple[float, str]]] = collections.defaultdict(list)
    for vid, tt in entry.items():
        queues[lane_of(vid)].append((tt, vid))
    previous: dict[str, float] = {}
    for queue in queues.values():
        queue.sort()
        for (t0, _), (_, vid) in itertools.pairwise(queue):
            previous[vid] = t0
    free = APPROACH_M / V_LIMIT_MPS
    paired = 0
    waits = []
    for vid in lefts:
        opposite = by_origin.get(OPPOSITE[vid.split("_")[0]], [])
        paired += any(abs(x - entry[vid]) <= PAIR_WITHIN for x in opposite)
        waits.append(entry[vid] - max(previous.get(vid, -np.inf), inserted[vid] + free))
    return {
        "entries": len(lefts),
        "paired_share": paired / len(lefts) if lefts else 0.0,
        "head_wait_mean_s": float(np.mean(waits)) if waits else None,
        "head_wait_median_s": float(np.median(waits)) if waits else None,
    }


def kind(vehicle: str) -> str:
    """``T``, ``L`` or ``R`` from a four-way vehicle id ``<from>_<to>_<lane>.<n>``."""
    origin, dest = vehicle.split("_")[:2]
    if dest == OPPOSITE[origin]:
        return "T"
    return "L" if dest == LEFT_OF[origin] else "R"


def lane_of(vehicle: str) -> str:
    parts = vehicle.split("_")
    return parts[0] + parts[2].split(".")[0]


def _folder(run: Path) -> Path:
    return run / "cosim" if (run / "cosim" / "record").is_dir() else run


def lane_service(run: Path) -> dict:
    folder = _folder(Path(run))
    config = json.loads((folder / "config.json").read_text())
    routes = Path(config["files"]["routes"])
    duration = float(config["run"]["duration"])
    table = ds.dataset(folder / "record" / "vehicles").to_table(columns=["t", "id", "lane", "s"])
    t = table["t"].to_numpy()
    ids = table["id"].to_pylist()
    lanes = table["lane"].to_pylist()
    s = table["s"].to_numpy()
    entry: dict[str, float] = {}
    inserted: dict[str, float] = {}
    for tt, vid, lane in zip(t, ids, lanes, strict=True):
        inserted.setdefault(vid, float(tt))
        if lane.startswith(":") and vid not in entry:
            entry[vid] = float(tt)
    depart = {
        v.get("id"): float(v.get("depart"))
        for v in ET.parse(routes).getroot().iter("vehicle")
        if float(v.get("depart")) < duration
    }
    trips = {x.get("id"): x for x in ET.parse(folder / "tripinfo.xml").getroot()}
    end = float(t.max())
    delays: dict[str, list[float]] = collections.defaultdict(list)
    for vid, d in depart.items():
        key = lane_of(vid)
        trip = trips.get(vid)
        if trip is None:
            delays[key].append(end - d)  # never inserted: its wait so far
        elif float(trip.get("arrival", "-1")) >= 0:
            delays[key].append(float(trip.get("depart")) - d + float(trip.get("timeLoss")))
    by_lane: dict[str, list[tuple[float, str]]] = collections.defaultdict(list)
    for vid, tt in entry.items():
        by_lane[lane_of(vid)].append((tt, kind(vid)))
    rows, gaps = {}, collections.defaultdict(list)
    late: dict[str, list[int]] = collections.defaultdict(lambda: [0, 0])
    free = APPROACH_M / V_LIMIT_MPS
    for key in sorted(set(delays) | set(by_lane)):
        second = sorted(e for e in by_lane.get(key, []) if e[0] > end / 2)
        for (t0, k0), (t1, k1) in itertools.pairwise(second):
            gaps[f"{key[1:]}:{k0}->{k1}"].append(t1 - t0)
        ids_second = sorted((tt, vid) for vid, tt in entry.items() if lane_of(vid) == key)
        ids_second = [x for x in ids_second if x[0] > end / 2]
        for (t0, _), (_, follower) in itertools.pairwise(ids_second):
            late[key[1:]][1] += 1
            late[key[1:]][0] += inserted[follower] + free > t0 + LATE_S
        rows[key] = {
            "due": len(delays.get(key, [])),
            "mean_total_delay_s": float(np.mean(delays[key])) if delays.get(key) else None,
            "entries_per_h_second_half": len(second) / (end / 2) * 3600.0,
        }
    steps = np.unique(t)
    guard = {}
    for key in rows:
        edge_lane = f"{key[0]}2C_{key[1:]}"
        on = np.array([lane == edge_lane for lane in lanes])
        idx = np.searchsorted(steps, t[on])
        count = np.bincount(idx, minlength=len(steps))
        tail = np.full(len(steps), np.inf)
        np.minimum.at(tail, idx, s[on])
        held = np.zeros(len(steps))
        for vid, d in depart.items():
            if lane_of(vid) != key:
                continue
            until = inserted.get(vid, end + HOLD_STEP)
            if until - d > HOLD_STEP + 1e-9:
                held[(steps >= d) & (steps < until - 0.5 * HOLD_STEP)] += 1
        holding = held > 0
        length = float(np.nanmax(np.where(np.isfinite(tail), tail, np.nan))) if on.any() else 0.0
        guard[key] = {
            "held_vehicle_s": float(held.sum() * HOLD_STEP),
            "vehicles_on_lane_while_holding": float(count[holding].mean())
            if holding.any()
            else None,
            "tail_from_start_while_holding_m": (
                float(np.where(np.isfinite(tail[holding]), tail[holding], length).mean())
                if holding.any()
                else None
            ),
        }
    return {
        "run": str(folder),
        "lanes": rows,
        "gaps": {
            k: {"n": len(v), "mean_s": float(np.mean(v)), "median_s": float(np.median(v))}
            for k, v in sorted(gaps.items())
        },
        "late": {k: {"late": v[0], "followers": v[1]} for k, v in sorted(late.items())},
        "left": left_turn_service(entry, inserted),
        "guard": guard,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--json", action="store_true", help="last line: one JSON object")
    args = parser.parse_args(argv)
    results = [lane_service(r) for r in args.runs]
    for r in results:
        print(r["run"], file=sys.stderr)
        for key, row in r["lanes"].items():
            g = r["guard"][key]
            delay = row["mean_total_delay_s"]
            print(
                f"  {key}: {row['due']:4d} due, mean total delay "
                f"{'-' if delay is None else f'{delay:6.1f}'} s, "
                f"{row['entries_per_h_second_half']:5.0f} entries/h (second half); guard held "
                f"{g['held_vehicle_s']:6.0f} veh s, lane then holds "
                f"{g['vehicles_on_lane_while_holding'] or 0:.1f} vehicles, its last "
                f"{g['tail_from_start_while_holding_m'] or 0:.0f} m from the start",
                file=sys.stderr,
            )
        for k, v in r["late"].items():
            print(
                f"  lane {k}: {v['late']} of {v['followers']} followers inserted too late to "
                f"enter within {LATE_S:g} s of their leader",
                file=sys.stderr,
            )
        left = r["left"]
        print(
            f"  left turns: {left['entries']} entries, {left['paired_share']:.2f} with the "
            f"opposing left turn within {PAIR_WITHIN:g} s; head wait mean / median "
            f"{left['head_wait_mean_s'] or 0:.1f} / {left['head_wait_median_s'] or 0:.1f} s",
            file=sys.stderr,
        )
        for k, v in r["gaps"].items():
            print(
                f"  same-lane entries {k}: {v['n']:3d}, mean {v['mean_s']:.2f} s, median "
                f"{v['median_s']:.2f} s",
                file=sys.stderr,
            )
    if args.json:
        print(json.dumps(results if len(results) > 1 else results[0]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
