r"""Integral-CBF safety filter for a fleet of vehicles (arXiv 2006.16936, section 5).

The tracker's input u = (a, delta) is a state with ``udot = phi`` (the NR flow
rate). The filter returns ``udot = phi + v`` with, per vehicle,

    v* = argmin  v^T W v
         s.t.    G_k v >= b_k                (spacing rows, one per neighbour)
                 lo <= v <= hi               (input barriers and rate bounds)

built from :mod:`cbf.barriers` and solved exactly by :mod:`cbf.planar_qp`
(``backend="fast"``) or by the cvxpy reference (``backend="reference"``). All N
vehicles are assembled and solved in two compiled calls; there is no Python work
per vehicle on the fast path.

Exchange is through plain arrays: plant states ``X`` (M, 6) =
(X, Y, psi, vx, vy, omega), inputs ``U`` (M, 2) and rates ``Phi`` (M, 2) of every
vehicle the caller knows (its own, other fleets', SUMO-driven ones). Rows of
vehicles not being filtered are neighbours only; their ``Phi`` is the rate they
are assumed to apply (zero for a SUMO-driven vehicle: constant input).
"""

from __future__ import annotations

import logging
import time

import numpy as np

from cbf._kernel_core import (
    BDLAT,
    BJ,
    BMX,
    BMY,
    BQ,
    BREACH,
    N_BESIDE,
    STATUS_OPTIMAL,
    check_beside,
    finite_rows,
    solve_batch,
)
from cbf.barriers import assemble_rows, backup_rows
from cbf.errors import FilterInputError
from cbf.filter_kernel import fallback, filter_fleet
from cbf.params import FilterParams
from cbf.reference_qp import ReferenceQP
from cbf.results import FilterStatus, FleetResult, make_fleet_result

log = logging.getLogger(__name__)

BACKENDS = ("fast", "reference")
REFERENCE_ZERO = 1e-9  # |v| below this from the interior-point reference is zero
NO_BESIDE = np.zeros((0, N_BESIDE))
NO_BESIDE.setflags(write=False)
NO_CROSSING = np.zeros((0, 2), dtype=np.int64)
NO_CROSSING.setflags(write=False)
_BESIDE_PROBLEMS = {
    1: "contains non-finite values: expected finite numbers",
    2: "column 0 (ego slot) = {q!r}: expected an integer in [0, {N})",
    3: "column 1 (neighbour row) = {j!r}: expected an integer in [0, {M})",
    4: "is not sorted by the ego slot (column 0)",
    5: "columns 2:4 (lateral normal) have norm {norm!r}: expected unit vectors",
    6: "columns 4:6 (lateral distance, reach) = {rest!r}: expected values >= 0",
}


def beside_table(beside, N: int, M: int) -> np.ndarray:
    """The beside-pair table (P, 6) of a filter call, checked (``SafetyFilter.filter``).

    Columns: ego slot q (an index into ``controlled``), neighbour row j, lateral unit
    normal (mx, my) pointing from the neighbour to the ego, lateral distance d_lat [m]
    the pair keeps, along-track reach [m] of the row; rows sorted by q.
    """
    if beside is None:
        return NO_BESIDE
    tab = np.ascontiguousarray(beside, dtype=np.float64)
    if tab.ndim != 2 or tab.shape[1] != N_BESIDE:
        raise FilterInputError(f"beside has shape {tab.shape}: expected (P, {N_BESIDE})")
    code, p = check_beside(tab, N, M)
    if code:
        row = tab[p]
        text = _BESIDE_PROBLEMS[code].format(
            q=row[BQ], j=row[BJ], N=N, M=M, norm=float(np.hypot(row[BMX], row[BMY])),
            rest=(row[BDLAT], row[BREACH]),
        )  # fmt: skip
        raise FilterInputError(f"beside row {p} {text}")
    return tab


