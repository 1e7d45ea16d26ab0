"""The pair enumeration and the beside rows of one fleet step, compiled.

:func:`cosim.control.relations.beside_rows` calls these two functions; the Python
parts left between them are what needs the lane table's strings or the rule's
geometry: the bound of a (lane, movement) pair not seen before (once per pair of
keys in a run), each centre's distance to its lane (one array operation), and the
pairs related exactly (:func:`cosim.safety.rule.relate`, only those whose paths may
come within the corridor). The arithmetic is :func:`cosim.control.relations.
beside_rows_python`'s, operation for operation, so the tables are equal bit for bit
(``tests/cosim/test_pair_kernel.py``): ``np.maximum`` keeps a NaN and Python's ``max``
keeps its first argument unless the second is larger, which the helpers below repeat.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# outcome of a candidate pair (column 2 of candidates)
APART = 1  # beside by the lane bound alone (offsets still to check)
CLOSE = 0  # the lane bound is within the corridor: related exactly
MISSING = -1  # the bound of this pair of keys is not known yet (the caller fills it)
SCREEN_REL = 1.0 + 1.0e-9  # the far-pair screen's margins over rounding: relative,
SCREEN_ABS = 1.0e-6  # and absolute [m]


@njit(cache=True, inline="always")
def _np_maximum(a: float, b: float) -> float:
    """``np.maximum`` of two floats (a NaN wins)."""
    if math.isnan(a) or math.isnan(b):
        return a + b
    return a if a >= b else b


@njit(cache=True, inline="always")
def _np_minimum(a: float, b: float) -> float:
    """``np.minimum`` of two floats (a NaN wins)."""
    if math.isnan(a) or math.isnan(b):
        return a + b
    return a if a <= b else b


@njit(cache=True, inline="always")
def _py_max(a: float, b: float) -> float:
    """Python's ``max(a, b)``: ``a`` unless ``b > a``."""
    return b if b > a else a


@njit(cache=True)
def candidates(
    X, vx, vy, egos, slots, lane, key, bounds, widths, d0, offset_b, decel, buffer, h1_max,
    clearance, exact_margin, out, thresholds,
):  # fmt: skip
    """The related pairs of every ego that are on two different known lanes.

    ``X`` (M, 6) snapshot states, ``vx``, ``vy`` (M,) their velocities (numpy's cos and
    sin, computed by the caller); ``egos`` (E,) snapshot rows of the egos, ``slots``
    (E,) their fleet slots; ``lane`` (M,) a lane index (-1: not in the table), ``key``
    (M,) the (lane, movement) index into ``bounds`` (K, K) (NaN: not known yet);
    ``widths`` (M,). Writes ``out`` (E * M, 4) rows (slot, ego row, neighbour row,
    outcome) and ``thresholds`` (E * M,) ``w_e / 2 + w_j / 2 + clearance``, in the
    order of ``np.nonzero`` over (ego, neighbour); returns the number of rows. The
    outcome is :data:`APART` when ``bound > threshold + exact_margin``, :data:`MISSING`
    without a bound, else :data:`CLOSE`.
    """
    M = X.shape[0]
    a2 = 2.0 * decel
    floor = math.sqrt(a2 * offset_b)
    inside_d = d0 + offset_b
    reach0 = d0 + buffer
    # a pair farther apart than its reach with the whole relative speed closing fails
    # the reach test below (closing <= |v_j - v_e|): skipped before the hypot, the
    # square root and the division, with a margin over their rounding (a NaN is not
    # skipped here and fails below as before)
    screen = decel > 0.0 and math.isfinite(reach0)
    P = 0
    for k in range(egos.shape[0]):
        e = egos[k]
        xe, ye, vxe, vye = X[e, 0], X[e, 1], vx[e], vy[e]
        for j in range(M):
            if j == e:
                continue
            dx = X[j, 0] - xe
            dy = X[j, 1] - ye
            if screen:
                wx = vx[j] - vxe
                wy = vy[j] - vye
                far = (reach0 + (wx * wx + wy * wy) / a2) * SCREEN_REL + SCREEN_ABS
                if dx * dx + dy * dy > far * far:
                    continue
            d = _np_maximum(np.hypot(dx, dy), 1e-9)
            rdot = ((vx[j] - vxe) * dx + (vy[j] - vye) * dy) / d
            z = _np_maximum(d - d0 + offset_b, 0.0)
            h1 = rdot + np.sqrt(a2 * z) - floor
            closing = _np_maximum(-rdot, 0.0)
            if not ((h1 < h1_max) | (d < inside_d)) or not (
                d < reach0 + closing * closing / (2.0 * decel)
            ):
                continue
            la, lb = lane[e], lane[j]
            if la == lb or la < 0 or lb < 0:
                continue
            threshold = 0.5 * (widths[e] + widths[j]) + clearance
            bound = bounds[key[e], key[j]]
            out[P, 0] = slots[k]
            out[P, 1] = e
            out[P, 2] = j
            if math.isnan(bound):
                out[P, 3] = MISSING
            elif bound > threshold + exact_margin:
                out[P, 3] = APART
            else:
                out[P, 3] = CLOSE
            thresholds[P] = threshold
            P += 1
    return P


