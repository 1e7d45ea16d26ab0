"""The run's junctions, lane relations and planner routes kept on disk (issue 20: start-up).

Before its first step ``cosim run`` reads each controlled junction from the network
(:func:`cosim.sumo.junction.read_junction`: sumolib's parse, then the conflict areas
of :mod:`planner.conflicts`), the network's lane relations (twice: the fleet's rule and
``lanes.json``) and builds every movement's route (:func:`planner.routes.build_route`:
the smooth path and its arc-length table); on ``four_way`` that is 0.7-0.8 s of a
3 s start (docs/measured.md, "Start-up (issue 20)"). They are a pure function of:

* the network file's bytes;
* the junction ids and the parameters the read takes (``planner.vehicle_width``,
  ``lateral_margin``, ``vehicle_length``, ``reference_to_front``,
  ``safety.lateral_clearance``) and the whole ``[planner]`` table (``repr``) the
  routes take;
* the code that builds them (``cosim/sumo/junction.py``, ``cosim/safety``, ``planner``,
  this module) and what it calls outside this tree (Python's and numpy's versions,
  sumolib's files: path, size, time);

so they are stored under a SHA-256 of all of it, pickled together (a route's movement
is its geometry's movement object, as when built), with the key and a SHA-256 of the
pickle in the entry's header. A run with a stored entry installs the objects in the
process's memos (:func:`cosim.sumo.junction.remember_junction`,
:func:`~cosim.sumo.junction.remember_lane_relations`,
:func:`planner.routes.remember_route`), where the launcher's own calls find them: the
same objects bit for bit (``tests/cosim/test_setup_cache.py``). An entry that is absent,
partly written, corrupt or of another key is ignored: the launcher builds as without
the cache, and the run stores what it built after its steps (nothing is stored from a
run that raised). Entries are ``$COSIM_CACHE_DIR/setup/*.pickle`` (default
``~/.cache/cosim/setup``), the user's own files, trusted as numba's cache beside them
is; deleting them is always safe. ``COSIM_SETUP_CACHE=0`` turns the cache off.
"""

from __future__ import annotations

import hashlib
import importlib.util
import os
import pickle
import sys
import tempfile
from dataclasses import dataclass, replace
from pathlib import Path

from cosim.cli.preflight_cache import ROOT, KeyHash, stamp
from cosim.runtime.junctions import read_arguments
from cosim.safety.lanes import LaneRelations
from cosim.scenario.loader import Scenario
from planner.geometry import JunctionGeometry
from planner.routes import MovementRoute

__all__ = ["SetupProducts", "built", "cache_dir", "cache_key", "install", "store"]

FORMAT = 1  # bump when an entry's layout or the key's recipe changes
MAGIC = b"cosim-setup"
CODE = ("cosim/sumo/junction.py", "cosim/safety", "planner", "cosim/cli/setup_cache.py")
ENABLE = "COSIM_SETUP_CACHE"
KEEP = 64  # entries kept (the newest): four_way's is 0.36 MB; the key holds no file path


@dataclass(frozen=True)
class SetupProducts:
    """What a run builds before its first step from its network: one geometry per
    controlled junction (the scenario's order), their routes (movement order) and the
    network's lane relations."""

    geometries: tuple[JunctionGeometry, ...]
    routes: tuple[tuple[MovementRoute, ...], ...]
    relations: LaneRelations


def cache_dir() -> Path:
    """Folder of the entries: ``$COSIM_CACHE_DIR/setup``, else under ``~/.cache``."""
    base = os.environ.get("COSIM_CACHE_DIR")
    if base:
        return Path(base) / "setup"
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "cosim" / "setup"


def enabled() -> bool:
    return os.environ.get(ENABLE, "1") not in ("0", "")


def _code_files() -> list[Path]:
    files: list[Path] = []
    for name in CODE:
        path = ROOT / name
        files += sorted(path.rglob("*.py")) if path.is_dir() else [path]
    return files


def _tools() -> str:
    import numpy

    spec = importlib.util.find_spec("sumolib")  # found, not imported: a hit never parses
    sumolib = "none" if spec is None or spec.origin is None else stamp(Path(spec.origin))
    return f"{sys.version} numpy {numpy.__version__} sumolib {sumolib}"


