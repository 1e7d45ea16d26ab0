"""Read one junction's lane geometry from a SUMO ``.net.xml`` into :mod:`planner.geometry`.

This is the only place where sumolib meets the planner's data classes; the planner
package itself never imports sumolib.

Usage::

    geometry = read_junction("sumo_scenarios/four_way/four_way.net.xml", "C",
                             vehicle_width=1.8, lateral_margin=0.4)
"""

from __future__ import annotations

import logging
import os
from pathlib import Path

import numpy as np
import sumolib

from cosim.safety.lanes import LaneRelations
from planner.conflicts import find_conflict_areas
from planner.geometry import JunctionGeometry, Lane, Movement

logger = logging.getLogger(__name__)


class NetworkError(ValueError):
    """The network file is missing or has no usable junction of the given id."""


def _lane(sumo_lane: sumolib.net.lane.Lane) -> Lane:
    edge = sumo_lane.getEdge()
    return Lane(
        id=sumo_lane.getID(),
        shape=np.array([(x, y) for x, y, *_ in sumo_lane.getShape()], float),
        length=sumo_lane.getLength(),
        speed=sumo_lane.getSpeed(),
        edge_id=edge.getID(),
        internal=edge.getFunction() == "internal",
    )


def _internal_chain(net: sumolib.net.Net, first_via: str) -> list[str]:
    """Internal lane ids of one connection: ``first_via`` and the internal-junction lanes after it.

    A connection leaving an internal lane towards the outgoing lane may itself have
    a ``via`` lane (an internal junction, e.g. the waiting point of a left turn).
    """
    chain = [first_via]
    for _ in range(8):
        vias = [c.getViaLaneID() for c in net.getLane(chain[-1]).getOutgoing()]
        vias = [v for v in vias if v]
        if not vias:
            break
        chain.append(vias[0])
    return chain


def _forbids(
    node: sumolib.net.node.Node,
    prohibitor: sumolib.net.connection.Connection,
    prohibited: sumolib.net.connection.Connection,
) -> bool:
    """``node.forbids``, False where the junction has no foe matrix: an ``unregulated``
    junction (no ``<request>`` rows: sumolib raised KeyError) or a traffic light switched
    off for the run."""
    try:
        return bool(node.forbids(prohibitor, prohibited))
    except (KeyError, IndexError):
        return False


def read_junction(
    net_file: str | os.PathLike[str],
    junction_id: str,
    vehicle_width: float = 1.8,
    lateral_margin: float = 0.4,
    lateral_clearance: float | None = None,
    vehicle_length: float | None = None,
    reference_to_front: float | None = None,
) -> JunctionGeometry:
    """Movements and conflict areas of junction ``junction_id`` in ``net_file``.

    Parameters
    ----------
    net_file : path
        SUMO network built with internal links (netconvert's default).
    junction_id : str
        Junction (node) id.
    vehicle_width : float
        Vehicle width [m] for the conflict corridors.
    lateral_margin : float
        Width [m] added to ``vehicle_width`` to draw a conflict area.
    lateral_clearance : float or None
        The rule's footprint gap beside (``[safety].lateral_clearance``): two movements
        conflict only where their paths come within ``vehicle_width + lateral_clearance``
        (:func:`planner.conflicts.find_conflict_areas`); None: within the area width.
    vehicle_length : float or None
        Footprint length [m]: with ``lateral_clearance``, the corridor counts a turning
        car's corners at the paths' heading difference; None: the cars taken as parallel.
    reference_to_front : float or None
        Reference point to front bumper [m] (``[planner]``); None: ``vehicle_length / 2``.

    Returns
    -------
    JunctionGeometry
        One movement per connection (incoming lane -> outgoing lane) through the junction.
    """
    path = Path(net_file)
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    # the preflight, the network check and the launcher each read the run's junction with
    # the same arguments: one read per process (keyed by the file's identity and content
    # stamp, so a rebuilt network is read again); the geometry is immutable
    key = _read_key(
        path, junction_id, vehicle_width, lateral_margin, lateral_clearance, vehicle_length,
        reference_to_front,
    )  # fmt: skip
    hit = _READ.get(key)
    if hit is None:
        if len(_READ) >= _READ_SIZE:
            _READ.clear()
        hit = _READ[key] = _read_junction(
            path, junction_id, vehicle_width, lateral_margin, lateral_clearance,
            vehicle_length, reference_to_front,
        )  # fmt: skip
    return hit


_READ: dict[tuple, JunctionGeometry] = {}
_READ_SIZE = 64


def _file_key(path: Path) -> tuple[str, int, int]:
    stat = path.stat()
    return str(path.resolve()), stat.st_mtime_ns, stat.st_size


def _read_key(
    path: Path,
    junction_id: str,
    vehicle_width: float = 1.8,
    lateral_margin: float = 0.4,
    lateral_clearance: float | None = None,
    vehicle_length: float | None = None,
    reference_to_front: float | None = None,
) -> tuple:
    return (
        *_file_key(path), junction_id, vehicle_width, lateral_margin, lateral_clearance,
        vehicle_length, reference_to_front,
    )  # fmt: skip


def remember_junction(
    geometry: JunctionGeometry,
    net_file: str | os.PathLike[str],
    junction_id: str,
    vehicle_width: float = 1.8,
    lateral_margin: float = 0.4,
    lateral_clearance: float | None = None,
    vehicle_length: float | None = None,
    reference_to_front: float | None = None,
) -> None:
    """Make :func:`read_junction` with these arguments return ``geometry`` in this process
    (``geometry`` read from the same network bytes with the same arguments, kept on disk:
    :mod:`cosim.cli.setup_cache`)."""
    if geometry.junction_id != junction_id:
        raise ValueError(
            f"remember_junction: geometry of junction {geometry.junction_id!r} given for "
            f"{junction_id!r}: expected the geometry of that junction"
        )
    key = _read_key(
        Path(net_file), junction_id, vehicle_width, lateral_margin, lateral_clearance,
        vehicle_length, reference_to_front,
    )  # fmt: skip
    if len(_READ) >= _READ_SIZE:
        _READ.clear()
    _READ[key] = geometry


