"""CLI commands, the prompt loader and the SWS tool wrappers."""

from __future__ import annotations

import json

import pytest
from worlds_flow.prompts import PROMPT_NAMES, load_prompt, load_prompts, prompt_hashes
from worlds_flow.tools.sws import run_find, run_inspect, run_record

from worlds_flow.cli import main
from worlds_flow.errors import AgentError, ConfigError
from worlds_flow.sws.records import AgentRecordStore


def test_agents_interpret_cli_json(capsys) -> None:
    assert main(["agents", "interpret", "a red van next to Kiasma", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["interpretation"]["target_class"] == "vehicle" and doc["parsed"] is True


def test_agents_interpret_cli_on_the_demo_map(capsys) -> None:
    assert main(["agents", "interpret", "find my red SUV in the parking lot near Kiasma",
                 "--map", "demo", "--seed", "1", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["record"]["requests"] and doc["agents_backend"] == "heuristic"
    assert doc["usage"]["reasoner"]["requests"] == 1


def test_agents_cli_bad_input(capsys) -> None:
    assert main(["agents", "interpret", "  "]) == 2
    assert "empty instruction" in capsys.readouterr().err
    assert main(["agents", "interpret", "x", "--agents", "/nonexistent.yaml"]) == 2


def test_bench_interpret_on_a_file(tmp_path, capsys) -> None:
    f = tmp_path / "d.json"
    f.write_text(json.dumps([{"description": "A red car next to the One Stop building"},
                             {"description": "???"}]))
    assert main(["bench", "interpret", "--file", str(f), "--runs", "1", "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["descriptions"] == 2 and doc["parsed"] == 1 and doc["crashes"] == 0


def test_prompts_are_versioned_and_hashed(tmp_path) -> None:
    ps = load_prompts()
    assert set(ps) == set(PROMPT_NAMES)
    h = prompt_hashes()
    assert all(v[0] == "v" and v.split(":")[0][1:].isdigit() and len(v.split(":")[1]) == 16
               for v in h.values())
    text = ps["judge"].render(instruction="i", records="[]", verdicts="[]", context="[]",
                              evidence_note="", pass_index=0, extensions_left=2, max_turns=16)
    assert '"action": "commit"|"extend"|"none"' in text  # JSON braces survive templating
    with pytest.raises(AgentError, match="needs"):
        ps["judge"].render(instruction="i")
    (tmp_path / "judge.md").write_text("no front matter")
    with pytest.raises(ConfigError, match="front matter"):
        load_prompt("judge", tmp_path)
    with pytest.raises(ConfigError, match="no prompt"):
        load_prompt("nope")


def test_sws_tools_return_errors_not_exceptions(sws) -> None:
    assert json.loads(run_find(sws, {"name": "Hotel Alpha"}))[0]["id"] == "osm:way/1"
    assert run_find(sws, {"cls": "spaceship"}).startswith("error: class: unknown class")
    assert "invalid arguments" in run_find(sws, {"colour": "red"})
    assert run_inspect(sws, {"object_id": "osm:way/111"}).startswith("error:")
    assert json.loads(run_inspect(sws, {"object_id": "osm:way/3"}))["cls"] == "parking"
    store = AgentRecordStore(sws)
    out = run_record(store, "r0", {"candidates": [
        {"object_id": "osm:way/3", "score": 0.5, "justification": "ok"},
        {"object_id": "osm:way/31", "score": 0.5, "justification": "typo"}]})
    assert "unknown object id 'osm:way/31'" in out and "nothing was recorded" in out
    assert store.record("r0").candidates == ()  # all or nothing
    assert run_record(store, "r0", {"candidates": [
        {"object_id": "osm:way/3", "score": 0.5, "justification": "ok"}]}).startswith("recorded")
