"""Compiled (numba) sample loops of the slot search's spacing and barrier checks.

:meth:`planner.scheduler.CrossingPlanner._barrier_ok` and ``_spacing_ok`` evaluate a
candidate approach on a few hundred sampled instants; in numpy that is some hundred
calls on short arrays per check, and their fixed cost was most of a search's time
(docs/planner.md, "The compiled checks"). These loops do the same operations per sample
in the same order (``SpeedProfile.evaluate``, ``scheduler._point_and_tangent``,
``scheduler.body_headings``, ``scheduler.barrier_violations``), so every value and verdict
is the numpy reference's bit for bit (``tests/planner/test_check_kernels.py``), with one
operation left to numpy: the cube of the tangent's norm in the path curvature, which numpy
computes with its own vectorised ``pow`` (it differs from the C library's in the last bit
for a few per cent of arguments on this machine's AVX-512), so the loops are split around
it (:func:`candidate_motion`, then :func:`first_violation`).

No fast-math: a fused multiply-add or a reordered sum would change the last bit.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit


@njit(cache=True, inline="always")
def _piece(breaks, x, k):
    """``searchsorted(breaks, x, side="right") - 1`` clamped to ``[0, breaks.size - 2]``,
    walked from the piece ``k`` of the previous sample (the samples come in time order,
    so the walk is a step or none; the piece is the same whatever the start)."""
    last = breaks.size - 2
    while k < last and breaks[k + 1] <= x:
        k += 1
    while k > 0 and breaks[k] > x:
        k -= 1
    return k


@njit(cache=True, inline="always")
def _profile_at(breaks, coefficients, t, k):
    """Position [m], speed [m/s] of a speed profile at ``t`` (``SpeedProfile.evaluate``),
    and the piece (:func:`_piece` from ``k``)."""
    inside = min(max(t, breaks[0]), breaks[-1])
    k = _piece(breaks, inside, k)
    h = inside - breaks[k]
    c3 = coefficients[0, k]
    c2 = coefficients[1, k]
    c1 = coefficients[2, k]
    c0 = coefficients[3, k]
    s = ((c3 * h + c2) * h + c1) * h + c0
    v = (3.0 * c3 * h + 2.0 * c2) * h + c1
    return s + v * (t - inside), v, k


@njit(cache=True)
def candidate_motion(times, profile_breaks, profile_coefficients, path_breaks, path_coefficients):
    """The candidate's motion on ``times`` for :func:`first_violation`.

    Returns ``(inside, point, unit_tangent, speed, cross, norm)``: ``inside`` False when
    some sample lies beyond the path's breaks (the path's linear continuation: the caller
    takes the numpy reference), the reference point [m], the unit path tangent, the speed
    [m/s], and the curvature's numerator ``r' x r''`` and the tangent's norm ``|r'|``
    (the curvature is ``cross / norm ** 3``).
    """
    n = times.size
    point = np.empty((n, 2))
    tangent = np.empty((n, 2))
    speed = np.empty(n)
    cross = np.empty(n)
    norm = np.empty(n)
    first, last = path_breaks[0], path_breaks[-1]
    j = k = 0
    for i in range(n):
        s, v, j = _profile_at(profile_breaks, profile_coefficients, times[i], j)
        if s < first or s > last:
            return False, point, tangent, speed, cross, norm
        k = _piece(path_breaks, s, k)
        h = s - path_breaks[k]
        x3 = path_coefficients[0, k, 0]
        x2 = path_coefficients[1, k, 0]
        x1 = path_coefficients[2, k, 0]
        x0 = path_coefficients[3, k, 0]
        y3 = path_coefficients[0, k, 1]
        y2 = path_coefficients[1, k, 1]
        y1 = path_coefficients[2, k, 1]
        y0 = path_coefficients[3, k, 1]
        point[i, 0] = ((x3 * h + x2) * h + x1) * h + x0
        point[i, 1] = ((y3 * h + y2) * h + y1) * h + y0
        dx = (3.0 * x3 * h + 2.0 * x2) * h + x1
        dy = (3.0 * y3 * h + 2.0 * y2) * h + y1
        length = math.hypot(dx, dy)
        scale = max(length, 1e-12)
        tangent[i, 0] = dx / scale
        tangent[i, 1] = dy / scale
        speed[i] = v
        ddx = 6.0 * x3 * h + 2.0 * x2
        ddy = 6.0 * y3 * h + 2.0 * y2
        cross[i] = dx * ddy - dy * ddx
        norm[i] = length
    return True, point, tangent, speed, cross, norm


@njit(cache=True, inline="always")
def _violates(i, p_a, va0, va1, ea0, ea1, p_b, v_b, e_b, barrier):
    """Whether sample ``i`` is outside the filter's set (``barrier_violations``)."""
    d, d_squared, two_a, root_z0, z0, floor, sin_tol, sin_opposing = barrier
    dp0 = p_a[i, 0] - p_b[i, 0]
    dp1 = p_a[i, 1] - p_b[i, 1]
    dv0 = va0 - v_b[i, 0]
    dv1 = va1 - v_b[i, 1]
    r = max(math.hypot(dp0, dp1), 1e-9)
    dot = dp0 * dv0 + dp1 * dv1
    z = max(r - d + z0, floor)
    h1 = dot / r + math.sqrt(two_a * z) - root_z0
    if not h1 < 0.0:
        return False
    eb0 = e_b[i, 0]
    eb1 = e_b[i, 1]
    cos_d = ea0 * eb0 + ea1 * eb1
    sin_d = abs(ea0 * eb1 - ea1 * eb0)
    opposing = cos_d < 0.0 and sin_d <= sin_opposing
    gate = sin_d <= sin_tol or opposing
    q = r * r - d_squared
    w = math.hypot(dv0, dv1)
    hc = dot + w * math.sqrt(max(q, 0.0))
    return not (gate and q > 1e-6 and w > 1e-6 and hc > 0.0)


