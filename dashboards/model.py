"""What the dashboard shows, fed by the bus (live) or by a run folder (replay).

:class:`Board` holds the latest picture of a run: every vehicle's pose, the
automated vehicles' tracking error and filter activity, each one's reference
path, the gauges and a short history of them. It is plain Python and numpy
(no bus, no web server), thread-safe, and cheap enough to take every world
snapshot of a running ``four_way``.

Gauges (the same definitions as ``report.json``):

- ``min_distance``: centre-to-centre distance of the closest pair that involves
  an automated vehicle, in the latest snapshot [m]; ``min_so_far`` over every
  step the board has been told of, with ``below_steps`` the number of those below
  ``d_min`` (live: every step since the dashboard joined, from the sim's own
  figures in each watch; replay: every snapshot played).
- ``filter_active``: fraction of the automated vehicles whose safety filter had
  an active row in their latest step.
- ``error_max`` / ``error_rms``: peak and RMS position error against the
  planner's reference over the automated vehicles' latest states [m].

Per controlled junction (:meth:`Board.set_junctions`; a vehicle is at a junction while its
movement, ``<incoming lane>><outgoing lane>``, starts on one of the junction's approach
lanes): ``now`` vehicles on its movements in the drawn snapshot and ``automated`` of them
under control, ``min_distance`` the closest pair among them that involves an automated
vehicle [m], ``seen`` the vehicles that have been at it and ``passed`` those of them no
longer at it, since the board started (live: since the dashboard joined; replay: since
the start or the seek window), and ``min_so_far`` its lowest ``min_distance`` over the
snapshots the board drew.

History: one bin per ``bin_s`` of simulated time holding the minimum spacing,
the peak error and the mean filter activity of the snapshots in it, the last
``history_bins`` bins (a sparkline on the page).
"""

from __future__ import annotations

import itertools
import math
import threading
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Self

import numpy as np
from numpy.typing import ArrayLike

from cosim.bus.messages import N_STATE

PATH_SAMPLES_PER_PIECE = 4  # points per cubic piece of a reference path
DEFAULT_LENGTH_M = 4.8  # drawing size of a vehicle whose size the run does not give
DEFAULT_WIDTH_M = 1.8
REF_STEP_SLACK = 1  # steps between a vehicle's state and the drawn snapshot for its reference
Snapshot = tuple[list[str], np.ndarray, np.ndarray, np.ndarray]  # ids, X, automated, controlled
_NO_SNAPSHOT: Snapshot = ([], np.zeros((0, N_STATE)), np.zeros(0, bool), np.zeros(0, bool))
RECENT_SNAPSHOTS = 256  # snapshots kept to draw the one the latest states belong to
TRAIL_BUFFER = 20_000  # trail points kept for pages that join (live; about 50 per vehicle)


class Source:
    """A feeder of a board running in its own daemon thread (``_loop`` until stopped)."""

    name = "dashboard-source"

    def _init_thread(self) -> None:
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._loop, name=self.name, daemon=True)

    def _loop(self) -> None:  # pragma: no cover - subclasses
        raise NotImplementedError

    def start(self) -> Self:
        self._thread.start()
        return self

    def stop(self) -> None:
        self._stop.set()
        self._thread.join(timeout=2.0)


def closest_pair(xy: np.ndarray, automated: np.ndarray) -> tuple[float, int, int]:
    """Smallest centre distance over pairs involving an automated vehicle.

    Returns ``(distance, i, j)``; ``(inf, -1, -1)`` without such a pair.
    """
    n = len(xy)
    if n < 2 or not automated.any():
        return math.inf, -1, -1
    d = np.hypot(xy[:, None, 0] - xy[None, :, 0], xy[:, None, 1] - xy[None, :, 1])
    d[np.tril_indices(n)] = np.inf
    involved = automated[:, None] | automated[None, :]
    d[~involved] = np.inf
    k = int(np.argmin(d))
    i, j = divmod(k, n)
    return float(d[i, j]), i, j


