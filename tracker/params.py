"""Parameter value objects of the tracker: vehicle, input limits, NR flow tuning.

All are frozen dataclasses validated at construction; a bad value raises
:class:`~tracker.errors.ParameterError` naming the field, the value and what was
expected. Variants are data: a mismatched predictor is ``plant.scaled(mass=2.0)``,
not a subclass. The compiled kernel takes the packed vectors from ``vector()``;
the index constants below name their slots.
"""

from __future__ import annotations

import enum
import math
from dataclasses import dataclass, fields, replace

import numpy as np

from tracker.errors import ParameterError

# Slots of BicycleParams.vector()
P_M, P_IZ, P_LF, P_LR, P_CF, P_CR, P_VLO, P_VHI, P_TAU = range(9)
N_PLANT = 9
# Slots of InputLimits.vector()
L_AMIN, L_AMAX, L_DMAX, L_DRATE, L_JERK = range(5)
N_LIMITS = 5
# Slots of TrackerParams.vector()
(
    T_ALPHA,
    T_HORIZON,
    T_STEP,
    T_SIGMA,
    T_LAMBDA,
    T_ASCALE,
    T_DSCALE,
    T_STEER_TAU,
    T_HOLD_ACCEL,
    T_HOLD_TAU,
    T_HOLD_SPEED,
) = range(11)
N_TRACKER = 11

# Standstill anti-windup of the rate law (docs/tracker.md, "Standstill"). Fixed design
# constants, not TrackerParams fields (a field would be a required key of every
# scenario file); they travel in TrackerParams.vector() so the kernel reads them there.
STEER_HOLD_TAU_S = 0.5  # s, time constant of the steering regulator delta -> 0 at rest
HOLD_ACCEL_MPS2 = -0.5  # m/s^2, acceleration input held at standstill (any a <= 0 holds)
HOLD_TAU_S = 0.5  # s, time constant with which a wound brake relaxes to HOLD_ACCEL_MPS2
HOLD_SPEED_MPS = 0.2  # m/s, below this speed the brake hold blends in


def _positive(obj: object, *names: str) -> None:
    for name in names:
        value = getattr(obj, name)
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise ParameterError(
                f"{type(obj).__name__}.{name} = {value!r}: expected a finite number > 0"
            )


@dataclass(frozen=True)
class BicycleParams:
    """Dynamic bicycle with linear tyres (Rajamani ch. 2), SI units.

    Parameters
    ----------
    m : float
        Mass [kg].
    Iz : float
        Yaw inertia about the centre of gravity [kg m^2].
    lf, lr : float
        Distance from the centre of gravity to the front / rear axle [m].
    Cf, Cr : float
        Cornering stiffness of the front / rear axle [N/rad].
    length, width : float
        Footprint of the body [m] (used by safety checks, not by the dynamics).
    v_blend_low, v_blend_high : float
        Low-speed blend [m/s]: below ``v_blend_low`` the lateral dynamics are the
        kinematic bicycle's, above ``v_blend_high`` the dynamic bicycle's, and in
        between a C1 smoothstep mixes the two derivative vectors.
    tau_kin : float
        Time constant [s] with which ``vy`` and ``omega`` relax to their
        kinematic-bicycle values in the low-speed regime.
    """

    m: float = 1500.0
    Iz: float = 2500.0
    lf: float = 1.2
    lr: float = 1.6
    Cf: float = 8.0e4
    Cr: float = 8.0e4
    length: float = 4.8
    width: float = 1.8
    v_blend_low: float = 1.0
    v_blend_high: float = 2.0
    tau_kin: float = 0.05

    def __post_init__(self) -> None:
        _positive(self, *(f.name for f in fields(self)))
        if self.v_blend_high <= self.v_blend_low:
            raise ParameterError(
                f"BicycleParams.v_blend_high = {self.v_blend_high!r}: expected a value "
                f"> v_blend_low = {self.v_blend_low!r}"
            )

    @property
    def wheelbase(self) -> float:
        """Wheelbase ``lf + lr`` [m]."""
        return self.lf + self.lr

    def scaled(self, *, mass: float = 1.0, inertia: float | None = None) -> BicycleParams:
        """Return a copy with mass (and by default yaw inertia) multiplied by ``mass``.

        This is how a predictor with a wrong mass is configured
        (``plant.scaled(mass=2.0)`` is "predictor mass 100 % off").
        """
        k_iz = mass if inertia is None else inertia
        return replace(self, m=self.m * mass, Iz=self.Iz * k_iz)

    def vector(self) -> np.ndarray:
        """Packed float64 vector for the compiled kernel (slots ``P_*``)."""
        return np.array(
            [
                self.m,
                self.Iz,
                self.lf,
                self.lr,
                self.Cf,
                self.Cr,
                self.v_blend_low,
                self.v_blend_high,
                self.tau_kin,
            ],
            dtype=np.float64,
        )