def _read_junction(
    path: Path,
    junction_id: str,
    vehicle_width: float,
    lateral_margin: float,
    lateral_clearance: float | None,
    vehicle_length: float | None,
    reference_to_front: float | None,
) -> JunctionGeometry:
    """:func:`read_junction` without its cache."""
    net = sumolib.net.readNet(str(path), withInternal=True)
    if not net.hasNode(junction_id):
        raise NetworkError(f"{path}: no junction {junction_id!r}")
    node = net.getNode(junction_id)
    movements: list[Movement] = []
    connections = {}
    for edge in node.getIncoming():
        if edge.getFunction() == "internal":
            continue
        for connection in edge.getOutgoing().values():
            for conn in connection:
                via = conn.getViaLaneID()
                if not via:
                    raise NetworkError(
                        f"{path}: connection {conn.getFromLane().getID()} -> "
                        f"{conn.getToLane().getID()} has no internal lane: build the network "
                        "with internal links (netconvert default, not --no-internal-links)"
                    )
                to_lane = conn.getToLane()
                chain = _internal_chain(net, via)
                lanes = [_lane(conn.getFromLane())]
                lanes += [_lane(net.getLane(x)) for x in chain]
                lanes.append(_lane(to_lane))
                movements.append(Movement(id=f"{lanes[0].id}>{lanes[-1].id}", lanes=tuple(lanes)))
                connections[movements[-1].id] = conn
    if not movements:
        raise NetworkError(f"{path}: junction {junction_id!r} has no connections")
    conflicts = find_conflict_areas(
        movements,
        vehicle_width,
        lateral_margin,
        lateral_clearance=lateral_clearance,
        vehicle_length=vehicle_length,
        reference_to_front=reference_to_front,
    )
    # right of way: node.forbids(b, a) is bit b of link a's request "response"; the
    # conflict areas above come from the geometry alone, whatever the foe matrix says
    yields = frozenset(
        (a, b)
        for a, conn_a in connections.items()
        for b, conn_b in connections.items()
        if a != b and _forbids(node, conn_b, conn_a)
    )
    x, y = node.getCoord()[:2]
    logger.info(
        "%s: junction %s with %d movements and %d conflict areas",
        path.name,
        junction_id,
        len(movements),
        len(conflicts),
    )
    return JunctionGeometry(
        junction_id=junction_id,
        movements=tuple(movements),
        conflicts=conflicts,
        center=(x, y),
        yields=yields,
    )


def lane_relations(net_file: str | os.PathLike[str]) -> LaneRelations:
    """The lane relations of the whole network (:mod:`cosim.safety.lanes`): every lane's
    shape, width and successors, and which internal lanes give way to which.

    Parameters
    ----------
    net_file : path
        SUMO network (with internal links, netconvert's default; without them the
        successors are the outgoing lanes and no right of way is recorded).

    One read per process for the same file (its path and content stamp, as
    :func:`read_junction`): the launcher asks twice (the fleet's rule and ``lanes.json``).
    """
    path = Path(net_file)
    if not path.is_file():
        raise NetworkError(f"{path}: network file not found")
    key = _file_key(path)
    hit = _RELATIONS.get(key)
    if hit is None:
        if len(_RELATIONS) >= _READ_SIZE:
            _RELATIONS.clear()
        hit = _RELATIONS[key] = _lane_relations(path)
    return hit


_RELATIONS: dict[tuple, LaneRelations] = {}


def remember_lane_relations(relations: LaneRelations, net_file: str | os.PathLike[str]) -> None:
    """Make :func:`lane_relations` of ``net_file`` return ``relations`` in this process
    (built from the same network bytes, kept on disk: :mod:`cosim.cli.setup_cache`)."""
    key = _file_key(Path(net_file))
    if len(_RELATIONS) >= _READ_SIZE:
        _RELATIONS.clear()
    _RELATIONS[key] = relations


def _lane_relations(path: Path) -> LaneRelations:
    """:func:`lane_relations` without its cache."""
    net = sumolib.net.readNet(str(path), withInternal=True)
    lanes: dict[str, tuple] = {}
    for edge in net.getEdges(withInternal=True):
        internal = edge.getFunction() == "internal"
        for lane in edge.getLanes():
            nxt = []
            for conn in lane.getOutgoing():
                via = conn.getViaLaneID()
                nxt.append(via or conn.getToLane().getID())
            lanes[lane.getID()] = (
                [(x, y) for x, y, *_ in lane.getShape()],
                lane.getWidth(),
                internal,
                list(dict.fromkeys(nxt)),
            )
    yields: set[tuple[str, str]] = set()
    for node in net.getNodes():
        conns = [
            (c, _internal_chain(net, c.getViaLaneID()))
            for edge in node.getIncoming()
            if edge.getFunction() != "internal"
            for group in edge.getOutgoing().values()
            for c in group
            if c.getViaLaneID()
        ]
        for conn_a, chain_a in conns:
            for conn_b, chain_b in conns:
                if conn_a is not conn_b and _forbids(node, conn_b, conn_a):
                    yields.update((a, b) for a in chain_a for b in chain_b)
    logger.info(
        "%s: lane relations of %d lanes, %d yielding pairs", path.name, len(lanes), len(yields)
    )
    return LaneRelations.build(lanes, yields)
