"""The lane table built from a real network (cosim/sumo/junction.py ``lane_relations``)
and the rule on four_way_mixed's geometry: lanes 3.2 m apart, a priority junction."""

from __future__ import annotations

import math

from cosim.safety.rule import RuleParams, Vehicle, relate
from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import lane_relations

P = RuleParams()
SOUTH, EAST, NORTH = -math.pi / 2, 0.0, math.pi / 2


def _car(lane, x, y, psi, movement=""):
    return Vehicle(lane, movement, x, y, psi, 10.0, 4.8, 1.8)


def test_four_way_mixed_lanes_successors_and_right_of_way() -> None:
    """N2C_0 leads to the right turn and the straight internal lanes; the left turn from
    N2C_1 runs over an internal junction to C2E_1; the minor left turn gives way. Fails if
    successors skip the internal lanes or node.forbids is read the wrong way round."""
    lanes = lane_relations(load_scenario("four_way_mixed").files.net)
    assert set(lanes.lanes["N2C_0"].next) == {":C_0_0", ":C_1_0"}
    assert lanes.chain("N2C_1>C2E_1") == ("N2C_1", ":C_3_0", ":C_16_0", "C2E_1")
    assert any(a == ":C_3_0" for a, _ in lanes.yields)  # the left turn gives way
    assert not any(b == ":C_3_0" and a.startswith(":C_1_") for a, b in lanes.yields)


def test_four_way_mixed_abreast_is_beside_and_a_left_turn_crosses_oncoming_traffic() -> None:
    """Two southbound cars abreast on N2C_0 / N2C_1 (3.2 m apart): beside, even with the
    left-turn movement on the inner lane; the inner lane's left-turner and a northbound
    through car on S2C_1 near the junction: crossing, the left-turner giving way. Fails if
    the rule relates lanes of one approach as following (today's any-pair rule)."""
    lanes = lane_relations(load_scenario("four_way_mixed").files.net)
    a = _car("N2C_0", -6.0, 30.0, SOUTH, "N2C_0>C2S_0")
    b = _car("N2C_1", -2.8, 30.0, SOUTH, "N2C_1>C2E_1")
    assert relate(lanes, a, b, P).kind == "beside"
    x_north = -lanes.lanes["N2C_1"].shape[0][0]  # the opposing inner lane, mirrored
    c = _car("S2C_1", x_north, -22.0, NORTH, f"S2C_1>{'C2N_1'}")
    rel = relate(lanes, b._replace(y=22.0), c, P)
    assert rel.kind == "crossing" and rel.gives_way == 0
