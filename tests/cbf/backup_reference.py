"""The backup barrier's search as it was before issue 18's cut (branch bpair18), and the
random pairs its tests compare on: the reference of ``tests/cbf/test_backup_pair_exact.py``
and ``tests/planner/test_backup_barrier.py``."""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cbf._kernel_core import BACKUP_GRID, BACKUP_REFINE, GOLDEN


# --- the search of before (cbf/_kernel_core.py at 0fe66f5), verbatim but for the names ---
@njit(cache=False)
def ref_brake_arc(tau, V, a, b, J):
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


@njit(cache=False)
def ref_backup_dist(tau, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf):
    """Distance at ``tau`` from the later's braked position to the first's ray."""
    s_l = ref_brake_arc(tau, Vl, al, A, J)[0]
    s_f = ref_brake_arc(tau, Vf, af, bf, math.inf)[0]
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma = max(qx * cf + qy * sf_, s_f)
    return math.hypot(qx - sigma * cf, qy - sigma * sf_)


@njit(cache=False)
def ref_backup_pair(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first, gl, gf):
    """The backup barrier h_b of one crossing pair, its minimiser tau and gradients.

    ``(x, y, psi, V, a)`` of the later and of the first vehicle; writes the gradients over
    these five into ``gl``, ``gf`` (5,) and returns ``(h_b, tau)`` (:func:`cbf.barriers.
    backup_barrier` has the definition).
    """
    cl, sl_ = math.cos(pl), math.sin(pl)
    cf, sf_ = math.cos(pf), math.sin(pf)
    bf = -a_first
    T = max(ref_brake_arc(0.0, Vl, al, A, J)[3], 0.0)
    best_t = 0.0
    best = ref_backup_dist(0.0, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
    step = T / (BACKUP_GRID - 1)
    for k in range(1, BACKUP_GRID):
        t = k * step
        f = ref_backup_dist(t, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        if f < best:
            best, best_t = f, t
    if T > 0.0:
        lo = max(best_t - step, 0.0)
        hi = min(best_t + step, T)
        c = hi - GOLDEN * (hi - lo)
        e = lo + GOLDEN * (hi - lo)
        fc = ref_backup_dist(c, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        fe = ref_backup_dist(e, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        for _ in range(BACKUP_REFINE):
            if fc < fe:
                hi, e, fe = e, c, fc
                c = hi - GOLDEN * (hi - lo)
                fc = ref_backup_dist(c, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
            else:
                lo, c, fc = c, e, fe
                e = lo + GOLDEN * (hi - lo)
                fe = ref_backup_dist(e, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        mid = 0.5 * (lo + hi)
        f = ref_backup_dist(mid, xl, yl, cl, sl_, Vl, al, xf, yf, cf, sf_, Vf, af, A, J, bf)
        if f < best:
            best, best_t = f, mid
    tau = best_t
    # the gradient at tau (Danskin: the partial derivatives at fixed tau)
    s_l, dl_dV, dl_da, _ = ref_brake_arc(tau, Vl, al, A, J)
    s_f, df_dV, df_da, _ = ref_brake_arc(tau, Vf, af, bf, math.inf)
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma_foot = qx * cf + qy * sf_
    at_start = sigma_foot <= s_f
    sigma = s_f if at_start else sigma_foot
    wx = qx - sigma * cf
    wy = qy - sigma * sf_
    r = max(math.hypot(wx, wy), 1.0e-12)
    nx, ny = wx / r, wy / r
    n_el = nx * cl + ny * sl_
    n_ef = nx * cf + ny * sf_
    gl[0] = nx
    gl[1] = ny
    gl[2] = (-nx * sl_ + ny * cl) * s_l
    gl[3] = n_el * dl_dV
    gl[4] = n_el * dl_da
    gf[0] = -nx
    gf[1] = -ny
    gf[2] = -(-nx * sf_ + ny * cf) * sigma
    gf[3] = -n_ef * df_dV if at_start else 0.0
    gf[4] = -n_ef * df_da if at_start else 0.0
    return best - d, tau


def family(kind, rng, n):
    """``n`` pairs ``(x, y, psi, V, a)`` of the later and of the first of one kind."""
    sl = rng.uniform(-60.0, -8.0, n)  # the later's distance to the crossing point
    sf = rng.uniform(-40.0, 30.0, n)  # the first's arc past it
    ang = np.full(n, 0.5 * math.pi)
    Vl, al = rng.uniform(1.0, 18.0, n), rng.uniform(-3.0, 2.5, n)
    Vf, af = rng.uniform(0.0, 18.0, n), rng.uniform(-3.0, 2.5, n)
    shift = np.zeros((n, 2))
    if kind == "any angle":
        ang = rng.uniform(-math.pi, math.pi, n)
        sl = rng.uniform(-60.0, 10.0, n)
    elif kind == "standing":  # either vehicle still (V = 0, a <= 0) or creeping
        Vl = rng.choice([0.0, 0.0, 1e-3, 0.05], n)
        al = rng.choice([-1.0, 0.0, 0.5, -6.0], n)
        Vf = rng.choice([0.0, 0.05, 8.0], n)
        af = rng.choice([-0.5, 0.0, 1.0], n)
    elif kind == "near parallel":  # the distance almost constant along the manoeuvre
        ang = rng.choice([0.0, 1e-9, -1e-6, math.pi, 1e-3], n)
        sl = rng.uniform(-60.0, 60.0, n)
    elif kind == "through the ray":  # the later's path crosses the first's ray: h_b = -d
        sl = rng.uniform(-20.0, -0.5, n)
        sf = rng.uniform(-40.0, -25.0, n)
        Vl = rng.uniform(8.0, 18.0, n)
    elif kind == "far away":  # a network's coordinates: the same pair 1e3-1e5 m out
        shift = rng.uniform(-1.0, 1.0, (n, 2)) * rng.choice([1e3, 1e4, 1e5], (n, 1))
    elif kind == "rounding ties":  # values that differ by a few ulps only
        sl = -20.0 + rng.integers(-4, 5, n) * np.spacing(20.0)
        sf = 5.0 + rng.integers(-4, 5, n) * np.spacing(5.0)
        Vl = np.full(n, 13.89)
        al = np.zeros(n)
        Vf = np.full(n, 13.89)
        af = np.zeros(n)
    later = np.column_stack([sl + shift[:, 0], shift[:, 1], np.zeros(n), Vl, al])
    first = np.column_stack(
        [sf * np.cos(ang) + shift[:, 0], sf * np.sin(ang) + shift[:, 1], ang, Vf, af]
    )
    return later, first


KINDS = ("perpendicular", "any angle", "standing", "near parallel", "through the ray",
         "far away", "rounding ties")  # fmt: skip
