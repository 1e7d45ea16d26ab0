"""The compiled pair enumeration and beside rows (:mod:`cosim.control.pair_kernel`, through
:func:`cosim.control.relations.beside_rows`) equal their Python reference
(:func:`cosim.control.relations.beside_rows_python`) and the plain table
(:func:`cosim.control.relations.beside_rows_reference`) bit for bit.

Why compiled: the pair rows were 30 s of the fleet step's 83 s in a 150 s four_way_dense
run under cProfile (docs/measured.md, "The stepping loop by part"); the enumeration of
every ego's pairs and the rows of those found beside by the lane bound are now one
compiled loop each, the exact relation of the pairs near the corridor stays the rule's.
"""

from __future__ import annotations

import numpy as np

from cosim.control import pair_kernel, relations
from cosim.control.relations import PairRule, beside_rows, beside_rows_python, beside_rows_reference
from cosim.safety.rule import RuleParams
from tests.cosim.test_pair_rows_fast import CENTRE, LANES, MARGIN_M, fleet

FLEETS = 200
MIN_ROWS = 500  # the random fleets must give rows by both ways (bound and exact)


def rule() -> PairRule:
    return PairRule(LANES, RuleParams(), margin=MARGIN_M, braking_decel=4.0)


def test_compiled_rows_equal_the_python_and_the_plain_table_on_random_fleets(monkeypatch):
    fast_rule, python_rule, plain_rule = rule(), rule(), rule()
    outcomes = {pair_kernel.APART: 0, pair_kernel.CLOSE: 0, pair_kernel.MISSING: 0}
    enumerate_pairs = pair_kernel.candidates

    def counted(*args):  # type: ignore[no-untyped-def]
        n = enumerate_pairs(*args)
        out = args[-2]
        for k, v in zip(*np.unique(out[:n, 3], return_counts=True), strict=True):
            outcomes[int(k)] += int(v)
        return n

    monkeypatch.setattr(pair_kernel, "candidates", counted)
    rng = np.random.default_rng(20)
    rows = 0
    for _ in range(FLEETS):
        n = int(rng.integers(2, 40))
        X, lanes, moves, sizes = fleet(rng, n)
        egos = [int(r) if rng.random() < 0.9 else -1 for r in rng.permutation(n)[: n // 2 + 1]]
        args = (egos, X, lanes, moves, sizes, len(egos))
        fast = beside_rows(fast_rule, *args)
        python = beside_rows_python(python_rule, *args)
        plain = beside_rows_reference(plain_rule, *args)
        assert fast.dtype == python.dtype == np.float64
        assert fast.shape == python.shape == plain.shape
        assert np.array_equal(fast, python)  # same bits, same order
        assert np.array_equal(fast, plain)
        rows += fast.shape[0]
    assert rows > MIN_ROWS
    # every outcome of the enumeration was taken: bounds met first (then filled), pairs
    # beside by the bound, pairs near the corridor
    assert min(outcomes.values()) > 0, outcomes


def test_non_finite_states_give_the_python_table():
    """A row with NaN in its state: no pair with it in either path (comparisons with NaN
    are false in numpy and in the compiled loop alike), the others unchanged."""
    rng = np.random.default_rng(3)
    X, lanes, moves, sizes = fleet(rng, 30)
    for bad in ((4, 0), (7, 2), (9, 3), (11, 5)):
        Xb = X.copy()
        Xb[bad] = np.nan
        args = ([0, 4, 7, 9, 11, 13], Xb, lanes, moves, sizes, 6)
        assert np.array_equal(beside_rows(rule(), *args), beside_rows_python(rule(), *args))


def test_no_egos_or_no_snapshot_give_an_empty_table():
    X, lanes, moves, sizes = fleet(np.random.default_rng(1), 5)
    assert beside_rows(rule(), [-1, -1], X, lanes, moves, sizes, 2).shape == (0, 6)
    empty = np.zeros((0, 6))
    assert beside_rows(rule(), [0], empty, [], [], np.zeros((0, 2)), 1).shape == (0, 6)
    assert relations.N_COLUMNS == 6


def test_far_pairs_screened_before_the_reach_test_give_the_python_table():
    """The enumeration skips a pair farther apart than its reach with the whole relative
    speed closing, before the hypot, square root and division of the reach test (issue
    19: on the heavy grid most of an ego's 150 pairs are hundreds of metres apart, and
    the enumeration ran twice in a step that met new lanes). A skipped pair fails the
    reach test anyway; here the fleets are spread about the junction so that many pairs
    are beyond it and some within a metre of it, and the tables stay the Python's bit
    for bit."""
    rng = np.random.default_rng(19)
    screened = near_edge = rows = 0
    centre = np.array(CENTRE)
    decel = 4.0
    reach0 = RuleParams().d_min + MARGIN_M + relations.RELEVANCE_BUFFER
    for _ in range(80):
        n = int(rng.integers(10, 40))
        X, lanes, moves, sizes = fleet(rng, n)
        X[:, :2] = centre + (X[:, :2] - centre) * rng.uniform(1.0, 8.0)
        X[:, 3] *= rng.uniform(0.0, 1.0)
        egos = [int(r) for r in rng.permutation(n)[: n // 2 + 1]]
        args = (egos, X, lanes, moves, sizes, len(egos))
        fast = beside_rows(rule(), *args)
        assert np.array_equal(fast, beside_rows_python(rule(), *args))
        rows += fast.shape[0]
        v = np.column_stack([X[:, 3] * np.cos(X[:, 2]), X[:, 3] * np.sin(X[:, 2])])
        for e in egos:
            d = np.hypot(*(X[:, :2] - X[e, :2]).T)
            far = reach0 + np.sum((v - v[e]) ** 2, axis=1) / (2.0 * decel)
            screened += int(np.count_nonzero(d > far * (1.0 + 1e-6)))
            near_edge += int(np.count_nonzero(np.abs(d - far) < 1.0))
    assert screened > 5_000 and near_edge > 20 and rows > 50, (screened, near_edge, rows)
