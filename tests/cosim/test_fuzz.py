"""Fuzz a live distributed run with fixed quotas per mutation kind, each counted by reason.

The fuzzed run is ``cosim run four_way --fleets 2``: the sim in one process, fleet-1 in
another, and fleet-2 hosted by this test (the spawned fleet-2 is killed as it starts,
before it opens a session; the sim waits for both fleets before its first step, so
neither joins a running run). fleet-2 is a real
:class:`~cosim.runtime.fleet_node.FleetNode` whose answer (``fleet/fleet-2/done``) the
test takes before it goes out. The sim waits for every live fleet's answer, so while
the test holds its answer to step k the sim is in step k: everything the test sends
before that answer (on the same session, so in order) is judged at step k. At each of
``FUZZ_STEPS`` steps the test mutates that step's live messages: world k (and k - 1),
a plan both fleets hold, fleet-1's answer to an earlier step, an end built from world
k's header, and its own fleet's answer to k. It then sends that answer with its real
states (rows), preceded by rows that must each be rejected (implausible speed, teleport
jump, not controlled) and followed by second copies (duplicate); a third name,
``fleet-ghost`` (no token, no vehicle), answers for fleet-2's vehicles (not owner) and answers
again (duplicate). ``fuzz_testlib.TABLE`` maps every (family, kind) to the reason the
receiving node must count; ``QUOTA`` messages (or states) of each are sent, every one
generated from a seeded ``random.Random``.

Afterwards: the run completed with no deadline missed, no handover and no fleet lost;
fleet-1 ended on the sim's end, not on a fuzzed one; each node's counters (the sim's
in report.json, fleet-1's in the line its end handling logs, since a fleet process's
counters are in no report; fleet-2's in this process) equal exactly, per key class and
reason, what was sent; every state of every vehicle equals a clean ``--fleets 2`` run's
with the same seed (tolerance 0).

Broken variants it catches (each tried once, 2026-12-21): a fleet that ends on any
decodable end message (the end handling before c293fc8): both fleets left on the first
fuzzed end (fleet-1: "ended (complete); 47 steps answered" of 450), the vehicles fell
back to SUMO; "fuzzed steps 1", the quotas unmet, the trajectories differ from step 48
(N_S_1.0). A sim that takes a state from a fleet that does not own the vehicle
(``SimNode._accept`` without its owner check, in a throw-away copy of the tree): the
ghost's nudged copies were taken (sim counters: ghost not_owner 0 of 1000, duplicate
3248 instead of 1000 on fleet-2's key) and the trajectories differ from step 127
(N_S_1.0, by 5.0e-2 m).
"""

from __future__ import annotations

import json
import math
import os
import re
import signal
import socket
import subprocess
import sys
import tempfile
import time
from collections import Counter
from pathlib import Path
from types import SimpleNamespace

