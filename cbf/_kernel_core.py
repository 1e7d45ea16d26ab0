r"""Every compiled (numba) function of ``cbf``, in one self-contained module.

Why one module: numba's on-disk cache (``cache=True``) keys a function's cached
machine code on the source file it is defined in. It does not notice when a
jitted callee defined in *another* file changes, nor when a global constant
imported from another module changes (globals are frozen into the compiled
code). With every jitted function and every constant they read defined here,
and nothing imported from the rest of ``cbf``, any edit that can change the
compiled code changes this file and so invalidates the whole cache.
``tests/cbf/test_cbf_purity.py`` enforces both rules.

The numpy-level faces stay where they were: :mod:`cbf.barriers` (barrier model),
:mod:`cbf.planar_qp` (the exact QP solver, :class:`~cbf.planar_qp.PlanarQP`),
:mod:`cbf.filter_kernel` (one fleet call) and :mod:`cbf.safety_filter`.

Contents, with the equations in docs/safety_filter.md:

* barrier model of one vehicle (``kinematics``) and of one pair (``pair``);
* input box from the integral input barriers (``input_box``);
* row assembly of a fleet, with the standstill rule (``assemble_rows``);
* the exact two-variable QP (``solve_scaled``, ``solve_one``, ``solve_batch``);
* one fleet filter call: rows, QPs, statuses, fallback (``filter_fleet``);
* the backup-set barrier of a crossing pair (``backup_pair``) and its rows
  (``place_backup_rows``, called by ``assemble_rows`` when the option is on).

The hot path uses scalar cores that return tuples, so it allocates no small
arrays per vehicle or per pair; the array-returning functions
(``vehicle_kinematics``, ``pair_barrier``) are kept for the tests.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

# ---------------------------------------------------------------------------
# Constants read by compiled code (must live in this file, see the docstring).
# ---------------------------------------------------------------------------

# Slots of FilterParams.vector() (cbf.params builds the vector from these).
(
    F_DMIN,
    F_RADIUS,
    F_BRAKE,
    F_KAPPA1,
    F_KAPPA2,
    F_GAMMA_U,
    F_SHARE,
    F_WHEELBASE,
    F_AMIN,
    F_AMAX,
    F_DMAX,
    F_DRATE,
    F_JERK,
    F_ZFLOOR,
    F_WJERK,
    F_WSTEER,
    F_OFFSET,
    F_VSTILL,
    F_STEERCORR,
    F_CONETOL,
    F_LATK,
    F_BACKUP,
    F_BJERK,
) = range(23)
N_FILTER = 23

# FilterStatus codes (cbf.results.FilterStatus has the same values; a test checks).
INACTIVE, ACTIVE, INFEASIBLE, INVALID_INPUT, HOLD = 0, 1, 2, 3, 4

# Exact planar QP.
FEAS_TOL = 1.0e-10  # primal feasibility tolerance [units of z]
LAM_TOL = 1.0e-12  # multiplier sign tolerance
PARALLEL_TOL = 1.0e-14  # sin^2 of the angle below which two rows are parallel
ZERO_ROW = 1.0e-12  # a row with |g| below this is a constant: 0 >= b (neutral if b <= FEAS_TOL)
STATUS_OPTIMAL = 0
STATUS_INFEASIBLE = 1

NEUTRAL_RHS = -1.0  # right-hand side of an unused (neutralised) row: 0 . v >= -1
NO_AUTHORITY = 1.0e-24  # |G|^2 below this: the ego's rate cannot move the row
CONE_OPPOSING_TOL = 1.0  # rad: heading gate of the cone for opposing pairs (cos dpsi < 0)
SIN_OPPOSING = math.sin(CONE_OPPOSING_TOL)

# Columns of a row of the beside-pair table (``assemble_rows``'s ``beside``): the ego's
# slot q, the neighbour's row j, the lateral unit normal m (neighbour -> ego), the lateral
# distance the pair keeps [m] and the along-track reach of the row [m].
BQ, BJ, BMX, BMY, BDLAT, BREACH = range(6)
N_BESIDE = 6
KIND_LATERAL = 3  # pair_row kinds 1, 2; a beside pair's lateral row
COPY_TABLE_MAX = 1 << 14  # most entries of assemble_rows' table of the copies' rows

# Columns of the per-vehicle kinematics work array (see _fleet_kinematics).
KX, KY, KVX, KVY, KAX, KAY, KJX, KJY, KB00, KB10, KB01, KB11, KSTILL = range(13)
N_KIN = 13


# ---------------------------------------------------------------------------
# Barrier model
# ---------------------------------------------------------------------------


@njit(cache=True)
def kinematics(psi, V, a, delta, adot, deltadot, L, v_still):
    """Scalar core of :func:`vehicle_kinematics`.

    Returns ``(ax, ay, jx, jy, B00, B10, B01, B11, still)``: world acceleration
    [m/s^2], world jerk [m/s^3] under the given rate, ``B = d jerk / d udot`` and
    1.0 if the vehicle stands (or is stopping) on its brakes, else 0.0.
    """
    return kinematics_cs(math.cos(psi), math.sin(psi), V, a, delta, adot, deltadot, L, v_still)


@njit(cache=True)
def kinematics_cs(c, s, V, a, delta, adot, deltadot, L, v_still):
    """:func:`kinematics` given ``c, s`` = cos, sin of the heading (a caller that has
    them already: :func:`_fleet_kinematics`)."""
    if V <= v_still and a < 0.0:  # noqa: SIM300 (V is the speed, not a constant)
        # standing (or in the last v_still of a stop) on the brakes: the plant
        # clips vx >= 0, so braking cannot move the car backwards, and at this
        # speed neither the brake nor the steering moves it measurably. The
        # model is a point at constant (tiny) velocity with no authority.
        return 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0
    t = math.tan(delta)
    kappa = t / L
    dkappa = (1.0 + t * t) / L
    lat = V * V * kappa
    ax = a * c - lat * s
    ay = a * s + lat * c
    jt = -(V**3) * kappa * kappa
    jn = 3.0 * a * V * kappa
    B00 = c
    B10 = s
    B01 = -V * V * dkappa * s
    B11 = V * V * dkappa * c
    jx = jt * c - jn * s + B00 * adot + B01 * deltadot
    jy = jt * s + jn * c + B10 * adot + B11 * deltadot
    return ax, ay, jx, jy, B00, B10, B01, B11, 0.0


@njit(cache=True)
def vehicle_kinematics(psi, V, a, delta, adot, deltadot, L, v_still=0.0):
    """Acceleration and jerk of the barrier model for one vehicle.

    Parameters
    ----------
    psi : float
        Heading [rad].
    V : float
        Speed along the heading [m/s].
    a, delta : float
        Input: acceleration command [m/s^2], steering angle [rad].
    adot, deltadot : float
        Input rate: jerk [m/s^3], steering rate [rad/s].
    L : float
        Wheelbase of the curvature model [m].
    v_still : float
        Standstill speed [m/s]: at ``V <= v_still`` with ``a < 0`` the vehicle is
        standing (or stopping) on its brakes; acceleration, jerk and B are zero.

    Returns
    -------
    acc : (2,) ndarray
        World acceleration [m/s^2].
    jerk : (2,) ndarray
        World jerk [m/s^3] under the given input rate.
    B : (2, 2) ndarray
        d(jerk)/d(udot): columns [m/s^3 per m/s^3, m/s^3 per rad/s].
    """
    ax, ay, jx, jy, B00, B10, B01, B11, _ = kinematics(psi, V, a, delta, adot, deltadot, L, v_still)
    acc = np.empty(2)
    jerk = np.empty(2)
    B = np.empty((2, 2))
    acc[0] = ax
    acc[1] = ay
    jerk[0] = jx
    jerk[1] = jy
    B[0, 0] = B00
    B[1, 0] = B10
    B[0, 1] = B01
    B[1, 1] = B11
    return acc, jerk, B


@njit(cache=True)
def pair(dpx, dpy, dvx, dvy, dax, day, djx, djy, d_min, A, kappa1, z0, z_floor):
    """Scalar core of :func:`pair_barrier`: returns ``(r, nx, ny, h1, h2, h2dot)``."""
    r = math.sqrt(dpx * dpx + dpy * dpy)
    r = max(r, 1.0e-9)
    nx = dpx / r
    ny = dpy / r
    rd = nx * dvx + ny * dvy
    na = nx * dax + ny * day
    vv = dvx * dvx + dvy * dvy
    va = dvx * dax + dvy * day
    w = vv - rd * rd
    rdd = na + w / r
    nj = nx * djx + ny * djy
    rddd = nj + (3.0 * va - rd * na - 2.0 * rd * rdd) / r - w * rd / (r * r)
    zz = r - d_min + z0
    s = math.sqrt(2.0 * A * max(zz, z_floor))
    h1 = rd + s - math.sqrt(2.0 * A * z0)
    if zz > z_floor:
        h1dot = rdd + A * rd / s
        h2 = h1dot + kappa1 * h1
        h2dot = rddd + A * rdd / s - A * A * rd * rd / (s * s * s) + kappa1 * h1dot
    else:
        # deeper inside than z0 the square root is held at its floor: sigma is a
        # constant there and its time derivatives are zero (evaluating A rd / s and
        # A^2 rd^2 / s^3 at the floor made rows ask for ~1e5 m/s^3, see
        # docs/safety_filter.md section 6, "Slack")
        h1dot = rdd
        h2 = h1dot + kappa1 * h1
        h2dot = rddd + kappa1 * h1dot
    return r, nx, ny, h1, h2, h2dot


@njit(cache=True)
def pair_barrier(dp, dv, da, dj, d_min, A, kappa1, z0, z_floor):
    """Spacing barriers of one pair from relative motion (ego minus neighbour).

    Parameters
    ----------
    dp, dv, da, dj : (2,) ndarray
        Relative position [m], velocity [m/s], acceleration [m/s^2], jerk [m/s^3].
    d_min : float
        Minimum distance d [m].
    A : float
        Braking budget [m/s^2].
    kappa1 : float
        Class-K gain of h1 [1/s].
    z0 : float
        Offset [m] of the square root: ``sigma(z) = sqrt(2 A (z + z0)) - sqrt(2 A z0)``
        has the finite slope ``A / sqrt(2 A z0)`` at z = r - d = 0, which bounds the
        jerk the row can demand near the boundary.
    z_floor : float
        Floor on ``z + z0`` inside the square root [m] (spacing already violated).

    Returns
    -------
    r : float
        Distance [m].
    n : (2,) ndarray
        Unit vector from neighbour to ego.
    h1 : float
        Velocity-level barrier [m/s].
    h2 : float
        Acceleration-level barrier [m/s^2].
    h2dot : float
        Time derivative of h2 [m/s^3] under the given relative jerk.
    """
    r, nx, ny, h1, h2, h2dot = pair(
        dp[0], dp[1], dv[0], dv[1], da[0], da[1], dj[0], dj[1], d_min, A, kappa1, z0, z_floor
    )
    n = np.empty(2)
    n[0] = nx
    n[1] = ny
    return r, n, h1, h2, h2dot


@njit(cache=True)
def cone(dpx, dpy, dvx, dvy, dax, day, djx, djy, d_min):
    """Collision-cone barrier of one pair (ego minus neighbour), scalar core.

    ``hc = p.v + |v| sqrt(|p|^2 - d^2)`` is >= 0 iff the constant-velocity
    closest approach of the pair is >= d (or the pair is separating). Returns
    ``(ok, hc, hcdot, hcddot, cx, cy)`` with ``c = d hcddot / d(relative jerk)``;
    ``ok`` is False (values unusable) if ``|p| <= d`` or ``|v|`` is ~0.
    Derivation in docs/safety_filter.md, section 3.
    """
    r2 = dpx * dpx + dpy * dpy
    q = r2 - d_min * d_min
    w2 = dvx * dvx + dvy * dvy
    if q <= 1.0e-6 or w2 <= 1.0e-12:
        return False, 0.0, 0.0, 0.0, 0.0, 0.0
    s = math.sqrt(q)
    w = math.sqrt(w2)
    pv = dpx * dvx + dpy * dvy
    pa = dpx * dax + dpy * day
    va = dvx * dax + dvy * day
    aa = dax * dax + day * day
    pj = dpx * djx + dpy * djy
    vj = dvx * djx + dvy * djy
    hc = pv + w * s
    # gradients h_p = v + w p / s, h_v = p + s v / w
    hcdot = w2 + w * pv / s + pa + s * va / w
    vhv = w * (w2 / s - pv * pv / (s * s * s))  # v^T H_pp v
    cross = va + pv * (va / w) / s  # v^T H_pv a
    aha = (s / w) * (aa - va * va / w2)  # a^T H_vv a
    hpa = va + w * pa / s  # h_p . a
    hvj = pj + s * vj / w  # h_v . j
    hcddot = vhv + 2.0 * cross + aha + hpa + hvj
    return True, hc, hcdot, hcddot, dpx + s * dvx / w, dpy + s * dvy / w


@njit(cache=True)
def input_box(u, phi, prm, lo, hi):
    """Box on the correction v from the input barriers and rate bounds.

    ``udot = phi + v`` must satisfy, per component (a first, delta second),
    ``max(-rate, -gamma (u - u_min)) <= udot <= min(rate, gamma (u_max - u))``,
    each side clipped to ``[-rate, rate]`` so the box is never empty.

    Parameters
    ----------
    u : (2,) ndarray
        Input (a [m/s^2], delta [rad]).
    phi : (2,) ndarray
        Nominal rate (jerk [m/s^3], steering rate [rad/s]).
    prm : ndarray
        ``FilterParams.vector()``.
    lo, hi : (2,) ndarray
        Output: bounds on v, written in place.
    """
    g = prm[F_GAMMA_U]
    jmax = prm[F_JERK]
    dr = prm[F_DRATE]
    lo[0] = min(max(-g * (u[0] - prm[F_AMIN]), -jmax), jmax) - phi[0]
    hi[0] = min(max(g * (prm[F_AMAX] - u[0]), -jmax), jmax) - phi[0]
    lo1 = min(max(-g * (u[1] + prm[F_DMAX]), -dr), dr) - phi[1]
    hi1 = min(max(g * (prm[F_DMAX] - u[1]), -dr), dr) - phi[1]
    # steering correction |v_delta| <= steer_correction_max, except where the
    # input barrier itself demands more (the box is never empty)
    cm = prm[F_STEERCORR]
    lo[1] = max(lo1, min(-cm, hi1))
    hi[1] = min(hi1, max(cm, lo1))


# ---------------------------------------------------------------------------
# Row assembly
# ---------------------------------------------------------------------------


@njit(cache=True)
def finite_rows(X, U, Phi, valid):
    """``valid[m]`` = every entry of X[m], U[m], Phi[m] is finite."""
    for m in range(X.shape[0]):
        ok = True
        for c in range(6):
            if not math.isfinite(X[m, c]):
                ok = False
        for c in range(2):
            if not (math.isfinite(U[m, c]) and math.isfinite(Phi[m, c])):
                ok = False
        valid[m] = ok


@njit(cache=True)
def _fleet_kinematics(X, U, Udot, valid, L, v_still, kin):
    """Position, world velocity, barrier-model acceleration, jerk, B of every vehicle."""
    for m in range(X.shape[0]):
        if not valid[m]:
            continue
        c = math.cos(X[m, 2])
        s = math.sin(X[m, 2])
        ax, ay, jx, jy, B00, B10, B01, B11, still = kinematics_cs(
            c, s, X[m, 3], U[m, 0], U[m, 1], Udot[m, 0], Udot[m, 1], L, v_still
        )
        kin[m, KX] = X[m, 0]
        kin[m, KY] = X[m, 1]
        kin[m, KVX] = c * X[m, 3] - s * X[m, 4]
        kin[m, KVY] = s * X[m, 3] + c * X[m, 4]
        kin[m, KAX] = ax
        kin[m, KAY] = ay
        kin[m, KJX] = jx
        kin[m, KJY] = jy
        kin[m, KB00] = B00
        kin[m, KB10] = B10
        kin[m, KB01] = B01
        kin[m, KB11] = B11
        kin[m, KSTILL] = still


@njit(cache=True)
def pair_row(kin, X, i, j, d_min, A, k1, k2, z0, zf, ctol, typ):
    """Barrier terms of the row of ego ``i`` against neighbour ``j`` (rows of ``kin``).

    Returns ``(r, nx, ny, h1, h2, h2dot, cx, cy, kind)``: distance, unit normal,
    barriers, the direction ``c`` whose ``c^T B_i`` is the row's gradient, and
    ``kind`` = 1 for the braking-aware chain, 2 for the collision cone (section 3).
    ``typ`` = 0 picks the kind as the filter does (the cone for a passing pair where
    the braking row would act); ``typ`` = 1 or 2 asks for that kind, and ``kind`` = 0
    says the cone was asked for but is not valid for this pair.
    """
    dx = kin[i, KX] - kin[j, KX]
    dy = kin[i, KY] - kin[j, KY]
    dvx = kin[i, KVX] - kin[j, KVX]
    dvy = kin[i, KVY] - kin[j, KVY]
    dax = kin[i, KAX] - kin[j, KAX]
    day = kin[i, KAY] - kin[j, KAY]
    djx = kin[i, KJX] - kin[j, KJX]
    djy = kin[i, KJY] - kin[j, KJY]
    r, nx, ny, h1, h2, h2dot = pair(dx, dy, dvx, dvy, dax, day, djx, djy, d_min, A, k1, z0, zf)
    if typ == 1:
        return r, nx, ny, h1, h2, h2dot, nx, ny, 1
    # passing pair (collision cone, section 3): parallel or antiparallel headings
    # and a valid cone chain (constant-velocity closest approach >= d: hc >= 0, and
    # its lift hc' + kappa1 hc >= 0), used only where the braking-aware row would act
    want = typ == 2
    if not want and ctol > 0.0 and r > d_min and h2dot + k2 * h2 < 0.0:
        dpsi = math.sin(X[i, 2] - X[j, 2])
        # opposing pairs keep the cone up to CONE_OPPOSING_TOL: a car turning off an
        # opposing lane would leave the 0.15 rad gate while passing, and the jump to
        # the braking row made the QP infeasible
        opposing = math.cos(X[i, 2] - X[j, 2]) < 0.0 and abs(dpsi) <= SIN_OPPOSING
        want = abs(dpsi) <= ctol or opposing
    if want:
        okc, hc, hcd, hcdd, ccx, ccy = cone(dx, dy, dvx, dvy, dax, day, djx, djy, d_min)
        if okc and hc > 0.0 and hcd + k1 * hc >= 0.0:
            return r, nx, ny, hc / r, hcd + k1 * hc, hcdd + k1 * hcd, ccx, ccy, 2
        if typ == 2:
            return r, nx, ny, h1, h2, h2dot, nx, ny, 0
    return r, nx, ny, h1, h2, h2dot, nx, ny, 1


BESIDE_UNIT_TOL = 1.0e-6  # |m| of a beside row's lateral normal is 1 within this


@njit(cache=True)
def check_beside(tab, N, M):
    """0 if the beside table (P, 6) is well formed for N egos and M rows, else the first
    problem: 1 non-finite, 2 ego slot, 3 neighbour row, 4 unsorted, 5 normal not a unit
    vector, 6 negative distance or reach; and the offending row."""
    last = -1.0
    for p in range(tab.shape[0]):
        for c in range(N_BESIDE):
            if not math.isfinite(tab[p, c]):
                return 1, p
        q = tab[p, BQ]
        j = tab[p, BJ]
        if q != math.floor(q) or q < 0.0 or q >= N:
            return 2, p
        if j != math.floor(j) or j < 0.0 or j >= M:
            return 3, p
        if q < last:
            return 4, p
        last = q
        if abs(math.hypot(tab[p, BMX], tab[p, BMY]) - 1.0) > BESIDE_UNIT_TOL:
            return 5, p
        if tab[p, BDLAT] < 0.0 or tab[p, BREACH] < 0.0:
            return 6, p
    return 0, -1


@njit(cache=True)
def lateral_chain(y, yd, ydd, yddd, d_lat, alpha, k1):
    """The lateral chain of a lateral offset ``y`` [m] and its first three derivatives:
    ``psi1 = ydot + alpha (y - d_lat)``, ``psi2 = psi1dot + k1 psi1`` and ``psi2dot``."""
    psi1 = yd + alpha * (y - d_lat)
    psi1dot = ydd + alpha * yd
    psi2 = psi1dot + k1 * psi1
    psi2dot = yddd + alpha * ydd + k1 * psi1dot
    return psi1, psi2, psi2dot


@njit(cache=True)
def lateral(kin, i, j, mx, my, d_lat, alpha, k1):
    """Lateral-clearance barrier of a beside pair (ego ``i``, neighbour ``j``).

    ``y = m . (p_i - p_j)`` along the fixed unit normal ``m``; ``psi0 = y - d_lat``,
    ``psi1 = ydot + alpha psi0``, ``psi2 = psi1dot + k1 psi1``; the row is
    ``psi2dot + k2 psi2 >= 0``, affine in the ego's rate through ``m^T B_i``
    (docs/safety_filter.md, section 3, "Beside pairs"). Returns ``(y, psi1, psi2, psi2dot)``.
    """
    y = mx * (kin[i, KX] - kin[j, KX]) + my * (kin[i, KY] - kin[j, KY])
    yd = mx * (kin[i, KVX] - kin[j, KVX]) + my * (kin[i, KVY] - kin[j, KVY])
    ydd = mx * (kin[i, KAX] - kin[j, KAX]) + my * (kin[i, KAY] - kin[j, KAY])
    yddd = mx * (kin[i, KJX] - kin[j, KJX]) + my * (kin[i, KJY] - kin[j, KJY])
    psi1, psi2, psi2dot = lateral_chain(y, yd, ydd, yddd, d_lat, alpha, k1)
    return y, psi1, psi2, psi2dot


@njit(cache=True)
def lateral_barrier(dp, dv, da, dj, m, d_lat, alpha, k1):
    """:func:`lateral` from relative motion (ego minus neighbour) and the normal ``m``
    (arrays of shape (2,)): returns ``(y, psi1, psi2, psi2dot)``."""
    y = m[0] * dp[0] + m[1] * dp[1]
    psi1, psi2, psi2dot = lateral_chain(
        y,
        m[0] * dv[0] + m[1] * dv[1],
        m[0] * da[0] + m[1] * da[1],
        m[0] * dj[0] + m[1] * dj[1],
        d_lat,
        alpha,
        k1,
    )
    return y, psi1, psi2, psi2dot


@njit(cache=True)
def assemble_rows(
    X, U, Udot, coop, ident, nbok, valid, ctrl, prm, G, b, nbr, dist, H1, H2, lo, hi, hold, beside,
    crossing, related,
):  # fmt: skip
    """Spacing rows and input boxes of every controlled vehicle (one compiled pass).

    Parameters
    ----------
    X : (M, 6) ndarray
        Plant states (X, Y, psi, vx, vy, omega) of all vehicles.
    U : (M, 2) ndarray
        Inputs (a, delta).
    Udot : (M, 2) ndarray
        Nominal input rates (ego rows) or assumed rates (neighbours).
    coop : (M,) bool ndarray
        True for automated (cooperative) vehicles.
    ident : (M,) int ndarray
        Physical vehicle of each row: rows with equal ``ident`` never pair.
    nbok : (M,) bool ndarray
        Rows allowed to act as neighbours.
    valid : (M,) bool ndarray
        False for vehicles with non-finite data (they produce no row).
    ctrl : (N,) int ndarray
        Indices of the vehicles filtered in this call.
    prm : ndarray
        ``FilterParams.vector()``.
    G, b, nbr, dist, H1, H2, lo, hi : ndarray
        Outputs, shapes (N, K, 2), (N, K), (N, K), (N, K), (N, K), (N, K), (N, 2),
        (N, 2). Unused rows: G = 0, b = -1, nbr = -1, dist = h1 = h2 = inf.
    hold : (N,) bool ndarray
        Output: True where the standstill rule replaced a row (status HOLD).
    beside : (P, 6) ndarray
        Beside pairs (columns ``BQ, BJ, BMX, BMY, BDLAT, BREACH``), sorted by the ego's
        slot q: such a pair gets the lateral-clearance row (:func:`lateral`) instead of
        the spacing row while its along-track offset ``|(p_i - p_j) . t|`` (t = m turned
        by -90 deg) is at most the reach, and no row beyond it. Every other pair gets the
        spacing row (following, crossing, or not classified).
    crossing : (C, 2) int ndarray
        Pairs ``(q, j)`` the relation rule relates as crossing, sorted by q
        (``prm[F_BACKUP] > 0`` only, :func:`place_backup_rows`).
    related : bool
        Whether ``crossing`` is the relation's (the fleet's call): then only its pairs
        get backup rows, whatever ``coop`` says (the table lists automated pairs by
        vehicle type); False (a filter call without lanes) picks crossing pairs by
        heading alone, both cooperative.

    Returns
    -------
    dropped : (N,) int ndarray
        Neighbours inside the sensing radius left out because K rows were full.

    Notes
    -----
    Standstill rule. A vehicle standing on its brakes (vx <= 0, a < 0) stays put
    whatever its rate, so its spacing rows have no authority (G = 0). Such a row
    with b > 0 (the pair is inside the barrier and nobody can correct it now)
    would make the QP infeasible although the vehicle is doing the only thing it
    can: not moving. The row is replaced by what "not making it worse" means for
    this vehicle. If driving off would close the gap (``n . e < 0``), the hold
    row ``adot <= -gamma a`` (integral barrier on ``-a >= 0``: the brake is not
    released while the row is violated). Otherwise, it is neutral (driving off
    opens the gap; the moving-vehicle row takes over once a > 0).
    """
    N = ctrl.shape[0]
    M = X.shape[0]
    K = b.shape[1]
    d_min = prm[F_DMIN]
    R = prm[F_RADIUS]
    A = prm[F_BRAKE]
    k1 = prm[F_KAPPA1]
    k2 = prm[F_KAPPA2]
    zf = prm[F_ZFLOOR]
    z0 = prm[F_OFFSET]
    share = prm[F_SHARE]
    gam = prm[F_GAMMA_U]
    a_min = prm[F_AMIN]
    jmax = prm[F_JERK]
    ctol = prm[F_CONETOL]
    iw0 = 1.0 / prm[F_WJERK]
    iw1 = 1.0 / prm[F_WSTEER]
    alat = prm[F_LATK]
    P = beside.shape[0]
    p0 = 0
    dropped = np.zeros(N, dtype=np.int64)
    kin = np.empty((M, N_KIN))
    _fleet_kinematics(X, U, Udot, valid, prm[F_WHEELBASE], prm[F_VSTILL], kin)
    # the rows of the egos' copies (the share both vehicles of a pair see), by the pair
    # of rows (either order: the same bits, below) and the kind asked for: a pair of
    # this fleet's vehicles asks for the same row once from each side. A small hash
    # table (open addressing, key a * M + b with a < b, -1 empty), not (M, M) arrays
    # (2.3 MB per substep at 300 rows: docs/measured.md, "The fleet's step on the
    # grid"); a full table computes the row again
    copy_cap = 64
    while copy_cap < 8 * N and copy_cap < COPY_TABLE_MAX:
        copy_cap *= 2
    copy_mask = copy_cap - 1
    copy_key = np.full(copy_cap, -1, dtype=np.int64)
    copy_typ = np.empty(copy_cap, dtype=np.int8)
    copy_h2 = np.empty(copy_cap)
    copy_h2dot = np.empty(copy_cap)
    copy_ok = np.empty(copy_cap, dtype=np.int64)
    copy_used = 0
    # the rows that can be a neighbour (valid, allowed), ascending, and their positions:
    # each ego's scan below visits these only, in the same order, with the distance test
    # of all of them first in one loop (the same values: the rows' own kin[:, KX], KY)
    cand = np.empty(M, dtype=np.int64)
    cand_x = np.empty(M)
    cand_y = np.empty(M)
    d2 = np.empty(M)
    n_cand = 0
    for j in range(M):
        if valid[j] and nbok[j]:
            cand[n_cand] = j
            cand_x[n_cand] = kin[j, KX]
            cand_y[n_cand] = kin[j, KY]
            n_cand += 1
    # each identity's first such row (an ego's neighbour copy), where the identities
    # span a small range; else the scan of the candidates
    id_lo = 0
    id_hi = -1
    if n_cand > 0:
        id_lo = ident[cand[0]]
        id_hi = id_lo
        for c in range(n_cand):
            id_lo = min(id_lo, ident[cand[c]])
            id_hi = max(id_hi, ident[cand[c]])
    copy_of = np.empty(0, dtype=np.int64)
    if id_hi - id_lo <= 4 * M + 16:
        copy_of = np.full(id_hi - id_lo + 1, -1, dtype=np.int64)
        for c in range(n_cand - 1, -1, -1):
            copy_of[ident[cand[c]] - id_lo] = cand[c]
    RR = R * R
    for q in range(N):
        i = ctrl[q]
        hold[q] = False
        for k in range(K):
            G[q, k, 0] = 0.0
            G[q, k, 1] = 0.0
            b[q, k] = NEUTRAL_RHS
            nbr[q, k] = -1
            dist[q, k] = np.inf
            H1[q, k] = np.inf
            H2[q, k] = np.inf
        input_box(U[i], Udot[i], prm, lo[q], hi[q])
        if not valid[i]:
            continue
        still = kin[i, KSTILL] > 0.0
        # the row the other vehicles see as this ego: itself, or its neighbour copy
        # (same identity); -1 if nobody sees it
        seen = i if nbok[i] else -1
        if seen < 0:
            # the first row c != i with ident[c] == ident[i], nbok[c] and valid[c]: a
            # candidate (i, not a neighbour itself, is none)
            if copy_of.shape[0] > 0:
                if id_lo <= ident[i] <= id_hi:
                    seen = copy_of[ident[i] - id_lo]
            else:
                for c in range(n_cand):
                    if ident[cand[c]] == ident[i]:
                        seen = cand[c]
                        break
        inside_hold = False
        count = 0
        while p0 < P and beside[p0, BQ] < q:
            p0 += 1
        p1 = p0
        while p1 < P and beside[p1, BQ] == q:
            p1 += 1
        xi = kin[i, KX]
        yi = kin[i, KY]
        for c in range(n_cand):
            ex = xi - cand_x[c]
            ey = yi - cand_y[c]
            d2[c] = ex * ex + ey * ey
        for c in range(n_cand):
            if d2[c] > RR:
                continue
            j = cand[c]
            if j == i or ident[j] == ident[i]:
                continue
            dx = kin[i, KX] - kin[j, KX]
            dy = kin[i, KY] - kin[j, KY]
            lat = -1
            mx = 0.0
            my = 0.0
            dlat = 0.0
            for pp in range(p0, p1):
                if beside[pp, BJ] == j:
                    lat = pp
                    break
            if lat >= 0:
                # beside pair (the relation rule): the lateral-clearance row, none
                # beyond its reach along the track
                mx = beside[lat, BMX]
                my = beside[lat, BMY]
                dlat = beside[lat, BDLAT]
                if abs(my * dx - mx * dy) > beside[lat, BREACH]:
                    continue
                r = math.sqrt(dx * dx + dy * dy)
                nx = dx / max(r, 1.0e-9)
                ny = dy / max(r, 1.0e-9)
                _, h1, h2, h2dot = lateral(kin, i, j, mx, my, dlat, alat, k1)
                cx = mx
                cy = my
                typ = KIND_LATERAL
            else:
                r, nx, ny, h1, h2, h2dot, cx, cy, typ = pair_row(
                    kin, X, i, j, d_min, A, k1, k2, z0, zf, ctol, 0
                )
            g0 = cx * kin[i, KB00] + cy * kin[i, KB10]
            g1 = cx * kin[i, KB01] + cy * kin[i, KB11]
            if not coop[j] or seen < 0:
                # a SUMO-driven (or fallback) neighbour, or an ego the neighbour
                # cannot see: the ego takes the whole correction
                rho = 1.0
            elif share > 0.0:
                rho = share
            else:
                # authority split: the pair's joint min-norm correction of this row
                # (neighbour row = -n^T B_j; both vehicles compute the same split)
                e0 = cx * kin[j, KB00] + cy * kin[j, KB10]
                e1 = cx * kin[j, KB01] + cy * kin[j, KB11]
                ai = g0 * g0 * iw0 + g1 * g1 * iw1
                aj = e0 * e0 * iw0 + e1 * e1 * iw1
                rho = ai / (ai + aj) if ai + aj > 0.0 else 0.5
            rhs = -rho * (h2dot + k2 * h2)
            if rho < 1.0 and seen != i:
                # the neighbour sees the ego as its copy `seen` (extrapolated
                # snapshot, assumed rate), not as it is: the ego owns all of its
                # deviation from that copy and its share of the row as both see it,
                # H(ego) >= (1 - rho) H(copy) (section 5, "What the neighbour sees")
                if typ == KIND_LATERAL:
                    _, _, h2s, h2ds = lateral(kin, seen, j, mx, my, dlat, alat, k1)
                    ok_s = 1
                else:
                    # the same row for the other order of the two snapshot rows (the
                    # neighbour's ego, seen as `j`, against this ego's copy): every term
                    # of h2 and h2dot is a product of two differences of the rows, whose
                    # signs both flip (IEEE: a - b = -(b - a)), so it is the same bits
                    key = min(seen, j) * M + max(seen, j)
                    slot_c = (key * 2654435761) & copy_mask
                    while copy_key[slot_c] != -1 and copy_key[slot_c] != key:
                        slot_c = (slot_c + 1) & copy_mask
                    if copy_key[slot_c] == key and copy_typ[slot_c] == typ:
                        h2s, h2ds = copy_h2[slot_c], copy_h2dot[slot_c]
                        ok_s = copy_ok[slot_c]
                    else:
                        _, _, _, _, h2s, h2ds, _, _, ok_s = pair_row(
                            kin, X, seen, j, d_min, A, k1, k2, z0, zf, ctol, typ
                        )
                        if copy_key[slot_c] == key or 2 * copy_used < copy_cap:
                            if copy_key[slot_c] != key:
                                copy_used += 1
                            copy_key[slot_c] = key
                            copy_typ[slot_c] = typ
                            copy_h2[slot_c] = h2s
                            copy_h2dot[slot_c] = h2ds
                            copy_ok[slot_c] = ok_s
                if ok_s > 0:
                    rhs = -(h2dot + k2 * h2) + (1.0 - rho) * (h2ds + k2 * h2s)
            replaced = False
            closing = nx * math.cos(X[i, 2]) + ny * math.sin(X[i, 2]) < 0.0
            if typ == KIND_LATERAL:
                # a beside pair keeps its lateral gap: the inside rule (centre distance)
                # does not apply, and a vehicle at rest cannot drift, so its row is neutral
                closing = False
                if still and rhs > 0.0 and g0 * g0 + g1 * g1 <= NO_AUTHORITY:
                    replaced = True
                    g0 = 0.0
                    g1 = 0.0
                    rhs = NEUTRAL_RHS
                elif rhs > 0.0:
                    # the row acts: steering is its only authority, so the steering
                    # correction bound (kept for spacing rows) is lifted to the input box
                    # (section 4; a tracker steering towards the neighbour is overridden)
                    drate = prm[F_DRATE]
                    dmax = prm[F_DMAX]
                    lo[q, 1] = min(max(-gam * (U[i, 1] + dmax), -drate), drate) - Udot[i, 1]
                    hi[q, 1] = min(max(gam * (dmax - U[i, 1]), -drate), drate) - Udot[i, 1]
            elif r < d_min and closing:
                # inside rule (section 6): inside the barrier, a vehicle whose
                # forward motion closes the gap brakes to rest and holds, whatever
                # its share of the pair row: adot <= -gamma (a - a_hold) in the box
                a_hold = 0.0 if X[i, 3] <= 0.0 and U[i, 0] < 0.0 else 0.5 * a_min
                ub = min(max(-gam * (U[i, 0] - a_hold), -jmax), jmax) - Udot[i, 0]
                hi[q, 0] = min(hi[q, 0], ub)
                if still:
                    inside_hold = True
            if not replaced and still and rhs > 0.0 and g0 * g0 + g1 * g1 <= NO_AUTHORITY:
                # standstill rule (see Notes)
                replaced = True
                if closing:
                    # hold row adot <= ub: at rest keep a <= 0 (a_hold = 0); still
                    # rolling (0 < V <= v_still), brake towards a_hold = a_min / 2
                    a_hold = 0.0 if X[i, 3] <= 0.0 else 0.5 * a_min
                    ub = min(max(-gam * (U[i, 0] - a_hold), -jmax), jmax)
                    g0 = -1.0
                    g1 = 0.0
                    rhs = Udot[i, 0] - ub
                else:
                    g0 = 0.0
                    g1 = 0.0
                    rhs = NEUTRAL_RHS
            if count < K:
                slot = count
                count += 1
            else:
                dropped[q] += 1
                slot = 0
                for k in range(1, K):
                    if H1[q, k] > H1[q, slot]:
                        slot = k
                if H1[q, slot] <= h1:
                    continue
            hold[q] = hold[q] or replaced
            G[q, slot, 0] = g0
            G[q, slot, 1] = g1
            b[q, slot] = rhs
            nbr[q, slot] = j
            dist[q, slot] = r
            H1[q, slot] = h1
            H2[q, slot] = h2
        hold[q] = hold[q] or inside_hold
    if prm[F_BACKUP] > 0.0:
        place_backup_rows(X, U, Udot, coop, ctrl, nbr, beside, crossing, related, prm, G, b, hold)
    return dropped


# ---------------------------------------------------------------------------
# Exact planar QP: min |z|^2 s.t. g z >= b (see cbf.planar_qp for the method)
# ---------------------------------------------------------------------------


@njit(cache=True)
def row_norm(x, y):
    """``math.hypot(x, y)``, bit for bit, without the libm call where one side is zero
    (C99 Annex F.10.4.3: ``hypot(x, +-0)`` is ``fabs(x)``; also for a NaN or an
    infinity): the box rows (+-1, 0), (0, +-1) and the unused rows (0, 0) of every QP,
    about half of its norms (``tests/cbf/test_row_norm.py``)."""
    if y == 0.0:
        return abs(x)
    if x == 0.0:
        return abs(y)
    return math.hypot(x, y)


@njit(cache=True)
def _check(gn, bn, used, z0, z1):
    for k in range(gn.shape[0]):
        if used[k] and gn[k, 0] * z0 + gn[k, 1] * z1 < bn[k] - FEAS_TOL:
            return False
    return True


@njit(cache=True)
def _try(gn, bn, used, k, j, z, lam):
    """KKT test of the active set {k, j} (-1 = absent). Writes z, lam on success."""
    if k < 0:
        if _check(gn, bn, used, 0.0, 0.0):
            z[0] = 0.0
            z[1] = 0.0
            return True
        return False
    if j < 0:
        lk = bn[k]
        if lk < -LAM_TOL:
            return False
        z0 = lk * gn[k, 0]
        z1 = lk * gn[k, 1]
        if _check(gn, bn, used, z0, z1):
            z[0] = z0
            z[1] = z1
            lam[k] = max(lk, 0.0)
            return True
        return False
    c = gn[k, 0] * gn[j, 0] + gn[k, 1] * gn[j, 1]
    det = 1.0 - c * c
    if det <= PARALLEL_TOL:
        return False
    lk = (bn[k] - c * bn[j]) / det
    ll = (bn[j] - c * bn[k]) / det
    if lk < -LAM_TOL or ll < -LAM_TOL:
        return False
    z0 = lk * gn[k, 0] + ll * gn[j, 0]
    z1 = lk * gn[k, 1] + ll * gn[j, 1]
    if _check(gn, bn, used, z0, z1):
        z[0] = z0
        z[1] = z1
        lam[k] = max(lk, 0.0)
        lam[j] = max(ll, 0.0)
        return True
    return False


@njit(cache=True)
def solve_scaled(g, b, warm, z, lam, gn, bn, used):
    """Solve ``min |z|^2 s.t. g z >= b`` exactly.

    Parameters
    ----------
    g : (m, 2) ndarray
        Row normals (any scale; all-zero rows are neutral if ``b <= 0``).
    b : (m,) ndarray
        Right-hand sides.
    warm : (2,) int ndarray
        Previous active set (-1 = none); updated in place.
    z : (2,) ndarray
        Output: minimiser.
    lam : (m,) ndarray
        Output: multipliers of the normalised rows (> 0 marks an active row).
    gn, bn, used : ndarray
        Work arrays of shapes (m, 2), (m,), (m,) bool.

    Returns
    -------
    int
        ``STATUS_OPTIMAL`` or ``STATUS_INFEASIBLE``.
    """
    m = g.shape[0]
    for k in range(m):
        lam[k] = 0.0
    for k in range(m):
        nrm = row_norm(g[k, 0], g[k, 1])
        if nrm > ZERO_ROW:
            gn[k, 0] = g[k, 0] / nrm
            gn[k, 1] = g[k, 1] / nrm
            bn[k] = b[k] / nrm
            used[k] = True
        else:
            used[k] = False
            # a constant row is violated by b: the feasibility tolerance of the other
            # rows applies (with ZERO_ROW a row re-based on the solution, b - g v =
            # 5e-11, turned a feasible problem infeasible; test_filtering_is_idempotent)
            if b[k] > FEAS_TOL:
                z[0] = 0.0
                z[1] = 0.0
                return STATUS_INFEASIBLE
    k0 = warm[0]
    k1 = warm[1]
    if (
        k0 < m
        and k1 < m
        and (k0 < 0 or used[k0])
        and (k1 < 0 or used[k1])
        and _try(gn, bn, used, k0, k1, z, lam)
    ):
        return STATUS_OPTIMAL
    for k in range(m):
        lam[k] = 0.0
    if _try(gn, bn, used, -1, -1, z, lam):
        warm[0] = -1
        warm[1] = -1
        return STATUS_OPTIMAL
    for k in range(m):
        if used[k] and bn[k] > 0.0 and _try(gn, bn, used, k, -1, z, lam):
            warm[0] = k
            warm[1] = -1
            return STATUS_OPTIMAL
        lam[k] = 0.0
    for k in range(m):
        if not used[k]:
            continue
        for j in range(k + 1, m):
            # an optimal pair has a row violated at z = 0: if g_k z = b_k <= 0 and
            # g_j z = b_j <= 0 with z = lk g_k + ll g_j, lk, ll >= 0, then |z|^2 <= 0
            if used[j] and (bn[k] > 0.0 or bn[j] > 0.0) and _try(gn, bn, used, k, j, z, lam):
                warm[0] = k
                warm[1] = j
                return STATUS_OPTIMAL
            lam[k] = 0.0
            lam[j] = 0.0
    z[0] = 0.0
    z[1] = 0.0
    return STATUS_INFEASIBLE


@njit(cache=True)
def solve_one(Gq, bq, loq, hiq, sw, warm, v, lam, g, bb, gn, bn, used, z):
    """The filter QP of one vehicle in v; returns ``STATUS_*``.

    ``min v^T W v s.t. Gq v >= bq, loq <= v <= hiq`` with ``W = diag(sw)^2``,
    solved in ``z = W^(1/2) v``. ``lam`` (K + 4,) receives the multipliers in the
    cvxpy convention (rows: spacing, a >= lo, a <= hi, delta >= lo, delta <= hi);
    ``g, bb, gn, bn, used, z`` are work arrays of shapes (K + 4, 2), (K + 4,),
    (K + 4, 2), (K + 4,), (K + 4,) bool and (2,).
    """
    K = bq.shape[0]
    for k in range(K):
        g[k, 0] = Gq[k, 0] / sw[0]
        g[k, 1] = Gq[k, 1] / sw[1]
        bb[k] = bq[k]
    g[K, 0] = 1.0
    g[K, 1] = 0.0
    bb[K] = sw[0] * loq[0]
    g[K + 1, 0] = -1.0
    g[K + 1, 1] = 0.0
    bb[K + 1] = -sw[0] * hiq[0]
    g[K + 2, 0] = 0.0
    g[K + 2, 1] = 1.0
    bb[K + 2] = sw[1] * loq[1]
    g[K + 3, 0] = 0.0
    g[K + 3, 1] = -1.0
    bb[K + 3] = -sw[1] * hiq[1]
    status = solve_scaled(g, bb, warm, z, lam, gn, bn, used)
    # multipliers of the unit-normal rows -> of min v^T W v s.t. G v >= b (as cvxpy);
    # a zero multiplier stays as it is (2 lam / nrm of a used row is lam's own signed
    # zero, and an unused row's is the +0 solve_scaled wrote): the norm only of the
    # active rows, the same value solve_scaled divided by
    for k in range(K):
        if lam[k] != 0.0:
            nrm = row_norm(g[k, 0], g[k, 1])
            lam[k] = 2.0 * lam[k] / nrm if nrm > ZERO_ROW else 0.0
    lam[K] *= 2.0 * sw[0]
    lam[K + 1] *= 2.0 * sw[0]
    lam[K + 2] *= 2.0 * sw[1]
    lam[K + 3] *= 2.0 * sw[1]
    v[0] = z[0] / sw[0]
    v[1] = z[1] / sw[1]
    return status


@njit(cache=True)
def solve_batch(G, b, lo, hi, sw, warm, V, lam, status):
    """Solve the filter QP of N vehicles in one compiled call.

    Parameters
    ----------
    G : (N, K, 2) ndarray
        Spacing rows in v (``G v >= b``).
    b : (N, K) ndarray
        Right-hand sides [m/s^3].
    lo, hi : (N, 2) ndarray
        Box on v (jerk [m/s^3], steering rate [rad/s]).
    sw : (2,) ndarray
        Square roots of the cost weights.
    warm : (N, 2) int ndarray
        Warm-start active sets, updated in place.
    V : (N, 2) ndarray
        Output: corrections v.
    lam : (N, K + 4) ndarray
        Output: multipliers of ``min v^T W v s.t. G v >= b, lo <= v <= hi`` (the
        cvxpy convention), rows in the order spacing, a >= lo, a <= hi,
        delta >= lo, delta <= hi.
    status : (N,) int ndarray
        Output: ``STATUS_*`` per vehicle.
    """
    N, K = b.shape
    m = K + 4
    g = np.empty((m, 2))
    bb = np.empty(m)
    gn = np.empty((m, 2))
    bn = np.empty(m)
    used = np.empty(m, dtype=np.bool_)
    z = np.empty(2)
    for q in range(N):
        status[q] = solve_one(
            G[q], b[q], lo[q], hi[q], sw, warm[q], V[q], lam[q], g, bb, gn, bn, used, z
        )


# ---------------------------------------------------------------------------
# One fleet call
# ---------------------------------------------------------------------------


@njit(cache=True)
def fallback(U_i, Phi_i, prm, Gq, bq, loq, hiq, udot_q, v_q):
    """Fallback of an infeasible QP: the longitudinal extreme, the tracker's steering.

    Maximum braking (the low end of the jerk box, which includes the inside
    rule's hold bound) unless every spacing row that the jerk can move and that
    is violated at one end of the box wants *more* jerk (``G[k, 0] >= 0``: every
    such neighbour is behind, forward motion opens every gap) and one of them is
    violated under maximum braking: then the high end (escape forward). A row
    that holds at both ends does not take part (a harmless car far ahead would turn
    a leader's escape into braking in front of its follower:
    ``test_a_harmless_car_far_ahead_does_not_turn_the_escape_into_braking``). The steering
    rate is the tracker's nominal one, clipped into its box (lane keeping; the
    braking argument of h1 does not use the steering). Writes the rate and the
    correction; returns the slack: the largest violation [m/s^3] of a spacing row
    by the returned rate (0 if none).
    """
    steer = min(max(0.0, loq[1]), hiq[1])
    forward = False
    for k in range(bq.shape[0]):
        base = bq[k] - Gq[k, 1] * steer
        # violated under maximum braking (not at v = 0: a row that holds at the
        # nominal rate can still conflict with the box, e.g. a car behind its plan
        # whose tracker asks for more jerk than gamma (a_max - a) allows)
        braking_violates = base - Gq[k, 0] * loq[0] > 0.0
        if not braking_violates and base - Gq[k, 0] * hiq[0] <= 0.0:
            continue  # holds at both ends of the box: no say in the direction
        if Gq[k, 0] < -ZERO_ROW:
            forward = False
            break
        if Gq[k, 0] > ZERO_ROW and braking_violates:
            forward = True
    v_q[0] = hiq[0] if forward else loq[0]
    v_q[1] = steer
    udot_q[0] = Phi_i[0] + v_q[0]
    udot_q[1] = Phi_i[1] + v_q[1]
    worst = 0.0
    for k in range(bq.shape[0]):
        viol = bq[k] - Gq[k, 0] * v_q[0] - Gq[k, 1] * v_q[1]
        worst = max(worst, viol)
    return worst


@njit(cache=True)
def filter_fleet(
    X,
    U,
    Phi,
    coop,
    ident,
    nbok,
    ctrl,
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
):
    """Filter the controlled vehicles; every output array is written in place.

    Parameters
    ----------
    X, U, Phi : ndarray
        (M, 6) plant states, (M, 2) inputs, (M, 2) nominal / assumed rates.
    coop : (M,) bool ndarray
        Automated (cooperative) vehicles.
    ident, nbok : ndarray
        Row identities and neighbour mask (see :func:`assemble_rows`).
    ctrl : (N,) int ndarray
        Vehicles to filter.
    prm, sw : ndarray
        ``FilterParams.vector()`` and ``FilterParams.sqrt_weights()``.
    warm : (N, 2) int ndarray
        Warm-start active sets (updated).
    udot, V, slack, active, status, nbr, dist, H1, H2, dropped : ndarray
        Outputs (see :class:`cbf.results.FleetResult`); K is ``nbr.shape[1]``.
    beside : (P, 6) ndarray
        Beside pairs, lateral rows (see :func:`assemble_rows`); (0, 6) for none.
    crossing, related : (C, 2) int ndarray, bool
        The relation's crossing pairs (see :func:`assemble_rows`).

    Returns
    -------
    int
        Number of vehicles with non-finite data, or -1 (nothing written) if an
        index in ``ctrl`` is outside ``[0, M)``.
    """
    M = X.shape[0]
    N = ctrl.shape[0]
    K = nbr.shape[1]
    m = K + 4
    for q in range(N):
        if ctrl[q] < 0 or ctrl[q] >= M:
            return -1
    valid = np.empty(M, dtype=np.bool_)
    finite_rows(X, U, Phi, valid)
    G = np.empty((N, K, 2))
    b = np.empty((N, K))
    lo = np.empty((N, 2))
    hi = np.empty((N, 2))
    hold = np.empty(N, dtype=np.bool_)
    dropped[:] = assemble_rows(
        X, U, Phi, coop, ident, nbok, valid, ctrl, prm, G, b, nbr, dist, H1, H2, lo, hi, hold,
        beside, crossing, related,
    )  # fmt: skip
    g = np.empty((m, 2))
    bb = np.empty(m)
    gn = np.empty((m, 2))
    bn = np.empty(m)
    used = np.empty(m, dtype=np.bool_)
    z = np.empty(2)
    lam = np.empty(m)
    jmax = prm[F_JERK]
    for q in range(N):
        i = ctrl[q]
        slack[q] = 0.0
        ok = False
        if valid[i]:
            qp = solve_one(G[q], b[q], lo[q], hi[q], sw, warm[q], V[q], lam, g, bb, gn, bn, used, z)
            ok = qp == STATUS_OPTIMAL
        if ok:
            udot[q, 0] = Phi[i, 0] + V[q, 0]
            udot[q, 1] = Phi[i, 1] + V[q, 1]
            if hold[q]:
                status[q] = HOLD
            elif V[q, 0] == 0.0 and V[q, 1] == 0.0:
                status[q] = INACTIVE
            else:
                status[q] = ACTIVE
            for k in range(m):
                active[q, k] = lam[k] > 0.0
            continue
        for k in range(m):
            active[q, k] = False
        if valid[i]:
            slack[q] = fallback(U[i], Phi[i], prm, G[q], b[q], lo[q], hi[q], udot[q], V[q])
            status[q] = INFEASIBLE
        else:
            udot[q, 0] = -jmax
            udot[q, 1] = 0.0
            V[q, 0] = 0.0
            V[q, 1] = 0.0
            status[q] = INVALID_INPUT
    n_invalid = 0
    for m_ in range(M):
        if not valid[m_]:
            n_invalid += 1
    return n_invalid


# ---------------------------------------------------------------------------
# Backup-set barrier of a crossing pair (cbf.barriers.backup_barrier is its face)
# ---------------------------------------------------------------------------

BACKUP_GRID = 97  # samples of the min over tau on [0, T_stop] before the refine
BACKUP_REFINE = 48  # golden-section steps on the grid minimum's bracket (0.618^48 ~ 1e-10)
GOLDEN = 0.6180339887498949  # (sqrt(5) - 1) / 2
# backup_pair's search compares squared distances and takes the distances (libm's hypot)
# only where two squares are within a factor 1 + SQ_TIE: outside it the squares' order is
# the distances' order, so each comparison, and h_b and tau, are the bits of comparing the
# distances themselves. 1e-12 (about 4500 ulp) is some 700 times what the rounding of two
# squares (2 ulp each) and of two hypots (under 1 ulp each) can need; between SQ_LO and
# SQ_HI a square neither underflows nor overflows (outside, the distances are compared).
SQ_TIE = 1.0e-12
SQ_LO = 1.0e-280
SQ_HI = 1.0e280


@njit(cache=True)
def brake_arc_setup(V, a, b, J):
    """The part of :func:`brake_arc` that does not depend on ``tau``: ``(still, V, a, t1,
    sg, T, v1, s1)``, ``still`` when the vehicle neither moves nor accelerates (no arc)."""
    V = max(V, 0.0)
    if V <= 0.0 and a <= 0.0:
        return True, V, a, 0.0, 0.0, 0.0, 0.0, 0.0
    if math.isinf(J):
        t1 = 0.0
        sg = 0.0
    else:
        t1 = abs(a + b) / J
        sg = -J if a > -b else J
    T = -1.0
    if t1 > 0.0:
        disc = a * a - 2.0 * sg * V
        if disc >= 0.0:
            root = (a + math.sqrt(disc)) / -sg if sg < 0.0 else (-a - math.sqrt(disc)) / sg
            if 0.0 <= root <= t1:
                T = root
    v1 = max(V + a * t1 + 0.5 * sg * t1 * t1, 0.0)
    s1 = V * t1 + 0.5 * a * t1 * t1 + sg * t1 * t1 * t1 / 6.0
    if T < 0.0:
        T = t1 + v1 / b
    return False, V, a, t1, sg, T, v1, s1


@njit(cache=True)
def brake_arc_s(tau, b, arc):
    """The arc length of :func:`brake_arc` at ``tau`` from its :func:`brake_arc_setup`
    ``arc`` (the same operations: the same bits)."""
    still, V, a, t1, sg, T, v1, s1 = arc
    if still:
        return 0.0
    tc = min(tau, T)
    if tc <= t1:
        return V * tc + 0.5 * a * tc * tc + sg * tc * tc * tc / 6.0
    u = tc - t1
    return s1 + v1 * u - 0.5 * b * u * u


@njit(cache=True)
def brake_arc(tau, V, a, b, J):
    """Arc length of the backup manoeuvre at ``tau`` and its sensitivities (scalar).

    From speed V >= 0 and acceleration a, the acceleration moves to -b at jerk J (inf: at
    once), then holds -b; the speed stops at 0 and stays. Returns ``(s, ds_dV, ds_da,
    T_stop)``: ``ds_dV = min(tau, T_stop)``, ``ds_da = int_0^min(tau, T_stop) min(t, t1)
    dt`` with ``t1 = |a + b| / J`` (docs/safety_filter.md, section 3).
    """
    arc = brake_arc_setup(V, a, b, J)
    if arc[0]:
        return 0.0, 0.0, 0.0, 0.0
    t1, T = arc[3], arc[5]
    s = brake_arc_s(tau, b, arc)
    tc = min(tau, T)
    if tc <= t1:
        return s, tc, 0.5 * tc * tc, T
    u = tc - t1
    return s, tc, 0.5 * t1 * t1 + t1 * u, T


@njit(cache=True)
def _backup_w(tau, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf):
    """The vector at ``tau`` from the first's ray to the later's braked position (its
    length is the distance) and its squared length; ``arc_l``, ``arc_f`` the two
    vehicles' :func:`brake_arc_setup`."""
    s_l = brake_arc_s(tau, A, arc_l)
    s_f = brake_arc_s(tau, bf, arc_f)
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma = max(qx * cf + qy * sf_, s_f)
    wx = qx - sigma * cf
    wy = qy - sigma * sf_
    return wx, wy, wx * wx + wy * wy


