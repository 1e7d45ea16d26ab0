"""The pair split when each vehicle sees the other as a snapshot copy (the fleet's call).

A fleet filters its vehicles at their current state with their nominal rates, but
every neighbour, its own fleet's too, is the world snapshot's copy with an assumed
rate of zero (docs/cosim.md, "Equivalence"). Two automated vehicles split a pair row
by authority. If each one only took its share of the row as it sees it, the part of
each vehicle's own nominal rate that the other does not know about would be covered
only by that share. The filter makes each vehicle own all of its deviation from the
copy the others see: ``H(ego) >= (1 - rho) H(copy)`` (docs/safety_filter.md, section 5).
"""

from __future__ import annotations

import numpy as np
import pytest

from cbf import FilterParams, SafetyFilter
from cbf.barriers import pair_barrier, vehicle_kinematics

ROW_TOL = 1e-6  # the pair's true row value may fall below zero by this [m/s^4]


def true_row(prm: FilterParams, X, U, udot) -> float:
    """h2dot + kappa2 h2 of the pair (0, 1) under both vehicles' applied rates."""
    kin = []
    for q in range(2):
        psi, V = X[q, 2], X[q, 3]
        acc, jerk, _ = vehicle_kinematics(
            psi, V, U[q, 0], U[q, 1], udot[q, 0], udot[q, 1], prm.wheelbase, prm.standstill_speed
        )
        vel = np.array(
            [np.cos(psi) * V - np.sin(psi) * X[q, 4], np.sin(psi) * V + np.cos(psi) * X[q, 4]]
        )
        kin.append((X[q, :2], vel, acc, jerk))
    (p0, v0, a0, j0), (p1, v1, a1, j1) = kin
    _, _, _, h2, h2dot = pair_barrier(
        p0 - p1,
        v0 - v1,
        a0 - a1,
        j0 - j1,
        prm.d_min + prm.margin,
        prm.braking_decel,
        prm.kappa1,
        prm.barrier_offset,
        1e-3,
    )
    return h2dot + prm.kappa2 * h2


def scene():
    """A follower closing at 4 m/s on a leader 9 m ahead; the trackers pull them together."""
    X = np.array(
        [
            [0.0, 0.0, 0.0, 9.0, 0.0, 0.0],  # follower
            [9.0, 0.0, 0.0, 5.0, 0.0, 0.0],  # leader
        ]
    )
    U = np.array([[-1.0, 0.0], [0.0, 0.0]])
    Phi = np.array([[30.0, 0.0], [-30.0, 0.0]])  # follower speeds up, leader brakes
    return X, U, Phi


@pytest.mark.parametrize("backend", ["fast", "reference"])
def test_the_pair_row_holds_when_each_sees_the_other_as_a_copy(backend) -> None:
    X, U, Phi = scene()
    prm = FilterParams()
    f = SafetyFilter(prm, backend=backend)
    # rows 0, 1: the vehicles as they are (ego rows, not neighbours);
    # rows 2, 3: the copies the other one sees, with the assumed rate zero
    res = f.filter(
        np.vstack([X, X]),
        np.vstack([U, U]),
        np.vstack([Phi, np.zeros((2, 2))]),
        controlled=[0, 1],
        identity=[0, 1, 0, 1],
        neighbour=[False, False, True, True],
    )
    assert true_row(prm, X, U, Phi) < -50.0  # the nominal rates alone break the row
    assert true_row(prm, X, U, res.udot) >= -ROW_TOL
    # the same pair in the plain call (each sees the other's nominal rate): the split
    # is the joint minimum-norm correction and the row holds as well
    plain = f.filter(X, U, Phi, controlled=[0, 1])
    assert true_row(prm, X, U, plain.udot) >= -ROW_TOL


def test_an_ego_nobody_sees_takes_the_whole_correction() -> None:
    X, U, Phi = scene()
    prm = FilterParams()
    f = SafetyFilter(prm)
    # only the leader's copy is visible: the follower acts alone, as behind a
    # SUMO-driven car, whatever the leader does
    alone = f.filter(
        np.vstack([X, X[1:]]),
        np.vstack([U, U[1:]]),
        np.vstack([Phi, [[0.0, 0.0]]]),
        controlled=[0],
        identity=[0, 1, 1],
        neighbour=[False, False, True],
    )
    behind_human = f.filter(
        np.vstack([X[:1], X[1:]]),
        np.vstack([U[:1], U[1:]]),
        np.vstack([Phi[:1], [[0.0, 0.0]]]),
        automated=[True, False],
        controlled=[0],
    )
    assert np.allclose(alone.udot[0], behind_human.udot[0], atol=1e-12)
