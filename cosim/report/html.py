"""``report.html``: one self-contained page of a run (no network, opens from disk).

Plots are drawn with matplotlib (``Figure`` objects, no pyplot state) and inlined
as base64 PNG images; the styles are inline too, and the page has no script.
Sections: header (pass/fail, reasons, headline figures of ``report.json``), the
intersection map (lane shapes from the scenario's network via sumolib) with each
automated vehicle's driven path against its planner reference, the spacing
timeline with the ``d_min`` line, tracking-error distributions per vehicle, the
safety-filter activation raster (vehicle x time), speed profiles, timing
histograms and the manifest.

Every headline cell carries ``data-key`` and ``data-value`` (the JSON value of
``report.json`` at that key), so a test, or a reader's tool, can check the page
against the report.
"""

from __future__ import annotations

import base64
import ctypes
import ctypes.util
import functools
import gc
import html
import io
import json
import logging
import math
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np
import pyarrow as pa

from cosim.report.headline import headline
from cosim.report.metrics import vehicle_groups
from cosim.report.netgeom import read_net_geometry
from cosim.report.recorder import read_table

if TYPE_CHECKING:  # matplotlib itself is imported where a plot is drawn
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure

log = logging.getLogger(__name__)

DPI = 100
ZOOM_M = 45.0  # half-width of the junction close-up [m]
PATH_COLOURS = "tab20"
MAX_LINE_POINTS = 300_000  # points per line figure; longer records are drawn every n-th step
MAX_BOXES = 40  # tracking boxes; with more vehicles, the ones with the largest peak error
LABELLED_ROWS = 60  # raster rows labelled with the vehicle id up to this many vehicles
RASTER_HEIGHT_IN = 9.0  # raster height with more vehicles (one image row each)
MAX_RASTER_COLUMNS = 1500  # raster time columns; longer runs take the max of several steps


# --- data --------------------------------------------------------------------------
def _col(table: pa.Table, name: str) -> np.ndarray:
    return table[name].to_numpy(zero_copy_only=False)


def _per_vehicle(
    vehicles: pa.Table, automated_only: bool = True, columns: Sequence[str] | None = None
) -> dict[str, dict[str, np.ndarray]]:
    """Columns of each vehicle's rows, in record (step) order; vehicles in order of entry.

    ``columns``: only these (and ``step``; default all of ``_PER_VEHICLE_COLUMNS``): a
    long record's per-vehicle copy of every column is a few hundred MB."""
    if vehicles.num_rows == 0:
        return {}
    names = list(dict.fromkeys([*(columns or _PER_VEHICLE_COLUMNS), "step"]))
    table = vehicles.select([*names, "id"])
    if automated_only:
        table = table.filter(vehicles["automated"])
    cols = {n: _col(table, n) for n in names}
    groups = vehicle_groups(table["id"])  # rows of each vehicle, in record order
    groups.sort(key=lambda g: cols["step"][g[1][0]])
    return {vid: {n: c[rows] for n, c in cols.items()} for vid, rows in groups}


_PER_VEHICLE_COLUMNS = (
    "t", "x", "y", "vx", "ref_x", "ref_y", "err_pos", "err_lat", "controlled",
    "cbf_active", "cbf_hold", "step",
)  # fmt: skip


HTML_COLUMNS = sorted({*_PER_VEHICLE_COLUMNS, "id", "automated", "nr_us", "qp_us"})


def release_memory() -> None:
    """Give the memory of what is done back to the system: Arrow's pool and the C heap
    (freed numpy arrays of a figure's per-vehicle columns stay in the process's heap
    otherwise, and the next figure's drawing peaks on top of them)."""
    gc.collect()
    pa.default_memory_pool().release_unused()
    trim = _malloc_trim()
    if trim is not None:
        trim(0)


@functools.cache
def _malloc_trim() -> Callable[[int], int] | None:
    """glibc's ``malloc_trim``, looked up once (``find_library`` runs ``ldconfig`` in a
    child process: a fork of the whole run's process per call), None when not glibc."""
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        trim: Callable[[int], int] = libc.malloc_trim
    except (OSError, AttributeError):  # not glibc: nothing to trim
        return None
    return trim


