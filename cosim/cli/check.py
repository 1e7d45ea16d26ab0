"""``cosim check PATH``: every check ``cosim run`` runs before it writes anything.

The scenario's keys and files (:mod:`cosim.scenario.loader`), then the network and the
demand with SUMO's tools (:mod:`cosim.runtime.preflight`). Prints one line per finding
(file, element, attribute, what was expected) and the defaults used. Exit codes: 0 no
error (warnings allowed), 2 an error (bad input).
"""

from __future__ import annotations

import argparse
import sys

from cosim.cli.exit_codes import ExitCode
from cosim.errors import ScenarioError
from cosim.scenario.loader import load_scenario


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(name, help="check a scenario folder without running it", description=__doc__)
    p.add_argument("scenario", help="scenario name, folder of SUMO files, .sumocfg or .toml")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario setting, as for cosim run (repeatable)",
    )


def _overrides(items: list[str]) -> dict[str, object]:
    out: dict[str, object] = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ScenarioError(f"--set {item!r}: expected KEY=VALUE, e.g. tracker.alpha=10")
        out[key.strip()] = value.strip()
    return out


def run(args: argparse.Namespace) -> ExitCode:
    try:
        scenario = load_scenario(args.scenario, _overrides(args.set))
    except ScenarioError as exc:
        for line in str(exc).splitlines():
            print(f"cosim check: error: {line}", file=sys.stderr)
        return ExitCode.BAD_INPUT
    from cosim.cli.preflight_cache import fresh_preflight  # SUMO's tools: only to check
    from cosim.runtime.preflight import errors_of

    findings = fresh_preflight(scenario)  # always checked afresh; a clean result kept for run
    for finding in findings:
        print(f"cosim check: {finding}", file=sys.stderr)
    files = scenario.files
    print(
        f"scenario {scenario.name}: junction {', '.join(scenario.control_zone.ids)}, "
        f"net {files.net}, routes {files.routes}, sumocfg {files.sumocfg or '(none)'}; "
        f"{len(scenario.defaulted)} keys from the defaults"
    )
    errors = errors_of(findings)
    if errors:
        print(f"cosim check: {len(errors)} error(s); the run would not start", file=sys.stderr)
        return ExitCode.BAD_INPUT
    print("ok")
    return ExitCode.OK
