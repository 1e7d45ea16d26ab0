"""Reservations (occupancy windows) and the forbidden-arrival-time algebra of the scheduler.

A vehicle crossing the junction at constant speed ``v_c`` after its front reaches
the junction entry at time ``t_a`` occupies conflict area ``k`` (interval
``[c_in, c_out]`` on its path, footprint length ``L``) during::

    [t_a + e_k, t_a + x_k],   e_k = (c_in - entry) / v_c,   x_k = (c_out - entry + L) / v_c

and its rear leaves the junction exit at ``t_a + X``, ``X = (exit - entry + L) / v_c``.
With a reserved window ``[R_in, R_out]`` of a conflicting vehicle on the same area
and clearance ``c``, the arrival times ``t_a`` in the open interval
``(R_in - c - x_k, R_out + c - e_k)`` are forbidden. Shared outgoing lanes forbid
exit-time gaps below the headway plus a catch-up term (see :func:`catch_up_time`), and so
do exit lanes closer than the relation rule's corridor (``MovementRoute.parallel_exits``);
a leader on the same incoming lane gives a lower bound on ``t_a``, and so does a leader on
a parallel lane closer than that corridor (``MovementRoute.parallel``, a narrow lane: it
cannot be overtaken without passing it too close). Lanes of ordinary width are beside
each other and give neither.

SUMO-driven vehicles (ours, conservative): from the observed ``(s, v)`` at time
``t``, the earliest entry into an area assumes full acceleration ``human_a_max`` up
to ``human_v_max`` (or on at ``v`` when it is faster already); the latest exit assumes
an average speed of ``max(human_v_floor, v / 2)`` over the remaining distance. The
windows are recomputed at every observation.
"""

from __future__ import annotations

import bisect
import math
from dataclasses import dataclass, field, replace

from planner.parameters import PlannerParams
from planner.routes import MovementRoute
from planner.speed_profile import SpeedProfile

HUMAN_SPEED_FRACTION = 0.5  # latest-exit average speed as a fraction of the observed speed


@dataclass(frozen=True)
class Slot:
    """Reserved occupancy of one vehicle (automated plan or SUMO-driven window).

    Times [s]; ``arrival`` and ``exit_time`` are ``(earliest, latest)`` pairs, equal
    for an automated vehicle's plan.
    """

    vehicle_id: str
    incoming: str
    outgoing: str
    s: float
    v_cross: float
    arrival: tuple[float, float]
    exit_time: tuple[float, float]
    occupancies: dict[str, tuple[float, float]] = field(default_factory=dict)
    profile: SpeedProfile | None = None
    human: bool = False


def gap_time(params: PlannerParams, v_lead: float, v_follow: float) -> float:
    """Time gap [s] between consecutive vehicles at a lane point passed at these speeds [m/s]."""
    return params.headway_time + (params.vehicle_length + params.standstill_gap) / max(
        min(v_lead, v_follow), 0.5
    )


def catch_up_time(params: PlannerParams, v_out: float, v_first: float, v_second: float) -> float:
    """Extra exit-time gap [s] so a faster follower does not close in during the exit ramps.

    A vehicle leaving at ``v < v_out`` and ramping at ``exit_accel`` loses
    ``tau(v) = (v_out - v)^2 / (2 exit_accel v_out)`` seconds on a vehicle cruising at
    ``v_out``; the follower gains ``tau(v_first) - tau(v_second)`` on the leader.
    """

    def lost(v: float) -> float:
        return (v_out - v) ** 2 / (2.0 * params.exit_accel * v_out) if v < v_out else 0.0

    return max(0.0, lost(v_first) - lost(v_second))


def crossing_offsets(route: MovementRoute, params: PlannerParams, v_cross: float):
    """Occupancy offsets ``{conflict: (e_k, x_k)}`` and exit offset ``X`` [s] at ``v_cross``."""
    length = params.vehicle_length
    offsets = {
        cid: ((c_in - route.entry) / v_cross, (c_out - route.entry + length) / v_cross)
        for cid, (c_in, c_out) in route.conflicts.items()
    }
    return offsets, (route.exit - route.entry + length) / v_cross


def _earliest_time(distance: float, v: float, a: float, v_top: float) -> float:
    """Time [s] to cover ``distance`` [m] from speed ``v`` accelerating at ``a`` up to ``v_top``."""
    if distance <= 0.0:
        return 0.0
    v = min(v, v_top)
    ramp_time = (v_top - v) / a
    ramp_distance = v * ramp_time + 0.5 * a * ramp_time**2
    if distance <= ramp_distance:
        return (-v + math.sqrt(v * v + 2.0 * a * distance)) / a
    return ramp_time + (distance - ramp_distance) / v_top


