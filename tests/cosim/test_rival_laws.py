"""Rival tracking laws in the fleet (``tracker.law`` = pure_pursuit | stanley | mpc).

The fleet takes the law's rate in place of the NR kernel's and keeps everything
around it (saturation, the safety filter and its rows, the plant); the NR default
keeps its fused compiled step. Checked here: the seam itself (the NR law behind the
batch interface gives the fused step's motion), the law's memory following each
vehicle when another joins, the scenario key, and short four_way runs with real SUMO,
Zenoh, filter and each law.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from cbf import FilterParams, SafetyFilter
from cosim.cli.main import main
from cosim.control.fleet import Fleet, Vehicle
from cosim.errors import ScenarioError
from cosim.report.recorder import read_table
from cosim.scenario.loader import load_scenario
from tests.cosim.test_fleet_speedpath import (
    DT_CTRL_S,
    DT_SUMO_S,
    SUBSTEPS,
    drive,
    line,
    scene,
    snapshot,
    start_state,
)
from tracker.batch_law import NRLaw
from tracker.fleet_kernel import FleetKernel
from tracker.mpc import LTVMPC
from tracker.params import BicycleParams, InputLimits, Law, TrackerParams
from tracker.rival_laws import RIVAL_LAWS, rival_law

SEAM_TOL_M = 1e-9  # NR through the batch seam vs the fused step (same maths, other calls)
# simulated seconds of the short four_way runs: the first turns slow for the junction by
# then. With the faster turns of issue 18 nobody slowed before 20 s, every vehicle drove
# straight at constant speed and a rival law moved them exactly as the NR did
RUN_S = "25"
# tracking of the rivals in the first 25 s of four_way (straight, the first turns slowing)
RIVAL_RMS_MAX_M = 0.05
# a rival law must move the vehicles differently from the NR default (it is in use)
DIFFERENT_FROM_NR_M = 1e-6
EXIT_OK = 0
TRACKER = TrackerParams(horizon=0.3, alpha=20.0)


def fleet(law=None) -> Fleet:
    plant = BicycleParams()
    kernel = FleetKernel(plant, plant, TRACKER, InputLimits())
    return Fleet(kernel, SafetyFilter(FilterParams()), DT_CTRL_S, SUBSTEPS, law=law)


def test_nr_law_through_the_rival_seam_moves_vehicles_as_the_fused_step() -> None:
    """The rival path (window sampling, saturation, the filter's rows built in Python,
    per-substep filter calls) with the NR law behind the batch interface agrees with
    the fused NR step on a scene where the filter acts and a vehicle joins late."""
    plans, human = scene()
    plant = BicycleParams()
    fused = drive([fleet()], plans, human)
    seam = drive([fleet(NRLaw(plant, TRACKER, InputLimits()))], plans, human)
    worst, active = 0.0, 0
    for a, b in zip(fused, seam, strict=True):
        assert a.keys() == b.keys()
        for vid in a:
            worst = max(worst, float(np.abs(a[vid].X - b[vid].X).max()))
            active += b[vid].active
    assert active > 0  # the filter acted on the seam's rates
    assert worst <= SEAM_TOL_M


def test_mpc_memory_follows_each_vehicle_when_another_joins() -> None:
    """Vehicle c is hosted by two fleets, one also hosting b and later a (a sorts before
    c, so c's row moves); both see the same snapshot. c's motion is the same bit for bit:
    its warm solver moved with it (with the rows reset on a change of the fleet's size,
    c's first MPC solve after the join starts cold in one fleet only)."""
    far = 60.0  # m between the lanes: the filter never couples them
    plans = {
        "a": line(-30.0, 2 * far, 0.0, 9.0),
        "b": line(-30.0, 0.0, 0.0, 10.0),
        "c": line(-30.0, far, 0.0, 11.0),
    }
    plant = BicycleParams()
    shared = fleet(rival_law("mpc", plant, InputLimits()))
    alone = fleet(rival_law("mpc", plant, InputLimits()))
    for vid in ("b", "c"):
        x0 = start_state(plans[vid])
        x0[1] += 0.3  # off the reference: the MPC has work to do
        shared.add(Vehicle(vid, x0.copy(), np.zeros(2), np.zeros(2), plans[vid], 0))
        if vid == "c":
            alone.add(Vehicle(vid, x0.copy(), np.zeros(2), np.zeros(2), plans[vid], 0))
    states = {vid: (start_state(tr), np.zeros(2)) for vid, tr in plans.items()}
    join = 5
    for k in range(12):
        t = k * DT_SUMO_S
        if k == join:
            shared.add(Vehicle("a", start_state(plans["a"], t), np.zeros(2), np.zeros(2),
                               plans["a"], 0))  # fmt: skip
        world = snapshot(states, set(plans))
        got = {s.id: s for s in shared.step(t, world)}
        solo = {s.id: s for s in alone.step(t, world)}
        assert np.array_equal(got["c"].X, solo["c"].X), k
        assert np.array_equal(got["c"].U, solo["c"].U), k
        states |= {vid: (s.X, s.U) for vid, s in got.items()}
    assert isinstance(shared.law, LTVMPC) and len(shared.law._solvers) == 3


def test_tracker_law_names_a_rival_and_round_trips_through_the_resolved_config(
    tmp_path,
) -> None:
    for name in RIVAL_LAWS:
        s = load_scenario("four_way", {"tracker.law": name})
        assert s.rival_law == name
        assert s.resolved()["tracker"]["law"] == name
        path = tmp_path / f"{name}.json"
        path.write_text(json.dumps(s.resolved()))
        again = load_scenario(path)  # what a `cosim fleet` process reads
        assert again.rival_law == name and again.tracker == s.tracker
    nr = load_scenario("four_way", {"tracker.law": "static"})
    assert nr.rival_law is None and nr.tracker.law is Law.STATIC
    assert nr.resolved()["tracker"]["law"] == "static"


def test_an_unknown_law_names_every_choice() -> None:
    with pytest.raises(ScenarioError) as err:
        load_scenario("four_way", {"tracker.law": "lqr"})
    text = str(err.value)
    assert "override tracker.law" in text and "'lqr'" in text
    for name in ("basic", "compensated", "static", *RIVAL_LAWS):
        assert name in text


@pytest.fixture(scope="module")
def nr_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("runs") / "nr"
    assert main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet"]) == EXIT_OK
    return out


def positions(run_dir) -> dict[tuple[int, str], tuple[float, float]]:
    rows = read_table(run_dir, "vehicles", ["step", "id", "x", "y", "automated"]).to_pylist()
    return {(r["step"], r["id"]): (r["x"], r["y"]) for r in rows if r["automated"]}


@pytest.mark.parametrize(
    "law",
    [
        "pure_pursuit",
        "stanley",
        pytest.param("mpc", marks=pytest.mark.slow),  # about a minute of OSQP solves
    ],
)
def test_four_way_runs_and_passes_the_safety_rule_with_each_rival(law, nr_run, tmp_path) -> None:
    out = tmp_path / law
    code = main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet",
                 "--set", f"tracker.law={law}"])  # fmt: skip
    report = json.loads((out / "report.json").read_text())
    assert code == EXIT_OK and report["pass"] and report["complete"], report["reasons"]
    assert report["collisions"]["count"] == 0
    assert json.loads((out / "config.json").read_text())["tracker"]["law"] == law
    assert report["tracking"]["overall"]["position"]["rms"] <= RIVAL_RMS_MAX_M
    mine, nr = positions(out), positions(nr_run)
    assert mine.keys() == nr.keys()
    moved = max(math.dist(mine[k], nr[k]) for k in mine)
    assert moved > DIFFERENT_FROM_NR_M  # the rival law drove the vehicles, not the NR


@pytest.mark.slow
def test_four_way_with_a_rival_law_in_a_fleet_process(tmp_path) -> None:
    """`cosim fleet` reads tracker.law from the run's resolved config: the same run."""
    emb, dist = tmp_path / "embedded", tmp_path / "one_fleet"
    base = ["run", "four_way", "--until", "10", "--quiet", "--set", "tracker.law=stanley"]
    assert main([*base, "--out", str(emb)]) == EXIT_OK
    assert main([*base, "--out", str(dist), "--fleets", "1"]) == EXIT_OK
    a, b = positions(emb), positions(dist)
    assert a.keys() == b.keys() and a == b
