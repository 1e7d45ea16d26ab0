"""Intersection crossing planner: lane geometry, FCFS scheduling, trajectories.

A pure library (numpy only).
"""

from planner.errors import (
    GeometryError,
    ParameterError,
    PlannerError,
    ScheduleError,
    TrajectoryError,
)
from planner.geometry import ConflictArea, JunctionGeometry, Lane, Movement
from planner.parameters import PlannerParams
from planner.scheduler import (
    CrossingPlanner,
    ExitVehicle,
    Occupancy,
    Overrun,
    Plan,
    PlannerUpdate,
    VehicleState,
)
from planner.speed_profile import ProfileStatus, SpeedProfile
from planner.trajectory import Trajectory, TrajectoryBatch

__all__ = [
    "ConflictArea",
    "CrossingPlanner",
    "ExitVehicle",
    "GeometryError",
    "JunctionGeometry",
    "Lane",
    "Movement",
    "Occupancy",
    "Overrun",
    "ParameterError",
    "Plan",
    "PlannerError",
    "PlannerParams",
    "PlannerUpdate",
    "ProfileStatus",
    "ScheduleError",
    "SpeedProfile",
    "Trajectory",
    "TrajectoryBatch",
    "TrajectoryError",
    "VehicleState",
]
