"""A hand-built lane table for the rule's tests (no SUMO): a two-lane eastbound road
``E_0`` (y = 0) and ``E_1`` (y = 3.2 m) from x = 0 to 1000 m into a junction at
x = 1000..1020 (internal ``:J_0``, ``:J_1``) and on as ``X_0``, ``X_1``; a westbound
lane ``W_0`` at y = 6.4 m (opposing); a northbound lane ``S_0`` at x = 1010 m crossing
the junction on ``:J_2`` to ``N_0`` and giving way to the eastbound lanes; a ramp ``R_0``
merging into ``X_0`` over ``:J_3`` (giving way to ``:J_0``)."""

from __future__ import annotations

import numpy as np

from cosim.safety.lanes import LaneRelations
from cosim.safety.responsibility import Track

LANE_WIDTH_M = 3.2
DT_S = 0.1


def network() -> LaneRelations:
    w = LANE_WIDTH_M
    return LaneRelations.build(
        {
            "E_0": ([(0, 0), (1000, 0)], w, False, [":J_0"]),
            "E_1": ([(0, w), (1000, w)], w, False, [":J_1"]),
            ":J_0": ([(1000, 0), (1020, 0)], w, True, ["X_0"]),
            ":J_1": ([(1000, w), (1020, w)], w, True, ["X_1"]),
            "X_0": ([(1020, 0), (1200, 0)], w, False, []),
            "X_1": ([(1020, w), (1200, w)], w, False, []),
            "W_0": ([(1200, 2 * w), (0, 2 * w)], w, False, []),
            "S_0": ([(1010, -200), (1010, -12)], w, False, [":J_2"]),
            ":J_2": ([(1010, -12), (1010, 12)], w, True, ["N_0"]),
            "N_0": ([(1010, 12), (1010, 200)], w, False, []),
            "R_0": ([(900, -30), (1000, -12)], w, False, [":J_3"]),
            ":J_3": ([(1000, -12), (1020, 0)], w, True, ["X_0"]),
        },
        [(":J_2", ":J_0"), (":J_2", ":J_1"), (":J_3", ":J_0")],
    )


def track(t0: float, t1: float, x, y, psi, v, a, lane) -> Track:
    """A track sampled every DT_S from t0 to t1 [s]; each of x, y, psi, v, a, lane is a
    constant or a function of t."""
    t = np.round(np.arange(t0, t1 + DT_S / 2, DT_S), 10)

    def col(f):
        return np.array([f(s) if callable(f) else f for s in t], dtype=float)

    lanes = tuple(lane(s) if callable(lane) else lane for s in t)
    return Track(t, col(x), col(y), col(psi), col(v), col(a), lanes)
