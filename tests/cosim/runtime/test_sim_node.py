"""The sim node over its stages (cosim/runtime/sim_node.py): one step applies what the
stages decide, in order. Small fakes of the bus, bridge and recorder stand in for Zenoh,
libsumo and Parquet (only here, one layer above the stages' own tests); the junction is
runtime_testlib's.
"""

from __future__ import annotations

import math
import threading
from types import SimpleNamespace
from typing import Any

import numpy as np
import pytest
from runtime_testlib import APPROACH_M, JUNCTION_M, junction

from cosim.bus import messages as msg
from cosim.bus.codecs import STATE, STATE_COLUMNS, done_of_states
from cosim.bus.keys import Keys
from cosim.runtime.sim_node import SimNode
from cosim.sumo.bridge import StepView, SumoVehicle

RUN = "sim-node-test"
KEYS = Keys(RUN)
DT_S = 0.1  # SUMO step
SPEED_MPS = 8.0  # the test vehicle's SUMO speed
RADIUS_M = 60.0  # zone start before the junction entry
RELEASE_M = 20.0  # zone end after the junction exit
FRONT_M = 1.0  # reference point to front bumper
LENGTH_M, WIDTH_M = 4.0, 1.8
DEADLINE_S = 2.0  # wall seconds; the fake fleet answers at once, so never reached


class Inbox:
    def __init__(self, activity: threading.Event) -> None:
        self.items: list[tuple[str, object]] = []
        self.activity = activity

    def put(self, key: str, value: object) -> None:
        self.items.append((key, value))
        self.activity.set()

    def drain(self) -> list[tuple[str, object]]:
        out, self.items = self.items, []
        return out

    def wait(self, timeout: float | None = None) -> bool:
        return self.activity.wait(timeout)


class Publisher:
    def __init__(self) -> None:
        self.payloads: list[bytes] = []

    def put(self, payload: bytes) -> None:
        self.payloads.append(payload)


class FakeBus:
    def __init__(self) -> None:
        self.activity = threading.Event()
        self.alive = Inbox(self.activity)
        self.done = Inbox(self.activity)
        self.world = Publisher()
        self.config = SimpleNamespace(security=None)  # a plain bus: every fleet is admitted

    def watch_liveliness(self, key: str) -> Inbox:
        return self.alive

    def subscribe(self, key: str, channel: bool = False) -> Inbox:
        return self.done

    def publisher(self, key: str) -> Publisher:
        return self.world

    def interest(self, key: str) -> SimpleNamespace:
        return SimpleNamespace(any=False)  # no dashboard watching


class FakeBridge:
    """Plays the scripted views; records what the sim asks of SUMO."""

    def __init__(self, views: list[StepView]) -> None:
        self.views = list(views)
        self.calls: list[tuple[object, ...]] = []

    def step(self) -> StepView:
        return self.views.pop(0)

    def dimensions(self, vid: str) -> tuple[float, float]:
        return LENGTH_M, WIDTH_M

    def route(self, vid: str) -> tuple[str, ...]:
        return ("W", "E")

    def forget(self, vid: str) -> None:
        self.calls.append(("forget", vid))

    def take_control(self, vid: str) -> None:
        self.calls.append(("take_control", vid))

    def release_control(self, vid: str, hold_speed: float | None = None) -> None:
        self.calls.append(("release_control", vid, hold_speed))

    def move(self, ids: list[str], *arrays: object) -> None:
        self.calls.append(("move", tuple(ids)))


class FakeRecorder:
    def __init__(self) -> None:
        self.events: list[tuple[int, str, str, str]] = []
        self.steps: list[dict[str, object]] = []

    def event(self, step: int, t: float, vehicle: str, kind: str, detail: str = "") -> None:
        self.events.append((step, vehicle, kind, detail))

    def vehicles(self, columns: dict[str, list[object]]) -> None:
        pass

    def vehicle_rows(self, numbers: object, strings: object) -> None:
        pass

    def step(self, row: dict[str, object]) -> None:
        self.steps.append(row)


