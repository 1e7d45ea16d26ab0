"""What the co-simulation's delay is made of: the floor of each movement and the rest.

    python bench/delay_parts.py --baseline D [--scenario four_way] [--set KEY=VALUE ...]
                                [--lone LONE_DIR] [--out DIR] [--json]

``D`` is the folder of a ``cosim baseline`` of the scenario (its ``cosim`` column, and
its ``actuated`` column if it ran). The **floor** of a movement is the total delay of a
vehicle of that movement alone in the network: one vehicle per movement and incoming
lane (the route file's own movements: left from lane 1, right from lane 0, through from
both), ``LONE_GAP`` seconds apart so that none meets another, run as ``cosim baseline
LONE --controllers cosim,priority`` (the co-simulation and SUMO alone, SUMO's own
``timeLoss`` against each lane's speed limit, internal lanes included). ``--set`` goes to
that run, so the floor is the one of the planner settings ``D`` ran with. Every vehicle
of ``D``'s co-simulation is split into its movement's floor and the **interaction** part
(the rest: the slot it got behind others), and the means are printed per kind of
movement (left, through, right) beside the actuated signal's and SUMO's lone floor.
``--lone LONE_DIR`` reads an earlier lone run instead of running one.

With ``--json`` the last line is one JSON object: ``kinds`` (per kind: ``vehicles``,
``cosim_mean_s``, ``floor_s``, ``interaction_s``, ``sumo_floor_s``, ``actuated_mean_s``),
``all`` (the same over the cohort) and ``lone_dir``.
"""

from __future__ import annotations

import argparse
import json
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
LONE_GAP = 40.0  # s between two lone departures: the earlier one is past the junction
FIRST_DEPART = 5.0  # s
OPPOSITE = {"S": "N", "N": "S", "E": "W", "W": "E"}
LEFT = {"S": "W", "N": "E", "E": "S", "W": "N"}  # right-hand traffic


def kind(route_id: str) -> str:
    """``left``, ``through`` or ``right`` of a four-way route id ``FROM_TO``."""
    start, end = route_id.split("_")[:2]
    if end == OPPOSITE[start]:
        return "through"
    return "left" if end == LEFT[start] else "right"


def lone_scenario(scenario_dir: Path, into: Path) -> tuple[Path, float]:
    """A copy of the scenario whose route file holds one vehicle per movement and lane."""
    shutil.copytree(scenario_dir, into)
    routes_file = next(into.glob("*.rou.xml"))
    text = routes_file.read_text()
    vtype = re.search(r"<vType .*?/>", text, re.S)
    routes = re.findall(r'<route id="([^"]+)" edges="[^"]+"/>', text)
    if vtype is None or not routes:
        raise SystemExit(f"{routes_file}: expected a vType and <route> elements")
    type_id = re.search(r'id="([^"]+)"', vtype.group(0))
    assert type_id is not None
    vehicles, depart = [], FIRST_DEPART
    for route in routes:
        lanes = {"through": (0, 1), "left": (1,), "right": (0,)}[kind(route)]
        for lane in lanes:
            vehicles.append(
                f'    <vehicle id="{route}_{lane}.lone" type="{type_id.group(1)}" '
                f'route="{route}" depart="{depart:.1f}" departLane="{lane}" '
                'departPos="base" departSpeed="max"/>'
            )
            depart += LONE_GAP
    route_lines = re.findall(r'    <route id="[^"]+" edges="[^"]+"/>', text)
    routes_file.write_text(
        '<?xml version="1.0" encoding="UTF-8"?>\n'
        "<!-- bench/delay_parts.py: one vehicle per movement and incoming lane, "
        f"{LONE_GAP:.0f} s apart. -->\n<routes>\n    {vtype.group(0)}\n"
        + "\n".join(route_lines)
        + "\n"
        + "\n".join(vehicles)
        + "\n</routes>\n"
    )
    toml = into / "scenario.toml"
    toml.write_text(re.sub(r'^name = "([^"]+)"', r'name = "\1_lone"', toml.read_text(), flags=re.M))
    return into, depart + LONE_GAP


