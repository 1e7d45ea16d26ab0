"""``cosim baseline``: SUMO's own junction control on the scenario's demand, against the
co-simulation, on one cohort (real SUMO and netconvert; short runs)."""

from __future__ import annotations

import json
import shutil
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
import pytest

from cosim.cli.main import main
from cosim.report.netgeom import read_junction_lanes
from cosim.report.traffic import (
    Trip,
    cohort_traffic,
    free_flow_to_junction,
    junction_use,
    per_junction_traffic,
)
from cosim.runtime.baseline import run_alone_column
from cosim.scenario.demand import check_demand, with_demand
from cosim.scenario.loader import load_scenario
from cosim.sumo.baseline import derive_network, signal_programs
from sumo_scenarios import demand as generator

EXIT_OK, EXIT_BAD_INPUT = 0, 2
RUN_S = 60.0  # simulated seconds of the SUMO-alone runs
TRIPINFO_TOL_S = 0.011  # tripinfo times are written to 0.01 s
FIGURE_TOL = 1e-9  # the same numbers summed in another order
DEMAND_COUNT_TOL = 0.05  # relative: vehicles in an hour of generated demand
FOUR_WAY_APPROACH_S = 231.6 / 13.89  # the approach edge's length [m] over its speed limit
FREE_FLOW_TOL_S = 0.01  # the net's lane lengths are written to 0.01 m


def _junction_type(net: Path, junction: str) -> str | None:
    for el in ET.parse(net).getroot().iter("junction"):
        if el.get("id") == junction:
            return el.get("type")
    return None


@pytest.mark.parametrize("controller", ["static", "actuated"])
def test_a_derived_network_has_a_traffic_light_of_the_asked_type(tmp_path, controller) -> None:
    scenario = load_scenario("four_way")
    net = derive_network(scenario.files.net, "C", controller, tmp_path)
    assert net.parent == tmp_path
    programs = signal_programs(net)
    assert [(p["id"], p["type"]) for p in programs] == [("C", controller)]
    assert _junction_type(net, "C") == "traffic_light"
    phases = programs[0]["phases"]
    if controller == "actuated":  # SUMO's actuation needs phase bounds
        assert all("minDur" in p and "maxDur" in p for p in phases if "G" in p["state"])


def test_the_priority_network_is_the_one_the_sources_build(tmp_path) -> None:
    """netconvert of the scenario's netccfg gives back the shipped network's junction."""
    scenario = load_scenario("four_way")
    net = derive_network(scenario.files.net, "C", "priority", tmp_path)
    assert signal_programs(net) == []
    assert _junction_type(net, "C") == _junction_type(scenario.files.net, "C") == "priority"


def _tripinfo(path: Path) -> dict[str, dict[str, str]]:
    return {el.get("id", ""): el.attrib for el in ET.parse(path).getroot().iter("tripinfo")}


def _scheduled(routes: Path) -> dict[str, float]:
    root = ET.parse(routes).getroot()
    return {el.get("id", ""): float(el.get("depart", "")) for el in root.iter("vehicle")}


def _check_against_tripinfo(traffic: dict, tripinfo: Path, routes: Path, duration: float) -> None:
    """The table's figures recomputed here from tripinfo and the route file alone."""
    trips = _tripinfo(tripinfo)
    due = {v: d for v, d in _scheduled(routes).items() if d < duration}
    inserted = [v for v in due if v in trips]
    through = [v for v in inserted if float(trips[v]["arrival"]) >= 0]
    delays = [
        # the wait before insertion: inserted (SUMO's depart) minus scheduled; the sim's
        # departure guard adds a vehicle one step before it is in the network, and SUMO
        # writes that time as its depart
        max(0.0, float(trips[v]["depart"]) - d) + float(trips[v]["timeLoss"])
        if v in trips
        else duration - d
        for v, d in due.items()
    ]
    assert traffic["due"] == len(due)
    assert traffic["inserted"] == len(inserted)
    assert traffic["through"] == len(through)
    assert traffic["total_delay_s"]["mean"] == pytest.approx(np.mean(delays), abs=TRIPINFO_TOL_S)
    assert traffic["total_delay_s"]["max"] == pytest.approx(max(delays), abs=TRIPINFO_TOL_S)
    stops = np.mean([float(trips[v]["waitingCount"]) for v in inserted])
    assert traffic["stops_mean"] == pytest.approx(stops, abs=FIGURE_TOL)
    assert traffic["entered_junction"] >= traffic["through"]


