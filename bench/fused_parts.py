"""Where the fused step's compiled call spends its time, per vehicle-substep, by part and
by the filter's outcome, on the fused calls of a recorded run.

    python bench/fleet_replay.py four_way_dense 150 /tmp/dense150.pkl
    python bench/fused_parts.py /tmp/dense150.pkl [--steps 400] [--reps 5]
    python bench/fused_parts.py /tmp/dense150.pkl --variants 0.01,0.02,0.03,0.02f

Every recorded step is put back into a fleet of its scenario (``bench/fleet_replay.py``)
and stepped once; the arguments of its fused call (``cosim.control.fused_step``) are
kept, and the call's substeps are traced by a compiled copy of its loop (the same three
callees), which keeps every substep's inputs: the fleet's states, the filter's rows, the
warm starts and the filter's status of each vehicle. Then each part is run again by
compiled drivers over those inputs, ``--reps`` times, and timed from Python around the
driver (wall time of the whole driver, so no dispatch per part is counted; medians over
the repeats), per vehicle-substep of the replayed steps:

* ``call``: the fused call as the fleet makes it, from Python (one call per step);
* ``dispatch``: the same call with zero substeps (argument unboxing, the work arrays);
* ``nominal``: the NR rate and its saturation (``_kernel_core.nominal``), and inside it
  ``predict``: the held-input Euler predictor with its sensitivities alone (``predict_one``);
* ``rows_copy``: the filter's rows, the snapshot extrapolated to the substep
  (``substep_begin`` less ``nominal``);
* ``assemble``: the filter's rows and boxes (``cbf._kernel_core.assemble_rows``), and
  inside it ``kinematics``: the barrier model of every row (``_fleet_kinematics``);
* ``qp``: the rest of ``filter_fleet`` (finite check, the QPs, statuses, fallback);
* ``advance``: saturation, RK4 of the plant and the input (``limit_advance``);
* ``tally``: the rest of ``substep_end``.

By outcome: the QP of each vehicle (``solve_one``, the fallback when infeasible) and its
NR rate (``rate_one`` + ``limit_one``), timed per vehicle with the CPU's cycle counter and
converted to ns by the driver's own cycles per second, grouped by the filter's status
of that vehicle-substep (inactive / active / hold / infeasible).

``--variants`` times predictor settings side by side in one process instead: each
variant is a predictor step in seconds (``f`` appended: the frozen Jacobian), put into
every captured call (its ``TP`` step slot and its number of Euler steps,
``round(horizon / step)``, as ``TrackerParams.vector`` does); per repeat, the variants in
turn (the order rotated each repeat), the whole fused call and its NR rate
(``nominal``) and predictor on the variant's own traced substeps; the outcome mix of
each variant's traced substeps beside them (a variant changes the rates, so the
substeps it sees differ within a step; every step starts from the recorded state).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))  # after PYTHONPATH: a --baseline child imports its tree

from bench.fleet_replay import fleet_at, load, make_replay_fleet  # noqa: E402
from cbf import _kernel_core as cbfk  # noqa: E402
from cbf.filter_kernel import filter_fleet  # noqa: E402
from cosim.control import fleet as fleet_mod  # noqa: E402
from cosim.control.fused_step import _cycles  # noqa: E402
from tracker import _kernel_core as trk  # noqa: E402

STATUS_NAMES = {0: "inactive", 1: "active", 4: "hold", 2: "infeasible", 3: "invalid"}
MUTABLE = (0, 1, 23, 24, 25, 26, 27)  # X, U, warm, udot, counts, summary, cycles


def capture(
    path: Path, limit: int, vehicles: tuple[int, int] | None = None
) -> tuple[list[tuple], dict]:
    """The fused call's arguments of every recorded step (copies taken before the call);
    ``vehicles`` (lo, hi): only the steps with lo <= N <= hi vehicles in the fleet."""
    rec = load(path)
    f = make_replay_fleet(rec, True)
    calls: list[tuple] = []
    real = fleet_mod.fused_substeps

    def keeping():
        fn = real()

        def wrapper(*args):
            calls.append(tuple(a.copy() if isinstance(a, np.ndarray) else a for a in args))
            return fn(*args)

        return wrapper

    fleet_mod.fused_substeps = keeping
    plans: dict = {}
    try:
        for k, s in enumerate(rec.steps[:limit] if limit else rec.steps):
            if vehicles is not None and not vehicles[0] <= len(s.ids) <= vehicles[1]:
                continue
            fleet_at(f, rec, k, plans).step_columns(s.t0, s.world)
    finally:
        fleet_mod.fused_substeps = real
    return calls, {"scenario": rec.scenario, "seconds": rec.seconds}


@njit(cache=False)
def trace(X, U, R, Rdot, Xs, Us, automated, identity, neighbour, controlled, Ppred, Pplant,
          TP, LIM, law, n_pred, frozen, newton, dt, n_sub, prm, sw, K, warm, udot, counts,
          summary, cycles, beside, crossing, related, tX, tU, tXall, tUall, tPhiall, tphi,
          tudot, twarm,
          tstatus, tslack, tH1, tdist):  # fmt: skip
    """The fused loop (same callees, same order), keeping each substep's inputs."""
    N = X.shape[0]
    M = Xs.shape[0]
    phi = np.empty((N, 2))
    X_all = np.empty((N + M, 6))
    U_all = np.empty((N + M, 2))
    Phi_all = np.empty((N + M, 2))
    V = np.empty((N, 2))
    slack = np.empty(N)
    active = np.empty((N, K + 4), dtype=np.bool_)
    status = np.empty(N, dtype=np.int8)
    nbr = np.empty((N, K), dtype=np.int64)
    dist = np.empty((N, K))
    H1 = np.empty((N, K))
    H2 = np.empty((N, K))
    dropped = np.empty(N, dtype=np.int64)
    for j in range(n_sub):
        tX[j] = X
        tU[j] = U
        twarm[j] = warm
        trk.substep_begin(X, U, R, Rdot, j, Ppred, TP, LIM, law, n_pred, frozen, newton, dt,
                          phi, Xs, Us, X_all, U_all, Phi_all)  # fmt: skip
        tXall[j] = X_all
        tUall[j] = U_all
        tPhiall[j] = Phi_all
        tphi[j] = phi
        filter_fleet(X_all, U_all, Phi_all, automated, identity, neighbour, controlled, prm, sw,
                     warm, udot, V, slack, active, status, nbr, dist, H1, H2, dropped,
                     beside, crossing, related)  # fmt: skip
        tudot[j] = udot
        tstatus[j] = status
        tslack[j] = slack
        tH1[j] = H1
        tdist[j] = dist
        trk.substep_end(X, U, udot, phi, Pplant, LIM, dt, status, slack, H1, dist, counts,
                        summary)  # fmt: skip


