"""What the filter's braking budget A sets: the arrival gap of a crossing pair, and the
closed-loop spacing of the filter's worst cases, per value of A.

    python bench/braking_budget.py [--decels 4,4.5,5,5.5] [--scenario four_way]
                                   [--left-speed 5.74] [--no-closed-loop | --boundary-only]
                                   [--json]

**Gap.** A crossing pair whose first vehicle is at the conflict point while the second
still closes on it at its full speed is outside the braking-aware barrier
``h1 = rdot + sqrt(2 A (r - d + z0)) - sqrt(2 A z0) >= 0`` until the second is far enough
back. For each A this finds, by the planner's own check
(:func:`planner.scheduler.barrier_violations`, samples every 0.01 s, the scenario's
``[cbf]`` barrier with its cone gate and sideslip model), the smallest gap T [s] between
the two arrivals at the crossing point such that every T' >= T is accepted:

* ``straight``: two straight perpendicular paths, both at 13.89 m/s, and one at 13.89 m/s
  against one at ``--left-speed``;
* ``four_way``: every pair of the scenario's movements whose smoothed paths cross (at more
  than 20 degrees), each at constant speed: through movements at 13.89 m/s, left turns at
  ``--left-speed`` and right turns at their route's crossing speed (the shipped crossing
  speeds of the turns are printed beside), sampled over the planner's own window
  (``CrossingPlanner._their_samples``: from ``BARRIER_LEAD`` before the first shared
  conflict area until the first of the two is out of them), per order ("through after
  left": the through vehicle arrives second). Pairs whose approaches are antiparallel are
  listed as ``opposing``: there the binding samples are the two approaching head-on on
  lanes 3.2 m apart (no cone: the miss is below d), not the crossing itself.

**Tangential credit (an estimate, not a filter).** The same straight pairs against the set
"the later vehicle, braking at A from any instant on (no jerk ramp), while the first holds
its speed, stays >= d from it": the smallest gap for which every instant of the approach
is in that set. This is what a barrier that credits the first vehicle moving off the line
of centres could allow at most (docs/efficiency.md, "The filter's braking budget and the
capacity").

The binding sample's h1 is recomputed with the filter's own ``cbf.barriers.pair_barrier``
(same value to 1e-9 m/s, else the bench fails). The closed form for the first sample at
the conflict point, ``r* = d - z0 + (v + sqrt(2 A z0))^2 / (2 A)``, is printed beside
(``r* / v`` is a lower bound of the straight pair's gap: the binding instant is a little
before the first vehicle reaches the point).

**Closed loop.** The filter's closed-loop cases of ``tests/cbf/cbf_scenarios.py`` (the
real tracker and plant with its jerk limit, ``limits`` of ``tracker.params``) and harder
ones at the junction's speed (a crossing at 13.89 m/s with the second car 0-10 m behind,
also starting at full acceleration; a rear end at 13.89 and 16 m/s onto a stopped car; a
head-on at 13.89 m/s), each with ``FilterParams(braking_decel=A)``: the minimum centre
distance reached (against d_min = 5 m), the infeasible vehicle-steps and the strongest
braking. With ``--set cbf.crossing_barrier=backup`` the gap scan checks crossing samples
against the filter's backup barrier (``planner.backup``, the planner's check) and the closed
loops run ``FilterParams(crossing_barrier="backup")``; the crossings 14-20 m behind (1.0-1.44
s at the point) are the gaps the backup set allows and h1 does not. ``--boundary-only``
runs only the cases that start on the boundary h1 = 0 of each A (:func:`boundary_cases`),
without the gap scan.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import sys
from pathlib import Path

import numpy as np

from cbf import FilterParams, FilterStatus
from cbf.barriers import pair_barrier
from cosim.cli.run import parse_sets
from cosim.errors import ScenarioError
from cosim.runtime.junctions import scenario_junction
from cosim.scenario.loader import load_scenario
from planner import CrossingPlanner
from planner.backup import backup_values, later_is_a
from planner.reservations import crossing_offsets
from planner.scheduler import (
    BARRIER_LEAD,
    RULE_WINDOW_MARGIN,
    barrier_violations,
    body_headings,
    cone_chain_violations,
)

DT = 0.01  # s: the planner's barrier samples
GAP_STEP = 0.01  # s: resolution of the gap scan
GAP_MAX = 15.0  # s: gaps scanned in [-GAP_MAX, GAP_MAX]
WINDOW = 8.0  # s: samples before the first and after the second arrival
CROSS_ANGLE = math.radians(20.0)  # paths meeting at less than this are merges, not crossings
H1_TOL = 1e-9  # m/s: the planner's h1 against the filter's pair_barrier
V_THROUGH = 13.89  # m/s
LOOK_AHEAD = 40.0  # m: the relation rule's path ahead ([safety] look_ahead, shipped)
RULE_MARGIN = RULE_WINDOW_MARGIN  # m: --rule-window widens the rule's crossing interval so
RULE_WINDOW = {"on": False}  # --rule-window
ROOT = Path(__file__).resolve().parent.parent


def _scenarios():
    """The filter's closed-loop harness of its tests (``tests/cbf/cbf_scenarios.py``)."""
    sys.path.insert(0, str(ROOT / "tests" / "cbf"))
    import cbf_scenarios

    return cbf_scenarios


