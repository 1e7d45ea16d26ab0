"""The safety envelope: one key per value, handed to the planner, the filter and the departure
guard, and tables that disagree refused at load time."""

from __future__ import annotations

import math
from dataclasses import fields, replace
from pathlib import Path

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cbf._kernel_core import F_BRAKE, F_CONETOL, F_DMIN, F_OFFSET, F_ZFLOOR
from cbf.errors import FilterParameterError
from cbf.params import FilterParams, InputBounds
from cosim.errors import ScenarioError
from cosim.safety.envelope import SOURCE_KEYS, SafetyEnvelope
from cosim.scenario.loader import load_scenario, sideslip_of
from cosim.sumo.departures import DepartureGuard
from planner.parameters import FilterBarrier, PlannerParams
from tests.cosim.test_scenario import SHIPPED, assert_names, copy_scenario, load_error, set_key
from tracker.errors import ParameterError
from tracker.params import InputLimits

LANE_SEPARATION_M = 3.2  # lanes 0 and 1 of one four_way approach, centre to centre
PARALLEL_GAP_TOL_M = 0.01  # planner's parallel-lane offset vs the guard's abreast offset


def test_the_envelope_is_read_from_one_key_each():
    """Every envelope field is the value of its one key in scenario.toml (SOURCE_KEYS), and
    the planner's barrier and the filter's barrier slots are the envelope's, bit for bit.
    Fails if a consumer keeps a copy of its own (the planner's old BARRIER_* constants) or
    the loader reads a value from a second key."""
    for name in SHIPPED:
        s = load_scenario(name)
        e = s.envelope
        assert set(SOURCE_KEYS) == {f.name for f in fields(e)}
        assert (e.d_min, e.margin, e.braking_decel) == (s.cbf.d_min, s.cbf.margin, 4.0)
        assert e.stop_decel == -s.planner.a_min
        assert e.conflict_distance == s.planner.vehicle_width + s.planner.lateral_margin
        # the envelope's set, with the body-heading model of the scenario's vehicle and the
        # filter's crossing row (the backup barrier, the default since bval18: no shipped
        # file sets it)
        assert s.cbf.crossing_barrier == "backup"
        crossing = {
            "crossing": "backup",
            "backup_jerk": s.cbf.backup_jerk,
            "first_decel": -s.cbf.bounds.a_min,
        }
        assert s.planner.barrier == replace(
            e.planner_barrier(), **sideslip_of(s.predictor), **crossing
        )
        v = s.cbf.vector()
        assert v[F_DMIN] == s.planner.barrier.distance == e.barrier_distance
        assert v[F_BRAKE] == s.planner.barrier.braking_decel
        assert v[F_OFFSET] == s.planner.barrier.offset
        assert v[F_ZFLOOR] == s.planner.barrier.distance_floor
        assert v[F_CONETOL] == math.sin(s.planner.barrier.cone_heading_tol)
        assert s.planner.barrier.cone_opposing_tol == s.cbf.cone_opposing_tol


def test_a_margin_override_reaches_the_filter_and_the_planner():
    """`cosim run four_way --set cbf.margin=0.3`: the filter's barrier distance and the
    planner's are both 5.3 m. Fails if the planner keeps the barrier of the file (or of
    its own defaults) while the filter takes the override, the defect this replaces."""
    s = load_scenario("four_way", {"cbf.margin": "0.3"})
    assert s.cbf.vector()[F_DMIN] == s.planner.barrier.distance == 5.0 + 0.3
    assert s.envelope.margin == 0.3


@pytest.mark.parametrize(
    ("key", "value", "attribute", "expected"),
    [
        ("planner.a_min", "-2.5", "brake", 2.5),
        ("planner.standstill_gap", "3.0", "gap", 3.0),
        ("planner.lateral_margin", "4.0", "spacing", 1.8 + 4.0),
        ("planner.vehicle_width", "2.0", "spacing", 2.0 + 3.7),
    ],
)
def test_planner_keys_reach_the_departure_guard(
    tmp_path: Path, key: str, value: str, attribute: str, expected: float
):
    """The departure guard's brake, gap and abreast spacing follow the planner keys they
    are the planner's rules for. Fails if the launcher's guard gets its numbers ad hoc
    (it used d_min + a margin of its own for the spacing)."""
    s = load_scenario("four_way", {key: value})
    guard = DepartureGuard.from_envelope(s.files.routes, tmp_path, s.envelope)
    assert getattr(guard, attribute) == expected


NARROW_CLEARANCE_M = 1.6  # corridor 1.8 + 1.6 = 3.4 m > the 3.2 m lane spacing