@njit(cache=False)
def run_nominal(tX, tU, R, Rdot, Ppred, TP, LIM, law, n_pred, frozen, newton, dt, reps):
    n_sub, N = tX.shape[0], tX.shape[1]
    phi = np.empty((N, 2))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            trk.nominal(tX[j], tU[j], R[:, j], Rdot[:, j], Ppred, TP, LIM, law, n_pred, frozen,
                        newton, dt, phi)  # fmt: skip
            acc += phi[0, 0]
    return acc


@njit(cache=False)
def run_predict(tX, tU, Ppred, TP, n_pred, frozen, law, reps):
    n_sub, N = tX.shape[0], tX.shape[1]
    g = np.empty(2)
    J = np.empty((2, 2))
    z = np.empty(2)
    scratch = np.empty(trk.SCRATCH)
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            for i in range(N):
                trk.predict_one(tX[j, i], tU[j, i, 0], tU[j, i, 1], Ppred, TP, n_pred, frozen,
                                law == trk.LAW_COMPENSATED, scratch, g, J, z)  # fmt: skip
                acc += g[0]
    return acc


@njit(cache=False)
def run_begin(tX, tU, R, Rdot, Ppred, TP, LIM, law, n_pred, frozen, newton, dt, Xs, Us, reps):
    n_sub, N = tX.shape[0], tX.shape[1]
    M = Xs.shape[0]
    phi = np.empty((N, 2))
    X_all = np.empty((N + M, 6))
    U_all = np.empty((N + M, 2))
    Phi_all = np.empty((N + M, 2))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            trk.substep_begin(tX[j], tU[j], R, Rdot, j, Ppred, TP, LIM, law, n_pred, frozen,
                              newton, dt, phi, Xs, Us, X_all, U_all, Phi_all)  # fmt: skip
            acc += X_all[0, 0]
    return acc


