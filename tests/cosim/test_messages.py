"""Message codec: round trips, and every kind of bad payload rejected with a named field."""

from __future__ import annotations

import math

import msgspec
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cosim.bus import messages as msg
from cosim.bus.codecs import done_of_states
from cosim.bus.keys import Keys, escape, unescape
from cosim.errors import MessageError


def state(**changes) -> msg.VehicleState:
    fields = dict(
        schema=msg.SCHEMA,
        run="r1",
        step=3,
        t=0.4,
        id="S_N_1.0",
        fleet="fleet-0",
        X=[1.0, 2.0, 0.5, 10.0, 0.1, 0.01],
        U=[0.5, 0.02],
        udot=[0.0, 0.0],
        plan_revision=2,
        reference=[1.0, 2.0],
        error=[0.01, 0.005, -0.008],
        filter=msg.FilterStats(active=3),
        nr_us=4.0,
        qp_us=3.0,
    )
    fields.update(changes)
    return msg.VehicleState(**fields)


def raw(message) -> dict:
    return msgspec.msgpack.decode(msg.encode(message))


def test_state_round_trips() -> None:
    s = state()
    assert msg.decode(msg.VehicleState, msg.encode(s)) == s


@pytest.mark.parametrize(
    ("mutate", "field", "reason"),
    [
        (lambda d: d.update(schema=99), "schema", "schema"),
        (lambda d: d.pop("fleet"), "fleet", "missing_field"),
        (lambda d: d["X"].__setitem__(0, math.nan), "X", "non_finite"),
        (lambda d: d["U"].__setitem__(1, math.inf), "U", "non_finite"),
        (lambda d: d["X"].pop(), "X", "bad_length"),
        (lambda d: d.update(X="abc"), "X", "invalid"),
        (lambda d: d.update(surprise=1), "surprise", "invalid"),
        (lambda d: d.update(step=-1), "step", "invalid"),
    ],
)
def test_bad_fields_are_rejected_by_name(mutate, field, reason) -> None:
    d = raw(state())
    mutate(d)
    with pytest.raises(MessageError, match=field) as exc:
        msg.decode(msg.VehicleState, msgspec.msgpack.encode(d))
    assert msg.reason(exc.value) == reason


def done(*states: msg.VehicleState) -> msg.FleetDone:
    return done_of_states("r1", 3, 0.4, "fleet-0", states)


def test_fleet_done_carries_states_as_binary_rows() -> None:
    """Breaks if a fleet answer does not give back each state's values bit for bit, in
    row order, as one array read from the payload's bytes (no Python float per value)."""
    a, b = state(), state(id="b", X=[3.0, 4.0, -0.5, 9.0, 0.0, 1e308], error=[math.nan] * 3)
    back = msg.decode(msg.FleetDone, msg.encode(done(a, b)))
    assert back == done(a, b)
    assert back.ids == ["S_N_1.0", "b"]
    rows = msg.floats(back.states, msg.DONE_WIDTH)
    col = {name: j for j, name in enumerate(msg.DONE_COLUMNS)}
    assert rows.shape == (2, msg.DONE_WIDTH)
    assert rows[:, col["x"] : col["x"] + 6].tolist() == [a.X, b.X]
    assert rows[:, col["plan_revision"]].tolist() == [2, 2]
    assert rows[:, col["cbf_active"]].tolist() == [3, 3]
    assert math.isnan(rows[1, col["err_pos"]])  # no reference error: allowed
    assert rows[0, col["cbf_barrier"]] == math.inf  # no neighbour: allowed
    assert isinstance(raw(done(a))["states"], bytes)


COL = {name: j for j, name in enumerate(msg.DONE_COLUMNS)}


def with_value(d: dict, row: int, column: str, value: float) -> None:
    rows = msg.floats(d["states"], msg.DONE_WIDTH).copy()
    rows[row, COL[column]] = value
    d["states"] = msg.pack(rows)


