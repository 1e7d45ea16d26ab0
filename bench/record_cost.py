"""The sim node's record and safety monitor per step, replayed from a recorded run.

    python bench/record_cost.py RUN_DIR --tree BEFORE --tree AFTER [--repeat 5]

Replays every step of ``RUN_DIR``'s vehicle table through each source tree's own
``SimNode._record`` (the step's columns, with the fleets' reports of the step before
as :class:`~cosim.bus.messages.VehicleState` messages, or as the sim's state rows of
:data:`cosim.bus.codecs.STATE_COLUMNS` in a tree that has them), ``Recorder.vehicles`` and
``Recorder.step`` (Parquet parts every 600 steps, and the last one at the end) and
``SimNode._monitor`` (spacing and footprints), in a process of its own per tree and
round, the trees one after the other for ``--repeat`` rounds. Printed: CPU
microseconds per step of each part (the process's CPU time, less sensitive than wall
time to the other jobs of a shared machine; the fastest of three passes over the
steps in each process), medians over the rounds, the ratio of each tree to the first,
and whether the trees wrote the same vehicle table.

``--alternate`` (with two trees) also replays both in this one process, the first
tree's ``cosim/runtime/sim_node.py``, ``cosim/runtime/monitor.py`` and
``cosim/report/recorder.py`` loaded beside this tree's under other module names, the
trees alternating pass by pass (``--repeat`` passes each): the machine's load then
falls on both alike. Printed: the fastest pass of each.
"""

from __future__ import annotations

import argparse
import inspect
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from types import SimpleNamespace

ROOT = Path(os.environ.get("RECORD_COST_TREE") or Path(__file__).resolve().parent.parent)
sys.path.insert(0, str(ROOT))

import numpy as np  # noqa: E402
from record_equal import table_diffs  # noqa: E402

from cosim.bus import messages as msg  # noqa: E402

try:  # a tree of schema 2 (binary columns): the sim's state rows
    from cosim.bus.codecs import STATE_COLUMNS  # type: ignore[attr-defined,unused-ignore]
except ImportError:
    STATE_COLUMNS = None  # type: ignore[assignment,unused-ignore]
from cosim.report.recorder import Recorder, read_table  # noqa: E402
from cosim.runtime.monitor import SafetyMonitor  # noqa: E402
from cosim.runtime.sim_node import SimNode, Tracked  # noqa: E402

D_MIN_M = 5.0


def steps_of(run_dir: Path) -> list[dict]:
    """Per step: what ``_record`` and ``_monitor`` are called with."""
    v = read_table(run_dir, "vehicles").to_pydict()
    step = np.asarray(v["step"])
    bounds = np.flatnonzero(np.diff(step)) + 1
    out = []
    for rows in np.split(np.arange(step.size), bounds):
        col = {name: [v[name][i] for i in rows] for name in v}
        k, t = int(col["step"][0]), float(col["t"][0])
        ids = col["id"]
        X = np.array([col[c] for c in ("x", "y", "psi", "vx", "vy", "omega")], dtype=float).T
        U = np.array([col["a"], col["delta"]], dtype=float).T
        previous = {}
        for i, vid in enumerate(ids):
            known = (col["jerk"][i], col["steer_rate"][i], col["ref_x"][i], col["ref_y"][i])
            if not np.isfinite(known).all():  # no report with this row
                continue
            if STATE_COLUMNS is not None:  # schema 2: the sim keeps one float row per state
                row = {c: col[c][i] for c in STATE_COLUMNS if c in col}
                previous[vid] = np.array(
                    [row.get(c, math.nan) for c in STATE_COLUMNS[:-1]] + [max(k - 1, 0)]
                )
                continue
            previous[vid] = msg.VehicleState(
                schema=msg.SCHEMA, run="replay", step=max(k - 1, 0), t=t, id=vid,
                fleet=col["fleet"][i], X=X[i].tolist(), U=U[i].tolist(),
                udot=[col["jerk"][i], col["steer_rate"][i]],
                plan_revision=col["plan_revision"][i],
                reference=[col["ref_x"][i], col["ref_y"][i]],
                error=[col["err_pos"][i], col["err_lat"][i], col["err_lon"][i]],
                filter=msg.FilterStats(
                    active=col["cbf_active"][i], hold=col["cbf_hold"][i],
                    infeasible=col["cbf_infeasible"][i], invalid=col["cbf_invalid"][i],
                    intervention=col["cbf_intervention"][i], slack=col["cbf_slack"][i],
                    barrier=col["cbf_barrier"][i], distance=col["cbf_distance"][i],
                ),
                nr_us=col["nr_us"][i], qp_us=col["qp_us"][i],
            )  # fmt: skip
        changes = SimpleNamespace(
            controlled=tuple(col["controlled"]), movement=tuple(col["movement"]), s=tuple(col["s"])
        )
        tracked = {
            vid: Tracked(vid, col["automated"][i], col["length"][i], col["width"][i], ())
            for i, vid in enumerate(ids)
        }
        for i, vid in enumerate(ids):
            tracked[vid].fleet = col["fleet"][i]
        out.append(
            dict(k=k, t=t, ids=ids, X=X, U=U, automated=np.array(col["automated"], dtype=bool),
                 changes=changes, previous=previous, lane=col["lane"], tracked=tracked,
                 sizes=np.array([col["length"], col["width"]], dtype=float).T.reshape(-1, 2))
        )  # fmt: skip
    return out


