"""``cosim sweep SCENARIO --set KEY=V1,V2,...``: run a grid of settings and compare the runs.

Every combination of the ``--set`` values (their Cartesian product) is one
``python -m cosim run SCENARIO --set KEY=V ... --out DIR/<combination> --quiet``
in its own process (its own SUMO and Zenoh session), ``--jobs`` of them at a time.
Each child's output goes to ``DIR/logs/<combination>.log``. At the end the
comparison of the runs is written to ``DIR/compare.txt`` and ``DIR/compare.html``
and the grid with each job's outcome to ``DIR/sweep.json``.

Every combination is checked before anything starts (an unknown key or a bad value
exits 2 naming it, nothing is run). Exit codes: 0 every run completed (whether each
met the safety spec is in the table), 1 a job failed (crashed, broke off, timed
out), 2 bad input (``--set`` without ``=``, unknown key, bad value, ``--out`` not
empty, or a child that itself exited 2).
"""

from __future__ import annotations

import argparse
import itertools
import json
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import asdict, dataclass
from pathlib import Path

from cosim.cli.compare import compare_table, write_outputs
from cosim.cli.compare import compare_text as table_text
from cosim.cli.exit_codes import ExitCode
from cosim.errors import ScenarioError, UsageError
from cosim.scenario.loader import available_scenarios, load_scenario

DEFAULT_OUT = Path("runs")
SAFE = re.compile(r"[^A-Za-z0-9._=+-]")


def add_parser(sub: argparse._SubParsersAction, name: str) -> None:
    p = sub.add_parser(
        name,
        help="run a grid of scenario settings in parallel and compare the runs",
        description=__doc__,
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )
    p.add_argument("scenario", help=f"scenario name ({', '.join(available_scenarios())}) or folder")
    p.add_argument(
        "--set",
        action="append",
        default=[],
        metavar="KEY=V1,V2",
        help="a setting and its values, e.g. tracker.alpha=10,20,40 (repeatable: the grid "
        "is the product)",
    )
    p.add_argument("--jobs", type=int, default=1, help="runs at a time (default 1)")
    p.add_argument("--until", type=float, help="simulated seconds of each run")
    p.add_argument("--seed", type=int, help="SUMO seed of every run")
    p.add_argument("--no-cbf", action="store_true", help="disable the safety filter in every run")
    p.add_argument("--timeout", type=float, help="wall seconds after which a run is a failed job")
    p.add_argument("--out", type=Path, help="sweep folder (default: runs/sweep-<scenario>-<time>)")


@dataclass(frozen=True)
class Job:
    """One combination of the grid and how its run went."""

    name: str  # folder name under the sweep folder
    label: str  # "key=value key=value"
    settings: dict[str, str]
    run_dir: str
    exit_code: int | None = None
    status: str = "pending"  # completed | failed | bad_input | timeout
    passed: bool | None = None
    wall_s: float | None = None
    log: str = ""


def parse_grid(items: list[str]) -> dict[str, list[str]]:
    """``["a.b=1,2", "c.d=x"]`` -> ``{"a.b": ["1", "2"], "c.d": ["x"]}``; ScenarioError if bad."""
    grid: dict[str, list[str]] = {}
    for item in items:
        key, sep, values = item.partition("=")
        key = key.strip()
        if not sep or not key:
            raise ScenarioError(
                f"--set {item!r}: expected KEY=V1,V2,... (e.g. tracker.alpha=10,20,40)"
            )
        parts = [v.strip() for v in values.split(",")]
        if not parts or any(not v for v in parts):
            raise ScenarioError(f"--set {item!r}: expected non-empty comma-separated values")
        if key in grid:
            raise ScenarioError(f"--set {item!r}: {key} given twice (give all values in one)")
        grid[key] = parts
    return grid


def combinations(grid: dict[str, list[str]]) -> list[dict[str, str]]:
    """The Cartesian product of the grid, in the order given (last key fastest)."""
    keys = list(grid)
    return [dict(zip(keys, values, strict=True)) for values in itertools.product(*grid.values())]


def folder_name(settings: dict[str, str], swept: list[str]) -> str:
    """``tracker.alpha=10_tracker.horizon=0.5`` (swept keys only; ``run`` without any)."""
    text = "_".join(f"{k}={settings[k]}" for k in swept) or "run"
    return SAFE.sub("-", text)


def child_command(args: argparse.Namespace, settings: dict[str, str], out: Path) -> list[str]:
    cmd = [sys.executable, "-m", "cosim", "run", args.scenario, "--out", str(out), "--quiet"]
    for key, value in settings.items():
        cmd += ["--set", f"{key}={value}"]
    if args.until is not None:
        cmd += ["--until", repr(args.until)]
    if args.seed is not None:
        cmd += ["--seed", str(args.seed)]
    if args.no_cbf:
        cmd.append("--no-cbf")
    return cmd