def sample_path(
    breaks: ArrayLike, coefficients: ArrayLike, per_piece: int = PATH_SAMPLES_PER_PIECE
) -> list:
    """Points of a piecewise-cubic path (``(4, n, 2)`` coefficients, highest power first,
    in the local variable ``s - breaks[i]``: :meth:`planner.Trajectory.to_arrays`)."""
    b = np.asarray(breaks, float)
    c = np.asarray(coefficients, float).reshape(4, len(b) - 1, 2)
    pts = []
    for i in range(len(b) - 1):
        ds = np.linspace(0.0, b[i + 1] - b[i], per_piece, endpoint=False)[:, None]
        pts.append(((c[0, i] * ds + c[1, i]) * ds + c[2, i]) * ds + c[3, i])
    last = c[:, -1]
    h = b[-1] - b[-2]
    pts.append((((last[0] * h + last[1]) * h + last[2]) * h + last[3])[None, :])
    return np.round(np.concatenate(pts), 2).tolist()


@dataclass
class _Tracked:
    """Latest state of one automated vehicle from its fleet."""

    step: int = -1
    error: float = math.nan
    lateral: float = math.nan
    active: bool = False
    hold: bool = False
    fleet: str = ""
    reference: tuple[float, float] | None = None


@dataclass
class _Bin:
    t0: float
    min_distance: float = math.inf
    error_max: float = 0.0
    active_sum: float = 0.0
    count: int = 0


