r"""Barrier functions of the safety filter and their gradients.

Model used by the barriers (ours, see docs/safety_filter.md): each vehicle is a
kinematic point at its centre of gravity with heading psi, speed V (the plant's
``vx``) and input u = (a, delta), curvature ``kappa = tan(delta) / L``::

    pdot   = measured world velocity  R(psi) (vx, vy)
    pddot  = a e + V^2 kappa e_perp                     (e = (cos psi, sin psi))
    pdddot = (adot - V^3 kappa^2) e + (3 a V kappa + V^2 kappa' deltadot) e_perp

with a = adot = 0 for a vehicle standing on its brakes (V <= 0, a < 0), because
the plant holds ``vx >= 0``: a stopped car pushing its brake pedal stays put.

Spacing against neighbour j, with Delta = ego minus neighbour, r = |Delta p|,
n = Delta p / r and the braking budget A [m/s^2]::

    h0 = r - d                                         (the 5 m spec)
    h1 = rdot + sigma(r - d),  sigma(z) = sqrt(2 A (z + z0)) - sqrt(2 A z0)
                                                       (braking-aware, after Wang et al. 2017)
    h2 = h1dot + kappa1 h1                             (depends on u: HOCBF lift)
    row: h2dot + kappa2 h2 >= 0,   linear in v through  n^T B_ego v

``h1 >= 0`` says the closing speed can be cancelled at deceleration A before the
distance reaches d; ``h2`` is the first barrier that depends on u, so its
derivative depends on udot = phi + v: relative degree one in the decision
variable v, the integral-CBF form of arXiv 2006.16936.

Standstill rule: a vehicle standing on its brakes has no authority over its rows
(G = 0). A violated row of such a vehicle is replaced by the hold row
``adot <= -gamma a`` when driving off would close the gap, and neutralised
otherwise (status HOLD; see :func:`cbf._kernel_core.assemble_rows`).

Beside pairs (the relation rule) keep a lateral gap instead, along a unit normal m fixed
over the SUMO step, y = m . Delta p::

    psi0 = y - d_lat,  psi1 = ydot + alpha psi0,  psi2 = psi1dot + kappa1 psi1
    row: psi2dot + kappa2 psi2 >= 0,   linear in v through  m^T B_ego v

(:func:`cbf._kernel_core.lateral_barrier`; docs/safety_filter.md, section 3).

Input limits are integral barriers on u (gamma = ``gamma_input``) intersected
with the hard rate bounds, which gives a box on udot per component.

The compiled code lives in :mod:`cbf._kernel_core` (one module, so numba's
on-disk cache cannot go stale); this module is its documented face.
"""

from __future__ import annotations

import math

import numpy as np

from cbf._kernel_core import (
    assemble_rows,
    backup_batch,
    input_box,
    lateral_barrier,
    pair_barrier,
    vehicle_kinematics,
)

__all__ = ["assemble_rows", "input_box", "lateral_barrier", "pair_barrier", "vehicle_kinematics"]


# ---------------------------------------------------------------------------
# Backup-set barrier of a crossing pair (docs/safety_filter.md, section 3, "The backup
# barrier of a crossing pair"): the compiled core is cbf._kernel_core.backup_pair; the
# rows are placed by cbf._kernel_core.place_backup_rows inside the compiled assembly, or
# (``FilterParams.backup_rows = "python"``, the reference) by backup_rows below.
# ---------------------------------------------------------------------------


CROSSING_SIN_MIN = 0.15  # |sin| of the heading difference below which a pair is not crossing


