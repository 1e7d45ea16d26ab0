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

Responsibility of an episode of automated A and SUMO-driven S (two automated: an
automated vehicle is responsible), in the spirit of RSS's proper response (Shalev-
Shwartz et al. 2017, arXiv:1708.06374): S is responsible when S created the situation
and A responded properly; otherwise A is. S created it when, at the onset:

* following, S behind A (the follower): ``from_behind`` (unless A changed lanes in front
  of S within ``cut_in_window``: ``automated_cut_in``);
* following, S ahead: ``cut_in`` when S changed lanes onto A's path within
  ``cut_in_window`` before the onset with the centre distance at the change below A's
  braking distance ``d_min + v_A * reaction_time + v_A**2 / (2 * braking_decel)``;
  ``ignored_priority`` when S's path had to give way to A's (merging);
* crossing: ``ignored_priority`` when S's path had to give way to A's;
* beside: ``drifted_towards`` when S moved towards A over the ``reaction_time`` before
  the onset more than A moved towards S; ``passed_close`` when S came from behind
  faster and A held its line.

Proper response of A, from the record over ``[onset, onset + reaction_time]``: after a
cut-in, an ignored priority or at a crossing A *braked* (acceleration <=
``-brake_response``, or at a standstill); with S from behind or beside A *held its lane*
(no lane change, lateral motion towards S <= ``lateral_hold``) and, from behind, braked
no harder than ``braking_decel``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from cosim.errors import CosimError
from cosim.safety.lanes import LaneRelations

__all__ = [
    "RELATIONS",
    "Branch",
    "PairRelation",
    "ProperResponse",
    "RuleParams",
    "Track",
    "Vehicle",
    "Verdict",
    "paths_ahead",
    "relate",
    "responsibility",
]

RELATIONS = ("following", "crossing", "beside")
UNCLASSIFIED = "unclassified"
RESPONSIBLE = ("automated", "sumo_driven")
CAUSES = (
    "two_automated",
    "from_behind",
    "cut_in",
    "ignored_priority",
    "drifted_towards",
    "passed_close",
    "automated_closing",  # A came up on S, or S's cut-in left A its braking distance
    "automated_cut_in",
    "automated_drifted",
    "automated_no_priority",  # crossing or merging where S had the priority (or neither)
    "improper_response",  # S created the situation, A did not respond properly
    "unclassified",  # no lanes: today's rule, the automated vehicle is responsible
)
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
    todo = [(v.lane, -s, [], {}, route)]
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


# --- responsibility -----------------------------------------------------------------


