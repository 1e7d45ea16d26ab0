"""COSIM_TRACE: a distributed run's processes time-stamp each step's messages on one clock."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "bench"))
import step_trace

ROOT = Path(__file__).resolve().parents[2]
RUN_S = "5"  # simulated seconds: the first vehicles join after about 1 s
FIRST_STEP, LAST_STEP = 20, 50  # steps compared (vehicles under control by then)
pytestmark = pytest.mark.slow


def test_a_traced_run_orders_every_steps_events_across_processes(tmp_path: Path) -> None:
    trace = tmp_path / "trace"
    proc = subprocess.run(
        [sys.executable, "-m", "cosim", "run", "four_way", "--quiet", "--until", RUN_S,
         "--fleets", "1", "--out", str(tmp_path / "run")],
        cwd=ROOT, env={**os.environ, "COSIM_TRACE": str(trace)},
        capture_output=True, text=True, timeout=300, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    procs = step_trace.load(trace)
    assert len(procs) == 2  # the sim and its fleet
    cols = step_trace.breakdown(procs, FIRST_STEP, LAST_STEP)
    steps = LAST_STEP - FIRST_STEP
    for name in ("step", "fleet 1: world hop", "fleet 1: compute", "sim: wait for the answers"):
        assert len(cols[name]) == steps, name
    # causality on CLOCK_MONOTONIC: the fleet hears the world after the sim sends it,
    # the sim gets the answer after the fleet computed it, and parts fit in the step
    assert min(cols["fleet 1: world hop"]) > 0
    assert min(cols["fleet 1: compute"]) > 0
    for part in ("fleet 1: world hop", "fleet 1: compute", "sim: wait for the answers"):
        assert all(p < s for p, s in zip(cols[part], cols["step"], strict=True)), part
    # the sim's put starts both the world hop and its own wait: from the start of the put
    # to the answers, at least the hop and the compute passed
    since_put = [
        w + p
        for w, p in zip(cols["sim: wait for the answers"], cols["sim: world put"], strict=True)
    ]
    floor = [
        h + c for h, c in zip(cols["fleet 1: world hop"], cols["fleet 1: compute"], strict=True)
    ]
    assert all(w >= f for w, f in zip(since_put, floor, strict=True))
    # the stages inside the hops: the world's decode within the fleet's hand-over, the
    # done's encode within its compute, the done's put called before the sim takes it
    for inner, outer in (
        ("fleet 1: of which: to the world decoded", "fleet 1: hand-over to its loop"),
        ("fleet 1: of which: done encode", "fleet 1: compute"),
    ):
        assert len(cols[inner]) == steps, inner
        assert all(0 < i <= o for i, o in zip(cols[inner], cols[outer], strict=True)), inner
    assert len(cols["fleet 1: done put called to the sim's take"]) == steps
    assert min(cols["fleet 1: done put called to the sim's take"]) > 0
    assert min(cols["sim: world encode"]) > 0
