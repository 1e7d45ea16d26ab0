"""``cosim fleet --run RUN``: a process that hosts automated vehicles of a running run.

It joins the run's Zenoh network (standard flags), fetches the resolved scenario
from the sim (queryable ``cosim/<run>/scenario``), announces itself with a
liveliness token (``alive/<name>``), takes the vehicles the sim assigns to it and
answers every step until the sim ends the run (``end``) or disappears.

Exit codes: 0 the run ended, 1 the sim vanished or the fleet broke, 2 bad input
(flags, or no run of that name answered within ``--timeout``).
"""

from __future__ import annotations

import argparse
import logging
import os
import socket
import sys

from cosim.bus.config import BusConfig, add_zenoh_arguments
from cosim.bus.keys import Keys
from cosim.bus.security import add_security_arguments, secured
from cosim.cli.exit_codes import ExitCode
from cosim.cli.joining import fetch_scenario, serve
from cosim.errors import UsageError

log = logging.getLogger(__name__)


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(name, help="host automated vehicles of a running run", description=__doc__)
    p.add_argument("--run", required=True, dest="run_name", help="run name (printed by cosim run)")
    p.add_argument("--name", help="fleet name, unique in the run (default fleet-<host>-<pid>)")
    p.add_argument(
        "--timeout", type=float, default=60.0, help="wall seconds to wait for the run's sim"
    )
    add_zenoh_arguments(p)
    add_security_arguments(p)  # its certificate is DIR/<name>.crt


def run(args: argparse.Namespace) -> ExitCode:
    name = args.name or f"fleet-{socket.gethostname()}-{os.getpid()}"
    if not name.startswith("fleet"):
        raise UsageError(f"--name {name!r}: expected a name starting with 'fleet'")
    args.error_label = f"cosim fleet {name}"  # several fleets may share one terminal
    keys = Keys(args.run_name)
    from cosim.bus.session import Bus  # Zenoh and the fleet's kernels: only to run
    from cosim.runtime.fleet_node import FleetNode
    from cosim.runtime.launcher import make_fleet

    config = secured(BusConfig.from_args(args), args.secure, name)
    with Bus(config) as bus:
        scenario = fetch_scenario(
            bus,
            keys,
            args.run_name,
            args.timeout,
            config.connect,
            f"cosim run --run {args.run_name}",
        )
        node = FleetNode(
            bus, keys, name, make_fleet(scenario, scenario.cbf_enabled), scenario.run.dt_sumo
        )
        log.info("%s joined run %s", name, args.run_name)
        if not serve(bus, keys, node):
            print(f"cosim fleet {name}: the sim of {args.run_name!r} is gone", file=sys.stderr)
            return ExitCode.FAILED
        print(
            f"cosim fleet {name}: run {args.run_name!r} ended ({node.ended}); "
            f"{node.steps} steps answered",
            file=sys.stderr,
        )
        return ExitCode.OK
