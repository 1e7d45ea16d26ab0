"""The compiled backup rows (``cbf._kernel_core.place_backup_rows``) equal the reference.

``FilterParams(crossing_barrier="backup")`` places the backup-set rows of crossing pairs
inside the compiled row assembly (``backup_rows = "compiled"``, the default, so the fleet
keeps its fused step) or after it in numpy (``backup_rows = "python"``,
:func:`cbf.barriers.backup_rows`, the reference). The compiled function repeats the
reference operation for operation: the rows ``G, b`` and the hold flags are the same bits
on random scenes (crossing, following, opposing, beside and standing pairs, SUMO-driven
neighbours) and on the states of closed loops, and the closed loops run through either
path are the same trajectories bit for bit.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cbf import FilterParams, SafetyFilter
from cbf._kernel_core import F_BACKUP, F_BJERK, assemble_rows, finite_rows, place_backup_rows
from cbf.barriers import backup_rows
from cbf.safety_filter import NO_CROSSING, beside_table, crossing_table
from tests.cbf import cbf_scenarios as cs

SCENES = 400
SEED = 18


def rows(X, U, Phi, coop, params, beside=None, place=None, crossing=None):
    """``assemble_rows`` of every automated vehicle; ``place``: "python" runs the reference
    after the assembly (whose prm then has the option off); ``crossing``: the relation's
    crossing table (None: pairs by heading)."""
    M = X.shape[0]
    ctrl = np.flatnonzero(coop).astype(np.int64)
    N, K = ctrl.size, params.max_neighbours
    prm = params.vector()
    if place == "python":
        prm[F_BACKUP] = 0.0
    valid = np.empty(M, dtype=np.bool_)
    finite_rows(X, U, Phi, valid)
    tab = beside_table(beside, N, M)
    xtab, related = crossing_table(crossing, N, M)
    G, b = np.empty((N, K, 2)), np.empty((N, K))
    nbr, dist, H1, H2 = (np.empty((N, K), dtype=np.int64), *(np.empty((N, K)) for _ in "abc"))
    lo, hi, hold = np.empty((N, 2)), np.empty((N, 2)), np.empty(N, dtype=np.bool_)
    ident = np.arange(M, dtype=np.int64)
    nbok = np.ones(M, dtype=np.bool_)
    assemble_rows(
        X, U, Phi, coop, ident, nbok, valid, ctrl, prm, G, b, nbr, dist, H1, H2, lo, hi, hold,
        tab, xtab, related,
    )  # fmt: skip
    if place == "python":
        backup_rows(X, U, Phi, coop, ctrl, nbr, tab, params, G, b, hold, crossing)
    return G, b, hold, nbr, tab, ctrl


def random_scene(rng, M):
    """Vehicles within 40 m of each other at random headings (some paired up as
    followers, opposing or beside pairs), speeds including standstill, inputs and rates."""
    X = np.zeros((M, 6))
    X[:, :2] = rng.uniform(-25.0, 25.0, (M, 2))
    X[:, 2] = rng.uniform(-math.pi, math.pi, M)
    for m in range(1, M, 3):  # a follower, an opposing car or a neighbour beside
        kind = rng.integers(3)
        X[m, 2] = X[m - 1, 2] + (0.0, math.pi, 0.02)[kind]
        e = np.array([math.cos(X[m, 2]), math.sin(X[m, 2])])
        X[m, :2] = X[m - 1, :2] + (-8.0 * e, 30.0 * e, 3.2 * np.array([-e[1], e[0]]))[kind]
    X[:, 3] = rng.choice([0.0, 0.05, 0.5, 4.0, 8.43, 13.89], M)
    X[:, 4] = rng.normal(0.0, 0.1, M)
    X[:, 5] = rng.normal(0.0, 0.1, M)
    U = np.column_stack([rng.uniform(-6.0, 3.0, M), rng.normal(0.0, 0.05, M)])
    U[rng.random(M) < 0.2, 0] = -0.5  # standing on the brakes where V is small
    Phi = np.column_stack([rng.uniform(-20.0, 20.0, M), rng.normal(0.0, 0.1, M)])
    coop = rng.random(M) < 0.85
    return X, U, Phi, coop


def beside_rows_of(X, coop, rng):
    """Some pairs of the scene given the lateral row (the beside table's columns)."""
    ctrl = np.flatnonzero(coop)
    out = []
    for q, i in enumerate(ctrl):
        for j in range(X.shape[0]):
            if j != i and rng.random() < 0.1:
                m = X[i, :2] - X[j, :2]
                m = m / max(np.linalg.norm(m), 1e-9)
                out.append([q, j, m[0], m[1], 2.0, 10.0])
    return np.array(out).reshape(-1, 6)


def test_the_compiled_rows_are_the_references_bits_on_random_scenes():
    rng = np.random.default_rng(SEED)
    params = FilterParams(crossing_barrier="backup")
    assert params.vector()[F_BACKUP] == 1.0 and params.vector()[F_BJERK] == params.backup_jerk
    replaced = later = held = 0
    for _ in range(SCENES):
        X, U, Phi, coop = random_scene(rng, int(rng.integers(2, 14)))
        beside = beside_rows_of(X, coop, rng) if rng.random() < 0.5 else None
        Gc, bc, hc, nbr, tab, ctrl = rows(X, U, Phi, coop, params, beside)
        Gp, bp, hp, _, _, _ = rows(X, U, Phi, coop, params, beside, place="python")
        assert np.array_equal(Gc, Gp) and np.array_equal(bc, bp) and np.array_equal(hc, hp)
        G0, b0, _, _, _, _ = rows(X, U, Phi, coop, FilterParams(), beside)
        changed = np.any(Gc != G0, axis=-1) | (bc != b0)
        replaced += int(changed.sum())
        later += int((changed & (np.abs(Gc[..., 0]) > 0.0) & (Gc[..., 0] != -1.0)).sum())
        held += int((Gc[..., 0] == -1.0).sum())
        # the count the compiled function returns is the reference's
        Gx, bx, hx = Gp.copy(), bp.copy(), hp.copy()
        n_ref = backup_rows(X, U, Phi, coop, ctrl, nbr, tab, params, Gx, bx, hx)
        Gy, by, hy = Gp.copy(), bp.copy(), hp.copy()
        n_cmp = place_backup_rows(
            X, U, Phi, coop, ctrl, nbr, tab, NO_CROSSING, False, params.vector(), Gy, by, hy
        )
        assert n_ref == n_cmp
    # the scenes reach every branch: rows replaced, later vehicles' rows, the hold row
    assert replaced > 500 and later > 200 and held > 0


@pytest.mark.parametrize("case", [cs.crossing, cs.crossing_symmetric, cs.five_converging])
def test_closed_loops_are_the_same_through_both_row_paths(case):
    """The closed-loop harness (real tracker, bicycle plant) with the option: every state of
    the run through the compiled rows is the run through the Python rows, bit for bit, and
    the rows at every recorded state of it are the same bits."""
    runs = {
        r: cs.simulate(case(), True, params=FilterParams(crossing_barrier="backup", backup_rows=r))
        for r in ("compiled", "python")
    }
    assert np.array_equal(runs["compiled"].X, runs["python"].X)
    assert np.array_equal(runs["compiled"].applied, runs["python"].applied)
    run, c = runs["python"], case()
    params = FilterParams(crossing_barrier="backup")
    idx = np.flatnonzero(c.tracked)
    for k in range(0, run.nominal.shape[0], 5):
        Phi = np.zeros((c.n, 2))
        Phi[idx] = run.nominal[k]
        coop = np.asarray(c.tracked, dtype=np.bool_)
        Gc, bc, hc, _, _, _ = rows(run.X[k], run.U[k], Phi, coop, params)
        Gp, bp, hp, _, _, _ = rows(run.X[k], run.U[k], Phi, coop, params, place="python")
        assert np.array_equal(Gc, Gp) and np.array_equal(bc, bp) and np.array_equal(hc, hp)


def test_the_filter_takes_the_compiled_path_unless_asked_for_the_python_rows():
    assert not SafetyFilter(FilterParams(crossing_barrier="backup")).python_rows
    assert SafetyFilter(FilterParams(crossing_barrier="backup", backup_rows="python")).python_rows
    assert FilterParams().vector()[F_BACKUP] == 0.0
    assert FilterParams(crossing_barrier="backup", backup_rows="python").vector()[F_BACKUP] == 0.0


def test_bad_row_path_is_named():
    with pytest.raises(Exception, match=r"backup_rows.*compiled"):
        FilterParams(crossing_barrier="backup", backup_rows="numpy")


def crossing_rows_of(X, coop, rng):
    """Some pairs of the scene listed as the relation's crossing pairs (sorted by slot)."""
    ctrl = np.flatnonzero(coop)
    out = [
        [q, j]
        for q, i in enumerate(ctrl)
        for j in range(X.shape[0])
        if j != i and rng.random() < 0.4
    ]
    return np.array(out, dtype=np.int64).reshape(-1, 2)


def test_with_the_relations_table_only_its_pairs_get_backup_rows_and_both_paths_agree():
    """Given the relation's crossing table (the fleet's call), a pair not listed keeps its h1
    row bit for bit whatever its headings, a listed one gets the heading rule's backup row,
    and the compiled and Python placements are the same bits."""
    rng = np.random.default_rng(SEED + 1)
    params = FilterParams(crossing_barrier="backup")
    kept = listed_replaced = 0
    for _ in range(SCENES):
        X, U, Phi, coop = random_scene(rng, int(rng.integers(2, 14)))
        crossing = crossing_rows_of(X, coop, rng)
        Gc, bc, hc, nbr, _, _ = rows(X, U, Phi, coop, params, crossing=crossing)
        Gp, bp, hp, _, _, _ = rows(X, U, Phi, coop, params, place="python", crossing=crossing)
        assert np.array_equal(Gc, Gp) and np.array_equal(bc, bp) and np.array_equal(hc, hp)
        Gh, bh, _, _, _, _ = rows(X, U, Phi, coop, params)  # by heading
        G0, b0, _, _, _, _ = rows(X, U, Phi, coop, FilterParams())  # h1
        listed = {(int(q), int(j)) for q, j in crossing}
        for q in range(nbr.shape[0]):
            for k in range(nbr.shape[1]):
                if nbr[q, k] < 0:
                    continue
                if (q, int(nbr[q, k])) in listed:
                    if coop[nbr[q, k]]:  # (a listed partner not cooperating: the next test)
                        assert np.array_equal(Gc[q, k], Gh[q, k]) and bc[q, k] == bh[q, k]
                    listed_replaced += int(bc[q, k] != b0[q, k] or np.any(Gc[q, k] != G0[q, k]))
                else:
                    assert np.array_equal(Gc[q, k], G0[q, k]) and bc[q, k] == b0[q, k]
                    kept += int(bh[q, k] != b0[q, k] or np.any(Gh[q, k] != G0[q, k]))
    # both branches reached: unlisted pairs the heading rule would have replaced, and
    # listed pairs replaced
    assert kept > 100 and listed_replaced > 100


def test_a_listed_partner_flagged_in_the_fallback_keeps_the_backup_row():
    """The relation's table lists automated pairs by vehicle type: a partner that took the
    fallback in the last step (not cooperating: it takes no share of a pair row) keeps the
    pair's backup row, the same bits as when it cooperates. The backup row shares nothing
    (the later one gets all of it, the first a neutral row), and an automated vehicle in
    the fallback brakes, inside the set either way. The flag used to turn the row into h1
    with the whole correction on the ego, which the pair spaced for the backup row could
    not meet (four_way_mixed's fallback chains, docs/efficiency.md, mixed18's section)."""
    params = FilterParams(crossing_barrier="backup")
    X = np.array([[0.0, -20.0, math.pi / 2, 10.0, 0.0, 0.0], [-15.0, 0.0, 0.0, 12.0, 0.0, 0.0]])
    U = np.array([[0.0, 0.0], [-6.0, 0.0]])
    Phi = np.zeros((2, 2))
    table = np.array([[0, 1]], dtype=np.int64)
    G1, b1, h1, nbr1, _, _ = rows(X, U, Phi, np.array([True, True]), params, crossing=table)
    G2, b2, h2, nbr2, _, _ = rows(X, U, Phi, np.array([True, False]), params, crossing=table)
    k1, k2 = list(nbr1[0]).index(1), list(nbr2[0]).index(1)
    assert np.array_equal(G1[0, k1], G2[0, k2]) and b1[0, k1] == b2[0, k2]
    assert h1[0] == h2[0]
    G0, b0, _, _, _, _ = rows(X, U, Phi, np.array([True, False]), FilterParams())
    assert not (np.array_equal(G2[0, k2], G0[0, k2]) and b2[0, k2] == b0[0, k2])  # not h1
    # without the table (no lanes) a partner not cooperating keeps h1, as before
    Gh, bh, _, _, _, _ = rows(X, U, Phi, np.array([True, False]), params)
    assert np.array_equal(Gh[0, k2], G0[0, k2]) and bh[0, k2] == b0[0, k2]


def test_an_empty_relations_table_gives_no_backup_row_at_all():
    rng = np.random.default_rng(SEED + 2)
    params = FilterParams(crossing_barrier="backup")
    for _ in range(50):
        X, U, Phi, coop = random_scene(rng, int(rng.integers(2, 10)))
        empty = np.zeros((0, 2), dtype=np.int64)
        Gc, bc, hc, _, _, _ = rows(X, U, Phi, coop, params, crossing=empty)
        G0, b0, h0, _, _, _ = rows(X, U, Phi, coop, FilterParams())
        assert np.array_equal(Gc, G0) and np.array_equal(bc, b0) and np.array_equal(hc, h0)


@pytest.mark.parametrize(
    ("table", "message"),
    [
        (np.zeros((2, 3), dtype=np.int64), "expected (C, 2)"),
        (np.array([[0.0, 1.0]]), "expected integer indices"),
        (np.array([[0, 9]]), "expected an ego slot in [0, 1) and a row in [0, 2)"),
        (np.array([[1, 0]]), "expected an ego slot in [0, 1)"),
    ],
)
def test_a_bad_crossing_table_raises_a_named_error(table, message):
    from cbf.errors import FilterInputError

    X = np.array([[0.0, 0.0, 0.0, 5.0, 0.0, 0.0], [20.0, -20.0, 1.5, 5.0, 0.0, 0.0]])
    f = SafetyFilter(FilterParams(crossing_barrier="backup"))
    with pytest.raises(FilterInputError, match=re.escape(message)):
        f.filter(X, np.zeros((2, 2)), np.zeros((2, 2)), controlled=[0], crossing=table)


def test_an_unsorted_crossing_table_raises_a_named_error():
    from cbf.errors import FilterInputError

    X = np.zeros((3, 6))
    X[:, 0] = [0.0, 10.0, 20.0]
    f = SafetyFilter(FilterParams(crossing_barrier="backup"))
    with pytest.raises(FilterInputError, match="sorted by the ego slot"):
        f.filter(
            X, np.zeros((3, 2)), np.zeros((3, 2)), controlled=[0, 1],
            crossing=np.array([[1, 2], [0, 2]]),
        )  # fmt: skip