@dataclass
class Board:
    """The dashboard's picture of one run.

    Parameters
    ----------
    d_min : float
        Spacing spec [m] (the scenario's ``cbf.d_min``).
    length, width : float
        Drawing size of automated vehicles [m]; SUMO-driven ones use the defaults.
    bin_s, history_bins : float, int
        History resolution (simulated seconds per bin) and length.
    """

    d_min: float = 5.0
    length: float = DEFAULT_LENGTH_M
    width: float = DEFAULT_WIDTH_M
    bin_s: float = 0.5
    history_bins: int = 240
    run: str = ""
    mode: str = "live"
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False)

    def __post_init__(self) -> None:
        self.step = -1
        self.t = math.nan
        # the last snapshots by step, insertion order, each (ids, X, automated, controlled)
        # kept as arrays (dicts are built in frame()); the newest is self._recent[self.step]
        self._recent: dict[int, Snapshot] = {}
        self.tracked: dict[str, _Tracked] = {}
        self.paths: dict[str, dict] = {}
        self.paths_version = 0
        self.min_distance = math.inf
        self.min_pair: tuple[str, str] | None = None
        self.min_so_far = math.inf
        self.min_so_far_at: dict | None = None
        self.below_steps = 0
        self.snapshots = 0  # steps counted in the spacing gauges
        self.history: deque[_Bin] = deque(maxlen=self.history_bins)
        self.ended: str | None = None
        self.rejected = 0  # messages that did not decode (live)
        self.received = 0  # world snapshots taken (live: one per watch; replay: each played)
        self.trail_seq = 0  # number of trail points ever added (live)
        self._trail: deque[tuple[int, str, float, float]] = deque(maxlen=TRAIL_BUFFER)
        self._junction_state: dict[str, dict] = {
            j: {"seen": set(), "min_so_far": math.inf} for j in self.junction_centres
        }
        self._at: dict[str, str] = {}  # vehicle -> the junction it is at (latest snapshot)
        self._junction_now: dict[str, dict] = {}  # the figures of snapshot junctions_step
        self.junctions_step = -1

    junction_centres: dict[str, tuple[float, float]] = field(default_factory=dict)
    lane_junction: dict[str, str] = field(default_factory=dict)

    def set_junctions(
        self, centres: dict[str, tuple[float, float]], lane_junction: dict[str, str]
    ) -> None:
        """The controlled junctions (id -> centre [m]) and each approach lane's junction."""
        with self._lock:
            self.junction_centres = dict(centres)
            self.lane_junction = {k: v for k, v in lane_junction.items() if v in centres}
            self._junction_state = {j: {"seen": set(), "min_so_far": math.inf} for j in centres}
            self._at, self._junction_now, self.junctions_step = {}, {}, -1

    def junction_of_movement(self, movement: str) -> str | None:
        """The junction of ``movement`` (``<in lane>><out lane>``), None if none of ours."""
        return self.lane_junction.get(movement.split(">", 1)[0]) if movement else None

    # --- inputs -------------------------------------------------------------------
    def on_world(
        self,
        step: int,
        t: float,
        ids: list[str],
        X: np.ndarray,
        automated: np.ndarray,
        controlled: np.ndarray,
        count: bool = True,
        movement: Sequence[str] | None = None,
    ) -> None:
        """A world snapshot: ``X`` (n, N_STATE) centre-of-gravity states; ``movement`` the
        vehicles' junction movements (the per-junction figures; None: not known).

        With ``count`` its closest pair also goes into the spacing gauges and history
        (every snapshot is seen: a replay, a test). A live board is told every step's
        spacing by :meth:`on_spacing` instead and draws the snapshots it gets.
        """
        X = np.asarray(X, float).reshape(-1, N_STATE)
        automated = np.asarray(automated, bool)
        controlled = np.asarray(controlled, bool)
        dist, i, j = closest_pair(X[:, :2], automated)
        with self._lock:
            if step <= self.step:  # late or repeated snapshot (replay seeks reset the board)
                return
            self.step, self.t = step, t
            self.received += 1
            self._recent[step] = (list(ids), X, automated, controlled)
            if movement is not None and self.junction_centres:
                self._junctions_seen(list(ids), list(movement), X, automated, controlled)
                self.junctions_step = step
            while len(self._recent) > RECENT_SNAPSHOTS:
                del self._recent[next(iter(self._recent))]
            live = set(ids)
            for gone in [v for v in self.tracked if v not in live]:
                del self.tracked[gone]
            if self.mode == "live":  # a replay keeps every path (it can seek back)
                for gone in [v for v in self.paths if v not in live]:
                    del self.paths[gone]
                    self.paths_version += 1
            self.min_distance = dist
            self.min_pair = (ids[i], ids[j]) if i >= 0 else None
            if count:
                self._count([t], [dist], t, list(self.min_pair or ()))

    def _junctions_seen(
        self,
        ids: list[str],
        movement: list[str],
        X: np.ndarray,
        automated: np.ndarray,
        controlled: np.ndarray,
    ) -> None:
        at = {}
        members: dict[str, list[int]] = {j: [] for j in self.junction_centres}
        for k, (vid, mv) in enumerate(zip(ids, movement, strict=True)):
            j = self.junction_of_movement(mv)
            if j is not None:
                at[vid] = j
                members[j].append(k)
        self._at = at
        self._junction_now = {}
        for j, rows in members.items():
            st = self._junction_state[j]
            st["seen"].update(ids[k] for k in rows)
            sel = np.asarray(rows, dtype=int)
            dist, _, _ = closest_pair(X[sel, :2], automated[sel]) if rows else (math.inf, -1, -1)
            st["min_so_far"] = min(st["min_so_far"], dist)
            self._junction_now[j] = {
                "now": len(rows),
                "automated": int((automated[sel] & controlled[sel]).sum()) if rows else 0,
                "min_distance": dist,
            }

    def _junction_rows(self) -> list[dict]:
        now = self._junction_now
        out = []
        for j, centre in self.junction_centres.items():
            st = self._junction_state[j]
            cur = now.get(j, {"now": 0, "automated": 0, "min_distance": math.inf})
            here = {v for v, at in self._at.items() if at == j}
            out.append(
                {
                    "id": j,
                    "centre": [round(float(centre[0]), 2), round(float(centre[1]), 2)],
                    "now": cur["now"],
                    "automated": cur["automated"],
                    "seen": len(st["seen"]),
                    "passed": len(st["seen"] - here),
                    "min_distance": _finite_or_none(cur["min_distance"]),
                    "min_so_far": _finite_or_none(st["min_so_far"]),
                }
            )
        return out

    def on_spacing(
        self, times: Sequence[float], minima: Sequence[float], low_t: float, low_pair: str
    ) -> None:
        """Steps at ``times`` had minimum spacing ``minima`` (the sim's figures); the
        lowest of them at ``low_t`` between the vehicles of ``low_pair`` (``"a|b"``)."""
        with self._lock:
            self._count(times, minima, low_t, low_pair.split("|") if low_pair else [])

    def _count(
        self, times: Sequence[float], minima: Sequence[float], low_t: float, low_pair: list[str]
    ) -> None:
        if not minima:
            return
        gauges = self._gauges()  # error and filter activity: the latest states
        error_max, active = gauges["error_max"], gauges["filter_active"]
        self.snapshots += len(minima)
        self.below_steps += sum(1 for d in minima if d < self.d_min)
        low = min(minima)
        if low < self.min_so_far:
            self.min_so_far = low
            self.min_so_far_at = {"t": low_t, "pair": low_pair}
        for t, dist in zip(times, minima, strict=True):
            if not self.history or t >= self.history[-1].t0 + self.bin_s:
                self.history.append(_Bin(t0=math.floor(t / self.bin_s) * self.bin_s))
            b = self.history[-1]
            b.min_distance = min(b.min_distance, dist)
            if math.isfinite(error_max):
                b.error_max = max(b.error_max, error_max)
            b.active_sum += active
            b.count += 1

    def on_trail(self, ids_per_sample: list[list[str]], xy_per_sample: list[list[float]]) -> None:
        """Trail samples (live): the automated vehicles' centres at some steps."""
        with self._lock:
            for ids, xy in zip(ids_per_sample, xy_per_sample, strict=True):
                for n, vid in enumerate(ids):
                    self._trail.append((self.trail_seq, vid, xy[2 * n], xy[2 * n + 1]))
                    self.trail_seq += 1

    def on_state(
        self,
        vid: str,
        step: int,
        error: float,
        lateral: float,
        active: bool,
        hold: bool,
        fleet: str,
        reference: tuple[float, float] | None,
    ) -> None:
        """An automated vehicle's state after ``step`` (from its fleet)."""
        with self._lock:
            tr = self.tracked.setdefault(vid, _Tracked())
            if step < tr.step:
                return
            tr.step, tr.error, tr.lateral = step, error, lateral
            tr.active, tr.hold, tr.fleet, tr.reference = active, hold, fleet, reference

    def on_path(self, vid: str, revision: int, points: list) -> None:
        """Reference path of ``vid`` (its plan's revision ``revision``)."""
        with self._lock:
            old = self.paths.get(vid)
            if old is not None and old["revision"] >= revision:
                return
            self.paths[vid] = {"revision": revision, "points": points}
            self.paths_version += 1

    def on_end(self, reason: str | None) -> None:
        """The run ended for ``reason`` (None: it has not, after all)."""
        with self._lock:
            self.ended = reason

    def reset(self) -> None:
        """Forget everything (a replay seek)."""
        with self._lock:
            keep = (self.paths, self.paths_version)
            self.__post_init__()
            self.paths, self.paths_version = keep

    # --- outputs ------------------------------------------------------------------
    def _gauges(self) -> dict:
        ids, _, automated, controlled = self._latest()
        autos = [ids[k] for k in np.flatnonzero(automated & controlled)]
        errs = [self.tracked[v].error for v in autos if v in self.tracked]
        errs = [e for e in errs if math.isfinite(e)]
        active = [self.tracked[v].active for v in autos if v in self.tracked]
        return {
            "min_distance": _finite_or_none(self.min_distance),
            "min_pair": list(self.min_pair) if self.min_pair else None,
            "min_so_far": _finite_or_none(self.min_so_far),
            "min_so_far_at": self.min_so_far_at,
            "below_steps": self.below_steps,
            "d_min": self.d_min,
            "filter_active": (sum(active) / len(active)) if active else 0.0,
            "error_max": max(errs) if errs else math.nan,
            "error_rms": math.sqrt(sum(e * e for e in errs) / len(errs)) if errs else math.nan,
            "automated": len(autos),
            "vehicles": len(ids),
        }

    def frame(self, trail_since: int | None = None) -> dict:
        """The latest picture as plain JSON-able data.

        With ``trail_since`` (live; a page's event stream keeps its own) the frame also has
        ``trail``: the trail points added after point number ``trail_since`` (-1: all kept),
        ``[id, x, y]`` each, and ``trail_seq`` to ask from next time."""
        with self._lock:
            vehicles = []
            drawn, ids, X, automated, controlled = self._drawn()
            for v in self._vehicle_dicts(ids, X, automated, controlled):
                tr = self.tracked.get(v["id"]) if v["automated"] else None
                item = dict(v)
                if tr is not None:
                    item["error"] = _round_or_none(tr.error, 4)
                    item["active"] = tr.active
                    item["hold"] = tr.hold
                    item["fleet"] = tr.fleet
                    # the reference point is drawn only with a state of (about) the drawn
                    # snapshot's step: states are taken at a lower rate than snapshots
                    if tr.reference is not None and abs(tr.step - drawn) <= REF_STEP_SLACK:
                        item["ref"] = [round(tr.reference[0], 3), round(tr.reference[1], 3)]
                vehicles.append(item)
            gauges = self._gauges()
            for key in ("error_max", "error_rms"):
                gauges[key] = _round_or_none(gauges[key], 4)
            return {
                "run": self.run,
                "mode": self.mode,
                "step": self.step,
                "drawn_step": drawn,
                "t": _round_or_none(self.t, 3),
                "vehicles": vehicles,
                "gauges": gauges,
                "history": [
                    {
                        "t": b.t0,
                        "min_distance": _finite_or_none(b.min_distance),
                        "error_max": round(b.error_max, 4),
                        "filter_active": round(b.active_sum / b.count, 4) if b.count else 0.0,
                    }
                    for b in self.history
                ],
                "junctions": self._junction_rows(),
                "junctions_step": self.junctions_step,
                "paths_version": self.paths_version,
                "ended": self.ended,
                "rejected": self.rejected,
                "received": self.received,
                "steps_counted": self.snapshots,
                **(self._trail_since(trail_since) if trail_since is not None else {}),
                "length": self.length,
                "width": self.width,
            }

    def _trail_since(self, since: int) -> dict:
        first = self._trail[0][0] if self._trail else self.trail_seq
        skip = max(0, since + 1 - first)
        points = [
            [vid, round(x, 2), round(y, 2)]
            for _, vid, x, y in itertools.islice(self._trail, skip, None)
        ]
        return {"trail": points, "trail_seq": self.trail_seq - 1}

    def _drawn(self) -> tuple[int, list[str], np.ndarray, np.ndarray, np.ndarray]:
        """The snapshot to draw: the one of the newest vehicle states (states are taken at
        a lower rate than snapshots), so poses, references and errors belong together."""
        steps = [tr.step for tr in self.tracked.values()]
        newest = max(steps) if steps else self.step
        if newest != self.step and newest in self._recent:
            return (newest, *self._recent[newest])
        return (self.step, *self._latest())

    def _latest(self) -> Snapshot:
        return self._recent.get(self.step, _NO_SNAPSHOT)

    def _vehicle_dicts(
        self, ids: list[str], X: np.ndarray, automated: np.ndarray, controlled: np.ndarray
    ) -> list[dict]:
        return [
            {
                "id": vid,
                "x": round(float(X[k, 0]), 3),
                "y": round(float(X[k, 1]), 3),
                "psi": round(float(X[k, 2]), 4),
                "v": round(float(math.hypot(X[k, 3], X[k, 4])), 3),
                "automated": bool(automated[k]),
                "controlled": bool(controlled[k]),
            }
            for k, vid in enumerate(ids)
        ]

    def path_data(self) -> dict:
        with self._lock:
            return {"version": self.paths_version, "paths": dict(self.paths)}


def _finite_or_none(x: float) -> float | None:
    return round(float(x), 4) if math.isfinite(x) else None


def _round_or_none(x: float, digits: int) -> float | None:
    return round(float(x), digits) if x is not None and math.isfinite(x) else None
