"""cosim.scenario.loader: the shipped scenarios load, resolved() round-trips, every error names
file, key and value."""

from __future__ import annotations

import json
import re
import shutil
import tomllib
from dataclasses import fields, replace
from pathlib import Path

import pytest

from cbf.params import InputBounds
from cosim.errors import CosimError, ScenarioError
from cosim.safety.envelope import SAFETY_DEFAULTS
from cosim.scenario.loader import (
    SCENARIO_ROOT,
    Scenario,
    available_scenarios,
    default_document,
    load_scenario,
)
from tracker.params import Law, Sensitivity

SHIPPED = ("four_way", "four_way_dense", "four_way_mixed")
SUBSTEPS = 10  # dt_sumo 0.1 s / dt_ctrl 0.01 s
D_MIN_M = 5.0  # the safety spec
SEED = 42
DURATION_S = 600.0
ALPHA_PER_S = 20.0


# --- helpers -----------------------------------------------------------------------
def copy_scenario(tmp_path: Path, name: str = "four_way", folder: str | None = None) -> Path:
    """A writable copy of a shipped scenario folder."""
    target = tmp_path / (folder or name)
    shutil.copytree(SCENARIO_ROOT / name, target, ignore=shutil.ignore_patterns("__pycache__"))
    return target


def set_key(toml: Path, table: str, key: str, literal: str | None) -> None:
    """Replace (or with ``literal=None`` delete) ``key`` inside ``[table]`` of a TOML file."""
    lines = toml.read_text(encoding="utf-8").splitlines(keepends=True)
    current, hits = "", 0
    for i, line in enumerate(lines):
        header = re.match(r"^\[(\w+)\]", line)
        if header:
            current = header.group(1)
        elif current == table and re.match(rf"^{re.escape(key)}\s*=", line):
            lines[i] = "" if literal is None else f"{key} = {literal}\n"
            hits += 1
    assert hits == 1, f"{table}.{key} occurs {hits} times in {toml}"
    toml.write_text("".join(lines), encoding="utf-8")


def add_line(toml: Path, table: str, line: str) -> None:
    """Insert ``line`` right after the ``[table]`` header."""
    text = toml.read_text(encoding="utf-8")
    header = re.search(rf"^\[{table}\][^\n]*\n", text, flags=re.MULTILINE)
    assert header is not None
    toml.write_text(text[: header.end()] + line + "\n" + text[header.end() :], encoding="utf-8")


def load_error(spec: object, overrides: dict[str, object] | None = None) -> str:
    """The message of the ScenarioError that loading ``spec`` raises."""
    with pytest.raises(ScenarioError) as info:
        load_scenario(spec, overrides)  # type: ignore[arg-type]
    return str(info.value)


def assert_names(message: str, *parts: str) -> None:
    for part in parts:
        assert part in message, f"{part!r} not in {message!r}"


def flatten(resolved: dict[str, object]) -> dict[str, object]:
    out: dict[str, object] = {}
    for key, value in resolved.items():
        if isinstance(value, dict):
            out.update({f"{key}.{k}": v for k, v in value.items()})
        else:
            out[key] = value
    return out


# --- shipped scenarios ---------------------------------------------------------------
def test_available_scenarios_lists_the_shipped_ones() -> None:
    assert set(SHIPPED) <= set(available_scenarios())
    assert available_scenarios() == sorted(available_scenarios())


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_scenario_loads(name: str) -> None:
    scenario = load_scenario(name)
    assert scenario.name == name
    assert scenario.source == SCENARIO_ROOT / name / "scenario.toml"
    assert scenario.files.folder == SCENARIO_ROOT / name
    for path in (scenario.files.sumocfg, scenario.files.net, scenario.files.routes):
        assert path.is_absolute() and path.is_file() and path.parent == SCENARIO_ROOT / name
    assert scenario.run.substeps == SUBSTEPS
    assert (scenario.run.seed, scenario.run.duration) == (SEED, DURATION_S)
    assert scenario.automated_types == ("automated",)
    assert scenario.control_zone.junction == "C"
    assert scenario.cbf_enabled is True
    assert scenario.cbf.d_min == D_MIN_M
    assert scenario.cbf.bounds == InputBounds.from_limits(scenario.limits)
    assert scenario.cbf.wheelbase == scenario.plant.wheelbase
    assert scenario.tracker.law is Law.COMPENSATED
    assert scenario.tracker.sensitivity is Sensitivity.FULL
    assert scenario.tracker.alpha == ALPHA_PER_S
    assert scenario.plant == scenario.predictor


