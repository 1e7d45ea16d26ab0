"""Zone membership: which automated vehicles the fleets control at this step.

:class:`ZoneLocator` places a vehicle on its junction movement (arc length ``s`` of
the reference point) and says whether it is inside the control zone: from
``radius`` before the junction entry to ``release_distance`` after its exit, and in
any case :data:`END_MARGIN_M` before the end of the movement's exit lane (SUMO then
drives the vehicle off the network: a vehicle placed by ``moveToXY`` would be pinned
at the lane end and never arrive).

:class:`ZoneMembership` decides, vehicle by vehicle in id order, the step's changes:

- a controlled vehicle out of the zone past the junction entry is *released* to SUMO;
- an automated vehicle that was never controlled *joins* inside the zone, with the
  fleet the roster assigns (:meth:`cosim.runtime.roster.FleetRoster.assign`);
- a controlled vehicle pending handover is *handed over* to another usable fleet or,
  with none left, *falls back* to SUMO's driver model;
- with regions (:func:`cosim.runtime.roster.region_partition`), a controlled vehicle
  whose movement's junction belongs to another usable fleet's region is *handed over*
  to that fleet (reason ``region <junction>``): a vehicle handed to the next junction's
  movement changes fleet in the same step when that junction is another region's.

Each decision counts in the load the next one sees. The result is a frozen
:class:`ZoneChanges`; the sim node applies it (bridge calls, record events).
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass
from typing import NamedTuple, Protocol

import numpy as np

from cosim.runtime.roster import FleetRoster
from planner import JunctionGeometry, Movement
from planner.errors import GeometryError

END_MARGIN_M = 15.0  # controlled vehicles are released this far before their exit lane ends
# a controlled vehicle is handed to the next junction's planner once its reference point is
# this far along the next movement's incoming lane: past the lane's start, where the path of
# the movement it leaves (its exit lane) and that of the next (its approach) are the same line
HANDOVER_S_M = 5.0


class MovementFinder(Protocol):
    """What the zone needs of the junction (:class:`planner.JunctionGeometry`)."""

    def movement_for(self, lane_id: str, next_edges: Iterable[str] = ()) -> Movement | None: ...


class District:
    """Several controlled junctions as one :class:`MovementFinder`.

    A lane is the incoming or internal lane of at most one junction (the one at its end),
    so a movement id (``"<incoming lane>><outgoing lane>"``) names its junction and
    ``movement_for`` asks only the junction the lane leads into.

    Parameters
    ----------
    geometries : sequence of planner.JunctionGeometry
        The controlled junctions, in the scenario's order.
    """

    def __init__(self, geometries: Sequence[JunctionGeometry]) -> None:
        self.geometries = tuple(geometries)
        self.ids = tuple(g.junction_id for g in self.geometries)
        self._junction: dict[str, str] = {}
        self._movements: dict[str, Movement] = {}
        self._by_lane: dict[str, JunctionGeometry] = {}
        for g in self.geometries:
            for m in g.movements:
                self._junction[m.id] = g.junction_id
                self._movements[m.id] = m
                for lane in m.lanes[:-1]:
                    self._by_lane[lane.id] = g

    def movement_for(self, lane_id: str, next_edges: Iterable[str] = ()) -> Movement | None:
        """The movement of the junction ``lane_id`` leads into (or crosses), towards the route."""
        geometry = self._by_lane.get(lane_id)
        return None if geometry is None else geometry.movement_for(lane_id, next_edges)

    def junction_of(self, movement_id: str) -> str:
        """The junction of a movement of the district."""
        return self._junction[movement_id]

    def movement(self, movement_id: str) -> Movement:
        """A movement of the district by id."""
        return self._movements[movement_id]


Polyline = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]


def polyline_segments(movement: Movement) -> Polyline:
    """What :func:`project_arc_length` needs of ``movement``'s polyline: the segments'
    starts, vectors, lengths, squared lengths (floored) and start arc lengths."""
    return shape_segments(movement.polyline())


def shape_segments(poly: np.ndarray) -> Polyline:
    """:func:`polyline_segments` of any polyline ``poly`` (n, 2) [m] (a lane's shape)."""
    seg = np.diff(poly, axis=0)
    seg_len = np.hypot(seg[:, 0], seg[:, 1])
    starts = np.concatenate(([0.0], np.cumsum(seg_len)))
    return poly[:-1], seg, seg_len, np.maximum(seg_len**2, 1e-12), starts


def project_arc_length(
    movement: Movement, xy: np.ndarray, segments: Polyline | None = None
) -> float:
    """Raw arc length [m] of the point of ``movement``'s polyline nearest ``xy`` [m]
    (``segments``: its :func:`polyline_segments`, when the caller keeps them)."""
    return project_on(segments or polyline_segments(movement), xy)


def project_on(segments: Polyline, xy: np.ndarray) -> float:
    """Arc length [m] of the point nearest ``xy`` [m] of the polyline of ``segments``
    (:func:`shape_segments`)."""
    base, seg, seg_len, seg_sq, starts = segments
    rel = xy - base
    u = np.clip(np.einsum("ij,ij->i", rel, seg) / seg_sq, 0, 1)
    d = np.hypot(*(base + u[:, None] * seg - xy).T)
    i = int(np.argmin(d))
    return float(starts[i] + u[i] * seg_len[i])


class ZoneLocator:
    """Where a vehicle is on its movement, and whether that is inside the control zone.

    Parameters
    ----------
    geometry : MovementFinder
        The junction (:class:`planner.JunctionGeometry`).
    radius : float
        Zone start before the junction entry, measured at the front bumper [m].
    release_distance : float
        Zone end after the junction exit, at the reference point [m].
    front_offset : float
        Reference point to front bumper [m] (``planner.reference_to_front``).
    """

    def __init__(
        self, geometry: MovementFinder, radius: float, release_distance: float, front_offset: float
    ) -> None:
        self.geometry = geometry
        self.radius = radius
        self.release_distance = release_distance
        self.front_offset = front_offset
        self._segments: dict[str, Polyline] = {}  # movement id -> its polyline's segments
        # (movement id, lane) -> (lane offset, geometric length, SUMO length) of that lane
        # on the movement, None off it: :meth:`planner.Movement.arc_length`'s terms, looked
        # up once (the sim asks for every vehicle at every step)
        self._lane_terms: dict[tuple[str, str], tuple[float, float, float] | None] = {}
        self._bounds: dict[str, tuple[float, float]] = {}  # movement id -> zone's s bounds

    def movement(
        self, route: Sequence[str], lane: str, known: Movement | None, fixed: bool
    ) -> Movement | None:
        """The vehicle's movement: ``known`` when ``fixed`` (controlled), else the one of
        ``lane`` and the route ahead, or ``known`` when none is found there."""
        if known is not None and fixed:
            return known
        edge = lane.rsplit("_", 1)[0]
        ahead = route[route.index(edge) + 1 :] if edge in route else route
        found = self.geometry.movement_for(lane, ahead)
        return found if found is not None else known

    def arc_length(
        self, movement: Movement, lane: str, lane_pos: float, xy: np.ndarray, row: int = -1
    ) -> float:
        """Arc length [m] of the reference point; the projection of ``xy`` (the centre
        [m]) when SUMO's lane (front bumper at ``lane_pos`` [m]) is off the path. With
        ``row`` >= 0, ``xy`` is (M, >= 2) rows of centres first and the centre is its row
        ``row`` (taken only when the projection needs it)."""
        key = (movement.id, lane)
        try:
            terms = self._lane_terms[key]
        except KeyError:
            terms = self._lane_terms[key] = _lane_terms(movement, lane)
        if terms is not None and math.isfinite(lane_pos):
            offset, geometric, length = terms
            # Movement.arc_length's expression, in its order (the same bits)
            return float(offset + lane_pos * geometric / length) - self.front_offset
        try:
            return movement.arc_length(lane, lane_pos) - self.front_offset
        except GeometryError:
            segments = self._segments.get(movement.id)
            if segments is None:
                segments = self._segments[movement.id] = polyline_segments(movement)
            return project_arc_length(movement, xy[row, :2] if row >= 0 else xy, segments)

    def next_movement(self, route: Sequence[str], lane: str, known: Movement) -> Movement | None:
        """The next junction's movement of a vehicle on ``known`` that is past ``known``'s
        junction (on its exit lane or beyond), or None (still before or inside its junction,
        or no controlled junction at the end of the lane)."""
        if any(x.id == lane for x in known.lanes[:-1]):
            return None
        edge = lane.rsplit("_", 1)[0]
        ahead = route[route.index(edge) + 1 :] if edge in route else route
        found = self.geometry.movement_for(lane, ahead)
        return found if found is not None and found.id != known.id else None

    def contains(self, movement: Movement, s: float) -> bool:
        """Whether arc length ``s`` [m] of the reference point is inside the zone."""
        bounds = self._bounds.get(movement.id)
        if bounds is None:
            release = min(
                movement.junction_exit + self.release_distance,
                movement.length - self.front_offset - END_MARGIN_M,
            )
            bounds = self._bounds[movement.id] = (movement.junction_entry - self.radius, release)
        s_front = s + self.front_offset
        return (s_front >= bounds[0]) and s <= bounds[1]


def _lane_terms(movement: Movement, lane: str) -> tuple[float, float, float] | None:
    """``lane``'s offset on ``movement`` and its geometric and SUMO lengths [m], None when
    the movement does not take that lane."""
    for index, x in enumerate(movement.lanes):
        if x.id == lane:
            return movement.offsets[index], x.geometric_length, x.length
    return None


class ZoneVehicle(NamedTuple):
    """One vehicle of the step as the membership rule sees it (flags before the step's
    changes; ``s`` [m] is NaN without a movement). A named tuple: the sim makes one per
    vehicle and step (a quarter of a frozen dataclass's construction time)."""

    id: str
    automated: bool
    controlled: bool
    released: bool
    fleet: str
    movement: Movement | None
    s: float
    in_zone: bool


@dataclass(frozen=True)
class Join:
    """``id`` on ``movement`` is controlled from this step by ``fleet``."""

    id: str
    movement: str
    fleet: str


@dataclass(frozen=True)
class Release:
    """``id`` left the zone at arc length ``s`` [m]; SUMO drives it from here."""

    id: str
    s: float


@dataclass(frozen=True)
class Handover:
    """``id`` on ``movement`` moves from fleet ``old`` to fleet ``new`` (``reason``)."""

    id: str
    movement: str
    old: str
    new: str
    reason: str


@dataclass(frozen=True)
class Fallback:
    """``id`` had to leave its fleet (``reason``) and no usable fleet is left: SUMO drives it."""

    id: str
    reason: str


Change = Join | Release | Handover | Fallback


@dataclass(frozen=True)
class ZoneChanges:
    """The membership decisions of one step.

    ``changes`` are in vehicle order, the order they are applied and recorded. The
    per-vehicle tuples are aligned with the vehicles given to
    :meth:`ZoneMembership.decide` and hold their state after the changes:
    ``controlled``, and ``movement`` / ``s`` [m] of the vehicles in the planner's scope
    (in the zone and controlled or SUMO-driven; ``""`` / NaN for the others).
    """

    changes: tuple[Change, ...]
    controlled: tuple[bool, ...]
    movement: tuple[str, ...]
    s: tuple[float, ...]

    @property
    def joins(self) -> tuple[Join, ...]:
        return tuple(c for c in self.changes if isinstance(c, Join))

    @property
    def releases(self) -> tuple[Release, ...]:
        return tuple(c for c in self.changes if isinstance(c, Release))

    @property
    def handovers(self) -> tuple[Handover, ...]:
        return tuple(c for c in self.changes if isinstance(c, Handover))

    @property
    def fallbacks(self) -> tuple[Fallback, ...]:
        return tuple(c for c in self.changes if isinstance(c, Fallback))


class ZoneMembership:
    """The join / release / handover rule (module docstring).

    Parameters
    ----------
    roster : FleetRoster
        Assigns fleets to joining and handed-over vehicles (its regions too).
    junction_of : callable, optional
        Movement id -> its junction (:meth:`District.junction_of`), for the regions;
        needed only when the roster has regions.
    """

    def __init__(
        self, roster: FleetRoster, junction_of: Callable[[str], str] | None = None
    ) -> None:
        self.roster = roster
        self.junction_of = junction_of

    def _junction(self, m: Movement | None) -> str | None:
        if m is None or self.junction_of is None or not self.roster.regions:
            return None
        return self.junction_of(m.id)

    def decide(
        self,
        vehicles: Sequence[ZoneVehicle],
        load: Mapping[str, int],
        pending: Mapping[str, str],
    ) -> ZoneChanges:
        """The changes of one step.

        Parameters
        ----------
        vehicles : sequence of ZoneVehicle
            The step's vehicles, in the order the decisions are taken (by id).
        load : mapping of str to int
            Controlled vehicles per fleet before the step's changes.
        pending : mapping of str to str
            Vehicles pending handover -> reason (:attr:`FleetRoster.pending`); not
            modified: the caller drops the handed-over and fallen-back ones.
        """
        load = Counter(load)
        changes: list[Change] = []
        controlled: list[bool] = []
        movement_ids: list[str] = []
        s_list: list[float] = []
        for v in vehicles:
            now_controlled = v.controlled
            m = v.movement
            if v.controlled and not v.in_zone and m is not None and v.s > m.junction_entry:
                now_controlled = False
                load[v.fleet] -= 1
                changes.append(Release(v.id, v.s))
            elif v.automated and not v.controlled and not v.released and v.in_zone:
                fleet = self.roster.assign(load, junction=self._junction(m))
                if fleet is not None and m is not None:
                    now_controlled = True
                    load[fleet] += 1
                    changes.append(Join(v.id, m.id, fleet))
            elif v.controlled and v.id in pending and m is not None:
                fleet = self.roster.assign(load, exclude=v.fleet, junction=self._junction(m))
                load[v.fleet] -= 1
                if fleet is None:
                    now_controlled = False
                    changes.append(Fallback(v.id, pending[v.id]))
                else:
                    load[fleet] += 1
                    changes.append(Handover(v.id, m.id, v.fleet, fleet, pending[v.id]))
            elif v.controlled and m is not None and self._junction(m) is not None:
                junction = self._junction(m)
                fleet = self.roster.region_fleet(junction)
                if fleet is not None and fleet != v.fleet:
                    load[v.fleet] -= 1
                    load[fleet] += 1
                    changes.append(Handover(v.id, m.id, v.fleet, fleet, f"region {junction}"))
            controlled.append(now_controlled)
            in_scope = v.in_zone and (now_controlled or not v.automated)
            movement_ids.append(m.id if (m is not None and in_scope) else "")
            s_list.append(v.s if in_scope else math.nan)
        return ZoneChanges(tuple(changes), tuple(controlled), tuple(movement_ids), tuple(s_list))