@contextmanager
def _heap_frozen() -> Iterator[None]:
    """Collections inside skip what is alive on entry (:func:`gc.freeze`): the page's
    :func:`release_memory` calls collect the figures' garbage without walking the whole
    heap each time (in ``cosim run``: every module, numba's and Zenoh's objects, a
    quarter of a second per full collection). What was garbage on entry is collected
    by the caller's full collection first; what is frozen inside (after a figure is
    freed) and on entry is unfrozen on the way out, unless something was frozen before."""
    unfreeze = gc.get_freeze_count() == 0
    gc.freeze()
    try:
        yield
    finally:
        if unfreeze:
            gc.unfreeze()


def _stride(rows: int, budget: int) -> int:
    """Every how many-th point to draw so that ``rows`` points fit in ``budget``."""
    return max(1, math.ceil(rows / budget))


# --- figures -----------------------------------------------------------------------
def _figure(width: float, height: float) -> Figure:
    from matplotlib.figure import Figure

    return Figure(figsize=(width, height), dpi=DPI, layout="constrained")


def _png(fig: Figure) -> str:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=DPI)
    return base64.b64encode(buf.getvalue()).decode("ascii")


def _draw_net(
    ax: Axes,
    lanes: Sequence[tuple[np.ndarray, float]],
    internal: Sequence[tuple[np.ndarray, float]],
    junctions: Sequence[np.ndarray],
) -> None:
    from matplotlib.patches import Polygon

    for poly in junctions:
        ax.add_patch(Polygon(poly, closed=True, fc="0.85", ec="none", zorder=0))
    for shape, width in lanes:
        ax.plot(
            shape[:, 0], shape[:, 1], color="0.75", lw=width * 1.2, solid_capstyle="butt", zorder=1
        )
    for shape, _width in internal:
        ax.plot(shape[:, 0], shape[:, 1], color="0.65", lw=0.6, ls=":", zorder=1)


def map_figure(
    vehicles: pa.Table, report: dict, net_file: Path, centre: np.ndarray | None = None
) -> Figure:
    """The intersection with each automated vehicle's path against its reference.

    Left: the whole network; right: a close-up of ``ZOOM_M`` metres around the
    junction (``centre``, default the mean of the junction polygons' centres).
    """
    from matplotlib import colormaps

    geom = read_net_geometry(net_file)
    lanes, internal, junctions = geom.lanes, geom.internal, geom.junctions
    per = _per_vehicle(vehicles, columns=("t", "controlled", "ref_x", "ref_y", "x", "y"))
    every = _stride(sum(c["t"].size for c in per.values()), MAX_LINE_POINTS)
    fig = _figure(13, 6.5)
    axes = fig.subplots(1, 2)
    cmap = colormaps[PATH_COLOURS]
    if centre is None:
        centre = geom.centre()
    where = report.get("min_distance_where")
    for k, ax in enumerate(axes):
        _draw_net(ax, lanes, internal, junctions)
        for i, (vid, c) in enumerate(per.items()):
            colour = cmap(i % cmap.N)
            ctrl = c["controlled"].astype(bool)
            ref_x, ref_y, x, y = (c[n][ctrl][::every] for n in ("ref_x", "ref_y", "x", "y"))
            ax.plot(ref_x, ref_y, color=colour, lw=1.0, ls="--", zorder=2)
            ax.plot(
                x,
                y,
                color=colour,
                lw=1.6,
                zorder=3,
                label=vid if k == 1 and i < 20 else None,
            )
        if where:
            ax.plot(where["x"], where["y"], "rx", ms=12, mew=2.5, zorder=5)
        ax.set_aspect("equal")
        ax.set_xlabel("x [m]")
        ax.set_ylabel("y [m]")
        if k == 1:
            ax.set_xlim(centre[0] - ZOOM_M, centre[0] + ZOOM_M)
            ax.set_ylim(centre[1] - ZOOM_M, centre[1] + ZOOM_M)
            ax.set_title("junction close-up (solid: driven, dashed: reference)")
            if per:
                ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
        else:
            ax.set_title(
                f"{report['scenario']}: {len(per)} automated vehicles"
                + (" (x: minimum distance)" if where else "")
            )
    return fig


