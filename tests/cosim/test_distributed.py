"""Fleets as separate processes: equivalence, failover after SIGKILL, SUMO fallback, router.

Every run is a real ``cosim run`` process with real ``cosim fleet`` processes on
loopback; the tests synchronise on the run's own messages (a fleet's ``done`` for
a step), never on sleeps, and every wait has a hard timeout.
"""

from __future__ import annotations

import json
import math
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
EQUIVALENCE_SCENARIO = "four_way_dense"  # queues and crossings: the filter acts across fleets
RUN_S = 60  # simulated seconds of the equivalence runs
# Bit-identical: a vehicle's step is a function of its own state, its plan and the
# snapshot only, and float64 crosses the bus exactly (MessagePack), so the split over
# fleets cannot change a bit (docs/cosim.md, "Equivalence").
EQUIVALENCE_TOL = 0.0
# every state and input column of every vehicle (SUMO-driven ones react to the others)
STATE_COLUMNS = ("x", "y", "psi", "vx", "vy", "omega", "a", "delta", "jerk", "steer_rate")
# wall seconds a fleet has to answer a step: a missed deadline is a fault (the vehicles
# are carried over and handed over), not what the equivalence runs test; 2 shared cores
EQUIVALENCE_DEADLINE_S = 30.0
SENSING_RADIUS_M = 120.0  # cbf.sensing_radius of the scenarios: farther gives no row
MIN_CROSS_FLEET_ROWS = 10  # active vehicle-steps whose nearest vehicle is another fleet's
RUN_TIMEOUT_S = 600  # hard bound on one run process
WAIT_S = 120.0  # hard bound on waiting for a step on the bus
KILL_AT_STEP = 150  # the fleet is killed after it answered this step with vehicles
DT_S = 0.1
# m: a handed-over vehicle moves at most max(speed before, speed after) * dt + this in
# one step (the speed's change within the step adds at most a_max dt^2 / 8 = 0.4 cm;
# resuming from a stale state instead of the carried-over one jumps v dt, about 1.4 m)
JUMP_MARGIN_M = 0.05
pytestmark = pytest.mark.slow


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def cosim(*args: str) -> list[str]:
    return [sys.executable, "-m", "cosim", *args]


def run(out: Path, *args: str) -> tuple[int, dict]:
    """One equivalence run of EQUIVALENCE_SCENARIO for RUN_S; (exit code, report)."""
    proc = subprocess.run(
        cosim(
            "run",
            EQUIVALENCE_SCENARIO,
            "--quiet",
            "--until",
            str(RUN_S),
            "--out",
            str(out),
            "--deadline",
            str(EQUIVALENCE_DEADLINE_S),
            *args,
        ),
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=RUN_TIMEOUT_S,
        check=False,
    )
    assert (out / "report.json").is_file(), proc.stderr[-2000:]
    return proc.returncode, json.loads((out / "report.json").read_text())


def states(run_dir: Path) -> tuple[list[tuple[int, str]], np.ndarray]:
    """Keys (step, id) sorted, and the STATE_COLUMNS of every recorded vehicle row."""
    v = read_table(run_dir, "vehicles").sort_by([("step", "ascending"), ("id", "ascending")])
    keys = list(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True))
    return keys, np.stack([v[c].to_numpy() for c in STATE_COLUMNS], 1)


def assert_same_trajectories(a: Path, b: Path) -> None:
    """Every recorded (step, id) in both runs, with equal STATE_COLUMNS (EQUIVALENCE_TOL)."""
    keys_a, sa = states(a)
    keys_b, sb = states(b)
    common = sorted(set(keys_a) & set(keys_b))
    ia = {k: i for i, k in enumerate(keys_a)}
    ib = {k: i for i, k in enumerate(keys_b)}
    sa = sa[[ia[k] for k in common]]
    sb = sb[[ib[k] for k in common]]
    # NaN (a SUMO-driven vehicle's jerk) equals NaN; NaN against a number differs
    both_nan = np.isnan(sa) & np.isnan(sb)
    diff = np.where(both_nan, 0.0, np.nan_to_num(np.abs(sa - sb), nan=np.inf))
    only = sorted(set(keys_a) ^ set(keys_b))
    if only or diff.max(initial=0.0) > EQUIVALENCE_TOL:
        bad = (diff > EQUIVALENCE_TOL).any(axis=1)
        first = ""
        if bad.any():
            row = int(np.argmax(bad))
            col = int(np.argmax(diff[row] > EQUIVALENCE_TOL))
            first = f"; first at (step, id) = {common[row]} in {STATE_COLUMNS[col]} by "
            first += f"{diff[row, col]:.3e}"
        dxy = float(np.hypot(sa[:, 0] - sb[:, 0], sa[:, 1] - sb[:, 1]).max(initial=0.0))
        raise AssertionError(
            f"{a.name} vs {b.name}: {int(bad.sum())} of {len(common)} common vehicle-steps "
            f"differ{first}; max position difference {dxy:.3e} m; {len(only)} vehicle-steps "
            f"in one run only{' from ' + str(only[0]) if only else ''}"
        )


