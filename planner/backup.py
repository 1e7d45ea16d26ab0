"""The filter's backup barrier of a crossing pair, for the planner's barrier check.

A copy of ``cbf._kernel_core``'s arc of the manoeuvre (``brake_arc_setup``,
``brake_arc_s``) and of the search of ``backup_pair`` (the planner never imports ``cbf``),
value only: ``tests/planner/test_backup_barrier.py`` checks it equals the filter's
``cbf.barriers.backup_barrier`` bit for bit. Used only with ``FilterBarrier.crossing =
"backup"`` (docs/safety_filter.md, section 3, "The backup barrier of a crossing pair").
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

BACKUP_GRID = 97  # as cbf._kernel_core
BACKUP_REFINE = 48
GOLDEN = 0.6180339887498949


# backup_pair's search compares squared distances and takes the distances (libm's hypot)
# only where two squares are within a factor 1 + SQ_TIE: outside it the squares' order is
# the distances' order, so each comparison, and h_b and tau, are the bits of comparing the
# distances themselves. 1e-12 (about 4500 ulp) is some 700 times what the rounding of two
# squares (2 ulp each) and of two hypots (under 1 ulp each) can need; between SQ_LO and
# SQ_HI a square neither underflows nor overflows (outside, the distances are compared).
SQ_TIE = 1.0e-12
SQ_LO = 1.0e-280
SQ_HI = 1.0e280


@njit(cache=True)
def brake_arc_setup(V, a, b, J):
    """The part of ``cbf._kernel_core.brake_arc`` that does not depend on ``tau``:
    ``(still, V, a, t1, sg, T, v1, s1)``, ``still`` when the vehicle neither moves nor
    accelerates (no arc)."""
    V = max(V, 0.0)
    if V <= 0.0 and a <= 0.0:
        return True, V, a, 0.0, 0.0, 0.0, 0.0, 0.0
    if math.isinf(J):
        t1 = 0.0
        sg = 0.0
    else:
        t1 = abs(a + b) / J
        sg = -J if a > -b else J
    T = -1.0
    if t1 > 0.0:
        disc = a * a - 2.0 * sg * V
        if disc >= 0.0:
            root = (a + math.sqrt(disc)) / -sg if sg < 0.0 else (-a - math.sqrt(disc)) / sg
            if 0.0 <= root <= t1:
                T = root
    v1 = max(V + a * t1 + 0.5 * sg * t1 * t1, 0.0)
    s1 = V * t1 + 0.5 * a * t1 * t1 + sg * t1 * t1 * t1 / 6.0
    if T < 0.0:
        T = t1 + v1 / b
    return False, V, a, t1, sg, T, v1, s1


@njit(cache=True)
def brake_arc_s(tau, b, arc):
    """The arc length of ``cbf._kernel_core.brake_arc`` at ``tau`` from its
    :func:`brake_arc_setup` ``arc`` (the same operations: the same bits)."""
    still, V, a, t1, sg, T, v1, s1 = arc
    if still:
        return 0.0
    tc = min(tau, T)
    if tc <= t1:
        return V * tc + 0.5 * a * tc * tc + sg * tc * tc * tc / 6.0
    u = tc - t1
    return s1 + v1 * u - 0.5 * b * u * u


@njit(cache=True)
def _backup_w(tau, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf):
    """The vector at ``tau`` from the first's ray to the later's braked position (its
    length is the distance) and its squared length; ``arc_l``, ``arc_f`` the two
    vehicles' :func:`brake_arc_setup`."""
    s_l = brake_arc_s(tau, A, arc_l)
    s_f = brake_arc_s(tau, bf, arc_f)
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma = max(qx * cf + qy * sf_, s_f)
    wx = qx - sigma * cf
    wy = qy - sigma * sf_
    return wx, wy, wx * wx + wy * wy


@njit(cache=True)
def _sq_below(qa, qb):
    """Whether squared distances ``qa``, ``qb`` put the first distance below the second
    beyond rounding (``SQ_TIE``); False says nothing."""
    return qa >= SQ_LO and qb <= SQ_HI and qa * (1.0 + SQ_TIE) < qb


