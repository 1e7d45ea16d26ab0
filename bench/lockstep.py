"""Lockstep overhead of distributed fleets against the embedded run, same scenario and seed.

For 0 (embedded), 1, 2 and 4 fleet processes, in one run of this script and
interleaved over ``--repeat`` rounds, run ``four_way`` for ``--seconds`` simulated
seconds and read each run's per-step record:

* overhead per SUMO step = median over steps of (wall ms per step, distributed)
  minus the same for the embedded run of the same round (the co-simulation work
  is identical: same vehicles, same trajectories);
* RTF = simulated seconds / wall seconds of the stepping loop (start-up excluded,
  it is reported apart);
* the split of a distributed step (medians): ``wait_ms`` is the sim waiting for
  the fleets' answers, the rest is the sim's own work (SUMO, snapshot, planner,
  write-back, record).

    python bench/lockstep.py [--seconds 120] [--repeat 3] [--fleets 0,1,2,4] [--json]
    python bench/lockstep.py --tree /path/to/checkout-a --tree /path/to/checkout-b
    python bench/lockstep.py --baseline COMMIT  # that commit's export, then this checkout

``--secure`` adds, for each distributed fleet count, the same run over TLS with
mutual authentication and the generated ACL (``--secure DIR`` with certificates
made once by ``cosim certs``), interleaved in the same rounds; the table then has
a row ``N tls`` per count, and ``tls_overhead_ms_per_step`` is the median over
rounds of the per-step difference of the TLS run to the plain TCP run of the same
round and fleet count.

    python bench/lockstep.py --fleets 2 --secure [--seconds 60] [--repeat 3]

The messaging part of a distributed step and its floor, in the same run: every run is
traced (``COSIM_TRACE``, :mod:`cosim.bus.steptrace`); per step, messaging is the sim's
time from its world put to its having every answer, less the compute of the fleet that
answered last (so: the world's put, its hop to each fleet, the hand-over to the fleet's
loop and its decode, the done's encode and put, its hop back and the sim's hand-over).
The floor is a raw Zenoh round trip measured after the runs: this script's session
(listening on loopback TCP, as the sim does) puts a payload of the world's size, and
one or more pong processes (sessions of their own, connected to it, as fleets are)
each answer with a payload of a done's size from their subscriber callback; the
putting thread waits on an event the reply callback sets (the sim itself has waited in
a Zenoh FIFO channel since 2026-12-21; the floor's wait was kept as it was defined).
Sizes are those of the median step of the embedded run (its World and FleetDone
encoded from its record). Printed: messaging, the raw round trip with as many pongs as
fleets, and their ratio.

What the floor sends against a real step: zero bytes of the real messages' sizes, no
encoding and no attachment on either (Zenoh's default; the real payloads are msgpack
that Zenoh does not look at); the pinging session listens on loopback TCP as the sim's
does, the pongs connect without listening (spawned fleets also listen, and so connect to
each other); publishers with Zenoh's default congestion control (the run's: reliable,
blocking); an idle pong answers from its callback, a fleet from its main thread woken by
a FIFO channel. Beside it, the floor by payload size: the same round trip with a tiny
payload (:data:`TINY` bytes each way) and with the World and a fleet's FleetDone of
:data:`FLOOR_VEHICLES` vehicles (the median step's rows repeated), so the floor per byte
is visible; and the floor's payloads over Zenoh's low-latency transport
(:data:`LOWLATENCY`, what ``--tree DIR::bench/zenoh_lowlatency.json5`` runs).

Every run's CPU time and context switches per step, summed over its processes (every
thread, Zenoh's too; ``cpu`` marks of :mod:`cosim.bus.steptrace`), are printed beside
its wall time: at a load of 10-20 on 2 cores the wall-time figures move by several times
between rounds, the CPU and the voluntary switches (a thread blocking: each wake-up of
a waiting thread is one) much less. The raw round trips report their CPU per round trip
the same way.

Beside the target, as evidence of what the floor is when the receivers work as fleets
do: the same round trip to busy pongs, each taking the ping in its main thread from a
Zenoh FIFO channel (as a fleet takes its world), computing for as long as the first
tree's fleets did (median over its runs of a fleet's step) and then answering; its
messaging is the round trip less the compute of the pong that answered last. And the
stages of one round trip, medians [us], of the runs (``bench/step_trace.py``'s hops,
pooled over the fleets, median of the rounds) and of both raw round trips, all timed
with ``CLOCK_MONOTONIC`` across processes: the put call, the hop to the receiver's
thread (a run's: to the fleet's thread taking the world from its channel), the
receiver's decode (runs only), its compute, its put call, the put's call to the
sender's taking the answer, and the sender's last take to its having all answers.

``--tree`` runs each given source tree (a checkout of this repository, run with
this interpreter) in the same interleaved rounds, so two versions are compared
side by side on the same (shared, noisy) machine state; ``--tree DIR::FILE`` runs the
tree with the Zenoh configuration file FILE (e.g. ``transport/unicast/lowlatency``),
``--tree DIR::FILE::NAME=VALUE`` (FILE may be empty) with the environment variable NAME
set to VALUE in its runs (e.g. ``ZENOH_RUNTIME``, which every process of the run inherits).

Distributed runs get ``--deadline`` (60 s unless told): on a loaded machine a fleet's
first steps with vehicles can take seconds, a missed deadline hands its vehicles to
SUMO, and such a run is another co-simulation (fewer controlled vehicles, cheaper
steps; seen at load 20-30 with the default 5 s). Every run's deadline misses and SUMO
fallbacks are counted, and runs with any are printed as not comparable.

With ``--json`` the last line is one JSON object with ``overhead_ms_per_step``
and ``rtf`` mapping the fleet count as a string ("0" = embedded) to medians over
the rounds, plus ``rtf_ratio_to_embedded``; with several trees, one such object
per tree under ``trees``.
"""

