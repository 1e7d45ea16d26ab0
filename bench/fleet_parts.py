"""Where a fleet's step goes, by part, on steps replayed from a recorded run.

    python bench/fleet_replay.py four_way_dense 150 /tmp/dense150.pkl
    python bench/fleet_parts.py /tmp/dense150.pkl [--baseline DIR|COMMIT] [--repeats 3]
    python bench/fleet_parts.py /tmp/dense150.pkl --side-by-side [--passes 3]

Each recorded step (``bench/fleet_replay.py``: states, plans, snapshot with lanes,
movements and sizes, warm starts) is put back into a fleet of the recording's scenario
(tracker, filter and relation rule) and stepped, with the parts of the step timed by
wrapping the functions that do them (the process's CPU time around each call,
``time.process_time``, or with ``--clock wall`` ``time.perf_counter``; the wrappers add
about a microsecond per call):

* ``references``: the plans evaluated at the substeps (``Fleet._references_and_arc_lengths``);
* ``rest_heading``: path headings of references at rest (``Fleet._rest_heading``);
* ``hold_ahead``: :func:`cosim.control.fleet.hold_reference_ahead`;
* ``pair_rows``: the relation rule's beside table (``beside_rows`` as the fleet calls it),
  and inside it ``relate`` (the pairs related exactly: on a tree with
  ``relations._exact_beside`` that one compiled call, the pairs' paths ahead included;
  before it each pair's ``relate`` in Python, the paths not counted), ``lane_offsets``;
* ``compiled``: the fused step's compiled call (every substep's NR, filter, plant);
* ``error``: the tracking error (:func:`cosim.control.fleet.tracking_error`);
* ``other``: the rest of ``Fleet.step`` (sorting ids, stacking states into arrays, the
  filter's row data, warm starts, one record per vehicle);
* ``messages``: the fleet node's boundary after the step: one ``VehicleState`` per vehicle
  (:func:`cosim.runtime.fleet_node.state_message`, or the node's own bulk builder where
  the tree has one) and the encoded ``FleetDone``.

Per part: microseconds per SUMO step (median over the steps and mean), and the least-squares
slope over the steps with 10-40 vehicles in microseconds per vehicle (the part's marginal
cost). With ``--baseline`` the same recording is profiled by the other tree in its own
process (same ``.venv``), both processes at the same time in each repeat so that both see
the same load (``--one-by-one``: one after the other, alternating which goes first; on
the shared machine the processes' speeds then differ by 20-30 % in code neither tree
changed); medians over the repeats of each process's figures. ``--json``: the last line
is one JSON object.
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
PARTS = (
    "references",
    "rest_heading",
    "hold_ahead",
    "pair_rows",
    "relate",
    "lane_offsets",
    "compiled",
    "error",
    "other",
    "messages",
)
RANGE = (10, 40)  # vehicles over which the marginal cost is fitted
# the process's CPU time by default: on the shared machine wall time mostly measures the
# wait for a core
CLOCKS = {"cpu": time.process_time, "wall": time.perf_counter}


def one_by_one(run: str, step: int, t: float, fleet: str, states: list):  # type: ignore[no-untyped-def]
    """A FleetDone of per-vehicle states in the imported tree's schema (2: binary rows)."""
    from cosim.bus import messages as msg

    try:
        from cosim.bus.codecs import done_of_states  # type: ignore[attr-defined,unused-ignore]
    except ImportError:  # schema 1: a list of VehicleState
        return msg.FleetDone(schema=msg.SCHEMA, run=run, step=step, t=t, fleet=fleet, states=states)
    return done_of_states(run, step, t, fleet, states)


