"""Every pair of every step of a recorded run, related by the rule's numpy reference and
by the compiled batch (:mod:`cosim.control.rule_kernel`), compared.

    python bench/rule_kernel_runs.py RUN_DIR [--until S]

Per step: every pair (a, b), a < b, of the vehicles with a lane, as the report reads them
(``vehicles`` table, ``lanes.json``, the run's rule parameters: defaults of
:class:`cosim.safety.rule.RuleParams` unless ``report.json`` names others). The reference
is :func:`cosim.safety.rule.relate_pairs` (each vehicle's paths once per step), the
compiled one :func:`cosim.control.rule_kernel.relate_many` (one call per step). Prints
the pairs by kind, the mismatches (kind, leader or right of way) and each side's CPU
seconds; exits 1 on a mismatch.
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from collections import Counter
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from cosim.control.rule_kernel import KINDS, RuleTables, relate_many
from cosim.report.recorder import read_table
from cosim.safety.lanes import LANES_FILE, LaneRelations
from cosim.safety.rule import RuleParams, Vehicle, relate_pairs


def params_of(run: Path) -> RuleParams:
    try:
        found = json.loads((run / "report.json").read_text())["relation"]["params"]
        return RuleParams(
            **{k: v for k, v in found.items() if k in RuleParams.__dataclass_fields__}
        )
    except (OSError, KeyError, TypeError, ValueError):
        return RuleParams()


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("run", type=Path)
    ap.add_argument("--until", type=float, default=None, help="simulated seconds to compare")
    args = ap.parse_args(argv)
    lanes = LaneRelations.from_json(json.loads((args.run / LANES_FILE).read_text()))
    params = params_of(args.run)
    tables = RuleTables.of(lanes)
    cols = read_table(
        args.run, "vehicles", ["step", "t", "lane", "movement", "x", "y", "psi", "vx",
                               "length", "width"],
    ).to_pydict()  # fmt: skip
    step = np.asarray(cols["step"])
    t = np.asarray(cols["t"], dtype=float)
    kinds: Counter[str] = Counter()
    mismatches = 0
    cpu_ref = cpu_fast = 0.0
    steps = 0
    bounds = np.flatnonzero(np.diff(step)) + 1
    for a, b in zip(np.r_[0, bounds], np.r_[bounds, step.size], strict=True):
        if args.until is not None and t[a] > args.until:
            break
        rows = [r for r in range(a, b) if cols["lane"][r]]
        vs = [
            Vehicle(cols["lane"][r], cols["movement"][r] or "", float(cols["x"][r]),
                    float(cols["y"][r]), float(cols["psi"][r]), float(cols["vx"][r]),
                    float(cols["length"][r]), float(cols["width"][r]))
            for r in rows
        ]  # fmt: skip
        n = len(vs)
        if n < 2:
            continue
        steps += 1
        pairs = [(i, j) for i in range(n) for j in range(i + 1, n)]
        t0 = time.process_time()
        ref = relate_pairs(lanes, vs, pairs, params)
        t1 = time.process_time()
        k, ld, gw = relate_many(tables, vs, np.array(pairs), params)
        t2 = time.process_time()
        cpu_ref += t1 - t0
        cpu_fast += t2 - t1
        for p, r, kk, ll, gg in zip(pairs, ref, k.tolist(), ld.tolist(), gw.tolist(), strict=True):
            kinds[r.kind] += 1
            if (KINDS[kk], ll, gg) != (r.kind, r.leader, r.gives_way):
                mismatches += 1
                if mismatches <= 5:
                    print(f"mismatch at step {step[a]}: {vs[p[0]]} / {vs[p[1]]}: {r} vs "
                          f"{(KINDS[kk], ll, gg)}")  # fmt: skip
    total = sum(kinds.values())
    print(f"{args.run.name}: {steps} steps, {total} pairs ({dict(kinds)}), mismatches {mismatches}")
    load = Path("/proc/loadavg").read_text()[:14]
    ratio = cpu_ref / max(cpu_fast, 1e-9)
    print(
        f"CPU s: reference {cpu_ref:.2f}, compiled {cpu_fast:.2f} ({ratio:.1f} times); load {load}"
    )
    return 1 if mismatches else 0


if __name__ == "__main__":
    raise SystemExit(main())
