"""The `llm` agent backend: LangChain chat models play Reasoner, Examiner and Judge (paper §III-C).

- Models: `langchain.chat_models.init_chat_model` (extra `llm`), any OpenAI-compatible server
  (SGLang, vLLM, ...) via ``base_url``, or a hosted provider; the key is read from ``api_key_env``.
  Tests inject their own `BaseChatModel` (``make_llm_agents(cfg, chat_model=...)``).
- Prompts: the versioned templates in prompts/ (their hashes go into checkpoint metadata).
- Tool loops over the SWS tools (`worlds_flow.tools.sws`: find, inspect, record) with the paper's
  turn caps: grounding 60, per-stop Reasoner 6, Examiner 16 (Judge: ``judge_turns``). When the cap
  is reached the model is asked once, without tools, for its final answer.
- Final answers are JSON validated by pydantic, then every id is checked against the SWS; a reply
  that is not valid JSON, breaks the schema or cites an unknown id is sent back as an error message
  and retried at most ``max_invalid_replies`` times, then the role raises AgentError. An invalid id
  is never stored.
- Accounting: requests, prompt/completion tokens (``usage_metadata``), latency, tool calls and
  invalid replies per role in `AgentBackend.usage`.
- Examiner images: up to two base64 PNG views (the stop's view and a crop around the object) with
  the object's footprint outlined and the detected masks drawn with their ids (set-of-mark).
"""

from __future__ import annotations

import base64
import json
import os
import re
import time
from collections.abc import Callable, Sequence
from typing import Any, Literal, TypeVar

