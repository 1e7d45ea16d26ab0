"""The SUMO bridge with real SUMO: options that keep evidence, write-back, and a
SUMO-driven follower reacting to an automated (co-simulation driven) leader."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from cosim.report.run_folder import OUTPUT_FILES
from cosim.scenario.loader import SCENARIO_ROOT
from cosim.sumo import frames
from cosim.sumo.bridge import SumoBridge

NET = SCENARIO_ROOT / "four_way" / "four_way.net.xml"
DT_S = 0.1
CRUISE_MPS = 13.89
LEADER_DECEL = 4.0  # m/s^2, the automated leader's braking
LEAD_START_M = 80.0  # m along S2C_1, front bumper
FOLLOW_START_M = 30.0
BRAKE_AT_S = 3.0  # s after the start the leader brakes


def _lane_start(net: Path, lane_id: str) -> tuple[float, float]:
    """First point of a lane's shape in the network file (it runs straight north)."""
    lane = ET.parse(net).getroot().find(f".//lane[@id='{lane_id}']")
    assert lane is not None, lane_id
    x, y = lane.get("shape", "").split()[0].split(",")
    return float(x), float(y)


# where S2C_1 (the northbound inner lane) starts: read from the net, which netconvert
# rebuilds (x was 2.8 m with the median lane, 1.6 m on the ordinary road)
LANE_X_M, LANE_Y0_M = _lane_start(NET, "S2C_1")
FOLLOWER_BRAKES_MPS2 = -1.0  # the follower must decelerate at least this hard
FREE_FOLLOWER_ACCEL_MPS2 = -0.5  # ... and not at all while the leader cruises
POSITION_TOL_M = 0.05  # SUMO reports the placed pose back within this
ROUTES = """<routes>
    <vType id="automated" vClass="passenger" length="4.8" width="1.8" minGap="2.5"
           accel="3.0" decel="6.0" emergencyDecel="9.0" maxSpeed="20.0" sigma="0.0"/>
    <vType id="human" vClass="passenger" length="4.8" width="1.8" minGap="2.5"
           accel="2.6" decel="4.5" emergencyDecel="9.0" maxSpeed="20.0" sigma="0.0"
           tau="1.0" lcSpeedGain="0" lcKeepRight="0" lcStrategic="-1"/>
    <route id="S_N" edges="S2C C2N"/>
    <vehicle id="lead" type="automated" route="S_N" depart="0" departLane="1"
             departPos="{lead}" departSpeed="{v}"/>
    <vehicle id="follow" type="human" route="S_N" depart="0" departLane="1"
             departPos="{follow}" departSpeed="{v}"/>
</routes>
"""


def _scenario(tmp_path: Path) -> Path:
    (tmp_path / "r.rou.xml").write_text(
        ROUTES.format(lead=LEAD_START_M, follow=FOLLOW_START_M, v=CRUISE_MPS)
    )
    cfg = tmp_path / "r.sumocfg"
    cfg.write_text(
        f"""<configuration><input><net-file value="{NET}"/>
        <route-files value="{tmp_path / "r.rou.xml"}"/></input></configuration>"""
    )
    return cfg


def _drive(tmp_path: Path, brake: bool, steps: int = 120):
    """Leader placed by the bridge every step; returns per-step views and the leader's speeds."""
    out = tmp_path / ("brake" if brake else "cruise")
    bridge = SumoBridge(
        _scenario(tmp_path), out, DT_S, 1, ("automated",), output_files=OUTPUT_FILES
    )
    bridge.start()
    views, lead_speed = [], []
    s_front, v = LEAD_START_M, CRUISE_MPS
    try:
        first = bridge.step()
        assert set(first.departed) == {"lead", "follow"}
        bridge.take_control("lead")
        for k in range(steps):
            t = (k + 1) * DT_S
            if brake and t >= BRAKE_AT_S:
                v = max(0.0, v - LEADER_DECEL * DT_S)
            s_front += v * DT_S
            x, y, psi = LANE_X_M, LANE_Y0_M + s_front - 2.4, math.pi / 2
            xf, yf, ang = frames.reference_pose_to_sumo(x, y, psi, 2.4)
            bridge.move(["lead"], np.array([xf]), np.array([yf]), np.array([ang]), np.array([v]))
            view = bridge.step()
            views.append(view)
            lead_speed.append(v)
    finally:
        bridge.close()
    return views, np.array(lead_speed), out


