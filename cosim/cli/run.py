"""``cosim run``: a SUMO intersection scenario, headless, with its report.

Exit codes: 0 the run met the safety spec, 1 it did not (or it broke off),
2 bad input (scenario, option). The run folder's path is printed last.
"""

from __future__ import annotations

import argparse
import logging
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import TextIO

from cosim.bus.config import BusConfig, add_zenoh_arguments, free_port
from cosim.bus.security import (
    add_security_arguments,
    ensure_certs,
    planner_node_name,
    secured,
)
from cosim.cli.exit_codes import ExitCode
from cosim.errors import BusError, CosimError, ScenarioError, UsageError
from cosim.report.run_folder import run_name
from cosim.report.summary import summary_text
from cosim.runtime.defaults import DEFAULT_DEADLINE_S, DEFAULT_FLEET_TIMEOUT_S
from cosim.scenario.demand import DEMAND_FOLDER, check_demand, parse_demand, with_demand
from cosim.scenario.loader import available_scenarios, load_scenario

log = logging.getLogger(__name__)
DEFAULT_SCENARIO = "four_way"
DEFAULT_OUT = Path("runs")


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(
        name, help="run a scenario headless and write its run folder", description=__doc__
    )
    p.add_argument(
        "scenario",
        nargs="?",
        default=DEFAULT_SCENARIO,
        help=f"scenario name ({', '.join(available_scenarios())}) or folder "
        f"(default {DEFAULT_SCENARIO})",
    )
    p.add_argument("--until", type=float, help="simulated seconds to run (default: run.duration)")
    p.add_argument("--seed", type=int, help="SUMO seed (default: run.seed)")
    p.add_argument("--out", type=Path, help="run folder (default: runs/<scenario>-<run name>)")
    p.add_argument("--run", dest="run_name", help="run name on the bus (default: generated)")
    p.add_argument("--no-cbf", action="store_true", help="disable the safety filter")
    p.add_argument(
        "--demand",
        metavar="VEH_PER_HOUR",
        help="total demand of a shipped four-way scenario: its route file regenerated "
        "(seeded, sumo_scenarios/demand.py) into the run folder",
    )
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=VALUE",
        help="override a scenario setting, e.g. tracker.alpha=10 (repeatable)",
    )
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.add_argument(
        "--no-html",
        action="store_true",
        help="write report.json only (`cosim report RUN_DIR` builds report.html later)",
    )
    p.add_argument(
        "--fleets",
        default="0",
        metavar="N|external",
        help="0 (default): one fleet in this process; N: spawn N `cosim fleet` processes; "
        "external: wait for fleets started by hand (`cosim fleet --run NAME -e ENDPOINT`)",
    )
    p.add_argument(
        "--planners",
        default="embedded",
        choices=("embedded", "spawn", "external"),
        help="embedded (default): every junction's planner in this process; spawn: one "
        "`cosim planner` process per controlled junction; external: wait for planners "
        "started by hand (`cosim planner --run NAME --junction J -e ENDPOINT`)",
    )
    p.add_argument(
        "--deadline",
        type=float,
        default=DEFAULT_DEADLINE_S,
        help="wall seconds a distributed fleet has to answer a step",
    )
    p.add_argument(
        "--fleet-timeout",
        type=float,
        default=DEFAULT_FLEET_TIMEOUT_S,
        help="wall seconds to wait for the fleets at the start",
    )
    add_zenoh_arguments(p)
    add_security_arguments(p, generate=True)


class Progress:
    """One-line progress bar on stderr (only on a terminal unless forced)."""

    WIDTH = 30

    def __init__(self, stream: TextIO = sys.stderr, enabled: bool | None = None) -> None:
        self.stream = stream
        self.enabled = stream.isatty() if enabled is None else enabled
        self.start = time.perf_counter()
        self._last = -1.0

    def __call__(self, t: float, total: float, row: dict) -> None:
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self._last < 0.2 and t < total - 1e-9:
            return
        self._last = now
        frac = min(1.0, t / total) if total > 0 else 1.0
        filled = int(self.WIDTH * frac)
        rtf = t / max(now - self.start, 1e-9)
        self.stream.write(
            f"\r[{'#' * filled}{'.' * (self.WIDTH - filled)}] {100 * frac:5.1f}% "
            f"t={t:7.1f}/{total:.0f} s  RTF {rtf:6.1f}  vehicles {row['vehicles']:3d} "
            f"controlled {row['controlled']:3d}  min gap {row['min_distance']:6.2f} m"
        )
        self.stream.flush()

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()


def parse_sets(items: list[str]) -> dict[str, str]:
    out = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep or not key.strip():
            raise ScenarioError(f"--set {item!r}: expected KEY=VALUE, e.g. tracker.alpha=10")
        out[key.strip()] = value.strip()
    return out


def parse_fleets(text: str) -> int | str:
    if text == "external":
        return text
    try:
        n = int(text)
    except ValueError:
        n = -1
    if n < 0:
        raise ScenarioError(f"--fleets {text!r}: expected a whole number >= 0 or 'external'")
    return n


