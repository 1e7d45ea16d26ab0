"""Parameters of the crossing planner (the ``[planner]`` table of ``scenario.toml``).

Field names equal the TOML keys, so ``PlannerParams(**table)`` loads the table;
unknown keys fail in the constructor (a ``TypeError`` naming the key) and bad
values raise :class:`~planner.errors.ParameterError` naming field, value and
expectation. The one field that is not a key, ``barrier``, is the safety filter's
set the plans are checked against (:class:`FilterBarrier`); the co-simulation
builds it from the ``[cbf]`` table (``cosim.safety.envelope``). Likewise
``lateral_clearance`` is the relation rule's footprint gap beside (``[safety]``).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields

from planner.errors import ParameterError
from planner.validation import require_finite, require_non_negative, require_positive

POLICIES = ("fcfs", "platoon", "phase")  # planner.policy
BARRIER_WINDOWS = ("areas", "rule")  # planner.barrier_window


@dataclass(frozen=True)
class FilterBarrier:
    """The safety filter's set, as the scheduler checks pairs of plans against it.

    The braking-aware barrier ``h1 = rdot + sqrt(2 A (r - d + z0)) - sqrt(2 A z0) >= 0``
    and the collision-cone gate of the filter (docs/safety_filter.md, section 3). The
    defaults are those of ``cbf.FilterParams``; a run gets the scenario's values.

    Parameters
    ----------
    distance : float
        d [m]: the filter's barrier distance ``d_min + margin``.
    braking_decel : float
        A [m/s^2]: the closing deceleration the barrier budgets for.
    offset : float
        z0 [m] of the braking-aware term.
    distance_floor : float
        Smallest ``r - d + z0`` [m] inside the square root.
    cone_heading_tol : float
        Heading gate [rad] in [0, pi/2] of the cone for parallel and antiparallel pairs.
    cone_opposing_tol : float
        Heading gate [rad] in [0, pi/2] of the cone for opposing pairs (``cos dpsi < 0``).
    sideslip_length, sideslip_understeer : float
        The vehicle's steady-state sideslip at its reference point (the centre of gravity),
        ``beta = kappa (sideslip_length - sideslip_understeer v^2)`` [rad] on a path of
        curvature ``kappa`` at speed ``v``: the filter gates the cone on the body heading,
        which is the path tangent turned by ``-beta`` (``lr`` [m] and ``m lf / (Cr L)``
        [s^2/m] of a linear-tyre bicycle; the co-simulation takes them from ``[predictor]``).
        0 and 0: the heading is the tangent.
    crossing : {"h1", "backup"}
        The filter's row of a crossing pair (``cbf.crossing_barrier``): "backup" checks
        crossing samples (headings outside the cone's gates) against the backup barrier
        ``cbf.barriers.backup_barrier`` instead of h1 (docs/safety_filter.md, section 3).
    backup_jerk : float
        J [m/s^3] of the later vehicle's brake ramp in the backup barrier
        (``FilterParams.backup_jerk``).
    first_decel : float
        The first vehicle's hardest braking [m/s^2] > 0 in the backup barrier (``-limits.a_min``).
    cone_kappa : float
        kappa1 [1/s] of the filter's cone chain (``cbf.kappa1``): with
        ``PlannerParams.barrier_window = "rule"`` a sample the cone accepts must also have
        the chain the filter asks for the cone row, ``hcdot + cone_kappa hc >= 0``
        (``hcdot`` from the samples' central differences,
        :func:`planner.scheduler.cone_chain_violations`).
    """

    distance: float = 5.1
    braking_decel: float = 4.0
    offset: float = 0.5
    distance_floor: float = 1.0e-3
    cone_heading_tol: float = 0.15
    cone_opposing_tol: float = 1.0
    sideslip_length: float = 0.0
    sideslip_understeer: float = 0.0
    crossing: str = "h1"
    backup_jerk: float = 20.0
    first_decel: float = 6.0
    cone_kappa: float = 3.0

    def __post_init__(self) -> None:
        if self.crossing not in ("h1", "backup"):
            raise ParameterError(
                f"FilterBarrier.crossing = {self.crossing!r}: expected 'h1' or 'backup'"
            )
        for name in ("backup_jerk", "first_decel", "cone_kappa"):
            require_positive(self, name, getattr(self, name), ParameterError)
        for name in ("distance", "braking_decel", "offset", "distance_floor"):
            require_positive(self, name, getattr(self, name), ParameterError)
        for name in ("sideslip_length", "sideslip_understeer"):
            require_non_negative(self, name, getattr(self, name), ParameterError)
        for name in ("cone_heading_tol", "cone_opposing_tol"):
            value = getattr(self, name)
            if not 0.0 <= require_finite(self, name, value, ParameterError) <= 0.5 * math.pi:
                raise ParameterError(
                    f"FilterBarrier.{name} = {value!r}: expected a value in [0, pi/2] rad"
                )


@dataclass(frozen=True)
class PlannerParams:
    """Tuning of the scheduler and the trajectory generator (SI units).

    Parameters
    ----------
    policy : str
        Crossing policy (:mod:`planner.policy`): ``"fcfs"`` (first come, first served by
        arrival at the zone) or ``"platoon"`` (platoon batching: a follower on the same
        approach is served right after its leader's group, within the two caps below) or
        ``"phase"`` (movements with no conflict area between them are served as one group,
        one stream switch per group, within ``phase_size`` and ``phase_window``).
    platoon_size : int
        ``platoon`` only: most vehicles [-] in one group, its first vehicle included.
    platoon_window : float
        ``platoon`` only: longest time [s] from a group's first arrival to a member's
        expected arrival.
    platoon_gap : float
        ``platoon`` only: a newcomer joins its leader's group only if its expected arrival
        is at most this much [s] later than the same-lane headway behind the leader's slot
        (close behind it: a platoon, not a vehicle far back).
    phase_size : int
        ``phase`` only: most vehicles [-] in one group of compatible movements.
    phase_window : float
        ``phase`` only: longest time [s] from a group's first expected entry to a
        member's expected entry (a group joined later is closed: no starvation).
    phase_margin : float
        ``phase`` only: distance [m] on top of the braking distance ``v^2 / (2 |a_min|)``
        within which a vehicle is no longer passed by a newcomer placed ahead of it: when
        that close to the entry or to its plan's first stop (behind its leader), a
        re-plan would ask more braking than it has.
    clearance_time : float
        Time margin [s] between one vehicle leaving a conflict area and a conflicting
        vehicle entering it.
    headway_time : float
        Time headway [s] between consecutive vehicles on a shared incoming or
        outgoing lane, on top of ``(vehicle_length + standstill_gap) / speed``.
    standstill_gap : float
        Bumper-to-bumper gap [m] kept behind a stopped vehicle on the same lane.
    v_max : float
        Planned speed bound [m/s] (also capped by lane speed limits).
    a_min, a_max : float
        Planned acceleration bounds [m/s^2] (within the plant's input limits).
    lateral_accel_max : float
        Lateral acceleration bound [m/s^2] that caps the crossing speed
        ``sqrt(lateral_accel_max / max |kappa|)``.
    yaw_rate_max : float
        Yaw rate bound [rad/s] that caps the crossing speed ``yaw_rate_max / max |kappa|``
        as well (the tight turns; 0 = no cap). On the shipped four-way networks it holds
        the right turns (radius about 9.7 m), whose heading sweeps across the opposing
        approach, to the speed at which the safety filter's opposing-cone rows do not
        brake them mid-turn (docs/efficiency.md, "What the delay at 1000 veh/h is made of").
    exit_accel : float
        Acceleration [m/s^2] from the crossing speed back to the exit lane's speed.
    lateral_margin : float
        Distance [m] added to the vehicle width to draw a conflict area: where two paths
        conflict, the area covers the samples closer than ``vehicle_width +
        lateral_margin`` to the other path (the centre-distance spec of crossing pairs).
    lateral_clearance : float
        Footprint gap [m] of two vehicles beside each other (``[safety]``, not a
        ``[planner]`` key): two paths conflict only where they come closer than
        ``vehicle_width + lateral_clearance`` (the relation rule's corridor); lanes
        farther apart are beside each other and are neither offset nor ordered.
    look_ahead : float
        Length [m] of the relation rule's path ahead (``[safety] look_ahead``, not a
        ``[planner]`` key), for ``barrier_window = "rule"``.
    barrier_window : str
        Which samples of a crossing pair the barrier check judges: ``"areas"`` (default)
        from ``BARRIER_LEAD`` before the first shared conflict area until the first of the
        two is out of the shared areas; ``"rule"`` (off by default) only those of that
        window where the relation rule may relate the pair as crossing (both paths ahead
        reach the part of the path within the rule's corridor of the other's, neither past
        it; widened by ``RULE_WINDOW_MARGIN``): the samples the safety filter has a spacing
        row for (docs/planner.md, "The rule's window").
    vehicle_length, vehicle_width : float
        Footprint [m] assumed for every vehicle.
    reference_to_front : float
        Distance [m] from the tracked reference point to the front bumper
        (``vehicle_length / 2`` for the footprint centre).
    human_a_max, human_a_min : float
        Acceleration bounds [m/s^2] assumed for SUMO-driven vehicles (earliest arrival).
    human_v_max : float
        Speed bound [m/s] assumed for SUMO-driven vehicles (earliest arrival).
    human_v_floor : float
        Lowest average speed [m/s] assumed for a SUMO-driven vehicle until it leaves a
        conflict area (latest exit); refreshed at every observation.
    commit_margin : float
        Extra distance [m] on top of the braking distance inside which a plan is
        committed (no longer rescheduled).
    replan_deviation : float
        Distance [m] between a vehicle's observed arc length and its plan's beyond
        which the plan is void (the safety filter held the vehicle back) and the
        vehicle is re-planned from its current state, committed or not.
    max_delay : float
        Longest delay [s] the slot search considers beyond the earliest arrival.
    smoothing_length : float
        Corner-rounding length [m] of the path smoothing.
    sample_spacing : float
        Resampling step and curved-part knot spacing [m] of the path.
    tail_time : float
        Duration [s] of the final constant-speed piece after the exit ramp.
    update_budget : float
        Wall time [s] one :meth:`~planner.CrossingPlanner.update` may spend scheduling; 0
        (the default) = no budget. Past it, the vehicles not yet (re-)planned get the safe
        plan (stop before the junction entry, :data:`~planner.ProfileStatus.HOLD`) and the
        update reports the overrun (docs/planner.md, "Update budget"). The one input of the
        planner that is wall time: a run whose updates stay inside it is unchanged.
    search_checks : int
        Spacing and barrier checks the slot searches of one update may spend together; 0
        (the default) = no cap. A search that reaches it stops and its vehicle, if it can
        stop before the junction entry within ``a_min``, gets the safe plan
        (:data:`~planner.ProfileStatus.HOLD`) and is searched at the next update with
        twice the allowance per update held (docs/planner.md, "The slot search's bound").
        Counts, not wall time: a run is the same on any machine.
    insertion_room : bool
        Keep room in every plan for a vehicle inserted at ``v_max`` at the start of the
        parallel lane (no stop closer than about 39 m to the edge start). Needed only
        when SUMO inserts vehicles on its own; ``cosim run`` holds every departure until
        its entry is safe (docs/cosim.md, "Departures"), so the scenarios set it false:
        with it on, a vehicle behind a queue near the boundary finds no plan and drives
        up beside the queue on its best effort.
    packed_gap : bool
        False (main's rule): the approach keeps ``vehicle_length + standstill_gap`` to an
        automated leader from the first sample on, and a follower already closer (a queue
        the safety filter packed to 5.1 m) gets the search's best effort, which ignores
        the leader. True: behind such a leader the plan keeps the gap there is now, less
        the braking to the leader's speed (``CrossingPlanner._leader_minimum``). Off by
        default: on the heavy grid it removed the following episode and cut the filter's
        infeasible substeps 12280 -> 4124, but that run failed on a spillback pair
        instead (docs/measured.md, "The heavy grid, 240 s").
    exit_room : bool
        False (the default: main's rule). True: a vehicle is scheduled to cross only while
        its exit lane has room for it to stand clear of the junction behind the vehicles on
        that lane (a queue of the next junction: the caller passes them,
        ``update(exits=...)``) and the vehicles of this junction bound for it ahead of it;
        else it gets the safe plan (stop before the entry) and is planned again at every
        update (``CrossingPlanner._exit_blocked``; docs/planner.md, "Room on the exit
        lane"). Without ``exits`` the rule has nothing to read and is off. Off by default:
        on the heavy grid it held a moving vehicle so abruptly that its follower, which
        could not stop behind it within ``a_min``, ran into it (docs/measured.md, "The heavy
        grid, 240 s").
    standing_reservation : bool
        False (the default: main's rule). True: while an automated vehicle stands (at most
        0.5 m/s) inside the junction, no other vehicle is scheduled through the conflict
        areas it is in: one whose movement shares such an area gets the safe plan (stop
        before the entry) until it moves (``CrossingPlanner._standing``; docs/planner.md, "A
        vehicle standing inside the junction"). Off, the stander's plan ("already crossing"
        at ``max(v, 1 m/s)``) is all the others are scheduled against. Off by default: it
        holds with the same safe plan as ``exit_room``, not measured on its own
        (docs/measured.md).
    exit_window : float
        0 (the default: spill19's rule): a vehicle the exit-room rule or the standing
        reservation holds gets the safe plan (constant deceleration to a stop before the
        entry or behind its leader's stop). > 0 [s]: it gets the late-arrival window
        instead, the earliest feasible slot arriving no earlier than this long from now,
        made again while it is held once its arrival is less than half of it ahead
        (``CrossingPlanner._window_plan``; docs/planner.md, "The late-arrival window");
        the safe plan only where the search finds no feasible slot.
    follower_areas : bool
        True (main's rule): a vehicle is kept out of every conflict area a vehicle ahead
        of it on the same movement (same incoming and outgoing lane) occupies, plus
        ``clearance_time``, on top of the headway. False: such a follower gets the
        headway at the entry and the exit gap only (``planner.reservations``: on one path
        a time gap ``g`` at both ends is at least ``g`` at every point between, a centre
        distance of at least ``headway_time * v + vehicle_length + standstill_gap``);
        diverging, merging and crossing pairs keep the areas (docs/efficiency.md, "Same-
        movement followers and the conflict areas").
    barrier : FilterBarrier
        The safety filter's set the crossing plans are checked against (not a TOML key).
    """

    policy: str = "fcfs"
    platoon_size: int = 6
    platoon_window: float = 12.0
    platoon_gap: float = 2.0
    phase_size: int = 8
    phase_window: float = 10.0
    phase_margin: float = 20.0
    clearance_time: float = 0.6
    headway_time: float = 1.5
    standstill_gap: float = 2.5
    v_max: float = 13.89
    a_min: float = -3.0
    a_max: float = 2.0
    lateral_accel_max: float = 2.5
    yaw_rate_max: float = 0.0
    exit_accel: float = 1.5
    lateral_margin: float = 0.4
    vehicle_length: float = 4.8
    vehicle_width: float = 1.8
    reference_to_front: float = 2.4
    human_a_max: float = 2.6
    human_a_min: float = -4.5
    human_v_max: float = 16.0
    human_v_floor: float = 3.0
    commit_margin: float = 5.0
    replan_deviation: float = 2.0
    max_delay: float = 120.0
    smoothing_length: float = 2.0
    sample_spacing: float = 0.5
    tail_time: float = 5.0
    update_budget: float = 0.0
    search_checks: int = 0
    insertion_room: bool = False
    follower_areas: bool = True
    packed_gap: bool = False
    exit_room: bool = False
    standing_reservation: bool = False
    exit_window: float = 0.0
    lateral_clearance: float = 0.5
    look_ahead: float = 40.0
    barrier_window: str = "areas"
    barrier: FilterBarrier = field(default_factory=FilterBarrier)

    def __post_init__(self) -> None:
        if self.barrier_window not in BARRIER_WINDOWS:
            raise ParameterError(
                f"PlannerParams.barrier_window = {self.barrier_window!r}: expected one of "
                f"{', '.join(BARRIER_WINDOWS)}"
            )
        if self.policy not in POLICIES:
            raise ParameterError(
                f"PlannerParams.policy = {self.policy!r}: expected one of {', '.join(POLICIES)}"
            )
        checks = self.search_checks
        if isinstance(checks, bool) or not isinstance(checks, int) or checks < 0:
            raise ParameterError(
                f"PlannerParams.search_checks = {checks!r}: expected an integer >= 0 "
                "(checks per update, 0 = no cap)"
            )
        for name in ("platoon_size", "phase_size"):
            size = getattr(self, name)
            if isinstance(size, bool) or not isinstance(size, int) or size < 1:
                raise ParameterError(
                    f"PlannerParams.{name} = {size!r}: expected an integer >= 1 (vehicles)"
                )
        negative = {"a_min", "human_a_min"}
        non_negative = {
            "clearance_time",
            "headway_time",
            "standstill_gap",
            "lateral_margin",
            "lateral_clearance",
            "commit_margin",
            "update_budget",
            "platoon_gap",
            "yaw_rate_max",
            "phase_margin",
            "exit_window",
        }
        for item in fields(self):
            if item.name in (
                "policy",
                "barrier_window",
                "insertion_room",
                "follower_areas",
                "packed_gap",
                "exit_room",
                "standing_reservation",
                "barrier",
                "platoon_size",
                "phase_size",
                "search_checks",
            ):
                continue
            value = getattr(self, item.name)
            if item.name in negative:
                if require_finite(self, item.name, value, ParameterError) >= 0.0:
                    raise ParameterError(
                        f"PlannerParams.{item.name} = {value!r}: expected a number < 0"
                    )
            elif item.name in non_negative:
                require_non_negative(self, item.name, value, ParameterError)
            else:
                require_positive(self, item.name, value, ParameterError)
        if not isinstance(self.barrier, FilterBarrier):
            raise ParameterError(
                f"PlannerParams.barrier = {self.barrier!r}: expected a FilterBarrier"
            )
        if self.reference_to_front > self.vehicle_length:
            raise ParameterError(
                f"PlannerParams.reference_to_front = {self.reference_to_front!r}: expected a value "
                f"<= vehicle_length = {self.vehicle_length!r}"
            )

    @property
    def relation_distance(self) -> float:
        """Distance [m] between two paths below which they conflict (the rule's corridor
        ``vehicle_width + lateral_clearance``); farther apart they run beside each other."""
        return self.vehicle_width + self.lateral_clearance

    @property
    def conflict_distance(self) -> float:
        """Distance [m] to another path within which a conflict area is drawn."""
        return self.vehicle_width + self.lateral_margin

    @property
    def reference_to_rear(self) -> float:
        """Distance [m] from the reference point to the rear bumper."""
        return self.vehicle_length - self.reference_to_front
