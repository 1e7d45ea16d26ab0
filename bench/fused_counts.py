"""What the fused step's filter does per vehicle-substep, counted, on the fused calls of a
recorded run: rows scanned for neighbours, neighbours in range, rows filled and dropped,
the copies' rows, the QP's active-set trials.

    python bench/fleet_replay.py /tmp/grid DIR 100 /tmp/grid100.pkl
    python bench/fused_counts.py /tmp/grid100.pkl --vehicles 135:165 [--json]
    python bench/fused_counts.py /tmp/dense150.pkl

The calls are captured and traced as ``bench/fused_parts.py`` does (each recorded step
put back into a fleet of its scenario, every substep's inputs kept); then a compiled
counter walks ``cbf._kernel_core.assemble_rows``' loops and ``solve_scaled``'s search on
those inputs, computing nothing the counts do not need. The counters are this bench's
(the product's kernels are not touched). Per vehicle-substep, means:

* ``rows_scanned``: rows of the filter's arrays the neighbour loop visits (N + M);
* ``seen_scan``: rows visited to find the ego's neighbour copy (its snapshot row);
* ``candidates``: rows that pass the identity / neighbour / validity tests;
* ``in_range``: candidates within the sensing radius (a barrier row each: ``pair_row``
  or ``lateral``), ``filled`` of them kept (at most K), ``dropped`` the rest;
* ``copy_rows``: pair rows of the ego's copy computed (the seen-copy rule; the cache of
  the pair's other order counted as a hit);
* ``qp_trials``: active sets tried by the exact QP (``_try`` calls), and
  ``qp_warm_hit``: the share of QPs solved by their warm start;
* the (N + M)^2 work arrays of the copies, bytes per substep.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parent.parent
if str(ROOT) not in sys.path:
    sys.path.append(str(ROOT))

from bench.fused_parts import capture, traced  # noqa: E402
from cbf import _kernel_core as cbfk  # noqa: E402

NAMES = (
    "rows_scanned",
    "seen_scan",
    "candidates",
    "in_range",
    "filled",
    "dropped",
    "lateral",
    "copy_rows",
    "qp_trials",
    "qp_warm_hit",
)


@njit(cache=False)
def count_rows(X, coop, ident, nbok, ctrl, R, K, beside, out):
    """The neighbour loop of ``assemble_rows`` (its tests, in its order), counted."""
    N = ctrl.shape[0]
    M = X.shape[0]
    P = beside.shape[0]
    seen_done = np.zeros((M, M), dtype=np.bool_)
    p0 = 0
    for q in range(N):
        i = ctrl[q]
        seen = i if nbok[i] else -1
        if seen < 0:
            for c in range(M):
                out[1] += 1
                if c != i and ident[c] == ident[i] and nbok[c]:
                    seen = c
                    break
        while p0 < P and beside[p0, cbfk.BQ] < q:
            p0 += 1
        p1 = p0
        while p1 < P and beside[p1, cbfk.BQ] == q:
            p1 += 1
        count = 0
        for j in range(M):
            out[0] += 1
            if j == i or not nbok[j] or ident[j] == ident[i]:
                continue
            out[2] += 1
            dx = X[i, 0] - X[j, 0]
            dy = X[i, 1] - X[j, 1]
            if dx * dx + dy * dy > R * R:
                continue
            out[3] += 1
            lat = False
            for pp in range(p0, p1):
                if beside[pp, cbfk.BJ] == j:
                    lat = True
                    break
            if lat:
                out[6] += 1
            elif coop[j] and seen >= 0 and seen != i:
                if seen_done[seen, j]:
                    pass
                else:
                    out[7] += 1
                    seen_done[seen, j] = True
                    seen_done[j, seen] = True
            if count < K:
                count += 1
                out[4] += 1
            else:
                out[5] += 1


@njit(cache=False)
def count_qp(gn, bn, used, warm, out):
    """``solve_scaled``'s search after the norms: the active sets it tries, counted."""
    m = gn.shape[0]
    z = np.empty(2)
    lam = np.zeros(m)
    k0, k1 = warm[0], warm[1]
    if k0 < m and k1 < m and (k0 < 0 or used[k0]) and (k1 < 0 or used[k1]):
        out[8] += 1
        if cbfk._try(gn, bn, used, k0, k1, z, lam):
            out[9] += 1
            return
    out[8] += 1
    if cbfk._try(gn, bn, used, -1, -1, z, lam):
        return
    for k in range(m):
        if used[k] and bn[k] > 0.0:
            out[8] += 1
            if cbfk._try(gn, bn, used, k, -1, z, lam):
                return
    for k in range(m):
        if not used[k]:
            continue
        for j in range(k + 1, m):
            if used[j] and (bn[k] > 0.0 or bn[j] > 0.0):
                out[8] += 1
                if cbfk._try(gn, bn, used, k, j, z, lam):
                    return


