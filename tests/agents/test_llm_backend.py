"""The llm backend driven by a scripted chat model: tool loops, turn caps, validation, images."""

from __future__ import annotations

import base64

import cv2
import numpy as np
import pytest
from langchain_core.messages import HumanMessage, ToolMessage

from worlds_flow.agents.base import AgentsConfig, Usage, make_agents
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.llm import GroundOut, make_llm_agents, run_tool_loop
from worlds_flow.errors import AgentError, ConfigError
from worlds_flow.records import Observation, Outcome, Request, Verdict, View
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer

from .scripted import ScriptedChatModel, call, final

CFG = AgentsConfig(backend="llm", model="scripted", grounding_turns=5, stop_turns=2,
                   examiner_turns=3, judge_turns=3, max_invalid_replies=2)

INTERPRET = {"target": "red SUV", "target_class": "vehicle", "attributes": {"colour": "red"},
             "anchors": [{"phrase": "Hotel Alpha", "relation": "next_to"}],
             "concepts": ["red suv"], "in_prior": False}


def _agents(steps, cfg=CFG):
    model = ScriptedChatModel(steps=list(steps))
    return make_llm_agents(cfg, chat_model_obj=model), model


def _tool_texts(model: ScriptedChatModel) -> list[str]:
    return [m.content for m in model.seen[-1] if isinstance(m, ToolMessage)]


def test_plan_with_tools_rejects_unknown_ids_and_stores_none(sws) -> None:
    bad_ground = {"anchors": [{"phrase": "Hotel Alpha", "relation": "next_to",
                               "object_ids": ["osm:way/1"]}],
                  "candidates": [{"object_id": "osm:way/33", "score": 0.9, "justification": "?"}],
                  "context_ids": ["osm:way/3"]}
    good_ground = dict(bad_ground, candidates=[
        {"object_id": "osm:way/3", "score": 0.8, "justification": "lot next to the hotel"}])
    ask = {"requests": [
        {"object_id": "osm:way/3", "question": "Is there a red SUV in the lot?",
         "concept": "red suv", "kind": "visual"},
        {"object_id": "osm:way/3", "question": "Is the lot next to the hotel?",
         "kind": "geometric", "relation": "adjacent", "anchor_ids": ["osm:way/1"]}]}
    agents, model = _agents([
        final(INTERPRET),
        call("find", {"name": "Hotel Alpha"}),
        call("record", {"candidates": [{"object_id": "osm:way/999", "score": 0.5,
                                        "justification": "typo"}]}),
        call("inspect", {"object_id": "osm:way/1"}),
        final(bad_ground),      # unknown id: sent back as an error
        final(good_ground),
        final(ask),
    ])
    rec = agents.reasoner.plan("find my red SUV next to Hotel Alpha", sws, reasoner_id="r0",
                               seed=0)
    assert [c.object_id for c in rec.candidates] == ["osm:way/3"]
    assert "osm:way/33" not in rec.model_dump_json() and "osm:way/999" not in rec.model_dump_json()
    assert rec.requests[1].kind == "geometric"
    assert parse_geo(rec.requests[1].question) == ("adjacent", ("osm:way/1",), None)
    assert not rec.interpretation.in_prior and rec.context_ids == ("osm:way/3",)
    # what the model saw: find's JSON, record's error (nothing recorded), the id error message
    ground_msgs = model.seen[4]
    tool_out = [m.content for m in ground_msgs if isinstance(m, ToolMessage)]
    assert '"osm:way/1"' in tool_out[0]
    assert "unknown object id 'osm:way/999'" in tool_out[1]
    assert "nothing was recorded" in tool_out[1]
    errors = [m.content for m in model.seen[5] if isinstance(m, HumanMessage)]
    assert any("osm:way/33" in str(e) and "did you mean" in str(e) for e in errors)
    u = agents.usage.as_dict()
    assert u["reasoner"]["requests"] == 7 and u["reasoner"]["invalid_replies"] == 1
    assert u["reasoner"]["tool_calls"] == 3 and u["reasoner"]["input_tokens"] == 400
    assert set(agents.prompt_hashes) >= {"reasoner_ground", "examiner", "judge_tight"}
    assert {"find", "inspect", "record"} <= set(model.bound_tools[0])


