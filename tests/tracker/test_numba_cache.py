"""Kernels loaded from numba's cache without numba's full set-up (:mod:`tracker._numba_cache`).

Issue 20, start-up: numba's ``Cache.load_overload`` refreshed its whole target context
(every implementation it has, ``scipy.linalg`` among them) before reading a cached
kernel, 0.7-1.0 s of the fleet's warm-up in ``cosim run``. Each case runs in its own
interpreter with its own cache folder (``NUMBA_CACHE_DIR``) and a small kernel that
allocates (numba's runtime) and calls ``math``: a compile, then loads with and without
the shortcut, compared bit for bit.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap
from pathlib import Path

import numba

from tracker import _numba_cache

ROOT = Path(__file__).resolve().parents[2]

KERNEL = """
import math
import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy", fastmath=False)
def swirl(x, k):
    out = np.empty((x.size, 2))
    for i in range(x.size):
        out[i, 0] = math.sin(k * x[i]) / (1.0 + x[i] * x[i])
        out[i, 1] = math.atan2(x[i], k) * math.exp(-x[i])
    return out
"""

PROBE = """
import json, sys
import numpy as np
import tracker._kernel_core  # installs the shortcut (unless opted out)
from tracker import _numba_cache
import kernel_mod
x = np.linspace(-3.0, 7.0, 101)
out = kernel_mod.swirl(x, 1.7)
stats = kernel_mod.swirl.stats
print(json.dumps({
    "installed": _numba_cache.installed(),
    "hits": sum(stats.cache_hits.values()),
    "misses": sum(stats.cache_misses.values()),
    "refreshed": "numba.np.linalg" in sys.modules,
    "out": out.tobytes().hex(),
}))
"""


def probe(folder: Path, **env: str) -> dict:
    result = subprocess.run(
        [sys.executable, "-c", PROBE],
        check=False,
        cwd=folder,
        env={
            **os.environ,
            "PYTHONPATH": os.pathsep.join([str(folder), str(ROOT)]),
            "NUMBA_CACHE_DIR": str(folder / "cache"),
            **env,
        },
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    return json.loads(result.stdout.strip().splitlines()[-1])


def test_a_cached_kernel_loads_without_the_refresh_and_computes_the_same(tmp_path):
    (tmp_path / "kernel_mod.py").write_text(textwrap.dedent(KERNEL))
    compiled = probe(tmp_path)  # cold cache: numba compiles, its compiler refreshes
    assert compiled["misses"] == 1 and compiled["hits"] == 0
    assert compiled["refreshed"], "a compile must see numba's full context"

    lazy = probe(tmp_path)
    assert lazy["installed"]
    assert lazy["hits"] == 1 and lazy["misses"] == 0
    assert not lazy["refreshed"], "the cache load still refreshed numba's whole context"
    assert lazy["out"] == compiled["out"]

    full = probe(tmp_path, **{_numba_cache.OPT_OUT: "1"})
    assert not full["installed"]
    assert full["hits"] == 1 and full["refreshed"]  # numba's own path, for comparison
    assert full["out"] == compiled["out"]


def test_the_shortcut_is_in_place_on_the_numba_it_was_written_for():
    assert numba.__version__.startswith("0.68"), (
        f"numba {numba.__version__}: re-check tracker/_numba_cache.py against this "
        "numba's Cache.load_overload, then update this version"
    )
    import tracker._kernel_core  # noqa: F401  (installs)

    assert _numba_cache.installed() == (os.environ.get(_numba_cache.OPT_OUT, "") in ("", "0"))


def test_an_unrecognised_load_overload_is_left_alone(monkeypatch):
    def other(self, sig, target_context):  # a numba whose load_overload does something else
        return None

    monkeypatch.setattr(_numba_cache, "_original", other)
    monkeypatch.setattr(numba.core.caching.Cache, "load_overload", other)
    assert _numba_cache.install() is False
    assert numba.core.caching.Cache.load_overload is other