from __future__ import annotations

import argparse
import bisect
import contextlib
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from source_tree import baseline_tree  # noqa: E402
from step_trace import breakdown, load  # noqa: E402

from cosim.bus import messages as msg  # noqa: E402
from cosim.bus.codecs import done_of_states  # noqa: E402
from cosim.bus.config import BusConfig, free_port  # noqa: E402
from cosim.report.recorder import read_table  # noqa: E402

FLEETS = (0, 1, 2, 4)
PING_KEY, PONG_KEY = "lockstep/ping", "lockstep/pong"
PINGS = 2000  # round trips measured per pong count (after WARM_PINGS)
WARM_PINGS = 200
FLOOR_PINGS = 1000  # round trips of each payload size of the floor by size
FLOOR_VEHICLES = (10, 20, 40)  # the floor by size: worlds of these vehicle counts
TINY = 8  # bytes out and back of the tiny payload of the floor by size
# Zenoh's low-latency unicast transport (QoS off, as it requires): bench/zenoh_lowlatency.json5
LOWLATENCY = {"transport/unicast/lowlatency": "true", "transport/unicast/qos/enabled": "false"}
TRACE_FROM = 300  # steps before this are start-up (the first joins load the fleets' kernels)


def step_payload_sizes(run_dir: Path, fleets: int, vehicles: int | None = None) -> tuple[int, int]:
    """Bytes of the World and of one fleet's FleetDone at the embedded run's median step
    (by vehicle count), encoded from its record as the sim and a fleet would; with
    ``vehicles``, of a World of that many vehicles (the median step's rows repeated, ids
    made unique) and the FleetDone of one fleet's share of its controlled ones."""
    v = read_table(run_dir, "vehicles").to_pydict()
    steps = np.asarray(v["step"])
    counts = np.bincount(steps)
    k = int(np.flatnonzero(counts == int(np.median(counts[counts > 0])))[0])
    rows = np.flatnonzero(steps == k).tolist()
    m = len(rows)
    if vehicles is not None:
        rows = [rows[j % m] for j in range(vehicles)]
    col = {name: [v[name][i] for i in rows] for name in v}
    n = len(rows)
    col["id"] = [vid if j < m else f"{vid}.{j // m}" for j, vid in enumerate(col["id"])]
    X = [float(col[c][i]) for i in range(n) for c in ("x", "y", "psi", "vx", "vy", "omega")]
    U = [float(col[c][i]) for i in range(n) for c in ("a", "delta")]
    ctrl = [i for i in range(n) if col["controlled"][i]]
    world = msg.World(
        schema=msg.SCHEMA, run="lockstep-bench", step=k, t=float(col["t"][0]), ids=col["id"],
        automated=msg.pack(col["automated"], msg.FLAG),
        controlled=msg.pack(col["controlled"], msg.FLAG), X=msg.pack(X), U=msg.pack(U),
        movement=col["movement"], s=msg.pack([float(x) for x in col["s"]]), lane=col["lane"],
        size=msg.pack([float(col[c][i]) for i in range(n) for c in ("length", "width")]),
        revisions={col["id"][i]: 1 for i in ctrl},
    )  # fmt: skip
    mine = ctrl[: max(1, -(-len(ctrl) // max(fleets, 1)))]
    states = [
        msg.VehicleState(
            schema=msg.SCHEMA, run="lockstep-bench", step=k, t=float(col["t"][0]),
            id=col["id"][i], fleet="fleet-1", X=X[6 * i : 6 * i + 6], U=U[2 * i : 2 * i + 2],
            udot=[0.1, 0.01], plan_revision=1, reference=[X[6 * i], X[6 * i + 1]],
            error=[0.01, 0.01, 0.01], filter=msg.FilterStats(), nr_us=3.0, qp_us=2.0,
        )
        for i in mine
    ]  # fmt: skip
    done = done_of_states("lockstep-bench", k, 0.0, "fleet-1", states)
    return len(msg.encode(world)), len(msg.encode(done))


def pong(
    endpoint: str, index: int, reply_bytes: int, busy_us: float, marks_file: str, extra: str = "{}"
) -> int:
    """A pong process: answer every ping. Idle (``busy_us`` 0, the floor): at once, from
    the subscriber callback. Busy: as a fleet does, its main thread blocked in a Zenoh FIFO
    channel takes the ping, computes for ``busy_us`` (a Python spin, holding the GIL as
    the fleet's kernels do) and puts the answer. Writes per ping ``CLOCK_MONOTONIC`` ns:
    had the ping, put called, put returned. ``extra``: Zenoh settings (a JSON object),
    as :func:`zenoh_round_trip` passes them."""
    import zenoh

    session = zenoh.open(
        BusConfig(connect=(endpoint,), listen=(), extra=json.loads(extra)).to_zenoh()
    )
    pub = session.declare_publisher(f"{PONG_KEY}/{index}")
    reply = bytes(reply_bytes)
    marks: list[tuple[int, int, int]] = []
    now = time.monotonic_ns
    if busy_us <= 0:

        def answer(sample) -> None:
            t0 = now()
            if sample.payload:  # empty: the parent is done
                pub.put(reply)
                marks.append((t0, t0, now()))

        session.declare_subscriber(PING_KEY, answer)
        sys.stdin.read()  # until the parent closes the pipe
    else:
        sub = session.declare_subscriber(PING_KEY, zenoh.handlers.FifoChannel(64))
        spin = busy_us * 1e-6
        while sub.recv().payload:  # empty: the parent is done
            t0 = now()
            end = time.perf_counter() + spin
            while time.perf_counter() < end:
                pass
            t1 = now()
            pub.put(reply)
            marks.append((t0, t1, now()))
        sys.stdin.read()
    Path(marks_file).write_text("".join(f"{a} {b} {c}\n" for a, b, c in marks))
    session.close()
    return 0


def _cpu_s(procs: list[subprocess.Popen]) -> float:
    """CPU seconds so far of this process and of ``procs`` (every thread of each)."""
    r = resource.getrusage(resource.RUSAGE_SELF)
    total = r.ru_utime + r.ru_stime
    for p in procs:  # /proc/PID/task/*/schedstat: ns on a CPU, per thread
        for f in Path(f"/proc/{p.pid}/task").glob("*/schedstat"):
            with contextlib.suppress(OSError, IndexError, ValueError):  # a thread gone
                total += int(f.read_text().split()[0]) * 1e-9
    return total


def zenoh_round_trip(
    pongs: int,
    ping_bytes: int,
    reply_bytes: int,
    busy_us: float = 0.0,
    extra: dict[str, str] | None = None,
    count: int = PINGS,
) -> dict:
    """A raw Zenoh round trip to ``pongs`` pong processes (idle, or each computing
    ``busy_us`` per ping: :func:`pong`): median and p90 of the round trip [ms], of the
    round trip less the compute of the pong that answered last (the messaging part, as
    :func:`messaging_ms` counts it in a run), the stages' medians [us] (:data:`STAGES`), and
    the CPU us per round trip of the pinging process and the pongs together (every thread,
    Zenoh's too; the pongs' compute taken off).
    ``extra``: Zenoh settings of every session (e.g. :data:`LOWLATENCY`); ``count`` round
    trips after :data:`WARM_PINGS`."""
    import zenoh

    extra = extra or {}
    endpoint = f"tcp/127.0.0.1:{free_port()}"
    session = zenoh.open(BusConfig(listen=(endpoint,), extra=extra).to_zenoh())
    now = time.monotonic_ns
    got: dict[int, int] = {}  # pong index -> when its reply callback ran
    lock = threading.Lock()
    all_in = threading.Event()

    def on_reply(sample) -> None:
        t = now()
        with lock:
            got[int(str(sample.key_expr).rsplit("/", 1)[1])] = t
            if len(got) == pongs:
                all_in.set()

    session.declare_subscriber(f"{PONG_KEY}/*", on_reply)
    pub = session.declare_publisher(PING_KEY)
    tmp = Path(tempfile.mkdtemp(prefix="lockstep_pong_"))
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                __file__,
                "--pong",
                endpoint,
                str(i),
                str(reply_bytes),
                str(busy_us),
                str(tmp / f"{i}.txt"),
                json.dumps(extra),
            ],
            stdin=subprocess.PIPE,
            cwd=ROOT,
        )
        for i in range(pongs)
    ]
    payload = bytes(ping_bytes)
    pings: list[tuple[int, int, int, dict[int, int]]] = []  # put called, returned, all in
    try:
        end = time.monotonic() + 60.0
        while True:  # until every pong is connected and answers
            with lock:
                got.clear()
            all_in.clear()
            pub.put(payload)
            if all_in.wait(0.2 + 2 * busy_us * 1e-6):
                break
            if time.monotonic() > end:
                raise SystemExit(f"the {pongs} pong process(es) did not answer within 60 s")
        time.sleep(0.2)  # the late answers of the pings above
        cpu0 = 0.0
        for i in range(WARM_PINGS + count):
            if i == WARM_PINGS:
                cpu0 = _cpu_s(procs)
            with lock:
                got.clear()
            all_in.clear()
            t0 = now()
            pub.put(payload)
            t1 = now()
            if not all_in.wait(5.0):
                raise SystemExit(f"ping {i}: no answer from every pong within 5 s")
            t2 = now()
            if i >= WARM_PINGS:
                with lock:
                    pings.append((t0, t1, t2, dict(got)))
        cpu_us = (_cpu_s(procs) - cpu0) / count * 1e6
    finally:
        pub.put(b"")  # the busy pongs' end
        for p in procs:
            p.stdin.close()  # type: ignore[union-attr]
            p.wait(timeout=30)
        session.close()
    marks = []
    for i in range(pongs):
        rows = [
            tuple(map(int, line.split()))
            for line in (tmp / f"{i}.txt").read_text().split("\n")
            if line
        ]
        marks.append(rows)
    cols: dict[str, list[float]] = {k: [] for k in STAGES}
    rt, msg_part = [], []
    for t0, t1, t2, replies in pings:
        cols["out: put call"].append((t1 - t0) * 1e-3)
        last, last_spin = -1, 0
        for i, rows in enumerate(marks):
            j = bisect.bisect_left(rows, (t0, 0, 0))  # the pong's first ping at or after t0
            if j == len(rows):
                continue
            had, called, returned = rows[j]
            cols["out: hop to the receiver's thread"].append((had - t0) * 1e-3)
            cols["receiver: compute"].append((called - had) * 1e-3)
            cols["back: put call"].append((returned - called) * 1e-3)
            cols["back: put called to the sender's take"].append((replies[i] - called) * 1e-3)
            if called > last:
                last, last_spin = called, called - had
        cols["sender: last take to having all"].append((t2 - max(replies.values())) * 1e-3)
        rt.append((t2 - t0) * 1e-6)
        msg_part.append((t2 - t0 - last_spin) * 1e-6)
    xs, ms = sorted(rt), sorted(msg_part)
    return {
        "median_ms": statistics.median(xs),
        "p90_ms": xs[int(0.9 * (len(xs) - 1))],
        "messaging_ms": statistics.median(ms),
        "messaging_p90_ms": ms[int(0.9 * (len(ms) - 1))],
        "busy_us": busy_us,
        "cpu_us": cpu_us - pongs * busy_us,
        "stages_us": {k: statistics.median(v) for k, v in cols.items() if v},
    }


