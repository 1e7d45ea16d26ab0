"""Fleet node: hosts automated vehicles, answers every world step with their states.

Inputs: ``world`` (snapshot k, joins, leaves and the plan revision of every vehicle;
distributed, on a Zenoh FIFO channel the loop blocks in, :class:`cosim.bus.session.ChannelInbox`)
and ``vehicle/*/plan`` (references, published before the world that lists them) and
``end`` (in the callback inbox). The fleet advances its vehicles from ``t_k`` to
``t_k + dt_sumo`` once it has the snapshot of step k and every plan revision the
snapshot lists for its vehicles, so the result never depends on the order messages
arrive in. The complete states of all its vehicles go to the sim in one message,
``fleet/<name>/done`` with ``step = k``; then each vehicle's state goes out on its
own key ``vehicle/<id>/state`` for other listeners (only while someone subscribes:
the sim does not, and the dashboard reads the sim's ``watch``; so the lockstep
carries one message per fleet and step).
"""

from __future__ import annotations

import json
import logging
from collections.abc import Iterator
from typing import Any

import msgspec
import numpy as np

from cbf import FilterStatus
from cosim.bus import messages as msg
from cosim.bus import steptrace
from cosim.bus.codecs import trajectory_arrays
from cosim.bus.keys import Keys
from cosim.bus.rejects import RejectCounter
from cosim.bus.session import Bus
from cosim.control.fleet import Fleet, Snapshot, StepColumns, Vehicle, VehicleStep
from cosim.errors import MessageError
from planner import Trajectory, TrajectoryError

log = logging.getLogger(__name__)


def state_message(run: str, step: int, t: float, fleet: str, s: VehicleStep) -> msg.VehicleState:
    """The bus message of one vehicle's step."""
    return msg.VehicleState(
        schema=msg.SCHEMA,
        run=run,
        step=step,
        t=t,
        id=s.id,
        fleet=fleet,
        X=s.X.tolist(),
        U=s.U.tolist(),
        udot=s.udot.tolist(),
        plan_revision=s.revision,
        reference=s.reference.tolist(),
        error=s.error.tolist(),
        filter=msg.FilterStats(
            active=s.active,
            hold=s.hold,
            infeasible=s.infeasible,
            invalid=s.invalid,
            intervention=s.intervention,
            slack=s.slack,
            barrier=s.barrier,
            distance=s.distance,
        ),
        nr_us=s.nr_us,
        qp_us=s.qp_us,
    )


def _rows(c: StepColumns) -> Iterator[tuple[Any, ...]]:
    """Per vehicle of ``c``: id, X, U, udot, plan revision, reference, error, the filter's
    active / hold / infeasible / invalid substep counts, intervention, slack, barrier and
    distance, each array column converted to lists once for all vehicles."""
    intervention, slack, barrier, distance = c.summary.tolist()
    counts = c.counts
    return zip(
        c.ids,
        c.X.tolist(),
        c.U.tolist(),
        c.udot.tolist(),
        c.revision,
        c.reference.tolist(),
        c.error.tolist(),
        counts[FilterStatus.ACTIVE].tolist(),
        counts[FilterStatus.HOLD].tolist(),
        counts[FilterStatus.INFEASIBLE].tolist(),
        counts[FilterStatus.INVALID_INPUT].tolist(),
        intervention,
        slack,
        barrier,
        distance,
        strict=True,
    )


def state_messages(
    run: str, step: int, t: float, fleet: str, c: StepColumns
) -> list[msg.VehicleState]:
    """:func:`state_message` of every row of ``c`` (each vehicle's own key), each array
    column converted to lists once for all vehicles."""
    nr_us, qp_us = c.nr_us, c.qp_us
    return [
        msg.VehicleState(
            schema=msg.SCHEMA,
            run=run,
            step=step,
            t=t,
            fleet=fleet,
            id=vid,
            X=x,
            U=u,
            udot=ud,
            plan_revision=rev,
            reference=ref,
            error=err,
            filter=msg.FilterStats(
                active=n_act,
                hold=n_hold,
                infeasible=n_inf,
                invalid=n_inv,
                intervention=iv,
                slack=sl,
                barrier=h1,
                distance=d,
            ),
            nr_us=nr_us,
            qp_us=qp_us,
        )
        for vid, x, u, ud, rev, ref, err, n_act, n_hold, n_inf, n_inv, iv, sl, h1, d in _rows(c)
    ]


_FILTER_COUNTS = [
    FilterStatus.ACTIVE,
    FilterStatus.HOLD,
    FilterStatus.INFEASIBLE,
    FilterStatus.INVALID_INPUT,
]  # the substep counts of FleetDone.states (cbf_active .. cbf_invalid)


