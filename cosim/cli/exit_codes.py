"""The exit codes of the ``cosim`` command and which errors map to which.

Commands raise; :func:`cosim.cli.main.main` catches what they raise and turns it
into an exit code with :func:`exit_code_for`. A command returns an
:class:`ExitCode` itself only for a run that completed but failed its spec (or,
like ``cosim report`` over several folders, when it carries on past a bad one).
"""

from __future__ import annotations

from enum import IntEnum

from cosim.bus.security import SecurityError
from cosim.errors import CosimError, NotARunFolder, ScenarioError, UsageError
from tracker.errors import ParameterError, ReferenceDataError

__all__ = ["BAD_INPUT_ERRORS", "ExitCode", "exit_code_for"]


class ExitCode(IntEnum):
    """What the process exit status of a ``cosim`` command means."""

    OK = 0
    FAILED = 1  # the run did not meet its spec, broke off, or a job failed
    BAD_INPUT = 2  # unknown option, malformed file, nonsense parameter (argparse's code too)


BAD_INPUT_ERRORS: tuple[type[Exception], ...] = (
    ScenarioError,
    NotARunFolder,
    UsageError,
    SecurityError,  # a certificate folder that does not fit the node
    ParameterError,  # cosim track: a tracker parameter out of range
    ReferenceDataError,  # cosim track: a malformed reference CSV
)


def exit_code_for(exc: BaseException) -> ExitCode:
    """:attr:`ExitCode.BAD_INPUT` for a bad-input error, :attr:`ExitCode.FAILED` otherwise."""
    if isinstance(exc, BAD_INPUT_ERRORS):
        return ExitCode.BAD_INPUT
    return ExitCode.FAILED


#: What :func:`cosim.cli.main.main` catches and maps; anything else is a bug (traceback).
HANDLED_ERRORS: tuple[type[Exception], ...] = (CosimError, *BAD_INPUT_ERRORS)
