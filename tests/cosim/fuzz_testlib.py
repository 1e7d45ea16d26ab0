"""Deterministic mutations of real bus messages for ``test_fuzz.py`` (not a test module).

A mutation turns a template (a live run's message as a dict of its fields) into one
payload. Every choice comes from ``random.Random(f"{SEED}/{family}/{kind}/{j}")``:
the j-th message of a kind is the same function of its template on every run.
Imported by basename (pytest's ``prepend`` import mode puts this folder on ``sys.path``).

Families: ``world``, ``plan``, ``end`` (counted by every fleet), ``done`` (a fleet's
answer, counted by the sim) and ``state`` (one row of an answer that passed the answer's
own checks, counted by the sim under the answer's key). A row has no header of its own
(schema 2: the answer's run, step and fleet are its rows'), so a row cannot be stale,
future or of a foreign run by itself.
"""

from __future__ import annotations

import functools
import math
import random

import msgspec

from cosim.bus import messages as msg

SEED = 23
ORACLE = "(decoded)"  # random bytes: the reason the codec gives (malformed or invalid)
MALFORMED = {  # kind -> reason, for every family whose payload is decoded by the receiver
    "random_bytes": ORACLE,
    "truncated": "malformed",
    "wrong_schema": "schema",
    "missing_field": "missing_field",
    "wrong_type": "invalid",
    "non_finite": "non_finite",
    "oversized": "too_large",
    "foreign_run": "foreign_run",
}
# (family, kind) -> the reason the receiving node must count. Kinds that do not apply to a
# family are absent: a world or plan from the own run with a future step or revision is
# indistinguishable from the sim's or planner's own (no identity on the bus: issue 22);
# so is an end of the own run at a current step (it ends the run).
TABLE: dict[tuple[str, str], str] = {
    **{("world", k): r for k, r in MALFORMED.items()},
    ("world", "stale"): "stale",  # world k with an older step: every fleet handled k - 1
    ("world", "duplicate"): "stale",  # world k - 1 replayed (the fleet counts it stale)
    **{("plan", k): r for k, r in MALFORMED.items()},
    ("plan", "stale"): "duplicate",  # a held plan with a lower revision
    ("plan", "duplicate"): "duplicate",  # a held plan replayed
    ("plan", "wrong_vehicle"): "wrong_vehicle",  # on vehicle/<a>/plan, a plan for b
    **{("end", k): r for k, r in MALFORMED.items()},
    ("end", "stale"): "stale",  # step older than the last world every fleet handled
    **{("done", k): r for k, r in MALFORMED.items()},
    ("done", "stale"): "stale",  # step < k: also fleet-1's real answer to k - 1 replayed
    ("done", "future"): "future",
    ("done", "duplicate"): "duplicate",  # a second answer to step k of the same fleet
    ("done", "wrong_fleet"): "wrong_fleet",  # fleet field differs from the key's fleet
    ("state", "duplicate"): "duplicate",  # a second state of a vehicle in one answer
    ("state", "not_controlled"): "not_controlled",
    ("state", "not_owner"): "not_owner",  # a fleet answering for another fleet's vehicle
    ("state", "implausible_speed"): "implausible_speed",
    ("state", "teleport_jump"): "implausible_jump",
}
TYPES = {"world": msg.World, "plan": msg.Plan, "end": msg.RunEnd, "done": msg.FleetDone}
# arrays whose every value must be finite (messages._finite, messages._finite_column)
FINITE = {
    "world": ("X", "U"),
    "plan": ("path_breaks", "path_coefficients", "profile_breaks", "profile_coefficients"),
    "done": ("states",),  # its first DONE_FINITE columns (x .. ref_y) of every row
}
BAD_SCHEMAS = (0, 1, 3, -1, 255, 2**31, -(2**63))
NON_FINITE = (math.nan, math.inf, -math.inf)


def rng(family: str, kind: str, j: int) -> random.Random:
    """The generator of the j-th message of ``kind`` in ``family``."""
    return random.Random(f"{SEED}/{family}/{kind}/{j}")


@functools.cache
def required(struct: type) -> list[str]:
    return [f.name for f in msgspec.structs.fields(struct) if f.required]


def _wrong(value, r: random.Random):
    """A value no field of ``value``'s type accepts (msgspec takes an int for a float)."""
    if isinstance(value, bytes):  # a binary column
        return r.choice(["wrong", 7, [1.0], {"not": "this"}, True])
    if isinstance(value, str):
        return r.choice([7, 2.5, [], {}, True])
    if isinstance(value, bool):
        return r.choice(["yes", 1.5, []])
    if isinstance(value, list) and value and r.random() < 0.5:
        return [_wrong(value[0], r), *value[1:]]  # inside the list
    return r.choice(["wrong", [["x"]], {"not": "this"}] if not isinstance(value, list) else ["x"])


def decode_reason(family: str, payload: bytes) -> str | None:
    """The reason the receiving node gives ``payload`` (None if it decodes)."""
    try:
        msg.decode(TYPES[family], payload)
    except msg.MessageError as exc:
        return msg.reason(exc)
    return None


def malformed(family: str, kind: str, j: int, template: dict) -> bytes:
    """The j-th payload of a decode-level ``kind`` from ``template`` (fields of one message)."""
    r = rng(family, kind, j)
    encoded = msgspec.msgpack.encode(template)
    t = {**template}
    target = t
    struct = TYPES[family]
    if kind == "random_bytes":
        return r.randbytes(r.randrange(301))
    if kind == "truncated":
        return encoded[: r.randrange(len(encoded))]
    if kind == "wrong_schema":
        target["schema"] = r.choice(BAD_SCHEMAS)
    elif kind == "missing_field":
        del target[r.choice(required(struct))]
    elif kind == "wrong_type":
        name = r.choice(sorted(target))
        target[name] = _wrong(target[name], r)
    elif kind == "non_finite":
        if family == "end":
            t["t"] = r.choice(NON_FINITE)
        else:
            name = r.choice(FINITE[family])
            column = isinstance(target[name], bytes)
            values = msg.floats(target[name]).tolist() if column else list(target[name])
            if family == "done":  # a column that must be finite, in any row
                rows = len(values) // msg.DONE_WIDTH
                at = r.randrange(rows) * msg.DONE_WIDTH + r.randrange(msg.DONE_FINITE)
            else:
                at = r.randrange(len(values))
            values[at] = r.choice(NON_FINITE)
            target[name] = msg.pack(values) if column else values
    elif kind == "oversized":  # an oversized field (any payload over MAX_PAYLOAD is refused)
        t["run"] = "x" * (msg.MAX_PAYLOAD + 1)
    elif kind == "foreign_run":
        t["run"] = f"{t['run']}{r.choice(['-', '.', ' ', 'x', '/'])}{r.randrange(1000)}"
    else:
        raise ValueError(f"{kind!r} is not a decode-level kind")
    return msgspec.msgpack.encode(t)
