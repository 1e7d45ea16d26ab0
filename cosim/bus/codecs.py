"""Codecs between bus messages and domain objects (plans and trajectories)."""

from __future__ import annotations

import numpy as np

from cosim.bus import messages as msg
from planner import Plan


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