def test_a_path_equals_its_name() -> None:
    assert load_scenario(SCENARIO_ROOT / "four_way") == load_scenario("four_way")
    assert load_scenario(SCENARIO_ROOT / "four_way" / "scenario.toml") == load_scenario("four_way")


def test_copied_folder_loads_by_path(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path, "four_way_mixed", folder="my_network")
    scenario = load_scenario(folder)
    assert scenario.source == folder.resolve() / "scenario.toml"
    assert scenario.files.net == folder.resolve() / "four_way_mixed.net.xml"
    assert scenario.name == "four_way_mixed"  # the name is the file's, not the folder's
    shipped = load_scenario("four_way_mixed")
    assert scenario.resolved()["run"] == shipped.resolved()["run"]
    assert scenario.cbf == shipped.cbf and scenario.planner == shipped.planner
    assert load_scenario(str(folder)) == scenario


# --- resolved() ----------------------------------------------------------------------
@pytest.mark.parametrize("name", SHIPPED)
def test_resolved_round_trips_through_json(name: str, tmp_path: Path) -> None:
    scenario = load_scenario(name)
    resolved = scenario.resolved()
    text = json.dumps(resolved)  # plain data: no default= needed
    assert json.loads(text) == resolved
    assert resolved["tracker"]["law"] == "compensated"  # type: ignore[index]
    assert resolved["files"]["net"] == str(scenario.files.net)  # type: ignore[index]
    assert "bounds" not in resolved["cbf"]  # type: ignore[operator]
    record = tmp_path / "run" / "scenario.json"
    record.parent.mkdir()
    record.write_text(text, encoding="utf-8")
    again = load_scenario(record)
    assert again.resolved() == resolved
    for f in fields(Scenario):
        if f.name not in ("source", "files", "defaulted"):  # a JSON names every key
            assert getattr(again, f.name) == getattr(scenario, f.name), f.name
    assert again.files.net == scenario.files.net
    assert again.source == record.resolve()


def test_resolved_round_trips_through_overrides() -> None:
    scenario = load_scenario("four_way_dense", {"run.seed": 3, "cbf.enabled": False})
    again = load_scenario("four_way", flatten(scenario.resolved()))
    assert again.resolved() == scenario.resolved()


def test_resolved_covers_every_key_of_the_file() -> None:
    """Every key of the file is resolved, and the optional [safety] table (absent from
    the shipped files) is written with its defaults. Fails if resolved() drops a key or
    a run folder's config.json lacks the rule's parameters."""
    with (SCENARIO_ROOT / "four_way" / "scenario.toml").open("rb") as handle:
        document = tomllib.load(handle)
    scenario = load_scenario("four_way")
    resolved = flatten(scenario.resolved())
    assert set(resolved) == set(flatten(document)) | set(scenario.defaulted)
    # the keys added since the shipped files were written
    assert set(scenario.defaulted) == {
        "control_zone.traffic_light",
        "control_zone.junctions",
        "run.deadlock_timeout",
        "run.ssm_device",
        "planner.update_budget",
        "planner.phase_size",
        "planner.phase_window",
        "planner.phase_margin",
        "planner.packed_gap",
        "planner.exit_room",
        "planner.standing_reservation",
        "planner.exit_window",
        "planner.barrier_window",
        "cbf.lateral_kappa",
        "cbf.crossing_barrier",
        "cbf.backup_rows",
        *(f"safety.{k}" for k in SAFETY_DEFAULTS),
    }
    assert scenario.resolved()["safety"] == SAFETY_DEFAULTS


