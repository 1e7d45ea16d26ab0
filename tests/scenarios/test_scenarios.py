"""Scenario folders: files present, scenario.toml schema, SUMO runs clean for 300 s.

The generated demand itself (headways, counts, split) is checked in test_demand.py.
"""

from __future__ import annotations

import itertools
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import read_junction
from planner.parameters import PlannerParams
from tracker.bicycle import jacobians

ROOT = Path(__file__).resolve().parents[2] / "sumo_scenarios"
SCENARIOS = ["four_way", "four_way_mixed", "four_way_dense"]
DISTRICTS = ["grid3x3", "grid3x3_mixed", "corridor3", "osm_district"]
TABLES = {
    "files",
    "run",
    "vehicles",
    "control_zone",
    "planner",
    "tracker",
    "cbf",
    "plant",
    "predictor",
    "limits",
}
EULER_SPEEDS_MPS = np.linspace(0.05, 30.0, 600)  # standstill to motorway, the blend inside
EULER_RADIUS_TOL = 1e-12  # the integrator modes have a spectral radius of exactly 1
DEMAND_REL_TOL = 0.15  # inserted vehicles vs nominal demand over 300 s
H_MIN = 1.5  # s, minimum time between two insertions on one lane (none across lanes)
INSERT_TOL = 1e-6  # s, float parsing of the tripinfo depart attribute
AUTOMATED_VTYPE = {
    "id": "automated",
    "vClass": "passenger",
    "length": "4.8",
    "width": "1.8",
    "minGap": "2.5",
    "accel": "3.0",
    "decel": "6.0",
    "emergencyDecel": "9.0",
    "maxSpeed": "20.0",
    "sigma": "0.0",
    "speedFactor": "1.0",
    "speedDev": "0.0",
    "tau": "1.0",
    "carFollowModel": "Krauss",
    "lcStrategic": "1.0",
    "lcSpeedGain": "0.0",
    "lcKeepRight": "0.0",
    "color": "0,170,255",
}
HUMAN_VTYPE = {
    "id": "human",
    "vClass": "passenger",
    "length": "4.8",
    "width": "1.8",
    "minGap": "2.5",
    "accel": "2.6",
    "decel": "4.5",
    "emergencyDecel": "9.0",
    "maxSpeed": "20.0",
    "sigma": "0.5",
    "speedFactor": "1.0",
    "speedDev": "0.1",
    "tau": "1.0",
    "carFollowModel": "Krauss",
    "color": "255,140,0",
    # does not wait at its stop line for a vehicle with right of way at <= 2 m/s
    # (docs/scenarios.md "Stop-line waits")
    "jmIgnoreFoeProb": "1.0",
    "jmIgnoreFoeSpeed": "2.0",
}
ROUTES = {
    f"{a}_{b}": f"{a}2C C2{b}"
    for a, turns in {"S": "WNE", "N": "ESW", "E": "SWN", "W": "NES"}.items()
    for b in turns
}


def _config(name):
    with (ROOT / name / "scenario.toml").open("rb") as handle:
        return tomllib.load(handle)


@pytest.mark.parametrize("name", SCENARIOS)
def test_folder_shape_and_schema(name):
    config = _config(name)
    assert config["schema"] == "scenario/1" and config["name"] == name
    assert set(config) - {"schema", "name", "description"} == TABLES
    for key in ("sumocfg", "net", "routes"):
        assert (ROOT / name / config["files"][key]).is_file()
    for suffix in (".nod.xml", ".edg.xml", ".con.xml", ".netccfg"):
        assert (ROOT / name / f"{name}{suffix}").is_file()
    PlannerParams(**config["planner"])
    assert config["run"]["dt_sumo"] == 0.1 and config["run"]["dt_ctrl"] == 0.01
    assert config["cbf"]["d_min"] == 5.0


def test_all_scenarios_share_one_key_set():
    def keys(table, prefix=""):
        out = set()
        for key, value in table.items():
            out |= keys(value, f"{prefix}{key}.") if isinstance(value, dict) else {prefix + key}
        return out

    reference = keys(_config(SCENARIOS[0]))
    for name in SCENARIOS[1:]:
        assert keys(_config(name)) == reference


@pytest.mark.parametrize("name", SCENARIOS + DISTRICTS)
def test_predictor_step_is_inside_the_euler_stability_bound(name):
    """The shipped predictor step (0.02 s in the four_way family and the districts,
    docs/tracker.md "Predictor step") keeps the predictor's Euler map stable at every
    speed: a step past the bound (about 0.03 s for the default car,
    tests/tracker/test_predictor_step.py) would amplify the stiff lateral modes just
    above the low-speed blend."""
    sc = load_scenario(name)
    h = sc.tracker.horizon / sc.tracker.n_predictor_steps
    worst = 0.0
    for vx in EULER_SPEEDS_MPS:
        for delta in (0.0, 0.3):
            A, _ = jacobians(
                np.array([0.0, 0.0, 0.0, vx, 0.0, 0.0]), np.array([0.0, delta]), sc.predictor
            )
            worst = max(worst, float(np.max(np.abs(np.linalg.eigvals(np.eye(6) + h * A)))))
    assert worst <= 1.0 + EULER_RADIUS_TOL, (name, h, worst)


