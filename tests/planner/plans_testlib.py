"""Comparing the plans of two sequences of planner updates."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from planner.scheduler import PlannerUpdate


def assert_same_plans(first: Sequence[PlannerUpdate], second: Sequence[PlannerUpdate]) -> None:
    """Every update's plans equal bit for bit: ids, arrival, revision, status, trajectory."""
    for a, b in zip(first, second, strict=True):
        assert [p.vehicle_id for p in a.plans] == [p.vehicle_id for p in b.plans]
        for pa, pb in zip(a.plans, b.plans, strict=True):
            assert (pa.arrival_time, pa.revision, pa.status) == (
                pb.arrival_time,
                pb.revision,
                pb.status,
            )
            ta, tb = pa.trajectory.to_arrays(), pb.trajectory.to_arrays()
            for key in ta:
                assert np.array_equal(ta[key], tb[key]), key