import cv2
import numpy as np
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from worlds_flow.agents.base import AgentBackend, AgentsConfig, Usage, check_id
from worlds_flow.agents.geometry import GEOMETRIC_RELATIONS, geo_tag
from worlds_flow.agents.heuristic_examiner import area_geometry, full_mask
from worlds_flow.errors import AgentError, ConfigError, WorldsError
from worlds_flow.prompts import Prompt, load_prompts
from worlds_flow.records import (
    Anchor,
    Candidate,
    EvidenceNote,
    Interpretation,
    JudgeDecision,
    Observation,
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.model import PRIOR_CLASSES, RUNTIME_CLASSES
from worlds_flow.sws.records import AgentRecordStore
from worlds_flow.sws.runtime import Detection
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import dispatch, make_sws_tools

T = TypeVar("T", bound=BaseModel)
_CLASSES = ", ".join(dict.fromkeys((*PRIOR_CLASSES, *RUNTIME_CLASSES)))
_RELATIONS = ("next_to, inside, on_top_of, in_parking_of, near, along, between, across_from, "
              "behind, in_front_of, at_end_of, at_corner_of, north_of, ..., northwest_of")


# --------------------------------------------------------------------------------------------
# Reply schemas
# --------------------------------------------------------------------------------------------
class _Out(BaseModel):
    model_config = ConfigDict(extra="ignore")


class AnchorOut(_Out):
    phrase: str
    relation: str | None = None
    object_ids: list[str] = Field(default_factory=list)


class InterpretOut(_Out):
    target: str
    target_class: str | None = None
    target_subtype: str | None = None
    attributes: dict[str, str] = Field(default_factory=dict)
    anchors: list[AnchorOut] = Field(default_factory=list)
    readings: list[str] = Field(default_factory=list)
    concepts: list[str] = Field(default_factory=list, max_length=12)
    in_prior: bool = True


class CandidateOut(_Out):
    object_id: str
    score: float = Field(ge=0.0)
    justification: str = ""


class GroundOut(_Out):
    anchors: list[AnchorOut] = Field(default_factory=list)
    candidates: list[CandidateOut] = Field(default_factory=list)
    unresolved: list[str] = Field(default_factory=list)
    context_ids: list[str] = Field(default_factory=list)


class RequestOut(_Out):
    object_id: str
    question: str
    concept: str | None = None
    kind: Literal["visual", "geometric"] = "visual"
    relation: str | None = None
    anchor_ids: list[str] = Field(default_factory=list)


class AskOut(_Out):
    requests: list[RequestOut] = Field(default_factory=list)


class EvidenceOut(_Out):
    object_id: str
    note: str = ""
    weight: float = Field(0.0, ge=-1.0, le=1.0)


class UpdateOut(_Out):
    candidates: list[CandidateOut] = Field(default_factory=list)
    evidence: list[EvidenceOut] = Field(default_factory=list)


class VerdictOut(_Out):
    request_id: str
    outcome: Outcome
    confidence: float = Field(ge=0.0, le=1.0)
    other_object_id: str | None = None
    rationale: str = ""


class ExamineOut(_Out):
    verdicts: list[VerdictOut] = Field(default_factory=list)


class JudgeOut(_Out):
    action: Literal["commit", "extend", "none"]
    target_id: str | None = None
    extension_object_ids: list[str] = Field(default_factory=list)
    ranking: list[CandidateOut] = Field(default_factory=list)
    rationale: str = ""


# --------------------------------------------------------------------------------------------
# The tool loop
# --------------------------------------------------------------------------------------------
_FENCE = re.compile(r"```(?:json)?\s*(.*?)```", re.S)


def parse_json_reply(text: str) -> Any:
    """The JSON object of a reply: the whole text, a ```json fence, or the outermost {...}."""
    t = text.strip()
    m = _FENCE.search(t)
    if m:
        t = m.group(1).strip()
    try:
        return json.loads(t)
    except json.JSONDecodeError:
        i, j = t.find("{"), t.rfind("}")
        if i >= 0 and j > i:
            return json.loads(t[i:j + 1])
        raise


def _content_text(content: Any) -> str:
    if isinstance(content, str):
        return content
    if isinstance(content, list):
        return "".join(b.get("text", "") if isinstance(b, dict) else str(b) for b in content)
    return str(content)


def run_tool_loop(
    model: Any,
    messages: list[Any],
    *,
    tools: Sequence[Any],
    schema: type[T],
    check: Callable[[T], None],
    max_turns: int,
    max_invalid: int,
    role: str,
    usage: Usage,
    bind: dict[str, Any] | None = None,
) -> T:
    """Drive one role: tool turns until a final JSON reply that passes `schema` and `check`.

    A turn is one model request. Tool calls are answered with ToolMessages (errors as strings);
    after ``max_turns`` the model is asked once more, without tools, for its final answer. Invalid
    final replies (bad JSON, schema, unknown ids) go back as a message, at most ``max_invalid``
    times. Raises AgentError when no valid answer comes."""
    from langchain_core.messages import HumanMessage, ToolMessage

    bound = model.bind_tools(list(tools)) if tools else model
    if bind:
        bound = bound.bind(**bind)
    invalid = 0
    turns = 0
    final_only = False
    while True:
        runner = model if final_only else bound
        t0 = time.perf_counter()
        ai = runner.invoke(messages)
        dt = time.perf_counter() - t0
        meta = getattr(ai, "usage_metadata", None) or {}
        usage.add(role, requests=1, input_tokens=int(meta.get("input_tokens", 0) or 0),
                  output_tokens=int(meta.get("output_tokens", 0) or 0), latency_s=dt,
                  tool_calls=len(getattr(ai, "tool_calls", []) or []))
        messages.append(ai)
        turns += 1
        calls = list(getattr(ai, "tool_calls", []) or [])
        if calls and not final_only:
            for tc in calls:
                out = dispatch(tools, tc["name"], dict(tc.get("args") or {}))
                messages.append(ToolMessage(content=out, tool_call_id=tc.get("id") or tc["name"]))
            if turns >= max_turns:
                final_only = True
                messages.append(HumanMessage(
                    f"Turn cap reached ({max_turns} turns). Reply now with your final JSON "
                    "object only; no more tool calls."))
            continue
        error: str | None = None
        if calls:
            error = "tool calls are no longer allowed (turn cap reached)"
        else:
            try:
                obj = schema.model_validate(parse_json_reply(_content_text(ai.content)))
                check(obj)
                return obj
            except json.JSONDecodeError as e:
                error = f"your reply is not valid JSON ({e.msg} at char {e.pos})"
            except ValidationError as e:
                error = "your reply does not match the schema: " + "; ".join(
                    f"{'.'.join(str(p) for p in err['loc'])}: {err['msg']}" for err in e.errors())
            except WorldsError as e:
                error = e.message
        invalid += 1
        usage.add(role, invalid_replies=1)
        if invalid > max_invalid:
            raise AgentError(f"no valid reply after {invalid} attempts: {error}", where=role,
                             fix="check the model/prompt; the last error was sent to the model")
        messages.append(HumanMessage(f"error: {error}\nReply again with the corrected JSON "
                                     "object only."))


# --------------------------------------------------------------------------------------------
# Helpers
# --------------------------------------------------------------------------------------------
def _ids_exist(sws: StructuredWorldState, ids: Sequence[str | None], where: str) -> None:
    for i in ids:
        if i is not None:
            check_id(sws, i, where=where)


def _brief(sws: StructuredWorldState, oid: str) -> dict[str, Any]:
    o = sws.get(oid)
    return {"id": o.id, "label": o.label(), "provenance": o.provenance.value,
            "centroid": [round(v, 1) for v in o.centroid], "area_m2": round(o.area, 1),
            "observations": o.evidence.observation_count}


def encode_png(image: np.ndarray, max_side: int = 1024) -> str:
    """Base64 PNG of an RGB image, downscaled so its longer side is at most `max_side`."""
    h, w = image.shape[:2]
    s = min(1.0, max_side / max(h, w))
    if s < 1.0:
        image = cv2.resize(image, (max(1, round(w * s)), max(1, round(h * s))),
                           interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(image, cv2.COLOR_RGB2BGR))
    if not ok:
        raise AgentError("could not encode the view as PNG", where="examiner")
    return base64.b64encode(buf.tobytes()).decode("ascii")


def set_of_mark_views(
    image: np.ndarray, observation: Observation, sws: StructuredWorldState, object_id: str,
    detections: Sequence[tuple[str, Detection]],
) -> list[np.ndarray]:
    """The stop's view and a crop around the object, footprint outlined (yellow), detected masks
    outlined (cyan) with their ids."""
    img = np.ascontiguousarray(image[..., :3]).copy()
    obj = sws.get(object_id)
    shape = img.shape[:2]
    fp = full_mask(area_geometry(obj.cls, obj.subtype, obj.footprint), observation, shape)
    thick = max(2, shape[0] // 400)
    cnts, _ = cv2.findContours(fp.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(img, cnts, -1, (255, 230, 0), thick)
    for node_id, det in detections:
        m = full_mask(det.footprint, observation, shape)
        c2, _ = cv2.findContours(m.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
        cv2.drawContours(img, c2, -1, (0, 230, 255), thick)
        if c2:
            x, y, _w, _h = cv2.boundingRect(c2[0])
            cv2.putText(img, node_id, (x, max(12, y - 4)), cv2.FONT_HERSHEY_SIMPLEX,
                        0.4 * thick, (0, 230, 255), max(1, thick // 2))
    views = [img]
    rows, cols = np.nonzero(fp)
    if rows.size:
        pad = max(32, int(0.25 * max(np.ptp(rows), np.ptp(cols))))
        r0, r1 = max(0, rows.min() - pad), min(shape[0], rows.max() + pad)
        c0, c1 = max(0, cols.min() - pad), min(shape[1], cols.max() + pad)
        if (r1 - r0) * (c1 - c0) < 0.6 * shape[0] * shape[1]:
            views.append(img[r0:r1, c0:c1])
    return views[:2]


# --------------------------------------------------------------------------------------------
# Roles
# --------------------------------------------------------------------------------------------
class _Role:
    def __init__(self, cfg: AgentsConfig, model: Any, prompts: dict[str, Prompt],
                 usage: Usage) -> None:
        self.cfg = cfg
        self.model = model
        self.prompts = prompts
        self.usage = usage

    def _system(self, text: str) -> list[Any]:
        from langchain_core.messages import HumanMessage

        return [HumanMessage(text)]

    def _seed_bind(self, seed: int) -> dict[str, Any] | None:
        return {"seed": seed} if self.cfg.model_provider == "openai" and self.cfg.base_url else None


class LLMReasoner(_Role):
    def plan(self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str,
             seed: int) -> ReasonerRecord:
        bind = self._seed_bind(seed)
        # --- Interpret (no tools) ---------------------------------------------------------------
        msgs = self._system(self.prompts["reasoner_interpret"].render(
            reasoner_id=reasoner_id, classes=_CLASSES, relations=_RELATIONS,
            instruction=instruction))
        interp_out = run_tool_loop(self.model, msgs, tools=(), schema=InterpretOut,
                                   check=lambda o: None, max_turns=1,
                                   max_invalid=self.cfg.max_invalid_replies, role="reasoner",
                                   usage=self.usage, bind=bind)
        interp_json = interp_out.model_dump_json()
        # --- Ground (find / inspect / record) ---------------------------------------------------
        store = AgentRecordStore(sws)
        tools = make_sws_tools(lambda: sws, store=store, agent_id=reasoner_id)
        msgs = self._system(self.prompts["reasoner_ground"].render(
            reasoner_id=reasoner_id, instruction=instruction, interpretation=interp_json,
            max_turns=self.cfg.grounding_turns))

        def check_ground(o: GroundOut) -> None:
            for i, a in enumerate(o.anchors):
                _ids_exist(sws, a.object_ids, f"anchors[{i}]")
            _ids_exist(sws, [c.object_id for c in o.candidates], "candidates")
            _ids_exist(sws, o.context_ids, "context_ids")

        g = run_tool_loop(self.model, msgs, tools=tools, schema=GroundOut, check=check_ground,
                          max_turns=self.cfg.grounding_turns,
                          max_invalid=self.cfg.max_invalid_replies, role="reasoner",
                          usage=self.usage, bind=bind)
        # Candidates recorded through the record tool count too (validated by the store).
        cands = {c.object_id: Candidate(object_id=c.object_id, score=c.score,
                                        justification=c.justification)
                 for c in store.record(reasoner_id).candidates}
        for c in g.candidates:
            cands[c.object_id] = Candidate(object_id=c.object_id, score=c.score,
                                           justification=c.justification)
        ranked = tuple(sorted(cands.values(), key=lambda c: (-c.score, c.object_id))
                       )[: self.cfg.max_candidates]
        anchors = tuple(Anchor(phrase=a.phrase, relation=a.relation,
                               object_ids=tuple(a.object_ids)) for a in g.anchors) or tuple(
            Anchor(phrase=a.phrase, relation=a.relation) for a in interp_out.anchors)
        interp = Interpretation(
            target=interp_out.target, target_class=interp_out.target_class,
            target_subtype=interp_out.target_subtype, attributes=interp_out.attributes,
            anchors=anchors, readings=tuple(interp_out.readings),
            concepts=tuple(interp_out.concepts[:8]), in_prior=interp_out.in_prior)
        # --- Ask -----------------------------------------------------------------------------
        msgs = self._system(self.prompts["reasoner_ask"].render(
            reasoner_id=reasoner_id, instruction=instruction,
            interpretation=interp.model_dump_json(),
            candidates=json.dumps([c.model_dump() for c in ranked]),
            geo_relations=", ".join(GEOMETRIC_RELATIONS), max_requests=self.cfg.max_requests))

        def check_ask(o: AskOut) -> None:
            for i, r in enumerate(o.requests):
                check_id(sws, r.object_id, where=f"requests[{i}].object_id")
                if r.kind == "geometric":
                    if r.relation not in GEOMETRIC_RELATIONS:
                        raise AgentError(f"requests[{i}]: relation {r.relation!r} has no "
                                         "geometric check", where="ask",
                                         fix=f"use one of {', '.join(GEOMETRIC_RELATIONS)} or "
                                         "ask a visual question")
                    if not r.anchor_ids:
                        raise AgentError(f"requests[{i}]: a geometric question needs anchor_ids",
                                         where="ask", fix="give the anchor object id(s)")
                    _ids_exist(sws, r.anchor_ids, f"requests[{i}].anchor_ids")

        ask = run_tool_loop(self.model, msgs, tools=make_sws_tools(lambda: sws),
                            schema=AskOut, check=check_ask,
                            max_turns=max(1, self.cfg.grounding_turns // 4),
                            max_invalid=self.cfg.max_invalid_replies, role="reasoner",
                            usage=self.usage, bind=bind)
        requests: list[Request] = []
        for r in ask.requests[: self.cfg.max_requests]:
            q = r.question.strip()
            if r.kind == "geometric" and r.relation:
                q = f"{q} {geo_tag(r.relation, r.anchor_ids[:2])}"
            requests.append(Request(request_id=f"{reasoner_id}:q{len(requests) + 1}",
                                    reasoner_id=reasoner_id, object_id=r.object_id, question=q,
                                    concept=r.concept, kind=r.kind))
        return ReasonerRecord(reasoner_id=reasoner_id, seed=seed, interpretation=interp,
                              candidates=ranked, requests=tuple(requests),
                              unresolved=tuple(g.unresolved), context_ids=tuple(g.context_ids))

    def update(self, record: ReasonerRecord, verdicts: Sequence[Verdict],
               sws: StructuredWorldState) -> ReasonerRecord:
        mine = {r.request_id for r in record.requests}
        cand_ids = {c.object_id for c in record.candidates}
        relevant = [v for v in verdicts if v.request_id in mine or v.object_id in cand_ids
                    or v.other_object_id is not None]
        if not self.cfg.examiner:
            relevant = [v for v in relevant if v.source == "geometric"]
        note = ("Verdicts below come from the Examiner (visual) and from geometric checks."
                if self.cfg.examiner else
                "There is no Examiner in this run: only geometric checks and the objects "
                "perception added to the graph are available as evidence.")
        runtime = [_brief(sws, o.id) | {"attributes": dict(o.attributes)}
                   for o in sws.runtime_objects()][:30]
        msgs = self._system(self.prompts["reasoner_update"].render(
            reasoner_id=record.reasoner_id, evidence_note=note, max_turns=self.cfg.stop_turns,
            instruction=record.interpretation.target,
            record=json.dumps({"candidates": [c.model_dump() for c in record.candidates],
                               "requests": [r.model_dump() for r in record.requests]}),
            verdicts=json.dumps([v.model_dump(mode="json") for v in relevant]),
            runtime=json.dumps(runtime)))

        def check(o: UpdateOut) -> None:
            _ids_exist(sws, [c.object_id for c in o.candidates], "candidates")
            _ids_exist(sws, [e.object_id for e in o.evidence], "evidence")

        out = run_tool_loop(self.model, msgs, tools=make_sws_tools(lambda: sws),
                            schema=UpdateOut, check=check, max_turns=self.cfg.stop_turns,
                            max_invalid=self.cfg.max_invalid_replies, role="reasoner_update",
                            usage=self.usage, bind=self._seed_bind(record.seed))
        src = "|".join(sorted({f"{v.request_id}@{v.observation_ref}" for v in relevant}))[:200]
        notes = (*record.evidence, *(EvidenceNote(object_id=e.object_id, note=e.note,
                                                  weight=e.weight, source=src or "update")
                                     for e in out.evidence))
        cands = tuple(Candidate(object_id=c.object_id, score=c.score,
                                justification=c.justification) for c in out.candidates)
        return record.model_copy(update={"candidates": cands or record.candidates,
                                         "evidence": notes})


    def revise(self, record: ReasonerRecord, errors: Sequence[str],
               sws: StructuredWorldState) -> ReasonerRecord:
        """The node boundary found unknown ids: hand the errors back once for a corrected record
        (candidates and requests); whatever is still invalid is then dropped by the caller."""
        from langchain_core.messages import HumanMessage

        msgs = [HumanMessage(
            f"You are Reasoner {record.reasoner_id}. Your record cites ids the graph does not "
            "hold:\n" + "\n".join(f"- {e}" for e in errors) + "\nUse find/inspect to correct "
            "them and reply with one JSON object only: {\"candidates\": [{\"object_id\", "
            "\"score\", \"justification\"}], \"requests\": [{\"object_id\", \"question\", "
            "\"concept\", \"kind\", \"relation\", \"anchor_ids\"}]}\nYour record: "
            + json.dumps({"candidates": [c.model_dump() for c in record.candidates],
                          "requests": [r.model_dump() for r in record.requests]}))]

        class ReviseOut(_Out):
            candidates: list[CandidateOut] = Field(default_factory=list)
            requests: list[RequestOut] = Field(default_factory=list)

        def check(o: ReviseOut) -> None:
            _ids_exist(sws, [c.object_id for c in o.candidates], "candidates")
            _ids_exist(sws, [r.object_id for r in o.requests], "requests")
            for r in o.requests:
                _ids_exist(sws, r.anchor_ids, "requests.anchor_ids")

        out = run_tool_loop(self.model, msgs, tools=make_sws_tools(lambda: sws), schema=ReviseOut,
                            check=check, max_turns=self.cfg.stop_turns,
                            max_invalid=self.cfg.max_invalid_replies, role="reasoner",
                            usage=self.usage)
        reqs = []
        for r in out.requests[: self.cfg.max_requests]:
            q = r.question.strip()
            if r.kind == "geometric" and r.relation in GEOMETRIC_RELATIONS and r.anchor_ids:
                q = f"{q} {geo_tag(r.relation, r.anchor_ids[:2])}"
            reqs.append(Request(request_id=f"{record.reasoner_id}:q{len(reqs) + 1}",
                                reasoner_id=record.reasoner_id, object_id=r.object_id,
                                question=q, concept=r.concept, kind=r.kind))
        return record.model_copy(update={
            "candidates": tuple(Candidate(object_id=c.object_id, score=c.score,
                                          justification=c.justification)
                                for c in out.candidates) or record.candidates,
            "requests": tuple(reqs) or record.requests})


class LLMExaminer(_Role):
    def grade(self, *, instruction: str, object_id: str, requests: Sequence[Request],
              sws: StructuredWorldState, observation: Observation, image: np.ndarray,
              detections: Sequence[tuple[str, Detection]],
              memory: Sequence[Verdict]) -> list[Verdict]:
        from langchain_core.messages import HumanMessage

        visual = [r for r in requests if r.kind == "visual" and r.object_id == object_id]
        if not visual:
            return []
        text = self.prompts["examiner"].render(
            instruction=instruction, max_turns=self.cfg.examiner_turns,
            object=json.dumps(_brief(sws, object_id)),
            requests=json.dumps([{"request_id": r.request_id, "question": r.question,
                                  "concept": r.concept} for r in visual]),
            detections=json.dumps([{"id": nid, "concept": d.concept, "cls": d.cls,
                                    "subtype": d.subtype, "attributes": d.attributes,
                                    "score": d.score} for nid, d in detections][:40]),
            memory=json.dumps([v.model_dump(mode="json") for v in memory][-20:]))
        content: list[dict[str, Any]] = [{"type": "text", "text": text}]
        for view in set_of_mark_views(image, observation, sws, object_id, detections):
            content.append({"type": "image_url",
                            "image_url": {"url": f"data:image/png;base64,{encode_png(view)}"}})
        msgs = [HumanMessage(content=content)]
        asked = {r.request_id for r in visual}

        def check(o: ExamineOut) -> None:
            for i, v in enumerate(o.verdicts):
                if v.request_id not in asked:
                    raise AgentError(f"verdicts[{i}]: request {v.request_id!r} was not asked",
                                     where="examiner",
                                     fix=f"grade only: {', '.join(sorted(asked))}")
                _ids_exist(sws, [v.other_object_id], f"verdicts[{i}].other_object_id")

        out = run_tool_loop(self.model, msgs, tools=make_sws_tools(lambda: sws),
                            schema=ExamineOut, check=check, max_turns=self.cfg.examiner_turns,
                            max_invalid=self.cfg.max_invalid_replies, role="examiner",
                            usage=self.usage)
        return [Verdict(request_id=v.request_id, object_id=object_id,
                        observation_ref=observation.ref, outcome=v.outcome,
                        confidence=v.confidence, other_object_id=v.other_object_id,
                        source="visual", rationale=v.rationale[:500]) for v in out.verdicts]


class LLMJudge(_Role):
    def decide(self, *, instruction: str, records: Sequence[ReasonerRecord],
               verdicts: Sequence[Verdict], sws: StructuredWorldState, pass_index: int,
               extensions_left: int, tighter: bool = False) -> JudgeDecision:
        named = {c.object_id for r in records for c in r.candidates[:5]}
        named |= {v.object_id for v in verdicts} | {v.other_object_id for v in verdicts
                                                     if v.other_object_id}
        context = [_brief(sws, i) for i in sorted(named) if sws.exists(i)][:40]
        note = ("" if self.cfg.examiner else
                "There is no Examiner in this run: verdicts are geometric checks only; weigh the "
                "objects perception added to the graph.")
        values = dict(
            instruction=instruction, evidence_note=note,
            records=json.dumps([{"reasoner_id": r.reasoner_id,
                                 "target": r.interpretation.target,
                                 "candidates": [c.model_dump() for c in r.candidates[:8]]}
                                for r in records]),
            verdicts=json.dumps([v.model_dump(mode="json") for v in verdicts][-80:]),
            context=json.dumps(context))
        if tighter:
            prompt = self.prompts["judge_tight"].render(**values)
        else:
            prompt = self.prompts["judge"].render(pass_index=pass_index,
                                                  extensions_left=extensions_left,
                                                  max_turns=self.cfg.judge_turns, **values)

        def check(o: JudgeOut) -> None:
            if o.action == "commit":
                if o.target_id is None:
                    raise AgentError("commit needs a target_id", where="judge",
                                     fix="give the id of the selected object")
                check_id(sws, o.target_id, where="judge.target_id")
                x, y = sws.get(o.target_id).centroid
                if not (np.isfinite(x) and np.isfinite(y)):
                    raise AgentError(f"{o.target_id} has no world position", where="judge")
            if o.action == "extend":
                if extensions_left <= 0 or tighter:
                    raise AgentError("no extension is left", where="judge",
                                     fix="commit to an object or answer 'none'")
                if not o.extension_object_ids:
                    raise AgentError("extend needs extension_object_ids", where="judge")
            if tighter and o.action != "commit":
                raise AgentError("the tighter re-run must commit", where="judge_tight")
            _ids_exist(sws, o.extension_object_ids, "judge.extension_object_ids")
            _ids_exist(sws, [c.object_id for c in o.ranking], "judge.ranking")

        out = run_tool_loop(self.model, self._system(prompt),
                            tools=() if tighter else make_sws_tools(lambda: sws),
                            schema=JudgeOut, check=check,
                            max_turns=1 if tighter else self.cfg.judge_turns,
                            max_invalid=self.cfg.max_invalid_replies, role="judge",
                            usage=self.usage)
        xy = None
        if out.action == "commit" and out.target_id:
            x, y = sws.get(out.target_id).centroid
            xy = (float(x), float(y))
        return JudgeDecision(
            pass_index=pass_index, action=out.action,
            target_id=out.target_id if out.action == "commit" else None, target_xy=xy,
            extension_object_ids=tuple(out.extension_object_ids) if out.action == "extend" else (),
            ranking=tuple(Candidate(object_id=c.object_id, score=min(1.0, c.score),
                                    justification=c.justification) for c in out.ranking[:10]),
            rationale=out.rationale[:1000], via="judge_tight" if tighter else "judge")


# --------------------------------------------------------------------------------------------
# Factory
# --------------------------------------------------------------------------------------------
def chat_model(cfg: AgentsConfig, model_name: str) -> Any:
    """A LangChain chat model from the config (needs the `llm` extra)."""
    try:
        from langchain.chat_models import init_chat_model
    except ImportError as e:
        raise ConfigError("the llm backend needs LangChain", where="agents.backend",
                          fix="pip install 'worlds-flow[llm]'") from e
    key = os.environ.get(cfg.api_key_env)
    if key is None and cfg.base_url is None:
        raise ConfigError(f"no API key in ${cfg.api_key_env}", where="agents.api_key_env",
                          fix=f"export {cfg.api_key_env}=... or set agents.base_url to a local "
                          "OpenAI-compatible server")
    kwargs: dict[str, Any] = {"temperature": cfg.temperature, "max_tokens": cfg.max_tokens,
                              "timeout": cfg.timeout_s, "api_key": key or "EMPTY"}
    if cfg.base_url:
        kwargs["base_url"] = cfg.base_url
    return init_chat_model(model_name, model_provider=cfg.model_provider, **kwargs)


def make_llm_agents(cfg: AgentsConfig, *, chat_model_for: Callable[[str], Any] | None = None,
                    chat_model_obj: Any = None) -> AgentBackend:
    """The llm backend. ``chat_model_obj`` (one model for all roles) or ``chat_model_for(role)``
    inject models (tests, custom clients); otherwise models come from the config."""
    if cfg.model is None and chat_model_obj is None and chat_model_for is None:
        raise ConfigError("the llm backend needs a model name", where="agents.model",
                          fix="set agents.model, e.g. Qwen/Qwen2.5-VL-7B-Instruct")
    names = {"reasoner": cfg.model or "injected",
             "examiner": cfg.examiner_model or cfg.model or "injected",
             "judge": cfg.judge_model or cfg.model or "injected"}

    def model_for(role: str) -> Any:
        if chat_model_obj is not None:
            return chat_model_obj
        if chat_model_for is not None:
            return chat_model_for(role)
        return chat_model(cfg, names[role])

    prompts = load_prompts(cfg.prompts_dir)
    usage = Usage()
    base = cfg.base_url or cfg.model_provider
    return AgentBackend(
        reasoner=LLMReasoner(cfg, model_for("reasoner"), prompts, usage),
        examiner=LLMExaminer(cfg, model_for("examiner"), prompts, usage),
        judge=LLMJudge(cfg, model_for("judge"), prompts, usage),
        name="llm", config=cfg,
        model_ids={r: f"{n}@{base}" for r, n in names.items()},
        prompt_hashes={n: f"v{p.version}:{p.sha256[:16]}" for n, p in prompts.items()},
        usage=usage,
    )