class Straight:
    """A straight path through ``point`` along unit ``direction`` (the SmoothPath calls
    that :func:`planner.scheduler.body_headings` and the motion below use)."""

    def __init__(self, point, direction):
        self.p0 = np.asarray(point, float)
        self.e = np.asarray(direction, float) / np.hypot(*direction)

    def point(self, s):
        return self.p0 + np.asarray(s)[..., None] * self.e

    def tangent(self, s):
        return np.broadcast_to(self.e, (*np.shape(s), 2)).copy()

    def curvature(self, s):
        return np.zeros(np.shape(s))


def motion(path, s_cross, v, t_arrive, times, barrier):
    """Positions, velocities and body headings of a vehicle at constant speed v that
    passes arc length ``s_cross`` at ``t_arrive``."""
    s = s_cross + v * (times - t_arrive)
    tangent = path.tangent(s)
    tangent = tangent / np.hypot(tangent[:, :1], tangent[:, 1:])
    speed = np.full(times.shape, v)
    return path.point(s), tangent * v, body_headings(path, s, tangent, speed, barrier)


def window(a, b, gap, params):
    """The planner's check window of the pair (``CrossingPlanner._their_samples``): from
    ``BARRIER_LEAD`` before the first of the two enters a shared conflict area until the
    first is out of the shared areas (then the pair is beside and the filter has no spacing
    row for it). Straight paths (no route): the whole scan."""
    ra, rb = a[3], b[3]
    if ra is None or rb is None:
        return -math.inf, math.inf
    shared = set(ra.conflicts) & set(rb.conflicts)
    ins, outs = [], []
    for (_, s_cross, v, route), t_arrive in ((a, 0.0), (b, gap)):
        offsets, _ = crossing_offsets(route, params, v)
        t_a = t_arrive + (route.entry - params.reference_to_front - s_cross) / v
        ins.append(t_a + min(offsets[c][0] for c in shared))
        outs.append(t_a + max(offsets[c][1] for c in shared))
    return min(ins) - BARRIER_LEAD, min(outs)


def violations(a, b, gap, barrier, params=None):
    """Sample mask of the pair: ``a`` at its crossing point at t = 0, ``b`` at t = gap
    (each ``(path, crossing arc length, speed, route or None)``), inside the window."""
    t0, t1 = min(0.0, gap) - WINDOW, max(0.0, gap) + WINDOW
    lo, hi = window(a, b, gap, params)
    t0, t1 = max(t0, lo), min(t1, hi)
    times = np.arange(max(round((t1 - t0) / DT), 0) + 1) * DT + t0
    pa = motion(a[0], a[1], a[2], 0.0, times, barrier)
    pb = motion(b[0], b[1], b[2], gap, times, barrier)
    bad = barrier_violations(*pa, *pb, barrier)
    if RULE_WINDOW["on"] and a[3] is not None and b[3] is not None:
        # the planner's check with barrier_window = "rule": the cone's chain, the rule's samples
        bad |= cone_chain_violations(*pa, *pb, barrier, (0, times.size), DT)
        bad &= rule_may_cross(a, b, times, gap, params)
    return bad, pa, pb


