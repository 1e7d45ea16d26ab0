"""``report.json`` of a run: safety, tracking, safety filter, timing, traffic, pass/fail.

Figures are computed from the run folder (the Parquet record and SUMO's own
outputs), so :func:`rebuild_report` rebuilds the same report after the run from the
folder alone (``cosim report RUN_DIR``). Every key and its unit is listed in
``docs/reports.md``; the JSON Schema is ``cosim/report/report.schema.json``.

Spec (pass when all hold), by the rule the report is judged by (``rule``):

* ``"relation"`` (the default; :mod:`cosim.safety.rule`, docs/reports.md "The relation
  rule"): no SUMO collision and no footprint overlap involving an automated vehicle,
  and no episode below its relation's bound that an automated vehicle is responsible for;
* ``"any-pair"`` (the rule before it, kept for comparison under ``any_pair``): no
  collision and no step with a pair involving an automated vehicle closer than ``d_min``
  (centre-of-gravity distance, 5 m by default), whatever their lanes.

An incomplete or damaged record fails either.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cosim.report.episodes import COLUMNS as EPISODE_COLUMNS
from cosim.report.episodes import relation_episodes_chunks
from cosim.report.handovers import handover_figures
from cosim.report.junctions import junction_figures, read_junctions
from cosim.report.metrics import (
    FILTER_COLUMNS,
    SPACING_COLUMNS,
    TRACKING_COLUMNS,
    filter_from_record,
    percentiles,
    tracking_from_record,
)
from cosim.report.recorder import iter_parts, iter_steps, read_table, table_columns, table_rows
from cosim.report.run_folder import DEMAND_FILE, DEPARTURES_FILE, OUTPUT_FILES, open_run, read_json
from cosim.report.spacing import spacing_from_chunks, step_dt
from cosim.report.sumo_outputs import (
    ssm_from_file,
    ssm_off,
    sumo_collisions,
    traffic_from_tripinfo,
)
from cosim.report.traffic import (
    cohort_traffic,
    entered_junction,
    free_flow_to_junction,
    read_tripinfo,
    scheduled_departures,
)
from cosim.safety.lanes import LANES_FILE, LaneRelations, LanesError

REPORT_SCHEMA = "report/3"
RULES = ("relation", "any-pair")  # what `pass` is judged by (module docstring)
SCHEMA_FILE = Path(__file__).with_name("report.schema.json")

FLEET_EVENTS = (
    "deadline_miss",
    "fleet_up",
    "fleet_down",
    "fleet_back",
    "handover",
    "fallback_sumo",
    "planner_down",  # a planner process lost (cosim/runtime/planner_remote.py)
    "planner_takeover",  # ... and its junction planned by the sim from then on
)


def _event_counts(events: pa.Table) -> dict[str, int]:
    """Counts of the distributed-run events (all zero in an embedded run)."""
    kinds = events["kind"].to_pylist()
    return {kind: kinds.count(kind) for kind in FLEET_EVENTS}


def _lanes(run_dir: Path, columns: list[str]) -> tuple[LaneRelations | None, str]:
    """The run's lane relations, or None and why the relation rule falls back."""
    if "lane" not in columns:
        return None, (
            "the record has no lane column (written before it was added): every pair judged "
            "by the centre distance, the automated vehicle responsible (the any-pair rule)"
        )
    data = read_json(run_dir / LANES_FILE)
    if data is None:
        return None, (
            f"no {LANES_FILE} in the run folder: every pair judged by the centre distance, "
            "the automated vehicle responsible (the any-pair rule)"
        )
    try:
        return LaneRelations.from_json(data), f"pairs related by their lanes ({LANES_FILE})"
    except LanesError as exc:
        return None, f"{LANES_FILE} unreadable ({exc}): the any-pair rule"


def _relation_reasons(relation: dict) -> list[str]:
    """Why the relation rule fails: the episodes an automated vehicle is responsible for."""
    eps = relation["episodes"]
    n = eps["by_responsibility"]["automated"]
    if not n:
        return []
    by = ", ".join(
        f"{kind} {row['automated']}"
        for kind, row in eps["by_relation_and_responsibility"].items()
        if row["automated"]
    )
    return [
        f"{n} episode(s) below the relation's bound an automated vehicle is responsible for ({by})"
    ]