def watchable(config: BusConfig, name: str) -> tuple[BusConfig, str]:
    """``config`` with a known endpoint, and the ``cosim dashboard`` command that joins it.

    A peer run without ``-l`` listens on a free loopback port chosen here (rather
    than one Zenoh picks and nobody knows), so a dashboard or a fleet can join.
    """
    proto = "tls" if config.security is not None else "tcp"
    secure = f" --secure {config.security.folder}" if config.security is not None else ""
    if config.config_file is not None:  # the same Zenoh settings as the sim's
        secure += f" -c {config.config_file}"
    if config.mode == "peer":
        if config.listen is None:
            config = replace(config, listen=(f"{proto}/127.0.0.1:{free_port()}",))
        endpoint = (config.listen or (f"{proto}/127.0.0.1:7447",))[0]
        return config, f"cosim dashboard --run {name} -e {endpoint}{secure}"
    endpoint = (config.connect or (f"{proto}/ROUTER:7447",))[0]
    return config, f"cosim dashboard --run {name} -m client -e {endpoint}{secure}"


def run(args: argparse.Namespace) -> ExitCode:
    fleets = parse_fleets(args.fleets)
    if not args.deadline > 0 or not args.fleet_timeout > 0:
        raise ScenarioError(
            f"--deadline {args.deadline} / --fleet-timeout {args.fleet_timeout}: "
            "expected numbers > 0 (wall seconds)"
        )
    try:
        bus_config = BusConfig.from_args(args)
    except BusError as exc:  # before any session is opened it can only be the flags
        raise UsageError(str(exc)) from exc
    overrides: dict[str, object] = dict(parse_sets(args.set))
    if args.until is not None:
        overrides["run.duration"] = args.until
    if args.seed is not None:
        overrides["run.seed"] = args.seed
    if args.no_cbf:
        overrides["cbf.enabled"] = False
    scenario = load_scenario(args.scenario, overrides)
    if args.secure is not None:  # the planners' certificates name the scenario's junctions
        spawned = fleets if isinstance(fleets, int) else 0
        nodes = ["sim", *(f"fleet-{i}" for i in range(1, spawned + 1))]
        if args.planners == "spawn":
            nodes += [planner_node_name(j) for j in scenario.control_zone.ids]
        ensure_certs(args.secure, nodes)
        bus_config = secured(bus_config, args.secure, "sim")
    demand = parse_demand(args.demand) if args.demand is not None else None
    if demand is not None:
        check_demand(scenario, demand)
    from cosim.cli import setup_cache
    from cosim.cli.preflight_cache import cached_preflight  # SUMO's tools: only to run
    from cosim.sumo.checks import ERROR

    # the junctions, lane relations and routes of an earlier run of the same inputs, for
    # the checks (whose findings may not be stored) and the launcher
    stored = setup_cache.install(scenario)
    findings = cached_preflight(scenario)  # before anything is written (cosim check)
    for finding in findings:
        print(f"cosim run: {finding}", file=sys.stderr)
    if any(f.severity == ERROR for f in findings):
        return ExitCode.BAD_INPUT
    name = args.run_name or run_name()
    out = args.out or DEFAULT_OUT / f"{scenario.name}-{name}"
    if out.exists() and any(out.iterdir()):
        raise UsageError(
            f"--out {out}: folder exists and is not empty; "
            "expected a new or empty folder (nothing was overwritten)"
        )
    if demand is not None:
        scenario = with_demand(scenario, demand, out / DEMAND_FOLDER)
    print(
        f"cosim run: scenario {scenario.name}, run {name}, seed {scenario.run.seed}, "
        f"{scenario.run.duration:g} s, safety filter {'on' if scenario.cbf_enabled else 'OFF'}",
        file=sys.stderr,
    )
    bus_config, watch = watchable(bus_config, name)
    print(f"cosim run: watch it live with `{watch}`", file=sys.stderr)
    progress = Progress(enabled=None if not args.quiet else False)
    try:
        from cosim.runtime.launcher import run_scenario  # SUMO and Zenoh: only to run

        outcome = run_scenario(
            scenario,
            out,
            name,
            progress=progress,
            argv=sys.argv,
            bus_config=bus_config,
            fleets=fleets,
            deadline=args.deadline,
            fleet_timeout=args.fleet_timeout,
            planners=args.planners,
            announce=lambda text: print(f"cosim run: {text}", file=sys.stderr),
        )
    except CosimError:
        progress.close()
        print(f"run folder (incomplete): {out}")
        raise
    except KeyboardInterrupt:
        progress.close()
        print(
            f"cosim run: interrupted; partial record in {out} (manifest: complete = false)",
            file=sys.stderr,
        )
        return ExitCode.FAILED
    progress.close()
    if not stored:  # from the memos the run filled: nothing is built again
        setup_cache.store(scenario)
    print(summary_text(outcome.report))
    if not args.no_html:  # after the summary: report.json is written whatever the page does
        from cosim.report.html import write_html

        print(f"report: {write_html(outcome.run_dir, outcome.report)}")
    print(f"run folder: {outcome.run_dir}")
    return ExitCode.OK if outcome.passed else ExitCode.FAILED