def rule_may_cross(a, b, times, gap: float, params) -> np.ndarray:
    """Per sample, whether the relation rule may relate the pair as crossing: each path
    ahead (``LOOK_AHEAD`` from the reference point) reaches the part of its path within the
    rule's corridor width (``params.relation_distance``) of the other's path, and neither
    is past that part, both ends widened by ``RULE_MARGIN`` (necessary for ``crossing``;
    pairs of one lane or merging are not scanned here)."""
    width = params.relation_distance
    ok = np.ones(times.shape, bool)
    for (_, s_cross, v, route), other, t_arrive in ((a, b, 0.0), (b, a, gap)):
        c_in, c_out = corridor(route, other[3], width)
        s = s_cross + v * (times - t_arrive)
        ok &= (s + LOOK_AHEAD + RULE_MARGIN >= c_in) & (s <= c_out + RULE_MARGIN)
    return ok


def last_rejected(a, b, sign: float, barrier, params) -> float:
    """Largest rejected gap [s] of ``b`` after ``a`` (``sign`` 1) or of ``a`` after ``b``
    (``sign`` -1), scanned down from ``GAP_MAX`` by 0.1 s and refined by ``GAP_STEP``;
    0 when none is rejected."""

    def rejected(g: float) -> bool:
        return bool(np.any(violations(a, b, sign * g, barrier, params)[0]))

    if rejected(GAP_MAX):
        return math.inf
    coarse = 10 * GAP_STEP
    g = GAP_MAX
    while g > 0.0 and not rejected(g):
        g = round(g - coarse, 6)
    if g <= 0.0:
        return 0.0
    while rejected(round(g + GAP_STEP, 6)):
        g = round(g + GAP_STEP, 6)
    return g


def min_gap(a, b, barrier, params=None) -> dict[str, float]:
    """Smallest gap (b after a, and a after b) from which on every gap (on the scan's
    grid) is accepted, and the filter's h1 at the binding sample of the last rejected
    gap of b after a."""
    after = last_rejected(a, b, 1.0, barrier, params)
    before = last_rejected(a, b, -1.0, barrier, params)
    check = math.nan
    mask, pa, pb = violations(a, b, min(after, GAP_MAX), barrier, params)
    if np.any(mask):
        k = int(np.flatnonzero(mask)[0])
        dp, dv = pa[0][k] - pb[0][k], pa[1][k] - pb[1][k]
        z = np.zeros(2)
        d, A, z0 = barrier.distance, barrier.braking_decel, barrier.offset
        r = float(np.hypot(*dp))
        h1_planner = (
            float(dp @ dv / r)
            + math.sqrt(2 * A * max(r - d + z0, barrier.distance_floor))
            - math.sqrt(2 * A * z0)
        )
        h1_filter = pair_barrier(dp, dv, z, z, d, A, 3.0, z0, barrier.distance_floor)[2]
        check = abs(h1_planner - h1_filter)
        if not check <= H1_TOL:
            raise SystemExit(f"h1: planner {h1_planner!r} against filter {h1_filter!r}")
    return {
        "b_after_a_s": round(after + GAP_STEP, 6) if after > 0 else 0.0,
        "a_after_b_s": round(before + GAP_STEP, 6) if before > 0 else 0.0,
        "h1_check": check,
    }


