"""The llm backend over real HTTP against a loopback OpenAI-compatible stub: native tool calls,
json mode's schema-constrained turns, the Examiner's two image parts, 429/500 retries with backoff,
an unreachable server, context overflow, malformed JSON, unknown ids handed back and salvaged, a
turn-cap hit, the reply journal, and the heuristic fallback."""

from __future__ import annotations

import json

import numpy as np
import pytest

pytest.importorskip("langchain_openai", reason="the llm extra is not installed")

from langchain_core.messages import HumanMessage  # noqa: E402
from worlds_flow.tools.sws import make_sws_tools  # noqa: E402

from worlds_flow.agents.base import AgentsConfig, Usage  # noqa: E402
from worlds_flow.agents.llm import chat_model, make_llm_agents  # noqa: E402
from worlds_flow.agents.llm_loop import run_tool_loop  # noqa: E402
from worlds_flow.agents.llm_schemas import GroundOut  # noqa: E402
from worlds_flow.agents.llm_server import free_port  # noqa: E402
from worlds_flow.agents.llm_transport import ModelSession  # noqa: E402
from worlds_flow.errors import AgentError, ContextOverflowError, ServiceError  # noqa: E402
from worlds_flow.records import Observation, Request, View  # noqa: E402

from .stub_server import StubServer, chat, error  # noqa: E402

INTERPRET = {"target": "red SUV", "target_class": "vehicle", "attributes": {"colour": "red"},
             "anchors": [{"phrase": "Hotel Alpha", "relation": "next_to"}],
             "concepts": ["red suv"], "in_prior": False}


@pytest.fixture(scope="module")
def stub():
    with StubServer() as s:
        yield s


def _cfg(stub: StubServer, **kw) -> AgentsConfig:
    base = dict(backend="llm", model="stub-model", base_url=stub.base_url, grounding_turns=3,
                stop_turns=2, examiner_turns=2, judge_turns=2, max_invalid_replies=1,
                max_retries=2, retry_backoff_s=0.01, timeout_s=10)
    return AgentsConfig(**{**base, **kw})


class Recorder:
    def __init__(self) -> None:
        self.entries: list[dict] = []

    def __call__(self, node: str, **e) -> None:
        self.entries.append({"node": node, **e})

    def of(self, node: str) -> list[dict]:
        return [e for e in self.entries if e["node"] == node]


def _loop(stub, cfg, sws, *, tools=None, session=None, **kw):
    usage = Usage()
    session = session or ModelSession(cfg, usage, sleep=lambda s: None)
    session.usage = usage
    out = run_tool_loop(chat_model(cfg, cfg.model), [HumanMessage("ground it")],
                        tools=make_sws_tools(lambda: sws) if tools is None else tools,
                        schema=GroundOut, max_turns=cfg.grounding_turns,
                        max_invalid=cfg.max_invalid_replies, role="reasoner", usage=usage,
                        stage="ground", mode=cfg.tool_mode, response_format=cfg.response_format,
                        session=session, model_name=cfg.model, valid_id=sws.exists, **kw)
    return out, usage


def test_native_tool_calls_round_trip(stub, sws) -> None:
    stub.script(chat(tool_calls=[{"name": "find", "args": {"name": "Hotel Alpha"}}]),
                chat(json.dumps({"candidates": [{"object_id": "osm:way/3", "score": 0.7}]}),
                     prompt_tokens=120, cached=100))
    out, usage = _loop(stub, _cfg(stub), sws)
    assert out.candidates[0].object_id == "osm:way/3"
    first, second = stub.requests
    assert {t["function"]["name"] for t in first["tools"]} >= {"find", "inspect"}
    assert first["model"] == "stub-model" and "response_format" not in first
    tool_msgs = [m for m in second["messages"] if m["role"] == "tool"]
    assert tool_msgs and '"osm:way/1"' in tool_msgs[0]["content"]  # find's result went back
    u = usage.roles["reasoner"]
    assert (u.requests, u.input_tokens, u.cached_tokens, u.tool_calls) == (2, 170, 100, 1)


