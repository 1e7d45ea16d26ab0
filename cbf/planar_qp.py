r"""Exact solver of the filter's two-variable QP (compiled active-set enumeration).

The QP of one vehicle is, in the scaled variable ``z = W^(1/2) v``::

    minimise |z|^2   subject to   g_k . z >= b_k,  k = 1..m

(spacing rows and the four sides of the input-rate box). In two dimensions the
optimum has at most two active rows with independent normals (Caratheodory), so
it is one of: z = 0, the projection onto one row, or the vertex of two rows. Each
candidate is accepted by the KKT conditions (primal feasible, multipliers >= 0),
which are sufficient for this convex problem, so the first accepted candidate is
*the* optimum, not an approximation. Only rows violated at z = 0 (b > 0) can be
single active rows, and every optimal pair contains one (if both had b <= 0,
``|z|^2 = lk b_k + ll b_l <= 0``), which prunes the enumeration. The previous
call's active set is tried first (warm start); if it still satisfies KKT the
solve costs O(m).

Rows are normalised to unit normals, so the tolerances are in units of z.
No candidate passing KKT means the rows are infeasible.

The compiled functions live in :mod:`cbf._kernel_core` (one module, so numba's
on-disk cache cannot go stale); :class:`PlanarQP` is their Python face.
"""

from __future__ import annotations

import numpy as np

from cbf._kernel_core import (
    FEAS_TOL,
    LAM_TOL,
    PARALLEL_TOL,
    STATUS_INFEASIBLE,
    STATUS_OPTIMAL,
    ZERO_ROW,
    solve_batch,
    solve_scaled,
)
from cbf.results import QPSolution

__all__ = [
    "FEAS_TOL",
    "LAM_TOL",
    "PARALLEL_TOL",
    "STATUS_INFEASIBLE",
    "STATUS_OPTIMAL",
    "ZERO_ROW",
    "PlanarQP",
    "solve_batch",
    "solve_scaled",
]


def _as(a, shape: tuple[int, ...]) -> np.ndarray:
    return np.ascontiguousarray(a, dtype=np.float64).reshape(shape)


class PlanarQP:
    """Python face of the exact solver for one QP (same signature as ReferenceQP).

    Parameters
    ----------
    n_rows : int
        Number K of spacing rows.
    sqrt_weights : (2,) array_like
        Square roots of the cost weights.
    """

    def __init__(self, n_rows: int, sqrt_weights) -> None:
        self.n_rows = int(n_rows)
        self.sw = np.asarray(sqrt_weights, dtype=np.float64).reshape(2).copy()
        self._warm = np.full((1, 2), -1, dtype=np.int64)
        self._status = np.zeros(1, dtype=np.int64)
        self._shapes = ((1, self.n_rows, 2), (1, self.n_rows), (1, 2))

    def solve(self, G, b, lo, hi) -> QPSolution:
        """Solve ``min |W^(1/2) v|^2 s.t. G v >= b, lo <= v <= hi`` (warm-started)."""
        sg, sb, s2 = self._shapes
        V = np.empty((1, 2))
        lam = np.empty((1, self.n_rows + 4))
        solve_batch(
            _as(G, sg),
            _as(b, sb),
            _as(lo, s2),
            _as(hi, s2),
            self.sw,
            self._warm,
            V,
            lam,
            self._status,
        )
        return QPSolution(bool(self._status[0] == STATUS_OPTIMAL), V[0], lam[0])
