"""Crossing policies: the order in which the scheduler serves vehicles (``planner.policy``).

A policy decides only the *order* in which open plans are re-checked and newcomers are
scheduled at each update, and which open plans must be scheduled again because a vehicle
was placed ahead of them. Every slot is still found by the scheduler's own search, with
every check of the FCFS path (conflict areas, headways, spacing, the barrier check, the
commit rule): a committed plan is never moved.

``fcfs``
    First come, first served: open plans in their arrival order, newcomers after them
    (Dresner and Stone's reservation FCFS; the scheduler as it was).
``platoon``
    Platoon batching: a newcomer whose leader on its approach (the nearest vehicle ahead
    on its lane or a parallel lane of its edge, if automated) belongs to a group that is
    not yet full, and who is close behind it (expected entry at most ``platoon_gap`` later
    than the same-lane headway behind the leader's slot), is served right after that
    group, ahead of open plans of other streams, so an approach crosses as a group
    instead of alternating with conflicting streams at every vehicle. A group is capped
    at ``platoon_size`` vehicles and at ``platoon_window`` seconds between its first
    vehicle's arrival and a member's expected arrival, so a vehicle passed over waits at
    most for one capped group per group ahead of it (no starvation). An open plan a
    newcomer is placed ahead of is re-checked against the newcomer's slot (every check of
    a new candidate) and scheduled again from its current state only if it fails.
``phase``
    Compatible-movement grouping, the signal-phase idea without a signal (a phase serves
    every movement that conflicts with no other in it; Lioris et al. 2017 serve platoons of
    connected vehicles in such phases). Every newcomer joins the earliest open group
    whose movements are all compatible with its own (no conflict area between them, or the
    same or a close incoming lane: those follow each other and pay a headway, not the
    barrier gap between crossing streams) and which is not behind any automated vehicle
    ahead of it on its approach; otherwise it opens a new group at the end. Vehicles are
    served group by group, FCFS within a group, so the barrier gap between conflicting
    streams is paid once per group instead of at almost every vehicle. A group is closed
    at ``phase_size`` vehicles and to newcomers expected more than ``phase_window``
    seconds after its first member. Starvation bound: a vehicle is passed only by members
    of groups opened before its own (new groups go to the end), each at most
    ``phase_size`` vehicles, joined within ``phase_window`` s of the group's first entry.
    Open plans a newcomer is placed ahead of are scheduled again, as with ``platoon``.
    Two rules keep the re-ordering inside what the vehicles and the safety filter can do:
    no newcomer is placed ahead of an open plan whose vehicle is within its braking
    distance + ``phase_margin`` of its entry or of its plan's first stop (re-planned there
    it would need more braking than ``a_min``: a best effort the filter must brake), and
    every open plan served after a plan (re-)scheduled in the same update gets the full
    check of a new candidate (``Arrangement.recheck_behind``: it was made against the old
    plan, and the conflict areas alone let a crossing pair closer than the filter's
    barrier).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Protocol

import numpy as np

from planner.errors import ParameterError
from planner.parameters import POLICIES

STOP_SAMPLE = 0.5  # s: grid on which a plan's first stop is looked for (phase)
STOP_SPEED = 0.5  # m/s: a planned speed this low is a stop (as the scheduler's stop limit)
LEFT_TURN = np.pi / 4.0  # rad: a heading change to the left above this is a left turn

if TYPE_CHECKING:
    from planner.parameters import PlannerParams
    from planner.routes import MovementRoute
    from planner.scheduler import Plan, VehicleState


@dataclass(frozen=True)
class Arrangement:
    """The serving order of one update.

    ``items``: open plans (to be re-checked) and newcomers' states (to be scheduled), in
    the order the scheduler handles them; ``replan``: ids of open plans that get every
    check of a new candidate (spacing and barrier too), a vehicle was placed ahead of them;
    ``recheck_behind``: every open plan handled after a plan (re-)scheduled in this update
    gets those checks too (an order that is not the arrival order lets a vehicle be
    re-planned ahead of plans that were made against its old plan).
    """

    items: tuple[Plan | VehicleState, ...]
    replan: frozenset[str] = field(default_factory=frozenset)
    recheck_behind: bool = False


@dataclass(frozen=True)
class Context:
    """What a policy sees at one update (read only).

    ``plans``: every current plan (committed or open); ``smooth``: smooth arc length [m]
    of every automated vehicle; ``humans``: ``(incoming lane id, smooth arc length)`` of
    every SUMO-driven vehicle in the zone; ``routes``: the planner's routes.
    """

    t: float
    plans: dict[str, Plan]
    smooth: dict[str, float]
    humans: tuple[tuple[str, float], ...]
    routes: dict[str, MovementRoute]
    params: PlannerParams


class Policy(Protocol):
    """A crossing policy (see the module docstring)."""

    name: str

    def arrange(
        self, context: Context, open_plans: Sequence[Plan], newcomers: Sequence[VehicleState]
    ) -> Arrangement:
        """Serving order of ``open_plans`` (FCFS order) and ``newcomers`` (FCFS order)."""
        ...


class FcfsPolicy:
    """First come, first served: open plans in arrival order, then the newcomers."""

    name = "fcfs"

    def arrange(
        self, context: Context, open_plans: Sequence[Plan], newcomers: Sequence[VehicleState]
    ) -> Arrangement:
        return Arrangement(items=(*open_plans, *newcomers))


@dataclass
class _Group:
    head: str
    head_arrival: float  # s: the first vehicle's (planned or expected) junction entry
    size: int


class PlatoonPolicy:
    """Platoon batching with a size and time cap (see the module docstring).

    State across updates: the serving rank of the open plans (a promoted vehicle keeps its
    place ahead of the plans it was placed before) and the group of every vehicle.
    """

    name = "platoon"

    def __init__(self, params: PlannerParams) -> None:
        self.size = params.platoon_size
        self.window = params.platoon_window
        self.gap = params.platoon_gap
        self._newcomer_arrival: dict[str, float] = {}
        self._rank: dict[str, int] = {}
        self._group_of: dict[str, _Group] = {}

    def arrange(
        self, context: Context, open_plans: Sequence[Plan], newcomers: Sequence[VehicleState]
    ) -> Arrangement:
        known = context.smooth
        for vid in [v for v in self._group_of if v not in known]:
            del self._group_of[vid]
        order = {plan.vehicle_id: k for k, plan in enumerate(open_plans)}
        sequence: list[Plan | VehicleState] = sorted(
            open_plans,
            key=lambda p: (self._rank.get(p.vehicle_id, len(self._rank)), order[p.vehicle_id]),
        )
        replan: set[str] = set()
        self._newcomer_arrival = {}
        # approach position of every automated vehicle and human: (s, vehicle id or None)
        lanes: dict[str, list[tuple[float, str | None]]] = {}
        for vid, plan in context.plans.items():
            lane = context.routes[plan.movement_id].movement.incoming.id
            lanes.setdefault(lane, []).append((known[vid], vid))
        for lane, s in context.humans:
            lanes.setdefault(lane, []).append((s, None))
        for state in newcomers:
            vid = state.vehicle_id
            route = context.routes[state.movement_id]
            s = known[vid]
            approach = (route.movement.incoming.id, *route.parallel)
            ahead = sorted(
                (item for lane in approach for item in lanes.get(lane, ()) if item[0] > s),
                key=lambda item: (item[0], item[1] or ""),
            )
            position = len(sequence)
            group = None
            if ahead and ahead[0][1] is not None:
                leader = ahead[0][1]
                group = self._join(context, leader, route, s)
            if group is not None:
                # after every member of the group and every vehicle ahead on the approach
                # that is still open (the spacing check plans against leaders only)
                behind = {v for _, v in ahead if v is not None}
                members = {v for v, g in self._group_of.items() if g is group} | behind
                indices = [k for k, item in enumerate(sequence) if item.vehicle_id in members]
                position = max(indices) + 1 if indices else 0
                for item in sequence[position:]:
                    if item.vehicle_id in order:
                        replan.add(item.vehicle_id)
                group.size += 1
            else:
                group = _Group(vid, self._expected(context, route, s, None), 1)
            self._group_of[vid] = group
            self._newcomer_arrival[vid] = self._expected(
                context, route, s, ahead[0][1] if ahead else None
            )
            sequence.insert(position, state)
            lane = route.movement.incoming.id
            lanes.setdefault(lane, []).append((s, vid))
        self._rank = {item.vehicle_id: k for k, item in enumerate(sequence)}
        return Arrangement(items=tuple(sequence), replan=frozenset(replan))

    def _expected(
        self, context: Context, route: MovementRoute, s: float, leader: str | None
    ) -> float:
        """Expected junction entry [s]: free flow, and not before the leader's slot."""
        start = route.entry - context.params.reference_to_front
        free = context.t + max(start - s, 0.0) / route.v_cross
        if leader is not None and leader in context.plans:
            free = max(free, context.plans[leader].arrival_time + context.params.headway_time)
        return free

    def _join(self, context: Context, leader: str, route: MovementRoute, s: float) -> _Group | None:
        """The leader's group if the newcomer may join it (size and time caps), else None."""
        group = self._group_of.get(leader)
        if group is None:
            plan = context.plans.get(leader)
            if plan is None:
                return None
            group = _Group(leader, plan.arrival_time, 1)
            self._group_of[leader] = group
        if group.size >= self.size:
            return None
        expected = self._expected(context, route, s, leader)
        if expected > group.head_arrival + self.window:
            return None
        params = context.params
        plan = context.plans.get(leader)
        ahead = plan.arrival_time if plan is not None else self._newcomer_arrival[leader]
        follow = ahead + params.headway_time
        follow += (params.vehicle_length + params.standstill_gap) / route.v_cross
        if expected > follow + self.gap:
            return None  # not close behind its leader: no platoon, FCFS place
        return group


