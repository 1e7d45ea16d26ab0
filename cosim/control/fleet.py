"""The automated vehicles of one fleet, advanced together over one SUMO step.

Per substep ``j`` of the SUMO step ``[t_k, t_k + dt_sumo]`` (``dt_ctrl`` each),
for all vehicles of the fleet at once (docs/architecture.md, "One step of the world")::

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

With a rival law (``tracker.law`` = pure_pursuit, stanley or mpc;
:mod:`tracker.rival_laws`) the first two lines are the law's rate on its reference
window (each vehicle's plan sampled at ``t_j + law.tau``) saturated by the same
bounds; the filter, its rows and the integration are unchanged, and the step runs
substep by substep from Python (the fused compiled step is the NR law's).

No bus, no SUMO here: :mod:`cosim.runtime.fleet_node` feeds this from messages.
"""

from __future__ import annotations

import logging
import math
import time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from cbf import FilterStatus, SafetyFilter
from cbf.filter_kernel import filter_fleet
from cbf.safety_filter import NO_CROSSING
from cosim.control import relations
from cosim.control.fused_step import NR_CYCLES, QP_CYCLES, fused_substeps
from cosim.control.references import ReferenceBatch
from cosim.control.relations import N_COLUMNS, PairRule, beside_rows, crossing_pairs
from planner import Trajectory, TrajectoryBatch
from tracker.batch_law import BatchLaw, RefWindow
from tracker.fleet_kernel import FleetKernel, extrapolate_rows

log = logging.getLogger(__name__)
N_STATUS_CODES = max(FilterStatus) + 1  # rows of the per-step status tally
# m: the tracker's reference is never more than this far behind the vehicle's predicted
# position along the direction of travel (see hold_reference_ahead)
AHEAD_CAP = 0.5
HEADING_CACHE_SIZE = 4096  # entries of the at-rest heading cache before it is emptied


def hold_reference_ahead(
    X: np.ndarray,
    R: np.ndarray,
    Rdot: np.ndarray,
    horizon: float,
    psi_rest: np.ndarray,
    speed: np.ndarray | None = None,
) -> None:
    """Move the tracker's references forward (in place) where the vehicle is far ahead of them.

    The NR law aims the predicted position ``g`` (about ``x + v T``) at ``r(t + T)``. A
    vehicle the safety filter pushes ahead of its plan (escape forward from a vehicle
    closing from behind) has its reference *behind* it; aiming at a point behind steers
    the vehicle round, and with the along-track error of 1.5 m or more the steering
    swung to its limit until the vehicle left its lane (``tests/cosim/test_fleet_ahead.py``
    repeats the scene). Here
    the along-track excess beyond :data:`AHEAD_CAP` is removed from the references of
    every substep (``R[:, :-1]``; ``R[:, -1]``, the step's reported reference, is
    kept): the tracker then brakes as for an error of ``AHEAD_CAP`` and steers on the
    lateral error only, and the plan's own error is what the report and the planner's
    re-plan threshold see.

    Parameters
    ----------
    X : (N, 6) ndarray
        Plant states.
    R, Rdot : (N, n + 1, 2) ndarray
        Reference positions and velocities (substeps, then the step's end).
    horizon : float
        The tracker's horizon T [s].
    psi_rest : (N,) ndarray
        Path heading [rad] for references at rest (their direction of travel).
    speed : (N,) ndarray, optional
        ``hypot(Rdot[:, 0, 0], Rdot[:, 0, 1])`` when the caller has it [m/s].
    """
    v0 = Rdot[:, 0]
    if speed is None:
        speed = np.hypot(v0[:, 0], v0[:, 1])
    tx, ty = _direction(v0, speed, psi_rest)
    c, s = np.cos(X[:, 2]), np.sin(X[:, 2])
    gx = X[:, 0] + (X[:, 3] * c - X[:, 4] * s) * horizon
    gy = X[:, 1] + (X[:, 3] * s + X[:, 4] * c) * horizon
    ahead = (gx - R[:, 0, 0]) * tx + (gy - R[:, 0, 1]) * ty
    excess = np.maximum(ahead - AHEAD_CAP, 0.0)
    # (ndarray.nonzero: np.flatnonzero's indices of a 1-D array, without its Python layers;
    # rarely any: the filter pushed a vehicle ahead of its plan)
    for i in excess.nonzero()[0]:
        R[i, :-1, 0] += excess[i] * tx[i]
        R[i, :-1, 1] += excess[i] * ty[i]


