"""Which barrier row each of a fleet's pairs gets: the relation rule, once per SUMO step.

The rule (:mod:`cosim.safety.rule`, the same functions the report judges a run with)
relates an ego and a neighbour of the world snapshot from their lanes, movements,
poses and footprints: ``following`` and ``crossing`` pairs (and ``unclassified`` ones:
a lane not in the table) keep the filter's 5 m spacing row; ``beside`` pairs get the
lateral-clearance row instead (docs/safety_filter.md, section 3, "Beside pairs"). This
module turns the ``beside`` pairs into the filter's table (:func:`cbf.safety_filter.beside_table`):

* ``m``, the lateral unit normal, perpendicular to the ego's heading in the snapshot and
  pointing from the neighbour to the ego; fixed over the step, so the row is a barrier
  of the positions alone between two snapshots;
* ``d_lat = w_ego / 2 + w_nb / 2 + lateral_clearance + margin`` (the filter's margin
  absorbs the plant's mismatch, as for the spacing row);
* reach ``(L_ego + L_nb) / 2 + LATERAL_REACH``: farther along the track the pair has no
  row at all (their footprints cannot meet sideways; a beside pair ahead on a curve
  would otherwise read a lateral offset that is not one).

Only pairs whose spacing row could act within the step are related: ``h1`` of the row at
the snapshot below :data:`H1_RELEVANT`, or closer than the barrier distance ``d_min +
margin`` plus ``barrier_offset`` whatever ``h1`` (:func:`relevant`); and closer than the
braking reach plus :data:`RELEVANCE_BUFFER`. The others keep the spacing row, which does
not act on them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cbf._kernel_core import CONE_OPPOSING_TOL
from cosim.control import pair_kernel, rule_kernel
from cosim.safety.lanes import LaneRelations
from cosim.safety.rule import Branch, RuleParams, Vehicle, paths_ahead, relate, relate_pairs

__all__ = [
    "LATERAL_REACH",
    "PARALLEL_SIN",
    "RELEVANCE_BUFFER",
    "TURNING_YAW_RATE",
    "PairRule",
    "beside_rows",
    "beside_rows_python",
    "beside_rows_reference",
    "crossing_pairs",
    "relevant",
]

LATERAL_REACH = 10.0  # m beyond the half lengths: along-track reach of a lateral row
# rad/s: a beside pair with either vehicle turning faster than this gets no row at all (the
# fixed normal m reads relative motion along two curved paths as lateral: at 14.8 m along
# the track a yaw rate omega fakes a lateral speed of about 14.8 omega, 0.15 m/s here)
TURNING_YAW_RATE = 0.01
# a beside pair whose headings differ by more than this from parallel or antiparallel gets
# no row either (the normal of one heading is not the lateral direction of the other)
PARALLEL_SIN = math.sin(0.2)
RELEVANCE_BUFFER = 20.0  # m beyond the braking reach d + v_close^2 / (2 A): pairs related
# m/s: a pair whose spacing row has h1 above this at the snapshot, outside the barrier
# distance, is not related (the row cannot act within the step: h2 = h1dot + kappa1 h1 >=
# 24 - |h1dot| m/s^2); in four_way relating every pair within the braking reach cost 15 ms
# a step. Inside the barrier distance every pair is related (relevant()).
H1_RELEVANT = 8.0
N_COLUMNS = 6  # cbf._kernel_core.N_BESIDE
# m: the fast path calls a pair beside without its paths only when the lower bound of the
# distance between their paths exceeds the rule's corridor width by this much (rounding of
# the rule's own distances is below 1e-12 m; closer pairs are related exactly)
EXACT_MARGIN = 1e-6
# the crossing table (crossing_pairs) relates the pairs a step's substeps may give a backup
# row: rad a vehicle may turn within a step (at 0.5 rad/s over 0.1 s, 0.05; margin 2x) and m
# its centre may move relative to another's (2 x 20 m/s over 0.1 s, margin 2x)
CROSSING_HEADING_SLACK = 0.1
CROSSING_REACH_SLACK = 8.0
# m: the reach of a lane is taken from 1 m beyond its end (a projection rounds to within
# 1e-12 m of the lane's length; the rule's paths then never reach farther than the reach)
REACH_SLACK = 1.0


@dataclass(frozen=True)
class PairRule:
    """What a fleet relates its pairs with: the network's lanes and the rule's parameters.

    Parameters
    ----------
    lanes : LaneRelations
        The network's lane table (:func:`cosim.sumo.junction.lane_relations`).
    params : RuleParams
        The envelope's rule (:meth:`cosim.safety.envelope.SafetyEnvelope.rule_params`).
    margin : float
        The filter's margin [m] (``cbf.margin``), added to the lateral distance.
    braking_decel : float
        The filter's closing deceleration A [m/s^2] (``cbf.braking_decel``).
    barrier_offset : float
        The filter's z0 [m] (``cbf.barrier_offset``).
    """

    lanes: LaneRelations
    params: RuleParams
    margin: float
    braking_decel: float
    barrier_offset: float = 0.5
    # (lane, movement) -> _Reach, and pairs of reaches -> their distance [m]: lanes only
    _reaches: dict = field(default_factory=dict, repr=False, compare=False)
    _distances: dict = field(default_factory=dict, repr=False, compare=False)
    # lane -> row of every lane's segments, padded with its last one: (index, starts, ends)
    _segments: dict = field(default_factory=dict, repr=False, compare=False)
    # the compiled path's tables (_Keys): lane and (lane, movement) indices, their bounds
    _keys: dict = field(default_factory=dict, repr=False, compare=False)


def relevant(d: np.ndarray, rdot: np.ndarray, h1: np.ndarray, rule: PairRule) -> np.ndarray:
    """Which pairs at distance ``d`` [m], range rate ``rdot`` [m/s] and spacing-row ``h1``
    [m/s] are related (module docstring), elementwise.

    Inside ``d_min + margin + barrier_offset`` a pair is related whatever its ``h1``: there
    the row's braking term sits at its floor and a pair separating fast (h1 >= 8 m/s)
    still gets a row it cannot meet: two cars on the opposing lanes, 3.5 m apart, that have
    just passed each other (tests/cosim/test_pair_rows_passing.py).
    """
    d0 = rule.params.d_min + rule.margin
    inside = d < d0 + rule.barrier_offset
    return ((h1 < H1_RELEVANT) | inside) & (d < d0 + RELEVANCE_BUFFER + dv_reach(rdot, rule))


def dv_reach(rdot: np.ndarray, rule: PairRule) -> np.ndarray:
    """The braking reach ``v_close^2 / (2 A)`` [m] of closing speeds ``-rdot``."""
    closing = np.maximum(-rdot, 0.0)
    return closing * closing / (2.0 * rule.braking_decel)


def _beside_row(
    q: int,
    e: int,
    j: int,
    offset: int,
    X: np.ndarray,
    sizes: np.ndarray,
    lateral_clearance: float,
    margin: float,
) -> tuple[float, ...]:
    """One beside row (ego slot, other's column, unit normal towards the ego, lateral
    distance, reach): the normal of the ego's heading, the footprints' half widths plus
    the rule's clearance and margin, and no longitudinal reach while either turns or the
    two are not parallel. :mod:`cosim.control.pair_kernel` repeats it operation for
    operation."""
    psi = float(X[e, 2])
    mx, my = -math.sin(psi), math.cos(psi)
    if mx * (X[e, 0] - X[j, 0]) + my * (X[e, 1] - X[j, 1]) < 0.0:
        mx, my = -mx, -my
    d_lat = 0.5 * (sizes[e, 1] + sizes[j, 1]) + lateral_clearance + margin
    reach = 0.5 * (sizes[e, 0] + sizes[j, 0]) + LATERAL_REACH
    turning = max(abs(X[e, 5]), abs(X[j, 5])) > TURNING_YAW_RATE
    if turning or abs(math.sin(X[e, 2] - X[j, 2])) > PARALLEL_SIN:
        reach = 0.0
    return (float(q), float(offset + j), mx, my, float(d_lat), float(reach))


def beside_rows_reference(
    rule: PairRule,
    egos: list[int],
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    offset: int,
) -> np.ndarray:
    """The filter's beside table (P, 6) for the egos of one fleet step, the plain way:
    every candidate pair through :func:`cosim.safety.rule.relate_pairs` (the reference
    :func:`beside_rows` equals bit for bit; ``tests/cosim/test_pair_rows_fast.py``).

    Parameters
    ----------
    rule : PairRule
    egos : list of int
        Snapshot row of each ego slot q (-1: not in the snapshot, no beside row).
    X : (M, 6) ndarray
        Snapshot plant states.
    lanes, movements : list of str
        Snapshot lane and movement of every row.
    sizes : (M, 2) ndarray
        Length and width [m] of every row.
    offset : int
        Row of snapshot row 0 in the filter's arrays (the egos come first).
    """
    M = X.shape[0]
    rows: list[tuple[float, ...]] = []
    if M == 0:
        return np.zeros((0, N_COLUMNS))
    p = rule.params
    d0 = p.d_min + rule.margin
    vel = np.stack([X[:, 3] * np.cos(X[:, 2]), X[:, 3] * np.sin(X[:, 2])], axis=1)
    vehicles: dict[int, Vehicle] = {}

    def vehicle(r: int) -> Vehicle:
        v = vehicles.get(r)
        if v is None:
            v = Vehicle(
                lanes[r], movements[r], float(X[r, 0]), float(X[r, 1]), float(X[r, 2]),
                float(X[r, 3]), float(sizes[r, 0]), float(sizes[r, 1]),
            )  # fmt: skip
            vehicles[r] = v
        return v

    pairs: list[tuple[int, int, int]] = []
    for q, e in enumerate(egos):
        if e < 0:
            continue
        dx, dy = X[:, 0] - X[e, 0], X[:, 1] - X[e, 1]
        d = np.maximum(np.hypot(dx, dy), 1e-9)
        rdot = ((vel[:, 0] - vel[e, 0]) * dx + (vel[:, 1] - vel[e, 1]) * dy) / d
        # the spacing row's braking-aware h1 at the snapshot (docs/safety_filter.md,
        # section 3): a pair outside the barrier with h1 above H1_RELEVANT keeps it
        # without acting this step
        z = np.maximum(d - d0 + rule.barrier_offset, 0.0)
        a2 = 2.0 * rule.braking_decel
        h1 = rdot + np.sqrt(a2 * z) - math.sqrt(a2 * rule.barrier_offset)
        near = relevant(d, rdot, h1, rule)
        near[e] = False
        pairs.extend((q, e, int(j)) for j in np.flatnonzero(near))
    if not pairs:
        return np.zeros((0, N_COLUMNS))
    index = {r: k for k, r in enumerate(dict.fromkeys(r for _, e, j in pairs for r in (e, j)))}
    listed = [vehicle(r) for r in index]
    relations = relate_pairs(
        rule.lanes, listed, [(index[e], index[j]) for _, e, j in pairs], p, kinds_only=True
    )
    for (q, e, j), rel in zip(pairs, relations, strict=True):
        if rel.kind != "beside":
            continue
        rows.append(_beside_row(q, e, j, offset, X, sizes, p.lateral_clearance, rule.margin))
    if not rows:
        return np.zeros((0, N_COLUMNS))
    return np.array(rows, dtype=np.float64)


@dataclass(frozen=True)
class _Reach:
    """Every lane a vehicle on ``lane`` with ``movement`` can have on its path ahead,
    wherever on its lane it is (:func:`cosim.safety.rule.paths_ahead` follows the same
    successors, from its projection on, and never more), and their centreline segments.

    ``gap`` [m]: the largest distance between a lane's end and a successor's start over
    the links followed; a path ahead joins consecutive lanes with a segment that lies
    within ``gap`` of the successor's first segment.
    """

    lanes: frozenset[str]
    starts: np.ndarray  # (n, 2) segment starts [m]
    ends: np.ndarray  # (n, 2) segment ends [m]
    gap: float


def _reach(rule: PairRule, lane: str, movement: str) -> _Reach:
    """The :class:`_Reach` of ``(lane, movement)``, cached on the rule (lanes only)."""
    key = (lane, movement)
    found = rule._reaches.get(key)
    if found is not None:
        return found
    table = rule.lanes
    look_ahead = rule.params.look_ahead
    chain = table.chain(movement) if movement else None
    route = chain[chain.index(lane) + 1 :] if chain and lane in chain else None
    seen = {lane}
    gap = 0.0
    best: dict[tuple[str, tuple[str, ...] | None], float] = {}
    # (lane, the distance [m] from the vehicle to its end, the movement's lanes left):
    # the own lane's end is nearest with the vehicle at it (paths_ahead's start -s)
    todo: list[tuple[str, float, tuple[str, ...] | None]] = [(lane, -REACH_SLACK, route)]
    while todo:
        lane_id, end, left = todo.pop()
        if end >= look_ahead:
            continue
        info = table.lanes[lane_id]
        nxt = info.next
        if left:
            nxt = tuple(n for n in nxt if n == left[0])
            left = left[1:]
        for n in nxt:
            if n not in table.lanes:
                continue
            seen.add(n)
            gap = max(gap, float(np.hypot(*(info.shape[-1] - table.lanes[n].shape[0]))))
            n_end = end + table.lanes[n].length
            if best.get((n, left), math.inf) <= n_end:
                continue
            best[(n, left)] = n_end
            todo.append((n, n_end, left))
    shapes = [table.lanes[k].shape for k in sorted(seen)]
    found = _Reach(
        frozenset(seen),
        np.concatenate([sh[:-1] for sh in shapes]),
        np.concatenate([sh[1:] for sh in shapes]),
        gap,
    )
    rule._reaches[key] = found
    return found


def _point_segments(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Distance [m] of each point ``p`` (k, 2) to each segment ``a -> b`` (n, 2): (k, n)."""
    seg = b - a
    sq = np.maximum(np.einsum("ij,ij->i", seg, seg), 1e-12)
    rel = p[:, None, :] - a[None]
    u = np.clip(np.einsum("kij,ij->ki", rel, seg) / sq, 0.0, 1.0)
    foot = a[None] + u[..., None] * seg[None]
    return np.hypot(foot[..., 0] - p[:, None, 0], foot[..., 1] - p[:, None, 1])


