"""``planner.barrier_window = "rule"``: the barrier check judges a crossing pair only where
the relation rule may relate it as crossing (issue 18, branch opp18).

The story (docs/efficiency.md, "The opposing pairs' head-on samples"): with the backup
barrier, a left-turner behind an opposing through vehicle needed 14.8 s between the two
arrivals at their crossing point (``bench/braking_budget.py --pairs``). The sample that set
it: the through vehicle 15 m past the crossing, leaving on the lane beside the turner's
approach, the turner 78 m out, closing head-on at 19.6 m/s 3.2 m apart, where h1 < 0. The
check ran to the end of the shared conflict areas (5.5 m around the other path, and the
turner's path runs 3.2 m from the through's exit), but the relation rule, and so the safety
filter, relates that pair as beside: no spacing row. These tests tie the planner's window
to the rule itself (``cosim.safety.rule.relate`` on four_way's lane table).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pytest

from cosim.runtime.junctions import scenario_junction
from cosim.safety.rule import RuleParams, Vehicle, relate
from cosim.scenario.loader import load_scenario
from cosim.sumo.junction import lane_relations
from planner import CrossingPlanner, VehicleState
from planner.scheduler import barrier_violations, rule_window

V_THROUGH = 13.89  # m/s
V_LEFT = 5.74  # m/s: the left turn's crossing speed on four_way
THROUGH, LEFT = "N2C_1>C2S_1", "S2C_1>C2W_1"  # the opposing pair
GAP_S = 9.5  # s: the turner at the crossing point this long after the through vehicle
SAMPLE_S = 0.05


@pytest.fixture(scope="module")
def setting():
    scenario = load_scenario(
        "four_way", {"cbf.crossing_barrier": "backup", "planner.barrier_window": "rule"}
    )
    planner = CrossingPlanner(scenario_junction(scenario), scenario.planner)
    return scenario, planner, lane_relations(scenario.files.net)


def _crossing(ra, rb) -> tuple[float, float]:
    sa = np.arange(ra.entry, ra.exit, 0.05)
    sb = np.arange(rb.entry, rb.exit, 0.05)
    pa, pb = ra.path.point(sa), rb.path.point(sb)
    dist = np.hypot(pa[:, None, 0] - pb[None, :, 0], pa[:, None, 1] - pb[None, :, 1])
    i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
    return float(sa[i]), float(sb[j])


def _lane(lanes, movement: str, point: np.ndarray) -> str:
    """The lane of the movement's chain nearest to ``point`` (its centreline)."""
    best, lane = math.inf, ""
    for lane_id in lanes.chain(movement):
        shape = np.asarray(lanes.lanes[lane_id].shape, float)
        for p0, p1 in itertools.pairwise(shape):
            seg = p1 - p0
            u = min(max(float((point - p0) @ seg / max(seg @ seg, 1e-12)), 0.0), 1.0)
            d = float(np.hypot(*(p0 + u * seg - point)))
            if d < best:
                best, lane = d, lane_id
    return lane


def _pair(planner, gap: float):
    """The through vehicle at its crossing point at t = 0, the turner at t = ``gap``, both
    at constant speed along their smoothed paths: arc lengths, positions, velocities,
    tangents per sample."""
    ra, rb = planner.routes[THROUGH], planner.routes[LEFT]
    ca, cb = _crossing(ra, rb)
    t = np.arange(-8.0, gap + 4.0, SAMPLE_S)
    out = []
    for route, c, v, t0 in ((ra, ca, V_THROUGH, 0.0), (rb, cb, V_LEFT, gap)):
        s = c + v * (t - t0)
        e = route.path.tangent(s)
        e = e / np.hypot(e[:, :1], e[:, 1:])
        out.append((s, route.path.point(s), v * e, e))
    return t, out


def _judged(setting, gap: float):
    """Per sample of the pair at ``gap``: inside the rule window, rejected by the check,
    and the relation rule's kind."""
    scenario, planner, lanes = setting
    params = scenario.planner
    t, ((s_a, p_a, v_a, e_a), (s_b, p_b, v_b, e_b)) = _pair(planner, gap)
    lo_a, hi_a = rule_window(planner._rule_corridor(THROUGH, LEFT), params.look_ahead)
    lo_b, hi_b = rule_window(planner._rule_corridor(LEFT, THROUGH), params.look_ahead)
    may_cross = (s_a >= lo_a) & (s_a <= hi_a) & (s_b >= lo_b) & (s_b <= hi_b)
    bad = barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, params.barrier)
    rule = RuleParams(look_ahead=scenario.envelope.look_ahead)
    kinds = []
    for k in range(t.size):
        vehicles = [
            Vehicle(
                _lane(lanes, movement, p[k]),
                movement,
                float(p[k, 0]),
                float(p[k, 1]),
                math.atan2(e[k, 1], e[k, 0]),
                V,
                params.vehicle_length,
                params.vehicle_width,
            )
            for movement, p, e, V in ((THROUGH, p_a, e_a, V_THROUGH), (LEFT, p_b, e_b, V_LEFT))
        ]
        kinds.append(relate(lanes, *vehicles, rule).kind)
    return may_cross, bad, np.array(kinds)


