"""Load a scenario folder (``scenario.toml`` plus SUMO files) into frozen dataclasses.

A scenario is named by a folder under :data:`SCENARIO_ROOT` (``"four_way"``), by a
path to a folder of the same shape (users bring their own networks), by a path to a
``.sumocfg``, or by a path to a scenario file: a ``scenario.toml``, or the JSON written
from :meth:`Scenario.resolved` into a run folder (so a recorded run can be repeated
exactly). The schema (``schema = "scenario/1"``) is documented key by key in
``docs/scenarios.md``; docs/your_network.md is the user's guide.

Every key has a default (``cosim/scenario/defaults.toml``, the shipped scenarios'
values) except the ones found in the folder: ``[files]`` (the folder's one ``.sumocfg``,
or its one ``.net.xml`` and ``.rou.xml``), ``name`` (the folder's name) and
``control_zone.junction`` (the network's one junction joining three or more roads). A
folder of SUMO files without any ``scenario.toml`` therefore loads.

Validation happens here, once, before a run starts. Every problem of a file is collected
and reported together in one :class:`~cosim.errors.ScenarioError` (one line each, also in
its ``problems`` attribute) naming the file, the dotted key, the offending value and what
was expected: a missing folder or file, a TOML syntax error (with its line), an unknown
key (also in overrides), a wrong type, a value the parameter classes of :mod:`tracker`,
:mod:`cbf` or :mod:`planner` reject, ``dt_sumo / dt_ctrl`` not an integer, a wrong schema
tag, tables that disagree on the safety envelope (:mod:`cosim.safety.envelope`), and a
scenario inconsistent with its SUMO files (the sumocfg's ``step-length``, ``net-file``
and ``route-files`` when it sets them, the control-zone junction in the network and its
type, the automated vTypes in the routes). Checks that need SUMO itself (sumolib,
duarouter) are :mod:`cosim.sumo.checks`, run by ``cosim check`` and ``cosim run``.

Overrides map dotted keys to values (``{"run.seed": 7, "cbf.enabled": False}``);
a value may also be a command-line string (``"7"``, ``"false"``, ``"a,b"`` for a
list), converted to the type the key has in the schema.
"""

from __future__ import annotations

import enum
import functools
import importlib.resources
import json
import logging
import math
import os
import re
import tomllib
import typing
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field, fields, replace
from pathlib import Path

import sumo_scenarios
from cbf.params import FilterParams, InputBounds
from cosim.errors import ScenarioError
from cosim.safety.envelope import SafetyEnvelope
from cosim.scenario import sumo_files
from planner.parameters import FilterBarrier, PlannerParams
from tracker.params import BicycleParams, InputLimits, Law, TrackerParams
from tracker.rival_laws import RIVAL_LAWS

__all__ = [
    "SCENARIO_ROOT",
    "SCHEMA",
    "ControlZone",
    "RunSettings",
    "Scenario",
    "ScenarioFiles",
    "available_scenarios",
    "load_scenario",
]

logger = logging.getLogger(__name__)

SCENARIO_ROOT = Path(sumo_scenarios.__file__).resolve().parent
SCHEMA = "scenario/1"
SCENARIO_FILE = "scenario.toml"
RATIO_TOL = 1e-9  # relative tolerance of the integer check on dt_sumo / dt_ctrl
STEP_TOL_S = 1e-9  # |run.dt_sumo - sumocfg step-length| accepted as equal [s]
MAX_SEED = 2**31 - 1  # SUMO's --seed is a C int
DEFAULTS_FILE = "defaults.toml"  # package data of cosim.scenario
# junction types the planner can take over (docs/your_network.md); traffic lights are
# switched off for the run (control_zone.traffic_light = "off") or obeyed ("obey")
JUNCTION_TYPES = (
    "priority",
    "priority_stop",
    "right_before_left",
    "left_before_right",
    "unregulated",
    "allway_stop",
    "zipper",
    "traffic_light",
    "traffic_light_unregulated",
    "traffic_light_right_on_red",
)
TRAFFIC_LIGHT_OPTIONS = ("off", "obey")


@dataclass(frozen=True)
class ScenarioFiles:
    """The SUMO files of a scenario (absolute paths that exist).

    Parameters
    ----------
    folder : Path
        Folder of the scenario file; relative paths in ``[files]`` are relative to it.
    sumocfg : Path or None
        SUMO configuration; None for a folder with a network and routes but no
        ``.sumocfg`` (SUMO is then started with ``-n`` and ``-r``).
    net, routes : Path
        Network (``.net.xml``) and routes (``.rou.xml``).
    """

    folder: Path
    sumocfg: Path | None
    net: Path
    routes: Path

    def __post_init__(self) -> None:
        for f in fields(self):
            path = getattr(self, f.name)
            if path is None and f.name == "sumocfg":
                continue
            if not (isinstance(path, Path) and path.is_absolute() and path.exists()):
                raise ScenarioError(
                    f"ScenarioFiles.{f.name} = {str(path)!r}: expected an absolute path that exists"
                )