@pytest.fixture(scope="module")
def braking_run(tmp_path_factory):
    return _drive(tmp_path_factory.mktemp("bridge"), brake=True, steps=200)


def test_sumo_places_the_automated_vehicle_where_the_fleet_says(braking_run) -> None:
    views, lead_speed, _ = braking_run
    s_front = LEAD_START_M
    for view, v in zip(views, lead_speed, strict=True):
        s_front += v * DT_S
        lead = view.vehicles["lead"]
        assert abs(lead.y_front - (LANE_Y0_M + s_front)) <= POSITION_TOL_M
        assert abs(lead.x_front - LANE_X_M) <= POSITION_TOL_M
        assert abs(lead.speed - v) <= POSITION_TOL_M


def test_sumo_driven_follower_brakes_behind_the_braking_automated_leader(
    braking_run, tmp_path
) -> None:
    views, lead_speed, _ = braking_run
    accel = np.array([v.vehicles["follow"].accel for v in views])
    t = DT_S * (1 + np.arange(len(views)))
    gap = np.array([v.vehicles["lead"].y_front - 4.8 - v.vehicles["follow"].y_front for v in views])
    assert accel[t < BRAKE_AT_S].min() >= FREE_FOLLOWER_ACCEL_MPS2  # no braking before
    assert accel[t >= BRAKE_AT_S].min() <= FOLLOWER_BRAKES_MPS2
    assert gap.min() > 0.0  # and it stops behind the leader, not in it
    assert views[-1].vehicles["follow"].speed < 0.1 and lead_speed[-1] == 0.0
    # control: with a cruising leader the same follower never brakes
    cruise_views, _, _ = _drive(tmp_path, brake=False, steps=60)
    cruise_accel = np.array([v.vehicles["follow"].accel for v in cruise_views])
    assert cruise_accel.min() >= FREE_FOLLOWER_ACCEL_MPS2


def test_sumo_writes_its_evidence_into_the_run_folder(braking_run) -> None:
    _, _, out = braking_run
    for name in ("tripinfo", "collision", "statistic", "log"):
        assert (out / OUTPUT_FILES[name]).is_file(), name
    stats = ET.parse(out / OUTPUT_FILES["statistic"]).getroot()
    assert stats.find("teleports").get("total") == "0"
    assert stats.find("safety").get("collisions") == "0"


def test_the_command_keeps_evidence_options(tmp_path) -> None:
    cmd = SumoBridge(
        _scenario(tmp_path), tmp_path, DT_S, 7, ("automated",), output_files=OUTPUT_FILES
    ).command()
    pairs = dict(zip(cmd[1::2], cmd[2::2], strict=False))
    assert pairs["--collision.check-junctions"] == "true"
    assert pairs["--collision.action"] == "warn"
    assert pairs["--time-to-teleport"] == "-1"
    assert pairs["--seed"] == "7"
    assert pairs["--step-length"] == repr(DT_S)


ABREAST_ROUTES = """<routes>
    <vType id="automated" vClass="passenger" length="4.8" width="1.8" minGap="2.5"
           accel="3.0" decel="6.0" emergencyDecel="9.0" maxSpeed="20.0" sigma="0.0"/>
    <route id="S_N" edges="S2C C2N"/>
    <vehicle id="a" type="automated" route="S_N" depart="1.0" departLane="1"
             departPos="base" departSpeed="max"/>
    <vehicle id="b" type="automated" route="S_N" depart="1.0" departLane="0"
             departPos="base" departSpeed="max"/>
</routes>
"""
GUARD_STEPS = 40  # 4 s: both are in


