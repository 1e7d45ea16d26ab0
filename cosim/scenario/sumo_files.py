"""What a folder of SUMO files holds, read with the standard library only.

The loader fills ``[files]`` and ``control_zone.junction`` from here when a
``scenario.toml`` leaves them out, and ``cosim init`` lists what it found. Deeper
checks of the network and the demand (sumolib, duarouter) are in :mod:`cosim.sumo.checks`.
"""

from __future__ import annotations

import typing
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

__all__ = ["JunctionInfo", "XmlError", "iter_elements", "junctions", "sumocfg_options"]

# junction types that are not a crossing the planner could control
NOT_A_CROSSING = frozenset({"internal", "dead_end"})
MIN_ROADS = 3  # a junction joins at least three roads (two is a bend or a lane change)


class XmlError(ValueError):
    """A file is missing or is not well-formed XML (the message names the file)."""


@dataclass(frozen=True)
class JunctionInfo:
    """A junction of a ``.net.xml``: id, SUMO type and how many roads it joins."""

    id: str
    type: str
    roads: int  # distinct neighbour junctions over the edges in and out
    incoming_lanes: int

    @property
    def is_crossing(self) -> bool:
        """Joins three or more roads and is a real junction (not internal, not a dead end)."""
        return self.type not in NOT_A_CROSSING and self.roads >= MIN_ROADS


def iter_elements(path: Path, tags: typing.Collection[str]) -> typing.Iterator[ET.Element]:
    """Stream the elements ``tags`` of a possibly large XML file (clears as it goes)."""
    try:
        for _, element in ET.iterparse(path, events=("end",)):
            if element.tag in tags:
                yield element
            element.clear()
    except ET.ParseError as exc:
        raise XmlError(f"{path}: XML error: {exc} (expected a well-formed SUMO file)") from None
    except OSError as exc:
        raise XmlError(f"{path}: cannot read: {exc}") from None


def junctions(net: Path) -> list[JunctionInfo]:
    """Every non-internal junction of ``net``, in file order."""
    neighbours: dict[str, set[str]] = {}
    types: dict[str, tuple[str, int]] = {}
    for el in iter_elements(net, ("edge", "junction")):
        if el.tag == "edge":
            if el.get("function", "normal") == "internal":
                continue
            a, b = el.get("from", ""), el.get("to", "")
            neighbours.setdefault(a, set()).add(b)
            neighbours.setdefault(b, set()).add(a)
        elif el.get("type") != "internal":
            types[el.get("id", "")] = (el.get("type", ""), len(el.get("incLanes", "").split()))
    return [
        JunctionInfo(jid, jtype, len(neighbours.get(jid, set()) - {jid}), lanes)
        for jid, (jtype, lanes) in types.items()
    ]


def sumocfg_options(sumocfg: Path) -> dict[str, str]:
    """Option name -> value of a ``.sumocfg`` (``<net-file value="..."/>`` and the like)."""
    try:
        root = ET.parse(sumocfg).getroot()
    except ET.ParseError as exc:
        raise XmlError(f"{sumocfg}: XML error: {exc} (expected a SUMO configuration)") from None
    except OSError as exc:
        raise XmlError(f"{sumocfg}: cannot read: {exc}") from None
    return {el.tag: el.get("value", "") for el in root.iter() if el.get("value") is not None}
