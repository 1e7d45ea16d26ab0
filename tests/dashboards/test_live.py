"""LiveSource with real Zenoh sessions on loopback: what a run publishes reaches the board."""

from __future__ import annotations

import json
import socket
import time

import numpy as np
import pytest

from cosim.bus import messages as msg
from cosim.bus.codecs import done_of_states
from cosim.bus.keys import Keys
from cosim.bus.session import Bus, BusConfig
from cosim.runtime.watch import TRAIL_EVERY_STEPS, WatchFeed
from dashboards.live import SIM_GONE, LiveSource, RunNotFoundError, fetch_config
from dashboards.model import Board

WAIT_S = 10.0  # hard bound on every wait below (wall time)
SIM_GONE_WITHIN_S = 5.0  # the sim's token gone -> the board ended (wall time)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def header(run: str, step: int) -> dict:
    return dict(schema=msg.SCHEMA, run=run, step=step, t=round(step * 0.1, 3))


def world(run: str, step: int, xs: list[float]) -> msg.World:
    n = len(xs)
    X = []
    for x in xs:
        X += [x, 0.0, 0.0, 10.0, 0.0, 0.0]
    return msg.World(
        **header(run, step),
        ids=[f"v{i}" for i in range(n)],
        automated=msg.pack([True] * n, msg.FLAG),
        controlled=msg.pack([True] * n, msg.FLAG),
        X=msg.pack(X),
        U=msg.pack([0.0, 0.0] * n),
        movement=["E_W_1"] * n,
        s=msg.pack([0.0] * n),
    )


def state(run: str, step: int, vid: str, err: float, active: int) -> msg.VehicleState:
    return msg.VehicleState(
        **header(run, step),
        id=vid,
        fleet="fleet-1",
        X=[0.0, 0.0, 0.0, 10.0, 0.0, 0.0],
        U=[0.0, 0.0],
        udot=[0.0, 0.0],
        plan_revision=1,
        reference=[0.1, 0.2],
        error=[err, err / 2, err / 3],
        filter=msg.FilterStats(active=active),
        nr_us=3.0,
        qp_us=2.0,
    )


def plan(run: str, vid: str, revision: int) -> msg.Plan:
    # a straight 10 m segment along +x: x = s, y = 0
    return msg.Plan(
        **header(run, 0),
        id=vid,
        revision=revision,
        status="scheduled",
        arrival_time=5.0,
        path_breaks=[0.0, 10.0],
        path_coefficients=[0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
        profile_breaks=[0.0, 1.0],
        profile_coefficients=[0.0, 0.0, 10.0, 0.0],
    )


def wait_until(cond, what: str) -> None:
    end = time.monotonic() + WAIT_S
    while time.monotonic() < end:
        if cond():
            return
        time.sleep(0.02)
    pytest.fail(f"timed out after {WAIT_S} s waiting for {what}")


def seen_by_the_sim(sim: Bus, *keys: str) -> None:
    """Wait until the sim's session knows a subscriber of each of ``keys``: a put on a key
    whose subscriber it does not know yet reaches nobody. Waiting for the watch's
    subscriber (the feed's interest) alone once let the end be put before its subscriber,
    declared after the watch's, reached the sim (a CI machine under load; 4 of 40 loops
    beside two CPU hogs)."""
    interests = [sim.interest(k) for k in keys]
    wait_until(lambda: all(i.any for i in interests), f"the sim to see subscribers of {keys}")


@pytest.fixture
def buses():
    port = free_port()
    with (
        Bus(BusConfig(listen=(f"tcp/127.0.0.1:{port}",))) as dash,
        Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))) as sim,
    ):
        yield dash, sim


def done_of(run: str, step: int, errors: list[float], active: list[int]) -> bytes:
    states = [
        state(run, step, f"v{i}", e, a) for i, (e, a) in enumerate(zip(errors, active, strict=True))
    ]
    return msg.encode(done_of_states(run, step, round(step * 0.1, 3), "fleet-1", states))


def sim_step(feed: WatchFeed, run: str, k: int, xs: list[float], done: bytes | None) -> None:
    """What the sim does with the feed in step k: world out, fleet answer in, spacing."""
    feed.world(k, round(k * 0.1, 3), msg.encode(world(run, k, xs)))
    if done is not None:
        feed.done("fleet-1", done)
    feed.spacing(k, round(k * 0.1, 3), abs(xs[1] - xs[0]), "v0|v1")