# the stages of one round trip, a run's (step_trace's names, per fleet) and the raw ping's
STAGES = (
    "out: put call",
    "out: hop to the receiver's thread",
    "receiver: to decoded",
    "receiver: compute",
    "back: put call",
    "back: put called to the sender's take",
    "sender: last take to having all",
)
RUN_STAGES = {
    "sim: world put": "out: put call",
    "world hop": "out: hop to the receiver's thread",
    "of which: to the world decoded": "receiver: to decoded",
    "compute": "receiver: compute",
    "done put": "back: put call",
    "done put called to the sim's take": "back: put called to the sender's take",
    "sim: hand-over to its loop": "sender: last take to having all",
}


def run_stages(trace_dir: Path) -> dict[str, float]:
    """Medians over steps (from :data:`TRACE_FROM`) of a traced run's stages, named as
    :data:`STAGES` (a fleet's stages pooled over the fleets) [us]."""
    procs = load(trace_dir)
    last = max(step for p in procs for _, _, step, _ in p)
    cols = breakdown(procs, TRACE_FROM, last + 1)
    out: dict[str, list[float]] = {k: [] for k in STAGES}
    for name, values in cols.items():
        tail = name.split(": ", 1)[1] if name.startswith("fleet ") else name
        if tail in RUN_STAGES:
            out[RUN_STAGES[tail]] += values
    return {k: statistics.median(v) for k, v in out.items() if v}