def test_plan_keeps_a_stated_reach_and_drops_a_size_grounding_cannot_read(sws) -> None:
    """The record holds the model's ``within_m`` (through the ground reply's anchors, matched by
    phrase) and its ``area_against``; a stated area not in the "LO..HI" form is sent back, then
    dropped, and the rest of the reading stands."""
    interp = dict(INTERPRET, target="parking lot", target_class="parking", in_prior=True,
                  attributes={"area_against": "1..1.3 x Hotel Alpha", "area": "about 700 m2"},
                  anchors=[{"phrase": "Hotel Alpha", "relation": "near", "within_m": 30}])
    ground = {"anchors": [{"phrase": "Hotel Alpha", "relation": "near",
                           "object_ids": ["osm:way/1"]}],
              "candidates": [{"object_id": "osm:way/3", "score": 0.8, "justification": "lot"}]}
    cfg = CFG.model_copy(update={"max_invalid_replies": 1})
    agents, model = _agents([final(interp), final(interp), final(ground), final({"requests": []})],
                            cfg)
    rec = agents.reasoner.plan("a lot a bit larger than Hotel Alpha, within 30 m of it", sws,
                               reasoner_id="r0", seed=0)
    a = rec.interpretation.anchors[0]
    assert a.object_ids == ("osm:way/1",) and a.within_m == 30.0
    assert rec.interpretation.attributes == {"area_against": "1..1.3 x Hotel Alpha"}
    repair = str(model.seen[1][-1].content)  # the error sent back
    assert repair.startswith("error: attributes.area: 'about 700 m2'")
    assert "area_against" not in repair


def test_turn_cap_forces_a_final_answer(sws) -> None:
    from worlds_flow.tools.sws import make_sws_tools

    tools = make_sws_tools(lambda: sws)
    usage = Usage()
    steps = [call("find", {"cls": "parking"}, i) for i in range(4)]  # one more than the cap
    steps.append(final({"candidates": [{"object_id": "osm:way/3", "score": 0.5}]}))
    model = ScriptedChatModel(steps=steps)
    out = run_tool_loop(model, [HumanMessage("go")], tools=tools, schema=GroundOut,
                        check=lambda o: None, max_turns=3, max_invalid=1, role="reasoner",
                        usage=usage)
    assert out.candidates[0].object_id == "osm:way/3"
    last = model.seen[-1]
    assert sum(isinstance(m, ToolMessage) for m in last) == 3  # the 4th call was not executed
    assert any("Turn cap reached (3 turns)" in str(m.content) for m in last)
    assert usage.roles["reasoner"].requests == 5 and usage.roles["reasoner"].invalid_replies == 1
    # a model that never stops calling tools ends in an AgentError, not an endless loop
    model = ScriptedChatModel(steps=[call("find", {"cls": "parking"}, i) for i in range(10)])
    with pytest.raises(AgentError, match="turn cap"):
        run_tool_loop(model, [HumanMessage("go")], tools=tools, schema=GroundOut,
                      check=lambda o: None, max_turns=3, max_invalid=1, role="reasoner",
                      usage=Usage())
    assert len(model.steps) == 5  # 3 tool turns + 2 refused replies


def test_bad_json_is_retried_then_fails(sws) -> None:
    agents, model = _agents(["not json at all", "```json\n{\"target\": 5\n```", "{oops"])
    with pytest.raises(AgentError, match="no valid reply after 3 attempts"):
        agents.reasoner.plan("a red car", sws, reasoner_id="r0", seed=0)
    assert any("not valid JSON" in str(m.content) for m in model.seen[1])
    assert agents.usage.roles["reasoner"].invalid_replies == 3


def test_examiner_sends_two_set_of_mark_views_and_validates_ids(sws) -> None:
    det = Detection(concept="red suv", cls="vehicle", subtype="suv", attributes={"colour": "red"},
                    footprint_wkt="POLYGON((29 8,31 8,31 12,29 12,29 8))", score=0.8,
                    observation_ref="p0s0")
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [det])
    sws2 = sws.with_runtime(layer)
    obs = Observation(ref="p0s0", view=View(view_id="v", x=30, y=10, alt=40), image_path="m",
                      sha256="0", width_px=320, height_px=320, x_min=-10, y_max=50, gsd_m=0.25)
    req = Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/3",
                  question="Is there a red SUV in the lot?", concept="red suv")
    agents, model = _agents([
        final({"verdicts": [{"request_id": "r0:q1", "outcome": "PASS", "confidence": 0.9,
                             "other_object_id": "rt:77"}]}),
        final({"verdicts": [{"request_id": "r0:q9", "outcome": "PASS", "confidence": 0.9}]}),
        final({"verdicts": [{"request_id": "r0:q1", "outcome": "PASS", "confidence": 0.9,
                             "other_object_id": ids[0], "rationale": "red SUV in the lot"}]}),
    ])
    vs = agents.examiner.grade(instruction="red SUV", object_id="osm:way/3", requests=[req],
                               sws=sws2, observation=obs,
                               image=np.full((320, 320, 3), 90, np.uint8),
                               detections=[(ids[0], det)], memory=[])
    assert len(vs) == 1 and vs[0].outcome is Outcome.PASS and vs[0].other_object_id == ids[0]
    first = model.seen[0][0]
    images = [b for b in first.content if isinstance(b, dict) and b.get("type") == "image_url"]
    assert len(images) == 2
    png = base64.b64decode(images[0]["image_url"]["url"].split(",", 1)[1])
    img = cv2.imdecode(np.frombuffer(png, np.uint8), cv2.IMREAD_COLOR)
    assert img is not None and img.shape[:2] == (320, 320)
    assert (img[..., 0] > 200).any()  # the yellow footprint outline / cyan masks are drawn
    errors = " ".join(str(m.content) for m in model.seen[2] if isinstance(m, HumanMessage))
    assert "rt:77" in errors and "r0:q9" in errors