def test_json_mode_constrains_each_turn_and_hits_the_turn_cap(stub, sws) -> None:
    cfg = _cfg(stub, tool_mode="json", grounding_turns=2)
    call = json.dumps({"tool": "find", "args": {"cls": "parking"}})
    stub.script(chat(call), chat(call),
                chat(json.dumps({"tool": "final", "args": {
                    "candidates": [{"object_id": "osm:way/3", "score": 0.6}]}})))
    out, usage = _loop(stub, cfg, sws)
    assert out.candidates[0].object_id == "osm:way/3"
    assert len(stub.requests) == 3 and all("tools" not in r for r in stub.requests)
    schemas = [r["response_format"]["json_schema"]["schema"] for r in stub.requests]
    tools_offered = [{o["properties"]["tool"]["const"] for o in s.get("anyOf", [s])}
                     for s in schemas]
    assert tools_offered[0] == {"find", "inspect", "final"}
    assert tools_offered[2] == {"final"}  # after the cap only the final answer is allowed
    # ids are limited to those the conversation has shown: find's results are in turn 2's grammar
    final_ids = json.dumps(schemas[2])
    assert "osm:way/3" in final_ids and "osm:way/999" not in final_ids
    system = stub.requests[0]["messages"][0]
    assert system["role"] == "system" and '"tool": "final"' in system["content"]
    assert "Turn cap reached (2 turns)" in json.dumps(stub.requests[2]["messages"])
    assert usage.roles["reasoner"].tool_calls == 2


def test_json_mode_without_response_format_repairs_malformed_json(stub, sws) -> None:
    cfg = _cfg(stub, tool_mode="json", response_format="none")
    stub.script(chat('{"tool": "final", "args": {"candidates": [ oops'),
                chat(json.dumps({"tool": "final", "args": {
                    "candidates": [{"object_id": "osm:way/3", "score": 0.6}]}})))
    out, usage = _loop(stub, cfg, sws)
    assert out.candidates[0].object_id == "osm:way/3"
    assert "response_format" not in stub.requests[0]
    assert "not valid JSON" in json.dumps(stub.requests[1]["messages"])
    assert usage.roles["reasoner"].invalid_replies == 1


def test_unknown_ids_are_handed_back_then_the_valid_part_is_kept(stub, sws) -> None:
    cfg = _cfg(stub, max_invalid_replies=1)
    bad = {"anchors": [{"phrase": "Hotel Alpha", "object_ids": ["rt:4"]}],
           "candidates": [{"object_id": "osm:way/3", "score": 0.7},
                          {"object_id": "osm:way/33", "score": 0.5}]}
    stub.script(chat(json.dumps(bad)), chat(json.dumps(bad)))
    rec = Recorder()
    session = ModelSession(cfg, Usage(), sleep=lambda s: None)
    session.trace = rec
    out, usage = _loop(stub, cfg, sws, tools=[], session=session,
                       prune=lambda o: _prune(o, sws))
    # the repair message named each bad id, the namespaces that exist and close valid ids
    repair = json.dumps(stub.requests[1]["messages"])
    assert "unknown object id 'rt:4'" in repair and "no rt: ids exist yet" in repair
    assert "osm:way/1" in repair  # Find on 'Hotel Alpha' handed back
    assert "osm:way/33" in repair and "did you mean" in repair
    # after the bounded repairs: the valid candidate and anchor are kept, the rest dropped
    assert [c.object_id for c in out.candidates] == ["osm:way/3"]
    assert out.anchors[0].object_ids == []
    (salvaged,) = rec.of("salvaged")
    assert len(salvaged["dropped"]) == 2 and usage.roles["reasoner"].dropped_items == 2


def _prune(o, sws):
    from worlds_flow.agents.llm_schemas import IdHints

    h = IdHints(sws)
    probs: list[str] = []
    anchors = [a.model_copy(update={"object_ids": h.keep(a.object_ids, f"anchors[{i}]", probs,
                                                         hint=a.phrase)})
               for i, a in enumerate(o.anchors)]
    keep = set(h.keep([c.object_id for c in o.candidates], "candidates", probs))
    return o.model_copy(update={"anchors": anchors, "candidates": [
        c for c in o.candidates if c.object_id in keep]}), probs


