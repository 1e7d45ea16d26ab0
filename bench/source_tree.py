"""A baseline source tree for the benchmarks' ``--baseline``: a folder, or a git commit.

``--baseline DIR`` uses a checkout as it is; ``--baseline COMMIT`` (anything
``git rev-parse`` takes: a hash, ``HEAD~3``, a branch) exports that commit of this
repository with ``git archive`` into a temporary folder, so the before and after of a
change run side by side in one bench run with the same ``.venv``.
"""

from __future__ import annotations

import io
import subprocess
import tarfile
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def baseline_tree(spec: str) -> Path:
    """The source tree named by ``spec`` (a folder, or a commit of this repository)."""
    path = Path(spec)
    if path.is_dir():
        return path.resolve()
    try:
        commit = subprocess.run(
            ["git", "-C", str(ROOT), "rev-parse", "--verify", f"{spec}^{{commit}}"],
            capture_output=True,
            text=True,
            check=True,
        ).stdout.strip()
    except (OSError, subprocess.CalledProcessError) as exc:
        raise SystemExit(
            f"--baseline {spec!r}: neither a folder nor a commit of {ROOT} ({exc})"
        ) from None
    out = Path(tempfile.mkdtemp(prefix=f"baseline-{commit[:10]}-"))
    archive = subprocess.run(
        ["git", "-C", str(ROOT), "archive", "--format=tar", commit],
        capture_output=True,
        check=True,
    ).stdout
    with tarfile.open(fileobj=io.BytesIO(archive)) as tar:
        tar.extractall(out, filter="data")
    (out / "BASELINE_COMMIT").write_text(commit + "\n")
    return out