def movement_of(vehicle_id: str) -> str:
    """``FROM_TO_LANE`` of a vehicle id ``FROM_TO_LANE.N`` (the generator's and ours)."""
    return vehicle_id.rsplit(".", 1)[0]


def mean(values: list[float]) -> float | None:
    return sum(values) / len(values) if values else None


def decompose(baseline: dict, lone: dict) -> dict:
    cosim_floor = {
        movement_of(v): d["total_delay_s"] for v, d in lone["columns"]["cosim"]["vehicles"].items()
    }
    sumo_floor = {
        movement_of(v): d["total_delay_s"]
        for v, d in lone["columns"]["priority"]["vehicles"].items()
    }
    cosim = baseline["columns"]["cosim"]["vehicles"]
    actuated = baseline["columns"].get("actuated", {}).get("vehicles", {})
    groups: dict[str, dict[str, list[float]]] = {}
    for vehicle, d in cosim.items():
        movement = movement_of(vehicle)
        if movement not in cosim_floor:
            raise SystemExit(f"{vehicle}: movement {movement} has no lone vehicle")
        for name in (kind(movement), "all"):
            g = groups.setdefault(name, {"cosim": [], "floor": [], "sumo": [], "actuated": []})
            g["cosim"].append(d["total_delay_s"])
            g["floor"].append(cosim_floor[movement])
            g["sumo"].append(sumo_floor[movement])
            if vehicle in actuated:
                g["actuated"].append(actuated[vehicle]["total_delay_s"])
    out = {}
    for name, g in groups.items():
        floor, total = mean(g["floor"]), mean(g["cosim"])
        assert floor is not None and total is not None
        out[name] = {
            "vehicles": len(g["cosim"]),
            "cosim_mean_s": round(total, 3),
            "floor_s": round(floor, 3),
            "interaction_s": round(total - floor, 3),
            "sumo_floor_s": round(mean(g["sumo"]) or 0.0, 3),
            "actuated_mean_s": None if not g["actuated"] else round(mean(g["actuated"]) or 0.0, 3),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--baseline", type=Path, required=True)
    parser.add_argument("--scenario", default="four_way")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE")
    parser.add_argument("--lone", type=Path, help="an earlier lone run's folder")
    parser.add_argument("--out", type=Path)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    baseline_file = args.baseline / "baseline.json"
    if not baseline_file.is_file():
        raise SystemExit(f"--baseline {args.baseline}: expected a cosim baseline folder")
    baseline = json.loads(baseline_file.read_text())
    if args.lone is None:
        out = args.out or Path(tempfile.mkdtemp(prefix="delay_parts_"))
        out.mkdir(parents=True, exist_ok=True)
        scenario, duration = lone_scenario(
            ROOT / "sumo_scenarios" / args.scenario, out / "lone_scenario"
        )
        command = [sys.executable, "-m", "cosim", "baseline", str(scenario), "--duration"]
        command += [str(duration), "--controllers", "cosim,priority", "--out", str(out / "lone")]
        for item in args.set:
            command += ["--set", item]
        subprocess.run(command, check=True, cwd=ROOT, stdout=sys.stderr)
        args.lone = out / "lone"
    lone = json.loads((args.lone / "baseline.json").read_text())
    kinds = decompose(baseline, lone)
    print(f"{args.baseline}: total delay per vehicle [s], floor = the same movement alone")
    print(
        "| movement | vehicles | co-sim mean | floor (co-sim alone) | interaction "
        "| SUMO alone | actuated mean |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name in ("left", "through", "right", "all"):
        k = kinds[name]
        actuated = "-" if k["actuated_mean_s"] is None else f"{k['actuated_mean_s']:.2f}"
        print(
            f"| {name} | {k['vehicles']} | {k['cosim_mean_s']:.2f} | {k['floor_s']:.2f} | "
            f"{k['interaction_s']:.2f} | {k['sumo_floor_s']:.2f} | {actuated} |"
        )
    if args.json:
        print(json.dumps({"kinds": kinds, "all": kinds["all"], "lone_dir": str(args.lone)}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
