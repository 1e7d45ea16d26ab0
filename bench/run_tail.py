"""The run's tail: where ``cosim run`` spends its time after the last SUMO step, by part.

Measured in one run of this script, each ``cosim run`` in its own process (a wrapper
around ``python -m cosim``, this module's :data:`WRAPPER`), warm caches (an untimed
run of each tree first, ``COSIM_CACHE_DIR`` a folder of this run). The tail starts
when the stepping loop hands over to ``SumoBridge.close`` and ends when the process
has exited (the parent's ``CLOCK_MONOTONIC`` at ``wait4``, the child's clock too).
Each part is a function of the tree wrapped where its module is first imported (a part
a tree does not have is absent from its column); its seconds are **exclusive**: a part
called inside another (an import inside ``write_html``, a figure inside it) is counted
in its own row and not in the caller's:

* ``SUMO close``, ``end of run (RunEnd, leftovers)``, ``record finalize`` (the
  recorder's last Parquet parts), ``Zenoh close`` (``Bus.close``);
* ``report.json build`` (``build_report``), ``report.json write``;
* ``set-up cache store``, ``summary``, ``report.html`` (``write_html``), its figures
  (``report.html: <figure>``), the PNG encoding (``report.html: PNG``), its record
  reads and the page's allocator trim;
* ``garbage collection``: the collector's passes (:data:`gc.callbacks`), automatic or
  asked for (the page's ``release_memory``), wherever they run;
* ``imports after the steps``: every import statement the tail runs whose module was
  not loaded yet (the outermost of a chain counts, listed by module with ``--json``);
* ``rest of the tail``: the tail's time outside every part above (manifest and
  departures writes, the printing, what no part names);
* ``exit: threads``, ``exit: atexit``, ``exit: interpreter teardown``: from ``main``'s
  return to the first atexit handler (the interpreter joins its non-daemon threads),
  through the atexit handlers (numba's, zenoh's, the step trace's), and from the last
  of them to the process's end (module teardown, extension modules' finalisers: the
  parent's clock; its CPU from the child's rusage).

Wall and CPU seconds (``time.process_time``: the process's threads, so Zenoh's
background threads count in whichever part runs), medians of ``--repeat`` runs of
``--seconds`` simulated seconds of ``--scenario``. ``--baseline DIR|COMMIT`` runs
another tree side by side (each repeat: baseline, then this tree).

``--report RUN_DIR``: the report.json build alone, on a recorded run folder (nothing is
written to it): each repeat one process per tree (baseline, then this tree) that builds
the report once untimed (imports, the file cache), then once timed, with the relation
rule (``relation_episodes_chunks``) and spacing (``spacing_from_chunks``) inside it.

    python bench/run_tail.py [--scenario four_way] [--seconds 120] [--repeat 3]
        [--baseline DIR|COMMIT] [--no-html] [--json] [--report RUN_DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.source_tree import baseline_tree  # noqa: E402

# `python -m cosim ARGS` with the tail's parts timed; writes its figures to $TAIL_FILE
WRAPPER = r'''
import atexit, builtins, gc, json, os, runpy, sys, time

clock, cpu = time.monotonic_ns, time.process_time
OUT = os.environ["TAIL_FILE"]
# module -> (dotted attribute, label)
PARTS = {
    "cosim.sumo.bridge": [("SumoBridge.close", "SUMO close")],
    "cosim.runtime.launcher": [
        ("end_run", "end of run (RunEnd, leftovers)"),
        ("build_report", "report.json build"),
        ("write_report", "report.json write"),
    ],
    "cosim.report.recorder": [("Recorder.close", "record finalize")],
    "cosim.bus.session": [("Bus.close", "Zenoh close")],
    "cosim.report.builder": [("build_report", "report.json build")],
    "cosim.cli.setup_cache": [("store", "set-up cache store")],
    "cosim.cli.run": [("summary_text", "summary")],
    "cosim.report.html": [
        ("write_html", "report.html"),
        ("read_table", "report.html: reading the record"),
        ("release_memory", "report.html: allocator trim"),
        ("_png", "report.html: PNG"),
        *[(f"{n}_figure", f"report.html: {n} figure")
          for n in ("map", "spacing", "tracking", "raster", "speed", "timing", "district")],
    ],
}
state = {"tail": None, "tail_cpu": None, "main": None, "main_cpu": None}
self_wall, self_cpu, calls, imported, collections = {}, {}, {}, {}, {}
stack = []  # [label, wall0, cpu0, child wall, child cpu]
wrapped = {}  # id(function) -> its wrapper, so one function under two names counts once


def enter(label):
    if label == "SUMO close" and state["tail"] is None:
        state["tail"], state["tail_cpu"] = clock(), cpu()
    stack.append([label, clock(), cpu(), 0, 0.0])


def leave():
    label, w0, c0, cw, cc = stack.pop()[:5]
    w, c = clock() - w0, cpu() - c0
    self_wall[label] = self_wall.get(label, 0) + w - cw
    self_cpu[label] = self_cpu.get(label, 0.0) + c - cc
    calls[label] = calls.get(label, 0) + 1
    if stack:
        stack[-1][3] += w
        stack[-1][4] += c


def wrap(fn, label):
    if id(fn) in wrapped:
        return wrapped[id(fn)]
    def timed(*a, **k):
        if state["tail"] is None and label != "SUMO close":
            return fn(*a, **k)  # before the tail (a start-up call): not counted
        enter(label)
        try:
            return fn(*a, **k)
        finally:
            leave()
    timed.__wrapped__ = fn
    wrapped[id(fn)] = wrapped[id(timed)] = timed
    return timed


def patch():
    """Wrap what the loaded modules define now (a module still being imported may not
    define its part yet: it stays pending)."""
    for mod in [m for m in PARTS if m in sys.modules]:
        module, pending = sys.modules[mod], []
        for dotted, label in PARTS[mod]:
            *owner_path, attr = dotted.split(".")
            owner = module
            for name in owner_path:
                owner = getattr(owner, name, None)
            if owner is not None and callable(getattr(owner, attr, None)):
                setattr(owner, attr, wrap(getattr(owner, attr), label))
            else:
                pending.append((dotted, label))
        if pending:
            PARTS[mod] = pending
        else:
            del PARTS[mod]


original_import = builtins.__import__


def traced_import(name, globals=None, locals=None, fromlist=(), level=0):
    top = state["tail"] is not None and not any(s[0] == "imports after the steps" for s in stack)
    before = len(sys.modules)
    if not top:
        module = original_import(name, globals, locals, fromlist, level)
    else:
        enter("imports after the steps")
        w0 = clock()
        try:
            module = original_import(name, globals, locals, fromlist, level)
        finally:
            leave()
        if len(sys.modules) > before:  # something was loaded: name it
            key = name if level == 0 else f"{(globals or {}).get('__package__')}.{name}"
            imported[key] = imported.get(key, 0) + clock() - w0
    if PARTS and len(sys.modules) > before:  # a module loaded (or finished loading)
        patch()
    return module


def at_first_exit():  # registered last: the first atexit handler to run
    state["atexit0"], state["atexit0_cpu"] = clock(), cpu()


def at_last_exit():  # registered first: the last atexit handler to run
    with open(OUT, "w") as f:
        json.dump({**state, "exit_end": clock(), "exit_end_cpu": cpu(), "self_wall": self_wall,
                   "self_cpu": self_cpu, "calls": calls, "imported": imported,
                   "collections": collections}, f)


def collecting(phase, info):  # the collector's own passes, automatic and explicit
    if state["tail"] is None or state["main"] is not None:
        return
    if phase == "start":
        parent = stack[-1][0] if stack else "rest of the tail"
        enter("garbage collection")
        stack[-1].append(f"{parent}, generation {info['generation']}")
    elif stack and stack[-1][0] == "garbage collection":
        where, c0 = stack[-1][5], stack[-1][2]
        leave()
        n, c = collections.get(where, (0, 0.0))
        collections[where] = (n + 1, c + cpu() - c0)


atexit.register(at_last_exit)
builtins.__import__ = traced_import
gc.callbacks.append(collecting)
sys.argv = ["cosim", *sys.argv[1:]]
try:
    runpy.run_module("cosim", run_name="__main__", alter_sys=True)
finally:
    state["main"], state["main_cpu"] = clock(), cpu()
    atexit.register(at_first_exit)
'''

# `python -c REPORT_WRAPPER RUN_DIR`: the report.json build's parts, (wall, CPU) s as JSON
REPORT_WRAPPER = r"""
import json, sys, time
from pathlib import Path
import cosim.report.builder as builder

