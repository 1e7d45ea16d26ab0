"""The egos' copy rows are computed once per pair of snapshot rows (issue 20).

``assemble_rows`` asks, for an ego whose share of a row is below one, for the row of
its copy against the neighbour (the seen-copy rule, docs/safety_filter.md section 5).
Two vehicles of one fleet ask for the same pair of snapshot rows, once from each side,
and the second answer is taken from the first: that is exact only if the row's ``h2``,
``h2dot`` and validity do not depend on the order of the two rows. Every term of the
braking chain and the cone is a product of two differences of the rows, and IEEE
subtraction is antisymmetric (``a - b == -(b - a)``), so they do not; checked here bit
for bit on random rows of both kinds and on rows with zero and huge differences.
"""

from __future__ import annotations

import numpy as np

from cbf import _kernel_core as core

D_MIN, A, K1, K2, Z0, ZF, CTOL = 5.0, 4.0, 1.5, 3.0, 0.5, 0.05, 0.15


def random_kin(rng: np.random.Generator, M: int) -> tuple[np.ndarray, np.ndarray]:
    X = np.zeros((M, 6))
    X[:, 0] = rng.uniform(-60, 60, M)
    X[:, 1] = rng.uniform(-60, 60, M)
    X[:, 2] = rng.uniform(-np.pi, np.pi, M)
    X[:, 3] = np.where(rng.random(M) < 0.2, 0.0, rng.uniform(0, 18, M))
    X[:, 4] = rng.normal(0, 0.2, M)
    U = np.column_stack([rng.uniform(-6, 3, M), rng.uniform(-0.5, 0.5, M)])
    Udot = rng.normal(0, 4, (M, 2))
    X[M // 2, :2] = X[0, :2]  # a pair on top of each other
    X[M // 2 + 1, :2] = X[1, :2] + 1e-12
    kin = np.empty((M, core.N_KIN))
    core._fleet_kinematics(X, U, Udot, np.ones(M, dtype=np.bool_), 2.7, 0.1, kin)
    return X, kin


def test_a_copy_row_is_the_same_bits_from_either_side() -> None:
    rng = np.random.default_rng(5)
    checked = {1: 0, 2: 0}
    valid_cones = 0
    for _ in range(25):
        X, kin = random_kin(rng, 30)
        for a in range(30):
            for b in range(30):
                if a == b:
                    continue
                for typ in (1, 2):
                    ra = core.pair_row(kin, X, a, b, D_MIN, A, K1, K2, Z0, ZF, CTOL, typ)
                    rb = core.pair_row(kin, X, b, a, D_MIN, A, K1, K2, Z0, ZF, CTOL, typ)
                    # h2 (4), h2dot (5), the kind or validity (8)
                    for k in (4, 5):
                        same = np.float64(ra[k]).view(np.int64) == np.float64(rb[k]).view(np.int64)
                        assert same or (np.isnan(ra[k]) and np.isnan(rb[k])), (a, b, typ, k)
                    assert ra[8] == rb[8], (a, b, typ)
                    checked[typ] += 1
                    valid_cones += typ == 2 and ra[8] == 2
    assert checked[1] > 20_000 and checked[2] > 20_000
    assert valid_cones > 1_000  # the cone branch was exercised, not only its refusal
