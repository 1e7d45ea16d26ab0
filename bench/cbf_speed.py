"""Microseconds per safety-filter QP: cvxpy DPP path, fast path, compiled limit.

For K = 1, 4, 8, 16 spacing rows (plus the four input-rate bounds) the same set
of instances (random rows, a mix of inactive, one-active and vertex solutions) is
solved by

* ``cvxpy``  - :class:`cbf.ReferenceQP` (DPP problem, Clarabel), one call per QP;
* ``fast``   - :class:`cbf.PlanarQP`, the loop's solver, one Python call per QP
  (warm-started exact active-set enumeration, compiled);
* ``limit``  - the same compiled enumeration on a batch of QPs in one call,
  divided by the batch size: the cost of the arithmetic without the per-call
  Python overhead (the floor the fast path can approach);
* ``clarabel_direct`` - Clarabel called directly (no cvxpy) on the same scaled
  matrices, built once, then per QP a warm ``update(A=..., b=...)`` and
  ``solve()``: the "Clarabel direct" option of the issue, measured;

and, for the whole filter (rows from states + QP + result object):

* ``filter_call``       - :meth:`cbf.SafetyFilter.filter`, one vehicle, K neighbours;
* ``fleet_per_vehicle`` - the same with all K + 1 vehicles filtered in one call,
  divided by K + 1;
* ``whole_call_per_vehicle_us`` - :meth:`cbf.SafetyFilter.filter` for a fleet
  of 1 vehicle (alone) and of 20 vehicles (80 m x 80 m, K = 8 rows each), per
  vehicle: the figure the co-simulation pays per vehicle-step.

Each figure is the median over ``--repeats`` repeats of the mean over a batch of
calls (the machine is shared and noisy). ``--json`` prints one JSON object on the
last line. Run: ``python bench/cbf_speed.py [--json] [--repeats 7]``.

Then the filter in the fleet's step as a run calls it: every step of a
``--replay-seconds`` run of ``--replay-scenario`` recorded in this process
(``bench/fleet_replay.py``: real states, plans, snapshots and relation rows, so the
warm starts do not always hit), the fused step (every substep's NR, filter and plant in
one compiled call) and the per-substep path timed on each step alternately: ms per SUMO
step, us per vehicle and SUMO step, the QP's share per vehicle-substep, and those times by
the steps' most severe outcome beside the mix of outcomes (inactive / active / hold /
infeasible). ``--replay-seconds 0`` skips it.

``--baseline DIR|COMMIT`` (a folder, or a commit exported by ``bench/source_tree.py``)
measures the filter with the relation rule's rows against that tree's filter, side by
side in one run: the whole fleet call (:meth:`cbf.SafetyFilter.filter`, fast path) per
vehicle for K = 8 on a road of three lanes (two eastbound, one westbound), each vehicle
filtered against every other (:data:`RELATION_SCENES`: fleets of K + 1 = 9 and 21, and 9
with every beside pair a lateral row). This tree is given the beside table of the scene
(every pair on different lanes is beside, two thirds of the pairs; with the fleet's reach
those farther along the road than 14.8 m have no row); the baseline, which has no such
argument, gives every pair the spacing row, as the filter did before issue 16. Each
repeat runs both trees, each in a fresh process (same ``.venv``, so both see the same
load; the order alternates); a process measures CPU seconds per call
(``time.process_time``: on the shared machine wall time mostly measures the wait for a
core), the figure per tree is the median over the repeats of each process's median over
its batches, and the ratio this tree / baseline is printed. Run:
``python bench/cbf_speed.py --baseline b562a95 --repeats 7 --only-baseline`` (the last
option skips the solver table).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import time
from pathlib import Path

import clarabel
import numpy as np
import scipy.sparse as sp

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.source_tree import baseline_tree  # noqa: E402
from cbf import FilterParams, PlanarQP, ReferenceQP, SafetyFilter  # noqa: E402
from cbf.planar_qp import solve_batch  # noqa: E402

KS = (1, 4, 8, 16)
N_INSTANCES = 64
BOX_LO = np.array([-30.0, -0.7])
BOX_HI = np.array([30.0, 0.7])


def instances(K: int, rng: np.random.Generator):
    """Random QPs of one vehicle: K rows, about half with positive right-hand sides."""
    out = []
    for _ in range(N_INSTANCES):
        G = np.stack([rng.uniform(-1, 1, K), rng.normal(0, 40, K)], axis=1)
        b = rng.normal(-2.0, 4.0, K)
        lo = BOX_LO - rng.uniform(-5, 5, 2) * [1, 0.05]
        hi = BOX_HI - rng.uniform(-5, 5, 2) * [1, 0.05]
        lo, hi = np.minimum(lo, -0.1), np.maximum(hi, 0.1)
        out.append((G, b, lo, hi))
    return out


class ClarabelDirect:
    """The filter QP in z = W^(1/2) v handed to Clarabel directly, built once.

    ``min |z|^2  s.t.  -g z + s = -b, s >= 0`` with the K spacing rows and the
    four box rows; the sparsity pattern stores every entry, so each solve is a
    value update of A and b (Clarabel's warm ``update``) and ``solve()``.
    """

    def __init__(self, K: int, sw: np.ndarray) -> None:
        self.K, self.sw, m = K, sw, K + 4
        settings = clarabel.DefaultSettings()
        settings.verbose = False
        settings.presolve_enable = False  # keeps the stored pattern fixed
        ones = np.ones((m, 2))
        A = sp.csc_matrix((ones.ravel(order="F"), (np.tile(np.arange(m), 2), np.repeat([0, 1], m))))
        self.solver = clarabel.DefaultSolver(
            sp.csc_matrix(2.0 * np.eye(2)),
            np.zeros(2),
            A,
            np.zeros(m),
            [clarabel.NonnegativeConeT(m)],
            settings,
        )
        self.A = np.zeros((m, 2))
        self.A[K:] = [[-1.0, 0.0], [1.0, 0.0], [0.0, -1.0], [0.0, 1.0]]
        self.b = np.zeros(m)

    def solve(self, G, b, lo, hi) -> np.ndarray | None:
        K, sw = self.K, self.sw
        self.A[:K] = -G / sw
        self.b[:K] = -b
        self.b[K:] = [-sw[0] * lo[0], sw[0] * hi[0], -sw[1] * lo[1], sw[1] * hi[1]]
        self.solver.update(A=self.A.ravel(order="F"), b=self.b)
        sol = self.solver.solve()
        if str(sol.status) != "Solved":
            return None
        return np.asarray(sol.x) / sw


def per_call_us(fn, calls: int, repeats: int) -> tuple[float, list[float]]:
    """Median over repeats of the mean wall time of ``calls`` calls [us]."""
    fn()  # warm up (compilation, caches)
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(calls):
            fn()
        samples.append((time.perf_counter() - t0) / calls * 1e6)
    return float(np.median(samples)), samples


def cycle(items):
    state = {"i": 0}

    def nxt():
        state["i"] = (state["i"] + 1) % len(items)
        return items[state["i"]]

    return nxt


def fleet_state(K: int, rng: np.random.Generator):
    """One ego at the origin at 12 m/s with K neighbours 15-40 m around it."""
    n = K + 1
    X = np.zeros((n, 6))
    ang = rng.uniform(-np.pi, np.pi, K)
    rad = rng.uniform(15, 40, K)
    X[1:, 0], X[1:, 1] = rad * np.cos(ang), rad * np.sin(ang)
    X[1:, 2] = rng.uniform(-np.pi, np.pi, K)
    X[:, 3] = rng.uniform(5, 12, n)
    U = np.zeros((n, 2))
    Phi = np.stack([rng.uniform(-5, 5, n), rng.uniform(-0.2, 0.2, n)], axis=1)
    return X, U, Phi


def measure(K: int, rng: np.random.Generator, sw: np.ndarray, repeats: int):
    """All figures for one K: (table row, whole-filter row, raw samples)."""
    inst = instances(K, rng)
    ref, fast = ReferenceQP(K, sw), PlanarQP(K, sw)
    agree = max(float(np.abs(ref.solve(*q).v - fast.solve(*q).v).max()) for q in inst[:16])
    nxt_r, nxt_f = cycle(inst), cycle(inst)
    cv, cv_raw = per_call_us(lambda: ref.solve(*nxt_r()), 60, repeats)
    fa, fa_raw = per_call_us(lambda: fast.solve(*nxt_f()), 4000, repeats)
    B = 4096
    Gb = np.array([inst[i % N_INSTANCES][0] for i in range(B)])
    bb = np.array([inst[i % N_INSTANCES][1] for i in range(B)])
    lob = np.array([inst[i % N_INSTANCES][2] for i in range(B)])
    hib = np.array([inst[i % N_INSTANCES][3] for i in range(B)])
    warm = np.full((B, 2), -1, dtype=np.int64)
    Vb, lamb, stb = np.empty((B, 2)), np.empty((B, K + 4)), np.empty(B, dtype=np.int64)

    def batch():
        warm[:] = -1  # cold: the limit does not get the warm start's advantage
        solve_batch(Gb, bb, lob, hib, sw, warm, Vb, lamb, stb)

    lim_batch, lim_raw = per_call_us(batch, 20, repeats)
    cla = ClarabelDirect(K, sw)
    cla_diff = 0.0
    for q in inst[:16]:
        x, ref_sol = cla.solve(*q), fast.solve(*q)
        if x is not None and ref_sol.optimal:
            cla_diff = max(cla_diff, float(np.abs(x - ref_sol.v).max()))
    nxt_c = cycle(inst)
    cd, cd_raw = per_call_us(lambda: cla.solve(*nxt_c()), 300, repeats)
    X, U, Phi = fleet_state(K, rng)
    flt, fleet = SafetyFilter(), SafetyFilter()
    automated = np.ones(K + 1, dtype=bool)
    ego, everyone = np.array([0]), np.arange(K + 1)
    fc, _ = per_call_us(lambda: flt.filter(X, U, Phi, automated, ego), 2000, repeats)
    fl, _ = per_call_us(lambda: fleet.filter(X, U, Phi, automated, everyone), 1000, repeats)
    row = {"cvxpy": cv, "fast": fa, "limit": lim_batch / B, "clarabel_direct": cd}
    whole = {
        "filter_call": fc,
        "fleet_per_vehicle": fl / (K + 1),
        "fast_vs_cvxpy_max_abs_diff": agree,
        "clarabel_direct_vs_fast_max_abs_diff": cla_diff,
    }
    raw = {
        "cvxpy": cv_raw,
        "fast": fa_raw,
        "limit": [x / B for x in lim_raw],
        "clarabel_direct": cd_raw,
    }
    return row, whole, raw


def whole_call(n: int, rng: np.random.Generator, repeats: int) -> float:
    """Whole filter call for a fleet of n vehicles, per vehicle [us]."""
    X = np.zeros((n, 6))
    X[:, :2] = rng.uniform(-40.0, 40.0, (n, 2))
    X[:, 2] = rng.uniform(-np.pi, np.pi, n)
    X[:, 3] = rng.uniform(5.0, 12.0, n)
    U = np.zeros((n, 2))
    Phi = np.stack([rng.uniform(-5, 5, n), rng.uniform(-0.2, 0.2, n)], axis=1)
    flt, automated, everyone = SafetyFilter(), np.ones(n, dtype=bool), np.arange(n)
    us, _ = per_call_us(lambda: flt.filter(X, U, Phi, automated, everyone), 2000, repeats)
    return us / n


def run(repeats: int) -> dict:
    rng = np.random.default_rng(2024)
    sw = FilterParams().sqrt_weights()
    table, extra, raw = {}, {}, {}
    for K in KS:
        table[str(K)], extra[str(K)], raw[str(K)] = measure(K, rng, sw, repeats)
    ratios = {
        k: {"cvxpy": v["cvxpy"] / v["limit"], "fast": v["fast"] / v["limit"]}
        for k, v in table.items()
    }
    fleets = {str(n): whole_call(n, rng, repeats) for n in (1, 20)}
    return {
        "us_per_filter_call": table,
        "ratio_to_limit": ratios,
        "whole_filter_us": extra,
        "whole_call_per_vehicle_us": fleets,
        "repeats": repeats,
        "statistic": "median over repeats of the mean per call",
        "samples_us": raw,
        "machine": {
            "python": platform.python_version(),
            "processor": platform.machine(),
            "note": "shared machine, 2 cores",
        },
    }


def print_table(res: dict) -> None:
    print(
        f"{'K':>3} | {'cvxpy us':>10} | {'clarabel us':>11} | {'fast us':>8} | "
        f"{'limit us':>8} | {'cvxpy/limit':>11} | {'fast/limit':>10} | {'filter us':>9} | "
        f"{'fleet us/veh':>12}"
    )
    print("-" * 108)
    for k, v in res["us_per_filter_call"].items():
        r = res["ratio_to_limit"][k]
        w = res["whole_filter_us"][k]
        print(
            f"{k:>3} | {v['cvxpy']:10.1f} | {v['clarabel_direct']:11.1f} | {v['fast']:8.2f} | "
            f"{v['limit']:8.3f} | {r['cvxpy']:11.0f} | {r['fast']:10.1f} | "
            f"{w['filter_call']:9.2f} | {w['fleet_per_vehicle']:12.2f}"
        )
    f = res["whole_call_per_vehicle_us"]
    print(f"whole call per vehicle: fleet of 1 {f['1']:.2f} us, fleet of 20 {f['20']:.2f} us")


# One measurement of the relation scene in the tree on PYTHONPATH (run in a fresh
# process per tree and repeat). Argument 1: "1" gives the filter the beside table.
RELATION_SCENE = r"""
import json, sys, time
import numpy as np
from cbf import SafetyFilter
with_rows = sys.argv[1] == "1"
n, calls, batches = (int(a) for a in sys.argv[2:5])
reach = float(sys.argv[5])
rng = np.random.default_rng(7)
lane = np.arange(n) % 3  # lanes 0 and 1 eastbound, lane 2 westbound, 3.2 m apart
X = np.zeros((n, 6))
X[:, 0] = rng.uniform(-40.0, 40.0, n)
X[:, 1] = 3.2 * lane
X[:, 2] = np.where(lane == 2, np.pi, 0.0)
X[:, 3] = rng.uniform(8.0, 12.0, n)
U = np.zeros((n, 2))
Phi = np.stack([rng.uniform(-5, 5, n), rng.uniform(-0.2, 0.2, n)], axis=1)
rows = [
    (q, j, 0.0, 1.0 if X[q, 1] > X[j, 1] else -1.0, 2.4, reach)
    for q in range(n) for j in range(n) if j != q and lane[j] != lane[q]
]
kw = {"beside": np.array(rows, dtype=float)} if with_rows else {}
flt, auto, ctrl = SafetyFilter(), np.ones(n, dtype=bool), np.arange(n)
res = flt.filter(X, U, Phi, auto, ctrl, **kw)  # warm up (load the compiled kernels)
samples = []
for _ in range(batches):
    t0 = time.process_time()  # CPU time: what the call costs, not how long it waited
    for _ in range(calls):
        flt.filter(X, U, Phi, auto, ctrl, **kw)
    samples.append((time.process_time() - t0) / calls / n * 1e6)
print(json.dumps({
    "us_per_vehicle": float(np.median(samples)),
    "rows": int((res.neighbours >= 0).sum()),
    "lateral_rows": len(rows) if with_rows else 0,
    "intervened": int((res.status != 0).sum()),
}))
"""
# (label, fleet size, reach of a lateral row [m]): K + 1 = 9 (every neighbour a row) and 21
# (8 rows of 20 neighbours) with the fleet's reach (L + 10 m: beside pairs farther along
# the road have no row), and 9 with every beside pair a lateral row (the rows' own cost)
RELATION_SCENES = (("9", 9, 14.8), ("21", 21, 14.8), ("9, every pair a row", 9, 1.0e3))


def relation_scene(
    tree: Path, with_rows: bool, n: int, reach: float, calls: int = 1000, batches: int = 9
):
    env = dict(os.environ, PYTHONPATH=str(tree))
    out = subprocess.run(
        [sys.executable, "-c", RELATION_SCENE, "1" if with_rows else "0", str(n), str(calls),
         str(batches), repr(reach)],
        cwd=tree, env=env, check=True, capture_output=True, text=True,
    ).stdout  # fmt: skip
    return json.loads(out.strip().splitlines()[-1])


def relation_rows_vs_baseline(spec: str, repeats: int) -> dict:
    """The whole-call figures of this tree (relation rows) and of the baseline tree
    (spacing rows for every pair), interleaved per repeat (module docstring)."""
    base = baseline_tree(spec)
    out: dict = {"baseline": str(spec), "baseline_tree": str(base), "fleets": {}}
    for label, n, reach in RELATION_SCENES:
        runs: dict[str, list[dict]] = {"baseline": [], "this tree": []}
        for r in range(repeats):  # ABBA: neither tree always runs first
            order = (("baseline", base, False), ("this tree", ROOT, True))
            for who, tree, rows in order if r % 2 == 0 else order[::-1]:
                runs[who].append(relation_scene(tree, rows, n, reach))
        fig = {
            k: {
                "us_per_vehicle": float(np.median([r["us_per_vehicle"] for r in v])),
                "samples_us": [r["us_per_vehicle"] for r in v],
                "rows": v[0]["rows"],
                "lateral_rows": v[0]["lateral_rows"],
                "intervened": v[0]["intervened"],
            }
            for k, v in runs.items()
        }
        fig["ratio"] = fig["this tree"]["us_per_vehicle"] / fig["baseline"]["us_per_vehicle"]
        out["fleets"][label] = fig
    out["load"] = os.getloadavg()
    return out


def print_relation(res: dict) -> None:
    print(
        f"relation rows (this tree) vs spacing rows ({res['baseline']}), K = 8, "
        "whole call, CPU us per vehicle:"
    )
    for n, f in res["fleets"].items():
        b, t = f["baseline"], f["this tree"]
        print(
            f"  fleet of {n}: baseline {b['us_per_vehicle']:6.2f} us/vehicle "
            f"({b['rows']} rows, {b['intervened']} intervened), "
            f"this tree {t['us_per_vehicle']:6.2f} us/vehicle ({t['rows']} rows, "
            f"{t['lateral_rows']} beside pairs, {t['intervened']} intervened), "
            f"ratio {f['ratio']:.2f}"
        )
    print("  load average (1, 5, 15 min) at the end: " + ", ".join(f"{x:.2f}" for x in res["load"]))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", action="store_true", help="print a JSON object last")
    parser.add_argument("--repeats", type=int, default=7, help="repeats per figure")
    parser.add_argument(
        "--baseline",
        metavar="DIR|COMMIT",
        help="also measure the filter with relation rows against this tree's (module docstring)",
    )
    parser.add_argument(
        "--only-baseline", action="store_true", help="with --baseline: skip the solver table"
    )
    parser.add_argument("--replay-scenario", default="four_way_dense")
    parser.add_argument(
        "--replay-seconds", type=float, default=60.0, help="simulated s to record; 0 skips"
    )
    args = parser.parse_args(argv)
    res: dict = {}
    if not (args.only_baseline and args.baseline):
        res = run(args.repeats)
        print_table(res)
        if args.replay_seconds > 0:
            from bench.fleet_replay import print_replay, record, time_replay

            rec = record(args.replay_scenario, args.replay_seconds)
            res["fleet_step_replayed"] = time_replay(rec, repeats=3)
            print_replay(res["fleet_step_replayed"], args.replay_scenario, args.replay_seconds)
    if args.baseline:
        res["relation_rows"] = relation_rows_vs_baseline(args.baseline, args.repeats)
        print_relation(res["relation_rows"])
    if args.json:
        print(json.dumps(res))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