@dataclass(frozen=True)
class RunSettings:
    """Clocks and seed of a run.

    Parameters
    ----------
    duration : float
        Simulated time of a run [s].
    dt_sumo : float
        SUMO step [s].
    dt_ctrl : float
        Controller and plant substep [s]; ``dt_sumo / dt_ctrl`` must be an integer.
    seed : int
        SUMO ``--seed`` and the seed of every random draw of the run, in [0, 2^31 - 1].
    deadlock_timeout : float
        Simulated seconds [s] without a vehicle leaving the network while some vehicle
        stands still, after which the run ends as a deadlock (:mod:`cosim.runtime.watchdog`);
        0 disables the watchdog.
    ssm_device : bool
        SUMO's SSM device on the automated types (the report's TTC, DRAC and PET); off,
        SUMO skips its conflict search and the report says the SSM figures were not taken.
        The safety rule does not use it (it is computed from the record).
    """

    duration: float
    dt_sumo: float
    dt_ctrl: float
    seed: int
    deadlock_timeout: float = 60.0
    ssm_device: bool = True

    def __post_init__(self) -> None:
        for name in ("duration", "dt_sumo", "dt_ctrl"):
            value = getattr(self, name)
            if not (_is_number(value) and math.isfinite(value) and value > 0):
                raise ScenarioError(f"RunSettings.{name} = {value!r}: expected a number > 0 [s]")
        if isinstance(self.seed, bool) or not isinstance(self.seed, int):
            raise ScenarioError(f"RunSettings.seed = {self.seed!r}: expected an integer")
        if not 0 <= self.seed <= MAX_SEED:
            raise ScenarioError(
                f"RunSettings.seed = {self.seed!r}: expected an integer in [0, {MAX_SEED}]"
            )
        timeout = self.deadlock_timeout
        if not (_is_number(timeout) and math.isfinite(timeout) and timeout >= 0):
            raise ScenarioError(
                f"RunSettings.deadlock_timeout = {timeout!r}: expected a number >= 0 [s] "
                "(0: no watchdog)"
            )
        ratio = self.dt_sumo / self.dt_ctrl
        if round(ratio) < 1 or abs(ratio - round(ratio)) > RATIO_TOL * ratio:
            raise ScenarioError(
                f"RunSettings.dt_ctrl = {self.dt_ctrl!r}: expected dt_sumo / dt_ctrl to be an "
                f"integer >= 1 (dt_sumo = {self.dt_sumo!r} s, ratio {ratio:.6g})"
            )

    @property
    def substeps(self) -> int:
        """Controller substeps per SUMO step, ``round(dt_sumo / dt_ctrl)``."""
        return round(self.dt_sumo / self.dt_ctrl)


@dataclass(frozen=True)
class ControlZone:
    """The junction the planner controls and the extent of its zone.

    Parameters
    ----------
    junction : str
        Junction id in the network.
    radius : float
        Distance along the lane before the junction entry at which a vehicle is
        scheduled [m].
    release_distance : float
        Distance past the junction exit after which the planner forgets a vehicle [m].
    traffic_light : str
        What happens to the signals of a ``traffic_light`` junction: ``"off"``, switched
        off for the run and the planner takes over; ``"obey"``, the programme runs and the
        planner schedules each automated vehicle's arrival in the green of its link (a
        fixed-time programme only).
    junctions : tuple of str
        Several controlled junctions, each with its own planner (``["all"]`` in the
        file: every crossing of the network); empty: ``junction`` alone.
    """

    @property
    def ids(self) -> tuple[str, ...]:
        """The controlled junctions: ``junctions``, or ``(junction,)``."""
        return self.junctions or (self.junction,)

    junction: str
    radius: float
    release_distance: float
    traffic_light: str = "off"
    junctions: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        if not (isinstance(self.junction, str) and self.junction):
            raise ScenarioError(
                f"ControlZone.junction = {self.junction!r}: expected a non-empty junction id"
            )
        junctions = tuple(self.junctions)
        object.__setattr__(self, "junctions", junctions)
        if len(set(junctions)) != len(junctions) or not all(
            isinstance(j, str) and j for j in junctions
        ):
            raise ScenarioError(
                f"ControlZone.junctions = {list(junctions)!r}: expected distinct junction ids"
            )
        if junctions and self.junction not in junctions:
            raise ScenarioError(
                f"ControlZone.junction = {self.junction!r}: expected one of "
                f"control_zone.junctions = {list(junctions)!r} (or leave junction out)"
            )
        for name in ("radius", "release_distance"):
            value = getattr(self, name)
            if not (_is_number(value) and math.isfinite(value) and value > 0):
                raise ScenarioError(f"ControlZone.{name} = {value!r}: expected a number > 0 [m]")
        if self.traffic_light not in TRAFFIC_LIGHT_OPTIONS:
            raise ScenarioError(
                f"ControlZone.traffic_light = {self.traffic_light!r}: expected one of "
                f"{', '.join(map(repr, TRAFFIC_LIGHT_OPTIONS))}"
            )


