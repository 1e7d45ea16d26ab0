"""Fleets as separate processes: equivalence, failover after SIGKILL, SUMO fallback, router.

Every run is a real ``cosim run`` process with real ``cosim fleet`` processes on
loopback; the tests synchronise on the run's own messages (a fleet's ``done`` for
a step), never on sleeps, and every wait has a hard timeout.
"""

from __future__ import annotations

import json
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.session import Bus, BusConfig
from cosim.report.recorder import read_table

ROOT = Path(__file__).resolve().parents[2]
RUN_S = 20  # simulated seconds of the equivalence runs
EQUIVALENCE_TOL_M = 1e-6  # max position difference between embedded and distributed
RUN_TIMEOUT_S = 300  # hard bound on one run process
WAIT_S = 120.0  # hard bound on waiting for a step on the bus
KILL_AT_STEP = 150  # the fleet is killed after it answered this step with vehicles
DT_S = 0.1
JUMP_TOL_M = 0.5  # a handed-over vehicle moves at most v dt + this in one step
V_MAX_MPS = 20.0
pytestmark = pytest.mark.slow


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cosim(*args: str) -> list[str]:
    return [sys.executable, "-m", "cosim", *args]


def run(out: Path, *args: str) -> tuple[int, dict]:
    proc = subprocess.run(
        cosim("run", "four_way", "--quiet", "--out", str(out), *args),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        check=False,
    )
    assert (out / "report.json").is_file(), proc.stderr[-2000:]
    return proc.returncode, json.loads((out / "report.json").read_text())


def positions(run_dir: Path) -> dict[tuple[int, str], np.ndarray]:
    v = read_table(run_dir, "vehicles")
    v = v.filter(v["automated"])
    xy = np.stack([v["x"].to_numpy(), v["y"].to_numpy()], 1)
    return dict(zip(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True), xy, strict=True))


def max_difference(a: dict, b: dict) -> float:
    assert a.keys() == b.keys()
    return max(float(np.hypot(*(a[k] - b[k]))) for k in a)


@pytest.fixture(scope="module")
def embedded(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dist") / "embedded"
    code, report = run(out, "--until", str(RUN_S))
    assert code == 0 and report["vehicles"]["automated"] > 0
    return out


@pytest.mark.parametrize("fleets", ["1", "3"])
def test_distributed_runs_give_the_embedded_trajectories(embedded, fleets, tmp_path) -> None:
    out = tmp_path / f"fleets{fleets}"
    code, report = run(out, "--until", str(RUN_S), "--fleets", fleets)
    assert code == 0
    assert max_difference(positions(embedded), positions(out)) <= EQUIVALENCE_TOL_M
    assert report["timing"]["deadline_misses"] == 0
    assert len({f for f in read_table(out, "vehicles")["fleet"].to_pylist() if f}) == int(fleets)


def test_router_deployment_gives_the_embedded_trajectories(embedded, tmp_path) -> None:
    port = free_port()
    router = subprocess.Popen(
        cosim("router", "-l", f"tcp/127.0.0.1:{port}", "--for", str(RUN_TIMEOUT_S)),
        cwd=ROOT,
        stdout=subprocess.PIPE,
        text=True,
    )
    try:
        assert "listening" in router.stdout.readline()  # it is up before anyone connects
        out = tmp_path / "router"
        code, _ = run(
            out,
            "--until",
            str(RUN_S),
            "--fleets",
            "2",
            "-m",
            "client",
            "-e",
            f"tcp/127.0.0.1:{port}",
        )
        assert code == 0
        assert max_difference(positions(embedded), positions(out)) <= EQUIVALENCE_TOL_M
    finally:
        router.send_signal(signal.SIGTERM)
        router.wait(timeout=30)


def fleet_pids(run_name: str, fleet: str | None = None) -> list[int]:
    pattern = f"cosim fleet --run {run_name} --name {fleet or ''}"
    out = subprocess.run(["pgrep", "-f", pattern], capture_output=True, text=True, check=False)
    return [int(p) for p in out.stdout.split()]


def start_and_kill(tmp_path: Path, run_name: str, victims: list[str]) -> tuple[Path, int, int]:
    """Start a --fleets 3 run, SIGKILL ``victims`` once fleet-2 answered KILL_AT_STEP with
    vehicles; returns the run folder, the run's exit code and the kill step."""
    port = free_port()
    out = tmp_path / run_name
    proc = subprocess.Popen(
        cosim(
            "run",
            "four_way",
            "--quiet",
            "--until",
            "40",
            "--out",
            str(out),
            "--fleets",
            "3",
            "--run",
            run_name,
            "-l",
            f"tcp/127.0.0.1:{port}",
        ),
        cwd=ROOT,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    keys = Keys(run_name)
    kill_step = -1
    try:
        with Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))) as bus:
            done = bus.subscribe(keys.fleet_done("fleet-2"))
            end = time.monotonic() + WAIT_S
            while kill_step < 0 and time.monotonic() < end:
                item = done.get(timeout=1.0)
                if item is None:
                    continue
                m = msg.decode(msg.FleetDone, item[1])
                if m.step >= KILL_AT_STEP and m.states:
                    for fleet in victims:
                        for pid in fleet_pids(run_name, fleet):
                            os.kill(pid, signal.SIGKILL)
                    kill_step = m.step
        assert kill_step >= 0, "fleet-2 never answered with vehicles"
        proc.communicate(timeout=RUN_TIMEOUT_S)
    finally:
        if proc.poll() is None:
            proc.kill()
    return out, proc.returncode, kill_step


