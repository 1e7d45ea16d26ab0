"""Per-movement data the scheduler needs, computed once per junction.

For each movement: its smooth path, the map from raw (lane-shape) arc length to
the smooth path's arc length, the junction entry/exit and the conflict intervals
in smooth arc length, the crossing speed and the exit speed.

Crossing speed (ours): ``v_c = min(v_max, junction lane speed limit,
sqrt(lateral_accel_max / max |kappa|))`` with ``kappa`` taken over the junction part
of the smooth path; the exit speed is ``min(v_max, outgoing lane speed limit)``.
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
        than ``vehicle_width + lateral_margin`` to this movement's incoming lane ->
        the smallest longitudinal offset [m] of two reference points on the two lanes,
        ``sqrt(threshold^2 - separation^2)``: two vehicles on these lanes closer than
        that along the lane are closer than the threshold (see :func:`parallel_offsets`).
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


def parallel_offsets(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> dict[str, float]:
    """Longitudinal offsets [m] to keep from vehicles on the parallel lanes of the approach.

    For every other incoming lane on the edge of ``movement``'s incoming lane, the lateral
    separation ``w`` is the largest distance of this lane's vertices to the other lane (the
    lanes of one edge run side by side, 3.2 m apart on four_way). Two vehicles abreast on
    them are ``w`` apart; they keep ``threshold = vehicle_width + lateral_margin`` (the
    conflict-area threshold, 5.5 m on the shipped scenarios, above the 5 m spacing spec)
    only if their reference points are at least ``sqrt(threshold^2 - w^2)`` apart along
    the lane (4.47 m on four_way). Lanes at least ``threshold`` apart are left out. So a
    vehicle cannot overtake another on the parallel lane of its approach without passing
    it closer than the threshold: the scheduler keeps their order (docs/planner.md).
    """
    threshold = params.vehicle_width + params.lateral_margin
    mine = movement.incoming
    offsets: dict[str, float] = {}
    for other in geometry.movements:
        lane = other.incoming
        if lane.id == mine.id or lane.edge_id != mine.edge_id or lane.id in offsets:
            continue
        separation = float(np.max(point_segment_distances(mine.shape, lane.shape)))
        if separation < threshold:
            offsets[lane.id] = math.sqrt(threshold**2 - separation**2)
    return offsets


def build_route(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams
) -> MovementRoute:
    """Precompute the :class:`MovementRoute` of ``movement``."""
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
    )
