"""Parameter value objects of the safety filter.

All are frozen dataclasses validated at construction; a bad value raises
:class:`~cbf.errors.FilterParameterError` naming the field, the value and what was
expected. ``cbf`` never imports ``tracker``: :meth:`InputBounds.from_limits` reads
the five attributes of any object that has them (the tracker's ``InputLimits``). The
two classes accept the same values (``tests/cosim/test_envelope.py`` checks it); a
scenario's ``[limits]`` table builds both, and either's rejection names ``limits.*``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from cbf._kernel_core import CONE_OPPOSING_TOL as _CONE_OPPOSING_TOL
from cbf._kernel_core import (
    F_AMAX,
    F_AMIN,
    F_BACKUP,
    F_BJERK,
    F_BRAKE,
    F_CONETOL,
    F_DMAX,
    F_DMIN,
    F_DRATE,
    F_GAMMA_U,
    F_JERK,
    F_KAPPA1,
    F_KAPPA2,
    F_LATK,
    F_OFFSET,
    F_RADIUS,
    F_SHARE,
    F_STEERCORR,
    F_VSTILL,
    F_WHEELBASE,
    F_WJERK,
    F_WSTEER,
    F_ZFLOOR,
    N_FILTER,
)
from cbf.errors import FilterParameterError

CROSSING_BARRIERS = ("h1", "backup")
BACKUP_ROWS = ("compiled", "python")

# The slots F_* of FilterParams.vector() are defined in cbf._kernel_core, next to
# the compiled code that reads them (numba freezes globals into cached code).


def _finite(obj: object, name: str) -> float:
    value = getattr(obj, name)
    if isinstance(value, bool) or not isinstance(value, int | float) or not math.isfinite(value):
        raise FilterParameterError(
            f"{type(obj).__name__}.{name} = {value!r}: expected a finite number"
        )
    return float(value)


def _positive(obj: object, *names: str) -> None:
    for name in names:
        if _finite(obj, name) <= 0.0:
            raise FilterParameterError(
                f"{type(obj).__name__}.{name} = {getattr(obj, name)!r}: expected a number > 0"
            )


@dataclass(frozen=True)
class InputBounds:
    """Bounds on the input u = (a, delta) and on its rate udot.

    Parameters
    ----------
    a_min, a_max : float
        Acceleration command bounds [m/s^2], ``a_min < 0 < a_max``.
    delta_max : float
        Steering angle bound [rad], ``|delta| <= delta_max``.
    delta_rate_max : float
        Steering rate bound [rad/s].
    jerk_max : float
        Bound on the rate of the acceleration command [m/s^3].
    """

    a_min: float = -6.0
    a_max: float = 3.0
    delta_max: float = 0.5
    delta_rate_max: float = 0.7
    jerk_max: float = 30.0

    def __post_init__(self) -> None:
        _positive(self, "a_max", "delta_max", "delta_rate_max", "jerk_max")
        if self.delta_max >= 0.5 * math.pi:
            raise FilterParameterError(
                f"InputBounds.delta_max = {self.delta_max!r}: expected a steering bound "
                f"< pi/2 = {0.5 * math.pi:.6g} rad (the curvature tan(delta) / L changes sign)"
            )
        if _finite(self, "a_min") >= 0.0:
            raise FilterParameterError(
                f"InputBounds.a_min = {self.a_min!r}: expected a number < 0 "
                "(braking is the safe action)"
            )

    @classmethod
    def from_limits(cls, limits: object) -> InputBounds:
        """Copy the five bounds from any object with the same attribute names.

        This is how the tracker's ``InputLimits`` is handed over without an import.
        """
        names = ("a_min", "a_max", "delta_max", "delta_rate_max", "jerk_max")
        try:
            values = {name: getattr(limits, name) for name in names}
        except AttributeError as exc:
            raise FilterParameterError(
                f"InputBounds.from_limits({limits!r}): missing attribute ({exc})"
            ) from exc
        return cls(**values)


@dataclass(frozen=True)
class FilterParams:
    """Tuning of the integral-CBF safety filter (see docs/safety_filter.md).

    Parameters
    ----------
    d_min : float
        Minimum distance between centres of gravity [m] (published spec: 5 m).
    margin : float
        Distance [m] added to ``d_min`` inside the barrier: absorbs the mismatch
        between the barrier model and the plant (tyre lag, low-speed blend).
    sensing_radius : float
        Neighbours farther than this [m] produce no row.
    braking_decel : float
        Closing deceleration A [m/s^2] the braking-aware barrier budgets for
        (must be below ``-bounds.a_min``: the difference is the margin for the
        jerk-limited brake ramp and model mismatch).
    kappa1 : float
        Class-K gain [1/s] of the velocity-level barrier h1 (lifts h1 to h2).
    kappa2 : float
        Class-K gain [1/s] of the integral-CBF condition on h2 (the QP row).
    gamma_input : float
        Class-K gain [1/s] of the input-limit barriers on a and delta; must be at
        most ``1 / dt_ctrl`` so one control step cannot overshoot a bound.
    weight_jerk : float
        Cost weight on the change of the acceleration rate [(s^3/m)^2].
    weight_steer_rate : float
        Cost weight on the change of the steering rate [(s/rad)^2].
    max_neighbours : int
        Fixed number K of spacing rows per vehicle; the K most critical neighbours
        (smallest h1) inside the sensing radius are kept, unused rows neutralised.
    responsibility : {"authority", "fixed"}
        Split of a pair's correction between two automated vehicles. "authority"
        (default): each takes the share its control authority gives in the joint
        minimum-norm correction of the pair row, ``rho_i = a_i / (a_i + a_j)`` with
        ``a = g W^-1 g^T`` (a vehicle that cannot influence the distance takes
        none); "fixed": each takes ``shared_responsibility``. A non-cooperative
        (SUMO-driven) neighbour always leaves the ego vehicle the full correction.
    shared_responsibility : float
        Share (0, 1] of each automated vehicle with ``responsibility="fixed"``.
    wheelbase : float
        Wheelbase L [m] of the kinematic curvature model ``kappa = tan(delta) / L``.
    design_closing_speed : float
        Largest closing speed [m/s] the sensing radius must cover: construction
        checks ``sensing_radius >= d_min + v^2 / (2 A)``.
    barrier_offset : float
        z0 [m] in ``sigma(z) = sqrt(2 A (z + z0)) - sqrt(2 A z0)``: gives the
        braking-aware term a finite slope at the boundary, so the jerk a row can
        demand stays bounded as r -> d_min.
    distance_floor : float
        Smallest ``r - d_min + z0`` [m] used inside the square root (keeps the
        rows finite once the spacing is already violated).
    bounds : InputBounds
        Input and input-rate bounds.
    standstill_speed : float
        v_still [m/s]: a vehicle at ``vx <= v_still`` with a braking command
        (``a < 0``) is standing, or in the last v_still of its stop. The barrier
        model gives it no acceleration and no authority (it cannot reverse), and
        the standstill rule applies (docs/safety_filter.md, section 6).
    steer_correction_max : float
        Largest steering-rate correction |v_delta| [rad/s] the filter may add to
        the tracker's rate (the input barrier on delta may still demand more).
        Spacing is kept by braking and accelerating; steering only trims, so the
        filter cannot steer a vehicle off its lane (docs/safety_filter.md, section 4).
    cone_heading_tol : float
        Heading tolerance [rad] (in [0, pi/2]) of the collision-cone barrier: a pair
        whose headings are parallel or antiparallel within it, and whose
        constant-velocity closest approach is >= d_min + margin, is constrained by
        the cone barrier instead of the braking-aware one when that is larger
        (passing traffic on parallel lanes does not brake). 0 disables the cone.
    lateral_kappa : float
        Class-K gain alpha [1/s] of the lateral-clearance barrier of a beside pair,
        ``psi1 = ydot + alpha (y - d_lat)``: a car may drift towards its neighbour at
        no more than alpha times its spare lateral gap (docs/safety_filter.md, section 3).
    crossing_barrier : {"h1", "backup"}
        Row of a crossing pair (headings neither parallel nor antiparallel within the cone
        gates). "h1" (default): the braking-aware chain, as for every pair. "backup": the
        backup-set barrier :func:`cbf.barriers.backup_barrier` on the later vehicle (the
        first gets none), row ``dh_b/dt + kappa1 h_b >= 0`` (docs/safety_filter.md,
        section 3, "The backup barrier of a crossing pair"). Off by default: measured, not
        shipped.
    backup_rows : {"compiled", "python"}
        Where the backup rows are placed (only with ``crossing_barrier = "backup"``):
        "compiled" (default) in the compiled row assembly
        (:func:`cbf._kernel_core.place_backup_rows`), so the fleet keeps its fused step;
        "python" after it, by the reference :func:`cbf.barriers.backup_rows` (the
        fleet then calls :meth:`cbf.SafetyFilter.filter` per substep). The same rows.
    """

    d_min: float = 5.0
    margin: float = 0.1
    sensing_radius: float = 120.0
    braking_decel: float = 4.0
    kappa1: float = 3.0
    kappa2: float = 15.0
    gamma_input: float = 10.0
    weight_jerk: float = 1.0
    weight_steer_rate: float = 1.0e4
    max_neighbours: int = 8
    responsibility: str = "authority"
    shared_responsibility: float = 0.5
    wheelbase: float = 2.8
    design_closing_speed: float = 30.0
    barrier_offset: float = 0.5
    distance_floor: float = 1.0e-3
    bounds: InputBounds = field(default_factory=InputBounds)
    standstill_speed: float = 0.1
    steer_correction_max: float = 0.05
    cone_heading_tol: float = 0.15
    lateral_kappa: float = 1.0
    crossing_barrier: str = "h1"
    backup_rows: str = "compiled"

    def __post_init__(self) -> None:
        _positive(
            self,
            "d_min",
            "sensing_radius",
            "braking_decel",
            "kappa1",
            "kappa2",
            "gamma_input",
            "weight_jerk",
            "weight_steer_rate",
            "shared_responsibility",
            "wheelbase",
            "design_closing_speed",
            "barrier_offset",
            "distance_floor",
            "lateral_kappa",
        )
        if _finite(self, "standstill_speed") < 0.0:
            raise FilterParameterError(
                f"FilterParams.standstill_speed = {self.standstill_speed!r}: expected a number >= 0"
            )
        if _finite(self, "steer_correction_max") < 0.0:
            raise FilterParameterError(
                f"FilterParams.steer_correction_max = {self.steer_correction_max!r}: "
                "expected a number >= 0"
            )
        if not 0.0 <= _finite(self, "cone_heading_tol") <= 0.5 * math.pi:
            raise FilterParameterError(
                f"FilterParams.cone_heading_tol = {self.cone_heading_tol!r}: expected a "
                "value in [0, pi/2]"
            )
        if _finite(self, "margin") < 0.0:
            raise FilterParameterError(
                f"FilterParams.margin = {self.margin!r}: expected a number >= 0"
            )
        if not isinstance(self.bounds, InputBounds):
            raise FilterParameterError(
                f"FilterParams.bounds = {self.bounds!r}: expected an InputBounds"
            )
        k = self.max_neighbours
        if isinstance(k, bool) or not isinstance(k, int) or k < 1:
            raise FilterParameterError(
                f"FilterParams.max_neighbours = {k!r}: expected an integer >= 1"
            )
        if self.responsibility not in ("authority", "fixed"):
            raise FilterParameterError(
                f"FilterParams.responsibility = {self.responsibility!r}: expected "
                "'authority' or 'fixed'"
            )
        if self.crossing_barrier not in CROSSING_BARRIERS:
            raise FilterParameterError(
                f"FilterParams.crossing_barrier = {self.crossing_barrier!r}: expected one of "
                f"{CROSSING_BARRIERS}"
            )
        if self.backup_rows not in BACKUP_ROWS:
            raise FilterParameterError(
                f"FilterParams.backup_rows = {self.backup_rows!r}: expected one of {BACKUP_ROWS}"
            )
        if self.shared_responsibility > 1.0:
            raise FilterParameterError(
                f"FilterParams.shared_responsibility = {self.shared_responsibility!r}: "
                "expected a value in (0, 1]"
            )
        if self.braking_decel >= -self.bounds.a_min:
            raise FilterParameterError(
                f"FilterParams.braking_decel = {self.braking_decel!r}: expected a value "
                f"< -bounds.a_min = {-self.bounds.a_min!r} (margin for the brake ramp)"
            )
        needed = self.d_min + self.design_closing_speed**2 / (2.0 * self.braking_decel)
        if self.sensing_radius < needed:
            raise FilterParameterError(
                f"FilterParams.sensing_radius = {self.sensing_radius!r}: expected >= "
                f"d_min + design_closing_speed^2 / (2 braking_decel) = {needed:.1f} m"
            )

    @property
    def cone_opposing_tol(self) -> float:
        """Heading gate [rad] of the cone for opposing pairs (a constant of the kernel)."""
        return _CONE_OPPOSING_TOL

    @property
    def backup_jerk(self) -> float:
        """J [m/s^3] of the backup manoeuvre's brake ramp: the rate the input box allows all
        the way down to ``-braking_decel``, ``min(jerk_max, gamma_input (-a_min -
        braking_decel))`` (20 m/s^3 as shipped: the box's ``-gamma (a - a_min)``)."""
        b = self.bounds
        return min(b.jerk_max, self.gamma_input * (-b.a_min - self.braking_decel))

    @property
    def n_rows(self) -> int:
        """Rows of every QP: K spacing rows plus four input-rate bounds."""
        return self.max_neighbours + 4

    def vector(self) -> np.ndarray:
        """Packed float64 vector for the compiled row assembly (slots ``F_*``)."""
        b = self.bounds
        v = np.empty(N_FILTER, dtype=np.float64)
        v[F_DMIN] = self.d_min + self.margin
        v[F_RADIUS] = self.sensing_radius
        v[F_BRAKE] = self.braking_decel
        v[F_KAPPA1] = self.kappa1
        v[F_KAPPA2] = self.kappa2
        v[F_GAMMA_U] = self.gamma_input
        v[F_SHARE] = self.shared_responsibility if self.responsibility == "fixed" else 0.0
        v[F_WHEELBASE] = self.wheelbase
        v[F_AMIN] = b.a_min
        v[F_AMAX] = b.a_max
        v[F_DMAX] = b.delta_max
        v[F_DRATE] = b.delta_rate_max
        v[F_JERK] = b.jerk_max
        v[F_ZFLOOR] = self.distance_floor
        v[F_WJERK] = self.weight_jerk
        v[F_WSTEER] = self.weight_steer_rate
        v[F_OFFSET] = self.barrier_offset
        v[F_VSTILL] = self.standstill_speed
        v[F_STEERCORR] = self.steer_correction_max
        v[F_CONETOL] = math.sin(self.cone_heading_tol)
        v[F_LATK] = self.lateral_kappa
        compiled = self.crossing_barrier == "backup" and self.backup_rows == "compiled"
        v[F_BACKUP] = 1.0 if compiled else 0.0
        v[F_BJERK] = self.backup_jerk
        return v

    def sqrt_weights(self) -> np.ndarray:
        """Square roots of the cost weights, shape (2,) [s^3/m, s/rad]."""
        return np.sqrt(np.array([self.weight_jerk, self.weight_steer_rate]))
