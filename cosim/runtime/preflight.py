"""Every check ``cosim run`` runs before it writes anything, also ``cosim check``.

The loader has checked the keys, the files, their XML, the junction id and type and the
vTypes (:func:`cosim.scenario.loader.load_scenario`); here the network and the demand are
checked with SUMO's own tools (:mod:`cosim.sumo.checks`): duarouter expands the demand
into a scratch folder exactly as the run will (same seed, same end), so a demand that
duarouter refuses is reported before a run folder exists.
"""

from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np

from cosim.runtime.junctions import scenario_junction
from cosim.scenario.loader import Scenario
from cosim.sumo.checks import (
    ERROR,
    WARNING,
    Finding,
    check_demand,
    check_network,
    check_signals,
)
from planner.conflicts import extended_polyline, footprint_gaps
from planner.path import SmoothPath
from planner.routes import build_route

TURN_SAMPLE_M = 0.1  # sampling step of the curvature along a movement's junction part
RUN_WIDE_STEP_M = 0.05  # integration step of run_wide, by distance driven
RUN_WIDE_GAIN_M = 4.0  # run_wide's return length: the peak is within 3 % for 3-6 m
RUN_WIDE_BEFORE_M = 10.0  # run_wide starts on the incoming lane this far before the junction
RUN_WIDE_AFTER_M = 20.0  # and follows the outgoing lane this far, where it rejoins the path

__all__ = ["errors_of", "preflight", "run_wide"]


def preflight(scenario: Scenario) -> list[Finding]:
    """Findings of the network and demand checks (errors first)."""
    findings: list[Finding] = []
    for junction in scenario.control_zone.ids:  # every controlled junction
        for finding in check_network(
            scenario.files.net,
            junction,
            scenario.envelope,
            vehicle_width=scenario.planner.vehicle_width,
            lateral_margin=scenario.planner.lateral_margin,
            vehicle_length=scenario.planner.vehicle_length,
            reference_to_front=scenario.planner.reference_to_front,
        ):
            if finding not in findings:  # a road between two junctions is found by both
                findings.append(finding)
    if not errors_of(findings):
        for junction in scenario.control_zone.ids:
            findings += check_turns(scenario, junction)
            if scenario.control_zone.traffic_light == "obey":
                findings += check_signals(scenario.files.net, junction)
    with tempfile.TemporaryDirectory(prefix="cosim-check-") as work:
        findings += check_demand(
            scenario.files.net,
            scenario.files.routes,
            scenario.automated_types,
            Path(work),
            scenario.run.seed,
            scenario.run.duration,
        )
    return sorted(findings, key=lambda f: f.severity != ERROR)


def errors_of(findings: list[Finding]) -> list[Finding]:
    """The findings that stop a run."""
    return [f for f in findings if f.severity == ERROR]