@njit(cache=False)
def run_kinematics(tXall, tUall, tPhiall, prm, reps):
    n_sub, M = tXall.shape[0], tXall.shape[1]
    valid = np.ones(M, dtype=np.bool_)
    kin = np.empty((M, cbfk.N_KIN))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            cbfk._fleet_kinematics(tXall[j], tUall[j], tPhiall[j], valid, prm[cbfk.F_WHEELBASE],
                                   prm[cbfk.F_VSTILL], kin)  # fmt: skip
            acc += kin[0, 0]
    return acc


@njit(cache=False)
def run_assemble(tXall, tUall, tPhiall, automated, identity, neighbour, controlled, prm, K,
                 beside, crossing, related, reps):  # fmt: skip
    n_sub, M = tXall.shape[0], tXall.shape[1]
    N = controlled.shape[0]
    valid = np.empty(M, dtype=np.bool_)
    G = np.empty((N, K, 2))
    b = np.empty((N, K))
    lo = np.empty((N, 2))
    hi = np.empty((N, 2))
    hold = np.empty(N, dtype=np.bool_)
    nbr = np.empty((N, K), dtype=np.int64)
    dist = np.empty((N, K))
    H1 = np.empty((N, K))
    H2 = np.empty((N, K))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            cbfk.finite_rows(tXall[j], tUall[j], tPhiall[j], valid)
            cbfk.assemble_rows(tXall[j], tUall[j], tPhiall[j], automated, identity, neighbour,
                               valid, controlled, prm, G, b, nbr, dist, H1, H2, lo, hi, hold,
                               beside, crossing, related)  # fmt: skip
            acc += b[0, 0]
    return acc


@njit(cache=False)
def run_filter(tXall, tUall, tPhiall, twarm, automated, identity, neighbour, controlled, prm,
               sw, K, beside, crossing, related, reps):  # fmt: skip
    n_sub = tXall.shape[0]
    N = controlled.shape[0]
    warm = np.empty((N, 2), dtype=np.int64)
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
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            warm[:, :] = twarm[j]
            filter_fleet(tXall[j], tUall[j], tPhiall[j], automated, identity, neighbour,
                         controlled, prm, sw, warm, udot, V, slack, active, status, nbr, dist,
                         H1, H2, dropped, beside, crossing, related)  # fmt: skip
            acc += udot[0, 0]
    return acc


@njit(cache=False)
def run_advance(tX, tU, tudot, Pplant, LIM, dt, reps):
    n_sub, N = tX.shape[0], tX.shape[1]
    X = np.empty((N, 6))
    U = np.empty((N, 2))
    ud = np.empty((N, 2))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            X[:, :] = tX[j]
            U[:, :] = tU[j]
            ud[:, :] = tudot[j]
            trk.limit_advance(X, U, ud, Pplant, LIM, dt)
            acc += X[0, 0]
    return acc


@njit(cache=False)
def run_copies(tX, tU, tudot, reps):
    """The copies ``run_advance`` makes, alone (subtracted from it)."""
    n_sub, N = tX.shape[0], tX.shape[1]
    X = np.empty((N, 6))
    U = np.empty((N, 2))
    ud = np.empty((N, 2))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            X[:, :] = tX[j]
            U[:, :] = tU[j]
            ud[:, :] = tudot[j]
            acc += X[0, 0]
    return acc


@njit(cache=False)
def run_end(tX, tU, tudot, tphi, tstatus, tslack, tH1, tdist, Pplant, LIM, dt, C, reps):
    n_sub, N = tX.shape[0], tX.shape[1]
    X = np.empty((N, 6))
    U = np.empty((N, 2))
    ud = np.empty((N, 2))
    counts = np.zeros((C, N), dtype=np.int64)
    summary = np.zeros((4, N))
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            X[:, :] = tX[j]
            U[:, :] = tU[j]
            ud[:, :] = tudot[j]
            trk.substep_end(X, U, ud, tphi[j], Pplant, LIM, dt, tstatus[j], tslack[j], tH1[j],
                            tdist[j], counts, summary)  # fmt: skip
            acc += X[0, 0]
    return acc


