"""The deadlock watchdog: vehicles waiting and nobody getting through, for too long.

Each step the sim hands over every vehicle's position and speed and how many vehicles
left the network. The watchdog fires when, for ``timeout`` simulated seconds, no vehicle
has left the network and at least one vehicle has stood still (speed below
``stop_speed``) all that time. It then names who waits for whom: each waiting vehicle
waits for the nearest other vehicle within ``reach`` metres; following these links from
the waiting vehicles ends in a circular wait (two vehicles stopped face to face wait for
each other, the queues behind them wait for them). The nearest vehicle is a geometric
stand-in for "the vehicle that holds it" (the planner's schedule or the filter's
binding row would be the exact one), good for the stall of issue 17: two vehicles face to
face 5 m apart, the filter holding both, nobody through.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

__all__ = ["Deadlock", "Watchdog"]

STOP_SPEED_MS = 0.1  # below this a vehicle stands still
REACH_M = 20.0  # a waiting vehicle waits for the nearest vehicle within this distance


@dataclass(frozen=True)
class Deadlock:
    """What the watchdog saw when it fired.

    Parameters
    ----------
    t : float
        Simulated time [s].
    since : float
        Time [s] of the last vehicle leaving the network (or the start).
    waits_for : dict
        Waiting vehicle -> the vehicle it waits for ("" if none within reach).
    cycle : tuple of str
        A circular wait, in order (empty if the links end without a cycle).
    """

    t: float
    since: float
    waits_for: dict[str, str] = field(default_factory=dict)
    cycle: tuple[str, ...] = ()

    def describe(self) -> str:
        """One line: how long, how many wait, and the circular wait."""
        if self.cycle:
            ring = " -> ".join((*self.cycle, self.cycle[0]))
            who = f"circular wait {ring}"
        else:
            who = (
                "no circular wait found ("
                + ", ".join(f"{a} -> {b or 'nobody'}" for a, b in sorted(self.waits_for.items()))
                + ")"
            )
        return (
            f"deadlock at t = {self.t:.1f} s: nobody left the network since t = "
            f"{self.since:.1f} s and {len(self.waits_for)} vehicle(s) stood still all that "
            f"time; {who}"
        )


class Watchdog:
    """Fires once when vehicles wait and nobody gets through for ``timeout`` seconds.

    Parameters
    ----------
    timeout : float
        Simulated seconds [s] without a vehicle leaving while some vehicle stands still
        (``run.deadlock_timeout``); 0 disables the watchdog.
    """

    def __init__(
        self, timeout: float, stop_speed: float = STOP_SPEED_MS, reach: float = REACH_M
    ) -> None:
        self.timeout, self.stop_speed, self.reach = float(timeout), stop_speed, reach
        self._since: float | None = None
        self._stopped: dict[str, float] = {}  # vehicle -> time it stopped
        self.fired: Deadlock | None = None

    def update(
        self, t: float, vehicles: Mapping[str, tuple[float, float, float]], arrived: int
    ) -> Deadlock | None:
        """One step: ``vehicles`` maps id -> (x, y, speed); ``arrived`` vehicles left."""
        if self.timeout <= 0 or self.fired is not None:
            return None
        if self._since is None or arrived or not vehicles:
            self._since = t
        for vid in [v for v in self._stopped if v not in vehicles]:
            del self._stopped[vid]
        for vid, (_, _, speed) in vehicles.items():
            if speed < self.stop_speed:
                self._stopped.setdefault(vid, t)
            else:
                self._stopped.pop(vid, None)
        if t - self._since < self.timeout:
            return None
        waiting = sorted(v for v, t0 in self._stopped.items() if t - t0 >= self.timeout)
        if not waiting:
            return None
        waits_for = {v: self._nearest(v, vehicles) for v in waiting}
        self.fired = Deadlock(t, self._since, waits_for, self._cycle(waits_for, vehicles))
        return self.fired

    def _nearest(self, vid: str, vehicles: Mapping[str, tuple[float, float, float]]) -> str:
        x, y, _ = vehicles[vid]
        best, best_d = "", self.reach
        for other, (ox, oy, _) in vehicles.items():
            d = math.hypot(ox - x, oy - y)
            if other != vid and d <= best_d:
                best, best_d = other, d
        return best

    def _cycle(
        self, waits_for: dict[str, str], vehicles: Mapping[str, tuple[float, float, float]]
    ) -> tuple[str, ...]:
        for start in waits_for:
            path: list[str] = []
            v = start
            while v and v not in path:
                path.append(v)
                v = waits_for[v] if v in waits_for else self._nearest(v, vehicles)
            if v:
                return tuple(path[path.index(v) :])
        return ()