@pytest.mark.parametrize("controller", ["priority", "actuated"])
def test_a_sumo_alone_column_agrees_with_its_tripinfo(tmp_path, controller) -> None:
    scenario = load_scenario("four_way", {"run.duration": RUN_S})
    column = run_alone_column(scenario, controller, tmp_path)
    folder = tmp_path / controller
    traffic = column["traffic"]
    _check_against_tripinfo(traffic, folder / "tripinfo.xml", scenario.files.routes, RUN_S)
    assert traffic["due"] > 0 and traffic["through"] > 0
    # SUMO alone: the wait before insertion is SUMO's own departDelay
    trips = _tripinfo(folder / "tripinfo.xml")
    sched = _scheduled(scenario.files.routes)
    for vid, t in trips.items():
        assert float(t["depart"]) - sched[vid] == pytest.approx(
            float(t["departDelay"]), abs=TRIPINFO_TOL_S
        )
    fuel = [
        float(trip.find("emissions").get("fuel_abs")) / 1000.0  # mg -> g
        for trip in ET.parse(folder / "tripinfo.xml").getroot().iter("tripinfo")
        if float(trip.get("arrival", "-1")) >= 0
    ]
    assert traffic["fuel_g_per_vehicle"] == pytest.approx(np.mean(fuel), rel=FIGURE_TOL)
    safety = column["safety"]
    assert safety["episodes"] == sum(safety["episodes_by_relation"].values())
    assert safety["min_distance_m"] > 0


def test_the_cohort_counts_the_wait_of_late_and_never_inserted_vehicles() -> None:
    """Three vehicles due before the 100 s end: one on time, one inserted 30 s late and
    still in the network, one never inserted; one more due after the end is not counted."""
    trips = {
        "a": Trip("a", "automated", 10.0, 0.0, 50.0, 4.0, 1, 80_000.0, 25_000.0),
        "b": Trip("b", "automated", 50.0, 30.0, -1.0, 6.0, 2, None, None),
    }
    scheduled = {"a": 10.0, "b": 20.0, "c": 40.0, "d": 120.0}
    t = cohort_traffic(trips, scheduled, 100.0, entered={"b"})
    assert (t["due"], t["inserted"], t["not_inserted"], t["through"]) == (3, 2, 1, 1)
    assert t["entered_junction"] == 2  # a completed its trip, b was seen in the junction
    assert t["throughput_veh_per_h"] == pytest.approx(72.0)
    assert t["total_delay_s"]["mean"] == pytest.approx((4.0 + 36.0 + 60.0) / 3)
    assert t["total_delay_s"]["max"] == pytest.approx(60.0)
    assert t["wait_before_insertion_s"]["mean"] == pytest.approx((0.0 + 30.0 + 60.0) / 3)
    assert t["stops_mean"] == pytest.approx(1.5)
    assert t["fuel_g_per_vehicle"] == pytest.approx(25.0)
    assert t["co2_g_per_vehicle"] == pytest.approx(80.0)


def test_the_demand_at_the_shipped_flow_is_the_shipped_route_file(tmp_path) -> None:
    """The option reuses the generator as it is: at the scenario's own flow it gives the
    shipped file byte for byte; at twice the flow about twice the vehicles."""
    scenario = load_scenario("four_way")
    same = with_demand(scenario, generator.CONFIGS["four_way"].veh_per_hour, tmp_path / "a")
    assert same.files.routes.read_bytes() == scenario.files.routes.read_bytes()
    double = with_demand(scenario, 2000.0, tmp_path / "b")
    n = len(_scheduled(double.files.routes))
    assert n == pytest.approx(2000.0, rel=DEMAND_COUNT_TOL)  # departures in [0, 3600) s
    # the run folder's copy loads as a scenario (what cosim report rebuilds from)
    again = load_scenario(str(double.files.sumocfg))
    assert again.files.routes == double.files.routes


