"""Shared fixtures: the four_way junction read from its built .net.xml."""

from __future__ import annotations

from pathlib import Path

import pytest

from cosim.sumo.junction import read_junction
from planner.geometry import JunctionGeometry
from planner.parameters import PlannerParams
from planner.scheduler import CrossingPlanner

NET = Path(__file__).resolve().parents[2] / "sumo_scenarios" / "four_way" / "four_way.net.xml"


@pytest.fixture(scope="session")
def geometry() -> JunctionGeometry:
    return read_junction(NET, "C", vehicle_width=1.8, lateral_margin=0.4)


@pytest.fixture(scope="session")
def params() -> PlannerParams:
    return PlannerParams()


@pytest.fixture(scope="session")
def shared_planner(geometry: JunctionGeometry, params: PlannerParams) -> CrossingPlanner:
    """A planner whose routes are reused (build once); tests must not call update on it."""
    return CrossingPlanner(geometry, params)
