"""The fleet with ``cbf.crossing_barrier = "backup"``: its filter places rows in Python, so
the fleet calls ``SafetyFilter.filter`` per substep instead of the fused compiled step."""

from __future__ import annotations

import numpy as np

from cbf import FilterParams, SafetyFilter
from cosim.control.fleet import Fleet
from tests.cosim.test_fleet_speedpath import drive, make_fleet, scene


def test_the_backup_option_takes_the_filters_python_path_and_changes_the_rows():
    """The converging scene of test_fleet_speedpath (crossing automated vehicles, two
    SUMO-driven cars): with the option the fleet's path is SafetyFilter.filter (not the
    fused kernel, which does not have the option), every output is finite, and some step's
    rate differs from the shipped filter's (the option acts)."""
    plans, human = scene()
    base = make_fleet()
    backup = Fleet(
        base.kernel, SafetyFilter(FilterParams(crossing_barrier="backup")), base.dt, base.substeps
    )
    assert backup.safety is not None and backup.safety.python_rows
    assert base.safety is not None and not base.safety.python_rows
    a = drive([backup], plans, human)
    b = drive([make_fleet()], plans, human)
    differs = False
    for x, y in zip(a, b, strict=True):
        for vid, s in x.items():
            assert np.all(np.isfinite(s.X)) and np.all(np.isfinite(s.udot))
            if vid in y and not np.array_equal(s.udot, y[vid].udot):
                differs = True
    assert differs
