"""cbf is a pure library: it never imports the tracker, planner or co-simulation."""

from __future__ import annotations

import ast
import subprocess
from pathlib import Path

import cbf
from cbf import FilterStatus, _kernel_core

FORBIDDEN = {"tracker", "planner", "cosim", "zenoh", "libsumo", "traci", "sumolib"}


def test_cbf_imports_no_other_package_of_the_project():
    root = Path(cbf.__file__).parent
    for path in root.glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            elif isinstance(node, ast.ImportFrom):
                names = [node.module or ""]
            else:
                continue
            for name in names:
                assert name.split(".")[0] not in FORBIDDEN, f"{path.name} imports {name}"


def test_no_print_in_library_code():
    root = Path(cbf.__file__).parent
    for path in root.glob("*.py"):
        tree = ast.parse(path.read_text())
        for node in ast.walk(tree):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "print":
                raise AssertionError(f"print() in {path.name}:{node.lineno}")


CORE = "_kernel_core.py"


def _decorator_names(node: ast.AST) -> set[str]:
    names = set()
    for dec in getattr(node, "decorator_list", []):
        target = dec.func if isinstance(dec, ast.Call) else dec
        names.add(getattr(target, "id", getattr(target, "attr", "")))
    return names


def test_all_compiled_code_is_in_one_module():
    """numba's cache keys on the defining file only: a jitted callee or a constant
    in another module could change without invalidating a cached caller."""
    root = Path(cbf.__file__).parent
    for path in root.glob("*.py"):
        tree = ast.parse(path.read_text())
        jitted = [
            n.name
            for n in ast.walk(tree)
            if isinstance(n, ast.FunctionDef) and _decorator_names(n) & {"njit", "jit"}
        ]
        if path.name == CORE:
            assert jitted, "the compiled core defines no jitted functions"
            imports = [n for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)]
            # self-contained: nothing from cbf, so no frozen constant comes from elsewhere
            assert all((n.module or "").split(".")[0] != "cbf" for n in imports)
        else:
            assert not jitted, f"{path.name} defines jitted {jitted}; move them to {CORE}"


def test_status_codes_of_the_compiled_core_match_the_enum():
    for status in FilterStatus:
        assert getattr(_kernel_core, status.name) == int(status)


def test_no_numba_cache_files_are_tracked():
    root = Path(cbf.__file__).parent.parent
    try:
        out = subprocess.run(
            ["git", "ls-files", "cbf"],
            check=False,
            cwd=root,
            capture_output=True,
            text=True,
            timeout=30,
        )
    except (OSError, subprocess.TimeoutExpired):
        return  # not a git checkout: nothing can be tracked
    if out.returncode != 0:
        return
    tracked = out.stdout.split()
    assert not [f for f in tracked if f.endswith((".nbi", ".nbc")) or "__pycache__" in f]
    ignore = (root / ".gitignore").read_text().split()
    assert "*.nbi" in ignore and "*.nbc" in ignore
