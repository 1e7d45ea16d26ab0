"""Load a scenario folder (``scenario.toml`` plus SUMO files) into frozen dataclasses.

A scenario is named by a folder under :data:`SCENARIO_ROOT` (``"four_way"``), by a
path to a folder of the same shape (users bring their own networks), or by a path
to a scenario file: a ``scenario.toml``, or the JSON written from
:meth:`Scenario.resolved` into a run folder (so a recorded run can be repeated
exactly). The schema (``schema = "scenario/1"``) is documented key by key in
``docs/scenarios.md``.

Validation happens here, once, before a run starts. Every problem raises
:class:`~cosim.errors.ScenarioError` whose message names the file, the dotted key,
the offending value and what was expected: a missing folder or file, a TOML syntax
error (with its line), a missing or unknown key (also in overrides), a wrong type,
a value the parameter classes of :mod:`tracker`, :mod:`cbf` or :mod:`planner`
reject, ``dt_sumo / dt_ctrl`` not an integer, a wrong schema tag, tables that disagree
on the safety envelope (:mod:`cosim.safety.envelope`), and a scenario
inconsistent with its SUMO files (the sumocfg's ``step-length``, ``net-file`` and
``route-files`` when it sets them, the control-zone junction in the network, the
automated vTypes in the routes).

Overrides map dotted keys to values (``{"run.seed": 7, "cbf.enabled": False}``);
a value may also be a command-line string (``"7"``, ``"false"``, ``"a,b"`` for a
list), converted to the type the key has in the schema.
"""

from __future__ import annotations

import enum
import json
import logging
import math
import os
import re
import tomllib
import typing
import xml.etree.ElementTree as ET
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, fields, replace
from pathlib import Path

import sumo_scenarios
from cbf.params import FilterParams, InputBounds
from cosim.errors import ScenarioError
from cosim.safety.envelope import SAFETY_DEFAULTS, SafetyEnvelope
from planner.parameters import PlannerParams
from tracker.params import BicycleParams, InputLimits, TrackerParams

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


@dataclass(frozen=True)
class ScenarioFiles:
    """The SUMO files of a scenario (absolute paths that exist).

    Parameters
    ----------
    folder : Path
        Folder of the scenario file; relative paths in ``[files]`` are relative to it.
    sumocfg, net, routes : Path
        SUMO configuration, network (``.net.xml``) and routes (``.rou.xml``).
    """

    folder: Path
    sumocfg: Path
    net: Path
    routes: Path

    def __post_init__(self) -> None:
        for f in fields(self):
            path = getattr(self, f.name)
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
    """

    duration: float
    dt_sumo: float
    dt_ctrl: float
    seed: int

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
    """

    junction: str
    radius: float
    release_distance: float

    def __post_init__(self) -> None:
        if not (isinstance(self.junction, str) and self.junction):
            raise ScenarioError(
                f"ControlZone.junction = {self.junction!r}: expected a non-empty junction id"
            )
        for name in ("radius", "release_distance"):
            value = getattr(self, name)
            if not (_is_number(value) and math.isfinite(value) and value > 0):
                raise ScenarioError(f"ControlZone.{name} = {value!r}: expected a number > 0 [m]")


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
            "files": {k: str(getattr(self.files, k)) for k in _SCHEMA["files"]},
            "run": _plain(self.run, _SCHEMA["run"]),
            "vehicles": {"automated_types": list(self.automated_types)},
            "control_zone": _plain(self.control_zone, _SCHEMA["control_zone"]),
            "planner": _plain(self.planner, _SCHEMA["planner"]),
            "tracker": _plain(self.tracker, _SCHEMA["tracker"]),
            "cbf": {"enabled": self.cbf_enabled, **_plain(self.cbf, _SCHEMA["cbf"], {"enabled"})},
            "plant": _plain(self.plant, _SCHEMA["plant"]),
            "predictor": _plain(self.predictor, _SCHEMA["predictor"]),
            "limits": _plain(self.limits, _SCHEMA["limits"]),
            "safety": {k: getattr(self.envelope, k) for k in _SCHEMA["safety"]},
        }


# --- schema ------------------------------------------------------------------------
# Kinds of values: what a key holds in the TOML document.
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
    "files": _kinds(ScenarioFiles, skip={"folder"}),
    "run": _kinds(RunSettings),
    "vehicles": {"automated_types": STRS},
    "control_zone": _kinds(ControlZone),
    "planner": _kinds(PlannerParams, skip={"barrier"}),  # built from the envelope
    "tracker": _kinds(TrackerParams),
    "cbf": {"enabled": BOOL, **_kinds(FilterParams, skip={"bounds"})},
    "plant": _kinds(BicycleParams),
    "predictor": _kinds(BicycleParams),
    "limits": _kinds(InputLimits),
    "safety": {"lateral_clearance": FLOAT, "look_ahead": FLOAT},  # optional (SAFETY_DEFAULTS)
}
_OPTIONAL = {"safety": SAFETY_DEFAULTS}  # tables a file may leave out, with their defaults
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


