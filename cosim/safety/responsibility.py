"""Who is responsible for an episode below its relation's bound (docs/reports.md, "The
relation rule"); the relation is :mod:`cosim.safety.rule`'s. Numpy only.

Responsibility of an episode of automated A and SUMO-driven S (two automated: an
automated vehicle is responsible), in the spirit of RSS's proper response (Shalev-
Shwartz et al. 2017, arXiv:1708.06374): S is responsible when S created the situation
and A responded properly; otherwise A is. S created it when, at the onset:

* following, S behind A (the follower): ``from_behind`` (unless A changed lanes in front
  of S within ``cut_in_window``: ``automated_cut_in``);
* following, S ahead: ``cut_in`` when S changed lanes onto A's path within
  ``cut_in_window`` before the onset with the centre distance at the change below A's
  braking distance ``d_min + v_A * reaction_time + v_A**2 / (2 * braking_decel)``;
  ``ignored_priority`` when S's path had to give way to A's (merging);
* crossing: ``ignored_priority`` when S's path had to give way to A's;
* beside: ``drifted_towards`` when S moved towards A over the ``reaction_time`` before
  the onset more than A moved towards S; ``passed_close`` when S came from behind
  faster and A held its line.

Proper response of A, from the record over ``[onset, onset + reaction_time]``: after a
cut-in, an ignored priority or at a crossing A *braked* (acceleration <=
``-brake_response``, or at a standstill); with S from behind or beside A *held its lane*
(no lane change, lateral motion towards S <= ``lateral_hold``) and, from behind, braked
no harder than ``braking_decel``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cosim.safety.lanes import LaneRelations
from cosim.safety.rule import UNCLASSIFIED, PairRelation, RuleParams

__all__ = ["CAUSES", "RESPONSIBLE", "ProperResponse", "Track", "Verdict", "responsibility"]

RESPONSIBLE = ("automated", "sumo_driven")
CAUSES = (
    "two_automated",
    "from_behind",
    "cut_in",
    "ignored_priority",
    "drifted_towards",
    "passed_close",
    "automated_closing",  # A came up on S, or S's cut-in left A its braking distance
    "automated_cut_in",
    "automated_drifted",
    "automated_no_priority",  # crossing or merging where S had the priority (or neither)
    "improper_response",  # S created the situation, A did not respond properly
    "unclassified",  # no lanes: today's rule, the automated vehicle is responsible
)


@dataclass(frozen=True)
class Track:
    """One vehicle's recorded steps around an episode: time [s], centre [m], heading
    [rad], speed [m/s], acceleration [m/s^2], SUMO lane."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    psi: np.ndarray
    v: np.ndarray
    a: np.ndarray
    lane: tuple[str, ...]

    def at(self, t: float) -> int:
        """Index of the last sample at or before ``t`` (the first one if none)."""
        return max(0, int(np.searchsorted(self.t, t + 1e-9, side="right")) - 1)

    def window(self, t0: float, t1: float) -> slice:
        return slice(
            int(np.searchsorted(self.t, t0 - 1e-9)), int(np.searchsorted(self.t, t1 + 1e-9))
        )


@dataclass(frozen=True)
class ProperResponse:
    """The automated vehicle's response after the onset, as recorded: over
    ``[onset, onset + reaction_time_s]`` the smallest acceleration [m/s^2], the speed
    change [m/s], the lateral motion towards the other vehicle [m], whether it changed
    lanes; what was required (``"brake"`` or ``"hold_lane"``) and whether it was met."""

    reaction_time_s: float
    a_min_mps2: float | None
    dv_mps: float | None
    lateral_towards_m: float | None
    changed_lane: bool
    braked: bool
    held_lane: bool
    required: str
    proper: bool

    def as_dict(self) -> dict:
        return dict(self.__dict__)


@dataclass(frozen=True)
class Verdict:
    """Who is responsible for an episode (``"automated"`` or ``"sumo_driven"``), the cause
    (:data:`CAUSES`), and the recorded proper-response check (None for two automated)."""

    responsible: str
    cause: str
    response: ProperResponse | None


def _lane_changes(lanes: LaneRelations, tr: Track, sl: slice) -> list[int]:
    """Indices in ``sl`` where the lane changed to one that does not follow the last."""
    out = []
    idx = range(*sl.indices(len(tr.t)))
    for i in idx:
        if i == 0:
            continue
        prev, cur = tr.lane[i - 1], tr.lane[i]
        if prev and cur and prev != cur and not lanes.reachable(prev, cur):
            out.append(i)
    return out


def _towards(tr: Track, i0: int, i1: int, normal: np.ndarray) -> float:
    return float((tr.x[i1] - tr.x[i0]) * normal[0] + (tr.y[i1] - tr.y[i0]) * normal[1])