def sample_detail(a, b, gap: float, barrier, params) -> dict[str, object] | None:
    """The binding sample of ``b`` ``gap`` s after ``a`` (``a`` at its crossing point at
    t = 0): the first rejected sample of the planner's check at that gap, and what
    rejected it, or None when the gap is accepted.

    ``row``: ``backup`` (a crossing sample, outside both cone gates, under the backup
    option: h_b < 0), ``h1, cone gate open`` (headings within the cone's gate, the
    opposing one for antiparallel headings, but the constant-velocity miss below d or the
    pair closing too fast for the cone: h1 < 0 and hc's chain not valid) or ``h1`` (outside
    the gates, the braking-aware row). ``lateral_m``: the offset of ``b`` from ``a``'s
    heading line; ``miss_m``: the constant-velocity closest approach; ``*_to_cross_m``:
    each vehicle's arc length past its crossing point (negative: before it)."""
    mask, pa, pb = violations(a, b, gap, barrier, params)
    bad = np.flatnonzero(mask)
    if not bad.size:
        return None
    k = int(bad[0])
    d, A, z0 = barrier.distance, barrier.braking_decel, barrier.offset
    dp, dv = pa[0][k] - pb[0][k], pa[1][k] - pb[1][k]
    r = float(np.hypot(*dp))
    rdot = float(dp @ dv) / r
    h1 = rdot + math.sqrt(2 * A * max(r - d + z0, barrier.distance_floor)) - math.sqrt(2 * A * z0)
    ea, eb = pa[2][k], pb[2][k]
    cos_d = float(ea @ eb)
    sin_d = abs(float(ea[0] * eb[1] - ea[1] * eb[0]))
    opposing = cos_d < 0.0 and sin_d <= math.sin(barrier.cone_opposing_tol)
    gate = sin_d <= math.sin(barrier.cone_heading_tol) or opposing
    w = float(np.hypot(*dv))
    hc = float(dp @ dv) + w * math.sqrt(max(r * r - d * d, 0.0))
    along = float(dp @ dv) / w if w > 1e-9 else 0.0
    miss = math.sqrt(max(r * r - along * along, 0.0)) if along < 0.0 else r
    va = pa[1][k] / max(float(np.hypot(*pa[1][k])), 1e-12)
    lateral = abs(float(va[0] * dp[1] - va[1] * dp[0]))
    t0 = max(min(0.0, gap) - WINDOW, window(a, b, gap, params)[0])
    t = t0 + k * DT
    out: dict[str, object] = {
        "gap_s": round(gap, 6),
        "t_s": round(t, 3),
        "rejected_samples": int(bad.size),
        "rejected_from_to_s": [round(t0 + int(bad[0]) * DT, 3), round(t0 + int(bad[-1]) * DT, 3)],
        "a_to_cross_m": round(a[2] * t, 2),
        "b_to_cross_m": round(b[2] * (t - gap), 2),
        "r_m": round(r, 3),
        "lateral_m": round(lateral, 3),
        "miss_m": round(miss, 3),
        "closing_speed_mps": round(-rdot, 3),
        "heading_angle_deg": round(math.degrees(math.atan2(sin_d, cos_d)), 2),
        "h1_mps": round(h1, 4),
        "hc": round(hc, 4),
    }
    if a[3] is not None and b[3] is not None:
        look = LOOK_AHEAD
        width = params.relation_distance
        ca, cb = corridor(a[3], b[3], width), corridor(b[3], a[3], width)
        sa, sb = a[1] + a[2] * t, b[1] + b[2] * (t - gap)
        out["corridor_a_m"] = [round(ca[0] - sa, 2), round(ca[1] - sa, 2)]
        out["corridor_b_m"] = [round(cb[0] - sb, 2), round(cb[1] - sb, 2)]
        # the relation rule's crossing needs both paths ahead (look_ahead) to reach the
        # part of their path within the corridor width of the other's path
        out["rule_may_cross"] = bool(
            sa <= ca[1] and sa + look >= ca[0] and sb <= cb[1] and sb + look >= cb[0]
        )
    if barrier.crossing == "backup" and not gate:
        out["row"] = "backup"
        hb = np.empty(1)
        P, Q = pa[0][k : k + 1], pb[0][k : k + 1]
        Ea, Eb = ea[None, :], eb[None, :]
        Va = np.hypot(pa[1][k : k + 1, 0], pa[1][k : k + 1, 1])
        Vb = np.hypot(pb[1][k : k + 1, 0], pb[1][k : k + 1, 1])
        backup_values(
            P, Ea, Va, Q, Eb, Vb, later_is_a(P, Ea, Va, Q, Eb, Vb),
            d, A, barrier.backup_jerk, -barrier.first_decel, hb,
        )  # fmt: skip
        out["hb_m"] = round(float(hb[0]), 4)
    elif gate:
        out["row"] = "h1, cone gate open" + (" (opposing)" if opposing else "")
    else:
        out["row"] = "h1"
    return out


def corridor(ra, rb, width: float) -> tuple[float, float]:
    """The hull [m] of the arc lengths of ``ra``'s smoothed path within ``width`` of
    ``rb``'s (sampled every 0.1 m over both junction spans and 60 m either side)."""
    key = (ra.movement.id, rb.movement.id, width)
    if key not in _CORRIDORS:
        _CORRIDORS[key] = _corridor(ra, rb, width)
    return _CORRIDORS[key]


