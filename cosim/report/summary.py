"""One-screen text summary of a ``report.json``."""

from __future__ import annotations

SSM_OFF_TEXT = (
    "SSM: off (run.ssm_device = false: SUMO's SSM device was not used; the safety rule "
    "is computed from the record)"
)


def _m(value: float | None, unit: str = "m", digits: int = 2) -> str:
    return "n/a" if value is None else f"{value:.{digits}f} {unit}"


def _g(value: float | None, unit: str = "m") -> str:
    return "n/a" if value is None else f"{value:.2g} {unit}"


def _cm(value: float | None) -> str:
    return "n/a" if value is None else f"{100 * value:.1f} cm"


def summary_text(report: dict) -> str:
    """The summary block printed at the end of ``cosim run``."""
    v = report["vehicles"]
    tr = report["tracking"]["overall"]
    timing = report["timing"]
    cbf = report.get("cbf")
    where = report.get("min_distance_where") or {}
    lines = [
        f"== {report['scenario']} (seed {report['seed']}): "
        f"{'PASS' if report['pass'] else 'FAIL'} ==",
        *(f"   {r}" for r in report["reasons"]),
        f"simulated {report['simulated_s']:.1f} s in {report['wall_s']:.1f} s wall "
        f"(RTF {report['rtf']:.1f})"
        if report.get("rtf")
        else "simulated 0 s",
        f"vehicles: {v['automated']} automated ({v['automated_completed']} completed), "
        f"{v['sumo_driven']} SUMO-driven ({v['sumo_driven_completed']} completed), "
        f"up to {v['max_controlled_at_once']} controlled at once",
        f"safety: collisions {report['collisions']['count']}, "
        f"min distance {_m(report['min_distance_m'])}"
        + (f" ({' / '.join(where['vehicles'])} at t = {where['t']:.1f} s)" if where else "")
        + f", steps below {report['d_min_m']:g} m: {report['spacing_violations']}"
        + _by_pair(report, v),
        *filter(None, [_onsets(report)]),  # under the safety line, when there is one
        *_relation_lines(report),
        f"tracking (position / lateral): RMS {_cm(tr['position']['rms'])} / "
        f"{_cm(tr['lateral']['rms'])}, p95 {_cm(tr['position']['p95'])} / "
        f"{_cm(tr['lateral']['p95'])}, peak {_cm(tr['position']['peak'])} / "
        f"{_cm(tr['lateral']['peak'])}",
    ]
    nf = report["tracking"].get("never_filtered")
    if nf and nf["vehicles"]:
        e = nf["errors"]
        n = nf["vehicles"]
        lines.append(
            f"tracking of the {n} vehicle{'s' if n != 1 else ''} the filter never touched: RMS "
            f"{_cm(e['position']['rms'])} / {_cm(e['lateral']['rms'])}, peak "
            f"{_cm(e['position']['peak'])} / {_cm(e['lateral']['peak'])}"
        )
    entry = report.get("traffic", {}).get("entry")
    if entry and (entry["held"] or entry["not_inserted"]):
        lines.append(
            f"entry: {entry['held']} departures held until their entry was safe (mean "
            f"{_m(entry['held_mean_s'], 's', 1)}, max {_m(entry['held_max_s'], 's', 1)}), "
            f"{entry['not_inserted']} due and not yet inserted at the end"
        )
    if cbf:
        lines.append(
            f"safety filter: active in {100 * cbf['active_fraction']:.1f} % of vehicle-substeps, "
            f"infeasible {cbf['infeasible']}, max slack {_m(cbf['slack_max'], 'm/s^3', 3)}"
        )
    else:
        lines.append("safety filter: OFF")
    ssm = report["ssm"]["overall"]
    if report["ssm"].get("enabled", True):
        lines.append(
            f"SSM: min TTC {_m(ssm['min_ttc_s'], 's')}, max DRAC "
            f"{_m(ssm['max_drac_mps2'], 'm/s^2')}, min PET {_m(ssm['min_pet_s'], 's')} "
            f"({ssm['conflicts']} conflicts)"
        )
    else:
        lines.append(SSM_OFF_TEXT)
    law = timing.get("tracker_law", "nr")
    law = "NR" if law == "nr" else f"tracker ({law})"
    lines.append(
        f"timing per SUMO step: p50 {_m(timing['wall_ms_per_step']['p50'], 'ms')}, "
        f"p99 {_m(timing['wall_ms_per_step']['p99'], 'ms')}; {law} p50 "
        f"{_m(timing['nr_us_per_vehicle_substep']['p50'], 'us', 1)}, QP p50 "
        f"{_m(timing['qp_us_per_vehicle_substep']['p50'], 'us', 1)} per vehicle-substep"
    )
    events = report.get("timing", {}).get("fleet_events", {})
    if events.get("planner_down"):
        lines.append(
            f"planners: {events['planner_down']} planner process(es) lost, their junctions "
            "planned by the sim from then on (events planner_down, planner_takeover)"
        )
    junctions = report.get("junctions") or {}
    if len(junctions) > 1:  # one line per junction of a district
        for jid, j in junctions.items():
            lines.append(
                f"junction {jid}: {j['through']} through ({j['throughput_veh_per_h']:.0f} veh/h), "
                f"delay mean {_m(j['delay']['mean_s'], 's', 1)} max "
                f"{_m(j['delay']['max_s'], 's', 1)}, handovers in / out "
                f"{j['handovers_in']} / {j['handovers_out']}"
            )
    handovers = report.get("handovers")
    if handovers and (handovers["junctions"]["count"] or handovers["fleets"]["count"]):
        hj, hf = handovers["junctions"], handovers["fleets"]
        reasons = ", ".join(f"{k} {n}" for k, n in sorted(hf["by_reason"].items())) or "-"
        lines.append(
            f"handovers between junction planners: {hj['count']} ({len(hj['pairs'])} pairs), "
            f"reference gap at most {_g(hj['max_reference_gap_m'])}, recorded reference "
            f"jump at most {_g(hj['max_reference_jump_m'])} (with the re-plans near them "
            f"{_g(hj.get('max_window_jump_m'))}, {hj.get('window_replans', 0)} handovers); "
            "between fleets: "
            f"{hf['count']} ({reasons})"
        )
    return "\n".join(lines)