def test_nobody_subscribed_nothing_is_published_or_kept(buses):
    _, sim = buses
    keys = Keys("live-0")
    feed = WatchFeed(sim, keys, period=0.0)
    for k in range(20):
        sim_step(feed, keys.run, k, [0.0, 30.0], done_of(keys.run, k, [0.0, 0.0], [0, 0]))
    feed.flush()
    assert feed.published == 0 and not feed._trace_t and not feed._done


def test_every_steps_spacing_reaches_the_board_through_a_few_watches(buses):
    """A long watch period: few snapshots drawn, yet every step below d_min counted."""
    dash, sim = buses
    keys, other = Keys("live-1"), Keys("someone-else")
    board = Board(run=keys.run, d_min=5.0)
    sim.token(keys.alive("sim"))
    source = LiveSource(dash, keys, board).start()
    feed = WatchFeed(sim, keys, period=3600.0)  # one watch when due, then only the flush
    try:
        wait_until(lambda: feed.interest.any, "the sim to see the dashboard's subscriber")
        seen_by_the_sim(sim, keys.all_plans, keys.end)  # the keys put on besides the watch
        gaps = [30.0 - k for k in range(30)]  # 30 .. 1 m: the last 25 steps are below 5 m
        gaps[12] = 4.0  # and one early dip
        for k, gap in enumerate(gaps):
            sim_step(feed, keys.run, k, [0.0, gap], done_of(keys.run, k, [0.02, 0.06], [0, 4]))
        sim.put(keys.plan("v1"), msg.encode(plan(keys.run, "v1", 1)))
        sim.put(keys.watch, b"\x00not msgpack")  # garbage
        bad = msg.Watch(**header(keys.run, 40), world=msg.encode(world(other.run, 40, [0.0, 0.5])))
        sim.put(keys.watch, msg.encode(bad))  # a world of another run inside: rejected whole
        sim.put(other.watch, msg.encode(bad))  # another run's key: not even received
        feed.flush()
        sim.put(keys.end, msg.encode(msg.RunEnd(**header(keys.run, 29), reason="complete")))
        wait_until(lambda: board.ended == "complete", "the end of the run")
    finally:
        source.stop()
    f = board.frame()
    g = f["gauges"]
    assert feed.published == 2 and f["received"] == 2
    assert f["step"] == 29 and f["ended"] == "complete"
    # the last watch carries the states of its snapshot (step 28's answers), not the
    # answers of the last step (poses after it, of a snapshot never taken)
    assert {tr.step for tr in board.tracked.values()} == {29}
    assert f["steps_counted"] == len(gaps)
    assert g["below_steps"] == sum(1 for d in gaps if d < 5.0)
    assert g["min_so_far"] == pytest.approx(1.0) and g["min_so_far_at"]["pair"] == ["v0", "v1"]
    assert g["min_distance"] == pytest.approx(1.0)
    assert g["error_max"] == pytest.approx(0.06) and g["filter_active"] == pytest.approx(0.5)
    assert f["rejected"] == 2
    hist = f["history"]  # 0.5 s bins of the steps, not of the two snapshots
    assert len(hist) == 6 and hist[2]["min_distance"] == pytest.approx(4.0)
    pts = np.asarray(board.path_data()["paths"]["v1"]["points"])
    assert np.allclose(pts[:, 0], np.linspace(0.0, 10.0, len(pts))) and np.allclose(pts[:, 1], 0)


def test_the_drawn_snapshot_carries_the_states_of_its_step(buses):
    """Each watch holds snapshot k and the fleet's answer of step k-1 (poses of k)."""
    dash, sim = buses
    keys = Keys("live-3")
    board = Board(run=keys.run)
    sim.token(keys.alive("sim"))
    source = LiveSource(dash, keys, board).start()
    feed = WatchFeed(sim, keys, period=0.0)
    try:
        wait_until(lambda: feed.interest.any, "the sim to see the dashboard's subscriber")
        for k in range(5):
            sim_step(feed, keys.run, k, [0.0, 30.0], done_of(keys.run, k, [0.01, 0.01], [0, 0]))
        wait_until(lambda: board.frame()["step"] == 4, "the fifth watch")
    finally:
        source.stop()
    f = board.frame()
    assert f["drawn_step"] == 4 and all("ref" in v for v in f["vehicles"])