import msgspec
import numpy as np
import pytest
import zenoh
from fuzz_testlib import MALFORMED, ORACLE, TABLE, decode_reason, malformed, rng

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.rejects import key_class
from cosim.bus.session import Bus, BusConfig, Inbox
from cosim.report.recorder import read_table
from cosim.runtime.fleet_node import FleetNode
from cosim.runtime.gate import JUMP_MARGIN_M, PLAUSIBLE_SPEED_FACTOR
from cosim.runtime.launcher import make_fleet
from cosim.scenario.loader import load_scenario

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = "four_way"
RUN_S = 45  # simulated seconds; the fuzzing takes FUZZ_STEPS of them once fleet-2 has vehicles
QUOTA = 1000  # messages (or states) of every (family, kind) of fuzz_testlib.TABLE
PER_STEP = 5  # of each (family, kind) per fuzzed step
FUZZ_STEPS = QUOTA // PER_STEP
# wall seconds a fleet has to answer a step: the fuzzing is not a fault of the fleets
# (2 shared cores, a fleet in this busy process); a missed deadline fails the test
DEADLINE_S = 60.0
RUN_TIMEOUT_S = 900  # hard bound on one run process
# wall seconds for the fleets to come up (a cold numba cache compiles the kernels: minutes)
FLEET_TIMEOUT_S = 600.0
UP_TIMEOUT_S = FLEET_TIMEOUT_S  # hard bound on the run and the spawned fleet coming up
EQUIVALENCE_TOL = 0.0  # junk must not change a bit (distributed runs are bit-identical)
STATE_COLUMNS = ("x", "y", "psi", "vx", "vy", "omega", "a", "delta", "jerk", "steer_rate")
PROCESS_FLEET = "fleet-1"  # spawned by cosim run --fleets 2
TEST_FLEET = "fleet-2"  # hosted here, in place of the spawned fleet-2 (killed at its start)
SPAWN_POLL_S = 0.01  # the spawned fleet-2 is killed within this of its start (it needs ~1 s to
# import before it opens a session)
GHOST = "fleet-ghost"  # a name with no token and no vehicle
FLEETS = (PROCESS_FLEET, TEST_FLEET)
# m: states to be rejected for their header or owner are the real ones moved by this much
# (plausible), so a node that took one in place of the real state changes the trajectory
NUDGE_M = (0.01, 0.05)
RUN = f"fuzz-{os.getpid()}"
pytestmark = pytest.mark.slow


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start(out: Path, *extra: str) -> subprocess.Popen:
    out.parent.mkdir(parents=True, exist_ok=True)
    with (out.parent / f"{out.name}.stderr").open("w") as err:  # a pipe could fill up
        return subprocess.Popen(
            [
                sys.executable,
                "-m",
                "cosim",
                "run",
                SCENARIO,
                "--quiet",
                "--until",
                str(RUN_S),
                "--out",
                str(out),
                "--deadline",
                str(DEADLINE_S),
                "--fleet-timeout",
                str(FLEET_TIMEOUT_S),
                *extra,
            ],
            cwd=ROOT,
            stdout=subprocess.DEVNULL,
            stderr=err,
        )


def tail(out: Path) -> str:
    return (out.parent / f"{out.name}.stderr").read_text()[-3000:]


def remote_inbox(bus: Bus, key: str, keep: list) -> Inbox:
    """Samples on ``key`` from other processes only (not this test's own fuzz)."""
    inbox = Inbox()
    keep.append(
        bus.session.declare_subscriber(key, inbox._push, allowed_origin=zenoh.Locality.REMOTE)
    )
    return inbox


def builtins(m: msgspec.Struct) -> dict:
    return msgspec.to_builtins(m, builtin_types=(bytes,))  # binary columns stay bytes


def rows_of(done_t: dict) -> list[dict]:
    """The rows of an answer (as a dict of its fields) as one dict per vehicle: its id and
    its ``X`` and the rest of its row (messages.DONE_COLUMNS)."""
    rows = msg.floats(done_t["states"], msg.DONE_WIDTH).tolist()
    return [
        {"id": vid, "X": row[:6], "rest": row[6:]}
        for vid, row in zip(done_t["ids"], rows, strict=True)
    ]


def with_rows(done_t: dict, rows: list[dict]) -> dict:
    """``done_t`` with ``rows`` (:func:`rows_of`'s dicts) as its rows, in that order."""
    states = [[*row["X"], *row["rest"]] for row in rows]
    packed = msg.pack(np.array(states, dtype=float).reshape(len(rows), msg.DONE_WIDTH))
    return {**done_t, "ids": [row["id"] for row in rows], "states": packed}


