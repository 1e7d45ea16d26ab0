"""The filter's backup barrier of a crossing pair, for the planner's barrier check.

A copy of ``cbf._kernel_core.brake_arc`` and the distance of ``backup_pair`` (the planner
never imports ``cbf``), value only: ``tests/planner/test_backup_barrier.py`` checks it
equals the filter's ``cbf.barriers.backup_barrier`` bit for bit. Used only with
``FilterBarrier.crossing = "backup"`` (docs/safety_filter.md, section 3, "The backup
barrier of a crossing pair").
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

BACKUP_GRID = 97  # as cbf._kernel_core
BACKUP_REFINE = 48
GOLDEN = 0.6180339887498949


@njit(cache=True)
def brake_arc(tau, V, a, b, J):
    """Arc length of the backup manoeuvre at ``tau`` and its sensitivities (scalar).

    From speed V >= 0 and acceleration a, the acceleration moves to -b at jerk J (inf: at
    once), then holds -b; the speed stops at 0 and stays. Returns ``(s, ds_dV, ds_da,
    T_stop)``: ``ds_dV = min(tau, T_stop)``, ``ds_da = int_0^min(tau, T_stop) min(t, t1)
    dt`` with ``t1 = |a + b| / J`` (docs/safety_filter.md, section 3).
    """
    V = max(V, 0.0)
    if V <= 0.0 and a <= 0.0:
        return 0.0, 0.0, 0.0, 0.0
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
    tc = min(tau, T)
    if tc <= t1:
        return V * tc + 0.5 * a * tc * tc + sg * tc * tc * tc / 6.0, tc, 0.5 * tc * tc, T
    u = tc - t1
    return s1 + v1 * u - 0.5 * b * u * u, tc, 0.5 * t1 * t1 + t1 * u, T


@njit(cache=True)
def _backup_dist(tau, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf):
    """Distance at ``tau`` from the later's braked position to the first's ray."""
    s_l = brake_arc(tau, Vl, al, A, J)[0]
    s_f = brake_arc(tau, Vf, af, bf, math.inf)[0]
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma = max(qx * cf + qy * sf_, s_f)
    return math.hypot(qx - sigma * cf, qy - sigma * sf_)


@njit(cache=True)
def backup_value(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first):
    """h_b of one pair (``cbf._kernel_core.backup_pair`` without the gradient)."""
    cl, sl_ = math.cos(pl), math.sin(pl)
    cf, sf_ = math.cos(pf), math.sin(pf)
    bf = -a_first
    T = max(brake_arc(0.0, Vl, al, A, J)[3], 0.0)
    best_t = 0.0
    best = _backup_dist(0.0, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
    step = T / (BACKUP_GRID - 1)
    for k in range(1, BACKUP_GRID):
        t = k * step
        f = _backup_dist(t, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        if f < best:
            best, best_t = f, t
    if T > 0.0:
        lo = max(best_t - step, 0.0)
        hi = min(best_t + step, T)
        c = hi - GOLDEN * (hi - lo)
        e = lo + GOLDEN * (hi - lo)
        fc = _backup_dist(c, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        fe = _backup_dist(e, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        for _ in range(BACKUP_REFINE):
            if fc < fe:
                hi, e, fe = e, c, fc
                c = hi - GOLDEN * (hi - lo)
                fc = _backup_dist(c, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
            else:
                lo, c, fc = c, e, fe
                e = lo + GOLDEN * (hi - lo)
                fe = _backup_dist(e, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        mid = 0.5 * (lo + hi)
        f = _backup_dist(mid, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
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
