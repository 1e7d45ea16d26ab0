"""Replay source: a recorded run folder into a :class:`~dashboards.model.Board`.

The record (``record/vehicles``, Parquet) has every vehicle at every SUMO step;
the player feeds the board step by step at ``speed`` times real time, so the
page shows a replay exactly as it showed the live run (same gauges, same
history). The reference path of each automated vehicle is the reference it
was given, step by step (``ref_x``, ``ref_y`` while controlled).
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np

from cosim.bus.messages import N_STATE
from cosim.errors import CosimError
from cosim.report.recorder import read_table
from dashboards.model import Board, Source

TICK_S = 0.05  # wall seconds between two advances of the player
PATH_DECIMATE = 5  # keep every 5th reference point of a replayed path
COLUMNS = (
    "step", "t", "id", "automated", "controlled", "fleet", "x", "y", "psi", "vx", "vy",
    "ref_x", "ref_y", "err_pos", "err_lat", "cbf_active", "cbf_hold", "movement",
)  # fmt: skip


class NotARunFolderError(CosimError, ValueError):
    """The replay path is not a run folder with a record."""


class ReplaySource(Source):
    """Plays ``run_dir``'s record into ``board``.

    Parameters
    ----------
    run_dir : Path
        A run folder (``cosim run`` output).
    speed : float
        Simulated seconds per wall second (1.0: real time).
    """

    name = "dashboard-replay"

    def __init__(self, run_dir: Path, board: Board, speed: float = 1.0) -> None:
        run_dir = Path(run_dir)
        if not (run_dir / "record" / "vehicles").is_dir():
            raise NotARunFolderError(
                f"{run_dir}: not a run folder (expected record/vehicles/part-*.parquet "
                "written by `cosim run`)"
            )
        if not (math.isfinite(speed) and speed > 0):
            raise ValueError(f"--speed {speed!r}: expected a positive number")
        self.run_dir, self.board, self.speed = run_dir, board, speed
        self.config = json.loads((run_dir / "config.json").read_text())
        table = read_table(run_dir, "vehicles").select(list(COLUMNS))
        cols = {c: table[c].to_numpy(zero_copy_only=False) for c in COLUMNS}
        order = np.argsort(cols["step"], kind="stable")
        self.cols = {c: v[order] for c, v in cols.items()}
        steps = self.cols["step"]
        self.steps = np.unique(steps)
        if len(self.steps) == 0:
            raise NotARunFolderError(f"{run_dir}: the record has no vehicle rows")
        self.starts = np.searchsorted(steps, self.steps, side="left")
        self.ends = np.searchsorted(steps, self.steps, side="right")
        self.times = self.cols["t"][self.starts]
        self.cursor = 0  # index into self.steps of the next step to feed
        self.playing = True
        self.seeks = 0  # the page starts its trails afresh when this changes
        self._lock = threading.Lock()
        self._init_thread()
        self._paths()

    @property
    def t_start(self) -> float:
        return float(self.times[0])

    @property
    def t_end(self) -> float:
        return float(self.times[-1])

    def _paths(self) -> None:
        c = self.cols
        sel = c["automated"] & c["controlled"] & np.isfinite(c["ref_x"])
        ids = c["id"][sel]
        xy = np.stack([c["ref_x"][sel], c["ref_y"][sel]], axis=1)
        for vid in np.unique(ids):
            pts = xy[ids == vid][::PATH_DECIMATE]
            self.board.on_path(str(vid), 0, np.round(pts, 2).tolist())

    def feed(self, index: int) -> None:
        """Feed step ``self.steps[index]`` to the board."""
        c, a, b = self.cols, self.starts[index], self.ends[index]
        X = np.zeros((b - a, N_STATE))
        X[:, 0], X[:, 1], X[:, 2] = c["x"][a:b], c["y"][a:b], c["psi"][a:b]
        X[:, 3], X[:, 4] = c["vx"][a:b], c["vy"][a:b]
        step = int(self.steps[index])
        for k in range(a, b):
            if c["automated"][k] and c["controlled"][k]:
                rx, ry = c["ref_x"][k], c["ref_y"][k]
                self.board.on_state(
                    str(c["id"][k]),
                    step,
                    float(c["err_pos"][k]),
                    float(c["err_lat"][k]),
                    bool(c["cbf_active"][k] > 0),
                    bool(c["cbf_hold"][k] > 0),
                    str(c["fleet"][k] or ""),
                    (float(rx), float(ry)) if math.isfinite(rx) else None,
                )
        self.board.on_world(
            step,
            float(self.times[index]),
            [str(v) for v in c["id"][a:b]],
            X,
            c["automated"][a:b].astype(bool),
            c["controlled"][a:b].astype(bool),
            movement=[str(m or "") for m in c["movement"][a:b]],
        )

    # --- control ------------------------------------------------------------------
    def control(self, action: str, t: float | None = None, speed: float | None = None) -> dict:
        """``play``, ``pause`` or ``seek`` (to simulated time ``t``); ``speed`` sets the rate."""
        with self._lock:
            if speed is not None:
                if not (math.isfinite(speed) and speed > 0):
                    raise ValueError(f"speed = {speed!r}: expected a positive number")
                self.speed = float(speed)
            if action == "play":
                if self.cursor >= len(self.steps):  # at the end: start over
                    self._seek(self.t_start)
                self.playing = True
            elif action == "pause":
                self.playing = False
            elif action == "seek":
                if t is None or not math.isfinite(t):
                    raise ValueError(f"seek needs a finite t, got {t!r}")
                self._seek(float(t))
            elif action != "speed":
                raise ValueError(f"action = {action!r}: expected play, pause, seek or speed")
            return self.status()

    def _seek(self, t: float) -> None:
        target = int(np.searchsorted(self.times, t, side="left"))
        target = min(max(target, 0), len(self.steps) - 1)
        self.seeks += 1
        self.board.reset()
        window = self.board.bin_s * self.board.history_bins
        first = int(np.searchsorted(self.times, self.times[target] - window, side="left"))
        for i in range(first, target + 1):
            self.feed(i)
        self.cursor = target + 1
        self._clock = (time.monotonic(), float(self.times[target]))

    def frame(self, board_frame: Callable[[], dict]) -> dict:
        """``board_frame()`` with this replay's status as ``frame["replay"]``, both taken
        between two steps of a seek or of play, so that a frame's seek count always goes with
        its poses (the page restarts its trails on a new count;
        tests/dashboards/test_server.py::test_a_frame_is_never_made_in_the_middle_of_a_seek)."""
        with self._lock:
            frame = board_frame()
            frame["replay"] = self.status()
        return frame

    def status(self) -> dict:
        return {
            "playing": self.playing,
            "speed": self.speed,
            "t_start": self.t_start,
            "t_end": self.t_end,
            "at_end": self.cursor >= len(self.steps),
            "seeks": self.seeks,
        }

    # --- player -------------------------------------------------------------------
    def start(self) -> ReplaySource:
        self._clock = (time.monotonic(), self.t_start - 1e-9)
        return super().start()

    def _loop(self) -> None:
        while not self._stop.wait(TICK_S):
            with self._lock:
                now = time.monotonic()
                wall0, sim0 = self._clock
                if not self.playing or self.cursor >= len(self.steps):
                    self._clock = (now, sim0)
                    continue
                target_t = sim0 + (now - wall0) * self.speed
                while self.cursor < len(self.steps) and self.times[self.cursor] <= target_t:
                    self.feed(self.cursor)
                    self.cursor += 1
                self._clock = (now, target_t)
                if self.cursor >= len(self.steps):
                    self.board.on_end("end of the record")
