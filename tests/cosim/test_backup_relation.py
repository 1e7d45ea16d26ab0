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

With that alone the ring still locked early (t = 60 s), at a merge inside junction C: C_B.2,
through on C_in_0 at 11.5 m/s, was braked by its h1 row against B_A.1, standing at the line
on B2C_0 to turn onto the same lane C2D_0 (a merge, so following under the rule, B_A.1 the
leader: nearer the common lane), stopped 3.8 m into the junction, and B_A.1 drove up to
5.10 m from it: both held for good. A merge whose leader is still on its incoming lane is a
crossing of two approaches (the waiting car is passed by the arriving one), so it keeps the
backup row until the leader enters the junction (``_merge_before_the_leader_enters``);
with that the ring locks round the block at t = 74.7 s, as with h1 (92.2 s).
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
BRAKING_JERK = 1.0  # m/s^3: h1 brakes the arriving car at least this hard at t = 27.0 s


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


def relation_table(scenario, rule, cars):
    """The fleet's crossing table for the first of ``cars`` as the ego (its snapshot row 0,
    the others after it, every vehicle automated)."""
    Xs = np.array([c[3:9] for c in cars])
    lanes, movements = [c[1] for c in cars], [c[2] for c in cars]
    sizes = np.tile([LENGTH_M, WIDTH_M], (len(cars), 1))
    return crossing_pairs(
        rule, [0], Xs, lanes, movements, sizes, 1, np.ones(len(cars), dtype=bool),
        scenario.cbf.sensing_radius, scenario.cbf.cone_heading_tol,
    )  # fmt: skip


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
    table = relation_table(scenario, rule, CARS)
    assert table.shape == (0, 2), table


def test_with_the_relations_table_the_turned_leader_is_not_held_for_its_followers(ring):
    scenario, rule = ring
    _, X_all, U_all, Phi_all, identity, neighbour = filter_call()
    table = relation_table(scenario, rule, CARS)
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


# t = 27.0 s of the run with the relation's crossing pairs only (C_B.2 the ego)
MERGE = [
    ("C_B.2", "C_in_0", "C_in_0>C2D_0", 227.1258046444828, 201.60023814582166,
     3.141440053407282, 11.459771404852837, -0.00294881772437101, -0.0028222390288094763,
     0.5094643998845084, -0.0012816314424373212, 0.0, 0.0037209800320834527),
    ("B_A.1", "B2C_0", "B2C_0>C2D_0", 201.59999998405064, 191.0593494026037,
     1.5707963355841363, 0.0, 0.0, 0.0, -0.5000841785093176, 0.0, 0.00017179287615842753,
     0.0),
]  # fmt: skip


def test_a_merge_whose_leader_waits_at_the_line_keeps_the_backup_row(ring):
    """C_B.2 arriving at 11.5 m/s passes B_A.1 waiting at the line of the same merge: with
    the backup row (C_B.2 the first, neutral) its filter leaves its cruise alone; with h1
    (the pair as following) it brakes it, for the car it passes."""
    scenario, rule = ring
    cars = MERGE
    Xs = np.array([c[3:9] for c in cars])
    Us = np.array([c[9:11] for c in cars])
    table = relation_table(scenario, rule, cars)
    assert table.tolist() == [[0, 2]]  # ego slot 0, B_A.1's snapshot row after the ego's
    X_all, U_all = np.vstack([Xs[:1], Xs]), np.vstack([Us[:1], Us])
    Phi_all = np.zeros((len(cars) + 1, 2))
    identity = np.array([0, 0, 1])
    neighbour = np.array([False, True, True])
    f = SafetyFilter(scenario.cbf)
    args = (X_all, U_all, Phi_all, None, [0], identity, neighbour)
    with_backup = f.filter(*args, crossing=table)
    as_following = f.filter(*args, crossing=np.zeros((0, 2), dtype=np.int64))
    assert with_backup.status[0] == FilterStatus.INACTIVE
    assert as_following.status[0] == FilterStatus.ACTIVE
    assert as_following.udot[0, 0] < -BRAKING_JERK
