"""Parameter validation: bad values raise at construction, naming field and value."""

from __future__ import annotations

from types import SimpleNamespace

import pytest

from cbf import CbfError, FilterParameterError, FilterParams, InputBounds


@pytest.mark.parametrize(
    ("kwargs", "field", "value"),
    [
        ({"d_min": 0.0}, "d_min", "0.0"),
        ({"d_min": -5.0}, "d_min", "-5.0"),
        ({"sensing_radius": -1.0}, "sensing_radius", "-1.0"),
        ({"sensing_radius": float("nan")}, "sensing_radius", "nan"),
        ({"max_neighbours": 0}, "max_neighbours", "0"),
        ({"max_neighbours": 2.5}, "max_neighbours", "2.5"),
        ({"shared_responsibility": 1.5}, "shared_responsibility", "1.5"),
        ({"responsibility": "selfish"}, "responsibility", "'selfish'"),
        ({"braking_decel": 7.0}, "braking_decel", "7.0"),
        ({"margin": -0.1}, "margin", "-0.1"),
        ({"sensing_radius": 30.0}, "sensing_radius", "30.0"),  # < braking reach
        ({"kappa2": 0.0}, "kappa2", "0.0"),
        ({"bounds": (1, 2)}, "bounds", "(1, 2)"),
        ({"standstill_speed": -0.1}, "standstill_speed", "-0.1"),
    ],
)
def test_filter_params_reject_bad_values(kwargs, field, value):
    with pytest.raises(FilterParameterError) as err:
        FilterParams(**kwargs)
    assert f"FilterParams.{field} = {value}" in str(err.value)
    assert isinstance(err.value, ValueError) and isinstance(err.value, CbfError)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"a_min": 1.0}, "a_min"),  # inverted: a_min above zero (and above... a_max)
        ({"a_min": 4.0, "a_max": 3.0}, "a_min"),
        ({"a_max": -1.0}, "a_max"),
        ({"delta_max": -0.5}, "delta_max"),
        ({"delta_rate_max": 0.0}, "delta_rate_max"),
        ({"jerk_max": float("inf")}, "jerk_max"),
    ],
)
def test_input_bounds_reject_bad_values(kwargs, field):
    with pytest.raises(FilterParameterError, match=f"InputBounds.{field} = "):
        InputBounds(**kwargs)


def test_bounds_copied_from_the_trackers_limits_without_importing_it():
    from tracker.params import InputLimits

    b = InputBounds.from_limits(InputLimits(a_min=-5.0))
    assert b == InputBounds(a_min=-5.0)
    with pytest.raises(FilterParameterError, match="missing attribute"):
        InputBounds.from_limits(SimpleNamespace(a_min=-1.0))


def test_params_are_frozen_and_pack_their_vector():
    p = FilterParams()
    with pytest.raises(AttributeError):
        p.d_min = 3.0  # type: ignore[misc]
    assert p.vector()[0] == pytest.approx(p.d_min + p.margin)
    assert p.n_rows == p.max_neighbours + 4
