"""The dashboard's web server and replay source, over real HTTP on loopback."""

from __future__ import annotations

import json
import threading
import time
import urllib.error
import urllib.request

import numpy as np
import pytest

from cosim.cli.main import main
from cosim.report.recorder import read_table
from dashboards.model import Board
from dashboards.replay import NotARunFolderError, ReplaySource
from dashboards.server import DashboardServer

POS_TOL_M = 1e-3  # the page gets positions rounded to mm
HTTP_TIMEOUT_S = 10.0
SLOW_FEED_S = 0.005  # per re-fed step of a seek: a window to make frames in


def get(url: str):
    with urllib.request.urlopen(url, timeout=HTTP_TIMEOUT_S) as r:
        return r.status, r.headers.get("Content-Type"), r.read()


def post(url: str, body) -> tuple[int, dict]:
    data = json.dumps(body).encode()
    req = urllib.request.Request(url, data=data, headers={"Content-Type": "application/json"})
    try:
        with urllib.request.urlopen(req, timeout=HTTP_TIMEOUT_S) as r:
            return r.status, json.loads(r.read())
    except urllib.error.HTTPError as exc:
        return exc.code, json.loads(exc.read())


@pytest.fixture
def served(recorded_run):
    board = Board(mode="replay", run="rec")
    replay = ReplaySource(recorded_run, board, speed=1.0)
    replay.playing = False
    meta = {"run": "rec", "mode": "replay", "net": {"lanes": []}, "d_min": 5.0}
    server = DashboardServer(("127.0.0.1", 0), board, meta, replay=replay)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield server, replay, board
    server.shutdown()
    server.server_close()


def test_replay_feeds_the_recorded_positions(recorded_run):
    board = Board(mode="replay")
    replay = ReplaySource(recorded_run, board)
    table = read_table(recorded_run, "vehicles")
    steps = table["step"].to_numpy()
    k = len(replay.steps) // 2
    replay.control("seek", t=float(replay.times[k]))
    frame = board.frame()
    step = int(replay.steps[k])
    assert frame["step"] == step
    rows = steps == step
    ids = table["id"].to_numpy(zero_copy_only=False)[rows]
    xs = table["x"].to_numpy()[rows]
    got = {v["id"]: v["x"] for v in frame["vehicles"]}
    assert set(got) == set(ids)
    assert max(abs(got[i] - x) for i, x in zip(ids, xs, strict=True)) <= POS_TOL_M
    # the minimum spacing the board shows is the recorder's own figure of that step
    st = read_table(recorded_run, "steps")
    rec_min = st["min_distance"].to_numpy()[st["step"].to_numpy() == step][0]
    if np.isfinite(rec_min):
        assert frame["gauges"]["min_distance"] == pytest.approx(rec_min, abs=POS_TOL_M)
    else:
        assert frame["gauges"]["min_distance"] is None


def test_not_a_run_folder_is_named(tmp_path):
    with pytest.raises(NotARunFolderError, match="not a run folder"):
        ReplaySource(tmp_path, Board())


def test_pages_api_and_control(served):
    server, replay, _ = served
    url = server.url
    status, ctype, body = get(url)
    assert status == 200 and ctype.startswith("text/html") and b"dashboard.js" in body
    for path in ("dashboard.js", "dashboard.css"):
        assert get(url + path)[0] == 200
    assert json.loads(get(url + "api/meta")[2])["mode"] == "replay"
    t_mid = (replay.t_start + replay.t_end) / 2
    status, st = post(url + "api/control", {"action": "seek", "t": t_mid})
    assert status == 200 and st["playing"] is False
    frame = json.loads(get(url + "api/frame")[2])
    assert frame["t"] == pytest.approx(t_mid, abs=0.1) and frame["vehicles"]
    assert json.loads(get(url + "api/paths")[2])["paths"]
    status, st = post(url + "api/control", {"action": "play", "speed": 4})
    assert status == 200 and st["playing"] is True and st["speed"] == 4.0