def test_judge_validates_target_and_extensions(sws) -> None:
    agents, model = _agents([
        final({"action": "commit", "target_id": "osm:way/1234"}),
        final({"action": "extend", "extension_object_ids": ["osm:way/5"]}),
        final({"action": "commit", "target_id": "osm:way/5", "rationale": "best evidence",
               "ranking": [{"object_id": "osm:way/5", "score": 0.8}]}),
    ])
    v = Verdict(request_id="r0:q1", object_id="osm:way/5", observation_ref="p0s0",
                outcome=Outcome.PASS, confidence=0.8)
    d = agents.judge.decide(instruction="x", records=[], verdicts=[v], sws=sws, pass_index=1,
                            extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/5"
    assert d.target_xy == pytest.approx(sws.get("osm:way/5").centroid)
    errors = " ".join(str(m.content) for m in model.seen[2] if isinstance(m, HumanMessage))
    assert "osm:way/1234" in errors and "no extension is left" in errors


def test_update_keeps_record_ids_valid(sws) -> None:
    from worlds_flow.records import Candidate, Interpretation, ReasonerRecord

    rec = ReasonerRecord(reasoner_id="r0", seed=0,
                         interpretation=Interpretation(target="house", target_class="building"),
                         candidates=(Candidate(object_id="osm:way/5", score=0.5,
                                               justification=""),))
    agents, model = _agents([
        call("inspect", {"object_id": "osm:way/6"}),
        call("inspect", {"object_id": "osm:way/5"}, 1),
        final({"candidates": [{"object_id": "osm:way/6", "score": 0.7}]}),  # after the cap
    ])
    new = agents.reasoner.update(rec, [], sws)
    assert new.leading.object_id == "osm:way/6"
    assert agents.usage.roles["reasoner_update"].requests == 3


def test_llm_backend_config_errors(monkeypatch) -> None:
    with pytest.raises(ConfigError, match="needs a model name"):
        make_agents(AgentsConfig(backend="llm"))
    monkeypatch.delenv("OPENAI_API_KEY", raising=False)
    with pytest.raises(ConfigError, match="no API key"):
        make_agents(AgentsConfig(backend="llm", model="gpt-x"))
    # a local OpenAI-compatible server needs no key; the client is built without a request
    b = make_agents(AgentsConfig(backend="llm", model="Qwen/Qwen2.5-VL-7B-Instruct",
                                 base_url="http://127.0.0.1:30000/v1"))
    assert b.model_ids["reasoner"].startswith("Qwen/Qwen2.5-VL-7B-Instruct@http://127.0.0.1")


def test_revise_hands_node_errors_back(sws) -> None:
    from worlds_flow.records import Candidate, Interpretation, ReasonerRecord

    rec = ReasonerRecord(reasoner_id="r0", seed=0,
                         interpretation=Interpretation(target="house", target_class="building"),
                         candidates=(Candidate(object_id="osm:way/55", score=0.5,
                                               justification=""),))
    agents, model = _agents([
        call("find", {"cls": "building", "subtype": "house"}),
        final({"candidates": [{"object_id": "osm:way/5", "score": 0.6, "justification": "house"}],
               "requests": [{"object_id": "osm:way/5", "question": "Is its roof red?",
                             "concept": "red roof", "kind": "visual"}]}),
    ])
    new = agents.reasoner.revise(rec, ["r0.candidates[0]: unknown object id 'osm:way/55'"], sws)
    assert [c.object_id for c in new.candidates] == ["osm:way/5"]
    assert new.requests[0].request_id == "r0:q1" and new.requests[0].concept == "red roof"
    assert "osm:way/55" in str(model.seen[0][0].content)
