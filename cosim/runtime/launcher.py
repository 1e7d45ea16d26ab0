"""The launcher: one co-simulation run from a scenario to its report (:func:`run_scenario`).

Embedded (the default): sim, planner and one fleet in one process, talking over one
Zenoh session (peer mode, loopback, no multicast scouting) exactly as they would
across processes; the sim pumps the in-process fleet while it waits for the step's
answer, so the run is deterministic and follows the distributed run's code path.
Distributed: the same sim and planner, with fleets spawned as ``cosim fleet``
processes (``fleets=N``) or started by hand (``fleets="external"``).

The run folder's layout is :mod:`cosim.report.run_folder`'s.
"""

from __future__ import annotations

import datetime as dt
import gc
import json
import logging
import signal
import subprocess
import sys
import threading
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from types import FrameType
from typing import Any

from cbf import SafetyFilter
from cosim.bus import messages as msg
from cosim.bus.config import BusConfig, free_port
from cosim.bus.keys import Keys
from cosim.bus.session import Bus
from cosim.control.fleet import Fleet
from cosim.control.relations import PairRule
from cosim.errors import FleetError, UsageError
from cosim.report.recorder import Recorder
from cosim.report.run_folder import (
    DEPARTURES_FILE,
    JUNCTIONS_FILE,
    OUTPUT_FILES,
    manifest,
    run_name,
    write_json,
    write_report,
)
from cosim.runtime.defaults import (
    DEFAULT_DEADLINE_S,
    DEFAULT_EMBEDDED_DEADLINE_S,
    DEFAULT_FLEET_TIMEOUT_S,
)
from cosim.runtime.fleet_node import FleetNode
from cosim.runtime.junctions import scenario_junctions
from cosim.runtime.planner_node import PlannerNode
from cosim.runtime.planner_remote import PlannerClients
from cosim.runtime.roster import region_partition
from cosim.runtime.sim_node import SimNode
from cosim.runtime.watchdog import Deadlock, Watchdog
from cosim.runtime.zone import District
from cosim.safety.lanes import LANES_FILE
from cosim.scenario.loader import Scenario
from cosim.sumo.bridge import SumoBridge
from cosim.sumo.demand import expand_demand, needs_expansion
from cosim.sumo.departures import DepartureGuard
from cosim.sumo.junction import lane_relations
from planner import CrossingPlanner, JunctionGeometry
from planner.signals import SignalTimes
from tracker.fleet_kernel import FleetKernel
from tracker.rival_laws import rival_law

log = logging.getLogger(__name__)

EMBEDDED_FLEET = "fleet-0"
PLANNER_MODES = ("embedded", "spawn", "external")
CHILD_EXIT_S = 10.0
SIGINT_GRACE_S = 0.5  # wall seconds a step has to end after SIGINT before it is broken off
SIGINT_REPEAT_S = 0.1  # then KeyboardInterrupt is raised again this often until it lands


@dataclass(frozen=True)
class RunOutcome:
    """Where a run went and whether it met the safety spec."""

    run_dir: Path
    report: dict
    passed: bool


def make_fleet(scenario: Scenario, cbf_enabled: bool) -> Fleet:
    """The fleet computation of a scenario; its filter's rows follow the relation rule
    (the network's lanes, the envelope's rule: :mod:`cosim.control.relations`)."""
    kernel = FleetKernel(scenario.plant, scenario.predictor, scenario.tracker, scenario.limits)
    safety = SafetyFilter(scenario.cbf) if cbf_enabled else None
    law = None
    if scenario.rival_law is not None:  # tracker.law = pure_pursuit | stanley | mpc
        law = rival_law(scenario.rival_law, scenario.predictor, scenario.limits)
    rule = None
    if safety is not None:
        rule = PairRule(
            lane_relations(scenario.files.net),
            scenario.envelope.rule_params(),
            margin=scenario.cbf.margin,
            braking_decel=scenario.cbf.braking_decel,
            barrier_offset=scenario.cbf.barrier_offset,
        )
    return Fleet(kernel, safety, scenario.run.dt_ctrl, scenario.run.substeps, law=law, rule=rule)