@njit(cache=False)
def count_call(tXall, tUall, tPhiall, twarm, coop, ident, nbok, ctrl, prm, sw, K, beside, crossing,
               related, out):  # fmt: skip
    n_sub, M = tXall.shape[0], tXall.shape[1]
    N = ctrl.shape[0]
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
    gn = np.empty((m, 2))
    bn = np.empty(m)
    used = np.empty(m, dtype=np.bool_)
    w = np.empty(2, dtype=np.int64)
    for j in range(n_sub):
        count_rows(tXall[j], coop, ident, nbok, ctrl, prm[cbfk.F_RADIUS], K, beside, out)
        cbfk.finite_rows(tXall[j], tUall[j], tPhiall[j], valid)
        cbfk.assemble_rows(tXall[j], tUall[j], tPhiall[j], coop, ident, nbok, valid, ctrl, prm,
                           G, b, nbr, dist, H1, H2, lo, hi, hold, beside, crossing,
                           related)  # fmt: skip
        for q in range(N):
            for k in range(K):
                g[k, 0] = G[q, k, 0] / sw[0]
                g[k, 1] = G[q, k, 1] / sw[1]
            bb = np.empty(m)
            for k in range(K):
                bb[k] = b[q, k]
            g[K, 0], g[K, 1], bb[K] = 1.0, 0.0, sw[0] * lo[q, 0]
            g[K + 1, 0], g[K + 1, 1], bb[K + 1] = -1.0, 0.0, -sw[0] * hi[q, 0]
            g[K + 2, 0], g[K + 2, 1], bb[K + 2] = 0.0, 1.0, sw[1] * lo[q, 1]
            g[K + 3, 0], g[K + 3, 1], bb[K + 3] = 0.0, -1.0, -sw[1] * hi[q, 1]
            ok = True
            for k in range(m):
                nrm = cbfk.row_norm(g[k, 0], g[k, 1])
                if nrm > cbfk.ZERO_ROW:
                    gn[k, 0] = g[k, 0] / nrm
                    gn[k, 1] = g[k, 1] / nrm
                    bn[k] = bb[k] / nrm
                    used[k] = True
                else:
                    used[k] = False
                    if bb[k] > cbfk.FEAS_TOL:
                        ok = False
            if ok:
                w[0], w[1] = twarm[j, q, 0], twarm[j, q, 1]
                count_qp(gn, bn, used, w, out)


def counts(path: Path, steps: int, vehicles: tuple[int, int] | None) -> dict:
    calls, meta = capture(path, steps, vehicles)
    calls = [c for c in calls if c[19] > 0]
    out = np.zeros(len(NAMES), dtype=np.int64)
    vsub = 0
    qps = 0
    rows = []
    for c in calls:
        t = traced(c)
        count_call(t["tXall"], t["tUall"], t["tPhiall"], t["twarm"], *c[6:10], c[20], c[21],
                   c[22], c[28], c[29], c[30], out)  # fmt: skip
        n_sub, N, M = c[19], c[0].shape[0], c[4].shape[0]
        vsub += N * n_sub
        qps += N * n_sub
        rows.append(N + M)
    per = {name: float(out[k]) / vsub for k, name in enumerate(NAMES)}
    per["qp_warm_hit"] = float(out[9]) / qps
    per["qp_trials"] = float(out[8]) / qps
    T = np.array(rows, dtype=float)
    return {
        **meta,
        "calls": len(calls),
        "vehicle_substeps": vsub,
        "mean_egos": float(np.mean([c[0].shape[0] for c in calls])),
        "mean_snapshot_rows": float(np.mean([c[4].shape[0] for c in calls])),
        "beside_pairs_per_call": float(np.mean([c[28].shape[0] for c in calls])),
        "copy_arrays_bytes_per_substep": float(np.mean(T * T * (1 + 8 + 8 + 8))),
        "per_vehicle_substep": per,
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("--steps", type=int, default=0, help="first steps only (0: all)")
    ap.add_argument("--vehicles", help="LO:HI, only the steps with LO to HI vehicles")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args(argv)
    vehicles = None
    if args.vehicles:
        try:
            lo, hi = (int(x) for x in args.vehicles.split(":"))
        except ValueError:
            ap.error(f"--vehicles {args.vehicles!r}: expected LO:HI, two integers")
        vehicles = (lo, hi)
    res = counts(args.recording, args.steps, vehicles)
    print(
        f"{res['calls']} fused calls of {res['scenario']}: {res['vehicle_substeps']} "
        f"vehicle-substeps, {res['mean_egos']:.1f} egos and {res['mean_snapshot_rows']:.1f} "
        f"snapshot rows per call, {res['beside_pairs_per_call']:.1f} beside pairs; the copies' "
        f"work arrays {res['copy_arrays_bytes_per_substep'] / 1e3:.0f} kB per substep"
    )
    for name, v in res["per_vehicle_substep"].items():
        print(f"  {name:14s} {v:10.3f} per vehicle-substep")
    print(f"load average {os.getloadavg()}")
    if args.json:
        print(json.dumps(res))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
