"""The network's own bound: SUMO alone on a four-way scenario's demand with no junction conflict.

    python bench/network_bound.py [--scenario four_way] [--demands 3000,3500,4000,4500]
                                  [--duration 600] [--seed 42] [--out DIR] [--json]

What the lanes, SUMO's insertion and the internal lanes' speeds allow when nobody yields
at the junction: the route file regenerated at each demand (the generator and seed of
``cosim baseline --demand``), its vTypes given ``jmIgnoreFoeProb`` and
``jmIgnoreJunctionFoeProb`` 1 (every SUMO driver ignores every foe at the junction, its
right of way and the vehicles already on it; overlaps are allowed and only counted) and
run in SUMO alone on the scenario's priority network (``cosim baseline``'s priority
column, same options: no teleports, collisions recorded and kept). Printed per demand:
vehicles due / inserted, throughput into the junction [veh/h] and mean total delay [s]
(time loss plus the wait before insertion, the cohort of ``cosim baseline``), the wait
before insertion alone, and the junction's entries (median gap, second half) and
vehicles inside at once. A controller can serve at most this; a demand the network
itself cannot take (wait before insertion here) is no junction's limit.
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
import xml.etree.ElementTree as ET
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

from cosim.report.traffic import (  # noqa: E402
    cohort_traffic,
    entered_junction,
    junction_use,
    read_tripinfo,
    scheduled_departures,
)
from cosim.scenario.demand import with_demand  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from cosim.sumo.baseline import derive_network, run_alone  # noqa: E402

IGNORE_FOES = {"jmIgnoreFoeProb": "1", "jmIgnoreFoeSpeed": "100", "jmIgnoreJunctionFoeProb": "1"}


def without_conflicts(routes: Path, out: Path) -> Path:
    """A copy of ``routes`` whose vTypes ignore every foe at junctions (``IGNORE_FOES``)."""
    tree = ET.parse(routes)
    for vtype in tree.getroot().iter("vType"):
        for key, value in IGNORE_FOES.items():
            vtype.set(key, value)
    tree.write(out, encoding="utf-8", xml_declaration=True)
    return out


def one_demand(scenario, demand: float, folder: Path) -> dict:
    regenerated = with_demand(scenario, demand, folder / "demand")
    routes = without_conflicts(regenerated.files.routes, folder / "no-conflict.rou.xml")
    net = derive_network(scenario.files.net, scenario.control_zone.ids, "priority", folder)
    t0 = time.perf_counter()
    run = run_alone(
        net,
        routes,
        folder / "run",
        seed=scenario.run.seed,
        duration=scenario.run.duration,
        dt=scenario.run.dt_sumo,
    )
    ids, lanes = run.record["id"].tolist(), run.record["lane"].tolist()
    junction = scenario.control_zone.junction
    entered = entered_junction(ids, lanes, junction)
    traffic = cohort_traffic(
        read_tripinfo(run.tripinfo), scheduled_departures(routes), scenario.run.duration, entered
    )
    use = junction_use(ids, run.record["t"].tolist(), lanes, junction)
    collisions = ET.parse(run.collisions).getroot().findall("collision")
    return {
        "demand_veh_per_hour": demand,
        "due": traffic["due"],
        "inserted": traffic["inserted"],
        "throughput_veh_per_h": traffic["throughput_veh_per_h"],
        "mean_total_delay_s": traffic["total_delay_s"]["mean"],
        "mean_wait_before_insertion_s": traffic["wait_before_insertion_s"]["mean"],
        "entry_gap_median_second_half_s": use.get("entry_gap_median_second_half_s"),
        "inside_mean_while_occupied": use.get("inside_mean_while_occupied"),
        "inside_max": use.get("inside_max"),
        "sumo_collisions": len(collisions),
        "wall_s": time.perf_counter() - t0,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenario", default="four_way")
    parser.add_argument("--demands", default="3000,3500,4000,4500", help="veh/h, comma-separated")
    parser.add_argument("--duration", type=float, default=600.0)
    parser.add_argument("--seed", type=int, default=42)
    parser.add_argument("--out", type=Path, help="folder (default: a new temporary one)")
    parser.add_argument("--json", action="store_true", help="last line: one JSON object")
    args = parser.parse_args(argv)
    scenario = load_scenario(args.scenario, {"run.duration": args.duration, "run.seed": args.seed})
    out = args.out or Path(tempfile.mkdtemp(prefix="network_bound_"))
    rows = []
    for q in [float(x) for x in args.demands.split(",") if x.strip()]:
        row = one_demand(scenario, q, out / f"{q:g}")
        rows.append(row)
        print(
            f"{q:6g} veh/h: due {row['due']}, inserted {row['inserted']}, "
            f"{row['throughput_veh_per_h']:.0f} veh/h into the junction, mean total delay "
            f"{row['mean_total_delay_s']:.1f} s (wait before insertion "
            f"{row['mean_wait_before_insertion_s']:.1f} s), entries "
            f"{row['entry_gap_median_second_half_s']:.2f} s apart, inside at once "
            f"{row['inside_mean_while_occupied']:.2f} / {row['inside_max']}, "
            f"{row['sumo_collisions']} SUMO collisions (ignored foes)",
            file=sys.stderr,
        )
    result = {"scenario": scenario.name, "seed": args.seed, "duration_s": args.duration}
    result |= {"rows": rows, "out": str(out)}
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
