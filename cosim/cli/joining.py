"""What a process joining a run (``cosim fleet``, ``cosim planner``) does: fetch the run's
resolved scenario from the sim's queryable and load it, then serve until the run ends or
its sim is gone."""

from __future__ import annotations

import json
import tempfile
import time
from pathlib import Path
from typing import TYPE_CHECKING, Protocol

from cosim.bus.keys import Keys
from cosim.errors import UsageError
from cosim.scenario.loader import Scenario, load_scenario

if TYPE_CHECKING:  # the session imports Zenoh: not at parse time
    from cosim.bus.session import Bus

FETCH_POLL_S = 2.0  # longest single query; repeated until the timeout
SERVE_POLL_S = 0.2  # longest wait for a message before the sim's liveliness is read again


def fetch_scenario(
    bus: Bus, keys: Keys, run_name: str, timeout: float, connect: tuple[str, ...], started: str
) -> Scenario:
    """The scenario run ``run_name`` serves, waiting up to ``timeout`` wall seconds;
    UsageError naming the run, the command that should be running (``started``) and the
    endpoints tried when none answers."""
    payload = None
    end = time.monotonic() + timeout
    while payload is None and time.monotonic() < end:
        payload = bus.fetch(keys.scenario, timeout=min(FETCH_POLL_S, timeout))
    if payload is None:
        raise UsageError(
            f"no run {run_name!r} answered within {timeout:g} s (is `{started}` running, and "
            f"can this process reach it: --connect {', '.join(connect) or '(none given)'}?)"
        )
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "config.json"
        path.write_text(json.dumps(json.loads(payload)))
        return load_scenario(path)


class _Served(Protocol):
    """A fleet node or a planner process: ``ended`` is set when the sim ends the run."""

    ended: str | None

    def pump(self, timeout: float | None = 0.0) -> int: ...


def serve(bus: Bus, keys: Keys, node: _Served) -> bool:
    """Pump ``node`` until it reports the run's end (True) or the sim's liveliness token,
    once seen, goes away (False: the sim is gone without ending the run)."""
    sim_alive = bus.watch_liveliness(keys.alive("sim"))
    seen_sim = False
    while node.ended is None:
        node.pump(timeout=SERVE_POLL_S)
        for _, alive in sim_alive.drain():
            if alive:
                seen_sim = True
            elif seen_sim:
                return False
    return True
