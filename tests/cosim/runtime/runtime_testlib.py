"""Shared helpers of the sim node's stage tests (not a test module): a synthetic
junction without SUMO.

Imported by basename: pytest's default ``prepend`` import mode puts this directory
on ``sys.path`` (there is deliberately no ``__init__.py`` under ``tests/``).

The junction ``C`` has one approach ``W_0`` (x from -100 m to -5 m on y = 0) and two
movements from it: straight on to ``E_0`` (arc length 200 m, junction from 95 m to
105 m) and left to ``N_0``.
"""

from __future__ import annotations

import numpy as np

from planner import JunctionGeometry, Movement
from planner.geometry import Lane

APPROACH_M = 95.0  # length of the approach lane W_0 = arc length of the junction entry
JUNCTION_M = 10.0  # length of the straight internal lane
EXIT_M = 95.0  # length of the exit lane E_0


def lane(
    lane_id: str, points: list[tuple[float, float]], edge: str, internal: bool = False
) -> Lane:
    shape = np.array(points, dtype=float)
    length = float(np.hypot(*np.diff(shape, axis=0).T).sum())
    return Lane(lane_id, shape, length, 13.9, edge, internal)


def junction() -> JunctionGeometry:
    west = lane("W_0", [(-100.0, 0.0), (-5.0, 0.0)], "W")
    straight = Movement(
        "W_0>E_0",
        (
            west,
            lane(":C_0_0", [(-5.0, 0.0), (5.0, 0.0)], ":C_0", internal=True),
            lane("E_0", [(5.0, 0.0), (100.0, 0.0)], "E"),
        ),
    )
    left = Movement(
        "W_0>N_0",
        (
            west,
            lane(":C_1_0", [(-5.0, 0.0), (0.0, 0.0), (0.0, 5.0)], ":C_1", internal=True),
            lane("N_0", [(0.0, 5.0), (0.0, 100.0)], "N"),
        ),
    )
    return JunctionGeometry("C", (straight, left), ())