_CORRIDORS: dict[tuple[str, str, float], tuple[float, float]] = {}


def _corridor(ra, rb, width: float) -> tuple[float, float]:
    sa = np.arange(ra.entry - 60.0, ra.exit + 60.0, 0.1)
    sb = np.arange(rb.entry - 60.0, rb.exit + 60.0, 0.1)
    pa, pb = ra.path.point(sa), rb.path.point(sb)
    near = np.zeros(sa.size, bool)
    for k in range(0, sb.size, 400):
        q = pb[k : k + 400]
        dist = np.hypot(pa[:, None, 0] - q[None, :, 0], pa[:, None, 1] - q[None, :, 1])
        near |= dist.min(axis=1) < width
    idx = np.flatnonzero(near)
    return (float(sa[idx[0]]), float(sa[idx[-1]])) if idx.size else (math.nan, math.nan)


def pair_rows(scenario, decel: float, left_speed: float) -> list[dict[str, object]]:
    """Per four_way movement pair whose paths cross and per order of arrival: the smallest
    accepted gap (every larger gap on the scan's grid accepted too) and the binding sample
    of the largest rejected gap (:func:`sample_detail`)."""
    barrier = dataclasses.replace(scenario.planner.barrier, braking_decel=decel)
    p = scenario.planner
    routes = CrossingPlanner(scenario_junction(scenario), p).routes
    kinds = {m: kind(r) for m, r in routes.items()}
    speed = {"through": V_THROUGH, "left": left_speed}
    rows = []
    for ma, ra in routes.items():
        for mb, rb in routes.items():
            if mb <= ma or ra.movement.incoming.id == rb.movement.incoming.id:
                continue
            if ra.movement.outgoing.id == rb.movement.outgoing.id:
                continue
            point = crossing_point(ra, rb)
            if point is None:
                continue
            a = (ra.path, point[0], speed.get(kinds[ma], ra.v_cross), ra)
            b = (rb.path, point[1], speed.get(kinds[mb], rb.v_cross), rb)
            ha, hb = (r.path.tangent(np.array([r.entry]))[0] for r in (ra, rb))
            cos = float(ha @ hb / np.hypot(*ha) / np.hypot(*hb))
            relation = "opposing" if cos < -0.5 else "crossing"
            for first, second, (mf, ms) in ((a, b, (ma, mb)), (b, a, (mb, ma))):
                rejected = last_rejected(first, second, 1.0, barrier, p)
                row: dict[str, object] = {
                    "first": mf,
                    "second": ms,
                    "kinds": f"{kinds[ms]} after {kinds[mf]}",
                    "relation": relation,
                    "gap_s": round(rejected + GAP_STEP, 6) if rejected > 0 else 0.0,
                }
                if rejected > 0:
                    row["binding"] = sample_detail(
                        first, second, min(rejected, GAP_MAX), barrier, p
                    )
                rows.append(row)
    return rows


def yield_gap(v1: float, v2: float, decel: float, d: float) -> float:
    """Smallest gap [s] (on a 0.01 s grid, every larger gap up to 0.3 s beyond also
    accepted) for which the later of two straight perpendicular vehicles, braking at
    ``decel`` from any instant of its approach while the first holds ``v1``, stays >= d
    from the first (the first at the crossing point at t = 0, the second at t = gap)."""

    def ok(gap: float) -> bool:
        s = np.arange(0.0, 12.0, DT)
        stop = v2 / decel
        braked = np.where(s < stop, v2 * s - 0.5 * decel * s * s, v2 * stop / 2)
        for tau in np.arange(-WINDOW, gap + DT, 2 * DT):
            x1 = v1 * (tau + s)
            y2 = v2 * (tau - gap) + braked
            if np.min(np.hypot(x1, y2)) < d:
                return False
        return True

    for k in range(round(GAP_MAX / GAP_STEP)):
        gap = round(k * GAP_STEP, 6)
        if all(ok(round(gap + j * GAP_STEP, 6)) for j in range(0, 31, 3)):
            return gap
    return math.inf


