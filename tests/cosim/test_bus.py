"""The Zenoh wrapper with real sessions on loopback."""

from __future__ import annotations

import socket
import time

import pytest

from cosim.bus.keys import Keys
from cosim.bus.session import Bus, BusConfig
from cosim.errors import BusError

WAIT_S = 5.0  # hard bound on every wait below (wall time)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for(inbox, n: int) -> list:
    got, end = [], time.monotonic() + WAIT_S
    while len(got) < n and time.monotonic() < end:
        item = inbox.get(timeout=0.1)
        if item is not None:
            got.append(item)
    return got


def test_in_process_publish_subscribe_keeps_order() -> None:
    keys = Keys("bus-order")
    with Bus() as bus:
        inbox = bus.subscribe(keys.all_states)
        for i in range(50):
            bus.put(keys.state(f"v{i % 3}"), bytes([i]))
        got = wait_for(inbox, 50)
    assert [p[0] for _, p in got] == list(range(50))
    assert keys.vehicle_of(got[0][0]) == "v0"


def test_two_sessions_over_loopback_and_liveliness() -> None:
    port = free_port()
    keys = Keys("bus-two")
    listen = BusConfig(listen=(f"tcp/127.0.0.1:{port}",))
    connect = BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))
    with Bus(listen) as a, Bus(connect) as b:
        alive = a.watch_liveliness(keys.all_alive)
        inbox = a.subscribe(keys.world)
        token = b.token(keys.alive("fleet-9"))
        events = wait_for(alive, 1)
        assert events and keys.node_of(events[0][0]) == "fleet-9" and events[0][1] is True
        end = time.monotonic() + WAIT_S
        got = []
        while not got and time.monotonic() < end:  # first puts may precede route setup
            b.put(keys.world, b"hello")
            got = wait_for_once(inbox)
        assert got == [(keys.world, b"hello")]
        token.undeclare()
        gone = wait_for(alive, 1)
        assert gone and gone[0][1] is False


def test_a_publisher_knows_whether_anyone_listens() -> None:
    port = free_port()
    keys = Keys("bus-matched")
    listen = BusConfig(listen=(f"tcp/127.0.0.1:{port}",))
    connect = BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))
    with Bus(listen) as a, Bus(connect) as b:
        pub = a.publisher(keys.state("v1"))
        assert not pub.matched
        b.subscribe(keys.all_states)  # another process's dashboard, say
        end = time.monotonic() + WAIT_S
        while not pub.matched and time.monotonic() < end:
            time.sleep(0.01)
        assert pub.matched


def wait_for_once(inbox) -> list:
    item = inbox.get(timeout=0.2)
    return [] if item is None else [item]


def test_bad_configuration_is_a_clear_error(tmp_path) -> None:
    with pytest.raises(BusError, match="mode"):
        BusConfig(mode="broker")
    with pytest.raises(BusError, match="no such Zenoh configuration file"):
        BusConfig(config_file=tmp_path / "missing.json5").to_zenoh()
    bad = tmp_path / "bad.json5"
    bad.write_text("{ this is not json5")
    with pytest.raises(BusError, match="not a valid Zenoh configuration"):
        BusConfig(config_file=bad).to_zenoh()


def test_the_low_latency_transport_opens_with_a_warning_of_its_lost_samples(tmp_path, caplog):
    """bench/zenoh_burst_loss.py (msg20): with transport/unicast/lowlatency, zenoh 1.10.2
    delivered 1-326 of 400 reliable samples of a burst of 30-70 kB puts on loopback, the
    default transport all 400 in each round. The setting stays a user's choice (``-c
    FILE``), named in a warning when a session is configured with it."""
    low = tmp_path / "low.json5"
    low.write_text("{ transport: { unicast: { lowlatency: true, qos: { enabled: false } } } }")
    with caplog.at_level("WARNING", logger="cosim.bus.config"):
        BusConfig().to_zenoh()
        assert not caplog.records
        BusConfig(config_file=low).to_zenoh()
    assert len(caplog.records) == 1
    assert "lost reliable samples" in caplog.records[0].getMessage()
    assert "zenoh_burst_loss.py" in caplog.records[0].getMessage()


def test_interest_follows_subscribers_of_a_wildcard_key() -> None:
    port = free_port()
    keys = Keys("bus-interest")
    listen = BusConfig(listen=(f"tcp/127.0.0.1:{port}",))
    connect = BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))
    with Bus(listen) as a, Bus(connect) as b:
        interest = a.interest(keys.all_states)
        assert not interest.any
        b.subscribe(keys.state("v1"))  # a dashboard watching one vehicle, say
        end = time.monotonic() + WAIT_S
        while not interest.any and time.monotonic() < end:
            time.sleep(0.01)
        assert interest.any


