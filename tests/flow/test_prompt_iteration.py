"""Prompt iteration on a finished run: `worlds fork --prompt` records which prompt (hash) changed,
`worlds diff` shows it side by side, `worlds regrade` re-runs the Examiner and the Judge over the
recorded observations as a new run (here with a new model: the llm backend over a loopback stub)
without flying again."""

from __future__ import annotations

import json
import re

import pytest

from tests.flow.support import MISSIONS_DIR, Finished
from worlds_flow.cli import main
from worlds_flow.paths import REPO_ROOT
from worlds_flow.runfolder import RunFolder
from worlds_flow.runs import inspect_run


@pytest.fixture(scope="module")
def suv_run(tmp_path_factory: pytest.TempPathFactory) -> Finished:
    """The yellow-SUV demo mission (heuristic): its stop has visual questions to regrade."""
    from worlds_flow.runner import run_mission

    runs = tmp_path_factory.mktemp("iterate-runs")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(runs))
        r = run_mission(MISSIONS_DIR / "helsinki_yellow_suv.yaml", "suv")
    return Finished(runs=runs, run_id="suv", result=r)


@pytest.fixture
def in_runs(suv_run: Finished, monkeypatch: pytest.MonkeyPatch) -> Finished:
    monkeypatch.setenv("WORLDS_RUNS", str(suv_run.runs))
    return suv_run


def _judge_prompt(tmp_path, version: int = 9):
    src = (REPO_ROOT / "prompts" / "judge.md").read_text()
    p = tmp_path / "judge.md"
    p.write_text(re.sub(r"version: \d+", f"version: {version}", src, count=1)
                 .replace("You are the Judge of WORLDS.", "You are the strict Judge of WORLDS."))
    return p


def test_fork_with_a_prompt_records_its_hash_and_diff_shows_it(in_runs: Finished, tmp_path,
                                                               capsys) -> None:
    hist = inspect_run(in_runs.run_id)["history"]
    ckpt = next(h for h in hist if "judge" in h["next"])["checkpoint_id"]
    p = _judge_prompt(tmp_path)
    assert main(["fork", in_runs.run_id, "--checkpoint", ckpt, "--prompt", f"judge={p}",
                 "--run-id", "pfork", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    changed = out["forked_from"]["changed"]
    assert set(changed["prompts"]) == {"judge"} and changed["prompts"]["judge"][1][:3] == "v9:"
    assert changed["models"] == {}
    assert main(["diff", in_runs.run_id, "pfork", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d["prompts"]) == {"judge"} and d["prompts"]["judge"]["b"].startswith("v9:")
    assert d["candidates"] == {} and d["requests"] == {}  # the branch re-ran only the Judge on
    assert d["forked_from"]["b"]["run_id"] == in_runs.run_id
    assert main(["diff", in_runs.run_id, "pfork"]) == 0
    text = capsys.readouterr().out
    assert "prompts:" in text and "judge" in text and "candidates: same" in text
    # a bad --prompt is a clear error, no traceback, and makes no run
    assert main(["fork", in_runs.run_id, "--checkpoint", ckpt, "--prompt", "nosuch=x.md"]) == 2
    assert "no prompt named 'nosuch'" in capsys.readouterr().err
    bad = tmp_path / "bad.md"
    bad.write_text("---\nname: judge\nversion: 1\n---\nUse $undefined_thing here.\n")
    assert main(["fork", in_runs.run_id, "--checkpoint", ckpt, "--prompt", f"judge={bad}",
                 "--run-id", "pbad"]) == 2
    assert "unknown placeholders $undefined_thing" in capsys.readouterr().err


def test_regrade_reruns_examiner_and_judge_without_flying(in_runs: Finished, tmp_path,
                                                          capsys) -> None:
    pytest.importorskip("langchain_openai", reason="the llm extra is not installed")
    from tests.agents.stub_server import StubServer, chat

    def answer(body):
        text = json.dumps(body["messages"])
        if "Examiner" in text:
            asked = sorted(set(re.findall(r"r\d+:q\d+", text)))
            return chat(json.dumps({"verdicts": [
                {"request_id": q, "outcome": "UNKNOWN", "confidence": 0.5} for q in asked]}))
        return chat(json.dumps({"action": "none", "rationale": "stub Judge"}))

    with StubServer() as stub:
        stub.script(*[answer] * 40)
        rc = main(["regrade", in_runs.run_id, "--set", "agents.backend=llm", "--set",
                   "agents.model=stub", "--set", f"agents.base_url={stub.base_url}",
                   "--prompt", f"judge={_judge_prompt(tmp_path, 4)}", "--run-id", "regraded",
                   "--json"])
        assert rc == 0, capsys.readouterr().err
        r = json.loads(capsys.readouterr().out)
        roles = {("Examiner" in json.dumps(b["messages"])) for b in stub.requests}
    assert roles == {True, False}  # the Examiner and the Judge were asked, nothing else
    assert r["kind"] == "regrade" and r["regraded_from"] == in_runs.run_id
    assert r["changed"]["models"]["backend"] == ["heuristic", "llm"]
    assert r["changed"]["prompts"]["judge"][1].startswith("v4:")
    assert r["status"] == "no_commitment" and r["original"]["status"] == in_runs.result.status
    assert r["verdicts"]["regraded"] >= 1
    folder = RunFolder("regraded", in_runs.runs)
    nodes = [e["node"] for e in folder.read_trace()]
    assert "observe" not in nodes and "tour" not in nodes and nodes.count("judge") == 1
    assert folder.result()["usage"]["total"]["requests"] == len(stub.requests)
    # diff reads a regrade run too: same plans (the source's), new verdicts and models
    assert main(["diff", in_runs.run_id, "regraded", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["candidates"] == {} and d["requests"] == {}
    assert d["verdicts"] and d["models"]["judge"]["b"].startswith("stub@")
    assert d["tokens"]["b"]["examiner"]["requests"] >= 1