@njit(cache=False)
def by_outcome(tX, tU, R, Rdot, tXall, tUall, tPhiall, twarm, tstatus, automated, identity,
               neighbour, controlled, Ppred, TP, LIM, law, n_pred, frozen, newton, dt, prm, sw,
               K, beside, crossing, related, reps, qp_cyc, nr_cyc, cnt):  # fmt: skip
    """Cycles of each vehicle's QP (and fallback) and of its NR rate, by its status."""
    n_sub, M = tXall.shape[0], tXall.shape[1]
    N = controlled.shape[0]
    m = K + 4
    valid = np.empty(M, dtype=np.bool_)
    G = np.empty((N, K, 2))
    b = np.empty((N, K))
    lo = np.empty((N, 2))
    hi = np.empty((N, 2))
    hold = np.empty(N, dtype=np.bool_)
    nbr = np.empty((N, K), dtype=np.int64)
    dist = np.empty((N, K))
    H1 = np.empty((N, K))
    H2 = np.empty((N, K))
    g = np.empty((m, 2))
    bb = np.empty(m)
    gn = np.empty((m, 2))
    bn = np.empty(m)
    used = np.empty(m, dtype=np.bool_)
    z = np.empty(2)
    lam = np.empty(m)
    v = np.empty(2)
    ud = np.empty(2)
    w = np.empty(2, dtype=np.int64)
    scratch = np.empty(trk.SCRATCH)
    gg = np.empty(2)
    JJ = np.empty((2, 2))
    zz = np.empty(2)
    for j in range(n_sub):
        cbfk.finite_rows(tXall[j], tUall[j], tPhiall[j], valid)
        cbfk.assemble_rows(tXall[j], tUall[j], tPhiall[j], automated, identity, neighbour, valid,
                           controlled, prm, G, b, nbr, dist, H1, H2, lo, hi, hold,
                           beside, crossing, related)  # fmt: skip
        for q in range(N):
            i = controlled[q]
            s = tstatus[j, q]
            best_qp = np.int64(1) << 62
            best_nr = np.int64(1) << 62
            for _ in range(reps):
                w[0], w[1] = twarm[j, q, 0], twarm[j, q, 1]
                c0 = _cycles()
                st = cbfk.solve_one(G[q], b[q], lo[q], hi[q], sw, w, v, lam, g, bb, gn, bn, used,
                                    z)  # fmt: skip
                if st != cbfk.STATUS_OPTIMAL:
                    cbfk.fallback(tUall[j, i], tPhiall[j, i], prm, G[q], b[q], lo[q], hi[q], ud, v)
                c1 = _cycles()
                ra, rd, _ = trk.rate_one(tX[j, q], tU[j, q, 0], tU[j, q, 1], R[q, j, 0],
                                         R[q, j, 1], Rdot[q, j, 0], Rdot[q, j, 1], Ppred, TP, LIM,
                                         law, n_pred, frozen, newton, dt, scratch, gg, JJ,
                                         zz)  # fmt: skip
                ra, rd = trk.limit_one(tU[j, q, 0], tU[j, q, 1], ra, rd, LIM, dt)
                c2 = _cycles()
                best_qp = min(best_qp, c1 - c0)
                best_nr = min(best_nr, c2 - c1)
                v[0] += ra + rd  # keep the rate live
            qp_cyc[s] += best_qp
            nr_cyc[s] += best_nr
            cnt[s] += 1


@njit(cache=False)
def spin(n):
    """Cycles of a compiled busy loop of ``n`` iterations (cycles-per-second calibration)."""
    c0 = _cycles()
    acc = 0.0
    for i in range(n):
        acc += np.sqrt(float(i))
    return _cycles() - c0, acc