@dataclass(frozen=True)
class Scenario:
    """Everything a run needs, validated (see the module docstring).

    ``envelope`` is what the planner, the filter, the report and the departure guard
    share; ``planner.barrier`` and the envelope's fields of ``cbf`` are built from it.
    """

    name: str
    description: str
    source: Path
    files: ScenarioFiles
    run: RunSettings
    automated_types: tuple[str, ...]
    control_zone: ControlZone
    planner: PlannerParams
    tracker: TrackerParams
    cbf_enabled: bool
    cbf: FilterParams
    plant: BicycleParams
    predictor: BicycleParams
    limits: InputLimits
    envelope: SafetyEnvelope
    # tracker.law when it names a rival law (tracker.rival_laws): the fleet runs that law
    # and ``tracker`` holds the NR tuning of the other keys, unused
    rival_law: str | None = None
    # dotted keys taken from the defaults or found in the folder (not in the file)
    defaulted: tuple[str, ...] = field(default=(), compare=False)

    def resolved(self) -> dict[str, object]:
        """Every setting as a plain JSON-serialisable nested dict.

        The dict has the layout of ``scenario.toml`` (paths as absolute strings, enums
        as lowercase names), so ``json.dump`` of it is a scenario file that
        :func:`load_scenario` reads back to an equal scenario.
        """
        return {
            "schema": SCHEMA,
            "name": self.name,
            "description": self.description,
            "files": {k: str(getattr(self.files, k) or "") for k in _SCHEMA["files"]},
            "run": _plain(self.run, _SCHEMA["run"]),
            "vehicles": {"automated_types": list(self.automated_types)},
            "control_zone": _plain(self.control_zone, _SCHEMA["control_zone"]),
            "planner": _plain(self.planner, _SCHEMA["planner"]),
            "tracker": {
                **_plain(self.tracker, _SCHEMA["tracker"]),
                **({"law": self.rival_law} if self.rival_law else {}),
            },
            "cbf": {"enabled": self.cbf_enabled, **_plain(self.cbf, _SCHEMA["cbf"], {"enabled"})},
            "plant": _plain(self.plant, _SCHEMA["plant"]),
            "predictor": _plain(self.predictor, _SCHEMA["predictor"]),
            "limits": _plain(self.limits, _SCHEMA["limits"]),
            "safety": {k: getattr(self.envelope, k) for k in _SCHEMA["safety"]},
        }


# --- schema ------------------------------------------------------------------------
# Kinds of values: what a key holds in the TOML document.
ALL_JUNCTIONS = "all"  # control_zone.junctions = "all": every crossing of the network
FLOAT, INT, BOOL, STR, STRS = "a number", "an integer", "a boolean", "a string", "a list of strings"
_TOP = {"schema": STR, "name": STR, "description": STR}


def _kinds(cls: type, skip: Iterable[str] = ()) -> dict[str, str]:
    """Kind of each dataclass field (enums are strings in TOML)."""
    hints = typing.get_type_hints(cls)
    out: dict[str, str] = {}
    for f in fields(cls):
        if f.name in skip:
            continue
        hint = hints[f.name]
        if hint is bool:
            out[f.name] = BOOL
        elif hint is int:
            out[f.name] = INT
        elif hint is float:
            out[f.name] = FLOAT
        elif hint in (str, Path) or (isinstance(hint, type) and issubclass(hint, enum.Enum)):
            out[f.name] = STR  # enums are their lowercase names in TOML
        elif hint == tuple[str, ...]:
            out[f.name] = STRS
        else:  # a new field type in a parameter class: extend this function
            raise TypeError(f"{cls.__name__}.{f.name}: no TOML kind for {hint!r}")
    return out


_SCHEMA: dict[str, dict[str, str]] = {
    "files": {"sumocfg": STR, "net": STR, "routes": STR},
    "run": _kinds(RunSettings),
    "vehicles": {"automated_types": STRS},
    "control_zone": _kinds(ControlZone),
    # barrier and lateral_clearance are built from the envelope ([cbf], [safety])
    "planner": _kinds(PlannerParams, skip={"barrier", "lateral_clearance", "look_ahead"}),
    "tracker": _kinds(TrackerParams),
    "cbf": {"enabled": BOOL, **_kinds(FilterParams, skip={"bounds"})},
    "plant": _kinds(BicycleParams),
    "predictor": _kinds(BicycleParams),
    "limits": _kinds(InputLimits),
    "safety": {"lateral_clearance": FLOAT, "look_ahead": FLOAT},  # cosim.safety.envelope
}
_TRUE, _FALSE = {"true", "1", "yes", "on"}, {"false", "0", "no", "off"}


def _is_number(value: object) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool)


def _plain(obj: object, keys: Mapping[str, str], skip: Iterable[str] = ()) -> dict[str, object]:
    out: dict[str, object] = {}
    for key in keys:
        if key in skip:
            continue
        value = getattr(obj, key)
        if isinstance(value, enum.Enum):
            value = value.name.lower()
        elif isinstance(value, tuple):
            value = list(value)
        elif isinstance(value, Path):
            value = str(value)
        out[key] = value
    return out