def cross_fleet_active_rows(run_dir: Path) -> int:
    """Vehicle-steps where the filter acted and the nearest other vehicle (the one at
    the row's distance, in range of the filter) was hosted by another fleet."""
    v = read_table(run_dir, "vehicles").to_pylist()
    by_step: dict[int, list[dict]] = {}
    for r in v:
        by_step.setdefault(r["step"], []).append(r)
    count = 0
    for rows in by_step.values():
        for r in rows:
            if not (r["controlled"] and r["cbf_active"] > 0):
                continue
            d, other = min(
                ((math.hypot(o["x"] - r["x"], o["y"] - r["y"]), o) for o in rows if o is not r),
                key=lambda pair: pair[0],
            )
            if d <= SENSING_RADIUS_M and other["controlled"] and other["fleet"] != r["fleet"]:
                count += 1
    return count


@pytest.fixture(scope="module")
def embedded(tmp_path_factory) -> tuple[Path, int]:
    """The embedded run's folder and exit code."""
    out = tmp_path_factory.mktemp("dist") / "embedded"
    code, report = run(out)
    assert report["vehicles"]["automated"] > 0 and report["cbf_active_fraction"] > 0
    return out, code


@pytest.mark.parametrize("fleets", ["1", "3"])
def test_distributed_runs_give_the_embedded_trajectories_bit_for_bit(
    embedded, fleets, tmp_path
) -> None:
    """four_way_dense, 60 s: every state of every vehicle equal to the last bit.

    With 3 fleets the filter acts on vehicles whose nearest neighbour is another
    fleet's (counted from the record), so the split matters. Broken variants it
    catches (each tried once, 2026-12-20): a fleet whose filter ignores the other
    fleets' vehicles ("embedded vs fleets3: 1451 of 6351 common vehicle-steps differ;
    first at (step, id) = (327, 'E_N_0.0') in x by 9.038e-08; max position difference
    4.194e-01 m"); the fleet's reference depending on the vehicle's row in its
    TrajectoryBatch (before f794f87; 120 s: 20437 of 22345 vehicle-steps differ, from
    step 89, max 3.8e-7 m); QP warm starts kept per row of the fleet (before b3cc8b8;
    120 s: 6 vehicle-steps differ, in omega by 1.6e-30, positions equal).
    """
    out = tmp_path / f"fleets{fleets}"
    code, report = run(out, "--fleets", fleets)
    assert report["timing"]["deadline_misses"] == 0 and report["timing"]["handovers"] == 0
    assert len({f for f in read_table(out, "vehicles")["fleet"].to_pylist() if f}) == int(fleets)
    assert_same_trajectories(embedded[0], out)
    assert code == embedded[1]
    if int(fleets) > 1:  # the split mattered
        assert cross_fleet_active_rows(out) >= MIN_CROSS_FLEET_ROWS


def test_router_deployment_gives_the_embedded_trajectories_bit_for_bit(embedded, tmp_path) -> None:
    """Two fleets and the sim as Zenoh clients of a router (several machines)."""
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
        code, report = run(out, "--fleets", "2", "-m", "client", "-e", f"tcp/127.0.0.1:{port}")
        assert report["timing"]["deadline_misses"] == 0
        assert_same_trajectories(embedded[0], out)
        assert code == embedded[1]
        assert cross_fleet_active_rows(out) >= MIN_CROSS_FLEET_ROWS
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
                if m.step >= KILL_AT_STEP and m.ids:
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
    assert report["collisions"]["count"] == 0 and report["relation"]["episodes"]["count"] == 0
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
        speed = np.array([math.hypot(r["vx"], r["vy"]) for r in rows])
        moved_by = np.hypot(*np.diff(xy, axis=0).T)
        bound = np.maximum(speed[:-1], speed[1:]) * DT_S + JUMP_MARGIN_M
        assert (moved_by <= bound).all(), (vid, float((moved_by - bound).max()))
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


STALL_DEADLINE_S = 3.0  # wall s a fleet has to answer in the stall test (a loaded CI: > 0.5)
# simulated s: long enough that the sim, racing on without the stalled fleet, is still
# stepping when it resumes (a 40 s run ended during the stall, so no answer of the resumed
# fleet could reach it)
STALL_RUN_S = "600"
STALL_S = 2 * STALL_DEADLINE_S  # misses a deadline; below Zenoh's 10 s lease, so the link stays