def test_429_and_500_are_retried_with_backoff(stub, sws) -> None:
    cfg = _cfg(stub, max_retries=3, retry_backoff_s=0.2)
    stub.script(error(429, "slow down"), error(500, "boom"),
                chat(json.dumps({"candidates": [{"object_id": "osm:way/3", "score": 0.6}]})))
    slept: list[float] = []
    rec = Recorder()
    session = ModelSession(cfg, Usage(), sleep=slept.append)
    session.trace = rec
    out, usage = _loop(stub, cfg, sws, tools=[], session=session)
    assert out.candidates and len(stub.requests) == 3
    assert [e["status"] for e in rec.of("model_error")] == [429, 500]
    assert rec.of("model_call")[0]["attempts"] == 3 and usage.roles["reasoner"].retries == 2
    assert 0.1 <= slept[0] <= 0.2 and 0.2 <= slept[1] <= 0.4  # exponential, jittered, bounded


def test_persistent_500_and_unreachable_server_are_clear_errors(stub, sws) -> None:
    cfg = _cfg(stub, max_retries=2)
    stub.script(*[error(503, "overloaded")] * 3)
    with pytest.raises(ServiceError, match="HTTP 503 3 times") as e:
        _loop(stub, cfg, sws, tools=[])
    assert "worlds resume" in e.value.message and len(stub.requests) == 3
    dead = _cfg(stub, base_url=f"http://127.0.0.1:{free_port()}/v1", max_retries=1)
    with pytest.raises(ServiceError, match="unreachable after 2 attempts") as e:
        _loop(stub, dead, sws, tools=[])
    assert "worlds model serve" in e.value.message
    stub.script(error(404, "model 'stub-model' not found"))
    with pytest.raises(ServiceError, match="HTTP 404") as e:  # not retried
        _loop(stub, cfg, sws, tools=[])
    assert len(stub.requests) == 1 and "/v1/models" in e.value.message


def test_a_server_slower_than_the_timeout_is_named_slow_with_the_setting_to_raise(
        stub, sws) -> None:
    """A server that accepts the request but replies after agents.timeout_s (a loaded CPU) is
    not "unreachable": the error says it is slow, names the timeout and how to raise it."""
    import threading

    release = threading.Event()

    def silent(body: dict) -> tuple[int, dict]:
        release.wait(30)  # answers only once the client gave up (bounded)
        return error(500, "too late")

    stub.script(silent, silent)
    try:
        with pytest.raises(ServiceError, match="no reply within agents.timeout_s = 0.2 s, "
                           "2 times") as e:
            _loop(stub, _cfg(stub, max_retries=1, timeout_s=0.2), sws, tools=[])
    finally:
        release.set()
    assert "agents.timeout_s=600" in e.value.message and "worlds resume" in e.value.message
    assert "unreachable" not in e.value.message and e.value.exit_code == 2
    assert stub.received(2) == 2  # the handlers may read them after the client gave up


def test_context_overflow_names_both_sizes(stub, sws) -> None:
    stub.script(error(400, "request (5031 tokens) exceeds the available context size (4096 "
                      "tokens), try increasing it", type="exceed_context_size_error",
                      n_prompt_tokens=5031, n_ctx=4096))
    with pytest.raises(ContextOverflowError, match="5031 tokens.*4096 tokens") as e:
        _loop(stub, _cfg(stub), sws, tools=[])
    assert "--ctx" in e.value.message and len(stub.requests) == 1


def test_examiner_sends_two_image_parts_over_http(stub, sws) -> None:
    from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer

    det = Detection(concept="red suv", cls="vehicle", subtype="suv", attributes={"colour": "red"},
                    footprint_wkt="POLYGON((29 8,31 8,31 12,29 12,29 8))", score=0.8,
                    observation_ref="p0s0")
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [det])
    sws2 = sws.with_runtime(layer)
    obs = Observation(ref="p0s0", view=View(view_id="v", x=30, y=10, alt=40), image_path="m",
                      sha256="0", width_px=320, height_px=320, x_min=-10, y_max=50, gsd_m=0.25)
    req = Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/3",
                  question="Is there a red SUV in the lot?", concept="red suv")
    stub.script(chat(json.dumps({"verdicts": [{"request_id": "r0:q1", "outcome": "PASS",
                                               "confidence": 0.9, "other_object_id": ids[0]}]})))
    agents = make_llm_agents(_cfg(stub))
    vs = agents.examiner.grade(instruction="red SUV", object_id="osm:way/3", requests=[req],
                               sws=sws2, observation=obs,
                               image=np.full((320, 320, 3), 90, np.uint8),
                               detections=[(ids[0], det)], memory=[])
    assert vs[0].other_object_id == ids[0]
    parts = stub.requests[0]["messages"][0]["content"]
    images = [p for p in parts if p["type"] == "image_url"]
    assert len(images) == 2
    assert all(p["image_url"]["url"].startswith("data:image/png;base64,") for p in images)