@njit(cache=True, inline="always")
def _rejects(i, point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, barrier):
    """Whether sample ``i`` of the candidate is outside the filter's set with the other's."""
    length, understeer, on = sideslip
    e0 = tangent[i, 0]
    e1 = tangent[i, 1]
    v = speed[i]
    if on:
        beta = cross[i] / cube[i] * (length - understeer * v * v)
        c = math.cos(beta)
        s = math.sin(beta)
        b0 = c * e0 + s * e1
        b1 = c * e1 - s * e0
    else:
        b0, b1 = e0, e1
    return _violates(i, point, e0 * v, e1 * v, b0, b1, p_b, v_b, e_b, barrier)


@njit(cache=True)
def first_violation(point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, barrier, lo, hi):
    """First sample the filter's barriers reject, -1 if none: ``[lo, hi)`` first, then
    the others in order (so the first over all when ``[lo, hi)`` has none).

    ``cube``: ``norm ** 3`` of :func:`candidate_motion` (numpy's); ``sideslip``:
    ``(sideslip_length, sideslip_understeer, on)``; ``barrier``: ``(d, d ** 2, 2 A,
    sqrt(2 A z0), z0, distance_floor, sin(cone_heading_tol), sin(cone_opposing_tol))``.
    """
    n = speed.size
    for i in range(lo, hi):
        if _rejects(i, point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, barrier):
            return i
    for i in range(lo):
        if _rejects(i, point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, barrier):
            return i
    for i in range(hi, n):
        if _rejects(i, point, tangent, speed, cross, cube, sideslip, p_b, v_b, e_b, barrier):
            return i
    return -1