def brake_profile(tau, V, a, b, J):
    r"""Arc length of the backup manoeuvre and its sensitivities (numpy, broadcasts).

    From speed ``V`` >= 0 and acceleration ``a``, the acceleration moves to ``-b`` at jerk
    ``J`` (``inf``: at once), then holds ``-b``; the speed stops at 0 and stays there.

    Returns ``(s, ds_dV, ds_da, T_stop)`` at ``tau`` >= 0: ``ds_dV = min(tau, T_stop)`` and
    ``ds_da = int_0^min(tau, T_stop) min(t, t1) dt`` with ``t1 = |a + b| / J`` (the
    acceleration's dependence on ``a`` ends at ``t1``; at the stop ``v = 0``, so the stop
    time's own dependence drops out).
    """
    tau, V, a = np.broadcast_arrays(
        np.asarray(tau, float), np.asarray(V, float), np.asarray(a, float)
    )
    V = np.maximum(V, 0.0)
    finite_j = math.isfinite(J)
    t1 = np.abs(a + b) / J if finite_j else np.zeros_like(a)
    sg = np.where(a > -b, -1.0, 1.0) * (J if finite_j else 0.0)  # jerk of phase 1
    # stop inside the ramp: sg/2 t^2 + a t + V = 0, smallest root in (0, t1]
    with np.errstate(invalid="ignore", divide="ignore"):
        disc = a * a - 2.0 * sg * V
        root = np.where(
            sg < 0.0,
            (a + np.sqrt(np.maximum(disc, 0.0))) / np.where(sg < 0.0, -sg, 1.0),
            (-a - np.sqrt(np.maximum(disc, 0.0))) / np.where(sg > 0.0, sg, 1.0),
        )
    in_ramp = (t1 > 0.0) & (disc >= 0.0) & (root >= 0.0) & (root <= t1)
    in_ramp |= (V <= 0.0) & (a <= 0.0)
    root = np.where((V <= 0.0) & (a <= 0.0), 0.0, root)
    v1 = np.maximum(V + a * t1 + 0.5 * sg * t1 * t1, 0.0)
    s1 = V * t1 + 0.5 * a * t1 * t1 + sg * t1**3 / 6.0
    T = np.where(in_ramp, root, t1 + v1 / b)
    tc = np.minimum(tau, T)
    ramp = tc <= t1
    u = np.maximum(tc - t1, 0.0)
    s = np.where(ramp, V * tc + 0.5 * a * tc * tc + sg * tc**3 / 6.0, s1 + v1 * u - 0.5 * b * u * u)
    ds_da = np.where(ramp, 0.5 * tc * tc, 0.5 * t1 * t1 + t1 * u)
    return s, tc, ds_da, T


def crossing_roles(p_i, psi_i, V_i, p_j, psi_j, V_j, sin_min=CROSSING_SIN_MIN):
    """Which of two vehicles yields on a crossing pair (numpy, broadcasts over samples).

    The heading lines ``p + lambda e`` meet where ``lambda_i, lambda_j`` solve
    ``p_i + lambda_i e_i = p_j + lambda_j e_j``; each vehicle's arrival time there is
    ``lambda / V`` (-inf once it has passed the point). The later one yields (ties: i).
    Returns ``(crossing, i_later)``: ``crossing`` is False where ``|sin(psi_i - psi_j)|
    < sin_min`` (parallel or antiparallel: not a crossing pair, the braking-aware row).
    """
    p_i = np.asarray(p_i, float)
    p_j = np.asarray(p_j, float)
    cross = np.sin(np.asarray(psi_j, float) - np.asarray(psi_i, float))  # e_i x e_j
    crossing = np.abs(cross) >= sin_min
    dx = p_j[..., 0] - p_i[..., 0]
    dy = p_j[..., 1] - p_i[..., 1]
    c = np.where(crossing, cross, 1.0)
    lam_i = (dx * np.sin(psi_j) - dy * np.cos(psi_j)) / c
    lam_j = (dx * np.sin(psi_i) - dy * np.cos(psi_i)) / c
    with np.errstate(divide="ignore"):
        t_i = np.where(lam_i > 0.0, lam_i / np.maximum(V_i, 1e-6), -np.inf)
        t_j = np.where(lam_j > 0.0, lam_j / np.maximum(V_j, 1e-6), -np.inf)
    return crossing, t_i >= t_j