@njit(cache=True)
def backup_value(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first):
    """h_b of one pair (``cbf._kernel_core.backup_pair`` without the gradient)."""
    cl, sl_ = math.cos(pl), math.sin(pl)
    cf, sf_ = math.cos(pf), math.sin(pf)
    bf = -a_first
    arc_l = brake_arc_setup(Vl, al, A, J)
    arc_f = brake_arc_setup(Vf, af, bf, math.inf)
    T = max(arc_l[5], 0.0)
    best_t = 0.0
    bx, by, bq = _backup_w(0.0, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
    best = -1.0  # the distance of the best sample, once taken (a distance is >= 0)
    step = T / (BACKUP_GRID - 1)
    for k in range(1, BACKUP_GRID):
        t = k * step
        wx, wy, q = _backup_w(t, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        if _sq_below(q, bq):
            bx, by, bq, best, best_t = wx, wy, q, -1.0, t
        elif not _sq_below(bq, q):
            if best < 0.0:
                best = math.hypot(bx, by)
            f = math.hypot(wx, wy)
            if f < best:
                bx, by, bq, best, best_t = wx, wy, q, f, t
    if best < 0.0:
        best = math.hypot(bx, by)
    if T > 0.0:
        lo = max(best_t - step, 0.0)
        hi = min(best_t + step, T)
        c = hi - GOLDEN * (hi - lo)
        e = lo + GOLDEN * (hi - lo)
        cx, cy, qc = _backup_w(c, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        ex, ey, qe = _backup_w(e, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        fc = -1.0
        fe = -1.0
        for _ in range(BACKUP_REFINE):
            c_below = _sq_below(qc, qe)
            if not c_below and not _sq_below(qe, qc):
                if fc < 0.0:
                    fc = math.hypot(cx, cy)
                if fe < 0.0:
                    fe = math.hypot(ex, ey)
                c_below = fc < fe
            if c_below:
                hi, e, ex, ey, qe, fe = e, c, cx, cy, qc, fc
                c = hi - GOLDEN * (hi - lo)
                cx, cy, qc = _backup_w(c, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
                fc = -1.0
            else:
                lo, c, cx, cy, qc, fc = c, e, ex, ey, qe, fe
                e = lo + GOLDEN * (hi - lo)
                ex, ey, qe = _backup_w(e, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
                fe = -1.0
        mid = 0.5 * (lo + hi)
        wx, wy, _ = _backup_w(mid, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        f = math.hypot(wx, wy)
        best = min(best, f)
    return best - d


@njit(cache=True)
def backup_values(p_a, e_a, V_a, p_b, e_b, V_b, a_later_is_a, d, A, J, a_first, out):
    """h_b per sample of two sampled motions (positions, unit headings, speeds), the later
    of each sample's pair being ``a`` where ``a_later_is_a``; both at acceleration 0 (the
    plans' samples carry none). Writes ``out`` (n,)."""
    for k in range(p_a.shape[0]):
        pa = math.atan2(e_a[k, 1], e_a[k, 0])
        pb = math.atan2(e_b[k, 1], e_b[k, 0])
        if a_later_is_a[k]:
            out[k] = backup_value(
                p_a[k, 0], p_a[k, 1], pa, V_a[k], 0.0, p_b[k, 0], p_b[k, 1], pb, V_b[k], 0.0,
                d, A, J, a_first,
            )  # fmt: skip
        else:
            out[k] = backup_value(
                p_b[k, 0], p_b[k, 1], pb, V_b[k], 0.0, p_a[k, 0], p_a[k, 1], pa, V_a[k], 0.0,
                d, A, J, a_first,
            )  # fmt: skip


def later_is_a(p_a, e_a, V_a, p_b, e_b, V_b) -> np.ndarray:
    """Per sample, whether ``a`` is the later of the pair at the heading lines' meeting
    point (``cbf.barriers.crossing_roles``: arrival ``lambda / V``, -inf once passed)."""
    cross = e_a[:, 0] * e_b[:, 1] - e_a[:, 1] * e_b[:, 0]
    c = np.where(np.abs(cross) > 1e-12, cross, 1.0)
    dx = p_b[:, 0] - p_a[:, 0]
    dy = p_b[:, 1] - p_a[:, 1]
    lam_a = (dx * e_b[:, 1] - dy * e_b[:, 0]) / c
    lam_b = (dx * e_a[:, 1] - dy * e_a[:, 0]) / c
    t_a = np.where(lam_a > 0.0, lam_a / np.maximum(V_a, 1e-6), -np.inf)
    t_b = np.where(lam_b > 0.0, lam_b / np.maximum(V_b, 1e-6), -np.inf)
    return t_a >= t_b