@njit(cache=True)
def spacing_clear(
    times, profile_breaks, profile_coefficients, minimum, positions, speeds, closing_scale
):
    """``_spacing_ok``'s leader test: whether the candidate keeps ``minimum[k]`` plus the
    braking term to every leader ``k`` (``positions[k]``, ``speeds[k]`` on ``times``)."""
    n = times.size
    mine = np.empty(n)
    speed = np.empty(n)
    j = 0
    for i in range(n):
        mine[i], speed[i], j = _profile_at(profile_breaks, profile_coefficients, times[i], j)
    for k in range(minimum.size):
        for i in range(n):
            closing = max(speed[i] - speeds[k, i], 0.0)
            needed = minimum[k] + closing * closing * closing_scale
            if positions[k, i] - mine[i] < needed - 1e-6:
                return False
    return True


@njit(cache=True)
def profile_samples(times, breaks, coefficients):
    """Positions [m] and speeds [m/s] of a speed profile at ``times``
    (``SpeedProfile.evaluate`` without the acceleration)."""
    n = times.size
    s = np.empty(n)
    v = np.empty(n)
    j = 0
    for i in range(n):
        s[i], v[i], j = _profile_at(breaks, coefficients, times[i], j)
    return s, v


@njit(cache=True)
def velocity_and_body(tangent, speed, cross, cube, sideslip):
    """Velocities [m/s] along the unit ``tangent`` and the body headings
    (``scheduler.body_headings``: ``tangent`` itself without a sideslip model) of
    :func:`candidate_motion`'s samples; ``cube`` and ``sideslip`` as for
    :func:`first_violation`."""
    n = speed.size
    velocity = np.empty((n, 2))
    for i in range(n):
        velocity[i, 0] = tangent[i, 0] * speed[i]
        velocity[i, 1] = tangent[i, 1] * speed[i]
    length, understeer, on = sideslip
    if not on:
        return velocity, tangent
    body = np.empty((n, 2))
    for i in range(n):
        e0 = tangent[i, 0]
        e1 = tangent[i, 1]
        v = speed[i]
        beta = cross[i] / cube[i] * (length - understeer * v * v)
        c = math.cos(beta)
        s = math.sin(beta)
        body[i, 0] = c * e0 + s * e1
        body[i, 1] = c * e1 - s * e0
    return velocity, body


@njit(cache=True)
def first_stop(times, breaks, coefficients, below):
    """``(found, position)``: the least position [m] of a speed profile at the ``times``
    where its speed is below ``below`` [m/s] (``found`` False if there is none)."""
    found = False
    least = 0.0
    j = 0
    for i in range(times.size):
        s, v, j = _profile_at(breaks, coefficients, times[i], j)
        if v < below and (not found or s < least):
            found = True
            least = s
    return found, least


