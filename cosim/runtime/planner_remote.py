"""Planners as their own processes (``cosim planner --run NAME --junction J``), in lockstep.

The sim side, :class:`PlannerClients`, stands where the embedded
:class:`~cosim.runtime.planner_node.PlannerNode` stands (``SimNode(planner=...)``): for
step k it publishes the world snapshot before the plans on ``planner/request``, with
the plan revisions of step k-1 in ``revisions``, waits until the planner of every
controlled junction answered step k on ``planner/<junction>/done`` (its revisions and
its new plans and its events, which the sim records), publishes the plans of each
answer on ``vehicle/<id>/plan`` and returns the merged revisions; the sim then publishes
the world. The sim is the only publisher of plans (the ACL of a secure run admits a
planner process only ``planner/<its junction>/done`` and its token): it publishes a
plan of a done only for a vehicle on that junction's movements in the step's snapshot
and counts any other (``not_owned``) under ``sim-planners`` in ``rejected_messages``.

Failover: a planner process whose liveliness token disappears, or that misses the
deadline, loses its junction to the sim: from that step on the sim plans that junction
itself with a planner of its own (``takeover(junction)``, recorded as ``planner_down``
and ``planner_takeover`` events). The sim hears every plan, so each vehicle of that
junction enters the sim's planner at the reference of the plan the lost process had
published (the same rule as a handover between junctions; the plans of an answer that
never came were never published, so the fleets hold no plan the sim's planner does not
know): no jump in the reference, and the vehicles go on under control. A process that
answers again is not taken back.

The process side, :class:`PlannerProcess`, holds one :class:`PlannerNode` with the
planner of its junction and sends its plans in its answer. It hears every plan the sim
publishes (``vehicle/*/plan``): a vehicle entering
its junction from another junction's planner enters at the reference of that plan,
and before it plans a step it waits until it holds the revision the request lists for
each such vehicle, so the plans do not depend on message timing (the same plans as
the embedded run, ``tests/cosim/test_planner_process.py``).
"""

from __future__ import annotations

import logging
import time
from collections.abc import Callable, Collection, Iterable, Mapping, Sequence

import msgspec

from cosim.bus import messages as msg
from cosim.bus.codecs import trajectory_arrays
from cosim.bus.keys import Keys
from cosim.bus.rejects import RejectCounter
from cosim.bus.security import admits_planner
from cosim.bus.session import Bus
from cosim.errors import FleetError, MessageError
from cosim.runtime.planner_node import PlannerNode
from planner import Trajectory, TrajectoryError, check_kernels

log = logging.getLogger(__name__)

PLANNER_PREFIX = "planner-"  # liveliness token of a planner process: alive/planner-<junction>