def _coerce(kind: str, value: object, *, text: bool) -> object:
    """Check ``value`` against ``kind``; with ``text``, also parse strings. Raises ValueError."""
    if text and isinstance(value, str) and kind != STR:
        raw = value.strip()
        if kind == BOOL and raw.lower() in _TRUE | _FALSE:
            return raw.lower() in _TRUE
        if kind == INT and re.fullmatch(r"[+-]?\d+", raw):
            return int(raw)
        if kind == FLOAT:
            try:
                return float(raw)
            except ValueError:
                pass
        if kind == STRS:
            return [part.strip() for part in raw.split(",") if part.strip()]
        raise ValueError(f"expected {kind}")
    ok = {
        BOOL: isinstance(value, bool),
        INT: isinstance(value, int) and not isinstance(value, bool),
        FLOAT: _is_number(value),
        STR: isinstance(value, str),
        STRS: isinstance(value, list | tuple) and all(isinstance(v, str) for v in value),
    }[kind]
    if not ok:
        raise ValueError(f"expected {kind}, got {type(value).__name__}")
    if kind == FLOAT:
        return float(typing.cast(float, value))
    if kind == STRS:
        return list(typing.cast(list[str], value))
    return value


# --- public functions ----------------------------------------------------------------
def available_scenarios() -> list[str]:
    """Names of the scenario folders shipped under :data:`SCENARIO_ROOT`, sorted."""
    return sorted(p.parent.name for p in SCENARIO_ROOT.glob(f"*/{SCENARIO_FILE}"))


@functools.cache
def default_document() -> dict[str, typing.Any]:
    """The defaults of every key (``cosim/scenario/defaults.toml``), as a TOML document."""
    text = importlib.resources.files("cosim.scenario").joinpath(DEFAULTS_FILE).read_text("utf-8")
    return tomllib.loads(text)


def defaults_text() -> str:
    """The commented text of ``defaults.toml`` (``cosim init`` quotes it)."""
    return importlib.resources.files("cosim.scenario").joinpath(DEFAULTS_FILE).read_text("utf-8")


def load_scenario(
    spec: str | os.PathLike[str], overrides: Mapping[str, object] | None = None
) -> Scenario:
    """Load and validate a scenario.

    Parameters
    ----------
    spec : str or path
        A scenario name under :data:`SCENARIO_ROOT`, a folder (with or without a
        ``scenario.toml``), a ``.sumocfg``, or a scenario file (``.toml``, or ``.json``
        as written from :meth:`Scenario.resolved`). A path that exists wins over a name.
    overrides : mapping, optional
        Dotted keys to values, applied after the file is read and checked; strings
        are converted to the key's type.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        For any problem; one line per problem, each naming the file, key, value and
        expectation (``error.problems`` holds the lines).
    """
    source, document = _locate(spec)
    problems = _Problems()
    defaulted = _check_document(problems, source, document)
    touched = _apply_overrides(problems, source, document, overrides or {})
    # go on: a value of the wrong kind was replaced by its default, so the checks of
    # the files and across tables still run and every problem is reported together
    return _build(problems, source, document, touched, defaulted)


class _Problems:
    """Every problem found, raised together as one ScenarioError."""

    def __init__(self) -> None:
        self.items: list[str] = []

    def add(self, text: str) -> None:
        if text not in self.items:
            self.items.append(text)

    def raise_if_any(self) -> None:
        if self.items:
            error = ScenarioError("\n".join(self.items))
            error.problems = tuple(self.items)  # type: ignore[attr-defined]
            raise error


# --- steps of load_scenario --------------------------------------------------------
def _locate(spec: str | os.PathLike[str]) -> tuple[Path, dict[str, object]]:
    """The scenario file (which may not exist: all defaults) and its document."""
    path = Path(spec).expanduser()
    if path.is_file() and path.suffix == ".sumocfg":
        source = (path.parent / SCENARIO_FILE).resolve()
        document = _read(source) if source.is_file() else {}
        files = document.setdefault("files", {})
        if isinstance(files, dict):
            files.setdefault("sumocfg", path.name)
        return source, document
    if path.is_file():
        source = path.resolve()
        return source, _read(source)
    if not path.is_dir():
        named = SCENARIO_ROOT / str(spec)
        if not (isinstance(spec, str) and spec and named.is_dir()):
            raise ScenarioError(
                f"scenario {str(spec)!r}: no such folder or file, and not a scenario name "
                f"(expected a path or one of {', '.join(available_scenarios())})"
            )
        path = named
    source = (path / SCENARIO_FILE).resolve()
    if source.is_file():
        return source, _read(source)
    if not any(path.glob("*.net.xml")) and not any(path.glob("*.sumocfg")):
        raise ScenarioError(
            f"{source}: no such file, and {path} has no .sumocfg or .net.xml (expected a "
            f"folder of SUMO files, with or without a {SCENARIO_FILE})"
        )
    return source, {}


def _read(source: Path) -> dict[str, object]:
    try:
        if source.suffix == ".json":
            with source.open(encoding="utf-8") as handle:
                document = json.load(handle)
        else:
            with source.open("rb") as handle:
                document = tomllib.load(handle)
    except tomllib.TOMLDecodeError as exc:
        raise ScenarioError(f"{source}: TOML syntax error: {exc}") from exc
    except json.JSONDecodeError as exc:
        raise ScenarioError(f"{source}: JSON syntax error: {exc}") from exc
    except (OSError, UnicodeDecodeError) as exc:
        raise ScenarioError(f"{source}: cannot read: {exc}") from exc
    if not isinstance(document, dict):
        raise ScenarioError(f"{source}: expected a table of settings at the top level")
    return document