def cycles_per_second() -> float:
    """The cycle counter's rate: its count over a busy loop against the wall clock (the
    counter runs at a constant rate whether or not the thread is on a core)."""
    spin(10)
    rates = []
    for _ in range(5):
        t0 = time.perf_counter()
        cyc, _ = spin(20_000_000)
        rates.append(cyc / (time.perf_counter() - t0))
    return float(statistics.median(rates))


@njit(cache=False)
def run_atan2(tX, P, n_pred, reps):
    """The predictor's two atan2 per Euler step alone (its front and rear slip angles at
    the substep's state, ``n_pred`` times): the floor of the dynamic predictor's libm
    calls."""
    n_sub, N = tX.shape[0], tX.shape[1]
    lf, lr = P[trk.P_LF], P[trk.P_LR]
    acc = 0.0
    for _ in range(reps):
        for j in range(n_sub):
            for i in range(N):
                vx, vy, om = tX[j, i, 3], tX[j, i, 4], tX[j, i, 5]
                for k in range(n_pred):
                    e = k * 1e-9
                    acc += np.arctan2(vy + lf * om + e, vx) + np.arctan2(vy - lr * om + e, vx)
    return acc


def traced(call: tuple) -> dict:
    """The substep inputs of one fused call (:func:`trace`)."""
    args = [a.copy() if isinstance(a, np.ndarray) else a for a in call]
    X, Xs = args[0], args[4]
    N, M, K, n_sub = X.shape[0], Xs.shape[0], args[22], args[19]
    t = {
        "tX": np.empty((n_sub, N, 6)),
        "tU": np.empty((n_sub, N, 2)),
        "tXall": np.empty((n_sub, N + M, 6)),
        "tUall": np.empty((n_sub, N + M, 2)),
        "tPhiall": np.empty((n_sub, N + M, 2)),
        "tphi": np.empty((n_sub, N, 2)),
        "tudot": np.empty((n_sub, N, 2)),
        "twarm": np.empty((n_sub, N, 2), dtype=np.int64),
        "tstatus": np.empty((n_sub, N), dtype=np.int8),
        "tslack": np.empty((n_sub, N)),
        "tH1": np.empty((n_sub, N, K)),
        "tdist": np.empty((n_sub, N, K)),
    }
    trace(*args, *t.values())
    return t