def messaging_ms(trace_dir: Path) -> float:
    """Median over steps of the messaging part of a distributed step (module docstring)."""
    procs = load(trace_dir)
    sims = [p for p in procs if any(r[1] == "s_start" for r in p)]
    fleets = [p for p in procs if p not in sims and any(r[1] == "f_start" for r in p)]
    if len(sims) != 1 or not fleets:
        raise SystemExit(f"{trace_dir}: expected one sim's and some fleets' trace files")
    S: dict[int, dict[str, int]] = {}
    for ns, kind, step, _ in sims[0]:
        S.setdefault(step, {})[kind] = ns
    F = []
    for p in fleets:
        f: dict[int, dict[str, int]] = {}
        for ns, kind, step, _ in p:
            if kind != "cb":
                f.setdefault(step, {})[kind] = ns
        F.append(f)
    out = []
    for k, s in S.items():
        if k < TRACE_FROM or not {"s_put0", "s_got"} <= s.keys():
            continue
        answers = [f[k] for f in F if {"f_start", "f_enc", "f_put"} <= f.get(k, {}).keys()]
        if len(answers) != len(F):
            continue
        last = max(answers, key=lambda a: a["f_put"])
        out.append((s["s_got"] - s["s_put0"] - (last["f_enc"] - last["f_start"])) * 1e-6)
    return statistics.median(out)