def _check_document(problems: _Problems, source: Path, document: dict[str, object]) -> list[str]:
    """Schema tag, then every table and key: known, of the right kind; fills in defaults.

    Returns the dotted keys taken from the defaults.
    """
    defaults = default_document()
    defaulted: list[str] = []
    tag = document.setdefault("schema", SCHEMA)
    if tag != SCHEMA:
        problems.add(f"{source}: schema = {tag!r}: expected {SCHEMA!r}")
    expected = [*_TOP, *_SCHEMA]
    for key, value in list(document.items()):
        if key not in expected:
            problems.add(
                f"{source}: {key} = {_short(value)}: unknown key (expected one of "
                f"{', '.join(expected)})"
            )
            del document[key]
    for key in ("name", "description"):
        if key in document:
            value = _checked(problems, source, key, document, _TOP[key])
            if value is _BAD:
                del document[key]
            else:
                document[key] = value
    for table, keys in _SCHEMA.items():
        body = document.setdefault(table, {})
        if not isinstance(body, dict):
            problems.add(f"{source}: {table} = {_short(body)}: expected a table")
            body = document[table] = {}
        for key in list(body):
            if key not in keys:
                problems.add(
                    f"{source}: {table}.{key} = {_short(body[key])}: unknown key (expected "
                    f"one of {', '.join(keys)})"
                )
                del body[key]
        for key, kind in keys.items():
            if key not in body:
                if key in defaults.get(table, {}):
                    body[key] = defaults[table][key]
                    defaulted.append(f"{table}.{key}")
                continue  # found in the folder (files, junction) by _build
            value = _checked(problems, source, f"{table}.{key}", body, kind)
            if value is _BAD and key in defaults.get(table, {}):
                value = defaults[table][key]  # reported: build on the default, no repeats
            if value is _BAD:
                del body[key]
            else:
                body[key] = value
    return defaulted


_BAD = object()  # a value of the wrong kind (reported)


def _checked(
    problems: _Problems, source: Path, dotted: str, body: dict[str, object], kind: str
) -> object:
    key = dotted.rpartition(".")[2]
    if dotted == "control_zone.junctions" and body[key] == ALL_JUNCTIONS:
        return [ALL_JUNCTIONS]  # junctions = "all", as ["all"]
    try:
        return _coerce(kind, body[key], text=False)
    except ValueError as exc:
        problems.add(f"{source}: {dotted} = {_short(body[key])}: {exc}")
        return _BAD


def _apply_overrides(
    problems: _Problems, source: Path, document: dict[str, object], overrides: Mapping[str, object]
) -> set[str]:
    touched: set[str] = set()
    for dotted, value in overrides.items():
        table, _, key = str(dotted).rpartition(".")
        keys = _SCHEMA.get(table, {}) if table else _TOP
        if key not in keys:
            known = [*_TOP, *(f"{t}.{k}" for t, ks in _SCHEMA.items() for k in ks)]
            hint = ", ".join(k for k in known if k.startswith(f"{table}.")) if table else ""
            problems.add(
                f"{source}: override {dotted} = {_short(value)}: unknown key (expected a dotted "
                f"key such as run.seed{'; keys of ' + table + ': ' + hint if hint else ''})"
            )
            continue
        try:
            converted = _coerce(keys[key], value, text=True)
        except ValueError as exc:
            problems.add(f"{source}: override {dotted} = {_short(value)}: {exc}")
            continue
        body = typing.cast(dict[str, object], document[table]) if table else document
        body[key] = converted
        touched.add(str(dotted))
        logger.debug("scenario %s: override %s = %r", source, dotted, converted)
    if "schema" in touched and document["schema"] != SCHEMA:
        problems.add(f"{source}: override schema = {document['schema']!r}: expected {SCHEMA!r}")
    return touched


_FIELD_IN_MESSAGE = re.compile(r"^\w+\.(\w+) = ")


def _construct(
    problems: _Problems,
    source: Path,
    table: str,
    touched: set[str],
    cls: type,
    kwargs: Mapping[str, object],
) -> typing.Any:
    """``cls(**kwargs)``; its ValueError is added, prefixed by the file and the dotted key.

    Returns None when the class refused.
    """
    try:
        return cls(**kwargs)
    except (ValueError, TypeError) as exc:
        match = _FIELD_IN_MESSAGE.match(str(exc))
        dotted = f"{table}.{match.group(1)}" if match else f"[{table}]"
        where = f"override {dotted}" if dotted in touched else dotted
        problems.add(f"{source}: {where} ({cls.__name__}): {exc}")
        return None


