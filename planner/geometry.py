"""Lane geometry and conflict structure of one junction, as plain data.

The caller (``sumo_scenarios.network``, which may use sumolib) reads a ``.net.xml``
and builds these objects; the planner itself never reads SUMO files.

Coordinates are SUMO's network coordinates in metres (x east, y north). A
*movement* is the lane path of one junction crossing: the incoming lane, the
internal junction lane(s), the outgoing lane. Arc length ``s`` [m] along a
movement starts at 0 at the beginning of the incoming lane's shape and is
measured along the concatenated lane shapes (geometric length, not SUMO's
``length`` attribute, which may differ slightly; :meth:`Movement.arc_length`
converts a SUMO lane position).
"""

from __future__ import annotations

import itertools
import logging
from collections.abc import Iterable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from planner.errors import GeometryError
from planner.validation import (
    require_finite,
    require_non_negative,
    require_points,
    require_positive,
    require_text,
)

logger = logging.getLogger(__name__)


def polyline_lengths(points: np.ndarray) -> np.ndarray:
    """Cumulative arc length [m] at each vertex of an (n, 2) polyline (first entry 0)."""
    steps = np.hypot(*np.diff(points, axis=0).T)
    return np.concatenate(([0.0], np.cumsum(steps)))


def point_segment_distances(points: np.ndarray, polyline: np.ndarray) -> np.ndarray:
    """Distance [m] from each of ``points`` (k, 2) to the polyline (n, 2); shape (k,)."""
    start = polyline[:-1]
    direction = np.diff(polyline, axis=0)
    squared = np.einsum("ij,ij->i", direction, direction)
    squared = np.where(squared > 0.0, squared, 1.0)
    relative = points[:, None, :] - start[None, :, :]
    fraction = np.clip(np.einsum("kij,ij->ki", relative, direction) / squared, 0.0, 1.0)
    nearest = start[None, :, :] + fraction[..., None] * direction[None, :, :]
    return np.min(np.hypot(*(points[:, None, :] - nearest).transpose(2, 0, 1)), axis=1)


@dataclass(frozen=True)
class Lane:
    """One SUMO lane.

    Parameters
    ----------
    id : str
        SUMO lane id (``"S2C_1"``, internal lanes start with ``":"``).
    shape : array_like, shape (n, 2)
        Centreline polyline [m], n >= 2.
    length : float
        SUMO's ``length`` attribute [m] (lane positions are measured in it).
    speed : float
        Speed limit [m/s].
    edge_id : str
        Id of the edge the lane belongs to.
    internal : bool
        True for a junction-internal lane.
    """

    id: str
    shape: np.ndarray
    length: float
    speed: float
    edge_id: str
    internal: bool = False

    def __post_init__(self) -> None:
        require_text(self, "id", self.id, GeometryError)
        require_text(self, "edge_id", self.edge_id, GeometryError)
        object.__setattr__(self, "shape", require_points(self, "shape", self.shape, GeometryError))
        object.__setattr__(
            self, "length", require_positive(self, "length", self.length, GeometryError)
        )
        object.__setattr__(
            self, "speed", require_positive(self, "speed", self.speed, GeometryError)
        )
        if self.geometric_length <= 0.0:
            raise GeometryError(
                f"Lane.shape of {self.id!r}: expected a polyline of positive length"
            )

    @cached_property
    def geometric_length(self) -> float:
        """Length of :attr:`shape` [m] (computed once: the sim asks every step)."""
        return float(polyline_lengths(self.shape)[-1])