def cpu_per_step(trace_dir: Path) -> tuple[float, float, float]:
    """CPU ms, voluntary and involuntary context switches per SUMO step of all processes of
    a traced run together (every thread's, Zenoh's too; steps from :data:`TRACE_FROM`):
    each process's counts at its first and last traced step (``cpu`` marks), over the
    steps between, summed over processes. A voluntary switch is a thread blocking (each
    wake-up of a waiting thread is one), an involuntary one a thread losing its core."""
    total = np.zeros(3)
    for p in load(trace_dir):
        at: dict[int, np.ndarray] = {}
        for _, kind, step, key in p:
            if kind == "cpu" and step >= TRACE_FROM and step not in at:
                at[step] = np.array([float(x) for x in key.split()])
        if len(at) >= 2:
            lo, hi = min(at), max(at)
            total += (at[hi] - at[lo]) / (hi - lo)
    return total[0] * 1e-6, total[1], total[2]


def one_run(
    tree: Path,
    fleets: int,
    seconds: float,
    out: Path,
    certs: Path | None = None,
    deadline: float = 60.0,
    zenoh_config: Path | None = None,
    extra_env: dict[str, str] | None = None,
) -> dict:
    """Per-step wall and wait ms and the stepping loop's simulated/wall ratio of one run
    (traced into ``out``/trace), and its deadline misses and SUMO fallbacks (a run with
    any is not the embedded run's co-simulation: its figures are not comparable)."""
    secure = ["--secure", str(certs)] if certs is not None else []
    if fleets:
        secure += ["--deadline", str(deadline)]
    if zenoh_config is not None:
        secure += ["-c", str(zenoh_config)]
    env = {**os.environ, **(extra_env or {}), "COSIM_TRACE": str(out.parent / f"{out.name}-trace")}
    subprocess.run(
        [
            sys.executable,
            "-m",
            "cosim",
            "run",
            "four_way",
            "--quiet",
            "--no-html",  # the page is drawn after the stepping loop: minutes at load 50
            "--until",
            str(seconds),
            "--out",
            str(out),
            "--fleets",
            str(fleets),
            *secure,
        ],
        cwd=tree,
        check=False,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        env=env,
    )
    steps = read_table(out, "steps")
    wall_ms = steps["wall_ms"].to_numpy()
    kinds = read_table(out, "events")["kind"].to_pylist()
    return {
        "faults": sum(k in ("deadline_miss", "fallback_sumo") for k in kinds),
        "wall_ms": wall_ms,
        "wait_ms": steps["wait_ms"].to_numpy(),
        "rtf": seconds / (wall_ms.sum() / 1e3),
        "cpu": cpu_per_step(Path(env["COSIM_TRACE"])),
        "messaging_ms": messaging_ms(Path(env["COSIM_TRACE"])) if fleets else None,
        "stages_us": run_stages(Path(env["COSIM_TRACE"])) if fleets else None,
    }