def backup_barrier(later, first, d, A, J, a_first):
    r"""Backup-set barrier ``h_b`` of a crossing pair and its gradient (numpy, vectorised).

    ``later`` and ``first`` are tuples ``(x, y, psi, V, a)`` of arrays of one shape (one
    entry per pair or sample). The backup manoeuvre: the later vehicle brakes along its
    heading line, its acceleration going from ``a`` to ``-A`` at jerk ``J``
    (:func:`brake_profile`); the first may do anything its limits allow along its heading
    line, which puts it, at every future instant tau, on the ray ahead of its hardest
    braking (``a_first`` < 0 at once, the plant's limit):
    ``R(tau) = {p_F + sigma e_F : sigma >= s_F(tau)}``. Then::

        h_b = min_{0 <= tau <= T_L}  dist(q_L(tau), R(tau)) - d,   q_L = p_L + e_L s_L(tau)

    (after the later vehicle stops at ``T_L`` the ray only shrinks, so the distance only
    grows). ``h_b >= 0``: whatever the first does, the later can brake and keep ``d``.

    Returns ``(h, tau, grad_later, grad_first)``: the gradients are ``(n, 5)`` arrays over
    ``(x, y, psi, V, a)``, from the minimiser ``tau*`` (Danskin: where the minimiser is
    unique, dh/dx is the partial at fixed ``tau*``).
    """
    Ls = np.broadcast_arrays(*(np.atleast_1d(np.asarray(q, float)) for q in (*later, *first)))
    shape = Ls[0].shape
    Lm = np.ascontiguousarray(np.stack([q.reshape(-1) for q in Ls[:5]], -1))
    Fm = np.ascontiguousarray(np.stack([q.reshape(-1) for q in Ls[5:]], -1))
    n = Lm.shape[0]
    h, tau, gl, gf = np.empty(n), np.empty(n), np.empty((n, 5)), np.empty((n, 5))
    backup_batch(Lm, Fm, float(d), float(A), float(J), float(a_first), h, tau, gl, gf)
    return h.reshape(shape), tau.reshape(shape), gl.reshape(*shape, 5), gf.reshape(*shape, 5)


def backup_barrier_dot(grad_l, grad_f, later_rate, first_rate):
    """``dh_b/dt`` from the gradients of :func:`backup_barrier` and the two vehicles' state
    rates ``(xdot, ydot, psidot, Vdot, adot)`` (arrays (n, 5))."""
    return (grad_l * np.asarray(later_rate, float)).sum(-1) + (
        grad_f * np.asarray(first_rate, float)
    ).sum(-1)