def profile(path: Path, passes: int, clock_name: str = "cpu") -> dict:
    """The per-part figures of this process's tree on the recording ``path``."""
    clock = CLOCKS[clock_name]
    import importlib.util

    import numpy as np

    # the tree on sys.path first (PYTHONPATH): import its modules before fleet_replay,
    # which puts this file's tree on sys.path
    from cosim.bus import messages as msg
    from cosim.control import fleet as fleet_mod
    from cosim.control import relations
    from cosim.runtime import fleet_node, launcher  # noqa: F401
    from cosim.scenario import loader  # noqa: F401

    spec = importlib.util.spec_from_file_location(
        "fleet_replay", ROOT / "bench" / "fleet_replay.py"
    )
    assert spec is not None and spec.loader is not None
    replay = importlib.util.module_from_spec(spec)
    sys.modules["fleet_replay"] = replay  # its dataclasses look their module up
    spec.loader.exec_module(replay)
    fleet_at, load, make_replay_fleet = replay.fleet_at, replay.load, replay.make_replay_fleet

    acc = dict.fromkeys(PARTS, 0.0)

    def timed(name: str, fn):
        def wrapper(*args, **kwargs):
            t0 = clock()
            try:
                return fn(*args, **kwargs)
            finally:
                acc[name] += clock() - t0

        return wrapper

    fleet_mod.hold_reference_ahead = timed("hold_ahead", fleet_mod.hold_reference_ahead)
    fleet_mod.tracking_error = timed("error", fleet_mod.tracking_error)
    fleet_mod.beside_rows = timed("pair_rows", fleet_mod.beside_rows)
    if hasattr(relations, "_exact_beside"):  # one compiled call, paths ahead included
        relations._exact_beside = timed("relate", relations._exact_beside)
    else:
        relations.relate = timed("relate", relations.relate)
    relations._lane_offsets = timed("lane_offsets", relations._lane_offsets)
    fused = fleet_mod.fused_substeps
    fleet_mod.fused_substeps = lambda: timed("compiled", fused())
    F = fleet_mod.Fleet
    F._references_and_arc_lengths = timed("references", F._references_and_arc_lengths)
    F._rest_heading = timed("rest_heading", F._rest_heading)

    rec = load(path)
    f = make_replay_fleet(rec, True)
    plans: dict = {}
    bulk = getattr(fleet_node, "done_message", None)  # a tree with a bulk builder uses it
    nested = ("relate", "lane_offsets")  # inside pair_rows

    def one(k: int) -> tuple[int, float, dict[str, float]]:
        s = rec.steps[k]
        fleet_at(f, rec, k, plans)
        for key in acc:
            acc[key] = 0.0
        t0 = clock()
        if bulk is not None:
            result = f.step_columns(s.t0, s.world)
            t1 = clock()
            done = bulk("run", k, s.t0 + 0.1, "fleet", result)
        else:
            out = f.step(s.t0, s.world)
            t1 = clock()
            states = [fleet_node.state_message("run", k, s.t0 + 0.1, "fleet", v) for v in out]
            done = one_by_one("run", k, s.t0 + 0.1, "fleet", states)
        msg.encode(done)
        t2 = clock()
        parts = dict(acc)
        parts["messages"] = t2 - t1
        measured = [name for name in PARTS if name not in (*nested, "other", "messages")]
        parts["other"] = (t1 - t0) - sum(parts[name] for name in measured)
        return len(s.ids), t2 - t0, parts

    for k in range(min(5, len(rec.steps))):  # untimed: every kernel loaded
        one(k)
    samples: list[tuple[int, float, dict[str, float]]] = []
    for _ in range(passes):
        samples.extend(one(k) for k in range(len(rec.steps)))
    n = np.array([s[0] for s in samples], dtype=float)
    total = np.array([s[1] for s in samples])
    in_range = (n >= RANGE[0]) & (n <= RANGE[1])

    def figures(x: np.ndarray) -> dict[str, float]:
        slope = float(np.polyfit(n[in_range], x[in_range], 1)[0]) if in_range.sum() > 2 else None
        return {
            "median_us": float(np.median(x)) * 1e6,
            "mean_us": float(np.mean(x)) * 1e6,
            "slope_us_per_vehicle": None if slope is None else slope * 1e6,
        }

    out = {name: figures(np.array([s[2][name] for s in samples])) for name in PARTS}
    out["total"] = figures(total)
    return {
        "parts": out,
        "steps": len(rec.steps),
        "mean_vehicles": float(n.mean()),
        "steps_in_range": int(in_range.sum()) // passes,
        "scenario": rec.scenario,
        "seconds": rec.seconds,
    }