def profile(path: Path, steps: int, reps: int, vehicles: tuple[int, int] | None = None) -> dict:
    """The figures of this process's tree (module docstring)."""
    calls, meta = capture(path, steps, vehicles)
    calls = [c for c in calls if c[19] > 0]
    traces = [traced(c) for c in calls]
    vsub = sum(c[0].shape[0] * c[19] for c in calls)
    fused = fleet_mod.fused_substeps()

    def fresh(c: tuple, n_sub: int | None = None) -> list:
        a = list(c)
        for i in MUTABLE:
            a[i] = a[i].copy()
        if n_sub is not None:
            a[19] = n_sub
        return a

    def call_all(n_sub: int | None) -> float:
        fresh_args = [fresh(c, n_sub) for c in calls]
        t0 = time.process_time()
        for a in fresh_args:
            fused(*a)
        return time.process_time() - t0

    def part(fn, make) -> float:  # type: ignore[no-untyped-def]
        per = [make(c, t) for c, t in zip(calls, traces, strict=True)]
        fn(*per[0][:-1], 1)  # compile
        t0 = time.process_time()
        for a in per:
            fn(*a[:-1], 1)
        return time.process_time() - t0

    def nr(c: tuple) -> tuple:  # Ppred, TP, LIM, law, n_pred, frozen, newton, dt
        return (c[10], c[12], c[13], c[14], c[15], c[16], c[17], c[18])

    drivers = {
        "nominal": (run_nominal, lambda c, t: (t["tX"], t["tU"], c[2], c[3], *nr(c), None)),
        "predict": (
            run_predict,
            lambda c, t: (t["tX"], t["tU"], c[10], c[12], c[15], c[16], c[14], None),
        ),
        "begin": (
            run_begin,
            lambda c, t: (t["tX"], t["tU"], c[2], c[3], *nr(c), c[4], c[5], None),
        ),
        "predict_frozen": (
            run_predict,
            lambda c, t: (t["tX"], t["tU"], c[10], c[12], c[15], True, c[14], None),
        ),
        "atan2": (run_atan2, lambda c, t: (t["tX"], c[10], c[15], None)),
        "kinematics": (
            run_kinematics,
            lambda c, t: (t["tXall"], t["tUall"], t["tPhiall"], c[20], None),
        ),
        "assemble": (
            run_assemble,
            lambda c, t: (
                t["tXall"],
                t["tUall"],
                t["tPhiall"],
                *c[6:10],
                c[20],
                c[22],
                c[28],
                c[29],
                c[30],
                None,
            ),
        ),
        "filter": (
            run_filter,
            lambda c, t: (
                t["tXall"],
                t["tUall"],
                t["tPhiall"],
                t["twarm"],
                *c[6:10],
                c[20],
                c[21],
                c[22],
                c[28],
                c[29],
                c[30],
                None,
            ),
        ),
        "advance": (
            run_advance,
            lambda c, t: (t["tX"], t["tU"], t["tudot"], c[11], c[13], c[18], None),
        ),
        "copies": (run_copies, lambda c, t: (t["tX"], t["tU"], t["tudot"], None)),
        "end": (
            run_end,
            lambda c, t: (
                t["tX"],
                t["tU"],
                t["tudot"],
                t["tphi"],
                t["tstatus"],
                t["tslack"],
                t["tH1"],
                t["tdist"],
                c[11],
                c[13],
                c[18],
                c[25].shape[0],
                None,
            ),
        ),
    }
    samples: dict[str, list[float]] = {k: [] for k in ("call", "dispatch", *drivers)}
    call_all(None)
    for _ in range(reps):
        samples["call"].append(call_all(None))
        samples["dispatch"].append(call_all(0))
        for name, (fn, make) in drivers.items():
            samples[name].append(part(fn, make))
    us = {k: statistics.median(v) / vsub * 1e6 for k, v in samples.items()}
    parts = {
        "call (whole fused call from Python)": us["call"],
        "dispatch + work arrays (0 substeps)": us["dispatch"],
        "NR rate + saturation (nominal)": us["nominal"],
        "  of which predictor (predict_one)": us["predict"],
        "    the same, Jacobian frozen at the start": us["predict_frozen"],
        "    its 2 atan2 per Euler step alone": us["atan2"],
        "filter's rows copied, snapshot extrapolated": us["begin"] - us["nominal"],
        "filter rows (assemble_rows)": us["assemble"],
        "  of which barrier model of every row": us["kinematics"],
        "QPs, statuses, fallback (filter_fleet - rows)": us["filter"] - us["assemble"],
        "RK4 plant + saturation (limit_advance)": us["advance"] - us["copies"],
        "tally (substep_end - limit_advance)": us["end"] - us["advance"],
    }
    parts["sum of the parts"] = (
        us["dispatch"] + us["begin"] + us["filter"] + us["end"] - us["copies"]
    )
    # by outcome
    hz = cycles_per_second()
    qp_cyc = np.zeros(8, dtype=np.int64)
    nr_cyc = np.zeros(8, dtype=np.int64)
    cnt = np.zeros(8, dtype=np.int64)
    for c, t in zip(calls, traces, strict=True):
        by_outcome(
            t["tX"], t["tU"], c[2], c[3], t["tXall"], t["tUall"], t["tPhiall"], t["twarm"],
            t["tstatus"], *c[6:10], *nr(c), c[20], c[21], c[22], c[28], c[29], c[30], 3, qp_cyc,
            nr_cyc, cnt,
        )  # fmt: skip
    outcomes = {
        name: {
            "vehicle_substeps": int(cnt[code]),
            "qp_us": float(qp_cyc[code] / cnt[code] / hz * 1e6) if cnt[code] else None,
            "nr_us": float(nr_cyc[code] / cnt[code] / hz * 1e6) if cnt[code] else None,
        }
        for code, name in STATUS_NAMES.items()
    }
    return {
        "parts_us": parts,
        "outcomes": outcomes,
        "vehicle_substeps": vsub,
        "calls": len(calls),
        "mean_egos": float(np.mean([c[0].shape[0] for c in calls])),
        "mean_rows": float(np.mean([c[4].shape[0] for c in calls])),
        "cycles_per_s": hz,
        "reps": reps,
        **meta,
    }


