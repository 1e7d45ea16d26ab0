"""State gate of the sim node: which fleet answers and vehicle states it accepts.

A fleet answers step ``k`` with one :class:`~cosim.bus.messages.FleetDone` on
``fleet/<name>/done``. The gate decodes each one and takes it, or counts why not
(:class:`~cosim.bus.rejects.RejectCounter`, per key class and reason):

- the answer: undecodable (the decoder's reason), ``foreign_run``, ``wrong_fleet``
  (the key names another fleet than the message), ``stale`` / ``future`` (another
  step), ``duplicate`` (that fleet already answered step ``k``);
- each state (row) in a taken answer: ``duplicate`` (that vehicle already has a
  state), ``not_controlled``, ``not_owner`` (the vehicle is another fleet's),
  ``implausible_speed`` (faster than ``PLAUSIBLE_SPEED_FACTOR`` times the planner's
  ``v_max``) and ``implausible_jump`` (farther from the vehicle's state at step ``k``
  than it can move in one step at the higher of the two speeds plus ``a_bound * dt``,
  plus :data:`JUMP_MARGIN_M`).

A rejected message never moves a vehicle. No bus, no SUMO here: the caller drains
the inbox and hands the ``(key, payload)`` pairs in.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field

import numpy as np

from cosim.bus import messages as msg
from cosim.bus.codecs import state_rows
from cosim.bus.rejects import RejectCounter
from cosim.errors import MessageError

PLAUSIBLE_SPEED_FACTOR = 2.0  # states faster than this times planner.v_max are rejected
JUMP_MARGIN_M = 1.0  # a state farther than speed * dt + this from the last one is rejected


@dataclass
class StepAnswers:
    """What the gate has taken for step ``step`` so far.

    ``owners`` maps each controlled vehicle to the fleet whose state is expected,
    ``poses`` each to its state ``X`` at this step (the plausibility reference);
    ``done`` collects the fleets that answered, ``states`` the accepted states, each a
    row of :data:`cosim.bus.codecs.STATE_COLUMNS` (a view of its answer's rows).
    """

    step: int
    owners: Mapping[str, str]
    poses: Mapping[str, Sequence[float]]
    done: set[str] = field(default_factory=set)
    states: dict[str, np.ndarray] = field(default_factory=dict)


@dataclass(frozen=True)
class Answer:
    """A fleet answer the gate took (for the dashboards' feed and the roster)."""

    fleet: str
    t: float
    payload: bytes


class StateGate:
    """Acceptance checks of the fleets' answers (module docstring).

    Parameters
    ----------
    run : str
        This run's name.
    fleet_of : callable
        The fleet named by a ``fleet/<name>/done`` key (:meth:`cosim.bus.keys.Keys.fleet_of`).
    plausible_speed : float
        Highest accepted speed [m/s].
    a_bound : float
        Largest acceleration magnitude [m/s^2].
    dt : float
        SUMO step [s].
    rejected : RejectCounter
        Where rejections are counted.
    """

    def __init__(
        self,
        run: str,
        fleet_of: Callable[[str], str | None],
        plausible_speed: float,
        a_bound: float,
        dt: float,
        rejected: RejectCounter,
    ) -> None:
        self.run = run
        self.fleet_of = fleet_of
        self.plausible_speed = plausible_speed
        self.a_bound = a_bound
        self.dt = dt
        self.rejected = rejected

    def admit(self, messages: Iterable[tuple[str, bytes]], answers: StepAnswers) -> list[Answer]:
        """Check the ``(key, payload)`` answers in order into ``answers``; the taken ones."""
        k = answers.step
        taken: list[Answer] = []
        for key, payload in messages:
            try:
                m = msg.decode(msg.FleetDone, payload)
            except MessageError as exc:
                self.rejected.count(key, msg.reason(exc), exc)
                continue
            if m.run != self.run:
                self.rejected.count(key, "foreign_run")
            elif self.fleet_of(key) != m.fleet:
                self.rejected.count(key, "wrong_fleet")
            elif m.step != k:
                self.rejected.count(key, "stale" if m.step < k else "future")
            elif m.fleet in answers.done:
                self.rejected.count(key, "duplicate")
            else:
                answers.done.add(m.fleet)
                taken.append(Answer(m.fleet, m.t, payload))
                self._accept(key, m, answers)
        return taken

    def _accept(self, key: str, m: msg.FleetDone, answers: StepAnswers) -> None:
        """Take the states of ``m``'s rows, or count why not, row by row."""
        k, fleet = answers.step, m.fleet
        rows = state_rows(m)
        states, owners = answers.states, answers.owners
        for vid, i, X in zip(m.ids, range(len(m.ids)), rows[:, :6].tolist(), strict=True):
            if vid in states:
                self.rejected.count(key, "duplicate")
            elif vid not in owners:
                self.rejected.count(key, "not_controlled")
            elif fleet != owners[vid]:
                self.rejected.count(key, "not_owner")
            else:
                reason = self.implausible(X, answers.poses.get(vid))
                if reason:
                    self.rejected.count(key, reason, f"{vid} at step {k}")
                else:
                    states[vid] = rows[i]

    def implausible(self, X: Sequence[float], prev: Sequence[float] | None) -> str:
        """Why a well-formed state ``X`` cannot follow ``prev`` (the vehicle's ``X`` at
        this step, if known) physically; "" if it can."""
        speed = math.hypot(X[3], X[4])
        if speed > self.plausible_speed:
            return "implausible_speed"
        if prev is not None:
            reach = (max(speed, math.hypot(prev[3], prev[4])) + self.a_bound * self.dt) * self.dt
            if math.hypot(X[0] - prev[0], X[1] - prev[1]) > reach + JUMP_MARGIN_M:
                return "implausible_jump"
        return ""
