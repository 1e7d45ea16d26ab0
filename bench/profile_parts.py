"""Where the stepping loop's time goes, by part, from cProfile files of ``cosim run``.

    python -m cProfile -o /tmp/fw.prof -m cosim run four_way --until 120 --quiet
    python -m cProfile -o /tmp/dense.prof -m cosim run four_way_dense --until 300 --quiet
    python bench/profile_parts.py /tmp/fw.prof /tmp/dense.prof

Prints one Markdown table: per part the cumulative seconds (cProfile's, so Python-heavy
parts are inflated against compiled ones) and the share of ``SimNode.step``. A part is
the cumulative time of the functions named in ``PARTS`` (file suffix, function name);
the "of which" rows are inside the row above them.
"""

from __future__ import annotations

import argparse
import pstats
from pathlib import Path

PARTS: list[tuple[str, list[tuple[str, str]]]] = [
    ("SUMO step (`bridge.step`)", [("sumo/bridge.py", "step")]),
    (
        "world snapshot (`_observe`, `_zone_view`, zone decisions, `_apply`)",
        [
            ("runtime/sim_node.py", "_observe"),
            ("runtime/sim_node.py", "_zone_view"),
            ("runtime/zone.py", "decide"),
            ("runtime/sim_node.py", "_apply"),
        ],
    ),
    ("planner (`PlannerNode.handle`)", [("runtime/planner_node.py", "handle")]),
    (
        "  of which `_schedule` (new and re-planned vehicles)",
        [("planner/scheduler.py", "_schedule")],
    ),
    ("  of which `_barrier_ok` (inside `_schedule`)", [("planner/scheduler.py", "_barrier_ok")]),
    (
        "  of which `forbidden_arrivals` (open plans' re-check, and in `_schedule`)",
        [("planner/reservations.py", "forbidden_arrivals")],
    ),
    ("  of which the plans' arc length at t", [("planner/trajectory.py", "arc_length")]),
    (
        "fleet step (`Fleet.step_columns`, `Fleet.step` before it)",
        [("control/fleet.py", "step"), ("control/fleet.py", "step_columns")],
    ),
    (
        "  of which relation pairs and filter rows (`beside_rows`)",
        [("control/relations.py", "beside_rows")],
    ),
    (
        "  of which the references (`ReferenceBatch`)",
        [("control/fleet.py", "_references_and_arc_lengths")],
    ),
    ("  of which the fused step's compiled call", [("control/fused_step.py", "fused")]),
    (
        "fleet node's answer (`done_message`, or a `state_message` per vehicle)",
        [("runtime/fleet_node.py", "done_message"), ("runtime/fleet_node.py", "state_message")],
    ),
    (
        "bus: world encode and put, plan and state decode",
        [("runtime/sim_node.py", "_publish"), ("bus/messages.py", "decode")],
    ),
    ("write-back to SUMO (`moveToXY`)", [("runtime/sim_node.py", "_write_back")]),
    (
        "recorder (`_record`, `Recorder.vehicles`, `Recorder.step`)",
        [
            ("runtime/sim_node.py", "_record"),
            ("report/recorder.py", "vehicles"),
            ("report/recorder.py", "step"),
        ],
    ),
    ("spacing and footprint monitor", [("runtime/sim_node.py", "_monitor")]),
    (
        "numba compiling (a kernel's first call in a fresh tree)",
        [("dispatcher.py", "_compile_for_args")],
    ),
]


def cumulative(path: Path):
    stats = pstats.Stats(str(path)).stats  # type: ignore[attr-defined]

    def of(suffix: str, name: str) -> float:
        return sum(v[3] for k, v in stats.items() if k[0].endswith(suffix) and k[2] == name)

    return of


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("profiles", type=Path, nargs="+")
    args = p.parse_args()
    cums = [cumulative(f) for f in args.profiles]
    totals = [c("runtime/sim_node.py", "step") for c in cums]
    print("| part | " + " | ".join(f"{f.stem} [s] | share" for f in args.profiles) + " |")
    print("|---|" + "---|---|" * len(cums))
    print(
        "| the stepping loop (`SimNode.step`) | "
        + " | ".join(f"{t:.1f} | 100 %" for t in totals)
        + " |"
    )
    for name, keys in PARTS:
        cells = []
        for c, total in zip(cums, totals, strict=True):
            x = sum(c(*k) for k in keys)
            cells.append(f"{x:.1f} | {100 * x / total:.0f} %")
        print(f"| {name} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
