"""SUMO's own outputs in a run folder: tripinfo (traffic), SSM device (conflicts), collisions."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np

from cosim.report.metrics import finite


def traffic_from_tripinfo(
    path: Path, automated_types: tuple[str, ...], simulated_s: float | None = None
) -> dict:
    """Throughput, travel time and time loss from SUMO's tripinfo (automated vs SUMO-driven).

    Throughput [veh/h] is completed trips per simulated hour (``None`` without
    ``simulated_s``); ``total`` sums both groups. Trips unfinished at the end (``arrival``
    -1) are left out here; :mod:`cosim.report.traffic` counts them in the cohort.
    """
    groups: dict[str, list[tuple[float, float]]] = {"automated": [], "sumo_driven": []}
    if path.is_file():
        try:
            root = ET.parse(path).getroot()
        except ET.ParseError:
            root = None
        for trip in root.iter("tripinfo") if root is not None else ():
            if float(trip.get("arrival", "0")) < 0:  # still in the network at the end
                continue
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
            "mean_travel_time_s": finite(float(arr[:, 0].mean())) if rows else None,
            "mean_time_loss_s": finite(float(arr[:, 1].mean())) if rows else None,
        }
    return out


def ssm_off() -> dict:
    """The report's ``ssm`` of a run without SUMO's SSM device (``run.ssm_device =
    false``): no figures, rather than the "no conflict" of a device that found none."""
    return {"enabled": False, "overall": None, "per_vehicle": {}}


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
    overall: dict[str, float | None] = {
        "min_ttc_s": min((r["min_ttc_s"] for r in per.values()), default=math.inf),
        # no conflict: no DRAC (None, like TTC and PET), not a DRAC of 0
        "max_drac_mps2": max((r["max_drac_mps2"] for r in per.values()), default=math.inf),
        "min_pet_s": min((r["min_pet_s"] for r in per.values()), default=math.inf),
        "conflicts": sum(r["conflicts"] for r in per.values()),
    }
    clean = {
        k: {kk: finite(vv) if isinstance(vv, float) else vv for kk, vv in r.items()}
        for k, r in per.items()
    }
    if not per:
        overall["max_drac_mps2"] = None
    return {
        "enabled": True,
        "overall": {k: finite(v) if isinstance(v, float) else v for k, v in overall.items()},
        "per_vehicle": clean,
    }


def sumo_collisions(path: Path) -> list[dict]:
    """Collisions from SUMO's collision output."""
    out: list[dict] = []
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
