"""Spacing of a run from the vehicle table: minimum distance, steps below d_min,
episodes with their onset, footprint overlaps (docs/reports.md, "Spacing episodes")."""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pyarrow as pa

from cosim.report.metrics import finite
from cosim.safety.footprint import overlapping

MAX_EPISODES = 100  # spacing episodes listed in report.json (the longest; all are counted)
MAX_BLOCK_PAIRS = 500_000  # row pairs held at once (about 4 MB per index or value array)

# Onset of a spacing episode with a SUMO-driven vehicle S, seen from the automated
# vehicle A at the episode's first step (docs/reports.md, "Spacing episodes"). It
# describes the geometry; it assigns no fault.
PARALLEL_HEADING_DEG = 30.0  # |heading difference| up to this: the two drive side by side

SAME_LANE_OFFSET_M = 2.0  # |lateral offset| below this: one behind the other in a lane

ONSETS = (
    "drew_level_from_behind",  # parallel lanes, S behind A and faster along A's heading
    "automated_drew_level",  # parallel lanes, A behind S and faster
    "side_by_side",  # parallel lanes, neither closing from behind (e.g. both queued)
    "same_lane_sumo_driven_behind",
    "same_lane_automated_behind",
    "crossing",  # headings more than PARALLEL_HEADING_DEG apart
)


def onset(dx: float, dy: float, psi_a: float, v_a: float, psi_s: float, v_s: float) -> str:
    """How an episode of automated A and SUMO-driven S began; (dx, dy) = S minus A [m]."""
    dpsi = math.remainder(psi_s - psi_a, math.tau)
    if abs(dpsi) > math.radians(PARALLEL_HEADING_DEG):
        return "crossing"
    c, s = math.cos(psi_a), math.sin(psi_a)
    lon, lat = c * dx + s * dy, -s * dx + c * dy
    if abs(lat) < SAME_LANE_OFFSET_M:
        return "same_lane_sumo_driven_behind" if lon < 0.0 else "same_lane_automated_behind"
    closing = v_s * math.cos(dpsi) - v_a  # S's speed along A's heading minus A's
    if lon < 0.0 and closing > 0.0:
        return "drew_level_from_behind"
    if lon > 0.0 and closing < 0.0:
        return "automated_drew_level"
    return "side_by_side"


def _episodes(found: list[dict]) -> dict:
    """The spacing episodes for report.json: count and the longest ``MAX_EPISODES``."""
    by_onset = dict.fromkeys(ONSETS, 0)
    for e in found:
        e["duration_steps"] = e.pop("steps")
        e.pop("last_step")
        if e["onset"] is not None:
            by_onset[e["onset"]] += e["duration_steps"]
    longest = sorted(found, key=lambda e: (-e["duration_steps"], e["start_step"]))
    listed = sorted(longest[:MAX_EPISODES], key=lambda e: e["start_step"])
    return {"count": len(found), "listed": listed, "sumo_driven_steps_by_onset": by_onset}


