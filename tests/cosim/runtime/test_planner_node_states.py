"""The planner node hands a planner the vehicle state of the last snapshot again while the
vehicle's movement, arc length and speed are the same (a vehicle at rest in a queue;
``PlannerNode.handle``, issue 19), and a new one as soon as any of them changes: the
planner must never see a stale state. A zero arc length is made anew (``-0.0 == 0.0``, but
their bits differ). The bus is a recording stand-in; the planners are the real
CrossingPlanner on corridor3."""

from __future__ import annotations

import math

from cosim.bus.keys import Keys
from cosim.runtime.planner_node import PlannerNode
from planner import CrossingPlanner
from tests.cosim.runtime.test_district_handover import (
    FIRST,
    GEOMETRIES,
    SCENARIO,
    RecordingBus,
    _world,
)


def _node_and_seen():
    node = PlannerNode(
        RecordingBus(),  # type: ignore[arg-type]
        Keys("district"),
        [CrossingPlanner(g, SCENARIO.planner) for g in GEOMETRIES],
    )
    seen: list = []
    planner = node.planners["J0"]
    original = planner.update

    def spy(t, automated, human=(), exits=None):
        seen.append(list(automated))
        return original(t, automated, human, exits)

    planner.update = spy  # type: ignore[method-assign]
    return node, seen


def test_a_state_is_reused_only_while_it_is_the_same() -> None:
    node, seen = _node_and_seen()
    xy = (0.0, 0.0)
    steps = [
        (60.0, 5.0),  # 0: new
        (60.0, 5.0),  # 1: the same: reused
        (60.5, 5.0),  # 2: moved: new
        (60.5, 4.0),  # 3: slower: new
        (60.5, 4.0),  # 4: reused
    ]
    for k, (s, v) in enumerate(steps):
        node.handle(_world(k, 0.1 * k, "v", FIRST, s, xy, v))
    states = [step[0] for step in seen]
    assert [(st.s, st.v) for st in states] == steps
    assert states[1] is states[0]
    assert states[2] is not states[1]
    assert states[3] is not states[2]
    assert states[4] is states[3]


def test_a_zero_arc_length_is_made_anew() -> None:
    node, seen = _node_and_seen()
    for k, s in enumerate((0.0, -0.0, 0.0)):
        node.handle(_world(k, 0.1 * k, "v", FIRST, s, (0.0, 0.0), 0.0))
    states = [step[0] for step in seen]
    assert states[1] is not states[0] and states[2] is not states[1]
    assert [math.copysign(1.0, st.s) for st in states] == [1.0, -1.0, 1.0]


def test_a_vehicle_that_leaves_and_comes_back_gets_a_new_state() -> None:
    """The kept states are the last snapshot's only: a vehicle absent from one snapshot
    is made anew when it appears again."""
    node, seen = _node_and_seen()
    node.handle(_world(0, 0.0, "v", FIRST, 60.0, (0.0, 0.0), 5.0))
    node.handle(_world(1, 0.1, "w", FIRST, 80.0, (0.0, 0.0), 5.0))
    node.handle(_world(2, 0.2, "v", FIRST, 60.0, (0.0, 0.0), 5.0))
    assert seen[2][0] is not seen[0][0]
    assert set(node._states) == {"v"}
