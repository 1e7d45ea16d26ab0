"""``cosim report`` judged by the relation rule on a hand-built run folder with lanes.

The folder is written the way ``cosim run`` writes one (config.json of four_way, the
Parquet record with its ``lane`` column, manifest) plus the ``lanes.json`` of
tests/cosim/rule_testlib.py; 40 SUMO steps (dt 0.1 s, t = 0 .. 3.9 s) of four vehicles
at 10 m/s eastbound:

* A1 (automated) on E_0 and S1 (SUMO-driven) on E_1 side by side at x = 100 + 10 t, S1
  drifting from 1 m behind to 2 m ahead: 3.2 m apart, below 5 m every step;
* A2 (automated) on E_0 at x = 500 + 10 t; S2 (SUMO-driven) on E_1 6 m ahead until step
  20, then in E_0 4.9 m ahead (a cut-in); A2 brakes at 2 m/s^2 from step 20 on (its speed
  column stays 10 m/s: only the recorded acceleration is read).

By hand: the any-pair rule has 40 steps below 5 m (A1-S1 every step, A2-S2 from step
20) and fails; the relation rule has A1-S1 beside (1.4 m apart, no episode) and one
following episode A2-S2 from step 20 (20 steps, 4.9 m), the SUMO-driven car's
(``cut_in``, A2 braked), so it passes. ``--rule any-pair`` judges the same folder FAIL.

Broken variants tried (each failed here, then reverted): parallel lanes related as
following (``relate`` returning following for any two lanes): 2 episodes, the A1-S1
one the automated vehicle's, FAIL; the response read from the speed column instead of
the acceleration: improper response, FAIL.
"""

from __future__ import annotations

import json
import shutil

import jsonschema
import pyarrow.parquet as pq
import pytest

from cosim.cli.main import main
from cosim.report.builder import SCHEMA_FILE
from cosim.report.recorder import VEHICLE_SCHEMA, Recorder
from cosim.report.run_folder import manifest, write_json
from cosim.safety.lanes import LANES_FILE
from cosim.scenario.loader import load_scenario
from tests.cosim.rule_testlib import LANE_WIDTH_M, network

EXIT_OK = 0
DT_S = 0.1
STEPS = 40
CUT_IN_STEP = 20
SPEED_MPS = 10.0
BRAKE_MPS2 = -2.0
CUT_IN_AHEAD_M = 4.9  # centre distance after the cut-in: below d_min, 0.1 m bumper gap
DIST_TOL_M = 1e-9


def _pose(vid: str, k: int) -> tuple[float, float, str, float]:
    """x, y [m], lane, acceleration [m/s^2] of vehicle ``vid`` at step ``k``."""
    t = k * DT_S
    if vid == "A1":
        return 100 + SPEED_MPS * t, 0.0, "E_0", 0.0
    if vid == "S1":
        return 99 + (SPEED_MPS + 0.75) * t, LANE_WIDTH_M, "E_1", 0.0
    if vid == "A2":
        return 500 + SPEED_MPS * t, 0.0, "E_0", BRAKE_MPS2 if k >= CUT_IN_STEP else 0.0
    if k < CUT_IN_STEP:
        return 506 + SPEED_MPS * t, LANE_WIDTH_M, "E_1", 0.0
    return 500 + CUT_IN_AHEAD_M + SPEED_MPS * t, 0.0, "E_0", 0.0


def _row(vid: str, k: int) -> dict:
    x, y, lane, a = _pose(vid, k)
    auto = vid.startswith("A")
    row = {name: None for name in VEHICLE_SCHEMA.names}
    row.update(
        step=k, t=k * DT_S, id=vid, automated=auto, controlled=False, fleet="",
        movement="E_0>X_0" if lane == "E_0" else "E_1>X_1", lane=lane, s=0.0, x=x, y=y,
        psi=0.0, vx=SPEED_MPS, vy=0.0, omega=0.0, a=a, delta=0.0, length=4.8, width=1.8,
        plan_revision=-1,
    )  # fmt: skip
    return row


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("relation") / "run"
    out.mkdir()
    scenario = load_scenario("four_way")
    write_json(out / "config.json", scenario.resolved())
    write_json(out / LANES_FILE, network().to_json())
    recorder = Recorder(out)
    for k in range(STEPS):
        rows = [_row(v, k) for v in ("A1", "A2", "S1", "S2")]
        recorder.vehicles({name: [r[name] for r in rows] for name in VEHICLE_SCHEMA.names})
        recorder.step(
            {
                "step": k, "t": k * DT_S, "wall_ms": 1.0, "sumo_ms": 0.5, "wait_ms": 0.2,
                "vehicles": 4, "controlled": 0, "min_distance": 0.0, "min_pair": "",
                "overlaps": 0,
            }
        )  # fmt: skip
    counts = recorder.close()
    man = manifest(scenario, "relation", None)
    man.update(complete=True, record_rows=counts, wall_s=0.1)
    write_json(out / "manifest.json", man)
    return out