def side_by_side(path: Path, passes: int) -> dict:
    """The two parts this tree changed, old and new code in this process on each recorded
    step, alternating which goes first (CPU time): the beside table
    (``beside_rows_python`` against the compiled ``beside_rows``, each with its own rule
    and caches, warm from the steps before as in a run) and the fleet node's answer (one
    ``state_message`` per ``VehicleStep`` against ``done_message`` from the columns).
    Per part and code: median us per step and the slope over 10-40 vehicles."""
    import numpy as np

    sys.path.insert(0, str(ROOT))
    from bench.fleet_replay import fleet_at, load, make_replay_fleet
    from cosim.bus import messages as msg
    from cosim.control import relations
    from cosim.runtime.fleet_node import done_message, state_message

    rec = load(path)
    f = make_replay_fleet(rec, True)
    assert f.rule is not None
    plans: dict = {}
    r = f.rule

    def fresh() -> relations.PairRule:
        return relations.PairRule(r.lanes, r.params, r.margin, r.braking_decel, r.barrier_offset)

    def old_message(c) -> bytes:  # type: ignore[no-untyped-def]
        states = [state_message("run", 0, 0.1, "f", v) for v in c.records()]
        return msg.encode(one_by_one("run", 0, 0.1, "f", states))

    def new_message(c) -> bytes:  # type: ignore[no-untyped-def]
        return msg.encode(done_message("run", 0, 0.1, "f", c))

    times: dict[str, list[float]] = {k: [] for k in ("rows_python", "rows_compiled", "msg_old",
                                                      "msg_new")}  # fmt: skip
    n: list[int] = []
    for _ in range(passes):
        rules = {"rows_python": fresh(), "rows_compiled": fresh()}
        for k, s in enumerate(rec.steps):
            w = s.world
            egos = [w.rows.get(i, -1) for i in s.ids]
            args = (egos, w.X, w.lanes, w.movements, w.sizes, len(s.ids))
            cols = fleet_at(f, rec, k, plans).step_columns(s.t0, w)
            calls = [
                ("rows_python", relations.beside_rows_python, (rules["rows_python"], *args)),
                ("rows_compiled", relations.beside_rows, (rules["rows_compiled"], *args)),
                ("msg_old", old_message, (cols,)),
                ("msg_new", new_message, (cols,)),
            ]
            for first, second in ((calls[0], calls[1]), (calls[2], calls[3])):
                for name, fn, fargs in (first, second) if k % 2 == 0 else (second, first):
                    t0 = time.process_time()
                    fn(*fargs)
                    times[name].append(time.process_time() - t0)
            n.append(len(s.ids))
    nv = np.asarray(n, dtype=float)
    sel = (nv >= RANGE[0]) & (nv <= RANGE[1])
    out: dict = {}
    for name, t in times.items():
        x = np.asarray(t)
        out[name] = {
            "median_us": float(np.median(x)) * 1e6,
            "mean_us": float(np.mean(x)) * 1e6,
            "slope_us_per_vehicle": float(np.polyfit(nv[sel], x[sel], 1)[0]) * 1e6,
        }
    return {"parts": out, "steps": len(rec.steps), "mean_vehicles": float(nv.mean())}


def start_in_tree(tree: Path, path: Path, passes: int, clock: str) -> subprocess.Popen:
    """:func:`profile` in a fresh process whose ``cosim`` (and the rest) is ``tree``'s;
    the recording's helpers are this tree's ``bench/fleet_replay.py`` either way (the
    baseline's may not restore the relation rule). :func:`result` reads its answer."""
    env = dict(os.environ, PYTHONPATH=str(tree))
    return subprocess.Popen(
        [
            sys.executable,
            str(Path(__file__).resolve()),
            "--child",
            str(path),
            "--passes",
            str(passes),
            "--clock",
            clock,
        ],
        env=env,
        cwd=tree,
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )


def result(proc: subprocess.Popen, tree: Path) -> dict:
    out, err = proc.communicate()
    if proc.returncode != 0:
        raise SystemExit(f"profile in {tree} failed:\n{err[-3000:]}")
    return json.loads(out.strip().splitlines()[-1])


