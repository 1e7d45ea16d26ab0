"""Reference formulation of the filter QP in cvxpy (DPP, Clarabel).

Built once with a fixed row count; every solve only writes ``Parameter`` values,
so cvxpy reuses its canonicalisation (``problem.is_dpp()`` holds). Unused spacing
rows are neutralised as ``0 . v >= -1``. This path is the specification the fast
path (:mod:`cbf.planar_qp`) is tested against; it is too slow for the loop
(about a millisecond per solve). cvxpy is imported when the first ReferenceQP is
built (1-2 s of start-up every process that never uses it would pay).
"""

from __future__ import annotations

import logging
import warnings

import numpy as np

from cbf.errors import FilterInputError
from cbf.planar_qp import ZERO_ROW
from cbf.results import QPSolution

log = logging.getLogger(__name__)

NEUTRAL_RHS = -1.0  # right-hand side of a neutralised row (0 . v >= -1)


class ReferenceQP:
    """``min |W^(1/2) v|^2 s.t. G v >= b, lo <= v <= hi`` in cvxpy with Clarabel.

    Parameters
    ----------
    n_rows : int
        Number K of spacing rows (fixed).
    sqrt_weights : (2,) array_like
        Square roots of the cost weights.
    solver_options : dict, optional
        Extra keyword arguments for ``problem.solve`` (tolerances).
    """

    def __init__(self, n_rows: int, sqrt_weights, solver_options: dict | None = None) -> None:
        import cvxpy as cp

        self._cp = cp
        self.n_rows = int(n_rows)
        # Scaled variable z = W^(1/2) v: the objective is |z|^2 (P = 2 I for
        # Clarabel, well conditioned whatever the weights); the rows are scaled to
        # match. Both sum_squares(multiply(sw, v)) and quad_form(v, W) in v stalled
        # or lost accuracy on some instances with W = diag(1, 1e4).
        self.sw = np.asarray(sqrt_weights, dtype=float).reshape(2)
        self.z = cp.Variable(2, name="z")
        self.G = cp.Parameter((self.n_rows, 2), name="G_scaled")
        self.b = cp.Parameter(self.n_rows, name="b")
        self.lo = cp.Parameter(2, name="lo_scaled")
        self.hi = cp.Parameter(2, name="hi_scaled")
        self.constraints = [self.G @ self.z >= self.b, self.z >= self.lo, self.z <= self.hi]
        self.problem = cp.Problem(cp.Minimize(cp.sum_squares(self.z)), self.constraints)
        self.options: dict[str, object] = {
            "tol_gap_abs": 1e-12,
            "tol_gap_rel": 1e-12,
            "tol_feas": 1e-12,
            "tol_ktratio": 1e-10,
            "max_iter": 400,
            # a fresh Clarabel solve each time: cvxpy's warm path (solver.update)
            # returned a wrong "optimal" point after a failed solve on this problem
            "warm_start": False,
        }
        # Clarabel 0.11 cycles to its iteration limit on a few trivially feasible
        # instances (seen with all rows far from active); a shorter step or no
        # equilibration gets through. Tried in order, first OPTIMAL wins.
        self.retries: tuple[dict[str, object], ...] = (
            {"warm_start": False, "max_step_fraction": 0.9},
            {"warm_start": False, "equilibrate_enable": False},
        )
        if solver_options:
            self.options.update(solver_options)

    def is_dpp(self) -> bool:
        """True if the problem follows the disciplined parametrized programming rules."""
        return self.problem.is_dpp()

    def solve(self, G, b, lo, hi) -> QPSolution:
        """Solve one instance (exact presolve: unit rows, box-implied rows clipped).

        Parameters
        ----------
        G : (K, 2) array_like
            Spacing rows (neutral rows may be zero with ``b = -1``).
        b : (K,) array_like
            Right-hand sides.
        lo, hi : (2,) array_like
            Box on v.
        """
        G = np.asarray(G, dtype=float)
        if G.shape != (self.n_rows, 2):
            raise FilterInputError(f"G has shape {G.shape}: expected ({self.n_rows}, 2)")
        b = np.asarray(b, dtype=float).reshape(self.n_rows)
        lo = np.asarray(lo, dtype=float).reshape(2)
        hi = np.asarray(hi, dtype=float).reshape(2)
        # Exact presolve (Clarabel stalls on some badly scaled instances): unit-norm
        # rows, and a row that the box already implies (b_k <= -max |v| over the box)
        # is clipped to that bound, which changes neither the feasible set nor v*.
        Gz = G / self.sw
        norms = np.hypot(Gz[:, 0], Gz[:, 1])
        used = norms > ZERO_ROW
        scale = np.where(used, norms, 1.0)
        zlo, zhi = self.sw * lo, self.sw * hi
        reach = float(np.hypot(*np.maximum(np.abs(zlo), np.abs(zhi)))) + 1.0
        self.G.value = np.where(used[:, None], Gz / scale[:, None], 0.0)
        self.b.value = np.where(used, np.maximum(b / scale, -reach), b)
        self.lo.value = zlo
        self.hi.value = zhi
        # tight tolerances first; if Clarabel stops at its iteration limit, retry
        # (see self.retries) so a feasible problem is not reported infeasible
        cp = self._cp
        attempts: tuple[dict[str, object], ...] = (self.options, *self.retries)
        for attempt, options in enumerate(attempts):
            try:
                with warnings.catch_warnings():
                    # "solution may be inaccurate": accepted (status OPTIMAL_INACCURATE)
                    warnings.simplefilter("ignore", UserWarning)
                    self.problem.solve(solver=cp.CLARABEL, **options)
            except cp.SolverError as exc:
                log.warning("reference QP solver error: %s", exc)
                continue
            if self.problem.status in (cp.INFEASIBLE, cp.INFEASIBLE_INACCURATE):
                break
            if self.problem.status == cp.OPTIMAL or (
                attempt == len(attempts) - 1 and self.problem.status == cp.OPTIMAL_INACCURATE
            ):
                break
        if self.problem.status not in (cp.OPTIMAL, cp.OPTIMAL_INACCURATE) or self.z.value is None:
            return QPSolution(False, np.zeros(2), np.zeros(self.n_rows + 4))
        # duals of the scaled rows -> of min v^T W v s.t. G v >= b, lo <= v <= hi
        box_lo = np.asarray(self.constraints[1].dual_value, dtype=float) * self.sw
        box_hi = np.asarray(self.constraints[2].dual_value, dtype=float) * self.sw
        lam = np.concatenate(
            [
                np.asarray(self.constraints[0].dual_value, dtype=float) / scale,
                box_lo[:1],
                box_hi[:1],
                box_lo[1:],
                box_hi[1:],
            ]
        )
        return QPSolution(True, np.array(self.z.value, dtype=float) / self.sw, lam)
