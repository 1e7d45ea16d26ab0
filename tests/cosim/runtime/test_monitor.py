"""Safety monitor (cosim/runtime/monitor.py): the closest pair, spacing violations and
footprint overlaps of one step, and the run's tally. Plain arrays, no SUMO."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.runtime.monitor import SCALAR_PAIRS, SafetyMonitor, overlap_pair
from cosim.safety.footprint import overlapping, pair_distances

D_MIN_M = 5.0  # spacing bound between centres
LENGTH_M, WIDTH_M = 4.0, 2.0  # every vehicle's footprint
DIST_TOL_M = 1e-12  # distances are one hypot: exact to rounding


def X_of(*poses: tuple[float, float, float]) -> np.ndarray:
    """States (x, y, psi, vx, vy, omega) at the given centres [m] and headings [rad]."""
    X = np.zeros((len(poses), 6))
    X[:, :3] = poses
    return X


def check(monitor: SafetyMonitor, k: int, X: np.ndarray, automated: list[bool]):
    ids = [f"v{i}" for i in range(len(X))]
    n = len(ids)
    return monitor.check(k, 0.1 * k, ids, X, np.array(automated), [LENGTH_M] * n, [WIDTH_M] * n)


def test_the_closest_pair_with_an_automated_vehicle_is_found_and_tallied() -> None:
    """Breaks if the minimum is taken over the wrong pairs (v1|v2 are both SUMO-driven
    and closest of all, so they do not count), if the distance or pair name is wrong, or
    if the run's minimum is not kept with where it happened."""
    monitor = SafetyMonitor(D_MIN_M)
    X = X_of((0.0, 0.0, 0.0), (30.0, 0.0, 0.0), (31.0, 0.0, 0.0), (0.0, 9.0, 0.0))
    step = check(monitor, 3, X, [True, False, False, False])
    assert step.min_distance == pytest.approx(9.0, abs=DIST_TOL_M)
    assert step.pair == "v0|v3"
    assert step.overlaps == ()
    assert monitor.tally.min_distance == pytest.approx(9.0, abs=DIST_TOL_M)
    assert monitor.tally.min_where[:1] == (3,)
    assert monitor.tally.min_where[2:] == ("v0", "v3", 0.0, 0.0)
    later = check(monitor, 4, X_of((0.0, 0.0, 0.0), (0.0, 12.0, 0.0)), [True, True])
    assert later.min_distance == pytest.approx(12.0, abs=DIST_TOL_M)
    assert monitor.tally.min_where[:1] == (3,)  # the run's minimum stays at step 3


def test_pairs_below_d_min_count_once_per_step_and_by_pair() -> None:
    """Breaks if violations are counted per pair instead of per step, or if a pair at
    d_min or farther counts."""
    monitor = SafetyMonitor(D_MIN_M)
    X = X_of((0.0, 0.0, 0.0), (0.0, 4.0, 0.0), (0.0, -4.5, 0.0), (0.0, 9.0 + D_MIN_M, 0.0))
    check(monitor, 1, X, [True, True, True, True])
    check(monitor, 2, X_of((0.0, 0.0, 0.0), (0.0, D_MIN_M, 0.0)), [True, True])
    assert monitor.tally.violation_steps == 1
    assert monitor.tally.violation_pairs == {("v0", "v1"), ("v0", "v2")}


@pytest.mark.parametrize(
    ("psi", "overlap"),
    [
        (0.0, True),  # B spans x from 1.2 m: into A, which ends at 2 m
        (math.pi / 2, False),  # B spans x from 2.2 m: clear of A
        (math.pi / 4, True),  # a corner of B at (1.08, -0.71) m, inside A
    ],
)
def test_an_overlap_of_two_rotated_rectangles(psi: float, overlap: bool) -> None:
    """A (4 m x 2 m) at the origin along x, B the same 3.2 m ahead rotated by ``psi``:
    their bounding circles always intersect, so only the rotated rectangles decide.
    Breaks if the overlap test ignores the heading or the footprint, or if an overlap is
    not reported and tallied."""
    monitor = SafetyMonitor(D_MIN_M)
    step = check(monitor, 5, X_of((0.0, 0.0, 0.0), (3.2, 0.0, psi)), [True, True])
    assert step.overlaps == ((("v0", "v1"),) if overlap else ())
    assert monitor.tally.overlaps == ([(5, 0.5, "v0", "v1")] if overlap else [])


