"""The fleet filter's compiled call, another tree's against this tree's, in one process.

    python bench/filter_old_new.py /tmp/dense150.pkl --old /path/to/tree [--reps 5]
    python bench/filter_old_new.py /tmp/grid100.pkl --old /path/to/tree --vehicles 135:165

The filter's code is one self-contained file (``cbf/_kernel_core.py``: it imports only
math, numpy and numba), so the other tree's copy is loaded beside this one under its own
module name, and both ``filter_fleet`` (rows, QPs, statuses, fallback) and
``assemble_rows`` (the rows alone) are run on the same inputs: every substep of every
fused call of the recording (``bench/fused_parts.py``'s capture and trace), the two
codes alternated within each repeat, CPU time per vehicle-substep, medians over the
repeats. Every output of the two ``filter_fleet`` calls (rates, corrections, slack,
statuses, rows' neighbours, distances, barriers, warm starts, dropped counts) is
compared bit for bit on every substep first.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import resource
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from numba import njit

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.fused_parts import capture, traced  # noqa: E402
from cbf import _kernel_core as new_core  # noqa: E402


def load_core(tree: Path):  # type: ignore[no-untyped-def]
    """The other tree's filter code, loaded from a copy in a fresh folder: numba caches a
    module loaded this way beside its file under a name it cannot import again, so a
    second run from the same file failed to load its own cache."""
    path = Path(tempfile.mkdtemp(prefix="filter_old_new_")) / "cbf_kernel_core_old.py"
    shutil.copy(tree / "cbf" / "_kernel_core.py", path)
    spec = importlib.util.spec_from_file_location("cbf_kernel_core_old", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def with_crossing(core):  # type: ignore[no-untyped-def]
    """``filter_fleet`` and ``assemble_rows`` of ``core`` taking the crossing table
    (``crossing, related`` after ``beside``): a tree from before it had none, so its
    calls drop the two (the same rows where ``related`` is False)."""
    if "crossing" in core.assemble_rows.py_func.__code__.co_varnames:
        return core.filter_fleet, core.assemble_rows
    old_filter, old_rows = core.filter_fleet, core.assemble_rows

    @njit(cache=False)
    def filter_fleet(X, U, Phi, coop, ident, nbok, ctrl, prm, sw, warm, udot, V, slack, active,
                     status, nbr, dist, H1, H2, dropped, beside, crossing, related):  # fmt: skip
        return old_filter(X, U, Phi, coop, ident, nbok, ctrl, prm, sw, warm, udot, V, slack,
                          active, status, nbr, dist, H1, H2, dropped, beside)  # fmt: skip

    @njit(cache=False)
    def assemble_rows(X, U, Udot, coop, ident, nbok, valid, ctrl, prm, G, b, nbr, dist, H1, H2,
                      lo, hi, hold, beside, crossing, related):  # fmt: skip
        return old_rows(X, U, Udot, coop, ident, nbok, valid, ctrl, prm, G, b, nbr, dist, H1,
                        H2, lo, hi, hold, beside)  # fmt: skip

    return filter_fleet, assemble_rows


def drivers(core):  # type: ignore[no-untyped-def]
    """Compiled loops over a call's substeps, bound to one module's functions."""
    finite_rows = core.finite_rows
    filter_fleet, assemble_rows = with_crossing(core)

    @njit(cache=False)
    def run_filter(tXall, tUall, tPhiall, twarm, automated, identity, neighbour, controlled,
                   prm, sw, K, beside, crossing, related, outs):  # fmt: skip
        n_sub = tXall.shape[0]
        N = controlled.shape[0]
        warm = np.empty((N, 2), dtype=np.int64)
        udot, V, slack = np.empty((N, 2)), np.empty((N, 2)), np.empty(N)
        active = np.empty((N, K + 4), dtype=np.bool_)
        status = np.empty(N, dtype=np.int8)
        nbr = np.empty((N, K), dtype=np.int64)
        dist, H1, H2 = np.empty((N, K)), np.empty((N, K)), np.empty((N, K))
        dropped = np.empty(N, dtype=np.int64)
        for j in range(n_sub):
            warm[:, :] = twarm[j]
            filter_fleet(tXall[j], tUall[j], tPhiall[j], automated, identity, neighbour,
                         controlled, prm, sw, warm, udot, V, slack, active, status, nbr, dist,
                         H1, H2, dropped, beside, crossing, related)  # fmt: skip
            if outs.shape[0] > 0:
                c = 0
                for arr in (udot.ravel(), V.ravel(), slack, dist.ravel(), H1.ravel(),
                            H2.ravel()):  # fmt: skip
                    for x in arr:
                        outs[j, c] = x
                        c += 1
                for x in status:
                    outs[j, c] = float(x)
                    c += 1
                for arr2 in (nbr.ravel(), warm.ravel(), dropped):
                    for x in arr2:
                        outs[j, c] = float(x)
                        c += 1
                for x in active.ravel():
                    outs[j, c] = 1.0 if x else 0.0
                    c += 1

    @njit(cache=False)
    def run_rows(tXall, tUall, tPhiall, automated, identity, neighbour, controlled, prm, K,
                 beside, crossing, related):  # fmt: skip
        n_sub, M = tXall.shape[0], tXall.shape[1]
        N = controlled.shape[0]
        valid = np.empty(M, dtype=np.bool_)
        G, b = np.empty((N, K, 2)), np.empty((N, K))
        lo, hi = np.empty((N, 2)), np.empty((N, 2))
        hold = np.empty(N, dtype=np.bool_)
        nbr = np.empty((N, K), dtype=np.int64)
        dist, H1, H2 = np.empty((N, K)), np.empty((N, K)), np.empty((N, K))
        acc = 0.0
        for j in range(n_sub):
            finite_rows(tXall[j], tUall[j], tPhiall[j], valid)
            assemble_rows(tXall[j], tUall[j], tPhiall[j], automated, identity, neighbour, valid,
                          controlled, prm, G, b, nbr, dist, H1, H2, lo, hi, hold,
                          beside, crossing, related)  # fmt: skip
            acc += b[0, 0]
        return acc

    return run_filter, run_rows


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("--old", type=Path, required=True, help="the other tree (a folder)")
    ap.add_argument("--steps", type=int, default=0)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--vehicles", help="LO:HI, only the steps with LO to HI vehicles in the fleet")
    args = ap.parse_args(argv)
    vehicles = None
    if args.vehicles:
        try:
            lo, hi = (int(x) for x in args.vehicles.split(":"))
        except ValueError:
            ap.error(f"--vehicles {args.vehicles!r}: expected LO:HI, two integers")
        vehicles = (lo, hi)
    print(f"load average at start: {os.getloadavg()}")
    calls, meta = capture(args.recording, args.steps, vehicles)
    calls = [c for c in calls if c[19] > 0]
    traces = [traced(c) for c in calls]
    vsub = sum(c[0].shape[0] * c[19] for c in calls)
    codes = {"old": drivers(load_core(args.old)), "new": drivers(new_core)}

    def filter_args(c, t):  # type: ignore[no-untyped-def]
        return (t["tXall"], t["tUall"], t["tPhiall"], t["twarm"], *c[6:10], c[20], c[21],
                c[22], c[28], c[29], c[30])  # fmt: skip

    def rows_args(c, t):  # type: ignore[no-untyped-def]
        return (t["tXall"], t["tUall"], t["tPhiall"], *c[6:10], c[20], c[22], c[28], c[29], c[30])

    differing = 0
    for c, t in zip(calls, traces, strict=True):
        N, K, n_sub = c[0].shape[0], c[22], c[19]
        width = N * (2 + 2 + 1 + 3 * K) + N * (1 + K + 2 + 1) + N * (K + 4)
        outs = {}
        for name, (run_filter, _) in codes.items():
            o = np.zeros((n_sub, width))
            run_filter(*filter_args(c, t), o)
            outs[name] = o
        differing += int(
            (outs["old"].view(np.int64) != outs["new"].view(np.int64)).any(axis=1).sum()
        )
    print(f"substeps whose filter outputs differ in any bit: {differing}")
    empty = np.zeros((0, 0))
    samples: dict[str, list[float]] = {f"{n}_{p}": [] for n in codes for p in ("filter", "rows")}
    faults: dict[str, list[int]] = {n: [] for n in codes}  # minor page faults, filter_fleet
    for r in range(args.reps):
        for name in list(codes) if r % 2 == 0 else list(codes)[::-1]:
            run_filter, run_rows = codes[name]
            f0 = resource.getrusage(resource.RUSAGE_SELF).ru_minflt
            t0 = time.process_time()
            for c, t in zip(calls, traces, strict=True):
                run_filter(*filter_args(c, t), empty)
            samples[f"{name}_filter"].append(time.process_time() - t0)
            faults[name].append(resource.getrusage(resource.RUSAGE_SELF).ru_minflt - f0)
            t0 = time.process_time()
            for c, t in zip(calls, traces, strict=True):
                run_rows(*rows_args(c, t))
            samples[f"{name}_rows"].append(time.process_time() - t0)
    us = {k: statistics.median(v) / vsub * 1e6 for k, v in samples.items()}
    print(
        f"{len(calls)} fused calls of {meta['seconds']:g} s of {meta['scenario']}, {vsub} "
        f"vehicle-substeps; CPU us per vehicle-substep, median of {args.reps} repeats "
        f"(old = {args.old}):"
    )
    for part in ("rows", "filter"):
        o, n = us[f"old_{part}"], us[f"new_{part}"]
        print(f"  {part:8s} old {o:7.3f}  new {n:7.3f}  new / old {n / o:5.3f}")
    n_sub = sum(c[19] for c in calls)
    print(
        "  minor page faults per substep in filter_fleet (median): "
        + ", ".join(f"{n} {statistics.median(v) / n_sub:.1f}" for n, v in faults.items())
    )
    qo = us["old_filter"] - us["old_rows"]
    qn = us["new_filter"] - us["new_rows"]
    print(f"  QP etc.  old {qo:7.3f}  new {qn:7.3f}  new / old {qn / qo:5.3f}")
    print(f"load average at end: {os.getloadavg()}")
    return 0 if differing == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