def summary(fleets, overhead, rtf, wait, own, cpu, switches) -> dict:
    return {
        "cpu_ms_per_step": {str(n): statistics.median(cpu[n]) for n in fleets},
        "switches_per_step": {
            str(n): [statistics.median(s[i] for s in switches[n]) for i in (0, 1)] for n in fleets
        },
        "overhead_ms_per_step": {str(n): statistics.median(overhead[n]) for n in fleets},
        "rtf": {str(n): statistics.median(rtf[n]) for n in fleets},
        "rtf_ratio_to_embedded": {
            str(n): statistics.median(rtf[n]) / statistics.median(rtf[0]) for n in fleets
        },
        "median_wait_ms": {str(n): statistics.median(wait[n]) for n in fleets},
        "median_own_ms": {str(n): statistics.median(own[n]) for n in fleets},
        "rounds": {
            "overhead_ms_per_step": {str(n): overhead[n] for n in fleets},
            "rtf": {str(n): rtf[n] for n in fleets},
            "cpu_ms_per_step": {str(n): cpu[n] for n in fleets},
        },
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--seconds", type=float, default=120.0)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument(
        "--fleets",
        default=",".join(map(str, FLEETS)),
        help="comma-separated fleet counts; 0 (embedded) is always run",
    )
    p.add_argument(
        "--tree",
        action="append",
        help="source tree to run (repeatable; default: this checkout); TREE::FILE runs it "
        "with the Zenoh configuration FILE (cosim run -c FILE, which the sim passes to the "
        "fleets it spawns): the same tree with and without a setting, side by side",
    )
    p.add_argument(
        "--baseline",
        help="a commit or folder (bench/source_tree.py) run before this checkout in the same "
        "rounds: --baseline B is --tree <B's tree> --tree <this checkout> (and any --tree after)",
    )
    p.add_argument("--secure", action="store_true", help="also run each fleet count over TLS")
    p.add_argument(
        "--deadline",
        type=float,
        default=60.0,
        help="wall s a fleet has to answer a step (cosim run --deadline): on a loaded "
        "machine a fleet's first steps with vehicles may take seconds, and a miss hands "
        "its vehicles to SUMO, which makes the run another co-simulation",
    )
    p.add_argument("--json", action="store_true")
    p.add_argument(
        "--pong",
        nargs=6,
        metavar=("ENDPOINT", "INDEX", "BYTES", "BUSY_US", "MARKS", "EXTRA"),
        help=argparse.SUPPRESS,
    )
    args = p.parse_args()
    if args.pong:
        a = args.pong
        return pong(a[0], int(a[1]), int(a[2]), float(a[3]), a[4], a[5])
    load0 = os.getloadavg()
    fleets = tuple(sorted({0, *(int(n) for n in args.fleets.split(","))}))
    trees = args.tree or [str(ROOT)]
    if args.baseline:
        trees = [str(baseline_tree(args.baseline)), str(ROOT), *(args.tree or [])]
    where: dict[str, tuple[Path, Path | None]] = {}  # label -> (source tree, zenoh config)
    envs: dict[str, dict[str, str]] = {}  # label -> environment variables of its runs
    for t in trees:
        path, _, rest = t.partition("::")
        conf, _, var = rest.partition("::")
        where[t] = (Path(path).resolve(), Path(conf).resolve() if conf else None)
        name, eq, value = var.partition("=")
        if var and not (eq and name):
            raise SystemExit(f"--tree {t!r}: expected DIR[::FILE[::NAME=VALUE]]")
        envs[t] = {name: value} if var else {}
    tmp = Path(tempfile.mkdtemp(prefix="lockstep_"))
    certs = None
    tls: dict = {}  # (tree, fleets) -> {"overhead": [...], "rtf": [...], "wait": [...]}
    if args.secure:
        certs = tmp / "certs"
        subprocess.run(
            [sys.executable, "-m", "cosim", "certs", str(certs), "--fleets", str(max(fleets))],
            cwd=where[trees[0]][0],
            check=True,
            stdout=subprocess.DEVNULL,
        )
    data = {
        t: {
            k: {n: [] for n in fleets}
            for k in ("overhead", "rtf", "wait", "own", "messaging", "stages", "cpu", "switches")
        }
        for t in trees
    }
    first_embedded: Path | None = None
    faults: list[str] = []  # runs with deadline misses or SUMO fallbacks
    for r in range(args.repeat):
        for ti, tree in enumerate(trees):
            d = data[tree]
            base = None
            for n in fleets:
                src, zconf = where[tree]
                out = tmp / f"t{ti}-r{r}-f{n}"
                res = one_run(src, n, args.seconds, out, None, args.deadline, zconf, envs[tree])
                if res["faults"]:
                    faults.append(f"{tree} round {r + 1}, {n} fleets: {res['faults']}")
                wall_ms = res["wall_ms"]
                d["rtf"][n].append(res["rtf"])
                d["cpu"][n].append(res["cpu"][0])
                d["switches"][n].append(res["cpu"][1:])
                d["wait"][n].append(float(np.median(res["wait_ms"])))
                d["own"][n].append(float(np.median(wall_ms - res["wait_ms"])))
                if res["messaging_ms"] is not None:
                    d["messaging"][n].append(res["messaging_ms"])
                    d["stages"][n].append(res["stages_us"])
                if n == 0:
                    base = wall_ms
                    first_embedded = first_embedded or tmp / f"t{ti}-r{r}-f{n}"
                m = min(len(base), len(wall_ms))
                d["overhead"][n].append(float(np.median(wall_ms[:m] - base[:m])))
                if certs is None or n == 0:
                    continue
                sec = one_run(
                    src,
                    n,
                    args.seconds,
                    tmp / f"t{ti}-r{r}-f{n}-tls",
                    certs,
                    args.deadline,
                    zconf,
                    envs[tree],
                )
                if sec["faults"]:
                    faults.append(f"{tree} round {r + 1}, {n} fleets tls: {sec['faults']}")
                t = tls.setdefault((tree, n), {"overhead": [], "rtf": [], "wait": [], "tls": []})
                m = min(len(base), len(sec["wall_ms"]))
                t["overhead"].append(float(np.median(sec["wall_ms"][:m] - base[:m])))
                m = min(len(wall_ms), len(sec["wall_ms"]))
                t["tls"].append(float(np.median(sec["wall_ms"][:m] - wall_ms[:m])))
                t["rtf"].append(sec["rtf"])
                t["wait"].append(float(np.median(sec["wait_ms"])))
    results = {
        str(t): summary(
            fleets,
            data[t]["overhead"],
            data[t]["rtf"],
            data[t]["wait"],
            data[t]["own"],
            data[t]["cpu"],
            data[t]["switches"],
        )
        for t in trees
    }
    print(
        f"four_way {args.seconds:g} s, {args.repeat} interleaved rounds (medians); "
        f"{os.cpu_count()} cores shared by the sim and every fleet process"
    )
    for tree in trees:
        res = results[str(tree)]
        if len(trees) > 1:
            print(f"tree {tree}")
        print(
            "  fleets | overhead ms / SUMO step | RTF (stepping loop) | RTF / embedded "
            "| wait ms | own ms | CPU ms | context switches (vol. / invol.) per step, all processes"
        )
        for n in fleets:
            k = str(n)
            print(
                f"  {n:6d} | {res['overhead_ms_per_step'][k]:23.3f} | {res['rtf'][k]:19.1f} | "
                f"{res['rtf_ratio_to_embedded'][k]:14.2f} | {res['median_wait_ms'][k]:7.2f} | "
                f"{res['median_own_ms'][k]:6.2f} | {res['cpu_ms_per_step'][k]:6.2f} | "
                f"{res['switches_per_step'][k][0]:.1f} / {res['switches_per_step'][k][1]:.1f}"
            )
            t = tls.get((tree, n))
            if t is None:
                continue
            rtf = statistics.median(t["rtf"])
            print(
                f"  {k + ' tls':>6} | {statistics.median(t['overhead']):23.3f} | {rtf:19.1f} | "
                f"{rtf / res['rtf']['0']:14.2f} | {statistics.median(t['wait']):7.2f} |"
            )
            res.setdefault("tls_overhead_ms_per_step", {})[k] = statistics.median(t["tls"])
            res.setdefault("tls_rtf", {})[k] = rtf
            res.setdefault("tls_rounds", {})[k] = t["tls"]
        if "tls_overhead_ms_per_step" in res:
            print(
                "  TLS against plain TCP, ms per SUMO step (median of per-step differences, "
                "rounds): "
                + ", ".join(
                    f"{k} fleets {v:.3f} ({', '.join(f'{x:.3f}' for x in res['tls_rounds'][k])})"
                    for k, v in res["tls_overhead_ms_per_step"].items()
                )
            )
    assert first_embedded is not None
    raw: dict[str, dict] = {}
    for n in fleets:
        if n == 0:
            continue
        world_b, done_b = step_payload_sizes(first_embedded, n)
        # the busy pongs compute as long as the first tree's fleets did (median of rounds)
        busy = statistics.median(r["receiver: compute"] for r in data[trees[0]]["stages"][n])
        by_size: dict[str, dict] = {}
        for label, vehicles in (("tiny", 0), *((f"{v} vehicles", v) for v in FLOOR_VEHICLES)):
            out_b, back_b = (
                step_payload_sizes(first_embedded, n, vehicles) if vehicles else (TINY, TINY)
            )
            rt = zenoh_round_trip(n, out_b, back_b, count=FLOOR_PINGS)
            by_size[label] = {
                "world_bytes": out_b,
                "done_bytes": back_b,
                **{k: rt[k] for k in ("median_ms", "p90_ms", "cpu_us")},
            }
        raw[str(n)] = {
            **zenoh_round_trip(n, world_b, done_b),
            "world_bytes": world_b,
            "done_bytes": done_b,
            "busy": zenoh_round_trip(n, world_b, done_b, busy),
            "lowlatency": zenoh_round_trip(n, world_b, done_b, extra=LOWLATENCY),
            "by_size": by_size,
        }
    load1 = os.getloadavg()
    print(
        f"messaging per distributed step against a raw Zenoh round trip (same run; the "
        f"median step's payloads), load average {load0[0]:.1f} -> {load1[0]:.1f}"
    )
    print("  fleets | messaging ms (rounds) | raw round trip ms (p90) | bytes out / back | ratio")
    for n in fleets:
        if n == 0:
            continue
        k, rt = str(n), raw[str(n)]
        for tree in trees:
            m = data[tree]["messaging"][n]
            res = results[str(tree)]
            res.setdefault("messaging_ms", {})[k] = statistics.median(m)
            res.setdefault("messaging_to_raw", {})[k] = statistics.median(m) / rt["median_ms"]
            print(
                f"  {n:6d} | {statistics.median(m):.3f} ({', '.join(f'{x:.3f}' for x in m)}) "
                f"| {rt['median_ms']:.3f} ({rt['p90_ms']:.3f}) | {rt['world_bytes']} / "
                f"{rt['done_bytes']} x {n} | {statistics.median(m) / rt['median_ms']:.2f}"
            )
    print(
        "  the raw round trip by payload size (idle pongs; the target's floor is the median "
        "step's): bytes out / back, round trip, CPU per round trip of all its processes"
    )
    for n in fleets:
        if n == 0:
            continue
        rt = raw[str(n)]
        rows = [("median step (the floor)", rt), *rt["by_size"].items()]
        rows.append(("median step, low-latency transport", {**rt["lowlatency"], "world_bytes":
                     rt["world_bytes"], "done_bytes": rt["done_bytes"]}))  # fmt: skip
        for label, r in rows:
            print(
                f"  {n:6d} | {label:36s} | {r['world_bytes']:6d} / {r['done_bytes']:6d} x {n} B "
                f"| {r['median_ms']:.3f} ms (p90 {r['p90_ms']:.3f}) | CPU {r['cpu_us']:.0f} us"
            )
    print(
        "  (busy pongs: each computes as long as a fleet's median step before it answers, "
        "from its main thread blocked in a FIFO channel; messaging there is the round trip "
        "less the last answer's compute: not the target's floor, evidence beside it)"
    )
    for n in fleets:
        if n == 0:
            continue
        b = raw[str(n)]["busy"]
        print(
            f"  {n:6d} busy pongs ({b['busy_us']:.0f} us): round trip {b['median_ms']:.3f} ms "
            f"(p90 {b['p90_ms']:.3f}), less the compute {b['messaging_ms']:.3f} ms "
            f"(p90 {b['messaging_p90_ms']:.3f})"
        )
    print("the stages of one round trip, medians [us] (a run's: median of its rounds; "
          "a fleet's stages pooled over the fleets)")  # fmt: skip
    for n in fleets:
        if n == 0:
            continue
        cols = [(f"{str(t)[-12:]} run", None, t) for t in trees] + [
            ("raw idle", raw[str(n)]["stages_us"], None),
            ("raw busy", raw[str(n)]["busy"]["stages_us"], None),
        ]
        print(f"  {n} fleet(s) / pong(s) | " + " | ".join(f"{c[0]:>16s}" for c in cols))
        for stage in STAGES:
            cells = []
            for _, st, t in cols:
                if t is not None:
                    vals = [r[stage] for r in data[t]["stages"][n] if stage in r]
                    v = statistics.median(vals) if vals else None
                else:
                    v = st.get(stage)
                cells.append(f"{v:16.0f}" if v is not None else f"{'-':>16s}")
            print(f"  {stage:38s} | " + " | ".join(cells))
        for t in trees:
            results[str(t)].setdefault("stages_us", {})[str(n)] = {
                stage: statistics.median(r[stage] for r in data[t]["stages"][n] if stage in r)
                for stage in STAGES
                if any(stage in r for r in data[t]["stages"][n])
            }
    for tree in trees:
        res = results[str(tree)]
        if "2" in res["overhead_ms_per_step"]:
            over, ratio = res["overhead_ms_per_step"]["2"], res["messaging_to_raw"]["2"]
            print(
                f"  issue 20 targets{' (' + str(tree) + ')' if len(trees) > 1 else ''}: "
                f"overhead per step of 2 fleets {over:.3f} ms <= 1 ms: "
                f"{'met' if over <= 1.0 else 'not met'}; messaging / raw round trip "
                f"{ratio:.2f} <= 2: {'met' if ratio <= 2.0 else 'not met'}"
            )
    for f in faults:
        print(f"  NOT COMPARABLE: deadline misses or SUMO fallbacks in {f}")
    common = {
        "faults": faults,
        "deadline_s": args.deadline,
        "seconds": args.seconds,
        "cpu_count": os.cpu_count(),
        "run_folders": str(tmp),
        "raw_round_trip": raw,
        "raw_zenoh_runtime": os.environ.get("ZENOH_RUNTIME", "zenoh's default"),
        "load_average": [load0[0], load1[0]],
    }
    if args.json:
        if len(trees) == 1:
            print(json.dumps({**results[str(trees[0])], **common}))
        else:
            print(json.dumps({"trees": results, **common}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