def _outcome(job: Job, code: int | None, wall: float, timed_out: bool) -> Job:
    run_dir = Path(job.run_dir)
    manifest = run_dir / "manifest.json"
    report = run_dir / "report.json"
    complete = False
    passed = None
    try:
        complete = bool(json.loads(manifest.read_text()).get("complete"))
        passed = bool(json.loads(report.read_text()).get("pass"))
    except (OSError, ValueError):
        pass
    if timed_out:
        status = "timeout"
    elif code == ExitCode.BAD_INPUT:
        status = "bad_input"
    elif complete and report.is_file() and code in (ExitCode.OK, ExitCode.FAILED):
        status = "completed"
    else:
        status = "failed"
    return Job(
        **{
            **asdict(job),
            "exit_code": code,
            "status": status,
            "passed": passed if status == "completed" else None,
            "wall_s": wall,
        }
    )


def run_job(job: Job, cmd: list[str], timeout: float | None) -> Job:
    """Run one child ``cosim run`` with its output in the job's log file."""
    t0 = time.perf_counter()
    with open(job.log, "w") as log:
        try:
            proc = subprocess.run(
                cmd, stdout=log, stderr=subprocess.STDOUT, timeout=timeout, check=False
            )
        except subprocess.TimeoutExpired:
            return _outcome(job, None, time.perf_counter() - t0, timed_out=True)
    return _outcome(job, proc.returncode, time.perf_counter() - t0, timed_out=False)


def _tail(path: str, lines: int = 5) -> str:
    try:
        text = Path(path).read_text(errors="replace").strip().splitlines()
    except OSError:
        return ""
    return "\n".join("      " + line for line in text[-lines:])


def run(args: argparse.Namespace) -> ExitCode:
    if args.jobs < 1:
        raise ScenarioError(f"--jobs {args.jobs}: expected an integer >= 1")
    if args.timeout is not None and not args.timeout > 0:
        raise ScenarioError(f"--timeout {args.timeout}: expected seconds > 0")
    grid = parse_grid(args.set)
    combos = combinations(grid)
    base: dict[str, object] = {}
    if args.until is not None:
        base["run.duration"] = args.until
    if args.seed is not None:
        base["run.seed"] = args.seed
    if args.no_cbf:
        base["cbf.enabled"] = False
    load_scenario(args.scenario, base)  # the scenario itself first: its error is its own
    scenarios = []
    for settings in combos:  # every combination loads, or nothing runs
        try:
            scenarios.append(load_scenario(args.scenario, {**base, **settings}))
        except ScenarioError as exc:
            shown = " ".join(f"{k}={v}" for k, v in settings.items())
            raise ScenarioError(f"--set {shown}: {exc}") from None
    scenario = scenarios[0]  # the product of any grid has at least one combination
    out = args.out or DEFAULT_OUT / f"sweep-{scenario.name}-{time.strftime('%Y%m%dT%H%M%S')}"
    if out.exists() and (not out.is_dir() or any(out.iterdir())):
        raise UsageError(
            f"--out {out}: exists and is not an empty folder; expected a new or "
            "empty folder (nothing was overwritten)"
        )
    (out / "logs").mkdir(parents=True, exist_ok=True)
    swept = [k for k, v in grid.items() if len(v) > 1]
    jobs, seen = [], set()
    for i, settings in enumerate(combos):
        name = folder_name(settings, swept or list(grid))
        if name in seen:
            name = f"{name}-{i}"
        seen.add(name)
        jobs.append(
            Job(
                name=name,
                label=" ".join(f"{k}={settings[k]}" for k in swept or settings) or "defaults",
                settings=settings,
                run_dir=str(out / name),
                log=str(out / "logs" / f"{name}.log"),
            )
        )
    print(
        f"cosim sweep: {scenario.name}, {len(jobs)} run(s), {args.jobs} at a time, into {out}",
        file=sys.stderr,
    )
    done: list[Job] = []
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [
            pool.submit(
                run_job, job, child_command(args, job.settings, Path(job.run_dir)), args.timeout
            )
            for job in jobs
        ]
        for future in futures:
            job = future.result()
            done.append(job)
            verdict = {True: "PASS", False: "FAIL", None: "-"}[job.passed]
            print(
                f"  [{len(done)}/{len(jobs)}] {job.label}: {job.status} "
                f"(exit {job.exit_code}, {verdict}, {job.wall_s:.1f} s)",
                file=sys.stderr,
            )
            if job.status != "completed":
                print(f"    log {job.log}:\n{_tail(job.log)}", file=sys.stderr)
    (out / "sweep.json").write_text(
        json.dumps(
            {
                "schema": "sweep/1",
                "scenario": args.scenario,
                "grid": grid,
                "until": args.until,
                "seed": args.seed,
                "no_cbf": args.no_cbf,
                "jobs": [asdict(j) for j in done],
            },
            indent=2,
        )
        + "\n"
    )
    completed = [j for j in done if j.status == "completed"]
    if completed:
        table = compare_table([Path(j.run_dir) for j in completed], [j.label for j in completed])
        write_outputs(table, out / "compare.txt", out / "compare.html")
        print(table_text(table))
        print(f"wrote {out / 'compare.txt'}, {out / 'compare.html'}, {out / 'sweep.json'}")
    else:
        print(f"cosim sweep: no run completed; see {out / 'logs'}", file=sys.stderr)
    if any(j.status == "bad_input" for j in done):
        return ExitCode.BAD_INPUT
    return ExitCode.OK if len(completed) == len(done) else ExitCode.FAILED
