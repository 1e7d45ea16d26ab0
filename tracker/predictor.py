r"""Held-input predictor ``g(x, u)`` and its sensitivities (reference implementation).

Over the horizon ``[t, t + T]`` the input is frozen at ``u(t)`` and the model is
integrated by forward Euler with ``n = round(T / h)`` steps::

    xi_{k+1} = xi_k + h f(xi_k, u),  xi_0 = x(t),   g(x, u) = C xi_n,  C = [I_2 0]

Sensitivities (docs/tracker.md, "Choices the literature leaves open"), discretised
with the same Euler steps, so that in the FULL variant they are the *exact*
derivatives of the discrete map::

    Phi_{k+1} = Phi_k + h (A_k Phi_k + B_k),  Phi_0 = 0,   dg/du = C Phi_n
    Psi_{k+1} = Psi_k + h A_k Psi_k,          Psi_0 = I,   dg/dx = C Psi_n

``A_k, B_k`` are the model Jacobians at ``(xi_k, u)`` (FULL) or frozen at
``(x(t), u(t))`` for every k (FROZEN, as in the group's Dubins-car code).

The compensated law needs only the product ``(dg/dx) f(x, u)``; it is propagated
as a single vector ``z_{k+1} = z_k + h A_k z_k``, ``z_0 = f(x, u)``, which costs a
matrix-vector product per step instead of a 6x6 matrix product. (For the exact
flow, ``(dg/dx) f(x,u) = C f(xi(T), u)`` since a flow commutes with its vector
field; the test suite checks that identity to O(h).)

Standstill (ours). The prediction itself respects "no reversing" (it stops at the
predicted stop point), but the sensitivity uses the Jacobians of the unclamped
model. At rest with a braking input the true derivative of the stop point with
respect to ``a`` is zero (a dead zone) and the Newton direction would never ask the
vehicle to start; the unclamped derivative ``T^2 / 2`` along the heading has the
same sign as the true one wherever that is non-zero and is never smaller, so the
Newton step is conservative when a stop falls inside the horizon.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from tracker.bicycle import IVX, dynamics, jacobians
from tracker.params import BicycleParams, Sensitivity, TrackerParams


@dataclass(frozen=True)
class Prediction:
    """Result of one prediction.

    Attributes
    ----------
    g : ndarray, shape (2,)
        Predicted CG position at t + T [m].
    dg_du : ndarray, shape (2, 2)
        Sensitivity of g to u = (a, delta) [m/(m/s^2), m/rad].
    dg_dx_f : ndarray, shape (2,)
        ``(dg/dx) f(x, u)`` [m/s], the drift term of the compensated law.
    xi_end : ndarray, shape (6,)
        Predicted state at t + T.
    dg_dx : ndarray or None, shape (2, 6)
        Full ``dg/dx`` (only when requested; the laws never need it).
    """

    g: np.ndarray
    dg_du: np.ndarray
    dg_dx_f: np.ndarray
    xi_end: np.ndarray
    dg_dx: np.ndarray | None = None


def predict(
    x: np.ndarray, u: np.ndarray, p: BicycleParams, tp: TrackerParams, with_dg_dx: bool = False
) -> Prediction:
    """Run the held-input predictor from state ``x`` with input ``u``.

    Parameters
    ----------
    x : ndarray, shape (6,)
        Current state.
    u : ndarray, shape (2,)
        Current input, held over the horizon.
    p : BicycleParams
        Predictor's model parameters (may differ from the plant's).
    tp : TrackerParams
        Horizon, step and sensitivity variant.
    with_dg_dx : bool
        Also propagate the full 6x6 ``Psi`` (tests and analysis only).
    """
    n = tp.n_predictor_steps
    h = tp.horizon / n
    xi = np.array(x, dtype=float)
    u = np.asarray(u, dtype=float)
    Phi = np.zeros((6, 2))
    z = dynamics(xi, u, p)
    Psi = np.eye(6) if with_dg_dx else None
    if tp.sensitivity is Sensitivity.FROZEN:
        A0, B0 = jacobians(xi, u, p)
    for _ in range(n):
        if tp.sensitivity is Sensitivity.FULL:
            A, B = jacobians(xi, u, p)
        else:
            A, B = A0, B0
        fk = dynamics(xi, u, p)
        Phi = Phi + h * (A @ Phi + B)
        z = z + h * (A @ z)
        if Psi is not None:
            Psi = Psi + h * (A @ Psi)
        xi = xi + h * fk
        xi[IVX] = max(xi[IVX], 0.0)
    return Prediction(
        g=xi[:2].copy(),
        dg_du=Phi[:2].copy(),
        dg_dx_f=z[:2].copy(),
        xi_end=xi,
        dg_dx=None if Psi is None else Psi[:2].copy(),
    )