def load_scenario(
    spec: str | os.PathLike[str], overrides: Mapping[str, object] | None = None
) -> Scenario:
    """Load and validate a scenario.

    Parameters
    ----------
    spec : str or path
        A scenario name under :data:`SCENARIO_ROOT`, a folder containing
        ``scenario.toml``, or a scenario file (``.toml``, or ``.json`` as written
        from :meth:`Scenario.resolved`). A path that exists wins over a name.
    overrides : mapping, optional
        Dotted keys to values, applied after the file is read and checked; strings
        are converted to the key's type.

    Returns
    -------
    Scenario

    Raises
    ------
    ScenarioError
        For any problem; the message names the file, key, value and expectation.
    """
    source = _locate(spec)
    document = _read(source)
    _check_document(source, document)
    touched = _apply_overrides(source, document, overrides or {})
    return _build(source, document, touched)


# --- steps of load_scenario --------------------------------------------------------
def _locate(spec: str | os.PathLike[str]) -> Path:
    path = Path(spec).expanduser()
    if path.is_file():
        return path.resolve()
    if not path.is_dir():
        named = SCENARIO_ROOT / str(spec)
        if not (isinstance(spec, str) and spec and named.is_dir()):
            raise ScenarioError(
                f"scenario {str(spec)!r}: no such folder or file, and not a scenario name "
                f"(expected a path or one of {', '.join(available_scenarios())})"
            )
        path = named
    source = (path / SCENARIO_FILE).resolve()
    if not source.is_file():
        raise ScenarioError(
            f"{source}: no such file (expected a scenario folder containing {SCENARIO_FILE})"
        )
    return source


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


def _check_document(source: Path, document: dict[str, object]) -> None:
    """Schema tag, then every table and key: present, known, of the right kind."""
    tag = document.get("schema")
    if tag != SCHEMA:
        raise ScenarioError(f"{source}: schema = {tag!r}: expected {SCHEMA!r}")
    expected = [*_TOP, *_SCHEMA]
    for key, value in document.items():
        if key not in expected:
            raise ScenarioError(
                f"{source}: {key} = {_short(value)}: unknown key (expected one of "
                f"{', '.join(expected)})"
            )
    for key, kind in _TOP.items():
        document[key] = _checked(source, key, document, kind)
    for table, defaults in _OPTIONAL.items():
        body = document.setdefault(table, {})
        if isinstance(body, dict):
            for key, value in defaults.items():
                body.setdefault(key, value)
    for table, keys in _SCHEMA.items():
        if table not in document:
            raise ScenarioError(
                f"{source}: [{table}]: missing table (expected keys {', '.join(keys)})"
            )
        body = document[table]
        if not isinstance(body, dict):
            raise ScenarioError(f"{source}: {table} = {_short(body)}: expected a table")
        for key in body:
            if key not in keys:
                raise ScenarioError(
                    f"{source}: {table}.{key} = {_short(body[key])}: unknown key (expected "
                    f"one of {', '.join(keys)})"
                )
        for key, kind in keys.items():
            body[key] = _checked(source, f"{table}.{key}", body, kind)


def _checked(source: Path, dotted: str, body: Mapping[str, object], kind: str) -> object:
    key = dotted.rpartition(".")[2]
    if key not in body:
        raise ScenarioError(f"{source}: {dotted}: missing key (expected {kind})")
    try:
        return _coerce(kind, body[key], text=False)
    except ValueError as exc:
        raise ScenarioError(f"{source}: {dotted} = {_short(body[key])}: {exc}") from None