class FakeFleet:
    """Answers each world at once with its vehicles moved on at their speed."""

    def __init__(self, bus: FakeBus, name: str) -> None:
        self.bus, self.name = bus, name
        self.owned: set[str] = set()
        self.seen = 0

    def pump(self) -> int:
        if len(self.bus.world.payloads) == self.seen:
            return 0
        world = msg.decode(msg.World, self.bus.world.payloads[-1])
        self.seen = len(self.bus.world.payloads)
        for join in world.joined:
            (self.owned.add if join.fleet == self.name else self.owned.discard)(join.id)
        self.owned -= set(world.left)
        states = []
        for i, vid in enumerate(world.ids):
            if vid in self.owned:
                X = msg.floats(world.X, msg.N_STATE)[i].tolist()
                X[0] += X[3] * DT_S
                states.append(
                    msg.VehicleState(
                        schema=msg.SCHEMA, run=RUN, step=world.step, t=world.t + DT_S, id=vid,
                        fleet=self.name, X=X, U=[0.0, 0.0], udot=[0.0, 0.0], plan_revision=0,
                        reference=X[:2], error=[0.0, 0.0, 0.0], filter=msg.FilterStats(),
                        nr_us=0.0, qp_us=0.0,
                    )
                )  # fmt: skip
        done = done_of_states(RUN, world.step, world.t, self.name, states)
        self.bus.done.put(KEYS.fleet_done(self.name), msg.encode(done))
        return 1


def scenario() -> SimpleNamespace:
    return SimpleNamespace(
        plant=SimpleNamespace(lf=1.2, lr=1.6),
        automated_types=("cav",),
        run=SimpleNamespace(dt_sumo=DT_S),
        control_zone=SimpleNamespace(radius=RADIUS_M, release_distance=RELEASE_M),
        planner=SimpleNamespace(reference_to_front=FRONT_M, v_max=15.0),
        limits=SimpleNamespace(a_min=-6.0, a_max=3.0),
        envelope=SimpleNamespace(d_min=5.0),
    )


def view(k: int, lane: str, lane_pos: float, departed: bool = False) -> StepView:
    """Vehicle ``a`` heading east on ``lane`` with its front bumper at ``lane_pos``."""
    x0 = {"W_0": -100.0, "E_0": 5.0}[lane]
    a = SumoVehicle("a", "cav", x0 + lane_pos, 0.0, 90.0, SPEED_MPS, 0.0, lane, lane_pos)
    return StepView(k * DT_S, {"a": a}, ["a"] if departed else [], [], [])


def sim_node(
    views: list[StepView], fleets: tuple[str, ...]
) -> tuple[SimNode, FakeBus, FakeBridge, FakeRecorder]:
    bus, bridge, recorder = FakeBus(), FakeBridge(views), FakeRecorder()
    local = [FakeFleet(bus, name) for name in fleets]
    for name in fleets:
        bus.alive.put(KEYS.alive(name), True)
    fake_bus: Any = bus  # the fakes have only what the sim node uses
    fake_bridge: Any = bridge
    fake_recorder: Any = recorder
    fake_scenario: Any = scenario()
    node = SimNode(
        fake_bus, KEYS, fake_bridge, junction(), fake_scenario, fake_recorder,
        local_nodes=[f.pump for f in local], deadline=DEADLINE_S,
    )  # fmt: skip
    return node, bus, bridge, recorder


def test_a_step_joins_publishes_collects_and_writes_back() -> None:
    """Breaks if a join is not carried out in SUMO and the record, if the world does not
    name the vehicle's fleet, or if the fleet's answer does not reach SUMO."""
    node, bus, bridge, recorder = sim_node([view(0, "W_0", 50.0, departed=True)], ("fleet-1",))
    row = node.step()
    world = msg.decode(msg.World, bus.world.payloads[0])
    assert world.joined == [msg.Join("a", "W_0>E_0", "fleet-1")]
    assert msg.flags(world.controlled).tolist() == [True]
    assert bridge.calls == [("take_control", "a"), ("move", ("a",))]
    assert recorder.events == [
        (0, "", "fleet_up", "fleet-1"),
        (0, "a", "join", "W_0>E_0 -> fleet-1"),
    ]
    assert row["controlled"] == 1
    assert node.rejected.total == 0 and node.deadline_misses == 0


