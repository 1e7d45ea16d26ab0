"""``assemble_rows`` visits only the rows that can be a neighbour, in row order (issue 19).

On the heavy grid (150 vehicles in one fleet) the filter's arrays hold the 150 egos and
the snapshot's 150 rows, and every ego's neighbour scan went over all 300 of them,
testing each one's identity, neighbour flag and validity before its distance, and
looked for its own neighbour copy by a second scan of all rows: two loops of N + M
per ego and substep. And the cache of the copies' rows was four (N + M)^2 arrays, 2.3
MB per substep. It now lists the valid neighbour rows once per call (ascending, with
their positions), tests every distance of that list in one loop, finds each ego's copy
in a table by identity (the scan of the list when the identities span too wide a
range), and keeps the copies' rows in a small hash table by the pair of rows (a full
table computes the row again: the same bits from either order, test_copy_rows.py). The
rows are taken in the same order with the same tests on the same values, so the
outputs are the same bits; the order matters: once K rows are full a
row replaces the least critical one, and the slots' order is the QP's.

Checked against a plain enumeration written here (every row in order, the old tests
in the old order, the slot rule), on random scenes with invalid rows, rows that are
not neighbours, duplicate identities, rows beyond the sensing radius and more than K
neighbours in range; and the copy table against the scan (identities shifted far
apart, which takes the scan).
"""

from __future__ import annotations

import numpy as np
import pytest

from cbf import FilterParams
from cbf import _kernel_core as core

K = 8


