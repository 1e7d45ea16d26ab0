"""The README's headline claim, repeated as a user runs it: ``make run`` passes.

``make run`` is ``cosim run four_way`` for the scenario's configured 600 s. The README
says its exit code is 0 when the run met the safety spec; this test runs exactly that
command (in a subprocess, with the scenario's own duration) and holds the report to the
spec. Breaking any part of the chain that keeps 5 m (e.g. ``--no-cbf`` with plans that
do not keep it, or a fleet that ignores its neighbours) fails it. docs/claims.md maps
every claim of the README to the test or bench that repeats it.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT_S = 1500
D_MIN_M = 5.0  # the spec's spacing (scenario.toml cbf.d_min of four_way)
SIMULATED_S = 600.0  # four_way's run.duration: what `make run` simulates
MIN_THROUGH_FRACTION = 0.9  # of the automated vehicles inserted (150 of 156 measured)
pytestmark = pytest.mark.slow


def test_make_run_meets_the_safety_spec(tmp_path: Path) -> None:
    out = tmp_path / "make_run"
    proc = subprocess.run(
        [sys.executable, "-m", "cosim", "run", "four_way", "--out", str(out), "--quiet"],
        cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S, check=False,
    )  # fmt: skip
    report = json.loads((out / "report.json").read_text())
    assert proc.returncode == 0, (report["reasons"], proc.stderr[-2000:])
    assert report["pass"] and report["complete"]
    assert report["simulated_s"] == pytest.approx(SIMULATED_S)
    assert report["collisions"]["count"] == 0
    assert report["spacing_violations"] == 0
    assert report["min_distance_m"] >= D_MIN_M
    vehicles = report["vehicles"]
    assert vehicles["automated_completed"] >= MIN_THROUGH_FRACTION * vehicles["automated"]
