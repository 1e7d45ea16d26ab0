"""Codecs between bus messages and domain objects (plans and trajectories)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from cosim.bus import messages as msg
from planner import Plan

# One vehicle's state as the sim keeps it, one float64 row: the row of its fleet's
# FleetDone (messages.DONE_COLUMNS), then that answer's nr_us, qp_us and step.
STATE_COLUMNS = (*msg.DONE_COLUMNS, "nr_us", "qp_us", "step")
STATE = {name: j for j, name in enumerate(STATE_COLUMNS)}
STATE_WIDTH = len(STATE_COLUMNS)


def state_rows(m: msg.FleetDone) -> np.ndarray:
    """The (n, STATE_WIDTH) rows of a decoded fleet answer, row i of vehicle ``m.ids[i]``."""
    rows = np.empty((len(m.ids), STATE_WIDTH))
    rows[:, : msg.DONE_WIDTH] = msg.floats(m.states, msg.DONE_WIDTH)
    rows[:, msg.DONE_WIDTH :] = (m.nr_us, m.qp_us, m.step)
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
    rows = [
        (*s.X, *s.U, *s.udot, s.plan_revision, *s.reference, *s.error,
         s.filter.active, s.filter.hold, s.filter.infeasible, s.filter.invalid,
         s.filter.intervention, s.filter.slack, s.filter.barrier, s.filter.distance)
        for s in states
    ]  # fmt: skip
    return msg.FleetDone(
        schema=schema,
        run=run,
        step=step,
        t=t,
        fleet=fleet,
        ids=[s.id for s in states],
        states=msg.pack(np.array(rows, dtype=float).reshape(len(rows), msg.DONE_WIDTH)),
        nr_us=states[0].nr_us if states else math.nan,
        qp_us=states[0].qp_us if states else math.nan,
    )
