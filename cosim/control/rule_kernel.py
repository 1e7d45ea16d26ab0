"""The relation rule of a batch of pairs in one compiled call.

:func:`relate_many` relates pairs of a snapshot as :func:`cosim.safety.rule.relate` does
(that numpy code stays the reference: the report judges runs with it), operation for
operation on the same float64 values, so every verdict, leader and right of way is the
reference's (``tests/cosim/test_rule_kernel.py``, random and recorded pairs). Each
vehicle's paths ahead are built once per call (:func:`cosim.safety.rule.paths_ahead`'s
depth-first walk, at most :data:`cosim.safety.rule.MAX_BRANCHES` branches).

What is repeated by hand because numba has no copy of it: Python's ``max``/``min`` (the
first argument unless the second is strictly larger/smaller), ``math.remainder``
(CPython's ``m_remainder``, exact), ``np.linspace`` (``i * step``, the last point the
stop), ``np.searchsorted(side="right")``, ``np.argmin`` (the first minimum). A row with
a non-finite centre, heading or width goes to the reference in Python (same verdict or
same error).

One difference, in ``leader`` only: two paths that reach two common lanes at the very
same ``max(d_a, d_b)`` (a zero-length lane) tie in the reference by the order of a Python
set of lane ids (string hashing); here the first lane along a's path wins.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
from numba import njit

from cosim.safety.lanes import LaneRelations
from cosim.safety.rule import MAX_BRANCHES, PairRelation, RuleParams, Vehicle, relate

__all__ = ["KINDS", "RuleTables", "relate_arrays", "relate_many", "relations_of", "routes_of"]

FOLLOWING, CROSSING, BESIDE, UNCLASSIFIED = 0, 1, 2, 3
KINDS = ("following", "crossing", "beside", "unclassified")
TAU = 2.0 * math.pi  # math.tau
# m: _near skips a (point, segment) whose boxes are farther apart than the threshold plus
# this; the distances it would compute are within 1e-12 m of the true ones at the
# network's coordinates, so no verdict of the reference is skipped
PRUNE_SLACK = 1e-6
CHUNK = 8  # points per box in _near


@dataclass(frozen=True)
class RuleTables:
    """The lane table as arrays (built once per table, :meth:`of`): lane ``index``;
    ``shape`` (L, N, 2) and ``cum`` (L, N) padded with the last vertex, ``npts`` (L,);
    ``length`` (L,) (:attr:`LaneInfo.length`); ``nxt`` (L, K) successors, ``nnext`` (L,);
    ``internal`` (L,); ``yields`` (L, L); ``routes``: (lane, movement) -> the movement's
    lanes after ``lane`` as indices (empty: none), as :func:`paths_ahead` takes them."""

    lanes: LaneRelations
    index: dict[str, int]
    shape: np.ndarray
    cum: np.ndarray
    npts: np.ndarray
    length: np.ndarray
    nxt: np.ndarray
    nnext: np.ndarray
    internal: np.ndarray
    yields: np.ndarray
    routes: dict[tuple[str, str], np.ndarray]

    @classmethod
    def of(cls, lanes: LaneRelations) -> RuleTables:
        index = {k: i for i, k in enumerate(lanes.lanes)}
        infos = list(lanes.lanes.values())
        L = len(infos)
        N = max(info.shape.shape[0] for info in infos)
        K = max([1] + [len(info.next) for info in infos])
        shape = np.empty((L, N, 2))
        cum = np.empty((L, N))
        npts = np.empty(L, dtype=np.int64)
        length = np.empty(L)
        nxt = np.full((L, K), -1, dtype=np.int64)
        nnext = np.empty(L, dtype=np.int64)
        internal = np.empty(L, dtype=np.bool_)
        for i, info in enumerate(infos):
            n = info.shape.shape[0]
            shape[i, :n], shape[i, n:] = info.shape, info.shape[-1]
            cum[i, :n], cum[i, n:] = info.cumulative, info.cumulative[-1]
            npts[i], length[i] = n, info.length
            nxt[i, : len(info.next)] = [index[k] for k in info.next]
            nnext[i] = len(info.next)
            internal[i] = info.internal
        yields = np.zeros((L, L), dtype=np.bool_)
        for a, b in lanes.yields:
            if a in index and b in index:
                yields[index[a], index[b]] = True
        return cls(lanes, index, shape, cum, npts, length, nxt, nnext, internal, yields, {})

    def route(self, lane: str, movement: str) -> np.ndarray:
        """The movement's lanes after ``lane`` (:func:`paths_ahead`'s ``route``), cached."""
        key = (lane, movement)
        found = self.routes.get(key)
        if found is None:
            chain = self.lanes.chain(movement) if movement else None
            left = chain[chain.index(lane) + 1 :] if chain and lane in chain else ()
            found = np.array([self.index.get(k, -1) for k in left], dtype=np.int64)
            self.routes[key] = found
        return found


def relate_many(
    tables: RuleTables,
    vehicles: list[Vehicle],
    pairs: np.ndarray,
    params: RuleParams,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`cosim.safety.rule.relate` of each pair ``(a, b)`` (P, 2) of indices into
    ``vehicles``: (kind codes into :data:`KINDS`, leader, gives_way), each (P,) int64."""
    pairs = np.ascontiguousarray(pairs, dtype=np.int64).reshape(-1, 2)
    X = np.array([(v.x, v.y, v.psi, v.width) for v in vehicles], dtype=np.float64)
    X = X.reshape(len(vehicles), 4)
    lane = np.array([tables.index.get(v.lane, -1) for v in vehicles], dtype=np.int64)
    route, rlen = routes_of(tables, [(v.lane, v.movement) for v in vehicles])
    return relate_arrays(tables, X, lane, route, rlen, pairs, params, vehicles.__getitem__)