class Fuzzer:
    """Takes fleet-2's answers (its ``done_pub``) and sends each step's fuzz before it."""

    def __init__(self, bus: Bus, keys: Keys, scenario) -> None:
        self.bus, self.keys = bus, keys
        self.dt = scenario.run.dt_sumo
        self.plausible = PLAUSIBLE_SPEED_FACTOR * scenario.planner.v_max
        self.a_bound = max(abs(scenario.limits.a_min), scenario.limits.a_max)
        self._keep: list = []
        self.plan_inbox = remote_inbox(bus, keys.all_plans, self._keep)
        self.fleet1_inbox = remote_inbox(bus, keys.fleet_done(PROCESS_FLEET), self._keep)
        self.plans: dict[str, dict[int, bytes]] = {}  # vehicle -> revision -> real payload
        self.fleet1: dict[int, bytes] = {}  # step -> fleet-1's real answer
        self.worlds: dict[int, msg.World] = {}  # the worlds fleet-2 stepped on
        self.sent: Counter[tuple[str, str]] = Counter()  # (family, kind) -> messages/states
        self.expected: dict[str, Counter] = {n: Counter() for n in ("sim", *FLEETS)}
        self.by_reason: Counter[tuple[str, str, str]] = Counter()  # (family, kind, reason)
        self.fuzzed_steps = 0
        self.oversized_s = 0.0  # wall seconds spent putting oversized payloads
        self.done_pub = None  # fleet-2's real publisher
        self.node: FleetNode | None = None

    # --- bookkeeping ---------------------------------------------------------------
    def left(self, family: str, kind: str) -> int:
        return min(PER_STEP, QUOTA - self.sent[(family, kind)])

    @property
    def finished(self) -> bool:
        return all(self.sent[fk] >= QUOTA for fk in TABLE)

    def expect(self, family: str, kind: str, key: str, reason: str | None = None, n=1) -> None:
        reason = reason or TABLE[(family, kind)]
        self.sent[(family, kind)] += n
        self.by_reason[(family, kind, reason)] += n
        for node in ("sim",) if family in ("done", "state") else FLEETS:
            self.expected[node][(key_class(key), reason)] += n

    def put(self, family: str, kind: str, key: str, payload: bytes, reason=None) -> None:
        if TABLE[(family, kind)] == ORACLE:
            reason = decode_reason(family, payload)
            assert reason is not None, (family, kind, payload)
        t0 = time.perf_counter()
        self.bus.put(key, payload)
        if kind == "oversized":
            self.oversized_s += time.perf_counter() - t0
        self.expect(family, kind, key, reason)

    def expected_counts(self, node: str) -> dict[str, dict[str, int]]:
        out: dict[str, dict[str, int]] = {}
        for (key, reason), n in sorted(self.expected[node].items()):
            out.setdefault(key, {})[reason] = n
        return out

    # --- hooks on fleet-2 ------------------------------------------------------
    def stepped(self, world: msg.World) -> None:
        self.worlds[world.step] = world
        self.worlds.pop(world.step - 3, None)

    def answer(self, payload: bytes) -> None:
        """fleet-2's answer: fuzz for its step first, then the answer (forged)."""
        for _, raw in self.plan_inbox.drain():
            p = msg.decode(msg.Plan, raw)
            self.plans.setdefault(p.id, {})[p.revision] = raw
        for _, raw in self.fleet1_inbox.drain():
            self.fleet1[msg.decode(msg.FleetDone, raw).step] = raw
        done = msg.decode(msg.FleetDone, payload)
        k = done.step
        world, prev = self.worlds.get(k), self.worlds.get(k - 1)
        old1 = [s for s in self.fleet1 if s < k]
        plan = self.plan_template(world, prev) if world and prev else None
        if self.finished or not done.ids or plan is None or not old1 or k < 5:
            self.done_pub.put(payload)
            return
        self.fuzzed_steps += 1
        world_t, done_t = builtins(world), builtins(done)
        end_t = {"schema": msg.SCHEMA, "run": self.keys.run, "step": k, "t": world.t}
        end_t["reason"] = "complete"
        self.fleet_side(k, world_t, msg.encode(prev), plan, end_t)
        self.answers(k, world, done_t, self.fleet1[max(old1)])
        for s in [s for s in self.fleet1 if s < k - 3]:
            del self.fleet1[s]

    def plan_template(self, world: msg.World, prev: msg.World):
        """A plan every fleet holds at step k: the revision world k - 1 listed for a vehicle
        still controlled at k (the one farthest from its release), and its payload."""
        controlled = {v for v, c in zip(world.ids, msg.flags(world.controlled), strict=True) if c}
        s = dict(zip(world.ids, msg.floats(world.s).tolist(), strict=True))
        held = self.node._plans  # what fleet-2 holds (fleet-1 has every plan since its start)
        candidates = [
            v
            for v, r in prev.revisions.items()
            if v in controlled
            and v not in prev.left
            and r in self.plans.get(v, {})
            and v in held
            and held[v].revision >= r
        ]
        if not candidates:
            return None
        v = min(candidates, key=lambda v: (s[v], v))
        return v, self.plans[v][prev.revisions[v]]

    # --- world, plan, end: counted by both fleets ----------------------------------
    def fleet_side(self, k, world_t, prev_raw, plan, end_t) -> None:
        vid, plan_raw = plan
        plan_t = builtins(msg.decode(msg.Plan, plan_raw))
        plan_key = self.keys.plan(vid)
        for family, key, template in (
            ("world", self.keys.world, world_t),
            ("plan", plan_key, plan_t),
            ("end", self.keys.end, end_t),
        ):
            for kind in MALFORMED:
                for _ in range(self.left(family, kind)):
                    j = self.sent[(family, kind)]
                    self.put(family, kind, key, malformed(family, kind, j, template))
        for _ in range(self.left("world", "stale")):
            r = rng("world", "stale", self.sent[("world", "stale")])
            stale = {**world_t, "step": k - 1 - r.randrange(3)}
            self.put("world", "stale", self.keys.world, msgspec.msgpack.encode(stale))
        for _ in range(self.left("world", "duplicate")):
            self.put("world", "duplicate", self.keys.world, prev_raw)
        for _ in range(self.left("plan", "stale")):
            r = rng("plan", "stale", self.sent[("plan", "stale")])
            older = {**plan_t, "revision": plan_t["revision"] - 1 - r.randrange(3)}
            self.put("plan", "stale", plan_key, msgspec.msgpack.encode(older))
        for _ in range(self.left("plan", "duplicate")):
            self.put("plan", "duplicate", plan_key, plan_raw)
        others = [v for v in world_t["ids"] if v != vid] or ["fuzz-car"]
        for _ in range(self.left("plan", "wrong_vehicle")):
            r = rng("plan", "wrong_vehicle", self.sent[("plan", "wrong_vehicle")])
            wrong = {**plan_t, "id": r.choice([*others, f"fuzz-car-{r.randrange(100)}"])}
            self.put("plan", "wrong_vehicle", plan_key, msgspec.msgpack.encode(wrong))
        for _ in range(self.left("end", "stale")):
            r = rng("end", "stale", self.sent[("end", "stale")])
            stale = {**end_t, "step": k - 2 - r.randrange(3)}  # fleet-1 handled k - 1
            self.put("end", "stale", self.keys.end, msgspec.msgpack.encode(stale))

    # --- answers: counted by the sim ---------------------------------------------
    def answers(self, k: int, world: msg.World, done_t: dict, fleet1_old: bytes) -> None:
        own = self.keys.fleet_done(TEST_FLEET)
        other = self.keys.fleet_done(PROCESS_FLEET)
        ghost = self.keys.fleet_done(GHOST)
        enc = msgspec.msgpack.encode
        for kind in MALFORMED:
            for _ in range(self.left("done", kind)):
                j = self.sent[("done", kind)]
                self.put("done", kind, own, malformed("done", kind, j, done_t))
        for _ in range(self.left("done", "stale")):
            j = self.sent[("done", "stale")]
            if j % 2:  # fleet-1's real answer to an earlier step, replayed
                self.put("done", "stale", other, fleet1_old)
            else:
                r = rng("done", "stale", j)
                self.put("done", "stale", own, enc({**done_t, "step": k - 1 - r.randrange(3)}))
        for _ in range(self.left("done", "future")):
            r = rng("done", "future", self.sent[("done", "future")])
            self.put("done", "future", own, enc({**done_t, "step": k + 1 + r.randrange(3)}))
        for _ in range(self.left("done", "wrong_fleet")):
            j = self.sent[("done", "wrong_fleet")]
            r = rng("done", "wrong_fleet", j)
            key, name = (other, TEST_FLEET) if j % 2 else (own, r.choice([PROCESS_FLEET, GHOST]))
            self.put("done", "wrong_fleet", key, enc({**done_t, "fleet": name}))
        states = rows_of(done_t)

        # the ghost's first answer to step k passes the answer's checks: each of its
        # states is another fleet's vehicle (not owner); its further answers are duplicates
        def nudged(r, s: dict) -> dict:
            """``s`` moved by 1-5 cm: taken in place of the real state, it moves the vehicle."""
            d, a = r.uniform(*NUDGE_M), r.uniform(-math.pi, math.pi)
            return {
                **s,
                "X": [s["X"][0] + d * math.cos(a), s["X"][1] + d * math.sin(a), *s["X"][2:]],
            }

        not_owner = []
        for _ in range(self.left("state", "not_owner")):
            r = rng("state", "not_owner", self.sent[("state", "not_owner")] + len(not_owner))
            s = r.choice(states)
            not_owner.append(nudged(r, s))
        ghost_answer = enc(with_rows({**done_t, "fleet": GHOST}, not_owner))
        self.bus.put(ghost, ghost_answer)
        self.expect("state", "not_owner", ghost, n=len(not_owner))
        for _ in range(self.left("done", "duplicate")):
            self.put("done", "duplicate", ghost, ghost_answer)
        # fleet-2's answer: states to reject, its real states, then second copies
        rows = {vid: i for i, vid in enumerate(world.ids)}
        X = msg.floats(world.X, msg.N_STATE)
        first, after = [], []

        def fuzz_states(kind: str, make) -> list:
            out = []
            for _ in range(self.left("state", kind)):
                r = rng("state", kind, self.sent[("state", kind)] + len(out))
                out.append(make(r, r.choice(states)))
            self.expect("state", kind, own, n=len(out))
            return out

        def jump(r, s):
            prev = X[rows[s["id"]]]
            speed = max(math.hypot(s["X"][3], s["X"][4]), float(math.hypot(prev[3], prev[4])))
            reach = (speed + self.a_bound * self.dt) * self.dt + JUMP_MARGIN_M
            d, a = reach + 0.5 + r.uniform(0.0, 30.0), r.uniform(-math.pi, math.pi)
            x, y = float(prev[0]) + d * math.cos(a), float(prev[1]) + d * math.sin(a)
            return {**s, "X": [x, y, *s["X"][2:]]}

        def speeding(r, s):
            v = self.plausible + 0.5 + r.uniform(0.0, 50.0)
            a = r.uniform(-math.pi, math.pi)
            return {**s, "X": [*s["X"][:3], v * math.cos(a), v * math.sin(a), s["X"][5]]}

        gone = sorted(set(world.left) | {"fuzz-car"})
        first += fuzz_states(
            "not_controlled",
            lambda r, s: {**s, "id": r.choice([*gone, f"ghost-car-{r.randrange(100)}"])},
        )
        first += fuzz_states("implausible_speed", speeding)
        first += fuzz_states("teleport_jump", jump)
        after += fuzz_states("duplicate", lambda r, s: r.choice([s, jump(r, s), speeding(r, s)]))
        forged = with_rows(done_t, [*first, *states, *after])
        self.done_pub.put(enc(forged))


