"""The comparison table of ``cosim baseline`` as text and as a self-contained page
(inline styles, base64 PNG plots, no script), and the same for a demand sweep with the
delay-demand curve. Offline: reads only the ``baseline.json`` / ``sweep.json`` documents."""

from __future__ import annotations

import html
from collections.abc import Callable

from cosim.report.html import STYLE, _figure, _img, _png

CAPACITY_DELAY_S = 30.0  # s: issue 18's capacity threshold (bench/efficiency.py's, tested equal)

COLUMNS = {
    "cosim": "co-simulation",
    "priority": "SUMO priority junction",
    "static": "static signal",
    "actuated": "actuated signal",
}


def _num(value: object, digits: int = 1) -> str:
    if value is None:
        return "-"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return f"{value:.{digits}f}"
    return str(value)


def _delay(t: dict) -> str:
    d = t["total_delay_s"]
    return f"{_num(d['mean'])} / {_num(d['p95'])} / {_num(d['max'])}"


def _safety(s: dict) -> str:
    text = f"{s['episodes']}"
    if s.get("episodes_automated_responsible") is not None:
        text += f" ({s['episodes_automated_responsible']} automated responsible)"
    return text


def _t(key: str, digits: int = 1) -> Callable[[dict], str]:
    return lambda c: _num(c["traffic"][key], digits)


def _counts(c: dict) -> str:
    return "{due} / {inserted} / {through}".format(**c["traffic"])


def _wait(c: dict) -> str:
    return _num(c["traffic"]["wait_before_insertion_s"]["mean"])


def _use(key: str, digits: int = 1) -> Callable[[dict], str]:
    return lambda c: _num(c.get("junction_use", {}).get(key), digits)


def _reachable(c: dict) -> str:
    r = c["traffic"].get("reachable")
    if not r or r.get("share") is None:
        return "-"
    return f"{r['share']:.3f} ({r['entered_junction']} of {r['due']})"


def _crashes(c: dict) -> str:
    return f"{c['safety']['footprint_overlaps']} / {c['safety']['sumo_collisions']}"


ROWS: tuple[tuple[str, Callable[[dict], str]], ...] = (
    ("vehicles due / inserted / through", _counts),
    ("entered the junction", _t("entered_junction")),
    ("throughput into the junction [veh/h]", _t("throughput_veh_per_h", 0)),
    ("served share of the reachable cohort", _reachable),
    ("total delay mean / p95 / max [s]", lambda c: _delay(c["traffic"])),
    ("  of which wait before insertion, mean [s]", _wait),
    ("stops per inserted vehicle (waitingCount)", _t("stops_mean", 2)),
    ("CO2 per vehicle through [g]", _t("co2_g_per_vehicle")),
    ("fuel per vehicle through [g]", _t("fuel_g_per_vehicle")),
    ("junction entries: median gap, second half [s]", _use("entry_gap_median_second_half_s", 2)),
    (
        "vehicles inside the junction at once: mean / max",
        lambda c: f"{_use('inside_mean_while_occupied', 2)(c)} / {_use('inside_max')(c)}",
    ),
    ("spacing episodes (relation rule)", lambda c: _safety(c["safety"])),
    ("footprint overlaps / SUMO collisions", _crashes),
    ("min centre distance [m]", lambda c: _num(c["safety"]["min_distance_m"], 2)),
    ("safety rule pass", lambda c: _num(c["safety"]["pass"])),
)