def routes_of(tables: RuleTables, keys: list[tuple[str, str]]) -> tuple[np.ndarray, np.ndarray]:
    """The (M, R) padded routes and (M,) their lengths of rows with ``(lane, movement)``."""
    routes = [tables.route(lane, movement) for lane, movement in keys]
    R = max([1] + [r.shape[0] for r in routes])
    route = np.full((len(routes), R), -1, dtype=np.int64)
    rlen = np.empty(len(routes), dtype=np.int64)
    for r, found in enumerate(routes):
        route[r, : found.shape[0]] = found
        rlen[r] = found.shape[0]
    return route, rlen


def relate_arrays(
    tables: RuleTables,
    X: np.ndarray,
    lane: np.ndarray,
    route: np.ndarray,
    rlen: np.ndarray,
    pairs: np.ndarray,
    params: RuleParams,
    vehicle: Callable[[int], Vehicle],
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """:func:`relate_many` on arrays: ``X`` (M, 4) centre x, y, heading, width of each
    row; ``lane`` (M,) its index in ``tables.index`` (-1: not in the table); ``route``,
    ``rlen`` (:func:`routes_of`); ``vehicle(r)`` row r as a :class:`Vehicle`, asked for
    only for a pair with a non-finite row (related by the reference)."""
    P = pairs.shape[0]
    kinds = np.empty(P, dtype=np.int64)
    leaders = np.empty(P, dtype=np.int64)
    gives = np.empty(P, dtype=np.int64)
    finite = np.isfinite(X).all(axis=1)
    ok = finite[pairs[:, 0]] & finite[pairs[:, 1]] if P else np.zeros(0, dtype=np.bool_)
    if ok.any():
        _relate_kernel(
            X, lane, route, rlen, pairs, ok, tables.shape, tables.cum, tables.npts,
            tables.length, tables.nxt, tables.nnext, tables.internal, tables.yields,
            params.look_ahead, params.lateral_clearance, params.parallel_heading,
            params.sample_spacing, MAX_BRANCHES, kinds, leaders, gives,
        )  # fmt: skip
    for i in np.flatnonzero(~ok).tolist():  # non-finite: the reference's verdict or error
        a, b = int(pairs[i, 0]), int(pairs[i, 1])
        rel = relate(tables.lanes, vehicle(a), vehicle(b), params)
        kinds[i], leaders[i], gives[i] = KINDS.index(rel.kind), rel.leader, rel.gives_way
    return kinds, leaders, gives


def relations_of(
    tables: RuleTables, vehicles: list[Vehicle], pairs: np.ndarray, params: RuleParams
) -> list[PairRelation]:
    """:func:`relate_many` as the reference's :class:`PairRelation` list."""
    kinds, leaders, gives = relate_many(tables, vehicles, pairs, params)
    return [
        PairRelation(KINDS[k], int(ld), int(g))
        for k, ld, g in zip(kinds.tolist(), leaders.tolist(), gives.tolist(), strict=True)
    ]


@njit(cache=True, inline="always")
def _py_max(a: float, b: float) -> float:
    return b if b > a else a


@njit(cache=True, inline="always")
def _py_min(a: float, b: float) -> float:
    return b if b < a else a


@njit(cache=True, inline="always")
def _clip01(u: float) -> float:
    """``np.clip(u, 0, 1)`` of a finite u (``np.minimum(np.maximum(u, 0), 1)``)."""
    u = u if u >= 0.0 else 0.0
    return u if u <= 1.0 else 1.0


@njit(cache=True)
def _remainder(x: float, y: float) -> float:
    """``math.remainder`` of finite x, y != 0 (CPython's m_remainder)."""
    absx, absy = abs(x), abs(y)
    m = np.fmod(absx, absy)
    c = absy - m
    if m < c:
        r = m
    elif m > c:
        r = -c
    else:
        r = m - 2.0 * np.fmod(0.5 * (absx - m), absy)
    return math.copysign(1.0, x) * r


@njit(cache=True)
def _project(sx, sy, cum, n, px, py):
    """``rule._project`` of the polyline ``(sx, sy)[:n]``: (arc length, distance)."""
    best_i = 0
    best_d = 0.0
    best_u = 0.0
    best_sq = 0.0
    for i in range(n - 1):
        gx = sx[i + 1] - sx[i]
        gy = sy[i + 1] - sy[i]
        sq = gx * gx + gy * gy
        sq = sq if sq >= 1e-12 else 1e-12
        u = _clip01(((px - sx[i]) * gx + (py - sy[i]) * gy) / sq)
        d = np.hypot(sx[i] + u * gx - px, sy[i] + u * gy - py)
        if i == 0 or d < best_d:
            best_i, best_d, best_u, best_sq = i, d, u, sq
    return cum[best_i] + best_u * math.sqrt(best_sq), best_d


@njit(cache=True)
def _grow(a, n):
    if n <= a.shape[0]:
        return a
    b = np.empty(max(n, 2 * a.shape[0]), dtype=a.dtype)
    b[: a.shape[0]] = a
    return b


@njit(cache=True)
def _paths(r, X, lane, route, rlen, shape, cum, npts, length, nxt, nnext, look_ahead,
           max_branches, bl, bs, bx, by, nb, b_lo, b_hi, p_lo, p_hi, nl, npt):  # fmt: skip
    """Vehicle ``r``'s paths ahead into the flat buffers: branch k's lanes and start
    distances ``bl[b_lo[r, k]:b_hi[r, k]]``, ``bs[...]``, its points ``bx``, ``by``
    ``[p_lo[r, k]:p_hi[r, k]]``; ``nl``, ``npt`` the buffers' fill; returns the buffers
    (grown) and the fills."""
    own = lane[r]
    n_own = npts[own]
    s, _ = _project(shape[own, :, 0], shape[own, :, 1], cum[own], n_own, X[r, 0], X[r, 1])
    cap = 64
    node_lane = np.empty(cap, dtype=np.int64)
    node_start = np.empty(cap)
    node_parent = np.empty(cap, dtype=np.int64)
    node_pos = np.empty(cap, dtype=np.int64)
    node_depth = np.empty(cap, dtype=np.int64)
    stack = np.empty(cap, dtype=np.int64)
    node_lane[0], node_start[0], node_parent[0], node_pos[0], node_depth[0] = own, -s, -1, 0, 1
    nodes = 1
    top = 1
    stack[0] = 0
    chain = np.empty(8, dtype=np.int64)
    kids = np.empty(nxt.shape[1], dtype=np.int64)
    count = 0
    while top > 0 and count < max_branches:
        top -= 1
        node = stack[top]
        lid = node_lane[node]
        start = node_start[node]
        end = start + length[lid]
        pos = node_pos[node]
        depth = node_depth[node]
        chain = _grow(chain, depth)
        k = node
        for i in range(depth - 1, -1, -1):
            chain[i] = k
            k = node_parent[k]
        nk = 0
        follows = pos < rlen[r]
        for i in range(nnext[lid]):
            cand = nxt[lid, i]
            if follows and cand != route[r, pos]:
                continue
            seen = False
            for c in range(depth):
                if node_lane[chain[c]] == cand:
                    seen = True
                    break
            if not seen:
                kids[nk] = cand
                nk += 1
        if end >= look_ahead or nk == 0:
            b_lo[r, count] = nl
            bl = _grow(bl, nl + depth)
            bs = _grow(bs, nl + depth)
            p_lo[r, count] = npt
            for c in range(depth):
                ci = chain[c]
                li, st = node_lane[ci], node_start[ci]
                bl[nl], bs[nl] = li, st
                nl += 1
                s0 = _py_max(0.0, -st)
                s1 = _py_min(length[li], look_ahead - st)
                if s1 > s0:
                    n = npts[li]
                    cl = cum[li]
                    m = 2
                    for i in range(n):
                        if cl[i] > s0 and cl[i] < s1:
                            m += 1
                    xs = np.empty(m)
                    xs[0] = s0
                    m = 1
                    for i in range(n):
                        if cl[i] > s0 and cl[i] < s1:
                            xs[m] = cl[i]
                            m += 1
                    xs[m] = s1
                    px = np.interp(xs, cl[:n], shape[li, :n, 0])
                    py = np.interp(xs, cl[:n], shape[li, :n, 1])
                    first = 0 if npt == p_lo[r, count] else 1
                    bx = _grow(bx, npt + xs.shape[0])
                    by = _grow(by, npt + xs.shape[0])
                    for i in range(first, xs.shape[0]):
                        bx[npt], by[npt] = px[i], py[i]
                        npt += 1
            if npt == p_lo[r, count]:
                bx = _grow(bx, npt + 1)
                by = _grow(by, npt + 1)
                bx[npt], by[npt] = X[r, 0], X[r, 1]
                npt += 1
            b_hi[r, count] = nl
            p_hi[r, count] = npt
            count += 1
            continue
        child_pos = pos + 1 if follows else pos
        for i in range(nk - 1, -1, -1):
            if nodes == node_lane.shape[0]:
                node_lane = _grow(node_lane, nodes + 1)
                node_start = _grow(node_start, nodes + 1)
                node_parent = _grow(node_parent, nodes + 1)
                node_pos = _grow(node_pos, nodes + 1)
                node_depth = _grow(node_depth, nodes + 1)
            node_lane[nodes], node_start[nodes], node_parent[nodes] = kids[i], end, node
            node_pos[nodes], node_depth[nodes] = child_pos, depth + 1
            stack = _grow(stack, top + 1)
            stack[top] = nodes
            top += 1
            nodes += 1
    nb[r] = count
    return bl, bs, bx, by, nl, npt


@njit(cache=True)
def _cumulative(x, y):
    n = x.shape[0]
    c = np.empty(n)
    c[0] = 0.0
    acc = 0.0
    for i in range(n - 1):
        acc = acc + np.hypot(x[i + 1] - x[i], y[i + 1] - y[i])
        c[i + 1] = acc
    return c


@njit(cache=True)
def _in_corridor(x, y, ox, oy, opsi, threshold, tol):
    """``rule._in_corridor`` of the branch ``(x, y)`` and the centre/heading of o."""
    n = x.shape[0]
    if n < 2:
        return False
    cum = _cumulative(x, y)
    s, d = _project(x, y, cum, n, ox, oy)
    if d >= threshold or s <= 0.0:
        return False
    i = 0
    while i < n and cum[i] <= s:
        i += 1
    i = min(i - 1, n - 2)
    tx = x[i + 1] - x[i]
    ty = y[i + 1] - y[i]
    return abs(_remainder(opsi - math.atan2(ty, tx), TAU)) <= tol


@njit(cache=True)
def _resample(x, y, spacing):
    """``rule._resample``: (xs, ys)."""
    n = x.shape[0]
    if n < 2:
        return x.copy(), y.copy()
    cum = _cumulative(x, y)
    stop = cum[n - 1]
    num = max(2, math.ceil(stop / spacing) + 1)
    div = num - 1
    step = stop / div
    xs = np.empty(num)
    for i in range(num):
        xs[i] = (float(i) / div * stop if step == 0.0 else float(i) * step) + 0.0
    xs[num - 1] = stop
    return np.interp(xs, cum, x), np.interp(xs, cum, y)


@njit(cache=True)
def _near(qx, qy, x, y, threshold):
    """``rule._near``: whether a point ``(qx, qy)`` is closer than threshold to ``(x, y)``."""
    n = x.shape[0]
    k = qx.shape[0]
    if n < 2:
        for i in range(k):  # noqa: SIM110 (no generators in numba)
            if np.hypot(qx[i] - x[0], qy[i] - y[0]) < threshold:
                return True
        return False
    lox, hix, loy, hiy = x[0], x[0], y[0], y[0]
    for i in range(1, n):
        lox = x[i] if x[i] < lox else lox
        hix = x[i] if x[i] > hix else hix
        loy = y[i] if y[i] < loy else loy
        hiy = y[i] if y[i] > hiy else hiy
    lox, hix, loy, hiy = lox - threshold, hix + threshold, loy - threshold, hiy + threshold
    inside = np.empty(k, dtype=np.bool_)
    for p in range(k):
        px, py = qx[p], qy[p]
        inside[p] = px >= lox and px <= hix and py >= loy and py <= hiy
    # the points in runs of CHUNK, each run's box: a segment's box is tested against the
    # runs' first
    nc = (k + CHUNK - 1) // CHUNK
    box = np.empty((nc, 4))
    for c in range(nc):
        bx0, bx1, by0, by1 = np.inf, -np.inf, np.inf, -np.inf
        for p in range(c * CHUNK, min(k, (c + 1) * CHUNK)):
            if inside[p]:
                bx0, bx1 = min(bx0, qx[p]), max(bx1, qx[p])
                by0, by1 = min(by0, qy[p]), max(by1, qy[p])
        box[c, 0], box[c, 1], box[c, 2], box[c, 3] = bx0, bx1, by0, by1
    reach = threshold + PRUNE_SLACK
    for i in range(n - 1):
        # a point outside the segment's box grown by threshold + PRUNE_SLACK is farther
        # than that from it: its computed distance is not below the threshold
        x0, x1 = (x[i], x[i + 1]) if x[i] <= x[i + 1] else (x[i + 1], x[i])
        y0, y1 = (y[i], y[i + 1]) if y[i] <= y[i + 1] else (y[i + 1], y[i])
        x0, x1, y0, y1 = x0 - reach, x1 + reach, y0 - reach, y1 + reach
        gx = x[i + 1] - x[i]
        gy = y[i + 1] - y[i]
        sq = gx * gx + gy * gy
        sq = sq if sq >= 1e-12 else 1e-12
        for c in range(nc):
            if box[c, 1] < x0 or box[c, 0] > x1 or box[c, 3] < y0 or box[c, 2] > y1:
                continue
            for p in range(c * CHUNK, min(k, (c + 1) * CHUNK)):
                px, py = qx[p], qy[p]
                if not inside[p] or px < x0 or px > x1 or py < y0 or py > y1:
                    continue
                u = _clip01(((px - x[i]) * gx + (py - y[i]) * gy) / sq)
                if np.hypot(x[i] + u * gx - px, y[i] + u * gy - py) < threshold:
                    return True
    return False


@njit(cache=True)
def _gives_way(bl, b_lo, b_hi, a, ka0, ka1, b, kb0, kb1, internal, yields):
    """``rule._gives_way`` over branches ``ka0:ka1`` of a and ``kb0:kb1`` of b."""
    a_yields = False
    b_yields = False
    for ka in range(ka0, ka1):
        for i in range(b_lo[a, ka], b_hi[a, ka]):
            x = bl[i]
            if not internal[x]:
                continue
            for kb in range(kb0, kb1):
                for j in range(b_lo[b, kb], b_hi[b, kb]):
                    y = bl[j]
                    if not internal[y]:
                        continue
                    a_yields = a_yields or yields[x, y]
                    b_yields = b_yields or yields[y, x]
    if a_yields == b_yields:
        return -1
    return 0 if a_yields else 1


@njit(cache=True)
def _on_path(bl, b_lo, b_hi, r, nbr, lid):
    for k in range(nbr):
        for i in range(b_lo[r, k], b_hi[r, k]):
            if bl[i] == lid:
                return True
    return False


@njit(cache=True)
def _relate_kernel(X, lane, route, rlen, pairs, ok, shape, cum, npts, length, nxt, nnext,
                   internal, yields, look_ahead, clearance, parallel, spacing, max_branches,
                   kinds, leaders, gives):  # fmt: skip
    """The relation of every pair with ``ok`` (module docstring) into kinds, leaders,
    gives: each vehicle's paths once, then ``rule.relate``'s tests in its order."""
    M = X.shape[0]
    nb = np.full(M, -1, dtype=np.int64)
    b_lo = np.empty((M, max_branches), dtype=np.int64)
    b_hi = np.empty((M, max_branches), dtype=np.int64)
    p_lo = np.empty((M, max_branches), dtype=np.int64)
    p_hi = np.empty((M, max_branches), dtype=np.int64)
    bl = np.empty(256, dtype=np.int64)
    bs = np.empty(256)
    bx = np.empty(1024)
    by = np.empty(1024)
    nl = 0
    npt = 0
    for p in range(pairs.shape[0]):
        if not ok[p]:
            continue
        a, b = pairs[p, 0], pairs[p, 1]
        leaders[p] = -1
        gives[p] = -1
        if lane[a] < 0 or lane[b] < 0:
            kinds[p] = UNCLASSIFIED
            continue
        for r in (a, b):
            if nb[r] < 0:
                bl, bs, bx, by, nl, npt = _paths(
                    r, X, lane, route, rlen, shape, cum, npts, length, nxt, nnext,
                    look_ahead, max_branches, bl, bs, bx, by, nb, b_lo, b_hi, p_lo, p_hi,
                    nl, npt,
                )  # fmt: skip
        na, nbb = nb[a], nb[b]
        la, lb = lane[a], lane[b]
        kinds[p] = FOLLOWING
        if la == lb:  # the first lane of a branch is the own lane, at -s
            sa, sb = -bs[b_lo[a, 0]], -bs[b_lo[b, 0]]
            leaders[p] = 0 if sa >= sb else 1
            continue
        if _on_path(bl, b_lo, b_hi, a, na, lb):
            leaders[p] = 1
            gives[p] = _gives_way(bl, b_lo, b_hi, a, 0, na, b, 0, nbb, internal, yields)
            continue
        if _on_path(bl, b_lo, b_hi, b, nbb, la):
            leaders[p] = 0
            gives[p] = _gives_way(bl, b_lo, b_hi, a, 0, na, b, 0, nbb, internal, yields)
            continue
        best = math.inf
        best_leader = -1
        for ka in range(na):
            for i in range(b_lo[a, ka], b_hi[a, ka]):
                for kb in range(nbb):
                    for j in range(b_lo[b, kb], b_hi[b, kb]):
                        if bl[i] != bl[j]:
                            continue
                        da, db = bs[i], bs[j]
                        m = _py_max(da, db)
                        if best_leader < 0 or m < best:
                            best = m
                            best_leader = 0 if da <= db else 1
        if best_leader >= 0:
            leaders[p] = best_leader
            gives[p] = _gives_way(bl, b_lo, b_hi, a, 0, na, b, 0, nbb, internal, yields)
            continue
        threshold = 0.5 * (X[a, 3] + X[b, 3]) + clearance
        hit = -1
        for k in range(na):
            lo, hi = p_lo[a, k], p_hi[a, k]
            if _in_corridor(bx[lo:hi], by[lo:hi], X[b, 0], X[b, 1], X[b, 2], threshold, parallel):
                hit = 1
                break
        if hit < 0:
            for k in range(nbb):
                lo, hi = p_lo[b, k], p_hi[b, k]
                if _in_corridor(
                    bx[lo:hi], by[lo:hi], X[a, 0], X[a, 1], X[a, 2], threshold, parallel
                ):
                    hit = 0
                    break
        if hit >= 0:
            leaders[p] = hit
            gives[p] = _gives_way(bl, b_lo, b_hi, a, 0, na, b, 0, nbb, internal, yields)
            continue
        kinds[p] = BESIDE
        for ka in range(na):
            qx, qy = _resample(
                bx[p_lo[a, ka] : p_hi[a, ka]], by[p_lo[a, ka] : p_hi[a, ka]], spacing
            )
            crossed = False
            for kb in range(nbb):
                lo, hi = p_lo[b, kb], p_hi[b, kb]
                if _near(qx, qy, bx[lo:hi], by[lo:hi], threshold):
                    kinds[p] = CROSSING
                    gives[p] = _gives_way(
                        bl, b_lo, b_hi, a, ka, ka + 1, b, kb, kb + 1, internal, yields
                    )
                    crossed = True
                    break
            if crossed:
                break
