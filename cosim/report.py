"""``report.json`` of a run: safety, tracking, safety filter, timing, traffic, pass/fail.

Figures are computed from the run folder (the Parquet record and SUMO's own
outputs), so :func:`rebuild_report` rebuilds the same report after the run from the
folder alone (``cosim report RUN_DIR``). Every key and its unit is listed in
``docs/reports.md``; the JSON Schema is ``cosim/report.schema.json``.

Spec (pass when all hold): no SUMO collision and no footprint overlap involving
an automated vehicle, no step with a pair involving an automated vehicle closer
than ``d_min`` (centre-of-gravity distance, 5 m by default).
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pyarrow.compute as pc

from cosim.errors import CosimError, ScenarioError
from cosim.recorder import read_table
from cosim.safety_check import overlapping, pair_distances
from cosim.sumo_bridge import OUTPUT_FILES

REPORT_SCHEMA = "report/2"
SCHEMA_FILE = Path(__file__).with_name("report.schema.json")
RUN_FILES = ("config.json", "manifest.json")  # what makes a folder a run folder


class NotARunFolder(CosimError, ValueError):  # noqa: N818 (reads as a sentence)
    """A path given as a run folder is not one (``config.json``, ``manifest.json``, ``record/``)."""


def _finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def _stats(values: np.ndarray) -> dict:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return {"rms": None, "p50": None, "p95": None, "peak": None, "samples": 0}
    return {
        "rms": float(np.sqrt(np.mean(v**2))),
        "p50": float(np.percentile(np.abs(v), 50)),
        "p95": float(np.percentile(np.abs(v), 95)),
        "peak": float(np.max(np.abs(v))),
        "samples": int(v.size),
    }


def _percentiles(values: np.ndarray) -> dict:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return {"p50": None, "p99": None, "mean": None}
    return {
        "p50": float(np.percentile(v, 50)),
        "p99": float(np.percentile(v, 99)),
        "mean": float(np.mean(v)),
    }


SPACING_COLUMNS = ("step", "t", "id", "x", "y", "psi", "vx", "length", "width", "automated")
TRACKING_COLUMNS = ("id", "controlled", "err_pos", "err_lat", "err_lon", "cbf_active", "cbf_hold")
FILTER_COLUMNS = (
    "cbf_active", "cbf_infeasible", "cbf_hold", "cbf_invalid", "cbf_intervention", "cbf_slack",
)  # fmt: skip
REPORT_COLUMNS = sorted(
    {*SPACING_COLUMNS, *TRACKING_COLUMNS, "plan_revision", *FILTER_COLUMNS, "nr_us", "qp_us"}
)  # the vehicle-table columns build_report reads


def _controlled(vehicles, columns):
    """Rows of controlled vehicles, only ``columns`` (no copy of the other columns)."""
    return vehicles.select(list(columns)).filter(vehicles["controlled"])


def vehicle_groups(ids) -> list[tuple[str, np.ndarray]]:
    """Rows of each vehicle in an Arrow column of ids: ``[(id, row indices)]``, ids sorted.

    One sort (Arrow's dictionary codes), not a comparison of every row with every id:
    a 3600 s record holds half a million rows of a thousand vehicles.
    """
    if len(ids) == 0:
        return []
    enc = (
        ids.combine_chunks().dictionary_encode()
        if hasattr(ids, "combine_chunks")
        else ids.dictionary_encode()
    )
    codes = enc.indices.to_numpy(zero_copy_only=False)
    names = enc.dictionary.to_pylist()
    order = np.argsort(codes, kind="stable")  # rows of one vehicle keep their order
    cuts = np.flatnonzero(np.diff(codes[order])) + 1
    parts = np.split(order, cuts)
    return sorted(((names[codes[p[0]]], p) for p in parts), key=lambda item: item[0])


DEPARTURES_FILE = "departures.json"  # written by cosim run: held and never-inserted departures
MAX_EPISODES = 100  # spacing episodes listed in report.json (the longest; all are counted)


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


def spacing_from_record(vehicles, d_min: float) -> dict:
    """Minimum distance, violation steps and overlaps recomputed from the vehicle table."""
    step = vehicles["step"].to_numpy()
    order = np.argsort(step, kind="stable")
    step = step[order]
    cols = {
        n: vehicles[n].to_numpy(zero_copy_only=False)[order]
        for n in ("x", "y", "psi", "vx", "length", "width", "automated", "id", "t")
    }
    bounds = np.flatnonzero(np.diff(step)) + 1
    best = (math.inf, None)
    violation_steps = 0
    by_kind = {"automated_pairs": 0, "with_sumo_driven": 0}
    below_s = 0.0
    overlaps = []
    episodes: dict[tuple[str, str], dict] = {}  # the latest episode of each pair
    episode_list: list[dict] = []
    starts = np.concatenate(([0], bounds))
    ends = np.concatenate((bounds, [step.size]))
    dt = float(np.median(np.diff(np.unique(cols["t"])))) if step.size > 1 else 0.0
    for a, b in zip(starts, ends, strict=True):
        if b - a < 2:
            continue
        xy = np.stack([cols["x"][a:b], cols["y"][a:b]], -1)
        ii, jj, d = pair_distances(xy, cols["automated"][a:b].astype(bool))
        if d.size == 0:
            continue
        p = int(np.argmin(d))
        if d[p] < best[0]:
            best = (
                float(d[p]),
                (
                    int(step[a]),
                    float(cols["t"][a]),
                    str(cols["id"][a + ii[p]]),
                    str(cols["id"][a + jj[p]]),
                    float(xy[ii[p], 0]),
                    float(xy[ii[p], 1]),
                ),
            )
        close = d < d_min
        if close.any():
            violation_steps += 1
            below_s += dt
            auto = cols["automated"][a:b].astype(bool)
            both = auto[ii[close]] & auto[jj[close]]
            by_kind["automated_pairs"] += int(both.any())
            by_kind["with_sumo_driven"] += int((~both).any())
            for q, two_automated in zip(np.flatnonzero(close), both, strict=True):
                pair = tuple(sorted((str(cols["id"][a + ii[q]]), str(cols["id"][a + jj[q]]))))
                k = int(step[a])
                e = episodes.get(pair)
                if e is None or e["last_step"] != k - 1:  # a new episode of this pair
                    kind = None
                    if not two_automated:
                        qa, qs = a + ii[q], a + jj[q]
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
        L, W = cols["length"][a:b], cols["width"][a:b]
        hd = 0.5 * np.hypot(L, W)
        near = d < hd[ii] + hd[jj]
        if near.any():
            hit = overlapping(xy, cols["psi"][a:b], L, W, ii[near], jj[near])
            for i, j in zip(ii[near][hit], jj[near][hit], strict=True):
                overlaps.append(
                    {
                        "step": int(step[a]),
                        "t": float(cols["t"][a]),
                        "vehicles": [str(cols["id"][a + i]), str(cols["id"][a + j])],
                    }
                )
    where = None
    if best[1] is not None:
        k, t, va, vb, x, y = best[1]
        where = {"step": k, "t": t, "vehicles": [va, vb], "x": x, "y": y}
    return {
        "min_distance_m": _finite(best[0]),
        "min_distance_where": where,
        "spacing_violations": violation_steps,
        "spacing_violations_by_pair": by_kind,
        "spacing_episodes": _episodes(episode_list),
        "time_below_d_min_s": below_s,
        "overlaps": overlaps,
    }


def tracking_from_record(vehicles) -> dict:
    """Per-vehicle and overall tracking error of controlled automated vehicles."""
    ctrl = _controlled(vehicles, TRACKING_COLUMNS)
    pos = ctrl["err_pos"].to_numpy()
    lat = ctrl["err_lat"].to_numpy()
    lon = ctrl["err_lon"].to_numpy()
    per = {}
    for vid, m in vehicle_groups(ctrl["id"]):
        per[vid] = {
            "position": _stats(pos[m]),
            "lateral": _stats(lat[m]),
            "longitudinal": _stats(lon[m]),
        }
    rms_values = np.array(
        [v["position"]["rms"] for v in per.values() if v["position"]["rms"] is not None]
    )

    def errors(m) -> dict:
        return {
            "position": _stats(pos[m]),
            "lateral": _stats(lat[m]),
            "longitudinal": _stats(lon[m]),
        }

    out = {
        "overall": errors(slice(None)),
        "per_vehicle_rms_distribution_m": _percentiles(rms_values) if rms_values.size else None,
        "per_vehicle": per,
    }
    if "cbf_active" in ctrl.column_names:  # tracker's own error vs the filter's deviation
        acting = (ctrl["cbf_active"].to_numpy() > 0) | (ctrl["cbf_hold"].to_numpy() > 0)
        out["filter_inactive"] = errors(~acting)
        never = np.zeros(len(acting), bool)
        n_never = 0
        for _, m in vehicle_groups(ctrl["id"]):
            if not acting[m].any():
                never[m] = True
                n_never += 1
        out["never_filtered"] = {"vehicles": n_never, "errors": errors(never)}
    return out


def filter_from_record(vehicles, substeps: int) -> dict:
    """Safety-filter activity of the controlled vehicles."""
    ctrl = _controlled(vehicles, ("plan_revision", *FILTER_COLUMNS))
    rev = ctrl["plan_revision"].to_numpy()
    has = rev >= 0  # rows with a published step
    active = ctrl["cbf_active"].to_numpy()[has]
    infeasible = ctrl["cbf_infeasible"].to_numpy()[has]
    hold = ctrl["cbf_hold"].to_numpy()[has]
    invalid = ctrl["cbf_invalid"].to_numpy()[has]
    inter = ctrl["cbf_intervention"].to_numpy()[has]
    slack = ctrl["cbf_slack"].to_numpy()[has]
    n_sub = int(has.sum()) * substeps
    return {
        "substeps_per_step": int(substeps),
        "vehicle_substeps": n_sub,
        "active_fraction": float(active.sum() / n_sub) if n_sub else 0.0,
        "steps_with_active_row_fraction": float((active > 0).mean()) if active.size else 0.0,
        "hold": int(hold.sum()),
        "hold_fraction": float(hold.sum() / n_sub) if n_sub else 0.0,
        "infeasible": int(infeasible.sum()),
        "invalid_input": int(invalid.sum()),
        "fallbacks": int(infeasible.sum() + invalid.sum()),
        "steps_with_active_row": int((active > 0).sum()),
        "intervention": _percentiles(inter[active > 0]) if (active > 0).any() else None,
        "intervention_max": _finite(float(np.nanmax(inter))) if inter.size else None,
        "slack_max": _finite(float(np.nanmax(slack))) if slack.size else None,
    }


def traffic_from_tripinfo(
    path: Path, automated_types: tuple[str, ...], simulated_s: float | None = None
) -> dict:
    """Throughput, travel time and time loss from SUMO's tripinfo (automated vs SUMO-driven).

    Throughput [veh/h] is completed trips per simulated hour (``None`` without
    ``simulated_s``); ``total`` sums both groups.
    """
    groups: dict[str, list[tuple[float, float]]] = {"automated": [], "sumo_driven": []}
    if path.is_file():
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            root = None
        for trip in root.iter("tripinfo") if root is not None else ():
            kind = "automated" if trip.get("vType") in automated_types else "sumo_driven"
            groups[kind].append(
                (float(trip.get("duration", "nan")), float(trip.get("timeLoss", "nan")))
            )
    groups["total"] = groups["automated"] + groups["sumo_driven"]
    out = {}
    for kind, rows in groups.items():
        arr = np.array(rows) if rows else np.zeros((0, 2))
        out[kind] = {
            "completed": len(rows),
            "throughput_veh_per_h": 3600.0 * len(rows) / simulated_s if simulated_s else None,
            "mean_travel_time_s": _finite(float(arr[:, 0].mean())) if rows else None,
            "mean_time_loss_s": _finite(float(arr[:, 1].mean())) if rows else None,
        }
    return out


def ssm_from_file(path: Path) -> dict:
    """Min TTC, max DRAC, min PET per automated vehicle and overall (SUMO SSM device)."""
    per: dict[str, dict[str, float]] = {}
    if path.is_file():
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            root = None
        for conflict in root.iter("conflict") if root is not None else ():
            ego = conflict.get("ego", "")
            rec = per.setdefault(
                ego,
                {
                    "min_ttc_s": math.inf,
                    "max_drac_mps2": 0.0,
                    "min_pet_s": math.inf,
                    "conflicts": 0,
                },
            )
            rec["conflicts"] += 1
            for tag, key, fn in (
                ("minTTC", "min_ttc_s", min),
                ("maxDRAC", "max_drac_mps2", max),
                ("PET", "min_pet_s", min),
            ):
                el = conflict.find(tag)
                if el is not None:
                    try:
                        value = float(el.get("value", "nan"))
                    except ValueError:
                        continue
                    if math.isfinite(value):
                        rec[key] = fn(rec[key], value)
    overall = {
        "min_ttc_s": min((r["min_ttc_s"] for r in per.values()), default=math.inf),
        # no conflict: no DRAC (None, like TTC and PET), not a DRAC of 0
        "max_drac_mps2": max((r["max_drac_mps2"] for r in per.values()), default=math.inf),
        "min_pet_s": min((r["min_pet_s"] for r in per.values()), default=math.inf),
        "conflicts": sum(r["conflicts"] for r in per.values()),
    }
    clean = {
        k: {kk: _finite(vv) if isinstance(vv, float) else vv for kk, vv in r.items()}
        for k, r in per.items()
    }
    if not per:
        overall["max_drac_mps2"] = None
    return {
        "overall": {k: _finite(v) if isinstance(v, float) else v for k, v in overall.items()},
        "per_vehicle": clean,
    }


def sumo_collisions(path: Path) -> list[dict]:
    """Collisions from SUMO's collision output."""
    out = []
    if path.is_file():
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            return out
        for c in root.iter("collision"):
            out.append(
                {
                    "t": float(c.get("time", "nan")),
                    "collider": c.get("collider"),
                    "victim": c.get("victim"),
                    "type": c.get("type"),
                    "lane": c.get("lane"),
                }
            )
    return out


def _json_or_none(path: Path) -> dict | None:
    try:
        data = json.loads(path.read_text())
    except (OSError, ValueError):
        return None
    return data if isinstance(data, dict) else None


FLEET_EVENTS = (
    "deadline_miss",
    "fleet_up",
    "fleet_down",
    "fleet_back",
    "handover",
    "fallback_sumo",
)


def _event_counts(events) -> dict[str, int]:
    """Counts of the distributed-run events (all zero in an embedded run)."""
    kinds = events["kind"].to_pylist()
    return {kind: kinds.count(kind) for kind in FLEET_EVENTS}


def build_report(
    run_dir: Path,
    scenario,
    sim=None,
    wall_s=None,
    rejected=None,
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
    sim : SimNode, optional
        The finished sim node (end of ``cosim run``): deadline misses, and the run is
        taken as complete.
    wall_s : float, optional
        Wall time of the run [s]; default: the sum of the steps' wall times.
    rejected : dict, optional
        Rejected-message counters per node.
    cbf_enabled : bool
    complete : bool, optional
        Whether the run ended; default: true with ``sim``, else the manifest's
        ``complete``. An incomplete run does not pass.
    deadline_misses : int, optional
        Used without ``sim`` (a rebuild takes it from the previous report).
    """
    run_dir = Path(run_dir)
    vehicles = read_table(run_dir, "vehicles", REPORT_COLUMNS)
    steps = read_table(run_dir, "steps")
    events = read_table(run_dir, "events")
    manifest = _json_or_none(run_dir / "manifest.json")
    if complete is None:
        complete = True if sim is not None else bool(manifest and manifest.get("complete"))
    d_min = scenario.cbf.d_min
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
    ctrl = _controlled(vehicles, ("nr_us", "qp_us"))
    traffic = traffic_from_tripinfo(
        run_dir / OUTPUT_FILES["tripinfo"], tuple(automated), simulated or None
    )
    entry = _json_or_none(run_dir / DEPARTURES_FILE)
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
    if sim is not None:
        misses = sim.deadline_misses
    elif deadline_misses is not None:
        misses = deadline_misses
    else:  # a rebuild without a previous report: the recorded events
        misses = fleet_events["deadline_miss"]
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
            "wall_ms_per_step": _percentiles(wall_ms),
            "sumo_ms_per_step": _percentiles(steps["sumo_ms"].to_numpy()),
            "fleet_ms_per_step": _percentiles(steps["wait_ms"].to_numpy()),
            "nr_us_per_vehicle_substep": _percentiles(ctrl["nr_us"].to_numpy()),
            "qp_us_per_vehicle_substep": _percentiles(ctrl["qp_us"].to_numpy()),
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


def write_report(run_dir: Path, report: dict) -> Path:
    """Write ``report.json`` into the run folder (atomically); returns its path."""
    path = Path(run_dir) / "report.json"
    tmp = path.with_suffix(".json.tmp")
    tmp.write_text(json.dumps(report, indent=2, default=str) + "\n")
    tmp.replace(path)
    return path


@dataclass(frozen=True)
class RunFolder:
    """A run folder checked for its files: path, scenario and manifest."""

    path: Path
    scenario: object
    manifest: dict


def open_run(run_dir: Path) -> RunFolder:
    """Check ``run_dir`` is a run folder and load its scenario (``config.json``).

    Raises
    ------
    NotARunFolder
        When a file of a run folder is missing or unreadable (the message names it).
    ScenarioError
        When ``config.json`` is not a valid scenario.
    """
    from cosim.scenario import load_scenario

    run_dir = Path(run_dir)
    if run_dir.is_file():
        raise NotARunFolder(
            f"{run_dir}: a file, not a folder (expected the run folder of `cosim run`, "
            f"e.g. {run_dir.parent})"
        )
    if not run_dir.is_dir():
        raise NotARunFolder(f"{run_dir}: no such folder (expected a run folder of `cosim run`)")
    missing = [n for n in (*RUN_FILES, "record") if not (run_dir / n).exists()]
    if missing:
        raise NotARunFolder(
            f"{run_dir}: not a run folder: missing {', '.join(missing)} "
            "(expected config.json, manifest.json and record/ written by `cosim run`)"
        )
    manifest = _json_or_none(run_dir / "manifest.json")
    if manifest is None:
        raise NotARunFolder(f"{run_dir / 'manifest.json'}: unreadable (expected a JSON object)")
    try:
        scenario = load_scenario(run_dir / "config.json")
    except ScenarioError as exc:
        raise ScenarioError(f"{run_dir}: config.json is not a valid scenario: {exc}") from exc
    return RunFolder(run_dir, scenario, manifest)


def rebuild_report(run_dir: Path) -> dict:
    """The report of a run folder from the folder alone (what ``cosim report`` writes).

    Figures only known while the run went (rejected messages, deadline misses) are
    kept from the folder's previous ``report.json`` when there is one; the wall time
    is the manifest's.
    """
    run = open_run(run_dir)
    previous = _json_or_none(run.path / "report.json") or {}
    timing = previous.get("timing") if isinstance(previous.get("timing"), dict) else {}
    return build_report(
        run.path,
        run.scenario,
        wall_s=run.manifest.get("wall_s"),
        rejected=previous.get("rejected_messages") or None,
        cbf_enabled=run.scenario.cbf_enabled,
        complete=bool(run.manifest.get("complete")),
        deadline_misses=timing.get("deadline_misses"),
    )


# --- headline figures: the header of report.html and the rows of `cosim compare` ---
# (key, label, path into report.json, unit, format)
HEADLINE = (
    ("pass", "spec", ("pass",), "", "pass"),
    ("complete", "complete", ("complete",), "", "bool"),
    ("collisions", "collisions", ("collisions", "count"), "", "d"),
    ("min_distance_m", "min distance", ("min_distance_m",), "m", ".2f"),
    ("spacing_violations", "steps below d_min", ("spacing_violations",), "", "d"),
    ("time_below_d_min_s", "time below d_min", ("time_below_d_min_s",), "s", ".1f"),
    ("pos_rms_m", "position error RMS", ("tracking", "overall", "position", "rms"), "m", ".3f"),
    ("pos_p95_m", "position error p95", ("tracking", "overall", "position", "p95"), "m", ".3f"),
    ("lat_rms_m", "lateral error RMS", ("tracking", "overall", "lateral", "rms"), "m", ".3f"),
    ("cbf_active_fraction", "filter active", ("cbf_active_fraction",), "%", "pct"),
    ("cbf_infeasible", "filter infeasible", ("cbf_infeasible",), "substeps", "d"),
    ("min_ttc_s", "min TTC", ("ssm", "overall", "min_ttc_s"), "s", ".2f"),
    ("max_drac_mps2", "max DRAC", ("ssm", "overall", "max_drac_mps2"), "m/s^2", ".2f"),
    (
        "throughput_veh_per_h",
        "throughput",
        ("traffic", "total", "throughput_veh_per_h"),
        "veh/h",
        ".0f",
    ),
    (
        "auto_travel_time_s",
        "travel time (automated)",
        ("traffic", "automated", "mean_travel_time_s"),
        "s",
        ".1f",
    ),
    (
        "auto_time_loss_s",
        "time loss (automated)",
        ("traffic", "automated", "mean_time_loss_s"),
        "s",
        ".1f",
    ),
    ("rtf", "real-time factor", ("rtf",), "", ".1f"),
    ("wall_p99_ms", "wall per step p99", ("timing", "wall_ms_per_step", "p99"), "ms", ".1f"),
    ("nr_p50_us", "NR p50", ("timing", "nr_us_per_vehicle_substep", "p50"), "us", ".1f"),
    ("qp_p50_us", "QP p50", ("timing", "qp_us_per_vehicle_substep", "p50"), "us", ".1f"),
)


def lookup(report: dict, path: tuple[str, ...]):
    """``report[path[0]][path[1]]...``, ``None`` where a level is missing or null."""
    value = report
    for part in path:
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return value


def format_value(value, fmt: str) -> str:
    """A headline value as text (``n/a`` for a missing one)."""
    if value is None:
        return "n/a"
    if fmt == "pass":
        return "PASS" if value else "FAIL"
    if fmt == "bool":
        return "yes" if value else "no"
    if fmt == "pct":
        return f"{100 * value:.1f}"
    return format(value, fmt)


def headline(report: dict) -> list[dict]:
    """The headline figures of a report: key, label, path, value, unit, text."""
    return [
        {
            "key": key,
            "label": label,
            "path": ".".join(path),
            "value": lookup(report, path),
            "unit": unit,
            "text": format_value(lookup(report, path), fmt),
        }
        for key, label, path, unit, fmt in HEADLINE
    ]
