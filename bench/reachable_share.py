"""The served share of the reachable cohort of co-simulation run folders, with this tree's
report code (``traffic.cohort.reachable``, cosim/report/traffic.py), for runs whose
report.json was written before the figure existed.

    python bench/reachable_share.py RUN_DIR [RUN_DIR ...] [--json]

Per run: the cohort (due before the end), how many entered a controlled junction, the
reachable cohort (due early enough to reach one at free flow) and the share of it that
entered, the throughput and the mean total delay. The run's duration is its
report.json's ``traffic.cohort.duration_s``; nothing is simulated.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from cosim.report.builder import _cohort
from cosim.report.run_folder import open_run, read_json


def share_of(run_dir: Path) -> dict:
    run = open_run(run_dir)
    report = read_json(run.path / "report.json") or {}
    cohort = (report.get("traffic") or {}).get("cohort")
    if not cohort:
        raise SystemExit(f"{run_dir}: report.json has no traffic.cohort (expected a finished run)")
    c = _cohort(run.path, run.scenario, True, float(cohort["duration_s"]))
    assert c is not None
    return {
        "run": str(run_dir),
        **{k: c[k] for k in ("due", "entered_junction", "throughput_veh_per_h")},
        "reachable": c["reachable"],
        "mean_total_delay_s": c["total_delay_s"]["mean"],
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    rows = [share_of(r) for r in args.runs]
    for r in rows:
        q = r["reachable"]
        print(
            f"{r['run']}: due {r['due']}, entered {r['entered_junction']}; reachable {q['due']}, "
            f"entered {q['entered_junction']}, share {q['share']:.3f}; "
            f"{r['throughput_veh_per_h']:.0f} veh/h, delay {r['mean_total_delay_s']:.2f} s"
        )
    if args.json:
        print(json.dumps(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
