"""Planner node: world snapshots in, crossing plans out.

The sim calls :meth:`PlannerNode.handle` with each world snapshot before it
publishes it (the planner lives in the sim's process: one bus hop less per step
than a planner that would wait for the world and answer with a "done"). The node
passes the vehicles inside the control zone (rows with a movement) to
:class:`planner.CrossingPlanner`: automated vehicles under control as planned
vehicles, SUMO-driven ones as observed obstacles. New and changed plans go to
``vehicle/<id>/plan``; the returned revisions travel in the world snapshot, and a
fleet steps once it holds every revision the snapshot lists for its vehicles, so
the plan a vehicle follows never depends on message timing.

Several controlled junctions (``control_zone.junctions``): one planner each, the
rows split by the junction of their movement. A vehicle the sim handed to the next
junction's movement (:class:`cosim.runtime.sim_node.SimNode`) enters that junction's
planner at the position and speed of the reference of the plan it leaves, so the
new plan starts where the old one is at that instant: the exit profile of one meets
the entry profile of the next (no jump in the reference; the gap is recorded with the
handover, ``handoffs``). A vehicle's plan revisions keep increasing across planners
(each planner counts from 0: the node adds an offset per vehicle), since fleets take
a plan only when its revision is higher than the one they hold.

Each planner also gets every vehicle on its junction's outgoing lanes, whoever drives it
(the next junction's queue, SUMO-driven or released vehicles), for the exit-room rule
(``planner.exit_room``, docs/planner.md, "Room on the exit lane"): the world's lane column
names the lane, the position is the vehicle's projection on the lane's shape.
"""

from __future__ import annotations

import logging
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import numpy as np

from cosim.bus import messages as msg
from cosim.bus.codecs import plan_message
from cosim.bus.keys import Keys
from cosim.bus.session import Bus
from cosim.runtime.zone import Polyline, project_arc_length, shape_segments
from planner import (
    CrossingPlanner,
    ExitVehicle,
    Overrun,
    Plan,
    ProfileStatus,
    Trajectory,
    VehicleState,
)

log = logging.getLogger(__name__)


FOREIGN = "-"  # the junction of a plan another process published (the message has none)
HOLD_REASONS = {
    "": "update over budget",
    "capped": "slot search over its check cap",
    "blocked": "exit lane full",
    "standing": "a vehicle stands in its conflict area inside the junction",
    "closed": "no slot behind its leader's new plan",
}


def positions_on(segments: Polyline, points: np.ndarray) -> np.ndarray:
    """:func:`cosim.runtime.zone.project_on` of each row of ``points`` (k, 2) [m] at once:
    the arc lengths [m] of their nearest points on the polyline of ``segments``."""
    base, seg, seg_len, seg_sq, starts = segments
    rel = points[:, None, :] - base[None, :, :]
    u = np.clip(np.einsum("kij,ij->ki", rel, seg) / seg_sq, 0, 1)
    d = np.hypot(*np.moveaxis(base + u[:, :, None] * seg - points[:, None, :], 2, 0))
    i = np.argmin(d, axis=1)
    return starts[i] + u[np.arange(len(points)), i] * seg_len[i]


@dataclass(frozen=True)
class Previous:
    """The plan a vehicle leaves: its junction, its trajectory and its published revision."""

    junction: str
    trajectory: Trajectory
    revision: int


@dataclass(frozen=True)
class Handoff:
    """A vehicle entering junction ``new``'s planner from junction ``old``'s plan at ``t``
    [s]: the distance [m] between the two plans' references at ``t`` and their speed
    difference [m/s]."""

    step: int
    t: float
    vehicle: str
    old: str
    new: str
    position_gap: float
    speed_gap: float


