"""The report's figures read part by part equal those of the whole vehicle table.

``build_report`` never reads ``record/vehicles`` whole (a 3600 s ``four_way_dense``
record is 1.2 million rows; reading it whole took the process to 964 MiB, issue 20):
the spacing and the relation rule go over chunks of whole steps
(:func:`cosim.report.recorder.iter_steps`), the tracking, filter, junction and
identity figures over rows filtered part by part. Here one real run of
``four_way_dense`` (20 s, seed 42) is re-cut into parts of 7 steps, one step split
across two parts (the recorder never writes that; the chunks must still hold whole
steps), and each streamed figure is compared with the figure of the whole table as the
builder computed it before, exactly: same rows in the same order, so the same floats.

The real run has no pair below its bound, so the relation rule's judging of episodes
is compared on the hand-built record of ``test_report_handbuilt.py`` (three episodes),
cut with a step split between the two vehicles of a pair below ``d_min``.

Broken variant tried: :func:`iter_steps` yielding every part as it is (no merge of a
step split across parts): the chunk test counts one chunk per part, and on the
hand-built record the split step's pair is never formed (spacing and relation differ).
"""

from __future__ import annotations

import itertools
import json
import shutil

import pyarrow as pa
import pyarrow.parquet as pq
import pytest
from test_report_handbuilt import _row

from cosim.cli.main import main
from cosim.report.builder import build_report
from cosim.report.episodes import COLUMNS as EPISODE_COLUMNS
from cosim.report.episodes import relation_episodes, relation_episodes_chunks
from cosim.report.junctions import junction_figures, read_junctions
from cosim.report.metrics import SPACING_COLUMNS, filter_from_record, tracking_from_record
from cosim.report.recorder import STEP_SCHEMA, VEHICLE_SCHEMA, Recorder, iter_steps, read_table
from cosim.report.run_folder import open_run
from cosim.report.spacing import spacing_from_chunks, spacing_from_record, step_dt
from cosim.safety.lanes import LANES_FILE, LaneRelations
from cosim.scenario.loader import load_scenario

EXIT_OK, EXIT_FAILED = 0, 1
PART_STEPS = 7  # steps per re-cut part
HANDBUILT_CUTS = (0, 5, 14, 24)  # rows of the hand-built record's three parts


@pytest.fixture(scope="module")
def folders(tmp_path_factory):
    """(the run folder, its copy with the record re-cut into small parts)."""
    base = tmp_path_factory.mktemp("streamed")
    out = base / "run"
    code = main(["run", "four_way_dense", "--until", "20", "--out", str(out), "--quiet"])
    assert code in (EXIT_OK, EXIT_FAILED)
    cut = base / "cut"
    shutil.copytree(out, cut)
    whole = read_table(out, "vehicles")
    folder = cut / "record" / "vehicles"
    for p in folder.glob("part-*.parquet"):
        p.unlink()
    step = whole["step"].to_numpy()
    bounds = list(range(int(step.min()), int(step.max()) + 1, PART_STEPS))[1:]
    cuts = [int((step < b).sum()) for b in bounds]
    # split the last step of the part whose last step has the most rows: two rows stay,
    # the rest go on in the next part
    rows = [int((step == b - 1).sum()) for b in bounds]
    split = rows.index(max(rows))
    assert rows[split] >= 3
    cuts[split] = cuts[split] - rows[split] + 2
    edges = [0, *cuts, whole.num_rows]
    for i, (a, b) in enumerate(itertools.pairwise(edges)):
        pq.write_table(whole.slice(a, b - a), folder / f"part-{i:05d}.parquet")
    assert len(edges) > 5
    return out, cut


def test_chunks_hold_whole_steps_in_step_order(folders) -> None:
    _, cut = folders
    chunks = list(iter_steps(cut, ["step", "id"]))
    whole = read_table(cut, "vehicles", ["step", "id"])
    assert len(chunks) == len(list((cut / "record" / "vehicles").glob("*.parquet"))) - 1
    assert pa.concat_tables(chunks).equals(whole)  # already in step order
    last = [set(c["step"].to_pylist()) for c in chunks]
    for a, b in itertools.pairwise(last):
        assert max(a) < min(b)


