"""The safety rule: how two vehicles relate in a step, what each relation requires, and
who is responsible for an episode below its bound (docs/reports.md, "The relation
rule"). One implementation for the report and, later, the runtime (numpy only).

Relation of a pair, from each vehicle's *path ahead*: its lane from its position on,
then the lanes its movement (``"<incoming>><outgoing>"``) or, without one, every
successor lane takes it to, up to ``look_ahead`` metres (:meth:`LaneRelations.lanes`):

* ``following``: the same lane; or one vehicle's lane lies on the other's path ahead;
  or the two paths reach a common lane (they merge ahead); or one vehicle's centre lies
  in the other's corridor ahead (closer than ``w_a/2 + w_b/2 + lateral_clearance`` to
  its path), heading along it within ``parallel_heading`` (a vehicle changing into the
  lane, or one that has just diverged onto another internal lane);
* ``crossing``: not following, and the two paths ahead come closer than that corridor
  width (a conflict area ahead of both);
* ``beside``: neither: parallel or opposing lanes whose paths keep apart over the
  look-ahead.

A lane missing from the table (or a record without lanes) gives ``unclassified``,
judged as ``following`` (the centre-distance bound).

Bounds: following, crossing (and unclassified): centre distance >= ``d_min``; beside:
footprints apart by >= ``lateral_clearance`` (the gap between the rectangles, which is
the lateral gap of two cars side by side).

Responsibility for an episode: :mod:`cosim.safety.responsibility`. The safety filter
relates each fleet's pairs with the same functions (:func:`relate_pairs`, called by
:mod:`cosim.control.relations`): following and crossing pairs get its spacing row,
beside pairs its lateral-clearance row (docs/safety_filter.md).

The fleet relates the pairs its lane bound cannot settle with a compiled copy of
:func:`relate` and :func:`paths_ahead` (:mod:`cosim.control.rule_kernel`, one call per
step; numba belongs to the control room): a change to the geometry here must be made
there too, and ``tests/cosim/test_rule_kernel.py`` fails until it is. Its only
trigonometry is ``math.atan2`` of segment directions, which numba's ``math.atan2`` gives
bit for bit (numpy's vectorised ``np.arctan2`` would not: it differs in the last bit on
about 3 % of arguments on this machine).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from cosim.errors import CosimError
from cosim.safety.lanes import LaneRelations

__all__ = [
    "RELATIONS",
    "UNCLASSIFIED",
    "Branch",
    "PairRelation",
    "RuleError",
    "RuleParams",
    "Vehicle",
    "paths_ahead",
    "relate",
    "relate_pairs",
    "violates",
]

RELATIONS = ("following", "crossing", "beside")
UNCLASSIFIED = "unclassified"
MAX_BRANCHES = 8  # paths ahead followed per vehicle (successor lanes without a movement)


class RuleError(CosimError, ValueError):
    """Parameters of the rule out of range."""


@dataclass(frozen=True)
class RuleParams:
    """Parameters of the rule (module docstring).

    Parameters
    ----------
    d_min : float
        Centre distance [m] following and crossing pairs keep.
    lateral_clearance : float
        Footprint gap [m] beside pairs keep.
    look_ahead : float
        Length [m] of each vehicle's path ahead.
    parallel_heading : float
        Heading difference [rad] up to which a vehicle in another's corridor follows it.
    reaction_time : float
        Time [s] after the onset within which the automated vehicle responds.
    brake_response : float
        Deceleration [m/s^2] > 0 that counts as braking.
    braking_decel : float
        Deceleration [m/s^2] of the automated vehicle's braking distance (the filter's
        budget); from behind, braking harder than it is not a proper response.
    cut_in_window : float
        Time [s] before the onset in which a lane change counts as a cut-in.
    lateral_hold : float
        Lateral motion [m] towards the other vehicle within which a lane is held.
    standstill_speed : float
        Speed [m/s] below which a vehicle is at a standstill.
    sample_spacing : float
        Spacing [m] of the path samples of the crossing test.
    """

    d_min: float = 5.0
    lateral_clearance: float = 0.5
    look_ahead: float = 40.0
    parallel_heading: float = math.radians(30.0)
    reaction_time: float = 1.0
    brake_response: float = 0.5
    braking_decel: float = 4.0
    cut_in_window: float = 3.0
    lateral_hold: float = 0.3
    standstill_speed: float = 0.1
    sample_spacing: float = 0.5

    def __post_init__(self) -> None:
        for name in self.__dataclass_fields__:
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise RuleError(f"RuleParams.{name} = {value!r}: expected a finite value >= 0")
        for name in ("d_min", "look_ahead", "brake_response", "braking_decel", "sample_spacing"):
            if getattr(self, name) <= 0.0:
                raise RuleError(f"RuleParams.{name} = {getattr(self, name)!r}: expected > 0")

    def as_dict(self) -> dict[str, float]:
        return {name: getattr(self, name) for name in self.__dataclass_fields__}


class Vehicle(NamedTuple):
    """One vehicle in one step: SUMO lane id, movement id (``""``: none), centre [m],
    heading [rad, CCW from east], speed [m/s], footprint [m]."""

    lane: str
    movement: str
    x: float
    y: float
    psi: float
    v: float
    length: float
    width: float


class Branch(NamedTuple):
    """One path ahead: ``points`` (k, 2) [m] from the vehicle's projection on its lane,
    ``starts`` lane id -> distance [m] from the vehicle to that lane's start (its own
    lane's is <= 0), ``internal`` the internal lanes on it."""

    points: np.ndarray
    starts: dict[str, float]
    internal: tuple[str, ...]


