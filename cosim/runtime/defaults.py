"""Wall-clock defaults of a run's lockstep, shared by the launcher and the command line."""

DEFAULT_DEADLINE_S = 0.5  # wall seconds a distributed fleet has to answer a step
DEFAULT_EMBEDDED_DEADLINE_S = 30.0  # in-process: only a bug can make it miss
DEFAULT_FLEET_TIMEOUT_S = 60.0  # wall seconds to wait for the fleets at the start