@njit(cache=True)
def quiet_unchanged(
    t, s_raw, v, route_of, raw, smooth, table_lo, table_hi, breaks, coefficients, pieces_lo,
    start, committed, order, position, lane_lo, deviation, a_min, commit_margin,
):  # fmt: skip
    """Whether the plans of a quiet update are as its key recorded them
    (``CrossingPlanner._quiet_update``'s loop and ``_ahead``'s lane orders, no parallel
    lanes), with the same operations in the same order, so the same verdict bit for bit.

    Per plan ``k``: its vehicle's raw arc length ``s_raw[k]`` and speed ``v[k]``, its route
    ``route_of[k]`` (the raw -> smooth table ``raw``, ``smooth`` over
    ``[table_lo[r], table_hi[r])``: ``MovementRoute.to_smooth``), its profile (breaks
    ``breaks[pieces_lo[k] + k : pieces_lo[k + 1] + k + 1]``, coefficients
    ``coefficients[:, pieces_lo[k] : pieces_lo[k + 1]]``: ``SpeedProfile.position_at``),
    the arc length its commitment begins at ``start[k]`` and whether it was committed
    (``_committed``). False when a vehicle is more than ``deviation`` off its plan, a
    plan's commitment changed, or the stable order by smooth arc length of a lane's
    vehicles is not the recorded one: lane ``l``'s plans in that order are
    ``order[lane_lo[l] : lane_lo[l + 1]]``, their places in the lane's list
    ``position[...]`` (ties keep the list's order). False too where ``to_smooth`` would
    fall back to ``np.interp`` (a NaN): the caller then runs the Python path.
    """
    n = s_raw.size
    out = np.empty(n)
    braking_scale = 2.0 * -a_min
    for k in range(n):
        x = s_raw[k]
        r = route_of[k]
        lo = table_lo[r]
        hi = table_hi[r]
        if x <= raw[lo]:
            sm = smooth[lo] + (x - raw[lo])
        elif x >= raw[hi - 1]:
            sm = smooth[hi - 1] + (x - raw[hi - 1])
        else:
            a = lo
            b = hi
            while a < b:  # bisect.bisect_right
                mid = (a + b) // 2
                if x < raw[mid]:
                    b = mid
                else:
                    a = mid + 1
            j = a - 1
            if raw[j] == x:
                sm = smooth[j]
            else:
                slope = (smooth[j + 1] - smooth[j]) / (raw[j + 1] - raw[j])
                sm = slope * (x - raw[j]) + smooth[j]
                if math.isnan(sm):
                    return False
        out[k] = sm
        p0 = pieces_lo[k]
        p1 = pieces_lo[k + 1]
        planned, _, _ = _profile_at(breaks[p0 + k : p1 + k + 1], coefficients[:, p0:p1], t, 0)
        if abs(planned - sm) > deviation:
            return False
        braking = v[k] * v[k] / braking_scale + commit_margin
        if (sm >= start[k] - braking) != committed[k]:
            return False
    for lane in range(lane_lo.size - 1):
        for q in range(lane_lo[lane], lane_lo[lane + 1] - 1):
            a_s = out[order[q]]
            b_s = out[order[q + 1]]
            if not (a_s < b_s or (a_s == b_s and position[q] < position[q + 1])):
                return False
    return True


def warm() -> None:
    """Load (or compile) every kernel for the argument types the scheduler passes.

    Numba loads a kernel from its on-disk cache at its first call for a set of argument
    types (profile arrays read-only or not, their coefficients C- or Fortran-ordered as
    ``SpeedProfile`` keeps what it is given), some tens of milliseconds each; a benchmark
    calls this first so that its timings are the steady state (the planner itself loads
    them at its first slot search).
    """
    path_breaks = np.array([0.0, 1.0])
    path_coefficients = np.zeros((4, 1, 2))
    path_breaks.setflags(write=False)
    path_coefficients.setflags(write=False)
    times = np.zeros(1)
    for order in ("C", "F"):
        for writable in (True, False):
            breaks = np.array([0.0, 1.0, 2.0])
            coefficients = np.zeros((4, 2), order=order)
            breaks.setflags(write=writable)
            coefficients.setflags(write=writable)
            motion = candidate_motion(times, breaks, coefficients, path_breaks, path_coefficients)
            leaders = (np.zeros(1), np.zeros((1, 1)), np.zeros((1, 1)))
            spacing_clear(times, breaks, coefficients, *leaders, 1.0)
            profile_samples(times, breaks, coefficients)
            first_stop(times, breaks, coefficients, 0.5)
    _, point, tangent, speed, cross, norm = motion
    sideslip = (0.0, 0.0, False)
    velocity_and_body(tangent, speed, cross, norm, sideslip)
    constants = (5.0, 25.0, 6.0, 1.0, 0.25, 0.1, 0.1, 0.8)
    first_violation(
        point, tangent, speed, cross, norm, sideslip, point, point, point, constants, 0, 0
    )
    zero, none = np.zeros(1, dtype=np.int64), np.zeros(0, dtype=np.int64)
    table = np.array([0.0, 1.0])
    quiet_unchanged(
        0.0, np.zeros(1), np.zeros(1), zero, table, table, zero, zero + 2, table,
        np.zeros((4, 1)), np.array([0, 1]), np.zeros(1), np.zeros(1, dtype=np.bool_), none,
        none, zero, 2.0, -3.0, 1.0,
    )  # fmt: skip
