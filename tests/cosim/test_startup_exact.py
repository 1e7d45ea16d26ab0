"""Issue 20's start-up changes leave a run's record as it was, bit for bit.

Two ``cosim run four_way`` of the same seed side by side: one as shipped (numba's cache
loads without its full refresh, the preflight's findings, the junction, lane relations
and routes from their caches, which the first run fills), one with all three undone
(``TRACKER_NUMBA_FULL_REFRESH=1``, ``COSIM_PREFLIGHT_CACHE=0``, ``COSIM_SETUP_CACHE=0``).
Every recorded column but the wall timings is compared as bytes (NaN equal to NaN).
Done by hand for 60 s on 2026-12-21 (equal); slow: three runs (46 s at load 35).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow as pa
import pytest

from cosim.report.recorder import read_table

pytestmark = pytest.mark.slow

ROOT = Path(__file__).resolve().parents[2]
RUN_S = "30"  # the first automated vehicles are inside the junction by 20 s
TIMING = {"wall_ms", "sumo_ms", "wait_ms", "nr_us", "qp_us"}  # wall clock: differs per run


def run(out: Path, cache: Path, **env: str) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "cosim", "run", "four_way", "--until", RUN_S, "--quiet",
         "--no-html", "--out", str(out)],
        cwd=ROOT, env={**os.environ, "COSIM_CACHE_DIR": str(cache), **env},
        capture_output=True, text=True, timeout=1800, check=False,
    )  # fmt: skip
    assert (out / "report.json").is_file(), result.stderr[-3000:]


def test_the_record_is_the_same_with_the_start_up_changes_undone(tmp_path):
    cache = tmp_path / "cache"
    run(tmp_path / "warm", cache)  # fills the preflight's and the set-up's caches
    run(tmp_path / "shipped", cache)
    assert list((cache / "setup").glob("*.pickle")), "the warm run stored no set-up"
    run(
        tmp_path / "undone", cache, TRACKER_NUMBA_FULL_REFRESH="1", COSIM_PREFLIGHT_CACHE="0",
        COSIM_SETUP_CACHE="0",
    )  # fmt: skip
    vehicles = 0
    for name in ("steps", "vehicles", "events"):
        a, b = read_table(tmp_path / "shipped", name), read_table(tmp_path / "undone", name)
        assert a.column_names == b.column_names and a.num_rows == b.num_rows, name
        for column in a.column_names:
            if column in TIMING:
                continue
            x, y = a.column(column).to_pylist(), b.column(column).to_pylist()
            if pa.types.is_floating(a.schema.field(column).type):  # nulls as NaN, as bytes
                same = np.array(x, dtype=float).tobytes() == np.array(y, dtype=float).tobytes()
                assert same, f"{name}.{column}"
            else:
                assert x == y, f"{name}.{column}"
        vehicles += a.num_rows if name == "vehicles" else 0
    assert vehicles > 100, "too short a run to compare controlled vehicles"
