"""The one module that owns libsumo: start, step, read, write back, close.

SUMO runs headless with the options that keep evidence (docs/cosim.md, "SUMO options"):

* ``--collision.check-junctions true --collision.action warn
  --collision.mingap-factor 0``: physical collisions (overlapping bodies, also on
  junctions) are detected and recorded, nothing is removed; a gap below the
  vType's minGap is not a collision (the 5 m centre spacing leaves 0.2 m
  between bumpers of 4.8 m cars, and our own check measures spacing);
* ``--time-to-teleport -1``: no teleports (a stuck vehicle stays stuck, visibly);
* the SSM device on the automated vehicle types only (TTC, DRAC, PET);
* ``tripinfo`` (with the trips unfinished at the end and the emissions device on every
  vehicle), ``collision``, ``statistic`` and ``ssm`` outputs and SUMO's log in the run
  folder;
* with a :class:`DepartureGuard` (``cosim run`` always has one) the sim, not SUMO,
  inserts the route file's vehicles, each once its entry is safe for the automated
  stack (SUMO gets the file's vTypes and routes only).

Positions here are SUMO's own (front bumper, degrees clockwise from north);
:mod:`cosim.sumo.frames` converts them. A vehicle under co-simulation control gets
speed mode 0 and lane-change mode 0 (SUMO neither brakes nor changes lanes for
it), is placed by ``moveToXY`` on its route (``keepRoute=1``) and has its speed
set, so SUMO-driven vehicles see its true position and speed. Released vehicles
get SUMO's default modes back and continue under SUMO's driver model.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sys
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import libsumo
import numpy as np
from libsumo import _libsumo
from libsumo import constants as tc

from cosim.errors import SumoError
from cosim.sumo.departures import DepartureGuard

log = logging.getLogger(__name__)

SPEED_MODE_DEFAULT = 31
LANE_CHANGE_MODE_DEFAULT = 1621
KEEP_ROUTE = 1  # moveToXY: map onto the vehicle's route
SSM_MEASURES = "TTC DRAC PET"
_SSM_TYPE_PARAMS = {
    "has.ssm.device": "true",
    "device.ssm.measures": SSM_MEASURES,
    "device.ssm.thresholds": "3.0 3.0 2.0",
    "device.ssm.range": "50.0",
    "device.ssm.extratime": "5.0",
    "device.ssm.trajectories": "false",
    "device.ssm.geo": "false",
    "device.ssm.write-positions": "false",
    "device.ssm.write-lane-positions": "false",
    "device.ssm.exclude-conflict-types": "",
    "device.ssm.mdrac.prt": "1.0",
}
SUMO_OUTPUTS = ("tripinfo", "collision", "statistic", "ssm", "log")  # kinds SUMO writes


@contextlib.contextmanager
def _quiet_stdout() -> Iterator[None]:
    """SUMO prints its banner and statistics on file descriptor 1; they go to the log."""
    sys.stdout.flush()
    try:
        saved = os.dup(1)
    except OSError:  # no real stdout (embedded interpreter)
        yield
        return
    try:
        with open(os.devnull, "wb") as null:
            os.dup2(null.fileno(), 1)
            yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)


class SumoVehicle(NamedTuple):
    """One vehicle as SUMO reports it after a step (SUMO frame).

    Immutable; a named tuple because the bridge makes one per vehicle and step.
    """

    id: str
    type_id: str
    x_front: float  # m
    y_front: float  # m
    angle_deg: float  # degrees clockwise from north
    speed: float  # m/s
    accel: float  # m/s^2
    lane: str
    lane_pos: float  # m, front bumper along the lane


@dataclass
class StepView:
    """What one SUMO step produced."""

    time: float
    vehicles: dict[str, SumoVehicle]
    departed: list[str]
    arrived: list[str]
    collisions: list[tuple[str, str, str]]  # (collider, victim, type)


class LinkSignal(NamedTuple):
    """One link's fixed-time signal: the light, when its cycle began [s], and the cycle's
    ``(duration [s], signal character)`` phases from then (:meth:`SumoBridge.signal_programs`)."""

    tls: str
    start: float
    phases: tuple[tuple[float, str], ...]


class SumoBridge:
    """libsumo session of one run.

    Parameters
    ----------
    sumocfg : Path or None
        The scenario's SUMO configuration; None: SUMO is started with ``-n net`` (and
        the departure guard's routes) instead.
    out_dir : Path
        Run folder; SUMO's outputs are written there.
    dt_sumo : float
        Step length [s] (overrides the sumocfg).
    seed : int
        SUMO ``--seed``.
    automated_types : tuple of str
        vType ids under co-simulation control (equipped with the SSM device).
    output_files : mapping of str to str
        File name in ``out_dir`` of each of SUMO's outputs (:data:`SUMO_OUTPUTS`; the run
        folder's layout, :data:`cosim.report.run_folder.OUTPUT_FILES`).
    extra_args : tuple of str
        More SUMO options (appended last).
    ssm : bool
        Equip the automated types with the SSM device (``run.ssm_device``); False: no
        vehicle has it and SUMO writes no SSM output.
    departures : cosim.departures.DepartureGuard, optional
        The sim inserts the route file's vehicles itself, each once its entry is safe
        (SUMO gets the routes without vehicles); without it SUMO inserts them.
    """

    def __init__(
        self,
        sumocfg: Path | None,
        out_dir: Path,
        dt_sumo: float,
        seed: int,
        automated_types: tuple[str, ...],
        *,
        output_files: Mapping[str, str],
        extra_args: tuple[str, ...] = (),
        ssm: bool = True,
        departures: DepartureGuard | None = None,
        net: Path | None = None,
    ) -> None:
        self.sumocfg = Path(sumocfg) if sumocfg is not None else None
        self.net = Path(net) if net is not None else None
        if self.sumocfg is None and self.net is None:
            raise SumoError("SumoBridge: expected a sumocfg or a net file")
        self.out_dir = Path(out_dir).resolve()  # SUMO resolves relative outputs against the sumocfg
        self.dt_sumo = float(dt_sumo)
        self.seed = int(seed)
        self.automated_types = tuple(automated_types)
        missing = [k for k in SUMO_OUTPUTS if k not in output_files]
        if missing:
            raise SumoError(
                f"output_files lacks {missing} (expected a file name for each of {SUMO_OUTPUTS})"
            )
        self.output_files = dict(output_files)
        self.extra_args = tuple(extra_args)
        self.ssm = ssm
        self.departures = departures  # a cosim.departures.DepartureGuard, or SUMO inserts
        self._open = False
        self._types: dict[str, str] = {}
        self._routes: dict[str, tuple[str, ...]] = {}
        self._dims: dict[str, tuple[float, float]] = {}
        self._moved = False

    def command(self) -> list[str]:
        """The SUMO command line of this run."""
        out = self.out_dir
        source = ["-c", str(self.sumocfg)] if self.sumocfg else ["-n", str(self.net)]
        cmd = [
            "sumo",
            *source,
            "--step-length",
            repr(self.dt_sumo),
            "--seed",
            str(self.seed),
            "--collision.check-junctions",
            "true",
            "--collision.action",
            "warn",
            "--collision.mingap-factor",
            "0",
            "--time-to-teleport",
            "-1",
            "--tripinfo-output",
            str(out / self.output_files["tripinfo"]),
            "--tripinfo-output.write-unfinished",
            "true",
            "--device.emissions.probability",
            "1",
            "--collision-output",
            str(out / self.output_files["collision"]),
            "--statistic-output",
            str(out / self.output_files["statistic"]),
            "--log",
            str(out / self.output_files["log"]),
            "--no-step-log",
            "true",
            "--duration-log.disable",
            "true",
            "--device.ssm.probability",
            "0",
            "--device.ssm.file",
            str(out / self.output_files["ssm"]),
            "--no-warnings",
            "false",
        ]
        if self.departures is not None:  # vTypes and routes only: the sim adds the vehicles
            cmd += ["--route-files", str(self.departures.without_vehicles)]
        return cmd + list(self.extra_args)

    def start(self) -> None:
        """Start SUMO (raises SumoError with SUMO's message)."""
        if self._open:
            raise SumoError("SUMO is already running in this process")
        self.out_dir.mkdir(parents=True, exist_ok=True)
        try:
            with _quiet_stdout():
                libsumo.start(self.command())
        except Exception as exc:
            raise SumoError(f"SUMO did not start with {self.sumocfg or self.net}: {exc}") from None
        self._open = True
        if self.ssm:
            known = set(libsumo.vehicletype.getIDList())
            for type_id in self.automated_types:
                if type_id not in known:
                    continue  # distributions define types lazily; checked at departure
                for key, value in _SSM_TYPE_PARAMS.items():
                    libsumo.vehicletype.setParameter(type_id, key, value)

    def signals_off(self, junction_id: str) -> list[str]:
        """Switch off every traffic light controlling ``junction_id`` for the run (SUMO's
        ``off`` program: the junction's links become uncontrolled and the planner takes
        over); returns the ids of the lights switched off."""
        off = []
        for tls in libsumo.trafficlight.getIDList():
            if junction_id in libsumo.trafficlight.getControlledJunctions(tls):
                libsumo.trafficlight.setProgram(tls, "off")
                off.append(tls)
        return off

    def signal_programs(self, junction_id: str) -> dict[str, LinkSignal]:
        """The fixed-time programme of every light controlling ``junction_id``, per link.

        Keyed by movement id ``"<incoming lane>><outgoing lane>"``; each value gives the
        time the current phase began and the cycle's phases from it, with the link's
        signal character (SUMO's ``G g y r ...``). Raises SumoError for a programme that
        is not fixed-time (actuated, delay-based, NEMA: its green is not known ahead).
        Call after :meth:`start`.
        """
        out: dict[str, LinkSignal] = {}
        for tls in libsumo.trafficlight.getIDList():
            if junction_id not in libsumo.trafficlight.getControlledJunctions(tls):
                continue
            program = libsumo.trafficlight.getProgram(tls)
            logic = next(
                (
                    x
                    for x in libsumo.trafficlight.getAllProgramLogics(tls)
                    if x.programID == program
                ),
                None,
            )
            if logic is None or logic.type != tc.TRAFFICLIGHT_TYPE_STATIC:
                kind = "missing" if logic is None else f"type {logic.type}"
                raise SumoError(
                    f"<tlLogic id='{tls}' programID='{program}'>: {kind}: expected a static "
                    "(fixed-time) programme for control_zone.traffic_light = 'obey' (its green "
                    "times must be known ahead; or set it to 'off')"
                )
            index = libsumo.trafficlight.getPhase(tls)
            phases = list(logic.phases)
            order = phases[index:] + phases[:index]
            begun = libsumo.trafficlight.getNextSwitch(tls) - float(phases[index].duration)
            for link, connections in enumerate(libsumo.trafficlight.getControlledLinks(tls)):
                for incoming, outgoing, _via in connections:
                    out[f"{incoming}>{outgoing}"] = LinkSignal(
                        tls, begun, tuple((float(p.duration), p.state[link]) for p in order)
                    )
        return out

    @property
    def time(self) -> float:
        """Current SUMO time [s]."""
        return float(libsumo.simulation.getTime())

    def step(self) -> StepView:
        """Advance SUMO by one step and read every vehicle."""
        try:
            if self.departures is not None:
                self.departures.release(self.time + self.dt_sumo)
            libsumo.simulationStep()
        except Exception as exc:
            raise SumoError(f"SUMO step at t = {self.time:.2f} s failed: {exc}") from None
        self._moved = False
        v = libsumo.vehicle
        departed = list(libsumo.simulation.getDepartedIDList())
        for vid in departed:
            self._types[vid] = v.getTypeID(vid)
            self._routes[vid] = tuple(v.getRoute(vid))
            self._dims[vid] = (v.getLength(vid), v.getWidth(vid))
        arrived = list(libsumo.simulation.getArrivedIDList())
        collisions = [(c.collider, c.victim, c.type) for c in libsumo.simulation.getCollisions()]
        # One getter per value, not a subscription: libsumo computes every subscription's
        # results inside simulationStep, which costs more than the getters
        # (bench/sumo_options.py); the values and the vehicles' order are the same. The
        # getters are the compiled functions libsumo.vehicle's wrappers pass through to
        # (the same calls without a Python frame each, seven per vehicle and step).
        types = self._types
        vehicles = {}
        position = _libsumo.vehicle_getPosition
        angle = _libsumo.vehicle_getAngle
        speed = _libsumo.vehicle_getSpeed
        accel = _libsumo.vehicle_getAcceleration
        lane = _libsumo.vehicle_getLaneID
        lane_pos = _libsumo.vehicle_getLanePosition
        for vid in _libsumo.vehicle_getIDList():
            x, y = position(vid, False)
            vehicles[vid] = SumoVehicle(
                vid,
                types[vid],
                x,
                y,
                angle(vid),
                speed(vid),
                accel(vid),
                lane(vid),
                lane_pos(vid),
            )
        for vid in arrived:
            self._types.pop(vid, None)
        return StepView(self.time, vehicles, departed, arrived, collisions)

    def route(self, vehicle_id: str) -> tuple[str, ...]:
        """Edges of the vehicle's route (read at departure)."""
        return self._routes[vehicle_id]

    def dimensions(self, vehicle_id: str) -> tuple[float, float]:
        """Length and width [m] (read at departure)."""
        return self._dims[vehicle_id]

    def forget(self, vehicle_id: str) -> None:
        """Drop cached data of a vehicle that has left."""
        self._routes.pop(vehicle_id, None)
        self._dims.pop(vehicle_id, None)

    def take_control(self, vehicle_id: str) -> None:
        """SUMO stops driving ``vehicle_id``: no speed checks, no lane changes."""
        libsumo.vehicle.setSpeedMode(vehicle_id, 0)
        libsumo.vehicle.setLaneChangeMode(vehicle_id, 0)

    def release_control(self, vehicle_id: str, hold_speed: float | None = None) -> None:
        """Hand ``vehicle_id`` back to SUMO's driver model.

        With ``hold_speed`` [m/s] SUMO keeps that speed (still braking where its safety
        checks ask for it, speed mode default) instead of resuming its own acceleration;
        the sim uses it at the end of the control zone, the last metres before the exit
        lane ends, so a vehicle leaving the network goes on as its controller left it.
        """
        libsumo.vehicle.setSpeed(vehicle_id, -1.0 if hold_speed is None else hold_speed)
        libsumo.vehicle.setSpeedMode(vehicle_id, SPEED_MODE_DEFAULT)
        libsumo.vehicle.setLaneChangeMode(vehicle_id, LANE_CHANGE_MODE_DEFAULT)

    def move(
        self,
        vehicle_ids: list[str],
        x_front: np.ndarray,
        y_front: np.ndarray,
        angle_deg: np.ndarray,
        speed: np.ndarray,
    ) -> list[str]:
        """Place controlled vehicles (SUMO frame) for the next step; returns ids SUMO refused."""
        refused = []
        self._moved = bool(vehicle_ids)
        # libsumo.vehicle's setSpeed and moveToXY pass through to these (moveToXY packing
        # its arguments on the way)
        set_speed, move_to = _libsumo.vehicle_setSpeed, _libsumo.vehicle_moveToXY
        poses = zip(
            vehicle_ids,
            np.asarray(x_front, dtype=float).tolist(),
            np.asarray(y_front, dtype=float).tolist(),
            np.asarray(angle_deg, dtype=float).tolist(),
            np.asarray(speed, dtype=float).tolist(),
            strict=True,
        )
        for vid, x, y, angle, v in poses:
            try:
                set_speed(vid, max(0.0, v))
                move_to(vid, "", -1, x, y, angle, KEEP_ROUTE)
            except libsumo.TraCIException as exc:
                log.warning("SUMO refused to move %s: %s", vid, exc)
                refused.append(vid)
        return refused

    def leaders(self, vehicle_ids: Iterable[str], within: float) -> dict[str, str]:
        """Each vehicle's leader as SUMO sees it: the nearest vehicle ahead on its lane or,
        past the lane's end, on the lanes its route takes next (across the junction),
        within ``within`` metres (the gap SUMO reports, front bumper to rear bumper less
        ``minGap``) [m]; "" for none (or a vehicle SUMO no longer knows)."""
        found: dict[str, str] = {}
        for vid in vehicle_ids:
            try:
                leader = libsumo.vehicle.getLeader(vid, within)
            except libsumo.TraCIException:
                leader = None
            # SUMO searches at least to the end of the lanes it looks at, so a leader
            # beyond ``within`` can come back
            near = leader is not None and bool(leader[0]) and float(leader[1]) <= within
            found[vid] = str(leader[0]) if leader is not None and near else ""
        return found

    def lane_shapes(self) -> dict[str, list[tuple[float, float]]]:
        """Centre-line shape of every non-internal lane (for maps and dashboards)."""
        return {
            lane: [tuple(p) for p in libsumo.lane.getShape(lane)]
            for lane in libsumo.lane.getIDList()
        }

    def pending(self) -> int:
        """Vehicles still to be inserted or running."""
        return int(libsumo.simulation.getMinExpectedNumber())

    def close(self) -> None:
        """Close SUMO (flushes its outputs); safe to call twice."""
        if self._open:
            try:
                if self._moved:
                    # libsumo keeps pending moveToXY requests across close() and applies
                    # them to freed vehicles in the next simulation of this process
                    # (a segfault): apply them with one last step first
                    libsumo.simulationStep()
                with _quiet_stdout():
                    libsumo.close()
            finally:
                self._open = False
