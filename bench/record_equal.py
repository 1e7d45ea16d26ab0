"""Whether two run folders recorded the same run: every table, every report figure.

    python bench/record_equal.py RUN_A RUN_B

Compares ``record/vehicles``, ``record/steps`` and ``record/events`` column by column
(floats bit for bit, NaN equal to NaN) and ``report.json`` key by key, leaving out what
measures the machine rather than the run: the steps' wall-time columns (``wall_ms``,
``sumo_ms``, ``wait_ms``), the vehicles' compute times (``nr_us``, ``qp_us``), every
report key under ``WALL_KEYS`` and the run's name, folder, start, commit and command
(``RUN_KEYS``). Prints the differences; exit 0 when there are none, 1
otherwise.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.recorder import read_table  # noqa: E402

WALL_COLUMNS = {"steps": {"wall_ms", "sumo_ms", "wait_ms"}, "vehicles": {"nr_us", "qp_us"}}
# report.json keys that are wall time or compute time (at any depth)
WALL_KEYS = {
    "wall_s",
    "rtf",
    "wall_ms_per_step",
    "sumo_ms_per_step",
    "fleet_ms_per_step",
    "nr_us_per_vehicle_substep",
    "qp_us_per_vehicle_substep",
}
# report.json keys that name the run, not what it did (at any depth)
RUN_KEYS = {
    "run",
    "run_dir",
    "started_utc",
    "finished_utc",
    "git_commit",
    "command",
    "scenario_source",
}


def table_diffs(a: Path, b: Path, name: str) -> list[str]:
    ta, tb = read_table(a, name), read_table(b, name)
    out = []
    if ta.num_rows != tb.num_rows:
        return [f"{name}: {ta.num_rows} rows against {tb.num_rows}"]
    for col in ta.column_names:
        if col in WALL_COLUMNS.get(name, ()):
            continue
        if col not in tb.column_names:
            out.append(f"{name}.{col}: only in {a}")
            continue
        x = ta[col].to_numpy(zero_copy_only=False)
        y = tb[col].to_numpy(zero_copy_only=False)
        same = (x == y) | (np.isnan(x) & np.isnan(y)) if x.dtype.kind == "f" else x == y
        if not np.all(same):
            bad = np.flatnonzero(~same)
            out.append(
                f"{name}.{col}: {bad.size} rows differ, first row {bad[0]}: "
                f"{x[bad[0]]!r} against {y[bad[0]]!r}"
            )
    return out


def json_diffs(x: object, y: object, where: str = "") -> list[str]:
    if isinstance(x, dict) and isinstance(y, dict):
        out = []
        for k in sorted(set(x) | set(y)):
            if k in WALL_KEYS or k in RUN_KEYS:
                continue
            if k not in x or k not in y:
                out.append(f"report{where}.{k}: in one report only")
            else:
                out += json_diffs(x[k], y[k], f"{where}.{k}")
        return out
    if isinstance(x, list) and isinstance(y, list):
        if len(x) != len(y):
            return [f"report{where}: {len(x)} items against {len(y)}"]
        return [
            d
            for i, (p, q) in enumerate(zip(x, y, strict=True))
            for d in json_diffs(p, q, f"{where}[{i}]")
        ]
    if isinstance(x, float) and isinstance(y, float) and math.isnan(x) and math.isnan(y):
        return []
    return [] if x == y else [f"report{where}: {x!r} against {y!r}"]


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("a", type=Path)
    p.add_argument("b", type=Path)
    args = p.parse_args()
    diffs = [
        d for name in ("vehicles", "steps", "events") for d in table_diffs(args.a, args.b, name)
    ]
    ra = json.loads((args.a / "report.json").read_text())
    rb = json.loads((args.b / "report.json").read_text())
    diffs += json_diffs(ra, rb)
    for d in diffs:
        print(d)
    n = read_table(args.a, "vehicles").num_rows
    print(f"{'identical' if not diffs else f'{len(diffs)} differences'} ({n} vehicle rows)")
    return 1 if diffs else 0


if __name__ == "__main__":
    sys.exit(main())
