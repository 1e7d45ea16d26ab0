"""Compiled (numba) scalar cores of the fleet kernel; see :mod:`tracker.fleet_kernel`.

These functions are the same equations as :mod:`tracker.bicycle`,
:mod:`tracker.predictor`, :mod:`tracker.damped_inverse` and :mod:`tracker.laws`,
written for speed: scalars instead of small arrays, the Jacobian stored by its 19
structural non-zeros, and ``cos``/``sin``/``tan`` of the held steering angle
computed once per prediction. ``tests/tracker/test_fleet_kernel.py`` checks them
against the reference modules to 1e-9.

Packed parameter slots are those of :mod:`tracker.params`.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from tracker import _numba_cache
from tracker.params import (
    L_AMAX,
    L_AMIN,
    L_DMAX,
    L_DRATE,
    L_JERK,
    P_CF,
    P_CR,
    P_IZ,
    P_LF,
    P_LR,
    P_M,
    P_TAU,
    P_VHI,
    P_VLO,
    T_ALPHA,
    T_ASCALE,
    T_DSCALE,
    T_HOLD_ACCEL,
    T_HOLD_SPEED,
    T_HOLD_TAU,
    T_HORIZON,
    T_LAMBDA,
    T_SIGMA,
    T_STEER_TAU,
    T_STEP,
)

_numba_cache.install()  # before any kernel loads: cached loads skip numba's full set-up

LAW_BASIC, LAW_COMPENSATED, LAW_STATIC = 0, 1, 2
# Structural non-zeros of A (16) and B (3), in the order written by _fj.
J_X_PSI, J_X_VX, J_X_VY, J_Y_PSI, J_Y_VX, J_Y_VY = range(6)
J_VX_VX, J_VX_VY, J_VX_OM = 6, 7, 8
J_VY_VX, J_VY_VY, J_VY_OM = 9, 10, 11
J_OM_VX, J_OM_VY, J_OM_OM = 12, 13, 14
J_B_VY_D, J_B_OM_D = 15, 16
N_JAC = 17  # A[psi, omega] = 1 and B[vx, a] = 1 are constants and not stored
SCRATCH = 64
ROTATE_TAYLOR_MAX = 0.02  # rad
# Reassociation and contraction only: NaN and Inf keep their IEEE meaning, so a
# non-finite state still shows up as non-finite output instead of being optimised away.
FASTMATH = {"contract", "reassoc", "arcp", "nsz"}


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _blend(vx, P):
    span = P[P_VHI] - P[P_VLO]
    s = (vx - P[P_VLO]) / span
    if s <= 0.0:
        return 0.0, 0.0
    if s >= 1.0:
        return 1.0, 0.0
    return s * s * (3.0 - 2.0 * s), 6.0 * s * (1.0 - s) / span


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _rotate(c, s, dpsi):
    """(cos, sin) of psi + dpsi from those of psi.

    The predictor's heading advances by ``h * omega`` per Euler step, which is
    small; cos/sin of the increment by Taylor series (truncation below 1e-17 for
    |dpsi| <= 0.02 rad), exact functions above that.
    """
    if abs(dpsi) <= ROTATE_TAYLOR_MAX:
        d2 = dpsi * dpsi
        cd = 1.0 - d2 * (0.5 - d2 * (1.0 / 24.0 - d2 * (1.0 / 720.0 - d2 / 40320.0)))
        sd = dpsi * (1.0 - d2 * (1.0 / 6.0 - d2 * (1.0 / 120.0 - d2 / 5040.0)))
    else:
        cd, sd = math.cos(dpsi), math.sin(dpsi)
    return c * cd - s * sd, s * cd + c * sd


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _fj(vx, vy, om, c, s, a, delta, cd, sd, td, P):
    """xdot[0:6] and the 17 structural non-zeros of A = df/dx, B = df/du, on scalars."""
    w, dw = _blend(vx, P)
    lf, lr = P[P_LF], P[P_LR]
    L = lf + lr
    tau = P[P_TAU]
    kvy = (vx * lr * td / L - vy) / tau
    kom = (vx * td / L - om) / tau
    k = 1.0 - w
    sec2 = 1.0 / (cd * cd)
    j_vy_vx = k * (lr * td / (L * tau))
    j_vy_vy = k * (-1.0 / tau)
    j_vy_om = 0.0
    j_om_vx = k * (td / (L * tau))
    j_om_vy = 0.0
    j_om_om = k * (-1.0 / tau)
    j_b_vy_d = k * (vx * lr * sec2 / (L * tau))
    j_b_om_d = k * (vx * sec2 / (L * tau))
    if w > 0.0:
        m, Iz, Cf, Cr = P[P_M], P[P_IZ], P[P_CF], P[P_CR]
        nf = vy + lf * om
        nr = vy - lr * om
        qf = nf * nf + vx * vx
        qr = nr * nr + vx * vx
        af_vx, af_vy, af_om = nf / qf, -vx / qf, -lf * vx / qf
        ar_vx, ar_vy, ar_om = nr / qr, -vx / qr, lr * vx / qr
        alpha_f = delta - math.atan2(nf, vx)
        alpha_r = -math.atan2(nr, vx)
        fyf = Cf * alpha_f
        fyr = Cr * alpha_r
        dvy = (fyf * cd + fyr) / m - om * vx
        dom = (lf * fyf * cd - lr * fyr) / Iz
        j_vy_vx += w * ((Cf * cd * af_vx + Cr * ar_vx) / m - om) + dw * (dvy - kvy)
        j_vy_vy += w * ((Cf * cd * af_vy + Cr * ar_vy) / m)
        j_vy_om += w * ((Cf * cd * af_om + Cr * ar_om) / m - vx)
        j_om_vx += w * ((lf * Cf * cd * af_vx - lr * Cr * ar_vx) / Iz) + dw * (dom - kom)
        j_om_vy += w * ((lf * Cf * cd * af_vy - lr * Cr * ar_vy) / Iz)
        j_om_om += w * ((lf * Cf * cd * af_om - lr * Cr * ar_om) / Iz)
        j_b_vy_d += w * (Cf * (cd - alpha_f * sd) / m)
        j_b_om_d += w * (lf * Cf * (cd - alpha_f * sd) / Iz)
        vydot = w * dvy + k * kvy
        omdot = w * dom + k * kom
    else:
        vydot = kvy
        omdot = kom
    vxdot = a + w * om * vy
    if vx <= 0.0 and vxdot < 0.0:
        vxdot = 0.0
    return (
        vx * c - vy * s,
        vx * s + vy * c,
        om,
        vxdot,
        vydot,
        omdot,
        -vx * s - vy * c,
        c,
        -s,
        vx * c - vy * s,
        s,
        c,
        dw * om * vy,
        w * om,
        w * vy,
        j_vy_vx,
        j_vy_vy,
        j_vy_om,
        j_om_vx,
        j_om_vy,
        j_om_om,
        j_b_vy_d,
        j_b_om_d,
    )


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _f(vx, vy, om, c, s, a, delta, cd, td, P):
    """The dynamic rows xdot[3:6] on scalars (the kinematic rows are the caller's)."""
    w, _ = _blend(vx, P)
    L = P[P_LF] + P[P_LR]
    tau = P[P_TAU]
    kvy = (vx * P[P_LR] * td / L - vy) / tau
    kom = (vx * td / L - om) / tau
    if w > 0.0:
        alpha_f = delta - math.atan2(vy + P[P_LF] * om, vx)
        alpha_r = -math.atan2(vy - P[P_LR] * om, vx)
        fyf = P[P_CF] * alpha_f
        fyr = P[P_CR] * alpha_r
        dvy = (fyf * cd + fyr) / P[P_M] - om * vx
        dom = (P[P_LF] * fyf * cd - P[P_LR] * fyr) / P[P_IZ]
        vydot = w * dvy + (1.0 - w) * kvy
        omdot = w * dom + (1.0 - w) * kom
    else:
        vydot = kvy
        omdot = kom
    vxdot = a + w * om * vy
    if vx <= 0.0 and vxdot < 0.0:
        vxdot = 0.0
    return vxdot, vydot, omdot


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def predict_one(x, a, delta, P, TP, n, frozen, want_z, scratch, g, dgdu, z_out):
    """Held-input Euler predictor with sensitivities for one vehicle.

    Writes g (2,), dgdu (2, 2), z_out (2,); ``scratch`` is not used (kept for the
    callers' signature). Every quantity of the loop is a local scalar, so the
    compiler keeps them in registers (with arrays it could not tell the work space
    from the parameters and reloaded both every Euler step).
    """
    h = TP[T_STEP]
    cd, sd, td = math.cos(delta), math.sin(delta), math.tan(delta)
    x0, x1, x2, x3, x4, x5 = x[0], x[1], x[2], x[3], x[4], x[5]
    a0 = a1 = a2 = a3 = a4 = a5 = 0.0  # Phi column for a
    d0 = d1 = d2 = d3 = d4 = d5 = 0.0  # Phi column for delta
    c, s = math.cos(x2), math.sin(x2)
    z0, z1, z2, z3, z4, z5, J0, J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11, J12, J13, J14, \
        J15, J16 = _fj(x3, x4, x5, c, s, a, delta, cd, sd, td, P)  # fmt: skip
    for _ in range(n):
        if frozen:
            f0 = x3 * c - x4 * s
            f1 = x3 * s + x4 * c
            f2 = x5
            f3, f4, f5 = _f(x3, x4, x5, c, s, a, delta, cd, td, P)
        else:
            f0, f1, f2, f3, f4, f5, J0, J1, J2, J3, J4, J5, J6, J7, J8, J9, J10, J11, J12, \
                J13, J14, J15, J16 = _fj(x3, x4, x5, c, s, a, delta, cd, sd, td, P)  # fmt: skip
        # Phi' = A Phi + B, one column per input (A by its non-zeros)
        t0 = J0 * a2 + J1 * a3 + J2 * a4
        t1 = J3 * a2 + J4 * a3 + J5 * a4
        t2 = a5
        t3 = J6 * a3 + J7 * a4 + J8 * a5 + 1.0
        t4 = J9 * a3 + J10 * a4 + J11 * a5
        t5 = J12 * a3 + J13 * a4 + J14 * a5
        a0, a1, a2, a3, a4, a5 = (
            a0 + h * t0, a1 + h * t1, a2 + h * t2, a3 + h * t3, a4 + h * t4, a5 + h * t5
        )  # fmt: skip
        t0 = J0 * d2 + J1 * d3 + J2 * d4
        t1 = J3 * d2 + J4 * d3 + J5 * d4
        t2 = d5
        t3 = J6 * d3 + J7 * d4 + J8 * d5
        t4 = J9 * d3 + J10 * d4 + J11 * d5 + J15
        t5 = J12 * d3 + J13 * d4 + J14 * d5 + J16
        d0, d1, d2, d3, d4, d5 = (
            d0 + h * t0, d1 + h * t1, d2 + h * t2, d3 + h * t3, d4 + h * t4, d5 + h * t5
        )  # fmt: skip
        if want_z:
            t0 = J0 * z2 + J1 * z3 + J2 * z4
            t1 = J3 * z2 + J4 * z3 + J5 * z4
            t2 = z5
            t3 = J6 * z3 + J7 * z4 + J8 * z5
            t4 = J9 * z3 + J10 * z4 + J11 * z5
            t5 = J12 * z3 + J13 * z4 + J14 * z5
            z0, z1, z2, z3, z4, z5 = (
                z0 + h * t0, z1 + h * t1, z2 + h * t2, z3 + h * t3, z4 + h * t4, z5 + h * t5
            )  # fmt: skip
        x0, x1, x2, x3, x4, x5 = (
            x0 + h * f0, x1 + h * f1, x2 + h * f2, x3 + h * f3, x4 + h * f4, x5 + h * f5
        )  # fmt: skip
        x3 = max(x3, 0.0)
        c, s = _rotate(c, s, h * f2)
    g[0] = x0
    g[1] = x1
    dgdu[0, 0] = a0
    dgdu[1, 0] = a1
    dgdu[0, 1] = d0
    dgdu[1, 1] = d1
    z_out[0] = z0
    z_out[1] = z1


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def damped_solve_one(Jm, e0, e1, TP):
    """Damped inverse solve J^+ e (see tracker.damped_inverse); returns (s0, s1, sigma_min)."""
    norm = 0.5 * TP[T_HORIZON] * TP[T_HORIZON]
    d2 = TP[T_DSCALE] / TP[T_ASCALE]
    j00 = Jm[0, 0] / norm
    j01 = Jm[0, 1] * d2 / norm
    j10 = Jm[1, 0] / norm
    j11 = Jm[1, 1] * d2 / norm
    m00 = j00 * j00 + j10 * j10
    m01 = j00 * j01 + j10 * j11
    m11 = j01 * j01 + j11 * j11
    tr = m00 + m11
    det = m00 * m11 - m01 * m01
    disc = math.sqrt(max(tr * tr * 0.25 - det, 0.0))
    sigma_min = math.sqrt(max(tr * 0.5 - disc, 0.0))
    ratio = sigma_min / TP[T_SIGMA]
    lam = TP[T_LAMBDA] * (1.0 - ratio * ratio) if ratio < 1.0 else 0.0
    a00 = m00 + lam
    a11 = m11 + lam
    b0 = j00 * e0 + j10 * e1
    b1 = j01 * e0 + j11 * e1
    dd = a00 * a11 - m01 * m01
    s0 = (a11 * b0 - m01 * b1) / dd / norm
    s1 = (a00 * b1 - m01 * b0) / dd / norm
    return s0, s1 * d2, sigma_min


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _smoothstep(s):
    """C1 smoothstep: 0 for s <= 0, 1 for s >= 1, s^2 (3 - 2 s) in between."""
    if s <= 0.0:
        return 0.0
    if s >= 1.0:
        return 1.0
    return s * s * (3.0 - 2.0 * s)


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def standstill_one(vx, a, delta, ra, rd, P, TP):
    """Standstill anti-windup of the NR rate (see tracker.laws.standstill_rate).

    Steering: ``w rd + (1 - w) (-delta / tau_s)``, ``w = S(vx / v_blend_low)``.
    Acceleration: ``ra + h max(0, (a_hold - a) / tau_a - ra)``,
    ``h = 1 - S(vx / v_hold)``.
    """
    v = max(vx, 0.0)
    w = _smoothstep(v / P[P_VLO])
    rd = w * rd - (1.0 - w) * delta / TP[T_STEER_TAU]
    h = 1.0 - _smoothstep(v / TP[T_HOLD_SPEED])
    lift = (TP[T_HOLD_ACCEL] - a) / TP[T_HOLD_TAU] - ra
    if h > 0.0 and lift > 0.0:
        ra = ra + h * lift
    return ra, rd


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rate_one(
    x,
    a,
    delta,
    r0,
    r1,
    rd0,
    rd1,
    P,
    TP,
    LIM,
    law,
    n,
    frozen,
    newton_iters,
    dt,
    scratch,
    g,
    dgdu,
    zz,
):
    """Unsaturated NR rate for one vehicle, standstill anti-windup included;
    returns (udot_a, udot_delta, sigma_min)."""
    ra, rd, sig = _law_rate_one(
        x,
        a,
        delta,
        r0,
        r1,
        rd0,
        rd1,
        P,
        TP,
        LIM,
        law,
        n,
        frozen,
        newton_iters,
        dt,
        scratch,
        g,
        dgdu,
        zz,
    )
    ra, rd = standstill_one(x[3], a, delta, ra, rd, P, TP)
    return ra, rd, sig


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _law_rate_one(
    x,
    a,
    delta,
    r0,
    r1,
    rd0,
    rd1,
    P,
    TP,
    LIM,
    law,
    n,
    frozen,
    newton_iters,
    dt,
    scratch,
    g,
    dgdu,
    zz,
):
    """The NR law's own rate (tracker.laws.nominal_rate before standstill_rate)."""
    predict_one(x, a, delta, P, TP, n, frozen, law == LAW_COMPENSATED, scratch, g, dgdu, zz)
    if law == LAW_BASIC:
        s0, s1, sig = damped_solve_one(dgdu, r0 - g[0], r1 - g[1], TP)
        return TP[T_ALPHA] * s0, TP[T_ALPHA] * s1, sig
    if law == LAW_COMPENSATED:
        al = TP[T_ALPHA]
        s0, s1, sig = damped_solve_one(
            dgdu, al * (r0 - g[0]) + rd0 - zz[0], al * (r1 - g[1]) + rd1 - zz[1], TP
        )
        return s0, s1, sig
    # Static limit: projected Newton iterations from the current input.
    g_keep0, g_keep1 = g[0], g[1]
    j00, j01, j10, j11 = dgdu[0, 0], dgdu[0, 1], dgdu[1, 0], dgdu[1, 1]
    ua, ud = a, delta
    sig0 = 0.0
    gi = np.empty(2)
    Ji = np.empty((2, 2))
    zi = np.empty(2)
    gi[0], gi[1] = g[0], g[1]
    Ji[:, :] = dgdu
    for it in range(newton_iters):
        s0, s1, sig = damped_solve_one(Ji, r0 - gi[0], r1 - gi[1], TP)
        if it == 0:
            sig0 = sig
        ua = min(max(ua + s0, LIM[L_AMIN]), LIM[L_AMAX])
        ud = min(max(ud + s1, -LIM[L_DMAX]), LIM[L_DMAX])
        predict_one(x, ua, ud, P, TP, n, frozen, False, scratch, gi, Ji, zi)
    # Report the prediction at the current input, as the other laws do.
    g[0], g[1] = g_keep0, g_keep1
    dgdu[0, 0], dgdu[0, 1], dgdu[1, 0], dgdu[1, 1] = j00, j01, j10, j11
    return (ua - a) / dt, (ud - delta) / dt, sig0


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def limit_one(a, delta, ra, rd, LIM, dt):
    """Rate bounds, then the box that keeps u + dt udot within the input bounds."""
    ra = min(max(ra, -LIM[L_JERK]), LIM[L_JERK])
    rd = min(max(rd, -LIM[L_DRATE]), LIM[L_DRATE])
    ra = min(max(ra, (LIM[L_AMIN] - a) / dt), (LIM[L_AMAX] - a) / dt)
    rd = min(max(rd, (-LIM[L_DMAX] - delta) / dt), (LIM[L_DMAX] - delta) / dt)
    return ra, rd


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def _xdot(psi, vx, vy, om, a, delta, cd, td, P):
    """xdot on scalars; the position does not enter it."""
    c, s = math.cos(psi), math.sin(psi)
    f3, f4, f5 = _f(vx, vy, om, c, s, a, delta, cd, td, P)
    return vx * c - vy * s, vx * s + vy * c, om, f3, f4, f5


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def advance_one(x, a, delta, ra, rd, P, dt, scratch, xout):
    """RK4 step of the plant with the input ramped by (ra, rd); clips vx >= 0.

    On local scalars, as :func:`predict_one`; ``scratch`` is not used.
    """
    am, dm = a + 0.5 * dt * ra, delta + 0.5 * dt * rd
    ae, de = a + dt * ra, delta + dt * rd
    cdm, tdm = math.cos(dm), math.tan(dm)
    hh = 0.5 * dt
    x0, x1, x2, x3, x4, x5 = x[0], x[1], x[2], x[3], x[4], x[5]
    k10, k11, k12, k13, k14, k15 = _xdot(
        x2, x3, x4, x5, a, delta, math.cos(delta), math.tan(delta), P
    )
    k20, k21, k22, k23, k24, k25 = _xdot(
        x2 + hh * k12, x3 + hh * k13, x4 + hh * k14, x5 + hh * k15, am, dm, cdm, tdm, P
    )
    k30, k31, k32, k33, k34, k35 = _xdot(
        x2 + hh * k22, x3 + hh * k23, x4 + hh * k24, x5 + hh * k25, am, dm, cdm, tdm, P
    )
    k40, k41, k42, k43, k44, k45 = _xdot(
        x2 + dt * k32, x3 + dt * k33, x4 + dt * k34, x5 + dt * k35, ae, de, math.cos(de),
        math.tan(de), P,
    )  # fmt: skip
    w = dt / 6.0
    xout[0] = x0 + w * (k10 + 2.0 * k20 + 2.0 * k30 + k40)
    xout[1] = x1 + w * (k11 + 2.0 * k21 + 2.0 * k31 + k41)
    xout[2] = x2 + w * (k12 + 2.0 * k22 + 2.0 * k32 + k42)
    xout[3] = max(x3 + w * (k13 + 2.0 * k23 + 2.0 * k33 + k43), 0.0)
    xout[4] = x4 + w * (k14 + 2.0 * k24 + 2.0 * k34 + k44)
    xout[5] = x5 + w * (k15 + 2.0 * k25 + 2.0 * k35 + k45)


# ---- N-vehicle loops (called by tracker.fleet_kernel.FleetKernel) ----


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def rates(X, U, R, Rdot, P, TP, LIM, law, n, frozen, newton_iters, dt, udot, G, Jout, sigma):
    scratch = np.empty(SCRATCH)
    zz = np.empty(2)
    for i in range(X.shape[0]):
        ra, rd, sig = rate_one(
            X[i],
            U[i, 0],
            U[i, 1],
            R[i, 0],
            R[i, 1],
            Rdot[i, 0],
            Rdot[i, 1],
            P,
            TP,
            LIM,
            law,
            n,
            frozen,
            newton_iters,
            dt,
            scratch,
            G[i],
            Jout[i],
            zz,
        )
        udot[i, 0] = ra
        udot[i, 1] = rd
        sigma[i] = sig


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def limit(U, Udot, LIM, dt, out):
    for i in range(U.shape[0]):
        out[i, 0], out[i, 1] = limit_one(U[i, 0], U[i, 1], Udot[i, 0], Udot[i, 1], LIM, dt)


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def nominal(X, U, R, Rdot, P, TP, LIM, law, n, frozen, newton_iters, dt, udot):
    """Rates then saturation, for the filtered loop (no G/J/sigma outputs)."""
    scratch = np.empty(SCRATCH)
    zz = np.empty(2)
    G = np.empty(2)
    Jout = np.empty((2, 2))
    for i in range(X.shape[0]):
        ra, rd, _ = rate_one(
            X[i],
            U[i, 0],
            U[i, 1],
            R[i, 0],
            R[i, 1],
            Rdot[i, 0],
            Rdot[i, 1],
            P,
            TP,
            LIM,
            law,
            n,
            frozen,
            newton_iters,
            dt,
            scratch,
            G,
            Jout,
            zz,
        )
        udot[i, 0], udot[i, 1] = limit_one(U[i, 0], U[i, 1], ra, rd, LIM, dt)


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def limit_advance(X, U, Udot, P, LIM, dt):
    """Saturate Udot in place, then advance X and U in place by dt."""
    scratch = np.empty(SCRATCH)
    xout = np.empty(6)
    for i in range(X.shape[0]):
        ra, rd = limit_one(U[i, 0], U[i, 1], Udot[i, 0], Udot[i, 1], LIM, dt)
        Udot[i, 0] = ra
        Udot[i, 1] = rd
        advance_one(X[i], U[i, 0], U[i, 1], ra, rd, P, dt, scratch, xout)
        X[i, :] = xout
        U[i, 0] = U[i, 0] + dt * ra
        U[i, 1] = U[i, 1] + dt * rd


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def advance(X, U, Udot, P, dt, Xout, Uout):
    scratch = np.empty(SCRATCH)
    for i in range(X.shape[0]):
        advance_one(X[i], U[i, 0], U[i, 1], Udot[i, 0], Udot[i, 1], P, dt, scratch, Xout[i])
        Uout[i, 0] = U[i, 0] + dt * Udot[i, 0]
        Uout[i, 1] = U[i, 1] + dt * Udot[i, 1]


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def step_vehicle(
    i,
    X,
    U,
    R,
    Rdot,
    Pp,
    Pplant,
    TP,
    LIM,
    law,
    n,
    frozen,
    newton_iters,
    dt,
    Xout,
    Uout,
    G,
    Jout,
    Udot,
    sigma,
    scratch,
    zz,
):
    """rates -> limit -> advance for vehicle i (the body of step and step_parallel)."""
    a, d = U[i, 0], U[i, 1]
    ra, rd, sig = rate_one(
        X[i],
        a,
        d,
        R[i, 0],
        R[i, 1],
        Rdot[i, 0],
        Rdot[i, 1],
        Pp,
        TP,
        LIM,
        law,
        n,
        frozen,
        newton_iters,
        dt,
        scratch,
        G[i],
        Jout[i],
        zz,
    )
    ra, rd = limit_one(a, d, ra, rd, LIM, dt)
    advance_one(X[i], a, d, ra, rd, Pplant, dt, scratch, Xout[i])
    Uout[i, 0] = a + dt * ra
    Uout[i, 1] = d + dt * rd
    Udot[i, 0] = ra
    Udot[i, 1] = rd
    sigma[i] = sig


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def step(
    X,
    U,
    R,
    Rdot,
    Pp,
    Pplant,
    TP,
    LIM,
    law,
    n,
    frozen,
    newton_iters,
    dt,
    Xout,
    Uout,
    G,
    Jout,
    Udot,
    sigma,
):
    scratch = np.empty(SCRATCH)
    zz = np.empty(2)
    for i in range(X.shape[0]):
        step_vehicle(
            i,
            X,
            U,
            R,
            Rdot,
            Pp,
            Pplant,
            TP,
            LIM,
            law,
            n,
            frozen,
            newton_iters,
            dt,
            Xout,
            Uout,
            G,
            Jout,
            Udot,
            sigma,
            scratch,
            zz,
        )


@njit(cache=True, error_model="numpy", fastmath=FASTMATH, parallel=True)
def step_parallel(
    X,
    U,
    R,
    Rdot,
    Pp,
    Pplant,
    TP,
    LIM,
    law,
    n,
    frozen,
    newton_iters,
    dt,
    Xout,
    Uout,
    G,
    Jout,
    Udot,
    sigma,
):
    for i in prange(X.shape[0]):
        step_vehicle(
            i,
            X,
            U,
            R,
            Rdot,
            Pp,
            Pplant,
            TP,
            LIM,
            law,
            n,
            frozen,
            newton_iters,
            dt,
            Xout,
            Uout,
            G,
            Jout,
            Udot,
            sigma,
            np.empty(SCRATCH),
            np.empty(2),
        )


# ---- one SUMO step of a filtered fleet (called by tracker.fleet_kernel.FleetKernel) ----
# The safety filter sits between substep_begin and substep_end; its outputs are
# tallied here without being interpreted (status codes are counted per code).
# fastmath=False is explicit on purpose: a jitted callee that does not set the
# option inherits the caller's (FASTMATH here), and the cache then keeps that
# variant; extrapolate_rows must do numpy's arithmetic exactly (no contraction).
S_INTERVENTION, S_SLACK, S_BARRIER, S_DISTANCE = 0, 1, 2, 3  # rows of the summary array


@njit(cache=True, error_model="numpy", fastmath=False)
def _max_nan(m, v):
    """max(m, v) that keeps a NaN once seen (as numpy's reductions do)."""
    return v if (v > m or math.isnan(v)) else m


@njit(cache=True, error_model="numpy", fastmath=False)
def _min_nan(m, v):
    """min(m, v) that keeps a NaN once seen (as numpy's reductions do)."""
    return v if (v < m or math.isnan(v)) else m


@njit(cache=True, error_model="numpy", fastmath=False)
def extrapolate_rows(Xs, Us, tau, out, row0):
    """``out[row0 + m]`` = state ``Xs[m]`` ``tau`` seconds ahead: constant longitudinal
    acceleration ``Us[m, 0]`` and yaw rate, speed clamped at zero (no fastmath: the
    operations of ``cosim.fleet.extrapolate``, in its order, so the rows equal it).
    """
    for m in range(Xs.shape[0]):
        r = row0 + m
        for c in range(6):
            out[r, c] = Xs[m, c]
        if tau == 0.0:
            continue
        vx0 = Xs[m, 3]
        vx1 = _max_nan(0.0, vx0 + Us[m, 0] * tau)
        dist = 0.5 * (vx0 + vx1) * tau
        psi_mid = Xs[m, 2] + 0.5 * Xs[m, 5] * tau
        c, s = math.cos(psi_mid), math.sin(psi_mid)
        out[r, 0] += dist * c - Xs[m, 4] * tau * s
        out[r, 1] += dist * s + Xs[m, 4] * tau * c
        out[r, 2] += Xs[m, 5] * tau
        out[r, 3] = vx1


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def substep_begin(
    X, U, R, Rdot, j, P, TP, LIM, law, n, frozen, newton_iters, dt, phi, Xs, Us, Xall, Uall, Phiall
):
    """Substep j up to the filter: saturated nominal rates into ``phi`` (N, 2), and
    the filter's rows: ego rows ``0..N-1`` of ``Xall``, ``Uall``, ``Phiall`` get the
    current ``X``, ``U``, ``phi``; the other rows get the snapshot ``Xs`` (M, 6)
    extrapolated to the substep (``j dt`` ahead, :func:`extrapolate_rows`) with its
    inputs ``Us`` (M, 2). ``R``, ``Rdot`` are (N, >= n_sub, 2): column j is the
    reference at the substep's ``t + T``.
    """
    nominal(X, U, R[:, j], Rdot[:, j], P, TP, LIM, law, n, frozen, newton_iters, dt, phi)
    N = X.shape[0]
    for i in range(N):
        for c in range(6):
            Xall[i, c] = X[i, c]
        Uall[i, 0] = U[i, 0]
        Uall[i, 1] = U[i, 1]
        Phiall[i, 0] = phi[i, 0]
        Phiall[i, 1] = phi[i, 1]
    for m in range(Us.shape[0]):
        Uall[N + m, 0] = Us[m, 0]
        Uall[N + m, 1] = Us[m, 1]
        Phiall[N + m, 0] = 0.0
        Phiall[N + m, 1] = 0.0
    extrapolate_rows(Xs, Us, j * dt, Xall, N)


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def substep_end(X, U, udot, phi, P, LIM, dt, status, slack, H1, dist, counts, summary):
    """Substep end: saturate the filtered ``udot`` in place, advance ``X``, ``U``; tally.

    ``status`` (N,) int codes, ``slack`` (N,), ``H1`` and ``dist`` (N, K) are the
    filter's outputs of this substep. Accumulated over the substeps:
    ``counts[c, i]`` (C, N) int, substeps with status code c (codes outside
    ``[0, C)`` are not counted), and ``summary`` (4, N): max |udot - phi|, max
    slack, min of H1, min of dist (a NaN is kept once seen, as numpy's reductions).
    """
    limit_advance(X, U, udot, P, LIM, dt)
    for i in range(X.shape[0]):
        s = status[i]
        if 0 <= s < counts.shape[0]:
            counts[s, i] += 1
        iv = _max_nan(abs(udot[i, 0] - phi[i, 0]), abs(udot[i, 1] - phi[i, 1]))
        summary[S_INTERVENTION, i] = _max_nan(summary[S_INTERVENTION, i], iv)
        summary[S_SLACK, i] = _max_nan(summary[S_SLACK, i], slack[i])
        h = summary[S_BARRIER, i]
        d = summary[S_DISTANCE, i]
        for k in range(H1.shape[1]):
            h = _min_nan(h, H1[i, k])
            d = _min_nan(d, dist[i, k])
        summary[S_BARRIER, i] = h
        summary[S_DISTANCE, i] = d


@njit(cache=True, error_model="numpy", fastmath=FASTMATH)
def substeps_unfiltered(
    X, U, R, Rdot, Pp, Pplant, TP, LIM, law, n, frozen, newton_iters, dt, n_sub, udot, summary
):
    """``n_sub`` substeps without a filter: nominal -> saturate -> advance, in place.

    ``udot`` (N, 2) receives the last applied rate; ``summary[S_INTERVENTION]`` the
    largest |applied - nominal| over the substeps.
    """
    N = X.shape[0]
    phi = np.empty((N, 2))
    for j in range(n_sub):
        nominal(X, U, R[:, j], Rdot[:, j], Pp, TP, LIM, law, n, frozen, newton_iters, dt, phi)
        for i in range(N):
            udot[i, 0] = phi[i, 0]
            udot[i, 1] = phi[i, 1]
        limit_advance(X, U, udot, Pplant, LIM, dt)
        for i in range(N):
            iv = _max_nan(abs(udot[i, 0] - phi[i, 0]), abs(udot[i, 1] - phi[i, 1]))
            summary[S_INTERVENTION, i] = _max_nan(summary[S_INTERVENTION, i], iv)
