"""Row identities and the neighbour mask: a vehicle passed twice never constrains itself."""

from __future__ import annotations

import numpy as np
import pytest

from cbf import FilterParams, FilterStatus, SafetyFilter

EQUAL_TOL = 1e-12  # same rows must give the same output to roundoff [m/s^3, rad/s]


def scene():
    """Ego heading east at 10 m/s, a stopped car 25 m ahead, a third car far away."""
    X = np.array(
        [
            [0.0, 0.0, 0.0, 10.0, 0.0, 0.0],
            [25.0, 0.0, 0.0, 0.0, 0.0, 0.0],
            [0.0, 200.0, 0.0, 5.0, 0.0, 0.0],
        ]
    )
    U = np.zeros((3, 2))
    Phi = np.zeros((3, 2))
    Phi[0] = (2.0, 0.0)  # the ego wants to accelerate towards the stopped car
    return X, U, Phi


@pytest.mark.parametrize("backend", ["fast", "reference"])
def test_a_copy_with_the_same_identity_is_not_a_neighbour(backend) -> None:
    X, U, Phi = scene()
    f = SafetyFilter(FilterParams(), backend=backend)
    plain = f.filter(X, U, Phi, controlled=[0])
    assert plain.status[0] == FilterStatus.ACTIVE  # the stopped car constrains the ego
    # the ego again, slightly displaced (a stale copy), with the ego's identity
    X2 = np.vstack([X, X[0] + [1.0, 0.0, 0, 0, 0, 0]])
    U2, Phi2 = np.vstack([U, U[0]]), np.vstack([Phi, Phi[0]])
    copy = f.filter(X2, U2, Phi2, controlled=[0], identity=[0, 1, 2, 0])
    assert np.max(np.abs(copy.udot - plain.udot)) <= EQUAL_TOL
    # without the identity the copy 1 m ahead is a neighbour inside d_min
    seen = f.filter(X2, U2, Phi2, controlled=[0])
    assert 3 in seen.neighbours[0]


def test_rows_masked_out_constrain_nobody() -> None:
    X, U, Phi = scene()
    f = SafetyFilter(FilterParams())
    masked = f.filter(X, U, Phi, controlled=[0], neighbour=[True, False, True])
    assert masked.status[0] == FilterStatus.INACTIVE
    assert np.array_equal(masked.udot[0], Phi[0])


def test_identity_and_mask_shapes_are_checked() -> None:
    X, U, Phi = scene()
    f = SafetyFilter(FilterParams())
    with pytest.raises(ValueError, match="identity has shape"):
        f.filter(X, U, Phi, identity=[0, 1])
    with pytest.raises(ValueError, match="neighbour has shape"):
        f.filter(X, U, Phi, neighbour=[True])
