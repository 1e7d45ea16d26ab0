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
    input_box,
    lateral_barrier,
    pair_barrier,
    vehicle_kinematics,
)

__all__ = ["assemble_rows", "input_box", "lateral_barrier", "pair_barrier", "vehicle_kinematics"]


# ---------------------------------------------------------------------------
# Backup-set barrier of a crossing pair (numpy; docs/safety_filter.md, section 3,
# "The backup barrier of a crossing pair"). Not compiled: the filter calls it only with
# ``FilterParams.crossing_barrier = "backup"``.
# ---------------------------------------------------------------------------


BACKUP_GRID = 97  # samples of the min over tau on [0, T_stop] before the refine
BACKUP_REFINE = 48  # golden-section steps on the grid minimum's bracket (0.618^48 ~ 1e-10)
CROSSING_SIN_MIN = 0.15  # |sin| of the heading difference below which a pair is not crossing
_GOLDEN = 0.5 * (math.sqrt(5.0) - 1.0)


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


def _ray_distance(qx, qy, px, py, ex, ey, s0):
    """Distance from q to the ray ``{p + sigma e : sigma >= s0}`` and the closest sigma."""
    sigma = np.maximum((qx - px) * ex + (qy - py) * ey, s0)
    wx = qx - px - sigma * ex
    wy = qy - py - sigma * ey
    return np.hypot(wx, wy), sigma, wx, wy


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
    xl, yl, pl, Vl, al = (np.atleast_1d(np.asarray(q, float)) for q in later)
    xf, yf, pf, Vf, af = (np.atleast_1d(np.asarray(q, float)) for q in first)
    el = np.cos(pl), np.sin(pl)
    ef = np.cos(pf), np.sin(pf)
    _, _, _, T = brake_profile(0.0, Vl, al, A, J)
    T = np.maximum(T, 0.0)

    def h_at(tau):
        sl, _, _, _ = brake_profile(tau, Vl[..., None], al[..., None], A, J)
        sf, _, _, _ = brake_profile(tau, Vf[..., None], af[..., None], -a_first, math.inf)
        qx = xl[..., None] + el[0][..., None] * sl
        qy = yl[..., None] + el[1][..., None] * sl
        dist, _, _, _ = _ray_distance(
            qx, qy, xf[..., None], yf[..., None], ef[0][..., None], ef[1][..., None], sf
        )
        return dist

    grid = T[..., None] * np.linspace(0.0, 1.0, BACKUP_GRID)
    k = np.argmin(h_at(grid), axis=-1)
    t_grid = np.take_along_axis(grid, k[..., None], -1)[..., 0]
    step = T / (BACKUP_GRID - 1)
    lo = np.maximum(t_grid - step, 0.0)
    hi = np.minimum(t_grid + step, T)

    def f(t):
        return h_at(t[..., None])[..., 0]

    # golden section on the grid minimum's two neighbouring cells
    c = hi - _GOLDEN * (hi - lo)
    e = lo + _GOLDEN * (hi - lo)
    fc, fe = f(c), f(e)
    for _ in range(BACKUP_REFINE):
        left = fc < fe
        lo = np.where(left, lo, c)
        hi = np.where(left, e, hi)
        keep = np.where(left, c, e)  # the interior point that stays
        fkeep = np.where(left, fc, fe)
        new = np.where(left, hi - _GOLDEN * (hi - lo), lo + _GOLDEN * (hi - lo))
        fnew = f(new)
        c = np.where(left, new, keep)
        e = np.where(left, keep, new)
        fc = np.where(left, fnew, fkeep)
        fe = np.where(left, fkeep, fnew)
    cand = np.stack([np.zeros_like(T), 0.5 * (lo + hi), T, t_grid], -1)
    best = np.argmin(h_at(cand), axis=-1)
    tau = np.take_along_axis(cand, best[..., None], -1)[..., 0]
    # the gradient at tau* (Danskin)
    sl, dsl_dV, dsl_da, _ = brake_profile(tau, Vl, al, A, J)
    sf, dsf_dV, dsf_da, _ = brake_profile(tau, Vf, af, -a_first, math.inf)
    qx = xl + el[0] * sl
    qy = yl + el[1] * sl
    dist, sigma, wx, wy = _ray_distance(qx, qy, xf, yf, ef[0], ef[1], sf)
    r = np.maximum(dist, 1e-12)
    nx, ny = wx / r, wy / r
    at_start = sigma <= sf  # the closest point is the ray's start (its motion counts)
    n_el = nx * el[0] + ny * el[1]
    n_elp = -nx * el[1] + ny * el[0]
    n_ef = nx * ef[0] + ny * ef[1]
    n_efp = -nx * ef[1] + ny * ef[0]
    grad_l = np.stack([nx, ny, n_elp * sl, n_el * dsl_dV, n_el * dsl_da], -1)
    start = np.where(at_start, 1.0, 0.0)
    grad_f = np.stack(
        [-nx, -ny, -n_efp * sigma, -start * n_ef * dsf_dV, -start * n_ef * dsf_da], -1
    )
    return dist - d, tau, grad_l, grad_f


def backup_barrier_dot(grad_l, grad_f, later_rate, first_rate):
    """``dh_b/dt`` from the gradients of :func:`backup_barrier` and the two vehicles' state
    rates ``(xdot, ydot, psidot, Vdot, adot)`` (arrays (n, 5))."""
    return (grad_l * np.asarray(later_rate, float)).sum(-1) + (
        grad_f * np.asarray(first_rate, float)
    ).sum(-1)