def _segments_distance(ra: _Reach, rb: _Reach) -> float:
    """Smallest distance [m] between the segments of two reaches (0 where they cross)."""
    d = min(
        float(_point_segments(np.concatenate([ra.starts, ra.ends]), rb.starts, rb.ends).min()),
        float(_point_segments(np.concatenate([rb.starts, rb.ends]), ra.starts, ra.ends).min()),
    )
    a0, a1, b0, b1 = ra.starts[:, None], ra.ends[:, None], rb.starts[None], rb.ends[None]

    def cross(o: np.ndarray, p: np.ndarray, q: np.ndarray) -> np.ndarray:
        return (p[..., 0] - o[..., 0]) * (q[..., 1] - o[..., 1]) - (p[..., 1] - o[..., 1]) * (
            q[..., 0] - o[..., 0]
        )

    hit = (cross(a0, a1, b0) * cross(a0, a1, b1) <= 0.0) & (
        cross(b0, b1, a0) * cross(b0, b1, a1) <= 0.0
    )
    return 0.0 if bool(hit.any()) else d


def _apart(rule: PairRule, la: str, ma: str, lb: str, mb: str) -> float:
    """A lower bound [m] of the distance between the paths ahead of any two vehicles on
    ``(la, ma)`` and ``(lb, mb)`` less their links' gaps, or -inf when the paths can share
    a lane (the rule then finds them following); cached on the rule."""
    key = (la, ma, lb, mb)
    found = rule._distances.get(key)
    if found is None:
        ra, rb = _reach(rule, la, ma), _reach(rule, lb, mb)
        shared = bool(ra.lanes & rb.lanes)
        found = -math.inf if shared else _segments_distance(ra, rb) - ra.gap - rb.gap
        rule._distances[key] = found
    return found


