"""Sim node: owns SUMO, the clock and the recorder.

One SUMO step ``k`` (docs/architecture.md, "One step of the world"):

1. step SUMO; read every vehicle; automated vehicles entering the control zone
   join (SUMO stops driving them, a fleet takes them from SUMO's state),
   controlled ones that arrived or passed the release distance leave;
2. build the world snapshot of step k (controlled vehicles with the state
   their fleet published, SUMO-driven ones converted from SUMO), let the planner
   handle it (it publishes the new plans), and publish it with the plan revisions;
3. wait until every live fleet answered step k with the states of its vehicles
   (one ``fleet/<name>/done`` each; the deadline is wall time; in the embedded run
   the in-process fleet is pumped here);
4. write the controlled vehicles' poses and speeds into SUMO (``moveToXY``,
   ``setSpeed``) for step k+1; record step k and check its spacing. (Not while the
   fleets compute: on a machine with few cores the sim then answers the fleets later,
   a net loss; docs/cosim.md, "History".)

The decisions are stages without bus or SUMO, each with its own tests: the fleet
roster (:mod:`cosim.runtime.roster`), zone membership (:mod:`cosim.runtime.zone`),
the state gate (:mod:`cosim.runtime.gate`) and the safety monitor
(:mod:`cosim.runtime.monitor`). This node feeds them and applies what they decide.

SUMO-driven vehicles get a kinematic state: ``vx`` = SUMO speed, ``vy = 0``,
yaw rate from the heading change over the last step, acceleration from SUMO,
and the steering angle of that yaw rate on the kinematic bicycle.
"""

from __future__ import annotations

import logging
import math
import time
from collections import Counter
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from cosim.bus import messages as msg
from cosim.bus import steptrace
from cosim.bus.codecs import STATE, STATE_WIDTH
from cosim.bus.keys import Keys
from cosim.bus.rejects import RejectCounter
from cosim.bus.security import admits_fleet
from cosim.bus.session import Bus
from cosim.control.fleet import extrapolate
from cosim.report.recorder import VEHICLE_NUMBERS, Recorder
from cosim.runtime.gate import PLAUSIBLE_SPEED_FACTOR, StateGate, StepAnswers
from cosim.runtime.monitor import SafetyMonitor, SafetyTally, StepSafety
from cosim.runtime.roster import FleetEvent, FleetRoster
from cosim.runtime.watch import WatchFeed
from cosim.runtime.zone import (
    HANDOVER_S_M,
    District,
    Fallback,
    Handover,
    Join,
    Release,
    ZoneChanges,
    ZoneLocator,
    ZoneMembership,
    ZoneVehicle,
)
from cosim.scenario.loader import Scenario
from cosim.sumo import frames
from cosim.sumo.bridge import StepView, SumoBridge
from planner import JunctionGeometry, Movement

log = logging.getLogger(__name__)
_REPORT_COLUMNS = (  # vehicle-table columns taken from the fleet's report of step k-1
    "jerk", "steer_rate", "plan_revision", "ref_x", "ref_y", "err_pos", "err_lat", "err_lon",
    "cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid", "cbf_intervention",
    "cbf_slack", "cbf_barrier", "cbf_distance", "nr_us", "qp_us",
)  # fmt: skip
_COL = {name: j for j, name in enumerate(VEHICLE_NUMBERS)}  # the record's numeric columns


def _runs(names: Sequence[str]) -> list[tuple[slice, slice]]:
    """The record's columns of ``names`` as runs of consecutive columns: (the run's
    positions in ``names``, its columns), so that a block of them is a few slice
    assignments instead of one with a list of columns (several times its cost)."""
    cols = [_COL[c] for c in names]
    runs: list[tuple[slice, slice]] = []
    start = 0
    for q in range(1, len(cols) + 1):
        if q == len(cols) or cols[q] != cols[q - 1] + 1:
            runs.append((slice(start, q), slice(cols[start], cols[q - 1] + 1)))
            start = q
    return runs