class PairRelation(NamedTuple):
    """How vehicles a and b relate: ``kind`` (a :data:`RELATIONS` entry or
    ``"unclassified"``), ``leader`` (0: a, 1: b, -1: neither), ``gives_way`` (0: a's path
    must give way to b's, 1: b's to a's, -1: neither)."""

    kind: str
    leader: int = -1
    gives_way: int = -1


def _project(shape: np.ndarray, cumulative: np.ndarray, p: np.ndarray) -> tuple[float, float]:
    """Arc length [m] of the nearest point of the polyline to ``p``, and the distance [m]."""
    start, seg = shape[:-1], np.diff(shape, axis=0)
    sq = np.maximum(np.einsum("ij,ij->i", seg, seg), 1e-12)
    u = np.clip(np.einsum("ij,ij->i", p - start, seg) / sq, 0.0, 1.0)
    d = np.hypot(*(start + u[:, None] * seg - p).T)
    i = int(np.argmin(d))
    return float(cumulative[i] + u[i] * math.sqrt(sq[i])), float(d[i])


def _cut(shape: np.ndarray, cumulative: np.ndarray, s0: float, s1: float) -> np.ndarray:
    """The part of the polyline between arc lengths s0 < s1 [m]."""
    inner = (cumulative > s0) & (cumulative < s1)
    xs = np.concatenate(([s0], cumulative[inner], [s1]))
    return np.column_stack(
        [np.interp(xs, cumulative, shape[:, 0]), np.interp(xs, cumulative, shape[:, 1])]
    )


