"""What a fleet's warm-up costs, with and without loading the relation kernel.

    python bench/fleet_warm_up.py [--scenario four_way_dense] [--repeat 5] [--json]

Each repeat starts two fresh interpreters, one after the other (the same load): both build
the scenario's fleet (``cosim.runtime.launcher.make_fleet``) and time ``Fleet.warm_up``
(wall), one as shipped, one with ``cosim.control.relations.warm`` replaced by a no-op (the
warm-up before the relation kernel was loaded in it). Printed: the medians and their
difference, which a run's start-up gains and its first exactly related pair no longer
pays inside a step (tests/cosim/test_fleet_warm_up.py). The last line with ``--json`` is
one JSON object.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

PROBE = """
import sys, time
from cosim.control import relations
from cosim.runtime.launcher import make_fleet
from cosim.scenario.loader import load_scenario
scenario = load_scenario(sys.argv[1])
fleet = make_fleet(scenario, scenario.cbf_enabled)
if sys.argv[2] == "without":
    relations.warm = lambda rule: None
t = time.perf_counter()
fleet.warm_up()
print(time.perf_counter() - t)
"""


def once(scenario: str, variant: str) -> float:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run(
        [sys.executable, "-c", PROBE, scenario, variant],
        cwd=ROOT, env=env, capture_output=True, text=True, check=True, timeout=600,
    )  # fmt: skip
    return float(out.stdout.strip().splitlines()[-1])


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenario", default="four_way_dense")
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    runs: dict[str, list[float]] = {"without": [], "with": []}
    for _ in range(args.repeat):
        for variant, times in runs.items():
            times.append(once(args.scenario, variant))
    med = {k: statistics.median(v) for k, v in runs.items()}
    for k, v in runs.items():
        each = ", ".join(f"{x:.3f}" for x in v)
        print(f"warm-up {k} the relation kernel: median {med[k]:.3f} s ({each})")
    gain = med["with"] - med["without"]
    print(f"the relation kernel's load: {gain:.3f} s; load average {os.getloadavg()[0]:.1f}")
    if args.json:
        print(json.dumps({"scenario": args.scenario, "runs_s": runs, "median_s": med,
                          "relation_load_s": med["with"] - med["without"],
                          "load_average": os.getloadavg()}))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
