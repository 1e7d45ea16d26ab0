"""Record the fleet's inputs of every step of a real run, and replay them.

``record`` runs a shipped scenario embedded, in this process, and keeps what
:meth:`cosim.control.fleet.Fleet.step` was given at every step: the time, the
world snapshot, every vehicle's state, plan and revision, and the filter's warm
starts. ``fleet_at`` rebuilds a fleet in the state of one recorded step (with the scenario's
relation rule: the snapshot's lanes, movements and sizes are recorded), so the
fused and the per-substep path can be run on the same real inputs (tests and
benches), step by step: the states are not identical from step to step, so the
warm starts do not always hit.

    python bench/fleet_replay.py four_way_dense 60 /tmp/dense60.pkl
"""

from __future__ import annotations

import pickle
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.control.fleet import Fleet, Snapshot, Vehicle  # noqa: E402
from cosim.runtime.launcher import make_fleet, run_scenario  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from planner import Trajectory  # noqa: E402


@dataclass(frozen=True)
class StepInput:
    """What one ``Fleet.step`` call was given (vehicles sorted by id)."""

    t0: float
    world: Snapshot
    ids: tuple[str, ...]
    X: np.ndarray  # (N, 6)
    U: np.ndarray  # (N, 2)
    udot: np.ndarray  # (N, 2)
    revisions: tuple[int, ...]
    warm_ids: tuple[str, ...]
    warm: np.ndarray  # (len(warm_ids), 2)


@dataclass(frozen=True)
class Recording:
    scenario: str
    seconds: float
    overrides: dict
    steps: list[StepInput]
    plans: dict[tuple[str, int], dict[str, np.ndarray]]  # (id, revision) -> trajectory arrays


def record(scenario: str, seconds: float, overrides: dict | None = None) -> Recording:
    """Run ``scenario`` embedded for ``seconds`` and keep every fleet step's input."""
    overrides = {**(overrides or {}), "run.duration": float(seconds)}
    sc = load_scenario(scenario, overrides)
    steps: list[StepInput] = []
    plans: dict[tuple[str, int], dict[str, np.ndarray]] = {}
    # every step goes through step_columns (Fleet.step included); a tree without it: step
    name = "step_columns" if hasattr(Fleet, "step_columns") else "step"
    original = getattr(Fleet, name)

    def capture(self: Fleet, t0: float, world: Snapshot):
        ids = tuple(sorted(self.vehicles))
        if ids and self.vehicles[ids[0]].id != "warm-up":
            vs = [self.vehicles[i] for i in ids]
            for v in vs:
                plans.setdefault((v.id, v.revision), v.trajectory.to_arrays())
            steps.append(
                StepInput(
                    t0,
                    Snapshot(
                        world.X.copy(),
                        world.U.copy(),
                        world.automated.copy(),
                        dict(world.rows),
                        None if world.fallback is None else world.fallback.copy(),
                        None if world.lanes is None else list(world.lanes),
                        None if world.movements is None else list(world.movements),
                        None if world.sizes is None else world.sizes.copy(),
                    ),
                    ids,
                    np.array([v.X for v in vs]),
                    np.array([v.U for v in vs]),
                    np.array([v.udot for v in vs]),
                    tuple(v.revision for v in vs),
                    tuple(self._warm_ids),
                    self._warm.copy(),
                )
            )
        return original(self, t0, world)

    setattr(Fleet, name, capture)
    try:
        with tempfile.TemporaryDirectory(prefix="fleet_replay_") as out:
            run_scenario(sc, Path(out))
    finally:
        setattr(Fleet, name, original)
    return Recording(scenario, float(seconds), overrides, steps, plans)


def save(rec: Recording, path: Path) -> None:
    """Pickle of plain data (dicts, tuples, arrays): loadable whoever defined the classes."""
    steps = [
        {
            **{k: v for k, v in vars(s).items() if k != "world"},
            "world": vars(s.world),
        }
        for s in rec.steps
    ]
    data = {**vars(rec), "steps": steps}
    Path(path).write_bytes(pickle.dumps(data, protocol=pickle.HIGHEST_PROTOCOL))


def load(path: Path) -> Recording:
    data = pickle.loads(Path(path).read_bytes())
    steps = [StepInput(**{**s, "world": Snapshot(**s["world"])}) for s in data["steps"]]
    return Recording(**{**data, "steps": steps})