@njit(cache=True)
def _sq_below(qa, qb):
    """Whether squared distances ``qa``, ``qb`` put the first distance below the second
    beyond rounding (``SQ_TIE``); False says nothing."""
    return qa >= SQ_LO and qb <= SQ_HI and qa * (1.0 + SQ_TIE) < qb


@njit(cache=True)
def backup_pair(xl, yl, pl, Vl, al, xf, yf, pf, Vf, af, d, A, J, a_first, gl, gf):
    """The backup barrier h_b of one crossing pair, its minimiser tau and gradients.

    ``(x, y, psi, V, a)`` of the later and of the first vehicle; writes the gradients over
    these five into ``gl``, ``gf`` (5,) and returns ``(h_b, tau)`` (:func:`cbf.barriers.
    backup_barrier` has the definition). The search: the grid's first smallest sample, the
    golden-section steps around it, the midpoint, each comparison as on the distances
    (``SQ_TIE``; ``tests/cbf/test_backup_pair_exact.py`` keeps the search that takes
    every distance, and checks both give the same bits).
    """
    cl, sl_ = math.cos(pl), math.sin(pl)
    cf, sf_ = math.cos(pf), math.sin(pf)
    bf = -a_first
    arc_l = brake_arc_setup(Vl, al, A, J)
    arc_f = brake_arc_setup(Vf, af, bf, math.inf)
    T = max(arc_l[5], 0.0)
    best_t = 0.0
    bx, by, bq = _backup_w(0.0, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
    best = -1.0  # the distance of the best sample, once taken (a distance is >= 0)
    step = T / (BACKUP_GRID - 1)
    for k in range(1, BACKUP_GRID):
        t = k * step
        wx, wy, q = _backup_w(t, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        if _sq_below(q, bq):
            bx, by, bq, best, best_t = wx, wy, q, -1.0, t
        elif not _sq_below(bq, q):
            if best < 0.0:
                best = math.hypot(bx, by)
            f = math.hypot(wx, wy)
            if f < best:
                bx, by, bq, best, best_t = wx, wy, q, f, t
    if best < 0.0:
        best = math.hypot(bx, by)
    if T > 0.0:
        lo = max(best_t - step, 0.0)
        hi = min(best_t + step, T)
        c = hi - GOLDEN * (hi - lo)
        e = lo + GOLDEN * (hi - lo)
        cx, cy, qc = _backup_w(c, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        ex, ey, qe = _backup_w(e, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        fc = -1.0
        fe = -1.0
        for _ in range(BACKUP_REFINE):
            c_below = _sq_below(qc, qe)
            if not c_below and not _sq_below(qe, qc):
                if fc < 0.0:
                    fc = math.hypot(cx, cy)
                if fe < 0.0:
                    fe = math.hypot(ex, ey)
                c_below = fc < fe
            if c_below:
                hi, e, ex, ey, qe, fe = e, c, cx, cy, qc, fc
                c = hi - GOLDEN * (hi - lo)
                cx, cy, qc = _backup_w(c, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
                fc = -1.0
            else:
                lo, c, cx, cy, qc, fc = c, e, ex, ey, qe, fe
                e = lo + GOLDEN * (hi - lo)
                ex, ey, qe = _backup_w(e, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
                fe = -1.0
        mid = 0.5 * (lo + hi)
        wx, wy, _ = _backup_w(mid, xl, yl, cl, sl_, arc_l, A, xf, yf, cf, sf_, arc_f, bf)
        f = math.hypot(wx, wy)
        if f < best:
            best, best_t = f, mid
    tau = best_t
    # the gradient at tau (Danskin: the partial derivatives at fixed tau)
    s_l, dl_dV, dl_da, _ = brake_arc(tau, Vl, al, A, J)
    s_f, df_dV, df_da, _ = brake_arc(tau, Vf, af, bf, math.inf)
    qx = xl + cl * s_l - xf
    qy = yl + sl_ * s_l - yf
    sigma_foot = qx * cf + qy * sf_
    at_start = sigma_foot <= s_f
    sigma = s_f if at_start else sigma_foot
    wx = qx - sigma * cf
    wy = qy - sigma * sf_
    r = max(math.hypot(wx, wy), 1.0e-12)
    nx, ny = wx / r, wy / r
    n_el = nx * cl + ny * sl_
    n_ef = nx * cf + ny * sf_
    gl[0] = nx
    gl[1] = ny
    gl[2] = (-nx * sl_ + ny * cl) * s_l
    gl[3] = n_el * dl_dV
    gl[4] = n_el * dl_da
    gf[0] = -nx
    gf[1] = -ny
    gf[2] = -(-nx * sf_ + ny * cf) * sigma
    gf[3] = -n_ef * df_dV if at_start else 0.0
    gf[4] = -n_ef * df_da if at_start else 0.0
    return best - d, tau


@njit(cache=True)
def backup_batch(L, F, d, A, J, a_first, h, tau, GL, GF):
    """:func:`backup_pair` of n pairs: ``L``, ``F`` (n, 5) the later's and the first's
    ``(x, y, psi, V, a)``; writes ``h``, ``tau`` (n,) and ``GL``, ``GF`` (n, 5)."""
    for k in range(L.shape[0]):
        h[k], tau[k] = backup_pair(
            L[k, 0], L[k, 1], L[k, 2], L[k, 3], L[k, 4],
            F[k, 0], F[k, 1], F[k, 2], F[k, 3], F[k, 4],
            d, A, J, a_first, GL[k], GF[k],
        )  # fmt: skip


@njit(cache=True)
def _sum5(a0, a1, a2, a3, a4):
    """``np.sum`` of five floats along an axis (numpy adds them in order from 0.0)."""
    return ((((0.0 + a0) + a1) + a2) + a3) + a4


@njit(cache=True)
def place_backup_rows(X, U, Udot, coop, ctrl, nbr, beside, crossing, related, prm, G, b, hold):
    """Replace the spacing rows of crossing pairs by backup-barrier rows (in place).

    The compiled twin of :func:`cbf.barriers.backup_rows` (its docstring has the rule),
    operation for operation, so the rows are the same bits
    (``tests/cbf/test_backup_rows_compiled.py``); :func:`assemble_rows` calls it last when
    ``prm[F_BACKUP] > 0`` (``FilterParams(crossing_barrier="backup")``), so the compiled
    filter and the fused fleet step carry the option. Returns the number of rows replaced.
    """
    N = ctrl.shape[0]
    K = nbr.shape[1]
    P = beside.shape[0]
    still_v = prm[F_VSTILL]
    sin_tol = prm[F_CONETOL]
    d = prm[F_DMIN]
    A = prm[F_BRAKE]
    J = prm[F_BJERK]
    a_min = prm[F_AMIN]
    k1 = prm[F_KAPPA1]
    gam = prm[F_GAMMA_U]
    jmax = prm[F_JERK]
    gl = np.empty(5)
    gf = np.empty(5)
    n_rows = 0
    C = crossing.shape[0]
    c0 = 0
    for q in range(N):
        i = ctrl[q]
        while c0 < C and crossing[c0, 0] < q:
            c0 += 1
        c1 = c0
        while c1 < C and crossing[c1, 0] == q:
            c1 += 1
        for k in range(K):
            j = nbr[q, k]
            if j < 0:
                continue
            if related:
                listed = False
                for cc in range(c0, c1):
                    if crossing[cc, 1] == j:
                        listed = True
                        break
                if not listed:
                    continue  # not listed (a turned leader and its followers, beside): h1
            beside_pair = False
            for pp in range(P):
                if int(beside[pp, BQ]) == q and int(beside[pp, BJ]) == j:
                    beside_pair = True
                    break
            if beside_pair:
                continue
            dpsi = X[i, 2] - X[j, 2]
            sin_d = abs(math.sin(dpsi))
            cos_d = math.cos(dpsi)
            opposing = cos_d < 0.0 and sin_d <= SIN_OPPOSING
            if not (sin_d > sin_tol) or opposing:
                continue
            if not related and (not coop[i] or not coop[j]):
                continue  # the relation's table lists automated pairs by vehicle type
            # the roles (cbf.barriers.crossing_roles with sin_min = 0)
            psi_i, psi_j = X[i, 2], X[j, 2]
            cross = math.sin(psi_j - psi_i)
            c = cross if abs(cross) >= 0.0 else 1.0
            dx = X[j, 0] - X[i, 0]
            dy = X[j, 1] - X[i, 1]
            lam_i = (dx * math.sin(psi_j) - dy * math.cos(psi_j)) / c
            lam_j = (dx * math.sin(psi_i) - dy * math.cos(psi_i)) / c
            t_i = lam_i / max(X[i, 3], 1.0e-6) if lam_i > 0.0 else -np.inf
            t_j = lam_j / max(X[j, 3], 1.0e-6) if lam_j > 0.0 else -np.inf
            n_rows += 1
            if not t_i >= t_j:
                # the first vehicle: every motion it can make is in the later one's set
                G[q, k, 0] = 0.0
                G[q, k, 1] = 0.0
                b[q, k] = NEUTRAL_RHS
                continue
            stand_i = X[i, 3] <= still_v and U[i, 0] < 0.0
            stand_j = X[j, 3] <= still_v and U[j, 0] < 0.0
            h, _ = backup_pair(
                X[i, 0], X[i, 1], X[i, 2], 0.0 if stand_i else X[i, 3], U[i, 0],
                X[j, 0], X[j, 1], X[j, 2], 0.0 if stand_j else X[j, 3], U[j, 0],
                d, A, J, a_min, gl, gf,
            )  # fmt: skip
            ci, si = math.cos(X[i, 2]), math.sin(X[i, 2])
            cj, sj = math.cos(X[j, 2]), math.sin(X[j, 2])
            hdot0 = _sum5(
                gl[0] * (ci * X[i, 3] - si * X[i, 4]),
                gl[1] * (si * X[i, 3] + ci * X[i, 4]),
                gl[2] * X[i, 5],
                gl[3] * (0.0 if stand_i else U[i, 0]),
                gl[4] * Udot[i, 0],
            ) + _sum5(
                gf[0] * (cj * X[j, 3] - sj * X[j, 4]),
                gf[1] * (sj * X[j, 3] + cj * X[j, 4]),
                gf[2] * X[j, 5],
                gf[3] * (0.0 if stand_j else U[j, 0]),
                gf[4] * 0.0,
            )
            g_a = gl[4]
            rhs = -(hdot0 + k1 * h)
            G[q, k, 0] = g_a
            G[q, k, 1] = 0.0
            b[q, k] = rhs
            if stand_i and g_a * g_a <= NO_AUTHORITY and rhs > 0.0:
                # standing on the brakes with a violated row: hold (the standstill rule)
                a_hold = 0.0 if X[i, 3] <= 0.0 else 0.5 * a_min
                ub = min(max(-gam * (U[i, 0] - a_hold), -jmax), jmax)
                G[q, k, 0] = -1.0
                b[q, k] = Udot[i, 0] - ub
                hold[q] = True
    return n_rows
