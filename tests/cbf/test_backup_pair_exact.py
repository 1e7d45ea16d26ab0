"""The backup barrier's search (``cbf._kernel_core.backup_pair``) gives the bits of the
search that takes every distance.

Issue 18 (branch bpair18): ``backup_pair`` took 148 distances (libm's hypot) per pair:
97 grid samples, 48 golden-section steps, the two ends and the midpoint; the arc lengths
of both vehicles re-derived their stop times (a square root, divisions) at every sample.
Now the tau-free part of the arc is computed once per pair (``brake_arc_setup``) and the
search compares squared distances, taking the distances only where two squares tie to
``SQ_TIE``. The change must not move a bit: h_b, tau and both gradients are compared
with the search of before (``tests/cbf/backup_reference.py``, the code of 0fe66f5), on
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
    F_AMIN,
    F_BJERK,
    F_BRAKE,
    F_DMIN,
    backup_pair,
    brake_arc,
)
from tests.cbf import cbf_scenarios as cs
from tests.cbf.backup_reference import KINDS, family, ref_backup_pair, ref_brake_arc

PAIRS = 20000  # random pairs per family
SEED = 18
PRM = FilterParams(crossing_barrier="backup").vector()
D, A, J, A_FIRST = PRM[F_DMIN], PRM[F_BRAKE], PRM[F_BJERK], PRM[F_AMIN]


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
