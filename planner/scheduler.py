"""First-come-first-served crossing scheduler and its plans.

:class:`CrossingPlanner` is called once per planner step with the observed states
of the automated and SUMO-driven vehicles in the control zone. Automated vehicles
seen for the first time are scheduled in arrival order (ties: closer to the
junction first, then id): each gets the earliest junction-entry time ``t_a`` that

* is reachable within the planner's speed/acceleration bounds,
* keeps every conflict area it shares with an earlier reservation free of the
  other vehicle plus ``clearance_time`` (see :mod:`planner.reservations`),
* follows any leader on its incoming lane by the headway, keeps the headway
  (plus catch-up) to vehicles on its outgoing lane, and
* yields a feasible approach profile that keeps ``vehicle_length +
  standstill_gap`` to an automated leader on its lane, and the parallel-lane offset
  (``MovementRoute.parallel``) to an automated leader on a lane of its approach closer
  than the relation rule's corridor (none at ordinary lane widths: vehicles on the
  lanes of one approach are beside each other and overtake), at every sampled instant;
  with ``packed_gap`` (off by default), behind a leader already closer than that (a
  queue the safety filter packed to its 5.1 m), the gap there is now, less the braking to
  the leader's speed (:meth:`CrossingPlanner._leader_minimum`): the plan does not close
  in further.

Then the approach is planned energy-optimally (:func:`planner.speed_profile.plan_profile`),
the junction is crossed at constant speed and the exit lane regained with a
constant-acceleration ramp. Plans not yet committed (the vehicle can still stop
before the junction) are re-checked at every step against the refreshed
reservations of SUMO-driven vehicles and re-planned from the vehicle's current
state when violated, keeping their FCFS order. A vehicle no longer passed in is
released.

States use the raw arc length of :meth:`planner.geometry.Movement.arc_length` of the
vehicle's *reference point* (``reference_to_front`` behind the front bumper).
"""

from __future__ import annotations

import bisect
import importlib
import itertools
import logging
import math
import sys
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import numpy as np

from planner.backup import backup_values, later_is_a
from planner.errors import ScheduleError
from planner.geometry import JunctionGeometry
from planner.parameters import FilterBarrier, PlannerParams
from planner.policy import Context, FcfsPolicy, make_policy
from planner.reservations import (
    HUMAN_SPEED_FRACTION,
    ForbiddenSet,
    Slot,
    crossing_offsets,
    forbidden_arrivals,
    human_slot,
    is_allowed,
    padded,
    queue_release,
)
from planner.routes import MovementRoute, build_route
from planner.signals import SignalTimes
from planner.speed_profile import (
    BOUND_TOL,
    RAMP_FRACTIONS,
    REST_SPEED,
    Bounds,
    ProfileStatus,
    SpeedProfile,
    earliest_arrival,
    pieces_to_profile,
    plan_profile,
    stop_and_go_profiles,
)
from planner.trajectory import Trajectory
from planner.validation import require_finite, require_non_negative, require_text

logger = logging.getLogger(__name__)

RETRY_STEP = 0.5  # s: arrival-time increment when a candidate slot is rejected
MAX_RETRIES = 80
SPACING_SAMPLE = 0.2  # s: sampling step of the same-lane spacing check
GO_FRACTION = 0.5  # share of a_max a slow vehicle is assumed to use to reach its crossing speed
MIN_CROSSING_SPEED = 1.0  # m/s: floor of the reachable crossing speed
LEADER_STOP_SPEED = 0.5  # m/s: a leader's planned speed below this is its stop (_leader_stop)
# s: look-ahead of the stop limits behind a slow leader on the same or the parallel lane
FOLLOW_LOOKAHEAD = (16.0, 8.0, 4.0, 2.0, 0.0)
# s: after this, a plan keeps room for an insertion beside it (see _spacing_ok)
INSERTION_GRACE = 1.0
_FLOAT_MAX = sys.float_info.max
HUMAN_REPLAN_PAD = 1.0  # s: SUMO-driven windows are this much longer when (re-)planning
# crossing speed as a share of the movement's v_cross, tried in turn when no feasible slot is found
SLOWDOWN_FACTORS = (1.0, 0.75, 0.5, 0.35)
# m: the safe plan of an update over its budget stops the reference point this far before
# the point where the front reaches the junction entry
HOLD_MARGIN = 0.5
HOLD_STAND = 1.0  # s: the stand piece of a safe plan (the profile extrapolates at rest after)
# Crossing plans are checked against the safety filter's braking-aware barrier and cone
# (PlannerParams.barrier, built from the scenario's [cbf] table), because otherwise the
# filter brakes both vehicles of a schedule the conflict areas allow
# (test_crossing_plans_stay_inside_the_filters_braking_barrier).
BARRIER_SAMPLE = 0.1  # s: sampling step of the barrier check
BARRIER_LEAD = 6.0  # s: the check starts this long before the first shared conflict area
# m: planner.barrier_window = "rule" widens the relation rule's crossing interval of a pair
# by this at both ends (the rule's centre against the plan's reference point, its raw lane
# shapes against the smoothed paths, the tracking error; docs/planner.md, "The rule's window")
RULE_WINDOW_MARGIN = 2.5
RULE_WINDOW_SAMPLE = 0.1  # m: path samples of the corridor intervals (_rule_corridor)
_DEFAULT_BARRIER = FilterBarrier()
# most spacing + barrier checks of one candidate arrival: its optimal approach and the
# stop-and-wait alternatives (a stop limit and one per look-ahead, two ramp fractions each;
# speed_profile.stop_and_go_profiles). The held vehicle the check cap serves first gets
# at least this many, so its resumed search passes at least one candidate per update.
CANDIDATE_CHECKS = 2 * (1 + (len(RAMP_FRACTIONS) - 1) * (1 + len(FOLLOW_LOOKAHEAD)))
BARRIER_DISTANCE = _DEFAULT_BARRIER.distance  # m: the default barrier's d (callers, tests)
# The exit-room rule (CrossingPlanner._exit_blocked; docs/planner.md, "Room on the exit lane"):
# a vehicle on an exit lane slower than this is (the tail of) a queue that stays where it is
QUEUE_SPEED = 3.0  # m/s
EXIT_ROOM_MARGIN = 0.5  # m: a vehicle standing at the queue's tail keeps its rear this far out
# m: a vehicle of the junction counts as on its exit lane (observed there) once its front is
# this far past the junction exit; before that it counts as bound for the lane (both may
# count near the line: the rule errs on the side of less room)
EXIT_ON_TOLERANCE = 1.0
# The standing reservation (CrossingPlanner._standing; docs/planner.md, "A vehicle standing
# inside the junction"): a vehicle past its entry and not out of the junction at this speed
# or less holds the conflict areas its footprint (and this much ahead of its front) is in
STAND_SPEED = 0.5  # m/s
STAND_AHEAD = 1.0  # m
# The blocked search's bound (CrossingPlanner._search_blocked, approach_floor): an approach's speed
# at its start is the vehicle's within START_SPEED_MARGIN [s] times the larger acceleration
# bound (pieces_to_profile drops a ramp of at most 1e-9 s; twice that for the rounding of its
# duration); SPEED_SLACK [m/s] and POSITION_SLACK [m] cover the speed steps such dropped
# pieces leave later in a profile (at most 1e-9 s times an acceleration bound each, a few
# per profile) and the rounding of the evaluations, with a margin of 50 or more
START_SPEED_MARGIN = 2e-9
SPEED_SLACK = 1e-6
POSITION_SLACK = 1e-4


def _h1_rejects(dp, dv, barrier: FilterBarrier) -> tuple[np.ndarray, np.ndarray]:
    """The pair's centre distance r [m] (floored at 1e-9) and where the braking-aware
    barrier h1 < 0, per sample (``dp``, ``dv``: ego minus other)."""
    d, A, z0 = barrier.distance, barrier.braking_decel, barrier.offset
    r = np.maximum(np.hypot(dp[:, 0], dp[:, 1]), 1e-9)
    rdot = (dp * dv).sum(axis=1) / r
    z = np.maximum(r - d + z0, barrier.distance_floor)
    return r, rdot + np.sqrt(2.0 * A * z) - math.sqrt(2.0 * A * z0) < 0.0


def _cone_accepts(dp, dv, r, e_a, e_b, barrier: FilterBarrier):
    """Per sample: the headings within a cone gate, the cone accepting the pair there
    (gate, miss >= d at constant velocity), and the cone barrier hc."""
    d = barrier.distance
    cos_d = (e_a * e_b).sum(axis=1)
    sin_d = np.abs(e_a[:, 0] * e_b[:, 1] - e_a[:, 1] * e_b[:, 0])
    opposing = (cos_d < 0.0) & (sin_d <= math.sin(barrier.cone_opposing_tol))
    gate = (sin_d <= math.sin(barrier.cone_heading_tol)) | opposing
    q = r * r - d**2
    w = np.hypot(dv[:, 0], dv[:, 1])
    hc = (dp * dv).sum(axis=1) + w * np.sqrt(np.maximum(q, 0.0))
    return gate, gate & (q > 1e-6) & (w > 1e-6) & (hc > 0.0), hc


def barrier_violations(
    p_a, v_a, e_a, p_b, v_b, e_b, barrier: FilterBarrier = _DEFAULT_BARRIER, h1_only=None
) -> np.ndarray:
    """Samples where the filter's barriers reject a pair of planned motions (bool array).

    ``p_*``, ``v_*``: (n, 2) positions [m] and velocities [m/s] on a common time grid;
    ``e_*``: (n, 2) unit body headings (:func:`body_headings`; the path tangents when
    the barrier has no sideslip model); ``barrier``: the filter's set.
    A sample is accepted if the braking-aware barrier h1 >= 0, or if the headings are
    within the filter's cone gate and the constant-velocity closest approach is >= d. The
    gate is on the headings, as in the filter (``cbf._kernel_core``: ``X[:, 2]``), not on
    the velocity directions: a vehicle waiting at rest has a heading, and traffic passing
    it on another lane at a miss >= d is inside the filter's set (docs/planner.md,
    "Waiting beside passing traffic").

    ``h1_only`` (bool per sample, or one bool): samples that keep h1 and the cone with
    ``barrier.crossing = "backup"``: a merging pair, which the relation rule relates as
    following, so the filter gives it no backup row (docs/planner.md, "The barrier check").
    """
    d, A = barrier.distance, barrier.braking_decel
    dp = p_a - p_b
    dv = v_a - v_b
    r, bad = _h1_rejects(dp, dv, barrier)
    backup = barrier.crossing == "backup"
    if not backup and not np.any(bad):
        return bad
    gate, cone_ok, _ = _cone_accepts(dp, dv, r, e_a, e_b, barrier)
    if not backup:
        return bad & ~cone_ok
    # crossing samples (outside the cone's gates): the filter's backup row instead of h1
    # (cbf.crossing_barrier = "backup"; planner.backup, the plans' accelerations taken as 0)
    out = bad & ~cone_ok
    by_backup = ~gate if h1_only is None else ~gate & ~np.asarray(h1_only, dtype=bool)
    cross = np.flatnonzero(by_backup)
    if cross.size:
        pa, pb, ea, eb = p_a[cross], p_b[cross], e_a[cross], e_b[cross]
        Va = np.hypot(v_a[cross, 0], v_a[cross, 1])
        Vb = np.hypot(v_b[cross, 0], v_b[cross, 1])
        hb = np.empty(cross.size)
        backup_values(
            pa, ea, Va, pb, eb, Vb, later_is_a(pa, ea, Va, pb, eb, Vb),
            d, A, barrier.backup_jerk, -barrier.first_decel, hb,
        )  # fmt: skip
        out[cross] = hb < 0.0
    return out


def cone_chain_violations(
    p_a,
    v_a,
    e_a,
    p_b,
    v_b,
    e_b,
    barrier: FilterBarrier,
    edges: Sequence[int],
    dt: float = BARRIER_SAMPLE,
) -> np.ndarray:
    """Samples that :func:`barrier_violations` accepts by the cone alone (h1 < 0, headings
    within a cone gate, ``hc > 0``) where the filter's cone chain is not valid,
    ``hcdot + cone_kappa hc < 0`` (bool array; ``planner.barrier_window = "rule"``).

    The filter takes the cone's row only while that chain holds (docs/safety_filter.md,
    "Passing traffic": condition 3), else the braking-aware row. ``hcdot`` is the central
    difference of ``hc`` over the samples' step ``dt`` within each grid ``[edges[k],
    edges[k + 1])`` (one-sided at a grid's ends, ``np.gradient``), so it carries the turn
    of a vehicle's velocity, which the plans' samples hold no acceleration for.
    """
    dp = p_a - p_b
    dv = v_a - v_b
    r, h1_bad = _h1_rejects(dp, dv, barrier)
    _, cone_ok, hc = _cone_accepts(dp, dv, r, e_a, e_b, barrier)
    by_cone = h1_bad & cone_ok
    hcdot = np.zeros(hc.shape)
    for lo, hi in itertools.pairwise(edges):
        if hi - lo >= 2:
            hcdot[lo:hi] = np.gradient(hc[lo:hi], dt)
    return by_cone & (hcdot + barrier.cone_kappa * hc < 0.0)


def rule_window(corridor: tuple[float, float], look_ahead: float) -> tuple[float, float]:
    """The arc lengths [m] of a vehicle's reference point within which the relation rule
    may relate it as crossing with another (``planner.barrier_window = "rule"``): its path
    ahead (``look_ahead``) reaches ``corridor`` (the part of its path within the rule's
    corridor width of the other's path) and it is not past it, widened by
    ``RULE_WINDOW_MARGIN`` at both ends."""
    c_in, c_out = corridor
    return c_in - look_ahead - RULE_WINDOW_MARGIN, c_out + RULE_WINDOW_MARGIN


def body_headings(
    path, s: np.ndarray, tangent: np.ndarray, speed, barrier: FilterBarrier
) -> np.ndarray:
    """Unit body headings of a vehicle whose reference point follows ``path`` at arc
    lengths ``s`` with unit tangents ``tangent`` and speeds ``speed``: the tangent turned
    by minus the steady-state sideslip ``beta = kappa (sideslip_length -
    sideslip_understeer v^2)`` of ``barrier`` (``tangent`` itself when both are 0).

    The filter gates its cone on the body heading, which trails the tangent in a turn:
    judged on the tangent, a gate could be open for the planner and still shut for the
    filter (regression: ``tests/planner/test_filter_barrier.py``).
    """
    if barrier.sideslip_length == 0.0 and barrier.sideslip_understeer == 0.0:
        return tangent
    v = np.asarray(speed)
    beta = path.curvature(s) * (barrier.sideslip_length - barrier.sideslip_understeer * v * v)
    c, n = np.cos(beta), np.sin(beta)
    return np.stack(
        (c * tangent[:, 0] + n * tangent[:, 1], c * tangent[:, 1] - n * tangent[:, 0]), 1
    )


def _motion(trajectory: Trajectory, times: np.ndarray, barrier: FilterBarrier = _DEFAULT_BARRIER):
    """Positions [m], velocities [m/s] and unit body headings (:func:`body_headings`) of
    ``trajectory`` at ``times`` (``CrossingPlanner._barrier_ok`` and ``_their_motion``
    repeat these operations). The velocities are along the path tangent."""
    s, v, _ = trajectory.profile.evaluate(times)
    tangent = trajectory.path.tangent(s)
    heading = tangent / np.maximum(np.hypot(tangent[:, :1], tangent[:, 1:]), 1e-12)
    body = body_headings(trajectory.path, s, heading, v, barrier)
    return trajectory.path.point(s), heading * np.asarray(v)[:, None], body


