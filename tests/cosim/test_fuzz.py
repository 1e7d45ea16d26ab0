"""Fuzz: 10,000 malformed messages per message type at a running sim and fleet.

A real run (``cosim run four_way`` listening on a loopback port) is fuzzed from
this process over Zenoh with payloads drawn by hypothesis: random bytes,
truncated encodings, a field dropped, NaN / wrong-typed / oversized fields (also
inside the states a fleet's done carries), a wrong schema, a foreign run.
Afterwards: the run completed (no node crashed), every fuzz message was counted
as rejected under its key, and the automated vehicles' trajectories equal those
of a clean run with the same seed.
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import msgspec
import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from cosim.bus import messages as msg
from cosim.bus.keys import Keys
from cosim.bus.session import Bus, BusConfig
from cosim.report.recorder import read_table

ROOT = Path(__file__).resolve().parents[2]
N_PER_TYPE = 10_000
RUN_UNTIL_S = "3600"  # the fuzzed run is stopped with SIGINT once the fuzzing is done
RUN_TIMEOUT_S = 900
EQUIVALENCE_TOL_M = 1e-9  # junk must not change a single trajectory
RUN = f"fuzz-{os.getpid()}"
pytestmark = pytest.mark.slow


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


PORT = free_port()
KEYS = Keys(RUN)
HEADER = {"schema": msg.SCHEMA, "run": RUN, "step": 5, "t": 0.6}
VALID = {
    "world": (
        KEYS.world,
        {
            **HEADER,
            "ids": ["a"],
            "automated": [True],
            "controlled": [True],
            "X": [0.0] * 6,
            "U": [0.0, 0.0],
            "movement": ["m"],
            "s": [1.0],
            "joined": [],
            "left": [],
            "revisions": {"a": 1},
        },
    ),
    "plan": (
        KEYS.plan("fuzz-car"),
        {
            **HEADER,
            "id": "fuzz-car",
            "revision": 99,
            "status": "optimal",
            "arrival_time": 3.0,
            "path_breaks": [0.0, 1.0],
            "path_coefficients": [0.0] * 8,
            "profile_breaks": [0.0, 1.0],
            "profile_coefficients": [0.0] * 4,
        },
    ),
    "fleet_done": (
        KEYS.fleet_done("fleet-fuzz"),
        {
            **HEADER,
            "fleet": "fleet-fuzz",
            "states": [
                {
                    **HEADER,
                    "id": "fuzz-car",
                    "fleet": "fleet-fuzz",
                    "X": [0.0] * 6,
                    "U": [0.0, 0.0],
                    "udot": [0.0, 0.0],
                    "plan_revision": 0,
                    "reference": [0.0, 0.0],
                    "error": [0.0] * 3,
                    "filter": {},
                    "nr_us": 1.0,
                    "qp_us": 1.0,
                }
            ],
        },
    ),
}
# which node counts which key (report.json rejected_messages) and the key class it uses
COUNTED_BY = {
    "world": ("fleet-0", KEYS.world),
    "plan": ("fleet-0", f"{KEYS.prefix}/vehicle/*/plan"),
    "fleet_done": ("sim", KEYS.fleet_done("fleet-fuzz")),
}


HUGE = b"HUGE"  # stands for a payload one byte over msg.MAX_PAYLOAD
HUGE_PAYLOAD = b"\x00" * (msg.MAX_PAYLOAD + 1)


def mutations(valid: dict) -> st.SearchStrategy[bytes]:
    encoded = msgspec.msgpack.encode(valid)
    fields = sorted(valid)

    def changed(field: str, value) -> bytes:
        return msgspec.msgpack.encode({**valid, field: value})

    def dropped(field: str) -> bytes:
        return msgspec.msgpack.encode({k: v for k, v in valid.items() if k != field})

    def poisoned(field: str) -> bytes:
        value = valid[field]
        if isinstance(value, list) and value and isinstance(value[0], float):
            return changed(field, [math.nan, *value[1:]])
        return changed(field, {"not": "this"})

    nested = [
        f
        for f in fields
        if isinstance(valid[f], list) and valid[f] and isinstance(valid[f][0], dict)
    ]

    def poisoned_inside(field_and_inner: tuple[str, str]) -> bytes:
        """One field of the first struct of a list of structs (a state inside a fleet's done)."""
        field, inner = field_and_inner
        first = valid[field][0]
        value = first[inner]
        if isinstance(value, list) and value and isinstance(value[0], float):
            bad = [math.nan, *value[1:]]
        else:
            bad = {"not": "this"}
        return changed(field, [{**first, inner: bad}, *valid[field][1:]])

    return st.one_of(
        st.binary(max_size=300),
        st.integers(0, len(encoded) - 1).map(lambda n: encoded[:n]),
        st.sampled_from(fields).map(dropped),
        st.sampled_from(fields).map(poisoned),
        st.integers(-(2**63), 2**63 - 1)
        .filter(lambda s: s != msg.SCHEMA)
        .map(lambda s: changed("schema", s)),
        st.text(min_size=1, max_size=10)
        .filter(lambda r: r != RUN)
        .map(lambda r: changed("run", r)),
        st.integers(-(2**31), -1).map(lambda s: changed("step", s)),
        st.just(HUGE),  # a marker: the payload itself is built when sent (not printed)
        *(
            [
                st.sampled_from([(f, i) for f in nested for i in sorted(valid[f][0])]).map(
                    poisoned_inside
                )
            ]
            if nested
            else []
        ),
    )


def start(out: Path, until: str, *extra: str) -> subprocess.Popen:
    return subprocess.Popen(
        [
            sys.executable,
            "-m",
            "cosim",
            "run",
            "four_way",
            "--quiet",
            "--until",
            until,
            "--out",
            str(out),
            *extra,
        ],
        cwd=ROOT,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    base = tmp_path_factory.mktemp("fuzz")
    fuzzed = start(base / "fuzzed", RUN_UNTIL_S, "--run", RUN, "-l", f"tcp/127.0.0.1:{PORT}")
    bus = Bus(BusConfig(listen=(), connect=(f"tcp/127.0.0.1:{PORT}",)))
    end = time.monotonic() + 120
    bus.open()
    alive = bus.watch_liveliness(KEYS.alive("fleet-0"))
    while alive.get(timeout=1.0) is None:  # the run's fleet is up: the run is on the bus
        if fuzzed.poll() is not None or time.monotonic() > end:
            fuzzed.kill()
            pytest.fail(f"the fuzzed run never came up: {fuzzed.communicate()[1][-2000:]}")
    sent: dict[str, int] = {}
    yield bus, sent, base, fuzzed
    bus.close()
    if fuzzed.poll() is None:
        fuzzed.kill()


@pytest.mark.parametrize("kind", list(VALID))
def test_fuzz_one_message_type(runs, kind) -> None:
    bus, sent, *_ = runs
    key, valid = VALID[kind]
    publisher = bus.publisher(key)
    sent[kind] = 0

    @settings(
        max_examples=N_PER_TYPE,
        deadline=None,
        database=None,
        suppress_health_check=list(HealthCheck),
    )
    @given(mutations(valid))
    def fuzz(payload: bytes) -> None:
        publisher.put(HUGE_PAYLOAD if payload == HUGE else payload)
        sent[kind] += 1

    fuzz()
    assert sent[kind] >= N_PER_TYPE


def test_run_survived_counted_everything_and_is_unchanged(runs) -> None:
    bus, sent, base, fuzzed = runs
    assert bus.alive(KEYS.alive("sim")), "the fuzzed run ended before the fuzzing did"
    fuzzed.send_signal(signal.SIGINT)  # a partial run: its report is still written
    assert fuzzed.wait(timeout=RUN_TIMEOUT_S) == 1, fuzzed.stderr.read()[-2000:]
    steps = len(read_table(base / "fuzzed", "steps"))
    assert steps > 0
    clean = start(base / "clean", f"{steps * 0.1:.1f}")  # same steps, after: no shared cores
    assert clean.wait(timeout=RUN_TIMEOUT_S) in (0, 1)
    report = json.loads((base / "fuzzed" / "report.json").read_text())
    assert report["complete"] is False and report["pass"] is False  # interrupted: partial
    rejected = report["rejected_messages"]
    for kind, (node, key_class) in COUNTED_BY.items():
        counted = sum(rejected.get(node, {}).get(key_class, {}).values())
        assert counted == sent[kind], (kind, rejected.get(node))

    def xy(d):
        v = read_table(d, "vehicles")
        v = v.filter(v["automated"])
        keys = list(zip(v["step"].to_pylist(), v["id"].to_pylist(), strict=True))
        return dict(zip(keys, np.stack([v["x"].to_numpy(), v["y"].to_numpy()], 1), strict=True))

    a, b = xy(base / "fuzzed"), xy(base / "clean")
    assert a.keys() == b.keys()
    assert max(float(np.hypot(*(a[k] - b[k]))) for k in a) <= EQUIVALENCE_TOL_M
