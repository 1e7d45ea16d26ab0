"""Two runs of one route file compared while one of them is still running: censored journeys.

    python bench/censored_journeys.py RUN_A RUN_B --due-before T_C --now T_NOW [--json]

``RUN_*``: ``cosim run`` folders (or a ``cosim baseline`` controller folder) of the same
route file (``config.json`` ``files.routes``). For every vehicle due before ``T_C`` [s]:
its journey censored at ``T_NOW`` [s], ``min(arrival, T_NOW) - due`` (``tripinfo.xml``'s
arrival; a vehicle not arrived or not inserted by ``T_NOW`` counts ``T_NOW - due``), the
mean over the cohort, and per movement kind (through / left / right, from the four-way ids
``<from>_<to>_<lane>.<n>``). The same formula on both runs at the same ``T_NOW``, so a run
still going can be compared with a finished one over what both have simulated; the
free-flow travel time is the same vehicle's in both, so the difference of the means is a
difference of mean total delay over the cohort, censored (a lower bound of it where
vehicles are not through). No simulation: it reads what the runs wrote so far.
"""

from __future__ import annotations

import argparse
import json
import re
import xml.etree.ElementTree as ET
from pathlib import Path

OPPOSITE = {"N": "S", "S": "N", "E": "W", "W": "E"}
LEFT_OF = {"S": "W", "N": "E", "E": "S", "W": "N"}


def kind(vehicle: str) -> str:
    origin, dest = vehicle.split("_")[:2]
    if dest == OPPOSITE.get(origin):
        return "T"
    return "L" if dest == LEFT_OF.get(origin) else "R"


def arrivals(run: Path) -> dict[str, float]:
    """Arrival [s] of every vehicle in ``tripinfo.xml`` (a file still being written is
    read up to its last complete element)."""
    text = (run / "tripinfo.xml").read_text()
    out = {}
    for match in re.finditer(r'<tripinfo id="([^"]+)"[^>]*? arrival="([^"]+)"', text):
        out[match.group(1)] = float(match.group(2))
    return out


def journeys(run: Path, due_before: float, now: float) -> dict[str, float]:
    config = json.loads((run / "config.json").read_text())
    root = ET.parse(config["files"]["routes"]).getroot()
    due = {v.get("id"): float(v.get("depart")) for v in root.iter("vehicle")}
    arrived = arrivals(run)
    return {vid: min(arrived.get(vid, now), now) - t for vid, t in due.items() if t < due_before}


def summary(values: dict[str, float]) -> dict[str, object]:
    by: dict[str, list[float]] = {}
    for vid, x in values.items():
        by.setdefault(kind(vid), []).append(x)
    return {
        "vehicles": len(values),
        "mean_s": sum(values.values()) / len(values) if values else None,
        "by_kind": {
            k: {"vehicles": len(v), "mean_s": sum(v) / len(v)} for k, v in sorted(by.items())
        },
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs=2, type=Path)
    parser.add_argument("--due-before", type=float, required=True)
    parser.add_argument("--now", type=float, required=True)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if args.now <= args.due_before:
        raise SystemExit("--now must be later than --due-before (s)")
    result = {}
    for run in args.runs:
        s = summary(journeys(run, args.due_before, args.now))
        result[str(run)] = s
        kinds = ", ".join(
            f"{k} {v['mean_s']:.1f} s ({v['vehicles']})" for k, v in s["by_kind"].items()
        )
        print(
            f"{run}: {s['vehicles']} vehicles due before {args.due_before:g} s, mean journey "
            f"censored at {args.now:g} s {s['mean_s']:.1f} s; {kinds}"
        )
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