def crossing_point(ra, rb):
    """Arc lengths where two movements' smoothed paths cross, or None."""
    sa = np.arange(ra.entry - 5.0, ra.exit + 5.0, 0.05)
    sb = np.arange(rb.entry - 5.0, rb.exit + 5.0, 0.05)
    pa, pb = ra.path.point(sa), rb.path.point(sb)
    dist = np.hypot(pa[:, None, 0] - pb[None, :, 0], pa[:, None, 1] - pb[None, :, 1])
    i, j = np.unravel_index(int(np.argmin(dist)), dist.shape)
    if dist[i, j] > 0.1:
        return None
    ta, tb = ra.path.tangent(sa[i]), rb.path.tangent(sb[j])
    cos = float(ta @ tb / np.hypot(*ta) / np.hypot(*tb))
    if math.acos(min(1.0, abs(cos))) < CROSS_ANGLE:
        return None
    return float(sa[i]), float(sb[j])


def kind(route) -> str:
    psi = route.path.heading(np.array([route.entry, route.exit]))
    turn = math.remainder(float(psi[1] - psi[0]), 2 * math.pi)
    return "through" if abs(turn) < 0.5 else ("left" if turn > 0 else "right")


def gap_figures(scenario, decel: float, left_speed: float) -> dict[str, object]:
    barrier = dataclasses.replace(scenario.planner.barrier, braking_decel=decel)
    d, z0 = barrier.distance, barrier.offset
    out: dict[str, object] = {"A": decel}
    for name, v_b in (("straight_through", V_THROUGH), ("straight_left", left_speed)):
        a = (Straight((0.0, 0.0), (1.0, 0.0)), 0.0, V_THROUGH, None)
        b = (Straight((0.0, 0.0), (0.0, 1.0)), 0.0, v_b, None)
        out[name] = min_gap(a, b, barrier)
    out["tangential_estimate_s"] = {
        "through": yield_gap(V_THROUGH, V_THROUGH, decel, d),
        "left": yield_gap(V_THROUGH, left_speed, decel, d),
        "through_after_left": yield_gap(left_speed, V_THROUGH, decel, d),
    }
    out["r_star_m"] = d - z0 + (V_THROUGH + math.sqrt(2 * decel * z0)) ** 2 / (2 * decel)
    out["r_star_over_v_s"] = out["r_star_m"] / V_THROUGH
    p = scenario.planner
    geometry = scenario_junction(scenario)
    routes = CrossingPlanner(geometry, p).routes
    kinds = {m: kind(r) for m, r in routes.items()}
    speed = {"through": V_THROUGH, "left": left_speed}
    pairs: dict[str, list[float]] = {}
    for ma, ra in routes.items():
        for mb, rb in routes.items():
            if mb <= ma or ra.movement.incoming.id == rb.movement.incoming.id:
                continue
            if ra.movement.outgoing.id == rb.movement.outgoing.id:
                continue
            point = crossing_point(ra, rb)
            if point is None:
                continue
            a = (ra.path, point[0], speed.get(kinds[ma], ra.v_cross), ra)
            b = (rb.path, point[1], speed.get(kinds[mb], rb.v_cross), rb)
            g = min_gap(a, b, barrier, p)
            ha, hb = (r.path.tangent(np.array([r.entry]))[0] for r in (ra, rb))
            cos = float(ha @ hb / np.hypot(*ha) / np.hypot(*hb))
            relation = "opposing" if cos < -0.5 else "crossing"
            for first, second, gap in (
                (kinds[ma], kinds[mb], g["b_after_a_s"]),
                (kinds[mb], kinds[ma], g["a_after_b_s"]),
            ):
                pairs.setdefault(f"{relation}: {second} after {first}", []).append(gap)
    out["four_way"] = {k: {"min_s": min(v), "max_s": max(v), "n": len(v)} for k, v in pairs.items()}
    out["v_cross"] = sorted(
        {round(r.v_cross, 2) for m, r in routes.items() if kinds[m] != "through"}
    )
    return out


