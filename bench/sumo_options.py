"""What SUMO's side of a co-simulation step costs, by option, on a replayed run.

    python bench/sumo_options.py SCENARIO|DIR [--steps 1200] [--repeat 3] [--json]

SUMO alone (its own drivers, the route file's vehicles) is run once untimed, and every
vehicle's pose and speed is kept per step. Each variant then runs the same route file
again with every vehicle placed at its recorded pose as the co-simulation places the
vehicles it controls (speed mode 0, ``setSpeed``, ``moveToXY`` with ``keepRoute`` 1), so
each variant steps the same traffic. Timed per step, the main thread's CPU
(``time.thread_time``): SUMO's ``simulationStep`` and the Python calls around it (the
read of every vehicle and the placing).

The variants start from the co-simulation's own command line
(:meth:`cosim.sumo.bridge.SumoBridge.command`: collision checks on junctions, tripinfo,
statistic and emissions outputs) and its SSM device (the bridge's vType parameters, on
every type the scenario lists as automated), and take one thing away at a time:

* ``co-simulation``: all of it, every vehicle's six values read by one getter each,
  as :meth:`cosim.sumo.bridge.SumoBridge.step` reads them;
* ``without the SSM device``;
* ``without collision checks on junctions``;
* ``without the emissions device``;
* ``subscriptions instead of getters``: the same six values by a subscription per
  vehicle (``getAllSubscriptionResults``), as the bridge read them before 2026-12-21;
* ``SUMO alone``: no placing, no read, no outputs (the traffic's own cost).

Printed per variant: medians over ``--repeat`` rounds (the variants interleaved in each
round) of the CPU ms per step of ``simulationStep`` and of the calls, microseconds per
vehicle present, and the ratio of the total to the co-simulation's. ``--json``: the
last line is one JSON object of the same figures.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import libsumo
from libsumo import constants as tc

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.run_folder import OUTPUT_FILES  # noqa: E402
from cosim.scenario.loader import load_scenario  # noqa: E402
from cosim.sumo import bridge as sumo_bridge  # noqa: E402

SUBSCRIBED = (
    tc.VAR_POSITION,
    tc.VAR_ANGLE,
    tc.VAR_SPEED,
    tc.VAR_ACCELERATION,
    tc.VAR_LANE_ID,
    tc.VAR_LANEPOSITION,
)
VARIANTS = (
    "co-simulation",
    "without the SSM device",
    "without collision checks on junctions",
    "without the emissions device",
    "subscriptions instead of getters",
    "SUMO alone",
)


def _drop(cmd: list[str], option: str) -> list[str]:
    """``cmd`` without ``option`` and its value."""
    i = cmd.index(option)
    return cmd[:i] + cmd[i + 2 :]


def _command(sumocfg: Path, out: Path, seed: int, variant: str) -> list[str]:
    bridge = sumo_bridge.SumoBridge(sumocfg, out, 0.1, seed, (), output_files=OUTPUT_FILES)
    cmd = [*_drop(bridge.command(), "--no-warnings"), "--no-warnings", "true"]
    if variant == "SUMO alone":
        return ["sumo", "-c", str(sumocfg), "--step-length", "0.1", "--seed", str(seed),
                "--time-to-teleport", "-1", "--no-step-log", "true", "--no-warnings", "true",
                "--duration-log.disable", "true"]  # fmt: skip
    if variant == "without collision checks on junctions":
        cmd = _drop(cmd, "--collision.check-junctions")
    if variant == "without the emissions device":
        cmd = _drop(cmd, "--device.emissions.probability")
    return cmd


def record_poses(sumocfg: Path, seed: int, steps: int) -> list[dict[str, tuple]]:
    libsumo.start(_command(sumocfg, Path(tempfile.mkdtemp()), seed, "SUMO alone"))
    poses = []
    try:
        for _ in range(steps):
            libsumo.simulationStep()
            v = libsumo.vehicle
            poses.append(
                {i: (*v.getPosition(i), v.getAngle(i), v.getSpeed(i)) for i in v.getIDList()}
            )
    finally:
        libsumo.close()
    return poses


def run_variant(
    variant: str, sumocfg: Path, seed: int, automated: tuple[str, ...], poses: list[dict]
) -> tuple[float, float]:
    """CPU seconds of simulationStep and of the calls around it, over the replay."""
    with tempfile.TemporaryDirectory(prefix="sumo_options_") as out:
        libsumo.start(_command(sumocfg, Path(out), seed, variant))
        try:
            if variant not in ("SUMO alone", "without the SSM device"):
                known = set(libsumo.vehicletype.getIDList())
                for type_id in automated or tuple(known):
                    if type_id in known:
                        for key, value in sumo_bridge._SSM_TYPE_PARAMS.items():
                            libsumo.vehicletype.setParameter(type_id, key, value)
            step_cpu = call_cpu = 0.0
            subscribed: set[str] = set()
            for k in range(len(poses) - 1):
                t0 = time.thread_time()
                libsumo.simulationStep()
                t1 = time.thread_time()
                step_cpu += t1 - t0
                if variant == "SUMO alone":
                    continue
                ids = libsumo.vehicle.getIDList()
                if variant == "subscriptions instead of getters":
                    for vid in ids:
                        if vid not in subscribed:
                            libsumo.vehicle.subscribe(vid, SUBSCRIBED)
                            subscribed.add(vid)
                    libsumo.vehicle.getAllSubscriptionResults()
                else:
                    v = libsumo.vehicle
                    for vid in ids:
                        v.getPosition(vid), v.getAngle(vid), v.getSpeed(vid)
                        v.getAcceleration(vid), v.getLaneID(vid), v.getLanePosition(vid)
                nxt = poses[k + 1]
                for vid in ids:
                    p = nxt.get(vid)
                    if p is not None:
                        libsumo.vehicle.setSpeedMode(vid, 0)
                        libsumo.vehicle.setSpeed(vid, p[3])
                        libsumo.vehicle.moveToXY(
                            vid, "", -1, p[0], p[1], p[2], sumo_bridge.KEEP_ROUTE
                        )
                call_cpu += time.thread_time() - t1
        finally:
            libsumo.close()
    return step_cpu, call_cpu


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scenario", help="a shipped scenario's name or a scenario folder")
    ap.add_argument("--steps", type=int, default=1200)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    scenario = load_scenario(args.scenario)
    sumocfg = scenario.files.sumocfg
    if sumocfg is None:
        raise SystemExit(f"{args.scenario}: expected a scenario with a .sumocfg")
    seed = scenario.run.seed
    automated = tuple(scenario.automated_types)
    load0 = os.getloadavg()
    poses = record_poses(sumocfg, seed, args.steps)
    vehicles = statistics.mean(len(p) for p in poses[1:]) or 1.0
    rounds: dict[str, list[tuple[float, float]]] = {v: [] for v in VARIANTS}
    for _ in range(args.repeat):
        for variant in VARIANTS:
            rounds[variant].append(run_variant(variant, sumocfg, seed, automated, poses))
    n = len(poses) - 1
    figures = {}
    for variant in VARIANTS:
        step_ms = statistics.median(s for s, _ in rounds[variant]) * 1e3 / n
        call_ms = statistics.median(c for _, c in rounds[variant]) * 1e3 / n
        figures[variant] = {"simulation_step_ms": step_ms, "calls_ms": call_ms,
                            "total_ms": step_ms + call_ms}  # fmt: skip
    full = figures["co-simulation"]["total_ms"]
    print(
        f"{args.scenario}: {n} steps replayed, {vehicles:.1f} vehicles on average, "
        f"{args.repeat} rounds; load average {load0[0]:.1f} -> {os.getloadavg()[0]:.1f}"
    )
    print(
        "| variant | simulationStep CPU ms | calls CPU ms | us per vehicle (total) "
        "| total / co-simulation |"
    )
    print("| --- | --- | --- | --- | --- |")
    for variant, f in figures.items():
        f["us_per_vehicle"] = f["total_ms"] * 1e3 / vehicles
        f["ratio"] = f["total_ms"] / full
        print(
            f"| {variant} | {f['simulation_step_ms']:.3f} | {f['calls_ms']:.3f} | "
            f"{f['us_per_vehicle']:.1f} | {f['ratio']:.2f} |"
        )
    if args.json:
        print(json.dumps({"scenario": args.scenario, "steps": n, "vehicles": vehicles,
                          "variants": figures}))  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