parts = {}


def timed(name, label):
    fn = getattr(builder, name)

    def wrapper(*a, **k):
        w0, c0 = time.perf_counter(), time.process_time()
        try:
            return fn(*a, **k)
        finally:
            w, c = parts.get(label, (0.0, 0.0))
            parts[label] = (w + time.perf_counter() - w0, c + time.process_time() - c0)

    setattr(builder, name, wrapper)


timed("relation_episodes_chunks", "relation rule")
timed("spacing_from_chunks", "spacing")
run_dir = Path(sys.argv[1])
builder.rebuild_report(run_dir)  # untimed: imports, the file cache
parts.clear()
w0, c0 = time.perf_counter(), time.process_time()
builder.rebuild_report(run_dir)
parts["report.json build"] = (time.perf_counter() - w0, time.process_time() - c0)
print(json.dumps(parts))
"""
REPORT_PARTS = ("report.json build", "relation rule", "spacing")

# simulated seconds of the untimed first run of each tree: long enough that vehicles are
# controlled, so numba compiles (or loads) every kernel there and not in a timed run
WARMUP_S = 20.0
IMPORTS = "imports after the steps"
REST = "rest of the tail"
EXIT_PARTS = ("exit: threads", "exit: atexit", "exit: interpreter teardown")


def environment(root: Path, **extra: str) -> dict[str, str]:
    """The run's environment: ``root`` on the path, bytecode written (a warm cache)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    return dict(env, PYTHONPATH=str(root), **extra)


