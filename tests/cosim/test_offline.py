"""``cosim report`` and ``cosim compare`` on a machine without SUMO and Zenoh.

A run folder is made once by a real short run; then each command runs in a fresh
interpreter in which importing ``zenoh``, ``libsumo``, ``sumolib``, ``traci`` or the
``sumo`` wheel's package raises ``ModuleNotFoundError`` (as in a virtualenv without
eclipse-sumo and eclipse-zenoh). The commands must succeed, write their files, give
the figures the run's own report gave, and leave none of those modules imported. A
report module that imports the SUMO bridge or the bus session (even through another
module) fails here; ``tests/test_layering.py`` finds the same statically.
"""

from __future__ import annotations

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from cosim.cli import main

ROOT = Path(__file__).resolve().parents[2]
RUN_S = "10"  # simulated seconds of the run whose folder is reported
TIMEOUT_S = 300
BLOCKED = ("zenoh", "libsumo", "sumolib", "traci", "sumo")
SAME_TOL = 1e-12  # the same record read again: figures equal to rounding
BLOCKER = textwrap.dedent(
    f"""
    import importlib.abc, sys

    class Blocked(importlib.abc.MetaPathFinder):
        def find_spec(self, name, path=None, target=None):
            if name.split(".")[0] in {BLOCKED!r}:
                raise ModuleNotFoundError(f"No module named {{name!r}} (blocked: offline test)")
            return None

    sys.meta_path.insert(0, Blocked())
    from cosim.cli import main
    code = main(sys.argv[1:])
    loaded = sorted(m for m in sys.modules if m.split(".")[0] in {BLOCKED!r})
    print("LOADED", loaded)
    sys.exit(code)
    """
)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("offline") / "four_way"
    assert main(["run", "four_way", "--until", RUN_S, "--out", str(out), "--quiet"]) in (0, 1)
    return out


def offline(*argv: str) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-c", BLOCKER, *argv],
        cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S, check=False,
    )  # fmt: skip


def test_the_blocker_blocks() -> None:
    """The test can fail: a command that needs Zenoh (``cosim router``) cannot start."""
    proc = offline("router", "--for", "0")
    assert proc.returncode != 0
    assert "blocked: offline test" in proc.stderr


def test_report_rebuilds_the_same_figures_offline(run_dir: Path, tmp_path: Path) -> None:
    before = json.loads((run_dir / "report.json").read_text())
    (run_dir / "report.html").unlink(missing_ok=True)
    proc = offline("report", str(run_dir))
    assert proc.returncode == (0 if before["pass"] else 1), proc.stderr
    assert "LOADED []" in proc.stdout, proc.stdout
    after = json.loads((run_dir / "report.json").read_text())
    assert (run_dir / "report.html").is_file()
    for key in ("pass", "spacing_violations", "cbf_infeasible"):
        assert after[key] == before[key]
    assert after["min_distance_m"] == pytest.approx(before["min_distance_m"], abs=SAME_TOL)
    rms_after = after["tracking"]["overall"]["position"]["rms"]
    rms_before = before["tracking"]["overall"]["position"]["rms"]
    assert rms_after == pytest.approx(rms_before, abs=SAME_TOL)


def test_compare_writes_its_table_offline(run_dir: Path, tmp_path: Path) -> None:
    page = tmp_path / "cmp.html"
    proc = offline("compare", str(run_dir), str(run_dir), "--html", str(page))
    assert proc.returncode == 0, proc.stderr
    assert "LOADED []" in proc.stdout, proc.stdout
    assert "min distance" in proc.stdout
    assert page.is_file() and "min distance" in page.read_text()
