"""Traffic figures of one run on a fixed cohort: delay with the wait before insertion,
throughput into the junction, stops and energy (SUMO's tripinfo; offline, no SUMO).

The *cohort* is every vehicle the route file schedules before the end of the run
(``depart < duration``): a co-simulation and a SUMO-alone run of the same route file
and duration have the same cohort, so their figures are over the same vehicles.

Per vehicle of the cohort:

* **total delay** [s] = wait before insertion + SUMO's ``timeLoss``, where the wait
  before insertion is the tripinfo ``depart`` (when the vehicle entered the network)
  minus its scheduled depart (SUMO alone: SUMO's own ``departDelay``; co-simulation:
  the departure guard's hold plus SUMO's ``departDelay``, to within one SUMO step: the
  guard adds a vehicle in the step before it is in the network and SUMO writes that
  time as its ``depart``, so a negative difference counts 0). A vehicle still in the
  network at the end counts its time loss so far (``--tripinfo-output.write-unfinished``);
  a vehicle never inserted counts ``duration - scheduled depart``, its wait so far, and
  no time loss. Both are lower bounds of what the vehicle will have lost.
* **stops**: SUMO's ``waitingCount`` (times its speed fell below 0.1 m/s), over the
  inserted vehicles.
* **CO2 and fuel** [g per vehicle]: SUMO's emissions device (``CO2_abs``, ``fuel_abs``,
  mg in the tripinfo), mean over the vehicles that completed their trip.

**Throughput into the junction** [veh/h]: vehicles of the cohort that entered the
junction (were seen on one of its internal lanes, or completed the trip) per simulated
hour.

**Served share of the reachable cohort**: a vehicle scheduled in a run's last seconds
cannot reach the junction before the end under any controller (on four_way the 231.6 m
approach takes 16.7 s at the speed limit), so throughput over the run's duration stays
below the demand by about that fraction (0.97 of it over 600 s) whatever the junction
does. The *reachable* cohort is the vehicles that, inserted on time and driving at the
speed limit of each edge, would reach a controlled junction before the end (scheduled
depart + :func:`free_flow_to_junction` <= duration); the share is the fraction of them
that entered one. It is computed from the scenario's own network for every column, so
it is over the same vehicles in each.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cosim.errors import ScenarioError
from cosim.report.netgeom import JunctionLanes

MG_PER_G = 1000.0
TOTAL_DELAY_PERCENTILE = 95.0


@dataclass(frozen=True)
class Trip:
    """One tripinfo row (SUMO's units: s, mg)."""

    id: str
    vtype: str
    depart: float  # s, when SUMO inserted the vehicle
    depart_delay: float  # s, SUMO's departDelay
    arrival: float  # s; -1 for a vehicle still in the network at the end
    time_loss: float  # s
    waiting_count: int
    co2_mg: float | None
    fuel_mg: float | None

    @property
    def finished(self) -> bool:
        return self.arrival >= 0.0


def read_tripinfo(path: Path) -> dict[str, Trip]:
    """Every tripinfo row of ``path`` (finished and, if written, unfinished trips)."""
    trips: dict[str, Trip] = {}
    if not Path(path).is_file():
        return trips
    try:
        root = ET.parse(path).getroot()
    except ET.ParseError:  # a run that broke off before SUMO closed the file
        return trips
    for el in root.iter("tripinfo"):
        em = el.find("emissions")

        def emitted(key: str, em: ET.Element | None = em) -> float | None:
            return float(em.get(key, "nan")) if em is not None and em.get(key) else None

        trips[el.get("id", "")] = Trip(
            id=el.get("id", ""),
            vtype=el.get("vType", ""),
            depart=float(el.get("depart", "nan")),
            depart_delay=float(el.get("departDelay", "0")),
            arrival=float(el.get("arrival", "-1")),
            time_loss=float(el.get("timeLoss", "nan")),
            waiting_count=int(float(el.get("waitingCount", "0"))),
            co2_mg=emitted("CO2_abs"),
            fuel_mg=emitted("fuel_abs"),
        )
    return trips


def scheduled_departures(routes: Path) -> dict[str, float]:
    """Vehicle id -> scheduled depart [s] of a route file's explicit ``<vehicle>`` elements."""
    try:
        root = ET.parse(routes).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ScenarioError(f"{routes}: {exc} (expected a SUMO route file)") from None
    out: dict[str, float] = {}
    for el in root.iter("vehicle"):
        try:
            out[el.get("id", "")] = float(el.get("depart", ""))
        except ValueError:
            raise ScenarioError(
                f"{routes}: vehicle {el.get('id')!r} depart={el.get('depart')!r}: expected "
                "a time in seconds (the departures of an expanded route file)"
            ) from None
    return out


def free_flow_to_junction(routes: Path, net: Path, junctions: Iterable[str]) -> dict[str, float]:
    """Vehicle id -> the time [s] its route takes from the start of its first edge to a
    controlled junction at each edge's speed limit (the fastest lane's; the edge ending at
    the first junction of ``junctions`` on the route counts whole), for every explicit
    ``<vehicle>`` of ``routes`` whose route reaches one. A route given by id
    (``route="..."``) or nested (``<route edges="..."/>``) both count."""
    targets = set(junctions)
    try:
        net_root = ET.parse(net).getroot()
        route_root = ET.parse(routes).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ScenarioError(
            f"{exc} (expected a SUMO network {net} and route file {routes})"
        ) from None
    edges: dict[str, tuple[float, str]] = {}  # id -> (free-flow time [s], to-node)
    for el in net_root.iter("edge"):
        if el.get("function") == "internal":
            continue
        lanes = [
            (float(ln.get("length", "nan")), float(ln.get("speed", "nan")))
            for ln in el.iter("lane")
        ]
        usable = [(length, speed) for length, speed in lanes if speed > 0]
        if usable:
            length, speed = max(usable, key=lambda ls: ls[1])
            edges[el.get("id", "")] = (length / speed, el.get("to", ""))
    named = {
        el.get("id", ""): el.get("edges", "") for el in route_root.iter("route") if el.get("id")
    }
    out: dict[str, float] = {}
    for el in route_root.iter("vehicle"):
        nested = el.find("route")
        ids = (
            nested.get("edges", "") if nested is not None else named.get(el.get("route", ""), "")
        ).split()
        total = 0.0
        for edge in ids:
            if edge not in edges:
                break
            time_s, to_node = edges[edge]
            total += time_s
            if to_node in targets:
                out[el.get("id", "")] = total
                break
    return out


def _stats(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"mean": None, "p95": None, "max": None}
    arr = np.asarray(values, dtype=float)
    return {
        "mean": float(arr.mean()),
        "p95": float(np.percentile(arr, TOTAL_DELAY_PERCENTILE)),
        "max": float(arr.max()),
    }


def _mean(values: list[float]) -> float | None:
    return float(np.mean(values)) if values else None


def total_delays(
    trips: dict[str, Trip], scheduled: dict[str, float], duration: float
) -> dict[str, float]:
    """Vehicle id -> total delay [s] of every vehicle of the cohort (module docstring)."""
    out = {}
    for vid, due in scheduled.items():
        if not due < duration:
            continue
        trip = trips.get(vid)
        if trip is None:
            out[vid] = duration - due
        else:
            out[vid] = max(0.0, trip.depart - due) + trip.time_loss
    return out


def cohort_traffic(
    trips: dict[str, Trip],
    scheduled: dict[str, float],
    duration: float,
    entered: Iterable[str] = (),
    reach: dict[str, float] | None = None,
) -> dict:
    """The traffic figures of the cohort of a run of ``duration`` seconds (module docstring).

    Parameters
    ----------
    trips : dict
        :func:`read_tripinfo` of the run (with unfinished trips).
    scheduled : dict
        :func:`scheduled_departures` of the route file the run inserted from.
    duration : float
        Simulated seconds of the run.
    entered : iterable of str
        Vehicles seen on an internal lane of the junction; a completed trip counts too.
    reach : dict, optional
        :func:`free_flow_to_junction` of the route file: adds ``reachable`` (the served
        share of the reachable cohort, module docstring).
    """
    if not duration > 0 or not math.isfinite(duration):
        raise ValueError(f"duration = {duration!r}: expected simulated seconds > 0")
    cohort = sorted(v for v, due in scheduled.items() if due < duration)
    inserted = [v for v in cohort if v in trips]
    through = [v for v in inserted if trips[v].finished]
    seen = set(entered) | set(through)
    into = [v for v in cohort if v in seen]
    delays = total_delays(trips, scheduled, duration)
    waits = [delays[v] - trips[v].time_loss if v in trips else delays[v] for v in cohort]
    reachable = None
    if reach is not None:
        can = [v for v in cohort if v in reach and scheduled[v] + reach[v] <= duration]
        served = sum(1 for v in can if v in seen)
        reachable = {
            "definition": "scheduled depart + free-flow time to a controlled junction <= duration",
            "due": len(can),
            "entered_junction": served,
            "share": served / len(can) if can else None,
        }
    return {
        "cohort": "vehicles scheduled before the end (route file depart < duration)",
        "duration_s": duration,
        "due": len(cohort),
        "inserted": len(inserted),
        "not_inserted": len(cohort) - len(inserted),
        "through": len(through),
        "entered_junction": len(into),
        "throughput_veh_per_h": 3600.0 * len(into) / duration,
        "reachable": reachable,
        "total_delay_s": _stats([delays[v] for v in cohort]),
        "wait_before_insertion_s": _stats(waits),
        "time_loss_s": _stats([trips[v].time_loss for v in inserted]),
        "stops_mean": _mean([float(trips[v].waiting_count) for v in inserted]),
        "stops_total": sum(trips[v].waiting_count for v in inserted),
        "co2_g_per_vehicle": _mean(
            [c / MG_PER_G for v in through if (c := trips[v].co2_mg) is not None]
        ),
        "fuel_g_per_vehicle": _mean(
            [f / MG_PER_G for v in through if (f := trips[v].fuel_mg) is not None]
        ),
    }


def entered_junction(ids: Iterable[str], lanes: Iterable[str], junction: str) -> set[str]:
    """The vehicles of ``ids`` (one per record row) whose ``lanes`` row is an internal lane
    of ``junction`` (SUMO names them ``:<junction>_<i>_<j>``)."""
    prefix = f":{junction}_"
    return {v for v, lane in zip(ids, lanes, strict=True) if lane and lane.startswith(prefix)}


def per_vehicle(trips: dict[str, Trip], scheduled: dict[str, float], duration: float) -> dict:
    """Vehicle id -> total delay [s], whether it completed its trip, its CO2 and fuel [g]
    (None unless completed), for every vehicle of the cohort."""
    delays = total_delays(trips, scheduled, duration)
    out = {}
    for vid, delay in sorted(delays.items()):
        trip = trips.get(vid)
        row: dict[str, object] = {
            "total_delay_s": delay,
            "through": False,
            "co2_g": None,
            "fuel_g": None,
        }
        if trip is not None and trip.finished:
            row["through"] = True
            row["co2_g"] = trip.co2_mg / MG_PER_G if trip.co2_mg is not None else None
            row["fuel_g"] = trip.fuel_mg / MG_PER_G if trip.fuel_mg is not None else None
        out[vid] = row
    return out


def common_energy(columns: dict[str, dict]) -> dict:
    """Mean CO2 and fuel [g per vehicle] of each column over the vehicles that completed
    their trip in every column (the same trips), from each column's ``vehicles``."""
    sets = [
        {v for v, r in c["vehicles"].items() if r["through"] and r["fuel_g"] is not None}
        for c in columns.values()
    ]
    common = sorted(set.intersection(*sets)) if sets else []
    return {
        "vehicles": len(common),
        "co2_g_per_vehicle": {
            k: _mean([c["vehicles"][v]["co2_g"] for v in common]) for k, c in columns.items()
        },
        "fuel_g_per_vehicle": {
            k: _mean([c["vehicles"][v]["fuel_g"] for v in common]) for k, c in columns.items()
        },
    }


def junction_use(
    ids: Sequence[str], t: Sequence[float], lanes: Sequence[str], junction: str
) -> dict:
    """How a run used the junction, from a per-step record (one row per vehicle and step):
    the gap between consecutive first entries of vehicles into its internal lanes [s]
    (median over the run and over its second half, where the queues are longest) and the
    vehicles inside at once (mean over the steps with anyone inside, and the maximum)."""
    prefix = f":{junction}_"
    first: dict[str, float] = {}
    per_step: dict[float, int] = {}
    for vid, time_s, lane in zip(ids, t, lanes, strict=True):
        if lane and lane.startswith(prefix):
            if vid not in first:
                first[vid] = float(time_s)
            per_step[float(time_s)] = per_step.get(float(time_s), 0) + 1
    entries = np.sort(np.fromiter(first.values(), dtype=float))
    gaps = np.diff(entries)
    late = gaps[entries[1:] > entries[-1] / 2] if entries.size > 1 else gaps
    inside = np.fromiter(per_step.values(), dtype=float)
    return {
        "entries": int(entries.size),
        "entry_gap_median_s": float(np.median(gaps)) if gaps.size else None,
        "entry_gap_median_second_half_s": float(np.median(late)) if late.size else None,
        "inside_mean_while_occupied": float(inside.mean()) if inside.size else None,
        "inside_max": int(inside.max()) if inside.size else 0,
    }


def per_junction_traffic(
    ids: Sequence[str],
    lanes: Sequence[str],
    speeds: Sequence[float],
    junctions: Sequence[str],
    net: JunctionLanes,
    dt: float,
    duration: float,
) -> dict[str, dict]:
    """Throughput and delay of each of ``junctions`` from a per-step record (one row per
    vehicle and step: ``ids``, ``lanes``, ``speeds`` [m/s]); the same definition for a
    co-simulation and a SUMO-alone record, so the two compare junction by junction.

    A vehicle *entered* a junction once a row of it is on one of the junction's internal
    lanes; throughput is those vehicles per simulated hour. Its *delay* at the junction
    [s] is SUMO's time loss counted on the junction's rows only, its approach lanes and
    its internal lanes: ``dt * max(0, 1 - v / v_lane)`` summed over them, ``v_lane`` the
    lane's speed limit (a turn's lower internal-lane limit is no delay). Mean and p95 are
    over the vehicles that entered the junction.
    """
    wanted = set(junctions)
    loss: dict[str, dict[str, float]] = {j: {} for j in junctions}
    entered: dict[str, set[str]] = {j: set() for j in junctions}
    for vid, lane, v in zip(ids, lanes, speeds, strict=True):
        if not lane:
            continue
        jid = net.junction_of(lane)
        if jid is None or jid not in wanted:
            continue
        limit = net.speed.get(lane, math.nan)
        if limit > 0:
            per = loss[jid]
            per[vid] = per.get(vid, 0.0) + dt * max(0.0, 1.0 - float(v) / limit)
        if lane.startswith(":"):
            entered[jid].add(vid)
    out = {}
    for jid in junctions:
        delays = [loss[jid].get(v, 0.0) for v in sorted(entered[jid])]
        stats = _stats(delays)
        out[jid] = {
            "centre": list(net.centres.get(jid, (math.nan, math.nan))),
            "entered": len(entered[jid]),
            "throughput_veh_per_h": len(entered[jid]) * 3600.0 / duration if duration else None,
            "delay_s": {"mean": stats["mean"], "p95": stats["p95"]},
        }
    return out
