"""Run ``cosim run`` with every fleet step's beside table computed both ways.

``python tests/cosim/pair_rows_replay.py SCENARIO UNTIL OUT``: the fleet's
:func:`cosim.control.relations.beside_rows` is wrapped so that each call also runs
:func:`cosim.control.relations.beside_rows_reference` on the same snapshot and
compares the two tables bit for bit (``np.array_equal`` on the float64 arrays, shapes
included), and the compiled table with its Python reference
:func:`cosim.control.relations.beside_rows_python` (``python_mismatches``). Prints one
JSON line: calls, rows, mismatches, and the wall seconds of each
function over the run (fast first, in the same call: same snapshot, same load) (slow test
``tests/cosim/test_pair_rows_fast.py``; its own process, as libsumo holds one
simulation per process).
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from cosim.cli.main import main
from cosim.control import fleet, relations


def run(scenario: str, until: str, out: str) -> dict[str, float]:
    tally: dict[str, float] = {
        "calls": 0, "rows": 0, "mismatches": 0, "python_mismatches": 0, "fast_s": 0.0,
        "ref_s": 0.0,
    }  # fmt: skip

    def both(rule, egos, X, lanes, movements, sizes, offset):  # type: ignore[no-untyped-def]
        t0 = time.perf_counter()
        fast = relations.beside_rows(rule, egos, X, lanes, movements, sizes, offset)
        t1 = time.perf_counter()
        ref = relations.beside_rows_reference(rule, egos, X, lanes, movements, sizes, offset)
        tally["fast_s"] += t1 - t0
        tally["ref_s"] += time.perf_counter() - t1
        tally["calls"] += 1
        tally["rows"] += int(ref.shape[0])
        if fast.shape != ref.shape or not np.array_equal(fast, ref):
            tally["mismatches"] += 1
        python = relations.beside_rows_python(rule, egos, X, lanes, movements, sizes, offset)
        if fast.shape != python.shape or not np.array_equal(fast, python):
            tally["python_mismatches"] += 1
        return ref

    fleet.beside_rows = both  # type: ignore[assignment]
    main(["run", scenario, "--until", until, "--out", out, "--quiet"])
    return tally


if __name__ == "__main__":
    print(json.dumps(run(*sys.argv[1:4])))