def crossing_table(crossing, N: int, M: int) -> tuple[np.ndarray, bool]:
    """The crossing-pair table (C, 2) of a filter call, checked, and whether it was given.

    Rows ``(q, j)``: ego slot q (an index into ``controlled``), neighbour row j, the pairs
    the relation rule relates as crossing, sorted by q. Only ``crossing_barrier =
    "backup"`` reads it: given, only these pairs get backup rows; None, crossing pairs are
    picked by heading alone (a call without lanes).
    """
    if crossing is None:
        return NO_CROSSING, False
    tab = np.asarray(crossing)
    if tab.size == 0:
        return NO_CROSSING, True
    if tab.ndim != 2 or tab.shape[1] != 2:
        raise FilterInputError(f"crossing has shape {tab.shape}: expected (C, 2)")
    if not np.issubdtype(tab.dtype, np.integer):
        raise FilterInputError(f"crossing has dtype {tab.dtype}: expected integer indices")
    tab = np.ascontiguousarray(tab, dtype=np.int64)
    q, j = tab[:, 0], tab[:, 1]
    bad = np.flatnonzero((q < 0) | (q >= N) | (j < 0) | (j >= M))
    if bad.size:
        p = int(bad[0])
        raise FilterInputError(
            f"crossing row {p} = {tab[p].tolist()}: expected an ego slot in [0, {N}) and a "
            f"row in [0, {M})"
        )
    if np.any(np.diff(q) < 0):
        raise FilterInputError("crossing: rows must be sorted by the ego slot (column 0)")
    return tab, True


def _array(a, tail: tuple[int, ...], name: str, M: int | None = None) -> np.ndarray:
    arr = np.ascontiguousarray(a, dtype=np.float64)
    shape = arr.shape
    if shape[1:] != tail or len(shape) != 1 + len(tail) or (M is not None and shape[0] != M):
        want = ", ".join(["M" if M is None else str(M), *map(str, tail)])
        raise FilterInputError(f"{name} has shape {shape}: expected ({want})")
    return arr


def kinematic_state(x, y, psi, speed, yaw_rate=0.0, accel=0.0, wheelbase=2.8):
    """Plant-state and input rows for a vehicle known only by pose and speed.

    For SUMO-driven neighbours: ``vy = 0`` and the steering angle that gives the
    yaw rate on the kinematic curvature model, ``delta = atan(L omega / V)``.

    Parameters
    ----------
    x, y : array_like
        Centre-of-gravity position [m].
    psi : array_like
        Heading [rad], counter-clockwise from the x axis.
    speed : array_like
        Speed [m/s].
    yaw_rate : array_like
        Yaw rate [rad/s].
    accel : array_like
        Longitudinal acceleration [m/s^2].
    wheelbase : float
        L [m], as in ``FilterParams.wheelbase``.

    Returns
    -------
    X : (M, 6) ndarray
        Plant-state rows.
    U : (M, 2) ndarray
        Input rows (a, delta).
    """
    x, y, psi, speed, yaw_rate, accel = np.broadcast_arrays(
        *(
            np.atleast_1d(np.asarray(q, dtype=np.float64))
            for q in (x, y, psi, speed, yaw_rate, accel)
        )
    )
    X = np.stack([x, y, psi, speed, np.zeros_like(x), yaw_rate], axis=1)
    with np.errstate(divide="ignore", invalid="ignore"):
        delta = np.where(np.abs(speed) > 0.1, np.arctan(wheelbase * yaw_rate / speed), 0.0)
    return X, np.stack([accel, delta], axis=1)