_STATE_RUNS = _runs(("x", "y", "psi", "vx", "vy", "omega"))
_INPUT_RUNS = _runs(("a", "delta"))
_SIZE_RUNS = _runs(("length", "width"))
_REPORT_RUNS = _runs(_REPORT_COLUMNS)
_STEP, _T, _AUTOMATED, _CONTROLLED, _S = (_COL[c] for c in ("step", "t", "automated",
                                                            "controlled", "s"))  # fmt: skip
SCALAR_POSES = 8  # up to this many SUMO-driven vehicles, their poses converted one by one
_NO_REPORT = (math.nan, math.nan, -1, *(math.nan,) * 5, 0, 0, 0, 0, *(math.nan,) * 6)
_REPORT_STATE = [STATE[c] for c in _REPORT_COLUMNS]  # the same columns of a state row
_INFEASIBLE = STATE["cbf_infeasible"]

__all__ = ["SafetyTally", "SimNode", "Tracked"]


@dataclass
class Tracked:
    """What the sim node keeps about one vehicle in the network."""

    id: str
    automated: bool
    length: float
    width: float
    route: tuple[str, ...]
    movement: Movement | None = None
    psi_prev: float | None = None
    controlled: bool = False
    released: bool = False
    released_from: str = ""  # junction of its release: another controlled junction may take it
    fleet: str = ""
    state: np.ndarray | None = None  # last state from its fleet (codecs.STATE_COLUMNS)
    # the zone's lookups by lane, which depend only on the lane, the route and the
    # movement (the lane the answer was for, and the answer)
    lane_seen: str | None = None
    lane_movement: Movement | None = None
    next_seen: tuple[str, str] | None = None  # (lane, movement id)
    next_movement: Movement | None = None