@dataclass(frozen=True)
class InputLimits:
    """Bounds on the input u = (a, delta) and on its rate.

    Parameters
    ----------
    a_min, a_max : float
        Longitudinal acceleration bounds [m/s^2], ``a_min < 0 < a_max``.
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
            raise ParameterError(
                f"InputLimits.delta_max = {self.delta_max!r}: expected a steering bound "
                f"< pi/2 = {0.5 * math.pi:.6g} rad (tan(delta) changes sign beyond it)"
            )
        if not (math.isfinite(self.a_min) and self.a_min < 0.0):
            raise ParameterError(
                f"InputLimits.a_min = {self.a_min!r}: expected a finite number < 0 "
                "(the vehicle must be able to brake)"
            )

    def vector(self) -> np.ndarray:
        """Packed float64 vector for the compiled kernel (slots ``L_*``)."""
        return np.array(
            [self.a_min, self.a_max, self.delta_max, self.delta_rate_max, self.jerk_max],
            dtype=np.float64,
        )


class Law(enum.IntEnum):
    """Which member of the NR flow family drives the input (see docs/tracker.md)."""

    BASIC = 0
    COMPENSATED = 1
    STATIC = 2


class Sensitivity(enum.IntEnum):
    """How dg/du is computed along the prediction."""

    FULL = 0  # A, B re-evaluated along the predicted trajectory xi(s)
    FROZEN = 1  # A, B frozen at (x(t), u(t)), as in the group's Dubins-car code


@dataclass(frozen=True)
class TrackerParams:
    """Tuning of the Newton-Raphson flow tracker.

    Parameters
    ----------
    law : Law
        Basic flow, compensated flow or the static (alpha -> infinity) limit.
    alpha : float
        Controller speed-up [1/s] (basic and compensated laws).
    horizon : float
        Prediction horizon T [s].
    predictor_step : float
        Forward-Euler step of the predictor and its sensitivity [s]; the number of
        steps is ``round(horizon / predictor_step)``.
    sensitivity : Sensitivity
        Full or frozen-Jacobian sensitivity ODE.
    newton_iterations : int
        Newton iterations per control step of the static law (warm-started).
    damping_sigma : float
        Damped inverse: below this smallest singular value of the normalised
        Jacobian (dimensionless, see docs) the Levenberg-Marquardt damping ramps in.
    damping_lambda : float
        Damped inverse: damping at a singular Jacobian (dimensionless, squared
        singular-value units).
    a_scale, delta_scale : float
        Input scaling used to normalise the Jacobian columns [m/s^2], [rad].
    """

    law: Law = Law.COMPENSATED
    alpha: float = 100.0
    horizon: float = 0.08
    predictor_step: float = 0.01
    sensitivity: Sensitivity = Sensitivity.FULL
    newton_iterations: int = 2
    damping_sigma: float = 0.05
    damping_lambda: float = 0.01
    a_scale: float = 9.0
    delta_scale: float = 1.0

    def __post_init__(self) -> None:
        object.__setattr__(self, "law", _enum(Law, self.law, "law"))
        object.__setattr__(self, "sensitivity", _enum(Sensitivity, self.sensitivity, "sensitivity"))
        _positive(
            self,
            "alpha",
            "horizon",
            "predictor_step",
            "damping_sigma",
            "damping_lambda",
            "a_scale",
            "delta_scale",
        )
        if self.predictor_step > self.horizon:
            raise ParameterError(
                f"TrackerParams.predictor_step = {self.predictor_step!r}: expected a value "
                f"<= horizon = {self.horizon!r}"
            )
        if not (isinstance(self.newton_iterations, int) and self.newton_iterations >= 1):
            raise ParameterError(
                f"TrackerParams.newton_iterations = {self.newton_iterations!r}: "
                "expected an integer >= 1"
            )

    @property
    def n_predictor_steps(self) -> int:
        """Number of predictor steps, ``round(horizon / predictor_step)`` (>= 1)."""
        return max(1, round(self.horizon / self.predictor_step))

    def vector(self) -> np.ndarray:
        """Packed float64 vector for the compiled kernel (slots ``T_*``)."""
        return np.array(
            [
                self.alpha,
                self.horizon,
                self.horizon / self.n_predictor_steps,
                self.damping_sigma,
                self.damping_lambda,
                self.a_scale,
                self.delta_scale,
                STEER_HOLD_TAU_S,
                HOLD_ACCEL_MPS2,
                HOLD_TAU_S,
                HOLD_SPEED_MPS,
            ],
            dtype=np.float64,
        )


def _enum(cls: type[enum.IntEnum], value: object, name: str) -> enum.IntEnum:
    if isinstance(value, cls):
        return value
    if isinstance(value, str):
        try:
            return cls[value.upper()]
        except KeyError:
            pass
    choices = ", ".join(m.name.lower() for m in cls)
    raise ParameterError(f"TrackerParams.{name} = {value!r}: expected one of {choices}")