def fleet_counts(log_text: str) -> dict:
    """The counters fleet-1 logged on the end (fleet_node.py's end handling)."""
    found = re.findall(rf"{PROCESS_FLEET}: rejected messages (\{{.*\}})$", log_text, re.M)
    assert len(found) <= 1, log_text[-3000:]
    return json.loads(found[0]) if found else {}


def fleet_pids(fleet: str) -> list[int]:
    """The ``cosim fleet`` processes of the fuzzed run named ``fleet`` (its children)."""
    pattern = f"cosim fleet --run {RUN} --name {fleet} "
    out = subprocess.run(["pgrep", "-f", pattern], capture_output=True, text=True, check=False)
    return [int(p) for p in out.stdout.split()]


def states(run_dir: Path) -> tuple[list[tuple[int, str]], np.ndarray]:
    v = read_table(run_dir, "vehicles").sort_by([("step", "ascending"), ("id", "ascending")])
    keys = list(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True))
    return keys, np.stack([v[c].to_numpy() for c in STATE_COLUMNS], 1)


@pytest.fixture(scope="module")
def fuzzed(tmp_path_factory):
    """Run the fuzzed run (and, alongside, the clean one); what was sent and counted."""
    base = tmp_path_factory.mktemp("fuzz")
    port = free_port()
    keys = Keys(RUN)
    wall0 = time.monotonic()
    clean = start(base / "clean", "--fleets", "2")
    proc = start(base / "fuzzed", "--fleets", "2", "--run", RUN, "-l", f"tcp/127.0.0.1:{port}")
    try:
        # the sim waits for 2 fleets before its first step; the test's takes fleet-2's place
        # (a fleet joining a running run may answer a step the sim did not wait for it
        # in: that answer would be counted stale, or not, by timing)
        end = time.monotonic() + UP_TIMEOUT_S
        while not (pids := fleet_pids(TEST_FLEET)):
            assert proc.poll() is None and time.monotonic() < end, tail(base / "fuzzed")
            time.sleep(SPAWN_POLL_S)
        for pid in pids:
            os.kill(pid, signal.SIGKILL)
        with Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{port}",))) as bus:
            end = time.monotonic() + UP_TIMEOUT_S
            payload = None
            while payload is None and time.monotonic() < end and proc.poll() is None:
                payload = bus.fetch(keys.scenario, timeout=2.0)
            assert payload is not None, "the fuzzed run never came up: " + tail(base / "fuzzed")
            with tempfile.TemporaryDirectory() as tmp:  # the scenario as cosim fleet loads it
                (Path(tmp) / "config.json").write_text(payload.decode())
                scenario = load_scenario(Path(tmp) / "config.json")
            fuzzer = Fuzzer(bus, keys, scenario)
            fleet = make_fleet(scenario, scenario.cbf_enabled)
            fleet.warm_up()
            node = FleetNode(bus, keys, TEST_FLEET, fleet, scenario.run.dt_sumo)
            fuzzer.node, fuzzer.done_pub = node, node.done_pub
            node.done_pub = SimpleNamespace(put=fuzzer.answer)  # its answers go through here
            real_step = node.step

            def step(world: msg.World) -> None:
                fuzzer.stepped(world)
                real_step(world)

            node.step = step
            end = time.monotonic() + RUN_TIMEOUT_S
            while node.ended is None:
                node.pump(timeout=0.2)
                assert time.monotonic() < end, "the fuzzed run did not end in time"
                assert proc.poll() is None or node.ended is not None, tail(base / "fuzzed")
            node.pump()  # whatever came with the end
            counted_here = node.rejected.as_dict()
            fleet2_steps = node.steps
            expected_here = fuzzer.expected_counts(TEST_FLEET)
        code = proc.wait(timeout=RUN_TIMEOUT_S)
        clean_code = clean.wait(timeout=RUN_TIMEOUT_S)
    finally:
        for p in (proc, clean):
            if p.poll() is None:
                p.kill()
    return {
        "base": base,
        "fuzzer": fuzzer,
        "code": code,
        "clean_code": clean_code,
        "here": (counted_here, expected_here),
        "fleet2_steps": fleet2_steps,
        "wall_s": time.monotonic() - wall0,
    }