def paths_ahead(lanes: LaneRelations, v: Vehicle, look_ahead: float) -> list[Branch] | None:
    """The vehicle's paths ahead (one per branch), or None when its lane is unknown."""
    own = lanes.lanes.get(v.lane)
    if own is None:
        return None
    chain = lanes.chain(v.movement) if v.movement else None
    route = chain[chain.index(v.lane) + 1 :] if chain and v.lane in chain else None
    s, _ = _project(own.shape, own.cumulative, np.array([v.x, v.y]))
    branches: list[Branch] = []
    # depth-first over successor lanes: (lane, its start distance, points, starts, route left)
    todo: list[tuple[str, float, list[np.ndarray], dict[str, float], tuple[str, ...] | None]] = [
        (v.lane, -s, [], {}, route)
    ]
    while todo and len(branches) < MAX_BRANCHES:
        lane_id, start, pts, starts, left = todo.pop()
        info = lanes.lanes[lane_id]
        s0 = max(0.0, -start)
        s1 = min(info.length, look_ahead - start)
        starts = {**starts, lane_id: start}
        if s1 > s0:
            piece = _cut(info.shape, info.cumulative, s0, s1)
            pts = [*pts, piece if not pts else piece[1:]]
        end = start + info.length
        nxt = info.next
        if left:  # on the movement: its next lane only; past its end, every successor
            nxt = tuple(n for n in nxt if n == left[0])
            left = left[1:]
        nxt = tuple(n for n in nxt if n in lanes.lanes and n not in starts)
        if end >= look_ahead or not nxt:
            points = np.concatenate(pts) if pts else np.array([[v.x, v.y]])
            internal = tuple(k for k in starts if lanes.lanes[k].internal)
            branches.append(Branch(points, starts, internal))
            continue
        todo.extend((n, end, pts, starts, left) for n in reversed(nxt))
    return branches


def _near(points: np.ndarray, poly: np.ndarray, threshold: float) -> bool:
    """Whether any of ``points`` is closer than ``threshold`` [m] to the polyline."""
    if poly.shape[0] < 2:
        return bool((np.hypot(*(points - poly[0]).T) < threshold).any())
    start, seg = poly[:-1], np.diff(poly, axis=0)
    lo, hi = poly.min(axis=0) - threshold, poly.max(axis=0) + threshold
    points = points[((points >= lo) & (points <= hi)).all(axis=1)]
    if points.shape[0] == 0:
        return False
    sq = np.maximum(np.einsum("ij,ij->i", seg, seg), 1e-12)
    rel = points[:, None, :] - start[None]
    u = np.clip(np.einsum("kij,ij->ki", rel, seg) / sq, 0.0, 1.0)
    d = np.hypot(*(start[None] + u[..., None] * seg[None] - points[:, None, :]).transpose(2, 0, 1))
    return bool((d < threshold).any())


def _resample(points: np.ndarray, spacing: float) -> np.ndarray:
    if points.shape[0] < 2:
        return points
    cum = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(points, axis=0).T))))
    xs = np.linspace(0.0, cum[-1], max(2, math.ceil(cum[-1] / spacing) + 1))
    return np.column_stack([np.interp(xs, cum, points[:, 0]), np.interp(xs, cum, points[:, 1])])


def _in_corridor(branch: Branch, o: Vehicle, threshold: float, heading_tol: float) -> bool:
    """Whether vehicle ``o``'s centre is in the corridor of ``branch``, heading along it."""
    pts = branch.points
    if pts.shape[0] < 2:
        return False
    cum = np.concatenate(([0.0], np.cumsum(np.hypot(*np.diff(pts, axis=0).T))))
    s, d = _project(pts, cum, np.array([o.x, o.y]))
    if d >= threshold or s <= 0.0:
        return False
    i = min(int(np.searchsorted(cum, s, side="right")) - 1, pts.shape[0] - 2)
    tx, ty = pts[i + 1] - pts[i]
    return abs(math.remainder(o.psi - math.atan2(ty, tx), math.tau)) <= heading_tol


