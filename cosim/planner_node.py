"""Planner node: world snapshots in, crossing plans out.

The sim calls :meth:`PlannerNode.handle` with each world snapshot before it
publishes it (the planner lives in the sim's process: one bus hop less per step
than a planner that would wait for the world and answer with a "done"). The node
passes the vehicles inside the control zone (rows with a movement) to
:class:`planner.CrossingPlanner`: automated vehicles under control as planned
vehicles, SUMO-driven ones as observed obstacles. New and changed plans go to
``vehicle/<id>/plan``; the returned revisions travel in the world snapshot, and a
fleet steps once it holds every revision the snapshot lists for its vehicles, so
the plan a vehicle follows never depends on message timing.
"""

from __future__ import annotations

import logging
import math

import numpy as np

from cosim import messages as msg
from cosim.bus import Bus
from cosim.keys import Keys
from planner import CrossingPlanner, Plan, VehicleState

log = logging.getLogger(__name__)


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


class PlannerNode:
    """Crossing planner on the bus.

    Parameters
    ----------
    bus : Bus
    keys : Keys
    planner : CrossingPlanner
    """

    def __init__(self, bus: Bus, keys: Keys, planner: CrossingPlanner) -> None:
        self.bus, self.keys, self.planner = bus, keys, planner
        self.last_step = -1
        self.plans_published = 0
        self.events: list[tuple[int, float, str, str, str]] = []  # (step, t, vehicle, kind, detail)

    def handle(self, world: msg.World) -> dict[str, int]:
        """Plan for one snapshot, publish the new plans; the plan revision of every vehicle."""
        self.last_step = world.step
        automated, human = [], []
        for i, vid in enumerate(world.ids):
            movement = world.movement[i]
            if not movement:
                continue
            vx, vy = world.X[6 * i + 3], world.X[6 * i + 4]
            state = VehicleState(vid, movement, world.s[i], max(0.0, math.hypot(vx, vy)))
            if world.automated[i] and world.controlled[i]:
                automated.append(state)
            elif not world.automated[i]:
                human.append(state)
        update = self.planner.update(world.t, automated, human)
        for plan in update.plans:
            self.bus.put(
                self.keys.plan(plan.vehicle_id),
                msg.encode(plan_message(self.keys.run, world.step, world.t, plan)),
            )
            self.plans_published += 1
            self.events.append(
                (
                    world.step,
                    world.t,
                    plan.vehicle_id,
                    "plan",
                    f"revision {plan.revision} {plan.status.name.lower()} "
                    f"arrival {plan.arrival_time:.2f} s delay {plan.delay:.2f} s",
                )
            )
        return {vid: p.revision for vid, p in self.planner.plans.items()}