class PlannerNode:
    """Crossing planners on the bus, one per controlled junction.

    Parameters
    ----------
    bus : Bus
    keys : Keys
    planner : CrossingPlanner or sequence of CrossingPlanner
        One planner per controlled junction (distinct junction ids).
    on_event : callable, optional
        ``on_event(step, t, vehicle, kind, detail)`` for every plan published (the
        recorder's :meth:`~cosim.report.recorder.Recorder.event`, so a killed run keeps
        them).
    publish : callable, optional
        ``publish(vehicle, payload)`` of each new plan (an encoded ``Plan``); None: put
        on ``vehicle/<id>/plan`` (a planner process hands its plans to the sim instead).
    """

    def __init__(
        self,
        bus: Bus,
        keys: Keys,
        planner: CrossingPlanner | Sequence[CrossingPlanner],
        on_event: Callable[[int, float, str, str, str], None] | None = None,
        publish: Callable[[str, bytes], None] | None = None,
    ) -> None:
        planners = [planner] if isinstance(planner, CrossingPlanner) else list(planner)
        self.bus, self.keys = bus, keys
        self.planners = {p.geometry.junction_id: p for p in planners}
        if len(self.planners) != len(planners) or not planners:
            raise ValueError(
                f"PlannerNode: planners of junctions {[p.geometry.junction_id for p in planners]}"
                ": expected one planner per junction, at least one"
            )
        self.planner = planners[0]  # the first (the only one of a one-junction run)
        self._junction = {mid: j for j, p in self.planners.items() for mid in p.routes}
        self.on_event = on_event
        self.publish = publish or (lambda vid, payload: bus.put(keys.plan(vid), payload))
        self.last_step = -1
        self.plans_published = 0
        self.overruns = 0
        self._owner: dict[str, str] = {}  # vehicle -> junction whose planner planned it last
        self._base: dict[str, int] = {}  # vehicle -> revision offset of its current planner
        self._published: dict[str, int] = {}  # vehicle -> last revision published
        self._foreign: dict[str, tuple[int, Trajectory]] = {}  # vehicle -> others' last plan
        self.handoffs: list[Handoff] = []
        self._states: dict[str, VehicleState] = {}  # the last snapshot's (handle)
        # outgoing lane -> (its junction, the segments of its shape), for the exit-room rule
        self._exit_lanes: dict[str, tuple[str, Polyline]] = {}
        for j, p in self.planners.items():
            for route in p.routes.values():
                lane = route.movement.outgoing
                self._exit_lanes.setdefault(
                    lane.id, (j, shape_segments(np.asarray(lane.shape, dtype=float)))
                )
        self._exit_room = any(p.params.exit_room for p in planners)
        self.blocked = 0  # plans the exit-room rule made (vehicles held before an entry)
        self.standing = 0  # plans the standing reservation made (the same)

    def handle(self, world: msg.World) -> dict[str, int]:
        """Plan for one snapshot, publish the new plans; the plan revision of every vehicle."""
        self.last_step = world.step
        rows: dict[str, tuple[list[VehicleState], list[VehicleState]]] = {
            j: ([], []) for j in self.planners
        }
        # each column read once for all vehicles
        velocity = msg.floats(world.X, msg.N_STATE)[:, 3:5].tolist()
        arc = msg.floats(world.s).tolist()
        is_automated = msg.flags(world.automated).tolist()
        is_controlled = msg.flags(world.controlled).tolist()
        # a vehicle's state of the last step again while its movement, arc length and speed
        # are (a vehicle at rest in a queue): a VehicleState is frozen, and its check costs
        # more than the comparison (a zero arc length is made anew: -0.0 == 0.0)
        last, states = self._states, {}
        for i, vid in enumerate(world.ids):
            movement = world.movement[i]
            if not movement:
                continue
            vx, vy = velocity[i]
            s, v = arc[i], max(0.0, math.hypot(vx, vy))
            state = last.get(vid)
            if (
                state is None
                or state.s != s
                or state.v != v
                or state.movement_id != movement
                or s == 0.0
            ):
                state = VehicleState(vid, movement, s, v)
            states[vid] = state
            junction = self._junction.get(movement)
            if junction is None:
                continue  # another process's junction
            automated, human = rows[junction]
            if is_automated[i] and is_controlled[i]:
                automated.append(state)
            elif not is_automated[i]:
                human.append(state)
        self._states = states
        exits = self._exits(world, velocity) if self._exit_room else {}
        # every entry state before any planner forgets the plans its vehicles leave
        entering: dict[str, Previous] = {}
        owner, foreign = self._owner, self._foreign
        for junction, (automated, _) in rows.items():
            for index, state in enumerate(automated):
                vid = state.vehicle_id
                old = owner.get(vid)
                if (old is None or old == junction) and vid not in foreign:
                    continue  # what _previous answers None without a look at the plans
                previous = self._previous(junction, vid, world.revisions)
                if previous is not None:
                    automated[index] = self._entry_state(junction, state, previous, world.t)
                    entering[state.vehicle_id] = previous
        for junction, planner in self.planners.items():
            automated, human = rows[junction]
            for state in automated:
                vid = state.vehicle_id
                if vid in entering:
                    self._base[vid] = entering[vid].revision + 1
                elif not planner.has_plan(vid):
                    self._base[vid] = 0  # a new vehicle (its fleet holds no plan of it)
                self._owner[vid] = junction
            update = planner.update(world.t, automated, human, exits.get(junction))
            if update.overrun is not None:
                self._overrun(world, junction, update.overrun)
            for plan in update.plans:
                vid = plan.vehicle_id
                reason = "capped" if vid in update.capped else ""
                if vid in update.closed_in:
                    reason = "closed"
                if vid in update.blocked:
                    reason = "blocked"
                    self.blocked += 1
                elif vid in update.standing:
                    reason = "standing"
                    self.standing += 1
                self._publish(world, plan, junction, entering, reason)
        return {
            vid: self._base.get(vid, 0) + p.revision
            for planner in self.planners.values()
            for vid, p in planner.plans.items()
        }

    def _exits(self, world: msg.World, velocity: list[list[float]]) -> dict[str, list[ExitVehicle]]:
        """Per junction, every vehicle of the snapshot on one of its outgoing lanes
        (:class:`planner.ExitVehicle`); empty when the snapshot has no lane column (the
        planners then get no ``exits`` and the rule is off)."""
        if not world.lane:
            return {}
        exits: dict[str, list[ExitVehicle]] = {j: [] for j in self.planners}
        lanes = self._exit_lanes
        rows: dict[str, list[int]] = {}
        for i, lane in enumerate(world.lane):
            if lane in lanes:
                rows.setdefault(lane, []).append(i)
        if not rows:
            return exits
        xy = msg.floats(world.X, msg.N_STATE)[:, :2]
        ids = world.ids
        for lane, index in rows.items():
            junction, segments = lanes[lane]
            positions = positions_on(segments, xy[index]).tolist()
            into = exits[junction]
            for i, position in zip(index, positions, strict=True):
                vx, vy = velocity[i]
                into.append(ExitVehicle(ids[i], lane, position, math.hypot(vx, vy)))
        return exits

    def note_plan(self, vehicle: str, revision: int, trajectory: Trajectory) -> None:
        """A plan another process's planner published (a planner process hears every
        plan): the one a vehicle follows when it enters this node's junction."""
        if vehicle not in self._published or revision > self._published[vehicle]:
            self._foreign[vehicle] = (revision, trajectory)

    def foreign_revision(self, vehicle: str) -> int:
        """Revision of the last plan of ``vehicle`` another process published (-1: none)."""
        return self._foreign[vehicle][0] if vehicle in self._foreign else -1

    def _previous(self, junction: str, vid: str, revisions: dict[str, int]) -> Previous | None:
        """The plan ``vid`` follows from another junction's planner, if it enters
        ``junction``'s planner now: one of this node's other planners, or (a planner
        process) the plan of the revision the request says it follows."""
        old = self._owner.get(vid)
        if old is not None and old != junction:
            plan = self.planners[old].plans.get(vid)
            if plan is not None:
                return Previous(old, plan.trajectory, self._published[vid])
        if vid not in self._foreign or self.planners[junction].has_plan(vid):
            return None
        revision, trajectory = self._foreign[vid]
        # the request names the revision the vehicle followed; a later one heard was
        # published in this step by a process that did not finish it (lost): the fleet may
        # hold it, so the vehicle enters from it and the new plan's revision is above it
        if vid not in revisions or revision < revisions[vid]:
            return None
        return Previous(FOREIGN, trajectory, revision)

    def _entry_state(
        self, junction: str, state: VehicleState, previous: Previous, t: float
    ) -> VehicleState:
        """``state`` moved to the reference of ``previous`` at ``t``: position projected on
        the new movement, the reference speed."""
        movement = self.planners[junction].route(state.movement_id).movement
        xy = previous.trajectory.position(t)
        s_raw = project_arc_length(movement, xy)
        v = max(0.0, float(previous.trajectory.speed(t)))
        return VehicleState(state.vehicle_id, state.movement_id, s_raw, v)

    def _publish(
        self,
        world: msg.World,
        plan: Plan,
        junction: str,
        entering: dict[str, Previous],
        reason: str = "",
    ) -> None:
        vid = plan.vehicle_id
        revision = self._base.get(vid, 0) + plan.revision
        if revision != plan.revision:
            plan = replace(plan, revision=revision)
        if vid in entering:
            self._handoff(world, plan, entering[vid], junction)
        self._published[vid] = revision
        self.publish(vid, msg.encode(plan_message(self.keys.run, world.step, world.t, plan)))
        self.plans_published += 1
        if self.on_event is not None and plan.status == ProfileStatus.HOLD:
            self.on_event(
                world.step,
                world.t,
                vid,
                "plan",
                f"revision {plan.revision} hold: stop before the entry ({HOLD_REASONS[reason]})",
            )
        elif self.on_event is not None and reason in ("blocked", "standing"):
            # planner.exit_window: a held vehicle's late-arrival window, a crossing plan
            self.on_event(
                world.step,
                world.t,
                vid,
                "plan",
                f"revision {plan.revision} window: {plan.status.name.lower()} arrival "
                f"{plan.arrival_time:.2f} s delay {plan.delay:.2f} s ({HOLD_REASONS[reason]})",
            )
        elif self.on_event is not None:
            self.on_event(
                world.step,
                world.t,
                vid,
                "plan",
                f"revision {plan.revision} {plan.status.name.lower()} "
                f"arrival {plan.arrival_time:.2f} s delay {plan.delay:.2f} s",
            )

    def _overrun(self, world: msg.World, junction: str, o: Overrun) -> None:
        self.overruns += 1
        if self.on_event is None:
            return
        # one event per overrun, vehicle "" (it concerns the update); the held list
        # names who got the safe plan (docs/planner.md, "Update budget")
        where = f"{junction}: " if len(self.planners) > 1 else ""
        self.on_event(
            world.step,
            world.t,
            "",
            "planner_overrun",
            f"{where}update took {o.elapsed:.3g} s > budget {o.budget:.3g} s after {o.scheduled} "
            f"plan(s); held (stop before the entry): {' '.join(o.held) or '-'}; "
            f"kept (cannot stop): {' '.join(o.kept) or '-'}",
        )

    def _handoff(self, world: msg.World, plan: Plan, previous: Previous, new: str) -> None:
        t, old = world.t, previous.junction
        gap = float(np.hypot(*(plan.trajectory.position(t) - previous.trajectory.position(t))))
        dv = float(plan.trajectory.speed(t) - previous.trajectory.speed(t))
        handoff = Handoff(world.step, t, plan.vehicle_id, old, new, gap, dv)
        self.handoffs.append(handoff)
        if self.on_event is not None:
            self.on_event(
                world.step,
                t,
                plan.vehicle_id,
                "plan_handoff",
                f"{old} -> {new} reference gap {gap:.3g} m speed gap {dv:.3g} m/s",
            )