def test_every_fuzzed_message_is_counted_by_its_reason(fuzzed) -> None:
    """Per node, key and reason: counted == sent (fuzz_table.txt in the test's folder)."""
    fuzzer: Fuzzer = fuzzed["fuzzer"]
    base = fuzzed["base"]
    report = json.loads((base / "fuzzed" / "report.json").read_text())
    log_text = (base / "fuzzed" / "fleets" / f"{PROCESS_FLEET}.log").read_text()
    counted = {
        "sim": report["rejected_messages"]["sim"],
        PROCESS_FLEET: fleet_counts(log_text),
        TEST_FLEET: fuzzed["here"][0],
    }
    lines = [f"{'family':6} {'kind':18} {'reason':18} {'sent':>6}"]
    lines += [f"{f:6} {k:18} {r:18} {n:6}" for (f, k, r), n in sorted(fuzzer.by_reason.items())]
    lines.append(f"\n{'node':8} {'key class':34} {'reason':18} {'sent':>6} {'counted':>7}")
    for node, got in counted.items():
        want = fuzzer.expected_counts(node)
        for key in sorted(set(want) | set(got)):
            for reason in sorted(set(want.get(key, {})) | set(got.get(key, {}))):
                short = key.replace(f"cosim/{RUN}/", "")
                a, b = want.get(key, {}).get(reason, 0), got.get(key, {}).get(reason, 0)
                lines.append(f"{node:8} {short:34} {reason:18} {a:6} {b:7}")
    lines.append(
        f"\nfuzzed steps {fuzzer.fuzzed_steps}, wall {fuzzed['wall_s']:.0f} s "
        f"(both runs), oversized puts {fuzzer.oversized_s:.1f} s"
    )
    table = "\n".join(lines)
    (base / "fuzz_table.txt").write_text(table + "\n")
    print(f"\n{table}")
    assert report["complete"], tail(base / "fuzzed")
    assert all(fuzzer.sent[fk] == QUOTA for fk in TABLE), [
        fk for fk in TABLE if fuzzer.sent[fk] != QUOTA
    ]
    assert report["timing"]["deadline_misses"] == 0 and report["timing"]["handovers"] == 0
    assert report["timing"]["fleet_events"]["fleet_down"] == 0
    # fleet-1 ended on the sim's end (after answering every step), not on a fuzzed one
    ended = f"run {RUN!r} ended (complete); {report['steps']} steps answered"
    assert ended in log_text, log_text[-3000:]
    assert fuzzed["fleet2_steps"] == report["steps"]
    for node, got in counted.items():
        assert got == fuzzer.expected_counts(node), node


def test_the_fuzzed_run_is_the_clean_run(fuzzed) -> None:
    """Every state of every vehicle equal to the last bit to a clean --fleets 2 run's."""
    base = fuzzed["base"]
    assert fuzzed["code"] == fuzzed["clean_code"], tail(fuzzed["base"] / "fuzzed")
    keys_a, a = states(base / "fuzzed")
    keys_b, b = states(base / "clean")
    assert keys_a == keys_b
    both_nan = np.isnan(a) & np.isnan(b)  # NaN (a SUMO-driven vehicle's jerk) equals NaN
    diff = np.where(both_nan, 0.0, np.nan_to_num(np.abs(a - b), nan=np.inf))
    bad = diff.max(axis=1, initial=0.0) > EQUIVALENCE_TOL
    assert not bad.any(), (
        f"{int(bad.sum())} of {len(keys_a)} vehicle-steps differ, first at (step, id) = "
        f"{keys_a[int(np.argmax(bad))]}, by up to {diff.max():.3e}"
    )
