"""The left-turn measure of ``bench/policy_cost.py`` and ``planner.policy.opposing_left_turns``
on four_way's junction: which left turns are compatible (no conflict area between them), and
how the bench counts the opposing left turns that cross together and a head left-turner's wait.

The pairing policy built on them (branch pair18) lost to FCFS and is not merged; the measure
stays, so the question "do the opposing left turns share a hole?" can be asked of any policy
(docs/efficiency.md, "The pair policy").
"""

from __future__ import annotations

import pytest

from bench import policy_cost
from planner.policy import opposing_left_turns
from tests.planner.test_policy import built, geometry  # noqa: F401  (fixtures)

LEFT_N = "N2C_1>C2E_1"
LEFT_S = "S2C_1>C2W_1"
LEFT_E = "E2C_1>C2S_1"
LEFT_W = "W2C_1>C2N_1"
THROUGH_S = "S2C_1>C2N_1"


@pytest.fixture(scope="module")
def routes(built):  # noqa: F811
    return built["fcfs"].routes


def test_the_opposing_left_turns_come_from_the_conflict_areas(routes):
    """Each left turn's partner is the opposing one: no conflict area between the two, while
    a perpendicular left turn shares one."""
    assert opposing_left_turns(routes) == {
        LEFT_N: (LEFT_S,),
        LEFT_S: (LEFT_N,),
        LEFT_E: (LEFT_W,),
        LEFT_W: (LEFT_E,),
    }
    assert not set(routes[LEFT_N].conflicts) & set(routes[LEFT_S].conflicts)
    assert set(routes[LEFT_N].conflicts) & set(routes[LEFT_E].conflicts)


def test_the_bench_counts_pairs_and_head_waits(routes):
    """O and L entering 0.8 s apart are a pair, the perpendicular W left turn alone is not; a
    head wait runs from the later of the lane leader's entry and the vehicle's own free-flow
    entry."""
    movement = {"O": LEFT_N, "L": LEFT_S, "W": LEFT_W, "T": THROUGH_S}
    reached = {"O": 20.0, "L": 20.8, "W": 40.0, "T": 18.0}
    inserted = {"O": 0.0, "L": 1.0, "W": 5.0, "T": 0.0}
    free = dict.fromkeys(movement, 16.0)
    got = policy_cost.left_turn_service(routes, movement, reached, inserted, free)
    assert got["left_entries"] == 3
    assert got["left_paired_share"] == pytest.approx(2 / 3)
    waits = [20.0 - 16.0, 20.8 - 18.0, 40.0 - 21.0]  # L is behind T on S2C_1
    assert got["left_head_wait_mean_s"] == pytest.approx(sum(waits) / 3)
    assert got["left_head_wait_median_s"] == pytest.approx(sorted(waits)[1])
