"""The dependency direction of docs/architecture.md, enforced.

- tracker/, cbf/, planner/ are pure: they never import cosim, dashboards, zenoh,
  libsumo, traci or sumolib, nor each other;
- cosim/ is split into rooms (its subpackages); each room imports only the rooms
  listed for it in ``ALLOWED`` (a room above may use a room below, never the reverse);
- libsumo/traci/sumolib are imported only in ``cosim/sumo/``, zenoh only in
  ``cosim/bus/``, dashboards only in ``cosim/cli/``;
- ``cosim/report/`` reaches neither libsumo nor zenoh, not even through another
  module (so ``cosim report`` and ``cosim compare`` work offline);
- dashboards/ imports only cosim's bus, report and errors, never the pure packages.

A broken rule fails with a message naming the file, the import and the rule.
"""

from __future__ import annotations

import ast
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PURE = ("tracker", "cbf", "planner")
# the third-party packages each pure package may import (docs/architecture.md's table);
# planner/ has numba for the slot search's compiled spacing and barrier loops
# (planner/check_kernels.py: numpy's per-call cost on short arrays was most of a search)
THIRD_PARTY: dict[str, set[str]] = {
    "tracker": {"numpy", "scipy", "numba", "osqp"},
    "cbf": {"numpy", "scipy", "cvxpy", "clarabel", "numba"},
    "planner": {"numpy", "numba"},
}
OUTSIDE = {"cosim", "dashboards", "zenoh", "libsumo", "traci", "sumolib"}
SUMO_MODULES = {"libsumo", "traci", "sumolib"}

# room -> the cosim rooms it may import ("errors" is cosim/errors.py, "cosim" the package)
ALLOWED: dict[str, set[str]] = {
    "errors": set(),
    "safety": {"errors"},
    "scenario": {"errors", "safety"},
    "sumo": {"errors", "safety"},
    "bus": {"errors"},
    "control": {"errors", "safety"},
    "report": {"errors", "safety", "scenario"},
    "runtime": {"errors", "safety", "scenario", "sumo", "bus", "control", "report"},
    "cli": {"errors", "safety", "scenario", "sumo", "bus", "control", "report", "runtime"},
}
DASHBOARDS_ALLOWED = {"errors", "bus", "report"}
OWNER = {"sumo": SUMO_MODULES, "bus": {"zenoh"}, "cli": {"dashboards"}}


def imports(path: Path) -> set[str]:
    """Dotted names imported by one file (``from a.b import c`` gives ``a.b`` and ``a.b.c``)."""
    tree = ast.parse(path.read_text(encoding="utf-8"), filename=str(path))
    names: set[str] = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return names


def imported_roots(path: Path) -> set[str]:
    return {n.split(".")[0] for n in imports(path)}


def room_of(rel: Path) -> str:
    """The room of a file under cosim/: its subpackage, ``errors``, or ``cli`` for __main__."""
    if len(rel.parts) > 2:
        return rel.parts[1]
    return {"errors.py": "errors", "__main__.py": "cli"}.get(rel.name, "cosim")


def cosim_room(name: str) -> str | None:
    """The room a dotted import lands in, or None if it is not a cosim room."""
    parts = name.split(".")
    if parts[0] != "cosim" or len(parts) < 2:
        return None
    return parts[1] if parts[1] in ALLOWED else None


def module_name(root: Path, f: Path) -> str:
    rel = f.relative_to(root).with_suffix("")
    parts = rel.parts[:-1] if rel.name == "__init__" else rel.parts
    return ".".join(parts)