class PlannerClients:
    """The sim's side of planner processes (module docstring).

    Parameters
    ----------
    bus : Bus
    keys : Keys
    junctions : sequence of str
        The controlled junctions, each served by one planner process.
    local_nodes : sequence of callables
        In-process nodes' ``pump`` (the embedded fleet), called while waiting.
    deadline : float
        Wall seconds every planner has to answer a step.
    on_event : callable, optional
        ``on_event(step, t, vehicle, kind, detail)``: the planners' events, in junction order.
    make_planner : callable, optional
        ``make_planner(junction)``: a planner node of that one junction for the sim to
        take a lost process's junction over; None: a lost process ends the run.
    movements : mapping of str to collection of str, optional
        Junction -> its movement ids: a plan in a junction's answer is published only
        for a vehicle on one of them in the step's snapshot. None: no such check.
    """

    def __init__(
        self,
        bus: Bus,
        keys: Keys,
        junctions: Sequence[str],
        local_nodes: Sequence[Callable[[], int]] = (),
        deadline: float = 5.0,
        on_event: Callable[[int, float, str, str, str], None] | None = None,
        make_planner: Callable[[str], PlannerNode] | None = None,
        movements: Mapping[str, Collection[str]] | None = None,
    ) -> None:
        self.bus, self.keys, self.junctions = bus, keys, tuple(junctions)
        self.movements = (
            {j: frozenset(m) for j, m in movements.items()} if movements is not None else None
        )
        self.local_nodes = list(local_nodes)
        self.deadline = deadline
        self.on_event = on_event
        self.request_pub = bus.publisher(keys.planner_request)
        self.done = bus.subscribe(keys.all_planner_done)
        self.rejected = RejectCounter("sim-planners")
        self.previous: dict[str, int] = {}
        self.alive = bus.watch_liveliness(keys.all_alive)
        self.live: set[str] = set()
        self.plans = bus.subscribe(keys.all_plans)
        self._heard: dict[str, msg.Plan] = {}  # vehicle -> its last plan on the bus
        self.make_planner = make_planner
        self.taken: dict[str, PlannerNode] = {}  # junction -> the sim's own planner of it
        self.takeovers: list[tuple[int, str, str]] = []  # step, junction, why

    def wait_for_planners(self, timeout: float) -> list[str]:
        """Block until every junction's planner process has its liveliness token (or
        ``timeout`` wall seconds); the junctions whose planner is up."""
        end = time.perf_counter() + timeout
        while True:
            self._liveliness()
            up = [j for j in self.junctions if j in self.live]
            remaining = end - time.perf_counter()
            if len(up) == len(self.junctions) or remaining <= 0:
                return up
            self.bus.activity.clear()
            self.bus.activity.wait(min(remaining, 0.5))

    def _liveliness(self) -> list[str]:
        """Apply liveliness changes; the junctions whose process went away."""
        lost = []
        for key, alive in self.alive.drain():
            node = self.keys.node_of(key) or ""
            if node.startswith(PLANNER_PREFIX):
                junction = node[len(PLANNER_PREFIX) :]
                if alive and junction not in self.live and not admits_planner(self.bus, junction):
                    self.rejected.count(key, "identity", "no link with that planner's certificate")
                elif alive:
                    self.live.add(junction)
                elif junction in self.live:
                    self.live.discard(junction)
                    lost.append(junction)
        return lost

    def _hear_plans(self) -> None:
        for key, payload in self.plans.drain():
            try:
                m = msg.decode(msg.Plan, payload)  # the trajectory is built only when needed
            except MessageError as exc:
                self.rejected.count(key, msg.reason(exc), exc)
                continue
            if m.run != self.keys.run or self.keys.vehicle_of(key) != m.id:
                self.rejected.count(key, "foreign_run")
                continue
            if m.id not in self._heard or m.revision > self._heard[m.id].revision:
                self._heard[m.id] = m
            if self.taken:
                self._note(m, self.taken.values())

    def _note(self, m: msg.Plan, nodes: Iterable[PlannerNode]) -> None:
        try:
            trajectory = Trajectory.from_arrays(trajectory_arrays(m))
        except (TrajectoryError, ValueError) as exc:
            self.rejected.count(self.keys.plan(m.id), "invalid", exc)
            return
        for node in nodes:
            node.note_plan(m.id, m.revision, trajectory)

    def takeover(self, world: msg.World, junction: str, why: str) -> None:
        """The sim plans ``junction`` from this step on (module docstring)."""
        if self.make_planner is None:
            raise FleetError(
                f"step {world.step}: the planner process of {junction} {why} "
                "(no planner failover: the run has no planner of its own)"
            )
        node = self.make_planner(junction)
        self._hear_plans()
        for vehicle in world.ids:  # the plans of the vehicles in the network now
            if vehicle in self._heard:
                self._note(self._heard[vehicle], [node])
        self.taken[junction] = node
        self.takeovers.append((world.step, junction, why))
        log.warning("step %d: the planner of %s %s; the sim plans it", world.step, junction, why)
        if self.on_event is not None:
            self.on_event(world.step, world.t, "", "planner_down", f"{junction} ({why})")
            self.on_event(world.step, world.t, "", "planner_takeover", junction)

    def __call__(self, world: msg.World) -> dict[str, int]:
        request = msgspec.structs.replace(world, revisions=dict(self.previous))
        for junction in self._liveliness():
            if junction not in self.taken:
                self.takeover(world, junction, "is gone (liveliness)")
        self.request_pub.put(msg.encode(request))
        answers: dict[str, msg.PlannerDone] = {}
        end = time.perf_counter() + self.deadline
        waiting = [j for j in self.junctions if j not in self.taken]
        while len(answers) < len(waiting):
            self.bus.activity.clear()
            for pump in self.local_nodes:
                pump()
            for key, payload in self.done.drain():
                try:
                    done = msg.decode(msg.PlannerDone, payload)
                except MessageError as exc:
                    self.rejected.count(key, msg.reason(exc), exc)
                    continue
                if done.run != self.keys.run:
                    self.rejected.count(key, "foreign_run")
                elif key != self.keys.planner_done(done.junction):
                    self.rejected.count(key, "not_owned")
                elif done.junction not in self.junctions:
                    self.rejected.count(key, "unknown_junction")
                elif done.step != world.step or done.junction not in waiting:
                    self.rejected.count(key, "stale")
                else:
                    answers[done.junction] = done
            for junction in self._liveliness():
                if junction in waiting and junction not in answers:
                    self.takeover(world, junction, "is gone (liveliness)")
                    waiting.remove(junction)
            remaining = end - time.perf_counter()
            if len(answers) < len(waiting):
                if remaining <= 0:
                    for junction in [j for j in waiting if j not in answers]:
                        self.takeover(world, junction, f"missed the {self.deadline:g} s deadline")
                        waiting.remove(junction)
                    break
                self.bus.activity.wait(min(remaining, 0.5))
        merged: dict[str, int] = {}
        for junction in self.junctions:
            if junction in answers:
                done = answers[junction]
                self._relay(world, done)
                merged.update(done.revisions)
                if self.on_event is not None:
                    for vehicle, kind, detail in done.events:
                        self.on_event(world.step, world.t, vehicle, kind, detail)
            elif junction in self.taken:
                node = self.taken[junction]
                self._hear_plans()  # every process's plans of this step are in (their done)
                merged.update(node.handle(request))
        self.previous = merged
        return merged

    def _relay(self, world: msg.World, done: msg.PlannerDone) -> None:
        """Check and publish the plans of ``done`` (module docstring)."""
        key = self.keys.planner_done(done.junction)
        own = self.movements.get(done.junction, frozenset()) if self.movements else None
        rows = {vid: i for i, vid in enumerate(world.ids)}
        for payload in done.plans:
            try:
                m = msg.decode(msg.Plan, payload)
            except MessageError as exc:
                self.rejected.count(key, msg.reason(exc), exc)
                continue
            i = rows.get(m.id)
            if m.run != self.keys.run:
                self.rejected.count(key, "foreign_run")
            elif i is None or (own is not None and world.movement[i] not in own):
                self.rejected.count(key, "not_owned", f"a plan of {m.id} from {done.junction}")
            else:
                self.bus.put(self.keys.plan(m.id), payload)
                if m.id not in self._heard or m.revision > self._heard[m.id].revision:
                    self._heard[m.id] = m
                if self.taken:
                    self._note(m, self.taken.values())