def scene(rng: np.random.Generator, N: int, M: int, span: float = 150.0):
    T = N + M
    X = np.zeros((T, 6))
    X[:, 0] = rng.uniform(-span, span, T)
    X[:, 1] = rng.uniform(-span, span, T)
    X[:, 2] = rng.uniform(-np.pi, np.pi, T)
    X[:, 3] = np.where(rng.random(T) < 0.2, 0.0, rng.uniform(0, 15, T))
    X[:, 4] = rng.normal(0, 0.1, T)
    X[N:, :2][: N // 2] = X[: N // 2, :2] + rng.normal(0, 0.3, (N // 2, 2))  # copies
    U = np.column_stack([rng.uniform(-6, 3, T), rng.uniform(-0.3, 0.3, T)])
    Udot = rng.normal(0, 3, (T, 2))
    coop = rng.random(T) < 0.8
    ident = np.concatenate([np.arange(N), N + np.arange(M)]).astype(np.int64)
    ident[N : N + N // 2] = np.arange(N // 2)  # the egos' copies share their identity
    ident[N + N // 2] = 1  # a second copy of ego 1, after its first
    nbok = np.concatenate([np.zeros(N, dtype=bool), rng.random(M) < 0.9])
    valid = rng.random(T) < 0.95
    valid[:N] = True
    valid[N] = False  # ego 0's copy is invalid: no copy seen
    ctrl = np.arange(N, dtype=np.int64)
    return X, U, Udot, coop, ident, nbok, valid, ctrl


def run(X, U, Udot, coop, ident, nbok, valid, ctrl, prm):
    N = ctrl.shape[0]
    out = {
        "G": np.empty((N, K, 2)),
        "b": np.empty((N, K)),
        "nbr": np.empty((N, K), dtype=np.int64),
        "dist": np.empty((N, K)),
        "H1": np.empty((N, K)),
        "H2": np.empty((N, K)),
        "lo": np.empty((N, 2)),
        "hi": np.empty((N, 2)),
        "hold": np.empty(N, dtype=np.bool_),
    }
    o = out
    out["dropped"] = core.assemble_rows(
        X, U, Udot, coop, ident, nbok, valid, ctrl, prm, o["G"], o["b"], o["nbr"], o["dist"],
        o["H1"], o["H2"], o["lo"], o["hi"], o["hold"], np.zeros((0, core.N_BESIDE)),
        np.zeros((0, 2), dtype=np.int64), False,
    )  # fmt: skip
    return out


def plain_slots(X, U, Udot, ident, nbok, valid, ctrl, prm):
    """Each ego's neighbour rows, slots and dropped count the plain way: every row in
    order, the identity / neighbour / validity tests, then the distance, then the slot
    rule (K filled in order, then the least critical by h1 replaced)."""
    T = X.shape[0]
    kin = np.empty((T, core.N_KIN))
    core._fleet_kinematics(
        X, U, Udot, valid, prm[core.F_WHEELBASE], prm[core.F_VSTILL], kin
    )  # fmt: skip
    R = prm[core.F_RADIUS]
    nbrs, dropped = [], []
    for i in ctrl:
        slots: list[tuple[int, float]] = []
        n_drop = 0
        for j in range(T):
            if j == i or not valid[j] or not nbok[j] or ident[j] == ident[i]:
                continue
            dx = kin[i, core.KX] - kin[j, core.KX]
            dy = kin[i, core.KY] - kin[j, core.KY]
            if dx * dx + dy * dy > R * R:
                continue
            h1 = core.pair_row(
                kin, X, i, j, prm[core.F_DMIN], prm[core.F_BRAKE], prm[core.F_KAPPA1],
                prm[core.F_KAPPA2], prm[core.F_OFFSET], prm[core.F_ZFLOOR], prm[core.F_CONETOL],
                0,
            )[3]  # fmt: skip
            if len(slots) < K:
                slots.append((j, h1))
                continue
            n_drop += 1
            worst = max(range(K), key=lambda k: (slots[k][1], -k))
            if slots[worst][1] <= h1:
                continue
            slots[worst] = (j, h1)
        nbrs.append([j for j, _ in slots] + [-1] * (K - len(slots)))
        dropped.append(n_drop)
    return np.array(nbrs, dtype=np.int64), np.array(dropped, dtype=np.int64)


@pytest.mark.parametrize(("seed", "span"), [(s, 150.0) for s in range(5)] + [(7, 30.0)])
def test_the_rows_scanned_are_the_plain_scan_in_its_order(seed: int, span: float) -> None:
    """(span 30 m: every row in range of every ego, more copies' rows than the table keeps)"""
    rng = np.random.default_rng(seed)
    prm = FilterParams(max_neighbours=K).vector()
    args = scene(rng, N=40, M=60, span=span)
    got = run(*args, prm)
    X, U, Udot, _, ident, nbok, valid, ctrl = args
    nbr, dropped = plain_slots(X, U, Udot, ident, nbok, valid, ctrl, prm)
    assert np.array_equal(got["nbr"], nbr)
    assert np.array_equal(got["dropped"], dropped)
    assert dropped.sum() > 0  # more than K in range somewhere: the slot rule was exercised
    assert (nbr >= 0).sum() > 4 * ctrl.shape[0]


def bits(out: dict) -> dict:
    return {k: np.ascontiguousarray(v).view(np.uint8) for k, v in out.items()}


@pytest.mark.parametrize("seed", range(4))
def test_the_copy_table_equals_the_scan(seed: int) -> None:
    """Identities shifted 10**12 apart span too wide a range for the table: the scan of
    the candidates finds each ego's copy; every output the same bits either way."""
    rng = np.random.default_rng(100 + seed)
    prm = FilterParams(max_neighbours=K).vector()
    X, U, Udot, coop, ident, nbok, valid, ctrl = scene(rng, N=30, M=50)
    table = run(X, U, Udot, coop, ident, nbok, valid, ctrl, prm)
    spread = np.where(ident % 2 == 0, ident, ident + 10**12).astype(np.int64)
    scan = run(X, U, Udot, coop, spread, nbok, valid, ctrl, prm)
    for key, value in bits(table).items():
        assert np.array_equal(value, bits(scan)[key]), key
    # the copies matter here: a scene without them gives other rows
    alone = run(X, U, Udot, coop, np.arange(ident.shape[0], dtype=np.int64), nbok, valid,
                ctrl, prm)  # fmt: skip
    assert not np.array_equal(alone["b"], table["b"])