def _build(
    problems: _Problems,
    source: Path,
    doc: dict[str, typing.Any],
    touched: set[str],
    defaulted: list[str],
) -> Scenario:
    files = _files(problems, source, doc["files"], touched, defaulted)
    run = _construct(problems, source, "run", touched, RunSettings, doc["run"])
    if files is not None and run is not None:
        _check_sumocfg(problems, source, files, run, touched)
    zone_table = dict(doc["control_zone"])
    if list(zone_table.get("junctions", ())) == [ALL_JUNCTIONS]:
        if files is not None:
            found_all = _all_junctions(problems, source, files.net)
            if found_all is not None:
                zone_table["junctions"] = found_all
        else:
            zone_table["junctions"] = []
    if zone_table.get("junctions") and "junction" not in zone_table:
        zone_table["junction"] = zone_table["junctions"][0]
    if files is not None and "junction" not in zone_table:
        found = _default_junction(problems, source, files.net)
        if found is not None:
            zone_table["junction"] = found
            defaulted.append("control_zone.junction")
    elif "junction" not in zone_table:
        zone_table["junction"] = "?"  # the network is missing: reported already
    zone = _construct(problems, source, "control_zone", touched, ControlZone, zone_table)
    if files is not None and zone is not None and zone.junction != "?":
        for junction in zone.ids:
            key = "control_zone.junctions" if zone.junctions else "control_zone.junction"
            _check_junction(problems, source, files.net, junction, key)
    automated = tuple(doc["vehicles"]["automated_types"])
    if files is not None:
        _check_vtypes(problems, source, files, automated)
    # [limits] is the one source of the input bounds of the tracker and of the filter;
    # either class's rejection names the limits.* key
    limits = _construct(problems, source, "limits", touched, InputLimits, doc["limits"])
    bounds = None
    if limits is not None:
        bounds = _construct(
            problems, source, "limits", touched, InputBounds, _plain(limits, doc["limits"])
        )
    planner = _construct(problems, source, "planner", touched, PlannerParams, doc["planner"])
    tracker_table = dict(doc["tracker"])
    rival = tracker_table.get("law")
    if rival in RIVAL_LAWS:  # a rival law in place of the NR family (tracker.rival_laws)
        tracker_table["law"] = default_document()["tracker"]["law"]
    else:
        rival = None
        if isinstance(tracker_table.get("law"), str) and tracker_table["law"].upper() not in (
            m.name for m in Law
        ):
            where = "override tracker.law" if "tracker.law" in touched else "tracker.law"
            choices = ", ".join([*(m.name.lower() for m in Law), *RIVAL_LAWS])
            problems.add(
                f"{source}: {where} (TrackerParams): law = {tracker_table['law']!r}: expected "
                f"one of {choices} (an NR law or a rival law, tracker.rival_laws)"
            )
            tracker_table["law"] = default_document()["tracker"]["law"]
    tracker = _construct(problems, source, "tracker", touched, TrackerParams, tracker_table)
    cbf = None
    if bounds is not None:
        cbf_table = {k: v for k, v in doc["cbf"].items() if k != "enabled"}
        cbf = _construct(
            problems, source, "cbf", touched, FilterParams, {**cbf_table, "bounds": bounds}
        )
    plant = _construct(problems, source, "plant", touched, BicycleParams, doc["plant"])
    predictor = _construct(problems, source, "predictor", touched, BicycleParams, doc["predictor"])
    parts = (files, run, zone, limits, planner, tracker, cbf, plant, predictor)
    if any(part is None for part in parts):
        problems.raise_if_any()
    # raise_if_any raised for any part left None
    assert files and run and zone and limits and planner and tracker and cbf and plant
    assert predictor is not None
    envelope = SafetyEnvelope.from_params(cbf, planner, **doc["safety"])
    scenario = Scenario(
        name=doc.get("name") or (files.folder.name if files else source.parent.name),
        description=doc.get("description", ""),
        source=source,
        files=files,
        run=run,
        automated_types=automated,
        control_zone=zone,
        planner=replace(
            planner,
            barrier=with_crossing(envelope.planner_barrier(), cbf, sideslip_of(predictor)),
            lateral_clearance=envelope.lateral_clearance,
            look_ahead=envelope.look_ahead,
        ),
        tracker=tracker,
        cbf_enabled=doc["cbf"]["enabled"],
        cbf=cbf,
        plant=plant,
        predictor=predictor,
        limits=limits,
        envelope=envelope,
        rival_law=typing.cast(str | None, rival),
        defaulted=tuple(defaulted),
    )
    _check_across_tables(problems, scenario, touched)
    problems.raise_if_any()
    return scenario


def with_crossing(
    barrier: FilterBarrier, cbf: FilterParams, sideslip: dict[str, float]
) -> FilterBarrier:
    """The planner barrier with its sideslip model (:func:`sideslip_of`) and the filter's
    crossing row (``cbf.crossing_barrier``): h1 as it is, the backup barrier's constants
    for ``"backup"`` (the shipped default)."""
    barrier = replace(
        barrier,
        sideslip_length=sideslip["sideslip_length"],
        sideslip_understeer=sideslip["sideslip_understeer"],
        cone_kappa=cbf.kappa1,
    )
    if cbf.crossing_barrier == "h1":
        return barrier
    return replace(
        barrier,
        crossing=cbf.crossing_barrier,
        backup_jerk=cbf.backup_jerk,
        first_decel=-cbf.bounds.a_min,
    )


def sideslip_of(vehicle: BicycleParams) -> dict[str, float]:
    """The planner's model of the body heading (``FilterBarrier.sideslip_*``) of a
    linear-tyre bicycle: steady-state sideslip at the centre of gravity ``beta = kappa
    (lr - m lf v^2 / (Cr L))``, the sign the filter's heading trails the path tangent by."""
    wheelbase = vehicle.lf + vehicle.lr
    return {
        "sideslip_length": vehicle.lr,
        "sideslip_understeer": vehicle.m * vehicle.lf / (vehicle.Cr * wheelbase),
    }