def table_rows(doc: dict) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the comparison table."""
    cols = doc["columns"]
    header = ["measure", *(COLUMNS.get(k, k) for k in cols)]
    rows = [[label, *(fn(c) for c in cols.values())] for label, fn in ROWS]
    same = doc.get("same_trips_energy")
    if same and len(cols) > 1:
        n = same["vehicles"]
        for key, label in (("co2_g_per_vehicle", "CO2"), ("fuel_g_per_vehicle", "fuel")):
            rows.insert(
                8 if key == "co2_g_per_vehicle" else 9,
                [f"{label} on the same {n} trips (through in every column) [g]"]
                + [_num(same[key][k]) for k in cols],
            )
    return header, rows


JUNCTION_NOTE = (
    "per junction: vehicles that entered its internal lanes per simulated hour, and its "
    "delay: SUMO's time loss counted on its approach and internal lanes only, mean over "
    "the vehicles that entered it (cosim/report/traffic.py per_junction_traffic)"
)


def junction_rows(doc: dict) -> tuple[list[str], list[list[str]]]:
    """Header and rows of the per-junction table (empty without per-junction figures):
    throughput and mean delay of every column, then the co-simulation over the actuated
    signal."""
    cols = {k: c for k, c in doc["columns"].items() if c.get("junctions")}
    if not cols:
        return [], []
    header = ["junction"]
    for k in cols:
        header += [f"{COLUMNS.get(k, k)} [veh/h]", f"{COLUMNS.get(k, k)} delay [s]"]
    ratios = doc.get("junction_comparison") or {}
    if ratios:
        header += ["throughput cosim/actuated", "delay cosim/actuated"]
    rows = []
    for jid in next(iter(cols.values()))["junctions"]:
        row = [jid]
        for c in cols.values():
            j = c["junctions"].get(jid)
            row += [
                _num(j["throughput_veh_per_h"], 0) if j else "-",
                _num(j["delay_s"]["mean"]) if j else "-",
            ]
        if ratios:
            r = ratios.get(jid, {})
            row += [
                _num(r.get("throughput_ratio_cosim_to_actuated"), 2),
                _num(r.get("delay_ratio_cosim_to_actuated"), 2),
            ]
        rows.append(row)
    return header, rows


def _title(doc: dict) -> str:
    demand = doc.get("demand_veh_per_hour")
    at = f", {demand:g} veh/h" if demand else ""
    return f"{doc['scenario']}{at}, seed {doc['seed']}, {doc['duration_s']:g} s"


def _markdown(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "| " + " | ".join("---" for _ in header) + " |"]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def baseline_text(doc: dict) -> str:
    """The table as Markdown, with the cohort and the verdict."""
    header, rows = table_rows(doc)
    parts = [
        f"cosim baseline: {_title(doc)}",
        f"cohort: {doc['cohort']}",
        "",
        _markdown(header, rows),
        "",
    ]
    verdict = doc.get("comparison", {}).get("verdict")
    if verdict:
        c = doc["comparison"]
        parts.append(
            f"{verdict} (mean total delay x{_num(c['delay_ratio_cosim_to_actuated'], 2)}, "
            f"throughput x{_num(c['throughput_ratio_cosim_to_actuated'], 2)})"
        )
    jheader, jrows = junction_rows(doc)
    if jrows:
        parts += ["", f"{len(jrows)} controlled junctions; {JUNCTION_NOTE}", ""]
        parts += [_markdown(jheader, jrows), ""]
    notes = {c["safety"]["note"] for c in doc["columns"].values()}
    parts += [f"safety: {n}" for n in sorted(notes)]
    return "\n".join(parts) + "\n"


def _html_table(header: list[str], rows: list[list[str]]) -> str:
    head = "".join(f"<th>{html.escape(h)}</th>" for h in header)
    body = "".join(
        "<tr>" + "".join(f"<td>{html.escape(v)}</td>" for v in r) + "</tr>" for r in rows
    )
    return f"<table><tr>{head}</tr>{body}</table>"


def delay_figure(doc: dict) -> str:
    """Bars of mean and p95 total delay and of throughput per controller (base64 PNG)."""
    cols = doc["columns"]
    names = [COLUMNS.get(k, k) for k in cols]
    fig = _figure(11, 3.6)
    ax1, ax2 = fig.subplots(1, 2)
    x = range(len(cols))
    mean = [c["traffic"]["total_delay_s"]["mean"] or 0.0 for c in cols.values()]
    p95 = [c["traffic"]["total_delay_s"]["p95"] or 0.0 for c in cols.values()]
    ax1.bar([i - 0.2 for i in x], mean, 0.4, label="mean")
    ax1.bar([i + 0.2 for i in x], p95, 0.4, label="p95")
    ax1.set_ylabel("total delay [s]")
    ax1.legend()
    ax2.bar(list(x), [c["traffic"]["throughput_veh_per_h"] for c in cols.values()])
    ax2.set_ylabel("into the junction [veh/h]")
    for ax in (ax1, ax2):
        ax.set_xticks(list(x), names, rotation=15, fontsize=8)
        ax.grid(axis="y", alpha=0.3)
    return _png(fig)


def delay_cdf_figure(doc: dict) -> str | None:
    """Share of the cohort with a total delay up to x, per controller (base64 PNG)."""
    cols = {k: c for k, c in doc["columns"].items() if c.get("vehicles")}
    if not cols:
        return None
    fig = _figure(7, 3.6)
    ax = fig.subplots()
    for k, c in cols.items():
        d = sorted(r["total_delay_s"] for r in c["vehicles"].values())
        ax.step(d, [(i + 1) / len(d) for i in range(len(d))], where="post", label=COLUMNS.get(k, k))
    ax.set_xlabel("total delay [s] (time loss + wait before insertion)")
    ax.set_ylabel("share of the cohort")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _png(fig)


def baseline_html(doc: dict) -> str:
    """The comparison as a self-contained page."""
    header, rows = table_rows(doc)
    verdict = doc.get("comparison", {}).get("verdict", "")
    jheader, jrows = junction_rows(doc)
    per_junction = (
        f"<h2>Per junction ({len(jrows)})</h2><p>{html.escape(JUNCTION_NOTE)}.</p>"
        + _html_table(jheader, jrows).replace("<table>", "<table id='junctions'>", 1)
        if jrows
        else ""
    )
    return (
        "<!doctype html><html><head><meta charset='utf-8'>"
        f"<title>cosim baseline: {html.escape(_title(doc))}</title><style>{STYLE}</style>"
        f"</head><body><h1>cosim baseline: {html.escape(_title(doc))}</h1>"
        f"<p>Cohort: {html.escape(doc['cohort'])}.</p>"
        f"{_html_table(header, rows)}<p>{html.escape(verdict)}</p>{per_junction}"
        f"{_img(delay_figure(doc), 'delay and throughput per controller')}"
        + (_img(cdf, "total delay distribution") if (cdf := delay_cdf_figure(doc)) else "")
        + "</body></html>\n"
    )


def _sweep_rows(doc: dict) -> tuple[list[str], list[list[str]]]:
    names = doc["controllers"]
    header = ["demand [veh/h]"]
    for n in names:
        header += [f"{COLUMNS.get(n, n)}: veh/h", "delay [s]"]
    header += ["cosim / actuated: throughput", "delay"]
    rows = []
    for row in doc["summary"]:
        r = [f"{row['demand_veh_per_hour']:g}"]
        for n in names:
            c = row["controllers"].get(n, {})
            r += [_num(c.get("throughput_veh_per_h"), 0), _num(c.get("mean_total_delay_s"))]
        q = row["ratios_cosim_to_actuated"]
        r += [_num(q["throughput"], 2), _num(q["mean_total_delay"], 2)]
        rows.append(r)
    return header, rows


def sweep_text(doc: dict) -> str:
    header, rows = _sweep_rows(doc)
    return (
        f"cosim baseline sweep: {doc['scenario']}, seed {doc['seed']}, {doc['duration_s']:g} s\n"
        "mean total delay (with the wait before insertion) and throughput into the junction\n\n"
        + _markdown(header, rows)
        + "\n"
    )


def delay_demand_figure(doc: dict) -> str:
    """The delay-demand curve (and throughput against demand) of every controller."""
    fig = _figure(11, 4)
    ax1, ax2 = fig.subplots(1, 2)
    demands = [r["demand_veh_per_hour"] for r in doc["summary"]]
    for n in doc["controllers"]:
        delay = [r["controllers"].get(n, {}).get("mean_total_delay_s") for r in doc["summary"]]
        flow = [r["controllers"].get(n, {}).get("throughput_veh_per_h") for r in doc["summary"]]
        # a controller missing at some demands (a sweep put together from separate
        # runs) is drawn through the demands it has
        have = [i for i, d in enumerate(delay) if d is not None]
        q = [demands[i] for i in have]
        ax1.plot(q, [delay[i] for i in have], marker="o", label=COLUMNS.get(n, n))
        ax2.plot(q, [flow[i] for i in have], marker="o", label=COLUMNS.get(n, n))
    ax2.plot(demands, demands, color="0.6", ls=":", label="demand")
    # issue 18's capacity: the highest demand served with a mean total delay under it
    ax1.axhline(CAPACITY_DELAY_S, color="0.6", ls=":", label=f"{CAPACITY_DELAY_S:g} s (capacity)")
    ax1.set_ylabel("mean total delay [s]")
    ax2.set_ylabel("into the junction [veh/h]")
    for ax in (ax1, ax2):
        ax.set_xlabel("demand [veh/h]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    ax1.set_yscale("log")
    return _png(fig)


def sweep_html(doc: dict) -> str:
    header, rows = _sweep_rows(doc)
    title = f"{doc['scenario']}, seed {doc['seed']}, {doc['duration_s']:g} s"
    links = "".join(
        f"<li><a href='{r['demand_veh_per_hour']:g}/baseline.html'>"
        f"{r['demand_veh_per_hour']:g} veh/h</a></li>"
        for r in doc["runs"]
    )
    return (
        "<!doctype html><html><head><meta charset='utf-8'>"
        f"<title>cosim baseline sweep: {html.escape(title)}</title><style>{STYLE}</style>"
        f"</head><body><h1>cosim baseline sweep: {html.escape(title)}</h1>"
        f"{_img(delay_demand_figure(doc), 'delay against demand')}"
        f"{_html_table(header, rows)}<ul>{links}</ul></body></html>\n"
    )