def test_fewer_than_two_vehicles_or_no_automated_one_has_no_pair() -> None:
    """Breaks if a step without a pair to check reports a distance or touches the tally."""
    monitor = SafetyMonitor(D_MIN_M)
    for X, automated in [
        (X_of((0.0, 0.0, 0.0)), [True]),
        (X_of((0.0, 0.0, 0.0), (1.0, 0.0, 0.0)), [False, False]),
    ]:
        step = check(monitor, 1, X, automated)
        assert (step.min_distance, step.pair, step.overlaps) == (math.inf, "", ())
    assert monitor.tally.min_distance == math.inf and monitor.tally.overlaps == []


def test_sumo_collisions_are_tallied() -> None:
    """Breaks if a collision SUMO reports is dropped."""
    monitor = SafetyMonitor(D_MIN_M)
    monitor.collision(7, 0.7, "a", "b", "collision")
    assert monitor.tally.sumo_collisions == [(7, 0.7, "a", "b", "collision")]


def reference_check(X: np.ndarray, automated: np.ndarray, length: np.ndarray, width: np.ndarray):
    """The figures by :mod:`cosim.safety.footprint` alone (the monitor's numpy form)."""
    ii, jj, d = pair_distances(X[:, :2], automated)
    half = 0.5 * np.hypot(length, width)
    near = d < half[ii] + half[jj]
    hit = overlapping(X[:, :2], X[:, 2], length, width, ii[near], jj[near])
    return d, list(zip(ii[near][hit].tolist(), jj[near][hit].tolist(), strict=True))


@pytest.mark.parametrize("crowd", [4, 12, 40])
def test_the_scalar_overlap_test_and_kept_pairs_give_the_footprint_module_s_figures(crowd) -> None:
    """Breaks if the monitor's faster path (kept pair indices, the separating axes in
    plain floats for a few near pairs, numpy for more) differs from
    ``pair_distances`` + ``overlapping`` in any distance bit or any overlap, on crowds
    packed so that many pairs touch, nearly touch or overlap (from 0 to more than
    ``SCALAR_PAIRS`` near pairs per step)."""
    rng = np.random.default_rng(crowd)
    monitor = SafetyMonitor(D_MIN_M)
    near_counts = set()
    for k in range(300):
        side = rng.uniform(6.0, 10.0 * crowd)
        X = np.zeros((crowd, 6))
        X[:, :2] = rng.uniform(0.0, side, (crowd, 2))
        X[:, 2] = rng.uniform(-math.pi, math.pi, crowd)
        length = rng.choice([4.0, 4.8, 12.0], crowd)
        width = rng.choice([1.8, 2.0, 2.5], crowd)
        automated = rng.random(crowd) < 0.5
        automated[0] = True
        ids = [f"v{i}" for i in range(crowd)]
        step = monitor.check(k, 0.1 * k, ids, X, automated, length.tolist(), width.tolist())
        d, hits = reference_check(X, automated, length, width)
        half = 0.5 * np.hypot(length, width)
        ii, jj, _ = pair_distances(X[:, :2], automated)
        near_counts.add(min(int(np.sum(d < half[ii] + half[jj])), SCALAR_PAIRS + 1))
        assert step.min_distance == float(d.min())  # bit for bit
        assert step.overlaps == tuple((ids[a], ids[b]) for a, b in hits)
    assert near_counts & set(range(1, SCALAR_PAIRS + 1))  # the scalar path was taken
    assert crowd < 12 or SCALAR_PAIRS + 1 in near_counts  # and the array path