def replay(run_dir: Path, out: Path, passes: int = 3) -> dict:
    """The fastest of ``passes`` replays of every step (each into a fresh recorder; the
    last one's record stays in ``out``): the least disturbed by other jobs."""
    steps = steps_of(run_dir)
    best = [one_pass(steps, out / f"pass-{i}") for i in range(passes)]
    return {
        "record_us": min(b["record_us"] for b in best),
        "monitor_us": min(b["monitor_us"] for b in best),
        "steps": len(steps),
    }


def one_pass(steps: list[dict], out: Path) -> dict:
    recorder = Recorder(out)
    node = SimpleNamespace(vehicles={}, recorder=recorder, monitor=SafetyMonitor(D_MIN_M))
    record_s = monitor_s = 0.0
    clock = time.process_time
    for s in steps:
        node.vehicles = s["tracked"]
        k, t = s["k"], s["t"]
        c0 = clock()
        extra = ()  # a tree whose _record also takes the step's Tracked rows and sizes
        if "sizes" in inspect.signature(SimNode._record).parameters:
            extra = ([s["tracked"][vid] for vid in s["ids"]], s["sizes"])
        rows = SimNode._record(
            node, k, t, s["ids"], s["X"], s["U"], s["automated"], s["changes"], s["previous"],
            *extra,
        )  # type: ignore[arg-type]  # fmt: skip
        if isinstance(rows, tuple):  # a tree with Recorder.vehicle_rows: (numbers, strings)
            rows[1]["lane"] = s["lane"]
        else:  # a tree whose _record gives the columns
            rows["lane"] = s["lane"]
        c1 = clock()
        SimNode._monitor(node, k, t, s["ids"], s["X"], s["automated"], *extra[1:])  # type: ignore[arg-type]
        c2 = clock()
        if isinstance(rows, tuple):
            recorder.vehicle_rows(*rows)
        else:
            recorder.vehicles(rows)
        recorder.step({"step": k, "t": t, "wall_ms": 0.0, "sumo_ms": 0.0, "wait_ms": 0.0,
                       "vehicles": len(s["ids"]), "controlled": 0, "min_distance": 0.0,
                       "min_pair": "", "overlaps": 0})  # fmt: skip
        c3 = clock()
        record_s += (c1 - c0) + (c3 - c2)
        monitor_s += c2 - c1
    c0 = clock()
    recorder.close()
    record_s += clock() - c0
    n = len(steps)
    return {"record_us": 1e6 * record_s / n, "monitor_us": 1e6 * monitor_s / n}


def load_as(name: str, path: Path):
    """``path`` as module ``name`` (its imports of ``cosim`` resolve to this tree's)."""
    import importlib.util

    spec = importlib.util.spec_from_file_location(name, path)
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


