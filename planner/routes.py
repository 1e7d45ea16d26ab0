"""Per-movement data the scheduler needs, computed once per junction.

For each movement: its smooth path, the map from raw (lane-shape) arc length to
the smooth path's arc length, the junction entry/exit and the conflict intervals
in smooth arc length, the crossing speed and the exit speed.

Crossing speed (ours): ``v_c = min(v_max, junction lane speed limit,
sqrt(lateral_accel_max / max |kappa|), yaw_rate_max / max |kappa|)`` with ``kappa``
taken over the junction part of the smooth path (no yaw-rate term when
``yaw_rate_max`` is 0); the exit speed is ``min(v_max, outgoing lane speed limit)``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from planner.geometry import JunctionGeometry, Movement, point_segment_distances, polyline_lengths
from planner.parameters import PlannerParams
from planner.path import SmoothPath, smooth_path


@dataclass(frozen=True)
class MovementRoute:
    """Scheduler view of one movement (arc lengths on the smooth path, in metres).

    Parameters
    ----------
    movement : Movement
    path : SmoothPath
    raw_s, smooth_s : ndarray
        Matching arc lengths [m] (raw lane-shape vs smooth path), for :meth:`to_smooth`.
    entry, exit : float
        Junction entry / exit arc length [m] on the smooth path.
    v_cross, v_exit : float
        Crossing and exit speeds [m/s].
    conflicts : dict
        Conflict id -> ``(s_in, s_out)`` [m] on this movement's smooth path.
    parallel : dict
        Incoming lane id of every other lane of the same approach edge that is closer
        than ``vehicle_width + lateral_clearance`` to this movement's incoming lane (two
        vehicles on them follow each other under the relation rule) -> the smallest
        longitudinal offset [m] of two reference points on the two lanes,
        ``sqrt(conflict_distance^2 - separation^2)`` (see :func:`parallel_offsets`).
        Empty on lanes of ordinary width (3.2 m apart: beside each other).
    parallel_exits : frozenset
        Outgoing lanes of other movements on this movement's exit edge closer than
        ``vehicle_width + lateral_clearance`` to its outgoing lane: vehicles leaving on
        them keep the exit gap as on a shared exit lane (:func:`parallel_exit_lanes`).
    """

    movement: Movement
    path: SmoothPath
    raw_s: np.ndarray
    smooth_s: np.ndarray
    entry: float
    exit: float
    v_cross: float
    v_exit: float
    conflicts: dict[str, tuple[float, float]]
    parallel: dict[str, float] = field(default_factory=dict)
    parallel_exits: frozenset[str] = frozenset()

    def to_smooth(self, s_raw: float) -> float:
        """Smooth-path arc length [m] of raw arc length ``s_raw`` [m] (linear beyond the table)."""
        if s_raw <= self.raw_s[0]:
            return float(self.smooth_s[0] + (s_raw - self.raw_s[0]))
        if s_raw >= self.raw_s[-1]:
            return float(self.smooth_s[-1] + (s_raw - self.raw_s[-1]))
        return float(np.interp(s_raw, self.raw_s, self.smooth_s))


def _raw_to_smooth(movement: Movement, path: SmoothPath) -> tuple[np.ndarray, np.ndarray]:
    polyline = movement.polyline()
    cumulative = polyline_lengths(polyline)
    raw = np.arange(0.0, cumulative[-1], 0.5)
    raw = np.append(raw, cumulative[-1])
    points = np.column_stack([np.interp(raw, cumulative, polyline[:, k]) for k in range(2)])
    dense = np.arange(0.0, path.length + 0.05, 0.05)
    dense_points = path.point(dense)
    smooth = np.empty_like(raw)
    window = round(10.0 / 0.05)
    for k, (s_raw, point) in enumerate(zip(raw, points, strict=True)):
        centre = round(s_raw / 0.05)
        low, high = max(0, centre - window), min(dense.size, centre + window + 1)
        distance = np.hypot(*(dense_points[low:high] - point).T)
        smooth[k] = dense[low + int(np.argmin(distance))]
    return raw, np.maximum.accumulate(smooth)


def _separation(lane_a, lane_b) -> float:
    """Largest distance [m] of ``lane_a``'s vertices to ``lane_b`` (lanes side by side)."""
    return float(np.max(point_segment_distances(lane_a.shape, lane_b.shape)))


