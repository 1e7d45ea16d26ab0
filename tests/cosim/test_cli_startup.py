"""What ``cosim run`` imports before its first SUMO step (issue 20: start-up).

The command line names its subcommand, so only that module is imported
(:func:`cosim.cli.main.build_parser` with ``only``); the MPC's osqp and scipy.sparse load
when an MPC is built, and the report builder (pyarrow.compute) after the run. Measured
with ``bench/startup.py`` (docs/measured.md, "Start-up").
"""

from __future__ import annotations

import subprocess
import sys

import pytest

from cosim.cli.main import SUBCOMMANDS, _named, build_parser, main

# modules `cosim run` used to import before stepping that it does not need until later
LATE = ("osqp", "scipy.sparse", "cosim.report.builder", "cosim.cli.compare", "dashboards")

PROBE = """
import sys
from cosim.cli.main import _named, build_parser
build_parser(_named(["run", "four_way", "--until", "1"]))
import cosim.runtime.launcher, cosim.runtime.preflight
print(" ".join(m for m in {late!r} if m in sys.modules))
"""


def test_the_run_path_leaves_the_late_modules_unimported():
    out = subprocess.run(
        [sys.executable, "-c", PROBE.format(late=LATE)],
        capture_output=True,
        text=True,
        check=True,
    )
    assert out.stdout.strip() == "", f"imported before the first step: {out.stdout.strip()}"


@pytest.mark.parametrize(
    ("argv", "named"),
    [
        (["run", "four_way"], "run"),
        (["-v", "report", "/tmp/x"], "report"),
        (["-vv", "check", "four_way"], "check"),
        (["--help"], None),
        (["nonsense"], None),
        ([], None),
    ],
)
def test_the_named_subcommand_is_found(argv, named):
    assert _named(argv) == named


def test_the_full_parser_still_lists_every_subcommand(capsys):
    assert main(["--help"]) == 0
    listed = capsys.readouterr().out
    missing = [name for name in SUBCOMMANDS if name not in listed]
    assert not missing, missing


def test_an_unknown_subcommand_is_a_usage_error_naming_the_choices(capsys):
    assert main(["nonsense"]) == 2
    err = capsys.readouterr().err
    assert "nonsense" in err and "run" in err and "report" in err


def test_a_single_subcommand_parser_parses_like_the_full_one():
    argv = ["run", "four_way", "--until", "3", "--quiet"]
    assert vars(build_parser("run").parse_args(argv)) == vars(build_parser().parse_args(argv))


def test_the_entry_point_freezes_the_heap_before_the_interpreter_exits(monkeypatch):
    """``cosim`` exits with the command's code and the live objects frozen out of the
    collector, so the interpreter's teardown does not walk them (issue 20: the run's
    tail, docs/measured.md)."""
    import gc
    import importlib

    main_module = importlib.import_module("cosim.cli.main")  # the package re-exports main()
    monkeypatch.setattr(main_module, "main", lambda: 3)
    assert gc.get_freeze_count() == 0
    try:
        with pytest.raises(SystemExit) as exit_:
            main_module.entry()
        assert exit_.value.code == 3
        assert gc.get_freeze_count() > 0
    finally:
        gc.unfreeze()