@pytest.mark.parametrize(
    ("mutate", "match", "reason"),
    [
        (lambda d: with_value(d, 1, "psi", math.nan), "states: psi of 'b' contains nan",
         "non_finite"),
        (lambda d: with_value(d, 0, "jerk", math.inf), "states: jerk of 'S_N_1.0' contains inf",
         "non_finite"),
        (lambda d: with_value(d, 0, "ref_y", -math.inf), "ref_y .* contains -inf", "non_finite"),
        (lambda d: d.update(states=d["states"][:-8]), "states has 376 bytes: expected 48 float64",
         "bad_length"),
        (lambda d: d.update(ids=["a"]), "states has 384 bytes: expected 24", "bad_length"),
        (lambda d: d.update(states=[0.0] * 48), "states", "invalid"),  # a list
        (lambda d: d.pop("nr_us"), "nr_us", "missing_field"),
    ],
)  # fmt: skip
def test_a_bad_fleet_done_is_rejected_by_name(mutate, match, reason) -> None:
    """Breaks if an answer with a non-finite state or rows of the wrong size or type
    decodes (it would move vehicles), or if the error does not name the field and column,
    or is counted under another reason."""
    d = raw(done(state(), state(id="b")))
    mutate(d)
    with pytest.raises(MessageError, match=match) as exc:
        msg.decode(msg.FleetDone, msgspec.msgpack.encode(d))
    assert msg.reason(exc.value) == reason


def test_an_error_and_an_infinite_barrier_are_allowed() -> None:
    """Breaks if the columns that may be NaN (errors: no reference) or infinite (barrier
    and distance: no neighbour) are rejected."""
    d = raw(done(state(), state(id="b")))
    with_value(d, 0, "err_lat", math.nan)
    with_value(d, 1, "cbf_distance", math.inf)
    back = msg.decode(msg.FleetDone, msgspec.msgpack.encode(d))
    assert back.ids == ["S_N_1.0", "b"]


def test_a_node_of_the_old_schema_is_told_so() -> None:
    """Breaks if a schema-1 message (lists where schema 2 has binary columns) is rejected
    for its first changed field rather than for its schema: a node of another version
    must see at once that the versions differ."""
    old = {
        "schema": 1, "run": "r1", "step": 3, "t": 0.4, "fleet": "fleet-0",
        "states": [raw(state())],
    }  # fmt: skip
    with pytest.raises(MessageError, match=r"schema = 1: expected 2 .*same version") as exc:
        msg.decode(msg.FleetDone, msgspec.msgpack.encode(old))
    assert msg.reason(exc.value) == "schema"
    world = {"schema": 1, "run": "r", "step": 0, "t": 0.1, "ids": ["a"], "automated": [True],
             "controlled": [True], "X": [0.0] * 6, "U": [0.0] * 2, "movement": [""],
             "s": [math.nan]}  # fmt: skip
    with pytest.raises(MessageError, match="schema = 1") as exc:
        msg.decode(msg.World, msgspec.msgpack.encode(world))
    assert msg.reason(exc.value) == "schema"


def test_world_carries_plan_revisions() -> None:
    world = msg.World(
        schema=msg.SCHEMA,
        run="r",
        step=0,
        t=0.1,
        ids=[],
        automated=b"",
        controlled=b"",
        X=b"",
        U=b"",
        movement=[],
        s=b"",
        revisions={"a": 2},
    )
    assert msg.decode(msg.World, msg.encode(world)).revisions == {"a": 2}
    d = raw(world)
    d["revisions"] = {"a": "two"}
    with pytest.raises(MessageError, match="revisions"):
        msg.decode(msg.World, msgspec.msgpack.encode(d))


def test_garbage_and_huge_payloads_are_rejected() -> None:
    with pytest.raises(MessageError) as exc:
        msg.decode(msg.World, b"\xc1\xff garbage")
    assert msg.reason(exc.value) in ("malformed", "invalid")
    with pytest.raises(MessageError, match="exceeds") as exc:
        msg.decode(msg.World, b"\x00" * (msg.MAX_PAYLOAD + 1))
    assert msg.reason(exc.value) == "too_large"