def _lane_offsets(
    rule: PairRule, X: np.ndarray, lanes: list[str], rows: list[int]
) -> dict[int, float]:
    """Distance [m] of each snapshot row's centre to its own lane's centreline, in one
    array operation over every lane's segments (padded with its last segment)."""
    if not rows:
        return {}
    _segment_table(rule)
    which = [rule._segments["index"][lanes[r]] for r in rows]
    a, b = rule._segments["starts"][which], rule._segments["ends"][which]
    pts = X[rows, :2][:, None, :]
    seg = b - a
    sq = np.maximum(np.einsum("rij,rij->ri", seg, seg), 1e-12)
    u = np.clip(np.einsum("rij,rij->ri", pts - a, seg) / sq, 0.0, 1.0)
    foot = a + u[..., None] * seg
    d = np.hypot(foot[..., 0] - pts[..., 0], foot[..., 1] - pts[..., 1]).min(axis=1)
    return dict(zip(rows, d.tolist(), strict=True))


def _segment_table(rule: PairRule) -> None:
    """Every lane's segments, padded with its last one, on the rule (built once)."""
    if not rule._segments:
        table = rule.lanes.lanes
        n = max(info.shape.shape[0] - 1 for info in table.values())
        index = {k: i for i, k in enumerate(table)}
        starts = np.empty((len(index), n, 2))
        ends = np.empty((len(index), n, 2))
        for k, i in index.items():
            sh = table[k].shape
            m = sh.shape[0] - 1
            starts[i, :m], ends[i, :m] = sh[:-1], sh[1:]
            starts[i, m:], ends[i, m:] = sh[-2], sh[-1]
        rule._segments.update(index=index, starts=starts, ends=ends)


