"""The sim node's own work per SUMO step, by part, from in-process timers.

    python bench/sim_parts.py [--scenario four_way] [--seconds 120] [--out DIR] [--json]
    python bench/sim_parts.py --tree BEFORE --tree AFTER [--repeat 3] [--seconds 120]
    python bench/sim_parts.py --scenario four_way_dense --seconds 150 --clock cpu [--lo 10 --hi 40]

Runs ``cosim run`` (embedded) in this process with a wall-clock timer around each part
of :meth:`cosim.runtime.sim_node.SimNode.step` and of the launcher's loop, and prints
the mean milliseconds per SUMO step of each part. Parts are exclusive: the planner is
taken out of the world snapshot, the embedded fleet's pump out of the wait, the world
encode out of the publish; "rest of the step" is what the step spent outside every
timed part (its own lines: sorting ids, the expected set, the lane column). A timer
costs about a microsecond a call, so a part called once per step is overstated by
that much. Figures are wall time on a shared machine: compare parts within one run.

Then, per part, the marginal cost (each step's times also divided by a load factor, the
rolling median of a fixed piece of work timed before each step: on a shared machine the
load drifts over a run, and in ``four_way_dense`` the vehicles accumulate with time, so
an uncorrected slope takes the drift for growth): over the steps with ``--lo`` to ``--hi`` (10-40)
active automated vehicles, the least-squares line of the part's ms per step against
the active vehicles (its fixed part, the intercept, and its slope per vehicle), and a
joint fit on the vehicles, their pairs and the planner's re-plans of the step, which
names what the part grows with (:func:`slopes`). ``four_way_dense`` reaches 40
active; ``four_way`` about 20.

With ``--tree`` (repeatable) each round runs this script once per source tree (a
checkout or ``git archive`` export of this repository: its ``cosim`` is timed), the
trees one after the other (``--together``: all at once, so that every tree's run sees
the same load; on the shared machine the load moves by 10 % and more between runs one
after the other), for ``--repeat`` rounds; printed are the medians over the
rounds per part and tree and the ratio of each tree to the first.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time
from collections import defaultdict
from collections.abc import Callable
from pathlib import Path
from typing import Any

ROOT = Path(os.environ.get("SIM_PARTS_TREE") or Path(__file__).resolve().parent.parent)
sys.path.insert(0, str(ROOT))

import libsumo  # noqa: E402
import numpy as np  # noqa: E402

from cosim.bus import messages, session  # noqa: E402
from cosim.cli import main as cosim_main  # noqa: E402
from cosim.control import fleet as fleet_mod  # noqa: E402
from cosim.control.fleet import Fleet  # noqa: E402
from cosim.report.recorder import Recorder  # noqa: E402
from cosim.runtime import fleet_node, launcher  # noqa: E402
from cosim.runtime.fleet_node import FleetNode  # noqa: E402
from cosim.runtime.planner_node import PlannerNode  # noqa: E402
from cosim.runtime.sim_node import SimNode  # noqa: E402
from cosim.runtime.zone import ZoneMembership  # noqa: E402
from cosim.sumo import bridge  # noqa: E402
from cosim.sumo.departures import DepartureGuard  # noqa: E402

TOTAL: dict[str, float] = defaultdict(float)
_stack: list[str] = []
# the step being timed: its parts' seconds (exclusive, as TOTAL), then one row per step
# with the active automated vehicles and the planner's re-plans (``--slopes``)
STEP_TOTAL: dict[str, float] = defaultdict(float)
STEP_ROWS: list[tuple[int, int, dict[str, float]]] = []
_revisions: dict[str, int] = {}
_replans = [0]

PUMP = "embedded fleet (`FleetNode.pump`)"
# (label, owner, attribute[, only within this part]): each timed; a nested timed part
# is taken out of its parent
PARTS: list[tuple[Any, ...]] = [
    ("SUMO `simulationStep`", libsumo, "simulationStep"),
    ("departure guard (`DepartureGuard.release`)", DepartureGuard, "release"),
    ("SUMO: read the step (subscriptions, departures)", bridge.SumoBridge, "step"),
    ("fleet liveliness (`_fleet_events`)", SimNode, "_fleet_events"),
    ("arrivals, departures (`_track`)", SimNode, "_track"),
    ("plant states from SUMO (`_observe`)", SimNode, "_observe"),
    ("zone view (`_zone_view`)", SimNode, "_zone_view"),
    ("zone decisions (`ZoneMembership.decide`)", ZoneMembership, "decide"),
    ("zone changes applied (`_apply`)", SimNode, "_apply"),
    ("world snapshot message (`_world`)", SimNode, "_world"),
    ("planner (`PlannerNode.handle`)", PlannerNode, "handle"),
    (
        "world encode (`messages.encode`)",
        messages,
        "encode",
        "world put and watch feed (`_publish`)",
    ),
    (
        "world put (`Publisher.put`)",
        session.Publisher,
        "put",
        "world put and watch feed (`_publish`)",
    ),
    ("world put and watch feed (`_publish`)", SimNode, "_publish"),
    ("embedded fleet (`FleetNode.pump`)", FleetNode, "pump"),
    # inside the pump (each taken out of it): what the fleet's node does around Fleet.step
    ("fleet: world decode (`messages.decode`)", messages, "decode", PUMP),
    ("fleet: plans ready (`FleetNode._ready`)", FleetNode, "_ready"),
    ("fleet: plan to trajectory (`FleetNode._trajectory`)", FleetNode, "_trajectory"),
    ("fleet: snapshot (`world_snapshot`)", fleet_node, "world_snapshot"),
    ("fleet: answer encode (`done_payload`)", fleet_node, "done_payload"),
    ("fleet: answer put (`Publisher.put`)", session.Publisher, "put", PUMP),
    ("fleet: inbox drains (`ChannelInbox.drain`)", session.ChannelInbox, "drain", PUMP),
    ("fleet: inbox drains (`Inbox.drain`)", session.Inbox, "drain", PUMP),
    ("fleet: `Fleet.step_columns` (the rows below taken out)", Fleet, "step_columns"),
    ("fleet: references (`_references_and_arc_lengths`)", Fleet, "_references_and_arc_lengths"),
    ("fleet: hold ahead (`hold_reference_ahead`)", fleet_mod, "hold_reference_ahead"),
    ("fleet: relation rows (`beside_rows`)", fleet_mod, "beside_rows"),
    ("fleet: warm starts (`_warm_starts`)", Fleet, "_warm_starts"),
    ("fleet: the compiled call (`_fused_substeps`)", Fleet, "_fused_substeps"),
    ("fleet: tracking error (`tracking_error`)", fleet_mod, "tracking_error"),
    ("fleet: tracking error (`_tracking_error_into`)", fleet_mod, "_tracking_error_into"),
    ("done decode (`messages.decode`)", messages, "decode", "collect: gate, wait (`_collect`)"),
    ("collect: gate, wait (`_collect`)", SimNode, "_collect"),
    ("write-back to SUMO (`_write_back`)", SimNode, "_write_back"),
    ("record columns (`_record`)", SimNode, "_record"),
    ("safety monitor (`_monitor`)", SimNode, "_monitor"),
    ("recorder append (`Recorder.vehicles`)", Recorder, "vehicles"),
    ("recorder append (`Recorder.vehicle_rows`, since 1ac7dcc)", Recorder, "vehicle_rows"),
    ("recorder step row and Parquet parts (`Recorder.step`)", Recorder, "step"),
    ("deadlock watchdog (`watch_for_deadlock`)", launcher, "watch_for_deadlock"),
]
WATCHDOG = "deadlock watchdog (`watch_for_deadlock`)"
STEP = "the stepping loop (`SimNode.step` + watchdog)"
SIM_OWN_LABEL = "the sim's own work (all but SUMO's `simulationStep`, the planner, the fleet)"
FLEET_LABEL = "the embedded fleet (`FleetNode.pump` with every fleet row)"
FLEET_STEP_LABEL = "of which `Fleet.step_columns` (with its rows)"
SIM_OWN = (
    "SUMO: read the step (subscriptions, departures)",
    "fleet liveliness (`_fleet_events`)",
    "arrivals, departures (`_track`)",
    "plant states from SUMO (`_observe`)",
    "zone view (`_zone_view`)",
    "zone decisions (`ZoneMembership.decide`)",
    "zone changes applied (`_apply`)",
    "world snapshot message (`_world`)",
    "world encode (`messages.encode`)",
    "world put (`Publisher.put`)",
    "world put and watch feed (`_publish`)",
    "departure guard (`DepartureGuard.release`)",
    "done decode (`messages.decode`)",
    "collect: gate, wait (`_collect`)",
    "write-back to SUMO (`_write_back`)",
    "record columns (`_record`)",
    "safety monitor (`_monitor`)",
    "recorder append (`Recorder.vehicles`)",
    "recorder append (`Recorder.vehicle_rows`, since 1ac7dcc)",
    "recorder step row and Parquet parts (`Recorder.step`)",
    "deadlock watchdog (`watch_for_deadlock`)",
    "rest of the step",
)


# wall time by default; ``--clock cpu``: the main thread's CPU time, which other jobs on
# a loaded machine inflate far less (Zenoh's own threads are not in it)
CLOCK: Callable[[], float] = time.perf_counter


def timed(label: str, fn: Callable[..., Any], within: str | None) -> Callable[..., Any]:
    clock = CLOCK

    def wrapper(*args: Any, **kwargs: Any) -> Any:
        if within is not None and (not _stack or _stack[-1] != within):
            return fn(*args, **kwargs)
        _stack.append(label)
        t0 = clock()
        try:
            return fn(*args, **kwargs)
        finally:
            dt = clock() - t0
            _stack.pop()
            TOTAL[label] += dt
            STEP_TOTAL[label] += dt
            if _stack:
                TOTAL[_stack[-1]] -= dt  # exclusive: the parent keeps only its own time
                STEP_TOTAL[_stack[-1]] -= dt

    return wrapper


SLOPES = "slopes_corrected"  # what the side-by-side table shows
CALIBRATION = "_calibration"  # a step row's seconds of the fixed work below
CALIBRATION_WINDOW = 101  # steps: the load factor is the rolling median over this many


def calibration() -> float:
    """Seconds (on CLOCK) of a fixed piece of Python work, about 20 us on a quiet core,
    timed before each step: on a loaded machine the CPU time of the same work grows with
    the load (a shared core's caches and issue slots), and the load drifts over a run."""
    t0 = CLOCK()
    acc = 0.0
    for i in range(400):
        acc += i * 0.5
    return CLOCK() - t0 + 0.0 * acc


def load_factors(rows: list[tuple[int, int, dict[str, float]]]) -> np.ndarray:
    """Per step, the rolling median of the calibration's time over the run's median: the
    factor by which the machine's load inflated that step's CPU times (1 without drift)."""
    cal = np.array([parts.get(CALIBRATION, math.nan) for _, _, parts in rows])
    if cal.size == 0 or np.isnan(cal).all():
        return np.ones(len(rows))
    half = CALIBRATION_WINDOW // 2
    rolled = np.array([np.nanmedian(cal[max(0, i - half) : i + half + 1]) for i in range(cal.size)])
    return rolled / np.nanmedian(cal)


def install() -> None:
    handle = PlannerNode.handle

    def replans(self: PlannerNode, world: messages.World) -> dict[str, int]:
        """The planner's answer; counts the vehicles whose plan revision changed."""
        revisions = handle(self, world)
        _replans[0] += sum(1 for v, r in revisions.items() if _revisions.get(v) != r)
        _revisions.clear()
        _revisions.update(revisions)
        return revisions

    PlannerNode.handle = replans  # type: ignore[method-assign]  # inside the planner's timer

    for label, owner, attr, *within in PARTS:
        if not hasattr(owner, attr):  # a tree without this part
            continue
        setattr(owner, attr, timed(label, getattr(owner, attr), within[0] if within else None))
    step = SimNode.step

    def whole(self: SimNode) -> dict:
        STEP_TOTAL.clear()  # what ran between steps (start-up waits) is no step's
        STEP_TOTAL[CALIBRATION] = calibration()
        _replans[0] = 0
        t0 = CLOCK()
        _stack.append("rest of the step")
        row: dict = {}
        try:
            row = step(self)
            return row
        finally:
            _stack.pop()
            dt = CLOCK() - t0
            TOTAL[STEP] += dt
            TOTAL["rest of the step"] += dt
            TOTAL["steps"] += 1
            STEP_TOTAL[STEP] += dt
            STEP_TOTAL["rest of the step"] += dt
            STEP_ROWS.append((int(row.get("controlled", 0)), _replans[0], dict(STEP_TOTAL)))

    SimNode.step = whole  # type: ignore[method-assign]
    watch = launcher.watch_for_deadlock

    def watched(sim: SimNode, dog: Any) -> Any:
        t0 = CLOCK()
        try:
            return watch(sim, dog)
        finally:
            dt = CLOCK() - t0
            TOTAL[STEP] += dt
            if STEP_ROWS:  # after its step, in that step's row
                parts = STEP_ROWS[-1][2]
                parts[STEP] = parts.get(STEP, 0.0) + dt
                parts[WATCHDOG] = parts.get(WATCHDOG, 0.0) + dt

    launcher.watch_for_deadlock = watched


LABELS = [STEP, *(part[0] for part in PARTS), "rest of the step", "sim_own", "fleet_all",
          "fleet_step"]  # fmt: skip
NAMES = {"sim_own": SIM_OWN_LABEL, "fleet_all": FLEET_LABEL, "fleet_step": FLEET_STEP_LABEL}


def slopes(
    rows: list[tuple[int, int, dict[str, float]]],
    lo: int,
    hi: int,
    factors: np.ndarray | None = None,
) -> dict[str, dict[str, float]]:
    """Per part, over the steps with ``lo`` to ``hi`` active automated vehicles: the
    least-squares line of CPU ms per step against the active vehicles ``n`` (intercept
    ``fixed_ms``, slope ``us_per_vehicle``, ``r2``), and a joint fit on ``n``, the pairs
    ``n (n - 1) / 2`` and the step's re-plans (vehicles whose plan revision changed),
    whose terms say what the part grows with: ``grows`` names the term with the largest
    share of the fitted change from ``lo`` to ``hi`` vehicles (``fixed`` when the line
    changes by less than 0.01 ms over the range). With ``factors`` (one per row,
    :func:`load_factors`) each step's times are divided by its factor first."""
    f_all = np.ones(len(rows)) if factors is None else np.asarray(factors, dtype=float)
    keep = [q for q, (n, _, _) in enumerate(rows) if lo <= n <= hi]
    sel = [rows[q] for q in keep]
    if len(sel) < 10:
        return {}
    scale = f_all[keep]
    n = np.array([x[0] for x in sel], dtype=float)
    r = np.array([x[1] for x in sel], dtype=float)
    line = np.column_stack([np.ones_like(n), n])
    joint = np.column_stack([np.ones_like(n), n, n * (n - 1) / 2, r])
    # re-plans the fit attributes to the range's ends: their mean in the lowest and the
    # highest fifth of the range
    span = (hi - lo) / 5
    r_lo = float(r[n <= lo + span].mean()) if (n <= lo + span).any() else 0.0
    r_hi = float(r[n >= hi - span].mean()) if (n >= hi - span).any() else r_lo
    labels = sorted({k for _, _, parts in sel for k in parts} - {CALIBRATION})
    out: dict[str, dict[str, float]] = {}
    for label in labels:
        y = 1e3 * np.array([parts.get(label, 0.0) for _, _, parts in sel]) / scale
        (a, b), *_ = np.linalg.lstsq(line, y, rcond=None)
        resid = y - line @ (a, b)
        ss = float(((y - y.mean()) ** 2).sum())
        r2 = 1.0 - float((resid**2).sum()) / ss if ss > 0 else 0.0
        (_, bl, bp, br), *_ = np.linalg.lstsq(joint, y, rcond=None)
        shares = {
            "linear": bl * (hi - lo),
            "with pairs": bp * (hi * (hi - 1) - lo * (lo - 1)) / 2,
            "with planner events": br * (r_hi - r_lo),
        }
        grows = "fixed" if abs(b * (hi - lo)) < 0.01 else max(shares, key=lambda k: shares[k])
        out[label] = {
            "mean_ms": float(y.mean()),
            "fixed_ms": float(a),
            "us_per_vehicle": 1e3 * float(b),
            "r2": r2,
            "joint_us_per_vehicle": 1e3 * float(bl),
            "joint_us_per_pair": 1e3 * float(bp),
            "joint_us_per_replan": 1e3 * float(br),
            "grows": grows,  # type: ignore[dict-item]
        }
    out["_steps"] = {
        "steps": float(len(sel)),
        "replans_lo": r_lo,
        "replans_hi": r_hi,
        "load_factor_min": float(scale.min()),
        "load_factor_max": float(scale.max()),
    }
    return out


def print_slopes(fits: dict[str, dict[str, float]], lo: int, hi: int, what: str) -> None:
    if not fits:
        print(f"(fewer than 10 steps with {lo}-{hi} active automated vehicles: no slopes)")
        return
    meta = fits["_steps"]
    print(
        f"\n{what} ms per step against active automated vehicles n, {meta['steps']:.0f} "
        f"steps with {lo} <= n <= {hi} (re-plans per step {meta['replans_lo']:.2f} at the "
        f"low end, {meta['replans_hi']:.2f} at the high end; load factor "
        f"{meta['load_factor_min']:.2f}-{meta['load_factor_max']:.2f})"
    )
    print(
        "| part | mean [ms] | fixed [ms] | slope [us/vehicle] | R^2 | joint: us/vehicle, "
        "us/pair, us/re-plan | grows |"
    )
    print("|---|---|---|---|---|---|---|")
    for label in LABELS:
        f = fits.get(label)
        if f is None:
            continue
        name = NAMES.get(label, label)
        print(
            f"| {name} | {f['mean_ms']:.3f} | {f['fixed_ms']:.3f} | "
            f"{f['us_per_vehicle']:.1f} | {f['r2']:.2f} | {f['joint_us_per_vehicle']:.1f}, "
            f"{f['joint_us_per_pair']:.2f}, {f['joint_us_per_replan']:.1f} | {f['grows']} |"
        )


def fleet_labels() -> tuple[list[str], list[str]]:
    """The pump's rows, and of them Fleet.step_columns's."""
    rows = [PUMP] + [p[0] for p in PARTS if p[0].startswith("fleet: ")]
    inner = rows[rows.index("fleet: `Fleet.step_columns` (the rows below taken out)") :]
    return rows, inner


def with_sums(parts: dict[str, float]) -> None:
    """The derived rows: the sim's own work, the whole fleet, its Fleet.step_columns."""
    rows, inner = fleet_labels()
    parts["sim_own"] = sum(parts.get(k, 0.0) for k in SIM_OWN)
    parts["fleet_all"] = sum(parts.get(k, 0.0) for k in rows)
    parts["fleet_step"] = sum(parts.get(k, 0.0) for k in inner)


def side_by_side(args: argparse.Namespace) -> int:
    """Rounds of one run per tree (module docstring); the medians and ratios."""
    trees = [t.resolve() for t in args.tree]
    base = args.out or Path(tempfile.mkdtemp(prefix="sim_parts_"))
    load0 = os.getloadavg()[0]
    runs: dict[Path, list[dict]] = {t: [] for t in trees}
    for r in range(args.repeat):
        started: list[tuple[Path, subprocess.Popen[str]]] = []
        results: dict[Path, tuple[str, str]] = {}
        for i, tree in enumerate(trees):
            out = base / f"r{r}-t{i}"
            cmd = [sys.executable, __file__, "--scenario", args.scenario, "--seconds",
                   str(args.seconds), "--out", str(out), "--json",
                   "--clock", args.clock, "--lo", str(args.lo),
                   "--hi", str(args.hi)]  # fmt: skip
            env = {**os.environ, "SIM_PARTS_TREE": str(tree), "PYTHONPATH": str(tree)}
            proc = subprocess.Popen(
                cmd, cwd=tree, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
            )
            started.append((tree, proc))
            if not args.together:  # one after the other
                results[tree] = proc.communicate()
        for tree, proc in started:
            stdout, stderr = results[tree] if tree in results else proc.communicate()
            if proc.returncode != 0:
                raise SystemExit(f"{tree}: the run failed:\n{stderr[-2000:]}")
            runs[tree].append(json.loads(stdout.strip().splitlines()[-1]))
    load1 = os.getloadavg()[0]
    labels = LABELS

    def med(tree: Path, label: str) -> float:
        return statistics.median(x["ms_per_step"].get(label, 0.0) for x in runs[tree])

    how = "started together" if args.together else "one after the other"
    print(
        f"{args.scenario} {args.seconds:g} s, {args.repeat} rounds (the trees {how}), "
        f"load average {load0:.1f} -> {load1:.1f}; median over rounds of the mean "
        "ms per SUMO step"
    )
    print("| part | " + " | ".join(t.name for t in trees) + " | ratio to the first |")
    print("|---|" + "---|" * len(trees) + "---|")
    for label in labels:
        values = [med(t, label) for t in trees]
        ratio = ", ".join(f"{v / values[0]:.2f}" if values[0] > 0 else "-" for v in values[1:])
        name = NAMES.get(label, label)
        print(f"| {name} | " + " | ".join(f"{v:.3f}" for v in values) + f" | {ratio} |")
    if any(x.get(SLOPES) for t in trees for x in runs[t]):
        print(
            f"\nslope of {args.clock} ms per step (load-corrected) against active automated "
            f"vehicles ({args.lo}-{args.hi}), us per vehicle, median over rounds; fixed part "
            "[ms] in brackets"
        )
        print("| part | " + " | ".join(t.name for t in trees) + " | ratio to the first |")
        print("|---|" + "---|" * len(trees) + "---|")
        for label in labels:

            def fit(tree: Path, key: str, label: str = label) -> float:
                got = [x[SLOPES][label][key] for x in runs[tree] if label in x.get(SLOPES, {})]
                return statistics.median(got) if got else math.nan

            b = [fit(t, "us_per_vehicle") for t in trees]
            a = [fit(t, "fixed_ms") for t in trees]
            if all(math.isnan(v) for v in b):
                continue
            ratio = ", ".join(f"{v / b[0]:.2f}" if b[0] > 0 else "-" for v in b[1:])
            name = NAMES.get(label, label)
            cells = " | ".join(f"{v:.1f} ({w:.3f})" for v, w in zip(b, a, strict=True))
            print(f"| {name} | {cells} | {ratio} |")
    if args.json:
        print(json.dumps({str(t): runs[t] for t in trees}))
    return 0


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--scenario", default="four_way")
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--out", type=Path, default=None, help="run folder (default: a temporary one)")
    p.add_argument("--json", action="store_true")
    p.add_argument("--tree", action="append", type=Path, help="source tree (repeatable)")
    p.add_argument("--repeat", type=int, default=3, help="rounds with --tree")
    p.add_argument(
        "--together",
        action="store_true",
        help="with --tree: each round starts every tree's run at once (the same load)",
    )
    p.add_argument("--clock", choices=("wall", "cpu"), default="wall", help="what a part's time is")
    p.add_argument("--lo", type=int, default=10, help="slopes over steps with lo..hi active")
    p.add_argument("--hi", type=int, default=40, help="slopes over steps with lo..hi active")
    args = p.parse_args()
    if args.clock == "cpu":
        globals()["CLOCK"] = time.thread_time
    if args.tree:
        return side_by_side(args)
    out = args.out or Path(tempfile.mkdtemp(prefix="sim_parts_")) / "run"
    install()
    load0 = os.getloadavg()[0]
    cosim_main(["run", args.scenario, "--until", str(args.seconds), "--quiet", "--out", str(out)])
    load1 = os.getloadavg()[0]
    n = TOTAL.pop("steps")
    ms = {k: 1e3 * v / n for k, v in TOTAL.items()}
    with_sums(ms)
    own = ms["sim_own"]
    print(
        f"{args.scenario} {args.seconds:g} s, {n:.0f} steps, load average {load0:.1f} -> "
        f"{load1:.1f}; mean ms per SUMO step"
    )
    print("| part | ms per step |\n|---|---|")
    print(f"| {STEP} | {ms[STEP]:.3f} |")
    for label in LABELS[1:]:
        print(f"| {NAMES.get(label, label)} | {ms.get(label, 0.0):.3f} |")
    for _, _, parts in STEP_ROWS:
        with_sums(parts)
    fits = slopes(STEP_ROWS, args.lo, args.hi)
    print_slopes(fits, args.lo, args.hi, args.clock)
    factors = load_factors(STEP_ROWS)
    corrected = slopes(STEP_ROWS, args.lo, args.hi, factors)
    print_slopes(corrected, args.lo, args.hi, f"{args.clock}, load-corrected,")
    if args.json:
        print(
            json.dumps(
                {
                    "ms_per_step": ms,
                    "sim_own_ms": own,
                    "steps": n,
                    "run": str(out),
                    "slopes": fits,
                    "slopes_corrected": corrected,
                }
            )
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
