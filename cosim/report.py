"""``report.json`` of a run: safety, tracking, safety filter, timing, traffic, pass/fail.

Figures are computed from the run folder (the Parquet record and SUMO's own
outputs), so :func:`report_from_folder` rebuilds the same report after the run.

Spec (pass when all hold): no SUMO collision and no footprint overlap involving
an automated vehicle, no step with a pair involving an automated vehicle closer
than ``d_min`` (centre-of-gravity distance, 5 m by default).
"""

from __future__ import annotations

import json
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from cosim.recorder import read_table
from cosim.safety_check import overlapping, pair_distances
from cosim.sumo_bridge import OUTPUT_FILES

REPORT_SCHEMA = "report/1"


def _finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def _stats(values: np.ndarray) -> dict:
    v = values[np.isfinite(values)]
    if v.size == 0:
        return {"rms": None, "p95": None, "peak": None, "samples": 0}
    return {
        "rms": float(np.sqrt(np.mean(v**2))),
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


def spacing_from_record(vehicles, d_min: float) -> dict:
    """Minimum distance, violation steps and overlaps recomputed from the vehicle table."""
    step = vehicles["step"].to_numpy()
    order = np.argsort(step, kind="stable")
    step = step[order]
    cols = {
        n: vehicles[n].to_numpy(zero_copy_only=False)[order]
        for n in ("x", "y", "psi", "length", "width", "automated", "id", "t")
    }
    bounds = np.flatnonzero(np.diff(step)) + 1
    best = (math.inf, None)
    violation_steps = 0
    below_s = 0.0
    overlaps = []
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
        if (d < d_min).any():
            violation_steps += 1
            below_s += dt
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
        "time_below_d_min_s": below_s,
        "overlaps": overlaps,
    }


def tracking_from_record(vehicles) -> dict:
    """Per-vehicle and overall tracking error of controlled automated vehicles."""
    ctrl = vehicles.filter(vehicles["controlled"])
    ids = ctrl["id"].to_numpy(zero_copy_only=False)
    pos = ctrl["err_pos"].to_numpy()
    lat = ctrl["err_lat"].to_numpy()
    lon = ctrl["err_lon"].to_numpy()
    per = {}
    for vid in sorted(set(ids.tolist())):
        m = ids == vid
        per[vid] = {
            "position": _stats(pos[m]),
            "lateral": _stats(lat[m]),
            "longitudinal": _stats(lon[m]),
        }
    rms_values = np.array(
        [v["position"]["rms"] for v in per.values() if v["position"]["rms"] is not None]
    )
    return {
        "overall": {"position": _stats(pos), "lateral": _stats(lat), "longitudinal": _stats(lon)},
        "per_vehicle_rms_distribution_m": _percentiles(rms_values) if rms_values.size else None,
        "per_vehicle": per,
    }


def filter_from_record(vehicles, substeps: int) -> dict:
    """Safety-filter activity of the controlled vehicles."""
    ctrl = vehicles.filter(vehicles["controlled"])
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
        "vehicle_substeps": n_sub,
        "active_fraction": float(active.sum() / n_sub) if n_sub else 0.0,
        "steps_with_active_row_fraction": float((active > 0).mean()) if active.size else 0.0,
        "hold": int(hold.sum()),
        "hold_fraction": float(hold.sum() / n_sub) if n_sub else 0.0,
        "infeasible": int(infeasible.sum()),
        "invalid_input": int(invalid.sum()),
        "intervention": _percentiles(inter[active > 0]) if (active > 0).any() else None,
        "intervention_max": _finite(float(np.nanmax(inter))) if inter.size else None,
        "slack_max": _finite(float(np.nanmax(slack))) if slack.size else None,
    }


def traffic_from_tripinfo(path: Path, automated_types: tuple[str, ...]) -> dict:
    """Throughput, travel time and time loss from SUMO's tripinfo (automated vs SUMO-driven)."""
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
    out = {}
    for kind, rows in groups.items():
        arr = np.array(rows) if rows else np.zeros((0, 2))
        out[kind] = {
            "completed": len(rows),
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
        "max_drac_mps2": max((r["max_drac_mps2"] for r in per.values()), default=0.0),
        "min_pet_s": min((r["min_pet_s"] for r in per.values()), default=math.inf),
        "conflicts": sum(r["conflicts"] for r in per.values()),
    }
    clean = {
        k: {kk: _finite(vv) if isinstance(vv, float) else vv for kk, vv in r.items()}
        for k, r in per.items()
    }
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


def build_report(
    run_dir: Path, scenario, sim=None, wall_s=None, rejected=None, cbf_enabled: bool = True
) -> dict:
    """The report of a finished (or partial) run folder."""
    run_dir = Path(run_dir)
    vehicles = read_table(run_dir, "vehicles")
    steps = read_table(run_dir, "steps")
    d_min = scenario.cbf.d_min
    spacing = spacing_from_record(vehicles, d_min)
    automated = set(scenario.automated_types)
    collisions = sumo_collisions(run_dir / OUTPUT_FILES["collision"])
    auto_ids = set(vehicles.filter(vehicles["automated"])["id"].to_pylist())
    coll_auto = [c for c in collisions if c["collider"] in auto_ids or c["victim"] in auto_ids]
    sim_t = steps["t"].to_numpy()
    wall_ms = steps["wall_ms"].to_numpy()
    simulated = float(sim_t[-1] - sim_t[0] + scenario.run.dt_sumo) if sim_t.size else 0.0
    wall = float(wall_s) if wall_s is not None else float(wall_ms.sum() / 1e3)
    ctrl = vehicles.filter(vehicles["controlled"])
    traffic = traffic_from_tripinfo(run_dir / OUTPUT_FILES["tripinfo"], tuple(automated))
    n_auto = len(auto_ids)
    n_human = len(set(vehicles["id"].to_pylist()) - auto_ids)
    reasons = []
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
    report = {
        "schema": REPORT_SCHEMA,
        "run_dir": str(run_dir),
        "scenario": scenario.name,
        "seed": scenario.run.seed,
        "cbf_enabled": cbf_enabled,
        "simulated_s": simulated,
        "wall_s": wall,
        "rtf": simulated / wall if wall > 0 else None,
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
            "deadline_misses": sim.deadline_misses if sim is not None else None,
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
        "pass": not reasons,
        "reasons": reasons or ["no collision, no footprint overlap, every pair >= d_min"],
    }
    return report


def write_report(run_dir: Path, report: dict) -> Path:
    path = Path(run_dir) / "report.json"
    path.write_text(json.dumps(report, indent=2) + "\n")
    return path
