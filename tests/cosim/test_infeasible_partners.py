"""``bench/infeasible_partners.py`` names the partner of an infeasible step's binding row,
on the recorded state of the four_way_mixed encounter it was written for.

Found in ``cosim run four_way_mixed --set cbf.crossing_barrier=backup --set
planner.barrier_window=rule`` (seed 42, docs/efficiency.md, "four_way_mixed's infeasible
substeps with settings S, traced"): 90 of the run's 121 infeasible substeps are W_E_0.4
(automated, through from the minor road at 13.89 m/s inside the junction) from t = 361.0
s, against S_W_1.4, a SUMO-driven left-turner of the major road at 16.8 m/s 46 m away.
Up to the snapshot of t = 360.8 s the relation rule relates the pair beside (the
left-turner's 40 m path ahead does not reach the through lane) and the perpendicular pair
has no row at all; at t = 360.9 s it is crossing and the spacing row appears with h1 =
-4.4 m/s, born violated beyond what the ego's braking can correct (its heading is almost
perpendicular to the line of centres). The states below are the record's.
"""

from __future__ import annotations

import pytest

from bench import infeasible_partners as ip
from cosim.scenario.loader import load_scenario

pytestmark = pytest.mark.filterwarnings("ignore::RuntimeWarning")

COLUMNS = ("step", "t", "id", "automated", "lane", "movement", "x", "y", "psi", "vx")
# (step, t, id, automated, lane, movement, x, y, psi, vx, a, cbf_infeasible): the record
ROWS = [
    (3607, 360.8, "S_W_1.4", False, "S2C_1", "S2C_1>C2W_1", 1.6, -47.76367231990505,
     1.5707963267948966, 16.773406567852582, 0.09392392241860392, 0),
    (3607, 360.8, "W_E_0.4", True, ":C_13_0", "W2C_0>C2E_0", -11.350834984877125, -4.8,
     0.0, 13.889999998976625, -5.192684013486519e-09, 0),
    (3608, 360.9, "S_W_1.4", False, "S2C_1", "S2C_1>C2W_1", 1.6, -46.08703143230587,
     1.5707963267948966, 16.766408875991694, -0.06997691860888722, 0),
    (3608, 360.9, "W_E_0.4", True, ":C_13_0", "W2C_0>C2E_0", -9.961834984996447, -4.8,
     0.0, 13.889999998715004, -4.955570932655571e-10, 0),
    (3609, 361.0, "S_W_1.4", False, "S2C_1", "S2C_1>C2W_1", 1.6, -44.42132254020458,
     1.5707963267948966, 16.657088921012857, -1.0931995497883662, 0),
    (3609, 361.0, "W_E_0.4", True, ":C_13_0", "W2C_0>C2E_0", -8.577834985127426, -4.8,
     0.0, 13.739999998665448, -3.0000000004955565, 10),
]  # fmt: skip
H1_AT_ONSET = -4.39  # m/s, the spacing row's h1 at the snapshot of t = 360.9 s
H1_TOL = 0.01  # m/s


def _record() -> ip.Record:
    table: dict[str, list] = {c: [] for c in COLUMNS}
    for c in ("vy", "omega", "a", "delta", "length", "width", "cbf_infeasible"):
        table[c] = []
    for r in ROWS:
        for c, v in zip(COLUMNS, r[:10], strict=True):
            table[c].append(v)
        table["vy"].append(0.0)
        table["omega"].append(0.0)
        table["a"].append(r[10])
        table["delta"].append(0.0)
        table["length"].append(4.8)
        table["width"].append(1.8)
        table["cbf_infeasible"].append(r[11])
    return ip.Record(table)


@pytest.fixture(scope="module")
def replay():
    scenario = load_scenario(
        "four_way_mixed",
        {"cbf.crossing_barrier": "backup", "planner.barrier_window": "rule"},
    )
    rule, flt = ip.replayer(scenario)
    rec = _record()
    return lambda row: ip.replay_step(rec, scenario, rule, flt, row)


def test_the_step_at_the_rules_onset_is_the_sumo_driven_left_turners_spacing_row(replay):
    ev = replay(5)  # W_E_0.4 at t = 361.0 s: the step from the snapshot of 360.9 s
    assert ev["replay_infeasible"] and ev["replay_substep"] == 0
    assert ev["partner"] == "S_W_1.4" and not ev["partner_automated"]
    assert ev["row"] == "spacing" and ev["role"] == "first"
    assert ev["h1"] == pytest.approx(H1_AT_ONSET, abs=H1_TOL)
    assert ev["margin"] < 0.0 and ev["rows_infeasible_alone"] == 1


def test_one_step_before_the_pair_has_no_row(replay):
    ev = replay(3)  # W_E_0.4 at t = 360.9 s: the rule relates the pair beside
    assert ev["error"] == "no row" and ev["substeps"] == 0