# The four_way family's faster turns, measured on that network only (docs/efficiency.md,
# "What the delay at 1000 veh/h is made of"); a user's network keeps the slower defaults:
# on the skewed four-way they made vehicles that cannot steer its corners run wide into
# SUMO collisions (tests/cosim/test_your_network.py).
FOUR_WAY_TUNED = {
    "planner.lateral_accel_max": (2.5, 5.5),
    "planner.yaw_rate_max": (0.0, 0.64),
    "planner.exit_accel": (1.5, 2.0),
    # measured on four_way and four_way_dense only (docs/efficiency.md, "2000 veh/h on four
    # draws"); four_way_mixed keeps 1.5 s
    "planner.headway_time": (1.5, 1.0),
    "planner.follower_areas": (True, False),
    # the slot search's check cap, measured on the four_way scenarios only (docs/measured.md,
    # "The slot search's check cap"); a user's network keeps it off
    "planner.search_checks": (0, 30),
    # 15 Euler steps over the horizon, measured on the four_way family only (docs/tracker.md)
    "tracker.predictor_step": (0.01, 0.02),
}


def test_defaults_are_the_shipped_values() -> None:
    """defaults.toml holds four_way's values but for its tuned turns: a file with only the
    folder's keys and those equals it."""
    with (SCENARIO_ROOT / "four_way" / "scenario.toml").open("rb") as handle:
        document = tomllib.load(handle)
    minimal = {k: document[k] for k in ("name", "description")}
    shipped = load_scenario("four_way").resolved()
    defaults = flatten(default_document())
    for key, value in flatten(shipped).items():
        if key in FOUR_WAY_TUNED:
            assert (defaults[key], value) == FOUR_WAY_TUNED[key], key
        elif key in defaults:
            assert defaults[key] == value, key
    assert minimal  # name and description are not defaulted to the shipped ones


# --- overrides -----------------------------------------------------------------------
def test_overrides_with_typed_values() -> None:
    overrides = {"run.seed": 7, "run.duration": 30.0, "tracker.alpha": 10.0, "cbf.enabled": False}
    scenario = load_scenario("four_way", overrides)
    assert scenario.run.seed == overrides["run.seed"]
    assert scenario.run.duration == overrides["run.duration"]
    assert scenario.tracker.alpha == overrides["tracker.alpha"]
    assert scenario.cbf_enabled is False
    assert load_scenario("four_way").run.seed == SEED  # the file is untouched


def test_overrides_from_command_line_strings() -> None:
    typed = load_scenario("four_way", {"run.seed": 7, "run.duration": 30.0, "cbf.enabled": False})
    text = load_scenario(
        "four_way", {"run.seed": "7", "run.duration": "30", "cbf.enabled": "false"}
    )
    assert text == typed
    assert isinstance(text.run.duration, float) and isinstance(text.run.seed, int)
    law = load_scenario("four_way", {"tracker.law": "static", "cbf.responsibility": "fixed"})
    assert law.tracker.law is Law.STATIC and law.cbf.responsibility == "fixed"
    mixed = load_scenario("four_way_mixed", {"vehicles.automated_types": "automated, human"})
    assert mixed.automated_types == ("automated", "human")


@pytest.mark.parametrize("key", ["run.sed", "seed", "tracker.alpha.x", "bogus.alpha", "cbf.gamma"])
def test_unknown_override_key_fails(key: str) -> None:
    message = load_error("four_way", {key: 1})
    assert_names(message, str(SCENARIO_ROOT / "four_way" / "scenario.toml"), key, "unknown key")


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("run.seed", "seven", "an integer"),
        ("run.seed", 7.5, "an integer"),
        ("cbf.enabled", "maybe", "a boolean"),
        ("tracker.alpha", "fast", "a number"),
        ("tracker.alpha", True, "a number"),
    ],
)
def test_override_of_wrong_type_fails(key: str, value: object, expected: str) -> None:
    message = load_error("four_way", {key: value})
    assert_names(message, "scenario.toml", f"override {key}", repr(value), expected)


def test_override_with_bad_value_fails_and_says_override() -> None:
    message = load_error("four_way", {"tracker.alpha": "-1"})
    assert_names(message, "scenario.toml", "override tracker.alpha", "-1.0", "TrackerParams")


# --- errors: locating and reading ----------------------------------------------------
def test_error_family() -> None:
    assert issubclass(ScenarioError, CosimError) and issubclass(ScenarioError, ValueError)


