"""Drawing geometry of a SUMO network: lane centre lines and junction polygons.

A leaf module (sumolib only) shared by the HTML report's map and the live
dashboard, so both draw the same picture of the network.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from cosim.errors import ScenarioError


@dataclass(frozen=True)
class NetGeometry:
    """Lanes as ``(shape (n, 2) [m], width [m])``; junctions as polygons (n, 2) [m].

    ``lanes`` are the approach and exit lanes that passenger cars may use,
    ``internal`` the lanes inside junctions (the turning paths).
    """

    lanes: list[tuple[np.ndarray, float]]
    internal: list[tuple[np.ndarray, float]]
    junctions: list[np.ndarray]

    def centre(self) -> np.ndarray:
        """Centre of the largest junction polygon (the controlled junction), else (0, 0)."""
        inner = [j for j in self.junctions if np.ptp(j[:, 0]) > 5.0] or self.junctions
        if not inner:
            return np.zeros(2)
        biggest = max(inner, key=lambda j: np.ptp(j[:, 0]) * np.ptp(j[:, 1]))
        return biggest.mean(axis=0)

    def bounds(self) -> tuple[float, float, float, float]:
        """``(xmin, ymin, xmax, ymax)`` over every lane and junction [m]."""
        points = [s for s, _ in self.lanes + self.internal] + self.junctions
        if not points:
            return (-1.0, -1.0, 1.0, 1.0)
        allp = np.concatenate(points)
        lo, hi = allp.min(axis=0), allp.max(axis=0)
        return (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))

    def to_json(self) -> dict:
        """Plain lists (rounded to cm) for a web page."""

        def pts(a: np.ndarray) -> list[list[float]]:
            return np.round(a, 2).tolist()

        return {
            "lanes": [{"shape": pts(s), "width": w} for s, w in self.lanes],
            "internal": [{"shape": pts(s), "width": w} for s, w in self.internal],
            "junctions": [pts(j) for j in self.junctions],
            "bounds": self.bounds(),
            "centre": self.centre().tolist(),
        }


def read_net_geometry(net_file: Path | str) -> NetGeometry:
    """Read the drawing geometry of ``net_file`` (a SUMO ``.net.xml``)."""
    import sumolib

    path = Path(net_file)
    if not path.is_file():
        raise ScenarioError(f"{path}: no such SUMO network file (expected a .net.xml)")
    net = sumolib.net.readNet(str(path), withInternal=True)
    lanes: list[tuple[np.ndarray, float]] = []
    internal: list[tuple[np.ndarray, float]] = []
    for edge in net.getEdges(withInternal=True):
        for lane in edge.getLanes():
            if hasattr(lane, "allows") and not lane.allows("passenger"):
                continue
            shape = np.asarray(lane.getShape(), float)[:, :2]
            (internal if edge.getFunction() == "internal" else lanes).append(
                (shape, float(lane.getWidth()))
            )
    junctions = []
    for node in net.getNodes():
        shape = node.getShape()
        if shape and len(shape) >= 3:
            junctions.append(np.asarray(shape, float)[:, :2])
    return NetGeometry(lanes, internal, junctions)