def human_slot(
    vehicle_id: str,
    route: MovementRoute,
    params: PlannerParams,
    t: float,
    s: float,
    v: float,
    released: tuple[float, float] | None = None,
) -> Slot | None:
    """Conservative slot of a SUMO-driven vehicle at smooth arc length ``s`` [m], speed ``v``.

    ``released``: ``(earliest, latest)`` time [s] at which its front can reach the
    junction entry because of the vehicle ahead of it on its lane (see
    :func:`queue_release`); None when nothing is ahead. None once its rear has left the
    junction exit.
    """
    front, back = params.reference_to_front, params.reference_to_rear
    if s - back > route.exit:
        return None
    slow = max(params.human_v_floor, HUMAN_SPEED_FRACTION * v)
    at_entry = route.entry - front

    # a car already faster than human_v_max (SUMO's speedFactor) is not assumed to slow down
    v_top = max(params.human_v_max, v)

    def window(start: float, end: float) -> tuple[float, float]:
        early = t + _earliest_time(start - s, v, params.human_a_max, v_top)
        late = t + max(end - s, 0.0) / slow
        if released is not None and s < at_entry:
            # queued: it reaches the entry no earlier than its leader lets it, then goes
            # on at most at human_v_max (earliest) and on average at ``slow`` (latest)
            early = max(early, released[0] + max(start - at_entry, 0.0) / params.human_v_max)
            late = max(late, released[1] + max(end - at_entry, 0.0) / slow)
        return early, max(late, early)

    occupancies = {}
    for cid, (c_in, c_out) in route.conflicts.items():
        if s - back <= c_out:
            occupancies[cid] = window(c_in - front, c_out + back)
    return Slot(
        vehicle_id=vehicle_id,
        incoming=route.movement.incoming.id,
        outgoing=route.movement.outgoing.id,
        s=s,
        v_cross=min(route.v_cross, max(v, params.human_v_floor)),
        arrival=window(route.entry - front, route.entry - front),
        exit_time=window(route.exit + back, route.exit + back),
        occupancies=occupancies,
        human=True,
    )


def queue_release(
    params: PlannerParams, arrival: tuple[float, float], v_fast: float, v_slow: float
) -> tuple[float, float]:
    """``(earliest, latest)`` time [s] at which a follower on the leader's lane can reach the entry.

    ``arrival``: the leader's ``(earliest, latest)`` arrival (front at the junction
    entry) [s]; the follower's front gets there once the leader's rear has passed, at
    the leader's speed ``v_fast`` (earliest) or ``v_slow`` (latest) [m/s]. Without it a
    SUMO-driven vehicle queued behind a planned automated one gets windows from "full
    acceleration from now" that the queue makes impossible and that move on with time:
    a circular wait between approaches
    (``tests/planner/test_humans.py::test_a_queued_human_is_expected_after_its_automated_leader``).
    """
    length = params.vehicle_length
    return (
        arrival[0] + length / max(v_fast, 0.5),
        arrival[1] + length / max(v_slow, 0.5),
    )


def padded(slot: Slot, pad: float) -> Slot:
    """``slot`` with every latest time (occupancy ends, latest arrival and exit) ``pad`` [s] later.

    The scheduler plans against padded SUMO-driven windows and re-checks against the plain
    ones: a human window moves with the observation (a stopped vehicle's latest exit moves
    0.1 s per 0.1 s step), so a plan made against the plain window would be violated at the
    next step and re-planned at every step; with the pad it holds for ``pad`` seconds of
    such drift (``test_a_stopped_human_does_not_force_a_replan_at_every_step``).
    """
    return replace(
        slot,
        arrival=(slot.arrival[0], slot.arrival[1] + pad),
        exit_time=(slot.exit_time[0], slot.exit_time[1] + pad),
        occupancies={cid: (a, b + pad) for cid, (a, b) in slot.occupancies.items()},
    )


