"""Start-up of ``cosim run``: wall seconds from the process's spawn to its first SUMO step.

Measured in one run of this script, each start in its own process, warm caches (an
untimed start of each tree first: Python's bytecode, numba's kernels and, where the tree
has them, the preflight's and the set-up's caches on disk). ``PYTHONDONTWRITEBYTECODE``
is removed from the starts' environment: with it set, every start compiles the tree's
sources again, which is not a warm cache (about 100 modules of the tree compiled again).
The caches are a folder of this run (``COSIM_CACHE_DIR``), not the user's:

* ``to first step``: from just before the spawn to the sim's ``s_start`` mark of step 0
  (``COSIM_TRACE``, :mod:`cosim.bus.steptrace`: ``CLOCK_MONOTONIC``, the clock of this
  script's ``time.monotonic_ns``), so interpreter start, imports, scenario, SUMO's
  start, the junction and planner set-up and the Zenoh session are all in it;
* ``CPU to first step``: user + system seconds of the process (all its threads) at that
  mark (``time.process_time`` taken by a wrapper around ``cosim.bus.steptrace.mark``,
  :data:`FIRST_STEP_CPU`: the start's own work, which the machine's load moves far less
  than the wall seconds, which at load 30 are mostly waiting for a core);
* ``CPU of the run``: user + system seconds of that whole process (its 5 steps, report
  and exit included);
* ``imports``: a fresh interpreter importing what ``cosim run`` imports before it
  steps (the CLI with the ``run`` parser, the launcher, the preflight), wall seconds.

``--baseline DIR|COMMIT`` runs another tree side by side (each repeat: baseline, then
this tree), medians and ratios printed; ``--parts`` adds this tree with its preflight
cache off, and with numba's cache loads as numba does them (its full refresh), in the
same repeats, and with the junction, lane relations and routes built rather than read
from their cache (:mod:`cosim.cli.setup_cache`).

    python bench/startup.py [--scenario four_way] [--repeat 5] [--baseline COMMIT] [--parts]
        [--json]
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench.source_tree import baseline_tree  # noqa: E402

IMPORTS = """
import importlib, time
t0 = time.perf_counter()
build = importlib.import_module("cosim.cli.main").build_parser
try:
    build("run")
except TypeError:  # a tree whose parser takes no argument builds every subcommand
    build()
import cosim.runtime.launcher
try:  # what cosim run imports for its checks: the cache's module, else the preflight
    import cosim.cli.preflight_cache, cosim.sumo.checks
except ImportError:
    import cosim.runtime.preflight
print(time.perf_counter() - t0)
"""


# `python -m cosim ARGS` with the process's CPU seconds written at step 0's s_start mark
FIRST_STEP_CPU = """
import os, runpy, sys, time
from cosim.bus import steptrace
traced = steptrace.mark
def mark(kind, step=-1, key=""):
    if kind == "s_start" and step == 0:
        with open(os.environ["STARTUP_CPU_FILE"], "w") as f:
            f.write(repr(time.process_time()))
    traced(kind, step, key)
steptrace.mark = mark
sys.argv = ["cosim", *sys.argv[1:]]
runpy.run_module("cosim", run_name="__main__", alter_sys=True)
"""

PART_PREFLIGHT = "preflight cache off"  # COSIM_PREFLIGHT_CACHE=0
PART_NUMBA = "numba's full refresh"  # TRACKER_NUMBA_FULL_REFRESH=1: its load as before
PART_SETUP = "set-up cache off"  # COSIM_SETUP_CACHE=0: junction, lanes and routes built


def environment(root: Path, **extra: str) -> dict[str, str]:
    """The starts' environment: ``root`` on the path, bytecode written (module docstring)."""
    env = {k: v for k, v in os.environ.items() if k != "PYTHONDONTWRITEBYTECODE"}
    return dict(env, PYTHONPATH=str(root), **extra)


def first_step(
    root: Path, scenario: str, out: Path, cache: Path, extra: dict[str, str] | None = None
) -> tuple[float, float, float]:
    """Seconds from the spawn of ``cosim run`` (tree ``root``) to its first SUMO step, the
    process's CPU seconds then, and the CPU seconds (user + system) of the whole run, its
    report and exit included."""
    trace = out / "trace"
    out.mkdir(parents=True, exist_ok=True)
    cpu_file = out / "first_step_cpu"
    env = environment(
        root, COSIM_TRACE=str(trace), COSIM_CACHE_DIR=str(cache), STARTUP_CPU_FILE=str(cpu_file),
        **(extra or {}),
    )  # fmt: skip
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.monotonic_ns()
    subprocess.run(
        [sys.executable, "-c", FIRST_STEP_CPU, "run", scenario, "--until", "0.5", "--out",
         str(out / "run"), "--quiet"],
        cwd=root, env=env, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )  # fmt: skip
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    first_cpu = float(cpu_file.read_text())
    for f in trace.glob("*.txt"):
        for line in f.read_text().splitlines():
            ns, kind, step, *_ = line.split(" ", 3)
            if kind == "s_start" and int(step) == 0:
                return (int(ns) - t0) / 1e9, first_cpu, cpu
    raise SystemExit(f"{trace}: no s_start of step 0 (did the run step?)")