def _report(run_dir, *flags) -> dict:
    assert main(["report", str(run_dir), "--quiet", "--no-html", *flags]) == EXIT_OK
    return json.loads((run_dir / "report.json").read_text())


def test_relation_rule_passes_where_the_any_pair_rule_fails(run_dir) -> None:
    """Fails if beside pairs 3.2 m apart count as episodes, the cut-in is not attributed
    to the SUMO-driven car, or the any-pair figures are lost."""
    r = _report(run_dir)
    jsonschema.validate(r, json.loads(SCHEMA_FILE.read_text()))
    assert r["rule"] == "relation" and r["pass"] is True
    assert r["any_pair"]["pass"] is False
    assert r["spacing_violations"] == STEPS
    rel = r["relation"]
    assert rel["lanes"] is True
    eps = rel["episodes"]
    assert eps["count"] == 1
    assert eps["by_relation_and_responsibility"]["following"] == {"automated": 0, "sumo_driven": 1}
    assert eps["by_relation_and_responsibility"]["beside"] == {"automated": 0, "sumo_driven": 0}
    (e,) = eps["listed"]
    assert e["vehicles"] == ["A2", "S2"] and e["relation"] == "following"
    assert (e["start_step"], e["duration_steps"]) == (CUT_IN_STEP, STEPS - CUT_IN_STEP)
    assert e["min_distance_m"] == pytest.approx(CUT_IN_AHEAD_M, abs=DIST_TOL_M)
    assert (e["responsible"], e["cause"]) == ("sumo_driven", "cut_in")
    pr = e["proper_response"]
    assert pr["required"] == "brake" and pr["braked"] and pr["proper"]
    assert pr["a_min_mps2"] == pytest.approx(BRAKE_MPS2)
    assert rel["near_pair_steps"]["beside"] == STEPS  # A1-S1 (A2-S2 6.8 m apart before: not near)
    assert rel["pair_steps_below"]["following"] == STEPS - CUT_IN_STEP


def test_rule_any_pair_judges_the_same_folder_by_distance(run_dir) -> None:
    """`cosim report RUN --rule any-pair`: FAIL with the steps below d_min, the relation
    verdict still in the report. Fails if the flag is ignored or drops a verdict."""
    r = _report(run_dir, "--rule", "any-pair")
    assert r["rule"] == "any-pair" and r["pass"] is False
    assert r["reasons"] == r["any_pair"]["reasons"]
    assert any(x.startswith(f"{STEPS} step(s) with a pair closer") for x in r["reasons"])
    assert r["relation"]["pass"] is True


def test_a_record_without_the_lane_column_is_judged_by_the_any_pair_rule(run_dir, tmp_path):
    """The same folder with the ``lane`` column dropped from every Parquet part (a record
    written before it existed) still reports: every pair unclassified, the automated
    vehicle responsible, FAIL, and the note says why. Fails if reading an old record
    raises or it passes unjudged."""
    old = tmp_path / "old"
    shutil.copytree(run_dir, old)
    for part in (old / "record" / "vehicles").glob("part-*.parquet"):
        table = pq.read_table(part)
        pq.write_table(table.drop_columns(["lane"]), part)
    r = _report(old)
    rel = r["relation"]
    assert rel["lanes"] is False and "no lane column" in rel["note"]
    assert r["pass"] is False and rel["episodes"]["by_relation"]["unclassified"] >= 2
    assert rel["episodes"]["by_responsibility"]["sumo_driven"] == 0


def test_summary_and_page_show_the_episodes_by_relation_and_responsibility(run_dir, capsys):
    """The printed summary has the relation line and report.html the table (following:
    0 automated, 1 SUMO-driven). Fails if either drops the counts or the verdicts."""
    assert main(["report", str(run_dir)]) == EXIT_OK
    out = capsys.readouterr().out
    assert "relation rule: PASS, episodes 1" in out and "following 0 / 1" in out
    assert "any-pair rule: FAIL" in out
    page = (run_dir / "report.html").read_text()
    assert "<table id='relations'>" in page
    assert "<tr><th>following</th><td class='num'>0</td><td class='num'>1</td></tr>" in page
