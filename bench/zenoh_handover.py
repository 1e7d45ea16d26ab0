"""Where a lockstep round trip's time goes between Zenoh and a node's Python loop.

    python bench/zenoh_handover.py [--pongs 2] [--pings 1000] [--repeat 3] [--json]

One ping session (listening on loopback TCP, as the sim does) and ``--pongs`` pong
processes (each its own session connected to it, as the fleets are). A round: the
ping thread puts a payload of a world's size and waits until every pong answered
with a done's size (``--out-bytes`` / ``--back-bytes``). Variants, interleaved in
``--repeat`` rounds (median over pings of each round, then the median of the rounds):

* ``pong`` (how a pong answers):
  ``callback``: from its subscriber callback (the floor, what lockstep.py calls raw);
  ``queue``: the callback hands ``(key, bytes)`` to a ``queue.SimpleQueue`` and the
  main thread, blocked in ``get(timeout)``, answers (the fleet node until now);
  ``fifo``: the main thread is blocked in a Zenoh FIFO channel's ``recv`` (no Python
  callback thread at all) and answers;
* ``ping`` (how the putting thread learns every answer is in):
  ``event``: the reply callback queues the payload and sets a ``threading.Event`` the
  thread waits on (the sim until now); ``fifo``: the thread blocks in a FIFO
  channel's ``recv``;
* ``express``: the publishers declared with ``express=True`` (no batching wait);
* ``lowlatency``: every session with ``transport/unicast/lowlatency: true``
  (QoS off, as Zenoh requires for it).

Also timed in this process (median of 2000 calls): the decode and encode of a
World and a FleetDone of these sizes' vehicle counts with :mod:`cosim.bus.messages`.
"""

from __future__ import annotations

import argparse
import json
import os
import queue
import statistics
import subprocess
import sys
import threading
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.bus.config import BusConfig, free_port  # noqa: E402

PING_KEY, PONG_KEY = "handover/ping", "handover/pong"
WARM = 100
LOWLATENCY = {"transport/unicast/lowlatency": "true", "transport/unicast/qos/enabled": "false"}


def _config(endpoint: str, listen: bool, lowlatency: bool):
    extra = dict(LOWLATENCY) if lowlatency else {}
    if listen:
        return BusConfig(listen=(endpoint,), extra=extra).to_zenoh()
    return BusConfig(connect=(endpoint,), listen=(), extra=extra).to_zenoh()


def pong(endpoint: str, index: int, reply_bytes: int, how: str, express: bool, low: bool) -> int:
    import zenoh

    session = zenoh.open(_config(endpoint, False, low))
    pub = session.declare_publisher(
        f"{PONG_KEY}/{index}", congestion_control=zenoh.CongestionControl.BLOCK, express=express
    )
    reply = bytes(reply_bytes)
    stop = threading.Event()
    if how == "callback":
        session.declare_subscriber(PING_KEY, lambda _s: pub.put(reply))
    elif how == "queue":
        q: queue.SimpleQueue = queue.SimpleQueue()
        session.declare_subscriber(
            PING_KEY, lambda s: q.put((str(s.key_expr), s.payload.to_bytes()))
        )

        def loop() -> None:
            while not stop.is_set():
                try:
                    q.get(timeout=0.2)
                except queue.Empty:
                    continue
                pub.put(reply)

        threading.Thread(target=loop, daemon=True).start()
    else:  # fifo
        sub = session.declare_subscriber(PING_KEY, zenoh.handlers.FifoChannel(64))

        def loop() -> None:
            while True:
                try:
                    s = sub.recv()
                except Exception:  # the session closed under it
                    return
                s.payload.to_bytes()
                pub.put(reply)

        threading.Thread(target=loop, daemon=True).start()
    sys.stdin.read()  # until the parent closes the pipe
    stop.set()
    session.close()
    return 0