def _point_and_tangent(path, s: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(path.point(s), path.tangent(s))`` for a 1-d ``s`` inside the path's breaks.

    The operations of ``planner.path._evaluate`` (orders 0 and 1) in their order, so the
    same values bit for bit, with the piece search and coefficient gathers done once for
    both (clipping is the identity inside the breaks, where no continuation is added).
    """
    breaks, coefficients = path.breaks, path.coefficients
    index = np.minimum(np.maximum(np.searchsorted(breaks, s, side="right") - 1, 0), breaks.size - 2)
    h = (s - breaks[index])[:, None]
    c3, c2, c1, c0 = (coefficients[k, index] for k in range(4))
    return ((c3 * h + c2) * h + c1) * h + c0, (3.0 * c3 * h + 2.0 * c2) * h + c1


def _candidate_motion(
    route, mine: Trajectory, profile, times: np.ndarray, grids, barrier: FilterBarrier
):
    """Positions, velocities and unit body headings (:func:`body_headings`) of the
    candidate ``mine`` at ``times``, the concatenation of ``grids``
    (``CrossingPlanner._barrier_ok``).

    One evaluation of all the samples; split per grid when some sample lies past the
    path's ends, where the path adds its linear continuation (``planner.path._evaluate``).
    Either way each sample's values are its own evaluation's (every operation is per
    sample, and the continuation adds exactly zero inside the breaks), so the samples of
    any subset of the grids are the same bit for bit as in the evaluation of all of them.
    """
    s_mine, speed, _ = profile.evaluate(times)  # _motion's operations, and s kept
    breaks = route.path.breaks
    if np.any((s_mine < breaks[0]) | (s_mine > breaks[-1])):
        parts = [_motion(mine, g, barrier) for g in grids]
        return tuple(np.concatenate([m[k] for m in parts]) for k in range(3))
    point, tangent = _point_and_tangent(route.path, s_mine)
    e_a = tangent / np.maximum(np.hypot(tangent[:, :1], tangent[:, 1:]), 1e-12)
    body = body_headings(route.path, s_mine, e_a, speed, barrier)
    return point, e_a * np.asarray(speed)[:, None], body


def reachable_crossing_speed(v_cross: float, v: float, distance: float, params) -> float:
    """Crossing speed [m/s] a vehicle at ``v`` [m/s], ``distance`` [m] before the entry, can reach.

    ``min(v_cross, sqrt(v^2 + 2 GO_FRACTION a_max distance))`` (floored at
    ``MIN_CROSSING_SPEED``): a vehicle that is too slow (stopped in a queue, or held back
    by the safety filter) close to the junction crosses at the speed it can reach with
    half the acceleration bound instead of at a speed it cannot reach at all (whose
    earliest arrival is infinite, see docs/planner.md, "Reachable crossing speed").
    """
    if v >= v_cross or distance <= 0.0:
        return v_cross
    reach = math.sqrt(v * v + 2.0 * GO_FRACTION * params.a_max * distance)
    return min(v_cross, max(reach, MIN_CROSSING_SPEED))


def approach_floor(
    s: float, v: float, tau: np.ndarray, bounds: Bounds
) -> tuple[np.ndarray, np.ndarray]:
    """Lower bounds of the position [m] and speed [m/s], ``tau`` [s] after its start, of
    every approach a slot search checks for a vehicle at ``s`` and ``v``.

    Every such approach (``plan_profile``'s cubic within its bounds or its fallback pieces,
    ``stop_and_go_profiles``' pieces) starts at ``s`` exactly at a speed within
    ``START_SPEED_MARGIN * max(a_max, |a_min|)`` of ``v``, never accelerates below
    ``a_min - BOUND_TOL`` and never runs slower than ``-BOUND_TOL`` (the cubic's checks; the
    pieces' ramps use a fraction of ``a_min`` and stop at 0), and runs at constant speed
    after its end. So its speed is at least ``max(v_low + a tau, floor)`` and its position
    ``s`` plus that speed's integral, with ``SPEED_SLACK`` taken off ``v_low`` and the floor
    (``tests/planner/test_blocked_search.py`` holds the profile makers to it).
    """
    a = bounds.a_min - BOUND_TOL
    margin = START_SPEED_MARGIN * max(bounds.a_max, -bounds.a_min)
    v_low = max(v - margin, 0.0) - SPEED_SLACK
    floor = -BOUND_TOL - SPEED_SLACK
    stop = (v_low - floor) / -a
    moving = np.minimum(tau, stop)
    speed = np.maximum(v_low + a * tau, floor)
    position = s + v_low * moving + 0.5 * a * moving * moving + floor * (tau - moving)
    return position, speed


@dataclass(frozen=True)
class VehicleState:
    """Observed state of one vehicle.

    Parameters
    ----------
    vehicle_id : str
    movement_id : str
        Movement the vehicle follows (:meth:`JunctionGeometry.movement_for`).
    s : float
        Raw arc length [m] of the reference point along the movement's lanes.
    v : float
        Speed [m/s], >= 0.
    """

    vehicle_id: str
    movement_id: str
    s: float
    v: float

    def __post_init__(self) -> None:
        s, v = self.s, self.v
        if (
            type(s) is float
            and type(v) is float
            and math.isfinite(s)
            and 0.0 <= v <= _FLOAT_MAX
            and type(self.vehicle_id) is str
            and type(self.movement_id) is str
            and self.vehicle_id
            and self.movement_id
        ):
            return  # what the checks below accept unchanged (the planner node's every state)
        require_text(self, "vehicle_id", self.vehicle_id, ScheduleError)
        require_text(self, "movement_id", self.movement_id, ScheduleError)
        object.__setattr__(self, "s", require_finite(self, "s", self.s, ScheduleError))
        object.__setattr__(self, "v", require_non_negative(self, "v", self.v, ScheduleError))


@dataclass(frozen=True)
class ExitVehicle:
    """A vehicle on one of the junction's outgoing lanes, whoever drives it (the next
    junction's queue, a vehicle released to SUMO, one of this junction's own).

    Parameters
    ----------
    vehicle_id : str
    lane_id : str
        The outgoing lane (``Movement.outgoing.id`` of a movement of the junction).
    position : float
        Distance [m] of the reference point from the lane's start along its shape.
    v : float
        Speed [m/s], >= 0.
    """

    vehicle_id: str
    lane_id: str
    position: float
    v: float

    def __post_init__(self) -> None:
        p, v = self.position, self.v
        if (
            type(p) is float
            and type(v) is float
            and math.isfinite(p)
            and 0.0 <= v <= _FLOAT_MAX
            and type(self.vehicle_id) is str
            and type(self.lane_id) is str
            and self.vehicle_id
            and self.lane_id
        ):
            return  # what the checks below accept unchanged (the planner node's every row)
        require_text(self, "vehicle_id", self.vehicle_id, ScheduleError)
        require_text(self, "lane_id", self.lane_id, ScheduleError)
        object.__setattr__(
            self, "position", require_finite(self, "position", self.position, ScheduleError)
        )
        object.__setattr__(self, "v", require_non_negative(self, "v", self.v, ScheduleError))


@dataclass(frozen=True)
class Occupancy:
    """Planned occupancy [s] of one conflict area by a vehicle's footprint."""

    conflict_id: str
    t_in: float
    t_out: float


@dataclass(frozen=True)
class Plan:
    """A scheduled crossing and its reference trajectory.

    Parameters
    ----------
    vehicle_id, movement_id : str
    order : int
        FCFS rank (arrival order at the zone).
    revision : int
        0 for the first plan, +1 at every re-plan.
    planned_at : float
        Time [s] of planning.
    arrival_time : float
        Time [s] at which the front reaches the junction entry.
    crossing_speed : float
        Constant speed [m/s] through the junction.
    exit_time : float
        Time [s] at which the rear leaves the junction exit.
    earliest_arrival : float
        Earliest reachable arrival [s] (``arrival_time - earliest_arrival`` is the delay).
    occupancies : tuple of Occupancy
    trajectory : Trajectory
    status : ProfileStatus
        Status of the approach profile.
    """

    vehicle_id: str
    movement_id: str
    order: int
    revision: int
    planned_at: float
    arrival_time: float
    crossing_speed: float
    exit_time: float
    earliest_arrival: float
    occupancies: tuple[Occupancy, ...]
    trajectory: Trajectory
    status: ProfileStatus

    @property
    def delay(self) -> float:
        """Delay [s] of the slot against the earliest reachable arrival."""
        return self.arrival_time - self.earliest_arrival


@dataclass(frozen=True)
class Overrun:
    """An update that ran over ``PlannerParams.update_budget``.

    Parameters
    ----------
    elapsed : float
        Wall time [s] the update had spent when the first vehicle was held.
    budget : float
        The budget [s].
    scheduled : int
        Vehicles (re-)planned in the update before the budget ran out.
    held : tuple of str
        Vehicles given the safe plan (stop before the junction entry), in FCFS order.
    kept : tuple of str
        Vehicles due a re-plan that cannot stop before the entry within ``a_min``: they
        keep their current plan (the safety filter still guards them).
    """

    elapsed: float
    budget: float
    scheduled: int
    held: tuple[str, ...]
    kept: tuple[str, ...] = ()


@dataclass(frozen=True)
class UpdateCounts:
    """Work of one :meth:`CrossingPlanner.update` (``CrossingPlanner.counts``).

    ``rechecked``: open plans re-checked against the checks (conflict areas, headways,
    exit gaps, the light); ``pairs``: (open plan, check) pairs those re-checks needed
    (with ``incremental``, up to the first that rejects the plan); ``evaluated``: pairs
    of them computed (the others were cached verdicts of unchanged pairs; all of them
    without ``incremental``); ``scheduled``: vehicles (re-)planned (``_schedule``);
    ``checks``: spacing and barrier checks of the update's slot searches (what
    ``PlannerParams.search_checks`` counts, searches cut by it included; a blocked search,
    ``CrossingPlanner._search_blocked``, makes none).
    """

    rechecked: int = 0
    pairs: int = 0
    evaluated: int = 0
    scheduled: int = 0
    checks: int = 0


@dataclass(frozen=True)
class PlannerUpdate:
    """Result of one :meth:`CrossingPlanner.update`: new or changed plans and releases.

    ``overrun``: set when the update ran over its budget (:class:`Overrun`), else None.
    ``capped``: vehicles whose slot search reached the update's allowance of checks
    (``PlannerParams.search_checks``) and that got the safe plan instead, in FCFS order.
    ``blocked``: vehicles held before the entry because their exit lane has no room for
    them (``PlannerParams.exit_room``), in the update's order; ``standing``: vehicles held
    before the entry because a vehicle stands inside the junction in a conflict area of
    their movement (``PlannerParams.standing_reservation``). ``closed_in``: vehicles
    re-planned because a leader's plan made in the update broke their plan's spacing
    (docs/planner.md, "A leader's new plan"), in the update's order; those of them with
    a safe plan found no slot behind it.
    """

    t: float
    plans: tuple[Plan, ...]
    released: tuple[str, ...]
    overrun: Overrun | None = None
    capped: tuple[str, ...] = ()
    blocked: tuple[str, ...] = ()
    standing: tuple[str, ...] = ()
    closed_in: tuple[str, ...] = ()


class _CapReachedError(Exception):
    """A slot search spent its allowance of checks (``PlannerParams.search_checks``).

    ``resume``: where the search stood, ``(index in SLOWDOWN_FACTORS, the candidate
    arrival [s] it was checking, candidates tried before it at that speed)``; the
    vehicle's next search starts there (``CrossingPlanner._schedule``).
    """

    def __init__(self) -> None:
        super().__init__("slot search over its allowance of checks")
        self.resume: tuple[int, float, int] = (0, -math.inf, 0)


class _Leaders:
    """Automated leaders of one vehicle on its approach, evaluated once per schedule call.

    The spacing check of every candidate arrival (up to ``MAX_RETRIES`` per crossing speed,
    and the stop-and-wait alternatives) samples the same grid ``t + k SPACING_SAMPLE``; the
    leaders' profiles are evaluated on it once and sliced (the check was the scheduler's
    hot spot in jams).
    """

    def __init__(self, planner, route, s, reservations, t, own, packed=None) -> None:
        # own: (position [m], speed [m/s]) of the profiles to be checked at ``t``; packed:
        # the gap behind a leader already inside it as with ``params.packed_gap`` (None:
        # as the parameters say; _leader_minimum)
        self.t = t
        self.kernels = planner._kernels  # the compiled SpeedProfile.evaluate, or None
        self.minimum: list[float] = []
        self.profiles: list[SpeedProfile] = []
        for other in reservations:
            if other.human or other.profile is None or other.s <= s:
                continue
            minimum = planner._leader_minimum(route, other, own[0], own[1], t, packed)
            if minimum is not None:
                self.minimum.append(minimum)
                self.profiles.append(other.profile)
        self.size = 0
        self.grid = np.empty(0)
        self.positions: list[np.ndarray] = []
        self.speeds: list[np.ndarray] = []
        self.position_table = np.empty((0, 0))
        self.speed_table = np.empty((0, 0))
        self.minimum_array = np.empty(0)

    def blocked(self, s: float, v: float, n: int, bounds: Bounds, closing_scale: float) -> bool:
        """Whether every approach the search checks for a vehicle at ``s`` and ``v`` fails
        the spacing check (``_spacing_ok``) within its first ``n`` samples.

        At each sample the check asks ``gap >= minimum + closing^2 scale - 1e-6``; the gap
        is at most the leader's position less :func:`approach_floor`'s position bound, and
        the needed gap at least the one at its speed bound (it does not decrease with the
        approach's speed). Failing with those by ``POSITION_SLACK`` more is failing for
        every approach.
        """
        if not self.profiles:
            return False
        self.ensure(n)
        position, speed = approach_floor(s, v, self.grid[:n] - self.t, bounds)
        closing = np.maximum(speed - self.speed_table[:, :n], 0.0)
        needed = self.minimum_array[:, None] + closing * closing * closing_scale
        gap = self.position_table[:, :n] - position
        return bool(np.any(gap < needed - 1e-6 - POSITION_SLACK))

    def ensure(self, n: int) -> None:
        """Extend the grid (and the leaders' samples) to at least ``n`` points."""
        if n <= self.size:
            return
        size = max(n, 2 * self.size, 64)
        self.grid = self.t + SPACING_SAMPLE * np.arange(size)
        kernels = self.kernels
        if kernels is not None:
            evaluated = [
                kernels.profile_samples(self.grid, p.breaks, p.coefficients) for p in self.profiles
            ]
        else:
            evaluated = [profile.evaluate(self.grid) for profile in self.profiles]
        self.positions = [e[0] for e in evaluated]
        self.speeds = [e[1] for e in evaluated]
        # the same samples as one (leaders, size) table each, for the compiled check
        self.position_table = np.array(self.positions).reshape(len(self.profiles), size)
        self.speed_table = np.array(self.speeds).reshape(len(self.profiles), size)
        self.minimum_array = np.array(self.minimum, dtype=np.float64)
        self.size = size


class _Crossers:
    """Automated vehicles the safety filter keeps the spacing row for, for the barrier check.

    The filter's rows follow the relation rule: a 5 m row for following and crossing
    neighbours, none for a vehicle passing on a path that keeps the corridor apart
    (beside). So: every automated vehicle with a plan whose movement shares a conflict area
    with the candidate's (areas exist only where the paths come within the corridor,
    :func:`planner.conflicts.find_conflict_areas`), except leaders on the same or a close
    parallel incoming lane (the spacing check covers them). Each entry: the other's
    trajectory, the shared areas and the time window [s] of its occupancy of them.
    """

    def __init__(self, planner, route, reservations, t) -> None:
        self.others: list[tuple[Trajectory, tuple[str, ...], float, float]] = []
        self.movements: list[str] = []  # per entry of ``others``: its movement
        incoming = route.movement.incoming.id
        for other in reservations:
            if other.human or other.profile is None:
                continue
            if other.incoming == incoming or other.incoming in route.parallel:
                continue  # leaders on the approach: the spacing check covers them
            shared = tuple(cid for cid in other.occupancies if cid in route.conflicts)
            if not shared:
                continue  # beside: the filter has no spacing row for it
            plan = planner._plans.get(other.vehicle_id)
            if plan is None:
                continue
            t_in = min(other.occupancies[cid][0] for cid in shared)
            t_out = max(other.occupancies[cid][1] for cid in shared)
            self.others.append((plan.trajectory, shared, t_in, t_out))
            self.movements.append(plan.movement_id)
        self._windows: dict[float, list[tuple[Trajectory, float, float, float, float]]] = {}
        # per candidate (t_a, v_cross): CrossingPlanner._their_samples
        self.samples: dict[tuple[float, float], tuple] = {}
        # per (t_a, v_cross): the merging crossers' grids, (lo, hi, their arc lengths, route)
        self.merges: dict[tuple[float, float], list] = {}
        # the index in ``others`` of the crosser whose samples last rejected a candidate: its
        # samples are checked first (CrossingPlanner._barrier_ok)
        self.rejecting: int | None = None

    def windows(self, route, params, v_cross: float):
        """Per crosser ``(trajectory, first in, last out, t_in, t_out)``: the candidate's
        earliest entry and latest exit offsets [s] after its arrival over the shared areas
        at ``v_cross``, and the other's window.

        The same for every candidate arrival ``t_a`` of a crossing speed, so computed once
        per speed: ``min_k (t_a + in_k) == t_a + min_k in_k`` bit for bit (rounding to
        nearest is monotone in the addend), and likewise for the max.
        """
        hit = self._windows.get(v_cross)
        if hit is None:
            offsets, _ = crossing_offsets(route, params, v_cross)
            hit = [
                (
                    theirs,
                    min(offsets[cid][0] for cid in shared),
                    max(offsets[cid][1] for cid in shared),
                    t_in,
                    t_out,
                )
                for theirs, shared, t_in, t_out in self.others
            ]
            self._windows[v_cross] = hit
        return hit


def _smooth_tables(routes: list[MovementRoute]) -> tuple[np.ndarray, ...]:
    """The routes' raw -> smooth arc-length tables end to end (``raw_s``, ``smooth_s``) and
    where each route's begins and ends, for :func:`planner.check_kernels.quiet_unchanged`."""
    lengths = [r.raw_s.size for r in routes]
    hi = np.cumsum(lengths, dtype=np.int64)
    raw = np.concatenate([np.asarray(r.raw_s, dtype=np.float64) for r in routes])
    smooth = np.concatenate([np.asarray(r.smooth_s, dtype=np.float64) for r in routes])
    return raw, smooth, hi - np.asarray(lengths, dtype=np.int64), hi


class CrossingPlanner:
    """FCFS crossing scheduler for one junction (see the module docstring).

    Parameters
    ----------
    geometry : JunctionGeometry
    params : PlannerParams
    clock : callable, optional
        Wall clock [s] the update budget is measured with (``time.perf_counter``).
    incremental : bool, optional
        True (default): the re-check of the open plans reuses the verdicts of pairs
        whose inputs are unchanged since the previous update, and the others' sampled
        motions of the barrier check are kept across updates; False: every pair is
        computed at every update (the reference; the plans are the same bit for bit,
        docs/planner.md, "Incremental updates").
    compiled : bool, optional
        True (default): the sample loops of the slot search's spacing and barrier checks
        run compiled (:mod:`planner.check_kernels`, numba); False: in numpy (the reference;
        the same verdicts bit for bit, docs/planner.md, "The compiled checks").
    """

    def __init__(
        self,
        geometry: JunctionGeometry,
        params: PlannerParams | None = None,
        clock: Callable[[], float] = time.perf_counter,
        incremental: bool = True,
        compiled: bool = True,
    ) -> None:
        self.geometry = geometry
        self.clock = clock
        self.incremental = incremental
        self.compiled = compiled
        # imported here, not with the module: numba only for a planner that uses it
        self._kernels = importlib.import_module("planner.check_kernels") if compiled else None
        self._barrier_key: tuple[FilterBarrier | None, tuple, tuple] = (None, (), ())
        self.params = params or PlannerParams()
        self.bounds = Bounds(self.params.v_max, self.params.a_min, self.params.a_max)
        self.routes: dict[str, MovementRoute] = {
            m.id: build_route(m, geometry, self.params) for m in geometry.movements
        }
        self._plans: dict[str, Plan] = {}
        self._held: set[str] = set()  # vehicles whose plan is the safe plan of an overrun
        # vehicles the check cap held: consecutive updates whose search it cut, and where
        # that search stood (_CapReachedError.resume; docs/planner.md, "The slot search's bound")
        self._capped: dict[str, int] = {}
        self._resume: dict[str, tuple[int, float, int]] = {}
        # vehicles due a search because a leader's new plan broke their plan's spacing
        # (_behind_changed): searched keeping the gap there is behind it, until planned
        self._closed_in: set[str] = set()
        self._best_effort = False  # the last _schedule found no feasible slot
        self._checks_left: float = math.inf  # of the running search (_spend)
        self._checks_spent = 0  # by the running update's searches
        # per leader's profile and arrival, at the update's time: _leader_stop
        self._leader_stops: dict[
            tuple[int, float], tuple[SpeedProfile, np.ndarray, float | None]
        ] = {}
        self._leader_stops_t = math.nan
        self._signals: dict[str, SignalTimes] = {}
        self._next_order = 0
        self._policy = make_policy(self.params)
        self._closing_scale = 1.0 / (2.0 * -self.params.a_min)  # s^2/m
        # the others' sampled motions of the barrier check (_their_motion)
        self._motions: dict[tuple[int, float], tuple] = {}
        self._motions_t = math.nan
        self._corridors: dict[tuple[str, str], tuple[float, float]] = {}  # _rule_corridor
        # per plan object: (plan, incoming, outgoing, occupancy table) of its slot (_slot)
        self._slot_parts: dict[int, tuple[Plan, str, str, dict[str, tuple[float, float]]]] = {}
        # pair verdicts of the open plans' re-check, those of the latest update (_recheck)
        self._verdicts: dict[tuple[int, int, bool, bool | None], tuple[bool, Plan, Plan]] = {}
        self._verdicts_params = self.params
        # per movement: its incoming lane and the lanes whose order against it a pair's
        # verdict reads (its own and the parallel ones: forbidden_arrivals' leaders)
        self._incoming = {mid: r.movement.incoming.id for mid, r in self.routes.items()}
        self._lanes = {
            mid: tuple(sorted({r.movement.incoming.id, *r.parallel}))
            for mid, r in self.routes.items()
        }
        self._parallel = any(r.parallel for r in self.routes.values())
        # the latest update's inputs when it changed nothing (_quiet_key), else None
        self._quiet: tuple | None = None
        # the compiled quiet check's arrays of that key's plans, made at its first use
        # (_quiet_arrays; reset with every new key), and the routes' raw -> smooth tables
        self._quiet_packed: tuple | None = None
        self._route_index = {mid: k for k, mid in enumerate(self.routes)}
        self._smooth_tables = _smooth_tables(list(self.routes.values()))
        self.counts = UpdateCounts()  # of the latest update
        # the exit-room rule: the outgoing lanes' geometric lengths, and the vehicles held
        # by it in the latest update (_exit_blocked, _blocked_hold)
        self._exit_lengths = {
            r.movement.outgoing.id: r.movement.outgoing.geometric_length
            for r in self.routes.values()
        }
        self._blocked: set[str] = set()

    def obey_signals(self, signals: dict[str, SignalTimes]) -> None:
        """Schedule the arrivals of these movements only in their green (movement id ->
        :class:`~planner.signals.SignalTimes`); the others as before."""
        unknown = sorted(set(signals) - set(self.routes))
        if unknown:
            raise ScheduleError(
                f"CrossingPlanner.obey_signals: {unknown}: expected movements of junction "
                f"{self.geometry.junction_id!r}"
            )
        self._signals = dict(signals)
        self._quiet = None  # the light's red is part of every re-check
        self._quiet_packed = None

    def _red(self, movement_id: str, t0: float, t1: float) -> list[tuple[float, float]]:
        """Arrival times [s] the movement's light forbids over ``[t0, t1]`` (open intervals)."""
        signal = self._signals.get(movement_id)
        return [] if signal is None else signal.forbidden_arrivals(t0, t1)

    @property
    def plans(self) -> dict[str, Plan]:
        """Current plan of every scheduled automated vehicle (a copy)."""
        return dict(self._plans)

    def has_plan(self, vehicle_id: str) -> bool:
        """Whether ``vehicle_id`` has a current plan (``vehicle_id in plans``, no copy)."""
        return vehicle_id in self._plans

    def route(self, movement_id: str) -> MovementRoute:
        """The :class:`MovementRoute` of ``movement_id``."""
        try:
            return self.routes[movement_id]
        except KeyError:
            raise ScheduleError(
                f"VehicleState.movement_id = {movement_id!r}: expected a movement of junction "
                f"{self.geometry.junction_id!r}"
            ) from None

    def update(
        self,
        t: float,
        automated: Sequence[VehicleState],
        human: Sequence[VehicleState] = (),
        exits: Sequence[ExitVehicle] | None = None,
    ) -> PlannerUpdate:
        """Schedule new automated vehicles, re-check uncommitted plans, release departed ones.

        Parameters
        ----------
        t : float
            Current time [s].
        automated, human : sequence of VehicleState
            Automated vehicles to plan for and SUMO-driven vehicles to reserve room for.
        exits : sequence of ExitVehicle, optional
            Every vehicle on the junction's outgoing lanes, for the exit-room rule
            (``PlannerParams.exit_room``); None: the rule is off for this update.

        Returns
        -------
        PlannerUpdate
        """
        t = require_finite(self, "t", t, ScheduleError)
        ids = [state.vehicle_id for state in (*automated, *human)]
        if len(set(ids)) != len(ids):
            raise ScheduleError(f"CrossingPlanner.update: duplicate vehicle ids in {sorted(ids)}")
        states = {state.vehicle_id: state for state in automated}
        rules = (exits is not None and self.params.exit_room) or self.params.standing_reservation
        if not rules:  # the quiet update maps only its plans' vehicles to smooth arc lengths
            quiet = self._quiet_update(t, automated, human, states, None)
            if quiet is not None:
                return quiet
        smooth = {
            vid: self.route(state.movement_id).to_smooth(state.s) for vid, state in states.items()
        }
        room = None
        if exits is not None and self.params.exit_room:
            room = self._exit_rooms(t, exits, states, smooth, human)
        standing = self._standing(states, smooth) if self.params.standing_reservation else {}
        if rules:
            quiet = self._quiet_update(t, automated, human, states, smooth, room, bool(standing))
            if quiet is not None:
                return quiet
        blocked: list[str] = []
        stood: list[str] = []  # held by the standing reservation
        blocked_before = self._blocked
        released = tuple(sorted(vid for vid in self._plans if vid not in states))
        for vid in released:
            del self._plans[vid]
            self._held.discard(vid)
            self._capped.pop(vid, None)
            self._resume.pop(vid, None)
            self._closed_in.discard(vid)
        # reservations: what new and re-planned vehicles are scheduled against (SUMO-driven
        # windows padded by HUMAN_REPLAN_PAD); checks: what open plans are re-checked against
        reservations: list[Slot] = []
        checks: list[Slot] = []
        # per check, the plan it is the reservation of and whether it is a safe plan's
        # stop (_any_slot), None for a SUMO-driven window (_recheck)
        sources: list[tuple[Plan, bool] | None] = []
        for slot in self._human_slots(t, human, smooth):
            checks.append(slot)
            sources.append(None)
            reservations.append(padded(slot, HUMAN_REPLAN_PAD))
        windows = len(checks)  # the checks begin with the SUMO-driven windows
        for vid, state in states.items():
            if (
                state.movement_id != (self._plans[vid].movement_id if vid in self._plans else None)
                and vid in self._plans
            ):
                raise ScheduleError(
                    f"VehicleState.movement_id = {state.movement_id!r} for {vid!r}: expected its "
                    f"planned movement {self._plans[vid].movement_id!r}"
                )
        # the update budget: once the wall time since ``started`` is past it, every vehicle
        # still due a (re-)plan gets the safe plan (_hold); the first one due is always
        # planned, so every update makes progress whatever the budget
        started = self.clock()
        budget = self.params.update_budget
        scheduled = 0
        counts = [0, 0, 0]  # rechecked, pairs, evaluated
        verdicts: dict[tuple[int, int, bool, bool | None], tuple[bool, Plan, Plan]] = {}
        if self._verdicts_params is not self.params:
            self._verdicts = {}  # the verdicts read the parameters
            self._verdicts_params = self.params
        over: float | None = None  # elapsed wall time [s] when the budget ran out
        held: list[str] = []
        kept: list[str] = []
        # the check cap: ``pool`` checks per update spent across the searches; the vehicle
        # it has held longest (ties: FCFS) searches with at least C of its own, on from
        # where its last search stood, so it is planned within a bounded number of
        # updates, and then the next one (docs/planner.md, "The slot search's bound")
        cap = self.params.search_checks
        pool = cap
        capped: list[str] = []
        closed_in: list[str] = []  # re-planned behind a leader's new plan (_behind_changed)
        closed_held: list[str] = []  # of them, those given the safe plan: no slot
        favored = None
        if cap and self._capped:
            favored = max(self._capped, key=lambda v: (self._capped[v], -self._plans[v].order, v))
        self._checks_spent = 0

        def schedule(state: VehicleState, order: int, revision: int) -> Plan:
            """``_schedule``, or with the cap on the safe plan when the search reaches
            its allowance (only for a vehicle that can stop before the entry)."""
            nonlocal pool, scheduled
            vid = state.vehicle_id
            reason = self._hold_reason(state, smooth[vid], reservations, room, standing)
            if reason:
                hold = None
                if self.params.exit_window > 0.0:
                    hold = self._window_plan(
                        t, state, smooth[vid], order, revision, reservations,
                        vid in blocked_before, changed,
                        lambda old: self._recheck(
                            t, old, smooth[vid], checks, sources, windows, verdicts, counts
                        ),
                    )  # fmt: skip
                if hold is None:
                    hold = self._blocked_hold(
                        t, state, smooth[vid], order, revision, reservations, vid in blocked_before
                    )
                if hold is not None:
                    (blocked if reason == "exit" else stood).append(vid)
                    self._held.add(vid)  # planned again at every update until it may go
                    return hold
            allowance: float = math.inf
            if cap:
                allowance = max(pool, cap, CANDIDATE_CHECKS) if vid == favored else pool
            resume = self._resume.get(vid)
            if allowance <= 0 and resume is not None and vid in self._plans:
                # held, and nothing left to search with: it keeps its safe plan (as an
                # already held vehicle does under the update budget), unless the plan has
                # gone stale: its vehicle is off it (the filter holds it behind a queue
                # that is not where its leaders' plans are) or a leader's plan changed in
                # this update; then the safe plan is made again from where it is (no
                # search: it costs no checks)
                self._capped[vid] += 1
                capped.append(vid)
                kept = self._plans[vid]
                if self._stale_hold(t, kept, smooth[vid], reservations, changed):
                    hold = self._hold(
                        t, state, smooth[vid], order, revision, reservations, nearest=True
                    )
                    if hold is not None:
                        return hold
                return kept
            self._checks_left = allowance
            before = self._checks_spent
            packed = True if vid in self._closed_in else None
            try:
                plan = self._schedule(
                    t, state, smooth[vid], order, revision, reservations, resume, packed
                )
            except _CapReachedError as cut:
                pool = 0
                hold = self._hold(t, state, smooth[vid], order, revision, reservations)
                if hold is not None:
                    self._capped[vid] = self._capped.get(vid, 0) + 1
                    self._resume[vid] = cut.resume
                    self._held.add(vid)
                    capped.append(vid)
                    return hold
                # it cannot stop before the entry within a_min: searched to the end (the
                # search is deterministic, so this is the search the cap cut, whole)
                self._checks_left = math.inf
                plan = self._schedule(
                    t, state, smooth[vid], order, revision, reservations, resume, packed
                )
            finally:
                self._checks_left = math.inf
            pool = max(pool - (self._checks_spent - before), 0)
            scheduled += 1
            self._capped.pop(vid, None)
            self._resume.pop(vid, None)
            if packed and self._best_effort:
                # no slot keeps the gap behind the leader's new plan: the best effort
                # ignores the leader, the safe plan brakes behind it (made again at every
                # update, searched in its FCFS place, until a slot is found)
                hold = self._hold(
                    t, state, smooth[vid], order, revision, reservations, nearest=True
                )
                if hold is not None:
                    self._held.add(vid)
                    closed_held.append(vid)
                    return hold
            self._closed_in.discard(vid)
            return plan

        def out_of_budget() -> bool:
            nonlocal over
            if over is None and budget > 0.0 and scheduled > 0:
                elapsed = self.clock() - started
                if elapsed > budget:
                    over = elapsed
            return over is not None

        changed: list[Plan] = []  # the plans made in this update, in order
        existing = sorted(self._plans.values(), key=lambda p: p.order)
        open_plans = []
        deviated = set()
        committed: list[bool] = []  # per plan of ``existing``
        for plan in existing:
            vid = plan.vehicle_id
            lag = plan.trajectory.profile.position_at(t) - smooth[vid]
            if vid in self._held or abs(lag) > self.params.replan_deviation:
                # the vehicle is off its plan (held by the safety filter, or ahead of it), or
                # its plan is the safe plan of an overrun: re-plan it from where it is, in
                # its FCFS place
                deviated.add(vid)
                open_plans.append(plan)
            elif self._committed(plan, smooth[vid], states[vid].v):
                reservations.append(self._slot(plan, smooth[vid]))
                checks.append(reservations[-1])
                sources.append((plan, False))
                committed.append(True)
                continue
            else:
                open_plans.append(plan)
            committed.append(False)
        newcomers = [state for vid, state in states.items() if vid not in self._plans]
        newcomers.sort(
            key=lambda st: (
                self.routes[st.movement_id].entry - smooth[st.vehicle_id],
                st.vehicle_id,
            )
        )
        # the policy orders the open plans and newcomers; the checks below are the same
        # whatever the order (planner/policy.py)
        arrangement = self._policy.arrange(
            self._policy_context(t, human, smooth), open_plans, newcomers
        )
        for item in arrangement.items:
            if isinstance(item, VehicleState):
                state = item
                vid = state.vehicle_id
                hold = None
                if out_of_budget():
                    hold = self._hold(t, state, smooth[vid], self._next_order, 0, reservations)
                    if hold is None:
                        kept.append(vid)  # cannot stop before the entry: scheduled anyway
                    else:
                        held.append(vid)
                        self._held.add(vid)
                plan = schedule(state, self._next_order, 0) if hold is None else hold
                self._next_order += 1
                self._plans[vid] = plan
                changed.append(plan)
                reservations.append(self._any_slot(plan, smooth[vid]))
                checks.append(reservations[-1])
                sources.append((plan, plan.status == ProfileStatus.HOLD))
                continue
            plan = item
            vid = plan.vehicle_id
            current = plan
            due = vid in deviated
            if not due:
                due = not self._recheck(
                    t, plan, smooth[vid], checks, sources, windows, verdicts, counts
                )
            if (
                not due
                and changed
                and self._behind_changed(t, plan, smooth[vid], reservations, changed)
            ):
                due = True
                self._closed_in.add(vid)
                closed_in.append(vid)
            if not due and (vid in arrangement.replan or (arrangement.recheck_behind and changed)):
                due = not self._still_clear(t, plan, smooth[vid], reservations)
            if not due and (room is not None or standing):
                due = bool(
                    self._hold_reason(states[vid], smooth[vid], reservations, room, standing)
                )
            if due and out_of_budget():
                hold = self._hold(
                    t, states[vid], smooth[vid], plan.order, plan.revision + 1, reservations
                )
                # an already held vehicle keeps its hold plan while it is still good (as
                # under the check cap: made again once stale, _stale_hold)
                stale = vid in self._held and self._stale_hold(
                    t, plan, smooth[vid], reservations, changed
                )
                if hold is None and stale:
                    hold = self._hold(
                        t, states[vid], smooth[vid], plan.order, plan.revision + 1,
                        reservations, nearest=True,
                    )  # fmt: skip
                if hold is None:
                    # cannot stop before the entry: keeps its plan (a held one stays held,
                    # so that it is re-planned first at the next update)
                    kept.append(vid)
                else:
                    held.append(vid)
                    if vid not in self._held or stale:
                        current = hold
                        self._plans[vid] = current
                        changed.append(current)
                        self._held.add(vid)
            elif due:
                current = schedule(states[vid], plan.order, plan.revision + 1)
                if (
                    vid not in capped
                    and vid not in blocked[-1:]
                    and vid not in stood[-1:]
                    and vid not in closed_held[-1:]
                ):
                    self._held.discard(vid)
                if current is not plan:  # a held vehicle may keep its safe plan
                    self._plans[vid] = current
                    changed.append(current)
            reservations.append(self._any_slot(current, smooth[vid]))
            checks.append(reservations[-1])
            sources.append((current, current.status == ProfileStatus.HOLD))
        self._verdicts = verdicts  # the pairs of this update: the others cannot recur
        self._blocked = {*blocked, *stood}
        self.counts = UpdateCounts(counts[0], counts[1], counts[2], scheduled, self._checks_spent)
        # what the next update may skip (_quiet_update): an update that changed nothing
        self._quiet = None
        self._quiet_packed = None
        if (
            not (changed or released or newcomers or deviated or human or capped or held or kept)
            and not blocked
            and not stood
        ):
            self._quiet = self._quiet_key(existing, smooth, committed)
        overrun = None
        if over is not None:
            overrun = Overrun(over, budget, scheduled, tuple(held), tuple(kept))
        return PlannerUpdate(
            t=t,
            plans=tuple(changed),
            released=released,
            overrun=overrun,
            capped=tuple(capped),
            blocked=tuple(blocked),
            standing=tuple(stood),
            closed_in=tuple(closed_in),
        )

    # -- internals ---------------------------------------------------------------------

    def _quiet_key(
        self, existing: list[Plan], smooth: dict[str, float], committed: list[bool]
    ) -> tuple | None:
        """What an update that changed nothing read of its inputs beyond the cached pair
        verdicts (:meth:`_quiet_update`), None where the next update must run in full.

        With FCFS, no light, no SUMO-driven vehicle, nothing held and nothing changed, an
        update's work is the re-check of its open plans, each against the committed plans
        and the open plans before it, and every pair's key (``_recheck``) is made of the
        two plan objects and, for a check on the plan's lane or a parallel one, whether it
        is ahead (``other.s > s``). So the key lists are the same at the next update when
        the plans (objects, FCFS order), which of them are committed and those orders on
        the lanes are.
        """
        if (
            self._signals
            or self._held
            or self._capped
            or not self.incremental
            or type(self._policy) is not FcfsPolicy
        ):
            return None
        ahead = self._ahead(existing, committed, smooth)
        open_count = committed.count(False)
        committed_count = len(existing) - open_count
        pairs = open_count * committed_count + open_count * (open_count - 1) // 2
        counts = UpdateCounts(open_count, pairs, 0, 0, 0)
        return (existing, tuple(committed), tuple(ahead), self.params, counts)

    def _ahead(
        self, existing: list[Plan], committed: list[bool], smooth: dict[str, float]
    ) -> tuple[tuple[bool | int, ...], ...]:
        """What the pair keys of the re-checks read of the vehicles' order on the lanes.

        Per open plan of ``existing`` (FCFS order), in the order of its re-check's checks
        on its lane and the parallel ones: whether the check is ahead of it. Without
        parallel lanes, per lane the stable sort of its vehicles by arc length in the
        checks' order (committed, then open), which tells the same: with ``j`` before
        ``i`` in that order, ``s_j > s_i`` exactly when ``j`` sorts after ``i`` (a tie
        keeps ``j`` first and is not ahead), so equal sorts give equal keys.
        """
        lanes: dict[str, list[float]] = {}
        for plan, done in zip(existing, committed, strict=True):
            if done:
                lanes.setdefault(self._incoming[plan.movement_id], []).append(
                    smooth[plan.vehicle_id]
                )
        if not self._parallel:
            for plan, done in zip(existing, committed, strict=True):
                if not done:
                    lanes.setdefault(self._incoming[plan.movement_id], []).append(
                        smooth[plan.vehicle_id]
                    )
            return tuple(tuple(sorted(range(len(v)), key=v.__getitem__)) for v in lanes.values())
        ahead = []
        for plan, done in zip(existing, committed, strict=True):
            if done:
                continue
            s = smooth[plan.vehicle_id]
            ahead.append(
                tuple(x > s for lane in self._lanes[plan.movement_id] for x in lanes.get(lane, ()))
            )
            lanes.setdefault(self._incoming[plan.movement_id], []).append(s)
        return tuple(ahead)

    def _quiet_update(
        self,
        t: float,
        automated: Sequence[VehicleState],
        human: Sequence[VehicleState],
        states: dict[str, VehicleState],
        smooth: dict[str, float] | None,
        room: tuple | None = None,
        standing: bool = False,
    ) -> PlannerUpdate | None:
        """The update when it would change nothing and find every pair verdict cached, else
        None (the full update runs; it also raises on bad input).

        ``smooth`` None (no rule on): the plans' vehicles are mapped to smooth arc lengths
        here, and with ``compiled`` and no parallel lanes the whole test is one compiled
        call (:meth:`_quiet_compiled`).

        With the exit-room rule (``room``, :meth:`_exit_rooms`) only when it holds nobody:
        every exit lane has room for all the vehicles bound for it; and only when no
        vehicle stands inside the junction (``standing``, :meth:`_standing`).

        After an update that changed nothing (:meth:`_quiet_key`), the next one with the
        same vehicles, none off its plan, the same plans committed and the same orders on
        the lanes makes the same pair keys, all cached from that update with the verdict
        "allowed": it re-plans nobody and keeps the verdicts it has. Its ``counts`` are
        the full update's (every pair a cached one). The same plans bit for bit
        (tests/planner/test_quiet_update.py).
        """
        key = self._quiet
        if (
            key is None
            or human
            or self._signals
            or not self.incremental
            or len(states) != len(automated)
            or len(states) != len(self._plans)
            or key[3] is not self.params
            or self._verdicts_params is not self.params
        ):
            return None
        if standing or (room is not None and room[3]):
            return None  # a rule may hold a vehicle: some exit lane is short of room, or
            # a vehicle stands inside the junction
        existing, committed_before, ahead_before, _, counts = key
        if smooth is None and self.compiled and not self._parallel:
            if not self._quiet_compiled(t, states, existing):
                return None
        else:
            deviation = self.params.replan_deviation
            committed = []
            mapped: dict[str, float] = {}
            for plan in existing:
                vid = plan.vehicle_id
                state = states.get(vid)
                if state is None or state.movement_id != plan.movement_id:
                    return None
                if smooth is None:
                    s = self.routes[plan.movement_id].to_smooth(state.s)
                else:
                    s = smooth[vid]
                mapped[vid] = s
                if abs(plan.trajectory.profile.position_at(t) - s) > deviation:
                    return None
                committed.append(self._committed(plan, s, state.v))
            if tuple(committed) != committed_before:
                return None
            if self._ahead(existing, committed, mapped) != ahead_before:
                return None
        self._checks_spent = 0
        self.counts = counts
        return PlannerUpdate(t=t, plans=(), released=())

    def _quiet_compiled(
        self, t: float, states: dict[str, VehicleState], existing: list[Plan]
    ) -> bool:
        """:meth:`_quiet_update`'s test of the plans in one compiled call
        (:func:`planner.check_kernels.quiet_unchanged`: the same operations, the same
        verdict bit for bit): every plan's vehicle there on its movement, none off its
        plan by more than ``replan_deviation``, the same plans committed, the same orders
        on the lanes (no parallel lanes)."""
        s_raw, v = [], []
        for plan in existing:
            state = states.get(plan.vehicle_id)
            if state is None or state.movement_id != plan.movement_id:
                return False
            s_raw.append(state.s)
            v.append(state.v)
        packed = self._quiet_packed
        if packed is None:
            packed = self._quiet_packed = self._quiet_arrays(existing)
        params, kernels = self.params, self._kernels
        assert kernels is not None  # only a compiled planner calls this
        return bool(
            kernels.quiet_unchanged(
                t,
                np.array(s_raw),
                np.array(v),
                *packed,
                params.replan_deviation,
                params.a_min,
                params.commit_margin,
            )
        )

    def _quiet_arrays(self, existing: list[Plan]) -> tuple:
        """What :func:`~planner.check_kernels.quiet_unchanged` reads of the quiet key's plans
        (``existing``, FCFS order) beside the states: their routes' raw -> smooth tables,
        profiles, commitment starts, commitments and the recorded orders on the lanes."""
        assert self._quiet is not None  # the key whose plans these are
        _, committed, ahead, _, _ = self._quiet
        profiles = [plan.trajectory.profile for plan in existing]
        pieces = np.zeros(len(existing) + 1, dtype=np.int64)
        pieces[1:] = np.cumsum([p.breaks.size - 1 for p in profiles])
        breaks = np.concatenate([p.breaks for p in profiles]) if profiles else np.zeros(0)
        coefficients = (
            np.concatenate([p.coefficients for p in profiles], axis=1)
            if profiles
            else np.zeros((4, 0))
        )
        reference = self.params.reference_to_front
        start = [self.routes[plan.movement_id].entry - reference for plan in existing]
        # the lanes' lists as _ahead makes them: committed plans first, then open ones
        lanes: dict[str, list[int]] = {}
        for done in (True, False):
            for k, plan in enumerate(existing):
                if committed[k] == done:
                    lanes.setdefault(self._incoming[plan.movement_id], []).append(k)
        order: list[int] = []
        position: list[int] = []
        lane_lo = [0]
        for members, sort in zip(lanes.values(), ahead, strict=True):
            order.extend(members[q] for q in sort)
            position.extend(sort)
            lane_lo.append(len(order))
        raw, smooth, table_lo, table_hi = self._smooth_tables
        return (
            np.array([self._route_index[plan.movement_id] for plan in existing], dtype=np.int64),
            raw,
            smooth,
            table_lo,
            table_hi,
            np.ascontiguousarray(breaks, dtype=np.float64),
            np.ascontiguousarray(coefficients, dtype=np.float64),
            pieces,
            np.array(start, dtype=np.float64),
            np.array(committed, dtype=np.bool_),
            np.array(order, dtype=np.int64),
            np.array(position, dtype=np.int64),
            np.array(lane_lo, dtype=np.int64),
        )

    def _recheck(
        self,
        t: float,
        plan: Plan,
        s: float,
        checks: list[Slot],
        sources: list[tuple[Plan, bool] | None],
        windows: int,
        verdicts: dict[tuple[int, int, bool, bool | None], tuple[bool, Plan, Plan]],
        counts: list[int],
    ) -> bool:
        """Whether the open ``plan`` (its vehicle at smooth ``s``) still respects ``checks``.

        ``is_allowed(t_a, max_i lower_i, union_i intervals_i)`` is the AND over the checks
        of ``is_allowed(t_a, lower_i, intervals_i)`` (floating-point rounding is monotone,
        so ``t_a < max_i lower_i - tol`` exactly when some ``t_a < lower_i - tol``), and so
        the verdict of the light's red. A pair's verdict reads the plan's route, crossing
        speed and arrival, the check's occupancies, latest arrival, exit times, crossing
        speed, lanes and human flag, and the two arc lengths only through ``other.s > s``
        (and ``other.s < s`` for a SUMO-driven check). An automated check is the slot of a
        plan (``_slot``, or ``_any_slot`` for a safe plan): all of it but ``s`` is the
        plan's, and ``other.s > s`` counts only for a check on the plan's incoming lane or
        a parallel one (``forbidden_arrivals``' leader bounds; the areas and the exit gap
        do not read it). So with ``incremental`` the verdict of (plan, check's plan,
        safe-plan stop, ``other.s > s`` on those lanes, else None) is kept while both
        plans are the same objects (a re-plan is a new object; the cached entries hold
        both, so their ids are not reused) and reused at the next update. SUMO-driven
        windows (the first ``windows`` checks, ``sources`` None) move with every
        observation: computed always, in one call.
        """
        route = self.routes[plan.movement_id]
        t_a = plan.arrival_time
        counts[0] += 1
        if not self.incremental:
            counts[1] += len(checks)
            counts[2] += len(checks)
            lower, intervals = forbidden_arrivals(
                route, self.params, plan.crossing_speed, s, checks
            )
            red = self._red(plan.movement_id, t, t_a)
            return is_allowed(t_a, lower, intervals + red)
        red = self._red(plan.movement_id, t, t_a)
        if red and not is_allowed(t_a, -math.inf, red):
            return False
        # made when a pair is evaluated: an update where nothing changed reuses every verdict
        offsets = None
        if windows:
            offsets = crossing_offsets(route, self.params, plan.crossing_speed)
            counts[1] += windows
            counts[2] += windows
            lower, intervals = forbidden_arrivals(
                route, self.params, plan.crossing_speed, s, checks[:windows], offsets
            )
            if not is_allowed(t_a, lower, intervals):
                return False
        previous = self._verdicts
        mine = id(plan)
        lanes = self._lanes[plan.movement_id]
        for k in range(windows, len(checks)):
            other, source = checks[k], sources[k]
            assert source is not None  # only the first ``windows`` checks are windows
            counts[1] += 1
            key = (mine, id(source[0]), source[1], other.s > s if other.incoming in lanes else None)
            hit = previous.get(key) or verdicts.get(key)
            if hit is not None:
                verdicts[key] = hit
                if not hit[0]:
                    return False
                continue
            counts[2] += 1
            if offsets is None:
                offsets = crossing_offsets(route, self.params, plan.crossing_speed)
            lower, intervals = forbidden_arrivals(
                route, self.params, plan.crossing_speed, s, [other], offsets
            )
            ok = is_allowed(t_a, lower, intervals)
            verdicts[key] = (ok, plan, source[0])
            if not ok:
                return False
        return True

    def _policy_context(
        self, t: float, human: Sequence[VehicleState], smooth: dict[str, float]
    ) -> Context:
        humans = []
        for state in human:
            route = self.route(state.movement_id)
            humans.append((route.movement.incoming.id, route.to_smooth(state.s)))
        return Context(t, self._plans, smooth, tuple(humans), self.routes, self.params)

    def _human_slots(
        self, t: float, human: Sequence[VehicleState], smooth: dict[str, float]
    ) -> list[Slot]:
        """Windows of the SUMO-driven vehicles, each after the vehicle ahead on its lane.

        Walks every incoming lane from the front: a planned automated vehicle releases
        its follower at its planned arrival (:func:`queue_release`), a SUMO-driven one at
        its own window's arrival. An automated vehicle not planned yet releases nothing
        (the follower keeps the windows of "full acceleration from now").
        """
        if not human:  # the planned vehicles only release SUMO-driven followers
            return []
        params = self.params
        # per incoming lane: (smooth s, the plan or None, the state or None, route)
        lanes: dict[str, list[tuple]] = {}
        for vid, plan in self._plans.items():
            route = self.routes[plan.movement_id]
            lane = lanes.setdefault(route.movement.incoming.id, [])
            lane.append((smooth[vid], plan, None, route))
        for state in human:
            route = self.route(state.movement_id)
            lane = lanes.setdefault(route.movement.incoming.id, [])
            lane.append((route.to_smooth(state.s), None, state, route))
        slots = []
        for queue in lanes.values():
            queue.sort(key=lambda item: -item[0])
            ahead = None
            for s, plan, item, route in queue:
                if plan is not None and plan.vehicle_id in self._held:
                    # the safe plan of an overrun has no arrival: like a vehicle not planned
                    # yet, it releases nothing
                    ahead = None
                    continue
                if plan is not None:
                    arrival = (plan.arrival_time, plan.arrival_time)
                    ahead = queue_release(params, arrival, plan.crossing_speed, plan.crossing_speed)
                    continue
                slot = human_slot(item.vehicle_id, route, params, t, s, item.v, released=ahead)
                if slot is None:
                    ahead = None
                    continue
                slots.append(slot)
                slow = max(params.human_v_floor, HUMAN_SPEED_FRACTION * item.v)
                ahead = queue_release(params, slot.arrival, params.human_v_max, slow)
        return slots

    def _still_clear(self, t: float, plan: Plan, s: float, reservations: list[Slot]) -> bool:
        """Whether an open plan passes the spacing and barrier checks against ``reservations``.

        For a plan a policy placed another vehicle ahead of (its conflict areas and
        headways are checked by the caller): the same checks as a new candidate slot, on
        the plan's own approach (its profile up to the junction entry).
        """
        profile = plan.trajectory.profile
        k = int(np.searchsorted(profile.breaks, plan.arrival_time - 1e-9))
        if k == 0 or k >= profile.breaks.size or abs(profile.breaks[k] - plan.arrival_time) > 1e-9:
            return False  # no approach of its own (already crossing): schedule it again
        approach = SpeedProfile(profile.breaks[: k + 1], profile.coefficients[:, :k])
        route = self.routes[plan.movement_id]
        mine, speed, _ = approach.evaluate(t)
        leaders = _Leaders(self, route, s, reservations, t, (float(mine), float(speed)))
        if not self._spacing_ok(route, s, approach, reservations, t, plan.arrival_time, leaders):
            return False
        crossers = _Crossers(self, route, reservations, t)
        return self._barrier_ok(
            t, route, plan.arrival_time, plan.crossing_speed, approach, crossers
        )

    def _behind_changed(
        self, t: float, plan: Plan, s: float, reservations: list[Slot], changed: list[Plan]
    ) -> bool:
        """Whether the open ``plan`` (its vehicle at smooth ``s``) fails the spacing check
        against a leader's plan made in this update (``changed``; same lane, or a parallel
        one inside the corridor): the check its slot search made, against the leader's new
        plan, with the gap there is kept behind a leader already inside the standstill gap
        (docs/planner.md, "A leader's new plan"; tests/planner/test_leader_replanned.py).
        """
        route = self.routes[plan.movement_id]
        ids = {p.vehicle_id for p in changed}
        new = [
            other
            for other in reservations
            if other.vehicle_id in ids
            and not other.human
            and other.profile is not None
            and other.s > s
            and self._leader_gap(route, other) is not None
        ]
        if not new:
            return False
        profile = plan.trajectory.profile
        k = int(np.searchsorted(profile.breaks, plan.arrival_time - 1e-9))
        if k == 0 or k >= profile.breaks.size or abs(profile.breaks[k] - plan.arrival_time) > 1e-9:
            return False  # no approach of its own (already crossing): no spacing to keep
        approach = SpeedProfile(profile.breaks[: k + 1], profile.coefficients[:, :k])
        mine, speed, _ = approach.evaluate(t)
        leaders = _Leaders(self, route, s, new, t, (float(mine), float(speed)), packed=True)
        return not self._spacing_ok(
            route, s, approach, new, t, plan.arrival_time, leaders, insertion=False
        )

    def _exit_rooms(
        self,
        t: float,
        exits: Sequence[ExitVehicle],
        states: dict[str, VehicleState],
        smooth: dict[str, float],
        human: Sequence[VehicleState],
    ) -> tuple[dict[str, float], dict[str, int], set[str], bool]:
        """What the exit-room rule (:meth:`_exit_blocked`) reads of one update.

        Per outgoing lane, ``room``: the farthest point [m from the lane's start] the front
        of the next vehicle to join the lane's queue can stand at, the lesser of

        * the lane's length less ``vehicle_length + standstill_gap`` per vehicle on it (all
          of them standing packed at its end, the next junction's entry), and
        * behind the queue's tail: from the first vehicle slower than ``QUEUE_SPEED`` (its
          front plus its braking distance at ``|a_min|``), back through every vehicle
          behind it (each standing where it brakes to, or closed up to the one ahead),
          each ``vehicle_length + standstill_gap`` long; vehicles ahead of that first slow
          one are leaving and do not count (inf: no queue on the lane);

        ``bound``: per lane, this junction's vehicles (automated and SUMO-driven) bound for
        it and not on it yet (front before ``EXIT_ON_TOLERANCE`` past the junction exit);
        ``on``: those already on it (the caller observed them there); and whether some
        lane with vehicles bound for it is short of room for all of them.
        """
        params = self.params
        step = params.vehicle_length + params.standstill_gap
        lanes: dict[str, list[tuple[float, float]]] = {lane: [] for lane in self._exit_lengths}
        for vehicle in exits:
            queue = lanes.get(vehicle.lane_id)
            if queue is None:
                raise ScheduleError(
                    f"ExitVehicle.lane_id = {vehicle.lane_id!r} for {vehicle.vehicle_id!r}: "
                    f"expected an outgoing lane of junction {self.geometry.junction_id!r} "
                    f"({', '.join(sorted(self._exit_lengths))})"
                )
            queue.append((vehicle.position, vehicle.v))
        room: dict[str, float] = {}
        for lane, queue in lanes.items():
            packed = self._exit_lengths[lane] - step * len(queue)
            tail = math.inf
            for position, v in sorted(queue, reverse=True):
                front = position + params.reference_to_front
                if v >= QUEUE_SPEED:
                    if math.isinf(tail):
                        continue  # ahead of any queue: leaving
                    stop = tail  # it closes up to the queue
                else:
                    stop = min(front + v * v * self._closing_scale, tail)
                tail = stop - step
            room[lane] = min(packed, tail)
        bound: dict[str, int] = {}
        on: set[str] = set()
        rows = [(vid, self.routes[st.movement_id], smooth[vid]) for vid, st in states.items()]
        for state in human:
            route = self.route(state.movement_id)
            rows.append((state.vehicle_id, route, route.to_smooth(state.s)))
        for vid, route, s in rows:
            if s + params.reference_to_front >= route.exit + EXIT_ON_TOLERANCE:
                on.add(vid)
            else:
                lane = route.movement.outgoing.id
                bound[lane] = bound.get(lane, 0) + 1
        need = params.vehicle_length + EXIT_ROOM_MARGIN
        short = any(room[lane] - step * count < need for lane, count in bound.items())
        return room, bound, on, short

    def _exit_blocked(
        self, state: VehicleState, s: float, reservations: list[Slot], room: tuple
    ) -> bool:
        """Whether the exit-room rule holds ``state``'s vehicle (smooth ``s``) before its
        entry: its exit lane's ``room`` (:meth:`_exit_rooms`), less ``vehicle_length +
        standstill_gap`` per vehicle of ``reservations`` bound for the lane and not on it
        (the plans made or kept before it, committed ones and SUMO-driven windows),
        leaves its front no room to stand with its rear ``EXIT_ROOM_MARGIN`` clear of the
        junction. False for a vehicle already past its entry (it cannot be held).

        The queue is taken to stay where it is, and every vehicle bound for the lane ahead
        of this one to join it: the rule errs on the side of holding (a vehicle let in
        onto a full exit lane stops inside the junction, in others' conflict areas:
        tests/planner/test_exit_room.py, docs/measured.md "The heavy grid, 240 s").
        """
        rooms, bound, on, _ = room
        route = self.routes[state.movement_id]
        lane = route.movement.outgoing.id
        params = self.params
        step = params.vehicle_length + params.standstill_gap
        need = params.vehicle_length + EXIT_ROOM_MARGIN
        free = rooms[lane]
        if free - step * bound.get(lane, 0) >= need:
            return False  # room for every vehicle bound for the lane
        if s + params.reference_to_front >= route.entry:
            return False
        vid = state.vehicle_id
        ahead = sum(
            1
            for slot in reservations
            if slot.outgoing == lane and slot.vehicle_id != vid and slot.vehicle_id not in on
        )
        return free - step * ahead < need

    def _standing(
        self, states: dict[str, VehicleState], smooth: dict[str, float]
    ) -> dict[str, str]:
        """The standing reservation: conflict area id -> the automated vehicle that stands
        in it inside the junction (past its entry, rear not out of the exit, at most
        ``STAND_SPEED``; its footprint, and ``STAND_AHEAD`` ahead of its front, overlaps
        the area's interval on its path).

        Such a vehicle's plan is "already crossing" at ``max(v, 1 m/s)`` (no slot search):
        it says the vehicle leaves the areas, and the slots of others were placed after
        that, while it stood (held by the filter behind a queue on its exit lane). While it
        stands nobody is scheduled through the areas it is in (:meth:`_hold_reason`;
        tests/planner/test_exit_room.py, docs/measured.md "The heavy grid, 240 s").
        """
        params = self.params
        held: dict[str, str] = {}
        for vid, state in states.items():
            if state.v > STAND_SPEED:
                continue
            route = self.routes[state.movement_id]
            front = smooth[vid] + params.reference_to_front
            rear = front - params.vehicle_length
            if front < route.entry or rear >= route.exit:
                continue
            for cid, (c_in, c_out) in route.conflicts.items():
                if front + STAND_AHEAD >= c_in and rear <= c_out:
                    held.setdefault(cid, vid)
        return held

    def _hold_reason(
        self,
        state: VehicleState,
        s: float,
        reservations: list[Slot],
        room: tuple | None,
        standing: dict[str, str],
    ) -> str:
        """Why ``state``'s vehicle (smooth ``s``) must hold before its entry: ``"exit"``
        (:meth:`_exit_blocked`), ``"standing"`` (a vehicle stands in a conflict area of its
        movement, :meth:`_standing`), or ``""``: it may be scheduled."""
        if standing:
            route = self.routes[state.movement_id]
            vid = state.vehicle_id
            if s + self.params.reference_to_front < route.entry and any(
                standing.get(cid, vid) != vid for cid in route.conflicts
            ):
                return "standing"
        if room is not None and self._exit_blocked(state, s, reservations, room):
            return "exit"
        return ""

    def _blocked_hold(
        self,
        t: float,
        state: VehicleState,
        s: float,
        order: int,
        revision: int,
        reservations: list[Slot],
        held_before: bool,
    ) -> Plan | None:
        """The safe plan of a vehicle the exit-room rule holds (:meth:`_hold`), None if it
        cannot stop before the entry (then it is scheduled as usual).

        A vehicle held by the rule in the previous update keeps that plan while it follows
        it (within ``replan_deviation``) and it stops no farther than the new one would:
        a new safe plan at every update would be a new plan message at every step.
        """
        hold = self._hold(t, state, s, order, revision, reservations)
        if hold is None:
            return None
        old = self._plans.get(state.vehicle_id)
        if (
            held_before
            and old is not None
            and old.status == ProfileStatus.HOLD
            and abs(old.trajectory.profile.position_at(t) - s) <= self.params.replan_deviation
        ):
            profile, new = old.trajectory.profile, hold.trajectory.profile
            if profile.position_at(profile.end) <= new.position_at(new.end) + 1e-9:
                return old
        return hold

    def _window_plan(
        self,
        t: float,
        state: VehicleState,
        s: float,
        order: int,
        revision: int,
        reservations: list[Slot],
        held_before: bool,
        changed: list[Plan],
        still_allowed: Callable[[Plan], bool],
    ) -> Plan | None:
        """The late-arrival window (``params.exit_window`` > 0) of a vehicle the exit-room
        rule or the standing reservation holds: the earliest feasible slot that arrives
        at the entry no earlier than ``t + exit_window``, found by the slot search as for a
        red light (a far vehicle keeps its approach, a near one slows or stops at the stop
        line on the search's own profiles). Its plan is an ordinary crossing plan, so the
        vehicles behind it are searched behind it as behind any leader; the safe plan's
        stop (:meth:`_hold`) is not, and a follower that could not stop behind it was
        searched against a leader that never arrives (docs/measured.md, the heavy grid's
        collision). None when the search finds no feasible slot (the caller falls back to
        the safe plan).

        A vehicle held in the previous update keeps its window plan while its arrival is
        at least ``exit_window / 2`` ahead, it follows it (:meth:`_stale_hold`: within
        ``replan_deviation``, no leader re-planned in this update) and the plan still
        passes the re-check of open plans (``still_allowed``); else the window is made
        again from ``t``, so a vehicle still held is re-planned while far enough from its
        arrival to stop before the entry.
        """
        window = self.params.exit_window
        old = self._plans.get(state.vehicle_id)
        if (
            held_before
            and old is not None
            and old.status != ProfileStatus.HOLD
            and old.arrival_time >= t + 0.5 * window
            and not self._stale_hold(t, old, s, reservations, changed)
            and still_allowed(old)
        ):
            return old
        plan, found = self._schedule_found(
            t, state, s, order, revision, reservations, not_before=t + window
        )
        if not found or plan.arrival_time < t + window - 1e-9:
            return None
        return plan

    def _committed(self, plan: Plan, s: float, v: float) -> bool:
        route = self.routes[plan.movement_id]
        start = route.entry - self.params.reference_to_front
        braking = v * v / (2.0 * -self.params.a_min) + self.params.commit_margin
        return s >= start - braking

    def _slot(self, plan: Plan, s: float) -> Slot:
        # every committed and open plan's slot is rebuilt at every update with only ``s``
        # new: its lanes and occupancy table are kept per plan object (the entry holds the
        # plan, so its id is not reused; nothing writes to a slot's occupancies)
        parts = self._slot_parts.get(id(plan))
        if parts is None:
            if len(self._slot_parts) > 2 * len(self._plans) + 64:
                current = {id(p) for p in self._plans.values()}
                self._slot_parts = {k: v for k, v in self._slot_parts.items() if k in current}
            route = self.routes[plan.movement_id]
            parts = (
                plan,
                route.movement.incoming.id,
                route.movement.outgoing.id,
                {o.conflict_id: (o.t_in, o.t_out) for o in plan.occupancies},
            )
            self._slot_parts[id(plan)] = parts
        _, incoming, outgoing, occupancies = parts
        return Slot(
            vehicle_id=plan.vehicle_id,
            incoming=incoming,
            outgoing=outgoing,
            s=s,
            v_cross=plan.crossing_speed,
            arrival=(plan.arrival_time, plan.arrival_time),
            exit_time=(plan.exit_time, plan.exit_time),
            occupancies=occupancies,
            profile=plan.trajectory.profile,
        )

    def _any_slot(self, plan: Plan, s: float) -> Slot:
        """The reservation of ``plan``: :meth:`_slot`, or for a safe plan its stop."""
        if plan.status != ProfileStatus.HOLD:
            return self._slot(plan, s)
        route = self.routes[plan.movement_id]
        profile = plan.trajectory.profile
        rest = profile.breaks[-2]  # start of the stand piece
        return Slot(
            vehicle_id=plan.vehicle_id,
            incoming=route.movement.incoming.id,
            outgoing="",  # it does not leave: no exit gap to keep
            s=s,
            v_cross=plan.crossing_speed,
            arrival=(rest, rest),
            exit_time=(rest, rest),
            occupancies={},
            profile=profile,
        )

    def _hold(
        self,
        t: float,
        state: VehicleState,
        s: float,
        order: int,
        revision: int,
        reservations: list[Slot],
        nearest: bool = False,
    ) -> Plan | None:
        """The safe plan of an update over its budget, None if it cannot be driven.

        Constant deceleration to a stop ``HOLD_MARGIN`` before the junction entry (or
        behind the first planned stop of an automated leader, whichever is nearer), then at
        rest until it is re-planned. None when the stop needs more than ``|a_min|`` or the
        vehicle is already at or past the entry while moving. ``nearest`` (a held vehicle's
        stale safe plan made again): where no such stop is ahead of the vehicle (the filter
        holds it nearer its leader's planned stop than the queue spacing), the stop at
        ``|a_min|`` from where it is, if that is before the entry's stop.
        """
        params = self.params
        route = self.routes[state.movement_id]
        entry_stop = stop = route.entry - params.reference_to_front - HOLD_MARGIN
        limit, follow = self._stop_limit(route, s, reservations, t, state.v)
        stop = min(stop, limit)
        v = state.v
        if v <= REST_SPEED:
            if s >= route.entry - params.reference_to_front:
                return None  # at rest inside the junction: it must get out, not hold
            profile = pieces_to_profile(t, s, [(HOLD_STAND, 0.0, 0.0)])
        else:
            # the stop behind the leaders' planned stops, else nearer ones (behind where
            # the leaders will be 16 ... 0 s from now): the first whose braking keeps the
            # spacing check against the leaders' plans, else the nearest one it can brake
            # to, so that a leader slower than its plan (held back) is not run into
            # (tests/planner/test_held_queue.py). The check keeps the gap there is behind
            # a leader already inside the standstill gap, as planner.packed_gap does: a
            # safe plan does not close in
            leaders = _Leaders(self, route, s, reservations, t, (s, v), packed=True)
            braking: SpeedProfile | None = None
            for x in (stop, *(x for x in follow if x < stop)):
                distance = x - s
                if distance <= 0.0:
                    break
                decel = v * v / (2.0 * distance)
                if decel > -params.a_min + 1e-9:
                    break
                pieces = [(v / decel, v, -decel), (HOLD_STAND, 0.0, 0.0)]
                braking = pieces_to_profile(t, s, pieces)
                end = t + v / decel + HOLD_STAND
                if self._spacing_ok(route, s, braking, reservations, t, end, leaders):
                    break
            if braking is None and nearest and s + v * v / (2.0 * -params.a_min) <= entry_stop:
                pieces = [(v / -params.a_min, v, params.a_min), (HOLD_STAND, 0.0, 0.0)]
                braking = pieces_to_profile(t, s, pieces)
            if braking is None:
                return None
            profile = braking
        return Plan(
            vehicle_id=state.vehicle_id,
            movement_id=state.movement_id,
            order=order,
            revision=revision,
            planned_at=t,
            arrival_time=math.inf,
            crossing_speed=route.v_cross,
            exit_time=math.inf,
            earliest_arrival=math.inf,
            occupancies=(),
            trajectory=Trajectory(route.path, profile),
            status=ProfileStatus.HOLD,
        )

    def _stale_hold(
        self, t: float, plan: Plan, s: float, reservations: list[Slot], changed: list[Plan]
    ) -> bool:
        """Whether the safe plan ``plan`` of a held vehicle at smooth ``s`` is to be made
        again: its vehicle is off it by more than ``replan_deviation``, or an automated
        leader's plan (same lane, or a parallel one inside the corridor) is one of the
        ``changed`` plans of this update: a kept safe plan runs on ahead of a vehicle the
        filter holds behind a slow queue, and the tracker pulls it into its leader
        (tests/planner/test_held_queue.py; docs/efficiency.md, "The four episodes").
        """
        if abs(plan.trajectory.profile.position_at(t) - s) > self.params.replan_deviation:
            return True
        if not changed:
            return False
        route = self.routes[plan.movement_id]
        ids = {p.vehicle_id for p in changed}
        return any(
            other.vehicle_id in ids
            and not other.human
            and other.s > s
            and self._leader_gap(route, other) is not None
            for other in reservations
        )

    def _spacing_ok(
        self,
        route: MovementRoute,
        s: float,
        profile: SpeedProfile,
        reservations: list[Slot],
        t: float,
        t_a: float,
        leaders: _Leaders | None = None,
        insertion: bool = True,
    ) -> bool:
        if leaders is None:
            mine, speed, _ = profile.evaluate(t)
            leaders = _Leaders(self, route, s, reservations, t, (float(mine), float(speed)))
        room = (
            insertion
            and self.params.insertion_room
            and bool(route.parallel)
            and t_a > t + INSERTION_GRACE
        )
        if not leaders.profiles and not room:
            return True
        n = math.ceil((t_a - t) / SPACING_SAMPLE - 1e-9) + 1
        leaders.ensure(n)
        times = leaders.grid[:n]
        if self._kernels is not None and not room:
            return bool(
                self._kernels.spacing_clear(
                    times,
                    profile.breaks,
                    profile.coefficients,
                    leaders.minimum_array,
                    leaders.position_table,
                    leaders.speed_table,
                    self._closing_scale,
                )
            )
        mine, speed, _ = profile.evaluate(times)
        if room:
            # room for an insertion beside: SUMO inserts at the start of the parallel lane
            # at up to v_max whatever is on this lane; that vehicle must be able to stop
            # behind us at |a_min| (a stop closer than ~39 m to the edge start is not)
            late = times >= t + INSERTION_GRACE
            free = mine - self.params.reference_to_rear - max(route.parallel.values())
            closing = np.maximum(self.params.v_max - speed, 0.0)
            if np.any(late & (free < closing * closing * self._closing_scale - 1e-6)):
                return False
        for minimum, theirs_all, their_speed_all in zip(
            leaders.minimum, leaders.positions, leaders.speeds, strict=True
        ):
            theirs, their_speed = theirs_all[:n], their_speed_all[:n]
            # braking-aware gap: a follower closing at dv needs dv^2 / (2 |a_min|) more
            # to match the leader's speed by planned braking (the safety filter's
            # barrier allows a closing speed of only ~0.7 m/s at the 5.5 m threshold)
            closing = np.maximum(speed - their_speed, 0.0)
            needed = minimum + closing * closing * self._closing_scale
            if np.any(theirs - mine < needed - 1e-6):
                return False
        return True

    def _leader_gap(self, route: MovementRoute, other: Slot) -> float | None:
        """Gap [m] to keep behind ``other`` on the approach, None if it is not a leader.

        ``vehicle_length + standstill_gap`` on the same incoming lane; on a parallel lane
        of the same edge the offset of ``MovementRoute.parallel`` (not overtaken: abreast,
        the two would be closer than the spacing threshold).
        """
        if other.incoming == route.movement.incoming.id:
            return self.params.vehicle_length + self.params.standstill_gap
        return route.parallel.get(other.incoming)

    def _leader_minimum(
        self,
        route: MovementRoute,
        other: Slot,
        s: float,
        v: float,
        t: float,
        packed: bool | None = None,
    ) -> float | None:
        """Gap [m] a plan from ``(s, v)`` at ``t`` keeps behind ``other``, None if it is not
        a leader: :meth:`_leader_gap`, or with ``params.packed_gap`` less when the leader's
        plan is already closer.

        Then the gap there is now less the braking to the leader's speed at ``|a_min|``
        (what the spacing check asks at the first sample), floored at 0. Without it no
        candidate passed the first sample and the search gave its best effort, which
        ignores the leader: on the heavy grid (docs/measured.md) a follower re-planned
        5.1 m behind its stopping leader got a plan that closed to 1.7 m of the leader's,
        the filter braked both at its limits and they came to 4.95 m. ``packed``: that
        rule on or off whatever ``params.packed_gap`` says (None: as it says).
        """
        minimum = self._leader_gap(route, other)
        if packed is None:
            packed = self.params.packed_gap
        if minimum is None or not packed:
            return minimum
        assert other.profile is not None
        theirs, their_speed, _ = other.profile.evaluate(t)
        closing = max(v - float(their_speed), 0.0)
        now = float(theirs) - s - closing * closing * self._closing_scale
        return minimum if now >= minimum else max(now, 0.0)

    def _stop_limit(
        self,
        route: MovementRoute,
        s: float,
        reservations: list[Slot],
        t: float,
        v: float,
        packed: bool | None = None,
    ) -> tuple[float, list[float]]:
        """Stop limits [m] behind the automated leaders (same or parallel lane).

        Returns ``(stop, follow)``: ``stop`` is behind the first planned stop of a leader
        (the queue position); ``follow`` lists stop limits behind where the leaders will be
        ``FOLLOW_LOOKAHEAD`` seconds from now, farthest first. The scheduler tries them when
        no other profile keeps behind a slow leader that does not stop (docs/planner.md,
        "No overtaking beside a leader"); the spacing check decides.
        """
        limit = math.inf
        ahead = np.array([t + tau for tau in FOLLOW_LOOKAHEAD])
        follow = np.full(ahead.size, math.inf)
        for other in reservations:
            if other.human or other.profile is None or other.s <= s:
                continue
            minimum = self._leader_minimum(route, other, s, v, t, packed)
            if minimum is None:
                continue
            position, first_stop = self._leader_stop(t, ahead, other)
            follow = np.minimum(follow, position - minimum)
            if first_stop is not None:
                limit = min(limit, first_stop - minimum)
        return limit, sorted({float(x) for x in follow if math.isfinite(x)}, reverse=True)

    def _leader_stop(
        self, t: float, ahead: np.ndarray, other: Slot
    ) -> tuple[np.ndarray, float | None]:
        """A leader's positions at ``ahead`` and its first planned stop [m] from ``t`` to its
        arrival (None if it does not stop), for :meth:`_stop_limit`.

        The same for every vehicle behind it in one update (the leader's profile and arrival
        are its plan's), so kept per update: every search and safe plan of a queue asked for
        them again (200 samples per leader, the largest part of a held vehicle's cost).
        """
        if self._leader_stops_t != t:
            self._leader_stops.clear()
            self._leader_stops_t = t
        profile = other.profile
        assert profile is not None
        key = (id(profile), other.arrival[0])
        hit = self._leader_stops.get(key)
        if hit is not None:
            return hit[1], hit[2]
        times = np.linspace(t, max(other.arrival[0], t + 1.0), 200)
        first_stop: float | None
        if self._kernels is not None:
            position, _ = self._kernels.profile_samples(ahead, profile.breaks, profile.coefficients)
            found, least = self._kernels.first_stop(
                times, profile.breaks, profile.coefficients, LEADER_STOP_SPEED
            )
            first_stop = float(least) if found else None
        else:
            position = profile.position(ahead)
            positions, speeds, _ = profile.evaluate(times)
            stopped = speeds < LEADER_STOP_SPEED
            first_stop = float(np.min(positions[stopped])) if np.any(stopped) else None
        # the profile is held so that its id is not reused while the entry exists
        self._leader_stops[key] = (profile, position, first_stop)
        return position, first_stop

    def _schedule(
        self,
        t: float,
        state: VehicleState,
        s: float,
        order: int,
        revision: int,
        reservations: list[Slot],
        resume: tuple[int, float, int] | None = None,
        packed: bool | None = None,
    ) -> Plan:
        """The plan of the earliest feasible slot (best effort if none).

        ``resume``: where a search the check cap cut stood (``_CapReachedError.resume``): the
        speeds before its index are skipped and, at its speed, the candidates before its
        arrival, with its count of candidates tried (their verdicts were those of an
        earlier update; docs/planner.md, "The slot search's bound").
        """
        return self._schedule_found(
            t, state, s, order, revision, reservations, resume, packed=packed
        )[0]

    def _schedule_found(
        self,
        t: float,
        state: VehicleState,
        s: float,
        order: int,
        revision: int,
        reservations: list[Slot],
        resume: tuple[int, float, int] | None = None,
        not_before: float = -math.inf,
        packed: bool | None = None,
    ) -> tuple[Plan, bool]:
        """:meth:`_schedule`, and whether its slot was found feasible (False: best effort,
        or already crossing). ``not_before``: no arrival earlier than this (the
        late-arrival window, :meth:`_window_plan`); ``packed`` as in :meth:`_schedule`."""
        route = self.routes[state.movement_id]
        params = self.params
        start = route.entry - params.reference_to_front
        v_cross = route.v_cross
        distance = start - s
        self._best_effort = False
        if distance <= 0.0:
            # already crossing: keep going at the current speed (no slot search)
            v_cross = max(state.v, 1.0)
            t_a = t - (s - start) / v_cross
            return self._assemble(
                t, state, route, order, revision, t_a, t_a, v_cross, None, ProfileStatus.OPTIMAL
            ), False
        v_cross = reachable_crossing_speed(v_cross, state.v, distance, params)
        earliest = t + earliest_arrival(distance, state.v, v_cross, self.bounds)
        if not math.isfinite(earliest):
            logger.info(
                "%s cannot slow to %.2f m/s before the junction; crossing faster",
                state.vehicle_id,
                v_cross,
            )
            v_cross = max(v_cross, math.sqrt(max(state.v**2 + 2.0 * params.a_min * distance, 1.0)))
            earliest = t + earliest_arrival(distance, state.v, v_cross, self.bounds)
            if not math.isfinite(earliest):
                earliest = t + distance / max(state.v, 1.0)
        stop_limit, follow_limit = self._stop_limit(route, s, reservations, t, state.v, packed)
        first = None
        found = None
        skip, resume_floor, resume_tried = resume or (0, -math.inf, 0)
        for index, factor in enumerate(SLOWDOWN_FACTORS):
            if index < skip:
                continue
            if index > skip:
                resume_floor, resume_tried = -math.inf, 0
            v_try = v_cross if factor == 1.0 else max(factor * v_cross, MIN_CROSSING_SPEED)
            if factor != 1.0 and v_try >= v_cross - 1e-9:
                continue
            earliest_try = (
                earliest
                if factor == 1.0
                else t + earliest_arrival(distance, state.v, v_try, self.bounds)
            )
            if not math.isfinite(earliest_try):
                continue
            try:
                attempt, candidate = self._search(
                    t,
                    state,
                    s,
                    route,
                    v_try,
                    max(earliest_try, not_before),
                    reservations,
                    stop_limit,
                    follow_limit,
                    resume_floor,
                    resume_tried,
                    packed,
                )
            except _CapReachedError as cut:
                cut.resume = (index, *cut.resume[1:])
                raise
            if first is None:
                first = (attempt, v_try)
            if candidate is not None:
                found = (candidate, v_try)
                break
        if first is None and resume is not None:
            # the resumed speed is not tried any more: the crossing speed reachable from
            # where the vehicle now is fell to the floor, and every slower factor with it
            # (tests/planner/test_search_checks.py has the state of the run that showed it)
            return self._schedule_found(
                t, state, s, order, revision, reservations, None, not_before, packed
            )
        self._best_effort = found is None
        if found is None:
            # no feasible slot at any crossing speed: best effort at the top speed
            assert first is not None
            (t_a, result), v_try = first
            logger.info(
                "%s: no feasible slot within max_delay; using best effort", state.vehicle_id
            )
        else:
            (t_a, result), v_try = found
        plan = self._assemble(
            t, state, route, order, revision, t_a, earliest, v_try, result.profile, result.status
        )
        return plan, found is not None

    def _search(
        self,
        t: float,
        state: VehicleState,
        s: float,
        route: MovementRoute,
        v_cross: float,
        earliest: float,
        reservations: list[Slot],
        stop_limit: float,
        follow_limit: Sequence[float] = (),
        resume_floor: float = -math.inf,
        resume_tried: int = 0,
        packed: bool | None = None,
    ):
        """Earliest allowed arrival with a feasible, well-spaced approach at ``v_cross``.

        Returns ``(first, feasible)``: the first allowed candidate ``(t_a, result)`` (best
        effort) and the first feasible one, or None when none is found within ``max_delay``
        and ``MAX_RETRIES``. ``resume_floor`` / ``resume_tried``: the candidates start
        there, ``resume_tried`` of the ``MAX_RETRIES`` already spent (a search the check cap
        cut; :class:`_CapReachedError` carries where it stood).
        """
        params = self.params
        start = route.entry - params.reference_to_front
        lower, intervals = forbidden_arrivals(route, params, v_cross, s, reservations)
        floor = max(lower, earliest, resume_floor)
        if self._signals:
            # the light's red as forbidden arrivals, over the search's reach
            reach = max(floor, earliest + params.max_delay) + RETRY_STEP * MAX_RETRIES
            intervals = intervals + self._red(route.movement.id, t, reach)
        first = None
        waits = [x for x in (stop_limit, *follow_limit) if math.isfinite(x)]
        leaders = _Leaders(self, route, s, reservations, t, (s, state.v), packed)
        crossers: _Crossers | None = None  # made at the first candidate checked
        forbidden = ForbiddenSet(intervals)  # merged once: every candidate is a bisection
        blocked = None
        for tried in range(resume_tried, MAX_RETRIES):
            t_a = forbidden.earliest(floor)
            if t_a > earliest + params.max_delay:
                break
            result = plan_profile(t, s, state.v, t_a, start, v_cross, self.bounds, stop_limit)
            if blocked is None:  # at the first candidate, whose check has the fewest samples
                blocked = self._search_blocked(t, s, state.v, t_a, leaders)
            if blocked:
                # no candidate can pass: the search's answer is its first one, as best effort
                return (t_a, result), None
            if result.status != ProfileStatus.INFEASIBLE:
                if crossers is None:
                    crossers = _Crossers(self, route, reservations, t)
                try:
                    found = self._candidate(
                        t,
                        s,
                        state,
                        route,
                        t_a,
                        v_cross,
                        result,
                        reservations,
                        waits,
                        leaders,
                        crossers,
                    )
                except _CapReachedError as cut:
                    cut.resume = (0, float(t_a), tried)  # this candidate again, from its start
                    raise
                if found is not None:
                    return (first or (t_a, found)), (t_a, found)
            if first is None:
                first = (t_a, result)
            floor = t_a + RETRY_STEP
        if first is None:
            # every allowed slot lies beyond max_delay: take the first allowed one anyway
            t_a = forbidden.earliest(floor)
            first = (t_a, plan_profile(t, s, state.v, t_a, start, v_cross, self.bounds, stop_limit))
        return first, None

    def _search_blocked(self, t: float, s: float, v: float, t_a: float, leaders: _Leaders) -> bool:
        """Whether no approach of this slot search can pass its spacing check (a sound
        bound: the search then tries no candidate; docs/planner.md, "The blocked search").

        ``t_a``: the search's first candidate arrival. Its check samples
        ``ceil((t_a - t) / SPACING_SAMPLE)`` instants after ``t``, and every later
        candidate's at least those, so when the leaders reject every approach
        (:meth:`_Leaders.blocked`, on :func:`approach_floor`) within them, every candidate
        fails, and the search's answer is its first candidate (the best effort), whatever
        the others. Only with ``incremental`` (False is the reference, which tries them
        all) and no check cap in force (the cap counts the checks a search spends: they
        are made there).
        """
        if not self.incremental or math.isfinite(self._checks_left) or not leaders.profiles:
            return False
        n = math.ceil((t_a - t) / SPACING_SAMPLE - 1e-9) + 1  # _spacing_ok's samples
        return leaders.blocked(s, v, n, self.bounds, self._closing_scale)

    def _candidate(
        self,
        t: float,
        s: float,
        state: VehicleState,
        route: MovementRoute,
        t_a: float,
        v_cross: float,
        result,
        reservations: list[Slot],
        waits: list[float],
        leaders: _Leaders,
        crossers: _Crossers,
    ):
        """The first approach to arrival ``t_a`` that passes the spacing and barrier checks:
        ``result`` (the optimal one), else a stop-and-wait alternative; None if none does."""
        start = route.entry - self.params.reference_to_front
        if (
            self._spend()
            and self._spacing_ok(route, s, result.profile, reservations, t, t_a, leaders)
            and self._spend()
            and self._barrier_ok(t, route, t_a, v_cross, result.profile, crossers)
        ):
            return result
        # it runs into a leader: wait behind the leader's stop, or behind where the leader
        # is now, instead
        for limit in waits:
            for waiting in stop_and_go_profiles(
                t, s, state.v, t_a, start, v_cross, self.bounds, limit
            ):
                if (
                    self._spend()
                    and self._spacing_ok(route, s, waiting.profile, reservations, t, t_a, leaders)
                    and self._spend()
                    and self._barrier_ok(t, route, t_a, v_cross, waiting.profile, crossers)
                ):
                    return waiting
        return None

    def _spend(self) -> bool:
        """Count one check of a slot search (True); raise once its allowance is spent."""
        if self._checks_left <= 0:
            raise _CapReachedError
        self._checks_left -= 1
        self._checks_spent += 1
        return True

    def _crossing_tail(self, route: MovementRoute, t_a: float, v_cross: float):
        """Crossing, exit ramp and tail pieces after the junction entry at ``t_a``."""
        params = self.params
        _, exit_offset = crossing_offsets(route, params, v_cross)
        ramp_time = abs(route.v_exit - v_cross) / params.exit_accel
        ramp_accel = math.copysign(params.exit_accel, route.v_exit - v_cross)
        return [
            (exit_offset, v_cross, 0.0),
            (ramp_time, v_cross, ramp_accel),
            (params.tail_time, route.v_exit, 0.0),
        ]

    def _barrier_ok(
        self,
        t: float,
        route: MovementRoute,
        t_a: float,
        v_cross: float,
        approach: SpeedProfile,
        crossers: _Crossers,
    ) -> bool:
        """Whether the candidate and the plans of ``crossers`` stay in the filter's set.

        The conflict areas only keep the footprints ``clearance_time`` apart; the safety
        filter's braking-aware barrier asks more of two vehicles converging on a crossing
        point (at 13.89 m/s each, perpendicular, about 2.7 s instead of 1.9 s), so a schedule
        the areas allow makes the filter brake both, and a vehicle that misses its slot where
        it can no longer stop meets the other inside the junction (the regression test
        ``test_crossing_plans_stay_inside_the_filters_braking_barrier`` has the run).
        Sampled every ``BARRIER_SAMPLE`` from ``BARRIER_LEAD`` before the first shared
        area until the first of the two is out of the shared areas (the rule's crossing
        relation; after it the pair is beside and the filter has no spacing row for it).
        """
        if not crossers.others:
            return True
        samples = crossers.samples.get((t_a, v_cross))
        if samples is None:
            samples = self._their_samples(t, route, t_a, v_cross, crossers)
            crossers.samples[(t_a, v_cross)] = samples
        grids, tail, times, p_b, v_b, e_b, owners, edges, rule = samples
        if not grids:
            return True
        if self._kernels is not None and rule is None:
            verdict = self._barrier_compiled(route, approach, samples, crossers)
            if verdict is not None:
                return verdict
        profile = approach.then(tail)
        mine = Trajectory(route.path, profile)
        barrier = self.params.barrier
        merges = None
        if barrier.crossing == "backup":
            merges = crossers.merges.get((t_a, v_cross))
            if merges is None:
                merges = self._merging_grids(route, crossers, owners, grids, edges)
                crossers.merges[(t_a, v_cross)] = merges
        s_mine = None
        if rule is not None or merges:
            s_mine = profile.evaluate(times)[0]
        h1_only = None
        if merges:
            h1_only = self._merge_followers(route, s_mine, merges, edges[-1])
        may_cross = None
        if rule is not None:
            # planner.barrier_window = "rule": only the samples where the relation rule
            # may relate the pair as crossing (_rule_samples); the filter has no spacing
            # row for the others
            theirs_ok, mine_lo, mine_hi = rule
            may_cross = theirs_ok & (s_mine >= mine_lo) & (s_mine <= mine_hi)
        # Every value below is per sample (profile, path and barrier alike), so the verdict
        # is the AND of one verdict per sample and any split of the samples gives it. The
        # crosser that rejected the last candidate of this search is checked first: in
        # queues it rejects the next one too (the stop-and-wait alternatives of one
        # arrival, the next arrivals), and its grid is a fraction of all the samples
        # (docs/planner.md, "The slot search's bound").
        first = crossers.rejecting
        if first is not None and first in owners:
            k = owners.index(first)
            lo, hi = edges[k], edges[k + 1]
            p_a, v_a, e_a = _candidate_motion(
                route, mine, profile, times[lo:hi], grids[k : k + 1], barrier
            )
            bad = barrier_violations(
                p_a, v_a, e_a, p_b[lo:hi], v_b[lo:hi], e_b[lo:hi], barrier,
                None if h1_only is None else h1_only[lo:hi],
            )  # fmt: skip
            if may_cross is not None:
                pair = (p_a, v_a, e_a, p_b[lo:hi], v_b[lo:hi], e_b[lo:hi])
                bad |= cone_chain_violations(*pair, barrier, (0, hi - lo))
                bad &= may_cross[lo:hi]
            if np.any(bad):
                return False
        p_a, v_a, e_a = _candidate_motion(route, mine, profile, times, grids, barrier)
        bad = barrier_violations(p_a, v_a, e_a, p_b, v_b, e_b, barrier, h1_only)
        if may_cross is not None:
            bad |= cone_chain_violations(p_a, v_a, e_a, p_b, v_b, e_b, barrier, edges)
            bad &= may_cross
        if not np.any(bad):
            return True
        crossers.rejecting = owners[bisect.bisect_right(edges, int(np.argmax(bad))) - 1]
        return False

    def _merging_grids(self, route, crossers, owners, grids, edges) -> list:
        """The barrier check's grids of the crossers whose movement merges into the
        candidate's outgoing lane (``cbf.crossing_barrier = "backup"``): per grid ``(lo,
        hi, their arc lengths on it, their route)``. They depend on the arrival and its
        crossing speed only, as the grids do (``_Crossers.merges``)."""
        out_lane = route.movement.lanes[-1].id
        merges = []
        for k, (owner, grid) in enumerate(zip(owners, grids, strict=True)):
            other = self.routes[crossers.movements[owner]]
            if other.movement.lanes[-1].id == out_lane:
                st = crossers.others[owner][0].profile.evaluate(grid)[0]
                merges.append((edges[k], edges[k + 1], st, other))
        return merges

    def _merge_followers(self, route, s_mine, merges, n: int) -> np.ndarray:
        """Per sample of the barrier check (``n`` samples; the candidate's arc lengths
        ``s_mine``): whether the pair is a merge (:meth:`_merging_grids`) whose leader, the
        one nearer the common lane, has its front in the junction: the relation rule
        relates it as following and the filter keeps h1 for it
        (``cosim.control.relations.crossing_pairs``); before that the backup barrier's.
        """
        out = np.zeros(n, dtype=bool)
        front = self.params.reference_to_front
        for lo, hi, st, other in merges:
            sm = s_mine[lo:hi]
            mine_leads = route.exit - sm <= other.exit - st
            out[lo:hi] = np.where(mine_leads, sm + front >= route.entry, st + front >= other.entry)
        return out

    def _barrier_constants(self) -> tuple[tuple, tuple]:
        """The barrier's constants for :func:`planner.check_kernels.first_violation` and
        its ``sideslip`` triple, kept while ``params.barrier`` is the same object."""
        barrier = self.params.barrier
        if self._barrier_key[0] is not barrier:
            z0, a = barrier.offset, barrier.braking_decel
            d = barrier.distance
            on = barrier.sideslip_length != 0.0 or barrier.sideslip_understeer != 0.0
            self._barrier_key = (
                barrier,
                (
                    d,
                    d**2,
                    2.0 * a,
                    math.sqrt(2.0 * a * z0),
                    z0,
                    barrier.distance_floor,
                    math.sin(barrier.cone_heading_tol),
                    math.sin(barrier.cone_opposing_tol),
                ),
                (barrier.sideslip_length, barrier.sideslip_understeer, on),
            )
        return self._barrier_key[1], self._barrier_key[2]

    def _barrier_compiled(
        self, route: MovementRoute, approach: SpeedProfile, samples: tuple, crossers: _Crossers
    ) -> bool | None:
        """:meth:`_barrier_ok`'s verdict from the compiled loops (:mod:`planner.check_kernels`),
        None where they leave it to the numpy reference (a sample past the path's ends,
        where the path adds its linear continuation).

        The same order as the reference: the samples of ``crossers.rejecting`` first (a
        rejection there leaves it), then the others, and the crosser of the first sample
        rejected over all becomes ``crossers.rejecting``.
        """
        _, tail, times, p_b, v_b, e_b, owners, edges, _ = samples
        kernels = self._kernels
        assert kernels is not None
        if self.params.barrier.crossing != "h1":
            return None  # the backup check: barrier_violations (numpy and planner.backup)
        if abs(tail.start - approach.end) > 1e-9:
            return None  # SpeedProfile.then refuses it: the reference raises
        constants, sideslip = self._barrier_constants()
        inside, point, tangent, speed, cross, norm = kernels.candidate_motion(
            times,
            np.concatenate((approach.breaks, tail.breaks[1:])),
            np.concatenate((approach.coefficients, tail.coefficients), axis=1),
            route.path.breaks,
            route.path.coefficients,
        )
        if not inside:
            return None
        # numpy's vectorised pow, as in SmoothPath.curvature (check_kernels' docstring)
        cube = norm**3 if sideslip[2] else norm
        lo = hi = 0
        first = crossers.rejecting
        if first is not None and first in owners:
            k = owners.index(first)
            lo, hi = edges[k], edges[k + 1]
        bad = kernels.first_violation(
            point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, constants, lo, hi
        )
        if bad < 0:
            return True
        if not lo <= bad < hi:
            crossers.rejecting = owners[bisect.bisect_right(edges, bad) - 1]
        return False

    def _their_samples(
        self, t: float, route: MovementRoute, t_a: float, v_cross: float, crossers: _Crossers
    ):
        """The barrier check's grids of a candidate arrival ``t_a`` at ``v_cross``: per
        crosser whose window overlaps the candidate's the grid, then the candidate's
        crossing tail (the profile after ``t_a``), all grids' times and the crossers'
        motions on them, concatenated (empty grids: no pair to check).

        Last, per grid the index of its crosser in ``crossers.others`` and the grids'
        bounds in the concatenation (``edges``: grid k is ``[edges[k], edges[k + 1])``).
        They depend on ``(t, crossers, t_a, v_cross)`` only, not on the approach, so the
        stop-and-wait alternatives of one arrival (most of a search's barrier checks) share
        them (``_Crossers.samples``).
        """
        grids: list[np.ndarray] = []
        theirs_at: list[tuple[np.ndarray, np.ndarray, np.ndarray]] = []
        owners: list[int] = []  # per grid, the crosser's index in ``crossers.others``
        edges = [0]  # grid k's samples are [edges[k], edges[k + 1]) of the concatenation
        for owner, (theirs, first_in, last_out, t_in, t_out) in enumerate(
            crossers.windows(route, self.params, v_cross)
        ):
            c_in = t_a + first_in
            c_out = t_a + last_out
            lo = max(t, min(c_in, t_in) - BARRIER_LEAD)
            # the pair crosses while the area is ahead of both: once the first is out of
            # it the two are beside (or apart) and the filter drops the 5 m row
            hi = min(c_out, t_out)
            if hi <= lo:
                continue
            n = math.ceil((hi - lo) / BARRIER_SAMPLE) + 1
            grids.append(lo + BARRIER_SAMPLE * np.arange(n))
            theirs_at.append(self._their_motion(t, theirs, lo, n))
            owners.append(owner)
            edges.append(edges[-1] + n)
        if not grids:
            return grids, None, None, None, None, None, owners, edges, None
        start = route.entry - self.params.reference_to_front
        tail = pieces_to_profile(t_a, start, self._crossing_tail(route, t_a, v_cross))
        p_b, v_b, e_b = (np.concatenate([m[k] for m in theirs_at]) for k in range(3))
        rule = None
        if self.params.barrier_window == "rule":
            rule = self._rule_samples(route, crossers, owners, grids)
        return grids, tail, np.concatenate(grids), p_b, v_b, e_b, owners, edges, rule

    def _rule_samples(self, route: MovementRoute, crossers: _Crossers, owners, grids):
        """Per sample of the barrier check's grids (``planner.barrier_window = "rule"``):
        whether the crosser may still be in the relation rule's crossing with the
        candidate, and the bounds of the candidate's arc length [m] within which it may.

        The rule (``cosim.safety.rule.relate``) relates a pair as crossing only while both
        paths ahead (its ``look_ahead`` from the vehicle) come within the corridor width
        ``relation_distance`` of each other: so only while each vehicle's path ahead
        reaches the part of its path within that width of the other's path, and the
        vehicle is not past that part (:meth:`_rule_corridor`). Outside these samples the
        pair is beside (or unrelated) and the safety filter has no spacing row for it.
        Both ends widened by ``RULE_WINDOW_MARGIN``.
        """
        look = self.params.look_ahead
        theirs_ok, lo, hi = [], [], []
        for owner, grid in zip(owners, grids, strict=True):
            theirs, *_ = crossers.others[owner]
            other = crossers.movements[owner]
            t_lo, t_hi = rule_window(self._rule_corridor(other, route.movement.id), look)
            s_theirs = theirs.profile.evaluate(grid)[0]
            theirs_ok.append((s_theirs >= t_lo) & (s_theirs <= t_hi))
            m_lo, m_hi = rule_window(self._rule_corridor(route.movement.id, other), look)
            lo.append(np.full(grid.size, m_lo))
            hi.append(np.full(grid.size, m_hi))
        return np.concatenate(theirs_ok), np.concatenate(lo), np.concatenate(hi)

    def _rule_corridor(self, mine: str, other: str) -> tuple[float, float]:
        """The hull [m] of the arc lengths of movement ``mine``'s smoothed path within
        ``relation_distance`` of movement ``other``'s path (sampled every
        ``RULE_WINDOW_SAMPLE``), cached per pair; ``(inf, -inf)`` when none is."""
        key = (mine, other)
        hit = self._corridors.get(key)
        if hit is None:
            a, b = self.routes[mine].path, self.routes[other].path
            sa = np.arange(a.breaks[0], a.breaks[-1], RULE_WINDOW_SAMPLE)
            sb = np.arange(b.breaks[0], b.breaks[-1], RULE_WINDOW_SAMPLE)
            pa, pb = a.point(sa), b.point(sb)
            width = self.params.relation_distance
            near = np.zeros(sa.size, bool)
            lo, hi = pb.min(axis=0) - width, pb.max(axis=0) + width
            box = np.flatnonzero(((pa >= lo) & (pa <= hi)).all(axis=1))
            for k in range(0, sb.size, 256):
                q = pb[k : k + 256]
                dx = pa[box, None, 0] - q[None, :, 0]
                dy = pa[box, None, 1] - q[None, :, 1]
                near[box] |= (dx * dx + dy * dy).min(axis=1) < width * width
            idx = np.flatnonzero(near)
            hit = (float(sa[idx[0]]), float(sa[idx[-1]])) if idx.size else (math.inf, -math.inf)
            self._corridors[key] = hit
        return hit

    def _their_motion(self, t: float, theirs: Trajectory, lo: float, n: int):
        """``_motion(theirs, lo + BARRIER_SAMPLE * arange(n))``, from a cache.

        The candidates of one vehicle (every retry, crossing speed and stop-and-wait
        alternative) check the same plans of the others, mostly from the same ``lo``
        (the other enters the shared areas first): their motions were the scheduler's
        largest cost in queues. The grid ``lo + BARRIER_SAMPLE * k`` of a shorter window
        is a prefix of a longer one's and every operation of :func:`_motion` is per
        sample, so a prefix of the cached arrays is the evaluation bit for bit; the one
        exception (the path's linear continuation past its ends is added only when some
        sample is beyond them) takes only a cached evaluation of the same length. The grid
        does not depend on ``t``: with ``incremental`` the entries of plans still current
        are kept across updates (those of replaced plans, and of a ``lo`` before ``t``,
        which no later check asks for while time goes forward, are dropped); without it
        the cache is the update's.
        """
        if self._motions_t != t:
            if self.incremental:
                current = {id(plan.trajectory) for plan in self._plans.values()}
                self._motions = {
                    key: hit
                    for key, hit in self._motions.items()
                    if key[0] in current and key[1] >= t
                }
            else:
                self._motions.clear()
            self._motions_t = t
        key = (id(theirs), lo)
        hit = self._motions.get(key)
        if hit is not None and (hit[1] == n or (hit[1] > n and hit[2])):
            _, _, _, p, v, e = hit
            return p[:n], v[:n], e[:n]
        times = lo + BARRIER_SAMPLE * np.arange(n)
        inside = False
        if self._kernels is not None:
            # the same operations compiled (planner.check_kernels), inside the path's ends
            _, sideslip = self._barrier_constants()
            path, profile = theirs.path, theirs.profile
            inside, p, e, speed, cross, norm = self._kernels.candidate_motion(
                times, profile.breaks, profile.coefficients, path.breaks, path.coefficients
            )
            if inside:
                cube = norm**3 if sideslip[2] else norm  # numpy's pow, as in the reference
                v, e = self._kernels.velocity_and_body(e, speed, cross, cube, sideslip)
        if not inside:
            s, speed, _ = theirs.profile.evaluate(times)  # _motion's operations, and s kept
            tangent = theirs.path.tangent(s)
            e = tangent / np.maximum(np.hypot(tangent[:, :1], tangent[:, 1:]), 1e-12)
            p, v = theirs.path.point(s), e * np.asarray(speed)[:, None]
            e = body_headings(theirs.path, s, e, speed, self.params.barrier)
            breaks = theirs.path.breaks
            inside = not np.any((s < breaks[0]) | (s > breaks[-1]))
        if hit is None or n > hit[1]:
            # the trajectory is held so that its id is not reused while the entry exists
            self._motions[key] = (theirs, n, inside, p, v, e)
        return p, v, e

    def _assemble(
        self,
        t: float,
        state: VehicleState,
        route: MovementRoute,
        order: int,
        revision: int,
        t_a: float,
        earliest: float,
        v_cross: float,
        approach: SpeedProfile | None,
        status: ProfileStatus,
    ) -> Plan:
        params = self.params
        start = route.entry - params.reference_to_front
        offsets, exit_offset = crossing_offsets(route, params, v_cross)
        tail = self._crossing_tail(route, t_a, v_cross)
        if approach is None:
            s_now = route.to_smooth(state.s)
            tail[0] = (exit_offset - (t - t_a), v_cross, 0.0)
            profile = pieces_to_profile(t, s_now, tail)
        else:
            profile = approach.then(pieces_to_profile(t_a, start, tail))
        occupancies = tuple(
            Occupancy(cid, t_a + e_k, t_a + x_k) for cid, (e_k, x_k) in sorted(offsets.items())
        )
        return Plan(
            vehicle_id=state.vehicle_id,
            movement_id=state.movement_id,
            order=order,
            revision=revision,
            planned_at=t,
            arrival_time=float(t_a),  # a numpy scalar does not encode on the bus
            crossing_speed=v_cross,
            exit_time=t_a + exit_offset,
            earliest_arrival=earliest,
            occupancies=occupancies,
            trajectory=Trajectory(route.path, profile),
            status=status,
        )
