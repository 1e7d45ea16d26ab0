"""Speed profiles of the double integrator ``s'' = a`` along a path.

Energy-optimal profile (closed form). Minimising ``J = int_0^T a(t)^2 dt`` subject to
``s(0) = 0, v(0) = v0, s(T) = D, v(T) = v1`` gives (Pontryagin; the costate is
linear in time) a linear acceleration and a cubic position, with ``tau = t - t0``::

    s(tau) = v0 tau + c2 tau^2 + c3 tau^3
    c2 = (3 (D - v0 T) - (v1 - v0) T) / T^2
    c3 = ((v1 - v0) T - 2 (D - v0 T)) / T^3
    J  = 4 c2^2 T + 12 c2 c3 T^2 + 12 c3^2 T^3

With the terminal speed free (``a(T) = 0``): ``c3 = -(D - v0 T) / (2 T^3)``,
``c2 = -3 c3 T``. This is the profile of the decentralised intersection-crossing
literature (Malikopoulos, Cassandras and Zhang, Automatica 2018) without active
state/control constraints.

Bounds ``v in [0, v_max]`` and ``a in [a_min, a_max]`` are checked in closed form
(``a`` is linear, ``v`` quadratic). When the cubic violates them, a feasible
piecewise-constant-acceleration profile is used instead (ours): ramp to a cruise
speed, cruise, ramp to ``v1`` ("trapezoid"), or, when the vehicle must wait, cruise,
brake to a stop at or before a stop limit, wait, and go. Ramps use a fraction
(0.25, 0.5, then 1.0) of the acceleration bounds, gentlest first. The result
carries its status; infeasible is a status, not an exception.

A profile is stored as breakpoints ``t_k`` and per-piece cubic coefficients of
``s(t)`` (highest power first, local time ``t - t_k``). Outside its breakpoints it
is extrapolated at constant speed (the first piece's initial speed before,
the last piece's final speed after).
"""

from __future__ import annotations

import bisect
import enum
import functools
import itertools
import math
from dataclasses import dataclass

import numpy as np

from planner.errors import TrajectoryError
from planner.validation import require_finite, require_non_negative, require_positive

BOUND_TOL = 1e-6  # numerical slack on bound checks [m/s], [m/s^2]
TIME_TOL = 1e-9  # s: a ramp-cruise-ramp this close to the requested duration meets it
RAMP_FRACTIONS = (0.25, 0.5, 1.0)
CRAWL_SPEED = 1.0  # m/s: below this cruise speed the stop-and-wait profile is preferred
# m/s: a start speed at or below this counts as at rest, because a stopped plant reports
# speeds like 1e-21 m/s, at which a "cruise" to the stop would take forever
# (tests/planner/test_speed_profile.py::test_at_rest_with_a_stop_limit_just_ahead_waits_and_goes)
REST_SPEED = 1e-6


class ProfileStatus(enum.IntEnum):
    """Outcome of :func:`plan_profile`."""

    OPTIMAL = 0  # unconstrained energy-optimal cubic, within bounds
    FALLBACK = 1  # feasible piecewise-constant-acceleration profile
    INFEASIBLE = 2  # no profile of either family meets the boundary conditions in bounds
    HOLD = 3  # the scheduler's safe plan of an update over its budget: stop before the entry


@dataclass(frozen=True)
class Bounds:
    """Speed and acceleration bounds of a profile.

    Parameters
    ----------
    v_max : float
        Speed bound [m/s]; speeds are also >= 0.
    a_min, a_max : float
        Acceleration bounds [m/s^2], ``a_min < 0 < a_max``.
    """

    v_max: float
    a_min: float
    a_max: float

    def __post_init__(self) -> None:
        require_positive(self, "v_max", self.v_max, TrajectoryError)
        require_positive(self, "a_max", self.a_max, TrajectoryError)
        if require_finite(self, "a_min", self.a_min, TrajectoryError) >= 0.0:
            raise TrajectoryError(f"Bounds.a_min = {self.a_min!r}: expected a number < 0")


