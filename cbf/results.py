"""Frozen results of the safety filter: per fleet call and per vehicle.

Results are data: every solve returns one, never ``None``, never NaN. Arrays are
made read-only so a result cannot be changed after the fact.
"""

from __future__ import annotations

import dataclasses
import enum
from dataclasses import dataclass

import numpy as np


class FilterStatus(enum.IntEnum):
    """Outcome of filtering one vehicle."""

    INACTIVE = 0  # nominal rate was safe: output equals the nominal exactly
    ACTIVE = 1  # QP solved, output differs from the nominal
    INFEASIBLE = 2  # rows infeasible: fallback (braking or escape forward; tracker steering)
    INVALID_INPUT = 3  # non-finite ego state, input or nominal: fallback, no NaN out
    HOLD = 4  # at rest on its brakes, standstill rule applied: holds, QP solved (not an emergency)


@dataclass(frozen=True)
class QPSolution:
    """Outcome of one QP solve (either path).

    Attributes
    ----------
    optimal : bool
        True if the rows were feasible and the minimiser was found.
    v : (2,) ndarray
        Minimiser (zeros when not optimal).
    multipliers : (K + 4,) ndarray
        Dual values (spacing rows, then a >= lo, a <= hi, delta >= lo, delta <= hi).
    """

    optimal: bool
    v: np.ndarray
    multipliers: np.ndarray


@dataclass(frozen=True)
class FilterResult:
    """Filter outcome of one vehicle.

    Attributes
    ----------
    status : FilterStatus
        See :class:`FilterStatus` (HOLD: see docs/safety_filter.md, standstill rule).
    udot : (2,) ndarray
        Safe input rate (jerk [m/s^3], steering rate [rad/s]) = nominal + v.
    v : (2,) ndarray
        Correction applied to the nominal rate (same units).
    slack : float
        Largest violation [m/s^3] of a spacing row by ``udot``; 0 unless the
        status is INFEASIBLE (the only place slack is used).
    active : (K + 4,) bool ndarray
        Rows with a positive multiplier (spacing rows, then a >= lo, a <= hi,
        delta >= lo, delta <= hi).
    neighbours : (K,) int ndarray
        Index (into the call's vehicle arrays) of the neighbour of each spacing
        row, -1 for a neutralised row.
    distance : (K,) ndarray
        Centre-of-gravity distance of each row's neighbour [m] (inf if unused).
    h1 : (K,) ndarray
        Braking-aware barrier value of each row [m/s].
    barrier : (K,) ndarray
        Barrier h2 enforced by each row [m/s^2].
    solve_time_s : float
        Wall time of the call divided by the number of vehicles filtered [s]
        (measured, never used to decide anything).
    """

    status: FilterStatus
    udot: np.ndarray
    v: np.ndarray
    slack: float
    active: np.ndarray
    neighbours: np.ndarray
    distance: np.ndarray
    h1: np.ndarray
    barrier: np.ndarray
    solve_time_s: float


@dataclass(frozen=True)
class FleetResult:
    """Filter outcome of N vehicles filtered in one call (arrays over vehicles).

    Attributes
    ----------
    status : (N,) int8 ndarray
        :class:`FilterStatus` codes.
    udot, v : (N, 2) ndarray
        Safe rate and correction (see :class:`FilterResult`).
    slack : (N,) ndarray
        Row violation [m/s^3] (0 when the QP was feasible).
    active : (N, K + 4) bool ndarray
        Active rows.
    neighbours : (N, K) int ndarray
        Row neighbours (-1 unused).
    distance, h1, barrier : (N, K) ndarray
        Per-row distance [m], h1 [m/s], h2 [m/s^2].
    dropped : (N,) int ndarray
        Neighbours inside the sensing radius left out because all K rows were used.
    invalid_vehicles : int
        Vehicles in the call with non-finite data (excluded as neighbours).
    solve_time_s : float
        Wall time of the whole call [s].
    """

    status: np.ndarray
    udot: np.ndarray
    v: np.ndarray
    slack: np.ndarray
    active: np.ndarray
    neighbours: np.ndarray
    distance: np.ndarray
    h1: np.ndarray
    barrier: np.ndarray
    dropped: np.ndarray
    invalid_vehicles: int
    solve_time_s: float

    def __len__(self) -> int:
        return int(self.status.shape[0])

    def count(self, status: FilterStatus) -> int:
        """Number of vehicles with the given status."""
        return int(np.count_nonzero(self.status == int(status)))

    def vehicle(self, q: int) -> FilterResult:
        """Result of the q-th filtered vehicle as a :class:`FilterResult`."""
        n = max(len(self), 1)
        return FilterResult(
            status=FilterStatus(int(self.status[q])),
            udot=self.udot[q],
            v=self.v[q],
            slack=float(self.slack[q]),
            active=self.active[q],
            neighbours=self.neighbours[q],
            distance=self.distance[q],
            h1=self.h1[q],
            barrier=self.barrier[q],
            solve_time_s=self.solve_time_s / n,
        )


def make_fleet_result(**fields) -> FleetResult:
    """Build a :class:`FleetResult`, marking the (freshly allocated) arrays read-only.

    The arrays are owned by the result (the filter allocates them per call), so
    they are frozen in place rather than copied. The instance is filled through
    its ``__dict__`` in one step (what the generated frozen ``__init__`` does field
    by field, at a tenth of the cost); the field set is checked, so a missing or
    misspelt field still fails.
    """
    if fields.keys() != _FLEET_FIELDS:
        raise TypeError(f"FleetResult fields {sorted(fields)}: expected {sorted(_FLEET_FIELDS)}")
    for value in fields.values():
        if isinstance(value, np.ndarray):
            value.setflags(write=False)
    result = object.__new__(FleetResult)
    result.__dict__.update(fields)
    return result


_FLEET_FIELDS = frozenset(f.name for f in dataclasses.fields(FleetResult))