def imports(root: Path) -> float:
    env = environment(root)
    out = subprocess.run(
        [sys.executable, "-c", IMPORTS], cwd=root, env=env, check=True, capture_output=True,
        text=True,
    )  # fmt: skip
    return float(out.stdout.strip().splitlines()[-1])


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--repeat", type=int, default=5)
    p.add_argument("--baseline", default=None, help="a folder, or a commit of this repository")
    p.add_argument("--json", action="store_true")
    p.add_argument(
        "--parts",
        action="store_true",
        help=f"also this tree with one start-up change undone: {PART_PREFLIGHT}; {PART_NUMBA}; "
        f"{PART_SETUP}",
    )
    args = p.parse_args()
    trees: dict[str, tuple[Path, dict[str, str]]] = {"this tree": (ROOT, {})}
    if args.baseline is not None:
        trees = {"baseline": (baseline_tree(args.baseline), {}), **trees}
    if args.parts:
        trees[f"this tree, {PART_PREFLIGHT}"] = (ROOT, {"COSIM_PREFLIGHT_CACHE": "0"})
        trees[f"this tree, {PART_NUMBA}"] = (ROOT, {"TRACKER_NUMBA_FULL_REFRESH": "1"})
        trees[f"this tree, {PART_SETUP}"] = (ROOT, {"COSIM_SETUP_CACHE": "0"})
    tmp = Path(tempfile.mkdtemp(prefix="cosim_startup_"))
    print(f"load average at start: {os.getloadavg()}")
    cache = tmp / "cache"
    for t, (root, extra) in enumerate(trees.values()):  # untimed: bytecode, kernels, preflight
        first_step(root, args.scenario, tmp / f"warm-{t}", cache, extra)
        imports(root)
    steps: dict[str, list[float]] = {k: [] for k in trees}
    firsts: dict[str, list[float]] = {k: [] for k in trees}
    cpus: dict[str, list[float]] = {k: [] for k in trees}
    imp: dict[str, list[float]] = {k: [] for k in trees}
    for r in range(args.repeat):
        for t, (label, (root, extra)) in enumerate(trees.items()):
            wall, first, cpu = first_step(root, args.scenario, tmp / f"{t}-{r}", cache, extra)
            steps[label].append(wall)
            firsts[label].append(first)
            cpus[label].append(cpu)
            imp[label].append(imports(root))
    result = {}
    for label in trees:
        result[label] = {
            "to_first_step_s": statistics.median(steps[label]),
            "to_first_step_runs": steps[label],
            "cpu_to_first_step_s": statistics.median(firsts[label]),
            "cpu_to_first_step_runs": firsts[label],
            "run_cpu_s": statistics.median(cpus[label]),
            "run_cpu_runs": cpus[label],
            "imports_s": statistics.median(imp[label]),
            "imports_runs": imp[label],
        }
        r = result[label]
        print(
            f"{label}: {args.scenario} to the first SUMO step {r['to_first_step_s']:.2f} s "
            f"(runs {[round(x, 2) for x in steps[label]]}), CPU to the first step "
            f"{r['cpu_to_first_step_s']:.2f} s (runs {[round(x, 2) for x in firsts[label]]}), "
            "CPU of the run "
            f"{r['run_cpu_s']:.2f} s (runs {[round(x, 2) for x in cpus[label]]}), "
            f"imports {r['imports_s']:.2f} s "
            f"(runs {[round(x, 2) for x in imp[label]]})"
        )
    if args.baseline is not None:
        b, n = result["baseline"], result["this tree"]
        ratio = n["to_first_step_s"] / b["to_first_step_s"]
        print(
            f"this tree / baseline: to the first step {ratio:.2f}, CPU to the first step "
            f"{n['cpu_to_first_step_s'] / b['cpu_to_first_step_s']:.2f}, CPU of the run "
            f"{n['run_cpu_s'] / b['run_cpu_s']:.2f}, imports {n['imports_s'] / b['imports_s']:.2f}"
        )
    print(f"load average at end: {os.getloadavg()}")
    if args.json:
        print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
