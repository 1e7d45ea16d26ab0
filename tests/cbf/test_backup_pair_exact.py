"""The backup barrier's search (``cbf._kernel_core.backup_pair``) gives the bits of the
search that takes every distance.

Issue 18 (branch bpair18): ``backup_pair`` took 148 distances (libm's hypot) per pair:
97 grid samples, 48 golden-section steps, the two ends and the midpoint; the arc lengths
of both vehicles re-derived their stop times (a square root, divisions) at every sample.
Now the tau-free part of the arc is computed once per pair (``brake_arc_setup``) and the
search compares squared distances, taking the distances only where two squares tie to
``SQ_TIE``. The change must not move a bit: h_b, tau and both gradients are compared
with the search of before, kept here verbatim (``ref_*``, the code of 0fe66f5), on
random pairs of every kind (perpendicular and any angle, accelerating, standing, near
parallel, passing through the first's ray so the distance reaches 0, far from the
origin, non-finite inputs) and on every pair of the closed loops' states with the
option on.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from numba import njit

from cbf import FilterParams
from cbf._kernel_core import (
    BACKUP_GRID,
    BACKUP_REFINE,
    F_AMIN,
    F_BJERK,
    F_BRAKE,
    F_DMIN,
    GOLDEN,
    backup_pair,
    brake_arc,
)
from tests.cbf import cbf_scenarios as cs

PAIRS = 20000  # random pairs per family
SEED = 18
PRM = FilterParams(crossing_barrier="backup").vector()
D, A, J, A_FIRST = PRM[F_DMIN], PRM[F_BRAKE], PRM[F_BJERK], PRM[F_AMIN]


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


@njit(cache=False)
def both(L, F, d, A, J, a_first, out_new, out_ref):
    """Per pair, ``(h, tau, grad_l, grad_f)`` (12 values) of the new and of the old search."""
    gl, gf = np.empty(5), np.empty(5)
    for k in range(L.shape[0]):
        xl, yl, pl, Vl, al = L[k, 0], L[k, 1], L[k, 2], L[k, 3], L[k, 4]
        xf, yf, pf, Vf, af = F[k, 0], F[k, 1], F[k, 2], F[k, 3], F[k, 4]
        h, tau = backup_pair(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first, gl, gf)
        out_new[k, 0], out_new[k, 1], out_new[k, 2:7], out_new[k, 7:12] = h, tau, gl, gf
        h, tau = ref_backup_pair(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first, gl, gf)
        out_ref[k, 0], out_ref[k, 1], out_ref[k, 2:7], out_ref[k, 7:12] = h, tau, gl, gf


def assert_same_bits(L, F):
    n = L.shape[0]
    new, ref = np.empty((n, 12)), np.empty((n, 12))
    both(np.ascontiguousarray(L), np.ascontiguousarray(F), D, A, J, A_FIRST, new, ref)
    differ = np.flatnonzero((new.view(np.int64) != ref.view(np.int64)).any(axis=1))
    assert differ.size == 0, (
        f"{differ.size} of {n} pairs differ, first: later {L[differ[0]]}, first "
        f"{F[differ[0]]}: {new[differ[0]]} against {ref[differ[0]]}"
    )
    return new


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


@pytest.mark.parametrize("kind", KINDS)
def test_the_search_gives_the_bits_of_the_search_of_before(kind):
    rng = np.random.default_rng([SEED, KINDS.index(kind)])
    later, first = family(kind, rng, PAIRS)
    new = assert_same_bits(later, first)
    if kind == "through the ray":  # the distance reaches 0 (squares below SQ_LO)
        assert (new[:, 0] < -D + 1e-6).sum() > 100
    if kind == "standing":  # T = 0: every grid sample is the same point, all tie
        assert (new[:, 1] == 0.0).sum() > 1000


def test_non_finite_inputs_give_the_bits_of_before():
    """A NaN or infinite state (the filter's finite check keeps them out of the rows, the
    function itself must still not differ): the squares then go to the distances."""
    rng = np.random.default_rng(SEED)
    later, first = family("perpendicular", rng, 2000)
    bad = [np.nan, np.inf, -np.inf, 1e200, 1e-200]
    for k in range(later.shape[0]):
        m = (later, first)[k % 2]
        m[k, rng.integers(5)] = bad[k % len(bad)]
    n = later.shape[0]
    new, ref = np.empty((n, 12)), np.empty((n, 12))
    both(later, first, D, A, J, A_FIRST, new, ref)
    same = (new == ref) | (np.isnan(new) & np.isnan(ref))
    assert same.all()


@pytest.mark.parametrize("case", [cs.crossing, cs.crossing_symmetric, cs.five_converging])
def test_every_pair_of_the_closed_loops_gives_the_bits_of_before(case):
    """The closed loops with the option (real tracker, bicycle plant): every ordered pair
    of every state, each vehicle as the later, with the standstill rule's speed."""
    c = case()
    run = cs.simulate(c, True, params=FilterParams(crossing_barrier="backup"))
    X, U = run.X, run.U
    still = (X[..., 3] <= FilterParams().standstill_speed) & (U[..., 0] < 0.0)
    L, F = [], []
    for i in range(c.n):
        for j in range(c.n):
            if i != j:
                for s, m in ((L, i), (F, j)):
                    V = np.where(still[:, m], 0.0, X[:, m, 3])
                    s.append(np.column_stack([X[:, m, 0], X[:, m, 1], X[:, m, 2], V, U[:, m, 0]]))
    assert_same_bits(np.concatenate(L), np.concatenate(F))


def test_brake_arc_gives_the_bits_of_before():
    """``brake_arc`` is now its tau-free setup and its arc at tau (the search's pieces)."""
    rng = np.random.default_rng(SEED)
    n = 20000
    tau = rng.choice([0.0, 0.01, 0.3, 2.0, 9.0], n) * rng.uniform(0.0, 1.0, n)
    V = rng.choice([0.0, 1e-3, 5.0, 13.89], n) * rng.uniform(0.0, 1.2, n)
    a = rng.uniform(-6.0, 3.0, n)
    b = rng.choice([A, -A_FIRST], n)
    Jv = rng.choice([J, math.inf, 5.0], n)
    for k in range(n):
        new = np.array(brake_arc(tau[k], V[k], a[k], b[k], Jv[k]))
        ref = np.array(ref_brake_arc(tau[k], V[k], a[k], b[k], Jv[k]))
        assert np.array_equal(new.view(np.int64), ref.view(np.int64)), (tau[k], V[k], a[k])