class SimNode:
    """SUMO on the bus.

    Parameters
    ----------
    bus : Bus
    keys : Keys
    bridge : SumoBridge
    geometry : JunctionGeometry or District
        The controlled junction, or several (:class:`cosim.runtime.zone.District`): a
        controlled vehicle past one junction is handed to the next one's movement (and
        planner) once its reference point is ``HANDOVER_S_M`` along the next approach.
    scenario : cosim.scenario.loader.Scenario
    recorder : Recorder
    local_nodes : sequence of callables
        In-process nodes' ``pump`` (embedded run), called while waiting.
    planner : callable, optional
        ``planner(world) -> {vehicle: plan revision}``, called with each snapshot
        before it is published (:meth:`cosim.runtime.planner_node.PlannerNode.handle`).
    deadline : float
        Wall seconds to wait for every live fleet's answer to one step.
    regions : mapping of str to str, optional
        Junction -> the fleet serving it (:func:`cosim.runtime.roster.region_partition`):
        vehicles go to the fleet of their junction's region and are handed over as they
        move between regions. None: the fewest-vehicles rule alone.

    Fleets are found by their liveliness tokens (``alive/fleet-*``). A joining
    vehicle goes to the live fleet with the fewest vehicles. A fleet whose token
    disappears or that misses the deadline loses its vehicles: the sim extrapolates
    their last state over the missed step and hands them, in the next world
    snapshot, to another live fleet, which resumes them from that state. With no
    live fleet left they go back to SUMO's driver model. A fleet that answers
    again (or a new one) takes new vehicles. Every such event is recorded.
    """

    def __init__(
        self,
        bus: Bus,
        keys: Keys,
        bridge: SumoBridge,
        geometry: JunctionGeometry | District,
        scenario: Scenario,
        recorder: Recorder,
        local_nodes: Sequence[Callable[[], int]] = (),
        deadline: float = 5.0,
        planner: Callable[[msg.World], dict[str, int]] | None = None,
        regions: Mapping[str, str] | None = None,
    ) -> None:
        if isinstance(geometry, JunctionGeometry):
            geometry = District([geometry])
        self.bus, self.keys, self.bridge, self.geometry = bus, keys, bridge, geometry
        self.junction_handovers: list[
            tuple[int, float, str, str, str]
        ] = []  # step, t, id, from, to
        self.scenario = scenario
        self.recorder = recorder
        self.alive_events = bus.watch_liveliness(keys.all_alive)
        # a channel inbox (distributed): the wait below blocks in Zenoh, woken by an answer
        # itself, or by a liveliness change, or by its deadline
        self.fleet_done = bus.subscribe(keys.all_fleet_done, channel=True)
        self.handovers: list[tuple[int, float, str, str, str]] = []  # step, t, vehicle, from, to
        self.fallbacks = 0
        self.local_nodes = list(local_nodes)
        self.planner = planner
        self.deadline = deadline
        self.wheelbase = scenario.plant.lf + scenario.plant.lr
        self.automated_types = set(scenario.automated_types)
        self.dt = scenario.run.dt_sumo
        self.world_pub = bus.publisher(keys.world)
        self.watch = WatchFeed(bus, keys)  # the dashboards' low-rate key
        self.rejected = RejectCounter("sim")
        self.roster = FleetRoster(regions)
        zone = scenario.control_zone
        self.zone = ZoneLocator(
            geometry, zone.radius, zone.release_distance, scenario.planner.reference_to_front
        )
        self.membership = ZoneMembership(self.roster, geometry.junction_of)
        self.gate = StateGate(
            keys.run,
            keys.fleet_of,
            PLAUSIBLE_SPEED_FACTOR * scenario.planner.v_max,
            max(abs(scenario.limits.a_min), scenario.limits.a_max),
            self.dt,
            self.rejected,
        )
        self.monitor = SafetyMonitor(scenario.envelope.d_min)
        self.vehicles: dict[str, Tracked] = {}
        self.step_index = 0
        self.joined_total = 0
        self.left_total = 0
        self.automated_seen: set[str] = set()
        self.human_seen: set[str] = set()
        self._fixed_ids: list[str] | None = None  # the ids of _fixed (_fixed_columns)
        self._fixed = (np.zeros((0, 2)), np.zeros(0, dtype=bool))

    @property
    def live(self) -> list[str]:
        """Fleets with a liveliness token, in order of appearance."""
        return self.roster.live

    @property
    def deadline_misses(self) -> int:
        """Steps at which at least one fleet missed the deadline."""
        return self.roster.deadline_misses

    @property
    def tally(self) -> SafetyTally:
        """The run's safety figures so far."""
        return self.monitor.tally

    def wait_for_fleets(self, count: int, timeout: float) -> list[str]:
        """Block until ``count`` fleets have liveliness tokens (or ``timeout`` wall seconds)."""
        end = time.perf_counter() + timeout
        while len(self.live) < count:
            remaining = end - time.perf_counter()
            if remaining <= 0:
                break
            self.bus.activity.clear()
            for pump in self.local_nodes:
                pump()
            self._fleet_events(0, 0.0)
            if len(self.live) < count:
                self.bus.activity.wait(min(remaining, 0.5))
        return list(self.live)

    # --- the step ----------------------------------------------------------------
    def step(self) -> dict[str, Any]:
        """One SUMO step; returns the step's figures (its row of the steps table)."""
        w0 = time.perf_counter()
        steptrace.mark("s_start", self.step_index)
        view = self.bridge.step()
        self.last_view = view  # the launcher's deadlock watchdog reads it
        w1 = time.perf_counter()
        k, t = self.step_index, view.time
        self._fleet_events(k, t)
        left = self._track(k, t, view)
        ids = sorted(view.vehicles)
        # the step's vehicles in row order, and their (M, 2) lengths and widths, looked
        # up once for every part below (a vehicle's Tracked outlives the step's changes)
        tracked = [self.vehicles[vid] for vid in ids]
        sizes, automated = self._fixed_columns(view, ids, tracked)
        X, U, fallback = self._observe(view, ids, tracked, automated)
        changes = self.membership.decide(
            self._zone_view(k, t, view, ids, tracked, X), self._load(), self.roster.pending
        )
        joined = self._apply(k, t, view, changes, left)
        world = self._world(
            k, t, view, ids, X, U, automated, changes, joined, left, fallback, sizes
        )
        self._publish(k, t, world, ids, X, automated)
        expected = {vid for vid, c in zip(ids, changes.controlled, strict=True) if c}
        previous = {vid: self.vehicles[vid].state for vid in expected}
        w2 = time.perf_counter()
        states = self._collect(k, t, expected, ids, X, U)
        w3 = time.perf_counter()
        steptrace.mark("s_got", k)
        self._write_back(states)
        numbers, strings = self._record(
            k, t, ids, X, U, automated, changes, previous, tracked, sizes
        )
        strings["lane"] = world.lane  # the snapshot's, read once (nothing writes to either)
        safety = self._monitor(k, t, ids, X, automated, sizes)
        self.watch.spacing(k, t, safety.min_distance, safety.pair)
        # with the step row: an interrupted step leaves neither
        self.recorder.vehicle_rows(numbers, strings)
        w4 = time.perf_counter()
        row: dict[str, Any] = {
            "step": k,
            "t": t,
            "wall_ms": (w4 - w0) * 1e3,
            "sumo_ms": (w1 - w0) * 1e3,
            "wait_ms": (w3 - w2) * 1e3,
            "vehicles": len(ids),
            "controlled": len(expected),
            "min_distance": safety.min_distance,
            "min_pair": safety.pair,
            "overlaps": len(safety.overlaps),
        }
        self.recorder.step(row)
        steptrace.mark("s_end", k)
        self.step_index += 1
        return row

    # --- SUMO view -----------------------------------------------------------------
    def _track(self, k: int, t: float, view: StepView) -> list[str]:
        """Follow arrivals, SUMO's collisions and departures; the controlled vehicles
        that arrived (the first of the step's leaves)."""
        left: list[str] = []
        for vid in view.arrived:
            tr = self.vehicles.pop(vid, None)
            if tr is not None and tr.controlled:
                left.append(vid)
                self.recorder.event(k, t, vid, "leave", "arrived")
            self.bridge.forget(vid)
        for collider, victim, kind in view.collisions:
            self.monitor.collision(k, t, collider, victim, kind)
            self.recorder.event(k, t, collider, "sumo_collision", f"{victim} {kind}")
        for vid in view.departed:
            sv = view.vehicles[vid]
            length, width = self.bridge.dimensions(vid)
            automated = sv.type_id in self.automated_types
            self.vehicles[vid] = Tracked(vid, automated, length, width, self.bridge.route(vid))
            (self.automated_seen if automated else self.human_seen).add(vid)
        return left

    def _fixed_columns(
        self, view: StepView, ids: list[str], tracked: list[Tracked]
    ) -> tuple[np.ndarray, np.ndarray]:
        """The (M, 2) lengths and widths [m] and the (M,) automated flags of the vehicles
        ``ids``: a vehicle's never change, so they are kept while no vehicle departs or
        arrives (the step's ``Tracked`` rows are then the last step's)."""
        if view.departed or view.arrived or ids != self._fixed_ids:
            M = len(ids)
            self._fixed_ids = ids
            self._fixed = (
                np.array([(tr.length, tr.width) for tr in tracked]).reshape(M, 2),
                np.array([tr.automated for tr in tracked], dtype=bool).reshape(M),
            )
        return self._fixed

    def _observe(
        self, view: StepView, ids: list[str], tracked: list[Tracked], automated: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, list[bool]]:
        """Plant states ``X`` and inputs ``U`` of the vehicles ``ids`` and their
        filter-fallback flags (:class:`cosim.bus.messages.World`).

        More than ``SCALAR_POSES`` SUMO-driven vehicles have their poses converted in
        one array call (the frame functions are elementwise: the same bits as one call
        per vehicle, tests/cosim/test_frames.py); fewer, one call each (cheaper than
        the arrays' set-up)."""
        M = len(ids)
        X = np.zeros((M, 6))
        U = np.zeros((M, 2))
        fallback = [False] * M
        rows: list[int] = []  # driven by SUMO
        fleet_rows: list[int] = []  # with the state their fleet published
        states: list[np.ndarray] = []
        for i, tr in enumerate(tracked):
            state = tr.state
            if tr.controlled and state is not None:
                fleet_rows.append(i)
                states.append(state)
            else:
                rows.append(i)
        if fleet_rows:  # one assignment per array: the rows' floats as the fleet sent them
            S = np.array(states)  # codecs.STATE_COLUMNS (np.array: np.stack costs 4 times more)
            X[fleet_rows] = S[:, 0:6]
            U[fleet_rows] = S[:, 6:8]
            for i in np.asarray(fleet_rows)[S[:, _INFEASIBLE] > 0].tolist():
                fallback[i] = True
        if 0 < len(rows) <= SCALAR_POSES:
            for i in rows:
                sv, tr = view.vehicles[ids[i]], tracked[i]
                x, y, psi = frames.sumo_pose_to_reference(
                    sv.x_front, sv.y_front, sv.angle_deg, 0.5 * tr.length
                )
                omega = 0.0
                if tr.psi_prev is not None:
                    omega = float(frames.wrap_pi(psi - tr.psi_prev)) / self.dt
                delta = math.atan(self.wheelbase * omega / sv.speed) if sv.speed > 0.5 else 0.0
                X[i] = (x, y, psi, sv.speed, 0.0, omega)
                U[i] = (sv.accel, delta)
        elif rows:
            svs = [view.vehicles[ids[i]] for i in rows]
            xs, ys, psis = frames.sumo_pose_to_reference(
                np.array([sv.x_front for sv in svs]),
                np.array([sv.y_front for sv in svs]),
                np.array([sv.angle_deg for sv in svs]),
                np.array([0.5 * tracked[i].length for i in rows]),
            )
            prev = np.array([tracked[i].psi_prev for i in rows], dtype=float)  # None: NaN
            seen = ~np.isnan(prev)
            omegas = np.zeros(len(rows))
            if np.count_nonzero(seen):  # (not ndarray.any: a reduction costs more)
                omegas[seen] = frames.wrap_pi(np.asarray(psis)[seen] - prev[seen]) / self.dt
            speeds = [sv.speed for sv in svs]
            deltas = [
                math.atan(self.wheelbase * w / v) if v > 0.5 else 0.0
                for w, v in zip(omegas.tolist(), speeds, strict=True)
            ]
            X[rows, 0], X[rows, 1], X[rows, 2] = xs, ys, psis
            X[rows, 3], X[rows, 5] = speeds, omegas
            U[rows, 0] = [sv.accel for sv in svs]
            U[rows, 1] = deltas
        for tr, p in zip(tracked, X[:, 2].tolist(), strict=True):
            tr.psi_prev = p
        return X, U, fallback

    # --- zone membership -------------------------------------------------------------
    def _zone_view(
        self,
        k: int,
        t: float,
        view: StepView,
        ids: list[str],
        tracked: list[Tracked],
        X: np.ndarray,
    ) -> list[ZoneVehicle]:
        """The vehicles as zone membership sees them; keeps each one's movement (a
        controlled vehicle past its junction moves to the next junction's movement)."""
        out = []
        zone = self.zone
        arc_length, contains = zone.arc_length, zone.contains
        svs = view.vehicles
        for i, (vid, tr) in enumerate(zip(ids, tracked, strict=True)):
            sv = svs[vid]
            lane = sv.lane
            if tr.controlled and tr.movement is not None:
                movement: Movement | None = tr.movement
            else:  # ZoneLocator.movement, looked up once per lane
                if tr.lane_seen != lane:
                    tr.lane_seen = lane
                    tr.lane_movement = zone.movement(tr.route, lane, None, False)
                movement = tr.lane_movement if tr.lane_movement is not None else tr.movement
            s, in_zone = math.nan, False
            if tr.controlled and movement is not None:
                key = (lane, movement.id)
                if tr.next_seen != key:
                    tr.next_seen = key
                    tr.next_movement = zone.next_movement(tr.route, lane, movement)
                nxt = tr.next_movement
                if nxt is not None:
                    s_next = arc_length(nxt, lane, sv.lane_pos, X, i)
                    if s_next >= HANDOVER_S_M and contains(nxt, s_next):
                        self._junction_handover(k, t, vid, movement, nxt)
                        movement = nxt
            elif (
                tr.released
                and tr.released_from
                and movement is not None
                and self.geometry.junction_of(movement.id) != tr.released_from
            ):
                tr.released = False  # released by one junction, now before another
            tr.movement = movement
            if movement is not None:
                s = arc_length(movement, lane, sv.lane_pos, X, i)
                in_zone = contains(movement, s)
            out.append(
                ZoneVehicle(
                    vid, tr.automated, tr.controlled, tr.released, tr.fleet, movement, s, in_zone
                )
            )
        return out

    def _junction_handover(self, k: int, t: float, vid: str, old: Movement, new: Movement) -> None:
        a, b = self.geometry.junction_of(old.id), self.geometry.junction_of(new.id)
        self.junction_handovers.append((k, t, vid, a, b))
        self.recorder.event(k, t, vid, "junction", f"{a} -> {b} ({new.id})")

    def _load(self) -> Counter[str]:
        """Controlled vehicles per fleet."""
        return Counter(tr.fleet for tr in self.vehicles.values() if tr.controlled)

    def _apply(
        self, k: int, t: float, view: StepView, changes: ZoneChanges, left: list[str]
    ) -> list[msg.Join]:
        """Carry out the zone's changes in order (bridge, record); the snapshot's joins.

        Released and fallen-back vehicles are appended to ``left``."""
        joined: list[msg.Join] = []
        pending = self.roster.pending
        for change in changes.changes:
            vid = change.id
            tr = self.vehicles[vid]
            if isinstance(change, Release):
                tr.controlled, tr.released = False, True
                movement = tr.movement
                assert movement is not None  # a release is decided on a movement
                tr.released_from = self.geometry.junction_of(movement.id)
                # SUMO drives the last metres at the speed the vehicle had, not its own
                # model's (tests/cosim/runtime/test_sim_node.py says why); a vehicle with
                # more road ahead than its exit lane gets SUMO's own driving back
                last = bool(tr.route) and tr.route[-1] == movement.outgoing.edge_id
                hold = max(float(view.vehicles[vid].speed), 0.0) if last else None
                self.bridge.release_control(vid, hold_speed=hold)
                left.append(vid)
                self.recorder.event(k, t, vid, "leave", f"released at s = {change.s:.1f} m")
            elif isinstance(change, Join):
                tr.controlled, tr.fleet, tr.state = True, change.fleet, None
                self.bridge.take_control(vid)
                joined.append(msg.Join(vid, change.movement, change.fleet))
                self.joined_total += 1
                self.recorder.event(k, t, vid, "join", f"{change.movement} -> {change.fleet}")
            elif isinstance(change, Handover):
                pending.pop(vid, None)  # a region's handover was not pending
                tr.fleet = change.new
                joined.append(msg.Join(vid, change.movement, change.new))
                self.handovers.append((k, t, vid, change.old, change.new))
                self.recorder.event(
                    k, t, vid, "handover", f"{change.old} -> {change.new} ({change.reason})"
                )
            elif isinstance(change, Fallback):
                del pending[vid]
                tr.controlled, tr.released = False, True
                self.bridge.release_control(vid)
                left.append(vid)
                self.fallbacks += 1
                self.recorder.event(k, t, vid, "fallback_sumo", f"{change.reason}; no live fleet")
        self.left_total += len(left)
        return joined

    # --- world snapshot ----------------------------------------------------------------
    def _world(
        self,
        k: int,
        t: float,
        view: StepView,
        ids: list[str],
        X: np.ndarray,
        U: np.ndarray,
        automated: np.ndarray,
        changes: ZoneChanges,
        joined: list[msg.Join],
        left: list[str],
        fallback: list[bool],
        sizes: np.ndarray,
    ) -> msg.World:
        """Step k's snapshot, with the planner's revisions (and each vehicle's lane and
        footprint, which fleets relate pairs by)."""
        world = msg.World(
            schema=msg.SCHEMA,
            run=self.keys.run,
            step=k,
            t=t,
            ids=ids,
            automated=msg.pack(automated, msg.FLAG),
            controlled=msg.pack(changes.controlled, msg.FLAG),
            X=msg.pack(X),
            U=msg.pack(U),
            movement=list(changes.movement),
            s=msg.pack(changes.s),
            joined=joined,
            left=left,
            fallback=msg.pack(fallback, msg.FLAG) if any(fallback) else b"",
            lane=[view.vehicles[vid].lane for vid in ids],
            size=msg.pack(sizes),
        )
        if self.planner is not None:
            world.revisions = self.planner(world)
        return world

    def _publish(
        self,
        k: int,
        t: float,
        world: msg.World,
        ids: list[str],
        X: np.ndarray,
        automated: np.ndarray,
    ) -> None:
        steptrace.mark("s_enc", k)
        payload = msg.encode(world)
        steptrace.mark("s_put0", k)
        self.world_pub.put(payload)
        steptrace.mark("s_put1", k)
        self.watch.trail(k, ids, X, automated)
        self.watch.world(k, t, payload)

    # --- collect through the gate ------------------------------------------------------
    def _fleet_events(self, k: int, t: float) -> None:
        """Apply liveliness changes: new fleets become usable, lost ones lose vehicles."""
        changes: list[tuple[str, bool]] = []
        for key, alive in self.alive_events.drain():
            node = self.keys.node_of(key)
            if node is None:
                continue
            new_fleet = alive and node.startswith("fleet") and node not in self.roster.live
            if new_fleet and not admits_fleet(self.bus, node):
                self.rejected.count(key, "identity", "no link with that fleet's certificate")
                continue
            changes.append((node, bool(alive)))  # a bool already; Inbox types it as bytes
        if changes:
            self._record_fleet(k, t, self.roster.liveliness(changes, self._vehicles_of))

    def _vehicles_of(self, fleet: str) -> list[str]:
        return [tr.id for tr in self.vehicles.values() if tr.controlled and tr.fleet == fleet]

    def _record_fleet(self, k: int, t: float, events: list[FleetEvent]) -> None:
        for event in events:
            self.recorder.event(k, t, "", event.kind, event.fleet)

    def _collect(
        self, k: int, t: float, expected: set[str], ids: list[str], X: np.ndarray, U: np.ndarray
    ) -> dict[str, np.ndarray]:
        """States of step k of the ``expected`` vehicles: what the gate took until every
        live fleet that owns a vehicle or may take one has answered (or the deadline),
        and for each vehicle still without one its state carried over the step."""
        owners = {vid: self.vehicles[vid].fleet for vid in expected}
        poses = {vid: x for vid, x in zip(ids, X.tolist(), strict=True) if vid in expected}
        answers = StepAnswers(k, owners, poses)
        waiting = set(self.roster.usable()) | set(owners.values())
        end = time.perf_counter() + self.deadline
        activity = self.bus.activity
        while True:
            activity.clear()  # before looking, so an arrival during the look is not lost
            for pump in self.local_nodes:
                pump()
            self._admit(answers)
            self._fleet_events(k, t)
            waiting &= set(self.live)  # a fleet gone is not waited for: its vehicles move on
            if waiting <= answers.done:
                break
            remaining = end - time.perf_counter()
            if remaining <= 0:
                for event in self.roster.missed(waiting - answers.done):
                    self.recorder.event(k, t, "", event.kind, event.fleet)
                    log.warning(
                        "step %d: fleet %s missed the %.3f s deadline",
                        k,
                        event.fleet,
                        self.deadline,
                    )
                break
            steptrace.mark("s_wait", k)
            self.fleet_done.wait(remaining)
        missing = {vid: owners[vid] for vid in expected - answers.states.keys()}
        self.roster.unanswered(k, missing, answers.done)
        states = answers.states
        for vid in sorted(expected - states.keys()):  # missed: carry it over the step
            i = ids.index(vid)
            states[vid] = self._carried(k, t, vid, X[i], U[i])
        return states

    def _admit(self, answers: StepAnswers) -> None:
        """Pass what waits in the done inbox through the gate."""
        for answer in self.gate.admit(self.fleet_done.drain(), answers):
            self.watch.done(answer.fleet, answer.payload)
            back = self.roster.answered(answer.fleet)  # it answers again: it may take vehicles
            if back is not None:
                self.recorder.event(answers.step, answer.t, "", back.kind, back.fleet)

    def drain_leftovers(self) -> None:
        """At the end: decode and count whatever still waits in the inboxes (late or junk)."""
        self._admit(StepAnswers(self.step_index, {}, {}))

    def _carried(self, k: int, t: float, vid: str, X: np.ndarray, U: np.ndarray) -> np.ndarray:
        """A stand-in state row for a vehicle whose fleet did not answer step k.

        Its last state (``X``, ``U`` at ``t``) extrapolated over one step with the
        input held (constant acceleration and yaw rate), so the vehicle moves on
        without a jump and the fleet that takes it over resumes from here.
        """
        X1 = extrapolate(X[None], U[None], self.dt)[0]
        prev = self.vehicles[vid].state
        c = STATE
        row = np.full(STATE_WIDTH, math.nan)  # the errors, nr_us and qp_us: NaN
        row[c["x"] : c["omega"] + 1] = X1
        row[c["a"] : c["delta"] + 1] = U
        row[c["jerk"] : c["steer_rate"] + 1] = 0.0
        revision, ref = c["plan_revision"], slice(c["ref_x"], c["ref_y"] + 1)
        row[revision] = prev[revision] if prev is not None else -1
        row[ref] = prev[ref] if prev is not None else X1[:2]
        row[c["cbf_active"] : c["cbf_invalid"] + 1] = 0
        f = msg.FilterStats()
        row[c["cbf_intervention"] : c["cbf_distance"] + 1] = (
            f.intervention, f.slack, f.barrier, f.distance,
        )  # fmt: skip
        row[c["step"]] = k
        return row

    # --- write back, record, monitor ---------------------------------------------------
    def _write_back(self, states: dict[str, np.ndarray]) -> None:
        if not states:
            return
        ids = list(states)
        X = np.array([states[v] for v in ids])[:, 0:6]
        offsets = np.array([0.5 * self.vehicles[v].length for v in ids])
        xf, yf, ang = frames.reference_pose_to_sumo(X[:, 0], X[:, 1], X[:, 2], offsets)
        self.bridge.move(ids, np.atleast_1d(xf), np.atleast_1d(yf), np.atleast_1d(ang), X[:, 3])
        for vid in ids:
            self.vehicles[vid].state = states[vid]

    def _record(
        self,
        k: int,
        t: float,
        ids: list[str],
        X: np.ndarray,
        U: np.ndarray,
        automated: np.ndarray,
        changes: ZoneChanges,
        previous: dict[str, np.ndarray | None],
        tracked: list[Tracked],
        sizes: np.ndarray,
    ) -> tuple[np.ndarray, dict[str, list[str]]]:
        """Rows of step k: the state at t and what its fleet reported with it (step
        k-1), as one matrix of the numeric columns (:data:`VEHICLE_NUMBERS`) and the
        string columns but ``lane`` (:meth:`cosim.report.recorder.Recorder.vehicle_rows`)."""
        n = len(ids)
        controlled = changes.controlled
        reported: list[int] = []  # rows with their fleet's report of step k-1
        states: list[np.ndarray] = []
        step = STATE["step"]
        for i, vid in enumerate(ids):
            prev = previous.get(vid)
            if prev is not None and prev[step] == k - 1:
                reported.append(i)
                states.append(prev)
        report = np.empty((n, len(_REPORT_COLUMNS)))
        report[:] = _NO_REPORT
        if states:
            report[reported] = np.array(states)[:, _REPORT_STATE]
        numbers = np.empty((n, len(VEHICLE_NUMBERS)))
        numbers[:, _STEP] = k
        numbers[:, _T] = t
        numbers[:, _AUTOMATED] = automated
        numbers[:, _CONTROLLED] = controlled
        numbers[:, _S] = changes.s
        for block, runs in ((X, _STATE_RUNS), (U, _INPUT_RUNS), (sizes, _SIZE_RUNS),
                            (report, _REPORT_RUNS)):  # fmt: skip
            for src, dst in runs:
                numbers[:, dst] = block[:, src]
        strings = {
            "id": ids,
            "fleet": [tr.fleet if c else "" for tr, c in zip(tracked, controlled, strict=True)],
            "movement": list(changes.movement),
        }
        return numbers, strings

    def _monitor(
        self, k: int, t: float, ids: list[str], X: np.ndarray, automated: np.ndarray,
        sizes: np.ndarray,
    ) -> StepSafety:  # fmt: skip
        """Step k's spacing and overlaps; each overlap is recorded."""
        safety = self.monitor.check(k, t, ids, X, automated, sizes[:, 0], sizes[:, 1])
        for a, b in safety.overlaps:
            self.recorder.event(k, t, a, "overlap", b)
        return safety
