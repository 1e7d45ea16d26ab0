"""The one module that owns libsumo: start, step, read, write back, close.

SUMO runs headless with the options that keep evidence (DESIGN.md):

* ``--collision.check-junctions true --collision.action warn
  --collision.mingap-factor 0``: physical collisions (overlapping bodies, also on
  junctions) are detected and recorded, nothing is removed; a gap below the
  vType's minGap is not a collision (the 5 m centre spacing leaves 0.2 m
  between bumpers of 4.8 m cars, and our own check measures spacing);
* ``--time-to-teleport -1``: no teleports (a stuck vehicle stays stuck, visibly);
* the SSM device on the automated vehicle types only (TTC, DRAC, PET);
* ``tripinfo``, ``collision``, ``statistic`` and ``ssm`` outputs and SUMO's log
  in the run folder;
* with a :class:`DepartureGuard` (``cosim run`` always has one) the sim, not SUMO,
  inserts the route file's vehicles, each once its entry is safe for the automated
  stack (SUMO gets the file's vTypes and routes only).

Positions here are SUMO's own (front bumper, degrees clockwise from north);
:mod:`cosim.frames` converts them. A vehicle under co-simulation control gets
speed mode 0 and lane-change mode 0 (SUMO neither brakes nor changes lanes for
it), is placed by ``moveToXY`` on its route (``keepRoute=1``) and has its speed
set, so SUMO-driven vehicles see its true position and speed. Released vehicles
get SUMO's default modes back and continue under SUMO's driver model.
"""

from __future__ import annotations

import contextlib
import logging
import math
import os
import sys
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import libsumo
import numpy as np
from libsumo import constants as tc

from cosim.errors import SumoError

log = logging.getLogger(__name__)

SPEED_MODE_DEFAULT = 31
LANE_CHANGE_MODE_DEFAULT = 1621
KEEP_ROUTE = 1  # moveToXY: map onto the vehicle's route
SSM_MEASURES = "TTC DRAC PET"
_SUBSCRIBED = (
    tc.VAR_POSITION,
    tc.VAR_ANGLE,
    tc.VAR_SPEED,
    tc.VAR_ACCELERATION,
    tc.VAR_LANE_ID,
    tc.VAR_LANEPOSITION,
)
_SSM_TYPE_PARAMS = {
    "has.ssm.device": "true",
    "device.ssm.measures": SSM_MEASURES,
    "device.ssm.thresholds": "3.0 3.0 2.0",
    "device.ssm.range": "50.0",
    "device.ssm.extratime": "5.0",
    "device.ssm.trajectories": "false",
    "device.ssm.geo": "false",
    "device.ssm.write-positions": "false",
    "device.ssm.write-lane-positions": "false",
    "device.ssm.exclude-conflict-types": "",
    "device.ssm.mdrac.prt": "1.0",
}
OUTPUT_FILES = {
    "tripinfo": "tripinfo.xml",
    "collision": "collisions.xml",
    "statistic": "statistics.xml",
    "ssm": "ssm.xml",
    "log": "sumo.log",
}