def parallel_offsets(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> dict[str, float]:
    """Longitudinal offsets [m] to keep from vehicles on the parallel lanes of the approach.

    For every other incoming lane on the edge of ``movement``'s incoming lane, the lateral
    separation ``w`` is the largest distance of this lane's vertices to the other lane.
    Lanes at least ``params.relation_distance`` (``vehicle_width + lateral_clearance``,
    2.3 m) apart are beside each other under the relation rule (footprints at least
    ``lateral_clearance`` apart abreast): no offset, overtaking allowed. Closer lanes (a
    lane narrower than a vehicle plus the clearance) put the two vehicles in each other's
    corridor, so they follow each other and keep the centre distance: their reference
    points stay ``sqrt(conflict_distance^2 - w^2)`` apart along the lane and the scheduler
    keeps their order (docs/planner.md).
    """
    mine = movement.incoming
    offsets: dict[str, float] = {}
    for other in geometry.movements:
        lane = other.incoming
        if lane.id == mine.id or lane.edge_id != mine.edge_id or lane.id in offsets:
            continue
        separation = _separation(mine, lane)
        if separation < params.relation_distance:
            offsets[lane.id] = math.sqrt(max(params.conflict_distance**2 - separation**2, 0.0))
    return offsets


def parallel_exit_lanes(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> frozenset[str]:
    """Other outgoing lanes of ``movement``'s exit edge closer than
    ``params.relation_distance`` to its outgoing lane (none at ordinary lane widths)."""
    mine = movement.outgoing
    close = set()
    for other in geometry.movements:
        lane = other.outgoing
        if lane.id == mine.id or lane.edge_id != mine.edge_id or lane.id in close:
            continue
        if _separation(mine, lane) < params.relation_distance:
            close.add(lane.id)
    return frozenset(close)


def build_route(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> MovementRoute:
    """Precompute the :class:`MovementRoute` of ``movement``.

    Cached for the same movement and geometry objects and equal parameters (a run's
    preflight and its planner build the same routes; all three are immutable)."""
    key = (id(movement), id(geometry), params)
    hit = _ROUTES.get(key)
    if hit is not None and hit[0] is movement and hit[1] is geometry:
        return hit[2]
    route = _build_route(movement, geometry, params)
    if len(_ROUTES) >= _ROUTES_SIZE:
        _ROUTES.clear()
    _ROUTES[key] = (movement, geometry, route)  # the objects held: their ids stay theirs
    return route


_ROUTES: dict[tuple, tuple[Movement, JunctionGeometry, MovementRoute]] = {}
_ROUTES_SIZE = 512


def _build_route(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> MovementRoute:
    path = smooth_path(
        movement.polyline(),
        smoothing_length=params.smoothing_length,
        sample_spacing=params.sample_spacing,
    )
    raw, smooth = _raw_to_smooth(movement, path)

    def convert(value: float) -> float:
        return float(np.interp(value, raw, smooth))

    entry, exit_ = convert(movement.junction_entry), convert(movement.junction_exit)
    kappa = path.max_abs_curvature(entry - params.smoothing_length, exit_ + params.smoothing_length)
    v_curve = math.sqrt(params.lateral_accel_max / kappa) if kappa > 1e-9 else math.inf
    if params.yaw_rate_max > 0.0 and kappa > 1e-9:
        v_curve = min(v_curve, params.yaw_rate_max / kappa)
    v_cross = min(params.v_max, movement.junction_speed, v_curve)
    v_exit = min(params.v_max, movement.outgoing.speed)
    conflicts = {}
    for conflict in geometry.conflicts_of(movement.id):
        s_in, s_out = conflict.interval_on(movement.id)
        conflicts[conflict.id] = (convert(s_in), convert(s_out))
    return MovementRoute(
        movement=movement,
        path=path,
        raw_s=raw,
        smooth_s=smooth,
        entry=entry,
        exit=exit_,
        v_cross=v_cross,
        v_exit=v_exit,
        conflicts=conflicts,
        parallel=parallel_offsets(movement, geometry, params),
        parallel_exits=parallel_exit_lanes(movement, geometry, params),
    )
