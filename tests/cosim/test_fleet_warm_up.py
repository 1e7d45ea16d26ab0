"""A fleet's warm-up loads the compiled relation too, for the argument types a run passes.

Found on 2026-12-21: 120 s runs of ``four_way_dense`` and ``four_way_mixed`` each had one
step of about 1 s at load 12 (0.29 s quiet: ``four_way_dense`` step 238, seven vehicles),
all of it waiting for the fleet. ``NUMBA_DEBUG_CACHE=1`` showed the relation rule's kernel
(``rule_kernel._relate_kernel``) loading from numba's cache at that moment: the first pair
the fleet related exactly. ``Fleet.warm_up`` ran one lone vehicle, which relates no pair,
so a fleet process announced itself with that load still ahead of it, inside a step and
its deadline. Checked in a fresh interpreter, where nothing else has loaded the kernel.
"""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

PROBE = """
import json
from cosim.control import rule_kernel
from cosim.control.relations import _tables
from cosim.runtime.launcher import make_fleet
from cosim.safety.rule import Vehicle
from cosim.scenario.loader import load_scenario
import numpy as np

scenario = load_scenario("four_way_dense")
fleet = make_fleet(scenario, scenario.cbf_enabled)
before = len(rule_kernel._relate_kernel.signatures)
fleet.warm_up()
warmed = len(rule_kernel._relate_kernel.signatures)
tables = _tables(fleet.rule)
lane = next(iter(tables.index))
pair = [
    Vehicle(lane, "", 0.0, 0.0, 0.0, 5.0, 4.5, 1.8),
    Vehicle(lane, "", 6.0, 0.0, 0.0, 5.0, 4.5, 1.8),
]
rule_kernel.relate_many(tables, pair, np.array([[0, 1]]), fleet.rule.params)
print(json.dumps([before, warmed, len(rule_kernel._relate_kernel.signatures)]))
"""


def test_warm_up_loads_the_relation_kernel_with_the_types_of_a_real_relation() -> None:
    result = subprocess.run(
        [sys.executable, "-c", PROBE],
        cwd=ROOT, capture_output=True, text=True, timeout=600, check=False,
    )  # fmt: skip
    assert result.returncode == 0, result.stderr[-3000:]
    before, warmed, after = json.loads(result.stdout.strip().splitlines()[-1])
    assert before == 0  # a fresh interpreter: nothing loaded it yet
    assert warmed == 1  # the warm-up loaded it
    assert after == 1  # and a real relation needed no other specialisation