def _onsets(report: dict) -> str:
    """How the episodes with a SUMO-driven vehicle began (pair-steps), largest first."""
    by = (report.get("spacing_episodes") or {}).get("sumo_driven_steps_by_onset") or {}
    parts = [
        f"{k.replace('_', ' ')} {n}" for k, n in sorted(by.items(), key=lambda kv: -kv[1]) if n
    ]
    return "   with SUMO-driven vehicles, pair-steps by onset: " + ", ".join(parts) if parts else ""


def _by_pair(report: dict, vehicles: dict) -> str:
    """Which pairs the steps below d_min had, when SUMO-driven vehicles took part."""
    by = report.get("spacing_violations_by_pair")
    if not by or not vehicles.get("sumo_driven") or not report["spacing_violations"]:
        return ""
    return (
        f" (two automated: {by['automated_pairs']}, "
        f"with a SUMO-driven vehicle: {by['with_sumo_driven']})"
    )


def _relation_lines(report: dict) -> list[str]:
    """Episodes of the relation rule by relation and responsibility, and both verdicts."""
    rel = report.get("relation")
    if not rel:
        return []
    table = rel["episodes"]["by_relation_and_responsibility"]
    cells = ", ".join(
        f"{kind} {row['automated']} / {row['sumo_driven']}"
        for kind, row in table.items()
        if kind != "unclassified" or sum(row.values())
    )
    ap = report.get("any_pair") or {}
    lines = [
        f"relation rule: {'PASS' if rel['pass'] else 'FAIL'}, episodes "
        f"{rel['episodes']['count']} (automated / SUMO-driven responsible: {cells}); "
        f"any-pair rule: {'PASS' if ap.get('pass') else 'FAIL'}; judged by "
        f"{report.get('rule', 'relation')}"
    ]
    if not rel["lanes"]:
        lines.append(f"   {rel['note']}")
    return lines
