"""The run's junctions, lane relations and routes kept on disk (:mod:`cosim.cli.setup_cache`,
issue 20: start-up).

``cosim run four_way`` spent 0.7-0.8 s of a 3 s start reading its junction (sumolib and
the conflict areas), its lane relations (twice) and building its 16 routes. From a
stored entry they are the objects built fresh, field by field and bit for bit; an entry
that is corrupt, truncated, of another key or another code version is ignored and the
products are built again; and the launcher's own calls find the installed objects (a
real ``cosim run`` with the builders replaced by ones that raise).
"""

from __future__ import annotations

import dataclasses
import pickle
import shutil
from pathlib import Path

import numpy as np
import pytest

import cosim.sumo.junction as junction_module
import planner.routes as routes_module
from cosim.cli import setup_cache
from cosim.cli.main import main
from cosim.scenario.loader import load_scenario

ROOT = Path(__file__).resolve().parents[2]


def same(a: object, b: object, where: str = "") -> None:
    """``a`` and ``b`` equal bit for bit: arrays by dtype, shape and bytes, floats by
    their bits, dataclasses field by field (memo fields included), containers item by item."""
    assert type(a) is type(b), f"{where}: {type(a)} against {type(b)}"
    if isinstance(a, np.ndarray):
        assert isinstance(b, np.ndarray)
        assert (a.dtype, a.shape, a.tobytes()) == (b.dtype, b.shape, b.tobytes()), where
    elif isinstance(a, float):
        assert np.float64(a).tobytes() == np.float64(b).tobytes(), f"{where}: {a!r} != {b!r}"
    elif dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            if f.name != "_chains":  # the relation table's memo, filled by use
                same(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, dict):
        assert isinstance(b, dict) and list(a) == list(b), where
        for k in a:
            same(a[k], b[k], f"{where}[{k!r}]")
    elif isinstance(a, tuple | list):
        assert isinstance(b, tuple | list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            same(x, y, f"{where}[{i}]")
    elif isinstance(a, frozenset | set):
        assert a == b, where
    else:
        assert a == b, f"{where}: {a!r} != {b!r}"


def forget() -> None:
    """Empty this process's memos, as a new process has them."""
    junction_module._READ.clear()
    junction_module._RELATIONS.clear()
    routes_module._ROUTES.clear()


@pytest.fixture
def scenario(tmp_path: Path, monkeypatch: pytest.MonkeyPatch):
    """four_way in a folder of this test (its network a file of this test) and a cache
    folder of this test."""
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv(setup_cache.ENABLE, raising=False)
    folder = Path(shutil.copytree(ROOT / "sumo_scenarios" / "four_way", tmp_path / "four_way"))
    forget()
    yield load_scenario(str(folder))
    forget()


def test_installed_products_are_the_built_ones_bit_for_bit(scenario):
    fresh = setup_cache.built(scenario)
    path = setup_cache.store(scenario)
    assert path is not None and path.is_file()
    forget()
    assert setup_cache.install(scenario)
    loaded = setup_cache.built(scenario)  # through the memos: what the launcher gets
    assert loaded.geometries[0] is not fresh.geometries[0]  # from the entry, not the memo
    same(fresh, loaded, "products")
    geometry, routes = loaded.geometries[0], loaded.routes[0]
    assert len(routes) == len(geometry.movements) == 16
    assert all(r.movement is m for r, m in zip(routes, geometry.movements, strict=True))
    assert len(geometry.conflicts) > 0 and len(loaded.relations.lanes) > 0


def entry_of(scenario) -> Path:
    return setup_cache.cache_dir() / f"{setup_cache.cache_key(scenario)}.pickle"


@pytest.mark.parametrize(
    "damage",
    [
        pytest.param(lambda data: data[: len(data) // 2], id="truncated"),
        pytest.param(lambda data: data[:-40] + bytes(40), id="payload overwritten"),
        pytest.param(lambda data: b"not an entry", id="garbage"),
        pytest.param(lambda data: b"", id="empty"),
    ],
)
def test_a_damaged_entry_is_ignored_and_the_products_built_again(scenario, damage):
    fresh = setup_cache.built(scenario)
    path = setup_cache.store(scenario)
    assert path is not None
    path.write_bytes(damage(path.read_bytes()))
    forget()
    assert not setup_cache.install(scenario)
    assert junction_module._READ == {} and routes_module._ROUTES == {}  # nothing installed
    rebuilt = setup_cache.built(scenario)
    same(fresh, rebuilt, "products")
    assert setup_cache.store(scenario) == path  # the damaged entry replaced
    forget()
    assert setup_cache.install(scenario)


def test_an_entry_of_another_key_is_not_taken(scenario):
    """An entry renamed to this key (or a key whose recipe changed) holds its own key in
    its header: ignored."""
    setup_cache.store(scenario)
    stored = entry_of(scenario)
    other = dataclasses.replace(
        scenario, planner=dataclasses.replace(scenario.planner, v_max=scenario.planner.v_max - 1)
    )
    stored.rename(entry_of(other))
    forget()
    assert not setup_cache.install(other)


def test_every_input_changes_the_key(scenario, monkeypatch):
    key = setup_cache.cache_key(scenario)
    planner = dataclasses.replace(scenario.planner, lateral_margin=0.45)
    assert setup_cache.cache_key(dataclasses.replace(scenario, planner=planner)) != key
    envelope = dataclasses.replace(scenario.envelope, lateral_clearance=0.25)
    assert setup_cache.cache_key(dataclasses.replace(scenario, envelope=envelope)) != key
    net = Path(scenario.files.net)
    net.write_bytes(net.read_bytes().replace(b'speed="13.89"', b'speed="13.80"', 1))
    edited = setup_cache.cache_key(scenario)
    assert edited != key
    monkeypatch.setattr(setup_cache, "_tools", lambda: "another numpy")
    other_tools = setup_cache.cache_key(scenario)
    assert other_tools != edited
    monkeypatch.setattr(setup_cache, "CODE", (*setup_cache.CODE, "cosim/errors.py"))
    assert setup_cache.cache_key(scenario) != other_tools  # another code file, another key


def test_the_cache_off_neither_installs_nor_stores(scenario, monkeypatch):
    setup_cache.store(scenario)
    monkeypatch.setenv(setup_cache.ENABLE, "0")
    forget()
    assert not setup_cache.install(scenario)
    assert setup_cache.store(scenario) is None


def test_a_run_from_the_cache_builds_nothing(scenario, tmp_path, monkeypatch):
    """The launcher's reads and the planner's route builds find the installed objects:
    with the builders replaced by ones that raise, a run from a stored entry steps."""
    setup_cache.built(scenario)
    setup_cache.store(scenario)
    forget()

    def refused(*args, **kwargs):
        raise AssertionError("built again: the launcher missed the installed products")

    monkeypatch.setattr(junction_module, "_read_junction", refused)
    monkeypatch.setattr(junction_module, "_lane_relations", refused)
    monkeypatch.setattr(routes_module, "_build_route", refused)
    folder = str(Path(scenario.files.net).parent)
    code = main(["run", folder, "--until", "0.3", "--quiet", "--no-html",
                 "--out", str(tmp_path / "run")])  # fmt: skip
    assert code == 0
    assert (tmp_path / "run" / "report.json").is_file()


@pytest.mark.parametrize(
    "payload",
    [
        pytest.param(b"\x80\x05not a pickle", id="bytes that do not unpickle"),
        pytest.param(pickle.dumps({"geometries": ()}), id="another object"),
    ],
)
def test_an_entry_whose_digest_matches_but_holds_no_products_is_ignored(scenario, payload):
    """The header's digest is right (written by another layout of this module, say):
    what it holds is still checked."""
    fresh = setup_cache.built(scenario)
    key = setup_cache.cache_key(scenario)
    path = entry_of(scenario)
    path.parent.mkdir(parents=True)
    path.write_bytes(setup_cache._header(key, payload) + b"\n" + payload)
    forget()
    assert not setup_cache.install(scenario)
    same(fresh, setup_cache.built(scenario), "products")