def relate(
    lanes: LaneRelations | None,
    a: Vehicle,
    b: Vehicle,
    params: RuleParams,
    paths: tuple[list[Branch] | None, list[Branch] | None] | None = None,
) -> PairRelation:
    """The relation of ``a`` and ``b`` in one step (module docstring).

    ``paths``: their :func:`paths_ahead`, when the caller has them already.
    """
    if lanes is None:
        return PairRelation(UNCLASSIFIED)
    pa, pb = paths or (
        paths_ahead(lanes, a, params.look_ahead),
        paths_ahead(lanes, b, params.look_ahead),
    )
    if pa is None or pb is None:
        return PairRelation(UNCLASSIFIED)
    if a.lane == b.lane:
        sa, sb = -pa[0].starts[a.lane], -pb[0].starts[b.lane]
        return PairRelation("following", 0 if sa >= sb else 1)
    for br in pa:  # b's lane is on a's path ahead: b leads
        if b.lane in br.starts:
            return PairRelation("following", 1, _gives_way(lanes, pa, pb))
    for br in pb:
        if a.lane in br.starts:
            return PairRelation("following", 0, _gives_way(lanes, pa, pb))
    best = None  # merging: a common lane ahead of both; the one nearer to it leads
    for ba in pa:
        for bb in pb:
            for lane_id in ba.starts.keys() & bb.starts.keys():
                da, db = ba.starts[lane_id], bb.starts[lane_id]
                if best is None or max(da, db) < best[0]:
                    best = (max(da, db), 0 if da <= db else 1)
    if best is not None:
        return PairRelation("following", best[1], _gives_way(lanes, pa, pb))
    threshold = 0.5 * (a.width + b.width) + params.lateral_clearance
    if any(_in_corridor(br, b, threshold, params.parallel_heading) for br in pa):
        return PairRelation("following", 1, _gives_way(lanes, pa, pb))
    if any(_in_corridor(br, a, threshold, params.parallel_heading) for br in pb):
        return PairRelation("following", 0, _gives_way(lanes, pa, pb))
    for ba in pa:
        samples = _resample(ba.points, params.sample_spacing)
        for bb in pb:
            if _near(samples, bb.points, threshold):
                return PairRelation("crossing", -1, _gives_way(lanes, [ba], [bb]))
    return PairRelation("beside")


def relate_pairs(
    lanes: LaneRelations | None,
    vehicles: Sequence[Vehicle],
    pairs: Iterable[tuple[int, int]],
    params: RuleParams,
    kinds_only: bool = False,
) -> list[PairRelation]:
    """:func:`relate` of each pair ``(a, b)`` of indices into ``vehicles``, each vehicle's
    paths ahead computed once (the safety filter relates a fleet's pairs every step).

    ``kinds_only``: only ``kind`` is needed (the filter's rows), so a pair on one known
    lane is ``following`` without its paths (its leader is then -1)."""
    if lanes is None:
        return [PairRelation(UNCLASSIFIED) for _ in pairs]
    paths: dict[int, list[Branch] | None] = {}
    out = []
    for a, b in pairs:
        if kinds_only and vehicles[a].lane == vehicles[b].lane and vehicles[a].lane in lanes.lanes:
            out.append(PairRelation("following"))
            continue
        for r in (a, b):
            if r not in paths:
                paths[r] = (
                    paths_ahead(lanes, vehicles[r], params.look_ahead)
                    if lanes is not None
                    else None
                )
        out.append(relate(lanes, vehicles[a], vehicles[b], params, (paths[a], paths[b])))
    return out


def _gives_way(lanes: LaneRelations, pa: list[Branch], pb: list[Branch]) -> int:
    """0 when a's internal lanes give way to b's, 1 the reverse, -1 neither (or both)."""
    ia = {k for br in pa for k in br.internal}
    ib = {k for br in pb for k in br.internal}
    a_yields = any((x, y) in lanes.yields for x in ia for y in ib)
    b_yields = any((y, x) in lanes.yields for x in ia for y in ib)
    if a_yields == b_yields:
        return -1
    return 0 if a_yields else 1


def violates(kind: str, distance: float, gap: float, params: RuleParams) -> bool:
    """Whether a pair of relation ``kind`` at centre distance ``distance`` [m] and
    footprint gap ``gap`` [m] (0 when overlapping) is below its bound."""
    if kind == "beside":
        return gap < params.lateral_clearance
    return distance < params.d_min