def backup_rows(X, U, Udot, coop, ctrl, nbr, beside, params, G, b, hold, crossing=None):
    r"""Replace the spacing rows of crossing pairs by backup-barrier rows (in place).

    ``X, U, Udot``: the filter call's rows (plant states, inputs, rates); ``ctrl``,
    ``nbr``: the egos and their row neighbours from :func:`assemble_rows`, whose ``G, b``
    (N, K, 2), (N, K) and ``hold`` (N,) are rewritten where the pair is crossing: headings
    outside the cone's gates (``|sin dpsi| > sin(cone_heading_tol)`` and not an opposing
    pair within ``CONE_OPPOSING_TOL``), not a beside pair, and both vehicles automated
    (``coop``: a SUMO-driven vehicle does not yield, so against it h1 stays); and, when
    ``crossing`` (C, 2) is given (the relation rule's crossing pairs ``(q, j)``, the fleet's
    call), a pair listed there instead of the ``coop`` test: the table lists automated
    pairs by vehicle type, so a partner flagged in the fallback (not cooperating) keeps the
    backup row, which shares nothing; a pair the rule relates as following (a leader that
    has turned ahead of its followers) keeps h1 whatever the headings. The later vehicle
    (:func:`crossing_roles`) gets the row, affine in its jerk correction v_a::

        dh_b/dt + kappa1 h_b >= 0,   dh_b/dt = grad_L . (pdot, psidot, a, Phi_a + v_a)_L
                                             + grad_F . (pdot, psidot, a, .)_F

    (``psidot`` the measured yaw rate, ``dV/dt = a``; the first's hardest braking is at
    once, so its jerk does not enter). The first vehicle's row is neutral: every motion it
    can make is in the later one's set. A later vehicle standing on its brakes (no
    authority) with a violated row gets the hold row ``adot <= -gamma a``, as in
    :func:`assemble_rows`. Returns the number of rows replaced.
    """
    from cbf._kernel_core import CONE_OPPOSING_TOL, NEUTRAL_RHS, NO_AUTHORITY

    related = crossing is not None
    q_idx, k_idx = np.nonzero(nbr >= 0)
    if q_idx.size == 0:
        return 0
    i = np.asarray(ctrl)[q_idx]
    j = nbr[q_idx, k_idx]
    if beside.shape[0]:
        pairs = {(int(r[0]), int(r[1])) for r in beside}
        keep = np.array([(int(q), int(jj)) not in pairs for q, jj in zip(q_idx, j, strict=True)])
        q_idx, k_idx, i, j = q_idx[keep], k_idx[keep], i[keep], j[keep]
    if crossing is not None:
        listed = {(int(r[0]), int(r[1])) for r in crossing}
        keep = np.fromiter(
            ((int(q), int(jj)) in listed for q, jj in zip(q_idx, j, strict=True)),
            dtype=bool, count=q_idx.size,
        )  # fmt: skip
        q_idx, k_idx, i, j = q_idx[keep], k_idx[keep], i[keep], j[keep]
    dpsi = X[i, 2] - X[j, 2]
    sin_d, cos_d = np.abs(np.sin(dpsi)), np.cos(dpsi)
    opposing = (cos_d < 0.0) & (sin_d <= math.sin(CONE_OPPOSING_TOL))
    crossing_mask = (sin_d > math.sin(params.cone_heading_tol)) & ~opposing
    if not related:  # the relation's table lists automated pairs by vehicle type
        crossing_mask &= coop[i] & coop[j]
    q_idx, k_idx, i, j = (
        q_idx[crossing_mask],
        k_idx[crossing_mask],
        i[crossing_mask],
        j[crossing_mask],
    )
    if q_idx.size == 0:
        return 0
    still_v = params.standstill_speed

    def state(m):
        V = np.where((X[m, 3] <= still_v) & (U[m, 0] < 0.0), 0.0, X[m, 3])
        return X[m, 0], X[m, 1], X[m, 2], V, U[m, 0]

    _, ego_later = crossing_roles(X[i, :2], X[i, 2], X[i, 3], X[j, :2], X[j, 2], X[j, 3], 0.0)
    first_rows = ~ego_later
    G[q_idx[first_rows], k_idx[first_rows]] = 0.0
    b[q_idx[first_rows], k_idx[first_rows]] = NEUTRAL_RHS
    q_idx, k_idx, i, j = q_idx[ego_later], k_idx[ego_later], i[ego_later], j[ego_later]
    if q_idx.size == 0:
        return int(first_rows.sum())
    bnd = params.bounds
    h, _, gl, gf = backup_barrier(
        state(i), state(j), params.d_min + params.margin, params.braking_decel,
        params.backup_jerk, bnd.a_min,
    )  # fmt: skip

    def rate(m, adot):
        c, s = np.cos(X[m, 2]), np.sin(X[m, 2])
        vx = c * X[m, 3] - s * X[m, 4]
        vy = s * X[m, 3] + c * X[m, 4]
        moving = ~((X[m, 3] <= still_v) & (U[m, 0] < 0.0))
        adot = np.broadcast_to(adot, vx.shape)
        return np.stack([vx, vy, X[m, 5], np.where(moving, U[m, 0], 0.0), adot], -1)

    hdot0 = backup_barrier_dot(gl, gf, rate(i, Udot[i, 0]), rate(j, 0.0))
    g_a = gl[:, 4]
    rhs = -(hdot0 + params.kappa1 * h)
    G[q_idx, k_idx, 0] = g_a
    G[q_idx, k_idx, 1] = 0.0
    b[q_idx, k_idx] = rhs
    # standing on the brakes with a violated row: hold (assemble_rows' standstill rule)
    stand = (X[i, 3] <= still_v) & (U[i, 0] < 0.0) & (g_a * g_a <= NO_AUTHORITY) & (rhs > 0.0)
    if np.any(stand):
        gam, jmax = params.gamma_input, bnd.jerk_max
        a_hold = np.where(X[i, 3] <= 0.0, 0.0, 0.5 * bnd.a_min)
        ub = np.minimum(np.maximum(-gam * (U[i, 0] - a_hold), -jmax), jmax)
        qs, ks = q_idx[stand], k_idx[stand]
        G[qs, ks, 0] = -1.0
        b[qs, ks] = Udot[i[stand], 0] - ub[stand]
        hold[qs] = True
    return int(q_idx.size + first_rows.sum())