def beside_rows_python(
    rule: PairRule,
    egos: list[int],
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    offset: int,
) -> np.ndarray:
    """The filter's beside table (P, 6) for the egos of one fleet step: bit for bit
    :func:`beside_rows_reference` (same parameters), at a fraction of its cost; the
    Python reference of the compiled :func:`beside_rows` (which repeats it operation for
    operation).

    * the candidate pairs of every ego in one array operation (the same elementwise
      arithmetic as the reference, so the same pairs);
    * a pair on one lane (following) or with a lane outside the table (unclassified) is
      not beside: no paths;
    * a pair whose paths ahead cannot come within the rule's corridor width plus
      :data:`EXACT_MARGIN` is beside without its paths: :func:`_apart` bounds the paths'
      distance from the lanes and movements alone, less each centre's distance to its
      own lane (a path's points lie on the lanes it reaches, or at the centre; the
      vehicle's own point is within that distance of its lane);
    * every other pair is related exactly (:func:`cosim.safety.rule.relate`, each
      vehicle's paths ahead computed once).
    """
    M = X.shape[0]
    if M == 0:
        return np.zeros((0, N_COLUMNS))
    p = rule.params
    d0 = p.d_min + rule.margin
    slots = np.array([q for q, e in enumerate(egos) if e >= 0], dtype=np.int64)
    if slots.size == 0:
        return np.zeros((0, N_COLUMNS))
    E = np.array([egos[q] for q in slots], dtype=np.int64)
    vx, vy = X[:, 3] * np.cos(X[:, 2]), X[:, 3] * np.sin(X[:, 2])
    dx, dy = X[None, :, 0] - X[E, 0][:, None], X[None, :, 1] - X[E, 1][:, None]
    d = np.maximum(np.hypot(dx, dy), 1e-9)
    rdot = ((vx[None, :] - vx[E][:, None]) * dx + (vy[None, :] - vy[E][:, None]) * dy) / d
    z = np.maximum(d - d0 + rule.barrier_offset, 0.0)
    a2 = 2.0 * rule.braking_decel
    h1 = rdot + np.sqrt(a2 * z) - math.sqrt(a2 * rule.barrier_offset)
    near = relevant(d, rdot, h1, rule)
    near[np.arange(E.size), E] = False
    known = rule.lanes.lanes
    paths: dict[int, list[Branch] | None] = {}
    vehicles: dict[int, Vehicle] = {}

    def vehicle(r: int) -> Vehicle:
        v = vehicles.get(r)
        if v is None:
            v = Vehicle(
                lanes[r], movements[r], float(X[r, 0]), float(X[r, 1]), float(X[r, 2]),
                float(X[r, 3]), float(sizes[r, 0]), float(sizes[r, 1]),
            )  # fmt: skip
            vehicles[r] = v
            paths[r] = paths_ahead(rule.lanes, v, p.look_ahead)
        return v

    candidates: list[tuple[int, int, int, float, float]] = []
    apart: set[int] = set()
    for k, col in zip(*np.nonzero(near), strict=True):
        q, e, j = int(slots[k]), int(E[k]), int(col)
        la, lb = lanes[e], lanes[j]
        if la == lb or la not in known or lb not in known:
            continue
        threshold = 0.5 * (float(sizes[e, 1]) + float(sizes[j, 1])) + p.lateral_clearance
        bound = _apart(rule, la, movements[e], lb, movements[j])
        candidates.append((q, e, j, threshold, bound))
        if bound > threshold + EXACT_MARGIN:
            apart.update((e, j))
    offsets = _lane_offsets(rule, X, lanes, sorted(apart))
    rows: list[tuple[float, ...]] = []
    for q, e, j, threshold, bound in candidates:
        if bound <= threshold + EXACT_MARGIN or (
            bound - offsets[e] - offsets[j] <= threshold + EXACT_MARGIN
        ):
            rel = relate(rule.lanes, vehicle(e), vehicle(j), p, (paths[e], paths[j]))
            if rel.kind != "beside":
                continue
        rows.append(_beside_row(q, e, j, offset, X, sizes, p.lateral_clearance, rule.margin))
    if not rows:
        return np.zeros((0, N_COLUMNS))
    return np.array(rows, dtype=np.float64)


