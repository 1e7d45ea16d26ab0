"""The ``cosim`` command: one module per subcommand, :func:`main` maps errors to exit codes.

The only room that imports :mod:`dashboards`.
"""

from cosim.cli.main import entry, main

__all__ = ["entry", "main"]
