"""All substeps of one filtered SUMO step of a fleet in one compiled call.

Per substep ``j`` the function runs, for every vehicle of the fleet, exactly the
three compiled calls of the per-substep path of :meth:`cosim.control.fleet.Fleet.step`:

    tracker.fleet_kernel.substep_begin   NR rate, saturation, the filter's rows
                                          (the snapshot extrapolated to the substep)
    cbf.filter_kernel.filter_fleet       rows, QPs, statuses, fallback
    tracker.fleet_kernel.substep_end     saturation, RK4 plant and input, tally

so Python runs only at the step boundary. The callees are the same compiled
functions with the same compiler flags (numba lets a callee that does not set
``fastmath`` or ``error_model`` inherit the caller's: this function sets neither, so
``filter_fleet`` is compiled as it is when called from Python), so the results are
the per-substep path's bit for bit (``tests/cosim/test_fused_step.py``).

numba's on-disk cache keys a function on its own source file and bytecode; a
changed callee in another file would leave a stale cached caller. The function is
therefore built by :func:`fused_substeps` as a closure over a digest of the source
files of every compiled callee and the constants they read, and numba's cache key
includes the closure's contents: an edit of any of those files gives a new key.
"""

from __future__ import annotations

import functools
import hashlib
from pathlib import Path

import numpy as np
from llvmlite import ir
from numba import njit, types
from numba.core import cgutils
from numba.extending import intrinsic

from cbf.filter_kernel import filter_fleet
from tracker import params as tracker_params
from tracker.fleet_kernel import substep_begin, substep_end

NR_CYCLES, QP_CYCLES = 0, 1  # slots of the cycle tally


def dependency_files() -> tuple[Path, ...]:
    """Source files whose compiled code (or frozen constants) end up in the fused function:
    the files defining the compiled callees (each keeps its callees and constants in its
    own file, or reads them from ``tracker.params``), and this one."""
    files = {
        Path(f.py_func.__code__.co_filename) for f in (substep_begin, substep_end, filter_fleet)
    }
    return tuple(sorted(files | {Path(tracker_params.__file__), Path(__file__)}))


@intrinsic
def _cycles(typingctx):
    """The CPU's cycle counter (``llvm.readcyclecounter``; 0 where there is none)."""

    def codegen(context, builder, signature, args):
        fnty = ir.FunctionType(ir.IntType(64), [])
        fn = cgutils.get_or_insert_function(builder.module, fnty, "llvm.readcyclecounter")
        return builder.call(fn, [])

    return types.int64(), codegen


def dependency_digest() -> int:
    """A 60-bit digest of the contents of :func:`dependency_files`."""
    h = hashlib.sha256()
    for path in dependency_files():
        h.update(path.read_bytes())
    return int(h.hexdigest()[:15], 16)


def _build(digest: int):
    @njit(cache=True)
    def fused(
        X,
        U,
        R,
        Rdot,
        Xs,
        Us,
        automated,
        identity,
        neighbour,
        controlled,
        Ppred,
        Pplant,
        TP,
        LIM,
        law,
        n_pred,
        frozen,
        newton,
        dt,
        n_sub,
        prm,
        sw,
        K,
        warm,
        udot,
        counts,
        summary,
        cycles,
        beside,
        crossing,
        related,
    ):
        _ = digest  # in the closure only for numba's cache key (module docstring)
        N = X.shape[0]
        M = Xs.shape[0]
        phi = np.empty((N, 2))
        X_all = np.empty((N + M, 6))
        U_all = np.empty((N + M, 2))
        Phi_all = np.empty((N + M, 2))
        V = np.empty((N, 2))
        slack = np.empty(N)
        active = np.empty((N, K + 4), dtype=np.bool_)
        status = np.empty(N, dtype=np.int8)
        nbr = np.empty((N, K), dtype=np.int64)
        dist = np.empty((N, K))
        H1 = np.empty((N, K))
        H2 = np.empty((N, K))
        dropped = np.empty(N, dtype=np.int64)
        worst = 0
        for j in range(n_sub):
            c0 = _cycles()
            substep_begin(
                X, U, R, Rdot, j, Ppred, TP, LIM, law, n_pred, frozen, newton, dt, phi, Xs, Us,
                X_all, U_all, Phi_all,
            )  # fmt: skip
            c1 = _cycles()
            n_invalid = filter_fleet(
                X_all, U_all, Phi_all, automated, identity, neighbour, controlled, prm, sw, warm,
                udot, V, slack, active, status, nbr, dist, H1, H2, dropped, beside, crossing,
                related,
            )  # fmt: skip
            c2 = _cycles()
            substep_end(X, U, udot, phi, Pplant, LIM, dt, status, slack, H1, dist, counts, summary)
            c3 = _cycles()
            cycles[NR_CYCLES] += (c1 - c0) + (c3 - c2)
            cycles[QP_CYCLES] += c2 - c1
            worst = max(worst, n_invalid)
        return worst

    return fused


@functools.cache
def fused_substeps():
    """The compiled function (built, and its cache looked up, on the first call).

    ``fused(X, U, R, Rdot, Xs, Us, automated, identity, neighbour, controlled,
    Ppred, Pplant, TP, LIM, law, n_pred, frozen, newton, dt, n_sub, prm, sw, K, warm,
    udot, counts, summary, cycles, beside, crossing, related) -> int``: ``X`` (N, 6),
    ``U`` (N, 2) advance in place over ``n_sub`` substeps of ``dt`` [s]; ``R``, ``Rdot``
    (N, >= n_sub, 2) give substep j's reference in column j; ``Xs``, ``Us`` (M, 6), (M, 2) are the
    world snapshot; ``automated``, ``identity``, ``neighbour`` (N + M,) and
    ``controlled`` (N,) are the filter's row data (ego rows first); the kernel's
    constants come from :attr:`tracker.fleet_kernel.FleetKernel.packed`, the
    filter's (``prm``, ``sw``, ``K``) from :class:`cbf.FilterParams`; ``warm``
    (N, 2) int64 warm starts are updated; ``udot`` (N, 2) gets the last applied
    rate, ``counts`` (C, N) and ``summary`` (4, N) the tally of
    :func:`tracker.fleet_kernel.substep_end`, ``cycles`` (2,) int64 the CPU cycles
    spent in the tracker and in the filter, ``beside`` (P, 6) the beside pairs'
    lateral rows, ``crossing`` (C, 2) and ``related`` the relation's crossing pairs
    (:func:`cbf._kernel_core.assemble_rows`). Returns the largest number of
    vehicles with non-finite data in a substep.
    """
    return _build(dependency_digest())
