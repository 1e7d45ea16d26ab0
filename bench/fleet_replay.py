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
    original = Fleet.step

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

    Fleet.step = capture  # type: ignore[method-assign]
    try:
        with tempfile.TemporaryDirectory(prefix="fleet_replay_") as out:
            run_scenario(sc, Path(out))
    finally:
        Fleet.step = original  # type: ignore[method-assign]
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


def time_replay(rec: Recording, repeats: int = 3) -> dict:
    """Per recorded step, ``Fleet.step`` of the fused and of the per-substep path on the
    step's recorded input, alternating which goes first; wall and CPU (process) time.

    Returns per path the medians over the steps of: ms per SUMO step, us per vehicle
    and SUMO step, us per vehicle-substep (wall and CPU), the compiled part's
    NR / QP split (``nr_us``, ``qp_us``), and the outcome mix of the replayed steps.
    """
    paths = {"fused": make_replay_fleet(rec, True), "per_substep": make_replay_fleet(rec, False)}
    plans: dict = {name: {} for name in paths}
    samples: dict = {name: {"wall": [], "cpu": [], "nr": [], "qp": [], "n": []} for name in paths}
    mix: dict[str, int] = {}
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
                if r == 0 and name == "fused":
                    for key, v in outcome_mix(out).items():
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
        }
    result["mean_vehicles"] = float(np.mean([len(s.ids) for s in rec.steps]))
    result["steps"] = len(rec.steps)
    result["outcome_mix_vehicle_substeps"] = mix
    return result