def test_an_inline_bus_delivers_in_process_samples_before_put_returns() -> None:
    port = free_port()
    keys = Keys("bus-inline")
    listen = BusConfig(listen=(f"tcp/127.0.0.1:{port}",))
    connect = BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))
    with Bus(listen, inline=True) as bus, Bus(connect) as other:
        inbox = bus.subscribe(keys.world)
        for i in range(50):
            bus.put(keys.world, bytes([i]))
            assert inbox.get_nowait() == (keys.world, bytes([i]))
        got, end = [], time.monotonic() + WAIT_S  # other processes' samples arrive too
        while not got and time.monotonic() < end:  # first puts may precede route setup
            other.put(keys.world, b"remote")
            got = wait_for_once(inbox)
        assert got == [(keys.world, b"remote")]


TIMEOUT_S = 0.3  # a channel wait's timeout below
LATE_S = 1.0  # a timed-out wait returning later than its timeout by more than this: a defect


def test_a_channel_inbox_waits_in_zenoh_and_wakes_on_samples_timeouts_and_activity() -> None:
    """The distributed nodes' wait (a fleet's world, the sim's done): Zenoh's recv has no
    timeout, so the inbox's timeout, a callback inbox's sample and a liveliness change
    reach it as wake-ups that it drops; samples keep their order; another process's
    sample on the wake-up key without this process's secret is data, not a wake-up."""
    port = free_port()
    keys = Keys("bus-channel")
    listen = BusConfig(listen=(f"tcp/127.0.0.1:{port}",))
    connect = BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))
    with Bus(listen) as a, Bus(connect) as b:
        done = a.subscribe(keys.all_fleet_done, channel=True)
        plans = a.subscribe(keys.all_plans)
        assert type(done).__name__ == "ChannelInbox"
        t0 = time.monotonic()
        assert done.wait(TIMEOUT_S) is False and done.get(TIMEOUT_S) is None
        waited = time.monotonic() - t0
        assert 2 * TIMEOUT_S <= waited < 2 * TIMEOUT_S + LATE_S
        end = time.monotonic() + WAIT_S
        while not done.pending() and time.monotonic() < end:  # the route is set up
            b.put(keys.fleet_done("fleet-1"), b"first")
            done.wait(0.1)
        first = done.get_nowait()
        assert first == (keys.fleet_done("fleet-1"), b"first")
        time.sleep(0.2)
        done.drain()  # the puts of the route's set-up
        for i in range(20):
            b.put(keys.fleet_done(f"fleet-{i % 2}"), bytes([i]))
        got = wait_for(done, 20)
        assert [p[0] for _, p in got] == list(range(20))
        b.put(keys.fleet_done("_wake"), b"")  # not this process's wake-up: a sample
        assert done.get(WAIT_S) == (keys.fleet_done("_wake"), b"")
        # a sample in a callback inbox of the bus wakes the channel's wait, long before
        # its timeout, and leaves nothing in it
        end = time.monotonic() + WAIT_S
        while not plans.pending() and time.monotonic() < end:  # the route is set up
            b.put(keys.plan("v0"), b"plan")
            time.sleep(0.05)
        time.sleep(0.2)
        plans.drain()
        done.drain()
        t0 = time.monotonic()
        b.put(keys.plan("v1"), b"plan")
        assert done.wait(WAIT_S) is False
        assert time.monotonic() - t0 < WAIT_S / 2
        assert wait_for(plans, 1) == [(keys.plan("v1"), b"plan")]
        assert done.drain() == []
        alive = a.watch_liveliness(keys.all_alive)
        token = b.token(keys.alive("fleet-3"))
        assert wait_for(alive, 1) == [(keys.alive("fleet-3"), True)]
        time.sleep(0.2)
        done.drain()  # the wake-up of the token's arrival
        t0 = time.monotonic()
        token.undeclare()  # the token gone: the wait wakes
        assert done.wait(WAIT_S) is False
        assert time.monotonic() - t0 < WAIT_S / 2
        assert alive.drain() == [(keys.alive("fleet-3"), False)]


def test_a_channel_is_not_shared_and_an_inline_bus_keeps_callback_inboxes() -> None:
    keys = Keys("bus-channel-inline")
    with Bus(inline=True) as bus:
        inbox = bus.subscribe(keys.world, channel=True)
        assert type(inbox).__name__ == "Inbox"
        bus.put(keys.world, b"w")
        assert inbox.get_nowait() == (keys.world, b"w")
    with Bus() as bus:
        shared = bus.subscribe(keys.world)
        with pytest.raises(BusError, match="not shared"):
            bus.subscribe(keys.end, shared, channel=True)
