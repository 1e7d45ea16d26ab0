"""Closed-loop cases of the safety filter with the real tracker and plant (no SUMO).

Each vehicle follows a straight reference: constant speed, then a smooth stop at
its goal (``STOP_DECEL_MPS2``), timed so that the references collide. The loop
per control step is the fleet seam of docs/architecture.md, ``rates -> filter -> limit ->
advance``, with the tracker's ``FleetKernel``; unfiltered runs skip the filter.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from cbf import FilterParams, FleetResult, SafetyFilter
from tracker.fleet_kernel import FleetKernel
from tracker.params import BicycleParams, InputLimits, TrackerParams

DT_S = 0.01
STOP_DECEL_MPS2 = 2.0  # deceleration of the reference into its goal


def reference(start, velocity, travel, t):
    """Position [m] and velocity [m/s] of straight references at times t (scalar).

    ``travel`` (N,) [m] is the path length to the goal; the speed is constant and
    drops at ``STOP_DECEL_MPS2`` so that the reference stops exactly at the goal.
    """
    speed = np.linalg.norm(velocity, axis=1)
    e = np.divide(velocity, speed[:, None], out=np.zeros_like(velocity), where=speed[:, None] > 0)
    t_brake = np.maximum(travel / np.maximum(speed, 1e-9) - speed / (2 * STOP_DECEL_MPS2), 0.0)
    tb = np.minimum(t, t_brake)
    s = speed * tb
    v = speed.copy()
    after = t > t_brake
    dt = np.clip(t - t_brake, 0.0, speed / STOP_DECEL_MPS2)
    s = np.where(after, s + speed * dt - 0.5 * STOP_DECEL_MPS2 * dt**2, s)
    v = np.where(after, speed - STOP_DECEL_MPS2 * dt, v)
    return start + s[:, None] * e, v[:, None] * e


@dataclass(frozen=True)
class Case:
    """Straight constant-speed references; ``tracked[i]`` False = a static obstacle
    that does not cooperate (a SUMO-driven stopped car)."""

    name: str
    start: np.ndarray  # (N, 2) [m]
    velocity: np.ndarray  # (N, 2) [m/s]
    travel: np.ndarray  # (N,) path length to the goal [m]
    duration: float  # [s]
    tracked: np.ndarray = field(default=None)  # (N,) bool

    @property
    def n(self) -> int:
        return self.start.shape[0]

    def goal(self) -> np.ndarray:
        return reference(self.start, self.velocity, self.travel, np.inf)[0]


def crossing(offset: float = 3.0) -> Case:
    """Two vehicles at 10 m/s on perpendicular paths; the second is ``offset`` [m]
    behind, so the references pass the origin 0.3 s apart (2.1 m apart)."""
    return Case(
        "crossing",
        np.array([[-60.0, 0.0], [0.0, -60.0 - offset]]),
        np.array([[10.0, 0.0], [0.0, 10.0]]),
        np.array([120.0, 120.0 + offset]),
        25.0,
        np.array([True, True]),
    )


def crossing_symmetric() -> Case:
    """Two vehicles at 10 m/s on perpendicular paths, both at the origin at t = 6 s."""
    case = crossing(0.0)
    return Case(
        "crossing_symmetric", case.start, case.velocity, case.travel, case.duration, case.tracked
    )


def head_on() -> Case:
    """Two vehicles at 10 m/s towards each other on one lane (goals swapped)."""
    return Case(
        "head_on",
        np.array([[-60.0, 0.0], [60.0, 0.0]]),
        np.array([[10.0, 0.0], [-10.0, 0.0]]),
        np.array([120.0, 120.0]),
        20.0,
        np.array([True, True]),
    )


def rear_end() -> Case:
    """Ego at 15 m/s onto a stopped, non-cooperative car 80 m ahead (goal beyond it)."""
    return Case(
        "rear_end",
        np.array([[0.0, 0.0], [80.0, 0.0]]),
        np.array([[15.0, 0.0], [0.0, 0.0]]),
        np.array([150.0, 0.0]),
        15.0,
        np.array([True, False]),
    )


def five_converging() -> Case:
    """Five vehicles at 10 m/s from a 60 m circle through its centre (t = 6 s)."""
    ang = 2.0 * np.pi * np.arange(5) / 5 + 0.3
    start = 60.0 * np.stack([np.cos(ang), np.sin(ang)], axis=1)
    return Case(
        "five_converging", start, -start / 6.0, np.full(5, 120.0), 30.0, np.ones(5, dtype=bool)
    )


CASES = (crossing, crossing_symmetric, head_on, rear_end, five_converging)


@dataclass
class Run:
    """Trajectories of one closed-loop run."""

    t: np.ndarray
    X: np.ndarray  # (K+1, N, 6)
    U: np.ndarray  # (K+1, N, 2)
    nominal: np.ndarray  # (K, N, 2) limited nominal rate
    applied: np.ndarray  # (K, N, 2) applied rate
    results: list[FleetResult]

    def distances(self) -> np.ndarray:
        """Pairwise CG distances (K+1, N, N) [m], inf on the diagonal."""
        d = np.linalg.norm(self.X[:, :, None, :2] - self.X[:, None, :, :2], axis=-1)
        n = d.shape[1]
        d[:, np.arange(n), np.arange(n)] = np.inf
        return d

    def min_distance(self) -> float:
        return float(self.distances().min())


def simulate(
    case: Case,
    use_filter: bool,
    params: FilterParams | None = None,
    speed0: np.ndarray | None = None,
    accel0: np.ndarray | None = None,
    lead: np.ndarray | None = None,
) -> Run:
    """Closed loop of ``case`` with (or without) the safety filter.

    ``speed0`` (N,) [m/s] and ``accel0`` (N,) [m/s^2] override the initial speed
    (default: the reference speed) and acceleration command (default 0); ``lead``
    (N,) [m] starts the references that far ahead of the vehicles.
    """
    plant = BicycleParams()
    limits = InputLimits()
    tp = TrackerParams()
    kernel = FleetKernel(plant, plant, tp, limits)
    flt = SafetyFilter(params or FilterParams())
    n = case.n
    tracked = case.tracked
    idx = np.flatnonzero(tracked)
    speed = np.linalg.norm(case.velocity, axis=1)
    psi = np.arctan2(case.velocity[:, 1], case.velocity[:, 0])
    psi = np.where(speed > 0, psi, 0.0)
    X = np.zeros((n, 6))
    X[:, :2] = case.start
    X[:, 2] = psi
    X[:, 3] = speed if speed0 is None else speed0
    U = np.zeros((n, 2))
    if accel0 is not None:
        U[:, 0] = accel0
    e = np.divide(
        case.velocity, speed[:, None], out=np.zeros_like(case.velocity), where=speed[:, None] > 0
    )
    ref_start = case.start + (0.0 if lead is None else lead[:, None] * e)
    K = round(case.duration / DT_S)
    Xs, Us = [X.copy()], [U.copy()]
    nominal, applied, results = [], [], []
    for k in range(K):
        t = k * DT_S
        tT = t + tp.horizon
        R, Rdot = reference(ref_start[idx], case.velocity[idx], case.travel[idx], tT)
        rates = kernel.rates(X[idx], U[idx], R, Rdot, DT_S)
        phi = kernel.limit(U[idx], rates.udot, DT_S)
        Phi = np.zeros((n, 2))
        Phi[idx] = phi
        if use_filter:
            res = flt.filter(X, U, Phi, automated=tracked, controlled=idx)
            results.append(res)
            udot = kernel.limit(U[idx], res.udot, DT_S)
        else:
            udot = phi
        Xn, Un = kernel.advance(X[idx], U[idx], udot, DT_S)
        X = X.copy()
        U = U.copy()
        X[idx], U[idx] = Xn, Un
        Xs.append(X.copy())
        Us.append(U.copy())
        nominal.append(phi)
        applied.append(udot)
    return Run(
        DT_S * np.arange(K + 1),
        np.array(Xs),
        np.array(Us),
        np.array(nominal),
        np.array(applied),
        results,
    )