def spacing_figure(steps: pa.Table, report: dict) -> Figure:
    fig = _figure(12, 3.2)
    ax = fig.subplots()
    t = _col(steps, "t")
    d = _col(steps, "min_distance")
    d_min = report["d_min_m"]
    ax.plot(t, d, lw=1.0, color="tab:blue", label="min distance (pairs with an automated vehicle)")
    ax.axhline(d_min, color="tab:red", lw=1.2, ls="--", label=f"d_min = {d_min:g} m")
    finite = np.isfinite(d)
    if finite.any():
        ax.fill_between(
            t, 0, d_min, where=finite & (d < d_min), color="tab:red", alpha=0.2, step="mid"
        )
        top = float(np.percentile(d[finite], 99))
        ax.set_ylim(0, max(3 * d_min, min(top * 1.1, 60.0)))
    ax.set_xlabel("t [s]")
    ax.set_ylabel("distance [m]")
    ax.set_title("spacing timeline")
    ax.legend(fontsize=8, loc="upper right")
    return fig


def tracking_figure(vehicles: pa.Table) -> Figure:
    per = _per_vehicle(vehicles, columns=("controlled", "err_pos", "err_lat"))
    errs = {}
    for vid, c in per.items():
        ctrl = c["controlled"].astype(bool)
        e = np.abs(c["err_pos"][ctrl])
        if np.isfinite(e).any():
            errs[vid] = (e[np.isfinite(e)], np.abs(c["err_lat"][ctrl]))
    ids = list(errs)
    shown = ids
    if len(ids) > MAX_BOXES:  # the worst ones, in order of appearance
        worst = set(sorted(ids, key=lambda v: -float(errs[v][0].max()))[:MAX_BOXES])
        shown = [v for v in ids if v in worst]
    fig = _figure(12, max(3.0, 0.18 * len(shown) + 1.2))
    axes = fig.subplots(1, 2, sharey=True)
    for ax, k, title in (
        (axes[0], 0, "position error |e| [m]"),
        (axes[1], 1, "lateral error |e_lat| [m]"),
    ):
        data = [errs[v][k][np.isfinite(errs[v][k])] for v in shown]
        if data:
            import matplotlib

            horizontal = (
                {"orientation": "horizontal"}
                if matplotlib.__version_info__ >= (3, 10)
                else {"vert": False}
            )
            ax.boxplot(data, flierprops={"ms": 2}, **horizontal)
            ax.set_yticks(range(1, len(shown) + 1), shown)
        ax.set_xlabel(title)
        ax.tick_params(axis="y", labelsize=6)
        ax.grid(axis="x", alpha=0.3)
    axes[0].invert_yaxis()  # first vehicle on top, as in the raster
    which = (
        f"the {len(shown)} of {len(ids)} automated vehicles with the largest peak error"
        if len(shown) < len(ids)
        else "per automated vehicle"
    )
    fig.suptitle(f"tracking error, {which} (box: quartiles, whiskers 1.5 IQR)", fontsize=10)
    return fig


