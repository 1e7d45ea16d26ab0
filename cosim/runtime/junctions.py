"""The scenario's controlled junctions, read from its network as the run reads them.

The launcher, the preflight, a planner process, the set-up cache and the benches that
replay the planner alone all need the same :class:`~cosim.sumo.junction.JunctionGeometry`
(the conflict areas depend on the vehicle's footprint and the rule's lateral clearance):
they take it from here, so a bench cannot plan on other conflict areas than the run.
"""

from __future__ import annotations

from typing import Any

from cosim.errors import ScenarioError
from cosim.scenario.loader import Scenario
from cosim.sumo.junction import JunctionGeometry, read_junction


def read_arguments(scenario: Scenario) -> dict[str, Any]:
    """The keyword arguments of :func:`~cosim.sumo.junction.read_junction` for a run of
    ``scenario``: the planner's footprint and margin, the rule's lateral clearance."""
    return {
        "vehicle_width": scenario.planner.vehicle_width,
        "lateral_margin": scenario.planner.lateral_margin,
        "lateral_clearance": scenario.envelope.lateral_clearance,
        "vehicle_length": scenario.planner.vehicle_length,
        "reference_to_front": scenario.planner.reference_to_front,
    }


def scenario_junction(scenario: Scenario, junction: str | None = None) -> JunctionGeometry:
    """Geometry of ``junction`` (default: the scenario's first controlled junction)."""
    ids = tuple(scenario.control_zone.ids)
    if junction is None:
        junction = ids[0]
    elif junction not in ids:
        raise ScenarioError(
            f"junction {junction!r}: expected one of the scenario's controlled junctions "
            f"{', '.join(ids)}"
        )
    return read_junction(scenario.files.net, junction, **read_arguments(scenario))


def scenario_junctions(scenario: Scenario) -> list[JunctionGeometry]:
    """Geometry of every controlled junction, in ``control_zone.ids`` order."""
    return [scenario_junction(scenario, j) for j in scenario.control_zone.ids]