class _Keys:
    """The compiled path's view of the lane table, grown as keys appear: every lane's
    index (-1: not in the table), every (lane, movement) seen its index, and
    ``bounds[a, b]`` the :func:`_apart` bound of keys a and b (NaN until asked for)."""

    def __init__(self, rule: PairRule) -> None:
        self.lane = {k: i for i, k in enumerate(rule.lanes.lanes)}
        self.key: dict[tuple[str, str], int] = {}
        self.names: list[tuple[str, str]] = []
        self.bounds = np.full((0, 0), np.nan)
        # the last step's lanes and movements with their lane and key indices
        self._last: tuple[list[str], list[str], np.ndarray, np.ndarray] | None = None

    def indices(self, lanes: list[str], movements: list[str]) -> tuple[np.ndarray, np.ndarray]:
        """(M,) lane index (-1: not in the table) and (M,) key index (:meth:`keys_of`) of
        every row; the last call's arrays again while the rows' lanes and movements are
        the same (no key is then new: the table and its bounds are as they were). The
        arrays are only read (the compiled calls take them writable: a read-only array
        is another numba type, compiled anew)."""
        last = self._last
        if last is not None and last[0] == lanes and last[1] == movements:
            return last[2], last[3]
        lane_ix = np.array([self.lane.get(k, -1) for k in lanes], dtype=np.int64)
        key = self.keys_of(lanes, movements)
        self._last = (list(lanes), list(movements), lane_ix, key)
        return lane_ix, key

    def keys_of(self, lanes: list[str], movements: list[str]) -> np.ndarray:
        """(M,) key index of every row (new keys get the next index; the bounds grow)."""
        key, out = self.key, []
        for pair in zip(lanes, movements, strict=True):
            k = key.get(pair)
            if k is None:
                k = key[pair] = len(self.names)
                self.names.append(pair)
            out.append(k)
        n = len(self.names)
        if n > self.bounds.shape[0]:
            grown = np.full((2 * n, 2 * n), np.nan)
            m = self.bounds.shape[0]
            grown[:m, :m] = self.bounds
            self.bounds = grown
        return np.array(out, dtype=np.int64)

    def fill(self, rule: PairRule, a: np.ndarray, b: np.ndarray) -> None:
        """The bounds of the key pairs ``(a[i], b[i])`` (:func:`_apart`)."""
        for ka, kb in set(zip(a.tolist(), b.tolist(), strict=True)):
            (la, ma), (lb, mb) = self.names[ka], self.names[kb]
            self.bounds[ka, kb] = _apart(rule, la, ma, lb, mb)


