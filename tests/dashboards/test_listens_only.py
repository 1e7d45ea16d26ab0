"""A watching dashboard never changes the run (README: "The dashboard only listens").

The same ``four_way`` run twice, once with a live ``cosim dashboard`` process joined to
it before its first step (so the sim publishes its watch feed to it), once alone
(embedded; equal to a distributed run bit for bit, tests/cosim/test_distributed.py):
every state of every vehicle is equal bit for bit, and the dashboard showed the run. A
dashboard that published on the run's keys (a world, a plan, an end) would be rejected or
change the trajectories, and fail here.
"""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from cosim.report.recorder import read_table

ROOT = Path(__file__).resolve().parents[2]
RUN_S = "30"  # simulated seconds of each run
TIMEOUT_S = 600
DEADLINE_S = 30.0  # wall s the fleet has per step: a loaded machine must not miss one
STATE_COLUMNS = ("x", "y", "psi", "vx", "vy", "omega", "a", "delta")
pytestmark = pytest.mark.slow


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def cosim(*args: str) -> list[str]:
    return [sys.executable, "-m", "cosim", *args]


def states(run_dir: Path) -> tuple[list[tuple[int, str]], np.ndarray]:
    v = read_table(run_dir, "vehicles").sort_by([("step", "ascending"), ("id", "ascending")])
    keys = list(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True))
    return keys, np.stack([v[c].to_numpy() for c in STATE_COLUMNS], 1)


def get_json(url: str) -> dict | None:
    """The JSON a dashboard serves at ``url``, or None while it is not serving yet."""
    try:
        with urllib.request.urlopen(url, timeout=5) as reply:
            return json.loads(reply.read())
    except (OSError, ValueError):
        return None


def test_a_watched_run_equals_the_same_run_alone(tmp_path: Path) -> None:
    """The sim waits for an external fleet, so the dashboard joins before step 0: it is
    serving the run's page before the fleet that lets the run step is started."""
    run_name = f"watched-{os.getpid()}"
    bus_port, http_port = free_port(), free_port()
    watched = tmp_path / "watched"
    sim = subprocess.Popen(
        cosim("run", "four_way", "--quiet", "--until", RUN_S, "--out", str(watched),
              "--run", run_name, "-l", f"tcp/127.0.0.1:{bus_port}", "--fleets", "external",
              "--fleet-timeout", str(TIMEOUT_S), "--deadline", str(DEADLINE_S)),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    board = subprocess.Popen(
        cosim("dashboard", "--run", run_name, "-e", f"tcp/127.0.0.1:{bus_port}",
              "--port", str(http_port), "--for", str(TIMEOUT_S)),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    fleet = None
    try:
        end = time.monotonic() + TIMEOUT_S
        while get_json(f"http://127.0.0.1:{http_port}/api/meta") is None:
            assert time.monotonic() < end and board.poll() is None, "the dashboard never served"
            time.sleep(0.2)  # polling a web server that is starting, not syncing nodes
        fleet = subprocess.Popen(
            cosim("fleet", "--run", run_name, "--name", "fleet-0",
                  "-e", f"tcp/127.0.0.1:{bus_port}", "-l", "tcp/127.0.0.1:0"),
            cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )  # fmt: skip
        _, sim_err = sim.communicate(timeout=TIMEOUT_S)
        frame = get_json(f"http://127.0.0.1:{http_port}/api/frame") or {}
    finally:
        for p in (sim, board, fleet):
            if p is not None and p.poll() is None:
                p.terminate()
                p.wait(timeout=30)
    assert sim.returncode == 0, sim_err[-2000:]
    assert int(frame.get("step") or -1) > 0, f"the dashboard never showed the run: {frame}"
    alone = tmp_path / "alone"
    proc = subprocess.run(
        cosim("run", "four_way", "--quiet", "--until", RUN_S, "--out", str(alone)),
        cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    keys_a, a = states(watched)
    keys_b, b = states(alone)
    assert keys_a == keys_b
    both_nan = np.isnan(a) & np.isnan(b)
    assert ((a == b) | both_nan).all(), float(np.nanmax(np.abs(a - b)))