def _columns(c: StepColumns) -> dict[str, Any]:
    """The fields of :class:`~cosim.bus.messages.FleetDone` after its header, from ``c``
    (its ``states`` rows in the order of :data:`~cosim.bus.messages.DONE_COLUMNS`)."""
    rows = np.empty((len(c.ids), msg.DONE_WIDTH))
    rows[:, 0:6] = c.X
    rows[:, 6:8] = c.U
    rows[:, 8:10] = c.udot
    rows[:, 10] = c.revision
    rows[:, 11:13] = c.reference
    rows[:, 13:16] = c.error
    rows[:, 16:20] = c.counts[_FILTER_COUNTS].T
    rows[:, 20:24] = c.summary.T
    return {
        "ids": list(c.ids),
        "states": rows.tobytes(),
        "nr_us": float(c.nr_us),
        "qp_us": float(c.qp_us),
    }


def done_message(run: str, step: int, t: float, fleet: str, c: StepColumns) -> msg.FleetDone:
    """The fleet's answer to step ``step``: one row per row of ``c``."""
    return msg.FleetDone(schema=msg.SCHEMA, run=run, step=step, t=t, fleet=fleet, **_columns(c))


_ENCODER = msgspec.msgpack.Encoder()


def done_payload(run: str, step: int, t: float, fleet: str, c: StepColumns) -> bytes:
    """``msg.encode(done_message(run, step, t, fleet, c))``, byte for byte, without the
    struct's checks.

    A struct encodes as the map of its fields in their declared order, so a plain dict
    with those keys in that order is the same bytes (tests/cosim/test_fleet_boundary.py).
    What the struct's construction checks (lengths, finite numbers) the sim's decode
    checks: a fleet's non-finite state is a rejected answer there (its vehicles carried
    over), not an exception here."""
    done = {"schema": msg.SCHEMA, "run": run, "step": step, "t": t, "fleet": fleet}
    done.update(_columns(c))
    return _ENCODER.encode(done)


def world_snapshot(
    world: msg.World, X: np.ndarray, U: np.ndarray, rows: dict[str, int]
) -> Snapshot:
    """The fleet's view of a world message: states, flags, and the lanes, movements and
    footprints the relation rule relates pairs by (None when the sim sent none)."""
    fallback = msg.flags(world.fallback) if world.fallback else None
    sizes = msg.floats(world.size, 2) if world.size else None
    return Snapshot(
        X,
        U,
        msg.flags(world.automated),
        rows,
        fallback,
        lanes=list(world.lane) if world.lane else None,
        movements=list(world.movement),
        sizes=sizes,
    )


