"""The backup barrier of a crossing pair (``backup_batch``), another tree's against this
tree's, in one process, on random and on recorded pairs.

    python bench/backup_pair_old_new.py --old COMMIT_OR_DIR [--record RUN] [--reps 7]
    python bench/backup_pair_old_new.py --old main --record /tmp/run/cosim --runs NEW OLD
    python bench/backup_pair_old_new.py --old main --replay /tmp/rec.pkl

The other tree's ``cbf/_kernel_core.py`` (self-contained: it imports only math, numpy and
numba) is loaded beside this one under its own name (``bench/filter_old_new.py``'s
``load_core``), and both ``backup_batch`` run on the same pairs ``(x, y, psi, V, a)`` of
the later and of the first vehicle, with the shipped filter's ``d``, ``A``, ``J`` and
``a_min`` (``FilterParams(crossing_barrier="backup")``):

* ``random``: ``--pairs`` perpendicular pairs as in ``tests/cbf/test_cbf_backup.py``
  (the later 8-60 m before the crossing point at 1-18 m/s, the first -40..30 m past it
  at 0-18 m/s, accelerations -3..2.5 m/s^2);
* ``recorded``: the crossing pairs of a co-simulation's record (``--record RUN``, a run
  folder with ``record/vehicles``), every SUMO step: each controlled automated vehicle
  against its nearest automated vehicles (at most ``max_neighbours`` within the sensing
  radius), kept where ``place_backup_rows`` places a backup row of the ego (the cone's
  heading gate, not opposing, the ego the later by the arrival times at the heading
  lines' meeting point, the standstill rule's speed). Beside pairs are not in the record;
  they are parallel, so the heading gate drops them.

The planner's copy (``planner/backup.py``'s ``backup_values``, value only, the plans'
accelerations taken as 0) of both trees runs on the same pairs too (``planner`` rows).
Every output (h, tau, both gradients; the planner's h) of the two trees is compared bit
for bit first (exit 1 if any differs). Then per repeat the two in turn (the order swapped every
repeat), CPU time per pair; medians over ``--reps``. ``--runs NEW OLD`` adds the two
runs' ``report.json`` ``timing`` side by side (the filter per vehicle-substep, ``qp_us``,
is the QP and the rows with the backup rows in them). ``--replay PKL`` (a
``bench/fleet_replay.py`` recording of a run with the option) times this tree's
``filter_fleet`` on every substep of its fused calls (``bench/fused_parts.py``'s capture
and trace) with the option and with it off (h1, the parameter vector's ``F_BACKUP``
slot 0), CPU time per vehicle-substep, alternated, medians over ``--reps``: what the
option still costs against h1 on the same states. The last line is one JSON object.
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.filter_old_new import load_core  # noqa: E402
from bench.source_tree import baseline_tree  # noqa: E402
from cbf import FilterParams  # noqa: E402
from cbf import _kernel_core as new_core  # noqa: E402
from planner import backup as new_planner  # noqa: E402


def random_pairs(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    rng = np.random.default_rng(seed)
    sl, sf = rng.uniform(-60.0, -8.0, n), rng.uniform(-40.0, 30.0, n)
    L = np.column_stack([sl, 0 * sl, 0 * sl, rng.uniform(1, 18, n), rng.uniform(-3, 2.5, n)])
    F = np.column_stack(
        [0 * sf, sf, np.full(n, 0.5 * math.pi), rng.uniform(0, 18, n), rng.uniform(-3, 2.5, n)]
    )
    return np.ascontiguousarray(L), np.ascontiguousarray(F)


def recorded_pairs(run: Path, params: FilterParams) -> tuple[np.ndarray, np.ndarray, dict]:
    """The (later, first) states of the backup rows of every step of ``run``'s record."""
    from cosim.report.recorder import read_table

    cols = ("step", "automated", "controlled", "x", "y", "psi", "vx", "a")
    t = read_table(run, "vehicles")
    v = {c: t[c].to_numpy(zero_copy_only=False) for c in cols}
    order = np.argsort(v["step"], kind="stable")
    v = {c: a[order] for c, a in v.items()}
    bounds = np.flatnonzero(np.diff(v["step"])) + 1
    sin_tol = math.sin(params.cone_heading_tol)
    RR = params.sensing_radius**2
    K = params.max_neighbours
    L, F = [], []
    egos = 0
    for lo, hi in zip(np.r_[0, bounds], np.r_[bounds, v["step"].size], strict=True):
        auto = np.flatnonzero(v["automated"][lo:hi].astype(bool)) + lo
        if auto.size < 2:
            continue
        x, y, psi = v["x"][auto], v["y"][auto], v["psi"][auto]
        V = np.where((v["vx"][auto] <= params.standstill_speed) & (v["a"][auto] < 0.0), 0.0,
                     v["vx"][auto])  # fmt: skip
        a = v["a"][auto]
        for q in np.flatnonzero(v["controlled"][auto].astype(bool)):
            egos += 1
            d2 = (x - x[q]) ** 2 + (y - y[q]) ** 2
            d2[q] = np.inf
            near = [j for j in np.argsort(d2, kind="stable")[:K] if d2[j] <= RR]
            for j in near:
                dpsi = psi[q] - psi[j]
                sin_d, cos_d = abs(math.sin(dpsi)), math.cos(dpsi)
                if not sin_d > sin_tol or (cos_d < 0.0 and sin_d <= new_core.SIN_OPPOSING):
                    continue
                cross = math.sin(psi[j] - psi[q])
                dx, dy = x[j] - x[q], y[j] - y[q]
                lam_i = (dx * math.sin(psi[j]) - dy * math.cos(psi[j])) / cross
                lam_j = (dx * math.sin(psi[q]) - dy * math.cos(psi[q])) / cross
                t_i = lam_i / max(v["vx"][auto][q], 1e-6) if lam_i > 0.0 else -np.inf
                t_j = lam_j / max(v["vx"][auto][j], 1e-6) if lam_j > 0.0 else -np.inf
                if t_i >= t_j:
                    L.append((x[q], y[q], psi[q], V[q], a[q]))
                    F.append((x[j], y[j], psi[j], V[j], a[j]))
    meta = {"ego_steps": egos, "pairs_per_ego_step": len(L) / max(egos, 1)}
    return np.ascontiguousarray(np.array(L)), np.ascontiguousarray(np.array(F)), meta


