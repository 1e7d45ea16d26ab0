"""Record the fleet's inputs of every step of a real run, and replay them.

``record`` runs a shipped scenario embedded, in this process, and keeps what
:meth:`cosim.control.fleet.Fleet.step` was given at every step: the time, the
world snapshot, every vehicle's state, plan and revision, and the filter's warm
starts. ``fleet_at`` rebuilds a fleet in the state of one recorded step, so the
fused and the per-substep path can be run on the same real inputs (tests and
benches), step by step: the states are not identical from step to step, so the
warm starts do not always hit.

    python bench/fleet_replay.py four_way_dense 60 /tmp/dense60.pkl
"""

from __future__ import annotations

import pickle
import sys
import tempfile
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
    """A fleet of the recording's scenario (tracker, filter, substeps), empty."""
    sc = load_scenario(rec.scenario, rec.overrides)
    f = make_fleet(sc, sc.cbf_enabled)
    return Fleet(f.kernel, f.safety, f.dt, f.substeps, fused=fused)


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