def cache_key(scenario: Scenario) -> str:
    """SHA-256 (hex) of the set-up's inputs (module docstring)."""
    h = KeyHash()
    part = h.part
    part("format", str(FORMAT).encode())
    part("net", Path(scenario.files.net).read_bytes())
    part("junctions", repr(tuple(scenario.control_zone.ids)).encode())
    part("read", repr(sorted(read_arguments(scenario).items())).encode())
    part("planner", repr(scenario.planner).encode())
    for path in _code_files():
        part(f"code {path.relative_to(ROOT)}", path.read_bytes())
    part("tools", _tools().encode())
    return h.hexdigest()


def built(scenario: Scenario) -> SetupProducts:
    """The products as the launcher gets them: through the process's memos, so after a
    run (or :func:`install`) nothing is built again."""
    from cosim.runtime.junctions import scenario_junctions
    from cosim.sumo.junction import lane_relations
    from planner.routes import build_route

    net = scenario.files.net
    geometries = tuple(scenario_junctions(scenario))
    routes = tuple(
        tuple(build_route(m, g, scenario.planner) for m in g.movements) for g in geometries
    )
    return SetupProducts(geometries, routes, lane_relations(net))


def _entry(key: str) -> Path:
    return cache_dir() / f"{key}.pickle"


def _header(key: str, payload: bytes) -> bytes:
    """The entry's first line: its layout, its key and the payload's SHA-256."""
    digest = hashlib.sha256(payload).hexdigest()
    return b" ".join((MAGIC, str(FORMAT).encode(), key.encode(), digest.encode()))


def _load(path: Path, key: str) -> SetupProducts | None:
    try:
        data = path.read_bytes()
    except OSError:
        return None
    header, sep, payload = data.partition(b"\n")
    if not sep or header != _header(key, payload):
        return None  # another layout, another key, or not the bytes that were written
    try:
        products = pickle.loads(payload)
    except Exception:  # the digest matched, so a class that moved or changed: rebuilt
        return None
    return products if isinstance(products, SetupProducts) else None


def install(scenario: Scenario) -> bool:
    """Put the stored products of ``scenario`` in this process's memos; whether there
    was a valid entry (else nothing changes and the launcher builds them)."""
    if not enabled():
        return False
    try:
        key = cache_key(scenario)
    except OSError:  # no network file: the launcher's read says so
        return False
    products = _load(_entry(key), key)
    if products is None or len(products.geometries) != len(scenario.control_zone.ids):
        return False
    from cosim.sumo.junction import remember_junction, remember_lane_relations
    from planner.routes import remember_route

    net = scenario.files.net
    for junction, geometry, routes in zip(
        scenario.control_zone.ids, products.geometries, products.routes, strict=True
    ):
        remember_junction(geometry, net, junction, **read_arguments(scenario))
        for movement, route in zip(geometry.movements, routes, strict=True):
            remember_route(movement, geometry, scenario.planner, route)
    remember_lane_relations(products.relations, net)
    return True


def store(scenario: Scenario) -> Path | None:
    """Store the products of ``scenario`` (from the memos: call after a run) unless an
    entry of its key is there; the entry's path, or None (off, or not writable)."""
    if not enabled():
        return None
    key = cache_key(scenario)
    path = _entry(key)
    if _load(path, key) is not None:
        return path
    products = built(scenario)
    # the relation table's memo of lane chains is filled by the run: stored as built
    products = replace(products, relations=replace(products.relations, _chains={}))
    payload = pickle.dumps(products, protocol=pickle.HIGHEST_PROTOCOL)
    header = _header(key, payload)
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(
            "wb", dir=path.parent, prefix=".tmp-", suffix=".pickle", delete=False
        ) as tmp:
            tmp.write(header + b"\n" + payload)
        os.replace(tmp.name, path)  # whole or not at all: a run beside this one reads it
        entries = sorted(path.parent.glob("*.pickle"), key=lambda p: p.stat().st_mtime_ns)
        for old in entries[:-KEEP]:
            old.unlink(missing_ok=True)
    except OSError:  # a read-only home, or a run beside this one pruned first: no entry
        return None
    return path