def test_missing_folder(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere"
    assert_names(load_error(missing), str(missing), "no such folder")
    assert_names(load_error("no_such_scenario"), "'no_such_scenario'", "four_way")


def test_missing_scenario_toml_takes_every_default(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    (folder / "scenario.toml").unlink()
    scenario = load_scenario(folder)
    shipped = load_scenario("four_way")
    assert scenario.name == "four_way"  # the folder's name
    assert scenario.files.sumocfg == folder.resolve() / "four_way.sumocfg"
    assert scenario.control_zone == shipped.control_zone  # junction C found in the network
    tuned = {
        table: {k.split(".")[1]: v[1] for k, v in FOUR_WAY_TUNED.items() if k.startswith(table)}
        for table in ("planner", "tracker")
    }
    assert scenario.cbf == shipped.cbf
    assert replace(scenario.planner, **tuned["planner"]) == shipped.planner
    assert replace(scenario.tracker, **tuned["tracker"]) == shipped.tracker
    assert "files.net" in scenario.defaulted and "control_zone.junction" in scenario.defaulted


def test_folder_without_sumo_files(tmp_path: Path) -> None:
    assert_names(load_error(tmp_path), str(tmp_path), "no .sumocfg or .net.xml")


@pytest.mark.parametrize(
    ("key", "value"), [("net", "four_way.net.xml"), ("sumocfg", "four_way.sumocfg")]
)
def test_missing_referenced_file(tmp_path: Path, key: str, value: str) -> None:
    folder = copy_scenario(tmp_path)
    (folder / value).unlink()
    message = load_error(folder)
    assert_names(
        message, str(folder / "scenario.toml"), f"files.{key}", repr(value), "no such file"
    )


def test_toml_syntax_error_names_the_line(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    toml = folder / "scenario.toml"
    lines = toml.read_text(encoding="utf-8").splitlines(keepends=True)
    bad_line = 10
    lines.insert(bad_line - 1, "duration = = 3\n")
    toml.write_text("".join(lines), encoding="utf-8")
    assert_names(load_error(folder), str(toml), "TOML syntax error", f"line {bad_line}")


def test_wrong_schema_tag(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    toml = folder / "scenario.toml"
    toml.write_text(toml.read_text().replace('"scenario/1"', '"scenario/2"'), encoding="utf-8")
    assert_names(load_error(folder), str(toml), "schema", "'scenario/2'", "'scenario/1'")


# --- errors: keys and types ------------------------------------------------------------
def test_missing_key_takes_its_default(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", "run", "seed", None)
    scenario = load_scenario(folder)
    assert scenario.run.seed == default_document()["run"]["seed"]
    assert "run.seed" in scenario.defaulted


def test_missing_table_takes_its_defaults(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    toml = folder / "scenario.toml"
    text = toml.read_text(encoding="utf-8")
    start, end = text.index("\n[limits]") + 1, len(text)
    toml.write_text(text[:start] + text[end:], encoding="utf-8")
    scenario = load_scenario(folder)
    assert scenario.limits == load_scenario("four_way").limits
    assert {f"limits.{k}" for k in ("a_min", "a_max", "jerk_max")} <= set(scenario.defaulted)


def test_every_problem_of_a_file_is_reported_together(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    toml = folder / "scenario.toml"
    set_key(toml, "run", "seed", '"x"')
    set_key(toml, "cbf", "kappa1", '"fast"')
    add_line(toml, "planner", "v_maxx = 10.0")
    set_key(toml, "control_zone", "junction", '"Z"')
    with pytest.raises(ScenarioError) as info:
        load_scenario(folder)
    problems = info.value.problems  # type: ignore[attr-defined]
    assert len(problems) == 4, problems
    for part in ("run.seed = 'x'", "cbf.kappa1 = 'fast'", "planner.v_maxx", "junction = 'Z'"):
        assert any(part in p and str(toml) in p for p in problems), part


@pytest.mark.parametrize(
    ("table", "line", "key", "value"),
    [
        ("run", "sed = 1", "run.sed", "1"),
        ("cbf", "gamma = 1.0", "cbf.gamma", "1.0"),
        ("planner", "v_maxx = 10.0", "planner.v_maxx", "10.0"),
    ],
)
def test_unknown_key(tmp_path: Path, table: str, line: str, key: str, value: str) -> None:
    folder = copy_scenario(tmp_path)
    add_line(folder / "scenario.toml", table, line)
    message = load_error(folder)
    assert_names(message, str(folder / "scenario.toml"), key, value, "unknown key", "expected")


def test_unknown_top_level_table(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    toml = folder / "scenario.toml"
    toml.write_text(toml.read_text() + "\n[extra]\nx = 1\n", encoding="utf-8")
    assert_names(load_error(folder), str(toml), "extra", "{'x': 1}", "unknown key")


@pytest.mark.parametrize(
    ("table", "key", "literal", "expected"),
    [
        ("run", "seed", '"x"', "an integer"),
        ("run", "duration", '"long"', "a number"),
        ("tracker", "newton_iterations", "2.0", "an integer"),
        ("cbf", "enabled", '"yes"', "a boolean"),
        ("vehicles", "automated_types", '"automated"', "a list of strings"),
        ("plant", "m", "true", "a number"),
    ],
)
def test_wrong_type(tmp_path: Path, table: str, key: str, literal: str, expected: str) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", table, key, literal)
    message = load_error(folder)
    value = repr(json.loads(literal))
    assert_names(message, str(folder / "scenario.toml"), f"{table}.{key}", value, expected)


# --- errors: values --------------------------------------------------------------------
@pytest.mark.parametrize(
    ("table", "key", "literal", "cls"),
    [
        ("tracker", "alpha", "-1.0", "TrackerParams"),
        ("tracker", "law", '"fastest"', "TrackerParams"),
        ("cbf", "sensing_radius", "10.0", "FilterParams"),
        ("cbf", "braking_decel", "7.0", "FilterParams"),  # >= -limits.a_min
        ("planner", "policy", '"random"', "PlannerParams"),
        ("predictor", "m", "-1500.0", "BicycleParams"),
        ("limits", "delta_max", "2.0", "InputLimits"),
        ("control_zone", "radius", "0.0", "ControlZone"),
        ("run", "seed", "-1", "RunSettings"),
    ],
)
def test_bad_value_is_wrapped(tmp_path: Path, table: str, key: str, literal: str, cls: str) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", table, key, literal)
    message = load_error(folder)
    value = repr(json.loads(literal))
    assert_names(message, str(folder / "scenario.toml"), f"{table}.{key}", cls, value, "expected")


def test_dt_ratio_not_integer(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", "run", "dt_ctrl", "0.03")
    assert_names(load_error(folder), "scenario.toml", "run.dt_ctrl", "0.03", "integer")


def test_sumocfg_step_length_must_equal_dt_sumo(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    sumocfg = folder / "four_way.sumocfg"
    text = sumocfg.read_text(encoding="utf-8")
    sumocfg.write_text(text.replace('step-length value="0.1"', 'step-length value="0.2"'))
    assert_names(load_error(folder), "scenario.toml", "run.dt_sumo", "0.1", str(sumocfg), "0.2")


def test_sumocfg_without_step_length_is_accepted(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    sumocfg = folder / "four_way.sumocfg"
    text = sumocfg.read_text(encoding="utf-8")
    sumocfg.write_text(re.sub(r"\s*<step-length [^>]*/>", "", text), encoding="utf-8")
    assert load_scenario(folder, {"run.dt_sumo": 0.2}).run.substeps == 2 * SUBSTEPS


def test_net_must_be_the_sumocfg_net(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    shutil.copy(folder / "four_way.net.xml", folder / "other.net.xml")
    set_key(folder / "scenario.toml", "files", "net", '"other.net.xml"')
    assert_names(load_error(folder), "scenario.toml", "files.net", "other.net.xml", "net-file")


def test_unknown_junction(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", "control_zone", "junction", '"X"')
    assert_names(load_error(folder), "scenario.toml", "control_zone.junction", "'X'", "junction")


def test_unknown_automated_type(tmp_path: Path) -> None:
    folder = copy_scenario(tmp_path)
    set_key(folder / "scenario.toml", "vehicles", "automated_types", '["robot"]')
    message = load_error(folder)
    assert_names(message, "scenario.toml", "vehicles.automated_types", "'robot'", "automated")


@pytest.mark.parametrize(
    ("key", "value", "other"),
    [
        ("cbf.gamma_input", 200.0, "run.dt_ctrl"),
        ("planner.a_min", -7.0, "limits.a_min"),
        ("planner.a_max", 5.0, "limits.a_max"),
    ],
)
def test_checks_across_tables(key: str, value: float, other: str) -> None:
    message = load_error("four_way", {key: value})
    assert_names(message, "scenario.toml", key, repr(value), other)