def _insert_two_abreast(tmp_path: Path, guarded: bool, clearance: float = 0.5):
    """Two vehicles due at the same time on the two lanes of one edge; SUMO drives them
    (the guard, if any, with the rule's ``clearance``). Returns each one's first step in
    the network and their centre distance then."""
    from cosim.sumo.departures import DepartureGuard

    folder = tmp_path / (f"guarded_{clearance:g}" if guarded else "sumo")
    folder.mkdir()
    (folder / "r.rou.xml").write_text(ABREAST_ROUTES)
    cfg = folder / "r.sumocfg"
    cfg.write_text(
        f"""<configuration><input><net-file value="{NET}"/>
        <route-files value="{folder / "r.rou.xml"}"/></input></configuration>"""
    )
    guard = (
        DepartureGuard(folder / "r.rou.xml", folder / "out", clearance=clearance)
        if guarded
        else None
    )
    bridge = SumoBridge(
        cfg, folder / "out", DT_S, 1, ("automated",), output_files=OUTPUT_FILES, departures=guard
    )
    bridge.start()
    first: dict[str, int] = {}
    distance_when_both = math.nan
    try:
        for k in range(GUARD_STEPS):
            view = bridge.step()
            for vid in view.vehicles:
                first.setdefault(vid, k)
            if len(view.vehicles) == 2 and math.isnan(distance_when_both):
                a, b = view.vehicles["a"], view.vehicles["b"]
                distance_when_both = math.hypot(a.x_front - b.x_front, a.y_front - b.y_front)
    finally:
        bridge.close()
    return first, distance_when_both, guard


def test_sumo_alone_inserts_two_vehicles_abreast(tmp_path) -> None:
    first, distance, _ = _insert_two_abreast(tmp_path, guarded=False)
    assert first["a"] == first["b"]  # the same step, side by side on lanes 3.2 m apart
    assert distance == pytest.approx(3.2, abs=POSITION_TOL_M)


def test_the_guard_lets_two_departures_in_side_by_side(tmp_path) -> None:
    """Lanes 3.2 m apart are beside each other under the relation rule (1.8 + 0.5 m
    corridor): the guard inserts both in the same step, as SUMO does, and holds nobody."""
    first, distance, guard = _insert_two_abreast(tmp_path, guarded=True)
    assert first["a"] == first["b"]
    assert distance == pytest.approx(3.2, abs=POSITION_TOL_M)
    assert guard.held_s == {}


NARROW_CLEARANCE_M = 1.6  # corridor 1.8 + 1.6 = 3.4 m: the 3.2 m lanes as if too narrow


def test_the_guard_holds_a_departure_beside_a_vehicle_until_it_is_clear(tmp_path) -> None:
    """Inside the corridor (lanes closer than width + clearance) the two would follow each
    other: the guard holds the second until the abreast offset is clear."""
    first, distance, guard = _insert_two_abreast(
        tmp_path, guarded=True, clearance=NARROW_CLEARANCE_M
    )
    assert set(first) == {"a", "b"} and first["b"] > first["a"]
    assert distance >= 5.0  # the d_min of the guard's defaults
    assert guard.held_s["b"] > 0 and "a" not in guard.held_s


RELEASE_SPEED_MPS = 8.0  # the automated leader's speed when the sim hands it back
HOLD_TOL_MPS = 0.05  # SUMO keeps the held speed within this
RESUMED_GAIN_MPS = 1.0  # resuming SUMO's own model, it speeds up by more than this in 2 s


