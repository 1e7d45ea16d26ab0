"""The report's chunk-at-once pair figures against the same figures taken one step at a
time: the pairs of :func:`cosim.report.spacing.step_pairs` against
:func:`cosim.safety.footprint.pair_distances` of each step, and spacing and the relation
rule (no lanes) of a table given whole against the same table given one step per chunk
(a chunk of one step is what the figures were computed on before they went chunk-wide).
"""

from __future__ import annotations

import itertools
import json

import numpy as np
import pyarrow as pa

from cosim.report import spacing
from cosim.report.episodes import relation_episodes_chunks
from cosim.report.spacing import spacing_from_chunks, step_blocks, step_pairs
from cosim.safety.footprint import pair_distances
from cosim.safety.rule import RuleParams

DT = 0.1


def table(seed: int, steps: int = 200) -> pa.Table:
    """Vehicles on a 30 m square, a few steps empty or with one vehicle, moving slowly so
    that pairs stay below the bounds for several steps (episodes) and some overlap."""
    rng = np.random.default_rng(seed)
    n = 12
    xy = rng.uniform(0.0, 30.0, (n, 2))
    rows: dict[str, list] = {k: [] for k in ("step", "t", "id", "automated", "x", "y", "psi",
                                             "vx", "a", "length", "width")}  # fmt: skip
    auto = rng.random(n) < 0.5
    for k in range(steps):
        xy += rng.normal(0.0, 0.3, xy.shape)
        present = rng.random(n) < (0.05 if k % 37 == 0 else 0.8)
        for v in np.flatnonzero(present):
            for key, value in (
                ("step", k), ("t", round(k * DT, 3)), ("id", f"v{v}"),
                ("automated", bool(auto[v])), ("x", xy[v, 0]), ("y", xy[v, 1]),
                ("psi", float(rng.uniform(-np.pi, np.pi))), ("vx", 5.0), ("a", 0.0),
                ("length", 4.8), ("width", 1.8),
            ):  # fmt: skip
                rows[key].append(value)
    return pa.table(rows)


def one_step_chunks(t: pa.Table) -> list[pa.Table]:
    step = t["step"].to_numpy()
    return [t.filter(pa.array(step == k)) for k in np.unique(step)]


def test_step_pairs_are_each_steps_pairs_in_order() -> None:
    t = table(1)
    step = t["step"].to_numpy()
    auto = t["automated"].to_numpy(zero_copy_only=False)
    xy = np.stack([t["x"].to_numpy(), t["y"].to_numpy()], -1)
    want_i, want_j = [], []
    for k in np.unique(step):
        rows = np.flatnonzero(step == k)
        ii, jj, _ = pair_distances(xy[rows], auto[rows])
        want_i.append(rows[ii])
        want_j.append(rows[jj])
    ii, jj = step_pairs(step, auto)
    assert np.array_equal(ii, np.concatenate(want_i))
    assert np.array_equal(jj, np.concatenate(want_j))
    assert step_pairs(np.array([3]), np.array([True]))[0].size == 0


def test_step_blocks_cover_whole_steps_in_order_within_the_pair_bound() -> None:
    step = table(4)["step"].to_numpy()
    for limit in (1, 40, 10**9):
        blocks = step_blocks(step, limit)
        assert blocks[0][0] == 0 and blocks[-1][1] == step.size
        assert all(hi == lo for (_, hi), (lo, _) in itertools.pairwise(blocks))
        for lo, hi in blocks:
            assert lo == 0 or step[lo - 1] != step[lo]  # whole steps
            sizes = np.unique(step[lo:hi], return_counts=True)[1]
            pairs = sizes * (sizes - 1) // 2
            assert pairs[:-1].sum() <= limit or len(sizes) == 1
    assert len(step_blocks(step, 10**9)) == 1
    assert step_blocks(np.zeros(0, np.int32)) == []


def test_chunk_figures_equal_the_step_by_step_figures(monkeypatch) -> None:
    """Given whole, in blocks of a few steps (a small pair bound), and one step a chunk."""
    monkeypatch.setattr(spacing, "MAX_BLOCK_PAIRS", 500)
    for seed in (2, 3):
        t = table(seed)
        for d_min in (3.0, 6.0):
            whole = spacing_from_chunks([t], d_min, DT)
            steps = spacing_from_chunks(one_step_chunks(t), d_min, DT)
            assert whole["spacing_violations"] > 0 and whole["spacing_episodes"]["count"] > 0
            assert json.dumps(whole) == json.dumps(steps)
        assert whole["overlaps"], "no footprint overlap: the overlap test compared nothing"
        params = RuleParams(d_min=6.0)
        whole_rel = relation_episodes_chunks(lambda t=t: [t], None, params)
        steps_rel = relation_episodes_chunks(lambda t=t: one_step_chunks(t), None, params)
        assert whole_rel["episodes"]["count"] > 0
        assert json.dumps(whole_rel) == json.dumps(steps_rel)
