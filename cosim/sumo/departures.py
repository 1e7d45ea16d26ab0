"""Departures held until their entry is safe for the automated stack (libsumo).

:class:`DepartureGuard` inserts the route file's vehicles itself, each once its entry
lane and the lanes beside it are clear (docs/cosim.md, "Departures").
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

import libsumo

from cosim.errors import ScenarioError
from cosim.safety.envelope import SafetyEnvelope

MARGIN_M = 1.0  # added to every required distance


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

    :meth:`from_envelope` takes the four from the scenario's safety envelope.
    """

    routes: Path
    out_dir: Path
    brake: float = 3.0
    gap: float = 2.5
    spacing: float = 5.5
    clearance: float = 0.5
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
        self._released: dict[str, tuple[str, ...]] = {}  # vehicle -> entry lanes, once added
        self._waiting_since: dict[str, float] = {}

    @classmethod
    def from_envelope(cls, routes: Path, out_dir: Path, envelope: SafetyEnvelope) -> DepartureGuard:
        """The guard of a scenario: brake, gap and spacing from its safety envelope."""
        return cls(
            routes,
            out_dir,
            brake=envelope.stop_decel,
            gap=envelope.standstill_gap,
            spacing=envelope.conflict_distance,
            clearance=envelope.lateral_clearance,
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

    def _clear(self, lane: str, length: float, width: float) -> bool:
        v_in = libsumo.lane.getMaxSpeed(lane)
        for other, lateral, offset in ((lane, 0.0, None), *self._parallel_lanes(lane)):
            for vid in libsumo.lane.getLastStepVehicleIDs(other):
                if offset is not None and lateral >= self.corridor(
                    width, libsumo.vehicle.getWidth(vid)
                ):
                    continue  # beside each other: the rule's lateral gap holds abreast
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
            if (
                blocked.intersection(lanes)
                or busy.intersection(reach)
                or not all(self._clear(lane, length, width) for lane in lanes)
            ):
                blocked.update(lanes)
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
            self._released[d.id] = tuple(lanes)
            busy.update(lanes)
            since = self._waiting_since.pop(d.id, None)
            if since is not None:
                self.held_s[d.id] = t_next - since
            added.append(d.id)
        self._due = held
        return added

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
