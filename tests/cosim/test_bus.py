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