def _keys(rule: PairRule) -> _Keys:
    found = rule._keys.get("keys")
    if found is None:
        found = rule._keys["keys"] = _Keys(rule)
    return found


def beside_rows(
    rule: PairRule,
    egos: list[int],
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    offset: int,
) -> np.ndarray:
    """The filter's beside table (P, 6) for the egos of one fleet step, the pair
    enumeration and the rows compiled (:mod:`cosim.control.pair_kernel`): bit for bit
    :func:`beside_rows_python` and :func:`beside_rows_reference` (same parameters;
    ``tests/cosim/test_pair_kernel.py``).

    Left in Python: each row's lane and (lane, movement) index (one dictionary look-up
    per row) and the bound of a pair of keys not met before. The pairs whose paths may
    come within the corridor are related exactly, in one compiled call
    (:func:`_exact_beside`: :func:`cosim.control.rule_kernel.relate_arrays`, the rule's
    :func:`cosim.safety.rule.relate` operation for operation).
    """
    M = X.shape[0]
    if M == 0:
        return np.zeros((0, N_COLUMNS))
    egos_a = np.asarray(egos, dtype=np.int64)
    slots = (egos_a >= 0).nonzero()[0].astype(np.int64)  # np.flatnonzero's, at less cost
    if slots.size == 0:
        return np.zeros((0, N_COLUMNS))
    E = egos_a[slots]
    p = rule.params
    d0 = p.d_min + rule.margin
    table = _keys(rule)
    lane_ix, key = table.indices(lanes, movements)
    X = np.ascontiguousarray(X, dtype=np.float64)
    sizes = np.ascontiguousarray(sizes, dtype=np.float64)
    vx, vy = X[:, 3] * np.cos(X[:, 2]), X[:, 3] * np.sin(X[:, 2])
    widths = np.ascontiguousarray(sizes[:, 1])
    out = np.empty((E.size * M, 4), dtype=np.int64)
    thresholds = np.empty(E.size * M)

    def enumerate_pairs() -> int:
        return pair_kernel.candidates(
            X, vx, vy, E, slots, lane_ix, key, table.bounds, widths, d0, rule.barrier_offset,
            rule.braking_decel, RELEVANCE_BUFFER, H1_RELEVANT, p.lateral_clearance,
            EXACT_MARGIN, out, thresholds,
        )  # fmt: skip

    P = enumerate_pairs()
    missing = out[:P, 3] == pair_kernel.MISSING
    # (np.count_nonzero, not ndarray.any: a reduction through numpy's Python layer)
    if np.count_nonzero(missing):  # keys met for the first time: their bounds, then once more
        e, j = out[:P, 1][missing], out[:P, 2][missing]
        table.fill(rule, key[e], key[j])
        P = enumerate_pairs()
    if P == 0:
        return np.zeros((0, N_COLUMNS))
    pairs = out[:P]
    _segment_table(rule)
    rows = np.empty((P, N_COLUMNS))
    exact = np.empty(P, dtype=np.bool_)
    pair_kernel.rows_of(
        X, sizes, pairs, thresholds, table.bounds, key, lane_ix, rule._segments["starts"],
        rule._segments["ends"], offset, p.lateral_clearance, rule.margin, EXACT_MARGIN,
        LATERAL_REACH, TURNING_YAW_RATE, PARALLEL_SIN, rows, exact,
    )  # fmt: skip
    keep = ~exact
    if np.count_nonzero(exact):
        keep[exact] = _exact_beside(rule, pairs[exact, 1:3], X, lanes, movements, sizes, lane_ix)
    if not np.count_nonzero(keep):
        return np.zeros((0, N_COLUMNS))
    return rows[keep]