def raster_figure(vehicles: pa.Table, report: dict) -> Figure:
    """Filter activity per vehicle and step: active-substep fraction, hold in orange."""
    from matplotlib.colors import LinearSegmentedColormap, ListedColormap

    per = _per_vehicle(vehicles, columns=("controlled", "cbf_active", "cbf_hold"))
    ids = list(per)
    steps_all = _col(vehicles, "step")
    n_steps = int(steps_all.max()) + 1 if steps_all.size else 1
    substeps = (report.get("cbf") or {}).get("substeps_per_step") or 1
    per_column = _stride(n_steps, MAX_RASTER_COLUMNS)  # steps per image column (max of them)
    n_cols = math.ceil(n_steps / per_column)
    active = np.full((len(ids), n_cols), np.nan, dtype=np.float32)
    hold = np.zeros((len(ids), n_cols), dtype=bool)
    for i, vid in enumerate(ids):
        c = per[vid]
        ctrl = c["controlled"].astype(bool)
        col = c["step"][ctrl].astype(int) // per_column
        np.fmax.at(active[i], col, (c["cbf_active"][ctrl] / substeps).astype(np.float32))
        hold[i, col[c["cbf_hold"][ctrl] > 0]] = True
    labelled = len(ids) <= LABELLED_ROWS
    height = max(2.5, 0.16 * len(ids) + 1.2) if labelled else RASTER_HEIGHT_IN
    fig = _figure(12, height)
    ax = fig.subplots()
    dt = report.get("dt_sumo_s") or 0.1
    extent = (0, n_cols * per_column * dt, len(ids) - 0.5, -0.5)
    if report.get("cbf") is None:
        ax.text(0.5, 0.5, "safety filter OFF", ha="center", va="center", transform=ax.transAxes)
    im = ax.imshow(
        active,
        aspect="auto",
        interpolation="nearest",
        cmap=LinearSegmentedColormap.from_list("active", ["#e4e4e4", "#08306b"]),
        vmin=0,
        vmax=1,
        extent=extent,
    )
    masked = np.ma.masked_where(~hold, hold.astype(np.float32))
    ax.imshow(
        masked,
        aspect="auto",
        interpolation="nearest",
        cmap=ListedColormap(["tab:orange"]),
        extent=extent,
    )
    fig.colorbar(im, ax=ax, label="fraction of substeps with an active row", shrink=0.8)
    if labelled:
        ax.set_yticks(range(len(ids)), ids, fontsize=6)
    else:
        ax.set_ylabel(f"{len(ids)} automated vehicles, in order of entry")
    ax.set_xlabel(
        "t [s]" + (f" ({per_column} steps per column, their maximum)" if per_column > 1 else "")
    )
    ax.set_title(
        "safety-filter activation (grey: controlled, inactive; blue: active rows; "
        "orange: HOLD; white: not controlled)"
    )
    return fig


def speed_figure(vehicles: pa.Table) -> Figure:
    fig = _figure(12, 3.5)
    ax = fig.subplots()
    per = _per_vehicle(vehicles, automated_only=False, columns=("t", "vx"))
    automated = set(_per_vehicle(vehicles, columns=()))
    every = _stride(vehicles.num_rows, MAX_LINE_POINTS)
    for vid, c in per.items():
        auto = vid in automated
        ax.plot(
            c["t"][::every],
            c["vx"][::every],
            lw=0.8 if auto else 0.6,
            color=None if auto else "0.6",
            alpha=0.9 if auto else 0.6,
        )
    ax.set_xlabel("t [s]")
    ax.set_ylabel("speed v_x [m/s]")
    ax.set_title("speed profiles (colour: automated, grey: SUMO-driven)")
    ax.grid(alpha=0.3)
    return fig


def timing_figure(steps: pa.Table, vehicles: pa.Table) -> Figure:
    ctrl = vehicles.select(["nr_us", "qp_us"]).filter(vehicles["controlled"])
    fig = _figure(12, 3.2)
    axes = fig.subplots(1, 3)
    for ax, values, label in (
        (axes[0], _col(steps, "wall_ms"), "wall time per SUMO step [ms]"),
        (axes[1], _col(ctrl, "nr_us"), "NR [us per vehicle-substep]"),
        (axes[2], _col(ctrl, "qp_us"), "QP [us per vehicle-substep]"),
    ):
        finite = values[np.isfinite(values)]
        v = finite[finite > 0]  # log bins; the p50/p99 lines are of all samples, as in the report
        if v.size:
            bins = np.geomspace(v.min(), v.max(), 40) if v.max() > v.min() else 10
            ax.hist(v, bins=bins, color="tab:purple", alpha=0.8)
            ax.set_xscale("log")
            for q, ls in ((50, "-"), (99, "--")):
                ax.axvline(np.percentile(finite, q), color="k", lw=1, ls=ls, label=f"p{q}")
            ax.legend(fontsize=7)
        else:
            ax.text(0.5, 0.5, "no samples", ha="center", va="center", transform=ax.transAxes)
        ax.set_xlabel(label)
    axes[0].set_ylabel("count")
    return fig