@pytest.mark.parametrize("name", SCENARIOS)
def test_automated_type_matches_the_tracker_vehicle(name):
    routes = ET.parse(ROOT / name / f"{name}.rou.xml").getroot()
    types = {v.get("id"): v for v in routes.iter("vType")}
    automated = types["automated"]
    assert (automated.get("vClass"), automated.get("length"), automated.get("width")) == (
        "passenger",
        "4.8",
        "1.8",
    )
    assert set(_config(name)["vehicles"]["automated_types"]) <= set(types)


@pytest.mark.parametrize("name", SCENARIOS)
def test_vtypes_and_routes_are_unchanged(name):
    routes = ET.parse(ROOT / name / f"{name}.rou.xml").getroot()
    types = {v.get("id"): v.attrib for v in routes.iter("vType")}
    expected = {"automated": AUTOMATED_VTYPE}
    distributions = {d.get("id"): d.attrib for d in routes.iter("vTypeDistribution")}
    if name == "four_way_mixed":
        expected["human"] = HUMAN_VTYPE
        assert distributions == {
            "mixed": {"id": "mixed", "vTypes": "automated human", "probabilities": "0.7 0.3"}
        }
    else:
        assert distributions == {}
    assert types == expected
    assert {r.get("id"): r.get("edges") for r in routes.iter("route")} == ROUTES


@pytest.mark.parametrize("name", SCENARIOS)
def test_network_has_sixteen_movements(name):
    geometry = read_junction(ROOT / name / f"{name}.net.xml", "C")
    assert len(geometry.movements) == 16 and len(geometry.conflicts) > 0


@pytest.mark.parametrize(
    ("name", "veh_per_hour"),
    [("four_way", 1000), ("four_way_mixed", 1000), ("four_way_dense", 2000)],
)
def test_sumo_alone_runs_300_s_without_collisions_or_teleports(tmp_path, name, veh_per_hour):
    sumo = Path(sys.executable).parent / "sumo"
    statistics = tmp_path / "statistics.xml"
    trips = tmp_path / "tripinfo.xml"
    positions = tmp_path / "fcd.xml"
    done = subprocess.run(
        [
            str(sumo),
            "-c",
            str(ROOT / name / f"{name}.sumocfg"),
            "--end",
            "300",
            "--time-to-teleport",
            "300",
            "--statistic-output",
            str(statistics),
            "--tripinfo-output",
            str(trips),
            "--tripinfo-output.write-unfinished",
            "--fcd-output",
            str(positions),
        ],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    root = ET.parse(statistics).getroot()
    assert int(root.find("teleports").get("total")) == 0
    assert int(root.find("safety").get("collisions")) == 0
    inserted = int(root.find("vehicles").get("inserted"))
    assert inserted == pytest.approx(veh_per_hour * 300 / 3600, rel=DEMAND_REL_TOL)
    # as planned: no insertion delayed, so two insertions on one lane are >= H_MIN apart;
    # across the two lanes of an approach SUMO inserts side by side
    assert float(root.find("vehicleTripStatistics").get("totalDepartDelay")) == 0.0
    inserted_at: dict[str, list[float]] = {}
    for trip in ET.parse(trips).getroot().iter("tripinfo"):
        inserted_at.setdefault(trip.get("departLane"), []).append(float(trip.get("depart")))
    assert sum(len(t) for t in inserted_at.values()) == inserted
    for lane, times in inserted_at.items():
        times.sort()
        gaps = [b - a for a, b in itertools.pairwise(times)]
        assert min(gaps) >= H_MIN - INSERT_TOL, lane
    abreast = 0
    for approach in "NSEW":
        both = sorted(
            inserted_at.get(f"{approach}2C_0", []) + inserted_at.get(f"{approach}2C_1", [])
        )
        abreast += sum(b - a < H_MIN for a, b in itertools.pairwise(both))
    assert abreast > 0
    lanes = {v.get("lane") for v in ET.parse(positions).getroot().iter("vehicle")}
    assert lanes and all(lane.startswith(":") or lane[-2:] in ("_0", "_1") for lane in lanes)


@pytest.mark.parametrize("name", DISTRICTS)
def test_districts_ship_the_measured_step_settings(name):
    """The districts' step settings, each measured on the grid before it shipped
    (docs/measured.md, "The district's settings"): the predictor step of the four_way
    files and SUMO's SSM device off (the safety rule is computed from the record,
    tests/cosim/test_ssm_switch.py); the slot search's check cap stays off (on the grid
    it raised the delay and did not cut the step's tail)."""
    sc = load_scenario(name)
    assert sc.tracker.predictor_step == load_scenario("four_way").tracker.predictor_step
    assert sc.run.ssm_device is False
    assert sc.planner.search_checks == 0