@dataclass(frozen=True)
class Movement:
    """Lane path of one crossing: incoming lane, internal lane(s), outgoing lane.

    Parameters
    ----------
    id : str
        Movement id, by convention ``"<incoming lane>><outgoing lane>"``.
    lanes : tuple of Lane
        In driving order; the first and last are normal lanes, the others internal.
    """

    id: str
    lanes: tuple[Lane, ...]
    offsets: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        require_text(self, "id", self.id, GeometryError)
        lanes = tuple(self.lanes)
        if len(lanes) < 3 or not all(isinstance(lane, Lane) for lane in lanes):
            raise GeometryError(
                f"Movement.lanes of {self.id!r}: expected >= 3 Lane objects "
                "(incoming, internal..., outgoing)"
            )
        if lanes[0].internal or lanes[-1].internal or not all(x.internal for x in lanes[1:-1]):
            raise GeometryError(
                f"Movement.lanes of {self.id!r} = {[x.id for x in lanes]}: expected a normal "
                "incoming lane, internal lanes, and a normal outgoing lane"
            )
        for before, after in itertools.pairwise(lanes):
            gap = float(np.hypot(*(after.shape[0] - before.shape[-1])))
            if gap > 0.5:
                raise GeometryError(
                    f"Movement.lanes of {self.id!r}: {before.id!r} ends {gap:.2f} m from the "
                    f"start of {after.id!r}: expected connected lanes (gap <= 0.5 m)"
                )
        object.__setattr__(self, "lanes", lanes)
        lengths = np.array([lane.geometric_length for lane in lanes])
        offsets = np.concatenate(([0.0], np.cumsum(lengths)))
        offsets.setflags(write=False)
        object.__setattr__(self, "offsets", offsets)

    @property
    def incoming(self) -> Lane:
        """The incoming (approach) lane."""
        return self.lanes[0]

    @property
    def outgoing(self) -> Lane:
        """The outgoing (exit) lane."""
        return self.lanes[-1]

    @property
    def length(self) -> float:
        """Total geometric length [m]."""
        return float(self.offsets[-1])

    @property
    def junction_entry(self) -> float:
        """Arc length [m] where the first internal lane starts (the stop line)."""
        return float(self.offsets[1])

    @property
    def junction_exit(self) -> float:
        """Arc length [m] where the last internal lane ends."""
        return float(self.offsets[-2])

    @property
    def junction_speed(self) -> float:
        """Lowest speed limit of the internal lanes [m/s]."""
        return min(lane.speed for lane in self.lanes[1:-1])

    def polyline(self) -> np.ndarray:
        """Concatenated centreline (n, 2) [m] with duplicate joint vertices removed."""
        parts = [self.lanes[0].shape] + [lane.shape[1:] for lane in self.lanes[1:]]
        points = np.concatenate(parts)
        keep = np.concatenate(([True], np.hypot(*np.diff(points, axis=0).T) > 1e-6))
        return points[keep]

    def lane_index(self, lane_id: str) -> int:
        """Index of ``lane_id`` in :attr:`lanes`; :class:`GeometryError` if absent."""
        for index, lane in enumerate(self.lanes):
            if lane.id == lane_id:
                return index
        raise GeometryError(f"Movement {self.id!r}: lane {lane_id!r} is not on this path")

    def arc_length(self, lane_id: str, lane_position: float) -> float:
        """Arc length [m] on this path of SUMO lane position ``lane_position`` [m] on ``lane_id``.

        SUMO lane positions are scaled from the lane's ``length`` to its geometric length.
        """
        index = self.lane_index(lane_id)
        lane = self.lanes[index]
        position = require_finite(self, "lane_position", lane_position, GeometryError)
        return float(self.offsets[index] + position * lane.geometric_length / lane.length)


@dataclass(frozen=True)
class ConflictArea:
    """Region where two movements' swept corridors overlap.

    Parameters
    ----------
    id : str
        Conflict id, by convention ``"<movement a>|<movement b>"``.
    movement_a, movement_b : str
        Movement ids (a != b).
    interval_a, interval_b : tuple of float
        ``(s_in, s_out)`` [m]: arc-length interval on each movement's path whose
        centreline points lie within the corridor distance of the other path.
    kind : str
        ``"crossing"``, ``"merging"`` (same outgoing lane) or ``"diverging"``
        (same incoming lane).
    """

    id: str
    movement_a: str
    movement_b: str
    interval_a: tuple[float, float]
    interval_b: tuple[float, float]
    kind: str = "crossing"

    def __post_init__(self) -> None:
        require_text(self, "id", self.id, GeometryError)
        require_text(self, "movement_a", self.movement_a, GeometryError)
        require_text(self, "movement_b", self.movement_b, GeometryError)
        if self.movement_a == self.movement_b:
            raise GeometryError(
                f"ConflictArea {self.id!r}: movement_a == movement_b = {self.movement_a!r}: "
                "expected two different movements"
            )
        for name in ("interval_a", "interval_b"):
            interval = tuple(getattr(self, name))
            if len(interval) != 2:
                raise GeometryError(f"ConflictArea.{name} = {interval!r}: expected (s_in, s_out)")
            start = require_non_negative(self, name, interval[0], GeometryError)
            end = require_finite(self, name, interval[1], GeometryError)
            if end < start:
                raise GeometryError(f"ConflictArea.{name} = {interval!r}: expected s_in <= s_out")
            object.__setattr__(self, name, (start, end))
        if self.kind not in ("crossing", "merging", "diverging"):
            raise GeometryError(
                f"ConflictArea.kind = {self.kind!r}: expected crossing, merging or diverging"
            )

    def interval_on(self, movement_id: str) -> tuple[float, float]:
        """The ``(s_in, s_out)`` interval [m] on ``movement_id``'s path."""
        if movement_id == self.movement_a:
            return self.interval_a
        if movement_id == self.movement_b:
            return self.interval_b
        raise GeometryError(f"ConflictArea {self.id!r}: movement {movement_id!r} is not part of it")

    def other(self, movement_id: str) -> str:
        """The other movement of the pair."""
        return self.movement_b if movement_id == self.movement_a else self.movement_a