def _direction(
    vel: np.ndarray, speed: np.ndarray, psi_rest: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Unit direction of travel of (N, 2) velocities ``vel`` of norms ``speed``, or of the
    headings ``psi_rest`` where at rest (``speed <= 1e-6``)."""
    moving = speed > 1e-6
    # all moving: np.where's choice of every row, without the unused branch (count_nonzero,
    # not ndarray.all: a reduction costs several ufunc calls on a few rows)
    if np.count_nonzero(moving) == moving.size:
        return vel[:, 0] / speed, vel[:, 1] / speed
    tx = np.where(moving, vel[:, 0] / np.where(moving, speed, 1.0), np.cos(psi_rest))
    ty = np.where(moving, vel[:, 1] / np.where(moving, speed, 1.0), np.sin(psi_rest))
    return tx, ty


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


class VehicleStep(NamedTuple):
    """What one vehicle did over one SUMO step (everything the state message carries).

    Immutable; a named tuple because a fleet makes one per vehicle and step (a frozen
    dataclass costs several times more to build).
    """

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


class StepColumns(NamedTuple):
    """What the vehicles of a fleet did over one SUMO step, one row per vehicle (sorted by
    id): the columns of :class:`VehicleStep` as arrays, so that the boundary of the step
    (the fleet node's messages) converts them once per step, not per vehicle and field.
    """

    ids: tuple[str, ...]
    X: np.ndarray  # (N, 6)
    U: np.ndarray  # (N, 2)
    udot: np.ndarray  # (N, 2)
    revision: list[int]  # (N,)
    reference: np.ndarray  # (N, 2) r(t_{k+1}) [m]
    error: np.ndarray  # (N, 3) (position, lateral, longitudinal) [m]
    counts: np.ndarray  # (N_STATUS_CODES, N) substeps per FilterStatus
    summary: np.ndarray  # (4, N) intervention, slack, barrier, distance
    nr_us: float
    qp_us: float

    @classmethod
    def empty(cls) -> StepColumns:
        z = np.zeros
        return cls((), z((0, 6)), z((0, 2)), z((0, 2)), [], z((0, 2)), z((0, 3)),
                   z((N_STATUS_CODES, 0), dtype=np.int64), z((4, 0)), 0.0, 0.0)  # fmt: skip

    def records(self) -> list[VehicleStep]:
        """One :class:`VehicleStep` per row (its arrays are rows of these columns)."""
        intervention, slack, barrier, distance = self.summary.tolist()
        c = self.counts
        return [
            VehicleStep._make((*row, self.nr_us, self.qp_us))
            for row in zip(
                self.ids,
                self.X,
                self.U,
                self.udot,
                self.revision,
                self.reference,
                self.error,
                c[FilterStatus.ACTIVE].tolist(),
                c[FilterStatus.HOLD].tolist(),
                c[FilterStatus.INFEASIBLE].tolist(),
                c[FilterStatus.INVALID_INPUT].tolist(),
                intervention,
                slack,
                barrier,
                distance,
                strict=True,
            )
        ]


class _FilterRows(NamedTuple):
    """The safety filter's row data of one step (:meth:`Fleet._filter_rows_of`)."""

    automated: np.ndarray  # (N + M,) bool: takes its share of a pair row
    controlled: np.ndarray  # (N,) int64: the egos' rows
    identity: np.ndarray  # (N + M,) int64: the vehicle a row is (its snapshot row)
    neighbour: np.ndarray  # (N + M,) bool
    egos: list[int]  # (N,) each ego's snapshot row, -1 for none

    @classmethod
    def empty(cls) -> _FilterRows:
        z = np.zeros
        return cls(z(0, dtype=bool), z(0, dtype=np.int64), z(0, dtype=np.int64),
                   z(0, dtype=bool), [])  # fmt: skip


@dataclass(frozen=True)
class Snapshot:
    """Every vehicle of the world snapshot of step k (rows), the fleet's own included."""

    X: np.ndarray  # (M, 6)
    U: np.ndarray  # (M, 2)
    automated: np.ndarray  # (M,) bool
    rows: dict[str, int]  # vehicle id -> row
    # (M,) bool, vehicles whose filter took the fallback in the last step (World.fallback):
    # the filter treats them as not cooperating (docs/safety_filter.md section 5)
    fallback: np.ndarray | None = None
    # each row's SUMO lane and movement ("" for none) and (M, 2) length and width [m]: what
    # the relation rule relates pairs by (None: every pair keeps the spacing row)
    lanes: list[str] | None = None
    movements: list[str] | None = None
    sizes: np.ndarray | None = None

    @classmethod
    def empty(cls) -> Snapshot:
        return cls(np.zeros((0, 6)), np.zeros((0, 2)), np.zeros(0, dtype=bool), {})

    @property
    def cooperative(self) -> np.ndarray:
        """(M,) bool: automated and not in the fallback (they take their share of a pair row)."""
        if self.fallback is None:
            return self.automated
        return self.automated & ~self.fallback


def tracking_error(
    X: np.ndarray, ref: np.ndarray, ref_vel: np.ndarray, psi_ref: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Position, lateral and longitudinal error [m] of CG positions against ``ref``.

    The frame is the reference's direction of travel (``ref_vel``), or the path
    heading ``psi_ref`` when the reference is at rest.
    """
    out = np.empty((X.shape[0], 3))
    _tracking_error_into(X, ref, ref_vel, psi_ref, np.hypot(ref_vel[:, 0], ref_vel[:, 1]), out)
    return out[:, 0], out[:, 1], out[:, 2]


def _tracking_error_into(
    X: np.ndarray,
    ref: np.ndarray,
    ref_vel: np.ndarray,
    psi_ref: np.ndarray,
    speed: np.ndarray,
    out: np.ndarray,
) -> None:
    """:func:`tracking_error` into the columns of ``out`` (N, 3), with the reference's
    speed ``hypot(ref_vel[:, 0], ref_vel[:, 1])`` given."""
    e = X[:, :2] - ref
    ex, ey = e[:, 0], e[:, 1]
    tx, ty = _direction(ref_vel, speed, psi_ref)
    out[:, 0] = np.hypot(ex, ey)
    out[:, 1] = -ex * ty + ey * tx
    out[:, 2] = ex * tx + ey * ty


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
    fused : bool
        With the fast filter, run all substeps of a step in one compiled call
        (:mod:`cosim.control.fused_step`, the default); False runs three compiled
        calls per substep from Python (the reference path; equal bit for bit).
    law : BatchLaw or None
        None: the kernel's NR law. Otherwise a rival law
        (:func:`tracker.rival_laws.rival_law`) in place of the kernel's rate; the
        kernel still saturates and integrates. Its per-vehicle memory (the MPC's warm
        solvers) follows each vehicle across joins and leaves of others.
    rule : PairRule or None
        The relation rule the filter's rows follow (:mod:`cosim.control.relations`):
        beside pairs get the lateral-clearance row. None: every pair the spacing row.
    """

    def __init__(
        self,
        kernel: FleetKernel,
        safety: SafetyFilter | None,
        dt_ctrl: float,
        substeps: int,
        fused: bool = True,
        law: BatchLaw | None = None,
        rule: PairRule | None = None,
    ) -> None:
        self.kernel = kernel
        self.law = law
        self._law_ids: tuple[str, ...] = ()
        self.safety = safety
        self.dt = float(dt_ctrl)
        self.substeps = int(substeps)
        self.horizon = kernel.tracker.horizon
        self.fused = bool(fused)
        self.rule = rule
        self.vehicles: dict[str, Vehicle] = {}
        self._batch: TrajectoryBatch | ReferenceBatch | None = None
        self._batch_ids: tuple[str, ...] = ()
        self._blocks: dict = {}  # ReferenceBatch's rows of each trajectory, by its id
        self._headings: dict[tuple, tuple[float, Trajectory]] = {}  # see _rest_heading
        # the compiled filter's constants and warm starts (SafetyFilter's, for its fast path)
        fp = safety.params if safety is not None else None
        self._filter_prm = fp.vector() if fp is not None else np.zeros(0)
        self._filter_sw = fp.sqrt_weights() if fp is not None else np.ones(2)
        self._filter_rows = fp.max_neighbours if fp is not None else 0
        # warm starts of the filter's QPs, one row per vehicle of _warm_ids (the last
        # step's sorted ids); a vehicle keeps its own across joins and leaves of others
        self._warm = np.full((0, 2), -1, dtype=np.int64)
        self._warm_ids: tuple[str, ...] = ()
        # the last step's ids, states, inputs and the rows its vehicles were given (_states)
        self._last: tuple[tuple[str, ...], np.ndarray, np.ndarray, list, list] | None = None
        self._offsets_key: tuple[int, float] | None = None
        self._offsets: np.ndarray = np.zeros(0)
        # the filter's row data of the last ids and snapshot rows (_filter_rows_of)
        self._filter_key: tuple[tuple[str, ...], dict[str, int], int, bytes] | None = None
        self._filter_index = _FilterRows.empty()

    def warm_up(self, trajectory: Trajectory | None = None) -> None:
        """Run one step of a throw-away vehicle so every compiled kernel is loaded.

        The first call of a numba function loads it from the on-disk cache (or
        compiles it): about a second that would otherwise land on the first step
        with a vehicle and miss a distributed run's deadline. The relation rule's
        kernel, which a lone vehicle never calls, is loaded apart
        (:func:`cosim.control.relations.warm`).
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
        if self.rule is not None:  # a lone vehicle relates no pair
            relations.warm(self.rule)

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

    def _references(self, ids: tuple[str, ...], times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities (N, k, 2) of the vehicles ``ids`` at ``times`` (k,)."""
        R, Rdot, _ = self._references_and_arc_lengths(ids, times)
        return R, Rdot

    def _references_and_arc_lengths(
        self, ids: tuple[str, ...], times: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray | None]:
        """:meth:`_references` and the arc lengths (N, k), or None without the compiled batch."""
        if self._batch is None or self._batch_ids != ids:
            # the fused path's compiled evaluation equals TrajectoryBatch's bit for bit
            trajectories = [self.vehicles[i].trajectory for i in ids]
            if self.fused:  # each trajectory's stacked rows kept from the last batch
                self._batch = ReferenceBatch(trajectories, self._blocks)
            else:
                self._batch = TrajectoryBatch(trajectories)
            self._batch_ids = ids
        if isinstance(self._batch, ReferenceBatch):
            return self._batch.evaluate_with_arc_length(times)
        R, Rdot = self._batch.evaluate(times)
        return R, Rdot, None

    def _rest_heading(self, v: Vehicle, t: float, s: np.ndarray | None, column: int) -> float:
        """``v.trajectory.heading(t)`` for a reference at rest; with the arc length ``s``
        (row of the compiled evaluation) from a cache keyed by vehicle, plan and ``s``.

        A reference at rest keeps its arc length from step to step, so the heading is
        computed once per stop instead of twice a step (it costs about 36 us in numpy:
        in four_way_dense 16 % of the vehicle-steps are at rest). ``path.heading(s)`` is
        ``heading(t)`` with ``s = profile.position(t)``, which ``s`` equals bit for bit.
        """
        if s is None:
            return float(v.trajectory.heading(t))
        # the trajectory's id as well (a joining vehicle has revision -1 for a moment);
        # the entry holds the trajectory, so the id is not reused while it exists
        key = (v.id, v.revision, id(v.trajectory), float(s[column]))
        hit = self._headings.get(key)
        if hit is not None:
            return hit[0]
        if len(self._headings) >= HEADING_CACHE_SIZE:
            self._headings.clear()
        psi = float(v.trajectory.path.heading(s[column]))
        self._headings[key] = (psi, v.trajectory)
        return psi

    def step(self, t0: float, world: Snapshot) -> list[VehicleStep]:
        """:meth:`step_columns`, one :class:`VehicleStep` per vehicle (sorted by id)."""
        return self.step_columns(t0, world).records()

    def step_columns(self, t0: float, world: Snapshot) -> StepColumns:
        """Advance every vehicle from ``t0`` by ``substeps * dt_ctrl``; the step's outputs
        as arrays, one row per vehicle (sorted by id).

        Parameters
        ----------
        t0 : float
            Time of the world snapshot [s].
        world : Snapshot
            Every vehicle at ``t0`` (this fleet's, other fleets', SUMO-driven).

        Fused (the default, with the fast filter): the references of the step in one
        compiled call (:class:`~cosim.control.references.ReferenceBatch`), then every
        substep in one compiled call (:mod:`cosim.control.fused_step`); Python only
        at the step boundary. ``tests/cosim/test_fused_step.py`` checks it equals
        the per-substep path bit for bit.

        Per substep (``fused=False``): three compiled calls and no array work in
        Python: the tracker up to the filter (:meth:`FleetKernel.begin_substep_into`:
        nominal rate, the filter's rows with the snapshot extrapolated to the substep), the filter
        (``cbf.filter_kernel.filter_fleet``, the fast path of
        :meth:`SafetyFilter.filter` with this fleet's warm starts; another backend
        goes through :meth:`SafetyFilter.filter`), and the tracker's integration
        with the tally of the filter's outputs (:meth:`FleetKernel.end_substep_into`).
        The references of every substep and of ``t0 + dt_sumo`` come from one
        evaluation, the buffers are allocated once per step. Without a filter all
        substeps are one compiled call (:meth:`FleetKernel.substeps_into`).
        ``tests/cosim/test_fleet_speedpath.py`` checks this equals the plain loop
        of one call per piece bit for bit.
        """
        ids = tuple(sorted(self.vehicles))
        N = len(ids)
        if N == 0:
            return StepColumns.empty()
        n, dt = self.substeps, self.dt
        vehicles = [self.vehicles[i] for i in ids]
        X, U = self._states(ids, vehicles)
        times = t0 + self._substep_offsets()
        # one evaluation: column j < n is r(t_j + T) for substep j, column n is r(t_{k+1})
        when = times + self.horizon
        when[n] = times[n]
        R, Rdot, S = self._references_and_arc_lengths(ids, when)
        R, Rdot = np.ascontiguousarray(R), np.ascontiguousarray(Rdot)
        speed = np.hypot(Rdot[:, 0, 0], Rdot[:, 0, 1])
        psi_rest = np.zeros(N)
        for r in (speed <= 1e-6).nonzero()[0]:  # at rest only
            psi_rest[r] = self._rest_heading(
                vehicles[r], when[0], S[r] if S is not None else None, 0
            )
        hold_reference_ahead(X, R, Rdot, self.horizon, psi_rest, speed)
        summary = np.empty((4, N))
        summary[0:2] = -math.inf
        summary[2:4] = math.inf
        counts = np.zeros((N_STATUS_CODES, N), dtype=np.int64)
        udot = np.empty((N, 2))
        c0 = time.perf_counter()
        windows = self._windows(ids, times[:n]) if self.law is not None else None
        if self.safety is None and windows is not None:
            nr_s = self._law_substeps(X, U, windows, udot, summary)
            summary[1] = 0.0
            qp_s = 0.0
        elif self.safety is None:
            self.kernel.substeps_into(X, U, R, Rdot, dt, n, udot, summary)
            summary[1] = 0.0
            nr_s, qp_s = time.perf_counter() - c0, 0.0
        else:
            nr_s, qp_s = self._filtered_substeps(
                ids, world, X, U, R, Rdot, udot, counts, summary, windows
            )
        ref_now, vel_now = R[:, n], Rdot[:, n]
        reference = ref_now.copy()
        speed = np.hypot(vel_now[:, 0], vel_now[:, 1])
        psi_ref = np.zeros(N)
        for r in (speed <= 1e-6).nonzero()[0]:  # at rest only
            psi_ref[r] = self._rest_heading(
                vehicles[r], times[-1], S[r] if S is not None else None, n
            )
        error = np.empty((N, 3))
        _tracking_error_into(X, ref_now, vel_now, psi_ref, speed, error)
        per = 1e6 / (N * n)
        # rows of this step's fresh arrays (nothing writes to them after this point)
        xs, us = list(X), list(U)
        for v, x, u, ud in zip(vehicles, xs, us, udot, strict=True):
            v.X, v.U, v.udot = x, u, ud
        self._last = (ids, X, U, xs, us)
        return StepColumns(
            ids,
            X,
            U,
            udot,
            [v.revision for v in vehicles],
            reference,
            error,
            counts,
            summary,
            nr_s * per,
            qp_s * per,
        )

    def _states(
        self, ids: tuple[str, ...], vehicles: list[Vehicle]
    ) -> tuple[np.ndarray, np.ndarray]:
        """The (N, 6) states and (N, 2) inputs of ``vehicles`` (rows ``ids``), fresh arrays.

        When every vehicle still holds the rows the last step gave it, a copy of that
        step's arrays (the same floats, one call instead of one row per vehicle)."""
        last = self._last
        if last is not None and last[0] == ids:
            _, X, U, xs, us = last
            for v, x, u in zip(vehicles, xs, us, strict=True):
                if v.X is not x or v.U is not u:
                    break
            else:
                return X.copy(), U.copy()
        return np.array([v.X for v in vehicles]), np.array([v.U for v in vehicles])

    def _substep_offsets(self) -> np.ndarray:
        """``dt * arange(substeps + 1)``: the substeps' times after the step's start [s]."""
        key = (self.substeps, self.dt)
        if self._offsets_key != key:
            self._offsets = self.dt * np.arange(self.substeps + 1)
            self._offsets_key = key
        return self._offsets

    def _windows(self, ids: tuple[str, ...], times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The rival law's reference windows of the substeps at ``times`` (n,): positions
        and velocities (N, n, H, 2) at ``times[j] + law.tau``; the law's memory is
        reordered to ``ids`` first."""
        law = self.law
        assert law is not None  # the caller checked
        if ids != self._law_ids:
            before = {vid: q for q, vid in enumerate(self._law_ids)}
            law.select(np.array([before.get(vid, -1) for vid in ids], dtype=np.int64))
            self._law_ids = ids
        tau = np.asarray(law.tau, dtype=np.float64)
        when = (times[:, None] + tau[None, :]).ravel()
        P, V = self._references(ids, when)
        shape = (len(ids), times.shape[0], tau.shape[0], 2)
        return P.reshape(shape), V.reshape(shape)

    def _law_rate_into(
        self, X: np.ndarray, U: np.ndarray, windows: tuple[np.ndarray, np.ndarray], j: int,
        phi: np.ndarray,
    ) -> None:  # fmt: skip
        """Substep ``j``'s saturated nominal rate of the rival law into ``phi`` (N, 2)."""
        law = self.law
        assert law is not None  # the caller checked
        P, V = windows
        window = RefWindow(np.asarray(law.tau, dtype=np.float64), P[:, j], V[:, j])
        phi[:] = self.kernel.limit(U, law.rates(X, U, window, self.dt), self.dt)

    def _law_substeps(
        self,
        X: np.ndarray,
        U: np.ndarray,
        windows: tuple[np.ndarray, np.ndarray],
        udot: np.ndarray,
        summary: np.ndarray,
    ) -> float:
        """The substeps of one SUMO step with a rival law and no filter (in place, as
        :meth:`FleetKernel.substeps_into`); the law's and the plant's wall time [s]."""
        c0 = time.perf_counter()
        phi = np.empty_like(udot)
        for j in range(self.substeps):
            self._law_rate_into(X, U, windows, j, phi)
            udot[:] = phi
            self.kernel.limit_advance_into(X, U, udot, self.dt)
            summary[0] = np.fmax(summary[0], np.abs(udot - phi).max(axis=1))
        return time.perf_counter() - c0

    def _beside(
        self, ids: tuple[str, ...], world: Snapshot, Xs: np.ndarray, egos: list[int] | None = None
    ) -> np.ndarray:
        """The filter's beside table of this step (:func:`cosim.control.relations.beside_rows`):
        empty without a rule or without the snapshot's lanes. ``egos``: each vehicle's
        snapshot row (-1 for none), when the caller has them."""
        if (
            self.rule is None
            or world.lanes is None
            or world.movements is None
            or world.sizes is None
            or Xs.shape[0] == 0
        ):
            return np.zeros((0, N_COLUMNS))
        if egos is None:
            egos = [world.rows.get(i, -1) for i in ids]
        return beside_rows(
            self.rule, egos, Xs, world.lanes, world.movements, world.sizes, offset=len(ids)
        )

    def _crossing(
        self, ids: tuple[str, ...], world: Snapshot, Xs: np.ndarray, egos: list[int]
    ) -> tuple[np.ndarray, bool]:
        """The filter's crossing table of this step and whether it is the relation's
        (:func:`cosim.control.relations.crossing_pairs`): only with ``crossing_barrier =
        "backup"``; without a rule or the snapshot's lanes, (empty, False): the filter then
        picks crossing pairs by heading alone."""
        safety = self.safety
        if safety is None or safety.params.crossing_barrier != "backup":
            return NO_CROSSING, False
        if (
            self.rule is None
            or world.lanes is None
            or world.movements is None
            or world.sizes is None
        ):
            return NO_CROSSING, False
        p = safety.params
        table = crossing_pairs(
            self.rule, egos, Xs, world.lanes, world.movements, world.sizes, len(ids),
            world.automated, p.sensing_radius, p.cone_heading_tol,
        )  # fmt: skip
        return table, True

    def _warm_starts(self, ids: tuple[str, ...]) -> np.ndarray:
        """Warm starts for the vehicles ``ids``: each its own from the last step, or none.

        Keyed by vehicle, not by row: a warm start decides which active set the exact QP
        tries first, and a different (still optimal) set can change the last bits of the
        result. A row's warm start belonging to whichever vehicle had the row before
        made a vehicle's motion depend on which others shared its fleet.
        """
        saved = dict(zip(self._warm_ids, self._warm, strict=True))
        warm = np.full((len(ids), 2), -1, dtype=np.int64)
        for q, vid in enumerate(ids):
            if vid in saved:
                warm[q] = saved[vid]
        self._warm_ids = ids
        return warm

    def _filtered_substeps(
        self,
        ids: tuple[str, ...],
        world: Snapshot,
        X: np.ndarray,
        U: np.ndarray,
        R: np.ndarray,
        Rdot: np.ndarray,
        udot: np.ndarray,
        counts: np.ndarray,
        summary: np.ndarray,
        windows: tuple[np.ndarray, np.ndarray] | None = None,
    ) -> tuple[float, float]:
        """The substeps of one SUMO step with the safety filter; (NR s, filter s) of wall time.

        ``windows``: the rival law's reference windows (:meth:`_windows`), None for the
        kernel's NR law."""
        safety = self.safety
        assert safety is not None  # the caller checked
        N, n, dt = len(ids), self.substeps, self.dt
        M = world.X.shape[0]
        # the filter's rows: this fleet's vehicles first, then every row of the snapshot
        automated, controlled, identity, neighbour, egos = self._filter_rows_of(ids, world, M)
        Xs = np.ascontiguousarray(world.X, dtype=np.float64)
        Us = np.ascontiguousarray(world.U, dtype=np.float64)
        beside = self._beside(ids, world, Xs, egos)
        crossing, related = self._crossing(ids, world, Xs, egos)
        # cbf.backup_rows = "python" places the backup rows in Python: SafetyFilter.filter
        fast = safety.backend == "fast" and not safety.python_rows
        if fast and self._warm_ids != ids:
            self._warm = self._warm_starts(ids)
        if fast and self.fused and windows is None:
            return self._fused_substeps(
                Xs, Us, automated, identity, neighbour, controlled, X, U, R, Rdot, udot, counts,
                summary, beside, crossing, related,
            )  # fmt: skip
        X_all = np.empty((N + M, 6))
        U_all = np.empty((N + M, 2))
        Phi_all = np.empty((N + M, 2))
        phi = np.empty((N, 2))
        if fast:
            K = self._filter_rows
            V = np.empty((N, 2))
            slack = np.empty(N)
            active = np.empty((N, K + 4), dtype=np.bool_)
            status = np.empty(N, dtype=np.int8)
            nbr = np.empty((N, K), dtype=np.int64)
            dist = np.empty((N, K))
            H1 = np.empty((N, K))
            H2 = np.empty((N, K))
            dropped = np.empty(N, dtype=np.int64)
        kernel, warm, prm, sw = self.kernel, self._warm, self._filter_prm, self._filter_sw
        nr_s = qp_s = 0.0
        for j in range(n):
            c0 = time.perf_counter()
            if windows is None:
                kernel.begin_substep_into(X, U, R, Rdot, j, dt, phi, Xs, Us, X_all, U_all, Phi_all)
            else:  # the rows begin_substep_into writes, with the rival law's rate
                self._law_rate_into(X, U, windows, j, phi)
                X_all[:N], U_all[:N], Phi_all[:N] = X, U, phi
                U_all[N:], Phi_all[N:] = Us, 0.0
                extrapolate_rows(Xs, Us, j * dt, X_all, N)
            c1 = time.perf_counter()
            if fast:
                n_invalid = filter_fleet(
                    X_all,
                    U_all,
                    Phi_all,
                    automated,
                    identity,
                    neighbour,
                    controlled,
                    prm,
                    sw,
                    warm,
                    udot,
                    V,
                    slack,
                    active,
                    status,
                    nbr,
                    dist,
                    H1,
                    H2,
                    dropped,
                    beside,
                    crossing,
                    related,
                )
                if n_invalid:
                    log.warning("%d of %d vehicles have non-finite data; excluded", n_invalid, M)
            else:
                res = safety.filter(
                    X_all, U_all, Phi_all, automated, controlled, identity, neighbour, beside,
                    crossing if related else None,
                )  # fmt: skip
                udot[:] = res.udot
                status, slack, H1, dist = res.status, res.slack, res.h1, res.distance
            c2 = time.perf_counter()
            kernel.end_substep_into(X, U, udot, phi, dt, status, slack, H1, dist, counts, summary)
            nr_s += (c1 - c0) + (time.perf_counter() - c2)
            qp_s += c2 - c1
        return nr_s, qp_s

    def _filter_rows_of(self, ids: tuple[str, ...], world: Snapshot, M: int) -> _FilterRows:
        """The filter's row data of the vehicles ``ids`` and the snapshot's ``M`` rows (the
        egos first): each ego's identity is its snapshot row (``-1 - q`` for none), never
        a neighbour; snapshot rows are neighbours; the egos and the cooperative snapshot
        rows take their share of a pair row. Kept while the ids, the snapshot's rows and
        its cooperative flags stay (the compiled calls only read them)."""
        cooperative = world.cooperative
        flags = cooperative.tobytes()
        key = self._filter_key
        if (
            key is not None
            and key[0] == ids
            and key[2] == M
            and key[3] == flags
            and key[1] == world.rows
        ):
            return self._filter_index
        rows, N = world.rows, len(ids)
        identity = np.concatenate([[rows.get(i, -1 - q) for q, i in enumerate(ids)], np.arange(M)])
        self._filter_key = (ids, dict(rows), M, flags)
        self._filter_index = _FilterRows(
            np.concatenate([np.ones(N, dtype=bool), cooperative]),
            np.arange(N, dtype=np.int64),
            identity.astype(np.int64),
            np.concatenate([np.zeros(N, dtype=bool), np.ones(M, dtype=bool)]),
            [rows.get(i, -1) for i in ids],
        )
        return self._filter_index

    def _fused_substeps(
        self,
        Xs: np.ndarray,
        Us: np.ndarray,
        automated: np.ndarray,
        identity: np.ndarray,
        neighbour: np.ndarray,
        controlled: np.ndarray,
        X: np.ndarray,
        U: np.ndarray,
        R: np.ndarray,
        Rdot: np.ndarray,
        udot: np.ndarray,
        counts: np.ndarray,
        summary: np.ndarray,
        beside: np.ndarray,
        crossing: np.ndarray,
        related: bool,
    ) -> tuple[float, float]:
        """:meth:`_filtered_substeps` in one compiled call; (NR s, filter s) of wall time,
        the call's wall time split by the CPU cycles the call counted in each part."""
        pk = self.kernel.packed
        cycles = np.zeros(2, dtype=np.int64)
        c0 = time.perf_counter()
        n_invalid = fused_substeps()(
            X, U, R, Rdot, Xs, Us, automated, identity, neighbour, controlled, pk.Ppred,
            pk.Pplant, pk.TP, pk.LIM, pk.law, pk.n, pk.frozen, pk.newton, self.dt, self.substeps,
            self._filter_prm, self._filter_sw, self._filter_rows, self._warm, udot, counts,
            summary, cycles, beside, crossing, related,
        )  # fmt: skip
        wall = time.perf_counter() - c0
        if n_invalid:
            log.warning("%d of %d vehicles have non-finite data; excluded", n_invalid, Xs.shape[0])
        total = int(cycles[NR_CYCLES] + cycles[QP_CYCLES])
        share = int(cycles[NR_CYCLES]) / total if total > 0 else 1.0
        return wall * share, wall * (1.0 - share)
