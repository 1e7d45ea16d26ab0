"""``bench/efficiency.py``: the capacity of each controller and the 1.25 target, read off a
sweep's swept demands only (hand-built sweep rows: the figures are the bench's arithmetic,
the sweep itself is ``cosim baseline --demand``, tested in ``test_baseline.py``)."""

from __future__ import annotations

import base64
import json

import pytest

from bench import efficiency
from cosim.report import baseline_page

RATIO_TOL = 1e-12  # the ratios are one division of the swept demands


def _rows(delays: dict[str, dict[float, float]]) -> list[dict]:
    """Sweep summary rows: per demand, each controller's mean total delay [s]."""
    demands = sorted({q for by in delays.values() for q in by})
    return [
        {
            "demand_veh_per_hour": q,
            "controllers": {
                c: {"throughput_veh_per_h": q, "mean_total_delay_s": by[q]}
                for c, by in delays.items()
                if q in by
            },
            "ratios_cosim_to_actuated": {"throughput": None, "mean_total_delay": None},
        }
        for q in demands
    ]


def test_capacity_is_bracketed_by_the_swept_demands() -> None:
    rows = _rows({"cosim": {2000: 10.0, 3000: 20.0, 4000: 50.0, 5000: 120.0}})
    b = efficiency.capacity_bounds(rows, "cosim")
    assert b["served_veh_per_h"] == 3000
    assert b["first_over_veh_per_h"] == 4000
    assert not b["censored"] and b["monotone"]
    # the chord from (3000, 20 s) to (4000, 50 s) reaches 30 s a third of the way
    assert b["interpolated_veh_per_h"] == pytest.approx(3000 + 1000 / 3, abs=1e-9)


def test_a_controller_never_over_30_s_has_only_a_lower_bound() -> None:
    rows = _rows({"actuated": {2000: 12.0, 3000: 25.0}})
    b = efficiency.capacity_bounds(rows, "actuated")
    assert b["served_veh_per_h"] == 3000
    assert b["first_over_veh_per_h"] is None and b["interpolated_veh_per_h"] is None
    assert b["censored"]


def test_a_dip_below_30_s_above_a_failing_demand_is_flagged() -> None:
    rows = _rows({"cosim": {2000: 35.0, 3000: 28.0, 4000: 60.0}})
    b = efficiency.capacity_bounds(rows, "cosim")
    assert b["served_veh_per_h"] == 3000 and b["first_over_veh_per_h"] == 4000
    assert not b["monotone"]


@pytest.mark.parametrize(
    ("cosim", "actuated", "met", "low", "high"),
    [
        # the signal fails at 4000, the co-simulation serves 5000 and fails at 6000
        ({2000: 5, 5000: 25, 6000: 40}, {2000: 10, 3000: 20, 4000: 40}, True, 5000 / 4000, 2.0),
        # the co-simulation fails first: even its upper bound is below 1.25
        ({2000: 10, 3000: 50}, {2000: 9, 3000: 20, 4000: 35}, False, 2000 / 4000, 1.0),
        # the signal never failed: no upper bound of its capacity, the target undecided
        ({2000: 10, 4000: 20, 6000: 50}, {2000: 9, 3000: 20, 4000: 25}, None, 0.0, 6000 / 4000),
        # the sweep's bracket straddles 1.25: undecided
        ({2000: 5, 3000: 10, 5000: 40}, {2000: 9, 3000: 20, 4000: 35}, None, 0.75, 5000 / 3000),
    ],
)
def test_the_capacity_target_is_met_only_when_the_sweep_decides_it(
    cosim, actuated, met, low, high
) -> None:
    rows = _rows({"cosim": cosim, "actuated": actuated})
    t = efficiency.targets(rows)
    assert t["capacity_at_least_1.25_actuated"] is met
    lo, hi = t["capacity_ratio_bounds"]
    assert lo == pytest.approx(low, abs=RATIO_TOL)
    assert hi == pytest.approx(high, abs=RATIO_TOL)
    c, a = efficiency.capacity(rows, "cosim"), efficiency.capacity(rows, "actuated")
    assert t["capacity_ratio_cosim_to_actuated"] == pytest.approx(c / a, abs=RATIO_TOL)
    assert lo <= t["capacity_ratio_cosim_to_actuated"] <= hi