def _apply_overrides(
    source: Path, document: dict[str, object], overrides: Mapping[str, object]
) -> set[str]:
    touched: set[str] = set()
    for dotted, value in overrides.items():
        table, _, key = str(dotted).rpartition(".")
        keys = _SCHEMA.get(table, {}) if table else _TOP
        if key not in keys:
            known = [*_TOP, *(f"{t}.{k}" for t, ks in _SCHEMA.items() for k in ks)]
            hint = ", ".join(k for k in known if k.startswith(f"{table}.")) if table else ""
            raise ScenarioError(
                f"{source}: override {dotted} = {_short(value)}: unknown key (expected a dotted "
                f"key such as run.seed{'; keys of ' + table + ': ' + hint if hint else ''})"
            )
        try:
            converted = _coerce(keys[key], value, text=True)
        except ValueError as exc:
            raise ScenarioError(f"{source}: override {dotted} = {_short(value)}: {exc}") from None
        body = typing.cast(dict[str, object], document[table]) if table else document
        body[key] = converted
        touched.add(str(dotted))
        logger.debug("scenario %s: override %s = %r", source, dotted, converted)
    if "schema" in touched and document["schema"] != SCHEMA:
        raise ScenarioError(
            f"{source}: override schema = {document['schema']!r}: expected {SCHEMA!r}"
        )
    return touched


_FIELD_IN_MESSAGE = re.compile(r"^\w+\.(\w+) = ")


def _construct(
    source: Path, table: str, touched: set[str], cls: type, kwargs: Mapping[str, object]
) -> typing.Any:
    """``cls(**kwargs)``, with its ValueError prefixed by the file and the dotted key."""
    try:
        return cls(**kwargs)
    except (ValueError, TypeError) as exc:
        match = _FIELD_IN_MESSAGE.match(str(exc))
        dotted = f"{table}.{match.group(1)}" if match else f"[{table}]"
        where = f"override {dotted}" if dotted in touched else dotted
        raise ScenarioError(f"{source}: {where} ({cls.__name__}): {exc}") from exc


def _build(source: Path, doc: Mapping[str, typing.Any], touched: set[str]) -> Scenario:
    files = _files(source, doc["files"], touched)
    run = _construct(source, "run", touched, RunSettings, doc["run"])
    sumocfg = _parse(files.sumocfg)
    _check_sumocfg(source, files, sumocfg, run, touched)
    zone = _construct(source, "control_zone", touched, ControlZone, doc["control_zone"])
    _check_junction(source, files.net, zone.junction)
    automated = tuple(doc["vehicles"]["automated_types"])
    _check_vtypes(source, files, sumocfg, automated)
    # [limits] is the one source of the input bounds of the tracker and of the filter;
    # either class's rejection names the limits.* key
    limits = _construct(source, "limits", touched, InputLimits, doc["limits"])
    bounds = _construct(source, "limits", touched, InputBounds, _plain(limits, doc["limits"]))
    planner = _construct(source, "planner", touched, PlannerParams, doc["planner"])
    tracker = _construct(source, "tracker", touched, TrackerParams, doc["tracker"])
    cbf_table = {k: v for k, v in doc["cbf"].items() if k != "enabled"}
    cbf = _construct(source, "cbf", touched, FilterParams, {**cbf_table, "bounds": bounds})
    envelope = SafetyEnvelope.from_params(cbf, planner, **doc["safety"])
    scenario = Scenario(
        name=doc["name"],
        description=doc["description"],
        source=source,
        files=files,
        run=run,
        automated_types=automated,
        control_zone=zone,
        planner=replace(planner, barrier=envelope.planner_barrier()),
        tracker=tracker,
        cbf_enabled=doc["cbf"]["enabled"],
        cbf=cbf,
        plant=_construct(source, "plant", touched, BicycleParams, doc["plant"]),
        predictor=_construct(source, "predictor", touched, BicycleParams, doc["predictor"]),
        limits=limits,
        envelope=envelope,
    )
    _check_across_tables(scenario, touched)
    return scenario


def _check_across_tables(s: Scenario, touched: set[str]) -> None:
    """Constraints between tables that no single parameter class can check."""

    def where(dotted: str) -> str:
        return f"override {dotted}" if dotted in touched else dotted

    if s.cbf.gamma_input * s.run.dt_ctrl > 1.0 + RATIO_TOL:
        raise ScenarioError(
            f"{s.source}: {where('cbf.gamma_input')} = {s.cbf.gamma_input!r}: expected "
            f"<= 1 / run.dt_ctrl = {1.0 / s.run.dt_ctrl:.6g} 1/s "
            "(one control step must not overshoot an input bound)"
        )
    if s.planner.a_min < s.limits.a_min:
        raise ScenarioError(
            f"{s.source}: {where('planner.a_min')} = {s.planner.a_min!r}: expected "
            f">= limits.a_min = {s.limits.a_min!r} m/s^2 (plans within the plant's input limits)"
        )
    if s.planner.a_max > s.limits.a_max:
        raise ScenarioError(
            f"{s.source}: {where('planner.a_max')} = {s.planner.a_max!r}: expected "
            f"<= limits.a_max = {s.limits.a_max!r} m/s^2 (plans within the plant's input limits)"
        )
    problems = s.envelope.inconsistencies()
    if problems:
        first = problems[0]
        overridden = [k for k in first.keys if k in touched]
        note = f" (overridden: {', '.join(overridden)})" if overridden else ""
        raise ScenarioError(f"{s.source}: safety envelope: {first.message}{note}")


