"""Live source: a run's keys on the bus into a :class:`~dashboards.model.Board`.

The dashboard is a passive listener: it declares no liveliness token (the sim
would not mistake it for a fleet anyway: fleets are ``alive/fleet-*``) and
publishes nothing, so joining or leaving never changes the run's results. It
subscribes to the run's ``watch`` key (:mod:`cosim.runtime.watch`: a few messages per
wall second, not two per SUMO step), the plans and the end. Zenoh callbacks
only append the payload to an inbox; one worker thread decodes and validates
with the run's own message schema (:mod:`cosim.bus.messages`) and feeds the board.
A message that does not decode is counted (``Board.rejected``) and dropped.

The end is one put: one the sim makes before it knows the dashboard's subscriber (a
dashboard that joins as the run ends) reaches nobody. The board also follows the sim's
liveliness token: the sim gone, or not there when the source starts, without a
:class:`~cosim.bus.messages.RunEnd` received, ends the board with :data:`SIM_GONE`
(a RunEnd that arrives later replaces it; the token's return takes it back).
"""

from __future__ import annotations

import json
import logging
import time

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.session import Bus, Inbox
from cosim.errors import CosimError
from dashboards.model import Board, Source, sample_path

log = logging.getLogger(__name__)

SIM_GONE = "the sim left (its end did not reach the dashboard)"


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
    """Subscribes to ``keys``'s watch, plans and end, and follows the sim's token; feeds
    ``board``.

    The run's per-step keys (``world``, ``fleet/*/done``) are not subscribed to:
    a subscriber in another process costs the run two messages per SUMO step. The
    sim sends instead, while someone listens, a :class:`~cosim.bus.messages.Watch` at
    most 20 times per wall second (:mod:`cosim.runtime.watch`): the latest snapshot, the
    fleets' answers that go with it, and every step's minimum spacing since the
    previous watch, so the spacing gauges count every step. Plans (one per
    re-plan) and the end are few. All are queued and decoded in one worker thread.
    """

    name = "dashboard-live"

    def __init__(self, bus: Bus, keys: Keys, board: Board, period: float = 0.05) -> None:
        self.bus, self.keys, self.board = bus, keys, board
        self.period = period
        self.inbox = Inbox()
        for key in (keys.watch, keys.all_plans, keys.end):
            bus.subscribe(key, self.inbox)
        self.sim = bus.watch_liveliness(keys.alive("sim"))  # history: reported if alive now
        self.end_received = False
        self._init_thread()

    def _loop(self) -> None:
        if not self.bus.alive(self.keys.alive("sim")):  # the run gone before we looked
            self.on_sim(False)
        while not self._stop.is_set():
            first = self.inbox.get(timeout=self.period)
            batch = ([first] if first is not None else []) + self.inbox.drain()
            for key, payload in batch:
                self.handle(key, payload)
            for _, alive in self.sim.drain():
                self.on_sim(bool(alive))

    def on_sim(self, alive: bool) -> None:
        """The sim's token came (``alive``) or went: without a RunEnd received, the board
        ends with :data:`SIM_GONE` when it goes, and no longer when it comes back."""
        if self.end_received:
            return
        if not alive:
            self.board.on_end(SIM_GONE)
        elif self.board.ended == SIM_GONE:
            self.board.on_end(None)

    def apply_done(self, done: msg.FleetDone) -> None:
        """Every vehicle state of one fleet's answer (its rows, each column read once)."""
        col = {name: j for j, name in enumerate(msg.DONE_COLUMNS)}
        rows = msg.floats(done.states, msg.DONE_WIDTH)
        some = ("err_pos", "err_lat", "ref_x", "ref_y", "cbf_active", "cbf_hold")
        values = rows[:, [col[c] for c in some]].tolist()
        for vid, (err, lateral, ref_x, ref_y, active, hold) in zip(done.ids, values, strict=True):
            self.board.on_state(  # the state after step k is the pose of snapshot k + 1
                vid, done.step + 1, err, lateral, active > 0, hold > 0, done.fleet, (ref_x, ref_y)
            )

    def handle(self, key: str, payload: bytes) -> None:
        """Decode one sample and apply it to the board (bad ones are counted)."""
        try:
            if key == self.keys.watch:
                self.apply_watch(msg.decode(msg.Watch, payload))
            elif key == self.keys.end:
                self.board.on_end(msg.decode(msg.RunEnd, payload).reason)
                self.end_received = True
            elif key.endswith("/plan"):
                p = msg.decode(msg.Plan, payload)
                self.board.on_path(
                    p.id, p.revision, sample_path(p.path_breaks, p.path_coefficients)
                )
        except msg.MessageError as exc:
            self.board.rejected += 1
            log.debug("dashboard: rejected %s: %s", key, exc)

    def apply_watch(self, watch: msg.Watch) -> None:
        """The snapshot, then the states that go with it, then the steps' spacing.

        Raises MessageError (nothing applied) if the watch or anything in it does not
        decode or belongs to another run."""
        w = msg.decode(msg.World, watch.world)
        dones = [msg.decode(msg.FleetDone, d) for d in watch.done]
        for m in (w, *dones):
            if m.run != watch.run or watch.run != self.keys.run:
                raise msg.MessageError(f"Watch: carries run {m.run!r}: expected {self.keys.run!r}")
        self.board.on_world(
            w.step,
            w.t,
            w.ids,
            msg.floats(w.X, msg.N_STATE),
            msg.flags(w.automated),
            msg.flags(w.controlled),
            count=False,
            movement=w.movement,
        )
        for done in dones:
            self.apply_done(done)
        self.board.on_trail(watch.trail_ids, watch.trail_xy)
        self.board.on_spacing(
            watch.trace_t, watch.trace_min, watch.trace_low_t, watch.trace_low_pair
        )
