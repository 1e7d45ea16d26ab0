"""How a node opens its Zenoh session: :class:`BusConfig` and the standard Zenoh flags.

Plain Python (Zenoh is imported only when a configuration is turned into a
``zenoh.Config``), so commands can build their parsers and check their flags on a
machine without Zenoh.
"""

from __future__ import annotations

import argparse
import json
import logging
import socket
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

from cosim.errors import BusError

if TYPE_CHECKING:
    import zenoh

    from cosim.bus.security import Security

log = logging.getLogger(__name__)
MODES = ("peer", "client")  # what nodes use; cosim router also opens "router"
DEFAULT_LISTEN = ("tcp/127.0.0.1:0",)
SECURE_DEFAULT_LISTEN = ("tls/127.0.0.1:0",)
LOWLATENCY = "transport/unicast/lowlatency"  # bench/zenoh_lowlatency.json5; not with TLS here


@dataclass(frozen=True)
class BusConfig:
    """How to open the session.

    Parameters
    ----------
    mode : {"peer", "client"}
    connect, listen : tuple of str
        Zenoh endpoints (``tcp/127.0.0.1:7447``); ``listen`` defaults to a free
        loopback port in peer mode and to nothing in client mode.
    config_file : Path or None
        A Zenoh JSON5 configuration file, applied first; flags override it.
    multicast_scouting : bool
        Off by default: peers find each other through ``connect``/``listen``.
    security : cosim.bus.security.Security or None
        TLS with mutual authentication and the run's access control
        (:mod:`cosim.bus.security`); endpoints are then ``tls/...``.
    """

    mode: str = "peer"
    connect: tuple[str, ...] = ()
    listen: tuple[str, ...] | None = None
    config_file: Path | None = None
    multicast_scouting: bool = False
    extra: dict[str, str] = field(default_factory=dict)
    security: Security | None = None

    def __post_init__(self) -> None:
        if self.mode not in (*MODES, "router"):
            raise BusError(f"mode = {self.mode!r}: expected one of {MODES}")

    def to_zenoh(self) -> zenoh.Config:
        """The :class:`zenoh.Config` of this configuration."""
        import zenoh  # here, not at module level: the config is built without Zenoh

        if self.config_file is not None:
            path = Path(self.config_file)
            if not path.is_file():
                raise BusError(f"--config {path}: no such Zenoh configuration file")
            try:
                conf = zenoh.Config.from_file(str(path))
            except Exception as exc:
                raise BusError(f"--config {path}: not a valid Zenoh configuration: {exc}") from None
        else:
            conf = zenoh.Config()
        listen = self.listen
        if listen is None:
            listen = DEFAULT_LISTEN if self.mode == "peer" else ()
            if self.security is not None:
                listen = SECURE_DEFAULT_LISTEN if self.mode == "peer" else ()
        settings = {
            "mode": json.dumps(self.mode),
            "scouting/multicast/enabled": json.dumps(self.multicast_scouting),
            **self.extra,
        }
        if self.security is not None:  # TLS + mTLS + ACL; may not be weakened by `extra`
            settings.update(self.security.settings())
        if self.connect:
            settings["connect/endpoints"] = json.dumps(list(self.connect))
        if listen or self.config_file is None:
            settings["listen/endpoints"] = json.dumps(list(listen))
        for key, value in settings.items():
            try:
                conf.insert_json5(key, value)
            except Exception as exc:
                raise BusError(f"Zenoh setting {key} = {value}: rejected: {exc}") from None
        low = conf.get_json(LOWLATENCY) == "true"
        if low and self.security is None:
            log.warning(
                "%s = true: Zenoh's low-latency transport (zenoh 1.10.2) lost reliable samples"
                " of bursts of 30-70 kB messages on loopback where the default one lost none"
                " (bench/zenoh_burst_loss.py); a lost world or answer is a missed deadline",
                LOWLATENCY,
            )
        if low and self.security is not None:
            from cosim.bus.security import SecurityError

            # zenoh-python 1.10.2's session.info.links() panics on a low-latency
            # transport ("no reactor running"), and the sim checks each fleet's
            # certificate on its link (security.fleet_identity)
            raise SecurityError(
                f"--secure with {LOWLATENCY} = true (from {self.config_file or 'the settings'}):"
                " the fleets' certificates cannot be checked on a low-latency transport"
                " (zenoh-python 1.10 cannot list its links); expected a configuration"
                " without it (the low-latency transport is for plain runs, docs/cosim.md)"
            )
        return conf

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> BusConfig:
        """Configuration from the flags of :func:`add_zenoh_arguments`."""
        return cls(
            mode=args.mode,
            connect=tuple(args.connect or ()),
            listen=tuple(args.listen) if args.listen else None,
            config_file=args.config,
            multicast_scouting=not args.no_multicast_scouting and args.multicast_scouting,
        )


def add_zenoh_arguments(parser: argparse.ArgumentParser) -> None:
    """Add the standard Zenoh flags to ``parser``."""
    g = parser.add_argument_group("zenoh")
    g.add_argument("-m", "--mode", choices=MODES, default="peer", help="session mode")
    g.add_argument(
        "-e", "--connect", action="append", metavar="ENDPOINT", help="endpoint to connect to"
    )
    g.add_argument(
        "-l", "--listen", action="append", metavar="ENDPOINT", help="endpoint to listen on"
    )
    g.add_argument("-c", "--config", type=Path, metavar="FILE", help="Zenoh JSON5 config file")
    g.add_argument(
        "--no-multicast-scouting",
        action="store_true",
        help="disable multicast scouting (the default; kept for Zenoh's standard flag set)",
    )
    g.add_argument(
        "--multicast-scouting", action="store_true", help="enable multicast scouting on the LAN"
    )


def free_port() -> int:
    """A free TCP port on loopback."""
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])