def _check_across_tables(problems: _Problems, s: Scenario, touched: set[str]) -> None:
    """Constraints between tables that no single parameter class can check."""

    def where(dotted: str) -> str:
        return f"override {dotted}" if dotted in touched else dotted

    if s.cbf.gamma_input * s.run.dt_ctrl > 1.0 + RATIO_TOL:
        problems.add(
            f"{s.source}: {where('cbf.gamma_input')} = {s.cbf.gamma_input!r}: expected "
            f"<= 1 / run.dt_ctrl = {1.0 / s.run.dt_ctrl:.6g} 1/s "
            "(one control step must not overshoot an input bound)"
        )
    if s.planner.a_min < s.limits.a_min:
        problems.add(
            f"{s.source}: {where('planner.a_min')} = {s.planner.a_min!r}: expected "
            f">= limits.a_min = {s.limits.a_min!r} m/s^2 (plans within the plant's input limits)"
        )
    if s.planner.a_max > s.limits.a_max:
        problems.add(
            f"{s.source}: {where('planner.a_max')} = {s.planner.a_max!r}: expected "
            f"<= limits.a_max = {s.limits.a_max!r} m/s^2 (plans within the plant's input limits)"
        )
    for problem in s.envelope.inconsistencies():
        overridden = [k for k in problem.keys if k in touched]
        note = f" (overridden: {', '.join(overridden)})" if overridden else ""
        problems.add(f"{s.source}: safety envelope: {problem.message}{note}")


def _files(
    problems: _Problems,
    source: Path,
    table: Mapping[str, str],
    touched: set[str],
    defaulted: list[str],
) -> ScenarioFiles | None:
    """The files named in ``[files]``, the others found in the folder (or the sumocfg)."""
    folder = source.parent
    paths: dict[str, Path | None] = {}
    ok = True
    for key, value in table.items():
        if key == "sumocfg" and value == "":
            paths[key] = None  # no sumocfg: SUMO gets -n and -r
            continue
        path = (folder / value).resolve()
        if not path.is_file():
            where = "override files" if f"files.{key}" in touched else "files"
            problems.add(
                f"{source}: {where}.{key} = {value!r}: no such file {path} (expected a path "
                f"relative to {folder})"
            )
            ok = False
        paths[key] = path
    if "sumocfg" not in paths:
        found = sorted(folder.glob("*.sumocfg"))
        if len(found) > 1:
            problems.add(
                f"{source}: files.sumocfg: {len(found)} .sumocfg files in {folder} "
                f"({', '.join(p.name for p in found)}): expected the one to use in [files]"
            )
            return None
        paths["sumocfg"] = found[0].resolve() if found else None
        defaulted.append("files.sumocfg")
    options: dict[str, str] = {}
    sumocfg = paths["sumocfg"]
    if sumocfg is not None and sumocfg.is_file():
        try:
            options = sumo_files.sumocfg_options(sumocfg)
        except sumo_files.XmlError as exc:
            problems.add(str(exc))
            return None
    base = sumocfg.parent if sumocfg is not None else folder
    for key, option, pattern in (
        ("net", "net-file", "*.net.xml"),
        ("routes", "route-files", "*.rou.xml"),
    ):
        if key in paths:
            continue
        named = [p.strip() for p in options.get(option, "").split(",") if p.strip()]
        if len(named) == 1:
            candidates = [(base / named[0]).resolve()]
        elif named:
            problems.add(
                f"{source}: files.{key}: the {option} of {sumocfg} name {len(named)} files "
                f"({', '.join(named)}): expected the one with the vehicles in [files]"
            )
            ok = False
            continue
        else:
            candidates = sorted(p.resolve() for p in folder.glob(pattern))
        if len(candidates) != 1:
            what = f"{len(candidates)} {pattern} files" if candidates else f"no {pattern} file"
            problems.add(
                f"{source}: files.{key}: {what} in {folder} and no {option} in a .sumocfg: "
                f"expected one, or files.{key} in {SCENARIO_FILE}"
            )
            ok = False
            continue
        if not candidates[0].is_file():
            problems.add(
                f"{sumocfg}: {option} = {named[0]!r}: no such file {candidates[0]} (expected a "
                f"path relative to {base})"
            )
            ok = False
            continue
        paths[key] = candidates[0]
        defaulted.append(f"files.{key}")
    if not ok:
        return None
    for key in ("net", "routes"):
        try:
            for _ in sumo_files.iter_elements(typing.cast(Path, paths[key]), ()):
                pass
        except sumo_files.XmlError as exc:
            problems.add(str(exc))
            ok = False
    if not ok:
        return None
    return ScenarioFiles(folder=folder, **paths)  # type: ignore[arg-type]


