"""``cosim track`` as a user runs it: real tracker, real files, exit codes, messages."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.cli.main import main

LATERAL_TOL_M = 0.02  # a gentle curve at 10 m/s is tracked to within 2 cm
KEYS = (
    "lateral_error_peak_m",
    "lateral_error_rms_m",
    "position_error_peak_m",
    "position_error_peak_after_settle_m",
    "position_error_rms_m",
    "input_peak",
    "us_per_step_median",
    "steps",
)


def write_csv(path: Path, t, x, y, heading=None) -> Path:
    cols = ["t", "x", "y"] + (["heading"] if heading is not None else [])
    rows = zip(t, x, y, *([heading] if heading is not None else []), strict=True)
    path.write_text(
        ",".join(cols) + "\n" + "".join(",".join(f"{v:.6f}" for v in r) + "\n" for r in rows)
    )
    return path


@pytest.fixture
def arc_csv(tmp_path: Path) -> Path:
    t = np.arange(0.0, 12.0, 0.05)
    R, v = 60.0, 10.0
    th = v * t / R
    return write_csv(tmp_path / "arc.csv", t, R * np.sin(th), R * (1 - np.cos(th)))


def run_json(capsys, *argv: str) -> tuple[int, dict]:
    code = main(["track", *argv, "--json"])
    out = capsys.readouterr().out.strip().splitlines()
    return code, json.loads(out[-1]) if code == 0 else {}


def test_json_has_the_documented_keys_and_tracks(arc_csv: Path, capsys) -> None:
    code, m = run_json(capsys, str(arc_csv))
    assert code == 0
    assert set(KEYS) <= m.keys()
    assert set(m["input_peak"]) == {"a", "delta"}
    assert m["steps"] > 0
    assert m["lateral_error_peak_m"] < LATERAL_TOL_M
    assert m["lateral_error_rms_m"] <= m["lateral_error_peak_m"]
    assert all(math.isfinite(m[k]) for k in KEYS if k != "input_peak")


def test_laws_and_mass_mismatch_options_change_the_result(arc_csv: Path, capsys) -> None:
    _, base = run_json(capsys, str(arc_csv))
    _, mism = run_json(capsys, str(arc_csv), "--predictor-mass-factor", "2")
    _, basic = run_json(capsys, str(arc_csv), "--law", "basic", "--alpha", "50")
    _, static = run_json(capsys, str(arc_csv), "--law", "static")
    assert mism["position_error_rms_m"] != base["position_error_rms_m"]
    for m in (mism, basic, static):
        assert m["lateral_error_peak_m"] < LATERAL_TOL_M


def test_start_at_rest_departs(tmp_path: Path, capsys) -> None:
    t = np.arange(0.0, 10.0, 0.05)
    s = 0.5 * 1.0 * t**2  # departs from rest at 1 m/s^2
    csv = write_csv(tmp_path / "depart.csv", t, s, np.zeros_like(t))
    code, m = run_json(capsys, str(csv), "--start-at-rest")
    assert code == 0
    assert m["position_error_peak_m"] < LATERAL_TOL_M


@pytest.mark.parametrize("suffix", [".png", ".html"])
def test_plot_is_written(arc_csv: Path, tmp_path: Path, capsys, suffix: str) -> None:
    out = tmp_path / f"plot{suffix}"
    code, _ = run_json(capsys, str(arc_csv), "--plot", str(out))
    assert code == 0
    data = out.read_bytes()
    if suffix == ".png":
        assert data[:8] == b"\x89PNG\r\n\x1a\n"
    else:
        assert b"<svg" in data and b"lateral_error_peak_m" in data


@pytest.mark.parametrize(
    ("content", "needle"),
    [
        ("t,x\n0,0\n1,1\n", "lacks column(s) 'y'"),
        ("t,x,y\n0,0,0\n1,nan,0\n", "row 3, column 'x'"),
        ("t,x,y\n0,0,0\n0,1,0\n", "row 3, column 't'"),
        ("t,x,y\n0,0,0\n", "expected at least 2"),
        ("t,x,y\n0,0,0\n1,abc,0\n", "row 3, column 'x': 'abc' is not a number"),
        ("", "empty file"),
    ],
)
def test_bad_reference_exits_2_naming_the_problem(
    tmp_path: Path, capsys, content: str, needle: str
) -> None:
    csv = tmp_path / "bad.csv"
    csv.write_text(content)
    assert main(["track", str(csv), "--json"]) == 2
    captured = capsys.readouterr()
    assert needle in captured.err
    assert captured.out == ""


@pytest.mark.parametrize(
    ("args", "needle"),
    [
        (["--horizon", "0"], "horizon = 0.0"),
        (["--alpha", "-1"], "alpha = -1.0"),
        (["--mass", "0"], "m = 0.0"),
        (["--predictor-mass-factor", "0"], "--predictor-mass-factor"),
        (["--horizon", "50"], "extrapolate"),
        (["--plot", "x.pdf"], ".png or .html"),
    ],
)
def test_nonsense_parameters_exit_2(arc_csv: Path, capsys, args: list[str], needle: str) -> None:
    assert main(["track", str(arc_csv), *args]) == 2
    assert needle in capsys.readouterr().err


def test_horizon_past_end_runs_with_extrapolation(arc_csv: Path, capsys) -> None:
    code, m = run_json(capsys, str(arc_csv), "--extrapolate", "hold-velocity")
    assert code == 0
    _, m_short = run_json(capsys, str(arc_csv))
    assert m["steps"] > m_short["steps"]


def test_missing_file_and_unknown_option(tmp_path: Path, capsys) -> None:
    assert main(["track", str(tmp_path / "nope.csv")]) == 2
    assert "cannot read" in capsys.readouterr().err
    assert main(["track", "x.csv", "--no-such-option"]) == 2


def test_console_script_runs_as_a_process(arc_csv: Path) -> None:
    proc = subprocess.run(
        [sys.executable, "-m", "cosim", "track", str(arc_csv), "--json"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout.strip().splitlines()[-1])["steps"] > 0