def test_the_json_line_and_the_plot_from_an_earlier_sweep(tmp_path, capsys) -> None:
    rows = _rows({"cosim": {2000: 10.0, 3000: 45.0}, "actuated": {2000: 9.0, 3000: 22.0}})
    sweep = {
        "scenario": "four_way",
        "seed": 42,
        "duration_s": 600.0,
        # as a folder put together from separate runs lists them: its first demand's only
        "controllers": ["actuated"],
        "summary": rows,
    }
    (tmp_path / "sweep.json").write_text(json.dumps(sweep))
    plot = tmp_path / "plot" / "delay_demand.png"
    assert efficiency.main(["--from", str(tmp_path), "--json", "--plot", str(plot)]) == 0
    result = json.loads(capsys.readouterr().out.strip().splitlines()[-1])
    assert result["capacity_veh_per_h"] == {"cosim": 2000, "actuated": 3000}
    assert result["capacity"]["actuated"]["censored"]
    assert result["targets"]["capacity_at_least_1.25_actuated"] is False
    assert plot.read_bytes()[:8] == base64.b64decode("iVBORw0KGgo=")  # the PNG signature


def test_the_bench_and_the_sweep_page_use_one_threshold() -> None:
    assert efficiency.CAPACITY_DELAY_S == baseline_page.CAPACITY_DELAY_S


def test_the_limits_read_each_column_and_the_cosim_folders(tmp_path) -> None:
    traffic = {
        "throughput_veh_per_h": 1800.0,
        "due": 300,
        "inserted": 290,
        "not_inserted": 10,
        "total_delay_s": {"mean": 40.0},
        "wait_before_insertion_s": {"mean": 25.0},
    }
    use = {
        "entry_gap_median_second_half_s": 1.6,
        "inside_mean_while_occupied": 2.0,
        "inside_max": 5,
    }
    sweep = {
        "runs": [
            {
                "demand_veh_per_hour": 3000.0,
                "columns": {
                    "cosim": {"traffic": traffic, "junction_use": use},
                    "actuated": {"traffic": traffic, "junction_use": None},
                },
            }
        ]
    }
    folder = tmp_path / "3000" / "cosim"
    folder.mkdir(parents=True)
    held = {"a": 10.0, "b": 30.0}
    (folder / "departures.json").write_text(json.dumps({"held_s": held, "not_inserted": []}))
    (folder / "report.json").write_text(json.dumps({"cbf": {"infeasible": 7}}))
    (row,) = efficiency.limits(sweep, tmp_path)
    c, a = row["controllers"]["cosim"], row["controllers"]["actuated"]
    assert c["guard_held_vehicles"] == 2
    assert c["guard_hold_mean_s"] == pytest.approx(20.0) and c["guard_hold_max_s"] == 30.0
    assert c["filter_infeasible_substeps"] == 7
    assert c["mean_wait_before_insertion_s"] == 25.0 and c["inside_max"] == 5
    assert "guard_held_vehicles" not in a and a["inside_max"] is None


@pytest.mark.slow
def test_jobs_side_by_side_give_the_serial_sweeps_figures(tmp_path, capsys) -> None:
    """``--jobs 2`` (one ``cosim baseline`` per demand, then ``--rebuild``) against the
    serial sweep, on SUMO alone (deterministic): the same rows to the digit."""
    common = ["--demands", "500,1000", "--duration", "60", "--controllers", "actuated", "--json"]
    results = []
    for name, extra in (("serial", []), ("jobs", ["--jobs", "2"])):
        assert efficiency.main([*common, *extra, "--out", str(tmp_path / name)]) == 0
        results.append(json.loads(capsys.readouterr().out.strip().splitlines()[-1]))
    serial, jobs = results
    assert [r["demand_veh_per_hour"] for r in jobs["rows"]] == [500, 1000]
    assert jobs["rows"] == serial["rows"]
    assert sorted(p.name for p in (tmp_path / "jobs").iterdir() if p.is_dir()) == ["1000", "500"]


def test_a_setting_reaches_every_baseline_command() -> None:
    args = efficiency.argparse.Namespace(
        scenario="four_way",
        duration=60.0,
        seed=42,
        controllers="cosim",
        set=["planner.policy=phase", "planner.headway_time=1.0"],
    )
    cmd = efficiency._baseline_cmd(args, "3000", efficiency.Path("/tmp/x"))
    assert cmd[cmd.index("--demand") + 1] == "3000"
    assert [cmd[k + 1] for k, c in enumerate(cmd) if c == "--set"] == args.set


@pytest.mark.parametrize(("share", "met"), [(0.99, True), (0.97, False), (None, None)])
def test_the_2000_throughput_target_on_the_reachable_cohort(share, met) -> None:
    """At 2000 veh/h the served share of the reachable cohort decides the 0.98 target
    (None when the sweep's runs carry no share: written before the figure existed)."""
    rows = _rows({"cosim": {2000.0: 8.0}, "actuated": {2000.0: 9.0}})
    rows[0]["controllers"]["cosim"]["reachable_share"] = share
    assert efficiency.targets(rows)["served_2000_at_least_0.98_reachable"] is met
