"""Codecs between bus messages and domain objects (plans and trajectories)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cosim.bus import messages as msg
from planner import Plan

# One vehicle's state as the sim keeps it, one float64 row (the vehicle table's names):
# what its fleet's FleetDone said of it after step ``step``.
STATE_COLUMNS = (
    "x", "y", "psi", "vx", "vy", "omega", "a", "delta", "jerk", "steer_rate",
    "plan_revision", "ref_x", "ref_y", "err_pos", "err_lat", "err_lon",
    "cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid",
    "cbf_intervention", "cbf_slack", "cbf_barrier", "cbf_distance", "nr_us", "qp_us", "step",
)  # fmt: skip
STATE = {name: j for j, name in enumerate(STATE_COLUMNS)}
STATE_WIDTH = len(STATE_COLUMNS)


def state_rows(m: msg.FleetDone) -> np.ndarray:
    """The (n, STATE_WIDTH) rows of a decoded fleet answer, row i of vehicle ``m.ids[i]``."""
    rows = np.empty((len(m.ids), STATE_WIDTH))
    rows[:, 0:6] = msg.floats(m.X, msg.N_STATE)
    rows[:, 6:8] = msg.floats(m.U, msg.N_INPUT)
    rows[:, 8:10] = msg.floats(m.udot, msg.N_INPUT)
    rows[:, 10] = msg.ints(m.plan_revision)
    rows[:, 11:13] = msg.floats(m.reference, 2)
    rows[:, 13:16] = msg.floats(m.error, 3)
    rows[:, 16:20] = msg.ints(m.filter_counts, 4)
    rows[:, 20:24] = msg.floats(m.filter_summary, 4)
    rows[:, 24] = m.nr_us
    rows[:, 25] = m.qp_us
    rows[:, 26] = m.step
    return rows


def plan_message(run: str, step: int, t: float, plan: Plan) -> msg.Plan:
    """The bus message of ``plan``."""
    arrays = plan.trajectory.to_arrays()
    return msg.Plan(
        schema=msg.SCHEMA,
        run=run,
        step=step,
        t=t,
        id=plan.vehicle_id,
        revision=plan.revision,
        status=plan.status.name.lower(),
        arrival_time=plan.arrival_time,
        path_breaks=arrays["path_breaks"].tolist(),
        path_coefficients=arrays["path_coefficients"].ravel().tolist(),
        profile_breaks=arrays["profile_breaks"].tolist(),
        profile_coefficients=arrays["profile_coefficients"].ravel().tolist(),
    )


def trajectory_arrays(m: msg.Plan) -> dict[str, np.ndarray]:
    """Arrays for :meth:`planner.Trajectory.from_arrays` from a plan message."""
    n = len(m.path_breaks) - 1
    return {
        "path_breaks": np.asarray(m.path_breaks),
        "path_coefficients": np.asarray(m.path_coefficients).reshape(4, n, 2),
        "profile_breaks": np.asarray(m.profile_breaks),
        "profile_coefficients": np.asarray(m.profile_coefficients).reshape(4, -1),
    }


def done_of_states(
    run: str,
    step: int,
    t: float,
    fleet: str,
    states: Sequence[msg.VehicleState],
    schema: int = msg.SCHEMA,
) -> msg.FleetDone:
    """A fleet answer whose rows are ``states`` (their own run, step, time and fleet are
    the answer's; ``nr_us`` / ``qp_us`` the first state's, NaN without one): for tools and
    tests that hold per-vehicle states."""
    f = [s.filter for s in states]
    pack = msg.pack
    return msg.FleetDone(
        schema=schema,
        run=run,
        step=step,
        t=t,
        fleet=fleet,
        ids=[s.id for s in states],
        X=pack([s.X for s in states]),
        U=pack([s.U for s in states]),
        udot=pack([s.udot for s in states]),
        plan_revision=pack([s.plan_revision for s in states], msg.I64),
        reference=pack([s.reference for s in states]),
        error=pack([s.error for s in states]),
        filter_counts=pack([(x.active, x.hold, x.infeasible, x.invalid) for x in f], msg.I64),
        filter_summary=pack([(x.intervention, x.slack, x.barrier, x.distance) for x in f]),
        nr_us=states[0].nr_us if states else math.nan,
        qp_us=states[0].qp_us if states else math.nan,
    )
