"""The recorder's vehicle table (cosim/report/recorder.py): columns handed over as arrays
or sequences per step come back from Parquet with every value and type, parts are cut
every ``chunk_steps`` steps, and a step with a missing or short column is refused."""

from __future__ import annotations

import math

import numpy as np
import pyarrow as pa
import pytest

from cosim.report.recorder import VEHICLE_SCHEMA, Recorder, read_table

STEPS, CHUNK = 7, 3  # three parts: 3 + 3 + 1 steps


def step_columns(k: int, n: int, as_arrays: bool) -> dict[str, object]:
    """Step ``k``'s rows of ``n`` vehicles, every column distinct per row and step."""
    cols: dict[str, object] = {}
    for f in VEHICLE_SCHEMA:
        if pa.types.is_string(f.type):
            cols[f.name] = [f"{f.name}-{k}-{i}" for i in range(n)]
        elif pa.types.is_boolean(f.type):
            cols[f.name] = [(k + i) % 2 == 0 for i in range(n)]
        elif pa.types.is_integer(f.type):
            cols[f.name] = [k * 10 + i for i in range(n)]
        else:  # floats, a NaN among them (the record's "no report" value)
            cols[f.name] = [math.nan if i == 1 else k + i / 3.0 for i in range(n)]
    if as_arrays:
        cols = {name: np.asarray(v) if not isinstance(v[0], str) else v for name, v in cols.items()}  # type: ignore[index]
    return cols


@pytest.mark.parametrize("as_arrays", [False, True])
def test_vehicle_columns_come_back_with_their_values_and_types(tmp_path, as_arrays) -> None:
    """Breaks if a value changes on its way through the column buffers (a float rounded,
    a NaN lost, an int cast wrong, a string moved to another row), if a column's Parquet
    type is not the schema's, or if the parts are not cut every ``chunk_steps`` steps."""
    recorder = Recorder(tmp_path, chunk_steps=CHUNK)
    want: dict[str, list] = {name: [] for name in VEHICLE_SCHEMA.names}
    for k in range(STEPS):
        n = 2 + k % 3  # vehicles come and go
        cols = step_columns(k, n, as_arrays)
        for name, values in want.items():
            values.extend(list(cols[name]))  # type: ignore[call-overload]
        recorder.vehicles(cols)  # type: ignore[arg-type]
        recorder.step({"step": k, "t": 0.1 * k, "wall_ms": 1.0, "sumo_ms": 0.5, "wait_ms": 0.2,
                       "vehicles": n, "controlled": 1, "min_distance": 9.0, "min_pair": "a|b",
                       "overlaps": 0})  # fmt: skip
    rows = recorder.close()
    assert rows["vehicles"] == len(want["id"])
    assert len(list((tmp_path / "record" / "vehicles").glob("part-*.parquet"))) == 3
    table = read_table(tmp_path, "vehicles")
    assert table.schema == VEHICLE_SCHEMA
    for name, values in want.items():
        got = table[name].to_pylist()
        if pa.types.is_floating(VEHICLE_SCHEMA.field(name).type):
            assert [math.isnan(v) for v in got] == [math.isnan(v) for v in values], name
            assert [v for v in got if not math.isnan(v)] == [
                float(v) for v in values if not math.isnan(v)
            ], name
        else:
            assert got == [type(got[0])(v) for v in values], name


def test_a_step_with_a_short_or_missing_column_is_refused(tmp_path) -> None:
    """Breaks if rows of unequal columns are taken (the table's rows would shift against
    each other) or a missing column passes silently."""
    recorder = Recorder(tmp_path)
    cols = step_columns(0, 3, True)
    cols["x"] = np.zeros(2)
    with pytest.raises(ValueError, match="vehicle column x has 2 rows: expected 3"):
        recorder.vehicles(cols)  # type: ignore[arg-type]
    del cols["x"]
    with pytest.raises(KeyError, match="x"):
        recorder.vehicles(cols)  # type: ignore[arg-type]
    assert recorder.close()["vehicles"] == 0


def test_a_none_in_a_sequence_column_is_recorded_as_a_null(tmp_path) -> None:
    """Breaks if a None handed over in a list (hand-built records use it for a value
    not known) becomes a number: NaN in a float column, garbage in an int column."""
    recorder = Recorder(tmp_path)
    cols = step_columns(0, 3, True)
    cols["cbf_active"] = [1, None, 2]
    cols["ref_x"] = [None, 1.5, 2.5]
    recorder.vehicles(cols)  # type: ignore[arg-type]
    recorder.close()
    table = read_table(tmp_path, "vehicles")
    assert table["cbf_active"].to_pylist() == [1, None, 2]
    assert table["ref_x"].to_pylist() == [None, 1.5, 2.5]
    assert table["x"].null_count == 0
