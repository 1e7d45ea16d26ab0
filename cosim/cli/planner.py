"""``cosim planner --run RUN --junction J``: the planner of one junction of a running run.

It joins the run's Zenoh network (standard flags), fetches the resolved scenario from
the sim, reads junction J from the network, announces itself (``alive/planner-J``) and
answers every planning request of the sim in lockstep until the sim ends the run
(``end``) or disappears (:mod:`cosim.runtime.planner_remote`). With ``--secure DIR``
it presents ``DIR/planner-J.crt`` (common name ``planner:planner-J``), which the run's
ACL admits only for ``planner/J/done`` and ``alive/planner-J``. Start the run with
``cosim run SCENARIO --planners external`` (or ``--planners spawn``: the run starts one
such process per controlled junction itself).

Exit codes: 0 the run ended, 1 the sim vanished, 2 bad input (flags, a junction the run
does not control, or no run of that name answered within ``--timeout``).
"""

from __future__ import annotations

import argparse
import logging
import sys

from cosim.bus.config import BusConfig, add_zenoh_arguments
from cosim.bus.keys import Keys
from cosim.bus.security import add_security_arguments, planner_node_name, secured
from cosim.cli.exit_codes import ExitCode
from cosim.cli.joining import fetch_scenario, serve
from cosim.errors import UsageError

log = logging.getLogger(__name__)


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(name, help="plan one junction of a running run", description=__doc__)
    p.add_argument("--run", required=True, dest="run_name", help="run name (printed by cosim run)")
    p.add_argument("--junction", required=True, help="the controlled junction to plan")
    p.add_argument(
        "--timeout", type=float, default=60.0, help="wall seconds to wait for the run's sim"
    )
    add_zenoh_arguments(p)
    add_security_arguments(p)  # its certificate is DIR/planner-<junction>.crt


def run(args: argparse.Namespace) -> ExitCode:
    args.error_label = f"cosim planner {args.junction}"
    keys = Keys(args.run_name)
    from cosim.bus.session import Bus  # Zenoh and SUMO's tools: only to run
    from cosim.runtime.junctions import scenario_junction
    from cosim.runtime.planner_node import PlannerNode
    from cosim.runtime.planner_remote import PlannerProcess
    from planner import CrossingPlanner

    config = secured(BusConfig.from_args(args), args.secure, planner_node_name(args.junction))
    with Bus(config) as bus:
        scenario = fetch_scenario(
            bus,
            keys,
            args.run_name,
            args.timeout,
            config.connect,
            f"cosim run --run {args.run_name} --planners external",
        )
        if args.junction not in scenario.control_zone.ids:
            raise UsageError(
                f"--junction {args.junction!r}: expected one of the run's controlled junctions "
                f"{', '.join(scenario.control_zone.ids)}"
            )
        geometry = scenario_junction(scenario, args.junction)
        node = PlannerNode(bus, keys, CrossingPlanner(geometry, scenario.planner))
        process = PlannerProcess(bus, keys, node)
        log.info("planner %s joined run %s", args.junction, args.run_name)
        if not serve(bus, keys, process):
            print(
                f"cosim planner {args.junction}: the sim of {args.run_name!r} is gone",
                file=sys.stderr,
            )
            return ExitCode.FAILED
        print(
            f"cosim planner {args.junction}: run {args.run_name!r} ended ({process.ended}); "
            f"{process.steps} steps planned",
            file=sys.stderr,
        )
        return ExitCode.OK