def test_another_demand_seed_is_another_draw_of_the_same_demand(tmp_path) -> None:
    """``--demand-seed``: the generator's seed of the regenerated file. The scenario's own
    seed gives the shipped file; another gives other departures at the same flow."""
    scenario = load_scenario("four_way_dense")
    own = generator.CONFIGS["four_way_dense"]
    same = with_demand(scenario, own.veh_per_hour, tmp_path / "a", own.seed)
    assert same.files.routes.read_bytes() == scenario.files.routes.read_bytes()
    other = with_demand(scenario, own.veh_per_hour, tmp_path / "b", 1)
    departures = _scheduled(other.files.routes)
    assert departures != _scheduled(scenario.files.routes)
    assert len(departures) == pytest.approx(own.veh_per_hour, rel=DEMAND_COUNT_TOL)


def test_a_run_at_another_demand_reports_its_cohort(tmp_path) -> None:
    """``cosim run --demand``: the run folder holds the regenerated file and report.json's
    traffic.cohort is over its vehicles."""
    out = tmp_path / "run"
    argv = ["run", "four_way", "--demand", "3000", "--until", "10", "--out", str(out), "--quiet"]
    code = main(argv)
    assert code in (0, 1)
    routes = out / "demand" / "four_way.rou.xml"
    report = json.loads((out / "report.json").read_text())
    cohort = report["traffic"]["cohort"]
    assert cohort["due"] == sum(1 for d in _scheduled(routes).values() if d < 10.0)
    _check_against_tripinfo(cohort, out / "tripinfo.xml", routes, 10.0)
    config = json.loads((out / "config.json").read_text())
    assert Path(config["files"]["routes"]) == routes.resolve()


@pytest.mark.parametrize(
    ("argv", "expected"),
    [
        (["baseline", "no_such_scenario"], "no such folder or file"),
        (["baseline", "four_way", "--demand", "-5"], "expected a total demand in veh/h"),
        (["baseline", "four_way", "--demand", "fast"], "expected a total demand in veh/h"),
        (["baseline", "four_way", "--demand", "20000"], "expected veh/h in (0, 9290)"),
        (["baseline", "four_way", "--demand", "500,500"], "given twice"),
        (["baseline", "four_way", "--demand-seed", "3"], "expected with --demand"),
        (["baseline", "four_way", "--demand", "500", "--demand-seed", "-1"], "integer >= 0"),
        (["baseline", "four_way", "--controllers", "cosim,signal"], "expected a comma-separated"),
        (["baseline", "four_way", "--controllers", "cosim,,static"], "each named once"),
        (["baseline", "four_way", "--controllers", "cosim,cosim"], "each named once"),
        (["baseline", "four_way", "--duration", "0"], "expected simulated seconds > 0"),
        (["run", "four_way", "--demand", "0"], "expected a total demand in veh/h"),
    ],
)
def test_bad_input_exits_2_naming_what_was_wrong(tmp_path, capsys, argv, expected) -> None:
    code = main([*argv, "--out", str(tmp_path / "out")])
    assert code == EXIT_BAD_INPUT
    assert expected in capsys.readouterr().err
    assert not (tmp_path / "out").exists()  # nothing ran


def test_a_folder_scenario_without_a_generator_has_no_demand_option(tmp_path, capsys) -> None:
    folder = tmp_path / "mine"
    shutil.copytree(load_scenario("four_way").files.folder, folder)
    scenario = load_scenario(folder)
    with pytest.raises(ValueError, match="has no demand generator"):
        check_demand(scenario, 1000.0)
    assert main(["baseline", str(folder), "--demand", "1000", "--out", str(tmp_path / "o")]) == 2
    assert "has no demand generator" in capsys.readouterr().err


