"""Sim node: owns SUMO, the clock and the recorder.

One SUMO step ``k`` (DESIGN.md):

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
   ``setSpeed``) for step k+1; record step k and check its spacing. (Doing the
   last two while the fleets compute was measured: on 2 cores with 2 fleets the
   sim is then starved by the fleets and answers their done later, a net loss.)

SUMO-driven vehicles get a kinematic state: ``vx`` = SUMO speed, ``vy = 0``,
yaw rate from the heading change over the last step, acceleration from SUMO,
and the steering angle of that yaw rate on the kinematic bicycle.
"""

from __future__ import annotations

import logging
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from cosim.bus import messages as msg
from cosim.bus import steptrace
from cosim.bus.keys import Keys
from cosim.bus.rejects import RejectCounter
from cosim.bus.session import Bus
from cosim.control.fleet import extrapolate
from cosim.errors import MessageError
from cosim.report.recorder import Recorder
from cosim.runtime.watch import WatchFeed
from cosim.safety.footprint import overlapping, pair_distances
from cosim.sumo import frames
from cosim.sumo.bridge import SumoBridge, SumoVehicle
from planner import JunctionGeometry, Movement
from planner.errors import GeometryError

log = logging.getLogger(__name__)
_REPORT_COLUMNS = (  # vehicle-table columns taken from the fleet's report of step k-1
    "jerk", "steer_rate", "plan_revision", "ref_x", "ref_y", "err_pos", "err_lat", "err_lon",
    "cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid", "cbf_intervention",
    "cbf_slack", "cbf_barrier", "cbf_distance", "nr_us", "qp_us",
)  # fmt: skip
_NO_REPORT = (math.nan, math.nan, -1, *(math.nan,) * 5, 0, 0, 0, 0, *(math.nan,) * 6)
PLAUSIBLE_SPEED_FACTOR = 2.0  # states faster than this times planner.v_max are rejected
JUMP_MARGIN_M = 1.0  # a state farther than speed * dt + this from the last one is rejected
END_MARGIN_M = 15.0  # controlled vehicles are released this far before their exit lane ends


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
    fleet: str = ""
    state: msg.VehicleState | None = None  # last state from its fleet


@dataclass
class SafetyTally:
    """Running safety figures of the run."""

    d_min: float
    min_distance: float = math.inf
    min_where: tuple = ()
    violation_steps: int = 0
    violation_pairs: set = field(default_factory=set)
    overlaps: list = field(default_factory=list)  # (step, t, a, b)
    sumo_collisions: list = field(default_factory=list)  # (step, t, collider, victim, type)