@dataclass
class _Phase:
    index: int  # creation order: groups are served in it
    head_arrival: float  # s: the first member's expected junction entry
    movements: set[str]
    members: set[str]


class PhasePolicy:
    """Groups of compatible movements, served one after another (module docstring).

    State across updates: the group of every vehicle (kept until it leaves the zone) and
    the pairwise compatibility of movements (from the routes' conflict areas, cached).
    """

    name = "phase"

    def __init__(self, params: PlannerParams) -> None:
        self.size = params.phase_size
        self.window = params.phase_window
        self.margin = params.phase_margin
        self._phases: list[_Phase] = []
        self._phase_of: dict[str, _Phase] = {}
        self._next = 0
        self._compatible: dict[tuple[str, str], bool] = {}

    def compatible(self, routes: dict[str, MovementRoute], a: str, b: str) -> bool:
        """True when movements ``a`` and ``b`` may be served in one group."""
        key = (a, b) if a <= b else (b, a)
        known = self._compatible.get(key)
        if known is None:
            ra, rb = routes[a], routes[b]
            lane_a, lane_b = ra.movement.incoming.id, rb.movement.incoming.id
            followers = a == b or lane_a == lane_b or lane_b in ra.parallel
            known = followers or not (set(ra.conflicts) & set(rb.conflicts))
            self._compatible[key] = known
        return known

    def arrange(
        self, context: Context, open_plans: Sequence[Plan], newcomers: Sequence[VehicleState]
    ) -> Arrangement:
        known = context.smooth
        for vid in [v for v in self._phase_of if v not in known]:
            self._phase_of.pop(vid).members.discard(vid)
        self._phases = [p for p in self._phases if p.members]
        order = {plan.vehicle_id: k for k, plan in enumerate(open_plans)}

        def rank(vid: str) -> int:
            phase = self._phase_of.get(vid)
            return -1 if phase is None else phase.index

        sequence: list[Plan | VehicleState] = sorted(
            open_plans, key=lambda p: (rank(p.vehicle_id), order[p.vehicle_id])
        )
        replan: set[str] = set()
        lanes: dict[str, list[tuple[float, str]]] = {}
        for vid, plan in context.plans.items():
            lane = context.routes[plan.movement_id].movement.incoming.id
            lanes.setdefault(lane, []).append((known[vid], vid))
        # nobody is placed ahead of a vehicle that can no longer give up its slot within
        # its braking limits: re-planned, it would get a best effort the filter must brake
        protected = max(
            (rank(p.vehicle_id) for p in open_plans if newcomers and self._protected(context, p)),
            default=-1,
        )
        for state in newcomers:
            vid = state.vehicle_id
            route = context.routes[state.movement_id]
            s = known[vid]
            approach = (route.movement.incoming.id, *route.parallel)
            # not ahead of a vehicle ahead on its approach: the spacing check plans
            # against leaders only
            floor = max(
                (rank(v) for lane in approach for sv, v in lanes.get(lane, ()) if sv > s),
                default=protected,
            )
            floor = max(floor, protected)
            expected = (
                context.t
                + max(route.entry - context.params.reference_to_front - s, 0.0) / route.v_cross
            )
            phase = next(
                (
                    p
                    for p in self._phases
                    if p.index >= floor
                    and len(p.members) < self.size
                    and expected <= p.head_arrival + self.window
                    and all(
                        self.compatible(context.routes, state.movement_id, m) for m in p.movements
                    )
                ),
                None,
            )
            if phase is None:
                phase = _Phase(self._next, expected, set(), set())
                self._next += 1
                self._phases.append(phase)
            phase.movements.add(state.movement_id)
            phase.members.add(vid)
            self._phase_of[vid] = phase
            position = len(sequence)
            while position > 0 and rank(sequence[position - 1].vehicle_id) > phase.index:
                position -= 1
            for item in sequence[position:]:
                if item.vehicle_id in order:
                    replan.add(item.vehicle_id)
            sequence.insert(position, state)
            lanes.setdefault(route.movement.incoming.id, []).append((s, vid))
        return Arrangement(items=tuple(sequence), replan=frozenset(replan), recheck_behind=True)

    def _protected(self, context: Context, plan: Plan) -> bool:
        """Whether ``plan``'s vehicle is within braking distance + ``phase_margin`` of the
        point its plan stops at or enters the junction, whichever comes first."""
        params = context.params
        route = context.routes[plan.movement_id]
        s = context.smooth[plan.vehicle_id]
        end = route.entry - params.reference_to_front
        profile = plan.trajectory.profile
        t = context.t
        _, speed, _ = profile.evaluate(np.array([t]))
        v = max(float(speed[0]), 0.0)
        reach = v * v / (2.0 * -params.a_min) + self.margin
        if end - s <= reach:
            return True
        # a safe plan (HOLD: no arrival) is sampled to its stand: it stops before the entry
        until = min(plan.arrival_time, float(profile.breaks[-1]))
        if until > t:
            times = np.arange(t, until, STOP_SAMPLE)
            positions, speeds, _ = profile.evaluate(times)
            stopped = np.flatnonzero(speeds <= STOP_SPEED)
            if stopped.size and positions[stopped[0]] - s <= reach:
                return True
        return False


