"""Per-step columnar record of a run, streamed to Parquet as the run goes.

Three tables, each a folder of Parquet parts under ``<run>/record/``:

* ``vehicles``: one row per vehicle and SUMO step (every vehicle in the network:
  state, input, reference, tracking error, filter activity, compute times);
* ``steps``: one row per SUMO step (wall time, counts, minimum distance);
* ``events``: joins, releases, plans, collisions, rejected messages, handovers.

A part is written and closed every ``chunk_steps`` steps, so memory stays flat
and a killed run leaves every completed part readable (the manifest says
whether the run completed). Read a table with :func:`read_table`.

The vehicle table, a row per vehicle and step, is buffered column by column: a step
hands over its numeric columns as arrays (the sim node's state matrix's columns, a
matrix of the fleets' reports), kept as given and joined into one array per column
when a part is written (no Python object per vehicle and value, no conversion per
step; the caller does not modify an array it handed over); string columns are lists
of the step's existing strings.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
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


class _Columns:
    """The vehicle table's pending rows (module docstring): per numeric column the
    steps' arrays (or sequences) as given, joined into one array of the column's type
    when a part is written; per string column one list."""

    def __init__(self, folder: Path, schema: pa.Schema) -> None:
        self.folder = folder
        self.schema = schema
        self.numeric: dict[str, list[Sequence[object] | np.ndarray]] = {}
        self.strings: dict[str, list[str]] = {}
        for f in schema:
            if pa.types.is_string(f.type):
                self.strings[f.name] = []
            elif f.type in _NUMPY:
                self.numeric[f.name] = []
            else:
                raise ValueError(f"vehicle column {f.name}: type {f.type} has no numpy buffer")
        self.n = 0
        self.parts = 0
        self.rows = 0
        folder.mkdir(parents=True, exist_ok=True)

    def extend(self, columns: Mapping[str, Sequence[object] | np.ndarray]) -> None:
        m = len(columns["step"])
        for name in (*self.numeric, *self.strings):
            if len(columns[name]) != m:
                raise ValueError(
                    f"vehicle column {name} has {len(columns[name])} rows: expected {m}"
                )
        for name, chunks in self.numeric.items():
            chunks.append(columns[name])
        for name, strings in self.strings.items():
            strings.extend(columns[name])  # type: ignore[arg-type]
        self.n += m

    def pending(self) -> int:
        return self.n

    def flush(self) -> None:
        n = self.n
        if n == 0:
            return
        arrays = []
        for f in self.schema:
            if f.name in self.strings:
                arrays.append(pa.array(self.strings[f.name], type=f.type))
            else:
                chunks = self.numeric[f.name]
                if any(None in c for c in chunks if not isinstance(c, np.ndarray)):
                    # a null (None) stays a null, as Arrow makes it from Python values
                    values = [v for c in chunks for v in c]  # type: ignore[union-attr]
                    arrays.append(pa.array(values, type=f.type))
                    continue
                column = np.concatenate([np.asarray(c, dtype=_NUMPY[f.type]) for c in chunks])
                arrays.append(pa.array(column, type=f.type))
        table = pa.Table.from_arrays(arrays, schema=self.schema)
        path = self.folder / f"part-{self.parts:05d}.parquet"
        tmp = path.with_suffix(".tmp")
        pq.write_table(table, tmp, compression="zstd")
        tmp.replace(path)  # a part is either complete or absent
        self.parts += 1
        self.rows += n
        self.n = 0
        for chunks in self.numeric.values():
            chunks.clear()
        for strings in self.strings.values():
            strings.clear()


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
        or array of the same length; numeric ones are kept until the next part is written
        (then converted to the column's type), so they must not be modified after."""
        self._vehicles.extend(columns)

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