def test_world_rows_must_align() -> None:
    good = dict(
        schema=msg.SCHEMA,
        run="r",
        step=0,
        t=0.1,
        ids=["a", "b"],
        automated=msg.pack([True, False], msg.FLAG),
        controlled=msg.pack([True, False], msg.FLAG),
        X=msg.pack([0.0] * 12),
        U=msg.pack([0.0] * 4),
        movement=["m", ""],
        s=msg.pack([1.0, math.nan]),
    )
    world = msg.World(**good)
    back = msg.decode(msg.World, msg.encode(world))
    assert back.ids == ["a", "b"] and msg.flags(back.automated).tolist() == [True, False]
    assert msg.floats(back.X, msg.N_STATE).shape == (2, 6)
    with pytest.raises(ValueError, match="X has 88 bytes: expected 12 float64 values"):
        msg.World(**{**good, "X": msg.pack([0.0] * 11)})
    with pytest.raises(ValueError, match="s\\[0\\]"):
        msg.World(**{**good, "s": msg.pack([math.nan, math.nan])})
    with pytest.raises(ValueError, match="controlled has 1 bytes: expected 2 flag"):
        msg.World(**{**good, "controlled": b"\x01"})
    with pytest.raises(ValueError, match="automated contains a byte other than 0 and 1"):
        msg.World(**{**good, "automated": b"\x01\x02"})
    with pytest.raises(ValueError, match="U contains nan"):
        msg.World(**{**good, "U": msg.pack([0.0, math.nan, 0.0, 0.0])})


def test_world_carries_lanes_and_sizes_for_the_relation_rule() -> None:
    good = dict(
        schema=msg.SCHEMA,
        run="r",
        step=0,
        t=0.1,
        ids=["a", "b"],
        automated=msg.pack([True, False], msg.FLAG),
        controlled=msg.pack([True, False], msg.FLAG),
        X=msg.pack([0.0] * 12),
        U=msg.pack([0.0] * 4),
        movement=["E_0>X_0", ""],
        s=msg.pack([1.0, math.nan]),
        lane=["E_0", "E_1"],
        size=msg.pack([4.8, 1.8, 4.5, 1.7]),
    )
    back = msg.decode(msg.World, msg.encode(msg.World(**good)))
    assert back.lane == ["E_0", "E_1"]
    assert msg.floats(back.size, 2).tolist() == [[4.8, 1.8], [4.5, 1.7]]
    old = msg.decode(msg.World, msg.encode(msg.World(**{**good, "lane": [], "size": b""})))
    assert old.lane == [] and old.size == b""  # optional: a world without them decodes
    for field, value, reason in (
        ("lane", ["E_0"], "lane has 1 values: expected 2"),
        ("size", msg.pack([4.8, 1.8]), "size has 16 bytes: expected 4 float64"),
        ("size", msg.pack([4.8, 1.8, math.inf, 1.7]), "size contains inf"),
        ("size", msg.pack([4.8, 0.0, 4.5, 1.7]), "expected lengths and widths > 0"),
        ("size", msg.pack([4.8, 1.8, -4.5, 1.7]), "size contains -4.5: expected lengths"),
        ("size", msg.pack([4.8, 1.8, 4.5, -0.0]), "size contains -0.0: expected lengths"),
    ):
        d = raw(msg.World(**good))
        d[field] = value
        with pytest.raises(MessageError, match=reason):
            msg.decode(msg.World, msgspec.msgpack.encode(d))


@settings(max_examples=300, deadline=None)
@given(st.text(min_size=0, max_size=30))
def test_key_escaping_is_reversible_and_gives_one_chunk(text: str) -> None:
    chunk = escape(text)
    assert unescape(chunk) == text
    assert chunk and not set(chunk) & set("/*$?#")


def test_keys_name_vehicles_and_nodes_back() -> None:
    keys = Keys("run/with*odd")
    assert keys.vehicle_of(keys.state("car/7")) == "car/7"
    assert keys.node_of(keys.alive("fleet-1")) == "fleet-1"
    assert keys.fleet_of(keys.fleet_done("fleet/x")) == "fleet/x"
    assert keys.fleet_of(keys.world) is None
    assert keys.vehicle_of("cosim/other/vehicle/x/state") is None


def test_huge_but_finite_values_are_accepted() -> None:
    s = state(X=[1e308, 1e308, 0.5, 10.0, 0.1, 0.01])  # their sum overflows, each is finite
    assert msg.decode(msg.VehicleState, msg.encode(s)) == s


def test_a_non_finite_time_is_counted_as_non_finite() -> None:
    """A header's ``t = nan`` ("expected a finite time") is filed with the other non-finite
    fields, not as ``invalid`` (the fuzzing of the end key found it filed as invalid)."""
    end = msg.RunEnd(schema=msg.SCHEMA, run="r1", step=3, t=0.4, reason="complete")
    d = raw(end)
    d["t"] = math.nan
    with pytest.raises(MessageError, match="finite time") as exc:
        msg.decode(msg.RunEnd, msgspec.msgpack.encode(d))
    assert msg.reason(exc.value) == "non_finite"