def test_streamed_spacing_and_relation_equal_the_whole_table(folders) -> None:
    _, cut = folders
    run = open_run(cut)
    whole = read_table(cut, "vehicles")
    d_min = run.scenario.envelope.d_min
    streamed = spacing_from_chunks(
        iter_steps(cut, list(SPACING_COLUMNS)), d_min, step_dt(whole["t"].to_numpy())
    )
    assert streamed == spacing_from_record(whole, d_min)
    lanes = LaneRelations.from_json(json.loads((cut / LANES_FILE).read_text()))
    params = run.scenario.envelope.rule_params()
    columns = [*EPISODE_COLUMNS, "lane", "movement"]
    got = relation_episodes_chunks(lambda: iter_steps(cut, columns), lanes, params)
    want = relation_episodes(whole, lanes, params)
    assert got == want
    assert streamed["min_distance_m"] is not None  # pairs were measured


def test_streamed_relation_episodes_judged_as_the_whole_table(tmp_path) -> None:
    """The hand-built record of ``test_report_handbuilt.py`` (the real run above has no
    pair below its bound, so no episode to judge), a part per two steps."""
    scenario = load_scenario("four_way")
    recorder = Recorder(tmp_path)
    for k in range(6):
        rows = [_row(vid, k) for vid in ("A", "B", "H", "H2")]
        recorder.vehicles({name: [r[name] for r in rows] for name in VEHICLE_SCHEMA.names})
        recorder.step({name: 0 for name in STEP_SCHEMA.names} | {"step": k, "min_pair": ""})
    recorder.close()
    whole = read_table(tmp_path, "vehicles")
    folder = tmp_path / "record" / "vehicles"
    (folder / "part-00000.parquet").unlink()
    # four rows a step, A first: step 1 (A-B 4.0 m) split between A and B
    for i, (a, b) in enumerate(itertools.pairwise(HANDBUILT_CUTS)):
        pq.write_table(whole.slice(a, b - a), folder / f"part-{i:05d}.parquet")
    params = scenario.envelope.rule_params()
    want = relation_episodes(whole, None, params)
    got = relation_episodes_chunks(
        lambda: iter_steps(tmp_path, [*EPISODE_COLUMNS, "lane", "movement"]), None, params
    )
    assert got == want
    assert want["episodes"]["count"] == 3  # A-B steps 1-2, A-H step 3, A-B step 5
    d_min = scenario.envelope.d_min
    dt = step_dt(whole["t"].to_numpy())
    spacing = spacing_from_chunks(iter_steps(tmp_path, list(SPACING_COLUMNS)), d_min, dt)
    assert spacing == spacing_from_record(whole, d_min)
    assert spacing["spacing_episodes"]["count"] == 3


def test_report_of_the_cut_record_equals_the_whole_table_figures(folders) -> None:
    out, cut = folders
    run = open_run(cut)
    report = build_report(cut, run.scenario, wall_s=1.0)
    assert report == {**build_report(out, open_run(out).scenario, wall_s=1.0), "run_dir": str(cut)}
    whole = read_table(cut, "vehicles")
    assert report["tracking"] == tracking_from_record(whole)
    assert report["cbf"] == filter_from_record(whole, run.scenario.run.substeps)
    assert report["tracking"]["overall"]["position"]["samples"] > 0
    junctions = read_junctions(cut)
    assert junctions
    figures = junction_figures(
        whole,
        read_table(cut, "events"),
        junctions,
        run.scenario.run.dt_sumo,
        run.scenario.planner.v_max,
        report["simulated_s"],
    )
    assert report["junctions"] == figures
    assert report["vehicles"]["automated"] == len(
        set(whole.filter(whole["automated"])["id"].to_pylist())
    )
