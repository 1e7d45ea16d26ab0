"""Handovers of a run, two kinds kept apart: between junction planners and between fleets.

*Between junctions* (``junction`` events, ``<from> -> <to> (<movement>)``): a controlled
vehicle past one junction handed to the next junction's movement and planner. Per pair of
junctions: the count, the planner's own continuity figures (``plan_handoff`` events: the
distance between the reference of the plan left and of the plan entered at the handover
[m], their speed difference [m/s]) and the jump of the reference the vehicle was actually
given, from the record, by the second difference ``|r(i+1) - 2 r(i) + r(i-1)|`` [m] of the
recorded reference position (``ref_x``, ``ref_y``). A row holds the reference of the
fleet's step before it, so at a handover at step ``k`` the plan left gives row ``k`` and
the plan entered row ``k + 1`` (their ``plan_revision`` changes there). Smooth motion
gives ``|a| dt^2`` (0.04 m at 4 m/s^2 and dt 0.1 s, up to about 0.1 m on a tight turn); a
jump of the reference adds its size.

* ``max_reference_jump_m``: the handover's own jump, the second difference across that
  change of plan with the other two rows from one plan (centred on row ``k`` when rows
  ``k - 1`` and ``k`` have the same revision, on ``k + 1`` when rows ``k + 1`` and ``k + 2``
  do; the larger where both). A handover whose four rows hold another change of plan on
  both sides cannot be told apart from it: counted in ``jumps_not_separated``, no figure.
* ``max_window_jump_m``: the largest second difference over the steps ``k - 2 .. k + 3``,
  whichever plan made it. It also holds the re-plans near the handover: a vehicle the
  safety filter holds back more than ``planner.replan_deviation`` behind its reference
  is re-planned from where it is, and its reference steps back by that much (the heavy
  grid: 2-2.9 m, docs/measured.md); ``window_replans`` counts the handovers whose window
  holds such another change of plan.

A record without ``plan_revision`` gives the window's figure for both.

*Between fleets* (``handover`` events, ``<from> -> <to> (<reason>)``): a vehicle moved to
another fleet process, by region (reason ``region <junction>``: it entered another
fleet's part of the district) or by a fault (its fleet gone, late or answering with an
invalid state). Per pair of fleets, and per kind of reason.
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable
from pathlib import Path
from typing import NamedTuple

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cosim.report.recorder import iter_parts, table_columns

_JUNCTION = re.compile(r"(\S+) -> (\S+)")
_HANDOFF = re.compile(r"(\S+) -> (\S+) reference gap (\S+) m speed gap (\S+) m/s")
_FLEET = re.compile(r"(\S+) -> (\S+) \((.*)\)$")
WINDOW = (-2, 3)  # steps around a junction handover whose reference is read


class Jump(NamedTuple):
    """A junction handover's recorded reference jumps [m] (module docstring): its own
    (None: fewer than three rows, or not separable from another change of plan), the
    window's (None: fewer than three rows), and whether its own could not be told apart
    (``not_separated``) and whether the window holds another change of plan (``replan``)."""

    own: float | None
    window: float | None
    not_separated: bool = False
    replan: bool = False


def fleet_reason(reason: str) -> str:
    """The kind of a fleet handover's reason: ``region``, ``fleet gone``, ``missed
    deadline``, ``invalid state`` or ``other``."""
    if reason.startswith("region "):
        return "region"
    if reason.endswith(" gone"):
        return "fleet gone"
    if " missed step " in reason:
        return "missed deadline"
    if reason.startswith("no valid state from "):
        return "invalid state"
    return "other"


def _max(a: float | None, b: float) -> float:
    return b if a is None or b > a else a


def handover_figures(events: pa.Table, run_dir: Path | None = None) -> dict:
    """The run's handovers by kind (module docstring).

    Parameters
    ----------
    events : pa.Table
        The record's events (``step``, ``vehicle``, ``kind``, ``detail``).
    run_dir : Path, optional
        The run folder, whose vehicle table gives the reference jumps (None: not read,
        ``max_reference_jump_m`` stays None).
    """
    junction: dict = {
        "count": 0,
        "plan_handoffs": 0,
        "max_reference_gap_m": None,
        "max_speed_gap_m_s": None,
        "max_reference_jump_m": None,
        "worst_jump": None,
        "max_window_jump_m": None,
        "worst_window_jump": None,
        "window_replans": 0,
        "jumps_not_separated": 0,
        "pairs": {},
    }
    fleets: dict = {"count": 0, "by_reason": {}, "pairs": {}}
    out = {"junctions": junction, "fleets": fleets}
    if not events.num_rows:
        return out
    names = events.column_names
    steps = events["step"].to_pylist() if "step" in names else [None] * events.num_rows
    handovers: list[tuple[str, int, str]] = []  # vehicle, step, pair
    pending: dict[tuple[str, int], str] = {}  # (vehicle, step) of a junction event -> pair
    for step, vid, kind, detail in zip(
        steps,
        events["vehicle"].to_pylist(),
        events["kind"].to_pylist(),
        events["detail"].to_pylist(),
        strict=True,
    ):
        if kind == "junction":
            match = _JUNCTION.match(detail)
            if match is None:
                continue
            pair = f"{match.group(1)} -> {match.group(2)}"
            junction["count"] += 1
            fig = junction["pairs"].setdefault(pair, _pair())
            fig["count"] += 1
            if step is not None:
                handovers.append((vid, int(step), pair))
                pending[(vid, int(step))] = pair
        elif kind == "plan_handoff":
            match = _HANDOFF.match(detail)
            if match is None:
                continue
            # a planner process names the plan left "-" (another process's): the pair is
            # the junction event's of the same vehicle and step
            known = pending.get((vid, int(step)) if step is not None else ("", -1))
            pair = known if known is not None else f"{match.group(1)} -> {match.group(2)}"
            gap, dv = abs(float(match.group(3))), abs(float(match.group(4)))
            junction["plan_handoffs"] += 1
            junction["max_reference_gap_m"] = _max(junction["max_reference_gap_m"], gap)
            junction["max_speed_gap_m_s"] = _max(junction["max_speed_gap_m_s"], dv)
            fig = junction["pairs"].setdefault(pair, _pair())
            fig["plan_handoffs"] += 1
            fig["max_reference_gap_m"] = _max(fig["max_reference_gap_m"], gap)
            fig["max_speed_gap_m_s"] = _max(fig["max_speed_gap_m_s"], dv)
        elif kind == "handover":
            match = _FLEET.match(detail)
            if match is None:
                continue
            fleets["count"] += 1
            reason = fleet_reason(match.group(3))
            fleets["by_reason"][reason] = fleets["by_reason"].get(reason, 0) + 1
            pair = f"{match.group(1)} -> {match.group(2)}"
            fleets["pairs"][pair] = fleets["pairs"].get(pair, 0) + 1
    if run_dir is not None and handovers:
        for (vid, step, pair), jump in zip(
            handovers, reference_jumps(Path(run_dir), handovers), strict=True
        ):
            where = {"vehicle": vid, "step": step, "pair": pair}
            junction["window_replans"] += jump.replan
            junction["jumps_not_separated"] += jump.not_separated
            if jump.window is not None and (
                junction["max_window_jump_m"] is None or jump.window > junction["max_window_jump_m"]
            ):
                junction["max_window_jump_m"] = jump.window
                junction["worst_window_jump"] = where
            if jump.own is None:
                continue
            fig = junction["pairs"][pair]
            fig["max_reference_jump_m"] = _max(fig["max_reference_jump_m"], jump.own)
            if (
                junction["max_reference_jump_m"] is None
                or jump.own > junction["max_reference_jump_m"]
            ):
                junction["max_reference_jump_m"] = jump.own
                junction["worst_jump"] = where
    junction["pairs"] = dict(sorted(junction["pairs"].items()))
    fleets["pairs"] = dict(sorted(fleets["pairs"].items()))
    fleets["by_reason"] = dict(sorted(fleets["by_reason"].items()))
    return out


def _pair() -> dict:
    return {
        "count": 0,
        "plan_handoffs": 0,
        "max_reference_gap_m": None,
        "max_speed_gap_m_s": None,
        "max_reference_jump_m": None,
    }


def reference_jumps(run_dir: Path, handovers: Iterable[tuple[str, int, str]]) -> list[Jump]:
    """Per handover ``(vehicle, step, pair)``: its :class:`Jump` from the recorded reference
    position and plan revision of the rows of steps ``step + WINDOW`` (module docstring)."""
    listed = list(handovers)
    columns = set(table_columns(run_dir, "vehicles"))
    if not listed or not {"ref_x", "ref_y", "step", "id"} <= columns:
        return [Jump(None, None) for _ in listed]
    revised = "plan_revision" in columns
    lo, hi = WINDOW
    wanted_steps = sorted({k + d for _, k, _ in listed for d in range(lo, hi + 1)})
    ids = sorted({vid for vid, _, _ in listed})
    refs: dict[tuple[str, int], tuple[float, float, int]] = {}
    step_set, id_set = pa.array(wanted_steps, pa.int64()), pa.array(ids, pa.string())
    wanted = {(vid, k + d) for vid, k, _ in listed for d in range(lo, hi + 1)}
    names = ["step", "id", "ref_x", "ref_y", *(["plan_revision"] if revised else [])]
    for part in iter_parts(run_dir, "vehicles", names):
        step_col = pc.cast(part["step"], pa.int64())
        keep = pc.and_(pc.is_in(step_col, value_set=step_set), pc.is_in(part["id"], id_set))
        rows = part.filter(keep)
        revision = rows["plan_revision"].to_pylist() if revised else [0] * rows.num_rows
        for vid, k, x, y, rev in zip(
            rows["id"].to_pylist(),
            pc.cast(rows["step"], pa.int64()).to_pylist(),
            rows["ref_x"].to_pylist(),
            rows["ref_y"].to_pylist(),
            revision,
            strict=True,
        ):
            if (vid, k) in wanted and x is not None and not math.isnan(x):
                refs[(vid, k)] = (x, y, -1 if rev is None else int(rev))

    def second(vid: str, i: int) -> tuple[float, int, int, int] | None:
        """The second difference centred on row ``i`` and its three rows' revisions."""
        a, b, c = refs.get((vid, i - 1)), refs.get((vid, i)), refs.get((vid, i + 1))
        if a is None or b is None or c is None:
            return None
        d = float(np.hypot(c[0] - 2.0 * b[0] + a[0], c[1] - 2.0 * b[1] + a[1]))
        return d, a[2], b[2], c[2]

    out: list[Jump] = []
    for vid, k, _ in listed:
        centred = {i: second(vid, i) for i in range(k + lo + 1, k + hi)}
        found = [c for c in centred.values() if c is not None]
        window = max((c[0] for c in found), default=None)
        if not revised:
            out.append(Jump(window, window))
            continue
        # the window's revisions: a change anywhere but between rows k and k + 1 is a
        # re-plan of its own
        revs = [refs[(vid, i)][2] for i in range(k + lo, k + hi + 1) if (vid, i) in refs]
        steps = [i for i in range(k + lo, k + hi + 1) if (vid, i) in refs]
        replan = any(
            r0 != r1 and i0 != k for i0, r0, r1 in zip(steps, revs, revs[1:], strict=False)
        )
        before, after = centred.get(k), centred.get(k + 1)
        own_parts = []
        if before is not None and before[1] == before[2]:
            own_parts.append(before[0])  # rows k - 1, k of the plan left
        if after is not None and after[2] == after[3]:
            own_parts.append(after[0])  # rows k + 1, k + 2 of the plan entered
        own = max(own_parts) if own_parts else None
        not_separated = own is None and (before is not None or after is not None)
        out.append(Jump(own, window, not_separated, replan))
    return out