@pytest.mark.slow
def test_the_reachable_cohort_leaves_out_vehicles_due_too_late_to_reach_the_junction() -> None:
    """Four vehicles due before the 100 s end, 20 s from the junction at free flow: a and b
    can reach it (a entered, b did not), c (due at 85 s) and d (never inserted, 90 s)
    cannot; e has no time to the junction (its route reaches none) and is left out. The
    throughput counts a (and c, which the junction saw) over the whole cohort; the served
    share counts a of a and b."""
    trips = {
        "a": Trip("a", "automated", 10.0, 0.0, 50.0, 4.0, 0, None, None),
        "b": Trip("b", "automated", 30.0, 0.0, -1.0, 9.0, 1, None, None),
        "c": Trip("c", "automated", 85.0, 0.0, -1.0, 0.0, 0, None, None),
    }
    scheduled = {"a": 10.0, "b": 30.0, "c": 85.0, "d": 90.0, "e": 5.0}
    reach = {"a": 20.0, "b": 20.0, "c": 20.0, "d": 20.0}
    t = cohort_traffic(trips, scheduled, 100.0, entered={"c"}, reach=reach)
    assert t["entered_junction"] == 2
    r = t["reachable"]
    assert (r["due"], r["entered_junction"]) == (2, 1)
    assert r["share"] == pytest.approx(0.5)
    assert cohort_traffic(trips, scheduled, 100.0)["reachable"] is None


def test_the_free_flow_time_to_the_junction_is_the_approach_at_its_speed_limit() -> None:
    """Every four_way vehicle starts on a 231.6 m approach with a 13.89 m/s limit that ends
    at the junction C; a route reaching no listed junction has no time."""
    files = load_scenario("four_way").files
    reach = free_flow_to_junction(Path(files.routes), Path(files.net), ["C"])
    scheduled = ET.parse(files.routes).getroot().findall("vehicle")
    assert len(reach) == len(scheduled) > 0
    assert max(abs(v - FOUR_WAY_APPROACH_S) for v in reach.values()) < FREE_FLOW_TOL_S
    assert free_flow_to_junction(Path(files.routes), Path(files.net), ["nowhere"]) == {}


def test_the_comparison_writes_one_table_over_one_cohort(tmp_path) -> None:
    """The whole command: the co-simulation and the actuated signal, 30 s of four_way."""
    out = tmp_path / "cmp"
    argv = ["baseline", "four_way", "--duration", "30", "--controllers", "cosim,actuated"]
    code = main([*argv, "--out", str(out)])
    assert code == EXIT_OK
    doc = json.loads((out / "baseline.json").read_text())
    assert list(doc["columns"]) == ["cosim", "actuated"]
    cols = doc["columns"]
    assert cols["cosim"]["traffic"]["due"] == cols["actuated"]["traffic"]["due"] > 0
    report = json.loads((out / "cosim" / "report.json").read_text())
    assert cols["cosim"]["traffic"] == report["traffic"]["cohort"]
    for name in cols:  # the same reachable cohort in every column
        assert (
            cols[name]["traffic"]["reachable"]["due"]
            == cols["cosim"]["traffic"]["reachable"]["due"]
        )
    assert cols["cosim"]["safety"]["pass"] == report["pass"]
    for name in cols:
        routes = load_scenario("four_way").files.routes
        _check_against_tripinfo(cols[name]["traffic"], out / name / "tripinfo.xml", routes, 30.0)
    text = (out / "baseline.txt").read_text()
    assert "co-simulation" in text and "actuated signal" in text and "cohort" in text
    assert "served share of the reachable cohort" in text
    page = (out / "baseline.html").read_text()
    assert "data:image/png;base64," in page and "<script" not in page


