"""The preflight's findings kept on disk, keyed by a digest of everything they depend on.

``cosim run`` checks its scenario before anything is written
(:func:`cosim.runtime.preflight.preflight`: the network, the turns, the signals and
duarouter's expansion of the demand), and a scenario run again checks the same inputs
again: on a folder with flows, duarouter's expansion for the check is most of 1.46 s
(0.01 s from the cache, load 15). A check that found no error is stored under a
SHA-256 of:

* the resolved scenario (``repr``: every parameter, file path, seed and duration);
* the contents of its SUMO files (net, routes, sumocfg);
* the source of the code the checks run (``cosim/sumo``, ``cosim/safety``,
  ``cosim/scenario``, ``planner``, the preflight, the errors) and the versions of
  Python and numpy, sumolib's and SUMO's duarouter's files (path, size, time);

so any change of an input is a different key, and a refusal is never stored: a
scenario with an error is checked again each time, and refused as before.
``cosim check`` always checks afresh (and stores what it found). The entries are
small JSON files under ``$COSIM_CACHE_DIR/preflight`` (default
``~/.cache/cosim/preflight``); deleting them is always safe. ``COSIM_PREFLIGHT_CACHE=0``
turns the cache off.
"""

from __future__ import annotations

import hashlib
import json
import os
import sys
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

from cosim.scenario.loader import Scenario

if TYPE_CHECKING:
    from cosim.sumo.checks import Finding

__all__ = ["cache_dir", "cache_key", "cached_preflight", "fresh_preflight"]

FORMAT = 1  # bump when an entry's layout or the key's recipe changes
ROOT = Path(__file__).resolve().parents[2]  # the tree holding cosim/ and planner/
CODE = (
    "cosim/sumo",
    "cosim/safety",
    "cosim/scenario",
    "planner",
    "cosim/runtime/preflight.py",
    "cosim/errors.py",
    "cosim/cli/preflight_cache.py",
)
ENABLE = "COSIM_PREFLIGHT_CACHE"
KEEP = 256  # entries kept (the newest); a test's scenario in a temporary folder is a new key


def cache_dir() -> Path:
    """Folder of the entries: ``$COSIM_CACHE_DIR/preflight``, else under ``~/.cache``."""
    base = os.environ.get("COSIM_CACHE_DIR")
    if base:
        return Path(base) / "preflight"
    xdg = os.environ.get("XDG_CACHE_HOME")
    return (Path(xdg) if xdg else Path.home() / ".cache") / "cosim" / "preflight"


def _code_files() -> list[Path]:
    files: list[Path] = []
    for name in CODE:
        path = ROOT / name
        files += sorted(path.rglob("*.py")) if path.is_dir() else [path]
    return files


def _tools() -> str:
    """Versions of what the checks call outside this tree."""
    import importlib.util

    import numpy

    from cosim.sumo.demand import duarouter_binary

    spec = importlib.util.find_spec("sumolib")  # its files: only cosim/sumo imports it
    sumolib = "none" if spec is None or spec.origin is None else stamp(Path(spec.origin))

    try:
        duarouter = stamp(duarouter_binary())
    except (OSError, ValueError) as exc:  # no duarouter: the check itself reports it
        duarouter = f"none: {exc}"
    return f"{sys.version} numpy {numpy.__version__} sumolib {sumolib} duarouter {duarouter}"


def stamp(path: Path) -> str:
    """A file named by its path, size and modification time (a tool outside this tree)."""
    stat = path.stat()
    return f"{path} {stat.st_size} {stat.st_mtime_ns}"


class KeyHash:
    """SHA-256 over labelled parts, each ``"<label> <length>\\n"`` then its bytes (so no
    two sequences of parts hash alike); the key of this cache and of the set-up cache."""

    def __init__(self) -> None:
        self._h = hashlib.sha256()

    def part(self, label: str, data: bytes) -> None:
        self._h.update(f"{label} {len(data)}\n".encode())
        self._h.update(data)

    def hexdigest(self) -> str:
        return self._h.hexdigest()


def cache_key(scenario: Scenario) -> str:
    """SHA-256 (hex) of the preflight's inputs (module docstring)."""
    h = KeyHash()
    part = h.part
    part("format", str(FORMAT).encode())
    part("scenario", repr(scenario).encode())
    files = scenario.files
    for label, path in (("net", files.net), ("routes", files.routes), ("sumocfg", files.sumocfg)):
        part(label, b"" if path is None else Path(path).read_bytes())
    for path in _code_files():
        part(f"code {path.relative_to(ROOT)}", path.read_bytes())
    part("tools", _tools().encode())
    return h.hexdigest()


def _load(path: Path) -> list[Finding] | None:
    from cosim.sumo.checks import ERROR, Finding

    try:
        entry = json.loads(path.read_text())
        findings = [Finding(str(s), str(t)) for s, t in entry["findings"]]
    except (OSError, ValueError, KeyError, TypeError):  # absent, partly written, other layout
        return None
    if any(f.severity == ERROR for f in findings):  # never stored; not trusted either
        return None
    return findings


def _store(path: Path, findings: list[Finding]) -> None:
    from cosim.sumo.checks import ERROR

    if any(f.severity == ERROR for f in findings):
        return
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile(
            "w", dir=path.parent, prefix=".tmp-", suffix=".json", delete=False
        ) as tmp:
            json.dump({"findings": [[f.severity, f.text] for f in findings]}, tmp)
        os.replace(tmp.name, path)  # whole or not at all: a run beside this one reads it
        entries = sorted(path.parent.glob("*.json"), key=lambda p: p.stat().st_mtime_ns)
        for old in entries[:-KEEP]:
            old.unlink(missing_ok=True)
    except OSError:  # a read-only home, or a run beside this one pruned first: no entry
        return


def _enabled() -> bool:
    return os.environ.get(ENABLE, "1") not in ("0", "")


def fresh_preflight(scenario: Scenario) -> list[Finding]:
    """The preflight run now; an error-free result stored for :func:`cached_preflight`."""
    from cosim.runtime.preflight import preflight

    findings = preflight(scenario)
    if _enabled():
        _store(cache_dir() / f"{cache_key(scenario)}.json", findings)
    return findings


def cached_preflight(scenario: Scenario) -> list[Finding]:
    """The preflight's findings for ``scenario``: stored ones if its inputs are unchanged
    since a check that found no error, else :func:`fresh_preflight`."""
    if not _enabled():
        from cosim.runtime.preflight import preflight

        return preflight(scenario)
    path = cache_dir() / f"{cache_key(scenario)}.json"
    hit = _load(path)
    if hit is not None:
        return hit
    from cosim.runtime.preflight import preflight

    findings = preflight(scenario)
    _store(path, findings)
    return findings
