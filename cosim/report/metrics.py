"""Tracking and safety-filter figures of a run, from the Parquet vehicle table."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
import pyarrow as pa


def finite(x: float) -> float | None:
    return float(x) if math.isfinite(x) else None


def error_stats(values: np.ndarray) -> dict:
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


def percentiles(values: np.ndarray) -> dict:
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


def controlled_rows(vehicles: pa.Table, columns: Sequence[str]) -> pa.Table:
    """Rows of controlled vehicles, only ``columns`` (no copy of the other columns)."""
    return vehicles.select(list(columns)).filter(vehicles["controlled"])


def vehicle_groups(ids: pa.ChunkedArray) -> list[tuple[str, np.ndarray]]:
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


def tracking_from_record(vehicles: pa.Table) -> dict:
    """Per-vehicle and overall tracking error of controlled automated vehicles."""
    ctrl = controlled_rows(vehicles, TRACKING_COLUMNS)
    pos = ctrl["err_pos"].to_numpy()
    lat = ctrl["err_lat"].to_numpy()
    lon = ctrl["err_lon"].to_numpy()
    per = {}
    for vid, m in vehicle_groups(ctrl["id"]):
        per[vid] = {
            "position": error_stats(pos[m]),
            "lateral": error_stats(lat[m]),
            "longitudinal": error_stats(lon[m]),
        }
    rms_values = np.array(
        [v["position"]["rms"] for v in per.values() if v["position"]["rms"] is not None]
    )

    def errors(m: np.ndarray | slice) -> dict:
        return {
            "position": error_stats(pos[m]),
            "lateral": error_stats(lat[m]),
            "longitudinal": error_stats(lon[m]),
        }

    out = {
        "overall": errors(slice(None)),
        "per_vehicle_rms_distribution_m": percentiles(rms_values) if rms_values.size else None,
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


def filter_from_record(vehicles: pa.Table, substeps: int) -> dict:
    """Safety-filter activity of the controlled vehicles."""
    ctrl = controlled_rows(vehicles, ("plan_revision", *FILTER_COLUMNS))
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
        "intervention": percentiles(inter[active > 0]) if (active > 0).any() else None,
        "intervention_max": finite(float(np.nanmax(inter))) if inter.size else None,
        "slack_max": finite(float(np.nanmax(slack))) if slack.size else None,
    }
