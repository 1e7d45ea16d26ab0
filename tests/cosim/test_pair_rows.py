"""The filter's rows by relation: which pairs of a fleet step get the lateral row
(:mod:`cosim.control.relations`), on the hand-built lane table of the rule's tests."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.control.relations import LATERAL_REACH, TURNING_YAW_RATE, PairRule, beside_rows
from cosim.safety.rule import RuleParams
from tests.cosim.rule_testlib import LANE_WIDTH_M, network

LENGTH_M, WIDTH_M = 4.8, 1.8
MARGIN_M = 0.1
RULE = PairRule(network(), RuleParams(), margin=MARGIN_M, braking_decel=4.0)


def world(*cars):
    """Snapshot arrays of cars given as (lane, movement, x, y, psi, v)."""
    X = np.array([[x, y, psi, v, 0.0, 0.0] for _, _, x, y, psi, v in cars], dtype=float)
    lanes = [c[0] for c in cars]
    movements = [c[1] for c in cars]
    sizes = np.tile([LENGTH_M, WIDTH_M], (len(cars), 1))
    return X, lanes, movements, sizes


def test_cars_on_adjacent_lanes_get_the_lateral_row_with_the_normal_towards_the_ego():
    X, lanes, movements, sizes = world(
        ("E_0", "", 500.0, 0.0, 0.0, 10.0), ("E_1", "", 502.0, LANE_WIDTH_M, 0.0, 14.0)
    )
    rows = beside_rows(RULE, [0, 1], X, lanes, movements, sizes, offset=2)
    assert rows.shape == (2, 6)
    d_lat = WIDTH_M + RuleParams().lateral_clearance + MARGIN_M
    np.testing.assert_allclose(rows[0], [0, 2 + 1, 0.0, -1.0, d_lat, LENGTH_M + LATERAL_REACH])
    np.testing.assert_allclose(rows[1], [1, 2 + 0, 0.0, 1.0, d_lat, LENGTH_M + LATERAL_REACH])


def test_following_crossing_and_far_pairs_keep_the_spacing_row():
    X, lanes, movements, sizes = world(
        ("E_0", "E_0>X_0", 990.0, 0.0, 0.0, 10.0),
        ("E_0", "E_0>X_0", 975.0, 0.0, 0.0, 10.0),  # following, same lane
        ("S_0", "S_0>N_0", 1010.0, -20.0, math.pi / 2, 10.0),  # crossing ahead of both
        ("E_1", "", 300.0, LANE_WIDTH_M, 0.0, 10.0),  # beside, but 690 m away
    )
    rows = beside_rows(RULE, [0], X, lanes, movements, sizes, offset=1)
    assert rows.shape == (0, 6)


def test_an_ego_missing_from_the_snapshot_gets_no_lateral_row():
    X, lanes, movements, sizes = world(
        ("E_0", "", 500.0, 0.0, 0.0, 10.0), ("E_1", "", 502.0, LANE_WIDTH_M, 0.0, 14.0)
    )
    rows = beside_rows(RULE, [-1, 1], X, lanes, movements, sizes, offset=2)
    assert rows[:, 0].tolist() == [1.0]


def test_the_opposing_lane_is_beside_with_the_normal_from_each_ego():
    X, lanes, movements, sizes = world(
        ("E_1", "", 500.0, LANE_WIDTH_M, 0.0, 13.0),
        ("W_0", "", 510.0, 2 * LANE_WIDTH_M, math.pi, 13.0),
    )
    rows = beside_rows(RULE, [0, 1], X, lanes, movements, sizes, offset=2)
    assert rows.shape == (2, 6)
    # E_1 is south of W_0: its normal points south (-y), W_0's north (+y)
    assert rows[0, 3] == pytest.approx(-1.0) and rows[1, 3] == pytest.approx(1.0)


def test_a_world_message_gives_the_fleet_what_the_rule_needs():
    """The sim's world message (lane and size per vehicle) becomes the fleet's snapshot,
    and from it the beside rows of the adjacent-lane pair (the fleet node's path)."""
    from cosim.bus import messages as msg
    from cosim.runtime.fleet_node import world_snapshot

    X, lanes, movements, sizes = world(
        ("E_0", "", 500.0, 0.0, 0.0, 10.0), ("E_1", "", 502.0, LANE_WIDTH_M, 0.0, 14.0)
    )
    w = msg.World(
        schema=msg.SCHEMA, run="r", step=0, t=0.0, ids=["a", "s"],
        automated=msg.pack([True, False], msg.FLAG), controlled=msg.pack([True, False], msg.FLAG),
        X=msg.pack(X), U=msg.pack([0.0] * 4), movement=movements, s=msg.pack([math.nan] * 2),
        lane=lanes, size=msg.pack(sizes),
    )  # fmt: skip
    w = msg.decode(msg.World, msg.encode(w))
    snap = world_snapshot(w, X, np.zeros((2, 2)), {"a": 0, "s": 1})
    assert snap.lanes == ["E_0", "E_1"] and snap.sizes is not None
    rows = beside_rows(RULE, [0], snap.X, snap.lanes, snap.movements, snap.sizes, offset=1)
    assert rows[:, :2].tolist() == [[0.0, 2.0]]
    old = msg.World(**{**{f: getattr(w, f) for f in w.__struct_fields__}, "lane": [], "size": b""})
    assert world_snapshot(old, X, np.zeros((2, 2)), {}).lanes is None  # spacing rows only


def test_a_turning_beside_pair_gets_no_row_at_all():
    """Reach 0: the kernel gives the pair neither the lateral nor the spacing row (the
    fixed normal would read the motion along two curved paths as lateral)."""
    X, lanes, movements, sizes = world(
        ("E_0", "", 500.0, 0.0, 0.0, 10.0), ("E_1", "", 502.0, LANE_WIDTH_M, 0.0, 14.0)
    )
    X[1, 5] = 2.0 * TURNING_YAW_RATE
    rows = beside_rows(RULE, [0, 1], X, lanes, movements, sizes, offset=2)
    assert rows.shape == (2, 6) and np.all(rows[:, 5] == 0.0)


def test_a_beside_pair_at_an_angle_gets_no_row_at_all():
    X, lanes, movements, sizes = world(
        ("E_0", "", 500.0, 0.0, 0.0, 10.0), ("E_1", "", 502.0, LANE_WIDTH_M, 0.0, 14.0)
    )
    X[1, 2] = 0.3  # beside by its lanes, heading 0.3 rad off the ego's
    rows = beside_rows(RULE, [0], X, lanes, movements, sizes, offset=2)
    assert rows.shape[0] <= 1 and np.all(rows[:, 5] == 0.0)