# --- page --------------------------------------------------------------------------
STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5em auto; max-width: 1250px; color: #222; }
h1 { margin-bottom: 0.2em; } h2 { margin-top: 1.6em; border-bottom: 1px solid #ccc; }
.verdict { display: inline-block; padding: 0.15em 0.6em; border-radius: 4px; color: white; }
.pass { background: #2a7d2a; } .fail { background: #b22222; }
table { border-collapse: collapse; font-size: 0.9em; }
td, th { border: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
.headline { display: grid; grid-template-columns: repeat(auto-fill, minmax(190px, 1fr));
  gap: 0.5em; margin: 1em 0; }
.fig { background: #f6f6f6; border: 1px solid #ddd; padding: 0.6em; border-radius: 4px; }
.fig .label { color: #666; font-size: 0.8em; } .fig .value { font-size: 1.3em; }
img { max-width: 100%; } .muted { color: #777; font-size: 0.85em; }
"""


def _e(text: object) -> str:
    return html.escape(str(text), quote=True)


def _headline_html(report: dict) -> str:
    cells = []
    for row in headline(report):
        unit = f" {row['unit']}" if row["unit"] and row["value"] is not None else ""
        cells.append(
            f'<div class="fig"><div class="label">{_e(row["label"])}</div>'
            f'<div class="value" data-key="{_e(row["key"])}" data-path="{_e(row["path"])}" '
            f'data-value="{_e(json.dumps(row["value"]))}">{_e(row["text"])}{_e(unit)}</div></div>'
        )
    return '<div class="headline">' + "".join(cells) + "</div>"


def _manifest_html(manifest: dict | None) -> str:
    if not manifest:
        return "<p>no manifest</p>"
    rows = []
    for key, value in manifest.items():
        text = json.dumps(value) if isinstance(value, dict | list) else str(value)
        rows.append(f"<tr><th>{_e(key)}</th><td>{_e(text)}</td></tr>")
    return "<table>" + "".join(rows) + "</table>"


EPISODES_SHOWN = 20  # spacing episodes in the page's table (report.json lists up to 100)


def _kind(e: dict) -> str:
    if e["two_automated"]:
        return "two automated"
    how = e.get("onset")  # reports written before the onset field have none
    return "with a SUMO-driven vehicle" + (f" ({_e(how.replace('_', ' '))})" if how else "")


def _episodes_html(report: dict) -> str:
    eps = report.get("spacing_episodes") or {"count": 0, "listed": []}
    if not eps["count"]:
        return "<p>No pair involving an automated vehicle was closer than d_min.</p>"
    rows = sorted(eps["listed"], key=lambda e: -e["duration_steps"])[:EPISODES_SHOWN]
    dt = report.get("dt_sumo_s") or 0.1
    head = (
        "<tr><th>start t [s]</th><th>pair</th><th>kind</th><th>duration [s]</th>"
        "<th>min distance [m]</th><th>at t [s]</th></tr>"
    )
    body = "".join(
        f"<tr><td class='num'>{e['start_t']:.1f}</td><td>{_e(' / '.join(e['vehicles']))}</td>"
        f"<td>{_kind(e)}</td>"
        f"<td class='num'>{e['duration_steps'] * dt:.1f}</td>"
        f"<td class='num'>{e['min_distance_m']:.2f}</td><td class='num'>{e['min_t']:.1f}</td></tr>"
        for e in rows
    )
    return (
        f"<p>{eps['count']} episode(s) (consecutive steps of one pair below d_min); "
        f"the {len(rows)} longest:</p><table id='episodes'>{head}{body}</table>"
    )


def _relation_html(report: dict) -> str:
    """Episodes by relation and responsibility (the relation rule), and both verdicts."""
    rel = report.get("relation")
    if not rel:  # a report written before the relation rule
        return "<p>no relation rule in this report</p>"
    table = rel["episodes"]["by_relation_and_responsibility"]
    head = (
        "<tr><th>relation</th><th>automated responsible</th><th>SUMO-driven responsible</th></tr>"
    )
    body = "".join(
        f"<tr><th>{_e(kind)}</th><td class='num'>{row['automated']}</td>"
        f"<td class='num'>{row['sumo_driven']}</td></tr>"
        for kind, row in table.items()
        if kind != "unclassified" or sum(row.values())
    )
    ap = report.get("any_pair") or {}
    verdicts = (
        f"<p>judged by: <b>{_e(report.get('rule', 'relation'))}</b>; relation rule "
        f"{'PASS' if rel['pass'] else 'FAIL'}, any-pair rule "
        f"{'PASS' if ap.get('pass') else 'FAIL'} ({report.get('spacing_violations', 0)} "
        f"step(s) with a pair below d_min). {_e(rel['note'])}.</p>"
    )
    return verdicts + f"<table id='relations'>{head}{body}</table>"


def _num(value: float | None, fmt: str = "{:.1f}") -> str:
    return "-" if value is None else fmt.format(value)


def junctions_html(report: dict) -> str:
    """The per-junction table (``report["junctions"]``, cosim/report/junctions.py)."""
    junctions = report.get("junctions") or {}
    if not junctions:
        return "<p>no per-junction figures in this report (no junctions.json)</p>"
    head = (
        "<tr><th>junction</th><th>vehicles (automated / SUMO-driven)</th><th>through</th>"
        "<th>throughput [veh/h]</th><th>delay mean / p50 / p95 / max [s]</th>"
        "<th>automated delay mean [s]</th><th>handovers in / out</th>"
        "<th>max reference gap at handover [m]</th></tr>"
    )
    rows = []
    for jid, j in junctions.items():
        d = j["delay"]
        delays = " / ".join(_num(d[k]) for k in ("mean_s", "p50_s", "p95_s", "max_s"))
        rows.append(
            f"<tr><th>{_e(jid)}</th><td class='num'>{j['vehicles']} ({j['automated']} / "
            f"{j['sumo_driven']})</td><td class='num'>{j['through']}</td>"
            f"<td class='num'>{j['throughput_veh_per_h']:.0f}</td><td class='num'>{delays}</td>"
            f"<td class='num'>{_num(j['delay_automated']['mean_s'])}</td>"
            f"<td class='num'>{j['handovers_in']} / {j['handovers_out']}</td>"
            f"<td class='num'>{_num(j['max_reference_gap_m'], '{:.2g}')}</td></tr>"
        )
    return f"<table id='junctions'>{head}{''.join(rows)}</table>"


def district_figure(report: dict, net_file: Path) -> Figure:
    """The whole network with each controlled junction: throughput and mean delay."""
    from matplotlib import colormaps

    geom = read_net_geometry(net_file)
    junctions = report.get("junctions") or {}
    fig = _figure(9, 8)
    ax = fig.subplots()
    _draw_net(ax, geom.lanes, geom.internal, geom.junctions)
    delays = [j["delay"]["mean_s"] or 0.0 for j in junctions.values()]
    top = max([*delays, 1.0])
    cmap = colormaps["viridis"]
    for (jid, j), delay in zip(junctions.items(), delays, strict=True):
        x, y = j["center"]
        ax.scatter([x], [y], s=120 + 4 * j["through"], color=cmap(delay / top), zorder=4)
        ax.annotate(
            f"{jid}\n{j['throughput_veh_per_h']:.0f} veh/h\n{_num(j['delay']['mean_s'])} s",
            (x, y),
            xytext=(8, 8),
            textcoords="offset points",
            fontsize=8,
            zorder=5,
        )
    ax.set_aspect("equal")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    ax.set_title(
        f"{report['scenario']}: {len(junctions)} controlled junctions "
        f"(label: throughput, mean delay; colour: mean delay up to {top:.1f} s)"
    )
    return fig


def _img(b64: str, alt: str) -> str:
    return f'<p><img alt="{_e(alt)}" src="data:image/png;base64,{b64}"></p>'


def render_html(run_dir: Path, report: dict, net_file: Path | None = None) -> str:
    """The page of ``report`` for the run folder ``run_dir`` (a string of HTML)."""
    release_memory()  # of the report's build before, in the same process
    with _heap_frozen():
        return _render(Path(run_dir), report, net_file)


def _render(run_dir: Path, report: dict, net_file: Path | None) -> str:
    vehicles = read_table(run_dir, "vehicles", HTML_COLUMNS)
    steps = read_table(run_dir, "steps")
    if net_file is None:
        config = json.loads((run_dir / "config.json").read_text())
        net_file = Path(config["files"]["net"])
    sections: list[tuple[str, str, str | None]] = []

    def add(title: str, note: str, draw: Callable[[], Figure]) -> None:
        try:
            fig = draw()
        except (OSError, ValueError, KeyError, IndexError) as exc:  # a plot, not the page
            log.warning("report.html: %s not drawn: %s", title, exc)
            sections.append((title, f"not drawn: {exc}", None))
            return
        release_memory()  # the figure's data, before drawing it peaks
        sections.append((title, note, _png(fig)))
        del fig
        release_memory()
        gc.freeze()  # what outlives a figure (matplotlib's modules and caches): not walked again

    add(
        "Intersection map",
        "Driven path (solid) and the planner's reference r(t) (dashed) of each automated "
        "vehicle while controlled; x marks where the minimum distance occurred.",
        lambda: map_figure(vehicles, report, net_file),
    )
    if len(report.get("junctions") or {}) > 1:
        add(
            "District",
            "The whole network; each controlled junction with its throughput and mean delay "
            "(marker size: vehicles through).",
            lambda: district_figure(report, net_file),
        )
    add(
        "Spacing",
        "Minimum centre-of-gravity distance over all pairs involving an automated vehicle, "
        "each SUMO step; red: below d_min.",
        lambda: spacing_figure(steps, report),
    )
    add(
        "Tracking error",
        "Per automated vehicle, controlled steps.",
        lambda: tracking_figure(vehicles),
    )
    add("Safety filter", "", lambda: raster_figure(vehicles, report))
    add("Speed profiles", "", lambda: speed_figure(vehicles))
    add(
        "Timing",
        "Log scale; solid: p50, dashed: p99.",
        lambda: timing_figure(steps, vehicles),
    )
    verdict = "PASS" if report["pass"] else "FAIL"
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{_e(report['scenario'])} {verdict}: cosim report</title>",
        f"<style>{STYLE}</style></head><body>",
        f'<h1>{_e(report["scenario"])} <span class="verdict {verdict.lower()}" '
        f'data-key="pass" data-value="{_e(json.dumps(report["pass"]))}">{verdict}</span></h1>',
        f'<p class="muted">run {_e(report.get("run"))}, seed {_e(report["seed"])}, '
        f"{report['simulated_s']:.1f} s simulated, safety filter "
        f"{'on' if report['cbf_enabled'] else 'OFF'}"
        f"{'' if report.get('complete', True) else ', <b>partial run (incomplete)</b>'}; "
        f"folder {_e(report['run_dir'])}; schema {_e(report['schema'])}</p>",
        "<ul>" + "".join(f"<li>{_e(r)}</li>" for r in report["reasons"]) + "</ul>",
        _headline_html(report),
        "<h2>Episodes by relation and responsibility</h2>",
        _relation_html(report),
        "<h2>Junctions</h2>",
        '<p class="muted">Per controlled junction: vehicles on its movements, those past '
        "its exit (through), and their delay against planner.v_max over the distance they "
        "covered there (cosim/report/junctions.py).</p>",
        junctions_html(report),
    ]
    for title, note, b64 in sections:
        if title == "Tracking error":  # after the spacing plot: who was close, when
            parts += ["<h2>Spacing episodes</h2>", _episodes_html(report)]
        parts.append(f"<h2>{_e(title)}</h2>")
        if note:
            parts.append(f'<p class="muted">{_e(note)}</p>')
        if b64:
            parts.append(_img(b64, title))
    parts += ["<h2>Manifest</h2>", _manifest_html(report.get("manifest")), "</body></html>"]
    return "\n".join(parts) + "\n"


def write_html(run_dir: Path, report: dict) -> Path:
    """Write ``report.html`` into the run folder (atomically); returns its path."""
    path = Path(run_dir) / "report.html"
    tmp = path.with_suffix(".html.tmp")
    tmp.write_text(render_html(run_dir, report), encoding="utf-8")
    tmp.replace(path)
    return path


def write_map_png(run_dir: Path, report: dict, path: Path) -> Path:
    """The map figure of a run as a PNG file (for documentation)."""
    config = json.loads((Path(run_dir) / "config.json").read_text())
    vehicles = read_table(run_dir, "vehicles", HTML_COLUMNS)
    fig = map_figure(vehicles, report, Path(config["files"]["net"]))
    fig.savefig(path, format="png", dpi=DPI)
    return Path(path)