def _check_sumocfg(
    problems: _Problems, source: Path, files: ScenarioFiles, run: RunSettings, touched: set[str]
) -> None:
    """The sumocfg's step-length, net-file and route-files must agree with the scenario."""
    if files.sumocfg is None:
        return
    try:
        options = sumo_files.sumocfg_options(files.sumocfg)
    except sumo_files.XmlError as exc:
        problems.add(str(exc))
        return
    step = options.get("step-length")
    if step is not None:
        try:
            step_s = float(step)
        except ValueError:
            problems.add(f"{files.sumocfg}: step-length = {step!r}: expected a number [s]")
            step_s = run.dt_sumo
        if abs(step_s - run.dt_sumo) > STEP_TOL_S:
            where = "override run.dt_sumo" if "run.dt_sumo" in touched else "run.dt_sumo"
            problems.add(
                f"{source}: {where} = {run.dt_sumo!r}: expected the step-length of "
                f"{files.sumocfg} ({step_s!r} s); change both together"
            )
    base = files.sumocfg.parent
    if "net-file" in options and (base / options["net-file"]).resolve() != files.net:
        problems.add(
            f"{source}: files.net = {str(files.net)!r}: expected the net-file of "
            f"{files.sumocfg} ({options['net-file']!r})"
        )
    routes = [(base / r.strip()).resolve() for r in options.get("route-files", "").split(",")]
    if "route-files" in options and files.routes not in routes:
        problems.add(
            f"{source}: files.routes = {str(files.routes)!r}: expected one of the route-files "
            f"of {files.sumocfg} ({options['route-files']!r})"
        )


def _describe(junctions: Iterable[sumo_files.JunctionInfo]) -> str:
    return ", ".join(f"{j.id} ({j.type}, {j.roads} roads)" for j in junctions) or "none"


def _default_junction(problems: _Problems, source: Path, net: Path) -> str | None:
    """The network's one crossing (a junction joining three or more roads)."""
    try:
        found = sumo_files.junctions(net)
    except sumo_files.XmlError as exc:
        problems.add(str(exc))
        return None
    crossings = [j for j in found if j.is_crossing]
    if len(crossings) == 1:
        return crossings[0].id
    problems.add(
        f"{source}: control_zone.junction: missing key, and {net} has {len(crossings)} "
        f"junctions joining three or more roads ({_describe(crossings)}): expected the id "
        "of the one to control (cosim init lists them)"
    )
    return None


def _all_junctions(problems: _Problems, source: Path, net: Path) -> list[str] | None:
    """``control_zone.junctions = ["all"]``: every crossing of the network the planner can
    take over (its type one of :data:`JUNCTION_TYPES`), in the network's order."""
    try:
        found = sumo_files.junctions(net)
    except sumo_files.XmlError as exc:
        problems.add(str(exc))
        return None
    crossings = [j.id for j in found if j.is_crossing and j.type in JUNCTION_TYPES]
    if not crossings:
        problems.add(
            f'{source}: control_zone.junctions = ["all"]: {net} has no crossing of a type '
            f"the planner takes over (expected one of {', '.join(JUNCTION_TYPES)})"
        )
        return None
    return crossings


def _check_junction(problems: _Problems, source: Path, net: Path, junction: str, key: str) -> None:
    try:
        found = {j.id: j for j in sumo_files.junctions(net)}
    except sumo_files.XmlError as exc:
        problems.add(str(exc))
        return
    info = found.get(junction)
    if info is None:
        crossings = [j for j in found.values() if j.is_crossing]
        problems.add(
            f"{source}: {key} = {junction!r}: expected the id of a "
            f"(non-internal) junction in {net} (junctions joining three or more roads: "
            f"{_describe(crossings)})"
        )
    elif info.type not in JUNCTION_TYPES:
        problems.add(
            f"{net}: <junction id={junction!r}> type = {info.type!r}: expected one of "
            f"{', '.join(JUNCTION_TYPES)} ({key} in {source})"
        )


def _check_vtypes(
    problems: _Problems, source: Path, files: ScenarioFiles, automated: tuple[str, ...]
) -> None:
    """Every automated type is a vType of the routes, or of the sumocfg's route/additional files."""
    if not automated:
        problems.add(f"{source}: vehicles.automated_types = []: expected at least one vType id")
        return
    extra: list[Path] = []
    if files.sumocfg is not None:
        try:
            options = sumo_files.sumocfg_options(files.sumocfg)
        except sumo_files.XmlError:
            options = {}  # reported by _check_sumocfg
        extra = [
            (files.sumocfg.parent / name.strip()).resolve()
            for tag in ("route-files", "additional-files")
            for name in options.get(tag, "").split(",")
            if name.strip()
        ]
    known: set[str] = set()
    for path in dict.fromkeys([files.routes, *extra]):
        if path.is_file():
            try:
                known.update(el.get("id", "") for el in sumo_files.iter_elements(path, ("vType",)))
            except sumo_files.XmlError as exc:
                problems.add(str(exc))
                return
    missing = [t for t in automated if t not in known]
    if missing:
        problems.add(
            f"{source}: vehicles.automated_types = {list(automated)!r}: {missing[0]!r} is not "
            f"a vType id of {files.routes} (expected one of {', '.join(sorted(known)) or 'none'}"
            f"; add <vType id={missing[0]!r} .../> to the routes or set "
            "vehicles.automated_types)"
        )


def _short(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