def violations(root: Path) -> list[str]:
    """Every broken rule under ``root``, one message each."""
    problems: list[str] = []
    for pkg in PURE:
        for f in sorted((root / pkg).rglob("*.py")):
            roots = imported_roots(f)
            bad = roots & (OUTSIDE | (set(PURE) - {pkg}))
            if bad:
                problems.append(f"{f.relative_to(root)} imports {sorted(bad)}: {pkg}/ is pure")
            others = roots - set(sys.stdlib_module_names) - {"__future__", pkg} - set(PURE)
            extra = others - OUTSIDE - THIRD_PARTY[pkg]
            if extra:
                problems.append(
                    f"{f.relative_to(root)} imports {sorted(extra)}: {pkg}/ may import only "
                    f"{sorted(THIRD_PARTY[pkg])} beside the standard library"
                )
    graph: dict[str, set[str]] = {}
    files: dict[str, Path] = {}
    for f in sorted((root / "cosim").rglob("*.py")) + sorted((root / "dashboards").rglob("*.py")):
        rel = f.relative_to(root)
        names = imports(f)
        graph[module_name(root, f)] = names
        files[module_name(root, f)] = rel
        roots = {n.split(".")[0] for n in names}
        if rel.parts[0] == "dashboards":
            rooms = {r for n in names if (r := cosim_room(n))}
            bad = sorted(rooms - DASHBOARDS_ALLOWED)
            if bad or roots & set(PURE) or roots & (SUMO_MODULES | {"zenoh"}):
                problems.append(
                    f"{rel} imports {sorted(bad) or sorted(roots & (set(PURE) | SUMO_MODULES))}: "
                    f"dashboards/ may import only cosim's {sorted(DASHBOARDS_ALLOWED)}"
                )
            continue
        room = room_of(rel)
        for owner, mods in OWNER.items():
            if roots & mods and room != owner:
                problems.append(
                    f"{rel} imports {sorted(roots & mods)}: only cosim/{owner}/ may import them"
                )
        if room == "cosim":
            continue
        rooms = {r for n in names if (r := cosim_room(n))} - {room}
        if "errors" not in ALLOWED[room] and any(n.startswith("cosim.errors") for n in names):
            rooms.add("errors")
        bad = sorted(rooms - ALLOWED[room])
        if bad:
            problems.append(
                f"{rel} imports cosim room(s) {bad}: cosim/{room}/ may import only "
                f"{sorted(ALLOWED[room])}"
            )
    # report/ must not reach libsumo or zenoh through any chain of project imports
    for start in sorted(m for m in graph if m.startswith("cosim.report")):
        seen, todo = {start}, [start]
        while todo:
            for name in graph.get(todo.pop(), ()):
                hit = name.split(".")[0]
                if hit in SUMO_MODULES | {"zenoh"}:
                    problems.append(
                        f"{files[start]} reaches {hit}: cosim/report/ must work offline"
                    )
                candidates = [name, name.rsplit(".", 1)[0]]
                for c in candidates:
                    if c in graph and c not in seen:
                        seen.add(c)
                        todo.append(c)
                # importing a submodule runs its packages' __init__ too
                parts = name.split(".")
                for i in range(1, len(parts)):
                    pkg = ".".join(parts[:i])
                    if pkg in graph and pkg not in seen:
                        seen.add(pkg)
                        todo.append(pkg)
    return sorted(set(problems))


def test_the_repository_keeps_every_rule() -> None:
    assert (ROOT / "cosim" / "sumo" / "bridge.py").is_file()
    problems = violations(ROOT)
    assert problems == [], "layering broken:\n" + "\n".join(problems)


def test_every_cosim_subpackage_is_a_listed_room() -> None:
    rooms = {p.name for p in (ROOT / "cosim").iterdir() if (p / "__init__.py").is_file()}
    assert rooms == set(ALLOWED) - {"errors"}, "a new room needs its line in ALLOWED"


@pytest.mark.parametrize(
    ("path", "source", "message"),
    [
        ("cosim/report/x.py", "import zenoh\n", "only cosim/bus/ may import them"),
        ("cosim/control/x.py", "from cosim.bus.keys import Keys\n", "may import only"),
        ("cosim/runtime/x.py", "import libsumo\n", "only cosim/sumo/ may import them"),
        ("cosim/runtime/x.py", "from dashboards import live\n", "only cosim/cli/"),
        ("cosim/report/x.py", "from cosim.runtime import watch\n", "may import only"),
        ("cosim/report/x.py", "from cosim.report import y\n", "must work offline"),
        ("dashboards/x.py", "from cosim.runtime import watch\n", "dashboards/ may import"),
        ("dashboards/x.py", "import planner\n", "dashboards/ may import"),
        ("planner/x.py", "import cbf\n", "planner/ is pure"),
        ("planner/x.py", "import scipy.linalg\n", "planner/ may import only"),
    ],
)
def test_a_wrong_import_is_reported(tmp_path: Path, path: str, source: str, message: str) -> None:
    """The checker can fail: each deliberately wrong import gives its own message."""
    for pkg in ("cosim", "cosim/report", "cosim/control", "cosim/runtime", "cosim/bus"):
        (tmp_path / pkg).mkdir(parents=True, exist_ok=True)
        (tmp_path / pkg / "__init__.py").write_text("")
    (tmp_path / "dashboards").mkdir(exist_ok=True)
    (tmp_path / "planner").mkdir(exist_ok=True)
    (tmp_path / "cosim/bus/session.py").write_text("import zenoh\n")
    (tmp_path / "cosim/report/y.py").write_text("from cosim.bus import session\n")
    (tmp_path / path).write_text(source)
    problems = violations(tmp_path)
    assert any(path in p and message in p for p in problems), problems