def crossing_pairs(
    rule: PairRule,
    egos: list[int],
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    offset: int,
    automated: np.ndarray,
    radius: float,
    heading_tol: float,
) -> np.ndarray:
    """The filter's crossing table (C, 2) for the egos of one fleet step: the pairs
    ``(q, offset + r)`` (ego slot q, snapshot row r) that the rule relates as crossing, and
    the merges whose leader has not entered the junction
    (:func:`_merge_before_the_leader_enters`), sorted by q then r
    (:func:`cbf.safety_filter.crossing_table`).

    Only the pairs that can get a backup row in the step's substeps are related: both
    ``automated`` (the vehicle type: a vehicle flagged in the fallback keeps its pairs),
    centres within ``radius`` (the filter's sensing radius; at most twice the rule's
    look-ahead plus its corridor, beyond which it never relates a pair as crossing) plus
    :data:`CROSSING_REACH_SLACK`, and headings outside the cone's gates by at least
    ``heading_tol - CROSSING_HEADING_SLACK`` (the filter's test, widened by what a step
    can turn). The rest keep h1 whatever the substeps' headings, which is the filter's
    row without the option (docs/safety_filter.md, "The backup barrier of a crossing
    pair": which pairs).
    """
    egos_a = np.asarray(egos, dtype=np.int64)
    M = X.shape[0]
    if M == 0 or not np.any(egos_a >= 0):
        return np.zeros((0, 2), dtype=np.int64)
    coop = np.asarray(automated, dtype=bool)
    sin_gate = math.sin(max(heading_tol - CROSSING_HEADING_SLACK, 0.0))
    # the rule relates a pair as crossing only where both paths ahead (look_ahead each)
    # come within the corridor of each other: never farther apart than this
    corridor = float(np.max(sizes[:, 1])) + rule.params.lateral_clearance
    reach = min(radius, 2.0 * rule.params.look_ahead + corridor) + CROSSING_REACH_SLACK
    slots_a = np.flatnonzero((egos_a >= 0) & coop[np.maximum(egos_a, 0)])
    if slots_a.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    E = egos_a[slots_a]
    d = np.hypot(X[None, :, 0] - X[E, None, 0], X[None, :, 1] - X[E, None, 1])
    dpsi = X[E, None, 2] - X[None, :, 2]
    sin_d = np.abs(np.sin(dpsi))
    opposing = (np.cos(dpsi) < 0.0) & (
        sin_d <= math.sin(CONE_OPPOSING_TOL - CROSSING_HEADING_SLACK)
    )
    near = (d < reach) & coop[None, :] & (sin_d > sin_gate) & ~opposing
    near[np.arange(E.size), E] = False
    k, r_all = np.nonzero(near)  # row-major: by slot, then by row
    q_all = slots_a[k]
    if q_all.size == 0:
        return np.zeros((0, 2), dtype=np.int64)
    lane_ix = _keys(rule).indices(lanes, movements)[0]
    pairs = np.column_stack([egos_a[q_all], r_all])
    kinds, leaders = _relation_kinds(rule, pairs, X, lanes, movements, sizes, lane_ix)
    keep = (kinds == rule_kernel.CROSSING) | (
        (kinds == rule_kernel.FOLLOWING)
        & _merge_before_the_leader_enters(pairs, leaders, lanes, movements)
    )
    return np.ascontiguousarray(np.column_stack([q_all[keep], offset + r_all[keep]]))


