"""The fleet with ``cbf.crossing_barrier = "backup"``: the compiled rows keep the fused step.

With ``backup_rows = "compiled"`` (the default) the backup rows are placed inside the
compiled row assembly, so the fleet keeps its fused compiled step; ``backup_rows =
"python"`` places them with the reference :func:`cbf.barriers.backup_rows` and the fleet
calls ``SafetyFilter.filter`` per substep. The two paths give the same trajectories bit
for bit."""

from __future__ import annotations

import numpy as np

from cbf import FilterParams, SafetyFilter
from cosim.control.fleet import Fleet
from tests.cosim.test_fleet_speedpath import drive, make_fleet, scene


def backup_fleet(rows: str) -> Fleet:
    base = make_fleet()
    params = FilterParams(crossing_barrier="backup", backup_rows=rows)
    return Fleet(base.kernel, SafetyFilter(params), base.dt, base.substeps)


def test_the_backup_option_changes_the_rows_and_both_row_paths_agree_bit_for_bit():
    """The converging scene of test_fleet_speedpath (crossing automated vehicles, two
    SUMO-driven cars, a vehicle joining while the filter acts): the compiled rows run on the
    fused step and the Python rows on the per-substep path; every state and applied rate of
    every step is the same bits, every output is finite, and some step's rate differs from
    the shipped filter's (the option acts)."""
    plans, human = scene()
    compiled, python = backup_fleet("compiled"), backup_fleet("python")
    assert compiled.safety is not None and not compiled.safety.python_rows
    assert python.safety is not None and python.safety.python_rows
    a = drive([compiled], plans, human)
    p = drive([python], plans, human)
    h1 = drive([make_fleet()], plans, human)
    differs = False
    for x, y, z in zip(a, p, h1, strict=True):
        assert x.keys() == y.keys()
        for vid, s in x.items():
            assert np.all(np.isfinite(s.X)) and np.all(np.isfinite(s.udot))
            assert np.array_equal(s.X, y[vid].X) and np.array_equal(s.udot, y[vid].udot)
            if vid in z and not np.array_equal(s.udot, z[vid].udot):
                differs = True
    assert differs


def test_the_compiled_rows_keep_the_fused_step(monkeypatch):
    """With the compiled rows the fleet never calls ``SafetyFilter.filter`` (the fused
    kernel places the rows); with the Python rows it does, once per substep."""
    plans, human = scene()
    calls = {"n": 0}
    original = SafetyFilter.filter

    def counted(self, *args, **kwargs):
        calls["n"] += 1
        return original(self, *args, **kwargs)

    monkeypatch.setattr(SafetyFilter, "filter", counted)
    drive([backup_fleet("compiled")], plans, human, steps=5)
    assert calls["n"] == 0
    drive([backup_fleet("python")], plans, human, steps=5)
    assert calls["n"] > 0
