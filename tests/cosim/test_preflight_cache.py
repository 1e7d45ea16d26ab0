"""The preflight's findings kept on disk (:mod:`cosim.cli.preflight_cache`, issue 20).

``cosim run`` spent 0.5-0.8 s of its start checking a scenario it had checked before.
A clean check is reused only while every input is unchanged; a refusal is never kept,
so a run refuses what it refused before the cache: here a scenario that passed, then
its routes broken (a U-turn that does not exist), its network edited, and its
parameters or duration changed. The preflight underneath is the real one; the tests
only count its calls.
"""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

import cosim.runtime.preflight as preflight_module
from cosim.cli import preflight_cache
from cosim.cli.main import main
from cosim.scenario.loader import load_scenario
from cosim.sumo.checks import ERROR, WARNING, Finding
from tests.cosim import netlib

EXIT_BAD_INPUT = 2


@pytest.fixture(scope="module")
def good(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A T-junction on ordinary roads that the preflight passes (as in test_check)."""
    return netlib.t_junction(tmp_path_factory.mktemp("good") / "t", "priority")


@pytest.fixture
def user(good: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("COSIM_CACHE_DIR", str(tmp_path / "cache"))
    monkeypatch.delenv(preflight_cache.ENABLE, raising=False)
    return Path(shutil.copytree(good, tmp_path / "mine"))


@pytest.fixture
def calls(monkeypatch: pytest.MonkeyPatch) -> list[str]:
    """Names of the scenarios the real preflight was run on."""
    seen: list[str] = []
    real = preflight_module.preflight

    def counted(scenario):
        seen.append(scenario.name)
        return real(scenario)

    monkeypatch.setattr(preflight_module, "preflight", counted)
    return seen


def entries() -> list[Path]:
    return sorted(preflight_cache.cache_dir().glob("*.json"))


def test_a_clean_check_is_reused_while_its_inputs_are_unchanged(user, calls):
    scenario = load_scenario(user)
    first = preflight_cache.cached_preflight(scenario)
    assert not [f for f in first if f.severity == ERROR], first
    assert len(calls) == 1 and len(entries()) == 1
    again = preflight_cache.cached_preflight(load_scenario(user))
    assert again == first and len(calls) == 1, "the same inputs were checked again"


def test_a_scenario_broken_after_a_clean_check_is_refused(user, calls):
    clean = preflight_cache.cached_preflight(load_scenario(user))
    assert not [f for f in clean if f.severity == ERROR] and len(entries()) == 1
    (user / "t.rou.xml").write_text(  # netlib's networks have no turnarounds
        f"<routes>{netlib.AUTOMATED}<route id='back' edges='W2C C2W'/>"
        "<vehicle id='v0' type='automated' route='back' depart='0'/></routes>",
        encoding="utf-8",
    )
    findings = preflight_cache.cached_preflight(load_scenario(user))
    errors = [f.text for f in findings if f.severity == ERROR]
    assert any("no connection from 'W2C' to 'C2W'" in e for e in errors), findings
    assert len(calls) == 2 and len(entries()) == 1, "a refusal was kept"
    preflight_cache.cached_preflight(load_scenario(user))
    assert len(calls) == 3, "a refused scenario must be checked again each time"


def test_cosim_run_refuses_it_too(user, calls, capsys, tmp_path):
    assert main(["check", str(user)]) == 0  # stores the clean result
    netlib.write_flows(user, "t", [("W", "E")], depart_lane="3")
    code = main(["run", str(user), "--until", "1", "--out", str(tmp_path / "run"), "--quiet"])
    err = capsys.readouterr().err
    assert code == EXIT_BAD_INPUT, err
    assert "departLane = '3'" in err and not (tmp_path / "run").exists()


@pytest.mark.parametrize(
    "change",
    ["net content", "a parameter", "the duration", "the seed", "the code"],
)
def test_every_input_is_in_the_key(user, change, monkeypatch):
    base = preflight_cache.cache_key(load_scenario(user))
    overrides: dict[str, object] = {}
    if change == "net content":
        net = user / "t.net.xml"
        net.write_text(net.read_text(encoding="utf-8") + "\n<!-- edited -->\n", encoding="utf-8")
    elif change == "a parameter":
        overrides["limits.delta_max"] = 0.6
    elif change == "the duration":
        overrides["run.duration"] = 17.0
    elif change == "the seed":
        overrides["run.seed"] = 7
    else:
        edited = user / "code"  # a copy of the checks' code, one file edited
        for name in preflight_cache.CODE:
            source = preflight_cache.ROOT / name
            (edited / name).parent.mkdir(parents=True, exist_ok=True)
            if source.is_file():
                shutil.copy(source, edited / name)
            else:
                shutil.copytree(source, edited / name)
        monkeypatch.setattr(preflight_cache, "ROOT", edited)
        assert preflight_cache.cache_key(load_scenario(user)) == base  # the copy: same key
        (edited / "planner" / "routes.py").write_text(
            (edited / "planner" / "routes.py").read_text() + "\n# edited\n"
        )
    assert preflight_cache.cache_key(load_scenario(user, overrides)) != base, change


def test_an_entry_is_not_trusted_if_it_holds_an_error(user, calls):
    scenario = load_scenario(user)
    path = preflight_cache.cache_dir() / f"{preflight_cache.cache_key(scenario)}.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps({"findings": [[ERROR, "planted"]]}))
    findings = preflight_cache.cached_preflight(scenario)
    assert Finding(ERROR, "planted") not in findings and len(calls) == 1
    assert preflight_cache.cached_preflight(scenario) == findings  # the check's, stored
    assert len(calls) == 1
    path.write_text("{not json")  # torn
    assert preflight_cache.cached_preflight(scenario) == findings and len(calls) == 2


def test_warnings_come_back_from_the_entry(user, calls):
    scenario = load_scenario(user)
    path = preflight_cache.cache_dir() / f"{preflight_cache.cache_key(scenario)}.json"
    path.parent.mkdir(parents=True)
    path.write_text(json.dumps({"findings": [[WARNING, "kept"]]}))
    assert preflight_cache.cached_preflight(scenario) == [Finding(WARNING, "kept")]
    assert calls == []


def test_the_cache_can_be_turned_off(user, calls, monkeypatch):
    monkeypatch.setenv(preflight_cache.ENABLE, "0")
    for _ in range(2):
        preflight_cache.cached_preflight(load_scenario(user))
    assert len(calls) == 2 and entries() == []
