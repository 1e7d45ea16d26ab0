"""The planner's copy of the filter's backup barrier (planner.backup) and its check."""

from __future__ import annotations

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from numba import njit

from cbf.barriers import backup_barrier
from planner.backup import backup_value, backup_values, later_is_a
from planner.parameters import FilterBarrier
from planner.scheduler import barrier_violations
from tests.cbf.backup_reference import KINDS, family, ref_backup_pair

V_THROUGH = 13.89
BACKUP = FilterBarrier(crossing="backup")

side = st.tuples(
    st.floats(-60, 60), st.floats(-60, 60), st.floats(-math.pi, math.pi), st.floats(0.0, 18.0)
)


@settings(max_examples=200, deadline=None)
@given(side, side)
def test_the_planner_copy_equals_the_filters_barrier(a, b):
    p_a = np.array([[a[0], a[1]]])
    p_b = np.array([[b[0], b[1]]])
    e_a = np.array([[math.cos(a[2]), math.sin(a[2])]])
    e_b = np.array([[math.cos(b[2]), math.sin(b[2])]])
    V_a, V_b = np.array([a[3]]), np.array([b[3]])
    out = np.empty(1)
    a_later = later_is_a(p_a, e_a, V_a, p_b, e_b, V_b)
    backup_values(p_a, e_a, V_a, p_b, e_b, V_b, a_later, 5.1, 4.0, 20.0, -6.0, out)
    psi_a = math.atan2(e_a[0, 1], e_a[0, 0])
    psi_b = math.atan2(e_b[0, 1], e_b[0, 0])
    A_ = (a[0], a[1], psi_a, a[3], 0.0)
    B_ = (b[0], b[1], psi_b, b[3], 0.0)
    later, first = (A_, B_) if a_later[0] else (B_, A_)
    assert out[0] == backup_barrier(later, first, 5.1, 4.0, 20.0, -6.0)[0][0]


def perpendicular(gap, barrier):
    """Violations of two perpendicular through approaches at 13.89 m/s, the second at the
    crossing point ``gap`` [s] after the first."""
    t = np.arange(-6.0, gap + 3.0, 0.1)
    v = V_THROUGH
    p_a = np.stack([v * t, 0 * t], -1)
    p_b = np.stack([0 * t, v * (t - gap)], -1)
    e_a = np.tile([1.0, 0.0], (t.size, 1))
    e_b = np.tile([0.0, 1.0], (t.size, 1))
    return barrier_violations(p_a, v * e_a, e_a, p_b, v * e_b, e_b, barrier)


def test_a_merging_crossers_samples_keep_h1_under_the_backup_option():
    """``h1_only`` (a crosser merging into the candidate's outgoing lane, which the rule
    relates as following, so the filter keeps h1 for it): the verdict of every sample is
    h1's and the cone's, bit for bit, whether the headings are outside the gates or not."""
    t = np.arange(-6.0, 4.3, 0.1)
    v = V_THROUGH
    p_a = np.stack([v * t, 0 * t], -1)
    p_b = np.stack([0 * t, v * (t - 1.3)], -1)
    e_a = np.tile([1.0, 0.0], (t.size, 1))
    e_b = np.tile([0.0, 1.0], (t.size, 1))
    args = (p_a, v * e_a, e_a, p_b, v * e_b, e_b)
    h1 = barrier_violations(*args, FilterBarrier())
    assert h1.any() and not barrier_violations(*args, BACKUP).any()
    assert np.array_equal(barrier_violations(*args, BACKUP, True), h1)
    assert np.array_equal(barrier_violations(*args, BACKUP, np.ones(t.size, bool)), h1)
    # per sample: the merging samples h1's, the others the backup barrier's
    half = np.arange(t.size) < t.size // 2
    mixed = barrier_violations(*args, BACKUP, half)
    assert np.array_equal(mixed, np.where(half, h1, False))


def test_backup_check_accepts_the_gap_h1_rejects():
    """h1 needs 2.69 s between two perpendicular through arrivals; the backup set 1.2 s."""
    assert perpendicular(1.3, FilterBarrier()).any()
    assert not perpendicular(1.3, BACKUP).any()
    assert perpendicular(1.0, BACKUP).any()
    assert not perpendicular(2.8, FilterBarrier()).any()


@njit(cache=False)
def _values_and_reference(L, F, d, A, J, a_first, out, ref):
    gl, gf = np.empty(5), np.empty(5)
    for k in range(L.shape[0]):
        xl, yl, pl, Vl, al = L[k, 0], L[k, 1], L[k, 2], L[k, 3], L[k, 4]
        xf, yf, pf, Vf, af = F[k, 0], F[k, 1], F[k, 2], F[k, 3], F[k, 4]
        out[k] = backup_value(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first)
        ref[k] = ref_backup_pair(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first, gl, gf)[
            0
        ]


@pytest.mark.parametrize("kind", KINDS)
def test_the_planner_copy_gives_the_bits_of_the_search_of_before(kind):
    """Issue 18's cut of the filter's search (squared distances, each arc's stop once per
    pair) is made in the planner's copy too: its h_b is the search of before's, bit for
    bit, on the filter test's random pairs (``tests/cbf/backup_reference.py``)."""
    rng = np.random.default_rng([18, KINDS.index(kind)])
    L, F = family(kind, rng, 5000)
    out, ref = np.empty(L.shape[0]), np.empty(L.shape[0])
    _values_and_reference(L, F, 5.1, 4.0, 20.0, -6.0, out, ref)
    assert np.array_equal(out.view(np.int64), ref.view(np.int64))
