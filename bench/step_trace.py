"""Where the time of a co-simulation step goes: a breakdown from ``COSIM_TRACE`` files.

    COSIM_TRACE=/tmp/tr .venv/bin/cosim run four_way --until 60 --fleets 2 --quiet
    python bench/step_trace.py /tmp/tr [--from 200] [--to 600] [--json]

(:mod:`cosim.bus.steptrace`: every process of the run writes its events; the clock is
the machine's ``CLOCK_MONOTONIC``, shared by the processes.) Per step in the range,
in microseconds, median / mean / p90: the sim's work before the world put (SUMO step,
snapshot, planner, encode), the put, each fleet's world hop (sim's put to the fleet's
callback), hand-over to the fleet's loop, compute, done put, the done hop back (the
last fleet's put to the sim's callback), the sim's hand-over, its wait, its work
after the answers (write-back, record, spacing check) and the whole step. An
embedded run (no fleet process) has only the sim's lines.
"""

from __future__ import annotations

import argparse
import bisect
import json
import statistics
from collections import defaultdict
from pathlib import Path


def load(folder: Path) -> list[list[tuple[int, str, int, str]]]:
    procs = []
    for f in sorted(folder.glob("*.txt")):
        rows = []
        for line in f.read_text().splitlines():
            ns, kind, step, *key = line.split(" ", 3)
            rows.append((int(ns), kind, int(step), key[0] if key else ""))
        procs.append(rows)
    return procs


def breakdown(procs, lo: int, hi: int) -> dict[str, list[float]]:
    sims = [p for p in procs if any(r[1] == "s_start" for r in p)]
    if len(sims) != 1:
        raise SystemExit(f"expected the events of one sim process, found {len(sims)}")
    sim = sims[0]
    fleets = [p for p in procs if p is not sim and any(r[1] == "f_start" for r in p)]
    S: dict[int, dict[str, int]] = defaultdict(dict)
    done_cb: list[int] = []
    for ns, kind, step, key in sim:
        if kind == "cb":
            if key.endswith("/done"):
                done_cb.append(ns)
        else:
            S[step][kind] = ns
    F = []
    for p in fleets:
        fs: dict[int, dict[str, int]] = defaultdict(dict)
        world_cb = [ns for ns, kind, _, key in p if kind == "cb" and key.endswith("/world")]
        for ns, kind, step, _ in p:
            if kind != "cb":
                fs[step][kind] = ns
        for f in fs.values():  # the world this step handled: the last one received before it
            if "f_start" in f:
                i = bisect.bisect_right(world_cb, f["f_start"]) - 1
                if i >= 0:
                    f["cb"] = world_cb[i]
        F.append(fs)
    cols: dict[str, list[float]] = defaultdict(list)
    us = 1e-3
    for k in range(lo, hi):
        s = S.get(k, {})
        if not {"s_start", "s_put0", "s_put1", "s_got", "s_end"} <= s.keys():
            continue
        cols["sim: SUMO, snapshot, planner, encode"].append((s["s_put0"] - s["s_start"]) * us)
        cols["sim: world put"].append((s["s_put1"] - s["s_put0"]) * us)
        puts = []
        for i, fs in enumerate(F):
            f = fs.get(k, {})
            if {"cb", "f_start", "f_enc", "f_put"} <= f.keys():
                cols[f"fleet {i + 1}: world hop"].append((f["cb"] - s["s_put0"]) * us)
                cols[f"fleet {i + 1}: hand-over to its loop"].append((f["f_start"] - f["cb"]) * us)
                cols[f"fleet {i + 1}: compute"].append((f["f_enc"] - f["f_start"]) * us)
                cols[f"fleet {i + 1}: done put"].append((f["f_put"] - f["f_enc"]) * us)
                puts.append(f["f_put"])
        a = bisect.bisect_left(done_cb, s["s_put1"])
        b = bisect.bisect_right(done_cb, s["s_got"])
        if F and puts and b > a:
            last = done_cb[b - 1]
            cols["done hop (last fleet's put to sim callback)"].append((last - max(puts)) * us)
            cols["sim: hand-over to its loop"].append((s["s_got"] - last) * us)
        cols["sim: wait for the answers"].append((s["s_got"] - s["s_put1"]) * us)
        cols["sim: write-back, record, spacing"].append((s["s_end"] - s["s_got"]) * us)
        cols["step"].append((s["s_end"] - s["s_start"]) * us)
    return cols


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("folder", type=Path)
    ap.add_argument("--from", dest="lo", type=int, default=200, help="first step")
    ap.add_argument("--to", dest="hi", type=int, default=600, help="step after the last")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    cols = breakdown(load(args.folder), args.lo, args.hi)
    out = {}
    print(f"{'per SUMO step [us]':46s} {'median':>8s} {'mean':>8s} {'p90':>8s}")
    for name, values in cols.items():
        xs = sorted(values)
        row = (statistics.median(xs), statistics.fmean(xs), xs[int(0.9 * (len(xs) - 1))])
        out[name] = dict(zip(("median", "mean", "p90"), row, strict=True))
        print(f"{name:46s} {row[0]:8.0f} {row[1]:8.0f} {row[2]:8.0f}")
    if args.json:
        print(json.dumps(out))


if __name__ == "__main__":
    main()