def _files(source: Path, table: Mapping[str, str], touched: set[str]) -> ScenarioFiles:
    folder = source.parent
    paths: dict[str, Path] = {}
    for key, value in table.items():
        path = (folder / value).resolve()
        if not path.is_file():
            where = "override files" if f"files.{key}" in touched else "files"
            raise ScenarioError(
                f"{source}: {where}.{key} = {value!r}: no such file {path} (expected a path "
                f"relative to {folder})"
            )
        paths[key] = path
    return ScenarioFiles(folder=folder, **paths)


def _check_sumocfg(
    source: Path, files: ScenarioFiles, root: ET.Element, run: RunSettings, touched: set[str]
) -> None:
    """The sumocfg's step-length, net-file and route-files must agree with the scenario."""
    options = {el.tag: el.get("value", "") for el in root.iter() if el.get("value") is not None}
    step = options.get("step-length")
    if step is not None:
        try:
            step_s = float(step)
        except ValueError:
            raise ScenarioError(
                f"{files.sumocfg}: step-length = {step!r}: expected a number [s]"
            ) from None
        if abs(step_s - run.dt_sumo) > STEP_TOL_S:
            where = "override run.dt_sumo" if "run.dt_sumo" in touched else "run.dt_sumo"
            raise ScenarioError(
                f"{source}: {where} = {run.dt_sumo!r}: expected the step-length of "
                f"{files.sumocfg} ({step_s!r} s); change both together"
            )
    base = files.sumocfg.parent
    if "net-file" in options and (base / options["net-file"]).resolve() != files.net:
        raise ScenarioError(
            f"{source}: files.net = {str(files.net)!r}: expected the net-file of "
            f"{files.sumocfg} ({options['net-file']!r})"
        )
    routes = [(base / r.strip()).resolve() for r in options.get("route-files", "").split(",")]
    if "route-files" in options and files.routes not in routes:
        raise ScenarioError(
            f"{source}: files.routes = {str(files.routes)!r}: expected one of the route-files "
            f"of {files.sumocfg} ({options['route-files']!r})"
        )


def _check_junction(source: Path, net: Path, junction: str) -> None:
    found = False
    for element in _iter_elements(net, "junction"):
        if element.get("id") == junction and element.get("type") != "internal":
            found = True
            break
    if not found:
        raise ScenarioError(
            f"{source}: control_zone.junction = {junction!r}: expected the id of a "
            f"(non-internal) junction in {net}"
        )


def _check_vtypes(
    source: Path, files: ScenarioFiles, root: ET.Element, automated: tuple[str, ...]
) -> None:
    """Every automated type is a vType of the routes, or of the sumocfg's route/additional files."""
    if not automated:
        raise ScenarioError(
            f"{source}: vehicles.automated_types = []: expected at least one vType id"
        )
    extra = [
        (files.sumocfg.parent / name.strip()).resolve()
        for tag in ("route-files", "additional-files")
        for el in root.iter(tag)
        for name in el.get("value", "").split(",")
        if name.strip()
    ]
    known: set[str] = set()
    for path in dict.fromkeys([files.routes, *extra]):
        if path.is_file():
            known.update(el.get("id", "") for el in _iter_elements(path, "vType"))
    missing = [t for t in automated if t not in known]
    if missing:
        raise ScenarioError(
            f"{source}: vehicles.automated_types = {list(automated)!r}: {missing[0]!r} is not "
            f"a vType id of {files.routes} (expected one of {', '.join(sorted(known))})"
        )


def _parse(path: Path) -> ET.Element:
    try:
        return ET.parse(path).getroot()
    except (ET.ParseError, OSError) as exc:
        raise ScenarioError(f"{path}: XML error: {exc}") from exc


def _iter_elements(path: Path, tag: str) -> typing.Iterator[ET.Element]:
    """Stream the elements ``tag`` of a possibly large XML file (clears as it goes)."""
    try:
        for _, element in ET.iterparse(path, events=("end",)):
            if element.tag == tag:
                yield element
            element.clear()
    except (ET.ParseError, OSError) as exc:
        raise ScenarioError(f"{path}: XML error: {exc}") from exc


def _short(value: object, limit: int = 60) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
