"""The backup barrier's pairs follow the relation rule, not the headings alone.

Found by CI (session 18): with ``cbf.crossing_barrier = "backup"`` as the default, the
locked ring of tests/cosim/gridlock.py ended at t = 54.2 s in a two-car wait instead of
the whole ring (h1: 26 cars at 92.2 s). D_C.1 stood inside junction A from t = 24 s,
turning from D2A_0 onto A2B_0, its reference moving on, the filter's hold flag set in
every substep. Replaying the filter on the record's states at t = 26 s named the rows:
the backup rows against A_D.2 and A_D.4, 74 and 118 m back on A_in_0, which merge onto
A2B_0 behind it. Their headings differ by 1.48 rad, so the heading rule made them a
crossing pair; a car standing still arrives "never" at the heading lines' meeting point,
so D_C.1 was the later one, and the first's reachable set, its whole heading ray, ran
through D_C.1: held for good, for its own followers. The rule relates these pairs as
following (a common lane ahead), so the fleet now gives backup rows only to the pairs the
rule relates as crossing (:func:`cosim.control.relations.crossing_pairs`); the rest keep
h1. The states below are the record's (seed 42, ``cosim run RING --until 120``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from cbf import FilterStatus, SafetyFilter
from cosim.control.relations import PairRule, crossing_pairs
from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import lane_relations
from tests.cosim import gridlock

# id, lane, movement, x, y, psi, vx, vy, omega, a, delta, jerk, steer rate (t = 26.0 s)
CARS = [
    ("D_C.1", ":A_1_0", "D2A_0>A2B_0", 148.64365363930153, 152.55325613393674,
     -1.4829363196084604, 0.0, 0.0, 0.0, -0.5461643804164018, 0.002286637894938781,
     0.09421302125792863, -0.004666607948854655),
    ("A_D.2", "A_in_0", "A_in_0>A2B_0", 74.54715245479555, 148.4, 0.0, 3.3718246428149903,
     0.0, 0.0, 0.5089591417867421, 0.0, 0.16338544305900515, 0.0),
    ("A_D.4", "A_in_0", "A_in_0>A2B_0", 30.18070581545678, 148.4, 0.0, 10.985379417648168,
     0.0, 0.0, -2.9957279625522264, 0.0, 0.004244763949948631, 0.0),
    ("D_C.0", "A2B_0", "D2A_0>A2B_0", 156.22072541749702, 148.39620343685016,
     -0.05674021647586914, 1.6236630032063872, 0.09292573430966003, 0.05867265169979833,
     0.40829716429837365, 0.0994038255876366, 3.1941832597789066, -0.10258271981171938),
]  # fmt: skip
LENGTH_M, WIDTH_M = 4.8, 1.8
DRIVE_OFF_JERK = 2.0  # m/s^3
JERK_TOL = 1e-9  # m/s^3: the exact QP's rounding


@pytest.fixture(scope="module")
def ring(tmp_path_factory: pytest.TempPathFactory):
    folder = gridlock.write_ring(tmp_path_factory.mktemp("ring") / "ring")
    (folder / "scenario.toml").write_text('[control_zone]\njunctions = ["all"]\n')
    scenario = load_scenario(folder, {"cbf.crossing_barrier": "backup"})
    rule = PairRule(
        lane_relations(Path(scenario.files.net)),
        scenario.envelope.rule_params(),
        margin=scenario.cbf.margin,
        braking_decel=scenario.cbf.braking_decel,
        barrier_offset=scenario.cbf.barrier_offset,
    )
    return scenario, rule


def filter_call():
    """The fleet's filter rows for ego D_C.1: its own row, then the snapshot's."""
    M = len(CARS)
    Xs = np.array([c[3:9] for c in CARS])
    Us = np.array([c[9:11] for c in CARS])
    rates = np.array([c[11:13] for c in CARS])
    X_all = np.vstack([Xs[:1], Xs])
    U_all = np.vstack([Us[:1], Us])
    Phi_all = np.vstack([rates[:1], np.zeros((M, 2))])
    identity = np.concatenate([[0], np.arange(M)])
    neighbour = np.concatenate([[False], np.ones(M, dtype=bool)])
    return Xs, X_all, U_all, Phi_all, identity, neighbour


def test_the_merging_followers_of_a_turned_leader_are_not_crossing_pairs(ring):
    scenario, rule = ring
    Xs, *_ = filter_call()
    lanes, movements = [c[1] for c in CARS], [c[2] for c in CARS]
    sizes = np.tile([LENGTH_M, WIDTH_M], (len(CARS), 1))
    cbf = scenario.cbf
    table = crossing_pairs(
        rule, [0], Xs, lanes, movements, sizes, 1, np.ones(len(CARS), dtype=bool),
        cbf.sensing_radius, cbf.cone_heading_tol,
    )  # fmt: skip
    assert table.shape == (0, 2), table


def test_with_the_relations_table_the_turned_leader_is_not_held_for_its_followers(ring):
    scenario, rule = ring
    Xs, X_all, U_all, Phi_all, identity, neighbour = filter_call()
    lanes, movements = [c[1] for c in CARS], [c[2] for c in CARS]
    sizes = np.tile([LENGTH_M, WIDTH_M], (len(CARS), 1))
    table = crossing_pairs(
        rule, [0], Xs, lanes, movements, sizes, 1, np.ones(len(CARS), dtype=bool),
        scenario.cbf.sensing_radius, scenario.cbf.cone_heading_tol,
    )  # fmt: skip
    f = SafetyFilter(scenario.cbf)
    args = (X_all, U_all, Phi_all, None, [0], identity, neighbour)
    # the fault, kept visible: by heading alone the standing leader is held
    by_heading = f.filter(*args)
    assert by_heading.status[0] == FilterStatus.HOLD
    related = f.filter(*args, crossing=table)
    assert related.status[0] != FilterStatus.HOLD
    # asked to drive off (brake almost released, nominal jerk DRIVE_OFF_JERK): by heading
    # the hold row keeps the brake on (jerk at most gamma |a|), with the table it goes
    U_all[0, 0] = U_all[1, 0] = -0.01
    Phi_all[0, 0] = DRIVE_OFF_JERK
    held = f.filter(*args)
    free = f.filter(*args, crossing=table)
    assert held.udot[0, 0] <= scenario.cbf.gamma_input * 0.01 + JERK_TOL
    assert free.udot[0, 0] == pytest.approx(DRIVE_OFF_JERK, abs=JERK_TOL)