def run_tail(root: Path, scenario: str, seconds: float, out: Path, cache: Path, html: bool) -> dict:
    """One ``cosim run`` of tree ``root``: each part's (wall, CPU) seconds, the tail's
    and the process's totals, and the modules the tail imported."""
    out.mkdir(parents=True, exist_ok=True)
    tail_file = out / "tail.json"
    env = environment(root, COSIM_CACHE_DIR=str(cache), TAIL_FILE=str(tail_file))
    cmd = [sys.executable, "-c", WRAPPER, "run", scenario, "--until", repr(seconds), "--out",
           str(out / "run"), "--quiet"]  # fmt: skip
    if not html and has_no_html(root):
        cmd.append("--no-html")
    t0 = time.monotonic_ns()
    proc = subprocess.Popen(
        cmd, cwd=root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )  # fmt: skip
    _, err = proc.communicate()
    end = time.monotonic_ns()
    if not tail_file.is_file() or proc.returncode not in (0, 1):
        raise SystemExit(f"{root}: cosim run failed ({proc.returncode}): {err.decode()[-2000:]}")
    d = json.loads(tail_file.read_text())
    if d["tail"] is None:
        raise SystemExit(f"{root}: no SumoBridge.close seen (did the run step?)")
    total_cpu = _child_cpu()
    parts = {k: (v / 1e9, d["self_cpu"][k]) for k, v in d["self_wall"].items()}
    tail_main = (d["main"] - d["tail"]) / 1e9, d["main_cpu"] - d["tail_cpu"]
    parts[REST] = (
        tail_main[0] - sum(w for w, _ in parts.values()),
        tail_main[1] - sum(c for _, c in parts.values()),
    )
    a0 = d.get("atexit0", d["exit_end"])
    a0_cpu = d.get("atexit0_cpu", d["exit_end_cpu"])
    parts["exit: threads"] = ((a0 - d["main"]) / 1e9, a0_cpu - d["main_cpu"])
    parts["exit: atexit"] = ((d["exit_end"] - a0) / 1e9, d["exit_end_cpu"] - a0_cpu)
    parts["exit: interpreter teardown"] = (
        (end - d["exit_end"]) / 1e9,
        total_cpu - d["exit_end_cpu"],
    )
    return {
        "parts": parts,
        "tail": ((end - d["tail"]) / 1e9, total_cpu - d["tail_cpu"]),
        "process": ((end - t0) / 1e9, total_cpu),
        "before_tail": ((d["tail"] - t0) / 1e9, d["tail_cpu"]),
        "imported": {k: v / 1e9 for k, v in d["imported"].items()},
        "calls": d["calls"],
        "collections": d["collections"],
    }


