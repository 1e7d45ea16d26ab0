"""The per-step messages' cost, old schema against new, replayed from a recorded run.

    python bench/wire_codec.py RUN_DIR --baseline COMMIT_OR_DIR [--repeat 5] [--json]

For every step of ``RUN_DIR``'s vehicle table with a controlled vehicle, each source
tree (the baseline, then this checkout; each in a process of its own with its tree on
``PYTHONPATH``, the trees alternating for ``--repeat`` rounds) does what its nodes do
with that step's messages, the world and one fleet's answer built from the record:

* ``world_out``: the sim's ``World`` from its arrays (as ``SimNode._world`` builds it in
  that tree's schema) and its encode;
* ``world_in``: a fleet's decode of it and its ``X`` / ``U`` as (M, 6) / (M, 2) arrays
  (``FleetNode.step``);
* ``done_out``: the fleet node's ``done_payload`` from the step's ``StepColumns``;
* ``done_in``: the sim's ``StateGate.admit`` of it (decode, checks, accepted states).

Printed: CPU microseconds per step of each part and their sum (the process's CPU time;
the fastest of 15 passes over the steps in each process, the least disturbed by other
jobs), medians over the rounds, each part's ratio new / baseline, and each round's sum
(their spread is the machine's noise). The same float64 values cross in both schemas,
so what differs is only the Python around them.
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

ROOT = Path(__file__).resolve().parent.parent
PARTS = ("world_out", "world_in", "done_out", "done_in")


def steps_of(run_dir: Path) -> list[dict]:
    """Per step with a controlled vehicle: the arrays the sim and a fleet hold."""
    import numpy as np

    from cosim.report.recorder import read_table

    v = read_table(run_dir, "vehicles").to_pydict()
    step = np.asarray(v["step"])
    order = np.argsort(step, kind="stable")
    bounds = np.flatnonzero(np.diff(step[order])) + 1
    out = []
    for rows in np.split(order, bounds):
        col = {name: [v[name][i] for i in rows] for name in v}
        ctrl = [i for i, c in enumerate(col["controlled"]) if c]
        if not ctrl:
            continue

        def arr(names, idx=None, col=col):  # type: ignore[no-untyped-def]
            a = np.array([col[c] for c in names], dtype=float).T
            return a if idx is None else a[idx]

        out.append(
            dict(
                k=int(col["step"][0]), t=float(col["t"][0]), ids=col["id"],
                X=arr(("x", "y", "psi", "vx", "vy", "omega")), U=arr(("a", "delta")),
                automated=np.array(col["automated"], dtype=bool),
                controlled=tuple(bool(c) for c in col["controlled"]),
                movement=tuple(col["movement"]), s=tuple(float(s) for s in col["s"]),
                lane=col["lane"], sizes=arr(("length", "width")),
                fleet_ids=tuple(col["id"][i] for i in ctrl),
                fX=arr(("x", "y", "psi", "vx", "vy", "omega"), ctrl),
                fU=arr(("a", "delta"), ctrl),
                udot=np.nan_to_num(arr(("jerk", "steer_rate"), ctrl)),
                revision=[max(int(col["plan_revision"][i]), 0) for i in ctrl],
                reference=arr(("x", "y"), ctrl),
                error=arr(("err_pos", "err_lat", "err_lon"), ctrl),
                counts=np.nan_to_num(
                    arr(("cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid"), ctrl)
                ).astype(np.int64),
                summary=arr(
                    ("cbf_intervention", "cbf_slack", "cbf_barrier", "cbf_distance"), ctrl
                ),
            )
        )  # fmt: skip
    return out


def profile(run_dir: Path, passes: int = 15) -> dict:
    """This process's tree (the first ``cosim`` on ``sys.path``): CPU us per step per part."""
    import numpy as np

    from cbf import FilterStatus
    from cosim.bus import messages as msg
    from cosim.bus.keys import Keys
    from cosim.bus.rejects import RejectCounter
    from cosim.control.fleet import N_STATUS_CODES, StepColumns
    from cosim.runtime.fleet_node import done_payload
    from cosim.runtime.gate import StateGate, StepAnswers

    keys = Keys("codec")
    fleet = "fleet-1"
    columns_kind = msg.SCHEMA >= 2
    steps = steps_of(run_dir)
    clock = time.process_time
    status = (FilterStatus.ACTIVE, FilterStatus.HOLD, FilterStatus.INFEASIBLE)
    status += (FilterStatus.INVALID_INPUT,)
    cols = []
    for s in steps:
        counts = np.zeros((N_STATUS_CODES, len(s["fleet_ids"])), dtype=np.int64)
        for j, code in enumerate(status):
            counts[code] = s["counts"][:, j]
        cols.append(
            StepColumns(
                s["fleet_ids"], s["fX"], s["fU"], s["udot"], s["revision"], s["reference"],
                s["error"], counts, np.ascontiguousarray(s["summary"].T), 3.0, 2.0,
            )
        )  # fmt: skip

    def world_of(s: dict):  # type: ignore[no-untyped-def]
        if columns_kind:  # SimNode._world, schema 2
            return msg.World(
                schema=msg.SCHEMA,
                run=keys.run,
                step=s["k"],
                t=s["t"],
                ids=s["ids"],
                automated=msg.pack(s["automated"], msg.FLAG),
                controlled=msg.pack(s["controlled"], msg.FLAG),
                X=msg.pack(s["X"]),
                U=msg.pack(s["U"]),
                movement=list(s["movement"]),
                s=msg.pack(s["s"]),
                joined=[],
                left=[],
                fallback=b"",
                lane=s["lane"],
                size=msg.pack(s["sizes"]),
            )
        return msg.World(  # SimNode._world, schema 1
            schema=msg.SCHEMA, run=keys.run, step=s["k"], t=s["t"], ids=s["ids"],
            automated=s["automated"].tolist(), controlled=list(s["controlled"]),
            X=s["X"].ravel().tolist(), U=s["U"].ravel().tolist(), movement=list(s["movement"]),
            s=list(s["s"]), joined=[], left=[], fallback=[], lane=s["lane"],
            size=s["sizes"].ravel().tolist(),
        )  # fmt: skip

    def world_arrays(w):  # type: ignore[no-untyped-def]
        if columns_kind:
            return msg.floats(w.X, msg.N_STATE), msg.floats(w.U, msg.N_INPUT)
        return np.asarray(w.X).reshape(-1, 6), np.asarray(w.U).reshape(-1, 2)

    best = dict.fromkeys(PARTS, float("inf"))
    for _ in range(passes):
        acc = dict.fromkeys(PARTS, 0.0)
        for s, c in zip(steps, cols, strict=True):
            t0 = clock()
            payload = msg.encode(world_of(s))
            t1 = clock()
            w = msg.decode(msg.World, payload)
            world_arrays(w)
            t2 = clock()
            done = done_payload(keys.run, s["k"], s["t"] + 0.1, fleet, c)
            t3 = clock()
            gate = StateGate(keys.run, keys.fleet_of, 1e3, 10.0, 0.1, RejectCounter("sim"))
            owners = dict.fromkeys(s["fleet_ids"], fleet)
            poses = {vid: x for vid, x in zip(s["fleet_ids"], s["fX"].tolist(), strict=True)}
            answers = StepAnswers(s["k"], owners, poses)
            t4 = clock()
            gate.admit([(keys.fleet_done(fleet), done)], answers)
            t5 = clock()
            assert len(answers.states) == len(owners), (s["k"], gate.rejected.as_dict())
            acc["world_out"] += t1 - t0
            acc["world_in"] += t2 - t1
            acc["done_out"] += t3 - t2
            acc["done_in"] += t5 - t4
        for part in PARTS:
            best[part] = min(best[part], acc[part] / len(steps) * 1e6)
    return {"us": best, "steps": len(steps), "schema": msg.SCHEMA}


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("run_dir", nargs="?", type=Path)
    p.add_argument("--baseline", help="commit or folder (bench/source_tree.py)")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--json", action="store_true")
    p.add_argument("--profile", type=Path, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.profile:
        print(json.dumps(profile(args.profile)))
        return 0
    if args.run_dir is None or args.baseline is None:
        p.error("RUN_DIR and --baseline are required")
    sys.path.insert(0, str(ROOT / "bench"))
    from source_tree import baseline_tree

    trees = {"baseline": baseline_tree(args.baseline), "new": ROOT}
    load0 = os.getloadavg()
    got: dict[str, list[dict]] = {name: [] for name in trees}
    for _ in range(args.repeat):
        for name, tree in trees.items():
            env = {**os.environ, "PYTHONPATH": str(tree)}
            out = subprocess.run(
                [sys.executable, str(ROOT / "bench" / "wire_codec.py"), "--profile",
                 str(args.run_dir)],
                env=env, cwd=tree, capture_output=True, text=True, check=True,
            )  # fmt: skip
            got[name].append(json.loads(out.stdout.strip().splitlines()[-1]))
    load1 = os.getloadavg()
    med = {
        name: {part: statistics.median(r["us"][part] for r in rs) for part in PARTS}
        for name, rs in got.items()
    }
    for name in trees:
        med[name]["total"] = sum(med[name][part] for part in PARTS)
    steps = got["new"][0]["steps"]
    print(f"{args.run_dir}: {steps} steps with controlled vehicles; CPU us per step, medians "
          f"of {args.repeat} rounds; load {load0[0]:.1f} -> {load1[0]:.1f}")  # fmt: skip
    print(f"{'part':<10} {'baseline':>10} {'new':>10} {'new/base':>9}")
    for part in (*PARTS, "total"):
        b, n = med["baseline"][part], med["new"][part]
        print(f"{part:<10} {b:>10.1f} {n:>10.1f} {n / b:>9.2f}")
    for name in trees:
        totals = ", ".join(f"{sum(r['us'].values()):.1f}" for r in got[name])
        print(f"{name} total per round: {totals}")
    if args.json:
        print(json.dumps({"us": med, "steps": steps, "load": [load0[0], load1[0]],
                          "schema": {k: v[0]["schema"] for k, v in got.items()}}))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
