"""``cosim sweep``: a 2x1 grid of real short runs in parallel processes, and bad input."""

from __future__ import annotations

import json
import sys

import pytest

from cosim.cli.main import main
from cosim.cli.sweep import Job, combinations, parse_grid, run_job

RUN_S = "10"
EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2
CHILD_TIMEOUT_S = 300  # a hung child is a failed job, not a hung test


def test_grid_is_the_product_in_order() -> None:
    grid = parse_grid(["tracker.alpha=10,20,40", "tracker.horizon=0.5,1.0"])
    combos = combinations(grid)
    assert len(combos) == 6
    assert combos[0] == {"tracker.alpha": "10", "tracker.horizon": "0.5"}
    assert combos[1] == {"tracker.alpha": "10", "tracker.horizon": "1.0"}
    assert combinations({}) == [{}]


def test_a_2x1_grid_runs_and_is_compared(tmp_path, capsys) -> None:
    out = tmp_path / "sweep"
    args = ["sweep", "four_way", "--set", "tracker.alpha=10,40", "--set", "tracker.horizon=0.3"]
    args += ["--until", RUN_S, "--jobs", "2", "--out", str(out)]
    code = main([*args, "--timeout", str(CHILD_TIMEOUT_S)])
    captured = capsys.readouterr()
    assert code == EXIT_OK, captured.err
    sweep = json.loads((out / "sweep.json").read_text())
    assert [j["status"] for j in sweep["jobs"]] == ["completed", "completed"]
    for alpha, job in zip(("10", "40"), sweep["jobs"], strict=True):
        assert job["settings"] == {"tracker.alpha": alpha, "tracker.horizon": "0.3"}
        config = json.loads((out / job["name"] / "config.json").read_text())
        assert config["tracker"]["alpha"] == float(alpha)
        assert config["tracker"]["horizon"] == pytest.approx(0.3)
        assert config["run"]["duration"] == float(RUN_S)
        assert (out / job["name"] / "report.json").is_file()
    table = (out / "compare.txt").read_text()
    assert "tracker.alpha=10" in table and "tracker.alpha=40" in table
    alpha_row = next(line for line in table.splitlines() if line.startswith("tracker.alpha "))
    assert alpha_row.split()[1:] == ["10.0", "40.0"]
    assert "http" not in (out / "compare.html").read_text()
    assert table.strip() in captured.out


@pytest.mark.parametrize(
    ("sets", "needle"),
    [
        (["tracker.alpha"], "KEY=V1,V2"),
        (["tracker.nope=1,2"], "tracker.nope"),
        (["tracker.alpha=10,abc"], "tracker.alpha=abc"),
        (["tracker.alpha=10,,20"], "non-empty"),
        (["tracker.alpha=1", "tracker.alpha=2"], "twice"),
    ],
)
def test_bad_set_exits_2_before_anything_runs(sets, needle, tmp_path, capsys) -> None:
    out = tmp_path / "o"
    args = ["sweep", "four_way", "--out", str(out)]
    for item in sets:
        args += ["--set", item]
    assert main(args) == EXIT_BAD_INPUT
    assert needle in capsys.readouterr().err
    assert not out.exists()


def test_an_unknown_scenario_is_named_as_such(tmp_path, capsys) -> None:
    argv = ["sweep", "nosuchscenario", "--set", "tracker.alpha=10,20", "--out", str(tmp_path / "o")]
    assert main(argv) == EXIT_BAD_INPUT
    err = capsys.readouterr().err
    assert err.startswith("cosim sweep: scenario 'nosuchscenario'"), err  # not "--set ..."


def test_a_non_empty_out_exits_2(tmp_path, capsys) -> None:
    (tmp_path / "keep.txt").write_text("x")
    assert main(["sweep", "four_way", "--set", "tracker.alpha=10", "--out", str(tmp_path)]) == 2
    assert "not an empty folder" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("code", "status"), [(EXIT_BAD_INPUT, "bad_input"), (EXIT_FAILED, "failed"), (3, "failed")]
)
def test_a_child_that_exits_2_or_crashes_is_classified(code, status, tmp_path) -> None:
    job = Job("x", "x", {}, str(tmp_path / "x"), log=str(tmp_path / "x.log"))
    done = run_job(job, [sys.executable, "-c", f"import sys; sys.exit({code})"], timeout=60)
    assert (done.exit_code, done.status, done.passed) == (code, status, None)