def test_journal_answers_a_resumed_run_and_only_new_calls_are_sent(stub, sws, tmp_path) -> None:
    cfg = _cfg(stub)
    reply = chat(json.dumps({"candidates": [{"object_id": "osm:way/3", "score": 0.6}]}),
                 prompt_tokens=80)
    stub.script(reply)
    s1 = ModelSession(cfg, Usage())
    s1.attach(tmp_path, None)
    _loop(stub, cfg, sws, tools=[], session=s1)
    assert len(stub.requests) == 1
    # a new process on the same run folder: the same request is answered from the journal
    stub.script()
    u2 = Usage()
    s2 = ModelSession(cfg, u2)
    s2.attach(tmp_path, None)
    out, usage = _loop(stub, cfg, sws, tools=[], session=s2)
    assert out.candidates[0].object_id == "osm:way/3" and stub.requests == []
    assert usage.roles["reasoner"].replayed == 1
    # the journal's call counted once, when replayed (attaching counts nothing: the killed
    # process's counts for the task it did not finish are replaced by the re-run's)
    assert (usage.roles["reasoner"].requests, usage.roles["reasoner"].input_tokens) == (1, 80)
    assert u2.roles == {}


def test_fallback_to_heuristic_is_recorded(stub, sws) -> None:
    cfg = _cfg(stub, fallback={"judge": "heuristic"}, max_invalid_replies=0)
    stub.script(chat("no json here"))
    agents = make_llm_agents(cfg)
    rec = Recorder()
    agents.session.trace = rec
    d = agents.judge.decide(instruction="x", records=[], verdicts=[], sws=sws, pass_index=0,
                            extensions_left=0)
    assert d.action in ("commit", "none", "extend")
    (fb,) = rec.of("fallback")
    assert fb["role"] == "judge" and "no valid reply" in fb["error"]
    assert agents.usage.as_dict()["judge"]["fallbacks"] == 1
    assert agents.metadata()["fallback"] == {"reasoner": "none", "examiner": "none",
                                             "judge": "heuristic"}
    with pytest.raises(AgentError):  # without a fallback the failure is the role's
        stub.script(chat("no json here"))
        make_llm_agents(_cfg(stub, max_invalid_replies=0)).judge.decide(
            instruction="x", records=[], verdicts=[], sws=sws, pass_index=0, extensions_left=0)


def test_llguidance_grammar_asks_for_compact_json_and_tool_results_are_cut(stub, sws) -> None:
    cfg = _cfg(stub, tool_mode="json", response_format="llguidance", grounding_turns=1)
    stub.script(chat(json.dumps({"tool": "find", "args": {"cls": "building"}})),
                chat(json.dumps({"tool": "final", "args": {
                    "candidates": [{"object_id": "osm:way/5", "score": 0.6}]}})))
    out, _ = _loop(stub, cfg, sws, tool_result_chars=60)
    assert out.candidates[0].object_id == "osm:way/5"
    first = stub.requests[0]
    assert "response_format" not in first and first["grammar"].startswith("%llguidance")
    assert '"whitespace_flexible": false' in first["grammar"]
    result = [m["content"] for m in stub.requests[1]["messages"]
              if m["role"] == "user" and m["content"].startswith("result of find")]
    assert result and "[cut at 60 of" in result[0]


