"""bench/sim_parts.py's marginal cost by part: the fits recover known lines and name what
each part grows with."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

BENCH = Path(__file__).resolve().parents[2] / "bench" / "sim_parts.py"
FIT_TOL = 1e-6  # us: exact data, so only rounding in the least squares


@pytest.fixture(scope="module")
def sim_parts():
    spec = importlib.util.spec_from_file_location("sim_parts_under_test", BENCH)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


def _rows(n_range, replans_of):
    """Per step: n active, its re-plans, and three parts in seconds: a line in n, a line
    in the pairs, a line in the re-plans; steps outside 10-40 are far off every line."""
    rows = []
    for n in n_range:
        r = replans_of(n)
        lin = 0.5e-3 + 10e-6 * n
        pairs = 0.2e-3 + 1e-6 * n * (n - 1) / 2
        plan = 0.1e-3 + 50e-6 * r
        if not 10 <= n <= 40:
            lin = pairs = plan = 1.0  # must be left out of the fits
        rows.append((n, r, {"lin": lin, "pairs": pairs, "plan": plan, "flat": 0.3e-3}))
    return rows


def test_slopes_recover_lines_and_name_growth(sim_parts):
    # re-plans vary with the step but not in step with n, so the joint fit separates them
    rows = _rows([n for n in range(0, 60) for _ in range(3)], lambda n: (n * 7) % 5)
    fits = sim_parts.slopes(rows, 10, 40)
    lin, pairs, plan, flat = fits["lin"], fits["pairs"], fits["plan"], fits["flat"]
    assert lin["fixed_ms"] == pytest.approx(0.5, abs=FIT_TOL)
    assert lin["us_per_vehicle"] == pytest.approx(10.0, abs=FIT_TOL)
    assert lin["r2"] == pytest.approx(1.0, abs=1e-9)
    assert lin["grows"] == "linear"
    assert pairs["joint_us_per_pair"] == pytest.approx(1.0, abs=FIT_TOL)
    assert pairs["joint_us_per_vehicle"] == pytest.approx(0.0, abs=FIT_TOL)
    assert pairs["grows"] == "with pairs"
    assert plan["joint_us_per_replan"] == pytest.approx(50.0, abs=FIT_TOL)
    assert flat["grows"] == "fixed"
    assert fits["_steps"]["steps"] == 31 * 3  # only the steps with 10-40 active


def test_slopes_want_enough_steps_in_range(sim_parts):
    rows = _rows(range(0, 10), lambda n: 0)  # none with 10-40 active
    assert sim_parts.slopes(rows, 10, 40) == {}


def test_load_correction_takes_out_a_drift_that_grows_with_the_vehicles(sim_parts):
    """four_way_dense fills up over the run while the shared machine's load drifts: a part
    that does not grow looks as if it did, until each step is divided by its load factor
    (the calibration's rolling median over the run's median)."""
    rows = []
    for q in range(600):
        n = 10 + q // 20  # 10 -> 39 active over the run
        load = 1.0 + q / 600  # the machine twice as slow at the end
        parts = {"flat": 0.3e-3 * load, sim_parts.CALIBRATION: 20e-6 * load}
        rows.append((n, 0, parts))
    raw = sim_parts.slopes(rows, 10, 40)["flat"]
    assert raw["us_per_vehicle"] > 3.0  # the drift, taken for growth
    factors = sim_parts.load_factors(rows)
    fixed = sim_parts.slopes(rows, 10, 40, factors)["flat"]
    # the rolling window lags the drift by at most half a window at the run's ends
    assert abs(fixed["us_per_vehicle"]) < 0.1 * raw["us_per_vehicle"]
    assert fixed["grows"] == "fixed"