def round_trips(pongs: int, out_b: int, back_b: int, pong_how: str, ping_how: str,
                express: bool, low: bool, pings: int) -> list[float]:  # fmt: skip
    import zenoh

    endpoint = f"tcp/127.0.0.1:{free_port()}"
    session = zenoh.open(_config(endpoint, True, low))
    got: set[str] = set()
    all_in = threading.Event()
    q: queue.SimpleQueue = queue.SimpleQueue()
    fifo = None
    if ping_how == "event":

        def on_reply(sample) -> None:
            q.put((str(sample.key_expr), sample.payload.to_bytes()))
            all_in.set()

        session.declare_subscriber(f"{PONG_KEY}/*", on_reply)
    else:
        fifo = session.declare_subscriber(f"{PONG_KEY}/*", zenoh.handlers.FifoChannel(64))

    def wait_all(timeout: float) -> bool:
        end = time.monotonic() + timeout
        while len(got) < pongs:
            if fifo is not None:
                s = fifo.try_recv()
                if s is None:
                    if time.monotonic() > end:
                        return False
                    s = fifo.recv()  # blocks; the warm-up loop below bounds this
                got.add(str(s.key_expr))
                s.payload.to_bytes()
                continue
            all_in.clear()
            while True:
                try:
                    key, _ = q.get_nowait()
                except queue.Empty:
                    break
                got.add(key)
            if len(got) >= pongs:
                break
            if not all_in.wait(max(0.0, end - time.monotonic())):
                return False
        return True

    pub = session.declare_publisher(
        PING_KEY, congestion_control=zenoh.CongestionControl.BLOCK, express=express
    )
    cmd = [sys.executable, __file__, "--pong", endpoint, "", str(back_b), pong_how,
           str(int(express)), str(int(low))]  # fmt: skip
    procs = []
    for i in range(pongs):
        cmd[4] = str(i)
        procs.append(subprocess.Popen(list(cmd), stdin=subprocess.PIPE, cwd=ROOT))
    payload = bytes(out_b)
    times: list[float] = []
    try:
        # until every pong is connected and matched: puts answered by all
        end = time.monotonic() + 60.0
        while True:
            if bool(pub.matching_status.matching):  # type: ignore[attr-defined]
                # every pong subscribed? count distinct answers to one put
                got.clear()
                pub.put(payload)
                time.sleep(0.2)
                if fifo is not None:
                    while (s := fifo.try_recv()) is not None:
                        got.add(str(s.key_expr))
                else:
                    while True:
                        try:
                            got.add(q.get_nowait()[0])
                        except queue.Empty:
                            break
                if len(got) == pongs:
                    break
            if time.monotonic() > end:
                raise SystemExit(f"{pongs} pong(s) did not answer within 60 s")
            time.sleep(0.05)
        for i in range(WARM + pings):
            got.clear()
            t0 = time.perf_counter()
            pub.put(payload)
            if not wait_all(5.0):
                raise SystemExit(f"ping {i}: no answer from every pong within 5 s")
            if i >= WARM:
                times.append((time.perf_counter() - t0) * 1e3)
    finally:
        for p in procs:
            p.stdin.close()  # type: ignore[union-attr]
            p.wait(timeout=30)
        session.close()
    return times


