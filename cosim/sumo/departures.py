"""Departures held until their entry is safe for the automated stack (libsumo).

:class:`DepartureGuard` inserts the route file's vehicles itself, each once its entry
lane and the lanes beside it are clear (docs/cosim.md, "Departures").
"""

from __future__ import annotations

import contextlib
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import libsumo

from cosim.errors import ScenarioError
from cosim.safety.envelope import SafetyEnvelope

MARGIN_M = 1.0  # added to every required distance
INSERTION_SPEEDS = ("lane", "safe")  # DepartureGuard.insertion_speed


@dataclass
class Departure:
    id: str
    depart: float
    attrs: dict[str, str]
    lane: str = ""  # lane id(s) of the entry (first edge + departLane), space-separated


@dataclass
class DepartureGuard:
    """Holds and releases the vehicles of ``routes``.
    Departures held until their entry is safe for the automated stack.

    SUMO inserts a vehicle when its own car-following model says the lane ahead is free
    (with the vType's ``decel``, against the leader on the same lane only). At a network
    boundary with a queue that has grown back to it, that puts vehicles 3.2 m beside a
    stopped vehicle on the parallel lane, or at 13.89 m/s right behind a queue the
    planner (which brakes at ``planner.a_min``) cannot stop for, a violation no
    controller can undo (the run is in ``tests/cosim/test_dense.py``).

    So the sim inserts the scenario's vehicles itself: SUMO is started with the route
    file's vTypes and routes but without its ``<vehicle>`` elements (a copy in the run
    folder), and :meth:`DepartureGuard.release`, called before every SUMO step, adds each
    vehicle that is due (``libsumo.vehicle.add`` with its own type, route, lane, position
    and speed) once its entry is clear:

    * on its lane, the nearest vehicle ahead is far enough for a vehicle inserted at the
      lane's speed limit to stop behind it braking at ``brake`` [m/s^2] with ``gap`` [m]
      left (its own speed counted);
    * on a parallel lane (same edge, same direction, passenger traffic allowed) closer than
      the relation rule's corridor (half the two widths plus ``clearance``: the two would
      follow each other, not run beside), the same with the longitudinal offset
      ``abreast`` [m] in place of the gap: the offset below which two vehicles side by
      side are closer than ``spacing`` (the planner's rule for such lanes,
      docs/planner.md). A lane farther apart is beside: a vehicle there does not hold the
      departure (SUMO inserts side by side on an ordinary road, footprints 1.4 m apart on
      3.2 m lanes).

    With ``insertion_speed = "safe"`` the speed a vehicle is added at is not the lane's
    limit but the highest speed up to it from which it can stop behind every vehicle the
    checks above look at, after its vType's reaction time ``tau`` and braking at ``brake``,
    with the same gap, offset and margin (what SUMO's own ``departSpeed="max"`` does with
    its drivers' deceleration): a vehicle is held only while not even a standing start
    leaves the gap. A queue that reaches back to the
    lane's start then takes the next vehicle at a crawl, as SUMO inserts into a signal's
    queue, instead of holding it outside until the last vehicle in has driven about 40 m
    on (docs/efficiency.md, "The departure guard paces the left-turn lanes").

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
    spacing : float
        Centre distance [m] two vehicles abreast on lanes inside the corridor must keep:
        the planner's conflict-area width ``planner.vehicle_width +
        planner.lateral_margin``, the one its parallel-lane offsets use.
    clearance : float
        The relation rule's footprint gap beside (``[safety].lateral_clearance``).
    insertion_speed : str
        ``"lane"``: added at the route file's ``departSpeed`` once a vehicle at the lane's
        limit could stop behind (the default); ``"safe"``: added at the highest speed up
        to the lane's limit (and the file's speed, if a number) that can stop behind
        (``run.insertion_speed``).

    :meth:`from_envelope` takes the first four from the scenario's safety envelope.
    """

    routes: Path
    out_dir: Path
    brake: float = 3.0
    gap: float = 2.5
    spacing: float = 5.5
    clearance: float = 0.5
    insertion_speed: str = "lane"
    order: list[Departure] = field(default_factory=list)  # every departure, by depart time
    held_s: dict[str, float] = field(default_factory=dict)  # vehicle -> seconds held

    def __post_init__(self) -> None:
        if self.insertion_speed not in INSERTION_SPEEDS:
            raise ScenarioError(
                f"run.insertion_speed = {self.insertion_speed!r}: expected one of "
                f"{', '.join(map(repr, INSERTION_SPEEDS))}"
            )
        tree = ET.parse(self.routes)
        root = tree.getroot()
        self._route_edges = {
            r.get("id"): r.get("edges", "").split() for r in root.iter("route") if r.get("id")
        }
        for el in [e for e in root if e.tag in ("vehicle", "trip", "flow")]:
            if el.tag != "vehicle" or el.get("route") not in self._route_edges:
                raise ScenarioError(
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
        self._parallel: dict[str, list[tuple[str, float, float]]] = {}
        self._lengths: dict[str, float] = {}  # vType id -> length
        self._widths: dict[str, float] = {}  # vType id -> width
        self._taus: dict[str, float] = {}  # vType id -> tau (reaction time)
        self._released: dict[str, tuple[str, ...]] = {}  # vehicle -> entry lanes, once added
        self._waiting_since: dict[str, float] = {}

    @classmethod
    def from_envelope(
        cls, routes: Path, out_dir: Path, envelope: SafetyEnvelope, insertion_speed: str = "lane"
    ) -> DepartureGuard:
        """The guard of a scenario: brake, gap and spacing from its safety envelope."""
        return cls(
            routes,
            out_dir,
            brake=envelope.stop_decel,
            gap=envelope.standstill_gap,
            spacing=envelope.conflict_distance,
            clearance=envelope.lateral_clearance,
            insertion_speed=insertion_speed,
        )

    def corridor(self, width_a: float, width_b: float) -> float:
        """Centre distance [m] across the lanes below which two vehicles of these widths
        follow each other under the relation rule (``w_a/2 + w_b/2 + clearance``)."""
        return 0.5 * (width_a + width_b) + self.clearance

    def abreast(self, lateral: float) -> float:
        """Longitudinal offset [m] below which two vehicles ``lateral`` metres apart across
        the lanes are closer than ``spacing`` (4.47 m for the scenarios' 3.2 m)."""
        return math.sqrt(max(self.spacing**2 - lateral**2, 0.0))

    def _entry(self, d: Departure) -> list[str]:
        """The lanes to check before adding ``d``: its ``departLane`` on the route's first
        edge; for a lane SUMO chooses at insertion (``best``, ``free``, ``random``,
        ``first``, ``allowed``, ...) every lane of that edge open to passenger cars, since
        SUMO may put it on any of them."""
        if not d.lane:
            first = self._route_edges[d.attrs["route"]][0]
            depart_lane = d.attrs.get("departLane", "0").strip()
            if depart_lane.isdigit():
                d.lane = f"{first}_{int(depart_lane)}"
            else:
                lanes = [
                    f"{first}_{i}"
                    for i in range(libsumo.edge.getLaneNumber(first))
                    if "passenger" not in libsumo.lane.getDisallowed(f"{first}_{i}")
                ]
                d.lane = " ".join(lanes) or f"{first}_0"
        return d.lane.split()

    def _parallel_lanes(self, lane: str) -> list[tuple[str, float, float]]:
        """The other lanes of ``lane``'s edge that passenger cars may use (not a median),
        each with its centre distance from ``lane`` (from the lane widths) and its
        ``abreast`` offset."""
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
                out.append((other, lateral, self.abreast(lateral)))
            self._parallel[lane] = out
        return self._parallel[lane]

    def _clear(self, lane: str, length: float, width: float, tau: float = 1.0) -> float | None:
        """The highest speed [m/s] a vehicle may be added at on ``lane`` (``"lane"``: the
        lane's limit or nothing), None when the entry is not clear; ``tau``: the
        vehicle's reaction time [s] (its vType's), counted by ``"safe"``."""
        v_max = libsumo.lane.getMaxSpeed(lane)
        v_in = v_max
        for other, lateral, offset in ((lane, 0.0, None), *self._parallel_lanes(lane)):
            for vid in libsumo.lane.getLastStepVehicleIDs(other):
                if offset is not None and lateral >= self.corridor(
                    width, libsumo.vehicle.getWidth(vid)
                ):
                    continue  # beside each other: the rule's lateral gap holds abreast
                front = libsumo.vehicle.getLanePosition(vid)
                v = libsumo.vehicle.getSpeed(vid)
                # stopping from v_in behind a leader braking from v at the same rate
                # takes (v_in^2 - v^2) / (2 brake) more than the leader's own stop
                brake = max(0.0, v_max**2 - v**2) / (2.0 * self.brake)
                if offset is None:  # same lane: its back against the new vehicle's front
                    have = front - libsumo.vehicle.getLength(vid) - length
                    base = self.gap
                else:  # parallel lane: centre against centre, along the lanes
                    have = (front - 0.5 * libsumo.vehicle.getLength(vid)) - 0.5 * length
                    base = offset
                if self.insertion_speed == "lane":
                    if have < base + brake + MARGIN_M:
                        return None
                    continue
                room = have - base - MARGIN_M
                if room < 0.0:
                    return None
                # the largest v_in with v_in tau + v_in^2 / (2 b) <= room + v^2 / (2 b):
                # stopping behind after a reaction time tau, which also passes SUMO's
                # own insertion check (Krauss: the same with tau, its decel >= b and its
                # gap >= room), so SUMO inserts it at once instead of leaving it pending
                b_tau = self.brake * tau
                v_in = min(v_in, -b_tau + math.sqrt(b_tau**2 + v * v + 2.0 * self.brake * room))
        return v_in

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
        added: list[str] = []
        blocked: set[str] = set()
        # a lane with a vehicle added but not yet in the network (this call, or SUMO's
        # own insertion still waiting) takes nobody else at its start, nor do the lanes
        # inside its corridor: the lane's vehicle list does not show that vehicle yet.
        # A lane beside it does (two insertions side by side, as SUMO makes them)
        waiting = libsumo.simulation.getPendingVehicles()
        busy = {lane for v in waiting if v in self._released for lane in self._released[v]}
        held = []
        for d in self._due:
            lanes = self._entry(d)
            length = float(d.attrs.get("length", 0.0)) or self._type_length(d)
            width = self._type_width(d)
            reach = set(lanes) | {
                other
                for lane in lanes
                for other, lateral, _ in self._parallel_lanes(lane)
                if lateral < self.corridor(width, width)
            }
            speeds = (
                []
                if blocked.intersection(lanes) or busy.intersection(reach)
                else [self._clear(lane, length, width, self._type_tau(d)) for lane in lanes]
            )
            if not speeds or any(v is None for v in speeds):
                blocked.update(lanes)
                self._waiting_since.setdefault(d.id, d.depart)
                held.append(d)
                continue
            a = d.attrs
            depart_speed = a.get("departSpeed", "0")
            if self.insertion_speed == "safe":
                v_in = min(v for v in speeds if v is not None)
                with contextlib.suppress(ValueError):  # "max", "desired", ...: v_in
                    v_in = min(v_in, float(depart_speed))
                depart_speed = f"{math.floor(v_in * 1000.0) / 1000.0:.3f}"
            libsumo.vehicle.add(
                d.id,
                a["route"],
                typeID=a.get("type", "DEFAULT_VEHTYPE"),
                depart="now",
                departLane=a.get("departLane", "first"),
                departPos=a.get("departPos", "base"),
                departSpeed=depart_speed,
            )
            self._released[d.id] = tuple(lanes)
            busy.update(lanes)
            since = self._waiting_since.pop(d.id, None)
            if since is not None:
                self.held_s[d.id] = t_next - since
            added.append(d.id)
        self._due = held
        return added

    def _type_tau(self, d: Departure) -> float:
        type_id = d.attrs.get("type", "DEFAULT_VEHTYPE")
        if type_id not in self._taus:
            try:
                self._taus[type_id] = float(libsumo.vehicletype.getTau(type_id))
            except libsumo.TraCIException:  # a distribution: SUMO's default
                self._taus[type_id] = 1.0
        return self._taus[type_id]

    def _type_width(self, d: Departure) -> float:
        type_id = d.attrs.get("type", "DEFAULT_VEHTYPE")
        if type_id not in self._widths:
            try:
                self._widths[type_id] = float(libsumo.vehicletype.getWidth(type_id))
            except libsumo.TraCIException:  # a distribution: its members are not known here
                self._widths[type_id] = 1.8
        return self._widths[type_id]

    def _type_length(self, d: Departure) -> float:
        type_id = d.attrs.get("type", "DEFAULT_VEHTYPE")
        if type_id not in self._lengths:
            try:
                self._lengths[type_id] = float(libsumo.vehicletype.getLength(type_id))
            except libsumo.TraCIException:  # a distribution: its members are not known here
                self._lengths[type_id] = 5.0
        return self._lengths[type_id]