def test_sumo_alone_columns_alone_and_their_rebuild(tmp_path, capsys) -> None:
    """Two SUMO-alone columns without the co-simulation; the same-trips energy is over the
    vehicles through in both; ``--rebuild`` rewrites the same table from the folder."""
    out = tmp_path / "cmp"
    argv = ["baseline", "four_way", "--duration", "60", "--controllers", "actuated,priority"]
    assert main([*argv, "--out", str(out)]) == EXIT_OK
    doc = json.loads((out / "baseline.json").read_text())
    assert list(doc["columns"]) == ["priority", "actuated"]  # table order
    cols = doc["columns"].values()
    through = [{v for v, r in c["vehicles"].items() if r["through"]} for c in cols]
    same = doc["same_trips_energy"]
    assert same["vehicles"] == len(set.intersection(*through)) > 0
    for c in cols:
        assert len(c["vehicles"]) == c["traffic"]["due"]
        delays = [r["total_delay_s"] for r in c["vehicles"].values()]
        assert np.mean(delays) == pytest.approx(
            c["traffic"]["total_delay_s"]["mean"], abs=FIGURE_TOL
        )
    assert doc["comparison"] == {}  # no co-simulation column: no ratio
    text = (out / "baseline.txt").read_text()
    (out / "baseline.txt").unlink()
    capsys.readouterr()
    assert main(["baseline", str(out), "--rebuild"]) == EXIT_OK
    assert (out / "baseline.txt").read_text() == text
    assert json.loads((out / "baseline.json").read_text()) == doc
    assert main(["baseline", str(tmp_path / "nothing"), "--rebuild"]) == EXIT_BAD_INPUT
    assert "no readable baseline.json" in capsys.readouterr().err


def test_junction_use_counts_entries_and_vehicles_inside() -> None:
    """a enters at 1.0 s, b at 3.0 s, c at 4.0 s; a and b are inside together at 3.0 s."""
    rows = [
        ("a", 0.0, "S2C_0"), ("a", 1.0, ":C_1_0"), ("a", 3.0, ":C_1_0"), ("a", 4.0, "C2N_0"),
        ("b", 3.0, ":C_5_0"), ("b", 4.0, ":C_5_0"), ("c", 4.0, ":C_9_0"), ("d", 4.0, ":D_0_0"),
    ]  # fmt: skip
    use = junction_use(*zip(*rows, strict=True), "C")
    assert use["entries"] == 3
    assert use["entry_gap_median_s"] == pytest.approx(1.5)  # gaps 2.0 and 1.0
    assert use["entry_gap_median_second_half_s"] == pytest.approx(1.5)  # both after 2.0 s
    assert use["inside_mean_while_occupied"] == pytest.approx((1 + 2 + 2) / 3)
    assert use["inside_max"] == 2


def test_a_sweep_runs_every_demand_and_rebuilds_from_its_folders(tmp_path) -> None:
    """``--demand 500,1500``: one comparison per demand on its regenerated route file, the
    sweep table by demand, and the same sweep rebuilt from the per-demand folders."""
    out = tmp_path / "sweep"
    argv = ["baseline", "four_way", "--demand", "1500,500", "--duration", "40"]
    assert main([*argv, "--controllers", "actuated", "--out", str(out)]) == EXIT_OK
    doc = json.loads((out / "sweep.json").read_text())
    assert [r["demand_veh_per_hour"] for r in doc["summary"]] == [1500.0, 500.0]  # as asked
    for row, run in zip(doc["summary"], doc["runs"], strict=True):
        routes = Path(run["routes"])
        assert routes.parent == out / f"{row['demand_veh_per_hour']:g}" / "demand"
        due = sum(1 for d in _scheduled(routes).values() if d < 40.0)
        assert run["columns"]["actuated"]["traffic"]["due"] == due
        got = row["controllers"]["actuated"]["mean_total_delay_s"]
        assert got == run["columns"]["actuated"]["traffic"]["total_delay_s"]["mean"]
    dues = [r["columns"]["actuated"]["traffic"]["due"] for r in doc["runs"]]
    assert dues[0] > dues[1]  # three times the demand, more vehicles due
    assert "data:image/png;base64," in (out / "sweep.html").read_text()
    (out / "sweep.json").unlink()
    assert main(["baseline", str(out), "--rebuild"]) == EXIT_OK
    again = json.loads((out / "sweep.json").read_text())
    assert [r["demand_veh_per_hour"] for r in again["summary"]] == [500.0, 1500.0]  # sorted
    assert again["summary"][::-1] == doc["summary"]