@pytest.fixture(scope="module")
def stalled_run(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, int]:
    """A --fleets 3 run whose fleet-2 is stopped (SIGSTOP) for STALL_S once it answered
    KILL_AT_STEP with vehicles, then resumed; (run folder, the step it stalled after)."""
    run_name = f"stall-{os.getpid()}"
    port = free_port()
    out = tmp_path_factory.mktemp("stall") / run_name
    proc = subprocess.Popen(
        cosim("run", "four_way", "--quiet", "--until", STALL_RUN_S, "--out", str(out),
              "--fleets", "3", "--run", run_name, "-l", f"tcp/127.0.0.1:{port}",
              "--deadline", str(STALL_DEADLINE_S)),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    keys = Keys(run_name)
    stalled_at = -1
    try:
        with Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))) as bus:
            done = bus.subscribe(keys.fleet_done("fleet-2"))
            end = time.monotonic() + WAIT_S
            while stalled_at < 0 and time.monotonic() < end:
                item = done.get(timeout=1.0)
                if item is None:
                    continue
                m = msg.decode(msg.FleetDone, item[1])
                if m.step >= KILL_AT_STEP and m.ids:
                    pids = fleet_pids(run_name, "fleet-2")
                    for pid in pids:
                        os.kill(pid, signal.SIGSTOP)
                    stalled_at = m.step
                    time.sleep(STALL_S)  # the stall itself: the point of the test
                    for pid in pids:
                        os.kill(pid, signal.SIGCONT)
        assert stalled_at >= 0, "fleet-2 never answered with vehicles"
        proc.communicate(timeout=RUN_TIMEOUT_S)
    finally:
        if proc.poll() is None:
            proc.kill()
    return out, stalled_at


def test_a_stalled_fleet_misses_the_deadline_and_loses_its_vehicles(stalled_run) -> None:
    """The README: a fleet that misses the step deadline loses its vehicles to a live
    fleet. The sim records fleet-2's deadline miss and hands its vehicles to fleet-1 or
    fleet-3 in the next snapshot. A sim that waited for a stalled fleet (no deadline)
    records no miss and fails here."""
    out, stalled_at = stalled_run
    report = json.loads((out / "report.json").read_text())
    assert report["complete"] and report["collisions"]["count"] == 0
    events = read_table(out, "events").to_pylist()
    misses = [e for e in events if e["kind"] == "deadline_miss" and e["detail"] == "fleet-2"]
    assert misses and min(e["step"] for e in misses) > stalled_at
    handovers = [e for e in events if e["kind"] == "handover" and "fleet-2 ->" in e["detail"]]
    assert handovers
    assert min(e["step"] for e in handovers) == min(e["step"] for e in misses) + 1
    assert report["timing"]["deadline_misses"] >= 1


def test_a_stalled_fleet_that_answers_again_is_taken_back(stalled_run) -> None:
    """A fleet that answers again is taken back (``fleet_back``) and may take vehicles:
    the resumed fleet works through its backlog of worlds (its late answers are counted
    stale), catches up with the live step, and the sim records it back. A sim that never
    lets an unresponsive fleet back fails here."""
    out, _ = stalled_run
    events = read_table(out, "events").to_pylist()
    assert any(e["kind"] == "fleet_back" and e["detail"] == "fleet-2" for e in events)


def test_the_deadlock_watchdog_stays_quiet_on_600_s_of_four_way(stalled_run) -> None:
    """The watchdog is armed (run.deadlock_timeout = 60 s by default) and stays quiet on
    the shipped four_way for 600 s, a fleet stalled and handed over on the way: no
    deadlock event, none in the manifest, and the run completes (issue 17: it fires on
    a case built to lock, not on the shipped scenarios)."""
    out, _ = stalled_run
    config = json.loads((out / "config.json").read_text())
    assert config["run"]["deadlock_timeout"] > 0
    report = json.loads((out / "report.json").read_text())
    assert report["complete"] and report["simulated_s"] == float(STALL_RUN_S)
    kinds = read_table(out, "events")["kind"].to_pylist()
    assert "deadlock" not in kinds
    assert "deadlock" not in json.loads((out / "manifest.json").read_text())


def test_external_fleets_that_come_serve_the_run(tmp_path) -> None:
    """The README: `--fleets external` waits for `cosim fleet` processes started by hand.
    One is started after the sim: the run completes, passes, and the record shows that
    fleet driving the automated vehicles (a fleet that never joins times out: above)."""
    run_name = f"external-{os.getpid()}"
    port = free_port()
    out = tmp_path / run_name
    sim = subprocess.Popen(
        cosim("run", "four_way", "--quiet", "--until", "20", "--out", str(out),
              "--fleets", "external", "--run", run_name, "-l", f"tcp/127.0.0.1:{port}",
              "--deadline", str(EQUIVALENCE_DEADLINE_S)),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    fleet = subprocess.Popen(
        cosim("fleet", "--run", run_name, "--name", "fleet-by-hand",
              "-e", f"tcp/127.0.0.1:{port}", "-l", "tcp/127.0.0.1:0", "--timeout", "120"),
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )  # fmt: skip
    try:
        _, sim_err = sim.communicate(timeout=RUN_TIMEOUT_S)
        _, fleet_err = fleet.communicate(timeout=RUN_TIMEOUT_S)
    finally:
        for p in (sim, fleet):
            if p.poll() is None:
                p.kill()
    assert sim.returncode == 0, sim_err[-2000:]
    assert fleet.returncode == 0, fleet_err[-2000:]
    assert "ended (complete)" in fleet_err
    v = read_table(out, "vehicles")
    owners = set(v.filter(v["controlled"])["fleet"].to_pylist())
    assert owners == {"fleet-by-hand"}
