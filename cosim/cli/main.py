"""The ``cosim`` command line: one entry point, one subcommand per job.

``main(argv) -> int`` is what tests call. Commands raise; :func:`main` maps what
they raise to an exit code (:mod:`cosim.cli.exit_codes`): 0 success, 1 failed run,
2 bad input (unknown option, malformed file, nonsense parameter).
"""

from __future__ import annotations

import argparse
import gc
import importlib
import logging
import sys
from collections.abc import Sequence
from typing import Protocol

from cosim.cli.exit_codes import HANDLED_ERRORS, ExitCode, exit_code_for

log = logging.getLogger(__name__)


class Command(Protocol):
    """What a subcommand module provides."""

    def add_parser(self, sub: argparse._SubParsersAction, name: str) -> None: ...

    def run(self, args: argparse.Namespace) -> ExitCode: ...


# subcommand -> its module, imported only when the parser needs it: a command line that
# names its subcommand imports that one alone (``cosim run`` does not load the report
# builder, the dashboards and the rival trackers' tools: about a tenth of its start-up)
SUBCOMMANDS: dict[str, str] = {
    name: f"cosim.cli.{name}"
    for name in (
        "run", "fleet", "planner", "router", "track", "report", "compare", "sweep",
        "dashboard", "certs", "check", "init", "baseline",
    )
}  # fmt: skip


def command(name: str) -> Command:
    """The module of subcommand ``name``."""
    module: Command = importlib.import_module(SUBCOMMANDS[name])  # type: ignore[assignment]
    return module


def _named(argv: Sequence[str]) -> str | None:
    """The subcommand ``argv`` names (its first word that is not an option), if known."""
    for word in argv:
        if not word.startswith("-"):
            return word if word in SUBCOMMANDS else None
    return None


def build_parser(only: str | None = None) -> argparse.ArgumentParser:
    """The ``cosim`` parser; with ``only``, that subcommand's alone (the others unlisted)."""
    parser = argparse.ArgumentParser(
        prog="cosim",
        description="Intersection co-simulation: SUMO + NR flow trackers + CBF safety filter.",
    )
    parser.add_argument(
        "-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)"
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name in SUBCOMMANDS if only is None else (only,):
        command(name).add_parser(sub, name)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: ``sys.argv[1:]``) and return the exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(_named(argv))
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
        return int(exc.code) if isinstance(exc.code, int) else ExitCode.BAD_INPUT
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2),
        format="%(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    try:
        return command(args.command).run(args)
    except HANDLED_ERRORS as exc:
        log.debug("cosim %s failed", args.command, exc_info=True)
        # a command may name itself more precisely (``cosim fleet NAME``, argparse style)
        label = getattr(args, "error_label", None) or f"cosim {args.command}"
        print(f"{label}: {exc}", file=sys.stderr)
        return exit_code_for(exc)


def entry() -> None:
    """Console-script entry point.

    The objects alive when the command returns are frozen out of the garbage collector
    (:func:`gc.freeze`) before the interpreter exits: its teardown then frees them by
    reference count as before but no longer walks the whole heap in each of its
    collections (a ``cosim run``'s heap holds numba's, Zenoh's and matplotlib's
    objects: 0.5 s of CPU, docs/measured.md "The run's tail"). Everything the command
    writes is closed by then; what is left in reference cycles at exit has no
    finaliser the interpreter promises to run.
    """
    code = main()
    gc.freeze()
    sys.exit(code)
