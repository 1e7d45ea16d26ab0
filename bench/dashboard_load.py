"""Does a live dashboard slow the run? ``four_way`` alone vs with a dashboard watching.

In one run of this script and interleaved over ``--repeat`` rounds (alone, then
watched, alternating which goes first), run ``cosim run four_way --until S`` as
its own process on a fixed loopback endpoint:

* alone: nothing else on the bus;
* watched: ``cosim dashboard --run NAME -e ENDPOINT`` started first (it waits for
  the run), plus a page client: with ``--browser`` a real headless Chromium on the
  page (Playwright, Debian's /usr/bin/chromium), else an HTTP client reading the
  page's event stream (``/api/stream``) as the page does.

Per run: RTF of the stepping loop (simulated / wall seconds, from the per-step
record) and median wall ms per SUMO step; for the watched runs also how many
snapshots the dashboard drew (one per watch, at most 20 per wall second), how
many steps' spacing it counted (every step of the run should be), and the page
frames received.

    python bench/dashboard_load.py [--seconds 300] [--repeat 3] [--browser] [--json]

With ``--json`` the last line is one JSON object: ``rtf_alone``, ``rtf_watched``
(medians), ``ratio`` (watched / alone, median of the per-round ratios),
``ms_per_step_alone``, ``ms_per_step_watched``, ``snapshots_taken``,
``steps_counted`` and ``page_frames`` (medians).
"""

from __future__ import annotations

import argparse
import json
import re
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.report.recorder import read_table  # noqa: E402

COSIM = [sys.executable, "-m", "cosim"]


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def loop_figures(out: Path, dt: float = 0.1) -> tuple[float, float]:
    """(RTF of the stepping loop, median wall ms per step) from a run's per-step record."""
    wall_ms = read_table(out, "steps")["wall_ms"].to_numpy()
    return len(wall_ms) * dt / (wall_ms.sum() / 1000.0), float(np.median(wall_ms))


class StreamClient(threading.Thread):
    """Reads ``/api/stream`` like the page; keeps the last frame and counts frames."""

    def __init__(self, url: str) -> None:
        super().__init__(daemon=True)
        self.url, self.frames, self.last = url, 0, None

    def run(self) -> None:
        try:
            with urllib.request.urlopen(self.url + "api/stream", timeout=600) as r:
                for line in r:
                    if line.startswith(b"data: "):
                        self.frames += 1
                        self.last = json.loads(line[6:])
                        if self.last.get("ended"):
                            return
        except OSError:
            return


def start_dashboard(name: str, endpoint: str) -> tuple[subprocess.Popen, str]:
    proc = subprocess.Popen(
        [*COSIM, "dashboard", "--run", name, "-e", endpoint, "--port", "0", "--wait", "120"],
        stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, cwd=ROOT,
    )  # fmt: skip
    while True:
        line = proc.stdout.readline()
        if not line:
            raise RuntimeError("cosim dashboard ended before printing its URL")
        m = re.search(r"(http://127\.0\.0\.1:\d+/)", line)
        if m:
            return proc, m.group(1)


def one_run(seconds: float, watched: bool, browser, folder: Path) -> dict:
    port = free_port()
    name = f"bench-{port}"
    endpoint = f"tcp/127.0.0.1:{port}"
    out = folder / f"{'watched' if watched else 'alone'}-{port}"
    run_cmd = [*COSIM, "run", "four_way", "--quiet", "--until", str(seconds), "--run", name,
               "--out", str(out), "-l", endpoint]  # fmt: skip
    result: dict = {}
    if not watched:
        subprocess.run(
            run_cmd, check=False, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
    else:
        # the dashboard waits for the run's scenario queryable; start the run right after
        run = subprocess.Popen(
            run_cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        dash, url = start_dashboard(name, endpoint)
        client, page = StreamClient(url), None
        if browser is not None:
            page = browser.new_page(viewport={"width": 1400, "height": 850})
            page.goto(url)
        client.start()
        run.wait()
        time.sleep(1.0)  # the end message reaches the dashboard
        with urllib.request.urlopen(url + "api/frame", timeout=10) as r:
            frame = json.loads(r.read())
        if page is not None:
            result["page_frames"] = page.evaluate("window.cosimDashboard.frames")
            page.close()
        else:
            result["page_frames"] = client.frames
        result["snapshots_taken"] = frame["received"]
        result["steps_counted"] = frame["steps_counted"]
        dash.terminate()
        dash.wait(timeout=30)
    result["rtf"], result["ms_per_step"] = loop_figures(out)
    return result


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=300.0)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--browser", action="store_true", help="watch with headless Chromium")
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    browser = pw = None
    if args.browser:
        from playwright.sync_api import sync_playwright

        from tests.dashboards.conftest import CHROMIUM, CHROMIUM_ARGS

        pw = sync_playwright().start()
        browser = pw.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
    rows: dict[str, list[dict]] = {"alone": [], "watched": []}
    with tempfile.TemporaryDirectory(prefix="bench_dash_") as tmp:
        for r in range(args.repeat):
            order = (False, True) if r % 2 == 0 else (True, False)
            for watched in order:
                res = one_run(args.seconds, watched, browser, Path(tmp))
                rows["watched" if watched else "alone"].append(res)
                print(f"round {r + 1} {'watched' if watched else 'alone  '}: " + ", ".join(
                    f"{k} {v:.3g}" if isinstance(v, float) else f"{k} {v}"
                    for k, v in res.items()), flush=True)  # fmt: skip
    if browser is not None:
        browser.close()
        pw.stop()
    med = statistics.median
    out = {
        "seconds": args.seconds,
        "repeat": args.repeat,
        "client": "chromium" if args.browser else "event-stream",
        "rtf_alone": med(r["rtf"] for r in rows["alone"]),
        "rtf_watched": med(r["rtf"] for r in rows["watched"]),
        "ratio": med(w["rtf"] / a["rtf"]
                     for w, a in zip(rows["watched"], rows["alone"], strict=True)),
        "ms_per_step_alone": med(r["ms_per_step"] for r in rows["alone"]),
        "ms_per_step_watched": med(r["ms_per_step"] for r in rows["watched"]),
        "snapshots_taken": med(r["snapshots_taken"] for r in rows["watched"]),
        "steps_counted": med(r["steps_counted"] for r in rows["watched"]),
        "page_frames": med(r["page_frames"] for r in rows["watched"]),
    }  # fmt: skip
    print(
        f"\nfour_way {args.seconds:g} s, {args.repeat} rounds, client {out['client']}:\n"
        f"  RTF alone {out['rtf_alone']:.1f}, watched {out['rtf_watched']:.1f}, "
        f"ratio {out['ratio']:.3f}\n"
        f"  ms per SUMO step (median) alone {out['ms_per_step_alone']:.2f}, "
        f"watched {out['ms_per_step_watched']:.2f}\n"
        f"  dashboard drew {out['snapshots_taken']:.0f} snapshots and counted the spacing "
        f"of {out['steps_counted']:.0f} of {args.seconds / 0.1:.0f} steps; "
        f"page frames {out['page_frames']:.0f}"
    )
    if args.json:
        print(json.dumps(out))


if __name__ == "__main__":
    main()