def turn_angle(route: MovementRoute) -> float:
    """Signed heading change [rad] of a movement, from the end of its incoming lane to the
    start of its outgoing lane (positive: to the left)."""
    lanes = route.movement.lanes
    a = lanes[0].shape[-1] - lanes[0].shape[-2]
    b = lanes[-1].shape[1] - lanes[-1].shape[0]
    return float(np.arctan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]))


def opposing_left_turns(routes: dict[str, MovementRoute]) -> dict[str, tuple[str, ...]]:
    """Per left-turn movement, the left turns it can cross with: left turns (heading change
    over ``LEFT_TURN`` to the left) from another incoming edge that share no conflict area
    with it (the opposing left turn of a four-way junction). Movements with none are left
    out."""
    left = [m for m, r in routes.items() if turn_angle(r) > LEFT_TURN]
    partners: dict[str, tuple[str, ...]] = {}
    for m in left:
        rm = routes[m]
        edge = rm.movement.incoming.edge_id
        found = tuple(
            sorted(
                o
                for o in left
                if routes[o].movement.incoming.edge_id != edge
                and not (set(rm.conflicts) & set(routes[o].conflicts))
            )
        )
        if found:
            partners[m] = found
    return partners


def make_policy(params: PlannerParams) -> Policy:
    """The policy named by ``params.policy``."""
    if params.policy == "fcfs":
        return FcfsPolicy()
    if params.policy == "platoon":
        return PlatoonPolicy(params)
    if params.policy == "phase":
        return PhasePolicy(params)
    raise ParameterError(
        f"PlannerParams.policy = {params.policy!r}: expected one of {', '.join(POLICIES)}"
    )