def spawned_fleet_names(count: int) -> list[str]:
    """Names of the ``count`` fleet processes a run spawns."""
    return [f"fleet-{i + 1}" for i in range(count)]


def fleet_regions(geometries: Sequence[JunctionGeometry], fleets: int | str) -> dict[str, str]:
    """Junction -> fleet of a run with ``fleets`` spawned fleets (``--fleets N``): the
    district split in west-to-east strips (:func:`cosim.runtime.roster.region_partition`);
    none for the embedded run, external fleets (their names are not known) or one junction."""
    if not isinstance(fleets, int) or fleets < 2:
        return {}
    centres = {g.junction_id: (float(g.center[0]), float(g.center[1])) for g in geometries}
    return region_partition(centres, spawned_fleet_names(fleets))


def fleet_process_command(name: str, config: BusConfig, fleet: str) -> list[str]:
    """Command line of a fleet process joining run ``name`` the way the sim's bus is set up.

    Peer mode: the fleet connects to the sim's listening endpoint. Client mode: it
    connects, as a client too, to the same router(s) as the sim. The sim's ``-c FILE``
    goes along (its endpoints overridden by these flags): the spawned nodes run with the
    sim's Zenoh settings (``transport/unicast/lowlatency`` helps only on both ends). Its
    own certificate is ``<folder>/<fleet>.crt``.
    """
    cmd = [sys.executable, "-m", "cosim", "fleet", "--run", name, "--name", fleet]
    return [*cmd, *_joining_flags(config)]


def _joining_flags(config: BusConfig) -> list[str]:
    """Zenoh flags of a spawned node joining the sim's bus: peer mode connects to the
    sim's listening endpoint, client mode to the same routers; the sim's Zenoh settings
    file and security folder go along."""
    flags: list[str] = []
    if config.mode == "client":
        flags += ["-m", "client"]
        for endpoint in config.connect:
            flags += ["-e", endpoint]
    else:
        proto = "tls" if config.security is not None else "tcp"
        flags += ["-e", (config.listen or config.connect)[0], "-l", f"{proto}/127.0.0.1:0"]
    if config.config_file is not None:
        flags += ["-c", str(Path(config.config_file).resolve())]
    if config.security is not None:
        flags += ["--secure", str(Path(config.security.folder).resolve())]
    return [*flags, "--no-multicast-scouting"]


class _StopOnSigint:
    """SIGINT sets a flag the stepping loop checks once per step, and arms an alarm.

    A KeyboardInterrupt raised inside a Zenoh callback that runs inline (in a
    ``put``, embedded bus) is caught by zenoh-python and lost; a flag is not. A step
    that takes long (a slow planner update) would hold the flag for its whole length,
    so the SIGINT also arms a SIGALRM after ``SIGINT_GRACE_S`` that raises
    KeyboardInterrupt wherever the step is, repeated every ``SIGINT_REPEAT_S`` until one
    lands outside a callback (the run then stops within about a second). Outside the
    main thread (tests calling :func:`run_scenario` from a thread) the default handling
    stays.
    """

    def __init__(self) -> None:
        self.requested = False
        self._previous: Callable[[int, FrameType | None], Any] | int | None = None
        self._previous_alarm: Callable[[int, FrameType | None], Any] | int | None = None

    def _handler(self, signum: int, frame: FrameType | None) -> None:
        self.requested = True
        signal.setitimer(signal.ITIMER_REAL, SIGINT_GRACE_S, SIGINT_REPEAT_S)

    @staticmethod
    def _alarm(signum: int, frame: FrameType | None) -> None:
        raise KeyboardInterrupt

    def __enter__(self) -> _StopOnSigint:
        if threading.current_thread() is threading.main_thread():
            self._previous = signal.signal(signal.SIGINT, self._handler)
            self._previous_alarm = signal.signal(signal.SIGALRM, self._alarm)
        return self

    def __exit__(self, *exc: object) -> None:
        if self._previous is not None:
            signal.setitimer(signal.ITIMER_REAL, 0.0)
            signal.signal(signal.SIGINT, self._previous)
            signal.signal(signal.SIGALRM, self._previous_alarm)