def test_a_killed_fleet_loses_its_vehicles_to_live_ones_without_a_jump(tmp_path) -> None:
    out, code, kill_step = start_and_kill(tmp_path, f"kill-one-{os.getpid()}", ["fleet-2"])
    report = json.loads((out / "report.json").read_text())
    assert code == 0 and report["pass"]
    assert report["collisions"]["count"] == 0 and report["spacing_violations"] == 0
    events = read_table(out, "events").to_pylist()
    handovers = [e for e in events if e["kind"] == "handover" and "fleet-2 ->" in e["detail"]]
    assert handovers and report["timing"]["handovers"] >= len(handovers)
    # taken over at the step after the first one fleet-2 could not answer
    lost = min(
        e["step"]
        for e in events
        if e["kind"] in ("deadline_miss", "fleet_down") and e["detail"] == "fleet-2"
    )
    first = min(e["step"] for e in handovers)
    assert kill_step <= lost and first == lost + 1
    assert all(e["detail"].split(" -> ")[1].split()[0] in ("fleet-1", "fleet-3") for e in handovers)
    moved = {e["vehicle"] for e in handovers}
    v = read_table(out, "vehicles").to_pylist()
    for vid in moved:
        rows = sorted((r for r in v if r["id"] == vid), key=lambda r: r["step"])
        xy = np.array([(r["x"], r["y"]) for r in rows])
        steps = np.hypot(*np.diff(xy, axis=0).T)
        assert steps.max() <= V_MAX_MPS * DT_S + JUMP_TOL_M, vid
    owners_after = {r["fleet"] for r in v if r["id"] in moved and r["step"] > first + 1}
    assert "fleet-2" not in owners_after


def test_with_every_fleet_killed_vehicles_fall_back_to_sumo(tmp_path) -> None:
    out, _, _ = start_and_kill(
        tmp_path, f"kill-all-{os.getpid()}", ["fleet-1", "fleet-2", "fleet-3"]
    )
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["complete"] is True
    events = read_table(out, "events").to_pylist()
    fallback = {e["vehicle"] for e in events if e["kind"] == "fallback_sumo"}
    assert fallback
    v = read_table(out, "vehicles")
    last = v.filter(v["step"].to_numpy() == max(v["step"].to_pylist()))
    still = {r["id"] for r in last.to_pylist() if r["controlled"]}
    assert not still  # nobody is left under (dead) fleet control
    later = {r["id"] for r in v.to_pylist() if r["id"] in fallback and not r["controlled"]}
    assert later == fallback & set(v["id"].to_pylist())


def test_external_fleets_that_never_come_time_out_clearly(tmp_path) -> None:
    proc = subprocess.run(
        cosim(
            "run",
            "four_way",
            "--quiet",
            "--until",
            "5",
            "--out",
            str(tmp_path / "ext"),
            "--fleets",
            "external",
            "--fleet-timeout",
            "2",
            "--run",
            f"lonely-{os.getpid()}",
        ),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        check=False,
    )
    assert proc.returncode == 1
    assert "waiting up to 2 s for fleets: cosim fleet --run lonely-" in proc.stderr
    assert "0 of 1 fleet(s) joined" in proc.stderr


def test_a_fleet_for_a_run_nobody_serves_says_so(tmp_path) -> None:
    proc = subprocess.run(
        cosim("fleet", "--run", f"nobody-{os.getpid()}", "--timeout", "2", "-l", "tcp/127.0.0.1:0"),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        check=False,
    )
    assert proc.returncode == 2
    assert "no run 'nobody-" in proc.stderr and "answered within 2 s" in proc.stderr


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--fleets", "-2"], "--fleets"),
        (["--fleets", "many"], "--fleets"),
        (["--deadline", "0"], "--deadline"),
        (["-m", "broker"], "invalid choice"),
    ],
)
def test_bad_distribution_flags_exit_2(args, needle, tmp_path) -> None:
    proc = subprocess.run(
        cosim("run", "four_way", "--quiet", "--until", "1", "--out", str(tmp_path / "o"), *args),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        check=False,
    )
    assert proc.returncode == 2 and needle in proc.stderr
