"""The fleet's beside rows with another tree's pair enumeration against this tree's, in one
process, on the steps of a recorded run.

    python bench/fleet_replay.py DIR 100 /tmp/grid100.pkl
    python bench/pairs_old_new.py /tmp/grid100.pkl --old /path/to/tree [--vehicles 135:165]

``cosim/control/pair_kernel.py`` is self-contained (math, numpy, numba), so the other
tree's copy is loaded beside this one under its own name (from a copy of the file in a
scratch folder: its numba cache must not land in the other tree). On every selected
recorded step, :func:`cosim.control.relations.beside_rows` is called as the fleet calls
it (this tree's relation rule, the step's egos, snapshot, lanes, movements and sizes)
with the other tree's ``candidates`` and with this tree's, alternated per repeat: the
two tables compared bit for bit, main-thread CPU time per step (medians over the
repeats), of the whole ``beside_rows`` and of the enumeration alone. One relation rule
per code, warmed by one pass first, so both meet the lane keys' bounds already known.
"""

from __future__ import annotations

import argparse
import importlib.util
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

from bench.fleet_replay import load, make_replay_fleet  # noqa: E402
from cosim.control import pair_kernel as new_kernel  # noqa: E402
from cosim.control import relations  # noqa: E402


def load_kernel(tree: Path, scratch: Path):  # type: ignore[no-untyped-def]
    path = scratch / "pair_kernel_old.py"
    shutil.copy(tree / "cosim" / "control" / "pair_kernel.py", path)
    spec = importlib.util.spec_from_file_location("pair_kernel_old", path)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("--old", type=Path, required=True, help="the other tree (a folder)")
    ap.add_argument("--vehicles", help="LO:HI, only the steps with LO to HI vehicles")
    ap.add_argument("--reps", type=int, default=5)
    args = ap.parse_args(argv)
    lo, hi = 0, 1 << 30
    if args.vehicles:
        try:
            lo, hi = (int(x) for x in args.vehicles.split(":"))
        except ValueError:
            ap.error(f"--vehicles {args.vehicles!r}: expected LO:HI, two integers")
    print(f"load average at start: {os.getloadavg()}")
    rec = load(args.recording)
    steps = [s for s in rec.steps if lo <= len(s.ids) <= hi and s.world.lanes is not None]
    if not steps:
        raise SystemExit(f"{args.recording}: no step with {lo} to {hi} vehicles and lanes")
    scratch = Path(tempfile.mkdtemp(prefix="pairs_old_new_"))
    codes = {"old": load_kernel(args.old, scratch), "new": new_kernel}
    rules = {name: make_replay_fleet(rec, True).rule for name in codes}
    enumerate_of = {name: mod.candidates for name, mod in codes.items()}

    def call(name: str, s, timer: list[float]):  # type: ignore[no-untyped-def]
        candidates = enumerate_of[name]

        def timed(*a):  # type: ignore[no-untyped-def]
            t0 = time.thread_time()
            n = candidates(*a)
            timer[0] += time.thread_time() - t0
            return n

        relations.pair_kernel.candidates = timed
        try:
            w = s.world
            egos = [w.rows.get(i, -1) for i in s.ids]
            X = np.ascontiguousarray(w.X, dtype=np.float64)
            return relations.beside_rows(
                rules[name], egos, X, w.lanes, w.movements, w.sizes, offset=len(s.ids)
            )
        finally:
            relations.pair_kernel.candidates = enumerate_of["new"]

    differing = 0
    for s in steps:  # warm: the compiled code and the lane keys' bounds
        a = call("old", s, [0.0])
        b = call("new", s, [0.0])
        differing += int(
            a.shape != b.shape or not np.array_equal(a.view(np.int64), b.view(np.int64))
        )
    print(f"{len(steps)} steps; tables that differ in any bit: {differing}")
    whole: dict[str, list[float]] = {n: [] for n in codes}
    enum: dict[str, list[float]] = {n: [] for n in codes}
    for r in range(args.reps):
        for name in list(codes) if r % 2 == 0 else list(codes)[::-1]:
            timer = [0.0]
            t0 = time.thread_time()
            for s in steps:
                call(name, s, timer)
            whole[name].append(time.thread_time() - t0)
            enum[name].append(timer[0])
    n = len(steps)
    for label, d in (("beside_rows", whole), ("enumeration", enum)):
        o, w = (statistics.median(d[k]) / n * 1e3 for k in ("old", "new"))
        print(f"  {label:12s} old {o:7.3f}  new {w:7.3f} ms per step  new / old {w / o:5.3f}")
    print(f"load average at end: {os.getloadavg()}")
    shutil.rmtree(scratch, ignore_errors=True)
    return 0 if differing == 0 else 1


if __name__ == "__main__":
    raise SystemExit(main())