def codec_us(n_world: int, n_done: int) -> dict[str, float]:
    """Median us of decode/encode of a World of ``n_world`` vehicles and a FleetDone of
    ``n_done`` (synthetic but complete messages)."""
    from cosim.bus import messages as msg
    from cosim.bus.codecs import done_of_states

    world = msg.World(
        schema=msg.SCHEMA, run="r", step=1, t=0.1, ids=[f"v{i}" for i in range(n_world)],
        automated=msg.pack([True] * n_world, msg.FLAG),
        controlled=msg.pack([True] * n_world, msg.FLAG), X=msg.pack([0.5] * (6 * n_world)),
        U=msg.pack([0.1] * (2 * n_world)), movement=["N_S"] * n_world,
        s=msg.pack([1.0] * n_world), lane=["e_0"] * n_world, size=msg.pack([4.5, 1.8] * n_world),
        revisions={f"v{i}": 1 for i in range(n_world)},
    )  # fmt: skip
    state = msg.VehicleState(
        schema=msg.SCHEMA, run="r", step=1, t=0.1, id="v", fleet="fleet-1", X=[0.5] * 6,
        U=[0.1] * 2, udot=[0.0] * 2, plan_revision=1, reference=[0.0, 0.0],
        error=[0.0] * 3, filter=msg.FilterStats(), nr_us=3.0, qp_us=2.0,
    )  # fmt: skip
    done = done_of_states("r", 1, 0.1, "fleet-1", [state] * n_done)
    out = {}
    for name, m, kind in (("world", world, msg.World), ("done", done, msg.FleetDone)):
        b = msg.encode(m)
        for op, f in (("encode", lambda m=m: msg.encode(m)),
                      ("decode", lambda b=b, kind=kind: msg.decode(kind, b))):  # fmt: skip
            ts = []
            for _ in range(2000):
                t0 = time.perf_counter_ns()
                f()
                ts.append(time.perf_counter_ns() - t0)
            out[f"{name}_{op}_us"] = statistics.median(ts) * 1e-3
        out[f"{name}_bytes"] = len(b)
    return out


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--pongs", type=int, default=2)
    p.add_argument("--pings", type=int, default=1000)
    p.add_argument("--repeat", type=int, default=3)
    p.add_argument("--out-bytes", type=int, default=1500)
    p.add_argument("--back-bytes", type=int, default=2000)
    p.add_argument(
        "--variants",
        default="callback/event,queue/event,fifo/event,queue/fifo,fifo/fifo,"
        "fifo/fifo+express,fifo/fifo+lowlatency,queue/event+lowlatency",
        help="comma-separated PONG/PING[+express][+lowlatency]",
    )
    p.add_argument("--json", action="store_true")
    p.add_argument("--pong", nargs=6, help=argparse.SUPPRESS)
    args = p.parse_args()
    if args.pong:
        e, i, b, how, x, low = args.pong
        return pong(e, int(i), int(b), how, x == "1", low == "1")
    load0 = os.getloadavg()[0]
    variants = args.variants.split(",")
    res: dict[str, list[float]] = {v: [] for v in variants}
    p90: dict[str, list[float]] = {v: [] for v in variants}
    for _ in range(args.repeat):
        for v in variants:
            base, *flags = v.split("+")
            pong_how, ping_how = base.split("/")
            xs = sorted(
                round_trips(
                    args.pongs,
                    args.out_bytes,
                    args.back_bytes,
                    pong_how,
                    ping_how,
                    "express" in flags,
                    "lowlatency" in flags,
                    args.pings,
                )
            )
            res[v].append(statistics.median(xs))
            p90[v].append(xs[int(0.9 * (len(xs) - 1))])
    codec = codec_us(20, 10)
    load1 = os.getloadavg()[0]
    print(
        f"{args.pongs} pong(s), {args.out_bytes} B out / {args.back_bytes} B back, "
        f"{args.pings} pings x {args.repeat} rounds, load average {load0:.1f} -> {load1:.1f}"
    )
    ref = statistics.median(res[variants[0]])
    print(f"  {'pong/ping variant':32s} | median ms (rounds)            | p90 ms | / {variants[0]}")
    out = {}
    for v in variants:
        m = statistics.median(res[v])
        out[v] = {"median_ms": m, "rounds": res[v], "p90_ms": statistics.median(p90[v])}
        rounds = ", ".join(f"{x:.3f}" for x in res[v])
        print(f"  {v:32s} | {m:.3f} ({rounds:22s}) | {out[v]['p90_ms']:.3f} | {m / ref:.2f}")
    print("  codec (20-vehicle World, 10-vehicle FleetDone): " + ", ".join(
        f"{k} {v:.1f}" if k.endswith("us") else f"{k} {v}" for k, v in codec.items()))  # fmt: skip
    if args.json:
        print(json.dumps({"variants": out, "codec": codec, "load_average": [load0, load1]}))
    return 0


if __name__ == "__main__":
    sys.exit(main())