def step_pairs(step: np.ndarray, automated: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Row pairs ``(i, j)`` of rows sorted by ``step``: within each step ``i < j`` with an
    automated vehicle in the pair, in step order and, within a step, in
    :func:`~cosim.safety.footprint.pair_distances`'s order (``np.triu_indices``). One
    index array per step size instead of one call per step."""
    n = step.size
    bounds = np.flatnonzero(np.diff(step)) + 1
    starts = np.concatenate(([0], bounds)).astype(np.int64)
    sizes = np.diff(np.concatenate((starts, [n])))
    ii, jj, group = [], [], []
    for size in np.unique(sizes[sizes >= 2]):
        which = np.flatnonzero(sizes == size)
        ti, tj = np.triu_indices(int(size), 1)
        ii.append((starts[which, None] + ti).ravel())
        jj.append((starts[which, None] + tj).ravel())
        group.append(np.repeat(which, ti.size))
    if not ii:
        return np.zeros(0, np.int64), np.zeros(0, np.int64)
    order = np.argsort(np.concatenate(group), kind="stable")  # each step's block kept whole
    i, j = np.concatenate(ii)[order], np.concatenate(jj)[order]
    keep = automated[i] | automated[j]
    return i[keep], j[keep]


def step_blocks(step: np.ndarray, max_pairs: int | None = None) -> list[tuple[int, int]]:
    """Row ranges ``[lo, hi)`` of whole steps of rows sorted by ``step``, in order, each
    with at most ``max_pairs`` row pairs beyond its last step's (a chunk of a big network's
    record would otherwise hold hundreds of millions of pairs at once); ``max_pairs``:
    :data:`MAX_BLOCK_PAIRS` unless given."""
    limit = MAX_BLOCK_PAIRS if max_pairs is None else max_pairs
    n = step.size
    if n == 0:
        return []
    bounds = np.flatnonzero(np.diff(step)) + 1
    starts = np.concatenate(([0], bounds)).astype(np.int64)
    sizes = np.diff(np.concatenate((starts, [n])))
    before = np.cumsum(sizes * (sizes - 1) // 2) - sizes * (sizes - 1) // 2
    block = before // max(int(limit), 1)  # the pairs before a step start its block
    first = np.flatnonzero(np.diff(block)) + 1
    los = starts[np.concatenate(([0], first))]
    his = np.concatenate((los[1:], [n]))
    return [(int(lo), int(hi)) for lo, hi in zip(los, his, strict=True)]


def step_dt(t: np.ndarray) -> float:
    """The step [s] of a record's ``t`` column: the median gap between its times."""
    return float(np.median(np.diff(np.unique(t)))) if t.size > 1 else 0.0


def spacing_from_record(vehicles: pa.Table, d_min: float) -> dict:
    """Minimum distance, violation steps and overlaps recomputed from the vehicle table."""
    return spacing_from_chunks([vehicles], d_min, step_dt(vehicles["t"].to_numpy()))


def spacing_from_chunks(chunks: Iterable[pa.Table], d_min: float, dt: float) -> dict:
    """:func:`spacing_from_record` of the vehicle table given in chunks of whole steps
    (:func:`cosim.report.recorder.iter_steps`), in step order; ``dt``: :func:`step_dt`
    of the whole table's ``t``. Only one chunk's columns are held at a time."""
    best: tuple[float, tuple[int, float, str, str, float, float] | None] = (math.inf, None)
    violation_steps = 0
    by_kind = {"automated_pairs": 0, "with_sumo_driven": 0}
    below_s = 0.0
    overlaps: list[dict] = []
    episodes: dict[tuple[str, str], dict] = {}  # the latest episode of each pair
    episode_list: list[dict] = []
    for chunk in chunks:
        step = chunk["step"].to_numpy()
        order = np.argsort(step, kind="stable")
        step = step[order]
        cols = {
            n: chunk[n].to_numpy(zero_copy_only=False)[order]
            for n in ("x", "y", "psi", "vx", "length", "width", "automated", "id", "t")
        }
        for lo, hi in step_blocks(step):
            best, violation_steps, below_s = _block_spacing(
                step[lo:hi], {k: v[lo:hi] for k, v in cols.items()}, d_min, dt, best,
                violation_steps, below_s, by_kind, overlaps, episodes, episode_list,
            )  # fmt: skip
    where = None
    if best[1] is not None:
        k, t, va, vb, x, y = best[1]
        where = {"step": k, "t": t, "vehicles": [va, vb], "x": x, "y": y}
    return {
        "min_distance_m": finite(best[0]),
        "min_distance_where": where,
        "spacing_violations": violation_steps,
        "spacing_violations_by_pair": by_kind,
        "spacing_episodes": _episodes(episode_list),
        "time_below_d_min_s": below_s,
        "overlaps": overlaps,
    }


_Best = tuple[float, tuple[int, float, str, str, float, float] | None]