GRID_JUNCTIONS = [f"J{r}{c}" for r in range(3) for c in range(3)]


def test_every_controlled_junction_of_a_district_gets_a_signal(tmp_path) -> None:
    """grid3x3's actuated network: a program at each of its nine junctions (found with the
    first junction only signalised: the other eight kept their priority rules)."""
    scenario = load_scenario("grid3x3")
    net = derive_network(scenario.files.net, scenario.control_zone.ids, "actuated", tmp_path)
    programs = signal_programs(net)
    assert sorted(p["id"] for p in programs) == GRID_JUNCTIONS
    assert {p["type"] for p in programs} == {"actuated"}
    assert all(_junction_type(net, j) == "traffic_light" for j in GRID_JUNCTIONS)


def test_per_junction_traffic_counts_entries_and_time_loss_on_the_junctions_lanes() -> None:
    """On grid3x3's net: a enters J00 from W0 (approach W02J00_0 at half its 13.89 m/s for
    1 s, then 0.5 s on internal lane :J00_1_0 at its limit) and goes on to J01 (approach
    J002J01_0, stopped 2 s, never inside J01); b waits on J00's approach without entering.
    J00 counts a (loss 0.5 s), not b; J01 counts nobody; b's loss counts for no junction."""
    scenario = load_scenario("grid3x3")
    lanes = read_junction_lanes(scenario.files.net)
    assert lanes.junction_of(":J00_1_0") == "J00" and lanes.junction_of("W02J00_0") == "J00"
    assert lanes.junction_of("J002J01_0") == "J01" and lanes.junction_of("J002W0_0") == "W0"
    v = lanes.speed["W02J00_0"]
    limit = lanes.speed[":J00_1_0"]
    dt = 0.1
    rows = [("a", "W02J00_0", v / 2)] * 10 + [("a", ":J00_1_0", limit)] * 5
    rows += [("a", "J002J01_0", 0.0)] * 20 + [("b", "W02J00_0", 0.0)] * 30
    ids, lane_ids, speeds = zip(*rows, strict=True)
    figures = per_junction_traffic(ids, lane_ids, speeds, ["J00", "J01"], lanes, dt, 60.0)
    j00, j01 = figures["J00"], figures["J01"]
    assert j00["entered"] == 1 and j00["throughput_veh_per_h"] == pytest.approx(60.0)
    assert j00["delay_s"]["mean"] == pytest.approx(10 * dt * 0.5, abs=FIGURE_TOL)
    assert j00["centre"] == [0.0, 0.0]
    assert j01["entered"] == 0 and j01["delay_s"]["mean"] is None


def test_a_district_comparison_has_a_table_per_junction(tmp_path) -> None:
    """SUMO-alone columns on grid3x3: per-junction figures of each column for all nine
    junctions, in the JSON, the text and the page (no co-simulation: no ratio column)."""
    out = tmp_path / "grid"
    argv = ["baseline", "grid3x3", "--duration", "60", "--controllers", "priority,actuated"]
    assert main([*argv, "--out", str(out)]) == EXIT_OK
    doc = json.loads((out / "baseline.json").read_text())
    assert doc["junctions"] == GRID_JUNCTIONS
    for column in doc["columns"].values():
        assert list(column["junctions"]) == GRID_JUNCTIONS
        assert sum(j["entered"] for j in column["junctions"].values()) > 0
    assert doc["junction_comparison"] == {}
    text = (out / "baseline.txt").read_text()
    assert "9 controlled junctions" in text
    for jid in GRID_JUNCTIONS:
        assert f"| {jid} |" in text
    page = (out / "baseline.html").read_text()
    assert "<table id='junctions'>" in page and page.count("<tr><td>J") == len(GRID_JUNCTIONS)
