"""The compiled relation (:func:`cosim.control.rule_kernel.relate_many`) equals the rule's
numpy reference (:func:`cosim.safety.rule.relate`): kind, leader and right of way, on
random pairs of the four_way table, on degenerate pairs (at rest, same pose, non-finite),
at the boundary of each threshold to the last bit, and on every pair of a recorded run.

Why compiled: on four_way_dense the pairs related exactly (1880 in the replay, 1370 of
them beside, 450 crossing, 60 following) were most of the fleet's pair rows, 83-90 us of
CPU per vehicle and SUMO step of the 150-190 us marginal cost (docs/measured.md, "The
fleet step by part"); a cache keyed on both vehicles' exact state had no hits.
"""

from __future__ import annotations

import math
import re
import subprocess
import sys
from collections import Counter

import numpy as np
import pytest

from cosim.control import rule_kernel
from cosim.control.rule_kernel import RuleTables, relations_of
from cosim.safety.rule import PairRelation, RuleParams, Vehicle, relate
from tests.cosim.test_pair_rows_fast import LANES, ROOT, fleet

PARAMS = RuleParams()
TABLES = RuleTables.of(LANES)
FLEETS = 40
MIN_OF_EACH = 200  # the random pairs must give every kind this often
MIN_RUN_PAIRS = 10_000  # 60 s of mixed or dense traffic: 14830 and 34241 pairs measured


def vehicles_of(X: np.ndarray, lanes: list[str], moves: list[str], sizes: np.ndarray):
    return [
        Vehicle(lanes[r], moves[r], float(X[r, 0]), float(X[r, 1]), float(X[r, 2]),
                float(X[r, 3]), float(sizes[r, 0]), float(sizes[r, 1]))
        for r in range(len(lanes))
    ]  # fmt: skip


def reference(vs: list[Vehicle], pairs) -> list[PairRelation | type[Exception]]:
    out: list[PairRelation | type[Exception]] = []
    for a, b in pairs:
        try:
            out.append(relate(LANES, vs[a], vs[b], PARAMS))
        except Exception as exc:  # the same error is what is compared
            out.append(type(exc))
    return out


def compiled(vs: list[Vehicle], pairs) -> list[PairRelation | type[Exception]]:
    """One compiled call for all pairs; if it raises, each pair alone (to name the error)."""
    try:
        return list(relations_of(TABLES, vs, np.array(pairs).reshape(-1, 2), PARAMS))
    except Exception:
        out: list[PairRelation | type[Exception]] = []
        for p in pairs:
            try:
                out.extend(relations_of(TABLES, vs, np.array([p]), PARAMS))
            except Exception as exc:
                out.append(type(exc))
        return out


def test_random_pairs_relate_as_the_reference():
    rng = np.random.default_rng(2020)
    kinds: Counter[str] = Counter()
    for _ in range(FLEETS):
        n = int(rng.integers(2, 25))
        vs = vehicles_of(*fleet(rng, n))
        pairs = [(a, b) for a in range(n) for b in range(n) if a != b]
        ref, got = reference(vs, pairs), compiled(vs, pairs)
        for p, r, g in zip(pairs, ref, got, strict=True):
            assert g == r, (p, vs[p[0]], vs[p[1]])
            assert isinstance(r, PairRelation)
            kinds[r.kind] += 1
    assert min(kinds[k] for k in rule_kernel.KINDS) >= MIN_OF_EACH, kinds


def test_degenerate_pairs_relate_as_the_reference():
    rng = np.random.default_rng(7)
    X, lanes, moves, sizes = fleet(rng, 24)
    base = vehicles_of(X, lanes, moves, sizes)
    cases: list[tuple[Vehicle, Vehicle]] = []
    for v in base:
        cases.append((v, v._replace(v=0.0)))  # same pose, at rest
        cases.append((v, v._replace(movement="")))  # same pose, no movement
        for w in base[:6]:
            cases.append((v._replace(v=0.0), w._replace(x=v.x, y=v.y, psi=v.psi)))  # same centre
        cases.append((v, v._replace(width=0.0, length=0.0)))
        cases.append((v, v._replace(lane="no such lane")))
        for field in ("x", "y", "psi", "width"):
            for bad in (math.nan, math.inf, -math.inf):
                cases.append((v, base[0]._replace(**{field: bad})))
                cases.append((base[1]._replace(**{field: bad}), v))
    vs = [u for pair in cases for u in pair]
    pairs = [(2 * i, 2 * i + 1) for i in range(len(cases))]
    ref, got = reference(vs, pairs), compiled(vs, pairs)
    assert got == ref
    assert any(isinstance(r, type) for r in ref)  # some non-finite input raises there