def test_fetch_config_reads_the_sims_scenario_and_names_a_missing_run(buses):
    dash, sim = buses
    keys = Keys("live-2")
    sim.serve(keys.scenario, json.dumps({"name": "four_way", "cbf": {"d_min": 5.0}}).encode())
    assert fetch_config(dash, keys, wait_s=WAIT_S)["name"] == "four_way"
    with pytest.raises(RunNotFoundError, match=r"no run 'nobody' answered.*--run nobody"):
        fetch_config(dash, Keys("nobody"), wait_s=0.5)


def test_trail_samples_reach_the_page_between_watches(buses):
    """Trail samples every TRAIL_EVERY_STEPS steps travel in the watches; a page's stream
    asks for the points after the last one it got."""
    dash, sim = buses
    keys = Keys("live-4")
    board = Board(run=keys.run)
    sim.token(keys.alive("sim"))
    source = LiveSource(dash, keys, board).start()
    feed = WatchFeed(sim, keys, period=3600.0)  # the first watch, then only the flush
    steps = 2 * TRAIL_EVERY_STEPS + 1  # samples at steps 0, E and 2E
    try:
        wait_until(lambda: feed.interest.any, "the sim to see the dashboard's subscriber")
        for k in range(steps):
            xs = [float(k), 30.0 + k]
            X = np.zeros((2, 6))
            X[:, 0] = xs
            feed.trail(k, ["v0", "v1"], X, [True, True])
            sim_step(feed, keys.run, k, xs, None)
        feed.flush()
        wait_until(lambda: board.trail_seq == 6, "six trail points")
    finally:
        source.stop()
    points = board.frame(trail_since=-1)["trail"]
    sample_steps = [0, TRAIL_EVERY_STEPS, 2 * TRAIL_EVERY_STEPS]
    assert points == [
        [v, float(k) + (30.0 if v == "v1" else 0.0), 0.0]
        for k in sample_steps
        for v in ("v0", "v1")
    ]
    later = board.frame(trail_since=3)
    assert later["trail"] == points[4:] and later["trail_seq"] == 5


def test_a_dashboard_that_missed_the_end_shows_the_run_ended_when_the_sim_leaves(buses):
    """The end put before the sim knew the dashboard's subscriber (a dashboard started as
    the run ends) reaches nobody; before the board followed the sim's token, the page said
    "live" from then on. The sim's token going ends the board, a token back takes it back."""
    dash, sim = buses
    keys = Keys("live-5")
    board = Board(run=keys.run)
    token = sim.token(keys.alive("sim"))
    wait_until(lambda: dash.alive(keys.alive("sim")), "the dashboard's session to see the sim")
    sim.put(keys.end, msg.encode(msg.RunEnd(**header(keys.run, 9), reason="complete")))  # lost
    source = LiveSource(dash, keys, board).start()
    try:
        seen_by_the_sim(sim, keys.end)
        time.sleep(0.2)  # several loops of the source: the token is there, nothing ends
        assert board.ended is None
        token.undeclare()  # the run's session closes
        gone = time.monotonic() + SIM_GONE_WITHIN_S
        while board.ended is None and time.monotonic() < gone:
            time.sleep(0.02)
        assert board.ended == SIM_GONE
        back = sim.token(keys.alive("sim"))  # a sim of that name after all
        wait_until(lambda: board.ended is None, "the board to take the end back")
        back.undeclare()
        wait_until(lambda: board.ended == SIM_GONE, "the board to end again")
    finally:
        source.stop()


def test_a_dashboard_of_a_run_already_gone_says_so_and_a_real_end_wins(buses):
    """No sim token when the source starts: ended at once; a RunEnd that arrives (the sim's
    token was late, say) replaces the guess with the run's own reason."""
    dash, sim = buses
    keys = Keys("live-6")
    board = Board(run=keys.run)
    source = LiveSource(dash, keys, board).start()
    try:
        gone = time.monotonic() + SIM_GONE_WITHIN_S
        while board.ended is None and time.monotonic() < gone:
            time.sleep(0.02)
        assert board.ended == SIM_GONE
        seen_by_the_sim(sim, keys.end)
        sim.put(keys.end, msg.encode(msg.RunEnd(**header(keys.run, 9), reason="complete")))
        wait_until(lambda: board.ended == "complete", "the run's own end")
        token = sim.token(keys.alive("sim"))
        token.undeclare()  # the token's coming and going after the end change nothing
        time.sleep(0.2)
        assert board.ended == "complete"
    finally:
        source.stop()