def alternate(run_dir: Path, first: Path, passes: int, out: Path) -> None:
    """Both trees in this process, pass by pass (module docstring)."""
    global SimNode, Recorder, SafetyMonitor
    mine = (SimNode, Recorder, SafetyMonitor)
    old_sim = load_as("first_sim_node", first / "cosim/runtime/sim_node.py")
    old_rec = load_as("first_recorder", first / "cosim/report/recorder.py")
    old_mon = load_as("first_monitor", first / "cosim/runtime/monitor.py")
    theirs = (old_sim.SimNode, old_rec.Recorder, old_mon.SafetyMonitor)
    steps = steps_of(run_dir)
    best: dict[str, list[dict]] = {"first": [], "this": []}
    for i in range(passes):
        for label, (sim, rec, mon) in (("first", theirs), ("this", mine)):
            SimNode, Recorder, SafetyMonitor = sim, rec, mon
            best[label].append(one_pass(steps, out / f"alt-{label}-{i}"))
    SimNode, Recorder, SafetyMonitor = mine
    print(f"in one process, alternating, {passes} passes each (fastest), CPU us per step:")
    for key in ("record_us", "monitor_us"):
        a = min(x[key] for x in best["first"])
        b = min(x[key] for x in best["this"])
        print(f"  {key[:-3]}: {first.name} {a:.1f}, this tree {b:.1f}, ratio {b / a:.2f}")


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run_dir", type=Path)
    p.add_argument("--tree", action="append", type=Path, help="source tree (repeatable)")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--inner", type=Path, help=argparse.SUPPRESS)
    p.add_argument("--alternate", action="store_true", help="also both trees in one process")
    args = p.parse_args()
    if args.inner:
        print(json.dumps(replay(args.run_dir.resolve(), args.inner)))
        return 0
    trees = [t.resolve() for t in (args.tree or [ROOT])]
    base = Path(tempfile.mkdtemp(prefix="record_cost_"))
    load0 = os.getloadavg()[0]
    res: dict[Path, list[dict]] = {t: [] for t in trees}
    for r in range(args.repeat):
        for i, tree in enumerate(trees):
            env = {**os.environ, "RECORD_COST_TREE": str(tree), "PYTHONPATH": str(tree)}
            cmd = [sys.executable, __file__, str(args.run_dir.resolve()), "--inner",
                   str(base / f"r{r}-t{i}")]  # fmt: skip
            done = subprocess.run(
                cmd, check=False, cwd=tree, env=env, capture_output=True, text=True
            )
            if done.returncode != 0:
                raise SystemExit(f"{tree}: the replay failed:\n{done.stderr[-2000:]}")
            res[tree].append(json.loads(done.stdout.strip().splitlines()[-1]))
    load1 = os.getloadavg()[0]
    same = not any(
        table_diffs(base / "r0-t0" / "pass-0", base / f"r0-t{i}" / "pass-0", "vehicles")
        for i in range(len(trees))
    )  # every value, NaN equal to NaN (bench/record_equal.py)
    print(
        f"{args.run_dir}: {res[trees[0]][0]['steps']} steps, {args.repeat} rounds, load average "
        f"{load0:.1f} -> {load1:.1f}; CPU us per step, median over rounds (rounds)"
    )
    print("| part | " + " | ".join(t.name for t in trees) + " | ratio to the first |")
    print("|---|" + "---|" * len(trees) + "---|")
    for part, key in (("record (`_record`, `Recorder.vehicles`, `.step`, `.close`)",
                       "record_us"), ("safety monitor (`_monitor`)", "monitor_us")):  # fmt: skip
        meds = [statistics.median(x[key] for x in res[t]) for t in trees]
        cells = [
            f"{m:.1f} ({', '.join(f'{x[key]:.0f}' for x in res[t])})"
            for m, t in zip(meds, trees, strict=True)
        ]
        ratio = ", ".join(f"{m / meds[0]:.2f}" for m in meds[1:])
        print(f"| {part} | " + " | ".join(cells) + f" | {ratio} |")
    print(f"vehicle tables written by the trees: {'identical' if same else 'DIFFERENT'}")
    if args.alternate and len(trees) == 2:
        alternate(args.run_dir.resolve(), trees[0], args.repeat, base)
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
