"""Typed messages of the bus and their codec (msgspec, MessagePack).

Every message carries ``schema`` (:data:`SCHEMA`), ``run``, ``step`` and the
simulated time ``t`` [s]. Decoding validates types, array lengths and
finiteness and raises :class:`~cosim.errors.MessageError` naming the message
type and the field; a node counts and drops such a message (it never crashes a
node, never moves a vehicle).

The numeric columns of the per-step messages (:class:`World`, :class:`FleetDone`)
are binary: little-endian float64 (:data:`F64`), int64 (:data:`I64`) or one byte per
flag (:data:`FLAG`, 0 or 1) in a MessagePack ``bin``, rows of a fixed width one after
the other; :func:`pack` writes one, :func:`floats` / :func:`ints` / :func:`flags` read
one as a (read-only) numpy array without a Python float per value.

Units: positions [m], angles [rad] counter-clockwise from east, speeds [m/s],
plant state ``X = (x, y, psi, vx, vy, omega)`` of the centre of gravity, input
``U = (a [m/s^2], delta [rad])``, rate ``udot = (jerk [m/s^3], steering rate [rad/s])``.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Sequence, Sized
from typing import TypeVar

import msgspec
import numpy as np

from cosim.errors import MessageError

SCHEMA = 2  # 2: binary columns in World and FleetDone (1: lists, FleetDone a VehicleState each)
MAX_PAYLOAD = 4 * 1024 * 1024  # bytes: larger payloads are rejected before decoding
N_STATE = 6
N_INPUT = 2


def _finite(name: str, values: Sequence[float]) -> None:
    if math.isfinite(sum(values)):  # fast path: any NaN or infinity makes the sum non-finite
        return
    bad = next((v for v in values if not math.isfinite(v)), None)
    if bad is not None:  # else finite values whose sum overflowed
        raise ValueError(f"{name} contains {bad!r}: expected finite numbers")


def _length(name: str, values: Sized, n: int) -> None:
    if len(values) != n:
        raise ValueError(f"{name} has {len(values)} values: expected {n}")


F64 = np.dtype("<f8")
I64 = np.dtype("<i8")
FLAG = np.dtype(np.bool_)
_KIND = {F64: "float64", I64: "int64", FLAG: "flag"}
_STRUCT = {F64: "d", I64: "q", FLAG: "?"}


def pack(values: object, dtype: np.dtype = F64) -> bytes:
    """The binary column of ``values`` (any array-like; rows flattened in C order)."""
    if isinstance(values, np.ndarray) and values.dtype == dtype:
        return values.tobytes()  # C order whatever the strides
    if isinstance(values, (list, tuple)) and dtype in _STRUCT:  # flat: no array needed
        if dtype is FLAG:
            return bytes(map(bool, values))  # one byte 0 or 1 each
        try:
            return struct.pack(f"<{len(values)}{_STRUCT[dtype]}", *values)
        except struct.error:
            pass  # nested rows, or values struct does not take: numpy's conversion
    return np.asarray(values, dtype=dtype).tobytes()


def floats(data: bytes, width: int = 0) -> np.ndarray:
    """A float64 column as a read-only array: (n,) with ``width`` 0, else (n, width)."""
    a = np.frombuffer(data, F64)
    return a.reshape(-1, width) if width else a


def ints(data: bytes, width: int = 0) -> np.ndarray:
    """An int64 column as a read-only array: (n,) with ``width`` 0, else (n, width)."""
    a = np.frombuffer(data, I64)
    return a.reshape(-1, width) if width else a


def flags(data: bytes) -> np.ndarray:
    """A flag column as a read-only (n,) bool array."""
    return np.frombuffer(data, FLAG)


def _size(name: str, data: bytes, count: int, dtype: np.dtype = F64) -> None:
    """A ValueError naming ``name`` unless ``data`` holds ``count`` values of ``dtype``."""
    if len(data) != count * dtype.itemsize:
        raise ValueError(
            f"{name} has {len(data)} bytes: expected {count} {_KIND[dtype]} values"
            f" ({count * dtype.itemsize} bytes)"
        )
    if dtype is FLAG and data.translate(None, b"\x00\x01"):
        raise ValueError(f"{name} contains a byte other than 0 and 1: expected flags")


_ONES = np.ones(4096)


def _all_finite(a: np.ndarray) -> bool:
    """Whether every value of the 1-d float64 ``a`` is finite: a NaN or an infinity makes
    the sum non-finite (a BLAS dot with ones, a third of ``np.isfinite(a).all()``'s cost
    on a step's few hundred values); a sum of finite values that overflowed (near 1e308)
    is checked exactly."""
    ones = _ONES[: a.size] if a.size <= _ONES.size else np.ones(a.size)
    if math.isfinite(a.dot(ones)):
        return True
    return bool(np.isfinite(a).all())


def _finite_columns(fields: dict[str, bytes]) -> None:
    """A ValueError naming the first field of ``fields`` (float64 columns) with a NaN or
    an infinity; one check for all of them when there is none."""
    if _all_finite(np.frombuffer(b"".join(fields.values()), F64)):
        return
    for name, data in fields.items():
        a = np.frombuffer(data, F64)
        bad = np.flatnonzero(~np.isfinite(a))
        if bad.size:
            raise ValueError(f"{name} contains {float(a[bad[0]])!r}: expected finite numbers")


class Header(msgspec.Struct, kw_only=True, forbid_unknown_fields=True):
    """Fields every message carries."""

    schema: int
    run: str
    step: int
    t: float

    def __post_init__(self) -> None:
        if self.schema != SCHEMA:
            raise ValueError(f"schema = {self.schema}: expected {SCHEMA}")
        if self.step < 0:
            raise ValueError(f"step = {self.step}: expected >= 0")
        if not math.isfinite(self.t):
            raise ValueError(f"t = {self.t!r}: expected a finite time")


class Join(msgspec.Struct, forbid_unknown_fields=True):
    """An automated vehicle handed to the fleets at this step."""

    id: str
    movement: str
    fleet: str


class World(Header, kw_only=True):
    """World snapshot after SUMO step ``step`` (time ``t``): every vehicle.

    Rows are aligned: vehicle ``i`` is ``ids[i]``, its plant state is
    ``X[6 i : 6 i + 6]`` and its input ``U[2 i : 2 i + 2]``. Automated vehicles
    carry their fleet-integrated state; SUMO-driven ones the kinematic state
    derived from SUMO (``vy = 0``, ``delta`` from the yaw rate).
    ``movement`` is the junction movement (empty if none), ``s`` the arc length
    of the reference point along it (NaN allowed only when ``movement`` is empty).
    ``revisions`` is the current plan revision of every planned vehicle once the
    planner has handled this snapshot: the sim runs the planner before it publishes
    the world, so every plan a revision names was published before it.
    ``fallback`` (empty, or one flag per vehicle) marks the automated vehicles whose
    safety filter took its fallback (INFEASIBLE) in step ``step - 1``: fleets do not
    count on them for a share of a pair's correction (docs/safety_filter.md section 5).
    ``lane`` (empty, or one SUMO lane id per vehicle, ``""`` when SUMO reports none) and
    ``size`` (empty, or length and width [m] per vehicle) are what a fleet needs to relate
    each pair by the relation rule (:mod:`cosim.safety.rule`); without them every pair
    gets the filter's spacing row.
    """

    ids: list[str]
    automated: bytes  # flag per vehicle
    controlled: bytes  # flag per vehicle
    X: bytes  # float64, 6 per vehicle
    U: bytes  # float64, 2 per vehicle
    movement: list[str]
    s: bytes  # float64 per vehicle
    joined: list[Join] = []
    left: list[str] = []
    revisions: dict[str, int] = {}
    fallback: bytes = b""  # empty, or a flag per vehicle
    lane: list[str] = []
    size: bytes = b""  # empty, or float64 length and width per vehicle

    def __post_init__(self) -> None:
        super().__post_init__()
        n = len(self.ids)
        _size("automated", self.automated, n, FLAG)
        _size("controlled", self.controlled, n, FLAG)
        _length("movement", self.movement, n)
        _size("s", self.s, n)
        if self.fallback:
            _size("fallback", self.fallback, n, FLAG)
        if self.lane:
            _length("lane", self.lane, n)
        _size("X", self.X, N_STATE * n)
        _size("U", self.U, N_INPUT * n)
        if self.size:
            _size("size", self.size, 2 * n)
        # one check for every float column when all are finite (s usually is: NaN only
        # off the movements); else each on its own, s against its movements
        if not _all_finite(np.frombuffer(b"".join((self.X, self.U, self.size, self.s)), F64)):
            _finite_columns({"X": self.X, "U": self.U, "size": self.size})
            s = np.frombuffer(self.s, F64)
            for i in np.flatnonzero(~np.isfinite(s)).tolist():
                if self.movement[i]:
                    m = self.movement[i]
                    raise ValueError(
                        f"s[{i}] = {float(s[i])!r} for movement {m!r}: expected a finite arc length"
                    )
        # lengths and widths > 0 (finite here): no sign bit set (the high byte of each
        # little-endian float64) and no +0.0 (eight zero bytes) is that without an array
        if self.size and (max(self.size[7::8]) >= 0x80 or bytes(8) in self.size):
            size = np.frombuffer(self.size, F64)
            bad = np.flatnonzero(~(size > 0.0))
            if bad.size:
                raise ValueError(
                    f"size contains {float(size[bad[0]])!r}: expected lengths and widths > 0 m"
                )


class Plan(Header, kw_only=True):
    """Reference trajectory of one vehicle (:meth:`planner.Trajectory.to_arrays`)."""

    id: str
    revision: int
    status: str
    arrival_time: float
    path_breaks: list[float]
    path_coefficients: list[float]  # (4, n, 2) row-major
    profile_breaks: list[float]
    profile_coefficients: list[float]  # (4, m) row-major

    def __post_init__(self) -> None:
        super().__post_init__()
        n = len(self.path_breaks) - 1
        m = len(self.profile_breaks) - 1
        if n < 1 or m < 1:
            raise ValueError("path_breaks and profile_breaks need at least 2 values each")
        _length("path_coefficients", self.path_coefficients, 8 * n)
        _length("profile_coefficients", self.profile_coefficients, 4 * m)
        for name in ("path_breaks", "path_coefficients", "profile_breaks", "profile_coefficients"):
            _finite(name, getattr(self, name))


class PlannerDone(Header, kw_only=True):
    """The planner of ``junction`` planned step ``step``: the plan revision of every
    vehicle it plans, its new plans of the step (each an encoded :class:`Plan`, which the
    sim checks and publishes on ``vehicle/<id>/plan``: only the sim may publish plans)
    and its events ``[vehicle, kind, detail]`` for the sim's record."""

    junction: str
    revisions: dict[str, int] = {}
    plans: list[bytes] = []
    events: list[list[str]] = []


class RunEnd(Header, kw_only=True):
    """The sim ends the run (fleets and dashboards may leave)."""

    reason: str


class FilterStats(msgspec.Struct, forbid_unknown_fields=True, kw_only=True):
    """Safety-filter activity of one vehicle over the substeps of one SUMO step."""

    active: int = 0  # substeps with the QP output different from the nominal
    hold: int = 0  # substeps held at standstill by the standstill rule (cbf HOLD)
    infeasible: int = 0  # substeps that took the documented fallback
    invalid: int = 0  # substeps with non-finite data
    intervention: float = 0.0  # max |udot - udot_nominal| (jerk [m/s^3] weighted as in the QP)
    slack: float = 0.0  # max slack used
    barrier: float = math.inf  # min spacing barrier h1 over the substeps (inf: no neighbour)
    distance: float = math.inf  # min distance to a neighbour seen by the filter [m]


class VehicleState(Header, kw_only=True):
    """Full state of one automated vehicle at time ``t`` (after step ``step - 1``).

    Complete, so that any fleet can resume the vehicle from it: plant ``X``,
    input ``U`` (the tracker's memory), last rate ``udot`` and the plan revision.
    A fleet publishes it on ``vehicle/<id>/state`` while someone listens there (the
    sim reads the same rows from the fleet's :class:`FleetDone`).
    """

    id: str
    fleet: str
    X: list[float]
    U: list[float]
    udot: list[float]
    plan_revision: int
    reference: list[float]  # r(t) [m]
    error: list[float]  # (position, lateral, longitudinal) error against r(t) [m]
    filter: FilterStats
    nr_us: float  # tracker compute per vehicle-substep [us]
    qp_us: float  # filter compute per vehicle-substep [us]

    def __post_init__(self) -> None:
        super().__post_init__()
        for name, n in (("X", N_STATE), ("U", N_INPUT), ("udot", N_INPUT), ("reference", 2)):
            values = getattr(self, name)
            _length(name, values, n)
            _finite(name, values)
        _length("error", self.error, 3)


# FleetDone.states' columns, per vehicle: plant X, input U, last rate udot, the plan
# revision, the reference r(t) [m], the error (position, lateral, longitudinal) against it
# [m], the safety filter's active / hold / infeasible / invalid substeps and its max
# intervention, max slack, min barrier and min distance (FilterStats)
DONE_COLUMNS = (
    "x", "y", "psi", "vx", "vy", "omega", "a", "delta", "jerk", "steer_rate",
    "plan_revision", "ref_x", "ref_y", "err_pos", "err_lat", "err_lon",
    "cbf_active", "cbf_hold", "cbf_infeasible", "cbf_invalid",
    "cbf_intervention", "cbf_slack", "cbf_barrier", "cbf_distance",
)  # fmt: skip
DONE_WIDTH = len(DONE_COLUMNS)
DONE_FINITE = 13  # x .. ref_y must be finite; errors may be NaN, barrier and distance inf


class FleetDone(Header, kw_only=True):
    """A fleet answered step ``step``: the states of all its vehicles after the step
    (time ``t``), one row of ``states`` per vehicle of ``ids``.

    ``states`` is a float64 column of :data:`DONE_WIDTH` per vehicle, the columns of
    :data:`DONE_COLUMNS` (the vehicle table's names; the plan revision and the substep
    counts are integers, exact in float64); ``nr_us`` / ``qp_us``: the fleet's tracker and
    filter compute per vehicle-substep [us] this step. One message per fleet and step is
    what the sim waits for; the same state also goes out on each vehicle's own key as a
    :class:`VehicleState` while someone listens there.
    """

    fleet: str
    ids: list[str]
    states: bytes  # float64, DONE_WIDTH per vehicle
    nr_us: float
    qp_us: float

    def __post_init__(self) -> None:
        super().__post_init__()
        n = len(self.ids)
        _size("states", self.states, DONE_WIDTH * n)
        head = np.frombuffer(self.states, F64).reshape(n, DONE_WIDTH)[:, :DONE_FINITE]
        if not _all_finite(head.dot(_ONES[:DONE_FINITE])) and not np.isfinite(head).all():
            i, j = np.argwhere(~np.isfinite(head))[0].tolist()
            raise ValueError(
                f"states: {DONE_COLUMNS[j]} of {self.ids[i]!r} contains {float(head[i, j])!r}:"
                " expected finite numbers"
            )


class Watch(Header, kw_only=True):
    """What a dashboard needs (:mod:`cosim.runtime.watch`), sent by the sim a few times a second.

    ``world`` is the encoded :class:`World` of step ``step``; ``done`` the encoded
    :class:`FleetDone` answers that arrived since the previous watch (of step
    ``step - 1``: the poses of this snapshot). ``trace_min[i]`` is the minimum spacing
    over pairs involving an automated vehicle at step ``trace_step + i`` (time
    ``trace_t[i]``; infinity without such a pair), every step since the previous
    watch; ``trace_low_t`` and ``trace_low_pair`` (``"a|b"``) say where the lowest was.
    ``trail_ids[j]`` / ``trail_xy[j]``: the automated vehicles' centres every
    ``cosim.runtime.watch.TRAIL_EVERY_STEPS`` steps since the previous watch (the page's trails:
    at the watch rate alone a vehicle moved ~25 m between two points at RTF 50).
    """

    world: bytes
    done: list[bytes] = []
    trace_step: int = 0
    trace_t: list[float] = []
    trace_min: list[float] = []
    trace_low_t: float = math.nan
    trace_low_pair: str = ""
    trail_ids: list[list[str]] = []  # automated vehicles of every trail sample since the last
    trail_xy: list[list[float]] = []  # their (x, y) centres, flattened per sample [m]

    def __post_init__(self) -> None:
        super().__post_init__()
        _length("trail_xy", self.trail_xy, len(self.trail_ids))
        for i, (ids, xy) in enumerate(zip(self.trail_ids, self.trail_xy, strict=True)):
            _length(f"trail_xy[{i}]", xy, 2 * len(ids))
            _finite(f"trail_xy[{i}]", xy)
        _length("trace_min", self.trace_min, len(self.trace_t))
        _finite("trace_t", self.trace_t)
        if any(d < 0 or math.isnan(d) for d in self.trace_min):
            raise ValueError("trace_min contains a negative or NaN distance: expected >= 0")


M = TypeVar("M", bound=Header)
_ENCODER = msgspec.msgpack.Encoder()
_DECODERS: dict[type, msgspec.msgpack.Decoder] = {}


def encode(message: msgspec.Struct) -> bytes:
    """MessagePack bytes of ``message``."""
    return _ENCODER.encode(message)


def decode(kind: type[M], data: bytes | bytearray | memoryview) -> M:
    """Decode and validate a ``kind`` message.

    Raises
    ------
    MessageError
        Payload too large, malformed, wrong schema, missing or bad field; the
        message names the type and the field.
    """
    if len(data) > MAX_PAYLOAD:
        raise MessageError(f"{kind.__name__}: payload of {len(data)} bytes exceeds {MAX_PAYLOAD}")
    decoder = _DECODERS.get(kind)
    if decoder is None:
        decoder = _DECODERS[kind] = msgspec.msgpack.Decoder(kind)
    try:
        return decoder.decode(data)
    except (msgspec.DecodeError, msgspec.ValidationError, ValueError, TypeError) as exc:
        raise MessageError(f"{kind.__name__}: {_schema_error(data) or exc}") from None


class _Schema(msgspec.Struct):
    schema: int


_SCHEMA_DECODER = msgspec.msgpack.Decoder(_Schema)


def _schema_error(data: bytes | bytearray | memoryview) -> str:
    """Why a message that did not decode is of another schema ("" if it is not), so that
    a node of another version is told so rather than of the first field that changed."""
    try:
        schema = _SCHEMA_DECODER.decode(data).schema
    except (msgspec.DecodeError, msgspec.ValidationError):
        return ""
    if schema == SCHEMA:
        return ""
    return (
        f"schema = {schema}: expected {SCHEMA} (a node of another version of cosim;"
        " every node of a run must run the same version)"
    )


def reason(exc: MessageError) -> str:
    """A short, stable category of a decode error (for counting per key and reason)."""
    text = str(exc)
    for tag, needle in (
        ("too_large", "exceeds"),
        ("schema", "schema ="),
        ("missing_field", "missing required field"),
        ("non_finite", "expected finite"),
        ("non_finite", "expected a finite"),  # a header's t, a moving vehicle's s
        ("bad_length", "values: expected"),
        ("bad_length", "bytes: expected"),
        ("malformed", "truncated"),
        ("malformed", "MessagePack"),
    ):
        if needle in text:
            return tag
    return "invalid"