def boundary_cases(decel: float, d: float, z0: float) -> list[tuple[object, dict]]:
    """Pairs that start on the boundary h1 = 0 of the barrier with budget ``decel`` (the
    state a plan on the edge of the set hands the filter): a car at v closing on a stopped,
    non-cooperative one at ``r = d - z0 + (v + sqrt(2 A z0))^2 / (2 A)``, at 13.89 and
    16 m/s, cruising and at full acceleration (3 m/s^2, so the jerk-limited ramp to
    -6 m/s^2 takes 0.3 s); and a crossing pair at 13.89 m/s whose first car is at the
    crossing point while the second is that far back (both references keep going)."""
    cs = _scenarios()
    out: list[tuple[object, dict]] = []
    for v in (V_THROUGH, 16.0):
        r = d - z0 + (v + math.sqrt(2 * decel * z0)) ** 2 / (2 * decel)
        case = cs.Case(
            f"boundary_rear_end_{v:g}",
            np.array([[0.0, 0.0], [r, 0.0]]),
            np.array([[v, 0.0], [0.0, 0.0]]),
            np.array([r + 100.0, 0.0]),
            10.0,
            np.array([True, False]),
        )
        out.append((case, {}))
        out.append(
            (
                dataclasses.replace(case, name=case.name + "_accel3"),
                {"accel0": np.array([3.0, 0.0])},
            )
        )
    v = V_THROUGH
    r = d - z0 + (v + math.sqrt(2 * decel * z0)) ** 2 / (2 * decel)
    case = cs.Case(
        "boundary_crossing_13.89",
        np.array([[0.0, 0.0], [0.0, -r]]),
        np.array([[v, 0.0], [0.0, v]]),
        np.array([150.0, r + 100.0]),
        10.0,
        np.array([True, True]),
    )
    out.append((case, {}))
    out.append(
        (dataclasses.replace(case, name=case.name + "_accel3"), {"accel0": np.array([3.0, 3.0])})
    )
    return out


def closed_loop_cases() -> list[tuple[object, dict[str, np.ndarray]]]:
    """The test file's cases and harder ones at the junction's speed."""
    cs = _scenarios()
    cases: list[tuple[object, dict[str, np.ndarray]]] = [(make(), {}) for make in cs.CASES]
    v = V_THROUGH
    for offset in (0.0, 3.0, 6.0, 10.0, 14.0, 17.0, 20.0):
        case = cs.Case(
            f"crossing_13.89_offset{offset:g}",
            np.array([[-6 * v, 0.0], [0.0, -6 * v - offset]]),
            np.array([[v, 0.0], [0.0, v]]),
            np.array([12 * v, 12 * v + offset]),
            25.0,
            np.array([True, True]),
        )
        cases.append((case, {}))
        accel = dataclasses.replace(case, name=case.name + "_accel3")
        cases.append((accel, {"accel0": np.array([3.0, 3.0])}))
    for speed in (v, 16.0):
        cases.append(
            (
                cs.Case(
                    f"rear_end_{speed:g}",
                    np.array([[0.0, 0.0], [80.0, 0.0]]),
                    np.array([[speed, 0.0], [0.0, 0.0]]),
                    np.array([150.0, 0.0]),
                    15.0,
                    np.array([True, False]),
                ),
                {},
            )
        )
    cases.append(
        (
            cs.Case(
                "head_on_13.89",
                np.array([[-6 * v, 0.0], [6 * v, 0.0]]),
                np.array([[v, 0.0], [-v, 0.0]]),
                np.array([12 * v, 12 * v]),
                20.0,
                np.array([True, True]),
            ),
            {},
        )
    )
    return cases