class PlannerProcess:
    """One junction's planner in its own process (module docstring).

    Parameters
    ----------
    bus : Bus
    keys : Keys
    node : PlannerNode
        With the one planner of the junction; its events are sent with each answer.
    wait_s : float
        Wall seconds to wait for a plan a request names before planning anyway.
    """

    def __init__(self, bus: Bus, keys: Keys, node: PlannerNode, wait_s: float = 5.0) -> None:
        if len(node.planners) != 1:
            raise ValueError("PlannerProcess: expected a planner node of one junction")
        self.bus, self.keys, self.node = bus, keys, node
        self.junction = next(iter(node.planners))
        self.events: list[list[str]] = []
        self.outgoing: list[bytes] = []  # the step's plans, sent with its answer
        node.on_event = lambda step, t, vehicle, kind, detail: self.events.append(
            [vehicle, kind, detail]
        )
        node.publish = lambda vehicle, payload: self.outgoing.append(payload)
        self.wait_s = wait_s
        self.inbox = bus.subscribe(keys.planner_request)
        self.plans = bus.subscribe(keys.all_plans)
        bus.subscribe(keys.end, self.inbox)
        self.done_pub = bus.publisher(keys.planner_done(self.junction))
        self.rejected = RejectCounter(f"{PLANNER_PREFIX}{self.junction}")
        # the slot search's compiled checks load at their first call: before the token, so
        # the first search cannot miss the deadline
        check_kernels.warm()
        self.token = bus.token(keys.alive(f"{PLANNER_PREFIX}{self.junction}"))
        self.ended: str | None = None
        self.steps = 0

    def pump(self, timeout: float | None = 0.0) -> int:
        """Handle waiting requests; returns the number of steps answered."""
        answered = 0
        item = self.inbox.get(timeout) if timeout else self.inbox.get_nowait()
        while item is not None:
            answered += self._handle(*item)
            item = self.inbox.get_nowait()
        return answered

    def _handle(self, key: str, payload: bytes) -> int:
        kind = msg.RunEnd if key == self.keys.end else msg.World
        try:
            m = msg.decode(kind, payload)
        except MessageError as exc:
            self.rejected.count(key, msg.reason(exc), exc)
            return 0
        if m.run != self.keys.run:
            self.rejected.count(key, "foreign_run")
            return 0
        if isinstance(m, msg.RunEnd):
            self.ended = m.reason
            return 0
        assert isinstance(m, msg.World)
        self._wait_for_plans(m)
        self.events, self.outgoing = [], []
        revisions = self.node.handle(m)
        done = msg.PlannerDone(
            schema=msg.SCHEMA,
            run=self.keys.run,
            step=m.step,
            t=m.t,
            junction=self.junction,
            revisions=revisions,
            plans=self.outgoing,
            events=self.events,
        )
        self.done_pub.put(msg.encode(done))
        self.steps += 1
        return 1

    def _take_plans(self) -> None:
        for key, payload in self.plans.drain():
            try:
                m = msg.decode(msg.Plan, payload)
                trajectory = Trajectory.from_arrays(trajectory_arrays(m))
            except (MessageError, TrajectoryError, ValueError) as exc:
                self.rejected.count(key, "invalid", exc)
                continue
            if m.run != self.keys.run or self.keys.vehicle_of(key) != m.id:
                self.rejected.count(key, "foreign_run")
                continue
            self.node.note_plan(m.id, m.revision, trajectory)

    def _wait_for_plans(self, world: msg.World) -> None:
        """Until this process holds every other planner's plan the request names for the
        vehicles on its junction's movements that it does not plan yet."""
        planner = self.node.planner
        mine = set(planner.routes)
        planned = (msg.flags(world.automated) & msg.flags(world.controlled)).tolist()
        want = {
            vid: world.revisions[vid]
            for i, vid in enumerate(world.ids)
            if world.movement[i] in mine
            and planned[i]
            and vid in world.revisions
            and vid not in planner.plans
        }
        end = time.perf_counter() + self.wait_s
        while True:
            self._take_plans()
            if all(self.node.foreign_revision(v) >= r for v, r in want.items()):
                return
            if time.perf_counter() > end:
                log.warning("step %d: plans %s not received; planning without", world.step, want)
                return
            self.bus.activity.clear()
            self.bus.activity.wait(0.05)
