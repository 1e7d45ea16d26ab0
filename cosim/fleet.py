"""The automated vehicles of one fleet, advanced together over one SUMO step.

Per substep ``j`` of the SUMO step ``[t_k, t_k + dt_sumo]`` (``dt_ctrl`` each),
for all vehicles of the fleet at once (DESIGN.md, "One step of the world")::

    phi      = NR flow rate    (tracker.FleetKernel.rates, reference at t + T)
    phi      = saturate(phi)   (jerk / steering-rate bounds, input box)
    udot     = CBF filter(phi) (cbf.SafetyFilter, all known vehicles as neighbours)
    udot     = saturate(udot)
    X, U     = integrate plant and input over dt_ctrl (RK4)

Every vehicle sees every other one, its own fleet's included, as the world
snapshot of step ``k`` shows it, extrapolated to the substep
(:func:`extrapolate`: constant longitudinal acceleration and yaw rate, speed
clamped at zero; assumed input rate zero): the information a vehicle has of the
others is the 10 Hz snapshot, whichever process hosts them. The ego itself is
filtered at its current integrated state and never sees its own snapshot copy
(``SafetyFilter`` identities). So a vehicle's motion does not depend on how the
vehicles are split over fleets: the embedded run and a distributed one agree.

No bus, no SUMO here: :mod:`cosim.fleet_node` feeds this from messages.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass

import numpy as np

from cbf import FilterStatus, SafetyFilter
from planner import Trajectory, TrajectoryBatch
from tracker.fleet_kernel import FleetKernel

log = logging.getLogger(__name__)


def extrapolate(X: np.ndarray, U: np.ndarray, tau: float) -> np.ndarray:
    """Plant states ``tau`` seconds ahead under constant acceleration and yaw rate.

    Parameters
    ----------
    X : (M, 6) ndarray
        States (x, y, psi, vx, vy, omega) at the snapshot.
    U : (M, 2) ndarray
        Inputs; ``U[:, 0]`` is the longitudinal acceleration [m/s^2].
    tau : float
        Look-ahead [s] (0 <= tau <= dt_sumo).

    Returns
    -------
    (M, 6) ndarray
    """
    out = X.copy()
    if tau == 0.0 or X.shape[0] == 0:
        return out
    vx0 = X[:, 3]
    a = U[:, 0]
    vx1 = np.maximum(vx0 + a * tau, 0.0)
    dist = 0.5 * (vx0 + vx1) * tau
    psi_mid = X[:, 2] + 0.5 * X[:, 5] * tau
    c, s = np.cos(psi_mid), np.sin(psi_mid)
    out[:, 0] += dist * c - X[:, 4] * tau * s
    out[:, 1] += dist * s + X[:, 4] * tau * c
    out[:, 2] += X[:, 5] * tau
    out[:, 3] = vx1
    return out


@dataclass
class Vehicle:
    """One automated vehicle of the fleet (its complete state)."""

    id: str
    X: np.ndarray  # (6,)
    U: np.ndarray  # (2,)
    udot: np.ndarray  # (2,)
    trajectory: Trajectory
    revision: int


@dataclass(frozen=True)
class VehicleStep:
    """What one vehicle did over one SUMO step (everything the state message carries)."""

    id: str
    X: np.ndarray
    U: np.ndarray
    udot: np.ndarray
    revision: int
    reference: np.ndarray  # r(t_{k+1}) [m]
    error: np.ndarray  # (position, lateral, longitudinal) [m]
    active: int
    hold: int
    infeasible: int
    invalid: int
    intervention: float
    slack: float
    barrier: float
    distance: float
    nr_us: float
    qp_us: float


@dataclass(frozen=True)
class Snapshot:
    """Every vehicle of the world snapshot of step k (rows), the fleet's own included."""

    X: np.ndarray  # (M, 6)
    U: np.ndarray  # (M, 2)
    automated: np.ndarray  # (M,) bool
    rows: dict[str, int]  # vehicle id -> row

    @classmethod
    def empty(cls) -> Snapshot:
        return cls(np.zeros((0, 6)), np.zeros((0, 2)), np.zeros(0, dtype=bool), {})


