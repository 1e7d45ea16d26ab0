"""``run.ssm_device``: SUMO's SSM device on or off, and what the report says of it.

Two short real runs of ``four_way`` (the device on, as shipped, and off): the run
without it has no ``ssm.xml``, its report says the SSM figures were not taken (not the
"no conflict" of a device that found none) and the safety rule's figures, computed from
the record, are the same as with the device.
"""

from __future__ import annotations

import json

import jsonschema
import pytest

from cosim.cli.main import main
from cosim.errors import ScenarioError
from cosim.report.builder import SCHEMA_FILE
from cosim.report.headline import SSM_OFF, headline
from cosim.report.summary import SSM_OFF_TEXT, summary_text
from cosim.scenario.loader import load_scenario

RUN_S = "20"  # simulated seconds: four_way's first vehicle departs at 8.0 s
EXIT_OK, EXIT_FAILED = 0, 1
SAME_TOL = 1e-12  # the device only observes: the record's figures equal to rounding


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    root = tmp_path_factory.mktemp("ssm")
    out = {}
    for name, sets in (("on", []), ("off", ["--set", "run.ssm_device=false"])):
        folder = root / name
        code = main(["run", "four_way", "--until", RUN_S, "--out", str(folder), "--quiet", *sets])
        assert code in (EXIT_OK, EXIT_FAILED)
        out[name] = (folder, json.loads((folder / "report.json").read_text()))
    return out


def test_without_the_device_sumo_writes_no_ssm_output(runs) -> None:
    assert (runs["on"][0] / "ssm.xml").is_file()
    assert not (runs["off"][0] / "ssm.xml").exists()


def test_the_report_says_ssm_was_off_not_zero_conflicts(runs) -> None:
    on, off = runs["on"][1]["ssm"], runs["off"][1]["ssm"]
    assert on["enabled"] is True and on["overall"]["conflicts"] >= 0
    assert off == {"enabled": False, "overall": None, "per_vehicle": {}}
    texts = {row["key"]: row["text"] for row in headline(runs["off"][1])}
    assert texts["min_ttc_s"] == SSM_OFF and texts["max_drac_mps2"] == SSM_OFF
    on_texts = {row["key"]: row["text"] for row in headline(runs["on"][1])}
    assert on_texts["min_ttc_s"] != SSM_OFF
    assert SSM_OFF_TEXT in summary_text(runs["off"][1])
    assert SSM_OFF_TEXT not in summary_text(runs["on"][1])


def test_both_reports_match_the_schema(runs) -> None:
    schema = json.loads(SCHEMA_FILE.read_text())
    validator = jsonschema.Draft202012Validator(schema)
    for name in ("on", "off"):
        errors = [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(runs[name][1])]
        assert errors == [], name


def test_the_safety_rule_does_not_depend_on_the_device(runs) -> None:
    on, off = runs["on"][1], runs["off"][1]
    assert on["vehicles"]["automated"] > 0
    assert off["pass"] == on["pass"]
    assert off["relation"]["episodes"] == on["relation"]["episodes"]
    assert off["collisions"]["count"] == on["collisions"]["count"]
    assert off["spacing_violations"] == on["spacing_violations"]
    assert abs(off["min_distance_m"] - on["min_distance_m"]) <= SAME_TOL
    for axis in ("position", "lateral"):
        a, b = on["tracking"]["overall"][axis]["rms"], off["tracking"]["overall"][axis]["rms"]
        assert abs(a - b) <= SAME_TOL, axis


def test_a_bad_value_names_the_key() -> None:
    with pytest.raises(ScenarioError, match=r"run\.ssm_device"):
        load_scenario("four_way", {"run.ssm_device": "maybe"})
    assert load_scenario("four_way", {"run.ssm_device": "false"}).run.ssm_device is False
    assert load_scenario("four_way").run.ssm_device is True
