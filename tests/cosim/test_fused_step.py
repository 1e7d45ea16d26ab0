"""The fused step (every substep of a SUMO step in one compiled call) equals the per-substep path.

``Fleet(fused=True)`` (the default) runs :mod:`cosim.control.fused_step`;
``Fleet(fused=False)`` the reference: three compiled calls per substep from Python
(itself checked against the plain loop of one call per piece in
``test_fleet_speedpath.py``). Both call the same compiled cores, so they must agree
bit for bit: tolerance 0.0, not merely 1e-12.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from bench.fleet_replay import fleet_at, make_replay_fleet, record
from cosim.control import fused_step
from cosim.control.fleet import Fleet, VehicleStep
from tests.cosim.test_fleet_speedpath import drive, make_fleet, scene

EQUAL_TOL = 0.0  # same compiled cores, same flags: bit for bit
REPLAY_SCENARIO = "four_way_dense"  # queues and crossings: active, hold and infeasible substeps
REPLAY_S = 120.0
# the scenario's own faster turns and closer followers gave no infeasible substep in 120 s
# (2026-12-21): the replay takes the defaults' turns and followers, so the filter's
# infeasible branch is compared too
REPLAY_OVERRIDES = {
    "planner.lateral_accel_max": 2.5,
    "planner.yaw_rate_max": 0.0,
    "planner.exit_accel": 1.5,
    "planner.headway_time": 1.5,
    "planner.follower_areas": True,
    # with the backup crossing barrier (the default since bval18) the same 120 s had 377
    # active vehicle-substeps and no hold or infeasible one (2026-12-21): the replay keeps
    # h1 so that those branches are compared; the backup rows' fused path is compared in
    # tests/cosim/test_fleet_backup.py
    "cbf.crossing_barrier": "h1",
}
REST_SPEED_MPS = 1e-6  # Fleet.step's "reference at rest"
ARRAYS = ("X", "U", "udot", "reference", "error")
SCALARS = (
    "active",
    "hold",
    "infeasible",
    "invalid",
    "intervention",
    "slack",
    "barrier",
    "distance",
)


def same_scalar(a: float, b: float) -> bool:
    return a == b or (math.isnan(a) and math.isnan(b))


def assert_equal_steps(a: list[VehicleStep], b: list[VehicleStep], where) -> float:
    """Every field of two fleets' step results equal; returns the largest array difference."""
    assert [s.id for s in a] == [s.id for s in b], where
    worst = 0.0
    for x, y in zip(a, b, strict=True):
        for f in ARRAYS:
            d = float(np.abs(getattr(x, f) - getattr(y, f)).max())
            assert d <= EQUAL_TOL, (where, x.id, f, d)
            worst = max(worst, d)
        for f in SCALARS:
            assert same_scalar(getattr(x, f), getattr(y, f)), (where, x.id, f)
    return worst


@pytest.mark.slow
def test_fused_equals_per_substep_on_states_replayed_from_a_dense_run() -> None:
    """Every step of 120 s of four_way_dense (seed 42), replayed from its recorded fleet
    inputs (states, plans, snapshot, warm starts) through both paths: bit for bit, and
    the warm starts the two leave behind are the same. Seen when written: 1142 steps,
    19.3 vehicles on average; vehicle-substeps 3733 active, 743 hold, 77 infeasible;
    1876 vehicle-steps with the reference at rest; largest difference 0.0.
    """
    rec = record(REPLAY_SCENARIO, REPLAY_S, REPLAY_OVERRIDES)
    fused, reference = make_replay_fleet(rec, fused=True), make_replay_fleet(rec, fused=False)
    assert fused.fused and not reference.fused
    plans_a: dict = {}
    plans_b: dict = {}
    mix = {"active": 0, "hold": 0, "infeasible": 0}
    worst = 0.0
    rest = 0  # vehicle-steps whose reference is at rest (Fleet.step's heading branch)
    for k, s in enumerate(rec.steps):
        a = fleet_at(fused, rec, k, plans_a).step(s.t0, s.world)
        b = fleet_at(reference, rec, k, plans_b).step(s.t0, s.world)
        worst = max(worst, assert_equal_steps(a, b, k))
        assert fused._warm_ids == reference._warm_ids
        assert np.array_equal(fused._warm, reference._warm), k
        for name in mix:
            mix[name] += sum(getattr(v, name) for v in a)
        _, vel = fused._references(s.ids, np.array([s.t0 + fused.horizon]))
        rest += int(np.count_nonzero(np.hypot(vel[:, 0, 0], vel[:, 0, 1]) <= REST_SPEED_MPS))
    assert len(rec.steps) > 100
    # the filter's every branch was exercised, so its path was compared
    assert all(n > 0 for n in mix.values()), mix
    assert worst <= EQUAL_TOL
    assert rest > 0  # references at rest: the heading cache of the fused path was compared


def test_fused_equals_per_substep_closed_loop_with_a_join() -> None:
    """The converging scene of test_fleet_speedpath (filter active, a vehicle joining
    mid-scene, two SUMO-driven cars), closed loop: both paths, every step, bit for bit."""
    plans, human = scene()

    def fleet(fused: bool) -> Fleet:
        f = make_fleet()
        return Fleet(f.kernel, f.safety, f.dt, f.substeps, fused=fused)

    a = drive([fleet(True)], plans, human)
    b = drive([fleet(False)], plans, human)
    active = 0
    for k, (x, y) in enumerate(zip(a, b, strict=True)):
        ids = sorted(x)
        assert_equal_steps([x[i] for i in ids], [y[i] for i in ids], k)
        active += sum(s.active for s in x.values())
    assert active > 0


def test_fused_path_reports_the_time_split() -> None:
    """nr_us and qp_us come from the call's wall time split by the cycles counted in it."""
    plans, human = scene()
    out = drive([make_fleet()], plans, human, steps=3)
    for step in out:
        for s in step.values():
            assert s.nr_us > 0.0 and s.qp_us >= 0.0


def test_the_cache_key_covers_every_compiled_callee() -> None:
    """numba keys the cached fused function on its own file and closure only: the closure
    holds a digest of every file whose compiled code or constants it contains."""
    names = {p.name for p in fused_step.dependency_files()}
    assert names == {"_kernel_core.py", "params.py", "fused_step.py"}
    assert len(fused_step.dependency_files()) == 4  # tracker's and cbf's _kernel_core
    fn = fused_step.fused_substeps()
    cells = [c.cell_contents for c in fn.py_func.__closure__]
    assert cells == [fused_step.dependency_digest()]
