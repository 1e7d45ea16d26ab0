"""``cosim router``: a Zenoh router (a Python session in router mode) for multi-machine runs.

Sim, fleets and dashboards then run in client mode and connect to it::

    cosim router -l tcp/0.0.0.0:7447                     # on the router machine
    cosim run four_way --fleets external --run r1 -m client -e tcp/ROUTER:7447
    cosim fleet --run r1 -m client -e tcp/ROUTER:7447    # on each vehicle machine

A ``zenohd`` built from crates.io serves the same purpose. The router runs until
it gets SIGINT or SIGTERM (or ``--for`` wall seconds have passed).
"""

from __future__ import annotations

import argparse
import signal
import threading

from cosim.bus.config import BusConfig
from cosim.bus.security import add_security_arguments, secured
from cosim.cli.exit_codes import ExitCode
from cosim.errors import BusError, UsageError


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(name, help="run a Zenoh router for multi-machine runs", description=__doc__)
    p.add_argument(
        "-l",
        "--listen",
        action="append",
        metavar="ENDPOINT",
        help="endpoint to listen on (default tcp/127.0.0.1:7447)",
    )
    p.add_argument(
        "-e", "--connect", action="append", metavar="ENDPOINT", help="other routers to connect to"
    )
    p.add_argument("--for", dest="duration", type=float, help="stop after this many wall seconds")
    add_security_arguments(p, cert_name="router")


def run(args: argparse.Namespace) -> ExitCode:
    from cosim.bus.session import Bus  # Zenoh: only to run

    proto = "tls" if args.secure is not None else "tcp"
    listen = tuple(args.listen or (f"{proto}/127.0.0.1:7447",))
    stop = threading.Event()
    previous = {
        sig: signal.signal(sig, lambda *_: stop.set()) for sig in (signal.SIGINT, signal.SIGTERM)
    }
    try:
        config = BusConfig(mode="router", listen=listen, connect=tuple(args.connect or ()))
        with Bus(secured(config, args.secure, args.cert_name)) as bus:
            print(f"cosim router {bus.zid} listening on {', '.join(listen)}", flush=True)
            stop.wait(args.duration)
    except BusError as exc:  # a router that cannot listen: the endpoints given are bad
        raise UsageError(str(exc)) from exc
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)
    return ExitCode.OK
