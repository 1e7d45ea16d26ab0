"""``cosim check`` and ``cosim init`` on a user's folder: broken folders exit 2 with a message
naming the file and the element; a folder of SUMO files alone passes (docs/your_network.md)."""

from __future__ import annotations

import re
import shutil
import subprocess
import tomllib
from pathlib import Path

import numpy as np
import pytest

from cosim.cli.main import main
from cosim.runtime.junctions import scenario_junction
from cosim.runtime.preflight import run_wide
from cosim.scenario.loader import load_scenario
from planner.routes import build_route
from tests.cosim import netlib

EXIT_OK, EXIT_BAD_INPUT = 0, 2


@pytest.fixture(scope="module")
def good(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A T-junction on ordinary roads: SUMO files only, flows with departLane="best"."""
    return netlib.t_junction(tmp_path_factory.mktemp("good") / "t", "priority")


@pytest.fixture
def user(good: Path, tmp_path: Path) -> Path:
    """A writable copy of the good folder."""
    return Path(shutil.copytree(good, tmp_path / "mine"))


def check(folder: Path, capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    code = main(["check", str(folder)])
    captured = capsys.readouterr()
    return code, captured.err + captured.out


def assert_names(text: str, *parts: str) -> None:
    for part in parts:
        assert part in text, f"{part!r} not in {text!r}"


def test_sumo_files_alone_pass(user: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, text = check(user, capsys)
    assert code == EXIT_OK, text
    assert_names(text, "junction C", "t.net.xml", "t.rou.xml", "ok")


def test_a_toml_naming_only_the_files_passes(user: Path, capsys) -> None:
    (user / "scenario.toml").write_text(
        '[files]\nnet = "t.net.xml"\nroutes = "t.rou.xml"\nsumocfg = ""\n', encoding="utf-8"
    )
    code, text = check(user, capsys)
    assert code == EXIT_OK, text
    scenario = load_scenario(user)
    assert "run.seed" in scenario.defaulted and "control_zone.junction" in scenario.defaulted
    assert scenario.envelope.inconsistencies() == []  # the defaults pass the cross-table check


def test_missing_file(user: Path, capsys) -> None:
    (user / "scenario.toml").write_text('[files]\nroutes = "nope.rou.xml"\n', encoding="utf-8")
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "scenario.toml", "files.routes", "'nope.rou.xml'", "no such file")


def test_no_sumo_files(tmp_path: Path, capsys) -> None:
    code, text = check(tmp_path, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, str(tmp_path), ".net.xml", "expected a folder of SUMO files")


@pytest.mark.parametrize("name", ["t.net.xml", "t.rou.xml"])
def test_bad_xml(user: Path, name: str, capsys) -> None:
    (user / name).write_text("<routes><vType id='automated'></routes>", encoding="utf-8")
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, str(user / name), "XML error", "line 1")


def test_no_automated_type(user: Path, capsys) -> None:
    routes = user / "t.rou.xml"
    routes.write_text(
        routes.read_text()
        .replace('id="automated"', 'id="car"')
        .replace('type="automated"', 'type="car"'),
        encoding="utf-8",
    )
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "vehicles.automated_types", "'automated'", "t.rou.xml", "car")


def test_unreachable_named_route(user: Path, capsys) -> None:
    # no turnarounds in netlib's networks: W2C C2W is a U-turn that does not exist
    (user / "t.rou.xml").write_text(
        f"<routes>{netlib.AUTOMATED}<route id='back' edges='W2C C2W'/>"
        "<vehicle id='v0' type='automated' route='back' depart='0'/></routes>",
        encoding="utf-8",
    )
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "t.rou.xml", "<route id='back'>", "no connection from 'W2C' to 'C2W'")


def test_unreachable_trip(user: Path, capsys) -> None:
    netlib.write_flows(user, "t", [("W", "W")])
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "t.rou.xml", "duarouter", "W2C", "C2W")


def test_depart_lane_beyond_the_edge(user: Path, capsys) -> None:
    netlib.write_flows(user, "t", [("W", "E")], depart_lane="3")
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "<vehicle id='W_E.0'>", "departLane = '3'", "edge 'W2C' has 1")


def test_one_lane_roads_without_a_median_pass(tmp_path: Path, capsys) -> None:
    """Opposing lanes 3.2 m apart are beside each other under the relation rule (footprints
    1.4 m apart): an ordinary one-lane road passes the check (the any-pair rule refused it)."""
    folder = netlib.t_junction(tmp_path / "nomedian", "unregulated")
    code, text = check(folder, capsys)
    assert code == 0, text


def test_opposing_lanes_too_close(tmp_path: Path, capsys) -> None:
    """2.0 m lanes: opposing cars pass 0.2 m apart, inside width + lateral_clearance."""
    folder = netlib.t_junction(tmp_path / "narrow", "unregulated", lane_width=2.0)
    code, text = check(folder, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(
        text,
        "t.net.xml",
        "<edge id='W2C'> and <edge id='C2W'>",
        "2.00 m apart",
        "safety.lateral_clearance",
    )


def test_approach_too_short_to_stop(tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.setattr(netlib, "ARM_M", 40.0)
    folder = netlib.t_junction(tmp_path / "short", "priority")
    code, text = check(folder, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "t.net.xml", "<lane id='W2C_0'>", "length", "cannot hold it")


def test_no_internal_links(tmp_path: Path, capsys) -> None:
    netlib.write_network(
        tmp_path / "noint",
        "t",
        "priority",
        netlib.T_ARMS,
        extra_options=("--no-internal-links", "true"),
    )
    netlib.write_flows(tmp_path / "noint", "t", netlib.T_MOVES)
    code, text = check(tmp_path / "noint", capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(text, "t.net.xml", "has no internal lane", "--no-internal-links")


def test_unknown_junction_and_every_error_together(user: Path, capsys) -> None:
    (user / "scenario.toml").write_text(
        '[control_zone]\njunction = "X"\n[run]\nseed = "one"\nsed = 1\n', encoding="utf-8"
    )
    code, text = check(user, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(
        text, "control_zone.junction = 'X'", "C (priority, 3 roads)", "run.seed = 'one'", "run.sed"
    )
    assert text.count(str(user / "scenario.toml")) >= 3


def test_several_junctions_need_a_choice(tmp_path: Path, capsys) -> None:
    folder = netlib.t_junction(tmp_path / "two", "priority")
    nodes = folder / "t.nod.xml"
    # a second T-junction D on the east arm
    text = nodes.read_text().replace(
        "</nodes>",
        '  <node id="D" x="100" y="0" type="priority"/>\n'
        '  <node id="DS" x="100" y="-200" type="dead_end"/>\n</nodes>',
    )
    nodes.write_text(text, encoding="utf-8")
    edges = folder / "t.edg.xml"
    e = edges.read_text()
    e = e.replace('from="E" to="C"', 'from="D" to="C"').replace(
        'from="C" to="E"', 'from="C" to="D"'
    )
    e = e.replace(
        "</edges>",
        '  <edge id="E2D" from="E" to="D" numLanes="1" speed="13.89"/>\n'
        '  <edge id="D2E" from="D" to="E" numLanes="1" speed="13.89"/>\n'
        '  <edge id="DS2D" from="DS" to="D" numLanes="1" speed="13.89"/>\n'
        '  <edge id="D2DS" from="D" to="DS" numLanes="1" speed="13.89"/>\n</edges>',
    )
    edges.write_text(e, encoding="utf-8")
    subprocess.run(
        [
            str(netlib.netconvert_binary()),
            "-n",
            "t.nod.xml",
            "-e",
            "t.edg.xml",
            "-o",
            "t.net.xml",
            "--no-turnarounds",
            "true",
        ],
        cwd=folder,
        check=True,
        capture_output=True,
    )
    code, text = check(folder, capsys)
    assert code == EXIT_BAD_INPUT
    assert_names(
        text, "control_zone.junction: missing key", "C (priority", "D (priority", "cosim init"
    )


def test_init_writes_a_commented_scenario_that_loads(user: Path, capsys) -> None:
    assert main(["init", str(user)]) == EXIT_OK
    text = (user / "scenario.toml").read_text(encoding="utf-8")
    assert_names(text, 'junction = "C"', "C (priority, 3 roads)", 'net = "t.net.xml"', "# [cbf]")
    document = tomllib.loads(text)
    assert set(document) == {"schema", "name", "description", "files", "vehicles", "control_zone"}
    before = load_scenario(user)
    assert before.control_zone.junction == "C"
    # every default uncommented: still one table each, and the same scenario
    uncommented = re.sub(r"(?m)^# ((?:\[|[A-Za-z_][A-Za-z0-9_]* = ).*)$", r"\1", text)
    (user / "scenario.toml").write_text(uncommented, encoding="utf-8")
    after = load_scenario(user)
    assert after.defaulted == () and after.resolved() == before.resolved()
    assert main(["init", str(user)]) == EXIT_BAD_INPUT  # no overwrite without --force
    capsys.readouterr()


STEERABLE_1_PER_M = 0.195  # tan(0.5 rad) / 2.8 m: the default vehicle's sharpest turn
SCENARIOS = Path(__file__).resolve().parents[2] / "sumo_scenarios"


def test_turns_sharper_than_the_vehicle_steers_are_a_warning(tmp_path: Path, capsys) -> None:
    """The skewed four-way with its 1.2 m median: the right turns through its 65-degree
    corners bend at 0.41 1/m, twice what the vehicle steers, but running wide they reach
    no other path or queue: a warning naming them (the run goes on, exit 0); a larger
    limits.delta_max gets none, nor does the shipped four_way (0.10 1/m at most)."""
    skewed = tmp_path / "skewed"
    netlib.write_network(skewed, "x", "priority", netlib.SKEWED_ARMS, median=True)
    netlib.write_flows(skewed, "x", netlib.FOUR_MOVES, veh_per_hour=60.0)
    code, text = check(skewed, capsys)
    assert code == EXIT_OK, text
    (line,) = [x for x in text.splitlines() if "sharply than the vehicle steers" in x]
    assert line.startswith("cosim check: warning: junction C: 4 movement(s)")
    assert f"= {STEERABLE_1_PER_M:.3f} 1/m" in line
    assert_names(line, "E2C_0>C2N_0 0.408 1/m", "W2C_0>C2S_0 0.408 1/m", "N2C_0>C2E_0")
    (skewed / "scenario.toml").write_text("[limits]\ndelta_max = 0.9\n", encoding="utf-8")
    code, text = check(skewed, capsys)
    assert code == EXIT_OK and "steers" not in text, text
    code, text = check(SCENARIOS / "four_way", capsys)
    assert code == EXIT_OK and "steers" not in text, text


def test_a_turn_that_runs_wide_into_the_opposing_lane_is_refused(tmp_path: Path, capsys) -> None:
    """Issue 17. The skewed four-way on ordinary roads (no median): on main 0e0237f the
    right turn E2C_0>C2N_0 (0.41 1/m; the vehicle steers 0.195) ran wide onto C2N and its
    footprint overlapped the five cars coming down N2C beside it (116 footprint overlaps,
    5 beside episodes, the automated car responsible; docs/your_network.md). The check now
    says so before the run: an error per such turn naming it, its curvature, the limit, the
    run-wide, what it reaches and what to do; exit 2. The left turns (0.33 1/m) run wide
    into nothing and stay a warning."""
    skewed = netlib.NETWORKS["skewed_four_way"](tmp_path / "skewed")
    code, text = check(skewed, capsys)
    assert code == EXIT_BAD_INPUT, text
    errors = [x for x in text.splitlines() if x.startswith("cosim check: error:")]
    assert len(errors) == 2, text
    east, west = sorted(errors)
    assert_names(
        east,
        "junction C: movement E2C_0>C2N_0 (from lane E2C_0 to lane C2N_0) bends at 0.408 1/m",
        f"= {STEERABLE_1_PER_M:.3f} 1/m",
        "runs an estimated 2.1 m wide of its path",
        "lane N2C_0, where cars queue for the junction (overlaps it by",
        "which the rule relates as beside it",
        "safety.lateral_clearance = 0.5 m",
        "the rule cannot be met on this geometry",
        "a larger junction corner radius, a median or wider lanes",
        "larger steering limit (limits.delta_max)",
    )
    assert_names(west, "movement W2C_0>C2S_0", "lane S2C_0, where cars queue")
    (warning,) = [x for x in text.splitlines() if "movement(s) bend more sharply" in x]
    assert_names(warning, "2 movement(s)", "N2C_0>C2E_0 0.329 1/m", "S2C_0>C2W_0 0.329 1/m")
    assert "the run would not start" in text


RUN_WIDE_MEASURED_M = 1.91  # E_N.0's peak lateral error, filter off (docs/your_network.md)
RUN_WIDE_TOLERANCE_M = 0.3  # the estimate has no tracker dynamics: 2.09 m against 1.91 m


def test_the_run_wide_estimate_matches_the_tracker(tmp_path: Path) -> None:
    """run_wide on the skewed four-way's right turn against the tracker's measured peak
    (``cosim run <skewed> --until 45 --no-cbf``, seed 42: E_N.0 1.91 m off its path at
    t = 23.0 s, steering at its limit since 17.5 s); on a path the car can steer, the
    estimate is the path itself."""
    skewed = netlib.NETWORKS["skewed_four_way"](tmp_path / "skewed")
    scenario = load_scenario(skewed)
    geometry = scenario_junction(scenario, "C")
    routes = {m.id: build_route(m, geometry, scenario.planner) for m in geometry.movements}
    turn = routes["E2C_0>C2N_0"]
    wide, points, headings = run_wide(turn.path, turn.entry - 10.0, turn.exit + 20.0, 0.195)
    assert abs(wide - RUN_WIDE_MEASURED_M) < RUN_WIDE_TOLERANCE_M, wide
    assert points.shape == headings.shape and np.allclose(np.hypot(*headings.T), 1.0)
    wide, _, _ = run_wide(turn.path, turn.entry - 10.0, turn.exit + 20.0, 0.45)
    assert wide < 0.01, wide  # 0.45 1/m steers the 0.41 1/m turn


def test_the_users_networks_and_the_shipped_scenarios_pass(tmp_path: Path, capsys) -> None:
    """No run-wide error on what runs: every netlib network that
    tests/cosim/test_your_network.py runs (the skewed four-way with its median) and every
    shipped scenario, the district ones among them."""
    folders = [
        netlib.NETWORKS[name](tmp_path / name)
        for name in sorted(netlib.NETWORKS)
        if name != "skewed_four_way"
    ]
    median = tmp_path / "skewed_median"
    netlib.write_network(median, "x", "priority", netlib.SKEWED_ARMS, median=True)
    netlib.write_flows(median, "x", netlib.FOUR_MOVES, veh_per_hour=60.0)
    folders.append(median)
    folders += sorted(p for p in SCENARIOS.iterdir() if (p / "scenario.toml").is_file())
    assert len(folders) >= 8 + 7, folders
    for folder in folders:
        code, text = check(folder, capsys)
        assert code == EXIT_OK and "error" not in text, (folder, text)


def test_obeying_a_light_needs_a_fixed_time_programme(tmp_path: Path, capsys) -> None:
    """control_zone.traffic_light = "obey" on netconvert's default (static) programme
    passes; on an actuated one (netconvert --tls.default-type actuated) it is an error
    naming the tlLogic, its type and what is expected; "off" takes either."""
    obey = '[control_zone]\ntraffic_light = "obey"\n'
    static = netlib.four_way(tmp_path / "static", "traffic_light")
    (static / "scenario.toml").write_text(obey, encoding="utf-8")
    code, text = check(static, capsys)
    assert code == EXIT_OK, text
    actuated = tmp_path / "actuated"
    netlib.write_network(
        actuated, "x", "traffic_light", netlib.FOUR_ARMS,
        extra_options=("--tls.default-type", "actuated"),
    )  # fmt: skip
    netlib.write_flows(actuated, "x", netlib.FOUR_MOVES)
    (actuated / "scenario.toml").write_text(obey, encoding="utf-8")
    code, text = check(actuated, capsys)
    assert code == EXIT_BAD_INPUT, text
    assert_names(text, "x.net.xml: <tlLogic id='C'", "type = 'actuated'", "expected 'static'")
    (actuated / "scenario.toml").write_text('[control_zone]\ntraffic_light = "off"\n')
    code, text = check(actuated, capsys)
    assert code == EXIT_OK, text
