"""Whether a Zenoh transport delivers every reliable sample of a burst: default and low-latency.

    python bench/zenoh_burst_loss.py [--sizes 30000,60000,70000] [--count 400] [--pause 0]
                                     [--repeat 2]

Two sessions of this process over loopback TCP (one listening, one connected, as the
sim and a fleet), a publisher with reliable, blocking congestion control (the bus's,
:class:`cosim.bus.session.Publisher`) and a subscriber counting what arrives. Per round
and transport, ``--count`` puts of sizes drawn from ``--sizes`` (seeded), ``--pause``
seconds apart, then 2 s for the last ones. Prints per transport and round the samples
sent, received, and the missing ones by size; exits 1 if any transport lost any.
"""

from __future__ import annotations

import argparse
import json
import random
import sys
import time
from collections import Counter
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from cosim.bus.config import BusConfig, free_port  # noqa: E402

LOWLATENCY = {"transport/unicast/lowlatency": "true", "transport/unicast/qos/enabled": "false"}


def burst(extra: dict[str, str], sizes: list[int], count: int, pause: float, seed: int) -> dict:
    import zenoh

    endpoint = f"tcp/127.0.0.1:{free_port()}"
    a = zenoh.open(BusConfig(listen=(endpoint,), extra=extra).to_zenoh())
    b = zenoh.open(BusConfig(connect=(endpoint,), listen=(), extra=extra).to_zenoh())
    got: list[int] = []
    try:
        b.declare_subscriber("burst/k", lambda s: got.append(len(s.payload.to_bytes())))
        pub = a.declare_publisher(
            "burst/k",
            congestion_control=zenoh.CongestionControl.BLOCK,
            reliability=zenoh.Reliability.RELIABLE,
        )
        end = time.monotonic() + 10.0
        while not pub.matching_status.matching:  # type: ignore[attr-defined]
            if time.monotonic() > end:
                raise SystemExit("the subscriber did not match within 10 s")
            time.sleep(0.05)
        rng = random.Random(seed)
        sent = [rng.choice(sizes) for _ in range(count)]
        for n in sent:
            pub.put(bytes(n))
            if pause:
                time.sleep(pause)
        time.sleep(2.0)
    finally:
        b.close()
        a.close()
    cs, cg = Counter(sent), Counter(got)
    return {
        "sent": len(sent),
        "received": len(got),
        "missing_by_size": {k: cs[k] - cg[k] for k in sorted(cs) if cs[k] != cg[k]},
    }


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    p.add_argument("--sizes", default="30000,60000,70000", help="payload bytes, comma-separated")
    p.add_argument("--count", type=int, default=400)
    p.add_argument("--pause", type=float, default=0.0, help="seconds between puts")
    p.add_argument("--repeat", type=int, default=2)
    p.add_argument("--json", action="store_true")
    args = p.parse_args()
    try:
        sizes = [int(x) for x in args.sizes.split(",")]
    except ValueError:
        raise SystemExit(f"--sizes {args.sizes!r}: expected comma-separated byte counts") from None
    out: dict[str, list[dict]] = {"default": [], "lowlatency": []}
    for r in range(args.repeat):
        for name, extra in (("default", {}), ("lowlatency", LOWLATENCY)):
            res = burst(extra, sizes, args.count, args.pause, seed=r)
            out[name].append(res)
            print(
                f"round {r + 1} {name:10s}: sent {res['sent']}, received {res['received']}, "
                f"missing by size {res['missing_by_size'] or 'none'}"
            )
    if args.json:
        print(json.dumps(out))
    return 1 if any(r["missing_by_size"] for rs in out.values() for r in rs) else 0


if __name__ == "__main__":
    sys.exit(main())