@njit(cache=True)
def lane_offset(X, r, lane, starts, ends):
    """Distance [m] of row ``r``'s centre to its own lane's centreline: the segments
    ``starts[lane[r]]`` -> ``ends[lane[r]]`` (padded with the last one), as
    :func:`cosim.control.relations._lane_offsets` computes it (NaN propagates)."""
    a, b = starts[lane[r]], ends[lane[r]]
    px, py = X[r, 0], X[r, 1]
    best = np.inf
    for i in range(a.shape[0]):
        sx = b[i, 0] - a[i, 0]
        sy = b[i, 1] - a[i, 1]
        sq = _np_maximum(sx * sx + sy * sy, 1e-12)
        u = ((px - a[i, 0]) * sx + (py - a[i, 1]) * sy) / sq
        u = _np_minimum(_np_maximum(u, 0.0), 1.0)
        d = np.hypot(a[i, 0] + u * sx - px, a[i, 1] + u * sy - py)
        if math.isnan(d):
            return d
        best = min(best, d)
    return best


@njit(cache=True)
def rows_of(
    X, sizes, pairs, thresholds, bounds, key, lane, starts, ends, offset, clearance, margin_f,
    exact_margin, reach_add, turning_rate, parallel_sin, rows, exact,
):  # fmt: skip
    """The beside row of every candidate of :func:`candidates` (``pairs`` (P, 4)) into
    ``rows`` (P, 6), and ``exact`` (P,): whether the pair must be related exactly (its
    row is then kept only if the rule says beside). An :data:`APART` pair is related
    exactly when its bound less both centres' distances to their lanes
    (:func:`lane_offset`, each row's once) is within the corridor; ``offset``: the
    filter's row of snapshot row 0; ``margin_f`` the filter's margin."""
    M = X.shape[0]
    offsets = np.empty(M)
    known = np.zeros(M, dtype=np.bool_)
    for p in range(pairs.shape[0]):
        q, e, j = pairs[p, 0], pairs[p, 1], pairs[p, 2]
        threshold = thresholds[p]
        bound = bounds[key[e], key[j]]
        if bound <= threshold + exact_margin:
            exact[p] = True
        else:
            for r in (e, j):
                if not known[r]:
                    offsets[r] = lane_offset(X, r, lane, starts, ends)
                    known[r] = True
            exact[p] = bound - offsets[e] - offsets[j] <= threshold + exact_margin
        psi = X[e, 2]
        mx, my = -math.sin(psi), math.cos(psi)
        if mx * (X[e, 0] - X[j, 0]) + my * (X[e, 1] - X[j, 1]) < 0.0:
            mx, my = -mx, -my
        d_lat = 0.5 * (sizes[e, 1] + sizes[j, 1]) + clearance + margin_f
        reach = 0.5 * (sizes[e, 0] + sizes[j, 0]) + reach_add
        turning = _py_max(abs(X[e, 5]), abs(X[j, 5])) > turning_rate
        if turning or abs(math.sin(X[e, 2] - X[j, 2])) > parallel_sin:
            reach = 0.0
        rows[p, 0] = float(q)
        rows[p, 1] = float(offset + j)
        rows[p, 2] = mx
        rows[p, 3] = my
        rows[p, 4] = d_lat
        rows[p, 5] = reach