def junctions_json(geometries: Sequence[JunctionGeometry]) -> dict[str, object]:
    """``junctions.json``: each controlled junction's centre [m] and its movements'
    junction entry, exit and length [m] (raw arc lengths), for the per-junction report."""
    return {
        g.junction_id: {
            "center": list(g.center),
            "movements": {m.id: [m.junction_entry, m.junction_exit, m.length] for m in g.movements},
        }
        for g in geometries
    }


def demand_file(scenario: Scenario, out_dir: Path) -> Path:
    """The explicit vehicles of the run: the route file itself, or duarouter's expansion
    of its trips, flows and distributions into ``out_dir`` (:mod:`cosim.sumo.demand`)."""
    routes = scenario.files.routes
    if not needs_expansion(routes):
        return routes
    return expand_demand(
        scenario.files.net, routes, out_dir, scenario.run.seed, scenario.run.duration
    )


def make_bridge(scenario: Scenario, out_dir: Path) -> SumoBridge:
    """The SUMO bridge of a run, its outputs in ``out_dir`` and its departures guarded."""
    routes = demand_file(scenario, out_dir)
    return SumoBridge(
        scenario.files.sumocfg,
        out_dir,
        scenario.run.dt_sumo,
        scenario.run.seed,
        scenario.automated_types,
        output_files=OUTPUT_FILES,
        ssm=scenario.run.ssm_device,
        departures=DepartureGuard.from_envelope(routes, out_dir, scenario.envelope),
        net=scenario.files.net,
    )


def planner_process_command(name: str, config: BusConfig, junction: str) -> list[str]:
    """Command line of a planner process for ``junction`` joining run ``name`` (peer mode:
    it connects to the sim's listening endpoint; client mode: to the same routers); its
    own certificate is ``<folder>/planner-<junction>.crt``."""
    cmd = [sys.executable, "-m", "cosim", "planner", "--run", name, "--junction", junction]
    return [*cmd, *_joining_flags(config)]


class ChildProcesses:
    """Child processes ``{name: command}``, each logging to ``<log_dir>/<name>.log``
    (the folder made only when there is one); on exit they get ``CHILD_EXIT_S`` to end."""

    def __init__(self, commands: dict[str, list[str]], log_dir: Path) -> None:
        self.commands, self.log_dir = commands, log_dir
        self.children: list[subprocess.Popen] = []

    def __enter__(self) -> ChildProcesses:
        if self.commands:
            self.log_dir.mkdir(exist_ok=True)
        for name, command in self.commands.items():
            with (self.log_dir / f"{name}.log").open("wb") as log_file:
                self.children.append(
                    subprocess.Popen(
                        command,
                        stdout=log_file,
                        stderr=subprocess.STDOUT,
                        cwd=Path(__file__).resolve().parents[2],
                    )
                )
        return self

    def __exit__(self, *exc: object) -> None:
        for child in self.children:
            try:
                child.wait(timeout=CHILD_EXIT_S)
            except subprocess.TimeoutExpired:
                child.kill()
                child.wait()


class PlannerProcesses(ChildProcesses):
    """One ``cosim planner`` process per junction of ``junctions``, each logging to
    ``<run folder>/planners/<junction>.log``."""

    def __init__(self, name: str, config: BusConfig, junctions: Sequence[str], log_dir: Path):
        super().__init__({j: planner_process_command(name, config, j) for j in junctions}, log_dir)


class FleetProcesses(ChildProcesses):
    """``count`` ``cosim fleet`` processes joining run ``name``, each logging to
    ``<run folder>/fleets/<fleet>.log``."""

    def __init__(self, name: str, config: BusConfig, count: int, log_dir: Path) -> None:
        fleets = spawned_fleet_names(count)
        super().__init__({f: fleet_process_command(name, config, f) for f in fleets}, log_dir)