class FleetNode:
    """A fleet on the bus.

    Parameters
    ----------
    bus : Bus
    keys : Keys
    name : str
        Fleet name (unique in the run).
    fleet : Fleet
    dt_sumo : float
        SUMO step [s].
    """

    def __init__(self, bus: Bus, keys: Keys, name: str, fleet: Fleet, dt_sumo: float) -> None:
        self.bus, self.keys, self.name, self.fleet = bus, keys, name, fleet
        self.dt_sumo = dt_sumo
        # the world, every step, on a channel inbox (distributed: the loop's thread blocks in
        # Zenoh and wakes on it directly); plans and the end, rare, through the callback
        # inbox, whose samples wake a wait on the world's
        self.worlds = bus.subscribe(keys.world, channel=True)
        self.inbox = bus.subscribe(keys.all_plans)
        bus.subscribe(keys.end, self.inbox)
        self.done_pub = bus.publisher(keys.fleet_done(name))
        self.state_listeners = bus.interest(keys.all_states)  # anyone on vehicle/*/state?
        fleet.warm_up()  # load every compiled kernel before announcing itself
        self.token = bus.token(keys.alive(name))
        self.ended: str | None = None  # reason, once the sim ended the run
        self.rejected = RejectCounter(name)
        self._world: msg.World | None = None
        self._plans: dict[str, msg.Plan] = {}
        self.last_step = -1
        self.steps = 0

    def pump(self, timeout: float | None = 0.0) -> int:
        """Handle waiting messages, first waiting up to ``timeout`` wall seconds when none
        waits (0 or None: no wait); returns the number of steps answered.

        Plans and the end before worlds: a world's plans were published before it (and
        the answer does not depend on the order, :meth:`_ready`)."""
        answered = 0
        if timeout:
            self.bus.activity.clear()  # before looking: a sample after this sets it again
            if not (self.inbox.pending() or self.worlds.pending()):
                steptrace.mark("f_wait", self.last_step)
                self.worlds.wait(timeout)
        while True:
            items = self.inbox.drain()
            items += self.worlds.drain()
            if not items:
                return answered
            for key, payload in items:
                answered += self._handle(key, payload)

    def _handle(self, key: str, payload: bytes) -> int:
        if key == self.keys.end:  # checked like any message (its sender: the ACL, sim only)
            try:
                end = msg.decode(msg.RunEnd, payload)  # checks the schema
            except MessageError as exc:
                self.rejected.count(key, msg.reason(exc), exc)
                return 0
            if end.run != self.keys.run:
                self.rejected.count(key, "foreign_run")
            elif end.step <= self.last_step:  # the sim ends after the last step answered
                self.rejected.count(key, "stale")
            else:
                self.ended = end.reason
                if self.rejected.total:  # a fleet process's counters are in no report
                    log.warning(
                        "%s: rejected messages %s", self.name, json.dumps(self.rejected.as_dict())
                    )
            return 0
        kind = msg.World if key == self.keys.world else msg.Plan
        try:
            m = msg.decode(kind, payload)
        except MessageError as exc:
            self.rejected.count(key, msg.reason(exc), exc)
            return 0
        if steptrace.enabled and kind is msg.World:
            steptrace.mark("f_dec", m.step)
        if m.run != self.keys.run:
            self.rejected.count(key, "foreign_run")
            return 0
        # plans are ordered by revision, not by step: one may arrive after this fleet
        # answered its step (another publisher), and a later handover needs it
        if m.step <= self.last_step and not isinstance(m, msg.Plan):
            self.rejected.count(key, "stale")
            return 0
        if isinstance(m, msg.World):
            if self._world is not None and m.step <= self._world.step:
                self.rejected.count(key, "duplicate")
                return 0
            self._world = m
        elif isinstance(m, msg.Plan):
            if self.keys.vehicle_of(key) != m.id:
                self.rejected.count(key, "wrong_vehicle")
                return 0
            old = self._plans.get(m.id)
            if old is not None and m.revision <= old.revision:
                self.rejected.count(key, "duplicate")
                return 0
            self._plans[m.id] = m
        return self._try_step()

    def _ready(self) -> bool:
        w = self._world
        if w is None:
            return False
        mine = set(self.fleet.vehicles) | {j.id for j in w.joined if j.fleet == self.name}
        for vid in mine - set(w.left):
            want = w.revisions.get(vid)
            have = self._plans.get(vid)
            if want is not None and (have is None or have.revision < want):
                return False
        return True

    def _try_step(self) -> int:
        if not self._ready():
            return 0
        world = self._world
        assert world is not None  # _ready checked it
        self._world = None
        self.step(world)
        return 1

    def step(self, world: msg.World) -> None:
        """Apply joins, leaves and plans of ``world``, advance, publish states."""
        self.last_step = world.step
        steptrace.mark("f_start", world.step)
        rows = {vid: i for i, vid in enumerate(world.ids)}
        X = msg.floats(world.X, msg.N_STATE)  # read-only views of the message's bytes
        U = msg.floats(world.U, msg.N_INPUT)
        for vid in world.left:
            if self.fleet.remove(vid) is not None:
                self.bus.drop_publisher(self.keys.state(vid))
            self._plans.pop(vid, None)
        for join in world.joined:
            if join.fleet != self.name:
                if self.fleet.remove(join.id) is not None:  # handed to another fleet
                    log.info("%s: %s handed over to %s", self.name, join.id, join.fleet)
                continue
            if join.id not in rows:
                continue
            plan = self._plans.get(join.id)
            if plan is None:
                log.warning("%s: %s joined without a plan; not taken", self.name, join.id)
                continue
            i = rows[join.id]
            self.fleet.add(
                Vehicle(join.id, X[i].copy(), U[i].copy(), np.zeros(2), self._trajectory(plan), -1)
            )
        for vid, vehicle in self.fleet.vehicles.items():
            plan = self._plans.get(vid)
            if plan is not None and plan.revision > vehicle.revision:
                self.fleet.set_plan(vid, self._trajectory(plan), plan.revision)
        snapshot = world_snapshot(world, X, U, rows)
        t1 = world.t + self.dt_sumo
        run, name = self.keys.run, self.name
        columns = self.fleet.step_columns(world.t, snapshot)
        steptrace.mark("f_cols", world.step)
        payload = done_payload(run, world.step, t1, name, columns)
        steptrace.mark("f_enc", world.step)
        self.done_pub.put(payload)
        steptrace.mark("f_put", world.step, name)
        self.steps += 1
        if not self.state_listeners.any:  # other listeners only; the sim does not listen
            return
        for state in state_messages(run, world.step, t1, name, columns):  # after the sim
            pub = self.bus.publisher(self.keys.state(state.id))
            if pub.matched:
                pub.put(msg.encode(state))

    def _trajectory(self, plan: msg.Plan) -> Trajectory:
        try:
            return Trajectory.from_arrays(trajectory_arrays(plan))
        except (TrajectoryError, ValueError) as exc:
            raise MessageError(f"Plan for {plan.id}: not a valid trajectory: {exc}") from None