def _merge_before_the_leader_enters(
    pairs: np.ndarray, leaders: np.ndarray, lanes: list[str], movements: list[str]
) -> np.ndarray:
    """Per pair ``(a, b)`` of snapshot rows that the rule relates as following: whether it
    is a merge (movements from different incoming lanes onto one outgoing lane) whose
    leader (the one nearer the common lane) is still on its incoming lane. Such a pair is
    a crossing of two approaches until the leader enters the junction: the backup
    barrier's roles hold (a vehicle waiting at the line is passed by one that arrives
    first), where h1 would brake the arriving one for the waiting one it passes. Once the
    leader is inside the junction (or on the common lane) the other can only follow it:
    h1 (a leader inside the junction is never held for the cars merging behind it).
    """
    out = np.zeros(pairs.shape[0], dtype=bool)
    for k, ((a, b), lead) in enumerate(zip(pairs.tolist(), leaders.tolist(), strict=True)):
        ma, mb = movements[a], movements[b]
        if lead not in (0, 1) or ">" not in ma or ">" not in mb:
            continue
        in_a, out_a = ma.split(">", 1)
        in_b, out_b = mb.split(">", 1)
        if out_a != out_b or in_a == in_b:
            continue
        leader = a if lead == 0 else b
        out[k] = lanes[leader] == (in_a if lead == 0 else in_b)
    return out


def warm(rule: PairRule) -> None:
    """Build the rule's lane arrays and load the compiled relation from numba's cache.

    Both would otherwise happen inside the step of the first pair a fleet relates exactly
    (tests/cosim/test_fleet_warm_up.py has the run that showed it).
    """
    tables = _tables(rule)
    if not tables.index:
        return
    lane = next(iter(tables.index))
    route, rlen = rule_kernel.routes_of(tables, [(lane, ""), (lane, "")])
    X4 = np.array([[0.0, 0.0, 0.0, 1.8], [1.0, 0.0, 0.0, 1.8]])
    ix = np.full(2, tables.index[lane], dtype=np.int64)
    pairs = np.array([[0, 1]], dtype=np.int64)
    rule_kernel.relate_arrays(tables, X4, ix, route, rlen, pairs, rule.params, _no_vehicle)


def _no_vehicle(i: int) -> Vehicle:
    raise AssertionError("warm: finite rows never ask for a Vehicle")


def _tables(rule: PairRule) -> rule_kernel.RuleTables:
    found = rule._keys.get("tables")
    if found is None:
        found = rule._keys["tables"] = rule_kernel.RuleTables.of(rule.lanes)
    return found


def _exact_beside(
    rule: PairRule,
    pairs: np.ndarray,
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    lane_ix: np.ndarray,
) -> np.ndarray:
    """Whether the rule relates each snapshot pair ``(e, j)`` of ``pairs`` (n, 2) beside,
    all in one compiled call (each row's paths ahead once)."""
    kinds, _ = _relation_kinds(rule, pairs, X, lanes, movements, sizes, lane_ix)
    return kinds == rule_kernel.BESIDE


def _relation_kinds(
    rule: PairRule,
    pairs: np.ndarray,
    X: np.ndarray,
    lanes: list[str],
    movements: list[str],
    sizes: np.ndarray,
    lane_ix: np.ndarray,
) -> tuple[np.ndarray, np.ndarray]:
    """The rule's relation (:data:`cosim.control.rule_kernel.KINDS` index) of each snapshot
    pair ``(e, j)`` of ``pairs`` (n, 2) and its leader (0: e, 1: j, -1: none), all in one
    compiled call."""
    rows, inverse = np.unique(pairs, return_inverse=True)
    tables = _tables(rule)
    route, rlen = rule_kernel.routes_of(tables, [(lanes[r], movements[r]) for r in rows.tolist()])
    X4 = np.empty((rows.shape[0], 4))
    X4[:, :3] = X[rows, :3]
    X4[:, 3] = sizes[rows, 1]

    def vehicle(i: int) -> Vehicle:
        r = int(rows[i])
        return Vehicle(
            lanes[r], movements[r], float(X[r, 0]), float(X[r, 1]), float(X[r, 2]),
            float(X[r, 3]), float(sizes[r, 0]), float(sizes[r, 1]),
        )  # fmt: skip

    kinds, leaders, _ = rule_kernel.relate_arrays(
        tables, X4, lane_ix[rows], route, rlen, inverse.reshape(-1, 2), rule.params, vehicle
    )
    return kinds, leaders
