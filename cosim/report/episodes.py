"""The relation rule judged on a run's record: each near pair's relation per step, the
episodes below their relation's bound, and who was responsible for each
(:mod:`cosim.safety.rule`; docs/reports.md, "The relation rule").

A pair is *near* when its centre distance is below ``max(d_min, half diagonals +
lateral_clearance)``: farther apart neither bound can be broken. An episode is a run of
consecutive steps in which one pair (involving an automated vehicle) is below its
bound; its relation and responsibility are those of its first step (the onset).

Without lanes (a record written before the ``lane`` column, or a run folder without
``lanes.json``) every pair is ``unclassified`` and judged by the centre distance, and
the automated vehicle is responsible for every episode: today's any-pair rule.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterable

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cosim.report.spacing import step_blocks, step_pairs
from cosim.safety.footprint import footprint_gaps
from cosim.safety.lanes import LaneRelations
from cosim.safety.responsibility import CAUSES, RESPONSIBLE, Track, responsibility
from cosim.safety.rule import (
    RELATIONS,
    UNCLASSIFIED,
    Branch,
    RuleParams,
    Vehicle,
    paths_ahead,
    relate,
    violates,
)

MAX_LISTED = 100  # episodes listed in report.json (the longest; all are counted)
KINDS = (*RELATIONS, UNCLASSIFIED)
COLUMNS = ("step", "t", "id", "automated", "x", "y", "psi", "vx", "a", "length", "width")


def _columns(vehicles: pa.Table) -> dict[str, np.ndarray]:
    step = vehicles["step"].to_numpy()
    order = np.argsort(step, kind="stable")
    cols = {n: vehicles[n].to_numpy(zero_copy_only=False)[order] for n in COLUMNS}
    for name in ("lane", "movement"):
        if name in vehicles.column_names:
            raw = pc.fill_null(vehicles[name], "").to_numpy(zero_copy_only=False)
            cols[name] = raw[order]
        else:
            cols[name] = np.full(len(order), "", dtype=object)
    return cols


def _track(cols: dict[str, np.ndarray], rows: np.ndarray) -> Track:
    return Track(
        t=cols["t"][rows].astype(float),
        x=cols["x"][rows].astype(float),
        y=cols["y"][rows].astype(float),
        psi=cols["psi"][rows].astype(float),
        v=cols["vx"][rows].astype(float),
        a=np.nan_to_num(cols["a"][rows].astype(float)),
        lane=tuple(cols["lane"][rows]),
    )


def relation_episodes(vehicles: pa.Table, lanes: LaneRelations | None, params: RuleParams) -> dict:
    """The relation rule's figures of a vehicle table (``report.json``'s ``relation``
    without ``pass``, ``reasons`` and ``note``)."""
    return relation_episodes_chunks(lambda: [vehicles], lanes, params)


def relation_episodes_chunks(
    chunks: Callable[[], Iterable[pa.Table]], lanes: LaneRelations | None, params: RuleParams
) -> dict:
    """:func:`relation_episodes` of the vehicle table given in chunks of whole steps, in
    step order (:func:`cosim.report.recorder.iter_steps`); ``chunks()`` is called twice:
    once for the episodes, one chunk's columns held at a time, once for the rows of the
    vehicles in an episode, which the responsibility is judged on."""
    near_steps = dict.fromkeys(KINDS, 0)
    below_steps = dict.fromkeys(KINDS, 0)
    steps_below = 0
    open_eps: dict[tuple[str, str], dict] = {}
    found: list[dict] = []
    for chunk in chunks():
        cols = _columns(chunk)
        for lo, hi in step_blocks(cols["step"]):
            steps_below += _block_episodes(
                {k: v[lo:hi] for k, v in cols.items()},
                lanes, params, near_steps, below_steps, open_eps, found,
            )  # fmt: skip
    if found:
        involved = pa.array(sorted({v for e in found for v in e["vehicles"]}), pa.string())
        rows = [c.filter(pc.is_in(c["id"], value_set=involved)) for c in chunks()]
        _judge(found, _columns(pa.concat_tables(rows)), lanes, params)
    return _summarise(found, near_steps, below_steps, steps_below)


def _block_episodes(
    cols: dict[str, np.ndarray],
    lanes: LaneRelations | None,
    params: RuleParams,
    near_steps: dict[str, int],
    below_steps: dict[str, int],
    open_eps: dict[tuple[str, str], dict],
    found: list[dict],
) -> int:
    """The steps of one block of whole steps (:func:`~cosim.report.spacing.step_blocks`):
    updates the counts and episodes, returns its steps below.

    Distances, bounds and footprint gaps are computed for the whole block at once (each
    pair's figures are elementwise, so they equal a step's own bit for bit); only the near
    pairs are related one by one, in step order."""
    step = cols["step"]
    if step.size < 2:
        return 0
    auto = cols["automated"].astype(bool)
    ii, jj = step_pairs(step, auto)
    if ii.size == 0:
        return 0
    xy = np.stack([cols["x"], cols["y"]], -1).astype(float)
    d = np.hypot(xy[ii, 0] - xy[jj, 0], xy[ii, 1] - xy[jj, 1])
    L = cols["length"].astype(float)
    W = cols["width"].astype(float)
    hd = 0.5 * np.hypot(L, W)
    reach = np.maximum(params.d_min, hd[ii] + hd[jj] + params.lateral_clearance)
    near = np.flatnonzero(d < reach)
    if near.size == 0:
        return 0
    gaps = footprint_gaps(xy, cols["psi"].astype(float), L, W, ii[near], jj[near])
    # the first row of each pair's step: its t is the step's
    first = np.searchsorted(step, step[ii[near]], side="left")
    paths: dict[int, list[Branch] | None] = {}  # by row: a row is one vehicle in one step
    vehicles_here: dict[int, Vehicle] = {}
    below: set[int] = set()
    for q, gap, a in zip(near.tolist(), gaps.tolist(), first.tolist(), strict=True):
        i, j = int(ii[q]), int(jj[q])
        if not auto[i]:  # the automated vehicle first: A
            i, j = j, i
        for g in (i, j):
            if g not in vehicles_here:
                vehicles_here[g] = Vehicle(
                    cols["lane"][g], cols["movement"][g], float(cols["x"][g]),
                    float(cols["y"][g]), float(cols["psi"][g]), float(cols["vx"][g]),
                    float(L[g]), float(W[g]),
                )  # fmt: skip
                paths[g] = (
                    paths_ahead(lanes, vehicles_here[g], params.look_ahead)
                    if lanes is not None
                    else None
                )
        rel = relate(lanes, vehicles_here[i], vehicles_here[j], params, (paths[i], paths[j]))
        near_steps[rel.kind] += 1
        dq = float(d[q])
        if not violates(rel.kind, dq, gap, params):
            continue
        k = int(step[a])
        below.add(k)
        below_steps[rel.kind] += 1
        ida, ids = str(cols["id"][i]), str(cols["id"][j])
        pair = (ida, ids)
        e = open_eps.get(pair)
        t = float(cols["t"][a])
        if e is None or e["last_step"] != k - 1:
            e = {
                "vehicles": [ida, ids],
                "two_automated": bool(auto[j]),
                "relation": rel.kind,
                "_relation": rel,
                "start_step": k,
                "start_t": t,
                "last_step": k,
                "duration_steps": 0,
                "min_distance_m": math.inf,
                "min_gap_m": math.inf,
                "min_t": t,
            }
            open_eps[pair] = e
            found.append(e)
        e["last_step"] = k
        e["duration_steps"] += 1
        if dq < e["min_distance_m"]:
            e["min_distance_m"], e["min_t"] = dq, t
        e["min_gap_m"] = min(e["min_gap_m"], gap)
    return len(below)


def _around(rows: np.ndarray, t: np.ndarray, t0: float, t1: float) -> np.ndarray:
    """The rows (of one vehicle, in step order) with t0 <= t <= t1 [s]."""
    tr = t[rows]
    return rows[(tr >= t0 - 1e-9) & (tr <= t1 + 1e-9)]


def _judge(
    found: list[dict],
    cols: dict[str, np.ndarray],
    lanes: LaneRelations | None,
    params: RuleParams,
) -> None:
    """Responsibility and the proper-response check of every episode."""
    if not found:
        return
    order = np.lexsort((cols["step"], cols["id"].astype(str)))
    ids_sorted = cols["id"][order].astype(str)
    uniq, first = np.unique(ids_sorted, return_index=True)
    last = np.append(first[1:], ids_sorted.size)
    where = {str(u): order[f:e] for u, f, e in zip(uniq, first, last, strict=True)}
    before = params.cut_in_window + params.reaction_time
    after = params.reaction_time + 0.5
    for e in found:
        rel = e.pop("_relation")
        e.pop("last_step")
        t0 = e["start_t"]

        va, vs = e["vehicles"]
        ta, ts = (
            _track(cols, _around(where[v], cols["t"], t0 - before, t0 + after)) for v in (va, vs)
        )
        verdict = responsibility(lanes, rel, ta, ts, t0, params, s_automated=e["two_automated"])
        e["responsible"] = verdict.responsible
        e["cause"] = verdict.cause
        e["proper_response"] = verdict.response.as_dict() if verdict.response else None
        e["min_gap_m"] = e["min_gap_m"] if math.isfinite(e["min_gap_m"]) else None


def _summarise(
    found: list[dict], near_steps: dict[str, int], below_steps: dict[str, int], steps_below: int
) -> dict:
    table = {k: dict.fromkeys(RESPONSIBLE, 0) for k in KINDS}
    by_cause = dict.fromkeys(CAUSES, 0)
    for e in found:
        table[e["relation"]][e["responsible"]] += 1
        by_cause[e["cause"]] += 1
    longest = sorted(found, key=lambda e: (-e["duration_steps"], e["start_step"]))
    listed = sorted(longest[:MAX_LISTED], key=lambda e: e["start_step"])
    return {
        "near_pair_steps": near_steps,
        "pair_steps_below": below_steps,
        "steps_below": steps_below,
        "episodes": {
            "count": len(found),
            "by_relation": {k: sum(table[k].values()) for k in KINDS},
            "by_responsibility": {r: sum(table[k][r] for k in KINDS) for r in RESPONSIBLE},
            "by_relation_and_responsibility": table,
            "by_cause": by_cause,
            "listed": listed,
        },
    }