def test_one_pair_s_overlap_matches_the_array_test_at_the_touching_limit() -> None:
    """Breaks if ``overlap_pair`` rounds differently from ``overlapping`` where two
    footprints just touch: side by side and nose to tail at their exact contact distance,
    then a rounding step apart, at headings whose cosines are not exact."""
    for psi in (0.0, 0.3, 1.0, math.pi / 2, 2.5):
        c, s = math.cos(psi), math.sin(psi)
        for along, gap in ((0.0, WIDTH_M), (LENGTH_M, 0.0)):
            for nudge in (-1e-12, 0.0, 1e-12, 1e-9):
                off = along + nudge if along else 0.0
                lat = gap + nudge if gap else 0.0
                b = (off * c - lat * s, off * s + lat * c)
                X = X_of((0.0, 0.0, psi), (b[0], b[1], psi))
                L, W = np.full(2, LENGTH_M), np.full(2, WIDTH_M)
                want = bool(overlapping(X[:, :2], X[:, 2], L, W, np.array([0]), np.array([1]))[0])
                got = overlap_pair((0.0, 0.0, psi, LENGTH_M, WIDTH_M), (*b, psi, LENGTH_M, WIDTH_M))
                assert got == want, (psi, along, gap, nudge)


def _district(rng: np.random.Generator, m: int, spread: float) -> tuple[np.ndarray, np.ndarray]:
    """``m`` vehicles on the lanes of a grid ``spread`` [m] wide, some queued closer than
    d_min and some overlapping; about a fifth SUMO-driven."""
    X = np.zeros((m, 6))
    lane = rng.integers(0, 12, m)
    pos = rng.uniform(0.0, spread, m)
    X[:, 0] = np.where(lane < 6, pos, lane * spread / 12)
    X[:, 1] = np.where(lane < 6, lane * spread / 6 + 3.2 * (lane % 2), pos)
    X[:, 2] = rng.uniform(-math.pi, math.pi, m)
    return X, rng.random(m) < 0.8


@pytest.mark.parametrize(("m", "spread", "long_m"), [(150, 600.0, 0.0), (300, 400.0, 18.0)])
def test_a_district_of_vehicles_gives_the_figures_of_every_pair(monkeypatch, m, spread, long_m):
    """From BAND_VEHICLES vehicles on, only the pairs within reach along both axes are
    computed: the same closest pair, distance (bit for bit), violations, overlaps (in the
    same order) and tally as every pair's, over steps of a random district; with a few
    18 m vehicles the reach grows past their footprints. Breaks if the band drops a pair
    that counts, or orders the pairs differently (another closest pair on a tie)."""
    from cosim.runtime import monitor as mon

    rng = np.random.default_rng(19)
    lengths = np.full(m, LENGTH_M)
    if long_m:
        lengths[:10] = long_m
    ids = [f"v{i}" for i in range(m)]
    band, full = SafetyMonitor(D_MIN_M), SafetyMonitor(D_MIN_M)
    steps = []
    for k in range(12):
        X, automated = _district(rng, m, spread)
        X[1] = X[0] + (0.0, 7.0, 0.0, 0.0, 0.0, 0.0)  # a tie of the closest distance below
        X[3] = X[2] + (0.0, 7.0, 0.0, 0.0, 0.0, 0.0)
        automated[:4] = True
        args = (k, 0.1 * k, ids, X, automated, list(lengths), [WIDTH_M] * m)
        monkeypatch.setattr(mon, "BAND_VEHICLES", 2)
        got = band.check(*args)
        monkeypatch.setattr(mon, "BAND_VEHICLES", 10**9)
        want = full.check(*args)
        assert got == want
        assert repr(got.min_distance) == repr(want.min_distance)
        _, _, d = pair_distances(X[:, :2], automated)
        assert got.min_distance == d.min()
        steps.append(got)
    assert band.tally == full.tally
    assert sum(len(s.overlaps) for s in steps) > 0 and band.tally.violation_steps > 0


def test_vehicles_all_farther_apart_than_the_reach_fall_back_to_every_pair(monkeypatch) -> None:
    """No pair within the band's reach: the closest pair is still found (every pair is
    computed), not infinity."""
    from cosim.runtime import monitor as mon

    monkeypatch.setattr(mon, "BAND_VEHICLES", 2)
    m = 120
    X = X_of(*[(100.0 * i, 50.0 * (i % 3), 0.0) for i in range(m)])
    step = check(SafetyMonitor(D_MIN_M), 0, X, [True] * m)
    assert step.min_distance == pytest.approx(math.hypot(100.0, 50.0), abs=DIST_TOL_M)
    assert step.pair == "v0|v1"