def tracking_error(X: np.ndarray, ref: np.ndarray, ref_vel: np.ndarray, psi_ref: np.ndarray):
    """Position, lateral and longitudinal error [m] of CG positions against ``ref``.

    The frame is the reference's direction of travel (``ref_vel``), or the path
    heading ``psi_ref`` when the reference is at rest.
    """
    e = X[:, :2] - ref
    speed = np.hypot(ref_vel[:, 0], ref_vel[:, 1])
    moving = speed > 1e-6
    tx = np.where(moving, ref_vel[:, 0] / np.where(moving, speed, 1.0), np.cos(psi_ref))
    ty = np.where(moving, ref_vel[:, 1] / np.where(moving, speed, 1.0), np.sin(psi_ref))
    lon = e[:, 0] * tx + e[:, 1] * ty
    lat = -e[:, 0] * ty + e[:, 1] * tx
    return np.hypot(e[:, 0], e[:, 1]), lat, lon


def straight_trajectory(speed: float = 10.0, duration: float = 2.0) -> Trajectory:
    """A straight reference along +x at constant ``speed`` [m/s] (warm-up, tests)."""
    length = speed * duration
    return Trajectory.from_arrays(
        {
            "path_breaks": np.array([0.0, length]),
            "path_coefficients": np.array([[[0.0, 0.0]], [[0.0, 0.0]], [[1.0, 0.0]], [[0.0, 0.0]]]),
            "profile_breaks": np.array([0.0, duration]),
            "profile_coefficients": np.array([[0.0], [0.0], [speed], [0.0]]),
        }
    )