class SafetyFilter:
    """Safety filter built once and reused every control step.

    Parameters
    ----------
    params : FilterParams
        Barrier gains, bounds, K, responsibility split.
    backend : {"fast", "reference"}
        Exact compiled solver (the control loop) or cvxpy + Clarabel (reference).
    """

    def __init__(self, params: FilterParams | None = None, backend: str = "fast") -> None:
        self.params = FilterParams() if params is None else params
        if not isinstance(self.params, FilterParams):
            raise FilterInputError(f"params = {params!r}: expected a FilterParams")
        if backend not in BACKENDS:
            raise FilterInputError(f"backend = {backend!r}: expected one of {BACKENDS}")
        self.backend = backend
        self._prm = self.params.vector()
        self._sw = self.params.sqrt_weights()
        self._K = self.params.max_neighbours
        self._reference = ReferenceQP(self._K, self._sw) if backend == "reference" else None
        self._warm = np.full((0, 2), -1, dtype=np.int64)
        self._automated = np.ones(0, dtype=np.bool_)
        # crossing_barrier = "backup" with backup_rows = "python": the rows are assembled,
        # then the crossing pairs' rows replaced in Python (cbf.barriers.backup_rows, the
        # reference), on either backend; "compiled" places them in assemble_rows
        self.python_rows = (
            self.params.crossing_barrier == "backup" and self.params.backup_rows == "python"
        )

    def filter(
        self, X, U, Phi, automated=None, controlled=None, identity=None, neighbour=None,
        beside=None, crossing=None,
    ) -> FleetResult:  # fmt: skip
        """Filter the nominal rates of the controlled vehicles.

        Parameters
        ----------
        X : (M, 6) array_like
            Plant states of every known vehicle (X [m], Y [m], psi [rad],
            vx [m/s], vy [m/s], omega [rad/s]).
        U : (M, 2) array_like
            Inputs (a [m/s^2], delta [rad]).
        Phi : (M, 2) array_like
            Nominal rates of the controlled vehicles, assumed rates of the others
            (jerk [m/s^3], steering rate [rad/s]).
        automated : (M,) bool array_like, optional
            True for automated (cooperative) vehicles; default all True. A pair
            with a non-automated neighbour puts the whole correction on the ego.
        controlled : (N,) int array_like, optional
            Indices of the vehicles to filter; default all automated ones.
        identity : (M,) int array_like, optional
            Physical vehicle of each row (default: every row its own). Rows with
            the same identity never constrain each other, so a caller may pass a
            vehicle twice: once as the ego (current state) and once as the
            neighbour others see (e.g. extrapolated from a shared snapshot).
        neighbour : (M,) bool array_like, optional
            Rows that may act as neighbours (default all). An ego row that is
            False here constrains nobody (its neighbour copy does).
        beside : (P, 6) array_like, optional
            Pairs the relation rule classifies ``beside`` (:func:`beside_table`): the
            lateral-clearance row instead of the spacing row (docs/safety_filter.md,
            section 3). Default none: every pair keeps the spacing row.
        crossing : (C, 2) int array_like, optional
            Pairs ``(q, j)`` the relation rule relates as crossing, sorted by q
            (:func:`crossing_table`): with ``crossing_barrier = "backup"`` only these get
            the backup row (a pair the rule relates as following keeps h1 whatever its
            headings). Default none: crossing pairs by heading alone.

        Returns
        -------
        FleetResult
            One entry per controlled vehicle, in the order of ``controlled``.
        """
        t0 = time.perf_counter()
        X = _array(X, (6,), "X")
        M = X.shape[0]
        U = _array(U, (2,), "U", M)
        Phi = _array(Phi, (2,), "Phi", M)
        if automated is None:
            coop = self._all_automated(M)
        else:
            coop = np.ascontiguousarray(automated, dtype=np.bool_)
            if coop.shape != (M,):
                raise FilterInputError(f"automated has shape {coop.shape}: expected ({M},)")
        if controlled is None:
            ctrl = np.flatnonzero(coop)
        else:
            ctrl = np.ascontiguousarray(controlled, dtype=np.int64).reshape(-1)
        if identity is None:
            ident = np.arange(M, dtype=np.int64)
        else:
            ident = np.ascontiguousarray(identity, dtype=np.int64)
            if ident.shape != (M,):
                raise FilterInputError(f"identity has shape {ident.shape}: expected ({M},)")
        if neighbour is None:
            nb = np.ones(M, dtype=np.bool_)
        else:
            nb = np.ascontiguousarray(neighbour, dtype=np.bool_)
            if nb.shape != (M,):
                raise FilterInputError(f"neighbour has shape {nb.shape}: expected ({M},)")
        N, K = ctrl.shape[0], self._K
        tab = beside_table(beside, N, M)
        xtab, related = crossing_table(crossing, N, M)
        if self._warm.shape[0] != N:
            self._warm = np.full((N, 2), -1, dtype=np.int64)
        # fresh arrays per call: the result owns them and freezes them in place
        udot = np.empty((N, 2))
        V = np.empty((N, 2))
        slack = np.empty(N)
        active = np.empty((N, K + 4), dtype=np.bool_)
        status = np.empty(N, dtype=np.int8)
        nbr = np.empty((N, K), dtype=np.int64)
        dist = np.empty((N, K))
        H1 = np.empty((N, K))
        H2 = np.empty((N, K))
        dropped = np.empty(N, dtype=np.int64)
        if self._reference is None and not self.python_rows:
            n_invalid = filter_fleet(
                X,
                U,
                Phi,
                coop,
                ident,
                nb,
                ctrl,
                self._prm,
                self._sw,
                self._warm,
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
                tab,
                xtab,
                related,
            )
        else:
            n_invalid = self._reference_call(
                X,
                U,
                Phi,
                coop,
                ident,
                nb,
                ctrl,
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
                tab,
                xtab,
                related,
            )
        if n_invalid < 0:
            raise FilterInputError(f"controlled = {ctrl!r}: indices must lie in [0, {M})")
        if n_invalid:
            log.warning("%d of %d vehicles have non-finite data; excluded", n_invalid, M)
        return make_fleet_result(
            status=status,
            udot=udot,
            v=V,
            slack=slack,
            active=active,
            neighbours=nbr,
            distance=dist,
            h1=H1,
            barrier=H2,
            dropped=dropped,
            invalid_vehicles=int(n_invalid),
            solve_time_s=time.perf_counter() - t0,
        )

    def _all_automated(self, M: int) -> np.ndarray:
        """Read-only all-True mask of length M (cached: the default of every call)."""
        mask = self._automated
        if mask.shape[0] != M:
            mask = np.ones(M, dtype=np.bool_)
            mask.setflags(write=False)
            self._automated = mask
        return mask

    def _reference_call(
        self,
        X,
        U,
        Phi,
        coop,
        ident,
        nb,
        ctrl,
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
    ) -> int:
        """Same rows, statuses and fallback as the fast path; QPs solved by cvxpy (the
        reference backend) or by the compiled planar QP (the fast backend with
        ``python_rows``: the backup rows of crossing pairs replace their spacing rows)."""
        M, N, K = X.shape[0], ctrl.shape[0], self._K
        if N and (ctrl.min() < 0 or ctrl.max() >= M):
            return -1
        valid = np.empty(M, dtype=np.bool_)
        finite_rows(X, U, Phi, valid)
        G, b = np.empty((N, K, 2)), np.empty((N, K))
        lo, hi = np.empty((N, 2)), np.empty((N, 2))
        hold = np.empty(N, dtype=np.bool_)
        dropped[:] = assemble_rows(
            X,
            U,
            Phi,
            coop,
            ident,
            nb,
            valid,
            ctrl,
            self._prm,
            G,
            b,
            nbr,
            dist,
            H1,
            H2,
            lo,
            hi,
            hold,
            beside,
            crossing,
            related,
        )
        if self.python_rows:
            listed = crossing if related else None
            backup_rows(X, U, Phi, coop, ctrl, nbr, beside, self.params, G, b, hold, listed)
        reference = self._reference
        ego_ok = valid[ctrl]
        lam = np.zeros((N, K + 4))
        V[:] = 0.0
        optimal = np.zeros(N, dtype=bool)
        if reference is None:
            qs = np.flatnonzero(ego_ok)
            code = np.empty(qs.size, dtype=np.int64)
            Vq, lamq = np.empty((qs.size, 2)), np.empty((qs.size, K + 4))
            warm = np.ascontiguousarray(self._warm[qs])
            solve_batch(
                np.ascontiguousarray(G[qs]), np.ascontiguousarray(b[qs]),
                np.ascontiguousarray(lo[qs]), np.ascontiguousarray(hi[qs]),
                self._sw, warm, Vq, lamq, code,
            )  # fmt: skip
            self._warm[qs] = warm
            optimal[qs] = code == STATUS_OPTIMAL
            V[qs], lam[qs] = Vq, lamq
        else:
            for q in np.flatnonzero(ego_ok):
                sol = reference.solve(G[q], b[q], lo[q], hi[q])
                optimal[q] = sol.optimal
                # interior-point noise below REFERENCE_ZERO counts as "unchanged"
                V[q] = np.where(np.abs(sol.v) < REFERENCE_ZERO, 0.0, sol.v)
                lam[q] = np.where(sol.multipliers < REFERENCE_ZERO, 0.0, sol.multipliers)
        udot[:] = Phi[ctrl] + V
        status[:] = np.where(np.all(V == 0.0, axis=1), FilterStatus.INACTIVE, FilterStatus.ACTIVE)
        status[hold] = FilterStatus.HOLD
        slack[:] = 0.0
        bad = ~optimal
        if bad.any():
            self._fallback(ctrl, U, Phi, ego_ok, bad, G, b, lo, hi, V, udot, slack, lam, status)
        active[:] = lam > 0.0
        return int(M - np.count_nonzero(valid))

    def _fallback(
        self, ctrl, U, Phi, ego_ok, bad, G, b, lo, hi, V, udot, slack, lam, status
    ) -> None:
        """The fast path's fallback (:func:`cbf._kernel_core.fallback`)."""
        jmax = self.params.bounds.jerk_max
        for q in np.flatnonzero(bad):
            i = ctrl[q]
            lam[q] = 0.0
            if ego_ok[q]:
                slack[q] = fallback(
                    U[i], Phi[i], self._prm, G[q], b[q], lo[q], hi[q], udot[q], V[q]
                )
                status[q] = FilterStatus.INFEASIBLE
                log.debug("vehicle %d: QP infeasible, fallback braking, slack %.3g", i, slack[q])
            else:
                udot[q] = (-jmax, 0.0)
                V[q] = 0.0
                slack[q] = 0.0
                status[q] = FilterStatus.INVALID_INPUT
