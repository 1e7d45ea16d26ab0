"""LiveSource with real Zenoh sessions on loopback: what a run publishes reaches the board."""

from __future__ import annotations

import json
import socket
import time

import numpy as np
import pytest

from cosim import messages as msg
from cosim.bus import Bus, BusConfig
from cosim.keys import Keys
from dashboards.live import LiveSource, RunNotFoundError, fetch_config
from dashboards.model import Board

WAIT_S = 10.0  # hard bound on every wait below (wall time)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def header(run: str, step: int) -> dict:
    return dict(schema=msg.SCHEMA, run=run, step=step, t=round(step * 0.1, 3))


def world(run: str, step: int, xs: list[float]) -> msg.World:
    n = len(xs)
    X = []
    for x in xs:
        X += [x, 0.0, 0.0, 10.0, 0.0, 0.0]
    return msg.World(
        **header(run, step),
        ids=[f"v{i}" for i in range(n)],
        automated=[True] * n,
        controlled=[True] * n,
        X=X,
        U=[0.0, 0.0] * n,
        movement=["E_W_1"] * n,
        s=[0.0] * n,
    )


def state(run: str, step: int, vid: str, err: float, active: int) -> msg.VehicleState:
    return msg.VehicleState(
        **header(run, step),
        id=vid,
        fleet="fleet-1",
        X=[0.0, 0.0, 0.0, 10.0, 0.0, 0.0],
        U=[0.0, 0.0],
        udot=[0.0, 0.0],
        plan_revision=1,
        reference=[0.1, 0.2],
        error=[err, err / 2, err / 3],
        filter=msg.FilterStats(active=active),
        nr_us=3.0,
        qp_us=2.0,
    )


def plan(run: str, vid: str, revision: int) -> msg.Plan:
    # a straight 10 m segment along +x: x = s, y = 0
    return msg.Plan(
        **header(run, 0),
        id=vid,
        revision=revision,
        status="scheduled",
        arrival_time=5.0,
        path_breaks=[0.0, 10.0],
        path_coefficients=[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        profile_breaks=[0.0, 1.0],
        profile_coefficients=[0.0, 0.0, 10.0, 0.0],
    )


def wait_until(cond, what: str) -> None:
    end = time.monotonic() + WAIT_S
    while time.monotonic() < end:
        if cond():
            return
        time.sleep(0.02)
    pytest.fail(f"timed out after {WAIT_S} s waiting for {what}")


@pytest.fixture
def buses():
    port = free_port()
    with (
        Bus(BusConfig(listen=(f"tcp/127.0.0.1:{port}",))) as dash,
        Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))) as sim,
    ):
        yield dash, sim


def test_world_states_plans_and_end_reach_the_board_and_garbage_is_counted(buses):
    dash, sim = buses
    keys, other = Keys("live-1"), Keys("someone-else")
    board = Board(run=keys.run)
    source = LiveSource(dash, keys, board).start()
    try:
        # routes take a moment: publish the first snapshot until it arrives
        end = time.monotonic() + WAIT_S
        while board.step < 0 and time.monotonic() < end:
            sim.put(keys.world, msg.encode(world(keys.run, 0, [0.0, 30.0])))
            time.sleep(0.05)
        done = msg.FleetDone(
            **header(keys.run, 0),
            fleet="fleet-1",
            states=[state(keys.run, 0, "v0", 0.02, active=0), state(keys.run, 0, "v1", 0.06, 4)],
        )
        sim.put(keys.fleet_done("fleet-1"), msg.encode(done))
        sim.put(keys.plan("v1"), msg.encode(plan(keys.run, "v1", 1)))
        sim.put(keys.fleet_done("fleet-9"), b"\x00not msgpack")  # garbage (the newest on its key)
        sim.put(other.world, msg.encode(world(other.run, 9, [0.0, 1.0])))  # another run
        sim.put(keys.world, msg.encode(world(keys.run, 1, [0.0, 4.0])))  # below d_min
        sim.put(keys.end, msg.encode(msg.RunEnd(**header(keys.run, 1), reason="complete")))
        wait_until(lambda: board.ended is not None, "the end of the run")
    finally:
        source.stop()
    f = board.frame()
    g = f["gauges"]
    assert f["step"] == 1 and f["ended"] == "complete"
    assert g["min_distance"] == pytest.approx(4.0) and g["below_steps"] == 1
    assert g["error_max"] == pytest.approx(0.06) and g["filter_active"] == pytest.approx(0.5)
    assert f["rejected"] == 1
    pts = np.asarray(board.path_data()["paths"]["v1"]["points"])
    assert np.allclose(pts[:, 0], np.linspace(0.0, 10.0, len(pts))) and np.allclose(pts[:, 1], 0)


def test_fetch_config_reads_the_sims_scenario_and_names_a_missing_run(buses):
    dash, sim = buses
    keys = Keys("live-2")
    sim.serve(keys.scenario, json.dumps({"name": "four_way", "cbf": {"d_min": 5.0}}).encode())
    assert fetch_config(dash, keys, wait_s=WAIT_S)["name"] == "four_way"
    with pytest.raises(RunNotFoundError, match=r"no run 'nobody' answered.*--run nobody"):
        fetch_config(dash, Keys("nobody"), wait_s=0.5)