def _response(
    lanes: LaneRelations, a: Track, s: Track, t0: float, required: str, p: RuleParams
) -> ProperResponse:
    i0 = a.at(t0)
    win = a.window(t0, t0 + p.reaction_time)
    i1 = max(i0, win.stop - 1)
    if win.stop <= win.start:
        return ProperResponse(
            p.reaction_time, None, None, None, False, False, False, required, False
        )
    j0 = s.at(t0)
    n = np.array([s.x[j0] - a.x[i0], s.y[j0] - a.y[i0]])
    c, sn = math.cos(a.psi[i0]), math.sin(a.psi[i0])
    lat = -sn * n[0] + c * n[1]  # S's side of A (A's frame): A moving to that side is towards S
    side = np.array([-sn, c]) * (1.0 if lat >= 0.0 else -1.0)
    a_min = float(np.min(a.a[win]))
    dv = float(a.v[i1] - a.v[i0])
    towards = _towards(a, i0, i1, side)
    changed = bool(_lane_changes(lanes, a, slice(i0, i1 + 1))) if lanes is not None else False
    braked = a_min <= -p.brake_response or float(np.min(a.v[win])) <= p.standstill_speed
    held = not changed and towards <= p.lateral_hold
    if required == "brake":
        proper = braked
    elif required == "hold_lane_no_hard_brake":
        proper = held and a_min >= -p.braking_decel
    else:
        proper = held
    return ProperResponse(
        p.reaction_time,
        a_min,
        dv,
        towards,
        changed,
        bool(braked),
        bool(held),
        required,
        bool(proper),
    )


def responsibility(
    lanes: LaneRelations | None,
    relation: PairRelation,
    a: Track,
    s: Track,
    t0: float,
    params: RuleParams,
    *,
    s_automated: bool = False,
) -> Verdict:
    """Who is responsible for an episode of automated ``a`` and ``s`` that began at
    ``t0`` [s] with ``relation`` (leader and right of way as seen from a = 0, s = 1);
    ``a`` and ``s`` cover at least ``[t0 - cut_in_window, t0 + reaction_time]`` when the
    record has it (module docstring)."""
    if s_automated:
        return Verdict("automated", "two_automated", None)
    if lanes is None or relation.kind == UNCLASSIFIED:
        return Verdict("automated", "unclassified", None)
    p = params
    i0, j0 = a.at(t0), s.at(t0)
    kind = relation.kind
    created, cause, required = False, "", "brake"
    if kind == "following":
        before = slice(a.at(t0 - p.cut_in_window), i0 + 1)
        a_changed = _lane_changes(lanes, a, before)
        if relation.leader == 0:  # S behind A
            required = "hold_lane_no_hard_brake"
            if a_changed:
                cause = "automated_cut_in"
            else:
                created, cause = True, "from_behind"
        else:  # S ahead (or beside at the merge)
            changes = _lane_changes(lanes, s, slice(s.at(t0 - p.cut_in_window), j0 + 1))
            if changes:
                k = changes[-1]
                ka = a.at(float(s.t[k]))
                gap = math.hypot(s.x[k] - a.x[ka], s.y[k] - a.y[ka])
                v_a = max(0.0, float(a.v[ka]))
                braking = p.d_min + v_a * p.reaction_time + v_a**2 / (2.0 * p.braking_decel)
                if gap < braking:
                    created, cause = True, "cut_in"
            if not created and relation.gives_way == 1:
                created, cause = True, "ignored_priority"
            if not created:
                cause = "automated_closing"
    elif kind == "crossing":
        if relation.gives_way == 1:
            created, cause = True, "ignored_priority"
        else:
            cause = "automated_no_priority"
    else:  # beside
        required = "hold_lane"
        ib = a.at(t0 - p.reaction_time)
        jb = s.at(t0 - p.reaction_time)
        c, sn = math.cos(a.psi[i0]), math.sin(a.psi[i0])
        dx, dy = s.x[j0] - a.x[i0], s.y[j0] - a.y[i0]
        lat = -sn * dx + c * dy
        side = np.array([-sn, c]) * (1.0 if lat >= 0.0 else -1.0)  # from A towards S
        a_towards = _towards(a, ib, i0, side)
        s_towards = _towards(s, jb, j0, -side)
        lon = c * dx + sn * dy
        closing = float(s.v[j0]) * math.cos(s.psi[j0] - a.psi[i0]) - float(a.v[i0])
        if s_towards > a_towards and s_towards > 0.0:
            created, cause = True, "drifted_towards"
        elif lon < 0.0 and closing > 0.0 and a_towards <= p.lateral_hold:
            created, cause = True, "passed_close"
        else:
            cause = "automated_drifted"
    response = _response(lanes, a, s, t0, required, p)
    if created and response.proper:
        return Verdict("sumo_driven", cause, response)
    if created:
        return Verdict("automated", "improper_response", response)
    return Verdict("automated", cause, response)