def _cohort(run_dir: Path, scenario: Any, has_lanes: bool, simulated: float) -> dict | None:
    """Traffic of the run's cohort (:mod:`cosim.report.traffic`): delay with the wait before
    insertion, throughput into the junction (into any of the controlled junctions, as
    ``cosim baseline`` counts a SUMO-alone column), stops, energy; None for an empty record."""
    if not simulated > 0:
        return None
    expanded = run_dir / DEMAND_FILE
    routes = expanded if expanded.is_file() else Path(scenario.files.routes)
    entered: set[str] = set()
    # only rows on an internal lane (":<junction>_...") can enter a junction
    for part in iter_parts(run_dir, "vehicles", ["id", "lane"]) if has_lanes else ():
        inner = part.filter(pc.starts_with(part["lane"], ":"))
        ids, lanes = inner["id"].to_pylist(), inner["lane"].to_pylist()
        for j in scenario.control_zone.ids:
            entered |= entered_junction(ids, lanes, j)
    reach = free_flow_to_junction(routes, Path(scenario.files.net), scenario.control_zone.ids)
    return cohort_traffic(
        read_tripinfo(run_dir / OUTPUT_FILES["tripinfo"]),
        scheduled_departures(routes),
        simulated,
        entered,
        reach,
    )


def _controlled(run_dir: Path, columns: list[str]) -> pa.Table:
    """The controlled rows of the vehicle table, only ``columns`` (and ``controlled``),
    filtered part by part: the tracking, filter and compute-time figures' input."""
    names = list(dict.fromkeys([*columns, "controlled"]))
    parts = [p.filter(p["controlled"]) for p in iter_parts(run_dir, "vehicles", names)]
    if not parts:
        return read_table(run_dir, "vehicles", names)
    return pa.concat_tables(parts)


def _on_movements(run_dir: Path, recorded: list[str]) -> pa.Table:
    """The vehicle rows on a movement (``movement`` not empty), the columns
    :func:`junction_figures` reads, filtered part by part."""
    if not {"movement", "s"} <= set(recorded):
        return read_table(run_dir, "vehicles", ["id"]).slice(0, 0)
    names = ["id", "t", "s", "movement", "automated"]
    parts = [
        p.filter(pc.not_equal(p["movement"], "")) for p in iter_parts(run_dir, "vehicles", names)
    ]
    return pa.concat_tables(parts) if parts else read_table(run_dir, "vehicles", names)