_last_children = [0.0]


def _child_cpu() -> float:
    """CPU seconds (user + system) of the child reaped last (the children's rusage
    grows by it)."""
    import resource

    u = resource.getrusage(resource.RUSAGE_CHILDREN)
    total = u.ru_utime + u.ru_stime
    cpu, _last_children[0] = total - _last_children[0], total
    return cpu


def has_no_html(root: Path) -> bool:
    """Whether tree ``root``'s ``cosim run`` has ``--no-html`` (older trees write no page)."""
    return "--no-html" in (root / "cosim" / "cli" / "run.py").read_text(encoding="utf-8")


def report_build(root: Path, run_dir: Path) -> dict[str, tuple[float, float]]:
    """One process of tree ``root`` building ``run_dir``'s report: its parts' (wall, CPU) s."""
    proc = subprocess.run(
        [sys.executable, "-c", REPORT_WRAPPER, str(run_dir)],
        cwd=root, env=environment(root), capture_output=True, text=True, check=False,
    )  # fmt: skip
    if proc.returncode != 0:
        raise SystemExit(f"{root}: the report build failed: {proc.stderr[-2000:]}")
    return {k: tuple(v) for k, v in json.loads(proc.stdout.splitlines()[-1]).items()}


def report_only(trees: dict[str, Path], run_dir: Path, repeat: int, as_json: bool) -> int:
    """``--report``: medians of ``repeat`` builds per tree, alternated, and the ratios."""
    if not (run_dir / "config.json").is_file():
        raise SystemExit(f"--report {run_dir}: not a run folder (no config.json in it)")
    print(f"load average at start: {os.getloadavg()}", flush=True)
    runs: dict[str, list[dict]] = {k: [] for k in trees}
    for _ in range(repeat):
        for label, root in trees.items():
            runs[label].append(report_build(root, run_dir))
    med = {
        lab: {
            k: (
                statistics.median(r[k][0] for r in v),
                statistics.median(r[k][1] for r in v),
            )
            for k in REPORT_PARTS
        }
        for lab, v in runs.items()
    }
    labels = list(trees)
    print(f"report.json build of {run_dir}, medians of {repeat}; seconds wall / CPU")
    print(f"{'part':24s}" + "".join(f" | {lab:>17s}" for lab in labels))
    for k in REPORT_PARTS:
        cells = "".join(f" | {med[lab][k][0]:8.3f} / {med[lab][k][1]:6.3f}" for lab in labels)
        print(f"{k:24s}{cells}")
    if "baseline" in med:
        for k in REPORT_PARTS:
            b, n = med["baseline"][k], med["this tree"][k]
            print(f"this tree / baseline, {k}: wall {n[0] / b[0]:.2f}, CPU {n[1] / b[1]:.2f}")
    print(f"load average at end: {os.getloadavg()}")
    if as_json:
        print(json.dumps({lab: {"parts": med[lab], "runs": runs[lab]} for lab in labels}))
    return 0


