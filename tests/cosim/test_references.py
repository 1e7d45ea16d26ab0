"""ReferenceBatch (compiled) equals planner.TrajectoryBatch bit for bit."""

from __future__ import annotations

import math

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.control.references import ReferenceBatch, _blocks_of
from planner import Trajectory, TrajectoryBatch
from tests.cosim.test_fleet_speedpath import line

# times of a fleet step: substeps + horizon, off the grid of round numbers
STEP_TIMES = 12.0 + 1.0 / 3.0 + 0.01 * np.arange(11)


def curve(seed: int, pieces: int, start: float) -> Trajectory:
    """A random smooth-ish trajectory: cubic path pieces and a cubic speed profile."""
    rng = np.random.default_rng(seed)
    path_breaks = np.concatenate(([0.0], np.cumsum(rng.uniform(0.5, 20.0, pieces))))
    path_c = rng.normal(0.0, 0.05, (4, pieces, 2))
    path_c[2] = rng.normal(0.0, 1.0, (pieces, 2))
    path_c[3] = rng.normal(0.0, 50.0, (pieces, 2))
    n_prof = max(1, pieces // 2)
    prof_breaks = start + np.concatenate(([0.0], np.cumsum(rng.uniform(0.1, 5.0, n_prof))))
    prof_c = rng.normal(0.0, 0.1, (4, n_prof))
    prof_c[2] = rng.uniform(0.0, 14.0, n_prof)
    prof_c[3] = np.cumsum(rng.uniform(0.0, 30.0, n_prof))
    return Trajectory.from_arrays(
        {
            "path_breaks": path_breaks,
            "path_coefficients": path_c,
            "profile_breaks": prof_breaks,
            "profile_coefficients": prof_c,
        }
    )


def assert_same(trajectories: list[Trajectory], times: np.ndarray) -> None:
    want_r, want_v = TrajectoryBatch(trajectories).evaluate(times)
    got_r, got_v = ReferenceBatch(trajectories).evaluate(times)
    assert np.array_equal(got_r, want_r)
    assert np.array_equal(got_v, want_v)


def test_straight_lines_at_fleet_step_times() -> None:
    plans = [line(-30.0, 0.0, 0.3 * k, 10.0 + k, start=-1.0 / 3.0) for k in range(7)]
    assert_same(plans, STEP_TIMES)


def test_before_the_start_after_the_end_and_on_breaks() -> None:
    plans = [curve(k, 3 + k, start=-2.0 * k) for k in range(6)]
    breaks = np.concatenate([p.profile.breaks for p in plans])
    times = np.concatenate(([-1e4, -50.0, 1e4], breaks, np.nextafter(breaks, math.inf)))
    assert_same(plans, times)


@settings(max_examples=60, deadline=None)
@given(
    seeds=st.lists(st.integers(0, 10_000), min_size=1, max_size=40),
    t0=st.floats(-20.0, 200.0, allow_nan=False),
)
def test_any_batch_any_time(seeds: list[int], t0: float) -> None:
    """Up to 40 rows (the offset search of the batch rounds more at later rows)."""
    plans = [curve(s, 1 + s % 9, start=(s % 13) - 6.0) for s in seeds]
    assert_same(plans, t0 + 0.01 * np.arange(11) + 0.3)


def test_a_row_is_the_same_wherever_it_sits() -> None:
    plans = [curve(k, 5, start=0.0) for k in range(30)]
    alone_r, alone_v = ReferenceBatch(plans[-1:]).evaluate(STEP_TIMES)
    all_r, all_v = ReferenceBatch(plans).evaluate(STEP_TIMES)
    assert np.array_equal(alone_r[0], all_r[-1]) and np.array_equal(alone_v[0], all_v[-1])


def test_arc_lengths_and_rest_headings_equal_the_trajectory() -> None:
    """The arc lengths equal ``profile.position(t)`` and ``path.heading(s)`` then equals
    ``Trajectory.heading(t)`` bit for bit (the fleet's at-rest heading cache relies on it)."""
    plans = [curve(k, 4 + k % 3, start=-3.0 + k) for k in range(12)]
    times = np.concatenate((STEP_TIMES, [-40.0, 500.0]))
    _, _, S = ReferenceBatch(plans).evaluate_with_arc_length(times)
    for row, plan in enumerate(plans):
        for j, t in enumerate(times):
            assert S[row, j] == plan.profile.position(t)
            assert float(plan.path.heading(S[row, j])) == float(plan.heading(t))


def _arrays(batch: ReferenceBatch) -> list[np.ndarray]:
    return [batch._pb, batch._pstart, batch._pc, batch._sb, batch._sstart, batch._sc]


def test_the_kept_rows_of_each_trajectory_are_never_stale() -> None:
    """The fleet rebuilds its batch whenever a vehicle joins, leaves or gets a new plan
    (on the heavy grid at 150 active the references' mean step is 1.1-1.2 ms against a
    median of 0.2-0.3 ms: the rebuilds, 0.85 ms each at load 8); each trajectory's
    stacked rows are now kept between batches by the trajectory's id (issue 19). A batch
    built from the kept rows must be the fresh batch's arrays bit for bit after every
    change (a plan replaced, a vehicle gone, one added, the order changed), keep only the
    current trajectories, and never take the rows of an entry whose trajectory is another
    object (an id of a trajectory gone, reused)."""
    plans = [curve(seed, 3 + seed % 5, start=seed * 0.1) for seed in range(8)]
    kept: dict = {}
    changes = [
        plans[:5],
        [*plans[:4], curve(50, 6, 0.0)],  # vehicle 4's plan replaced
        plans[1:4],  # one gone
        plans[1:4] + plans[6:8],  # two added
        plans[7:0:-2],  # another order
    ]
    for trajectories in changes:
        fresh, cached = ReferenceBatch(trajectories), ReferenceBatch(trajectories, kept)
        for a, b in zip(_arrays(fresh), _arrays(cached), strict=True):
            assert a.dtype == b.dtype and np.array_equal(a.view(np.uint8), b.view(np.uint8))
        assert set(kept) == {id(t) for t in trajectories}
        r0, v0, s0 = fresh.evaluate_with_arc_length(STEP_TIMES)
        r1, v1, s1 = cached.evaluate_with_arc_length(STEP_TIMES)
        assert np.array_equal(r0, r1) and np.array_equal(v0, v1) and np.array_equal(s0, s1)
    # an entry under a trajectory's id that holds another trajectory is not used
    other = curve(99, 4, 0.0)
    target = plans[2]
    kept = {id(target): _blocks_of(other)}
    batch = ReferenceBatch([target], kept)
    assert np.array_equal(batch._sc, ReferenceBatch([target])._sc)
    assert kept[id(target)].trajectory is target