@dataclass(frozen=True)
class SpeedProfile:
    """Piecewise cubic ``s(t)`` [m] with constant-speed extrapolation.

    Parameters
    ----------
    breaks : ndarray, shape (m + 1,)
        Strictly increasing times [s].
    coefficients : ndarray, shape (4, m)
        ``s = c0 h^3 + c1 h^2 + c2 h + c3`` with ``h = t - breaks[i]`` [s].
    """

    breaks: np.ndarray
    coefficients: np.ndarray

    def __post_init__(self) -> None:
        breaks = np.array(self.breaks, dtype=np.float64)
        coefficients = np.array(self.coefficients, dtype=np.float64)
        # the array methods and ``breaks[1:] - breaks[:-1]`` (np.diff's operation) instead
        # of np.any / np.all / np.diff: the same tests without their wrappers' cost (a
        # slot search builds some ten profiles per candidate arrival)
        if breaks.ndim != 1 or breaks.size < 2 or (breaks[1:] - breaks[:-1] <= 0.0).any():
            raise TrajectoryError(
                f"SpeedProfile.breaks: shape {breaks.shape}: expected >= 2 increasing times"
            )
        if coefficients.shape != (4, breaks.size - 1):
            raise TrajectoryError(
                f"SpeedProfile.coefficients: shape {coefficients.shape}: "
                f"expected (4, {breaks.size - 1})"
            )
        if not (np.isfinite(breaks).all() and np.isfinite(coefficients).all()):
            raise TrajectoryError("SpeedProfile: expected finite breaks and coefficients")
        breaks.setflags(write=False)
        coefficients.setflags(write=False)
        object.__setattr__(self, "breaks", breaks)
        object.__setattr__(self, "coefficients", coefficients)

    @classmethod
    def _checked(cls, breaks: np.ndarray, coefficients: np.ndarray) -> SpeedProfile:
        """A profile of float64 arrays the caller has checked as ``__post_init__`` does."""
        breaks.setflags(write=False)
        coefficients.setflags(write=False)
        profile = object.__new__(cls)
        object.__setattr__(profile, "breaks", breaks)
        object.__setattr__(profile, "coefficients", coefficients)
        return profile

    @property
    def start(self) -> float:
        """First breakpoint [s]."""
        return float(self.breaks[0])

    @property
    def end(self) -> float:
        """Last breakpoint [s]."""
        return float(self.breaks[-1])

    def evaluate(self, t: np.ndarray | float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position [m], speed [m/s] and acceleration [m/s^2] at times ``t`` [s]."""
        times = np.asarray(t, dtype=np.float64)
        breaks = self.breaks
        # np.minimum / np.maximum instead of np.clip: same values, far less overhead on the
        # short arrays of the scheduler's spacing checks (its hot path in jams)
        inside = np.minimum(np.maximum(times, breaks[0]), breaks[-1])
        index = np.minimum(
            np.maximum(np.searchsorted(breaks, inside, side="right") - 1, 0), breaks.size - 2
        )
        h = inside - breaks[index]
        c3, c2, c1, c0 = self.coefficients[:, index]
        s = ((c3 * h + c2) * h + c1) * h + c0
        v = (3.0 * c3 * h + 2.0 * c2) * h + c1
        a = 6.0 * c3 * h + 2.0 * c2
        beyond = times - inside
        s = s + v * beyond
        a = np.where(beyond != 0.0, 0.0, a)
        return s, v, a

    def position(self, t: np.ndarray | float) -> np.ndarray:
        """Arc length ``s(t)`` [m]."""
        return self.evaluate(t)[0]

    def position_at(self, t: float) -> float:
        """``float(position(t))`` for one finite time ``t`` [s], in Python floats.

        :meth:`evaluate`'s operations in its order on binary64 scalars, so the same value
        bit for bit, at a fraction of numpy's cost on one value (the scheduler reads
        every plan's position at every update). The breaks and coefficients are copied
        to lists on the first call.
        """
        table = self.__dict__.get("_scalar")
        if table is None:
            table = (self.breaks.tolist(), *self.coefficients.tolist())
            object.__setattr__(self, "_scalar", table)
        breaks, c3s, c2s, c1s, c0s = table
        inside = min(max(t, breaks[0]), breaks[-1])
        index = min(max(bisect.bisect_right(breaks, inside) - 1, 0), len(breaks) - 2)
        h = inside - breaks[index]
        c3, c2, c1, c0 = c3s[index], c2s[index], c1s[index], c0s[index]
        s = ((c3 * h + c2) * h + c1) * h + c0
        v = (3.0 * c3 * h + 2.0 * c2) * h + c1
        return s + v * (t - inside)

    def speed(self, t: np.ndarray | float) -> np.ndarray:
        """Speed ``v(t)`` [m/s]."""
        return self.evaluate(t)[1]

    def time_at(self, s: float) -> float:
        """First time [s] at which the profile reaches arc length ``s`` [m] (``inf`` if never)."""
        grid = np.linspace(self.start, self.end, 64 * (self.breaks.size - 1) + 1)
        positions = self.position(grid)
        if s <= positions[0]:
            v0 = float(self.speed(self.start))
            return self.start - (positions[0] - s) / v0 if v0 > 0.0 else self.start
        if s > positions[-1]:
            v1 = float(self.speed(self.end))
            return self.end + (s - positions[-1]) / v1 if v1 > 0.0 else math.inf
        k = int(np.searchsorted(positions, s))
        low, high = grid[k - 1], grid[k]
        for _ in range(50):
            middle = 0.5 * (low + high)
            if self.position(middle) < s:
                low = middle
            else:
                high = middle
        return 0.5 * (low + high)

    def then(self, other: SpeedProfile) -> SpeedProfile:
        """Concatenate ``other`` (which must start at :attr:`end`)."""
        if abs(other.start - self.end) > 1e-9:
            raise TrajectoryError(
                f"SpeedProfile.then: other starts at {other.start!r} s: expected {self.end!r} s"
            )
        return SpeedProfile(
            np.concatenate((self.breaks, other.breaks[1:])),
            np.concatenate((self.coefficients, other.coefficients), axis=1),
        )


@dataclass(frozen=True)
class ProfileResult:
    """A planned profile and how it was obtained.

    Parameters
    ----------
    profile : SpeedProfile
        The profile (the best effort when infeasible).
    status : ProfileStatus
    cost : float
        ``int a^2 dt`` [m^2/s^3] over the planned interval.
    """

    profile: SpeedProfile
    status: ProfileStatus
    cost: float


def energy_optimal_coefficients(
    duration: float, distance: float, v0: float, v1: float | None
) -> tuple[float, float]:
    """Coefficients ``(c2, c3)`` of the energy-optimal cubic (module docstring).

    ``v1 = None`` frees the terminal speed (``a(T) = 0``).
    """
    T = duration
    excess = distance - v0 * T
    if v1 is None:
        c3 = -excess / (2.0 * T**3)
        return -3.0 * c3 * T, c3
    return (3.0 * excess - (v1 - v0) * T) / T**2, ((v1 - v0) * T - 2.0 * excess) / T**3


def cubic_cost(duration: float, c2: float, c3: float) -> float:
    """``int_0^T (2 c2 + 6 c3 t)^2 dt`` [m^2/s^3]."""
    T = duration
    return 4.0 * c2**2 * T + 12.0 * c2 * c3 * T**2 + 12.0 * c3**2 * T**3


def cubic_within_bounds(duration: float, v0: float, c2: float, c3: float, bounds: Bounds) -> bool:
    """Whether the cubic's speed and acceleration stay within ``bounds`` on ``[0, T]``."""
    T = duration
    accelerations = (2.0 * c2, 2.0 * c2 + 6.0 * c3 * T)
    if (
        min(accelerations) < bounds.a_min - BOUND_TOL
        or max(accelerations) > bounds.a_max + BOUND_TOL
    ):
        return False
    candidates = [0.0, T]
    if c3 != 0.0 and 0.0 < -c2 / (3.0 * c3) < T:
        candidates.append(-c2 / (3.0 * c3))
    speeds = [v0 + 2.0 * c2 * x + 3.0 * c3 * x * x for x in candidates]
    return min(speeds) >= -BOUND_TOL and max(speeds) <= bounds.v_max + BOUND_TOL


def pieces_to_profile(
    t0: float, s0: float, pieces: list[tuple[float, float, float]]
) -> SpeedProfile:
    """Profile from constant-acceleration pieces ``(duration [s], v_start [m/s], a [m/s^2])``."""
    pieces = [p for p in pieces if p[0] > 1e-9]
    if not pieces:
        raise TrajectoryError("pieces_to_profile: expected at least one piece of positive duration")
    breaks = [t0]
    coefficients = []
    s = s0
    for duration, v, a in pieces:
        coefficients.append((0.0, 0.5 * a, v, s))
        s += v * duration + 0.5 * a * duration**2
        breaks.append(breaks[-1] + duration)
    isfinite = math.isfinite
    if (
        all(isfinite(b) for b in breaks)
        and all(b < after for b, after in itertools.pairwise(breaks))
        and all(isfinite(c) for row in coefficients for c in row[1:])
    ):
        # what SpeedProfile's checks accept (finite breaks and coefficients, increasing
        # breaks: for finite floats after - b > 0 exactly when b < after), tested on the
        # Python floats: its arrays made directly, the same values and layout (the
        # transpose of a C-ordered table, as its copy of np.array(coefficients).T), without
        # its copies and numpy tests (a slot search makes some ten profiles per candidate)
        return SpeedProfile._checked(
            np.array(breaks, dtype=np.float64), np.array(coefficients, dtype=np.float64).T
        )
    return SpeedProfile(np.array(breaks), np.array(coefficients).T)


def _ramp(v_from: float, v_to: float, up: float, down: float) -> tuple[float, float, float]:
    """(duration, distance, acceleration) of a constant-acceleration ramp."""
    if v_to >= v_from:
        duration = (v_to - v_from) / up
        a = up
    else:
        duration = (v_from - v_to) / down
        a = -down
    return duration, 0.5 * (v_from + v_to) * duration, a


@functools.lru_cache(maxsize=16)
def _cruise_grid(v_max: float) -> np.ndarray:
    """The cruise speeds [m/s] :func:`_trapezoid` scans (read-only: kept per ``v_max``)."""
    grid = np.linspace(CRAWL_SPEED, v_max, 400)
    grid.setflags(write=False)
    return grid


def _trapezoid(
    distance: float, duration: float, v0: float, v1: float, up: float, down: float, v_max: float
) -> list[tuple[float, float, float]] | None:
    """Ramp-cruise-ramp meeting (distance, duration) with the cheapest cruise speed, or None."""
    grid = _cruise_grid(v_max)
    best: tuple[float, list[tuple[float, float, float]]] | None = None

    def total_time(vm: float) -> tuple[float, list[tuple[float, float, float]]] | None:
        t1, d1, a1 = _ramp(v0, vm, up, down)
        t3, d3, a3 = _ramp(vm, v1, up, down)
        cruise = distance - d1 - d3
        if cruise < -1e-9:
            return None
        return t1 + t3 + max(cruise, 0.0) / vm, [
            (t1, v0, a1),
            (max(cruise, 0.0) / vm, vm, 0.0),
            (t3, vm, a3),
        ]

    # the 400 grid speeds at once (same arithmetic as total_time, vectorised: this
    # scan was the scheduler's largest cost in jams); bisection on the brackets below
    def ramp_arrays(v_from, v_to):
        rising = v_to >= v_from
        span = np.where(rising, (v_to - v_from) / up, (v_from - v_to) / down)
        return span, 0.5 * (v_from + v_to) * span

    t1s, d1s = ramp_arrays(v0, grid)
    t3s, d3s = ramp_arrays(grid, v1)
    cruises = distance - d1s - d3s
    valid = cruises >= -1e-9
    totals = t1s + t3s + np.maximum(cruises, 0.0) / grid
    # within TIME_TOL of the duration counts as a root: the scheduler's first candidate
    # is the earliest arrival itself, and ``t_a - t`` recomputed from the clock can come
    # out an ulp short of this total (no bracket, a 0.5 s retry for nobody in the way;
    # test_speed_profile.py::test_the_earliest_arrival_is_feasible_at_any_clock)
    sign = totals - duration
    sign[np.abs(sign) <= TIME_TOL] = 0.0
    brackets = np.flatnonzero(valid[:-1] & valid[1:] & (sign[:-1] * sign[1:] <= 0.0))
    for k in brackets:
        left = (float(totals[k]),)
        low, high = grid[k], grid[k + 1]
        for _ in range(60):
            middle = 0.5 * (low + high)
            found = total_time(middle)
            if found is None:
                break
            if (found[0] - duration) * (left[0] - duration) > 0.0:
                low = middle
            else:
                high = middle
        found = total_time(0.5 * (low + high))
        if found is None or abs(found[0] - duration) > 1e-6:
            continue
        cost = sum(piece[0] * piece[2] ** 2 for piece in found[1])
        if best is None or cost < best[0]:
            best = (cost, found[1])
    return None if best is None else best[1]


# a pure function of its five floats, and the same for every candidate arrival of a search
# (the stop-and-wait alternatives differ in their wait only): its 60-step bisection was a
# tenth of a slot search, so its results are kept (immutable tuples)
@functools.lru_cache(maxsize=4096)
def _fastest_go(distance: float, v1: float, up: float, down: float, v_max: float):
    """From standstill, the quickest ramp-cruise-ramp to (distance, v1): (duration, pieces)."""
    low, high = 0.0, v_max
    for _ in range(60):
        vm = 0.5 * (low + high)
        t1, d1, _ = _ramp(0.0, vm, up, down)
        t3, d3, _ = _ramp(vm, v1, up, down)
        # with tolerance: _stop_and_go asks for exactly the ramp to v1's distance, which
        # rounding put 1e-14 m short at every vm (None, and plan_profile INFEASIBLE for
        # T = 64 s, D = 100 m, v0 = 13 m/s, v1 = 8.09 m/s; hypothesis found it)
        if d1 + d3 <= distance + 1e-9:
            low = vm
        else:
            high = vm
    vm = low
    if vm <= 0.0:
        return None
    t1, d1, a1 = _ramp(0.0, vm, up, down)
    t3, d3, a3 = _ramp(vm, v1, up, down)
    if d1 + d3 > distance + 1e-6:
        return None
    cruise = max(distance - d1 - d3, 0.0)
    return t1 + cruise / vm + t3, ((t1, 0.0, a1), (cruise / vm, vm, 0.0), (t3, vm, a3))


def _stop_and_go(
    distance: float,
    duration: float,
    v0: float,
    v1: float,
    up: float,
    down: float,
    v_max: float,
    stop_limit: float,
) -> list[tuple[float, float, float]] | None:
    """Cruise at v0, brake to a stop at or before ``stop_limit``, wait, go. None if impossible."""
    t_brake, d_brake, _ = _ramp(v0, 0.0, up, down)
    _, d_go_min, _ = _ramp(0.0, v1, up, down)
    stop_at = min(distance - d_go_min, stop_limit)
    if stop_at < d_brake - 1e-9 or v0 <= REST_SPEED:
        stop_at = d_brake  # brake now (or, already stopped, wait here)
    pre = stop_at - d_brake
    go = _fastest_go(distance - stop_at, v1, up, down, v_max)
    if go is None:
        return None
    t_pre = pre / v0 if pre > 1e-9 else 0.0
    wait = duration - t_pre - t_brake - go[0]
    if wait < -1e-9:
        return None
    return [(t_pre, v0, 0.0), (t_brake, v0, -down), (max(wait, 0.0), 0.0, 0.0), *go[1]]


def plan_profile(
    t0: float,
    s0: float,
    v0: float,
    t1: float,
    s1: float,
    v1: float,
    bounds: Bounds,
    stop_limit: float = math.inf,
) -> ProfileResult:
    """Profile from ``(t0, s0, v0)`` to ``(t1, s1, v1)`` within ``bounds``.

    Parameters
    ----------
    t0, t1 : float
        Start and arrival times [s], ``t1 > t0``.
    s0, s1 : float
        Start and arrival arc lengths [m], ``s1 >= s0``.
    v0, v1 : float
        Start and arrival speeds [m/s].
    bounds : Bounds
    stop_limit : float
        Arc length [m] the vehicle may not pass while stopped (queue position); used
        by the stop-and-wait fallback only.

    Returns
    -------
    ProfileResult
        Energy-optimal cubic when within bounds, else the gentlest feasible fallback,
        else an infeasible status with the unconstrained cubic as best effort.
    """
    for name, value in (("t0", t0), ("t1", t1), ("s0", s0), ("s1", s1)):
        require_finite(ProfileResult, name, value, TrajectoryError)
    require_non_negative(ProfileResult, "v0", v0, TrajectoryError)
    require_non_negative(ProfileResult, "v1", v1, TrajectoryError)
    duration, distance = t1 - t0, s1 - s0
    if duration <= 0.0 or distance < 0.0:
        raise TrajectoryError(
            f"plan_profile: duration = {duration!r} s, distance = {distance!r} m: "
            "expected duration > 0 and distance >= 0"
        )
    c2, c3 = energy_optimal_coefficients(duration, distance, v0, v1)
    cubic = SpeedProfile(np.array([t0, t1]), np.array([[c3], [c2], [v0], [s0]]))
    if cubic_within_bounds(duration, v0, c2, c3, bounds):
        return ProfileResult(cubic, ProfileStatus.OPTIMAL, cubic_cost(duration, c2, c3))
    limit = stop_limit - s0
    for fraction in RAMP_FRACTIONS:
        up, down = fraction * bounds.a_max, -fraction * bounds.a_min
        pieces = _trapezoid(distance, duration, v0, v1, up, down, bounds.v_max)
        if pieces is None:
            pieces = _stop_and_go(distance, duration, v0, v1, up, down, bounds.v_max, limit)
        if pieces is not None:
            profile = pieces_to_profile(t0, s0, pieces)
            cost = sum(p[0] * p[2] ** 2 for p in pieces)
            return ProfileResult(profile, ProfileStatus.FALLBACK, cost)
    return ProfileResult(cubic, ProfileStatus.INFEASIBLE, cubic_cost(duration, c2, c3))


def stop_and_go_profiles(
    t0: float,
    s0: float,
    v0: float,
    t1: float,
    s1: float,
    v1: float,
    bounds: Bounds,
    stop_limit: float,
):
    """Stop-and-wait profiles to ``(t1, s1, v1)`` that stop at or before ``stop_limit`` [m].

    Yields a :class:`ProfileResult` (status FALLBACK) per ramp fraction (gentlest first)
    for which the cruise-brake-wait-go profile exists. The scheduler uses them when the
    profile of :func:`plan_profile` would run into a leader (the ramp-cruise-ramp
    fallback is tried before the stop and ignores the stop limit): waiting behind the
    leader's stop and going as late as possible keeps behind it.
    """
    if t1 <= t0 or s1 < s0 or not math.isfinite(stop_limit):
        return
    for fraction in RAMP_FRACTIONS[1:]:
        up, down = fraction * bounds.a_max, -fraction * bounds.a_min
        pieces = _stop_and_go(s1 - s0, t1 - t0, v0, v1, up, down, bounds.v_max, stop_limit - s0)
        if pieces is not None:
            cost = sum(p[0] * p[2] ** 2 for p in pieces)
            yield ProfileResult(pieces_to_profile(t0, s0, pieces), ProfileStatus.FALLBACK, cost)


def earliest_arrival(distance: float, v0: float, v1: float, bounds: Bounds) -> float:
    """Shortest time [s] to cover ``distance`` [m] from ``v0`` arriving at ``v1`` within bounds.

    Bang-cruise-bang at the full bounds; ``inf`` when ``v1`` cannot be reached
    within the distance.
    """
    up, down = bounds.a_max, -bounds.a_min
    low, high = max(v0, v1), bounds.v_max
    if _ramp(v0, v1, up, down)[1] > distance + 1e-9 and abs(v0 - v1) > 1e-12:
        # cannot change speed within the distance
        return math.inf
    low = min(low, high)
    for _ in range(60):
        vm = 0.5 * (low + high)
        if _ramp(v0, vm, up, down)[1] + _ramp(vm, v1, up, down)[1] <= distance:
            low = vm
        else:
            high = vm
    vm = low
    t1, d1, _ = _ramp(v0, vm, up, down)
    t3, d3, _ = _ramp(vm, v1, up, down)
    cruise = max(distance - d1 - d3, 0.0)
    return t1 + t3 + (cruise / vm if vm > 0.0 else (0.0 if cruise == 0.0 else math.inf))