def _bisect(make, lo: float, hi: float) -> tuple[float, float] | None:
    """Adjacent floats t0 < t1 in [lo, hi] at which the reference's relation of the pair
    ``make(t)`` changes, or None when it is the same at both ends."""
    r_lo = relate(LANES, *make(lo), PARAMS)
    if relate(LANES, *make(hi), PARAMS) == r_lo:
        return None
    while np.nextafter(lo, hi) < hi:
        mid = 0.5 * (lo + hi)
        if mid in (lo, hi):
            break
        if relate(LANES, *make(mid), PARAMS) == r_lo:
            lo = mid
        else:
            hi = mid
    return lo, hi


def _moves(a: Vehicle, b: Vehicle) -> dict:
    """Ways to move b by a parameter t, with the range of t searched."""
    c, s = math.cos(b.psi), math.sin(b.psi)
    return {
        "sideways": (lambda t: (a, b._replace(x=b.x - t * s, y=b.y + t * c)), -6.0, 6.0),
        "turned": (lambda t: (a, b._replace(psi=b.psi + t)), -1.0, 1.0),
        "along": (lambda t: (a, b._replace(x=b.x + t * c, y=b.y + t * s)), -8.0, 8.0),
        "wider": (lambda t: (a, b._replace(width=t)), 0.0, 8.0),
    }


def _boundary_pairs(rng: np.random.Generator, each: int):
    """Pairs exactly at a threshold of the reference: one vehicle moved sideways (the
    corridor and crossing distances), turned (the heading tolerance), moved along (the
    look-ahead, the projections), or widened (the corridor's width), by bisection to
    adjacent floats of the parameter; at least ``each`` pairs of every move."""
    found: list[tuple[str, Vehicle, Vehicle]] = []
    by_move: Counter[str] = Counter()
    for _ in range(400):
        if len(by_move) == 4 and min(by_move.values()) >= each:
            break
        a, b = vehicles_of(*fleet(rng, 2))
        if a.lane == b.lane:
            continue
        if rng.random() < 0.7:  # b near a: the corridor and crossing tests decide
            b = b._replace(x=a.x + rng.uniform(-5.0, 5.0), y=a.y + rng.uniform(-5.0, 5.0))
        for name, (make, lo, hi) in _moves(a, b).items():
            if by_move[name] >= each:
                continue
            hit = _bisect(make, lo, hi)
            if hit is not None:
                for t in (*hit, np.nextafter(hit[0], -np.inf), np.nextafter(hit[1], np.inf)):
                    found.append((name, *make(float(t))))
                    by_move[name] += 1
    return found


def test_pairs_at_each_threshold_relate_as_the_reference():
    cases = _boundary_pairs(np.random.default_rng(11), 12)
    by_move = Counter(name for name, _, _ in cases)
    assert min(by_move[m] for m in ("sideways", "turned", "along", "wider")) >= 12, by_move
    vs = [u for _, a, b in cases for u in (a, b)]
    pairs = [(2 * i, 2 * i + 1) for i in range(len(cases))]
    ref, got = reference(vs, pairs), compiled(vs, pairs)
    assert got == ref
    # the bisection found both sides of a change of verdict, in the reference's kinds
    assert len({r.kind for r in ref if isinstance(r, PairRelation)}) >= 3


@pytest.mark.slow
@pytest.mark.parametrize("scenario", ["four_way_mixed", "four_way_dense"])
def test_every_pair_of_a_recorded_run_relates_as_the_reference(scenario, tmp_path):
    """60 s of a shipped scenario: every pair of every step, both ways."""
    out = tmp_path / scenario
    subprocess.run(
        [sys.executable, "-m", "cosim", "run", scenario, "--until", "60", "--out", str(out),
         "--quiet", "--no-html"],
        cwd=ROOT, capture_output=True, text=True, timeout=1800, check=False,
    )  # fmt: skip
    proc = subprocess.run(
        [sys.executable, str(ROOT / "bench" / "rule_kernel_runs.py"), str(out)],
        cwd=ROOT, capture_output=True, text=True, timeout=3600, check=False,
    )  # fmt: skip
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    found = re.search(r"(\d+) pairs \((.*)\), mismatches (\d+)", proc.stdout)
    assert found is not None, proc.stdout
    assert int(found.group(1)) >= MIN_RUN_PAIRS and int(found.group(3)) == 0, proc.stdout
    assert "'following'" in found.group(2) and "'crossing'" in found.group(2)