def watch_for_deadlock(sim: SimNode, watchdog: Watchdog) -> Deadlock | None:
    """Feed the step SUMO just made to ``watchdog``; on a deadlock, say so and record it."""
    view = sim.last_view
    vehicles = {vid: (v.x_front, v.y_front, v.speed) for vid, v in view.vehicles.items()}
    found = watchdog.update(view.time, vehicles, len(view.arrived))
    if found is not None:
        log.warning("%s", found.describe())
        sim.recorder.event(
            sim.step_index - 1, view.time, " ".join(found.cycle), "deadlock", found.describe()
        )
    return found


def step_until(
    sim: SimNode,
    steps: int,
    duration: float,
    progress: Callable[[float, float, dict], None] | None,
    watchdog: Watchdog | None = None,
) -> bool:
    """Step the sim ``steps`` times; True if SIGINT broke the loop off first (or the
    watchdog found a deadlock: ``watchdog.fired``)."""
    stop = _StopOnSigint()
    # what exists before the first step (the network, the scenario's tables, the loaded
    # kernels) lives the whole run: frozen, the collector's full passes during the loop
    # skip it (their cost: docs/measured.md, marg20). Collection does not change any
    # result, only when memory is reclaimed.
    gc.freeze()
    try:
        with stop:
            for _ in range(steps):
                if stop.requested:
                    raise KeyboardInterrupt
                row = sim.step()
                if progress is not None:
                    progress(row["t"], duration, row)
                if watchdog is not None and watch_for_deadlock(sim, watchdog) is not None:
                    return True
    except KeyboardInterrupt:  # Ctrl-C / SIGINT: stop here, keep a readable record
        log.warning(
            "interrupted at t = %.1f s; the record and report are partial", sim.step_index * sim.dt
        )
        return True
    finally:
        gc.unfreeze()
    return False


def end_run(bus: Bus, keys: Keys, sim: SimNode, local: Sequence[Callable[[], int]]) -> None:
    """Tell every node the run is over, then count what arrived too late for the last step."""
    sim.watch.flush()  # the last steps' spacing, before the end
    end = msg.RunEnd(
        schema=msg.SCHEMA,
        run=keys.run,
        step=sim.step_index,
        t=sim.step_index * sim.dt,
        reason="complete",
    )
    bus.put(keys.end, msg.encode(end))
    for pump in local:
        pump()
    sim.drain_leftovers()


def write_departures(out_dir: Path, guard: DepartureGuard, t_end: float) -> None:
    """``departures.json``: how long each held vehicle waited, and who never got in."""
    write_json(
        out_dir / DEPARTURES_FILE,
        {
            "held_s": guard.held_s,  # vehicle -> seconds it waited beyond its depart time
            "not_inserted": [d.id for d in guard.pending if d.depart <= t_end],
        },
    )


def obey_signals(
    bridge: SumoBridge, planner: CrossingPlanner, junction: str, recorder: Recorder
) -> None:
    """Keep the lights of ``junction`` and hand the planner each movement's green.

    SUMO's ``G`` (priority) and ``g`` (permissive) are green; the planner's own conflict
    areas keep the permissive turns clear of oncoming traffic. One ``signals_obeyed``
    event per light, with its cycle.
    """
    links = bridge.signal_programs(junction)
    signals = {
        movement: SignalTimes(link.start, tuple((d, c in "Gg") for d, c in link.phases))
        for movement, link in links.items()
        if movement in planner.routes
    }
    planner.obey_signals(signals)
    for tls in sorted({link.tls for link in links.values()}):
        phases = next(link.phases for link in links.values() if link.tls == tls)
        cycle = sum(d for d, _ in phases)
        movements = sum(1 for m, link in links.items() if link.tls == tls and m in signals)
        log.info("traffic light %s obeyed: %d movements, cycle %.1f s", tls, movements, cycle)
        recorder.event(
            0,
            0.0,
            "",
            "signals_obeyed",
            f"traffic light {tls}: {movements} movements, cycle {cycle:g} s",
        )