def variant(call: tuple, spec: str) -> tuple:
    """``call`` with the predictor of ``spec`` ("0.02": step 0.02 s; "0.02f": frozen too)."""
    frozen = spec.endswith("f")
    step = float(spec.rstrip("f"))
    a = list(call)
    TP = a[12].copy()
    n = max(1, round(TP[trk.T_HORIZON] / step))
    TP[trk.T_STEP] = TP[trk.T_HORIZON] / n
    a[12], a[15], a[16] = TP, n, frozen
    return tuple(a)


def profile_variants(path: Path, steps: int, reps: int, specs: list[str]) -> dict:
    """Per predictor variant: the fused call, its NR rate and predictor, CPU us per
    vehicle-substep (median of ``reps``), and the outcome mix (module docstring)."""
    base, meta = capture(path, steps)
    base = [c for c in base if c[19] > 0]
    vsub = sum(c[0].shape[0] * c[19] for c in base)
    fused = fleet_mod.fused_substeps()
    per = {}
    for spec in specs:
        calls = [variant(c, spec) for c in base]
        traces = [traced(c) for c in calls]
        per[spec] = (calls, traces)

    def call_all(calls: list[tuple]) -> float:
        fresh_args = []
        for c in calls:
            a = list(c)
            for i in MUTABLE:
                a[i] = a[i].copy()
            fresh_args.append(a)
        t0 = time.process_time()
        for a in fresh_args:
            fused(*a)
        return time.process_time() - t0

    def timed(fn, args: list[tuple]) -> float:  # type: ignore[no-untyped-def]
        fn(*args[0], 1)  # compile
        t0 = time.process_time()
        for a in args:
            fn(*a, 1)
        return time.process_time() - t0

    def nominal_args(calls, traces):  # type: ignore[no-untyped-def]
        return [
            (t["tX"], t["tU"], c[2], c[3], c[10], c[12], c[13], c[14], c[15], c[16], c[17], c[18])
            for c, t in zip(calls, traces, strict=True)
        ]

    def predict_args(calls, traces):  # type: ignore[no-untyped-def]
        return [
            (t["tX"], t["tU"], c[10], c[12], c[15], c[16], c[14])
            for c, t in zip(calls, traces, strict=True)
        ]

    samples = {s: {"call": [], "nominal": [], "predict": []} for s in specs}
    for spec in specs:
        call_all(per[spec][0])
    for r in range(reps):
        order = specs[r % len(specs) :] + specs[: r % len(specs)]
        for spec in order:
            calls, traces = per[spec]
            samples[spec]["call"].append(call_all(calls))
            samples[spec]["nominal"].append(timed(run_nominal, nominal_args(calls, traces)))
            samples[spec]["predict"].append(timed(run_predict, predict_args(calls, traces)))
    out = {}
    for spec in specs:
        st = np.concatenate([t["tstatus"].ravel() for t in per[spec][1]])
        out[spec] = {
            "n_euler": per[spec][0][0][15],
            "frozen": bool(per[spec][0][0][16]),
            "us": {k: statistics.median(v) / vsub * 1e6 for k, v in samples[spec].items()},
            "outcomes": {name: int(np.sum(st == code)) for code, name in STATUS_NAMES.items()},
        }
    return {"variants": out, "vehicle_substeps": vsub, "calls": len(base), "reps": reps, **meta}


def print_variants(res: dict) -> None:
    print(
        f"{res['calls']} fused calls of {res['seconds']:g} s of {res['scenario']}: "
        f"{res['vehicle_substeps']} vehicle-substeps; CPU us per vehicle-substep, median of "
        f"{res['reps']} repeats, variants alternated"
    )
    first = next(iter(res["variants"].values()))
    print(
        f"{'variant':>9s}{'euler':>6s}{'call':>8s}{'nominal':>9s}{'predict':>9s}{'call/1st':>9s}"
        "  outcomes " + " ".join(first["outcomes"])
    )
    for spec, v in res["variants"].items():
        u = v["us"]
        print(
            f"{spec:>9s}{v['n_euler']:6d}{u['call']:8.3f}{u['nominal']:9.3f}{u['predict']:9.3f}"
            f"{u['call'] / first['us']['call']:9.3f}  "
            + " ".join(f"{n:>{len(k)}d}" for k, n in v["outcomes"].items())
        )


