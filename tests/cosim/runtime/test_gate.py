"""State gate (cosim/runtime/gate.py): every rejection reason from a crafted message,
counted per key and reason; only plausible states of the owning fleet get through.
Plain messages, no bus."""

from __future__ import annotations

import math

import numpy as np
import pytest

from cosim.bus import messages as msg
from cosim.bus.codecs import STATE, done_of_states
from cosim.bus.keys import Keys
from cosim.bus.rejects import RejectCounter
from cosim.runtime.gate import JUMP_MARGIN_M, Answer, StateGate, StepAnswers

RUN = "gate-test"
KEYS = Keys(RUN)
K = 12  # the step being collected
DT_S = 0.1  # SUMO step
V_MAX_MPS = 10.0  # highest plausible speed (PLAUSIBLE_SPEED_FACTOR * v_max)
A_BOUND_MPS2 = 4.0  # largest acceleration magnitude
SPEED_MPS = 8.0  # the vehicles' speed at step K
REACH_M = (SPEED_MPS + A_BOUND_MPS2 * DT_S) * DT_S  # how far a vehicle can move in one step
EDGE_M = 1e-6  # a step across the jump bound


def state(vid: str, fleet: str = "fleet-1", *, x: float = 0.0, vx: float = SPEED_MPS,
          step: int = K, run: str = RUN) -> msg.VehicleState:  # fmt: skip
    """One row of an answer (its run, step and fleet are the answer's)."""
    nan = math.nan
    return msg.VehicleState(
        schema=msg.SCHEMA, run=run, step=step, t=K * DT_S, id=vid, fleet=fleet,
        X=[x, 0.0, 0.0, vx, 0.0, 0.0], U=[0.0, 0.0], udot=[0.0, 0.0], plan_revision=0,
        reference=[x, 0.0], error=[nan, nan, nan], filter=msg.FilterStats(), nr_us=nan, qp_us=nan,
    )  # fmt: skip


def done(fleet: str, *states: msg.VehicleState, step: int = K, run: str = RUN) -> bytes:
    return msg.encode(done_of_states(run, step, K * DT_S, fleet, states))


def gate() -> tuple[StateGate, RejectCounter]:
    counter = RejectCounter("sim")
    return StateGate(RUN, KEYS.fleet_of, V_MAX_MPS, A_BOUND_MPS2, DT_S, counter), counter


def answers(owners: dict[str, str]) -> StepAnswers:
    """Step K, each vehicle at x = 0 driving at SPEED_MPS along x."""
    pose = np.array([0.0, 0.0, 0.0, SPEED_MPS, 0.0, 0.0])
    return StepAnswers(K, owners, {vid: pose for vid in owners})


def reasons(counter: RejectCounter, fleet: str = "fleet-1") -> dict[str, int]:
    return counter.as_dict().get(KEYS.fleet_done(fleet), {})


def test_a_valid_answer_is_taken_with_its_states() -> None:
    """Breaks if a well-formed, plausible answer of the owner is rejected or not reported
    as answered (the roster and the dashboards' feed use the returned answers)."""
    g, counter = gate()
    a = answers({"a": "fleet-1"})
    payload = done("fleet-1", state("a", x=0.5))
    assert g.admit([(KEYS.fleet_done("fleet-1"), payload)], a) == [
        Answer("fleet-1", K * DT_S, payload)
    ]
    assert a.done == {"fleet-1"}
    assert list(a.states) == ["a"]
    assert counter.total == 0


@pytest.mark.parametrize(
    ("payload", "reason"),
    [
        (b"\xc1 is no MessagePack", "malformed"),
        (done("fleet-1", state("a"), run="other-run"), "foreign_run"),
        (done("fleet-2", state("a")), "wrong_fleet"),
        (done("fleet-1", state("a"), step=K - 1), "stale"),
        (done("fleet-1", state("a"), step=K + 1), "future"),
    ],
)
def test_a_bad_answer_is_rejected_for_its_reason(payload: bytes, reason: str) -> None:
    """Breaks if an answer on fleet-1's key that is undecodable, of another run, names
    another fleet or answers another step is taken (fleet-1 would count as answered and
    the state would move vehicle a), or is counted under another reason."""
    g, counter = gate()
    a = answers({"a": "fleet-1"})
    assert g.admit([(KEYS.fleet_done("fleet-1"), payload)], a) == []
    assert a.done == set() and a.states == {}
    assert reasons(counter) == {reason: 1}


def test_a_second_answer_of_a_fleet_is_a_duplicate() -> None:
    """Breaks if a fleet's second answer to the same step is taken (its states would
    replace the first ones')."""
    g, counter = gate()
    a = answers({"a": "fleet-1"})
    key = KEYS.fleet_done("fleet-1")
    taken = g.admit(
        [(key, done("fleet-1", state("a"))), (key, done("fleet-1", state("a", x=0.2)))], a
    )
    assert len(taken) == 1
    assert a.states["a"][STATE["x"]] == 0.0
    assert reasons(counter) == {"duplicate": 1}


@pytest.mark.parametrize(
    ("bad", "reason"),
    [
        (state("z"), "not_controlled"),
        (state("b"), "not_owner"),  # b is fleet-2's, in fleet-1's answer
        (state("a", vx=V_MAX_MPS + 0.1), "implausible_speed"),
        (state("a", x=REACH_M + JUMP_MARGIN_M + EDGE_M), "implausible_jump"),
    ],
)
def test_a_bad_state_in_a_valid_answer_is_rejected_for_its_reason(
    bad: msg.VehicleState, reason: str
) -> None:
    """Breaks if any of these states would move a vehicle, or is counted under another
    reason; the answer itself still counts as the fleet's."""
    g, counter = gate()
    a = answers({"a": "fleet-1", "b": "fleet-2"})
    g.admit([(KEYS.fleet_done("fleet-1"), done("fleet-1", bad))], a)
    assert a.done == {"fleet-1"}
    assert a.states == {}
    assert reasons(counter) == {reason: 1}


def test_a_state_twice_in_one_answer_is_a_duplicate() -> None:
    """Breaks if the second copy of a vehicle's state replaces the first."""
    g, counter = gate()
    a = answers({"a": "fleet-1"})
    g.admit([(KEYS.fleet_done("fleet-1"), done("fleet-1", state("a"), state("a", x=0.3)))], a)
    assert a.states["a"][STATE["x"]] == 0.0
    assert reasons(counter) == {"duplicate": 1}


def test_the_jump_bound_is_one_step_at_the_higher_speed_plus_the_margin() -> None:
    """Breaks if the bound is tighter (a vehicle braking or accelerating at the limit is
    rejected) or looser than one step at the higher speed plus a_bound * dt, plus
    JUMP_MARGIN_M; without a reference pose only the speed is checked."""
    g, _ = gate()
    prev = np.array([0.0, 0.0, 0.0, SPEED_MPS, 0.0, 0.0])
    slow = 1.0  # the new state's speed is lower: the bound uses the previous one
    assert g.implausible(state("a", vx=slow, x=REACH_M + JUMP_MARGIN_M - EDGE_M).X, prev) == ""
    assert g.implausible(state("a", vx=slow, x=REACH_M + JUMP_MARGIN_M + EDGE_M).X, prev) == (
        "implausible_jump"
    )
    assert g.implausible(state("a", x=1e3).X, None) == ""
    assert g.implausible(state("a", vx=V_MAX_MPS).X, None) == ""