def closed_loop(
    decel: float, boundary_only: bool = False, crossing: str = "h1"
) -> dict[str, dict[str, float]]:
    cs = _scenarios()
    params = FilterParams(braking_decel=decel, crossing_barrier=crossing)
    out = {}
    cases = [] if boundary_only else closed_loop_cases()
    cases += boundary_cases(decel, params.d_min + params.margin, params.barrier_offset)
    for case, extra in cases:
        run = cs.simulate(case, use_filter=True, params=params, **extra)
        statuses = np.concatenate([r.status for r in run.results])
        out[case.name] = {
            "min_distance_m": run.min_distance(),
            "infeasible_steps": int(np.count_nonzero(statuses == FilterStatus.INFEASIBLE)),
            "max_slack": float(max(np.max(r.slack) for r in run.results)),
            "min_accel": float(run.U[:, np.flatnonzero(case.tracked), 0].min()),
        }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--decels", default="4,4.5,5,5.5")
    parser.add_argument("--scenario", default="four_way")
    parser.add_argument("--left-speed", type=float, default=5.74)
    parser.add_argument("--no-closed-loop", action="store_true")
    parser.add_argument(
        "--boundary-only",
        action="store_true",
        help="no gap scan; of the closed loops only the cases that start on h1 = 0",
    )
    parser.add_argument(
        "--set", action="append", default=[], metavar="KEY=VALUE", help="a scenario setting"
    )
    parser.add_argument(
        "--pairs",
        action="store_true",
        help="per movement pair and order: the gap and its binding sample (no closed loops)",
    )
    parser.add_argument(
        "--rule-window",
        action="store_true",
        help="the planner's check with planner.barrier_window = rule: only the samples where "
        "the relation rule may relate the pair as crossing (rule_may_cross), the cone with "
        "the filter's chain (cone_chain_violations)",
    )
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    RULE_WINDOW["on"] = args.rule_window
    try:
        decels = [float(x) for x in args.decels.split(",")]
    except ValueError:
        raise SystemExit(f"--decels {args.decels!r}: expected numbers [m/s^2], e.g. 4,5") from None
    try:
        scenario = load_scenario(args.scenario, dict(parse_sets(args.set)))
    except ScenarioError as exc:
        raise SystemExit(str(exc)) from None
    result: dict[str, object] = {"scenario": args.scenario, "left_speed": args.left_speed}
    if args.pairs:
        result["pairs"] = {}
        for decel in decels:
            table = pair_rows(scenario, decel, args.left_speed)
            result["pairs"][str(decel)] = table
            print(f"A = {decel:g}:")
            for row in table:
                c = row.get("binding") or {}
                print(
                    f"  {row['relation']:8s} {row['kinds']:20s} {row['second']:>14s} after "
                    f"{row['first']:<14s} {row['gap_s']:5.2f} s"
                    + (
                        f"  t {c['t_s']:6.2f} s, to cross {c['a_to_cross_m']:7.2f} / "
                        f"{c['b_to_cross_m']:7.2f} m, r {c['r_m']:6.2f} m, lateral "
                        f"{c['lateral_m']:5.2f} m, miss {c['miss_m']:5.2f} m, closing "
                        f"{c['closing_speed_mps']:6.2f} m/s, {c['heading_angle_deg']:6.1f} deg, "
                        f"{c['row']}, h1 {c['h1_mps']:.3f}"
                        + (f", hb {c['hb_m']:.3f}" if "hb_m" in c else "")
                        + f"; corridor ahead {c['corridor_a_m']} / {c['corridor_b_m']} m, "
                        f"rule may cross: {c['rule_may_cross']}"
                        if c
                        else ""
                    )
                )
        if args.json:
            print(json.dumps(result))
        return 0
    rows = []
    for decel in decels:
        if args.boundary_only:
            g: dict[str, object] = {
                "A": decel,
                "closed_loop": closed_loop(decel, True, scenario.cbf.crossing_barrier),
            }
            print(f"A = {decel:g}:")
        else:
            g = gap_figures(scenario, decel, args.left_speed)
            if not args.no_closed_loop:
                g["closed_loop"] = closed_loop(decel, False, scenario.cbf.crossing_barrier)
            fw = g["four_way"]
            print(
                f"A = {decel:g}: straight through-through "
                f"{g['straight_through']['b_after_a_s']:.2f} s, "
                f"through-left({args.left_speed:g}) {g['straight_left']['b_after_a_s']:.2f} / "
                f"{g['straight_left']['a_after_b_s']:.2f} s, r* {g['r_star_m']:.2f} m "
                f"({g['r_star_over_v_s']:.2f} s); four_way "
                + ", ".join(
                    f"{k} {v['min_s']:.2f}-{v['max_s']:.2f} s" for k, v in sorted(fw.items())
                )
                + "; tangential credit: through {through:.2f} s, left {left:.2f} s, "
                "through after left {through_after_left:.2f} s".format(**g["tangential_estimate_s"])
            )
        rows.append(g)
        for name, c in g.get("closed_loop", {}).items():
            print(
                f"    {name}: min {c['min_distance_m']:.3f} m, infeasible "
                f"{c['infeasible_steps']}, max slack {c['max_slack']:.3g}, "
                f"min accel {c['min_accel']:.2f}"
            )
    result["rows"] = rows
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