def make_replay_fleet(rec: Recording, fused: bool) -> Fleet:
    """A fleet of the recording's scenario (tracker, filter, substeps, relation rule), empty."""
    sc = load_scenario(rec.scenario, rec.overrides)
    f = make_fleet(sc, sc.cbf_enabled)
    return Fleet(f.kernel, f.safety, f.dt, f.substeps, fused=fused, rule=f.rule)


def fleet_at(fleet: Fleet, rec: Recording, k: int, trajectories: dict | None = None) -> Fleet:
    """Put ``fleet`` in the state of recorded step ``k`` (vehicles, plans, warm starts).

    ``trajectories`` caches the rebuilt :class:`Trajectory` per (id, revision).
    """
    s = rec.steps[k]
    cache = {} if trajectories is None else trajectories
    same = tuple(sorted(fleet.vehicles)) == s.ids and all(
        fleet.vehicles[vid].revision == r for vid, r in zip(s.ids, s.revisions, strict=True)
    )
    if same:  # keep the reference batch, as a running fleet does between re-plans
        for q, vid in enumerate(s.ids):
            v = fleet.vehicles[vid]
            v.X, v.U, v.udot = s.X[q].copy(), s.U[q].copy(), s.udot[q].copy()
        fleet._warm_ids = s.warm_ids
        fleet._warm = s.warm.copy()
        return fleet
    fleet.vehicles = {}
    for q, vid in enumerate(s.ids):
        key = (vid, s.revisions[q])
        if key not in cache:
            cache[key] = Trajectory.from_arrays(rec.plans[key])
        fleet.add(Vehicle(vid, s.X[q].copy(), s.U[q].copy(), s.udot[q].copy(), cache[key], key[1]))
    fleet._warm_ids = s.warm_ids
    fleet._warm = s.warm.copy()
    return fleet