def start_in_tree(tree: Path, args: argparse.Namespace) -> subprocess.Popen:
    """:func:`profile` in a fresh process whose ``cosim``, ``tracker`` and ``cbf`` are
    ``tree``'s (this file's drivers and recording helpers either way)."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    cmd = [sys.executable, str(Path(__file__).resolve()), str(args.recording.resolve()),
           "--steps", str(args.steps), "--reps", str(args.reps), "--child"]  # fmt: skip
    if args.vehicles:
        cmd += ["--vehicles", args.vehicles]
    return subprocess.Popen(
        cmd, env=env, cwd=tree, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


def print_table(res: dict[str, dict]) -> None:
    first = next(iter(res.values()))
    print(
        f"{first['calls']} fused calls of {first['seconds']:g} s of {first['scenario']}: "
        f"{first['vehicle_substeps']} vehicle-substeps, {first['mean_egos']:.1f} egos and "
        f"{first['mean_rows']:.1f} snapshot rows per call on average; CPU time, median of "
        f"{first['reps']} repeats"
    )
    names = list(res)
    print(f"us per vehicle-substep{'':26s}" + "".join(f"{n:>10s}" for n in names))
    for key in first["parts_us"]:
        print(f"  {key:46s}" + "".join(f"{res[n]['parts_us'][key]:10.3f}" for n in names))
    print("by the filter's outcome (cycle counter; QP and NR us per vehicle-substep):")
    for kind, o in first["outcomes"].items():
        if not o["vehicle_substeps"]:
            continue
        cells = "".join(
            f"   {n}: QP {res[n]['outcomes'][kind]['qp_us']:6.3f} NR "
            f"{res[n]['outcomes'][kind]['nr_us']:6.3f}"
            for n in names
        )
        print(f"  {kind:11s}{o['vehicle_substeps']:8d} vehicle-substeps{cells}")


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("--steps", type=int, default=0, help="first steps only (0: all)")
    ap.add_argument("--reps", type=int, default=5, help="repeats of each part (median)")
    ap.add_argument("--baseline", help="a folder or a commit (bench/source_tree.py)")
    ap.add_argument(
        "--vehicles",
        help="LO:HI, only the recorded steps with LO to HI vehicles in the fleet (e.g. 135:165)",
    )
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument(
        "--variants",
        help="comma-separated predictor steps [s], 'f' appended for the frozen Jacobian "
        "(e.g. 0.01,0.02,0.02f): those side by side in this process instead",
    )
    args = ap.parse_args(argv)
    vehicles = None
    if args.vehicles:
        try:
            lo, hi = (int(x) for x in args.vehicles.split(":"))
        except ValueError:
            ap.error(f"--vehicles {args.vehicles!r}: expected LO:HI, two integers")
        vehicles = (lo, hi)
    if args.variants:
        print(f"load average at start: {os.getloadavg()}")
        res = profile_variants(args.recording, args.steps, args.reps, args.variants.split(","))
        print_variants(res)
        print(f"load average at end: {os.getloadavg()}")
        if args.json:
            print(json.dumps(res))
        return 0
    if args.child:
        print(json.dumps(profile(args.recording, args.steps, args.reps, vehicles)))
        return 0
    print(f"load average at start: {os.getloadavg()}")
    trees = {"this": ROOT}
    if args.baseline:
        from bench.source_tree import baseline_tree

        trees = {"baseline": baseline_tree(args.baseline), "this": ROOT}
    procs = {name: start_in_tree(tree, args) for name, tree in trees.items()}  # same load
    res = {}
    for name, proc in procs.items():
        out, err = proc.communicate()
        if proc.returncode != 0:
            raise SystemExit(f"{name} ({trees[name]}) failed:\n{err[-3000:]}")
        res[name] = json.loads(out.strip().splitlines()[-1])
    print_table(res)
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps({"trees": {n: str(p) for n, p in trees.items()}, **res}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
