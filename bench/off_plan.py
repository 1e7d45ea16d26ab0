"""Which vehicles of a run were far off their plans, and whether the plan was a safe plan.

    python bench/off_plan.py RUN [RUN ...] [--over 2.0] [--json]

Per run folder (a ``cosim run --out`` folder, or the ``cosim`` folder of a ``cosim
baseline --out``): the vehicles whose tracking error (``record/vehicles``' ``err_pos``)
was more than ``--over`` metres (default 2.0, the shipped ``planner.replan_deviation``)
at some step, how many of those samples were on a safe plan (the plan revision a
``plan`` event of ``record/events`` calls ``hold: stop before the entry``) and the
filter's infeasible substeps in them; then, per episode of ``report.json``'s relation
rule, both vehicles' error at its start and the plan they followed. The check cap's
kept safe plans that ran ahead of their vehicles (docs/efficiency.md, "More draws, and
the safe plan that ran ahead of its vehicle") show as many samples on a safe plan. With
``--json`` the last line is one JSON object (per run: ``vehicles``, ``samples``,
``on_safe_plan``, ``infeasible_off``, ``infeasible``, ``peak_m``).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.recorder import read_table  # noqa: E402

SHOWN = 8  # vehicles listed per run, largest error first


def _plans(run: Path) -> dict[str, list[tuple[float, int, str]]]:
    """Per vehicle its plan events: (time, revision, detail)."""
    plans: dict[str, list[tuple[float, int, str]]] = {}
    for row in read_table(run, "events").to_pylist():
        if row["kind"] == "plan":
            revision = int(row["detail"].split()[1])
            plans.setdefault(row["vehicle"], []).append((row["t"], revision, row["detail"]))
    return plans


def off_plan(run: Path, over: float) -> dict:
    """The figures of one run folder (see the module docstring)."""
    if not (run / "record" / "vehicles").is_dir():
        raise SystemExit(f"off_plan.py: {run}: expected a run folder with record/vehicles")
    plans = _plans(run)
    safe = {vid: {rev for _, rev, d in p if "hold:" in d} for vid, p in plans.items()}
    rows = read_table(
        run, "vehicles", ["t", "id", "plan_revision", "err_pos", "cbf_infeasible"]
    ).to_pylist()
    per: dict[str, dict] = {}
    infeasible = 0
    for row in rows:
        infeasible += row["cbf_infeasible"]
        err = row["err_pos"]
        if err is None or math.isnan(err) or err <= over:
            continue
        v = per.setdefault(row["id"], {"samples": 0, "peak_m": 0.0, "on_safe_plan": 0})
        v.setdefault("from_t", row["t"])
        v["samples"] += 1
        v["peak_m"] = max(v["peak_m"], err)
        v["on_safe_plan"] += row["plan_revision"] in safe.get(row["id"], ())
        v["infeasible"] = v.get("infeasible", 0) + row["cbf_infeasible"]
    episodes = []
    report = run / "report.json"
    if report.is_file():
        listed = json.loads(report.read_text())["relation"]["episodes"]["listed"]
        for ep in listed:
            start = ep["start_t"]
            pair = []
            for vid in ep["vehicles"]:
                at = [r for r in rows if r["id"] == vid and abs(r["t"] - start) < 0.05]
                before = [p for p in plans.get(vid, []) if p[0] <= start]
                pair.append(
                    {
                        "vehicle": vid,
                        "err_m": at[0]["err_pos"] if at else math.nan,
                        "plan": f"{before[-1][0]:.1f} s: {before[-1][2]}" if before else "",
                    }
                )
            episodes.append({"t": start, "relation": ep["relation"], "vehicles": pair})
    return {
        "vehicles": len(per),
        "samples": sum(v["samples"] for v in per.values()),
        "on_safe_plan": sum(v["on_safe_plan"] for v in per.values()),
        "infeasible_off": sum(v["infeasible"] for v in per.values()),
        "infeasible": infeasible,
        "peak_m": max((v["peak_m"] for v in per.values()), default=0.0),
        "per_vehicle": per,
        "episodes": episodes,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", type=Path)
    parser.add_argument("--over", type=float, default=2.0, help="metres off the plan")
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    if not args.over > 0.0:
        parser.error(f"--over = {args.over}: expected a distance > 0 m")
    out = {}
    for run in args.runs:
        res = off_plan(run, args.over)
        out[str(run)] = {k: v for k, v in res.items() if k not in ("per_vehicle", "episodes")}
        print(
            f"{run}: {res['vehicles']} vehicles more than {args.over} m off their plans, "
            f"{res['samples']} samples, {res['on_safe_plan']} on a safe plan, "
            f"{res['infeasible_off']} of the run's {res['infeasible']} infeasible substeps"
        )
        top = sorted(res["per_vehicle"].items(), key=lambda kv: -kv[1]["peak_m"])[:SHOWN]
        for vid, v in top:
            print(
                f"  {vid}: from {v['from_t']:.1f} s, {v['samples']} samples "
                f"({v['on_safe_plan']} on a safe plan), peak {v['peak_m']:.2f} m, "
                f"{v['infeasible']} infeasible substeps"
            )
        for ep in res["episodes"]:
            pair = " | ".join(
                f"{p['vehicle']} {p['err_m']:.1f} m off, plan of {p['plan'][:60]}"
                for p in ep["vehicles"]
            )
            print(f"  episode {ep['t']:.1f} s ({ep['relation']}): {pair}")
    if args.json:
        print(json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
