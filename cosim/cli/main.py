"""The ``cosim`` command line: one entry point, one subcommand per job.

``main(argv) -> int`` is what tests call; exit codes: 0 success, 1 failed run,
2 bad input (unknown option, malformed file, nonsense parameter).
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Sequence

from cosim.cli import check as check_command
from cosim.cli import compare as compare_command
from cosim.cli import dashboard as dashboard_command
from cosim.cli import fleet as fleet_command
from cosim.cli import init as init_command
from cosim.cli import report as report_command
from cosim.cli import router as router_command
from cosim.cli import run as run_command
from cosim.cli import sweep as sweep_command
from cosim.cli import track as track_command

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT = 0, 1, 2

SUBCOMMANDS = {
    "run": run_command,
    "fleet": fleet_command,
    "router": router_command,
    "track": track_command,
    "report": report_command,
    "compare": compare_command,
    "sweep": sweep_command,
    "dashboard": dashboard_command,
    "check": check_command,
    "init": init_command,
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="cosim",
        description="Intersection co-simulation: SUMO + NR flow trackers + CBF safety filter.",
    )
    parser.add_argument(
        "-v", "--verbose", action="count", default=0, help="more log output (-vv for debug)"
    )
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, module in SUBCOMMANDS.items():
        module.add_parser(sub, name)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI with ``argv`` (default: ``sys.argv[1:]``) and return the exit code."""
    parser = build_parser()
    try:
        args = parser.parse_args(argv)
    except SystemExit as exc:  # argparse: --help (0) or a usage error (2)
        return int(exc.code) if isinstance(exc.code, int) else EXIT_BAD_INPUT
    logging.basicConfig(
        level=logging.WARNING - 10 * min(args.verbose, 2),
        format="%(levelname)s %(name)s: %(message)s",
        stream=sys.stderr,
    )
    return SUBCOMMANDS[args.command].run(args)


def entry() -> None:
    """Console-script entry point."""
    sys.exit(main())