def _block_spacing(
    step: np.ndarray,
    cols: dict[str, np.ndarray],
    d_min: float,
    dt: float,
    best: _Best,
    violation_steps: int,
    below_s: float,
    by_kind: dict[str, int],
    overlaps: list[dict],
    episodes: dict[tuple[str, str], dict],
    episode_list: list[dict],
) -> tuple[_Best, int, float]:
    """The steps of one block of whole steps (rows sorted by step, :func:`step_blocks`):
    updates the lists and dicts, returns the running scalars. Every pair's distance and
    overlap test is computed for the whole block at once (elementwise: a step's own
    figures bit for bit); the steps below ``d_min`` and their pairs are then taken in step
    order."""
    auto = cols["automated"].astype(bool)
    ii, jj = step_pairs(step, auto)
    if ii.size == 0:
        return best, violation_steps, below_s
    xy = np.stack([cols["x"], cols["y"]], -1)
    d = np.hypot(xy[ii, 0] - xy[jj, 0], xy[ii, 1] - xy[jj, 1])
    low = d
    if np.isnan(d).any():  # a step-by-step scan's argmin stops at a NaN: the step is skipped
        low = np.where(np.isin(step[ii], step[ii[np.isnan(d)]]), np.inf, d)
    p = int(np.argmin(low))  # the first lowest in step order, as a step-by-step scan keeps
    if low[p] < best[0]:
        a = int(np.searchsorted(step, step[ii[p]], side="left"))
        best = (
            float(d[p]),
            (
                int(step[a]),
                float(cols["t"][a]),
                str(cols["id"][ii[p]]),
                str(cols["id"][jj[p]]),
                float(xy[ii[p], 0]),
                float(xy[ii[p], 1]),
            ),
        )
    close = np.flatnonzero(d < d_min)
    if close.size:
        both = auto[ii[close]] & auto[jj[close]]
        first = np.searchsorted(step, step[ii[close]], side="left")  # each pair's step's row
        cuts = np.flatnonzero(np.diff(first)) + 1
        for sl in np.split(np.arange(close.size), cuts):  # one step below d_min at a time
            violation_steps += 1
            below_s += dt
            by_kind["automated_pairs"] += int(both[sl].any())
            by_kind["with_sumo_driven"] += int((~both[sl]).any())
            a = int(first[sl[0]])
            k = int(step[a])
            for q, two_automated in zip(close[sl], both[sl], strict=True):
                first_id, second_id = sorted((str(cols["id"][ii[q]]), str(cols["id"][jj[q]])))
                pair = (first_id, second_id)
                e = episodes.get(pair)
                if e is None or e["last_step"] != k - 1:  # a new episode of this pair
                    kind = None
                    if not two_automated:
                        qa, qs = ii[q], jj[q]
                        if not cols["automated"][qa]:
                            qa, qs = qs, qa
                        kind = onset(
                            float(cols["x"][qs] - cols["x"][qa]),
                            float(cols["y"][qs] - cols["y"][qa]),
                            float(cols["psi"][qa]),
                            float(cols["vx"][qa]),
                            float(cols["psi"][qs]),
                            float(cols["vx"][qs]),
                        )
                    e = {
                        "vehicles": list(pair),
                        "two_automated": bool(two_automated),
                        "onset": kind,
                        "start_step": k,
                        "start_t": float(cols["t"][a]),
                        "last_step": k,
                        "steps": 0,
                        "min_distance_m": math.inf,
                        "min_t": float(cols["t"][a]),
                    }
                    episodes[pair] = e
                    episode_list.append(e)
                e["last_step"] = k
                e["steps"] += 1
                if d[q] < e["min_distance_m"]:
                    e["min_distance_m"], e["min_t"] = float(d[q]), float(cols["t"][a])
    L, W = cols["length"], cols["width"]
    hd = 0.5 * np.hypot(L, W)
    near = d < hd[ii] + hd[jj]
    if near.any():
        hit = overlapping(xy, cols["psi"], L, W, ii[near], jj[near])
        for i, j in zip(ii[near][hit], jj[near][hit], strict=True):
            a = int(np.searchsorted(step, step[i], side="left"))
            overlaps.append(
                {
                    "step": int(step[a]),
                    "t": float(cols["t"][a]),
                    "vehicles": [str(cols["id"][i]), str(cols["id"][j])],
                }
            )
    return best, violation_steps, below_s
