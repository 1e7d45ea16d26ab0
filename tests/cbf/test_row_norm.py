"""``row_norm`` is ``math.hypot`` bit for bit, and the QP that uses it returns what the
QP with ``math.hypot`` everywhere returns.

The filter's QP took about half of its time in ``hypot`` calls (issue 20, ``python
bench/fused_parts.py``): twelve row norms per vehicle-substep in ``solve_scaled`` and
eight more for the multipliers in ``solve_one``, four of the twelve on the box rows
(+-1, 0), (0, +-1) and the others often on unused rows (0, 0). ``row_norm`` answers those
without the call (C99 Annex F: ``hypot(x, +-0)`` is ``fabs(x)``) and ``solve_one``
takes the norm only of the rows with a non-zero multiplier. Exact or not taken: the
comparison below is of bits, tolerance none.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from cbf import _kernel_core as core

SPECIAL = (0.0, -0.0, 1.0, -1.0, 5e-324, -5e-324, 1e-300, 1e300, math.inf, -math.inf, math.nan)


def bits(x: float) -> int:
    return int(np.float64(x).view(np.int64))


@njit(cache=False)
def _libm_hypot(x: float, y: float) -> float:
    """``math.hypot`` as compiled code has it (the C library's; Python's own differs in
    the last bit on some inputs)."""
    return math.hypot(x, y)


def test_row_norm_is_hypot_bit_for_bit_on_special_and_random_values() -> None:
    rng = np.random.default_rng(7)
    xs = [*SPECIAL, *rng.normal(0.0, 1.0, 500), *(10.0 ** rng.uniform(-320, 300, 500))]
    ys = [*SPECIAL, *rng.normal(0.0, 1.0, 100), 0.0, -0.0]
    checked = 0
    for x in xs:
        for y in ys:
            for a, b in ((x, y), (y, x)):
                want, got = _libm_hypot(a, b), core.row_norm(a, b)
                assert (math.isnan(want) and math.isnan(got)) or bits(want) == bits(got), (a, b)
                checked += 1
    assert checked > 200_000


@njit(cache=False)
def _solve_one_hypot(Gq, bq, loq, hiq, sw, warm, v, lam, g, bb, gn, bn, used, z):
    """``solve_one`` as it was before ``row_norm``: ``math.hypot`` for every norm."""
    K = bq.shape[0]
    for k in range(K):
        g[k, 0] = Gq[k, 0] / sw[0]
        g[k, 1] = Gq[k, 1] / sw[1]
        bb[k] = bq[k]
    g[K, 0], g[K, 1], bb[K] = 1.0, 0.0, sw[0] * loq[0]
    g[K + 1, 0], g[K + 1, 1], bb[K + 1] = -1.0, 0.0, -sw[0] * hiq[0]
    g[K + 2, 0], g[K + 2, 1], bb[K + 2] = 0.0, 1.0, sw[1] * loq[1]
    g[K + 3, 0], g[K + 3, 1], bb[K + 3] = 0.0, -1.0, -sw[1] * hiq[1]
    m = g.shape[0]
    for k in range(m):
        lam[k] = 0.0
    status = -1
    for k in range(m):
        nrm = math.hypot(g[k, 0], g[k, 1])
        if nrm > core.ZERO_ROW:
            gn[k, 0] = g[k, 0] / nrm
            gn[k, 1] = g[k, 1] / nrm
            bn[k] = bb[k] / nrm
            used[k] = True
        else:
            used[k] = False
            if bb[k] > core.FEAS_TOL:
                z[0] = 0.0
                z[1] = 0.0
                status = core.STATUS_INFEASIBLE
                break
    if status < 0:
        # the enumeration itself takes the normalised rows (no norms in it)
        status = _enumerate(gn, bn, used, warm, z, lam)
    for k in range(K):
        nrm = math.hypot(g[k, 0], g[k, 1])
        lam[k] = 2.0 * lam[k] / nrm if nrm > core.ZERO_ROW else 0.0
    lam[K] *= 2.0 * sw[0]
    lam[K + 1] *= 2.0 * sw[0]
    lam[K + 2] *= 2.0 * sw[1]
    lam[K + 3] *= 2.0 * sw[1]
    v[0] = z[0] / sw[0]
    v[1] = z[1] / sw[1]
    return status


@njit(cache=False)
def _enumerate(gn, bn, used, warm, z, lam):
    """``solve_scaled`` after its normalisation loop (the same code)."""
    m = gn.shape[0]
    k0, k1 = warm[0], warm[1]
    if (
        k0 < m
        and k1 < m
        and (k0 < 0 or used[k0])
        and (k1 < 0 or used[k1])
        and core._try(gn, bn, used, k0, k1, z, lam)
    ):
        return core.STATUS_OPTIMAL
    for k in range(m):
        lam[k] = 0.0
    if core._try(gn, bn, used, -1, -1, z, lam):
        warm[0], warm[1] = -1, -1
        return core.STATUS_OPTIMAL
    for k in range(m):
        if used[k] and bn[k] > 0.0 and core._try(gn, bn, used, k, -1, z, lam):
            warm[0], warm[1] = k, -1
            return core.STATUS_OPTIMAL
        lam[k] = 0.0
    for k in range(m):
        if not used[k]:
            continue
        for j in range(k + 1, m):
            if used[j] and (bn[k] > 0.0 or bn[j] > 0.0) and core._try(gn, bn, used, k, j, z, lam):
                warm[0], warm[1] = k, j
                return core.STATUS_OPTIMAL
            lam[k] = 0.0
            lam[j] = 0.0
    z[0], z[1] = 0.0, 0.0
    return core.STATUS_INFEASIBLE


def test_solve_one_equals_the_all_hypot_solver_bit_for_bit() -> None:
    """Random QPs of the filter's shape (K = 8 rows, some unused, some exactly zero in one
    component, boxes around and away from zero, warm starts right, wrong and none):
    status, correction, multipliers and warm start identical, bit for bit."""
    rng = np.random.default_rng(11)
    K, m = 8, 12
    sw = np.array([1.0, 3.0])
    outcomes = {core.STATUS_OPTIMAL: 0, core.STATUS_INFEASIBLE: 0}
    active = 0
    for trial in range(3000):
        G = rng.normal(0.0, 1.0, (K, 2))
        used_rows = rng.integers(0, K + 1)
        G[used_rows:] = 0.0
        G[rng.random(K) < 0.15, 1] = 0.0
        G[rng.random(K) < 0.1, 0] = 0.0
        b = rng.normal(0.0, 1.0, K)
        b[used_rows:] = core.NEUTRAL_RHS
        lo = -rng.uniform(0.0, 3.0, 2) + (rng.random(2) < 0.1) * 2.0
        hi = lo + rng.uniform(0.0, 5.0, 2)
        warm0 = rng.integers(-1, m, 2)
        res = []
        for fn in (core.solve_one, _solve_one_hypot):
            warm = warm0.copy()
            v, lam, z = np.empty(2), np.empty(m), np.empty(2)
            g, bb, gn, bn = np.empty((m, 2)), np.empty(m), np.empty((m, 2)), np.empty(m)
            used = np.empty(m, dtype=np.bool_)
            st = fn(G, b, lo, hi, sw, warm, v, lam, g, bb, gn, bn, used, z)
            res.append((st, v.view(np.int64).copy(), lam.view(np.int64).copy(), warm.copy()))
        (sa, va, la, wa), (sb, vb, lb, wb) = res
        assert sa == sb, trial
        assert np.array_equal(va, vb), trial
        assert np.array_equal(la, lb), trial
        assert np.array_equal(wa, wb), trial
        outcomes[int(sa)] += 1
        active += int(np.any(la != 0))
    # both branches and active rows were exercised
    assert outcomes[core.STATUS_OPTIMAL] > 500 and outcomes[core.STATUS_INFEASIBLE] > 25
    assert active > 500