def check_turns(scenario: Scenario, junction: str) -> list[Finding]:
    """Findings for the movements whose planned path bends more sharply than the vehicle
    can steer: curvature above ``tan(limits.delta_max) / (plant.lf + plant.lr)``.

    The tracker then saturates its steering and runs wide of the plan, which the planner
    does not see (it knows arc lengths, not lateral offsets). :func:`run_wide` estimates
    where the car goes; an error where its footprint then comes within
    ``safety.lateral_clearance`` of a lane where other cars queue (the incoming lanes of
    the other approaches) or of a movement the rule relates as beside (no conflict area:
    the planner lets the two pass at once, and the filter has no row for a turning beside
    pair, docs/safety_filter.md): the rule cannot be met there (docs/your_network.md,
    "What the checks refuse"). A sharp movement that reaches nothing is a warning.
    """
    geometry = scenario_junction(scenario, junction)
    wheelbase = scenario.plant.lf + scenario.plant.lr
    limit = math.tan(scenario.limits.delta_max) / wheelbase
    steers = (
        f"tan(limits.delta_max = {scenario.limits.delta_max:g} rad) / wheelbase "
        f"{wheelbase:.2f} m = {limit:.3f} 1/m"
    )
    half_width = 0.5 * scenario.planner.vehicle_width
    length = scenario.planner.vehicle_length
    front = scenario.planner.reference_to_front
    extent = max(front, length - front)
    clearance = scenario.envelope.lateral_clearance
    crossing = {frozenset((c.movement_a, c.movement_b)) for c in geometry.conflicts}
    sharp = []
    errors = []
    for movement in geometry.movements:
        route = build_route(movement, geometry, scenario.planner)
        s = np.arange(route.entry, route.exit, TURN_SAMPLE_M)
        if s.size == 0:
            continue
        kappa = float(np.max(np.abs(route.path.curvature(s))))
        if kappa <= limit * (1.0 + 1e-9):
            continue
        start = max(0.0, route.entry - RUN_WIDE_BEFORE_M)
        end = route.exit + RUN_WIDE_AFTER_M
        wide, points, headings = run_wide(route.path, start, end, limit)
        s_plan = np.arange(start, end, TURN_SAMPLE_M)
        plan_points = route.path.point(s_plan)
        plan_psi = route.path.heading(s_plan)
        plan_headings = np.column_stack([np.cos(plan_psi), np.sin(plan_psi)])
        others: list[tuple[str, np.ndarray]] = [
            (f"lane {lane.id}, where cars queue for the junction", lane.shape)
            for lane in {m.incoming.id: m.incoming for m in geometry.movements}.values()
            if lane.edge_id != movement.incoming.edge_id
        ]
        others += [
            (
                f"the path of {other.id}, which the rule relates as beside it",
                extended_polyline(other, extent),
            )
            for other in geometry.movements
            if other.id != movement.id
            and frozenset((movement.id, other.id)) not in crossing
            and other.incoming.id != movement.incoming.id
            and other.outgoing.id != movement.outgoing.id
        ]
        reached = []
        for name, polyline in others:
            gap = float(np.min(footprint_gaps(points, headings, polyline, half_width, extent)))
            planned = footprint_gaps(plan_points, plan_headings, polyline, half_width, extent)
            if gap < clearance <= float(np.min(planned)):
                reached.append((gap, name))
        if not reached:
            sharp.append(f"{movement.id} {kappa:.3f} 1/m")
            continue
        reaches = "; ".join(
            f"{name} ({f'overlaps it by {-gap:.2f} m' if gap < 0.0 else f'{gap:.2f} m from it'})"
            for gap, name in sorted(reached)[:3]
        )
        errors.append(
            Finding(
                ERROR,
                f"junction {junction}: movement {movement.id} (from lane {movement.incoming.id} "
                f"to lane {movement.outgoing.id}) bends at {kappa:.3f} 1/m, more sharply than "
                f"the vehicle steers ({steers}); at that limit the vehicle runs an estimated "
                f"{wide:.1f} m wide of its path and its footprint reaches {reaches}; the safety "
                f"rule asks for safety.lateral_clearance = {clearance:g} m "
                "between footprints beside each other, and the planner and the filter do not "
                "see the run-wide: the rule cannot be met on this geometry. Expected a larger "
                "junction corner radius, a median or wider lanes between the directions, or a "
                "larger steering limit (limits.delta_max) in the vehicle "
                '(docs/your_network.md, "What the checks refuse")',
            )
        )
    if not sharp:
        return errors
    return [
        *errors,
        Finding(
            WARNING,
            f"junction {junction}: {len(sharp)} movement(s) bend more "
            f"sharply than the vehicle steers ({steers}): {', '.join(sharp)}; the vehicle "
            "runs wide of its plan there, which can "
            "lock the junction where another movement passes close by (docs/your_network.md, "
            '"Tested networks": wider corners or a larger limits.delta_max)',
        ),
    ]


def run_wide(
    path: SmoothPath, start: float, end: float, kappa_max: float
) -> tuple[float, np.ndarray, np.ndarray]:
    """Largest lateral deviation [m] from ``path`` of a kinematic car that starts on it at
    arc length ``start`` and follows it to ``end`` with its curvature clipped to
    ``kappa_max`` [1/m], and the car's positions (k, 2) and unit headings (k, 2).

    The car steers ``kappa_path - e / L^2 - 2 sin(e_psi) / L`` (lateral error ``e``,
    heading error ``e_psi``, critically damped over ``RUN_WIDE_GAIN_M``), integrated in
    the path's frame by distance driven: a car that steers on its present error and does
    not cut the corner. On the skewed four-way it gives 2.1 m for the 0.41 1/m right turn,
    where the NR tracker ran 1.9 m wide with the filter off (docs/your_network.md, "What
    the checks refuse").
    """
    gain_e, gain_psi = 1.0 / RUN_WIDE_GAIN_M**2, 2.0 / RUN_WIDE_GAIN_M
    s, e, e_psi, driven = start, 0.0, 0.0, 0.0
    wide = 0.0
    at: list[tuple[float, float, float]] = []
    while s < end and driven < 4.0 * (end - start):
        kappa = float(path.curvature(s))
        command = min(max(kappa - gain_e * e - gain_psi * math.sin(e_psi), -kappa_max), kappa_max)
        along = math.cos(e_psi) / max(1.0 - kappa * e, 1e-3)
        s += along * RUN_WIDE_STEP_M
        e += math.sin(e_psi) * RUN_WIDE_STEP_M
        e_psi += (command - kappa * along) * RUN_WIDE_STEP_M
        driven += RUN_WIDE_STEP_M
        wide = max(wide, abs(e))
        at.append((s, e, e_psi))
    track = np.array(at)
    tangent = path.tangent(track[:, 0])
    tangent /= np.hypot(tangent[:, 0], tangent[:, 1])[:, None]
    normal = np.column_stack([-tangent[:, 1], tangent[:, 0]])
    points = path.point(track[:, 0]) + track[:, 1:2] * normal
    psi = path.heading(track[:, 0]) + track[:, 2]
    return wide, points, np.column_stack([np.cos(psi), np.sin(psi)])