def test_the_rule_window_leaves_out_only_samples_the_rule_relates_beside(setting) -> None:
    """Every sample of the opposing pair that the rule window leaves out is one the
    relation rule judges beside (so the safety filter has no spacing row for it), and
    among them are samples the check rejects (h1 < 0 head-on, 3.2 m apart): without the
    window a gap of 9.5 s is refused (the pair needs 14.8 s), with it accepted."""
    may_cross, bad, kinds = _judged(setting, GAP_S)
    assert set(kinds[~may_cross]) == {"beside"}
    assert np.any(bad & ~may_cross), "the window must leave out samples the check rejects"
    assert not np.any(bad & may_cross), "at this gap the samples inside the window pass"


@pytest.mark.parametrize("gap", [0.5, 2.0, 4.0, 7.0])
def test_the_rule_window_covers_every_crossing_sample(setting, gap: float) -> None:
    """At closer gaps the rule relates the pair as crossing for a while: every such sample
    is inside the window (the check keeps judging it), every sample left out is beside."""
    may_cross, _, kinds = _judged(setting, gap)
    assert np.any(kinds == "crossing")
    assert np.all(may_cross[kinds != "beside"])
    assert set(kinds[~may_cross]) <= {"beside"}


def _turner_arrival(window: str) -> tuple[float, float]:
    scenario = load_scenario(
        "four_way", {"cbf.crossing_barrier": "backup", "planner.barrier_window": window}
    )
    planner = CrossingPlanner(scenario_junction(scenario), scenario.planner)
    states = [
        VehicleState("through", THROUGH, 150.0, V_THROUGH),
        VehicleState("left", LEFT, 120.0, V_THROUGH),
    ]
    plans = {p.vehicle_id: p for p in planner.update(0.0, states).plans}
    return plans["through"].arrival_time, plans["left"].arrival_time


def test_the_opposing_left_turner_is_planned_earlier_with_the_rule_window() -> None:
    """Through the planner: the turner behind the opposing through vehicle gets an earlier
    slot with the rule window (the samples after the through vehicle has left the rule's
    crossing no longer count), the through vehicle's own slot is the same."""
    through_areas, left_areas = _turner_arrival("areas")
    through_rule, left_rule = _turner_arrival("rule")
    assert through_rule == through_areas
    assert left_rule < left_areas - 1.0


def test_the_window_is_off_by_default() -> None:
    assert load_scenario("four_way").planner.barrier_window == "areas"


# The planned (reference) positions and body headings of W_E_1.7 (through, W2C_1) and
# S_W_1.4 (left turn S2C_1 -> C2W_1, inside the junction) at t = 166.0 ... 167.0 s of
# `cosim baseline four_way --duration 240 --demand 3500 --controllers cosim
# --set cbf.crossing_barrier=backup --set planner.barrier_window=rule` at 28870eb.
RECORDED_THROUGH_X = [-54.805, -54.041, -53.257, -52.452, -51.628, -50.783, -49.919,
                      -49.035, -48.13, -47.206, -46.261]  # fmt: skip
RECORDED_LEFT_X = [-4.285, -4.942, -5.629, -6.34, -7.076, -7.834, -8.607, -9.395, -10.196,
                   -11.005, -11.823]  # fmt: skip
RECORDED_LEFT_Y = [-2.68, -2.153, -1.665, -1.213, -0.804, -0.435, -0.1, 0.198, 0.459, 0.692,
                   0.894]  # fmt: skip
RECORDED_LEFT_PSI = [2.3611, 2.4192, 2.4772, 2.5344, 2.5899, 2.6434, 2.6948, 2.7431, 2.7886,
                     2.8327, 2.8752]  # fmt: skip


def test_the_rule_window_asks_the_cone_for_the_filters_chain() -> None:
    """Regression (the run named above, without the chain condition): the rule window let
    the through vehicle's plan approach the turner's while the turner turned out of the
    junction towards the lane beside it; at t = 166.5-166.8 s the rule related them as
    crossing (the through vehicle's path ahead reached the turner's corridor), h1 < 0, and
    the planner's check accepted the samples by the cone (``hc > 0``). The filter takes
    the cone's row only while ``hcdot + kappa1 hc >= 0``, which the turn of the turner's
    velocity broke: it kept h1, and both vehicles went to the fallback (35 of the run's
    89 infeasible substeps). cone_chain_violations flags those samples."""
    from planner.parameters import FilterBarrier
    from planner.scheduler import BARRIER_SAMPLE, cone_chain_violations

    p_a = np.stack([RECORDED_THROUGH_X, np.full(11, -1.6)], 1)
    p_b = np.stack([RECORDED_LEFT_X, RECORDED_LEFT_Y], 1)
    v_a, v_b = (np.gradient(p, BARRIER_SAMPLE, axis=0) for p in (p_a, p_b))
    e_a = np.tile([1.0, 0.0], (11, 1))
    e_b = np.stack([np.cos(RECORDED_LEFT_PSI), np.sin(RECORDED_LEFT_PSI)], 1)
    barrier = FilterBarrier()
    plain = barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, barrier)
    chain = cone_chain_violations(p_a, v_a, e_a, p_b, v_b, e_b, barrier, (0, 11))
    late = np.arange(11) >= 6  # t >= 166.6 s
    assert not np.any(plain), "the plain check accepts every sample (by h1 or the cone)"
    assert np.any(chain & late)
    assert not np.any(chain[:3]), "far apart the chain holds"
