"""The fleet node's answer built from the step's columns (:func:`cosim.runtime.fleet_node.
done_message`, one binary column per field) is the answer of one
:func:`cosim.runtime.fleet_node.state_message` per :class:`VehicleStep`
(:func:`cosim.bus.codecs.done_of_states`), byte for byte, and so are the per-vehicle
messages of :func:`cosim.runtime.fleet_node.state_messages`,
and :meth:`Fleet.step_columns` and :meth:`Fleet.step` agree row for row (but for the wall
times ``nr_us``, ``qp_us``); :func:`cosim.runtime.fleet_node.done_payload` (plain dicts,
no message struct per vehicle) is the same bytes."""

from __future__ import annotations

import numpy as np

from cosim.bus import messages as msg
from cosim.bus.codecs import done_of_states
from cosim.control.fleet import Fleet, StepColumns, Vehicle, extrapolate
from cosim.runtime.fleet_node import done_message, done_payload, state_message, state_messages
from tests.cosim.test_fleet_speedpath import (
    DT_SUMO_S,
    STEPS,
    make_fleet,
    scene,
    snapshot,
    start_state,
)


def test_done_message_from_columns_equals_one_state_message_per_vehicle() -> None:
    plans, human = scene()
    twin: Fleet = make_fleet()  # the same scene through Fleet.step
    fleet = make_fleet()
    for vid, trajectory in plans.items():
        for f in (fleet, twin):
            f.add(Vehicle(vid, start_state(trajectory), np.zeros(2), np.zeros(2), trajectory, 0))
    states = {vid: (start_state(tr), np.zeros(2)) for vid, tr in plans.items()} | dict(human)
    active = 0
    for k in range(STEPS):
        t = k * DT_SUMO_S
        world = snapshot(states, set(plans))
        cols = fleet.step_columns(t, world)
        records = twin.step(t, world)
        assert isinstance(cols, StepColumns)
        assert list(cols.ids) == [s.id for s in records]
        by_columns = msg.encode(done_message("run", k, t + DT_SUMO_S, "f", cols))
        singles = [state_message("run", k, t + DT_SUMO_S, "f", s) for s in cols.records()]
        assert state_messages("run", k, t + DT_SUMO_S, "f", cols) == singles, k
        one_by_one = msg.encode(done_of_states("run", k, t + DT_SUMO_S, "f", singles))
        assert by_columns == one_by_one, k
        assert done_payload("run", k, t + DT_SUMO_S, "f", cols) == by_columns, k
        for a, b in zip(cols.records(), records, strict=True):  # all but the wall times
            assert (a.id, a.revision) == (b.id, b.revision)
            for field in ("X", "U", "udot", "reference", "error"):
                assert np.array_equal(getattr(a, field), getattr(b, field)), (k, a.id, field)
            assert a[7:15] == b[7:15], (k, a.id)
        active += sum(s.active for s in records)
        out = {s.id: s for s in records}
        states = {vid: (s.X, s.U) for vid, s in out.items()} | {
            vid: (extrapolate(X[None], U[None], DT_SUMO_S)[0], U)
            for vid, (X, U) in states.items()
            if vid not in out
        }
    assert active > 0  # the filter acted: its tallies are in the messages compared


def test_an_empty_fleet_answers_with_no_states() -> None:
    cols = make_fleet().step_columns(0.0, snapshot({}, set()))
    assert cols.ids == ()
    assert cols.records() == []
    assert done_message("run", 0, 0.1, "f", cols).ids == []
    assert state_messages("run", 0, 0.1, "f", cols) == []
    empty = msg.encode(done_message("run", 0, 0.1, "f", cols))
    assert done_payload("run", 0, 0.1, "f", cols) == empty
