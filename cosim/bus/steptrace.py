"""Opt-in timestamps of the messages of each step, for finding where a step's time goes.

Set ``COSIM_TRACE=DIR`` in the environment of ``cosim run`` (spawned fleets inherit
it) and every process writes ``DIR/<pid>.txt`` at exit: one line per event,
``<CLOCK_MONOTONIC ns> <kind> <step> <key tail>``. ``CLOCK_MONOTONIC`` is one clock
for all processes of a machine, so hops between processes can be measured.
``python bench/step_trace.py DIR`` turns the files into a per-step breakdown.

Kinds: ``s_start`` / ``s_enc`` / ``s_put0`` / ``s_put1`` / ``s_got`` / ``s_end`` (sim:
step start, before the world's encode, before and after its put, all answers in, step
end), ``f_dec`` / ``f_start`` / ``f_cols`` / ``f_enc`` / ``f_put`` (fleet: a world
decoded, step start, states computed, done encoded, done published), ``s_wait`` / ``f_wait``
(the sim's / a fleet's thread about to block for the next sample; a fleet's carries
the last step it answered; ``f_put`` carries the fleet's name), ``cb`` (a subscriber
callback received a sample, or, for a channel inbox (the distributed fleets' ``world``,
the sim's ``fleet/*/done``), the node's own thread took it from Zenoh's channel; its
key's last two chunks). So with a channel inbox the hop to ``cb`` includes the wake-up
of the node's thread, and ``cb`` to the next step mark is the decode and the checks.
``cpu`` follows each ``s_start`` and ``f_start``: its key is the process's CPU time
(every thread's, Zenoh's too) in ns and its voluntary and involuntary context switches
so far (``getrusage``), so a step's CPU cost and wake-ups over all processes of a run
can be read beside its wall time on a loaded machine (``bench/lockstep.py``).

Without the variable :func:`mark` is a function that does nothing.
"""

from __future__ import annotations

import atexit
import os
import resource
import time

_DIR = os.environ.get("COSIM_TRACE")
_EVENTS: list[tuple[int, str, int, str]] = []


_CPU_AFTER = frozenset(("s_start", "f_start"))


def _mark(kind: str, step: int = -1, key: str = "") -> None:
    _EVENTS.append((time.monotonic_ns(), kind, step, key))
    if kind in _CPU_AFTER:
        r = resource.getrusage(resource.RUSAGE_SELF)
        cpu = round((r.ru_utime + r.ru_stime) * 1e9)
        _EVENTS.append((time.monotonic_ns(), "cpu", step, f"{cpu} {r.ru_nvcsw} {r.ru_nivcsw}"))


def _noop(kind: str, step: int = -1, key: str = "") -> None:
    pass


def _dump() -> None:
    if _EVENTS and _DIR:
        os.makedirs(_DIR, exist_ok=True)
        with open(os.path.join(_DIR, f"{os.getpid()}.txt"), "w") as f:
            for ns, kind, step, key in _EVENTS:
                f.write(f"{ns} {kind} {step} {key}\n")


enabled = bool(_DIR)
mark = _mark if enabled else _noop
if enabled:
    atexit.register(_dump)