class Fleet:
    """Vectorised controller and plant of a set of automated vehicles.

    Parameters
    ----------
    kernel : FleetKernel
        Tracker and plant.
    safety : SafetyFilter or None
        None runs without the filter (``--no-cbf``).
    dt_ctrl : float
        Substep [s].
    substeps : int
        Substeps per SUMO step.
    """

    def __init__(
        self, kernel: FleetKernel, safety: SafetyFilter | None, dt_ctrl: float, substeps: int
    ) -> None:
        self.kernel = kernel
        self.safety = safety
        self.dt = float(dt_ctrl)
        self.substeps = int(substeps)
        self.horizon = kernel.tracker.horizon
        self.vehicles: dict[str, Vehicle] = {}
        self._batch: TrajectoryBatch | None = None
        self._batch_ids: tuple[str, ...] = ()

    def warm_up(self, trajectory: Trajectory | None = None) -> None:
        """Run one step of a throw-away vehicle so every compiled kernel is loaded.

        The first call of a numba function loads it from the on-disk cache (or
        compiles it): about a second that would otherwise land on the first step
        with a vehicle and miss a distributed run's deadline.
        """
        trajectory = trajectory or straight_trajectory()
        saved = self.vehicles
        self.vehicles = {}
        X = np.zeros(6)
        X[:2] = trajectory.position(trajectory.start)
        X[2] = float(trajectory.heading(trajectory.start))
        X[3] = float(trajectory.speed(trajectory.start))
        self.add(Vehicle("warm-up", X, np.zeros(2), np.zeros(2), trajectory, 0))
        try:
            self.step(trajectory.start, Snapshot.empty())
        finally:
            self.vehicles = saved
            self._batch = None

    def __len__(self) -> int:
        return len(self.vehicles)

    def add(self, vehicle: Vehicle) -> None:
        """Take a vehicle (new, or resumed from its last published state)."""
        self.vehicles[vehicle.id] = vehicle
        self._batch = None

    def set_plan(self, vehicle_id: str, trajectory: Trajectory, revision: int) -> None:
        """Replace a vehicle's reference."""
        v = self.vehicles[vehicle_id]
        v.trajectory, v.revision = trajectory, revision
        self._batch = None

    def remove(self, vehicle_id: str) -> Vehicle | None:
        """Drop a vehicle (released, handed over or gone)."""
        self._batch = None
        return self.vehicles.pop(vehicle_id, None)

    def _references(self, ids: tuple[str, ...], times: np.ndarray):
        if self._batch is None or self._batch_ids != ids:
            self._batch = TrajectoryBatch([self.vehicles[i].trajectory for i in ids])
            self._batch_ids = ids
        return self._batch.evaluate(times)

    def step(self, t0: float, world: Snapshot) -> list[VehicleStep]:
        """Advance every vehicle from ``t0`` by ``substeps * dt_ctrl``.

        Parameters
        ----------
        t0 : float
            Time of the world snapshot [s].
        world : Snapshot
            Every vehicle at ``t0`` (this fleet's, other fleets', SUMO-driven).
        """
        ids = tuple(sorted(self.vehicles))
        N = len(ids)
        if N == 0:
            return []
        n, dt = self.substeps, self.dt
        X = np.array([self.vehicles[i].X for i in ids])
        U = np.array([self.vehicles[i].U for i in ids])
        times = t0 + dt * np.arange(n + 1)
        R, Rdot = self._references(ids, times + self.horizon)
        R, Rdot = np.ascontiguousarray(R), np.ascontiguousarray(Rdot)
        M = world.X.shape[0]
        automated = np.concatenate([np.ones(N, dtype=bool), world.automated])
        controlled = np.arange(N)
        # ego rows: identity = their snapshot row, never a neighbour; snapshot rows: neighbours
        identity = np.concatenate(
            [[world.rows.get(i, -1 - q) for q, i in enumerate(ids)], np.arange(M)]
        ).astype(np.int64)
        neighbour = np.concatenate([np.zeros(N, dtype=bool), np.ones(M, dtype=bool)])
        X_all = np.empty((N + M, 6))
        U_all = np.empty((N + M, 2))
        Phi_all = np.zeros((N + M, 2))
        phi = np.empty((N, 2))
        udot = np.empty((N, 2))
        status = np.zeros((n, N), dtype=np.int8)
        intervention = np.zeros((n, N))
        slack = np.zeros((n, N))
        barrier = np.full((n, N), math.inf)
        distance = np.full((n, N), math.inf)
        nr_s = qp_s = 0.0
        for j in range(n):
            c0 = time.perf_counter()
            self.kernel.nominal_into(X, U, R[:, j], Rdot[:, j], dt, phi)
            c1 = time.perf_counter()
            if self.safety is not None:
                X_all[:N] = X
                X_all[N:] = extrapolate(world.X, world.U, j * dt)
                U_all[:N] = U
                U_all[N:] = world.U
                Phi_all[:N] = phi
                res = self.safety.filter(
                    X_all, U_all, Phi_all, automated, controlled, identity, neighbour
                )
                udot[:] = res.udot
                status[j] = res.status
                slack[j] = res.slack
                barrier[j] = res.h1.min(axis=1, initial=math.inf)
                distance[j] = res.distance.min(axis=1, initial=math.inf)
            else:
                udot[:] = phi
            c2 = time.perf_counter()
            self.kernel.limit_advance_into(X, U, udot, dt)
            intervention[j] = np.abs(udot - phi).max(axis=1)
            nr_s += (c1 - c0) + (time.perf_counter() - c2)
            qp_s += c2 - c1
        active = (status == FilterStatus.ACTIVE).sum(axis=0)
        hold = (status == FilterStatus.HOLD).sum(axis=0)
        infeasible = (status == FilterStatus.INFEASIBLE).sum(axis=0)
        invalid = (status == FilterStatus.INVALID_INPUT).sum(axis=0)
        intervention = intervention.max(axis=0)
        slack = slack.max(axis=0)
        barrier = barrier.min(axis=0)
        distance = distance.min(axis=0)
        ref_now, vel_now = self._references(ids, np.array([times[-1]]))
        ref_now, vel_now = ref_now[:, 0], vel_now[:, 0]
        psi_ref = np.zeros(N)
        for q in np.flatnonzero(np.hypot(vel_now[:, 0], vel_now[:, 1]) <= 1e-6):  # at rest only
            psi_ref[q] = float(self.vehicles[ids[q]].trajectory.heading(times[-1]))
        e_pos, e_lat, e_lon = tracking_error(X, ref_now, vel_now, psi_ref)
        per = 1e6 / (N * n)
        out = []
        for q, vid in enumerate(ids):
            v = self.vehicles[vid]
            v.X, v.U, v.udot = X[q].copy(), U[q].copy(), udot[q].copy()
            out.append(
                VehicleStep(
                    vid,
                    v.X,
                    v.U,
                    v.udot,
                    v.revision,
                    ref_now[q],
                    np.array([e_pos[q], e_lat[q], e_lon[q]]),
                    int(active[q]),
                    int(hold[q]),
                    int(infeasible[q]),
                    int(invalid[q]),
                    float(intervention[q]),
                    float(slack[q]),
                    float(barrier[q]),
                    float(distance[q]),
                    nr_s * per,
                    qp_s * per,
                )
            )
        return out