def test_a_mission_against_a_dead_server_stops_with_a_clear_error_and_keeps_its_checkpoints(
        tmp_path, monkeypatch, capsys) -> None:
    """issue 12: an unreachable LLM server is a clear error (exit 2, no traceback) and the run
    keeps its checkpoints (`worlds resume` continues once a server answers)."""
    from worlds_flow.cli import main
    from worlds_flow.paths import REPO_ROOT
    from worlds_flow.runfolder import RunFolder

    monkeypatch.setenv("WORLDS_RUNS", str(tmp_path))
    mission = REPO_ROOT / "configs" / "missions" / "helsinki_yellow_suv_local_llm.yaml"
    dead = f"http://127.0.0.1:{free_port()}/v1"
    rc = main(["run", str(mission), "--run-id", "dead", "-q", "--set", f"agents.base_url={dead}",
               "--set", "agents.max_retries=1", "--set", "agents.retry_backoff_s=0.01"])
    err = capsys.readouterr().err
    assert rc == 2 and "Traceback" not in err
    assert "unreachable after 2 attempts" in err and "worlds resume" in err
    trace = RunFolder("dead", tmp_path).read_trace()
    errors = [e for e in trace if e["node"] == "model_error"]
    assert {e["attempt"] for e in errors} == {1, 2}  # bounded: 1 retry per call (parallel L=2)
    assert [e["retrying"] for e in errors if e["attempt"] == 2] == [False] * len(
        [e for e in errors if e["attempt"] == 2])
    assert RunFolder("dead", tmp_path).result() is None
    assert main(["inspect", "dead", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["next"]  # unfinished, resumable


def test_model_serve_bad_input_is_a_clear_error(capsys) -> None:
    import socket

    from worlds_flow.cli import main

    assert main(["model", "serve", "--model", "/nonexistent/model.gguf", "--port",
                 str(free_port())]) == 2
    err = capsys.readouterr().err
    assert "no model file" in err and "smollm2" in err and "Traceback" not in err
    with socket.socket() as s:  # a port in use is named, never a bind traceback
        s.bind(("127.0.0.1", 0))
        s.listen(1)
        port = s.getsockname()[1]
        if __import__("importlib").util.find_spec("xllamacpp") is not None:
            assert main(["model", "serve", "--port", str(port)]) == 2
            assert f"port {port}" in capsys.readouterr().err


def test_a_resumed_run_counts_each_request_and_fallback_once(stub, tmp_path) -> None:
    """A run killed after model fallbacks and resumed reports the usage of the same run made in
    one go: the fallbacks of the tasks finished before the crash are counted, and each request
    sent once (the resumed process used to add the whole journal on top of the killed one's
    counts: 7-9 requests instead of 5)."""
    import os
    import signal
    import subprocess
    import sys

    from worlds_flow.agents.llm_transport import JOURNAL, KILL_AT_CALL_ENV
    from worlds_flow.paths import REPO_ROOT
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.runner import resume, run_mission

    mission = REPO_ROOT / "configs" / "missions" / "helsinki_yellow_suv_local_llm.yaml"
    sets = [f"agents.base_url={stub.base_url}", "agents.max_invalid_replies=0",
            "agents.max_retries=0", "flow.max_extensions=0"]
    stub.script(*[chat("no json here")] * 400)  # every role fails over to the heuristic one
    whole = run_mission(mission, "whole", overrides=sets)
    roles = [e["role"] for e in RunFolder("whole").read_trace() if e["node"] == "model_call"]
    kill_at = roles.index("reasoner_update") + 1  # after the Reasoners' and Examiner's steps
    cmd = [sys.executable, "-m", "worlds_flow", "run", str(mission), "--run-id", "cut", "-q"]
    for s in sets:
        cmd += ["--set", s]
    killed = subprocess.run(cmd, env={**os.environ, KILL_AT_CALL_ENV: str(kill_at)},
                            capture_output=True, text=True, timeout=300)
    assert killed.returncode == -signal.SIGKILL, killed.stderr[-2000:]
    assert [e for e in RunFolder("cut").read_trace() if e["node"] == "fallback"]  # before the kill
    cut = resume("cut")
    assert cut.resumed and (cut.status, cut.target_id) == (whole.status, whole.target_id)
    keys = ("requests", "input_tokens", "output_tokens", "fallbacks", "invalid_replies")
    for role in ("reasoner", "reasoner_update", "examiner", "judge", "total"):
        assert {k: cut.usage[role][k] for k in keys} == {
            k: whole.usage[role][k] for k in keys}, role
    journal = (RunFolder("cut").root / JOURNAL).read_text().splitlines()
    assert cut.usage["total"]["requests"] == len(journal) == len(roles)
    assert cut.usage["total"]["fallbacks"] >= 1