def forbidden_arrivals(
    route: MovementRoute,
    params: PlannerParams,
    v_cross: float,
    s: float,
    others: list[Slot],
    offsets: tuple[dict[str, tuple[float, float]], float] | None = None,
) -> tuple[float, list[tuple[float, float]]]:
    """Lower bound on ``t_a`` [s] and the forbidden open intervals of ``t_a`` [s].

    Parameters
    ----------
    route : MovementRoute
        The candidate's movement.
    v_cross : float
        The candidate's crossing speed [m/s].
    s : float
        The candidate's current smooth arc length [m] (to tell leaders on its lane).
    others : list of Slot
        Reservations to respect.
    offsets : optional
        ``crossing_offsets(route, params, v_cross)``, when the caller has it (the
        scheduler's pair checks call this once per pair).
    """
    by_area, exit_offset = crossing_offsets(route, params, v_cross) if offsets is None else offsets
    offset_items = list(by_area.items())
    clearance = params.clearance_time
    incoming, outgoing = route.movement.incoming.id, route.movement.outgoing.id
    lower = -math.inf
    intervals: list[tuple[float, float]] = []
    append = intervals.append
    for other in others:
        if other.human and other.incoming == incoming and other.s < s:
            # a SUMO-driven vehicle behind the candidate on its lane follows it (SUMO's car
            # following) and cannot reach the junction first; its windows, which assume
            # "full acceleration from now", would make the candidate wait for the vehicle
            # queued behind it: a circular wait (tests/planner/test_humans.py)
            continue
        occupied = other.occupancies
        if occupied and not params.follower_areas and same_path_leader(route, other, s):
            occupied = {}  # the headway and the exit gap below separate the pair
        if occupied:  # in the offsets' order (the scheduler's hot loop in queues)
            for cid, (e_k, x_k) in offset_items:
                window = occupied.get(cid)
                if window is not None:
                    append((window[0] - clearance - x_k, window[1] + clearance - e_k))
        if other.incoming == incoming and other.s > s:
            lower = max(lower, other.arrival[1] + gap_time(params, other.v_cross, v_cross))
        elif other.s > s and other.incoming in route.parallel:
            # a leader on a parallel lane closer than the rule's corridor (a narrow lane)
            # follows the candidate's lane: not overtaken, abreast it would be too close
            lower = max(
                lower, other.arrival[1] + route.parallel[other.incoming] / max(other.v_cross, 0.5)
            )
        # the exit gap holds between vehicles leaving on the same lane, or on exit lanes
        # closer than the rule's corridor; on lanes 3.2 m apart they leave side by side
        if other.outgoing == outgoing or other.outgoing in route.parallel_exits:
            after = gap_time(params, other.v_cross, v_cross) + catch_up_time(
                params, route.v_exit, other.v_cross, v_cross
            )
            before = gap_time(params, v_cross, other.v_cross) + catch_up_time(
                params, route.v_exit, v_cross, other.v_cross
            )
            intervals.append(
                (
                    other.exit_time[0] - before - exit_offset,
                    other.exit_time[1] + after - exit_offset,
                )
            )
    return lower, intervals


def same_path_leader(route: MovementRoute, other: Slot, s: float) -> bool:
    """Whether ``other`` is an automated vehicle ahead of the candidate (arc length ``s``)
    on the candidate's own movement: the same incoming and outgoing lane, so one path.

    Such a pair is kept apart by the headway lower bound at the entry and the exit gap
    (:func:`forbidden_arrivals`), both ``gap_time`` or more: through the junction both
    cross at constant speed, so the time between their passages of a point of the path is
    linear along it and at least the smaller of the two end gaps at every point, a centre
    distance of at least ``headway_time * v + vehicle_length + standstill_gap`` (7.3 m at
    the scenarios' settings, above the filter's 5.1 m).
    """
    return (
        not other.human
        and other.s > s
        and other.incoming == route.movement.incoming.id
        and other.outgoing == route.movement.outgoing.id
    )


def earliest_allowed(lower: float, intervals: list[tuple[float, float]]) -> float:
    """Smallest time >= ``lower`` outside every open interval."""
    candidate = lower
    ordered = sorted(intervals)
    moved = True
    while moved:
        moved = False
        for low, high in ordered:
            if low < candidate < high:
                candidate = high
                moved = True
    return candidate


class ForbiddenSet:
    """The union of forbidden open intervals, merged and sorted once, for many look-ups.

    :func:`earliest_allowed` sorts the intervals and sweeps them until the candidate stops
    moving, at every call: the slot search calls it once per candidate arrival with the
    same intervals, and in queues (dozens of intervals, up to ``MAX_RETRIES`` candidates
    per crossing speed) the sweep is quadratic in the intervals at every candidate. Here
    the intervals are merged once into
    disjoint open components ``(low, high)`` (two intervals that overlap, ``low_2 <
    high_1``, are one component; touching ones, ``low_2 == high_1``, leave their common
    end allowed), and :meth:`earliest` is a bisection.

    Same value as :func:`earliest_allowed` bit for bit: both return the smallest
    ``x >= lower`` outside every interval. The sweep only jumps from a forbidden
    candidate to the ``high`` of an interval containing it, so it skips no allowed time,
    and it stops on an allowed one; a component's ``high`` is the largest ``high`` of its
    intervals and is allowed (the next component starts at or after it). So both land on
    the same input float, or return ``lower`` itself when it is allowed
    (``tests/planner/test_slot_bound.py`` compares the two on random interval sets).
    """

    __slots__ = ("highs", "lows")

    def __init__(self, intervals: list[tuple[float, float]]) -> None:
        lows: list[float] = []
        highs: list[float] = []
        for low, high in sorted(intervals):
            if not low < high:
                continue  # empty: contains no time
            if highs and low < highs[-1]:
                highs[-1] = max(highs[-1], high)
                continue
            lows.append(low)
            highs.append(high)
        self.lows = lows
        self.highs = highs

    def earliest(self, lower: float) -> float:
        """Smallest time >= ``lower`` outside every interval (``earliest_allowed``)."""
        k = bisect.bisect_left(self.lows, lower) - 1  # the last component with low < lower
        if k >= 0 and lower < self.highs[k]:
            return self.highs[k]
        return lower


def is_allowed(
    t_a: float, lower: float, intervals: list[tuple[float, float]], tol: float = 1e-6
) -> bool:
    """Whether ``t_a`` respects the lower bound and lies outside the forbidden intervals."""
    if t_a < lower - tol:
        return False
    return not any(low + tol < t_a < high - tol for low, high in intervals)
