"""The dashboard in a real browser (Debian's Chromium via Playwright) against a real run.

Live: ``cosim run four_way`` in its own process, ``cosim dashboard`` in another,
joined over Zenoh on loopback; the page must load without errors, show vehicles whose
positions change, update its gauges, and show the run's end. Replay: the same page on a
recorded run, paused and seeked from the page. In both, and again after a window resize,
the map's screenshot must have every vehicle of the record's step where the page's
published transform puts it and nothing but background off the road
(``tests/dashboards/picture.py``), and the sparklines must be drawn.
Screenshots go to the test's folder (and to ``$COSIM_SCREENSHOT_DIR`` if set:
``docs/dashboard.png`` is made that way, see docs/dashboards.md).
"""

from __future__ import annotations

import math
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import pytest

from cosim.report.recorder import read_table
from dashboards.model import DEFAULT_LENGTH_M, DEFAULT_WIDTH_M
from tests.dashboards import picture
from tests.dashboards.conftest import PageLog

pytestmark = pytest.mark.slow

COSIM = [sys.executable, "-m", "cosim"]
ROOT = Path(__file__).resolve().parents[2]
LIVE_RUN_S = "300"  # simulated seconds: long enough to watch, short enough for CI
START_S = 90.0  # wall seconds for a process to come up
MOVED_M = 1.0  # a vehicle "moves" if it went at least this far between two looks
LOOK_GAP_SIM_S = 1.0  # simulated seconds at least between the two looks (13.9 m at 50 km/h)
SCREENSHOT_AT_S = 90.0  # simulated time of the live screenshot (traffic has built up)
TRAIL_GAP_MAX_M = 10.0  # trail points: every 0.5 s simulated, at most 16 m/s * 0.5 s apart
MIN_COUNTED_SHARE = 0.5  # of the run's steps the dashboard must have counted (it joins late)
GAUGE_ROUNDING_M = 1e-4  # the frame rounds distances to 4 decimals
WHEEL_PER_DELTA = 0.0015  # the page's zoom: scale * exp(-deltaY * this)
VIEWPORT = {"width": 1400, "height": 850}
RESIZED = {"width": 1100, "height": 700}  # the window after a resize (header wraps)
LIVE_ZOOM_PX_PER_M = 3.0  # the live pictures' scale: a car is 14 x 5 px
MIN_SEEN_LIVE = 4  # vehicles on the map at least, in the live run's pictures (11 at the end)
MIN_SEEN_REPLAY = 2  # ... at the replay's seek target
MIN_OFF_ROAD = 500  # off-road sample points at least, per picture
SEEK_T_S = 29.0  # replay seek target: two vehicles near the junction by then
REPLAY_SPEED = "2"  # slow enough that the page pauses it before its end on a busy machine


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_dashboard(
    args: list[str], wait_s: float = START_S, then: Callable[[], None] | None = None
) -> tuple[subprocess.Popen, str]:
    """Start ``cosim dashboard`` and return it with its URL; ``then`` runs right after the
    dashboard process is started, before its URL is read (e.g. start the run it waits for)."""
    proc = subprocess.Popen(
        [*COSIM, "dashboard", *args, "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        cwd=ROOT,
    )
    if then is not None:
        then()
    end = time.monotonic() + wait_s
    lines = []
    while time.monotonic() < end:
        line = proc.stdout.readline()
        if not line:
            break
        lines.append(line)
        m = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
        if m:
            return proc, m.group(1)
    proc.kill()
    pytest.fail("cosim dashboard did not print its URL:\n" + "".join(lines))


def stop(proc: subprocess.Popen) -> None:
    if proc.poll() is None:
        proc.send_signal(signal.SIGINT)
        try:
            proc.wait(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()


def save(page, tmp_path: Path, name: str) -> Path:
    path = tmp_path / name
    page.screenshot(path=str(path))
    assert path.stat().st_size > 10_000, "the screenshot is (nearly) empty"
    extra = os.environ.get("COSIM_SCREENSHOT_DIR")
    if extra:
        Path(extra).mkdir(parents=True, exist_ok=True)
        shutil.copy(path, Path(extra) / name)
    return path


def positions(page) -> dict[str, tuple[float, float]]:
    return page.evaluate(
        "Object.fromEntries((window.cosimDashboard.last?.vehicles ?? [])"
        ".map(v => [v.id, [v.x, v.y]]))"
    )


def vehicle_table(run_dir: Path) -> dict[str, np.ndarray]:
    cols = ("step", "id", "automated", "x", "y", "psi")
    table = read_table(run_dir, "vehicles").select(list(cols))
    return {c: table[c].to_numpy(zero_copy_only=False) for c in cols}


def assert_drawn_as_recorded(shot, table, net, minimum: int, what: str) -> None:
    """The vehicles of the record's row for the step the page drew are on the map where
    its published transform puts them, and off-road points are background."""
    step = shot.drawn["step"]
    assert step is not None and step == shot.frame["drawn_step"], (what, shot.drawn)
    at = table["step"] == step
    rows = {c: v[at] for c, v in table.items()}
    assert sorted(rows["id"]) == sorted(v["id"] for v in shot.frame["vehicles"]), what
    auto = rows["automated"].astype(bool)  # drawn at the run's size, others at the default
    rows["length"] = np.where(auto, shot.frame["length"], DEFAULT_LENGTH_M)
    rows["width"] = np.where(auto, shot.frame["width"], DEFAULT_WIDTH_M)
    looked, misses = picture.vehicle_misses(shot, rows)
    assert looked >= minimum, f"{what}: {looked} vehicles on the map at step {step}"
    assert not misses, (
        f"{what}, step {step}: {len(misses)} of {looked} vehicles not drawn where the "
        "record has them:\n" + "\n".join(misses)
    )
    n, hits = picture.off_road_hits(shot, net, rows)
    assert n >= MIN_OFF_ROAD, f"{what}: only {n} off-road points to look at"
    assert not hits, f"{what}: {len(hits)} of {n} off-road points not background: {hits[:10]}"


def zoom_to(page, scale: float) -> None:
    """Zoom the map about its centre with the mouse wheel to ``scale`` [CSS px/m]."""
    box = page.locator("#map").bounding_box()
    now = page.evaluate("window.cosimDashboard.drawn.scale")
    page.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    page.mouse.wheel(0, -math.log(scale / now) / WHEEL_PER_DELTA)
    page.wait_for_function(f"window.cosimDashboard.drawn.scale !== {now}", timeout=10_000)


def resize_window(page, size: dict) -> None:
    """Resize, then let two animation frames pass (layout, then the page's reaction)."""
    page.set_viewport_size(size)
    page.evaluate("new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)))")


def assert_sparklines_drawn(page, what: str) -> None:
    cover = picture.spark_coverage(page)
    blank = {k: v for k, v in cover.items() if v < picture.SPARK_MIN_SHARE}
    assert not blank, f"{what}: sparklines blank or cut short (share of width drawn): {cover}"


def test_live_dashboard_follows_a_running_four_way(browser, tmp_path):
    """Live page against a real run, checked against the run's record.

    Fails if the page draws vehicles off their recorded places (tried: vehicles drawn
    3 m north of their pose), if the map or the sparklines are not redrawn after a window
    resize once the run has ended (tried: every bitmap reset on resize and the sparklines
    not redrawn), and on any console error, uncaught exception or failed request.
    """
    port = free_port()
    name = f"dash-{os.getpid()}"
    procs: dict[str, subprocess.Popen] = {}

    def start_run() -> None:
        procs["run"] = subprocess.Popen(
            [*COSIM, "run", "four_way", "--until", LIVE_RUN_S, "--run", name, "--out",
             str(tmp_path / "run"), "--quiet", "-l", f"tcp/127.0.0.1:{port}"],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT,
        )  # fmt: skip

    dash = None
    try:
        # the dashboard first: a quick run can be over before a dashboard started after it
        # has subscribed (the grid's live test failed so in CI)
        dash, url = start_dashboard(["--run", name, "-e", f"tcp/127.0.0.1:{port}"], then=start_run)
        run = procs["run"]
        page = browser.new_page(viewport=VIEWPORT)
        log = PageLog(page)
        page.goto(url)
        page.wait_for_function(
            "window.cosimDashboard.frames >= 3 && window.cosimDashboard.last.vehicles.length > 0",
            timeout=START_S * 1000,
        )
        first = positions(page)  # read with its frame's t and count in one go (no race)
        t1, frames1 = page.evaluate("[window.cosimDashboard.last.t, window.cosimDashboard.frames]")
        page.wait_for_function(  # a gap in simulated time: the run's speed does not matter
            f"window.cosimDashboard.last.t >= {t1} + {LOOK_GAP_SIM_S}", timeout=START_S * 1000
        )
        second, t2 = positions(page), page.evaluate("window.cosimDashboard.last.t")
        both = set(first) & set(second)
        assert t2 > t1, "simulated time on the page did not advance"
        moved = [v for v in both if math.dist(first[v], second[v]) >= MOVED_M]
        assert moved, f"no vehicle moved {MOVED_M} m between two looks ({len(both)} seen twice)"
        assert page.evaluate("window.cosimDashboard.frames") > frames1
        # gauges carry the latest frame's figures
        # read in one evaluate: between two calls a new frame can land (CI: 13 shown, 5 read)
        last, shown = page.evaluate(
            "[window.cosimDashboard.last.gauges,"
            " document.getElementById('below-steps').getAttribute('data-value')]"
        )
        assert shown == str(last["below_steps"])
        assert page.get_attribute("#filter-active", "data-value") != ""
        assert page.locator("#clock").inner_text().startswith("t = ")
        assert re.search(r"\d+ vehicles", page.locator("#counts").inner_text())
        page.wait_for_function(  # a busier picture for the screenshot
            f"window.cosimDashboard.last.t >= {SCREENSHOT_AT_S}", timeout=START_S * 1000
        )
        save(page, tmp_path, "dashboard.png")
        # trails are the sim's samples, not chords between snapshots seconds apart
        gaps = page.evaluate(
            "[...window.cosimDashboard.trails.values()].filter(t => t.length > 1).map(t =>"
            " Math.max(...t.slice(1).map((p, i) => Math.hypot(p[0] - t[i][0], p[1] - t[i][1]))))"
        )
        assert gaps, "no trail on the page"
        assert max(gaps) <= TRAIL_GAP_MAX_M, gaps
        # the run's end reaches the page
        page.wait_for_function(
            "window.cosimDashboard.last && window.cosimDashboard.last.ended !== null",
            timeout=300_000,
        )
        assert page.locator("#status").inner_text().startswith("ended")
        # the map is read when it is still: a frame every 1 / fps s raced each of 20
        # screenshots of the running page (software rendering, load 15 on 2 cores); zoomed
        # out from the junction view to see the vehicles queued on the arms
        zoom_to(page, LIVE_ZOOM_PX_PER_M)
        shots = {"live, ended, zoomed out": picture.capture(page)}
        # no frame comes after the end: whatever a resize clears must be redrawn by the page
        resize_window(page, RESIZED)
        shots["live, ended, zoomed out, resized"] = picture.capture(page)
        save(page, tmp_path, "dashboard-resized.png")
        assert_sparklines_drawn(page, "live, ended, resized")
        assert log.all() == [], log.all()
        final = page.evaluate("window.cosimDashboard.last")
        net = page.evaluate("window.cosimDashboard.meta.net")
        page.close()
        assert run.wait(timeout=120) in (0, 1), run.stdout.read()
        # the spacing gauges counted every step since the dashboard joined: the same
        # figures as the run's own record over those last steps
        steps = read_table(tmp_path / "run", "steps")
        order = np.argsort(steps.column("step").to_numpy())
        minima = steps.column("min_distance").to_numpy()[order]
        counted = final["steps_counted"]
        assert counted >= MIN_COUNTED_SHARE * len(minima), (counted, len(minima))
        tail = minima[-counted:]
        g = final["gauges"]
        assert g["below_steps"] == int((tail < g["d_min"]).sum())
        assert g["min_so_far"] == pytest.approx(float(tail.min()), abs=GAUGE_ROUNDING_M)
        # the pictures against the record
        table = vehicle_table(tmp_path / "run")
        for what, shot in shots.items():
            assert_drawn_as_recorded(shot, table, net, MIN_SEEN_LIVE, what)
    finally:
        if dash is not None:
            stop(dash)
        if "run" in procs:
            stop(procs["run"])


def test_replay_plays_pauses_and_seeks_from_the_page(browser, recorded_run, tmp_path):
    """Replay page: paused and seeked from the page, its map checked against the record,
    before and after a window resize.

    Fails if the map is fitted before the replay bar takes its height and not refitted
    (tried: the page before the ResizeObserver: vehicles 18 px, 2.7 m, off their lanes),
    if vehicles are drawn off their recorded places (tried: 3 m north), if a seek forward
    keeps the trails (found in CI: a straight trail from the pose before the seek to the one
    after it, across the verge beside the one-lane-per-direction arm), if a resize of a
    paused replay leaves the sparklines blank (tried: no redraw on resize), and on any
    console error, uncaught exception or failed request.
    """
    dash, url = start_dashboard(["--replay", str(recorded_run), "--speed", REPLAY_SPEED])
    try:
        page = browser.new_page(viewport=VIEWPORT)
        log = PageLog(page)
        page.goto(url)
        page.wait_for_function(
            "window.cosimDashboard.frames >= 2 && window.cosimDashboard.last.vehicles.length > 0",
            timeout=START_S * 1000,
        )
        assert page.locator("#replaybar").is_visible()
        page.click("#play")  # pause
        page.wait_for_function("window.cosimDashboard.last.replay.playing === false")
        t_pause = page.evaluate("window.cosimDashboard.last.t")
        page.wait_for_timeout(800)
        assert page.evaluate("window.cosimDashboard.last.t") == t_pause, "paused replay moved"
        page.evaluate(
            "(t) => { const s = document.getElementById('seek'); s.value = t;"
            " s.dispatchEvent(new Event('change')); }",
            SEEK_T_S,
        )
        page.wait_for_function(
            f"Math.abs(window.cosimDashboard.drawn.t - {SEEK_T_S}) <= 0.11", timeout=10_000
        )
        save(page, tmp_path, "dashboard-replay.png")
        shots = {"replay": picture.capture(page)}
        resize_window(page, RESIZED)  # paused: no frame comes to redraw what it clears
        shots["replay, resized"] = picture.capture(page)
        save(page, tmp_path, "dashboard-replay-resized.png")
        assert_sparklines_drawn(page, "replay, resized")
        assert log.all() == [], log.all()
        net = page.evaluate("window.cosimDashboard.meta.net")
        page.close()
    finally:
        stop(dash)
    table = vehicle_table(recorded_run)
    for what, shot in shots.items():
        assert_drawn_as_recorded(shot, table, net, MIN_SEEN_REPLAY, what)