@dataclass(frozen=True)
class Track:
    """One vehicle's recorded steps around an episode: time [s], centre [m], heading
    [rad], speed [m/s], acceleration [m/s^2], SUMO lane."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    v: np.ndarray
    a: np.ndarray
    lane: tuple[str, ...]

    def at(self, t: float) -> int:
        """Index of the last sample at or before ``t`` (the first one if none)."""
        return max(0, int(np.searchsorted(self.t, t + 1e-9, side="right")) - 1)

    def window(self, t0: float, t1: float) -> slice:
        return slice(
            int(np.searchsorted(self.t, t0 - 1e-9)), int(np.searchsorted(self.t, t1 + 1e-9))
        )


@dataclass(frozen=True)
class ProperResponse:
    """The automated vehicle's response after the onset, as recorded: over
    ``[onset, onset + reaction_time_s]`` the smallest acceleration [m/s^2], the speed
    change [m/s], the lateral motion towards the other vehicle [m], whether it changed
    lanes; what was required (``"brake"`` or ``"hold_lane"``) and whether it was met."""

    reaction_time_s: float
    a_min_mps2: float | None
    dv_mps: float | None
    lateral_towards_m: float | None
    changed_lane: bool
    braked: bool
    held_lane: bool
    required: str
    proper: bool

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Verdict:
    """Who is responsible for an episode (``"automated"`` or ``"sumo_driven"``), the cause
    (:data:`CAUSES`), and the recorded proper-response check (None for two automated)."""

    responsible: str
    cause: str
    response: ProperResponse | None


def _lane_changes(lanes: LaneRelations, tr: Track, sl: slice) -> list[int]:
    """Indices in ``sl`` where the lane changed to one that does not follow the last."""
    out = []
    idx = range(*sl.indices(len(tr.t)))
    for i in idx:
        if i == 0:
            continue
        prev, cur = tr.lane[i - 1], tr.lane[i]
        if prev and cur and prev != cur and not lanes.reachable(prev, cur):
            out.append(i)
    return out


def _towards(tr: Track, i0: int, i1: int, normal: np.ndarray) -> float:
    return float((tr.x[i1] - tr.x[i0]) * normal[0] + (tr.y[i1] - tr.y[i0]) * normal[1])


def _response(
    lanes: LaneRelations, a: Track, s: Track, t0: float, required: str, p: RuleParams
) -> ProperResponse:
    i0 = a.at(t0)
    win = a.window(t0, t0 + p.reaction_time)
    i1 = max(i0, win.stop - 1)
    if win.stop <= win.start:
        return ProperResponse(
            p.reaction_time, None, None, None, False, False, False, required, False
        )
    j0 = s.at(t0)
    n = np.array([s.x[j0] - a.x[i0], s.y[j0] - a.y[i0]])
    c, sn = math.cos(a.psi[i0]), math.sin(a.psi[i0])
    lat = -sn * n[0] + c * n[1]  # S's side of A (A's frame): A moving to that side is towards S
    side = np.array([-sn, c]) * (1.0 if lat >= 0.0 else -1.0)
    a_min = float(np.min(a.a[win]))
    dv = float(a.v[i1] - a.v[i0])
    towards = _towards(a, i0, i1, side)
    changed = bool(_lane_changes(lanes, a, slice(i0, i1 + 1))) if lanes is not None else False
    braked = a_min <= -p.brake_response or float(np.min(a.v[win])) <= p.standstill_speed
    held = not changed and towards <= p.lateral_hold
    if required == "brake":
        proper = braked
    elif required == "hold_lane_no_hard_brake":
        proper = held and a_min >= -p.braking_decel
    else:
        proper = held
    return ProperResponse(
        p.reaction_time,
        a_min,
        dv,
        towards,
        changed,
        bool(braked),
        bool(held),
        required,
        bool(proper),
    )


def responsibility(
    lanes: LaneRelations | None,
    relation: PairRelation,
    a: Track,
    s: Track,
    t0: float,
    params: RuleParams,
    *,
    s_automated: bool = False,
) -> Verdict:
    """Who is responsible for an episode of automated ``a`` and ``s`` that began at
    ``t0`` [s] with ``relation`` (leader and right of way as seen from a = 0, s = 1);
    ``a`` and ``s`` cover at least ``[t0 - cut_in_window, t0 + reaction_time]`` when the
    record has it (module docstring)."""
    if s_automated:
        return Verdict("automated", "two_automated", None)
    if lanes is None or relation.kind == UNCLASSIFIED:
        return Verdict("automated", "unclassified", None)
    p = params
    i0, j0 = a.at(t0), s.at(t0)
    kind = relation.kind
    created, cause, required = False, "", "brake"
    if kind == "following":
        before = slice(a.at(t0 - p.cut_in_window), i0 + 1)
        a_changed = _lane_changes(lanes, a, before)
        if relation.leader == 0:  # S behind A
            required = "hold_lane_no_hard_brake"
            if a_changed:
                cause = "automated_cut_in"
            else:
                created, cause = True, "from_behind"
        else:  # S ahead (or beside at the merge)
            changes = _lane_changes(lanes, s, slice(s.at(t0 - p.cut_in_window), j0 + 1))
            if changes:
                k = changes[-1]
                ka = a.at(float(s.t[k]))
                gap = math.hypot(s.x[k] - a.x[ka], s.y[k] - a.y[ka])
                v_a = max(0.0, float(a.v[ka]))
                braking = p.d_min + v_a * p.reaction_time + v_a**2 / (2.0 * p.braking_decel)
                if gap < braking:
                    created, cause = True, "cut_in"
            if not created and relation.gives_way == 1:
                created, cause = True, "ignored_priority"
            if not created:
                cause = "automated_closing"
    elif kind == "crossing":
        if relation.gives_way == 1:
            created, cause = True, "ignored_priority"
        else:
            cause = "automated_no_priority"
    else:  # beside
        required = "hold_lane"
        ib = a.at(t0 - p.reaction_time)
        jb = s.at(t0 - p.reaction_time)
        c, sn = math.cos(a.psi[i0]), math.sin(a.psi[i0])
        dx, dy = s.x[j0] - a.x[i0], s.y[j0] - a.y[i0]
        lat = -sn * dx + c * dy
        side = np.array([-sn, c]) * (1.0 if lat >= 0.0 else -1.0)  # from A towards S
        a_towards = _towards(a, ib, i0, side)
        s_towards = _towards(s, jb, j0, -side)
        lon = c * dx + sn * dy
        closing = float(s.v[j0]) * math.cos(s.psi[j0] - a.psi[i0]) - float(a.v[i0])
        if s_towards > a_towards and s_towards > 0.0:
            created, cause = True, "drifted_towards"
        elif lon < 0.0 and closing > 0.0 and a_towards <= p.lateral_hold:
            created, cause = True, "passed_close"
        else:
            cause = "automated_drifted"
    response = _response(lanes, a, s, t0, required, p)
    if created and response.proper:
        return Verdict("sumo_driven", cause, response)
    if created:
        return Verdict("automated", "improper_response", response)
    return Verdict("automated", cause, response)
