"""The network's lane relations as plain data: lane shapes, successors, right of way.

Built once per run from the ``.net.xml`` by :func:`cosim.sumo.junction.lane_relations`
and stored in the run folder as ``lanes.json`` (:data:`LANES_FILE`), so the report
classifies pairs offline (``cosim/report/`` never reads SUMO). Only numpy here.

* ``lanes``: every lane (normal and junction-internal) with its centreline shape [m]
  (SUMO's network frame, x east, y north), width [m], whether it is internal, and its
  successors (``next``: for a normal lane the first internal lane of each of its
  connections, for an internal lane the next internal lane or the outgoing lane);
* ``yields``: pairs ``(a, b)`` of internal lanes where a vehicle on ``a`` must give way
  to one on ``b`` (SUMO's junction logic, ``node.forbids``).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from cosim.errors import CosimError

__all__ = ["LANES_FILE", "LANES_SCHEMA", "LaneInfo", "LaneRelations", "LanesError"]

LANES_FILE = "lanes.json"
LANES_SCHEMA = "lanes/1"


class LanesError(CosimError, ValueError):
    """A lane-relations table (``lanes.json``) is malformed."""


@dataclass(frozen=True)
class LaneInfo:
    """One lane: centreline ``shape`` (n, 2) [m], ``width`` [m], ``internal``, ``next``."""

    shape: np.ndarray
    width: float
    internal: bool
    next: tuple[str, ...]

    @cached_property
    def cumulative(self) -> np.ndarray:
        """Arc length [m] at each vertex of :attr:`shape`."""
        steps = np.hypot(*np.diff(self.shape, axis=0).T)
        return np.concatenate(([0.0], np.cumsum(steps)))

    @property
    def length(self) -> float:
        """Geometric length [m]."""
        return float(self.cumulative[-1])


@dataclass(frozen=True)
class LaneRelations:
    """Lanes by SUMO id and the right of way between internal lanes (module docstring)."""

    lanes: Mapping[str, LaneInfo]
    yields: frozenset[tuple[str, str]] = frozenset()
    _chains: dict = field(default_factory=dict, repr=False, compare=False)

    @classmethod
    def build(
        cls,
        lanes: Mapping[str, tuple[Iterable[Iterable[float]], float, bool, Iterable[str]]],
        yields: Iterable[tuple[str, str]] = (),
    ) -> LaneRelations:
        """From ``{id: (shape, width, internal, next)}`` and the yielding pairs."""
        out: dict[str, LaneInfo] = {}
        for lane_id, (shape, width, internal, nxt) in lanes.items():
            pts = np.asarray([list(p)[:2] for p in shape], dtype=float)
            if pts.ndim != 2 or pts.shape[0] < 2 or not np.isfinite(pts).all():
                raise LanesError(f"lane {lane_id!r}: shape {pts.tolist()!r}: expected >= 2 points")
            out[str(lane_id)] = LaneInfo(pts, float(width), bool(internal), tuple(map(str, nxt)))
        for lane_id, info in out.items():
            missing = [n for n in info.next if n not in out]
            if missing:
                raise LanesError(f"lane {lane_id!r}: successors {missing!r} are not in the table")
        pairs = frozenset((str(a), str(b)) for a, b in yields)
        return cls(out, pairs)

    def to_json(self) -> dict:
        """Plain data for ``lanes.json`` (shapes rounded to mm)."""
        return {
            "schema": LANES_SCHEMA,
            "lanes": {
                k: {
                    "shape": np.round(v.shape, 3).tolist(),
                    "width": v.width,
                    "internal": v.internal,
                    "next": list(v.next),
                }
                for k, v in sorted(self.lanes.items())
            },
            "yields": sorted([a, b] for a, b in self.yields),
        }

    @classmethod
    def from_json(cls, data: Mapping) -> LaneRelations:
        """The table of a ``lanes.json`` document; :class:`LanesError` if malformed."""
        if not isinstance(data, Mapping) or data.get("schema") != LANES_SCHEMA:
            got = data.get("schema") if isinstance(data, Mapping) else type(data).__name__
            raise LanesError(f"lanes.json: schema = {got!r}: expected {LANES_SCHEMA!r}")
        try:
            lanes = {
                k: (v["shape"], v["width"], v["internal"], v["next"])
                for k, v in data["lanes"].items()
            }
            yields = [(a, b) for a, b in data["yields"]]
        except (KeyError, TypeError, ValueError) as exc:
            raise LanesError(f"lanes.json: malformed table ({exc!r})") from None
        return cls.build(lanes, yields)

    def chain(self, movement: str) -> tuple[str, ...] | None:
        """Lanes of movement ``"<incoming>><outgoing>"``: incoming, internal lane(s),
        outgoing; None when the table has no such connection."""
        if movement in self._chains:
            return self._chains[movement]
        found = None
        start, sep, end = movement.partition(">")
        if sep and start in self.lanes:
            for first in self.lanes[start].next:
                path = [start, first]
                while path[-1] in self.lanes and self.lanes[path[-1]].internal:
                    nxt = self.lanes[path[-1]].next
                    if not nxt or len(path) > 8:
                        break
                    path.append(nxt[0])
                if path[-1] == end:
                    found = tuple(path)
                    break
        self._chains[movement] = found
        return found

    def reachable(self, a: str, b: str, hops: int = 2) -> bool:
        """Whether lane ``b`` is ``a`` or follows it within ``hops`` successor links
        (driving on, not changing lanes)."""
        frontier = {a}
        for _ in range(hops + 1):
            if b in frontier:
                return True
            frontier = {n for x in frontier if x in self.lanes for n in self.lanes[x].next}
        return False