@dataclass(frozen=True)
class JunctionGeometry:
    """Movements and conflict areas of one junction.

    Parameters
    ----------
    junction_id : str
        SUMO junction id.
    movements : tuple of Movement
        Every movement through the junction (unique ids).
    conflicts : tuple of ConflictArea
        Conflict areas between pairs of movements (see :mod:`planner.conflicts`).
    center : tuple of float
        Junction position (x, y) [m].
    yields : frozenset of (str, str)
        Right of way of the network: ``(a, b)`` when movement ``a`` must yield to movement
        ``b`` (SUMO's junction ``request`` responses). SUMO-driven vehicles follow it; the
        planner uses it to know which of them wait for an automated vehicle.
    """

    junction_id: str
    movements: tuple[Movement, ...]
    conflicts: tuple[ConflictArea, ...]
    center: tuple[float, float] = (0.0, 0.0)
    yields: frozenset[tuple[str, str]] = frozenset()
    _by_id: dict[str, Movement] = field(init=False, repr=False, compare=False)
    _by_movement: dict[str, tuple[ConflictArea, ...]] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        require_text(self, "junction_id", self.junction_id, GeometryError)
        movements = tuple(self.movements)
        conflicts = tuple(self.conflicts)
        by_id: dict[str, Movement] = {}
        for movement in movements:
            if movement.id in by_id:
                raise GeometryError(
                    f"JunctionGeometry.movements: duplicate movement id {movement.id!r}"
                )
            by_id[movement.id] = movement
        grouped: dict[str, list[ConflictArea]] = {key: [] for key in by_id}
        for conflict in conflicts:
            for key in (conflict.movement_a, conflict.movement_b):
                if key not in by_id:
                    raise GeometryError(
                        f"JunctionGeometry.conflicts: {conflict.id!r} names unknown movement "
                        f"{key!r}"
                    )
                grouped[key].append(conflict)
        yields = frozenset((str(a), str(b)) for a, b in self.yields)
        for pair in sorted(yields):
            unknown = [key for key in pair if key not in by_id]
            if unknown:
                raise GeometryError(
                    f"JunctionGeometry.yields: {pair!r} names unknown movement {unknown[0]!r}"
                )
        object.__setattr__(self, "yields", yields)
        object.__setattr__(self, "movements", movements)
        object.__setattr__(self, "conflicts", conflicts)
        object.__setattr__(self, "center", (float(self.center[0]), float(self.center[1])))
        object.__setattr__(self, "_by_id", by_id)
        object.__setattr__(
            self, "_by_movement", {key: tuple(value) for key, value in grouped.items()}
        )

    def movement(self, movement_id: str) -> Movement:
        """The movement with id ``movement_id``; :class:`GeometryError` if unknown."""
        try:
            return self._by_id[movement_id]
        except KeyError:
            raise GeometryError(
                f"junction {self.junction_id!r}: unknown movement {movement_id!r}"
            ) from None

    def conflicts_of(self, movement_id: str) -> tuple[ConflictArea, ...]:
        """Conflict areas involving ``movement_id``."""
        self.movement(movement_id)
        return self._by_movement[movement_id]

    def movements_from(self, lane_id: str) -> tuple[Movement, ...]:
        """Movements whose path contains ``lane_id`` (incoming, internal or outgoing)."""
        return tuple(m for m in self.movements if any(x.id == lane_id for x in m.lanes))

    def movement_for(self, lane_id: str, next_edges: Iterable[str] = ()) -> Movement | None:
        """The movement a vehicle on ``lane_id`` follows, given the edges ahead on its route.

        Parameters
        ----------
        lane_id : str
            The vehicle's current lane (incoming or internal).
        next_edges : iterable of str
            Edge ids ahead on the vehicle's route; the first one that is an outgoing
            edge of a candidate movement decides.

        Returns
        -------
        Movement or None
            None when no movement starts on or passes through ``lane_id`` towards the route.
        """
        candidates = [m for m in self.movements_from(lane_id) if m.outgoing.id != lane_id]
        for edge in next_edges:
            for movement in candidates:
                if movement.outgoing.edge_id == edge:
                    return movement
        return candidates[0] if len(candidates) == 1 else None
