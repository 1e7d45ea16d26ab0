"""``bench/policy_cost.py``'s planned-delay mean leaves out the held vehicles' safe plans.

Found with ``cbf.crossing_barrier = "backup"`` (docs/efficiency.md, "The backup barrier of
a crossing pair"): the bench's planned-delay mean was NaN at 3500 veh/h. It averaged
``plan.delay`` over the last plan of every vehicle still in the zone at the end; a vehicle
held before the entry (the check cap's or the stale hold's safe plan, ``_hold``) has no
slot, so its plan's arrival and earliest arrival are both ``inf`` and its delay is
``inf - inf = NaN``. The mean is now over the plans that have a slot, and the held ones
are counted apart (``held_plans_at_end``).
"""

from __future__ import annotations

import math

import numpy as np

from bench import policy_cost
from planner import ProfileStatus
from planner.scheduler import VehicleState
from tests.planner.test_policy import THROUGH_W, _fresh, built, geometry  # noqa: F401

START_M = 50.0  # raw arc length of the vehicle on its approach
SPEED_MPS = 10.0


def test_a_held_vehicles_safe_plan_is_counted_apart_not_averaged(built):  # noqa: F811
    planner = _fresh(built["fcfs"])
    state = VehicleState("P", THROUGH_W, START_M, SPEED_MPS)
    planned = planner.update(0.0, [state]).plans[0]
    held = planner._hold(0.0, VehicleState("H", THROUGH_W, START_M, SPEED_MPS), START_M, 1, 0, [])
    assert held is not None and held.status == ProfileStatus.HOLD
    assert math.isfinite(planned.delay) and math.isnan(held.delay)
    assert math.isnan(float(np.mean([planned.delay, held.delay])))  # the bench's old mean
    delays, n_held = policy_cost.planned_delays([planned, held])
    assert delays == [planned.delay] and n_held == 1
    assert policy_cost.planned_delays([]) == ([], 0)
