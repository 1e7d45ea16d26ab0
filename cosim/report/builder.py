"""``report.json`` of a run: safety, tracking, safety filter, timing, traffic, pass/fail.

Figures are computed from the run folder (the Parquet record and SUMO's own
outputs), so :func:`rebuild_report` rebuilds the same report after the run from the
folder alone (``cosim report RUN_DIR``). Every key and its unit is listed in
``docs/reports.md``; the JSON Schema is ``cosim/report/report.schema.json``.

Spec (pass when all hold): no SUMO collision and no footprint overlap involving
an automated vehicle, no step with a pair involving an automated vehicle closer
than ``d_min`` (centre-of-gravity distance, 5 m by default).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.compute as pc

from cosim.report.metrics import (
    REPORT_COLUMNS,
    controlled_rows,
    filter_from_record,
    percentiles,
    tracking_from_record,
)
from cosim.report.recorder import read_table
from cosim.report.run_folder import DEPARTURES_FILE, OUTPUT_FILES, open_run, read_json
from cosim.report.spacing import spacing_from_record
from cosim.report.sumo_outputs import ssm_from_file, sumo_collisions, traffic_from_tripinfo

REPORT_SCHEMA = "report/2"
SCHEMA_FILE = Path(__file__).with_name("report.schema.json")

FLEET_EVENTS = (
    "deadline_miss",
    "fleet_up",
    "fleet_down",
    "fleet_back",
    "handover",
    "fallback_sumo",
)


def _event_counts(events: pa.Table) -> dict[str, int]:
    """Counts of the distributed-run events (all zero in an embedded run)."""
    kinds = events["kind"].to_pylist()
    return {kind: kinds.count(kind) for kind in FLEET_EVENTS}


def build_report(
    run_dir: Path,
    scenario: Any,
    wall_s: float | None = None,
    rejected: dict | None = None,
    cbf_enabled: bool = True,
    *,
    complete: bool | None = None,
    deadline_misses: int | None = None,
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
    """
    run_dir = Path(run_dir)
    vehicles = read_table(run_dir, "vehicles", REPORT_COLUMNS)
    steps = read_table(run_dir, "steps")
    events = read_table(run_dir, "events")
    manifest = read_json(run_dir / "manifest.json")
    if complete is None:
        complete = bool(manifest and manifest.get("complete"))
    d_min = scenario.envelope.d_min
    spacing = spacing_from_record(vehicles, d_min)
    automated = set(scenario.automated_types)
    collisions = sumo_collisions(run_dir / OUTPUT_FILES["collision"])
    auto_ids = set(
        pc.unique(vehicles.select(["id"]).filter(vehicles["automated"])["id"]).to_pylist()
    )
    coll_auto = [c for c in collisions if c["collider"] in auto_ids or c["victim"] in auto_ids]
    sim_t = steps["t"].to_numpy()
    wall_ms = steps["wall_ms"].to_numpy()
    simulated = float(sim_t[-1] - sim_t[0] + scenario.run.dt_sumo) if sim_t.size else 0.0
    wall = float(wall_s) if wall_s is not None else float(wall_ms.sum() / 1e3)
    rtf = simulated / wall if wall > 0 else None
    ctrl = controlled_rows(vehicles, ("nr_us", "qp_us"))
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
    n_auto = len(auto_ids)
    n_human = len(set(pc.unique(vehicles["id"]).to_pylist()) - auto_ids)
    reasons = []
    if not complete:
        reasons.append("run incomplete (manifest complete = false): partial record")
    expected_rows = (manifest or {}).get("record_rows") or {}
    for table, got in (("vehicles", vehicles.num_rows), ("steps", steps.num_rows)):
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
    if spacing["spacing_violations"]:
        reasons.append(
            f"{spacing['spacing_violations']} step(s) with a pair closer than {d_min} m "
            f"(min {spacing['min_distance_m']:.2f} m)"
        )
    filt = filter_from_record(vehicles, scenario.run.substeps) if cbf_enabled else None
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
        "tracking": tracking_from_record(vehicles),
        "cbf": filt,
        "cbf_active_fraction": filt["active_fraction"] if filt else 0.0,
        "cbf_infeasible": filt["infeasible"] if filt else 0,
        "ssm": ssm_from_file(run_dir / OUTPUT_FILES["ssm"]),
        "timing": {
            "wall_ms_per_step": percentiles(wall_ms),
            "sumo_ms_per_step": percentiles(steps["sumo_ms"].to_numpy()),
            "fleet_ms_per_step": percentiles(steps["wait_ms"].to_numpy()),
            "nr_us_per_vehicle_substep": percentiles(ctrl["nr_us"].to_numpy()),
            "qp_us_per_vehicle_substep": percentiles(ctrl["qp_us"].to_numpy()),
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
        "manifest": manifest,
        "pass": not reasons,
        "reasons": reasons or ["no collision, no footprint overlap, every pair >= d_min"],
    }
    return report


def rebuild_report(run_dir: Path) -> dict:
    """The report of a run folder from the folder alone (what ``cosim report`` writes).

    Figures only known while the run went (rejected messages, deadline misses) are
    kept from the folder's previous ``report.json`` when there is one; the wall time
    is the manifest's.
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
    )