def test_a_vehicle_released_at_the_zone_end_keeps_its_speed() -> None:
    """Released at the end of the zone, SUMO drives the last metres at the speed the
    vehicle had. Resuming its own model instead, a released vehicle sped up at up to
    3 m/s^2 beside cars on the parallel lane (four_way_mixed seed 42, t = 298.4 s, 7 steps
    below 5 m; docs/cosim.md). Breaks if the release hands the vehicle back without its
    speed, or is not recorded as a leave."""
    past_zone = RELEASE_M + 60.0  # on the exit lane, beyond the release distance
    node, bus, bridge, recorder = sim_node(
        [view(0, "W_0", 50.0, departed=True), view(1, "E_0", past_zone)], ("fleet-1",)
    )
    node.step()
    node.step()
    assert ("release_control", "a", SPEED_MPS) in bridge.calls
    s = APPROACH_M + JUNCTION_M + past_zone - FRONT_M
    assert recorder.events[-1] == (1, "a", "leave", f"released at s = {s:.1f} m")
    assert msg.decode(msg.World, bus.world.payloads[1]).left == ["a"]


@pytest.mark.parametrize("second", [True, False])
def test_a_lost_fleets_vehicle_is_handed_over_or_falls_back_to_sumo(second: bool) -> None:
    """Breaks if a fleet going down between steps does not hand its vehicle to the live
    fleet in the next world, or, with none left, does not give it back to SUMO."""
    fleets = ("fleet-1", "fleet-2") if second else ("fleet-1",)
    node, bus, bridge, recorder = sim_node(
        [view(0, "W_0", 50.0, departed=True), view(1, "W_0", 50.8)], fleets
    )
    node.step()
    bus.alive.put(KEYS.alive("fleet-1"), False)
    node.step()
    world = msg.decode(msg.World, bus.world.payloads[1])
    if second:
        assert world.joined == [msg.Join("a", "W_0>E_0", "fleet-2")]
        assert recorder.events[-1] == (1, "a", "handover", "fleet-1 -> fleet-2 (fleet-1 gone)")
    else:
        assert world.left == ["a"] and msg.flags(world.controlled).tolist() == [False]
        assert ("release_control", "a", None) in bridge.calls
        assert recorder.events[-1] == (1, "a", "fallback_sumo", "fleet-1 gone; no live fleet")
    assert node.roster.pending == {}


def test_a_carried_state_row_keeps_the_plan_and_reports_no_filter_work() -> None:
    """Breaks if the stand-in row of a vehicle whose fleet missed a step (the sim's state
    row, codecs.STATE_COLUMNS) does not extrapolate X with U held, keep the last state's
    plan revision and reference (none: -1 and its own position), or reports filter
    activity, errors or compute times it does not have."""
    X0, U0 = np.array([1.0, 2.0, 0.0, 10.0, 0.0, 0.0]), np.array([0.5, 0.0])
    prev = np.arange(len(STATE_COLUMNS), dtype=float)
    node = SimpleNamespace(dt=DT_S, vehicles={"a": SimpleNamespace(state=prev)})
    row = dict(
        zip(STATE_COLUMNS, SimNode._carried(node, 5, 0.5, "a", X0, U0).tolist(), strict=True)
    )
    tol = 1e-12  # [m], [m/s]: constant acceleration along x, closed form
    assert row["vx"] == pytest.approx(10.0 + 0.5 * DT_S, abs=tol)
    assert row["x"] == pytest.approx(1.0 + 10.0 * DT_S + 0.5 * 0.5 * DT_S**2, abs=tol)
    assert (row["a"], row["delta"], row["jerk"], row["steer_rate"]) == (0.5, 0.0, 0.0, 0.0)
    assert (row["plan_revision"], row["ref_x"], row["ref_y"], row["step"]) == (
        prev[STATE["plan_revision"]], prev[STATE["ref_x"]], prev[STATE["ref_y"]], 5,
    )  # fmt: skip
    assert [row[c] for c in ("cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid")] == [0] * 4
    assert (row["cbf_barrier"], row["cbf_distance"]) == (math.inf, math.inf)
    assert all(math.isnan(row[c]) for c in ("err_pos", "err_lat", "err_lon", "nr_us", "qp_us"))
    node.vehicles["a"].state = None
    fresh = SimNode._carried(node, 5, 0.5, "a", X0, U0)
    assert fresh[STATE["plan_revision"]] == -1
    assert fresh[STATE["ref_x"]] == fresh[STATE["x"]] and fresh[STATE["ref_y"]] == 2.0
