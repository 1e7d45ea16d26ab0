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

import bisect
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
        """Smooth-path arc length [m] of raw arc length ``s_raw`` [m] (linear beyond the table).

        Inside the table, ``np.interp``'s arithmetic on Python floats (the scheduler maps
        every vehicle at every update; one numpy call on one value costs several times
        more): the piece ``j`` with ``raw[j] <= s_raw < raw[j + 1]``, its slope, then
        ``slope * (s_raw - raw[j]) + smooth[j]``, so the same bits
        (tests/planner/test_routes.py)."""
        if s_raw <= self.raw_s[0]:
            return float(self.smooth_s[0] + (s_raw - self.raw_s[0]))
        if s_raw >= self.raw_s[-1]:
            return float(self.smooth_s[-1] + (s_raw - self.raw_s[-1]))
        table = self.__dict__.get("_scalar")
        if table is None:
            table = (self.raw_s.tolist(), self.smooth_s.tolist())
            object.__setattr__(self, "_scalar", table)
        raw, smooth = table
        if math.isnan(s_raw):  # as np.interp
            return float(np.interp(s_raw, self.raw_s, self.smooth_s))
        j = bisect.bisect_right(raw, s_raw) - 1
        if raw[j] == s_raw:
            return float(smooth[j])
        slope = (smooth[j + 1] - smooth[j]) / (raw[j + 1] - raw[j])
        value = slope * (s_raw - raw[j]) + smooth[j]
        if math.isnan(value):  # np.interp's second try
            return float(np.interp(s_raw, self.raw_s, self.smooth_s))
        return float(value)


RAW_STEP_M = 0.5  # spacing of the raw arc lengths of the table
DENSE_STEP_M = 0.05  # sampling of the smooth path the nearest point is taken from
WINDOW_M = 10.0  # the nearest point is looked for this far either side along the path
BLOCK = 20  # samples per block of the pruning (1 m of path)
# slack of the pruning's bounds [m]: far more than the rounding of a few hypot calls
PRUNE_SLACK_M = 1e-6
# a candidate's squared distance is within this factor of the row's smallest: far more
# than the rounding of the squares, so the nearest point by np.hypot is among them
CANDIDATE_FACTOR = 1.0 + 1e-9


def _raw_to_smooth(movement: Movement, path: SmoothPath) -> tuple[np.ndarray, np.ndarray]:
    """Matching arc lengths (raw lane shape every 0.5 m, smooth path): each raw point's
    nearest dense sample of the path within +-10 m of its own arc length, by ``np.hypot``,
    the first of equals; made non-decreasing.

    All raw points at once, exactly: the samples are grouped in blocks of ``BLOCK``, each
    with a centre and a radius; a block whose nearest possible sample (centre distance
    minus radius) is farther than the farthest possible sample of some block wholly in
    the window cannot hold the nearest sample and is skipped. In the blocks kept, the
    squared distances select the candidates and ``np.hypot`` decides among those, so the
    table is the per-point loop's bit for bit (``tests/planner/test_routes_table.py``)
    with a few percent of its distance evaluations.
    """
    polyline = movement.polyline()
    cumulative = polyline_lengths(polyline)
    raw = np.arange(0.0, cumulative[-1], RAW_STEP_M)
    raw = np.append(raw, cumulative[-1])
    points = np.column_stack([np.interp(raw, cumulative, polyline[:, k]) for k in range(2)])
    dense = np.arange(0.0, path.length + DENSE_STEP_M, DENSE_STEP_M)
    dense_points = path.point(dense)
    n = dense.size
    window = round(WINDOW_M / DENSE_STEP_M)
    centre = np.rint(raw / DENSE_STEP_M).astype(np.int64)  # round(): half to even, as rint
    if centre[-1] - window >= n:
        raise ValueError(
            f"movement {movement.id}: its lane shape ({cumulative[-1]:.1f} m) is longer than "
            f"its smooth path ({path.length:.1f} m) by more than {WINDOW_M:g} m"
        )
    low = np.maximum(centre - window, 0)  # each raw point's window of samples [low, high)
    high = np.minimum(centre + window + 1, n)

    blocks = -(-n // BLOCK)
    padded = np.full((blocks * BLOCK, 2), np.nan)
    padded[:n] = dense_points
    grouped = padded.reshape(blocks, BLOCK, 2)
    block_centre = 0.5 * (np.nanmin(grouped, axis=1) + np.nanmax(grouped, axis=1))
    spread = grouped - block_centre[:, None, :]
    radius = np.nanmax(np.hypot(spread[..., 0], spread[..., 1]), axis=1) + PRUNE_SLACK_M

    span = 2 * window // BLOCK + 2  # blocks a window touches, at most
    block = low[:, None] // BLOCK + np.arange(span)
    first = block * BLOCK
    touches = first < high[:, None]
    block = np.minimum(block, blocks - 1)
    gap = np.hypot(*(block_centre[block] - points[:, None, :]).transpose(2, 0, 1))
    whole = touches & (first >= low[:, None]) & (first + BLOCK <= high[:, None])
    farthest = np.min(np.where(whole, gap + radius[block], np.inf), axis=1)
    keep = touches & (gap - radius[block] <= farthest[:, None] + PRUNE_SLACK_M)

    row, slot = np.nonzero(keep)  # rows ascending
    sample = (block[row, slot] * BLOCK)[:, None] + np.arange(BLOCK)
    inside = (sample >= low[row, None]) & (sample < high[row, None])
    sample = np.minimum(sample, n - 1)
    delta = dense_points[sample] - points[row][:, None, :]
    squared = np.where(inside, delta[..., 0] ** 2 + delta[..., 1] ** 2, np.inf)
    starts = np.flatnonzero(np.r_[True, row[1:] != row[:-1]])
    smallest = np.minimum.reduceat(squared.min(axis=1), starts)
    bound = np.repeat(smallest, np.diff(np.r_[starts, row.size])) * CANDIDATE_FACTOR
    pick, column = np.nonzero(squared <= bound[:, None])
    owner, index = row[pick], sample[pick, column]
    distance = np.hypot(*(dense_points[index] - points[owner]).T)
    order = np.lexsort((index, distance, owner))  # per row: nearest, then the first of equals
    first_of_row = order[np.r_[True, owner[order][1:] != owner[order][:-1]]]
    if first_of_row.size != raw.size:  # every row keeps the block its bound came from
        raise AssertionError(f"movement {movement.id}: a raw point without a candidate")
    return raw, np.maximum.accumulate(dense[index[first_of_row]])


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


def remember_route(
    movement: Movement, geometry: JunctionGeometry, params: PlannerParams, route: MovementRoute
) -> None:
    """Make :func:`build_route` of these objects and equal parameters return ``route`` (one
    built from equal inputs elsewhere, e.g. kept on disk by the caller)."""
    if route.movement is not movement or not any(m is movement for m in geometry.movements):
        raise ValueError(
            f"remember_route: route of {route.movement.id!r} given for movement "
            f"{movement.id!r}: expected the route whose movement is that movement object, "
            "one of the geometry's"
        )
    if len(_ROUTES) >= _ROUTES_SIZE:
        _ROUTES.clear()
    _ROUTES[(id(movement), id(geometry), params)] = (movement, geometry, route)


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
