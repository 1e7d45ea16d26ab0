"""Run ``cosim run`` on a shipped scenario in a subprocess, as a user would (slow tests)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
TIMEOUT_S = 900


def run_scenario(
    out: Path, scenario: str, until: str, *options: str
) -> tuple[subprocess.CompletedProcess, dict]:
    """``cosim run SCENARIO --until UNTIL --out OUT --quiet [OPTIONS]``: the process and its
    report.json."""
    proc = subprocess.run(
        [sys.executable, "-m", "cosim", "run", scenario, "--until", until,
         "--out", str(out), "--quiet", *options],
        cwd=ROOT, capture_output=True, text=True, timeout=TIMEOUT_S, check=False,
    )  # fmt: skip
    return proc, json.loads((out / "report.json").read_text())