def _release(tmp_path: Path, hold: bool) -> np.ndarray:
    """Place the leader at RELEASE_SPEED_MPS for 1 s, release it, return its speeds for 2 s."""
    bridge = SumoBridge(
        _scenario(tmp_path),
        tmp_path / f"release_{hold}",
        DT_S,
        1,
        ("automated",),
        output_files=OUTPUT_FILES,
    )
    bridge.start()
    s_front, speeds = LEAD_START_M, []
    try:
        bridge.step()
        bridge.take_control("lead")
        for _ in range(10):
            s_front += RELEASE_SPEED_MPS * DT_S
            xf, yf, ang = frames.reference_pose_to_sumo(
                LANE_X_M, LANE_Y0_M + s_front - 2.4, math.pi / 2, 2.4
            )
            bridge.move(
                ["lead"], np.array([xf]), np.array([yf]), np.array([ang]),
                np.array([RELEASE_SPEED_MPS]),
            )  # fmt: skip
            bridge.step()
        bridge.release_control("lead", hold_speed=RELEASE_SPEED_MPS if hold else None)
        for _ in range(20):
            speeds.append(bridge.step().vehicles["lead"].speed)
    finally:
        bridge.close()
    return np.array(speeds)


def test_a_vehicle_released_with_a_held_speed_keeps_it(tmp_path) -> None:
    held = _release(tmp_path, hold=True)
    assert np.abs(held - RELEASE_SPEED_MPS).max() <= HOLD_TOL_MPS
    # control: handed back without it, SUMO's model accelerates towards the limit
    resumed = _release(tmp_path, hold=False)
    assert resumed[-1] >= RELEASE_SPEED_MPS + RESUMED_GAIN_MPS


QUEUE_ROUTES = """<routes>
    <vType id="automated" vClass="passenger" length="4.8" width="1.8" minGap="2.5"
           accel="3.0" decel="6.0" sigma="0.0"/>
    <route id="S_N" edges="S2C C2N"/>
    <route id="N" edges="C2N"/>
    <vehicle id="follow" type="automated" route="S_N" depart="0" departLane="1"
             departPos="{follow}" departSpeed="0"/>
    <vehicle id="lead" type="automated" route="S_N" depart="0" departLane="1"
             departPos="{lead}" departSpeed="0"/>
    <vehicle id="beyond" type="automated" route="N" depart="0" departLane="1"
             departPos="{beyond}" departSpeed="0"/>
</routes>
"""
QUEUE_GAP_M = 15.0  # front to front, on S2C
BEYOND_M = 5.0  # the car past the junction: front bumper on C2N
LEADER_REACH_M = 60.0  # the watchdog's (cosim.runtime.watchdog.LEADER_REACH_M)
SHORT_REACH_M = 5.0  # shorter than either gap


def test_leaders_are_the_cars_ahead_on_the_route_across_the_junction(tmp_path) -> None:
    """The watchdog's wait graph (SumoBridge.leaders): a car's leader on its lane, the
    lane's first car's leader the car past the junction on its route, none beyond the
    reach asked for, "" for a vehicle SUMO does not know."""
    length = float(
        ET.parse(NET).getroot().find(".//lane[@id='S2C_1']").get("length")  # type: ignore[union-attr]
    )
    lead = length - 2.0
    (tmp_path / "r.rou.xml").write_text(
        QUEUE_ROUTES.format(follow=lead - QUEUE_GAP_M, lead=lead, beyond=BEYOND_M)
    )
    cfg = tmp_path / "r.sumocfg"
    cfg.write_text(
        f"""<configuration><input><net-file value="{NET}"/>
        <route-files value="{tmp_path / "r.rou.xml"}"/></input></configuration>"""
    )
    bridge = SumoBridge(cfg, tmp_path / "out", DT_S, 1, ("automated",), output_files=OUTPUT_FILES)
    bridge.start()
    try:
        assert set(bridge.step().departed) == {"follow", "lead", "beyond"}
        ids = ["follow", "lead", "beyond", "nobody"]
        assert bridge.leaders(ids, LEADER_REACH_M) == {
            "follow": "lead",
            "lead": "beyond",
            "beyond": "",
            "nobody": "",
        }
        assert bridge.leaders(["follow", "lead"], SHORT_REACH_M) == {"follow": "", "lead": ""}
    finally:
        bridge.close()