def load_planner_backup(tree: Path):  # type: ignore[no-untyped-def]
    """The other tree's ``planner/backup.py`` (math, numpy and numba only), as
    :func:`load_core` loads its filter code."""
    path = Path(tempfile.mkdtemp(prefix="backup_old_new_")) / "planner_backup_old.py"
    shutil.copy(tree / "planner" / "backup.py", path)
    spec = importlib.util.spec_from_file_location("planner_backup_old", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def planner_outputs(mod, L, F, args):  # type: ignore[no-untyped-def]
    e_l = np.column_stack([np.cos(L[:, 2]), np.sin(L[:, 2])])
    e_f = np.column_stack([np.cos(F[:, 2]), np.sin(F[:, 2])])
    out = np.empty(L.shape[0])
    mod.backup_values(np.ascontiguousarray(L[:, :2]), e_l, np.ascontiguousarray(L[:, 3]),
                      np.ascontiguousarray(F[:, :2]), e_f, np.ascontiguousarray(F[:, 3]),
                      np.ones(L.shape[0], dtype=np.bool_), *args, out)  # fmt: skip
    return out[:, None]


def outputs(core, L, F, args):  # type: ignore[no-untyped-def]
    n = L.shape[0]
    h, tau, GL, GF = np.empty(n), np.empty(n), np.empty((n, 5)), np.empty((n, 5))
    core.backup_batch(L, F, *args, h, tau, GL, GF)
    return np.column_stack([h, tau, GL, GF])


def replay_h1_against_backup(path: Path, reps: int) -> dict:
    """This tree's ``filter_fleet`` on a recording's substeps, option on and off."""
    from bench.filter_old_new import drivers
    from bench.fused_parts import capture, traced

    calls, _ = capture(path, 0, None)
    calls = [c for c in calls if c[19] > 0]
    traces = [traced(c) for c in calls]
    vsub = sum(c[0].shape[0] * c[19] for c in calls)
    run_filter, _ = drivers(new_core)
    empty = np.zeros((0, 0))

    def fargs(c, t, h1):  # type: ignore[no-untyped-def]
        prm = c[20].copy()
        if h1:
            prm[new_core.F_BACKUP] = 0.0
        return (t["tXall"], t["tUall"], t["tPhiall"], t["twarm"], *c[6:10], prm, c[21], c[22],
                c[28], c[29], c[30])  # fmt: skip

    if not calls or calls[0][20][new_core.F_BACKUP] != 1.0:
        raise SystemExit(f"--replay {path}: expected a recording of a run with the option")
    cpu: dict[str, list[float]] = {"backup": [], "h1": []}
    for name in cpu:  # the driver compiles on its first call
        run_filter(*fargs(calls[0], traces[0], name == "h1"), empty)
    for r in range(reps):
        for name in list(cpu) if r % 2 == 0 else list(cpu)[::-1]:
            t0 = time.process_time()
            for c, t in zip(calls, traces, strict=True):
                run_filter(*fargs(c, t, name == "h1"), empty)
            cpu[name].append(time.process_time() - t0)
    us = {k: statistics.median(v) / vsub * 1e6 for k, v in cpu.items()}
    return {"vehicle_substeps": vsub, "backup_us": us["backup"], "h1_us": us["h1"],
            "backup_over_h1": us["backup"] / us["h1"]}  # fmt: skip


def timing_of(run: Path) -> dict:
    tm = json.loads((run / "report.json").read_text())["timing"]
    return {
        "rtf": tm.get("rtf"),
        "fleet_ms_p50": tm["fleet_ms_per_step"]["p50"],
        "fleet_ms_mean": tm["fleet_ms_per_step"]["mean"],
        "filter_us_p50": tm["qp_us_per_vehicle_substep"]["p50"],
        "filter_us_mean": tm["qp_us_per_vehicle_substep"]["mean"],
        "nr_us_p50": tm["nr_us_per_vehicle_substep"]["p50"],
    }


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--old", required=True, help="the other tree: a folder or a commit")
    ap.add_argument("--record", type=Path, help="a run folder with the option on")
    ap.add_argument("--pairs", type=int, default=20000, help="random pairs")
    ap.add_argument("--seed", type=int, default=18)
    ap.add_argument("--reps", type=int, default=7)
    ap.add_argument("--runs", type=Path, nargs=2, metavar=("NEW", "OLD"))
    ap.add_argument("--replay", type=Path, help="a bench/fleet_replay.py recording")
    args = ap.parse_args(argv)
    if args.reps < 1 or args.pairs < 1:
        ap.error(f"--reps {args.reps}, --pairs {args.pairs}: expected integers >= 1")
    if args.replay is not None and not args.replay.is_file():
        ap.error(f"--replay {args.replay}: expected a bench/fleet_replay.py recording (a file)")
    if args.record is not None and not (args.record / "record").is_dir():
        ap.error(f"--record {args.record}: expected a run folder with a record/ folder")
    load0 = os.getloadavg()
    params = FilterParams(crossing_barrier="backup")
    prm = params.vector()
    fargs = (prm[new_core.F_DMIN], prm[new_core.F_BRAKE], prm[new_core.F_BJERK],
             prm[new_core.F_AMIN])  # fmt: skip
    old_tree = baseline_tree(args.old)
    sets = {"random": random_pairs(args.pairs, args.seed)}
    meta: dict = {}
    if args.record is not None:
        L, F, meta = recorded_pairs(args.record, params)
        sets["recorded"] = (L, F)
    result: dict = {"old": str(old_tree), "load_start": load0, "sets": {}}
    differing = 0
    runners = {
        "filter": ({"old": load_core(old_tree), "new": new_core}, outputs),
        "planner": ({"old": load_planner_backup(old_tree), "new": new_planner}, planner_outputs),
    }
    for name, (L, F) in sets.items():
        for part, (codes, run) in runners.items():
            o = {c: run(m, L, F, fargs) for c, m in codes.items()}
            diff = int((o["old"].view(np.int64) != o["new"].view(np.int64)).any(axis=1).sum())
            differing += diff
            cpu: dict[str, list[float]] = {c: [] for c in codes}
            for r in range(args.reps):
                for c in list(codes) if r % 2 == 0 else list(codes)[::-1]:
                    t0 = time.process_time()
                    run(codes[c], L, F, fargs)
                    cpu[c].append(time.process_time() - t0)
            us = {c: statistics.median(v) / L.shape[0] * 1e6 for c, v in cpu.items()}
            result["sets"][f"{name}_{part}"] = {
                "pairs": int(L.shape[0]),
                "differing": diff,
                "old_us": us["old"],
                "new_us": us["new"],
                "new_over_old": us["new"] / us["old"],
                "old_us_reps": [x / L.shape[0] * 1e6 for x in cpu["old"]],
                "new_us_reps": [x / L.shape[0] * 1e6 for x in cpu["new"]],
            }
            print(
                f"{name} {part}: {L.shape[0]} pairs, {diff} differing in any bit; CPU us per "
                f"pair, median of {args.reps}: old {us['old']:.3f}  new {us['new']:.3f}  "
                f"new / old {us['new'] / us['old']:.3f}"
            )
    if meta:
        result["recorded"] = meta
        print(
            f"recorded pairs: {meta['ego_steps']} controlled vehicle-steps, "
            f"{meta['pairs_per_ego_step']:.3f} backup rows per vehicle-step"
        )
    if args.runs:
        result["runs"] = {k: timing_of(p) for k, p in zip(("new", "old"), args.runs, strict=True)}
        for k, tm in result["runs"].items():
            print(
                f"run {k}: RTF {tm['rtf']:.2f}, fleet step p50 / mean {tm['fleet_ms_p50']:.1f} / "
                f"{tm['fleet_ms_mean']:.1f} ms, filter per vehicle-substep p50 / mean "
                f"{tm['filter_us_p50']:.2f} / {tm['filter_us_mean']:.2f} us, NR p50 "
                f"{tm['nr_us_p50']:.2f} us"
            )
    if args.replay:
        result["replay"] = rp = replay_h1_against_backup(args.replay, args.reps)
        print(
            f"replay {args.replay}: filter_fleet CPU us per vehicle-substep, median of "
            f"{args.reps}: option {rp['backup_us']:.3f}  h1 {rp['h1_us']:.3f}  option / h1 "
            f"{rp['backup_over_h1']:.2f} ({rp['vehicle_substeps']} vehicle-substeps)"
        )
    result["load_end"] = os.getloadavg()
    print(f"load average: start {load0}, end {result['load_end']}")
    print(json.dumps(result))
    return 0 if differing == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
