"""The watchers' key: what a dashboard needs, at a low wall-clock rate.

A process that subscribes to the run's per-step keys (``world``, ``fleet/*/done``)
costs the run: Zenoh then serialises and sends two messages per SUMO step to it
(``bench/dashboard_load.py`` measures the cost; docs/measured.md). The sim therefore
publishes one :class:`~cosim.bus.messages.Watch` on ``cosim/<run>/watch`` at most
``1 / period`` times per wall second, and only while someone subscribes to it:

- the world snapshot of step k, as published (its bytes, no re-encoding);
- the fleets' answers of step k-1 that arrived since the previous watch (their
  states are the poses of snapshot k, so poses, references and errors belong
  together);
- the minimum spacing of every step since the previous watch (steps below
  ``d_min`` and the lowest spacing are counted exactly, not sampled);
- the automated vehicles' centres every ``TRAIL_EVERY_STEPS`` steps (the page's trails).

With nobody subscribed every call is one attribute read.
"""

from __future__ import annotations

import math
import time
from collections.abc import Sequence

import numpy as np

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.session import Bus

WATCH_PERIOD_S = 0.05  # wall seconds between two watches (20 per second)
TRAIL_EVERY_STEPS = 5  # a trail sample of the automated vehicles every this many steps


class WatchFeed:
    """Collects, between two watches, what the sim already has; publishes it.

    Parameters
    ----------
    bus, keys : the sim's bus and the run's keys.
    period : float
        Minimum wall time between two watches [s].
    """

    def __init__(self, bus: Bus, keys: Keys, period: float = WATCH_PERIOD_S) -> None:
        self.bus, self.keys, self.period = bus, keys, period
        self.interest = bus.interest(keys.watch)
        self.published = 0
        self._reset()
        self._next = 0.0
        self._world: tuple[int, float, bytes, list[bytes]] | None = None

    def _reset(self) -> None:
        self._done: dict[str, bytes] = {}
        self._trace_step = -1
        self._trace_t: list[float] = []
        self._trace_min: list[float] = []
        self._low = (math.inf, math.nan, "")  # lowest spacing since the last watch, t, pair
        self._trail_ids: list[list[str]] = []
        self._trail_xy: list[list[float]] = []

    def done(self, fleet: str, payload: bytes) -> None:
        """A fleet's valid answer (its newest one is sent with the next watch)."""
        if self.interest.any:
            self._done[fleet] = payload

    def spacing(self, k: int, t: float, distance: float, pair: str) -> None:
        """Step k's minimum spacing over pairs involving an automated vehicle [m]."""
        if not self.interest.any:
            return
        if self._trace_step < 0:
            self._trace_step = k
        self._trace_t.append(t)
        self._trace_min.append(distance)
        if distance < self._low[0]:
            self._low = (distance, t, pair)

    def trail(
        self, k: int, ids: list[str], X: np.ndarray, automated: Sequence[bool] | np.ndarray
    ) -> None:
        """Every ``TRAIL_EVERY_STEPS`` steps: the automated vehicles' centres (``X[:, :2]``)."""
        if not self.interest.any or k % TRAIL_EVERY_STEPS:
            return
        rows = [i for i, a in enumerate(automated) if a]
        self._trail_ids.append([ids[i] for i in rows])
        self._trail_xy.append(X[rows, :2].ravel().tolist())

    def world(self, k: int, t: float, payload: bytes) -> None:
        """Step k's snapshot was published: send a watch if one is due."""
        if not self.interest.any:
            if self._trace_t or self._done or self._trail_ids:
                self._reset()
            return
        self._world = (k, t, payload, list(self._done.values()))  # the answers of step k-1
        now = time.monotonic()
        if now >= self._next:
            self._next = now + self.period
            self._publish()

    def flush(self) -> None:
        """Send what is pending (the run's end: its last steps' spacing), with the last
        snapshot and the answers that go with it (not the last step's: they are the
        poses after it, of a snapshot that was never taken)."""
        if self.interest.any and self._world is not None:
            self._publish()

    def _publish(self) -> None:
        k, t, payload, done = self._world  # type: ignore[misc]
        low, low_t, low_pair = self._low
        watch = msg.Watch(
            schema=msg.SCHEMA,
            run=self.keys.run,
            step=k,
            t=t,
            world=payload,
            done=done,
            trace_step=max(self._trace_step, 0),
            trace_t=self._trace_t,
            trace_min=self._trace_min,
            trace_low_t=low_t if math.isfinite(low) else t,
            trace_low_pair=low_pair,
            trail_ids=self._trail_ids,
            trail_xy=self._trail_xy,
        )
        self.bus.put(self.keys.watch, msg.encode(watch))
        self.published += 1
        self._reset()
