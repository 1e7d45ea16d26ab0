"""The exit-code contract of ``cosim``: commands raise, ``main`` maps (0 ok, 1 failed, 2 bad)."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.cli import compare as compare_command
from cosim.cli import main
from cosim.cli.exit_codes import ExitCode, exit_code_for
from cosim.errors import (
    BusError,
    CosimError,
    FleetError,
    MessageError,
    NotARunFolder,
    ScenarioError,
    SumoError,
    UsageError,
)
from tracker.errors import ParameterError, ReferenceDataError


def test_the_codes_are_the_documented_numbers() -> None:
    assert (ExitCode.OK, ExitCode.FAILED, ExitCode.BAD_INPUT) == (0, 1, 2)


@pytest.mark.parametrize(
    ("error", "code"),
    [
        (ScenarioError("x"), ExitCode.BAD_INPUT),
        (NotARunFolder("x"), ExitCode.BAD_INPUT),
        (UsageError("x"), ExitCode.BAD_INPUT),
        (ParameterError("x"), ExitCode.BAD_INPUT),
        (ReferenceDataError("x"), ExitCode.BAD_INPUT),
        (CosimError("x"), ExitCode.FAILED),
        (BusError("x"), ExitCode.FAILED),
        (SumoError("x"), ExitCode.FAILED),
        (FleetError("x"), ExitCode.FAILED),
        (MessageError("x"), ExitCode.FAILED),
    ],
)
def test_errors_map_to_codes(error: Exception, code: ExitCode) -> None:
    assert exit_code_for(error) is code


def test_usage_errors_exit_2_with_the_commands_prefix(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    assert main(["fleet", "--run", "r", "--name", "car"]) == ExitCode.BAD_INPUT
    assert "cosim fleet: --name 'car': expected a name starting with 'fleet'" in (
        capsys.readouterr().err
    )
    assert main(["track", "ref.csv", "--plot", "out.txt"]) == ExitCode.BAD_INPUT
    assert "cosim track: error: --plot out.txt" in capsys.readouterr().err
    bad_html = tmp_path / "missing" / "table.html"
    assert main(["compare", str(tmp_path), "--html", str(bad_html)]) == ExitCode.BAD_INPUT
    assert f"cosim compare: --html {bad_html}: folder" in capsys.readouterr().err
    assert main(["dashboard", "--replay", str(tmp_path), "--port", "70000"]) == 2
    assert "cosim dashboard: --port 70000: expected 0 to 65535" in capsys.readouterr().err


def test_argparse_usage_error_and_help(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["no-such-command"]) == ExitCode.BAD_INPUT
    assert main(["--help"]) == ExitCode.OK
    capsys.readouterr()


def test_a_failure_that_is_not_bad_input_exits_1(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    def broken(run_dirs: list[Path], labels: list[str] | None = None) -> dict:
        raise KeyError("pass")

    monkeypatch.setattr(compare_command, "compare_table", broken)
    assert main(["compare", str(tmp_path)]) == ExitCode.FAILED
    assert "cosim compare: building a report failed: 'pass'" in capsys.readouterr().err
