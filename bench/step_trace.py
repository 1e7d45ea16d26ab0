"""Where the time of a co-simulation step goes: a breakdown from ``COSIM_TRACE`` files.

    COSIM_TRACE=/tmp/tr .venv/bin/cosim run four_way --until 60 --fleets 2 --quiet
    python bench/step_trace.py /tmp/tr [--from 200] [--to 600] [--json]

(:mod:`cosim.bus.steptrace`: every process of the run writes its events; the clock is
the machine's ``CLOCK_MONOTONIC``, shared by the processes.) Per step in the range,
in microseconds, median / mean / p90: the sim's work before the world put (SUMO step,
snapshot, planner, encode), the put, its work after the put until it blocks (the
watch), each fleet's world hop (sim's put to the fleet's callback; also on the steps
where the fleet was blocked in its wait before the put, and the share of such steps
in per cent), hand-over to the fleet's loop, compute, done put, the call of its done
put to the sim's taking that done, the done hop back (the last fleet's put returned to
the sim's callback), the sim's hand-over, its wait, its work after the answers
(write-back, record, spacing check) and the whole step. An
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
    done_by: dict[str, list[int]] = defaultdict(list)  # fleet name -> the sim's takes
    waits: list[int] = []  # the sim about to block
    for ns, kind, step, key in sim:
        if kind == "cb":
            if key.endswith("/done"):
                done_cb.append(ns)
                done_by[key.rsplit("/", 1)[0]].append(ns)
        elif kind == "s_wait":
            waits.append(ns)
        else:
            S[step][kind] = ns
    F = []
    for p in fleets:
        fs: dict[int, dict[str, int]] = defaultdict(dict)
        world_cb = [ns for ns, kind, _, key in p if kind == "cb" and key.endswith("/world")]
        for ns, kind, step, key in p:
            if kind == "f_wait":  # the wait after answering ``step``: the last one counts
                fs[step + 1]["wait"] = ns
            elif kind != "cb":
                fs[step][kind] = ns
                if kind == "f_put" and key:
                    fs[step]["name"] = key  # type: ignore[assignment]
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
        if "s_enc" in s:
            cols["sim: SUMO, snapshot, planner"].append((s["s_enc"] - s["s_start"]) * us)
            cols["sim: world encode"].append((s["s_put0"] - s["s_enc"]) * us)
        else:
            cols["sim: SUMO, snapshot, planner, encode"].append((s["s_put0"] - s["s_start"]) * us)
        cols["sim: world put"].append((s["s_put1"] - s["s_put0"]) * us)
        puts = []
        for i, fs in enumerate(F):
            f = fs.get(k, {})
            if {"cb", "f_start", "f_enc", "f_put"} <= f.keys():
                name = f"fleet {i + 1}"
                hop = (f["cb"] - s["s_put0"]) * us
                cols[f"{name}: world hop"].append(hop)
                if "wait" in f:  # blocked before the put: the hop is Zenoh's and a wake-up
                    idle = f["wait"] < s["s_put0"]
                    cols[f"{name}: blocked when the world was put [%]"].append(100.0 * idle)
                    if idle:
                        cols[f"{name}: world hop, when blocked before the put"].append(hop)
                cols[f"{name}: hand-over to its loop"].append((f["f_start"] - f["cb"]) * us)
                if "f_dec" in f:
                    cols[f"{name}: of which: to the world decoded"].append(
                        (f["f_dec"] - f["cb"]) * us
                    )
                cols[f"{name}: compute"].append((f["f_enc"] - f["f_start"]) * us)
                if "f_cols" in f:
                    cols[f"{name}: of which: done encode"].append((f["f_enc"] - f["f_cols"]) * us)
                cols[f"{name}: done put"].append((f["f_put"] - f["f_enc"]) * us)
                takes = done_by.get(str(f.get("name", "")), [])
                j = bisect.bisect_right(takes, f["f_enc"])
                if j < len(takes) and takes[j] <= s["s_got"]:
                    cols[f"{name}: done put called to the sim's take"].append(
                        (takes[j] - f["f_enc"]) * us
                    )
                puts.append(f["f_put"])
        w = bisect.bisect_left(waits, s["s_put1"])
        if w < len(waits) and waits[w] < s["s_got"]:
            cols["sim: after its put, until it blocks"].append((waits[w] - s["s_put1"]) * us)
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
