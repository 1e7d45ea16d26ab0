"""``cosim report``: report.json rebuilt from a run folder alone, against its JSON Schema.

One short real run of ``four_way`` (module fixture) is reported again from its
folder; copies of it stand in for a partial run and for broken folders.
"""

from __future__ import annotations

import json
import math
import shutil

import jsonschema
import pytest

from cosim.cli.main import main
from cosim.report.builder import REPORT_SCHEMA, SCHEMA_FILE
from cosim.report.headline import HEADLINE, headline, lookup

RUN_S = "20"  # simulated seconds of the short run
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
SAME_TOL = 1e-12  # a rebuild reads the same files: figures equal to rounding


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("report") / "four_way"
    code = main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet"])
    assert code in (EXIT_OK, EXIT_FAILED)
    return out


@pytest.fixture(scope="module")
def validator():
    schema = json.loads(SCHEMA_FILE.read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def test_report_of_the_run_matches_its_schema(run_dir, validator) -> None:
    report = json.loads((run_dir / "report.json").read_text())
    assert report["schema"] == REPORT_SCHEMA
    errors = [f"{list(e.path)}: {e.message}" for e in validator.iter_errors(report)]
    assert errors == []


def test_schema_rejects_a_broken_report(run_dir, validator) -> None:
    """The schema can fail: a missing key, a wrong type and an unknown key are caught."""
    report = json.loads((run_dir / "report.json").read_text())
    for mutate in (
        lambda r: r.pop("tracking"),
        lambda r: r.__setitem__("min_distance_m", "close"),
        lambda r: r.__setitem__("surprise", 1),
        lambda r: r["cbf"].__setitem__("active_fraction", 2.0) if r["cbf"] else r.pop("pass"),
    ):
        broken = json.loads(json.dumps(report))
        mutate(broken)
        assert not validator.is_valid(broken)


def test_cosim_report_rebuilds_the_same_figures(run_dir, validator, tmp_path, capsys) -> None:
    copy = tmp_path / "copy"
    shutil.copytree(run_dir, copy)
    before = json.loads((copy / "report.json").read_text())
    (copy / "report.json").unlink()
    (copy / "report.html").unlink(missing_ok=True)
    assert main(["report", str(copy)]) == EXIT_OK
    out = capsys.readouterr().out
    assert ("PASS" if before["pass"] else "FAIL") in out
    after = json.loads((copy / "report.json").read_text())
    assert validator.is_valid(after)
    assert (copy / "report.html").is_file()
    assert after["complete"] is True and after["manifest"]["complete"] is True
    for key, _label, path, _unit, _fmt in HEADLINE:
        a, b = lookup(before, path), lookup(after, path)
        if key in ("rtf",):  # wall time: the run's own clock vs the manifest's (same run)
            continue
        if isinstance(a, float) and isinstance(b, float):
            assert a == pytest.approx(b, abs=SAME_TOL), key
        else:
            assert a == b, key
    assert after["tracking"] == before["tracking"]


def test_a_partial_run_is_reported_as_incomplete(run_dir, validator, tmp_path) -> None:
    partial = tmp_path / "partial"
    shutil.copytree(run_dir, partial)
    manifest = json.loads((partial / "manifest.json").read_text())
    manifest["complete"] = False
    manifest.pop("finished_utc", None)
    (partial / "manifest.json").write_text(json.dumps(manifest))
    (partial / "report.json").unlink()
    assert main(["report", str(partial), "--quiet"]) == EXIT_OK
    report = json.loads((partial / "report.json").read_text())
    assert validator.is_valid(report)
    assert report["complete"] is False
    assert report["pass"] is False
    assert any("incomplete" in r for r in report["reasons"])


def test_a_damaged_record_does_not_pass(run_dir, validator, tmp_path) -> None:
    damaged = tmp_path / "damaged"
    shutil.copytree(run_dir, damaged)
    shutil.rmtree(damaged / "record" / "vehicles")
    assert main(["report", str(damaged), "--quiet", "--no-html"]) == EXIT_OK
    report = json.loads((damaged / "report.json").read_text())
    assert validator.is_valid(report)
    assert report["pass"] is False
    assert any("record/vehicles has 0 rows" in r for r in report["reasons"]), report["reasons"]


@pytest.mark.parametrize(
    ("make", "needle"),
    [
        (lambda p: None, "no such folder"),
        (lambda p: p.write_text("{}"), "a file, not a folder"),
        (lambda p: p.mkdir(), "not a run folder"),
        (lambda p: (p.mkdir(), (p / "config.json").write_text("{}")), "manifest.json"),
    ],
)
def test_not_a_run_folder_exits_2_naming_it(make, needle, tmp_path, capsys) -> None:
    target = tmp_path / "nothing"
    make(target)
    assert main(["report", str(target)]) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert str(target) in err and needle in err


def test_a_bad_config_exits_2(run_dir, tmp_path, capsys) -> None:
    bad = tmp_path / "bad"
    shutil.copytree(run_dir, bad)
    (bad / "config.json").write_text('{"schema": "scenario/1", "name": 3}')
    assert main(["report", str(bad)]) == EXIT_BAD_INPUT
    assert "config.json" in capsys.readouterr().err


def test_headline_reads_the_report(run_dir) -> None:
    report = json.loads((run_dir / "report.json").read_text())
    rows = {r["key"]: r for r in headline(report)}
    assert rows["min_distance_m"]["value"] == report["min_distance_m"]
    assert rows["pass"]["text"] == ("PASS" if report["pass"] else "FAIL")


def vehicle_table(rows):
    """Vehicle table for spacing_from_record: rows (step, id, automated, x, y, vx), heading east."""
    import pyarrow as pa

    cols = list(zip(*rows, strict=True))
    n = len(rows)
    return pa.table(
        {
            "step": list(cols[0]),
            "t": [0.1 * k for k in cols[0]],
            "id": list(cols[1]),
            "automated": list(cols[2]),
            "x": list(cols[3]),
            "y": list(cols[4]),
            "psi": [0.0] * n,
            "vx": list(cols[5]),
            "length": [4.8] * n,
            "width": [1.8] * n,
        }
    )


def test_steps_below_d_min_are_split_by_the_kind_of_pair() -> None:
    """Two automated vehicles 4 m apart at step 0; an automated and a SUMO-driven one
    3 m apart at step 1; both at step 2; nobody close at step 3."""

    from cosim.report.spacing import spacing_from_record

    rows = []  # (step, id, automated, x)
    layout = {0: [4.0, 50.0], 1: [40.0, 3.0], 2: [4.0, 3.0], 3: [40.0, 50.0]}
    for step, (x_auto, x_human) in layout.items():
        rows += [(step, "a0", True, 0.0), (step, "a1", True, x_auto), (step, "h", False, -x_human)]
    table = vehicle_table([(*r, 0.0, 0.0) for r in rows])
    spacing = spacing_from_record(table, d_min=5.0)
    assert spacing["spacing_violations"] == 3
    assert spacing["spacing_violations_by_pair"] == {"automated_pairs": 2, "with_sumo_driven": 2}
    # episodes: a0/a1 at step 0, a0/h at steps 1-2, a0/a1 again at step 2 (a new one)
    eps = spacing["spacing_episodes"]
    assert eps["count"] == 3
    got = [
        (e["vehicles"], e["start_step"], e["duration_steps"], e["two_automated"])
        for e in eps["listed"]
    ]
    assert got == [
        (["a0", "a1"], 0, 1, True),
        (["a0", "h"], 1, 2, False),
        (["a0", "a1"], 2, 1, True),
    ]
    assert eps["listed"][1]["min_distance_m"] == pytest.approx(3.0, abs=1e-9)


ONSET_CASES = [
    # (S minus A: dx, dy), A heading and speed, S heading and speed, expected onset
    ((-3.5, 3.2), 0.0, 2.0, 0.0, 9.0, "drew_level_from_behind"),
    ((3.5, -3.2), 0.0, 9.0, 0.0, 2.0, "automated_drew_level"),
    ((0.5, 3.2), 0.0, 0.0, 0.05, 0.0, "side_by_side"),
    ((-4.5, 0.3), 0.0, 3.0, 0.0, 5.0, "same_lane_sumo_driven_behind"),
    ((4.5, -0.3), 0.0, 5.0, 0.0, 3.0, "same_lane_automated_behind"),
    ((3.0, 3.0), 0.0, 5.0, 1.57, 5.0, "crossing"),
    # the same drawing level, rotated: A heads north, S comes up from the south on its right
    ((3.2, -3.5), 1.5708, 2.0, 1.5708, 9.0, "drew_level_from_behind"),
]


@pytest.mark.parametrize(("dxy", "psi_a", "v_a", "psi_s", "v_s", "want"), ONSET_CASES)
def test_onset_of_an_episode_with_a_sumo_driven_vehicle(dxy, psi_a, v_a, psi_s, v_s, want) -> None:
    from cosim.report.spacing import onset

    assert onset(dxy[0], dxy[1], psi_a, v_a, psi_s, v_s) == want


def test_steps_by_onset_count_every_episode_with_a_sumo_driven_vehicle() -> None:
    """A SUMO-driven car overtakes a slow automated one on the parallel lane (3.2 m
    apart) in steps 0-9; later an automated car closes on a SUMO-driven one in its lane."""

    from cosim.report.spacing import spacing_from_record

    rows = []  # (step, id, automated, x, y, vx)
    for k in range(10):
        rows += [
            (k, "a", True, 2.0 * 0.1 * k, 0.0, 2.0),
            (k, "h", False, -4.0 + 1.0 * k, 3.2, 12.0),
        ]
    for k in range(20, 23):
        rows += [(k, "a", True, 100.0, 0.0, 6.0), (k, "h", False, 104.5, 0.0, 3.0)]
    table = vehicle_table(rows)
    eps = spacing_from_record(table, d_min=5.0)["spacing_episodes"]
    assert [e["onset"] for e in eps["listed"]] == [
        "drew_level_from_behind",
        "same_lane_automated_behind",
    ]
    below = [k for k in range(10) if math.hypot(-4.0 + 0.8 * k, 3.2) < 5.0]
    assert eps["sumo_driven_steps_by_onset"]["drew_level_from_behind"] == len(below)
    assert eps["sumo_driven_steps_by_onset"]["same_lane_automated_behind"] == 3
    assert sum(eps["sumo_driven_steps_by_onset"].values()) == len(below) + 3
