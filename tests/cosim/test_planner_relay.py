"""The sim publishes the plans of the planner processes' answers, and only plans of
vehicles on the answering junction's movements (cosim/runtime/planner_remote.py).

A real Zenoh session in this process (``inline``: a put reaches the inbox before it
returns); the planner process's answer is put by hand, the way a process (or an
impostor holding its certificate) would send it. No SUMO.
"""

from __future__ import annotations

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.session import Bus, BusConfig
from cosim.runtime.planner_remote import PlannerClients

RUN = "relay-test"
MOVEMENTS = {"J0": ["a>b"], "J1": ["c>d"]}
DEADLINE_S = 5.0  # wall seconds; the answers are in the inbox before the sim looks


def plan(vehicle: str, revision: int, run: str = RUN) -> bytes:
    return msg.encode(
        msg.Plan(
            schema=msg.SCHEMA, run=run, step=7, t=0.7, id=vehicle, revision=revision,
            status="scheduled", arrival_time=3.0, path_breaks=[0.0, 10.0],
            path_coefficients=[0.0] * 8, profile_breaks=[0.0, 1.0],
            profile_coefficients=[0.0] * 4,
        )
    )  # fmt: skip


def world(step: int) -> msg.World:
    # v0 on J0's movement, v1 on J1's, h SUMO-driven on J0's
    return msg.World(
        schema=msg.SCHEMA, run=RUN, step=step, t=0.1 * step, ids=["h", "v0", "v1"],
        automated=msg.pack([False, True, True], msg.FLAG),
        controlled=msg.pack([False, True, True], msg.FLAG), X=msg.pack([0.0] * 18),
        U=msg.pack([0.0] * 6), movement=["a>b", "a>b", "c>d"], s=msg.pack([1.0, 2.0, 3.0]),
    )  # fmt: skip


def done(keys: Keys, junction: str, step: int, plans: list[bytes], revisions: dict) -> bytes:
    return msg.encode(
        msg.PlannerDone(
            schema=msg.SCHEMA, run=RUN, step=step, t=0.1 * step, junction=junction,
            revisions=revisions, plans=plans,
        )
    )  # fmt: skip


def test_the_sim_publishes_a_junctions_plans_of_its_own_vehicles_only() -> None:
    """Breaks if a plan in a junction's answer is published for a vehicle that is not on
    that junction's movements (a planner process could then steer any vehicle of the
    district: the ACL cannot tell vehicles apart), if such a plan or one of another run
    is not counted, if an answer of a junction the run does not control is taken, or if
    the plans of the genuine answers are not published (exactly the bytes received)."""
    keys = Keys(RUN)
    with Bus(BusConfig(), inline=True) as bus:
        published = bus.subscribe(keys.all_plans)
        step = 7
        good0, good1 = plan("v0", 3), plan("v1", 5)
        mixed = [good0, plan("v1", 98), plan("v0", 4, run="other")]  # one of J1's, one foreign
        answers = [
            (keys.planner_done("J9"), done(keys, "J9", step, [plan("v0", 99)], {"v0": 99})),
            (keys.planner_done("J0"), done(keys, "J0", step, mixed, {"v0": 3})),
            (keys.planner_done("J1"), done(keys, "J1", step, [good1, plan("h", 1)], {"v1": 5})),
        ]

        def answer() -> int:  # the planner processes answer once the request is out
            while answers:
                bus.put(*answers.pop(0))
            return 0

        clients = PlannerClients(
            bus, keys, ["J0", "J1"], local_nodes=[answer], deadline=DEADLINE_S,
            movements=MOVEMENTS,
        )  # fmt: skip
        revisions = clients(world(step))
        assert revisions == {"v0": 3, "v1": 5}
        assert published.drain() == [(keys.plan("v0"), good0), (keys.plan("v1"), good1)]
        assert clients.rejected.as_dict() == {
            keys.planner_done("J9"): {"unknown_junction": 1},
            keys.planner_done("J0"): {"not_owned": 1, "foreign_run": 1},
            keys.planner_done("J1"): {"not_owned": 1},
        }
        assert clients.takeovers == []
