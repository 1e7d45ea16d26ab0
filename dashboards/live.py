"""Live source: a run's keys on the bus into a :class:`~dashboards.model.Board`.

The dashboard is a passive listener: it declares no liveliness token (the sim
would not mistake it for a fleet anyway: fleets are ``alive/fleet-*``) and
publishes nothing, so joining or leaving never changes the run. Zenoh
callbacks only append the payload to an inbox; one worker thread decodes and
validates with the run's own message schema (:mod:`cosim.messages`) and feeds
the board. A message that does not decode is counted (``Board.rejected``) and
dropped. If the worker falls behind, world snapshots older than the newest
``MAX_WORLD_BACKLOG`` are skipped (counted in ``Board.skipped``): the page shows the
present, and the sim's publisher never waits on the dashboard's Python.
"""

from __future__ import annotations

import json
import logging
import time

import numpy as np

from cosim import messages as msg
from cosim.bus import Bus, Inbox
from cosim.errors import CosimError
from cosim.keys import Keys
from dashboards.model import Board, Source, sample_path

log = logging.getLogger(__name__)

MAX_WORLD_BACKLOG = 20


class RunNotFoundError(CosimError, RuntimeError):
    """No sim answered for the run on the bus."""


def fetch_config(bus: Bus, keys: Keys, wait_s: float) -> dict:
    """The run's resolved scenario (the sim's ``scenario`` queryable), waiting up to ``wait_s``."""
    deadline = time.monotonic() + wait_s
    while True:
        payload = bus.fetch(keys.scenario, timeout=min(2.0, max(0.1, wait_s)))
        if payload is not None:
            try:
                return json.loads(payload)
            except ValueError as exc:
                raise RunNotFoundError(
                    f"run {keys.run!r}: its scenario is not JSON: {exc}"
                ) from None
        if time.monotonic() >= deadline:
            raise RunNotFoundError(
                f"no run {keys.run!r} answered on the bus within {wait_s:g} s: start it with "
                f"`cosim run SCENARIO --run {keys.run} -l tcp/127.0.0.1:PORT` and pass "
                f"`-e tcp/127.0.0.1:PORT` here (or the router's endpoint with -m client)"
            )
        time.sleep(0.2)


class LiveSource(Source):
    """Subscribes to ``keys``'s world, states, plans and end; feeds ``board``.

    World snapshots, plans and the end are queued and all decoded (the gauges
    see every step). The vehicles' states are read from the fleets' answers
    (``fleet/<name>/done``, one message per fleet and step that the fleets send
    anyway), not from ``vehicle/<id>/state``: a fleet publishes those only while
    someone subscribes, and they would cost the run one put per vehicle and step.
    The page needs only the latest: the callback keeps the newest payload per
    fleet (no decoding in Zenoh's thread), and the worker decodes those at most
    every ``state_period`` wall seconds.
    """

    name = "dashboard-live"

    def __init__(self, bus: Bus, keys: Keys, board: Board, state_period: float = 0.05) -> None:
        self.bus, self.keys, self.board = bus, keys, board
        self.state_period = state_period
        self.inbox = Inbox()
        for key in (keys.world, keys.all_plans, keys.end):
            bus.subscribe(key, self.inbox)
        self._latest: dict[str, bytes] = {}
        bus.subscribe(keys.all_fleet_done, _LatestInbox(self._latest))
        self._next_states = 0.0
        self._init_thread()

    def _loop(self) -> None:
        while not self._stop.is_set():
            first = self.inbox.get(timeout=self.state_period)
            batch = ([first] if first is not None else []) + self.inbox.drain()
            worlds = [i for i, (k, _) in enumerate(batch) if k == self.keys.world]
            skip = set(worlds[:-MAX_WORLD_BACKLOG]) if len(worlds) > MAX_WORLD_BACKLOG else set()
            self.board.skipped += len(skip)
            for i, (key, payload) in enumerate(batch):
                if i not in skip:
                    self.handle(key, payload)
            now = time.monotonic()
            if now >= self._next_states and self._latest:
                self._next_states = now + self.state_period
                self.take_states()

    def take_states(self) -> None:
        """Decode the newest state of every vehicle that sent one since the last call."""
        latest = self._latest
        for key in list(latest):
            payload = latest.pop(key, None)
            if payload is not None:
                self.handle(key, payload)

    def apply_state(self, s: msg.VehicleState) -> None:
        err = s.error if len(s.error) == 3 else [float("nan")] * 3
        self.board.on_state(  # the state after step k is the pose of snapshot k + 1
            s.id,
            s.step + 1,
            err[0],
            err[1],
            s.filter.active > 0,
            s.filter.hold > 0,
            s.fleet,
            (s.reference[0], s.reference[1]) if len(s.reference) >= 2 else None,
        )

    def handle(self, key: str, payload: bytes) -> None:
        """Decode one sample and apply it to the board (bad ones are counted)."""
        try:
            if key == self.keys.world:
                w = msg.decode(msg.World, payload)
                self.board.on_world(
                    w.step,
                    w.t,
                    w.ids,
                    np.asarray(w.X, float),
                    np.asarray(w.automated, bool),
                    np.asarray(w.controlled, bool),
                )
            elif key == self.keys.end:
                self.take_states()  # the last states before the end
                self.board.on_end(msg.decode(msg.RunEnd, payload).reason)
            elif key.endswith("/done"):
                for st in msg.decode(msg.FleetDone, payload).states:
                    self.apply_state(st)
            elif key.endswith("/state"):
                self.apply_state(msg.decode(msg.VehicleState, payload))
            elif key.endswith("/plan"):
                p = msg.decode(msg.Plan, payload)
                self.board.on_path(
                    p.id, p.revision, sample_path(p.path_breaks, p.path_coefficients)
                )
        except msg.MessageError as exc:
            self.board.rejected += 1
            log.debug("dashboard: rejected %s: %s", key, exc)


class _LatestInbox(Inbox):
    """Keeps only the newest payload per key (a dict write in Zenoh's thread)."""

    def __init__(self, latest: dict[str, bytes]) -> None:
        super().__init__()
        self.latest = latest

    def _push(self, sample) -> None:
        self.latest[str(sample.key_expr)] = sample.payload.to_bytes()