def build_report(
    run_dir: Path,
    scenario: Any,
    wall_s: float | None = None,
    rejected: dict | None = None,
    cbf_enabled: bool = True,
    *,
    complete: bool | None = None,
    deadline_misses: int | None = None,
    rule: str = "relation",
) -> dict:
    """The report of a finished (or partial) run folder.

    Parameters
    ----------
    run_dir : Path
        The run folder (``record/`` and SUMO's outputs are read from it).
    scenario : Scenario
        The run's resolved scenario (``d_min``, ``dt_sumo``, substeps, types).
    wall_s : float, optional
        Wall time of the run [s]; default: the sum of the steps' wall times.
    rejected : dict, optional
        Rejected-message counters per node.
    cbf_enabled : bool
    complete : bool, optional
        Whether the run ended; default: the manifest's ``complete``. An incomplete
        run does not pass.
    deadline_misses : int, optional
        Steps a fleet missed its deadline (the sim's count at the end of a run, the
        previous report's in a rebuild); default: the recorded ``deadline_miss`` events.
    rule : {"relation", "any-pair"}
        The rule ``pass`` and ``reasons`` are judged by; both verdicts are in the report.
    """
    if rule not in RULES:
        raise ValueError(f"rule = {rule!r}: expected one of {', '.join(RULES)}")
    run_dir = Path(run_dir)
    recorded = table_columns(run_dir, "vehicles")
    # The vehicle table (a row per vehicle and step) is never read whole: each figure
    # reads its columns part by part (docs/reports.md, "Memory").
    strings = [c for c in ("movement", "lane") if c in recorded]
    steps = read_table(run_dir, "steps")
    events = read_table(run_dir, "events")
    manifest = read_json(run_dir / "manifest.json")
    if complete is None:
        complete = bool(manifest and manifest.get("complete"))
    d_min = scenario.envelope.d_min
    spacing = spacing_from_chunks(
        iter_steps(run_dir, list(SPACING_COLUMNS)),
        d_min,
        step_dt(read_table(run_dir, "vehicles", ["t"])["t"].to_numpy()),
    )
    lanes, lanes_note = _lanes(run_dir, recorded)
    params = scenario.envelope.rule_params()
    relation = {
        "lanes": lanes is not None,
        "note": lanes_note,
        "parameters": params.as_dict(),
        **relation_episodes_chunks(
            lambda: iter_steps(run_dir, [*EPISODE_COLUMNS, *strings]), lanes, params
        ),
    }
    automated = set(scenario.automated_types)
    collisions = sumo_collisions(run_dir / OUTPUT_FILES["collision"])
    auto_ids: set[str] = set()
    all_ids: set[str] = set()
    for part in iter_parts(run_dir, "vehicles", ["id", "automated"]):
        auto_ids.update(pc.unique(part.filter(part["automated"])["id"]).to_pylist())
        all_ids.update(pc.unique(part["id"]).to_pylist())
    vehicle_rows = table_rows(run_dir, "vehicles")
    coll_auto = [c for c in collisions if c["collider"] in auto_ids or c["victim"] in auto_ids]
    sim_t = steps["t"].to_numpy()
    wall_ms = steps["wall_ms"].to_numpy()
    simulated = float(sim_t[-1] - sim_t[0] + scenario.run.dt_sumo) if sim_t.size else 0.0
    wall = float(wall_s) if wall_s is not None else float(wall_ms.sum() / 1e3)
    rtf = simulated / wall if wall > 0 else None
    ctrl = _controlled(
        run_dir, [*TRACKING_COLUMNS, "plan_revision", *FILTER_COLUMNS, "nr_us", "qp_us"]
    )
    traffic = traffic_from_tripinfo(
        run_dir / OUTPUT_FILES["tripinfo"], tuple(automated), simulated or None
    )
    entry = read_json(run_dir / DEPARTURES_FILE)
    if entry is not None:
        held = [float(v) for v in entry.get("held_s", {}).values()]
        traffic["entry"] = {
            "held": len(held),
            "held_mean_s": float(np.mean(held)) if held else None,
            "held_max_s": float(np.max(held)) if held else None,
            "not_inserted": len(entry.get("not_inserted", [])),
        }
    traffic["cohort"] = _cohort(run_dir, scenario, "lane" in recorded, simulated)
    n_auto = len(auto_ids)
    n_human = len(all_ids - auto_ids)
    reasons = []
    if manifest and manifest.get("deadlock"):
        reasons.append(f"ended by the deadlock watchdog: {manifest['deadlock']}")
    if not complete:
        reasons.append("run incomplete (manifest complete = false): partial record")
    expected_rows = (manifest or {}).get("record_rows") or {}
    for table, got in (("vehicles", vehicle_rows), ("steps", steps.num_rows)):
        want = expected_rows.get(table)
        if want is not None and want != got:
            reasons.append(
                f"record/{table} has {got} rows, the manifest recorded {want}: "
                f"the record is damaged or incomplete"
            )
    if coll_auto:
        reasons.append(f"{len(coll_auto)} SUMO collision(s) involving automated vehicles")
    if spacing["overlaps"]:
        reasons.append(f"{len(spacing['overlaps'])} footprint overlap(s)")
    any_pair_reasons = list(reasons)
    if spacing["spacing_violations"]:
        any_pair_reasons.append(
            f"{spacing['spacing_violations']} step(s) with a pair closer than {d_min} m "
            f"(min {spacing['min_distance_m']:.2f} m)"
        )
    relation_reasons = reasons + _relation_reasons(relation)
    relation["pass"] = not relation_reasons
    relation["reasons"] = relation_reasons or [
        "no collision, no footprint overlap, no episode an automated vehicle is responsible for"
    ]
    any_pair = {
        "pass": not any_pair_reasons,
        "reasons": any_pair_reasons or ["no collision, no footprint overlap, every pair >= d_min"],
    }
    judged = relation if rule == "relation" else any_pair
    junctions = read_junctions(run_dir)
    per_junction = (
        junction_figures(
            _on_movements(run_dir, recorded),
            events,
            junctions,
            scenario.run.dt_sumo,
            scenario.planner.v_max,
            simulated,
        )
        if junctions is not None
        else {}
    )
    filt = filter_from_record(ctrl, scenario.run.substeps) if cbf_enabled else None
    fleet_events = _event_counts(events)
    # a rebuild without a previous report counts the recorded events
    misses = fleet_events["deadline_miss"] if deadline_misses is None else deadline_misses
    report = {
        "schema": REPORT_SCHEMA,
        "run_dir": str(run_dir),
        "run": manifest.get("run") if manifest else None,
        "scenario": scenario.name,
        "seed": scenario.run.seed,
        "complete": bool(complete),
        "cbf_enabled": cbf_enabled,
        "simulated_s": simulated,
        "steps": len(steps),
        "dt_sumo_s": scenario.run.dt_sumo,
        "wall_s": wall,
        "rtf": rtf,
        "collisions": {
            "sumo": coll_auto,
            "sumo_all": collisions,
            "footprint": spacing["overlaps"],
            "count": len(coll_auto) + len(spacing["overlaps"]),
        },
        "d_min_m": d_min,
        "min_distance_m": spacing["min_distance_m"],
        "min_distance_where": spacing["min_distance_where"],
        "spacing_violations": spacing["spacing_violations"],
        "spacing_violations_by_pair": spacing["spacing_violations_by_pair"],
        "spacing_episodes": spacing["spacing_episodes"],
        "time_below_d_min_s": spacing["time_below_d_min_s"],
        "tracking": tracking_from_record(ctrl),
        "cbf": filt,
        "cbf_active_fraction": filt["active_fraction"] if filt else 0.0,
        "cbf_infeasible": filt["infeasible"] if filt else 0,
        "ssm": (
            ssm_from_file(run_dir / OUTPUT_FILES["ssm"]) if scenario.run.ssm_device else ssm_off()
        ),
        "timing": {
            "wall_ms_per_step": percentiles(wall_ms),
            "sumo_ms_per_step": percentiles(steps["sumo_ms"].to_numpy()),
            "fleet_ms_per_step": percentiles(steps["wait_ms"].to_numpy()),
            "nr_us_per_vehicle_substep": percentiles(ctrl["nr_us"].to_numpy()),
            "qp_us_per_vehicle_substep": percentiles(ctrl["qp_us"].to_numpy()),
            "tracker_law": scenario.rival_law or "nr",
            "deadline_misses": misses,
            "handovers": fleet_events["handover"],
            "fleet_events": fleet_events,
            "rtf": rtf,
        },
        "traffic": traffic,
        "vehicles": {
            "automated": n_auto,
            "sumo_driven": n_human,
            "automated_completed": traffic["automated"]["completed"],
            "sumo_driven_completed": traffic["sumo_driven"]["completed"],
            "max_controlled_at_once": int(steps["controlled"].to_numpy().max())
            if len(steps)
            else 0,
        },
        "rejected_messages": rejected or {},
        "junctions": per_junction,
        "handovers": handover_figures(events, run_dir),
        "manifest": manifest,
        "rule": rule,
        "relation": relation,
        "any_pair": any_pair,
        "pass": judged["pass"],
        "reasons": judged["reasons"],
    }
    return report


def rebuild_report(run_dir: Path, rule: str = "relation") -> dict:
    """The report of a run folder from the folder alone (what ``cosim report`` writes).

    Figures only known while the run went (rejected messages, deadline misses) are
    kept from the folder's previous ``report.json`` when there is one; the wall time
    is the manifest's. ``rule``: what ``pass`` is judged by (:data:`RULES`).
    """
    run = open_run(run_dir)
    previous = read_json(run.path / "report.json") or {}
    timing = previous["timing"] if isinstance(previous.get("timing"), dict) else {}
    return build_report(
        run.path,
        run.scenario,
        wall_s=run.manifest.get("wall_s"),
        rejected=previous.get("rejected_messages") or None,
        cbf_enabled=run.scenario.cbf_enabled,
        complete=bool(run.manifest.get("complete")),
        deadline_misses=timing.get("deadline_misses"),
        rule=rule,
    )
