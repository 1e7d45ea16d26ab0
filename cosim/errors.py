"""Exception family of the :mod:`cosim` package.

Each error also subclasses the builtin it resembles, so callers may catch either
(``except ValueError`` keeps working), as python-control does. The CLI
(:mod:`cosim.cli.exit_codes`) maps :class:`ScenarioError`, :class:`NotARunFolder`
and :class:`UsageError` to exit code 2 (bad input); a run that fails for any other
:class:`CosimError` exits with code 1.
"""

from __future__ import annotations

__all__ = [
    "BusError",
    "CosimError",
    "FleetError",
    "MessageError",
    "NotARunFolder",
    "ScenarioError",
    "SumoError",
    "UsageError",
]


class CosimError(Exception):
    """Base class of every error raised by :mod:`cosim`."""


class ScenarioError(CosimError, ValueError):
    """A scenario folder, ``scenario.toml`` or command-line override is invalid.

    The message names the file, the dotted key, the offending value and what was
    expected. The CLI maps it to exit code 2 (bad input).
    """


class BusError(CosimError, RuntimeError):
    """The Zenoh bus failed: session not opened, peer lost, deadline missed."""


class MessageError(CosimError, ValueError):
    """A message on the bus is malformed, stale, duplicate or physically implausible."""


class SumoError(CosimError, RuntimeError):
    """SUMO (libsumo) could not be started or failed during a run."""


class FleetError(CosimError, RuntimeError):
    """Fleets did not join the run (fewer live fleets than asked for in time)."""


class NotARunFolder(CosimError, ValueError):  # noqa: N818 (reads as a sentence)
    """A path given as a run folder is not one (``config.json``, ``manifest.json``, ``record/``)."""


class UsageError(CosimError, ValueError):
    """A command-line argument is invalid or cannot be used.

    A bad option value, an ``--out`` folder that is not empty, a run name or
    endpoint nobody answers on.

    The CLI maps it to exit code 2 (bad input), like an argparse usage error.
    """
