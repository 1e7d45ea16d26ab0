"""Whether two recorded runs are the same but for their wall times.

    python bench/same_runs.py RUN_A RUN_B

Compares the ``steps``, ``vehicles`` and ``events`` tables of two run folders column by
column, leaving out the wall-time columns (:data:`WALL_COLUMNS`): equal row counts, equal
strings and integers, and for floats the largest absolute difference (NaN equal to NaN).
Prints one line per table and exits 0 when every difference is at most ``--tol``
(default 0: bit for bit), 1 otherwise.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.report.recorder import read_table

WALL_COLUMNS = {"wall_ms", "sumo_ms", "wait_ms", "nr_us", "qp_us"}
TABLES = ("steps", "vehicles", "events")


def compare(a: Path, b: Path) -> dict[str, tuple[int, int, float, list[str]]]:
    """Per table: rows of a, rows of b, the largest float difference, differing columns."""
    out = {}
    for name in TABLES:
        ta, tb = read_table(a, name), read_table(b, name)
        worst, differ = 0.0, []
        cols = [c for c in ta.column_names if c not in WALL_COLUMNS]
        if ta.num_rows != tb.num_rows or cols != [
            c for c in tb.column_names if c not in WALL_COLUMNS
        ]:
            out[name] = (ta.num_rows, tb.num_rows, np.inf, ["shape"])
            continue
        for c in cols:
            x = ta.column(c).to_numpy(zero_copy_only=False)
            y = tb.column(c).to_numpy(zero_copy_only=False)
            if x.dtype.kind == "f":
                both_nan = np.isnan(x) & np.isnan(y)
                same_inf = np.isinf(x) & (x == y)
                with np.errstate(invalid="ignore"):
                    d = np.where(both_nan | same_inf, 0.0, np.abs(x - y))
                d = np.where(np.isnan(d), np.inf, d)
                m = float(d.max()) if d.size else 0.0
                worst = max(worst, m)
                if m > 0:
                    differ.append(f"{c} ({m:.3g})")
            elif not np.array_equal(x, y):
                worst = np.inf
                differ.append(c)
        out[name] = (ta.num_rows, tb.num_rows, worst, differ)
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("a", type=Path)
    ap.add_argument("b", type=Path)
    ap.add_argument("--tol", type=float, default=0.0)
    args = ap.parse_args(argv)
    ok = True
    for name, (na, nb, worst, differ) in compare(args.a, args.b).items():
        ok &= worst <= args.tol
        print(f"{name}: rows {na} / {nb}, largest difference {worst:.3g}, differ: {differ or '-'}")
    print("same" if ok else "DIFFERENT")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