def run_scenario(
    scenario: Scenario,
    out_dir: Path,
    name: str | None = None,
    progress: Callable[[float, float, dict], None] | None = None,
    argv: list[str] | None = None,
    bus_config: BusConfig | None = None,
    fleets: int | str = 0,
    deadline: float = DEFAULT_DEADLINE_S,
    fleet_timeout: float = DEFAULT_FLEET_TIMEOUT_S,
    announce: Callable[[str], None] | None = None,
    planners: str = "embedded",
) -> RunOutcome:
    """Run ``scenario`` for ``scenario.run.duration`` seconds into ``out_dir``.

    Parameters
    ----------
    fleets : int or "external"
        0: the embedded default (one in-process fleet); N > 0: spawn N
        ``cosim fleet`` processes; "external": wait for fleets started by hand.
    deadline : float
        Wall seconds a fleet has to answer a step (distributed runs).
    fleet_timeout : float
        Wall seconds to wait for the fleets to appear at the start.
    planners : {"embedded", "spawn", "external"}
        The junctions' planners in the sim's process (default), one ``cosim planner``
        process per junction spawned by the run, or started by hand
        (:mod:`cosim.runtime.planner_remote`).
    """
    if planners not in PLANNER_MODES:
        raise UsageError(f"planners = {planners!r}: expected one of {', '.join(PLANNER_MODES)}")
    name = name or run_name()
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / "config.json", scenario.resolved())
    man = {
        **manifest(scenario, name, argv),
        "fleets": fleets,
        "planners": planners,
        "defaulted": list(scenario.defaulted),
    }
    write_json(out_dir / "manifest.json", man)
    write_json(out_dir / LANES_FILE, lane_relations(scenario.files.net).to_json())  # for the report
    geometries = scenario_junctions(scenario)
    district = District(geometries)
    regions = fleet_regions(geometries, fleets)
    if regions:
        man["regions"] = regions
        write_json(out_dir / "manifest.json", man)
    write_json(out_dir / JUNCTIONS_FILE, junctions_json(geometries))  # for the report
    keys = Keys(name)
    recorder = Recorder(out_dir)
    bridge = make_bridge(scenario, out_dir)
    wall0 = time.perf_counter()
    config = bus_config or BusConfig()
    remote = planners != "embedded"
    if remote and scenario.control_zone.traffic_light == "obey":
        # a planner process is not handed the programme (obey_signals runs in the sim)
        raise UsageError(
            f"planners = {planners!r} with control_zone.traffic_light = 'obey': "
            "expected planners = 'embedded' (the signal programme is handed to planners "
            "in the sim's process only)"
        )
    if (fleets != 0 or remote) and config.mode == "peer" and config.listen is None:
        proto = "tls" if config.security is not None else "tcp"
        config = replace(config, listen=(f"{proto}/127.0.0.1:{free_port()}",))
    spawned = fleets if isinstance(fleets, int) else 0
    fleet_nodes: list[FleetNode] = []
    # embedded: sim and fleet share the session; a put hands the sample to the
    # other node's inbox before it returns (cosim/bus/session.py)
    with Bus(config, inline=fleets == 0) as bus:
        # the token before the scenario: whoever could fetch the scenario then sees a live sim
        bus.token(keys.alive("sim"))
        bus.serve(keys.scenario, json.dumps(scenario.resolved()).encode())
        planner_node = PlannerNode(
            bus,
            keys,
            [CrossingPlanner(g, scenario.planner) for g in geometries],
            on_event=recorder.event,
        )
        if fleets == 0:
            fleet = make_fleet(scenario, scenario.cbf_enabled)
            fleet_nodes.append(FleetNode(bus, keys, EMBEDDED_FLEET, fleet, scenario.run.dt_sumo))
        local = [node.pump for node in fleet_nodes]
        clients = None
        if remote:
            clients = PlannerClients(
                bus,
                keys,
                scenario.control_zone.ids,
                local_nodes=local,
                deadline=deadline,
                on_event=recorder.event,
                make_planner=lambda j: PlannerNode(
                    bus,
                    keys,
                    CrossingPlanner(
                        geometries[scenario.control_zone.ids.index(j)], scenario.planner
                    ),
                    on_event=recorder.event,
                ),
                movements={g.junction_id: [m.id for m in g.movements] for g in geometries},
            )
        sim = SimNode(
            bus,
            keys,
            bridge,
            district,
            scenario,
            recorder,
            local_nodes=local,
            planner=planner_node.handle if clients is None else clients,
            deadline=deadline if fleets != 0 else DEFAULT_EMBEDDED_DEADLINE_S,
            regions=regions,
        )
        spawn = scenario.control_zone.ids if planners == "spawn" else ()
        with (
            FleetProcesses(name, config, spawned, out_dir / "fleets"),
            PlannerProcesses(name, config, spawn, out_dir / "planners"),
        ):
            if clients is not None:
                if planners == "external" and announce is not None:
                    announce(
                        f"waiting up to {fleet_timeout:g} s for the planners: cosim planner "
                        f"--run {name} --junction J -e <this sim's endpoint> (listening on "
                        f"{', '.join(config.listen or ())}), J in "
                        f"{', '.join(scenario.control_zone.ids)}"
                    )
                up = clients.wait_for_planners(fleet_timeout)
                if len(up) < len(scenario.control_zone.ids):
                    missing = [j for j in scenario.control_zone.ids if j not in up]
                    raise FleetError(
                        f"the planner(s) of {', '.join(missing)} did not join run {name!r} "
                        f"within {fleet_timeout:g} s (logs: {out_dir / 'planners'})"
                    )
            want = max(spawned, 1)
            if fleets == "external" and announce is not None:
                announce(
                    f"waiting up to {fleet_timeout:g} s for fleets: cosim fleet --run {name} "
                    f"-e <this sim's endpoint> (listening on {', '.join(config.listen or ())})"
                )
            live = sim.wait_for_fleets(want, fleet_timeout)
            if len(live) < want:
                raise FleetError(
                    f"{len(live)} of {want} fleet(s) joined run {name!r} within "
                    f"{fleet_timeout:g} s; expected {want} (fleet logs: {out_dir / 'fleets'})"
                )
            bridge.start()
            for junction in scenario.control_zone.ids:
                if scenario.control_zone.traffic_light == "obey":
                    obey_signals(bridge, planner_node.planners[junction], junction, recorder)
                    continue
                for tls in bridge.signals_off(junction):
                    log.info("traffic light %s switched off: the planner takes over", tls)
                    recorder.event(0, 0.0, "", "signals_off", f"traffic light {tls}")
            try:
                steps = round(scenario.run.duration / scenario.run.dt_sumo)
                watchdog = Watchdog(scenario.run.deadlock_timeout, leaders=bridge.leaders)
                ended = step_until(sim, steps, scenario.run.duration, progress, watchdog)
            finally:
                bridge.close()
                end_run(bus, keys, sim, local)
                rows = recorder.close()
    wall = time.perf_counter() - wall0
    rejected = {
        "sim": sim.rejected.as_dict(),
        **{f.name: f.rejected.as_dict() for f in fleet_nodes},
        **({"sim-planners": clients.rejected.as_dict()} if clients is not None else {}),
    }
    if bridge.departures is not None:
        write_departures(out_dir, bridge.departures, sim.step_index * sim.dt)
    interrupted = ended and watchdog.fired is None  # SIGINT, not the watchdog
    man.update(complete=not ended, interrupted=interrupted, record_rows=rows)
    if watchdog.fired is not None:  # ended by the watchdog
        man.update(deadlock=watchdog.fired.describe())
    write_json(out_dir / "manifest.json", man)
    # pyarrow.compute and the report's figures load after the run, not before its first step
    from cosim.report.builder import build_report

    report = build_report(
        out_dir,
        scenario,
        wall_s=wall,
        rejected=rejected,
        cbf_enabled=scenario.cbf_enabled,
        complete=not ended,  # an ended-early run's partial record does not pass
        deadline_misses=sim.deadline_misses,
    )
    write_report(out_dir, report)
    man.update(finished_utc=dt.datetime.now(dt.UTC).isoformat(timespec="seconds"), wall_s=wall)
    write_json(out_dir / "manifest.json", man)
    return RunOutcome(out_dir, report, bool(report["pass"]) and not ended)