@pytest.mark.parametrize(
    ("body", "needle"),
    [
        ({"action": "fly"}, "expected play, pause, seek or speed"),
        ({"action": "seek"}, "seek needs a finite t"),
        ({"action": "play", "speed": -1}, "expected a positive number"),
        ({"action": "seek", "t": "soon"}, "could not convert"),
        ([1, 2], "expected a JSON object"),
    ],
)
def test_bad_control_is_refused_with_a_reason_and_changes_nothing(served, body, needle):
    server, replay, board = served
    before = board.frame()["step"], replay.speed, replay.playing
    status, reply = post(server.url + "api/control", body)
    assert status == 400 and needle in reply["error"]
    assert (board.frame()["step"], replay.speed, replay.playing) == before


def test_unknown_page_is_404_and_live_mode_refuses_control():
    server = DashboardServer(("127.0.0.1", 0), Board(), {"run": "x", "mode": "live"})
    threading.Thread(target=server.serve_forever, daemon=True).start()
    try:
        with pytest.raises(urllib.error.HTTPError) as err:
            get(server.url + "nothing-here")
        assert err.value.code == 404
        status, reply = post(server.url + "api/control", {"action": "pause"})
        assert status == 409 and "--replay" in reply["error"]
    finally:
        server.shutdown()
        server.server_close()


@pytest.mark.parametrize(
    ("argv", "needle"),
    [
        (["--replay", "/nonexistent/run"], "not a run folder"),
        (["--run", "nobody-runs-this", "--wait", "0.5"], "no run 'nobody-runs-this'"),
        (["--replay", ".", "--port", "70000"], "--port 70000"),
        (["--replay", ".", "--speed", "0"], "--speed 0"),
        (["--run", "r", "--speed", "5"], "--speed is for --replay"),
    ],
)
def test_cli_bad_input_exits_2_naming_it(argv, needle, capsys):
    assert main(["dashboard", *argv]) == 2
    assert needle in capsys.readouterr().err


def test_cli_port_in_use_is_named(recorded_run, capsys):
    import socket

    with socket.socket() as taken:
        taken.bind(("127.0.0.1", 0))
        taken.listen()
        port = taken.getsockname()[1]
        argv = ["dashboard", "--replay", str(recorded_run), "--port", str(port), "--for", "1"]
        assert main(argv) == 2
    assert f"127.0.0.1:{port} is in use" in capsys.readouterr().err


def test_replay_is_labelled_with_the_runs_name(recorded_run):
    from cosim.cli.dashboard import _open, _validate
    from cosim.cli.main import build_parser

    manifest = json.loads((recorded_run / "manifest.json").read_text())
    args = build_parser().parse_args(["dashboard", "--replay", str(recorded_run), "--port", "0"])
    _validate(args)
    board, _, server = _open(args, None)
    try:
        assert board.run == manifest["run"] != recorded_run.name
        assert json.loads(server.meta_bytes)["run"] == manifest["run"]
    finally:
        server.server_close()


def test_a_frame_is_never_made_in_the_middle_of_a_seek(recorded_run):
    """Regression (CI, 2026-12-21): the page clears its trails when the replay's seek count
    changes. The server took the board's frame and the replay's status apart, so a frame
    made while a seek re-fed its window carried the new count with the poses of the
    window's first steps, and the next frame's poses were joined to them by trails 20 s
    long across the verge. A frame is now made between two steps of a seek."""
    board = Board(mode="replay")
    replay = ReplaySource(recorded_run, board)
    replay.playing = False
    feed = replay.feed
    fed = []

    def slow_feed(index: int) -> None:
        feed(index)
        fed.append(index)
        time.sleep(SLOW_FEED_S)

    replay.feed = slow_feed
    target = len(replay.steps) - 1
    seeking = threading.Thread(target=replay.control, args=("seek",), kwargs={"t": 1e9})
    frames = []
    seeking.start()
    while seeking.is_alive():
        frames.append(replay.frame(board.frame))
    seeking.join()
    frames.append(replay.frame(board.frame))
    after = [f for f in frames if f["replay"]["seeks"] == 1]
    assert after, "no frame after the seek"
    assert {f["step"] for f in after} == {int(replay.steps[target])}
    assert len(fed) > 1  # the seek re-fed a window of steps: frames were asked meanwhile