class SimNode:
    """SUMO on the bus.

    Parameters
    ----------
    bus : Bus
    keys : Keys
    bridge : SumoBridge
    geometry : JunctionGeometry
    scenario : cosim.scenario.loader.Scenario
    recorder : Recorder
    local_nodes : list of callables
        In-process nodes' ``pump`` (embedded run), called while waiting.
    planner : callable, optional
        ``planner(world) -> {vehicle: plan revision}``, called with each snapshot
        before it is published (:meth:`cosim.runtime.planner_node.PlannerNode.handle`).
    deadline : float
        Wall seconds to wait for every live fleet's answer to one step.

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
        geometry: JunctionGeometry,
        scenario,
        recorder: Recorder,
        local_nodes: list[Callable[[], int]] = (),  # type: ignore[assignment]
        deadline: float = 5.0,
        planner: Callable[[msg.World], dict[str, int]] | None = None,
    ) -> None:
        self.bus, self.keys, self.bridge, self.geometry = bus, keys, bridge, geometry
        self.scenario = scenario
        self.recorder = recorder
        self.live: list[str] = []  # fleets with a liveliness token, in order of appearance
        self.unresponsive: set[str] = set()  # live but missed a deadline; no new vehicles
        self.alive_events = bus.watch_liveliness(keys.all_alive)
        self.fleet_done = bus.subscribe(keys.all_fleet_done)
        self.handovers: list[tuple[int, float, str, str, str]] = []  # step, t, vehicle, from, to
        self.fallbacks = 0
        self._pending_handover: dict[str, str] = {}  # vehicle -> reason
        self._poses: dict[str, np.ndarray] = {}  # controlled vehicles' states at this step
        self.plausible_speed = PLAUSIBLE_SPEED_FACTOR * scenario.planner.v_max
        self.a_bound = max(abs(scenario.limits.a_min), scenario.limits.a_max)
        self.local_nodes = list(local_nodes)
        self.planner = planner
        self.deadline = deadline
        self.zone = scenario.control_zone
        self.front_offset = scenario.planner.reference_to_front
        self.wheelbase = scenario.plant.lf + scenario.plant.lr
        self.automated_types = set(scenario.automated_types)
        self.dt = scenario.run.dt_sumo
        self.world_pub = bus.publisher(keys.world)
        self.watch = WatchFeed(bus, keys)  # the dashboards' low-rate key
        self.rejected = RejectCounter("sim")
        self.tally = SafetyTally(scenario.cbf.d_min)
        self.vehicles: dict[str, Tracked] = {}
        self.step_index = 0
        self.joined_total = 0
        self.left_total = 0
        self.deadline_misses = 0
        self.automated_seen: set[str] = set()
        self.human_seen: set[str] = set()

    # --- per-vehicle bookkeeping -------------------------------------------------
    def _movement(self, tr: Tracked, sv: SumoVehicle) -> Movement | None:
        """The vehicle's junction movement: fixed once controlled, else from lane and route."""
        if tr.movement is not None and tr.controlled:
            return tr.movement
        edge = sv.lane.rsplit("_", 1)[0]
        ahead = tr.route[tr.route.index(edge) + 1 :] if edge in tr.route else tr.route
        found = self.geometry.movement_for(sv.lane, ahead)
        if found is not None:
            tr.movement = found
        return tr.movement

    def _arc_length(self, movement: Movement, sv: SumoVehicle, xy: np.ndarray) -> float:
        """Arc length of the reference point; projection when SUMO's lane is off the path."""
        try:
            return movement.arc_length(sv.lane, sv.lane_pos) - self.front_offset
        except GeometryError:
            poly = movement.polyline()
            seg = np.diff(poly, axis=0)
            seg_len = np.hypot(seg[:, 0], seg[:, 1])
            rel = xy - poly[:-1]
            u = np.clip(np.einsum("ij,ij->i", rel, seg) / np.maximum(seg_len**2, 1e-12), 0, 1)
            d = np.hypot(*(poly[:-1] + u[:, None] * seg - xy).T)
            i = int(np.argmin(d))
            return float(np.concatenate(([0.0], np.cumsum(seg_len)))[i] + u[i] * seg_len[i])

    def _in_zone(self, movement: Movement, s: float) -> bool:
        """Inside the control zone: from ``radius`` before the junction entry to
        ``release_distance`` after its exit, and in any case ``END_MARGIN_M`` before the
        end of the movement's exit lane (SUMO then drives the vehicle off the network:
        a vehicle placed by ``moveToXY`` would be pinned at the lane end and never arrive).
        """
        s_front = s + self.front_offset
        release = min(
            movement.junction_exit + self.zone.release_distance,
            movement.length - self.front_offset - END_MARGIN_M,
        )
        return (s_front >= movement.junction_entry - self.zone.radius) and s <= release

    def _usable(self) -> list[str]:
        return [f for f in self.live if f not in self.unresponsive]

    def _assign(self, exclude: str = "") -> str | None:
        """The usable fleet with the fewest controlled vehicles (ties: first seen)."""
        usable = [f for f in self._usable() if f != exclude] or (
            [exclude] if exclude in self._usable() else []
        )
        if not usable:
            return None
        load = {f: 0 for f in usable}
        for tr in self.vehicles.values():
            if tr.controlled and tr.fleet in load:
                load[tr.fleet] += 1
        return min(usable, key=lambda f: (load[f], self.live.index(f)))

    def _fleet_events(self, k: int, t: float) -> None:
        """Apply liveliness changes: new fleets become usable, lost ones lose vehicles."""
        for key, alive in self.alive_events.drain():
            node = self.keys.node_of(key)
            if node is None or not node.startswith("fleet"):
                continue
            if alive and node not in self.live:
                self.live.append(node)
                self.unresponsive.discard(node)
                self.recorder.event(k, t, "", "fleet_up", node)
            elif not alive and node in self.live:
                self.live.remove(node)
                self.unresponsive.discard(node)
                self.recorder.event(k, t, "", "fleet_down", node)
                for tr in self.vehicles.values():
                    if tr.controlled and tr.fleet == node:
                        self._pending_handover[tr.id] = f"{node} gone"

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
    def step(self) -> dict:
        """One SUMO step; returns the step's figures."""
        w0 = time.perf_counter()
        steptrace.mark("s_start", self.step_index)
        view = self.bridge.step()
        w1 = time.perf_counter()
        k, t = self.step_index, view.time
        self._fleet_events(k, t)
        left: list[str] = []
        for vid in view.arrived:
            tr = self.vehicles.pop(vid, None)
            if tr is not None and tr.controlled:
                left.append(vid)
                self.recorder.event(k, t, vid, "leave", "arrived")
            self.bridge.forget(vid)
        for collider, victim, kind in view.collisions:
            self.tally.sumo_collisions.append((k, t, collider, victim, kind))
            self.recorder.event(k, t, collider, "sumo_collision", f"{victim} {kind}")
        for vid in view.departed:
            sv = view.vehicles[vid]
            length, width = self.bridge.dimensions(vid)
            automated = sv.type_id in self.automated_types
            self.vehicles[vid] = Tracked(vid, automated, length, width, self.bridge.route(vid))
            (self.automated_seen if automated else self.human_seen).add(vid)
        ids = sorted(view.vehicles)
        M = len(ids)
        X = np.zeros((M, 6))
        U = np.zeros((M, 2))
        movement_ids: list[str] = []
        s_list: list[float] = []
        automated = np.zeros(M, dtype=bool)
        controlled = np.zeros(M, dtype=bool)
        fallback = [False] * M
        joined: list[msg.Join] = []
        for i, vid in enumerate(ids):
            sv, tr = view.vehicles[vid], self.vehicles[vid]
            automated[i] = tr.automated
            if tr.controlled and tr.state is not None:
                X[i] = tr.state.X
                U[i] = tr.state.U
                fallback[i] = tr.state.filter.infeasible > 0
            else:
                x, y, psi = frames.sumo_pose_to_reference(
                    sv.x_front, sv.y_front, sv.angle_deg, 0.5 * tr.length
                )
                omega = 0.0
                if tr.psi_prev is not None:
                    omega = float(frames.wrap_pi(psi - tr.psi_prev)) / self.dt
                delta = math.atan(self.wheelbase * omega / sv.speed) if sv.speed > 0.5 else 0.0
                X[i] = (x, y, psi, sv.speed, 0.0, omega)
                U[i] = (sv.accel, delta)
            tr.psi_prev = float(X[i, 2])
            movement = self._movement(tr, sv)
            s = math.nan
            in_zone = False
            if movement is not None:
                s = self._arc_length(movement, sv, X[i, :2])
                in_zone = self._in_zone(movement, s)
            if tr.controlled and (not in_zone) and s > movement.junction_entry:  # type: ignore[union-attr]
                tr.controlled, tr.released = False, True
                # SUMO drives the last metres (END_MARGIN_M) at the speed the vehicle
                # had; resuming its own model, it sped up at up to 3 m/s^2 beside cars on
                # the parallel lane (four_way_mixed seed 42, t = 298.4 s)
                self.bridge.release_control(vid, hold_speed=max(float(sv.speed), 0.0))
                left.append(vid)
                self.recorder.event(k, t, vid, "leave", f"released at s = {s:.1f} m")
            elif tr.automated and not tr.controlled and not tr.released and in_zone:
                fleet = self._assign()
                if fleet is not None:
                    tr.controlled = True
                    tr.fleet = fleet
                    tr.state = None
                    self.bridge.take_control(vid)
                    joined.append(msg.Join(vid, movement.id, tr.fleet))  # type: ignore[union-attr]
                    self.joined_total += 1
                    self.recorder.event(k, t, vid, "join", f"{movement.id} -> {tr.fleet}")  # type: ignore[union-attr]
            elif tr.controlled and vid in self._pending_handover:
                reason = self._pending_handover.pop(vid)
                old = tr.fleet
                fleet = self._assign(exclude=old)
                if fleet is None:
                    tr.controlled, tr.released = False, True
                    self.bridge.release_control(vid)
                    left.append(vid)
                    self.fallbacks += 1
                    self.recorder.event(k, t, vid, "fallback_sumo", f"{reason}; no live fleet")
                else:
                    tr.fleet = fleet
                    joined.append(msg.Join(vid, movement.id, fleet))  # type: ignore[union-attr]
                    self.handovers.append((k, t, vid, old, fleet))
                    self.recorder.event(k, t, vid, "handover", f"{old} -> {fleet} ({reason})")
            controlled[i] = tr.controlled
            in_scope = in_zone and (tr.controlled or not tr.automated)
            movement_ids.append(movement.id if (movement is not None and in_scope) else "")
            s_list.append(s if in_scope else math.nan)
        self.left_total += len(left)
        world = msg.World(
            schema=msg.SCHEMA,
            run=self.keys.run,
            step=k,
            t=t,
            ids=ids,
            automated=automated.tolist(),
            controlled=controlled.tolist(),
            X=X.ravel().tolist(),
            U=U.ravel().tolist(),
            movement=movement_ids,
            s=s_list,
            joined=joined,
            left=left,
            fallback=fallback if any(fallback) else [],
        )
        if self.planner is not None:
            world.revisions = self.planner(world)
        payload = msg.encode(world)
        steptrace.mark("s_put0", k)
        self.world_pub.put(payload)
        steptrace.mark("s_put1", k)
        self.watch.trail(k, ids, X, automated)
        self.watch.world(k, t, payload)
        expected = {vid for i, vid in enumerate(ids) if controlled[i]}
        previous = {vid: self.vehicles[vid].state for vid in expected}
        self._poses = {vid: X[i] for i, vid in enumerate(ids) if vid in expected}
        w2 = time.perf_counter()
        states = self._collect(k, t, expected)
        for vid in expected - states.keys():  # missed: carry the vehicle over the step
            i = ids.index(vid)
            states[vid] = self._carried(k, t, vid, X[i], U[i])
        w3 = time.perf_counter()
        steptrace.mark("s_got", k)
        self._write_back(states)
        rows = self._record(k, t, ids, X, U, automated, controlled, movement_ids, s_list, previous)
        d_min, pair, n_overlap = self._safety(k, t, ids, X, automated)
        self.watch.spacing(k, t, d_min, pair)
        self.recorder.vehicles(rows)  # with the step row: an interrupted step leaves neither
        w4 = time.perf_counter()
        row = {
            "step": k,
            "t": t,
            "wall_ms": (w4 - w0) * 1e3,
            "sumo_ms": (w1 - w0) * 1e3,
            "wait_ms": (w3 - w2) * 1e3,
            "vehicles": M,
            "controlled": len(expected),
            "min_distance": d_min,
            "min_pair": pair,
            "overlaps": n_overlap,
        }
        self.recorder.step(row)
        steptrace.mark("s_end", k)
        self.step_index += 1
        return row

    def _collect(self, k: int, t: float, expected: set[str]) -> dict[str, msg.VehicleState]:
        """States of step k: until every live fleet that owns a vehicle or may take one
        has answered (or the deadline)."""
        got: dict[str, msg.VehicleState] = {}
        owners = {self.vehicles[v].fleet for v in expected}
        waiting = {f for f in self.live if f not in self.unresponsive} | owners
        done: set[str] = set()
        end = time.perf_counter() + self.deadline
        activity = self.bus.activity
        while True:
            activity.clear()  # before looking, so an arrival during the look is not lost
            for pump in self.local_nodes:
                pump()
            self._drain_done(k, done, got, expected)
            self._fleet_events(k, t)
            waiting &= set(self.live)  # a fleet gone is not waited for: its vehicles move on
            if waiting <= done:
                break
            remaining = end - time.perf_counter()
            if remaining <= 0:
                late = sorted(waiting - done)
                self.deadline_misses += 1
                for fleet in late:
                    if fleet in self.live:
                        self.unresponsive.add(fleet)
                    self.recorder.event(k, t, "", "deadline_miss", fleet)
                    log.warning(
                        "step %d: fleet %s missed the %.3f s deadline", k, fleet, self.deadline
                    )
                break
            activity.wait(remaining)
        for vid in sorted(expected - got.keys()):
            fleet = self.vehicles[vid].fleet
            if fleet in done:
                why = f"no valid state from {fleet} at step {k}"
            elif fleet in self.live:
                why = f"{fleet} missed step {k}"
            else:
                why = f"{fleet} gone"
            self._pending_handover.setdefault(vid, why)
        return got

    def drain_leftovers(self) -> None:
        """At the end: decode and count whatever still waits in the inboxes (late or junk)."""
        self._drain_done(self.step_index, set(), {}, set())

    def _drain_done(self, k: int, done: set[str], got, expected) -> None:
        for key, payload in self.fleet_done.drain():
            try:
                m = msg.decode(msg.FleetDone, payload)
            except MessageError as exc:
                self.rejected.count(key, msg.reason(exc), exc)
                continue
            if m.run != self.keys.run:
                self.rejected.count(key, "foreign_run")
            elif self.keys.fleet_of(key) != m.fleet:
                self.rejected.count(key, "wrong_fleet")
            elif m.step != k:
                self.rejected.count(key, "stale" if m.step < k else "future")
            elif m.fleet in done:
                self.rejected.count(key, "duplicate")
            else:
                done.add(m.fleet)
                self.watch.done(m.fleet, payload)
                if m.fleet in self.unresponsive:  # it answers again: it may take vehicles
                    self.unresponsive.discard(m.fleet)
                    self.recorder.event(k, m.t, "", "fleet_back", m.fleet)
                for state in m.states:
                    self._accept(k, key, m.fleet, state, got, expected)

    def _carried(self, k: int, t: float, vid: str, X: np.ndarray, U: np.ndarray):
        """A stand-in state for a vehicle whose fleet did not answer step k.

        Its last state (``X``, ``U`` at ``t``) extrapolated over one step with the
        input held (constant acceleration and yaw rate), so the vehicle moves on
        without a jump and the fleet that takes it over resumes from here.
        """
        X1 = extrapolate(X[None], U[None], self.dt)[0]
        prev = self.vehicles[vid].state
        nan = math.nan
        return msg.VehicleState(
            schema=msg.SCHEMA,
            run=self.keys.run,
            step=k,
            t=t + self.dt,
            id=vid,
            fleet=self.vehicles[vid].fleet,
            X=X1.tolist(),
            U=list(U),
            udot=[0.0, 0.0],
            plan_revision=prev.plan_revision if prev is not None else -1,
            reference=prev.reference if prev is not None else X1[:2].tolist(),
            error=[nan, nan, nan],
            filter=msg.FilterStats(),
            nr_us=nan,
            qp_us=nan,
        )

    def _accept(self, k, key, fleet, m: msg.VehicleState, got, expected) -> None:
        """Take one state of ``fleet``'s answer to step k, or count why not."""
        if m.run != self.keys.run:
            self.rejected.count(key, "foreign_run")
        elif m.step != k:
            self.rejected.count(key, "stale" if m.step < k else "future")
        elif m.id in got:
            self.rejected.count(key, "duplicate")
        elif m.id not in expected:
            self.rejected.count(key, "not_controlled")
        elif m.fleet != fleet or fleet != self.vehicles[m.id].fleet:
            self.rejected.count(key, "not_owner")
        else:
            reason = self._implausible(m)
            if reason:
                self.rejected.count(key, reason, f"{m.id} at step {k}")
            else:
                got[m.id] = m

    def _implausible(self, m: msg.VehicleState) -> str:
        """Why a well-formed state cannot be physical ("" if it can)."""
        prev = self._poses.get(m.id)
        speed = math.hypot(m.X[3], m.X[4])
        if speed > self.plausible_speed:
            return "implausible_speed"
        if prev is not None:
            reach = (max(speed, math.hypot(prev[3], prev[4])) + self.a_bound * self.dt) * self.dt
            if math.hypot(m.X[0] - prev[0], m.X[1] - prev[1]) > reach + JUMP_MARGIN_M:
                return "implausible_jump"
        return ""

    def _write_back(self, states: dict[str, msg.VehicleState]) -> None:
        if not states:
            return
        ids = list(states)
        X = np.array([states[v].X for v in ids])
        offsets = np.array([0.5 * self.vehicles[v].length for v in ids])
        xf, yf, ang = frames.reference_pose_to_sumo(X[:, 0], X[:, 1], X[:, 2], offsets)
        self.bridge.move(ids, np.atleast_1d(xf), np.atleast_1d(yf), np.atleast_1d(ang), X[:, 3])
        for vid in ids:
            self.vehicles[vid].state = states[vid]

    def _record(self, k, t, ids, X, U, automated, controlled, movement_ids, s_list, previous):
        """Rows of step k (columns): the state at t and what its fleet reported with it
        (step k-1)."""
        n = len(ids)
        X, U = np.asarray(X, float), np.asarray(U, float)
        tracked = [self.vehicles[vid] for vid in ids]
        cols: dict[str, list] = {
            "step": [k] * n,
            "t": [t] * n,
            "id": list(ids),
            "automated": [bool(a) for a in automated],
            "controlled": [bool(c) for c in controlled],
            "fleet": [tr.fleet if c else "" for tr, c in zip(tracked, controlled, strict=True)],
            "movement": list(movement_ids),
            "s": list(s_list),
            "a": U[:, 0].tolist(),
            "delta": U[:, 1].tolist(),
            "length": [tr.length for tr in tracked],
            "width": [tr.width for tr in tracked],
        }
        for j, name in enumerate(("x", "y", "psi", "vx", "vy", "omega")):
            cols[name] = X[:, j].tolist()
        rows = []
        for vid in ids:
            prev = previous.get(vid)
            if prev is not None and prev.step == k - 1:
                f = prev.filter
                rows.append(
                    (
                        prev.udot[0], prev.udot[1], prev.plan_revision,
                        prev.reference[0], prev.reference[1],
                        prev.error[0], prev.error[1], prev.error[2],
                        f.active, f.hold, f.infeasible, f.invalid,
                        f.intervention, f.slack, f.barrier, f.distance,
                        prev.nr_us, prev.qp_us,
                    )
                )  # fmt: skip
            else:
                rows.append(_NO_REPORT)
        columns = zip(*rows, strict=True) if rows else ([] for _ in _REPORT_COLUMNS)
        for name, column in zip(_REPORT_COLUMNS, columns, strict=True):
            cols[name] = list(column)
        return cols

    def _safety(self, k, t, ids, X, automated) -> tuple[float, str, int]:
        if len(ids) < 2:
            return math.inf, "", 0
        ii, jj, d = pair_distances(X[:, :2], automated)
        if d.size == 0:
            return math.inf, "", 0
        p = int(np.argmin(d))
        pair = f"{ids[ii[p]]}|{ids[jj[p]]}"
        if d[p] < self.tally.min_distance:
            self.tally.min_distance = float(d[p])
            self.tally.min_where = (
                k,
                t,
                ids[ii[p]],
                ids[jj[p]],
                float(X[ii[p], 0]),
                float(X[ii[p], 1]),
            )
        close = d < self.tally.d_min
        if close.any():
            self.tally.violation_steps += 1
            for q in np.flatnonzero(close):
                self.tally.violation_pairs.add((ids[ii[q]], ids[jj[q]]))
        lengths = np.array([self.vehicles[v].length for v in ids])
        widths = np.array([self.vehicles[v].width for v in ids])
        half_diagonal = 0.5 * np.hypot(lengths, widths)
        near = d < half_diagonal[ii] + half_diagonal[jj]  # farther apart, rectangles cannot touch
        n_overlap = 0
        if near.any():
            hit = overlapping(X[:, :2], X[:, 2], lengths, widths, ii[near], jj[near])
            for a, b in zip(ii[near][hit], jj[near][hit], strict=True):
                self.tally.overlaps.append((k, t, ids[a], ids[b]))
                self.recorder.event(k, t, ids[a], "overlap", ids[b])
            n_overlap = int(hit.sum())
        return float(d[p]), pair, n_overlap