@contextlib.contextmanager
def _quiet_stdout():
    """SUMO prints its banner and statistics on file descriptor 1; they go to the log."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no real stdout (embedded interpreter)
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
            yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


class SumoVehicle(NamedTuple):
    """One vehicle as SUMO reports it after a step (SUMO frame).

    Immutable; a named tuple because the bridge makes one per vehicle and step.
    """

    id: str
    type_id: str
    x_front: float  # m
    y_front: float  # m
    angle_deg: float  # degrees clockwise from north
    speed: float  # m/s
    accel: float  # m/s^2
    lane: str
    lane_pos: float  # m, front bumper along the lane


@dataclass
class StepView:
    """What one SUMO step produced."""

    time: float
    vehicles: dict[str, SumoVehicle]
    departed: list[str]
    arrived: list[str]
    collisions: list[tuple[str, str, str]]  # (collider, victim, type)


class SumoBridge:
    """libsumo session of one run.

    Parameters
    ----------
    sumocfg : Path
        The scenario's SUMO configuration.
    out_dir : Path
        Run folder; SUMO's outputs are written there.
    dt_sumo : float
        Step length [s] (overrides the sumocfg).
    seed : int
        SUMO ``--seed``.
    automated_types : tuple of str
        vType ids under co-simulation control (equipped with the SSM device).
    extra_args : tuple of str
        More SUMO options (appended last).
    departures : cosim.departures.DepartureGuard, optional
        The sim inserts the route file's vehicles itself, each once its entry is safe
        (SUMO gets the routes without vehicles); without it SUMO inserts them.
    """

    def __init__(
        self,
        sumocfg: Path,
        out_dir: Path,
        dt_sumo: float,
        seed: int,
        automated_types: tuple[str, ...],
        extra_args: tuple[str, ...] = (),
        ssm: bool = True,
        departures=None,
    ) -> None:
        self.sumocfg = Path(sumocfg)
        self.out_dir = Path(out_dir).resolve()  # SUMO resolves relative outputs against the sumocfg
        self.dt_sumo = float(dt_sumo)
        self.seed = int(seed)
        self.automated_types = tuple(automated_types)
        self.extra_args = tuple(extra_args)
        self.ssm = ssm
        self.departures = departures  # a cosim.departures.DepartureGuard, or SUMO inserts
        self._open = False
        self._types: dict[str, str] = {}
        self._routes: dict[str, tuple[str, ...]] = {}
        self._dims: dict[str, tuple[float, float]] = {}
        self._moved = False

    def command(self) -> list[str]:
        """The SUMO command line of this run."""
        out = self.out_dir
        cmd = [
            "sumo",
            "-c",
            str(self.sumocfg),
            "--step-length",
            repr(self.dt_sumo),
            "--seed",
            str(self.seed),
            "--collision.check-junctions",
            "true",
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--time-to-teleport",
            "-1",
            "--tripinfo-output",
            str(out / OUTPUT_FILES["tripinfo"]),
            "--collision-output",
            str(out / OUTPUT_FILES["collision"]),
            "--statistic-output",
            str(out / OUTPUT_FILES["statistic"]),
            "--log",
            str(out / OUTPUT_FILES["log"]),
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
            "--device.ssm.probability",
            "0",
            "--device.ssm.file",
            str(out / OUTPUT_FILES["ssm"]),
            "--no-warnings",
            "false",
        ]
        if self.departures is not None:  # vTypes and routes only: the sim adds the vehicles
            cmd += ["--route-files", str(self.departures.without_vehicles)]
        return cmd + list(self.extra_args)

    def start(self) -> None:
        """Start SUMO (raises SumoError with SUMO's message)."""
        if self._open:
            raise SumoError("SUMO is already running in this process")
        self.out_dir.mkdir(parents=True, exist_ok=True)
        try:
            with _quiet_stdout():
                libsumo.start(self.command())
        except Exception as exc:
            raise SumoError(f"SUMO did not start with {self.sumocfg}: {exc}") from None
        self._open = True
        if self.ssm:
            known = set(libsumo.vehicletype.getIDList())
            for type_id in self.automated_types:
                if type_id not in known:
                    continue  # distributions define types lazily; checked at departure
                for key, value in _SSM_TYPE_PARAMS.items():
                    libsumo.vehicletype.setParameter(type_id, key, value)

    @property
    def time(self) -> float:
        """Current SUMO time [s]."""
        return float(libsumo.simulation.getTime())

    def step(self) -> StepView:
        """Advance SUMO by one step and read every vehicle."""
        try:
            if self.departures is not None:
                self.departures.release(self.time + self.dt_sumo)
            libsumo.simulationStep()
        except Exception as exc:
            raise SumoError(f"SUMO step at t = {self.time:.2f} s failed: {exc}") from None
        self._moved = False
        departed = list(libsumo.simulation.getDepartedIDList())
        for vid in departed:
            libsumo.vehicle.subscribe(vid, _SUBSCRIBED)
            self._types[vid] = libsumo.vehicle.getTypeID(vid)
            self._routes[vid] = tuple(libsumo.vehicle.getRoute(vid))
            self._dims[vid] = (libsumo.vehicle.getLength(vid), libsumo.vehicle.getWidth(vid))
        arrived = list(libsumo.simulation.getArrivedIDList())
        collisions = [(c.collider, c.victim, c.type) for c in libsumo.simulation.getCollisions()]
        vehicles = {}
        for vid, r in libsumo.vehicle.getAllSubscriptionResults().items():
            x, y = r[tc.VAR_POSITION]
            vehicles[vid] = SumoVehicle(
                vid,
                self._types[vid],
                x,
                y,
                r[tc.VAR_ANGLE],
                r[tc.VAR_SPEED],
                r[tc.VAR_ACCELERATION],
                r[tc.VAR_LANE_ID],
                r[tc.VAR_LANEPOSITION],
            )
        for vid in arrived:
            self._types.pop(vid, None)
        return StepView(self.time, vehicles, departed, arrived, collisions)

    def route(self, vehicle_id: str) -> tuple[str, ...]:
        """Edges of the vehicle's route (read at departure)."""
        return self._routes[vehicle_id]

    def dimensions(self, vehicle_id: str) -> tuple[float, float]:
        """Length and width [m] (read at departure)."""
        return self._dims[vehicle_id]

    def forget(self, vehicle_id: str) -> None:
        """Drop cached data of a vehicle that has left."""
        self._routes.pop(vehicle_id, None)
        self._dims.pop(vehicle_id, None)

    def take_control(self, vehicle_id: str) -> None:
        """SUMO stops driving ``vehicle_id``: no speed checks, no lane changes."""
        libsumo.vehicle.setSpeedMode(vehicle_id, 0)
        libsumo.vehicle.setLaneChangeMode(vehicle_id, 0)

    def release_control(self, vehicle_id: str, hold_speed: float | None = None) -> None:
        """Hand ``vehicle_id`` back to SUMO's driver model.

        With ``hold_speed`` [m/s] SUMO keeps that speed (still braking where its safety
        checks ask for it, speed mode default) instead of resuming its own acceleration;
        the sim uses it at the end of the control zone, the last metres before the exit
        lane ends, so a vehicle leaving the network goes on as its controller left it.
        """
        libsumo.vehicle.setSpeed(vehicle_id, -1.0 if hold_speed is None else hold_speed)
        libsumo.vehicle.setSpeedMode(vehicle_id, SPEED_MODE_DEFAULT)
        libsumo.vehicle.setLaneChangeMode(vehicle_id, LANE_CHANGE_MODE_DEFAULT)

    def move(
        self,
        vehicle_ids: list[str],
        x_front: np.ndarray,
        y_front: np.ndarray,
        angle_deg: np.ndarray,
        speed: np.ndarray,
    ) -> list[str]:
        """Place controlled vehicles (SUMO frame) for the next step; returns ids SUMO refused."""
        refused = []
        self._moved = bool(vehicle_ids)
        set_speed, move_to = libsumo.vehicle.setSpeed, libsumo.vehicle.moveToXY
        poses = zip(
            vehicle_ids,
            np.asarray(x_front, dtype=float).tolist(),
            np.asarray(y_front, dtype=float).tolist(),
            np.asarray(angle_deg, dtype=float).tolist(),
            np.asarray(speed, dtype=float).tolist(),
            strict=True,
        )
        for vid, x, y, angle, v in poses:
            try:
                set_speed(vid, max(0.0, v))
                move_to(vid, "", -1, x, y, angle, KEEP_ROUTE)
            except libsumo.TraCIException as exc:
                log.warning("SUMO refused to move %s: %s", vid, exc)
                refused.append(vid)
        return refused

    def lane_shapes(self) -> dict[str, list[tuple[float, float]]]:
        """Centre-line shape of every non-internal lane (for maps and dashboards)."""
        return {
            lane: [tuple(p) for p in libsumo.lane.getShape(lane)]
            for lane in libsumo.lane.getIDList()
        }

    def pending(self) -> int:
        """Vehicles still to be inserted or running."""
        return int(libsumo.simulation.getMinExpectedNumber())

    def close(self) -> None:
        """Close SUMO (flushes its outputs); safe to call twice."""
        if self._open:
            try:
                if self._moved:
                    # libsumo keeps pending moveToXY requests across close() and applies
                    # them to freed vehicles in the next simulation of this process
                    # (a segfault): apply them with one last step first
                    libsumo.simulationStep()
                with _quiet_stdout():
                    libsumo.close()
            finally:
                self._open = False


# --- departures held until their entry is safe ------------------------------------
MARGIN_M = 1.0  # added to every required distance


@dataclass
class Departure:
    id: str
    depart: float
    attrs: dict[str, str]
    lane: str = ""  # lane id of the entry (first edge + departLane)


@dataclass
class DepartureGuard:
    """Holds and releases the vehicles of ``routes``.
    Departures held until their entry is safe for the automated stack.

    SUMO inserts a vehicle when its own car-following model says the lane ahead is free
    (with the vType's ``decel``, against the leader on the same lane only). At a network
    boundary with a queue that has grown back to it, that put vehicles 3.2 m beside a
    stopped vehicle on the parallel lane, or at 13.89 m/s right behind a queue the
    planner (which brakes at ``planner.a_min``) cannot stop for: in ``four_way_dense``
    87 % of the pair-steps below 5 m started within 1.1 s of such an insertion.

    So the sim inserts the scenario's vehicles itself: SUMO is started with the route
    file's vTypes and routes but without its ``<vehicle>`` elements (a copy in the run
    folder), and :meth:`DepartureGuard.release`, called before every SUMO step, adds each
    vehicle that is due (``libsumo.vehicle.add`` with its own type, route, lane, position
    and speed) once its entry is clear:

    * on its lane, the nearest vehicle ahead is far enough for a vehicle inserted at the
      lane's speed limit to stop behind it braking at ``brake`` [m/s^2] with ``gap`` [m]
      left (its own speed counted);
    * on a parallel lane (same edge, same direction, passenger traffic allowed) the same
      with the longitudinal offset ``abreast`` [m] in place of the gap: the offset below
      which two vehicles side by side are closer than ``d_min`` (the planner's rule for
      parallel lanes, docs/planner.md).

    A held vehicle waits outside the network, as it would upstream; vehicles of one lane
    keep their order (a held one holds the ones behind it on that lane). Every hold is
    counted (:attr:`DepartureGuard.held_s`) for the report; SUMO's ``tripinfo``
    ``depart`` is the time the sim added the vehicle.


    Parameters
    ----------
    routes : Path
        The scenario's route file.
    out_dir : Path
        Run folder: the copy without vehicles is written there.
    brake : float
        Deceleration a newly inserted vehicle can count on [m/s^2] (``-planner.a_min``).
    gap : float
        Bumper gap left behind a stopped leader [m] (``planner.standstill_gap``).
    d_min : float
        Spacing spec [m]; with ``margin`` it gives the parallel-lane offset.
    """

    routes: Path
    out_dir: Path
    brake: float = 3.0
    gap: float = 2.5
    d_min: float = 5.0
    margin: float = 0.5
    order: list[Departure] = field(default_factory=list)  # every departure, by depart time
    held_s: dict[str, float] = field(default_factory=dict)  # vehicle -> seconds held

    def __post_init__(self) -> None:
        tree = ET.parse(self.routes)
        root = tree.getroot()
        self._route_edges = {
            r.get("id"): r.get("edges", "").split() for r in root.iter("route") if r.get("id")
        }
        for el in [e for e in root if e.tag in ("vehicle", "trip", "flow")]:
            if el.tag != "vehicle" or el.get("route") not in self._route_edges:
                raise ValueError(
                    f"{self.routes}: <{el.tag} id={el.get('id')!r}>: expected <vehicle> "
                    f"elements with a route id (the sim inserts them itself)"
                )
            root.remove(el)
            self.order.append(
                Departure(el.get("id", ""), float(el.get("depart", "0")), dict(el.attrib))
            )
        self.order.sort(key=lambda d: d.depart)  # stable: the file's order among equals
        self._next = 0  # order[_next:] are not due yet
        self._due: list[Departure] = []  # due and not added yet (held), in order
        self.without_vehicles = Path(self.out_dir) / "routes-without-vehicles.rou.xml"
        self.out_dir.mkdir(parents=True, exist_ok=True)
        tree.write(self.without_vehicles, encoding="utf-8", xml_declaration=True)
        self._parallel: dict[str, list[tuple[str, float]]] = {}
        self._lengths: dict[str, float] = {}  # vType id -> length
        self._released: dict[str, str] = {}  # vehicle -> entry edge, once added
        self._waiting_since: dict[str, float] = {}

    def abreast(self, lateral: float) -> float:
        """Longitudinal offset [m] below which two vehicles ``lateral`` metres apart across
        the lanes are closer than ``d_min + margin`` (4.47 m for the scenarios' 3.2 m)."""
        return math.sqrt(max((self.d_min + self.margin) ** 2 - lateral**2, 0.0))

    def _entry(self, d: Departure) -> str:
        if not d.lane:
            first = self._route_edges[d.attrs["route"]][0]
            d.lane = f"{first}_{int(d.attrs.get('departLane', '0'))}"
        return d.lane

    def _parallel_lanes(self, lane: str) -> list[tuple[str, float]]:
        """The other lanes of ``lane``'s edge that passenger cars may use (not a median),
        each with its ``abreast`` offset from the lanes' centre distance (their widths)."""
        if lane not in self._parallel:
            edge, index = lane.rsplit("_", 1)
            widths = [
                libsumo.lane.getWidth(f"{edge}_{i}")
                for i in range(libsumo.edge.getLaneNumber(edge))
            ]
            i = int(index)
            out = []
            for j, w in enumerate(widths):
                other = f"{edge}_{j}"
                if j == i or "passenger" in libsumo.lane.getDisallowed(other):
                    continue
                lo, hi = sorted((i, j))
                lateral = 0.5 * (widths[i] + w) + sum(widths[lo + 1 : hi])
                out.append((other, self.abreast(lateral)))
            self._parallel[lane] = out
        return self._parallel[lane]

    def _clear(self, lane: str, length: float) -> bool:
        v_in = libsumo.lane.getMaxSpeed(lane)
        for other, offset in ((lane, None), *self._parallel_lanes(lane)):
            for vid in libsumo.lane.getLastStepVehicleIDs(other):
                front = libsumo.vehicle.getLanePosition(vid)
                v = libsumo.vehicle.getSpeed(vid)
                brake = max(0.0, v_in**2 - v**2) / (2.0 * self.brake)
                if offset is None:  # same lane: its back against the new vehicle's front
                    have = front - libsumo.vehicle.getLength(vid) - length
                    need = self.gap + brake + MARGIN_M
                else:  # parallel lane: centre against centre, along the lanes
                    have = (front - 0.5 * libsumo.vehicle.getLength(vid)) - 0.5 * length
                    need = offset + brake + MARGIN_M
                if have < need:
                    return False
        return True

    @property
    def pending(self) -> list[Departure]:
        """Departures not added yet: the held ones, then those not due."""
        return self._due + self.order[self._next :]

    def release(self, t_next: float) -> list[str]:
        """Add the vehicles due by ``t_next`` whose entry is clear; returns their ids."""
        while self._next < len(self.order) and self.order[self._next].depart <= t_next + 1e-9:
            self._due.append(self.order[self._next])
            self._next += 1
        if not self._due:  # most steps: nothing due, no call into SUMO
            return []
        added, blocked = [], set()
        # an edge with a vehicle added but not yet in the network (this call, or SUMO's
        # own insertion still waiting) takes nobody else at its start: the lane's vehicle
        # list does not show that vehicle yet
        waiting = libsumo.simulation.getPendingVehicles()
        busy_edges = {self._released[v] for v in waiting if v in self._released}
        held = []
        for d in self._due:
            lane = self._entry(d)
            edge = lane.rsplit("_", 1)[0]
            length = float(d.attrs.get("length", 0.0)) or self._type_length(d)
            if lane in blocked or edge in busy_edges or not self._clear(lane, length):
                blocked.add(lane)
                self._waiting_since.setdefault(d.id, d.depart)
                held.append(d)
                continue
            a = d.attrs
            libsumo.vehicle.add(
                d.id,
                a["route"],
                typeID=a.get("type", "DEFAULT_VEHTYPE"),
                depart="now",
                departLane=a.get("departLane", "first"),
                departPos=a.get("departPos", "base"),
                departSpeed=a.get("departSpeed", "0"),
            )
            self._released[d.id] = edge
            busy_edges.add(edge)
            since = self._waiting_since.pop(d.id, None)
            if since is not None:
                self.held_s[d.id] = t_next - since
            added.append(d.id)
        self._due = held
        return added

    def _type_length(self, d: Departure) -> float:
        type_id = d.attrs.get("type", "DEFAULT_VEHTYPE")
        if type_id not in self._lengths:
            try:
                self._lengths[type_id] = float(libsumo.vehicletype.getLength(type_id))
            except libsumo.TraCIException:  # a distribution: its members are not known here
                self._lengths[type_id] = 5.0
        return self._lengths[type_id]
