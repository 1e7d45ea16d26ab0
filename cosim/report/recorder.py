"""Per-step columnar record of a run, streamed to Parquet as the run goes.

Three tables, each a folder of Parquet parts under ``<run>/record/``:

* ``vehicles``: one row per vehicle and SUMO step (every vehicle in the network:
  state, input, reference, tracking error, filter activity, compute times);
* ``steps``: one row per SUMO step (wall time, counts, minimum distance);
* ``events``: joins, releases, plans, collisions, rejected messages, handovers.

A part is written and closed every ``chunk_steps`` steps, so memory stays flat
and a killed run leaves every completed part readable (the manifest says
whether the run completed). Read a table with :func:`read_table`.

The vehicle table, a row per vehicle and step, is buffered by step: the sim node
hands over one float matrix of the step's numeric columns (:meth:`Recorder.vehicle_rows`)
and its string columns as lists of the strings it has; the matrices are joined when
a part is written, one array call for the part, then one Arrow array per column. A
step thus costs a few array calls however many vehicles and columns it has, and no
Python object per vehicle and value.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

VEHICLE_SCHEMA = pa.schema(
    [
        ("step", pa.int32()),
        ("t", pa.float64()),  # s
        ("id", pa.string()),
        ("automated", pa.bool_()),  # vehicle type under co-simulation control
        ("controlled", pa.bool_()),  # currently driven by a fleet
        ("fleet", pa.string()),
        ("movement", pa.string()),
        ("lane", pa.string()),  # SUMO lane id after the step ("" when SUMO reports none)
        ("s", pa.float64()),  # m, arc length of the reference point along the movement
        ("x", pa.float64()),  # m, centre of gravity
        ("y", pa.float64()),
        ("psi", pa.float64()),  # rad, CCW from east
        ("vx", pa.float64()),  # m/s
        ("vy", pa.float64()),
        ("omega", pa.float64()),  # rad/s
        ("a", pa.float64()),  # m/s^2
        ("delta", pa.float64()),  # rad
        ("jerk", pa.float64()),  # m/s^3, applied input rate
        ("steer_rate", pa.float64()),  # rad/s
        ("length", pa.float64()),  # m
        ("width", pa.float64()),  # m
        ("plan_revision", pa.int32()),
        ("ref_x", pa.float64()),  # m, planner reference r(t)
        ("ref_y", pa.float64()),
        ("err_pos", pa.float64()),  # m
        ("err_lat", pa.float64()),  # m
        ("err_lon", pa.float64()),  # m
        ("cbf_active", pa.int16()),  # substeps with an active row
        ("cbf_hold", pa.int16()),  # substeps held at standstill (cbf HOLD status)
        ("cbf_infeasible", pa.int16()),
        ("cbf_invalid", pa.int16()),
        ("cbf_intervention", pa.float64()),  # max |udot - phi|
        ("cbf_slack", pa.float64()),
        ("cbf_barrier", pa.float64()),  # min h1 [m/s]
        ("cbf_distance", pa.float64()),  # min neighbour distance seen by the filter [m]
        ("nr_us", pa.float64()),  # us per vehicle-substep
        ("qp_us", pa.float64()),
    ]
)
STEP_SCHEMA = pa.schema(
    [
        ("step", pa.int32()),
        ("t", pa.float64()),
        ("wall_ms", pa.float64()),  # wall time of the whole step [ms]
        ("sumo_ms", pa.float64()),  # of which in SUMO
        ("wait_ms", pa.float64()),  # of which waiting for fleets (embedded: computing them)
        ("vehicles", pa.int32()),
        ("controlled", pa.int32()),
        ("min_distance", pa.float64()),  # m, over pairs involving an automated vehicle
        ("min_pair", pa.string()),
        ("overlaps", pa.int32()),  # footprint overlaps this step
    ]
)
EVENT_SCHEMA = pa.schema(
    [
        ("step", pa.int32()),
        ("t", pa.float64()),
        ("vehicle", pa.string()),
        ("kind", pa.string()),
        ("detail", pa.string()),
    ]
)
TABLES = {"vehicles": VEHICLE_SCHEMA, "steps": STEP_SCHEMA, "events": EVENT_SCHEMA}


class _Table:
    def __init__(self, folder: Path, schema: pa.Schema) -> None:
        self.folder = folder
        self.schema = schema
        self.columns: dict[str, list] = {name: [] for name in schema.names}
        self.parts = 0
        self.rows = 0
        folder.mkdir(parents=True, exist_ok=True)

    def append(self, row: dict) -> None:
        for name, column in self.columns.items():
            column.append(row[name])

    def extend(self, columns: dict[str, list]) -> None:
        for name, column in self.columns.items():
            column.extend(columns[name])

    def pending(self) -> int:
        return len(next(iter(self.columns.values())))

    def flush(self) -> None:
        n = self.pending()
        if n == 0:
            return
        table = pa.table(self.columns, schema=self.schema)
        path = self.folder / f"part-{self.parts:05d}.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(table, tmp, compression="zstd")
        tmp.replace(path)  # a part is either complete or absent
        self.parts += 1
        self.rows += n
        for column in self.columns.values():
            column.clear()


_NUMPY = {
    pa.int16(): np.int16,
    pa.int32(): np.int32,
    pa.float64(): np.float64,
    pa.bool_(): np.bool_,
}
# the vehicle table's numeric columns, in schema order: the columns of the matrix
# :meth:`Recorder.vehicle_rows` takes (ints and flags as exact floats)
VEHICLE_NUMBERS = tuple(f.name for f in VEHICLE_SCHEMA if not pa.types.is_string(f.type))
VEHICLE_STRINGS = tuple(f.name for f in VEHICLE_SCHEMA if pa.types.is_string(f.type))


class _Columns:
    """The vehicle table's pending rows (module docstring), as the steps handed them
    over: a step's matrix of numbers and lists of strings, or a step's columns; joined
    when a part is written (consecutive matrices in one array call)."""

    def __init__(self, folder: Path, schema: pa.Schema) -> None:
        self.folder = folder
        self.schema = schema
        for f in schema:
            if not pa.types.is_string(f.type) and f.type not in _NUMPY:
                raise ValueError(f"vehicle column {f.name}: type {f.type} is not supported")
        self.numbers = tuple(f.name for f in schema if not pa.types.is_string(f.type))
        self.strings = tuple(f.name for f in schema if pa.types.is_string(f.type))
        # (matrix, strings) of a step, or (None, columns)
        self.segments: list[
            tuple[np.ndarray | None, Mapping[str, Sequence[object] | np.ndarray]]
        ] = []
        self.n = 0
        self.parts = 0
        self.rows = 0
        folder.mkdir(parents=True, exist_ok=True)

    def extend(self, columns: Mapping[str, Sequence[object] | np.ndarray]) -> None:
        m = len(columns["step"])
        for name in self.schema.names:
            if len(columns[name]) != m:
                raise ValueError(
                    f"vehicle column {name} has {len(columns[name])} rows: expected {m}"
                )
        self.segments.append((None, {name: columns[name] for name in self.schema.names}))
        self.n += m

    def matrix(self, numbers: np.ndarray, strings: Mapping[str, Sequence[str]]) -> None:
        m = numbers.shape[0]
        if numbers.shape != (m, len(self.numbers)):
            raise ValueError(
                f"vehicle numbers of shape {numbers.shape}: expected ({m}, {len(self.numbers)})"
                f" (one column per name of VEHICLE_NUMBERS)"
            )
        for name in self.strings:
            if len(strings[name]) != m:
                raise ValueError(
                    f"vehicle column {name} has {len(strings[name])} rows: expected {m}"
                )
        self.segments.append((numbers, strings))
        self.n += m

    def pending(self) -> int:
        return self.n

    def _group(self, numbers: np.ndarray | None, group: list) -> dict[str, pa.Array]:
        """One run of consecutive segments of one kind as an Arrow array per column."""
        types = {f.name: f.type for f in self.schema}
        out: dict[str, pa.Array] = {}
        for name in self.strings:
            out[name] = pa.array([v for seg in group for v in seg[name]], type=types[name])
        if numbers is not None:  # matrices
            for j, name in enumerate(self.numbers):
                out[name] = pa.array(numbers[:, j].astype(_NUMPY[types[name]]), type=types[name])
            return out
        for name in self.numbers:  # columns: Arrow converts them as given (None: null)
            values = [
                v
                for seg in group
                for v in (seg[name].tolist() if isinstance(seg[name], np.ndarray) else seg[name])
            ]
            out[name] = pa.array(values, type=types[name])
        return out

    def flush(self) -> None:
        n = self.n
        if n == 0:
            return
        pieces: list[dict[str, pa.Array]] = []
        i = 0
        while i < len(self.segments):
            j = i
            kind = self.segments[i][0] is None
            while j < len(self.segments) and (self.segments[j][0] is None) == kind:
                j += 1
            run = self.segments[i:j]
            if kind:
                pieces.append(self._group(None, [seg for _, seg in run]))
            else:
                block = np.concatenate([m for m, _ in run])  # type: ignore[misc]
                pieces.append(self._group(block, [seg for _, seg in run]))
            i = j
        arrays = [
            pieces[0][f.name] if len(pieces) == 1 else pa.concat_arrays([p[f.name] for p in pieces])
            for f in self.schema
        ]
        table = pa.Table.from_arrays(arrays, schema=self.schema)
        path = self.folder / f"part-{self.parts:05d}.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(table, tmp, compression="zstd")
        tmp.replace(path)  # a part is either complete or absent
        self.parts += 1
        self.rows += n
        self.n = 0
        self.segments.clear()


class Recorder:
    """Streams the three tables of a run.

    Parameters
    ----------
    run_dir : Path
    chunk_steps : int
        Steps per Parquet part.
    """

    def __init__(self, run_dir: Path, chunk_steps: int = 600) -> None:
        self.dir = Path(run_dir) / "record"
        self.chunk_steps = int(chunk_steps)
        self._vehicles = _Columns(self.dir / "vehicles", VEHICLE_SCHEMA)
        self._steps = _Table(self.dir / "steps", STEP_SCHEMA)
        self._events = _Table(self.dir / "events", EVENT_SCHEMA)
        self.tables: dict[str, _Table | _Columns] = {
            "vehicles": self._vehicles,
            "steps": self._steps,
            "events": self._events,
        }
        self._steps_since_flush = 0

    def vehicles(self, columns: Mapping[str, Sequence[object] | np.ndarray]) -> None:
        """Append vehicle rows: every column of :data:`VEHICLE_SCHEMA`, each a sequence
        or array of the same length (converted when the next part is written, as Arrow
        converts Python values: None is a null)."""
        self._vehicles.extend(columns)

    def vehicle_rows(self, numbers: np.ndarray, strings: Mapping[str, Sequence[str]]) -> None:
        """Append one step's vehicle rows: ``numbers`` (rows x :data:`VEHICLE_NUMBERS`,
        float64; ints and flags as exact floats) and each string column of
        :data:`VEHICLE_STRINGS`. Kept as given until the next part is written: the
        caller does not modify them after."""
        self._vehicles.matrix(numbers, strings)

    def step(self, row: dict) -> None:
        """Append the step row; flushes a part every ``chunk_steps`` steps."""
        self._steps.append(row)
        self._steps_since_flush += 1
        if self._steps_since_flush >= self.chunk_steps:
            self.flush()

    def event(self, step: int, t: float, vehicle: str, kind: str, detail: str = "") -> None:
        """Append one event."""
        self._events.append(
            {"step": step, "t": t, "vehicle": vehicle, "kind": kind, "detail": detail}
        )

    def flush(self) -> None:
        """Write the pending rows of every table as new parts."""
        for table in self.tables.values():
            table.flush()
        self._steps_since_flush = 0

    def close(self) -> dict[str, int]:
        """Flush; returns the row count of each table."""
        self.flush()
        return {name: t.rows for name, t in self.tables.items()}


def read_table(run_dir: Path, name: str, columns: list[str] | None = None) -> pa.Table:
    """All parts of table ``name`` of a run folder, in order (empty table if none).

    ``columns``: only these (a long run's vehicle table is half a million rows of
    45 columns; reading what a computation needs keeps the memory down)."""
    folder = Path(run_dir) / "record" / name
    parts = sorted(folder.glob("part-*.parquet"))
    if not parts:
        empty = TABLES[name].empty_table()
        return empty.select(columns) if columns is not None else empty
    return pa.concat_tables([pq.read_table(p, columns=columns) for p in parts])


def table_columns(run_dir: Path, name: str) -> list[str]:
    """Column names of table ``name`` as recorded (its first part's; the schema's if
    none): an older record may lack a column added since (``lane``)."""
    parts = sorted((Path(run_dir) / "record" / name).glob("part-*.parquet"))
    return pq.read_schema(parts[0]).names if parts else list(TABLES[name].names)


def _parts(run_dir: Path, name: str) -> list[Path]:
    return sorted((Path(run_dir) / "record" / name).glob("part-*.parquet"))


def table_rows(run_dir: Path, name: str) -> int:
    """Rows of table ``name`` (from the parts' footers, nothing read)."""
    return sum(pq.ParquetFile(p).metadata.num_rows for p in _parts(run_dir, name))


def iter_parts(run_dir: Path, name: str, columns: list[str] | None = None) -> Iterator[pa.Table]:
    """The parts of table ``name``, in order, one table each (only ``columns``): what a
    running reduction reads instead of :func:`read_table`'s whole table."""
    for p in _parts(run_dir, name):
        yield pq.read_table(p, columns=columns)


def iter_steps(run_dir: Path, columns: list[str]) -> Iterator[pa.Table]:
    """The vehicle table in chunks of whole steps, together in the order of a stable
    sort of the whole table by ``step`` (``columns`` must hold ``step``).

    A part holds whole steps in step order (the recorder flushes at a step boundary),
    so the chunks are the parts, a part merged with the next when a step continues
    across them. A record not in step order (none the recorder writes) is yielded
    whole, sorted, as the whole-table figures sort it."""
    parts = _parts(run_dir, "vehicles")
    steps = [pq.read_table(p, columns=["step"])["step"].to_numpy() for p in parts]
    flat = np.concatenate(steps) if steps else np.zeros(0, np.int32)
    if flat.size and bool((np.diff(flat) < 0).any()):
        whole = read_table(run_dir, "vehicles", columns)
        order = np.argsort(whole["step"].to_numpy(), kind="stable")
        yield whole.take(pa.array(order))
        return
    group: list[pa.Table] = []
    for i, p in enumerate(parts):
        if steps[i].size == 0:
            continue
        group.append(pq.read_table(p, columns=columns))
        nxt = next((s for s in steps[i + 1 :] if s.size), None)
        if nxt is not None and nxt[0] == steps[i][-1]:
            continue  # the step goes on in the next part
        yield group[0] if len(group) == 1 else pa.concat_tables(group)
        group = []
