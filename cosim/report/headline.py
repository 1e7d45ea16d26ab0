"""The headline figures of a report: the header of report.html and the rows of `cosim compare`."""

from __future__ import annotations

from typing import cast

# --- headline figures: the header of report.html and the rows of `cosim compare` ---
# (key, label, path into report.json, unit, format)
HEADLINE = (
    ("pass", "spec", ("pass",), "", "pass"),
    ("complete", "complete", ("complete",), "", "bool"),
    ("collisions", "collisions", ("collisions", "count"), "", "d"),
    (
        "episodes_automated",
        "episodes (automated responsible)",
        ("relation", "episodes", "by_responsibility", "automated"),
        "",
        "d",
    ),
    (
        "episodes_sumo_driven",
        "episodes (SUMO-driven responsible)",
        ("relation", "episodes", "by_responsibility", "sumo_driven"),
        "",
        "d",
    ),
    ("any_pair_pass", "any-pair rule", ("any_pair", "pass"), "", "pass"),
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


def lookup(report: dict, path: tuple[str, ...]) -> object:
    """``report[path[0]][path[1]]...``, ``None`` where a level is missing or null."""
    value = report
    for part in path:
        if not isinstance(value, dict) or part not in value:
            return None
        value = value[part]
    return value


def format_value(value: object, fmt: str) -> str:
    """A headline value as text (``n/a`` for a missing one)."""
    if value is None:
        return "n/a"
    if fmt == "pass":
        return "PASS" if value else "FAIL"
    if fmt == "bool":
        return "yes" if value else "no"
    if fmt == "pct":
        return f"{100 * cast(float, value):.1f}"  # a fraction
    return format(value, fmt)


SSM_OFF = "off"  # the text of an SSM figure of a run without the device


def headline(report: dict) -> list[dict]:
    """The headline figures of a report: key, label, path, value, unit, text (an SSM
    figure of a run without SUMO's SSM device reads :data:`SSM_OFF`, not n/a)."""
    ssm_on = lookup(report, ("ssm", "enabled")) is not False
    return [
        {
            "key": key,
            "label": label,
            "path": ".".join(path),
            "value": lookup(report, path),
            "unit": unit,
            "text": (
                format_value(lookup(report, path), fmt) if ssm_on or path[0] != "ssm" else SSM_OFF
            ),
        }
        for key, label, path, unit, fmt in HEADLINE
    ]


# --- per-junction rows of `cosim compare`: (key, label, path into a junction's figures,
# unit, format); a run with several controlled junctions gets them for each
JUNCTION_ROWS = (
    ("through", "through", ("through",), "", "d"),
    ("throughput_veh_per_h", "throughput", ("throughput_veh_per_h",), "veh/h", ".0f"),
    ("delay_mean_s", "delay mean", ("delay", "mean_s"), "s", ".1f"),
    ("delay_p95_s", "delay p95", ("delay", "p95_s"), "s", ".1f"),
    ("handovers_in", "handovers in", ("handovers_in",), "", "d"),
)


def junction_headline(report: dict) -> list[dict]:
    """Per controlled junction of ``report["junctions"]`` (cosim/report/junctions.py), in
    its order: the :data:`JUNCTION_ROWS` figures, keyed ``junctions.<id>.<key>`` and
    labelled ``<id> <label>``."""
    out = []
    for jid, figures in (report.get("junctions") or {}).items():
        for key, label, path, unit, fmt in JUNCTION_ROWS:
            value = lookup(figures, path)
            out.append(
                {
                    "key": f"junctions.{jid}.{key}",
                    "label": f"{jid} {label}",
                    "path": "junctions." + jid + "." + ".".join(path),
                    "value": value,
                    "unit": unit,
                    "text": format_value(value, fmt),
                }
            )
    return out