def main(argv: list[str]) -> int:
    scenario, seconds, path = argv[0], float(argv[1]), Path(argv[2])
    rec = record(scenario, seconds)
    save(rec, path)
    print(f"{len(rec.steps)} steps, {len(rec.plans)} plans -> {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))


def outcome_mix(steps) -> dict[str, int]:
    """Vehicle-substeps per filter outcome, from ``Fleet.step`` results (10 substeps each)."""
    mix = {"inactive": 0, "active": 0, "hold": 0, "infeasible": 0, "invalid": 0}
    for s in steps:
        for name in ("active", "hold", "infeasible", "invalid"):
            mix[name] += getattr(s, name)
    return mix


OUTCOMES = ("inactive", "active", "hold", "infeasible")  # a step's class, mildest first


def step_outcome(mix: dict[str, int]) -> str:
    """The class of a step: its most severe outcome of any vehicle-substep (infeasible, then
    hold, then active; inactive when the filter changed nothing)."""
    for kind in ("infeasible", "hold", "active"):
        if mix.get(kind, 0) > 0:
            return kind
    return "inactive"


def time_replay(rec: Recording, repeats: int = 3) -> dict:
    """Per recorded step, ``Fleet.step`` of the fused and of the per-substep path on the
    step's recorded input, alternating which goes first; wall and CPU (process) time.

    Returns per path the medians over the steps of: ms per SUMO step, us per vehicle
    and SUMO step, us per vehicle-substep (wall and CPU), the compiled part's
    NR / QP split (``nr_us``, ``qp_us``), the same times by the steps' outcome class
    (:func:`step_outcome`: inactive, active, hold, infeasible), and the outcome mix of the
    replayed vehicle-substeps.
    """
    paths = {"fused": make_replay_fleet(rec, True), "per_substep": make_replay_fleet(rec, False)}
    plans: dict = {name: {} for name in paths}
    samples: dict = {name: {"wall": [], "cpu": [], "nr": [], "qp": [], "n": []} for name in paths}
    mix: dict[str, int] = {}
    kinds: dict[int, str] = {}  # step -> its outcome class (step_outcome)
    substeps = paths["fused"].substeps
    for k, s in enumerate(rec.steps):  # once untimed: every kernel loaded
        for name, f in paths.items():
            fleet_at(f, rec, k, plans[name]).step(s.t0, s.world)
        if k > 2:
            break
    for r in range(repeats):
        for k, s in enumerate(rec.steps):
            order = list(paths) if (k + r) % 2 == 0 else list(paths)[::-1]
            for name in order:
                f = fleet_at(paths[name], rec, k, plans[name])
                w0, c0 = time.perf_counter(), time.process_time()
                out = f.step(s.t0, s.world)
                w1, c1 = time.perf_counter(), time.process_time()
                d = samples[name]
                d["wall"].append(w1 - w0)
                d["cpu"].append(c1 - c0)
                d["nr"].append(out[0].nr_us)
                d["qp"].append(out[0].qp_us)
                d["n"].append(len(out))
                d.setdefault("k", []).append(k)
                if r == 0 and name == "fused":
                    step_mix = outcome_mix(out)
                    kinds[k] = step_outcome(step_mix)
                    for key, v in step_mix.items():
                        mix[key] = mix.get(key, 0) + v
    mix["inactive"] = sum(len(s.ids) for s in rec.steps) * substeps - sum(mix.values())
    result = {}
    for name, d in samples.items():
        n = np.asarray(d["n"], dtype=float)
        wall, cpu = np.asarray(d["wall"]), np.asarray(d["cpu"])
        result[name] = {
            "ms_per_step_wall": float(np.median(wall)) * 1e3,
            "ms_per_step_cpu": float(np.median(cpu)) * 1e3,
            "us_per_vehicle_step_wall": float(np.median(wall / n)) * 1e6,
            "us_per_vehicle_step_cpu": float(np.median(cpu / n)) * 1e6,
            "us_per_vehicle_substep_wall": float(np.median(wall / n)) * 1e6 / substeps,
            "nr_us_per_vehicle_substep": float(np.median(d["nr"])),
            "qp_us_per_vehicle_substep": float(np.median(d["qp"])),
            "by_outcome": {
                kind: {
                    "steps": int(sel.sum()) // repeats,
                    "us_per_vehicle_step_wall": float(np.median(wall[sel] / n[sel])) * 1e6,
                    "ms_per_step_wall": float(np.median(wall[sel])) * 1e3,
                }
                for kind in OUTCOMES
                if (sel := np.array([kinds[k] == kind for k in d["k"]], dtype=bool)).any()
            },
        }
    result["mean_vehicles"] = float(np.mean([len(s.ids) for s in rec.steps]))
    result["steps"] = len(rec.steps)
    result["passes"] = repeats
    result["outcome_mix_vehicle_substeps"] = mix
    return result


def print_replay(r: dict, scenario: str, seconds: float) -> None:
    """The table of :func:`time_replay`: both paths, then the times by outcome class
    beside the outcome mix."""
    print(
        f"filtered fleet step on {r['steps']} steps replayed from {seconds:g} s of {scenario} "
        f"({r['mean_vehicles']:.1f} vehicles on average; medians over the steps of "
        f"{r['passes']} passes)"
    )
    print(
        f"{'path':12s}{'ms/step':>9s}{'cpu ms':>9s}{'us/veh-step':>13s}{'cpu us':>9s}"
        f"{'us/veh-sub':>12s}{'NR us':>8s}{'QP us':>8s}"
    )
    for name in ("fused", "per_substep"):
        p = r[name]
        print(
            f"{name:12s}{p['ms_per_step_wall']:9.3f}{p['ms_per_step_cpu']:9.3f}"
            f"{p['us_per_vehicle_step_wall']:13.1f}{p['us_per_vehicle_step_cpu']:9.1f}"
            f"{p['us_per_vehicle_substep_wall']:12.2f}{p['nr_us_per_vehicle_substep']:8.2f}"
            f"{p['qp_us_per_vehicle_substep']:8.2f}"
        )
    f, b = r["fused"], r["per_substep"]
    print(
        f"per_substep / fused: wall {b['ms_per_step_wall'] / f['ms_per_step_wall']:.2f}, "
        f"cpu {b['ms_per_step_cpu'] / max(f['ms_per_step_cpu'], 1e-9):.2f}"
    )
    mix = r["outcome_mix_vehicle_substeps"]
    print(
        "by the step's most severe outcome (steps; fused / per_substep us per vehicle and "
        "SUMO step, wall) beside the vehicle-substeps of each outcome:"
    )
    for kind in OUTCOMES:
        fk, bk = f["by_outcome"].get(kind), b["by_outcome"].get(kind)
        times = (
            f"{fk['steps']:5d} steps {fk['us_per_vehicle_step_wall']:8.1f} / "
            f"{bk['us_per_vehicle_step_wall']:8.1f} us"
            if fk and bk
            else f"{0:5d} steps {'-':>8s} / {'-':>8s}   "
        )
        print(f"  {kind:11s}{times}   vehicle-substeps {mix.get(kind, 0)}")
    if mix.get("invalid"):
        print(f"  invalid    vehicle-substeps {mix['invalid']}")
