"""The fleet's beside table (:func:`cosim.control.relations.beside_rows`, which skips the
paths of pairs that cannot be anything but beside) equals the plain one
(:func:`cosim.control.relations.beside_rows_reference`, every candidate pair through
:func:`cosim.safety.rule.relate_pairs`) bit for bit, on the real four_way lane table.

Why a fast path at all: relating the pairs in Python each SUMO step made the fleet's
median step 4.1 ms against 1.5 ms before the relation rows (docs/measured.md).
"""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from cosim.control import rule_kernel
from cosim.control.relations import PairRule, beside_rows, beside_rows_reference
from cosim.safety.rule import RuleParams
from cosim.sumo.junction import lane_relations

ROOT = Path(__file__).resolve().parents[2]
NET = ROOT / "sumo_scenarios" / "four_way" / "four_way.net.xml"
LANES = lane_relations(NET)
MARGIN_M = 0.1
FLEETS = 300
NEAR_JUNCTION_M = 70.0  # vehicles are placed within this of the junction's centre


def movements_of(table):
    """Every movement ``"<incoming>><outgoing>"`` of the table, by the lanes on it."""
    by_lane: dict[str, list[str]] = {}
    for lane_id, info in table.lanes.items():
        if info.internal:
            continue
        for first in info.next:
            if not table.lanes[first].internal:
                continue
            path = [lane_id, first]
            while table.lanes[path[-1]].internal and table.lanes[path[-1]].next:
                path.append(table.lanes[path[-1]].next[0])
            movement = f"{lane_id}>{path[-1]}"
            if table.chain(movement) is None:
                continue
            for k in table.chain(movement):
                by_lane.setdefault(k, []).append(movement)
    return by_lane


MOVEMENTS = movements_of(LANES)
CENTRE = np.concatenate([i.shape for i in LANES.lanes.values() if i.internal]).mean(axis=0)


def fleet(rng: np.random.Generator, n: int):
    """n vehicles on random lanes near the junction: lateral offsets up to a lane change,
    headings along the lane or across it, some turning, some without a movement, some
    long; the snapshot arrays :func:`beside_rows` takes."""
    ids = sorted(LANES.lanes)
    X, lanes, moves, sizes = [], [], [], []
    while len(lanes) < n:
        lane_id = ids[rng.integers(len(ids))]
        info = LANES.lanes[lane_id]
        s = rng.uniform(0.0, info.length)
        x = np.interp(s, info.cumulative, info.shape[:, 0])
        y = np.interp(s, info.cumulative, info.shape[:, 1])
        if math.hypot(x - CENTRE[0], y - CENTRE[1]) > NEAR_JUNCTION_M:
            continue
        i = min(int(np.searchsorted(info.cumulative, s, side="right")) - 1, len(info.shape) - 2)
        tx, ty = info.shape[i + 1] - info.shape[i]
        psi = math.atan2(ty, tx)
        lateral = rng.choice([0.0, rng.normal(0.0, 0.3), rng.uniform(-1.7, 1.7)])
        x, y = x - lateral * math.sin(psi), y + lateral * math.cos(psi)
        psi += rng.choice([0.0, rng.normal(0.0, 0.1), rng.uniform(-math.pi, math.pi)])
        options = MOVEMENTS.get(lane_id, [])
        move = options[rng.integers(len(options))] if options and rng.random() < 0.8 else ""
        yaw = rng.choice([0.0, rng.normal(0.0, 0.02)])
        X.append([x, y, psi, rng.uniform(0.0, 15.0), 0.0, yaw])
        lanes.append(lane_id if rng.random() < 0.97 else "not_a_lane")
        moves.append(move)
        sizes.append([12.0, 2.5] if rng.random() < 0.1 else [4.8, 1.8])
    return np.array(X), lanes, moves, np.array(sizes)


def test_the_fast_table_equals_the_reference_bit_for_bit_on_random_fleets(monkeypatch):
    rule = PairRule(LANES, RuleParams(), margin=MARGIN_M, braking_decel=4.0)
    calls = {"exact": 0}  # pairs related exactly (compiled: rule_kernel.relate_arrays)
    exact = rule_kernel.relate_arrays

    def counted(*args, **kwargs):
        calls["exact"] += int(args[5].shape[0])
        return exact(*args, **kwargs)

    monkeypatch.setattr(rule_kernel, "relate_arrays", counted)
    rng = np.random.default_rng(16)
    rows = skipped = 0
    for _ in range(FLEETS):
        n = int(rng.integers(2, 40))
        X, lanes, moves, sizes = fleet(rng, n)
        egos = [int(r) if rng.random() < 0.9 else -1 for r in rng.permutation(n)[: n // 2 + 1]]
        offset = len(egos)
        ref = beside_rows_reference(rule, egos, X, lanes, moves, sizes, offset)
        before = calls["exact"]
        fast = beside_rows(rule, egos, X, lanes, moves, sizes, offset)
        assert fast.dtype == ref.dtype == np.float64
        assert fast.shape == ref.shape
        assert np.array_equal(fast, ref)  # exact: same bits, same order
        rows += ref.shape[0]
        skipped += ref.shape[0] - (calls["exact"] - before)
    # the fleets exercise both ways of finding a beside pair: without paths and exactly
    # (on the ordinary-road four_way about a fifth of the rows go without paths: opposing
    # lanes 3.2 m apart leave less room above the corridor than the median's 4.4 m did)
    assert rows > 1000
    assert skipped > rows // 10
    assert calls["exact"] > 1000


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["four_way_mixed", "four_way_dense"])
def test_the_fast_table_equals_the_reference_every_step_of_a_run(scenario, tmp_path):
    """Every fleet step of 60 s of a shipped scenario, both tables from the same snapshot."""
    proc = subprocess.run(
        [sys.executable, str(ROOT / "tests" / "cosim" / "pair_rows_replay.py"), scenario,
         "60", str(tmp_path / "run")],
        cwd=ROOT, capture_output=True, text=True, timeout=900, check=False,
    )  # fmt: skip
    tally = json.loads(proc.stdout.strip().splitlines()[-1])
    assert tally["calls"] > 400
    assert tally["rows"] > 0
    assert tally["mismatches"] == 0
    assert tally["python_mismatches"] == 0