def median_parts(runs: list[dict]) -> dict[str, tuple[float, float]]:
    labels = sorted({k for r in runs for k in r["parts"]})
    return {
        k: (
            statistics.median(r["parts"].get(k, (0.0, 0.0))[0] for r in runs),
            statistics.median(r["parts"].get(k, (0.0, 0.0))[1] for r in runs),
        )
        for k in labels
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--seconds", type=float, default=120.0, help="simulated seconds per run")
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--baseline", default=None, help="a folder, or a commit of this repository")
    p.add_argument("--no-html", action="store_true", help="runs without report.html")
    p.add_argument("--json", action="store_true")
    p.add_argument(
        "--report", type=Path, metavar="RUN_DIR", help="time the report.json build alone"
    )
    args = p.parse_args()
    trees: dict[str, Path] = {"this tree": ROOT}
    if args.baseline is not None:
        trees = {"baseline": baseline_tree(args.baseline), **trees}
    if args.report is not None:
        return report_only(trees, args.report.resolve(), args.repeat, args.json)
    tmp = Path(tempfile.mkdtemp(prefix="cosim_tail_"))
    cache = tmp / "cache"
    print(f"load average at start: {os.getloadavg()}", flush=True)
    _child_cpu()
    for t, root in enumerate(trees.values()):  # untimed: bytecode, kernels, the caches
        run_tail(root, args.scenario, WARMUP_S, tmp / f"warm-{t}", cache, not args.no_html)
    runs: dict[str, list[dict]] = {k: [] for k in trees}
    for r in range(args.repeat):
        for t, (label, root) in enumerate(trees.items()):
            runs[label].append(
                run_tail(root, args.scenario, args.seconds, tmp / f"{t}-{r}", cache,
                         not args.no_html)
            )  # fmt: skip
    med = {k: median_parts(v) for k, v in runs.items()}
    totals = {
        k: {
            key: (
                statistics.median(r[key][0] for r in v),
                statistics.median(r[key][1] for r in v),
            )
            for key in ("process", "before_tail", "tail")
        }
        for k, v in runs.items()
    }
    last = (IMPORTS, REST, *EXIT_PARTS)
    order = [k for k in med["this tree"] if k not in last]
    order += [k for k in med.get("baseline", {}) if k not in (*order, *last)]
    order += last
    labels = list(trees)
    print(
        f"{args.scenario}, {args.seconds:g} s, medians of {args.repeat}; "
        "seconds wall / CPU (exclusive: a part inside another counts once)"
    )
    print(f"{'part':40s}" + "".join(f" | {lab:>17s}" for lab in labels))
    for k in order:
        cells = []
        for lab in labels:
            if not any(k in r["parts"] for r in runs[lab]):
                cells.append(f"{'-':>17s}")
                continue
            w, c = med[lab][k]
            cells.append(f"{w:8.3f} / {c:6.3f}")
        print(f"{k:40s}" + "".join(f" | {c}" for c in cells))
    for key, name in (("tail", "the tail"), ("before_tail", "to the tail"), ("process", "process")):
        cells = [f"{totals[lab][key][0]:8.3f} / {totals[lab][key][1]:6.3f}" for lab in labels]
        print(f"{name:40s}" + "".join(f" | {c}" for c in cells))
    if args.baseline is not None:
        b, n = totals["baseline"]["tail"], totals["this tree"]["tail"]
        print(f"this tree / baseline, the tail: wall {n[0] / b[0]:.2f}, CPU {n[1] / b[1]:.2f}")
    for lab in labels:
        imp: dict[str, list[float]] = {}
        for r in runs[lab]:
            for m, s in r["imported"].items():
                imp.setdefault(m, []).append(s)
        top = sorted(imp.items(), key=lambda kv: -statistics.median(kv[1]))[:6]
        listed = ", ".join(f"{m} {statistics.median(s):.3f}" for m, s in top) or "none"
        print(f"{lab}: imports after the steps (wall s, median): {listed}")
        gcs: dict[str, list[tuple[int, float]]] = {}
        for r in runs[lab]:
            for where, nc in r["collections"].items():
                gcs.setdefault(where, []).append(nc)
        top = sorted(gcs.items(), key=lambda kv: -statistics.median(c for _, c in kv[1]))[:6]
        listed = ", ".join(
            f"{w}: {statistics.median(n for n, _ in v):g} x, "
            f"{statistics.median(c for _, c in v):.3f}"
            for w, v in top
        )
        print(f"{lab}: garbage collections in the tail (CPU s, median): {listed or 'none'}")
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps({lab: {"parts": med[lab], **totals[lab], "runs": runs[lab]}
                          for lab in labels}))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
