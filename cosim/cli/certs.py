"""``cosim certs DIR``: a run's certificate authority, node certificates and roster.

    cosim certs runs/certs --fleets 2          # sim, fleet-1, fleet-2, router, dashboard
    cosim certs runs/certs --node fleet-lab3 --host lab3.example.org
    cosim certs runs/certs --ca-cert my-ca.crt --ca-key my-ca.key --fleets 4

Each node's certificate carries ``<role>:<name>`` in its common name and the
``--host`` names (plus localhost, 127.0.0.1, ::1) as subject alternative names.
A folder that already has a CA (with its key) gets only the missing certificates;
``roster.json`` then lists every node, and the access control every node builds
from it admits exactly those. Give each machine ``ca.crt``, ``roster.json`` and its
own ``NAME.crt``/``NAME.key``; ``ca.key`` stays where certificates are issued.
See docs/security.md. Exit codes: 0 written, 2 bad input.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from cosim.bus.security import (
    DEFAULT_DAYS,
    DEFAULT_HOSTS,
    SecurityError,
    default_nodes,
    make_certs,
)
from cosim.cli.exit_codes import ExitCode
from cosim.errors import UsageError


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(
        name,
        help="make a run's CA and node certificates (TLS with mutual authentication)",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("folder", type=Path, metavar="DIR", help="certificate folder (made if needed)")
    p.add_argument("--fleets", type=int, default=1, help="fleet-1 ... fleet-N (default 1)")
    p.add_argument("--dashboards", type=int, default=1, help="dashboard certificates (default 1)")
    p.add_argument(
        "--node",
        action="append",
        default=[],
        metavar="NAME",
        help="one more node (fleet-*, dashboard*, router*, planner*, sim); repeatable",
    )
    p.add_argument(
        "--host",
        action="append",
        default=[],
        metavar="NAME|IP",
        help=f"subject alternative name of every certificate, besides {', '.join(DEFAULT_HOSTS)}",
    )
    p.add_argument("--days", type=int, default=DEFAULT_DAYS, help="validity (default %(default)s)")
    p.add_argument("--ca-cert", type=Path, metavar="FILE", help="your own CA certificate (PEM)")
    p.add_argument("--ca-key", type=Path, metavar="FILE", help="its private key (PEM)")


def run(args: argparse.Namespace) -> ExitCode:
    try:
        if (args.ca_cert is None) != (args.ca_key is None):
            raise SecurityError("--ca-cert and --ca-key go together")
        if args.fleets < 0 or args.dashboards < 0 or args.days < 1:
            raise SecurityError("--fleets, --dashboards: expected >= 0; --days: expected >= 1")
        nodes = list(dict.fromkeys([*default_nodes(args.fleets, args.dashboards), *args.node]))
        hosts = tuple(dict.fromkeys([*DEFAULT_HOSTS, *args.host]))
        ca = (args.ca_cert, args.ca_key) if args.ca_cert is not None else None
        roster = make_certs(args.folder, nodes, hosts, args.days, ca)
    except (SecurityError, OSError, ValueError) as exc:
        raise UsageError(str(exc)) from exc
    print(f"cosim certs: {args.folder}: CA ca.crt, roster of {len(roster)}: {', '.join(roster)}")
    return ExitCode.OK
