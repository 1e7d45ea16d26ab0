"""Loading compiled kernels from numba's on-disk cache without numba's whole set-up.

Before it reads a cached function, numba's ``Cache.load_overload`` calls
``target_context.refresh()``, which imports and registers every implementation numba
has (its numpy, ``linalg`` with ``scipy.linalg``, random, typed containers, datetime,
...): 0.7-1.0 s of CPU in the first kernel load of a process, more than half of the
fleet's start-up, and none of it is needed to load machine code. Loading needs the
codegen (made with the context) and numba's runtime, which compiled code calls to
allocate arrays; :func:`install` makes the cache initialise only that runtime.

What a compile sees is unchanged: on a cache miss the dispatcher compiles, and numba's
compiler refreshes both contexts itself (``CompilerBase.__init__``) before it types
anything. The loaded machine code is the cached code: results are the same bit for
bit (``tests/tracker/test_numba_cache.py``).

:func:`install` changes numba only where ``Cache.load_overload`` is the function this
was written against (numba 0.68: it refreshes, then loads under the I/O guard); any
other numba is left alone. ``TRACKER_NUMBA_FULL_REFRESH=1`` in the environment leaves
numba alone too (for a side-by-side measurement, or if a numba update breaks this).
"""

from __future__ import annotations

import os

from numba.core import caching
from numba.core.runtime import rtsys

__all__ = ["install", "installed"]

OPT_OUT = "TRACKER_NUMBA_FULL_REFRESH"
# the names numba 0.68's Cache.load_overload uses, in its code object
_EXPECTED_NAMES = ("refresh", "_guard_against_spurious_io_errors", "_load_overload")

_original = caching.Cache.load_overload


def _load_overload(self, sig, target_context):  # type: ignore[no-untyped-def]
    """``Cache.load_overload`` with the runtime initialised instead of the full refresh."""
    rtsys.initialize(target_context)
    with self._guard_against_spurious_io_errors():
        return self._load_overload(sig, target_context)
    return None  # the guard swallowed an I/O error: a miss, numba then compiles


def _recognised() -> bool:
    names = _original.__code__.co_names
    return all(name in names for name in _EXPECTED_NAMES) and hasattr(
        caching.Cache, "_guard_against_spurious_io_errors"
    )


def install() -> bool:
    """Make numba's cache loads skip the target refresh (idempotent); whether it did."""
    if os.environ.get(OPT_OUT, "") not in ("", "0") or not _recognised():
        return False
    caching.Cache.load_overload = _load_overload  # type: ignore[method-assign]
    return True


def installed() -> bool:
    """Whether cache loads in this process skip the refresh."""
    return caching.Cache.load_overload is _load_overload
