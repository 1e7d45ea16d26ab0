"""Per-junction figures of a run: throughput, delay and handovers of each controlled junction.

A vehicle's passage through a junction is its rows (``record/vehicles``) with a movement
of that junction (``junctions.json``, written by ``cosim run``: each junction's centre
and its movements' junction entry, exit and length, raw arc lengths [m]). A passage is
*through* once its reference point passed the movement's junction exit. Its delay [s]
is the time it spent on the movement's rows minus the time the distance it covered there
takes at ``v_free`` (``planner.v_max``): a turn's slower crossing counts as delay, so
compare junctions by the same movements, or runs of one scenario with each other.

Handovers between junctions are the recorded ``junction`` events (``<from> -> <to>``);
``plan_handoff`` events carry the gap between the reference of the plan a vehicle left
and of the plan it entered, at the handover [m, m/s].
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cosim.report.run_folder import JUNCTIONS_FILE, read_json

_HANDOFF = re.compile(r"(\S+) -> (\S+) reference gap (\S+) m speed gap (\S+) m/s")


def read_junctions(run_dir: Path) -> dict[str, dict] | None:
    """The run folder's ``junctions.json``, or None (a run recorded before it existed)."""
    data = read_json(Path(run_dir) / JUNCTIONS_FILE)
    return data if isinstance(data, dict) and data else None


def _stats(values: list[float]) -> dict[str, float | None]:
    if not values:
        return {"mean_s": None, "p50_s": None, "p95_s": None, "max_s": None}
    a = np.asarray(values)
    return {
        "mean_s": float(a.mean()),
        "p50_s": float(np.percentile(a, 50)),
        "p95_s": float(np.percentile(a, 95)),
        "max_s": float(a.max()),
    }


def junction_figures(
    vehicles: pa.Table,
    events: pa.Table,
    junctions: dict[str, dict],
    dt: float,
    v_free: float,
    simulated_s: float,
) -> dict[str, dict]:
    """Figures of each junction of ``junctions`` (module docstring), keyed by junction id.

    Parameters
    ----------
    vehicles : pa.Table
        The record's vehicle rows (``id``, ``t``, ``automated``, ``movement``, ``s``).
    events : pa.Table
        The record's events (``vehicle``, ``kind``, ``detail``).
    junctions : dict
        ``junctions.json``.
    dt : float
        SUMO step [s].
    v_free : float
        Free speed [m/s] of the delay.
    simulated_s : float
        Simulated time [s] of the run (throughput per hour).
    """
    movement_of = {m: j for j, spec in junctions.items() for m in spec["movements"]}
    out: dict[str, dict] = {
        j: {
            "center": spec["center"],
            "vehicles": 0,
            "automated": 0,
            "sumo_driven": 0,
            "through": 0,
            "through_automated": 0,
            "throughput_veh_per_h": 0.0,
            "delay": _stats([]),
            "delay_automated": _stats([]),
            "handovers_in": 0,
            "handovers_out": 0,
            "plan_handoffs": 0,
            "max_reference_gap_m": None,
            "max_speed_gap_m_s": None,
        }
        for j, spec in junctions.items()
    }
    if vehicles.num_rows and {"movement", "s"} <= set(vehicles.column_names):
        rows = vehicles.select(["id", "t", "s", "movement", "automated"]).filter(
            pc.not_equal(vehicles["movement"], "")
        )
        # one thread: the groups in the order the rows come, so the delay means add up
        # in one order (threaded, their last bit changed from one build to the next)
        grouped = rows.group_by(["id", "movement"], use_threads=False).aggregate(
            [("t", "min"), ("t", "max"), ("s", "min"), ("s", "max"), ("automated", "max")]
        )
        delays: dict[str, list[float]] = {j: [] for j in junctions}
        delays_auto: dict[str, list[float]] = {j: [] for j in junctions}
        seen: dict[str, set[str]] = {j: set() for j in junctions}
        for vid, movement, t0, t1, s0, s1, automated in zip(
            *(
                grouped[c].to_pylist()
                for c in ("id", "movement", "t_min", "t_max", "s_min", "s_max", "automated_max")
            ),
            strict=True,
        ):
            junction = movement_of.get(movement)
            if junction is None:
                continue
            fig = out[junction]
            if vid not in seen[junction]:
                seen[junction].add(vid)
                fig["vehicles"] += 1
                fig["automated" if automated else "sumo_driven"] += 1
            exit_s = junctions[junction]["movements"][movement][1]
            if s1 is None or s1 < exit_s:
                continue
            fig["through"] += 1
            delay = (t1 - t0 + dt) - (s1 - s0) / v_free
            delays[junction].append(delay)
            if automated:
                fig["through_automated"] += 1
                delays_auto[junction].append(delay)
        for j, fig in out.items():
            fig["delay"] = _stats(delays[j])
            fig["delay_automated"] = _stats(delays_auto[j])
            if simulated_s > 0:
                fig["throughput_veh_per_h"] = fig["through"] * 3600.0 / simulated_s
    if events.num_rows:
        for kind, detail in zip(
            events["kind"].to_pylist(), events["detail"].to_pylist(), strict=True
        ):
            if kind == "junction":
                old, _, rest = detail.partition(" -> ")
                new = rest.split(" ", 1)[0]
                if old in out:
                    out[old]["handovers_out"] += 1
                if new in out:
                    out[new]["handovers_in"] += 1
            elif kind == "plan_handoff":
                match = _HANDOFF.match(detail)
                if match is None or match.group(2) not in out:
                    continue
                fig = out[match.group(2)]
                gap, dv = abs(float(match.group(3))), abs(float(match.group(4)))
                fig["plan_handoffs"] += 1
                fig["max_reference_gap_m"] = max(fig["max_reference_gap_m"] or 0.0, gap)
                fig["max_speed_gap_m_s"] = max(fig["max_speed_gap_m_s"] or 0.0, dv)
    return out