@pytest.mark.parametrize("clearance", [None, NARROW_CLEARANCE_M])
def test_the_guard_and_the_planner_agree_on_the_lanes_beside(tmp_path: Path, clearance):
    """The departure guard and the planner decide from the same envelope whether the next
    lane of an approach is beside (no offset: an insertion beside a vehicle there is not
    held, the planner lets them pass each other) or inside the rule's corridor (both keep
    the same longitudinal offset, 4.47 m at 3.2 m across). Shipped: lanes 3.2 m apart are
    beside (corridor 2.3 m). With a lateral clearance of 1.6 m they are not. Fails if the
    two derive the relation or the abreast spacing from different numbers."""
    from cosim.runtime.junctions import scenario_junction
    from planner.routes import parallel_offsets

    overrides = {} if clearance is None else {"safety.lateral_clearance": clearance}
    s = load_scenario("four_way", overrides)
    geometry = scenario_junction(s)
    movement = next(m for m in geometry.movements if m.incoming.id == "E2C_0")
    offsets = parallel_offsets(movement, geometry, s.planner)
    guard = DepartureGuard.from_envelope(s.files.routes, tmp_path, s.envelope)
    width = s.planner.vehicle_width
    beside = guard.corridor(width, width) <= LANE_SEPARATION_M
    assert beside == (clearance is None)
    if beside:
        assert offsets == {}
    else:
        assert offsets["E2C_1"] == pytest.approx(
            guard.abreast(LANE_SEPARATION_M), abs=PARALLEL_GAP_TOL_M
        )


@pytest.mark.parametrize(
    ("overrides", "names"),
    [
        (
            {"cbf.margin": 0.6},
            ("planner.vehicle_width + planner.lateral_margin", "5.5 m", "cbf.d_min + cbf.margin",
             "5.6 m", "overridden: cbf.margin"),
        ),
        (
            {"cbf.d_min": 5.6},
            ("planner.lateral_margin", "5.7 m", "overridden: cbf.d_min"),
        ),
        (
            {"planner.a_min": -4.5},
            ("planner.a_min = -4.5", "cbf.braking_decel", "-4.0", "overridden: planner.a_min"),
        ),
        (
            {"planner.standstill_gap": 0.2},
            ("planner.vehicle_length + planner.standstill_gap", "5 m", "cbf.d_min + cbf.margin",
             "5.1 m", "overridden: planner.standstill_gap"),
        ),
    ],
)  # fmt: skip
def test_inconsistent_overrides_are_refused_naming_the_keys(overrides, names):
    """An override that puts the tables at odds (the filter's barrier wider than the
    planner's conflict areas, the planner braking harder than the barrier budgets, a
    stopped queue inside the barrier) stops the load with a ScenarioError naming the file,
    the keys, the values and what was expected. Fails if the loader builds the run anyway
    (the filter would then brake plans the planner considers safe)."""
    assert_names(load_error("four_way", overrides), "scenario.toml", "safety envelope", *names)


def test_an_inconsistent_file_is_refused_without_an_override_note(tmp_path: Path):
    """The same check on values written in the file. Fails if only overrides are checked."""
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", "planner", "lateral_margin", "3.0")
    message = load_error(folder)
    assert_names(message, str(folder / "scenario.toml"), "planner.lateral_margin", "4.8 m")
    assert "overridden" not in message


def test_the_standalone_defaults_agree():
    """The planner's default barrier is the filter's default set, so the pure packages used
    without a scenario agree. Fails if one package's defaults change alone."""
    envelope = SafetyEnvelope.from_params(FilterParams(), PlannerParams())
    assert envelope.planner_barrier() == FilterBarrier()


def test_the_resolved_scenario_reloads_to_the_same_envelope(tmp_path: Path):
    """The run folder's config.json (resolved()) has no envelope table of its own: the
    envelope is derived again from the same keys. Fails if resolved() writes a derived
    value (a second source) or reloading derives it differently."""
    import json

    s = load_scenario("four_way", {"cbf.margin": 0.3})
    path = tmp_path / "config.json"
    path.write_text(json.dumps(s.resolved()), encoding="utf-8")
    again = load_scenario(path)
    assert "envelope" not in s.resolved()
    assert "barrier" not in s.resolved()["planner"]  # type: ignore[operator]
    assert again.envelope == s.envelope
    assert again.planner.barrier == s.planner.barrier


# --- the input bounds: one table, one validation path ------------------------------------
BOUND = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, 0.5 * math.pi, math.nextafter(0.5 * math.pi, 0.0), -1.0]),
)


def _accepts(cls, error, values) -> bool:
    try:
        cls(**values)
    except error:
        return False
    return True


@settings(max_examples=300, deadline=None)
@given(a_min=BOUND, a_max=BOUND, delta_max=BOUND, delta_rate_max=BOUND, jerk_max=BOUND)
def test_the_two_input_bound_classes_accept_the_same_values(**values):
    """cbf.InputBounds and tracker.InputLimits (two classes because the pure packages may
    not import each other) accept exactly the same five bounds, so the [limits] table means
    the same to the tracker and to the filter. Fails if the rules of one drift (InputBounds
    accepted a steering bound >= pi/2, where the filter's curvature tan(delta) / L flips
    sign)."""
    assert _accepts(InputLimits, ParameterError, values) == _accepts(
        InputBounds, FilterParameterError, values
    )


def test_a_bad_limit_names_the_limits_key():
    """A bound both classes refuse is reported once, against limits.*, before the filter
    is built. Fails if the filter's copy is validated on a path of its own (its message
    named neither the file nor the key)."""
    message = load_error("four_way", {"limits.delta_max": 1.6})
    assert_names(message, "scenario.toml", "override limits.delta_max", "1.6", "pi/2")


def test_load_error_is_a_scenario_error():
    """The envelope check raises the loader's own error (exit code 2 in the CLI)."""
    with pytest.raises(ScenarioError):
        load_scenario("four_way", {"cbf.margin": 0.6})