def print_table(runs: dict[str, dict]) -> None:
    names = list(runs)
    first = runs[names[0]]
    print(
        f"{first['steps']} steps of {first['seconds']:g} s of {first['scenario']}, "
        f"{first['mean_vehicles']:.1f} vehicles on average, {first['steps_in_range']} steps "
        f"with {RANGE[0]}-{RANGE[1]}; us per SUMO step (median / mean) and slope us per vehicle"
    )
    head = "| part | " + " | ".join(f"{n}: median | mean | slope" for n in names) + " |"
    print(head)
    print("|---|" + "---|---|---|" * len(names))
    for part in (*PARTS, "total"):
        cells = []
        for n in names:
            p = runs[n]["parts"][part]
            slope = p["slope_us_per_vehicle"]
            cells.append(
                f"{p['median_us']:.1f} | {p['mean_us']:.1f} | "
                + ("-" if slope is None else f"{slope:.2f}")
            )
        print(f"| {part} | " + " | ".join(cells) + " |")


def median_of(runs: list[dict]) -> dict:
    out = dict(runs[0])
    out["parts"] = {
        part: {
            key: (
                None
                if any(r["parts"][part][key] is None for r in runs)
                else statistics.median(r["parts"][part][key] for r in runs)
            )
            for key in runs[0]["parts"][part]
        }
        for part in runs[0]["parts"]
    }
    return out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("recording", type=Path)
    ap.add_argument("--baseline", help="a folder or a commit (bench/source_tree.py)")
    ap.add_argument("--repeats", type=int, default=3, help="processes per tree")
    ap.add_argument("--passes", type=int, default=1, help="passes over the steps per process")
    ap.add_argument("--json", action="store_true")
    ap.add_argument("--clock", choices=("cpu", "wall"), default="cpu")
    ap.add_argument(
        "--one-by-one", action="store_true", help="the trees one after the other, not together"
    )
    ap.add_argument(
        "--side-by-side",
        action="store_true",
        help="old and new code of the changed parts in this process (side_by_side)",
    )
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.side_by_side:
        print(f"load average at start: {os.getloadavg()}; clock: cpu")
        res = side_by_side(args.recording, args.passes)
        print(f"{res['steps']} steps, {res['mean_vehicles']:.1f} vehicles on average")
        for name, v in res["parts"].items():
            print(
                f"  {name:14s} median {v['median_us']:8.1f} us  mean {v['mean_us']:8.1f} us  "
                f"slope {v['slope_us_per_vehicle']:6.2f} us per vehicle"
            )
        p = res["parts"]
        for a, b in (("rows_compiled", "rows_python"), ("msg_new", "msg_old")):
            print(
                f"  {a} / {b}: median {p[a]['median_us'] / p[b]['median_us']:.2f}, mean "
                f"{p[a]['mean_us'] / p[b]['mean_us']:.2f}"
            )
        print(f"load average at end: {os.getloadavg()}")
        if args.json:
            print(json.dumps(res))
        return 0
    if args.child:  # one tree's figures, as JSON (in_tree)
        print(json.dumps(profile(args.recording, args.passes, args.clock)))
        return 0
    trees = {"this": ROOT}
    if args.baseline:
        sys.path.insert(0, str(ROOT))
        from bench.source_tree import baseline_tree

        trees = {"baseline": baseline_tree(args.baseline), "this": ROOT}
    print(f"load average at start: {os.getloadavg()}; clock: {args.clock}")
    runs: dict[str, list[dict]] = {n: [] for n in trees}
    for r in range(args.repeats):
        order = list(trees) if r % 2 == 0 else list(trees)[::-1]
        if args.one_by_one:
            for name in order:
                proc = start_in_tree(trees[name], args.recording.resolve(), args.passes, args.clock)
                runs[name].append(result(proc, trees[name]))
            continue
        procs = {
            name: start_in_tree(trees[name], args.recording.resolve(), args.passes, args.clock)
            for name in order
        }  # both trees at the same time: the same load on both
        for name, proc in procs.items():
            runs[name].append(result(proc, trees[name]))
    res = {n: median_of(v) for n, v in runs.items()}
    print_table(res)
    if "baseline" in res:
        b, t = res["baseline"]["parts"]["total"], res["this"]["parts"]["total"]
        print(
            f"this / baseline, whole boundary step: median {t['median_us'] / b['median_us']:.2f}"
            + (
                f", slope {t['slope_us_per_vehicle'] / b['slope_us_per_vehicle']:.2f}"
                if b["slope_us_per_vehicle"] and t["slope_us_per_vehicle"] is not None
                else ""
            )
        )
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps({"trees": {n: str(p) for n, p in trees.items()}, **res}))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
