"""Reasoner, Examiner and Judge played by a chat model (paper §III-C) over the shared tool loop.

Prompts put their static part first (role, tools, contract, instruction) and the dynamic part last
(Reasoner id, records, verdicts), so a server's prefix cache is reused across Reasoners and turns.
Every reply is pruned of unknown ids (`IdHints`); a plan stays valid while it keeps a valid target
class and at least one valid candidate.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import Any

import numpy as np

from worlds_flow.agents.base import AgentsConfig, Usage
from worlds_flow.agents.geometric_requests import GEOMETRIC_RELATIONS, geo_tag
from worlds_flow.agents.llm_loop import run_tool_loop
from worlds_flow.agents.llm_schemas import (
    CLASSES,
    AskOut,
    ExamineOut,
    GroundOut,
    IdHints,
    InterpretOut,
    JudgeOut,
    ReviseOut,
    UpdateOut,
    prune_interpret,
)
from worlds_flow.agents.llm_transport import ModelSession
from worlds_flow.agents.llm_views import encode_png, set_of_mark_views
from worlds_flow.errors import AgentError
from worlds_flow.prompts import Prompt
from worlds_flow.records import (
    Anchor,
    Candidate,
    EvidenceNote,
    Interpretation,
    JudgeDecision,
    Observation,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.records import AgentRecordStore
from worlds_flow.sws.runtime import Detection
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import make_sws_tools

_CLASSES = ", ".join(CLASSES)
_RELATIONS = ("next_to, inside, on_top_of, in_parking_of, near, along, between, across_from, "
              "behind, in_front_of, at_end_of, at_corner_of, north_of, ..., northwest_of")


def _brief(sws: StructuredWorldState, oid: str) -> dict[str, Any]:
    o = sws.get(oid)
    return {"id": o.id, "label": o.label(), "provenance": o.provenance.value,
            "centroid": [round(v, 1) for v in o.centroid], "area_m2": round(o.area, 1),
            "observations": o.evidence.observation_count}


def _cands(items: Sequence[Any]) -> tuple[Candidate, ...]:
    return tuple(Candidate(object_id=c.object_id, score=min(1.0, c.score),
                           justification=c.justification) for c in items)


class _Role:
    def __init__(self, cfg: AgentsConfig, model: Any, prompts: dict[str, Prompt], usage: Usage,
                 *, session: ModelSession | None = None, model_name: str = "") -> None:
        self.cfg = cfg
        self.model = model
        self.prompts = prompts
        self.usage = usage
        self.session = session or ModelSession(cfg, usage)
        self.model_name = model_name

    def _msgs(self, text: str) -> list[Any]:
        from langchain_core.messages import HumanMessage

        return [HumanMessage(text)]

    def _seed_bind(self, seed: int) -> dict[str, Any] | None:
        return {"seed": seed} if self.cfg.model_provider == "openai" and self.cfg.base_url else None

    def _loop(self, msgs: list[Any], *, sws: StructuredWorldState, tools: Sequence[Any],
              schema: Any, role: str, stage: str, max_turns: int,
              bind: dict[str, Any] | None = None, **kw: Any) -> Any:
        return run_tool_loop(self.model, msgs, tools=tools, schema=schema, max_turns=max_turns,
                             max_invalid=self.cfg.max_invalid_replies, role=role,
                             usage=self.usage, bind=bind, stage=stage, mode=self.cfg.tool_mode,
                             response_format=self.cfg.response_format, session=self.session,
                             model_name=self.model_name, valid_id=sws.exists,
                             tool_result_chars=self.cfg.tool_result_chars, **kw)


class LLMReasoner(_Role):
    def plan(self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str,
             seed: int) -> ReasonerRecord:
        bind = self._seed_bind(seed)
        hints = IdHints(sws)
        # --- Interpret (no tools) ---------------------------------------------------------------
        def valid_class(o: InterpretOut) -> str | None:
            if o.target_class not in CLASSES:
                return (f"target_class {o.target_class!r} is not a class of the graph; use one "
                        f"of: {_CLASSES}")
            return None

        interp_out = self._loop(self._msgs(self.prompts["reasoner_interpret"].render(
            reasoner_id=reasoner_id, classes=_CLASSES, relations=_RELATIONS,
            instruction=instruction)), sws=sws, tools=(), schema=InterpretOut, role="reasoner",
            stage="interpret", max_turns=1, bind=bind, prune=prune_interpret,
            essential=valid_class, agent=reasoner_id)
        # --- Ground (find / inspect / record) ---------------------------------------------------
        store = AgentRecordStore(sws)
        tools = make_sws_tools(lambda: sws, store=store, agent_id=reasoner_id)

        def prune_ground(o: GroundOut) -> tuple[GroundOut, list[str]]:
            probs: list[str] = []
            anchors = [a.model_copy(update={"object_ids": hints.keep(
                a.object_ids, f"anchors[{i}].object_ids", probs, hint=a.phrase)})
                for i, a in enumerate(o.anchors)]
            keep = set(hints.keep([c.object_id for c in o.candidates], "candidates", probs))
            return o.model_copy(update={
                "anchors": anchors, "candidates": [c for c in o.candidates if c.object_id in keep],
                "context_ids": hints.keep(o.context_ids, "context_ids", probs)}), probs

        def has_candidate(o: GroundOut) -> str | None:
            if o.candidates or store.record(reasoner_id).candidates:
                return None
            return ("no valid candidate: name at least one object id from a find/inspect result "
                    "in candidates")

        g = self._loop(self._msgs(self.prompts["reasoner_ground"].render(
            reasoner_id=reasoner_id, instruction=instruction,
            interpretation=interp_out.model_dump_json(), max_turns=self.cfg.grounding_turns,
            hints=json.dumps(self._anchor_hints(sws, interp_out), ensure_ascii=False))),
            sws=sws, tools=tools, schema=GroundOut, role="reasoner", stage="ground",
            max_turns=self.cfg.grounding_turns, bind=bind, prune=prune_ground,
            essential=has_candidate, agent=reasoner_id)
        # Candidates recorded through the record tool count too (validated by the store).
        cands = {c.object_id: c for c in _cands(store.record(reasoner_id).candidates)}
        cands.update({c.object_id: c for c in _cands(g.candidates)})
        ranked = tuple(sorted(cands.values(), key=lambda c: (-c.score, c.object_id))
                       )[: self.cfg.max_candidates]
        reach = {a.phrase: a.within_m for a in interp_out.anchors}  # grounding keeps the phrase
        anchors = tuple(Anchor(phrase=a.phrase, relation=a.relation, within_m=reach.get(a.phrase),
                               object_ids=tuple(a.object_ids)) for a in g.anchors) or tuple(
            Anchor(phrase=a.phrase, relation=a.relation, within_m=a.within_m)
            for a in interp_out.anchors)
        interp = Interpretation(
            target=interp_out.target, target_class=interp_out.target_class,
            target_subtype=interp_out.target_subtype, attributes=interp_out.attributes,
            anchors=anchors, readings=tuple(interp_out.readings),
            concepts=tuple(interp_out.concepts[:8]), in_prior=interp_out.in_prior)
        # --- Ask -----------------------------------------------------------------------------
        ask = self._loop(self._msgs(self.prompts["reasoner_ask"].render(
            reasoner_id=reasoner_id, instruction=instruction,
            interpretation=interp.model_dump_json(),
            candidates=json.dumps([c.model_dump() for c in ranked]),
            geo_relations=", ".join(GEOMETRIC_RELATIONS), max_requests=self.cfg.max_requests)),
            sws=sws, tools=make_sws_tools(lambda: sws), schema=AskOut, role="reasoner", stage="ask",
            max_turns=max(1, self.cfg.grounding_turns // 4), bind=bind,
            prune=lambda o: self._prune_requests(o, hints), agent=reasoner_id)
        return ReasonerRecord(reasoner_id=reasoner_id, seed=seed, interpretation=interp,
                              candidates=ranked, requests=self._requests(reasoner_id, ask),
                              unresolved=tuple(g.unresolved), context_ids=tuple(g.context_ids))

    def _anchor_hints(self, sws: StructuredWorldState, interp: InterpretOut) -> list[dict]:
        """Find by name for each anchor phrase: ids to start from (what a first find returns)."""
        out: list[dict] = []
        for a in interp.anchors[:4]:
            try:
                hits = sws.find(name=a.phrase, limit=3)
            except Exception:  # a phrase that is no valid name query gives no hint
                continue
            out += [{"phrase": a.phrase, "id": h.id, "cls": h.cls, "name": h.name}
                    for h in hits]
        return out[: self.cfg.context_items]

    @staticmethod
    def _prune_requests(o: Any, hints: IdHints) -> tuple[Any, list[str]]:
        probs: list[str] = []
        kept = []
        for i, r in enumerate(o.requests):
            p = hints.problem(r.object_id, f"requests[{i}].object_id")
            if p is None and r.kind == "geometric":
                if r.relation not in GEOMETRIC_RELATIONS:
                    p = (f"requests[{i}]: relation {r.relation!r} has no geometric check (dropped);"
                         f" use one of {', '.join(GEOMETRIC_RELATIONS)} or ask a visual question")
                elif not r.anchor_ids:
                    p = f"requests[{i}]: a geometric question needs anchor_ids (dropped)"
                else:
                    bad = [x for x in (hints.problem(a, f"requests[{i}].anchor_ids")
                                       for a in r.anchor_ids) if x]
                    p = bad[0] if bad else None
            if p is None:
                kept.append(r)
            else:
                probs.append(p)
        return o.model_copy(update={"requests": kept}), probs

    def _requests(self, reasoner_id: str, ask: Any) -> tuple[Request, ...]:
        out: list[Request] = []
        for r in ask.requests[: self.cfg.max_requests]:
            q = r.question.strip()
            if r.kind == "geometric" and r.relation:
                q = f"{q} {geo_tag(r.relation, r.anchor_ids[:2])}"
            out.append(Request(request_id=f"{reasoner_id}:q{len(out) + 1}",
                               reasoner_id=reasoner_id, object_id=r.object_id, question=q,
                               concept=r.concept, kind=r.kind))
        return tuple(out)

    def update(self, record: ReasonerRecord, verdicts: Sequence[Verdict],
               sws: StructuredWorldState) -> ReasonerRecord:
        hints = IdHints(sws)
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
                   for o in sws.runtime_objects()][: self.cfg.context_items]
        msgs = self._msgs(self.prompts["reasoner_update"].render(
            reasoner_id=record.reasoner_id, evidence_note=note, max_turns=self.cfg.stop_turns,
            instruction=record.interpretation.target,
            record=json.dumps({"candidates": [c.model_dump() for c in record.candidates],
                               "requests": [r.model_dump() for r in record.requests]}),
            verdicts=json.dumps([v.model_dump(mode="json")
                                 for v in relevant][-self.cfg.context_items:]),
            runtime=json.dumps(runtime)))

        def prune(o: UpdateOut) -> tuple[UpdateOut, list[str]]:
            probs: list[str] = []
            kc = set(hints.keep([c.object_id for c in o.candidates], "candidates", probs))
            ke = set(hints.keep([e.object_id for e in o.evidence], "evidence", probs))
            return o.model_copy(update={
                "candidates": [c for c in o.candidates if c.object_id in kc],
                "evidence": [e for e in o.evidence if e.object_id in ke]}), probs

        out = self._loop(msgs, sws=sws, tools=make_sws_tools(lambda: sws), schema=UpdateOut,
                         role="reasoner_update", stage="update", max_turns=self.cfg.stop_turns,
                         bind=self._seed_bind(record.seed), prune=prune,
                         agent=record.reasoner_id)
        src = "|".join(sorted({f"{v.request_id}@{v.observation_ref}" for v in relevant}))[:200]
        notes = (*record.evidence, *(EvidenceNote(object_id=e.object_id, note=e.note,
                                                  weight=e.weight, source=src or "update")
                                     for e in out.evidence))
        return record.model_copy(update={"candidates": _cands(out.candidates) or record.candidates,
                                         "evidence": notes})

    def revise(self, record: ReasonerRecord, errors: Sequence[str],
               sws: StructuredWorldState) -> ReasonerRecord:
        """The node boundary found unknown ids: hand the errors back once for a corrected record
        (candidates and requests); whatever is still invalid is then dropped by the caller."""
        hints = IdHints(sws)
        msgs = self._msgs(
            "Your record cites ids the graph does not hold. Use find/inspect to correct them and "
            "reply with one JSON object only: {\"candidates\": [{\"object_id\", \"score\", "
            "\"justification\"}], \"requests\": [{\"object_id\", \"question\", \"concept\", "
            "\"kind\", \"relation\", \"anchor_ids\"}]}\n"
            f"You are Reasoner {record.reasoner_id}. The errors:\n"
            + "\n".join(f"- {e}" for e in errors) + "\nYour record: "
            + json.dumps({"candidates": [c.model_dump() for c in record.candidates],
                          "requests": [r.model_dump() for r in record.requests]}))

        def prune(o: ReviseOut) -> tuple[ReviseOut, list[str]]:
            probs: list[str] = []
            kc = set(hints.keep([c.object_id for c in o.candidates], "candidates", probs))
            o2, p2 = self._prune_requests(o, hints)
            return o2.model_copy(update={
                "candidates": [c for c in o.candidates if c.object_id in kc]}), probs + p2

        out = self._loop(msgs, sws=sws, tools=make_sws_tools(lambda: sws), schema=ReviseOut,
                         role="reasoner", stage="revise", max_turns=self.cfg.stop_turns,
                         prune=prune, agent=record.reasoner_id)
        return record.model_copy(update={
            "candidates": _cands(out.candidates) or record.candidates,
            "requests": self._requests(record.reasoner_id, out) or record.requests})


class LLMExaminer(_Role):
    def grade(self, *, instruction: str, object_id: str, requests: Sequence[Request],
              sws: StructuredWorldState, observation: Observation, image: np.ndarray,
              detections: Sequence[tuple[str, Detection]],
              memory: Sequence[Verdict]) -> list[Verdict]:
        from langchain_core.messages import HumanMessage

        visual = [r for r in requests if r.kind == "visual" and r.object_id == object_id]
        if not visual:
            return []
        hints = IdHints(sws)
        text = self.prompts["examiner"].render(
            instruction=instruction, max_turns=self.cfg.examiner_turns,
            object=json.dumps(_brief(sws, object_id)),
            requests=json.dumps([{"request_id": r.request_id, "question": r.question,
                                  "concept": r.concept} for r in visual]),
            detections=json.dumps([{"id": nid, "concept": d.concept, "cls": d.cls,
                                    "subtype": d.subtype, "attributes": d.attributes,
                                    "score": round(d.score, 2)}
                                   for nid, d in detections][: self.cfg.context_items]),
            memory=json.dumps([v.model_dump(mode="json")
                               for v in memory][-self.cfg.context_items:]))
        content: list[dict[str, Any]] = [{"type": "text", "text": text}]
        if self.cfg.vision:
            for view in set_of_mark_views(image, observation, sws, object_id, detections):
                content.append({"type": "image_url", "image_url": {
                    "url": f"data:image/png;base64,{encode_png(view)}"}})
        asked = {r.request_id for r in visual}

        def prune(o: ExamineOut) -> tuple[ExamineOut, list[str]]:
            probs: list[str] = []
            kept = []
            for i, v in enumerate(o.verdicts):
                if v.request_id not in asked:
                    probs.append(f"verdicts[{i}]: request {v.request_id!r} was not asked "
                                 f"(dropped); grade only: {', '.join(sorted(asked))}")
                    continue
                p = (hints.problem(v.other_object_id, f"verdicts[{i}].other_object_id")
                     if v.other_object_id else None)
                if p:
                    probs.append(p)
                    continue
                kept.append(v)
            return o.model_copy(update={"verdicts": kept}), probs

        out = self._loop([HumanMessage(content=content)], sws=sws,
                         tools=make_sws_tools(lambda: sws),
                         schema=ExamineOut, role="examiner", stage="examine",
                         max_turns=self.cfg.examiner_turns, prune=prune)
        return [Verdict(request_id=v.request_id, object_id=object_id,
                        observation_ref=observation.ref, outcome=v.outcome,
                        confidence=v.confidence, other_object_id=v.other_object_id,
                        source="visual", rationale=v.rationale[:500]) for v in out.verdicts]


class LLMJudge(_Role):
    def decide(self, *, instruction: str, records: Sequence[ReasonerRecord],
               verdicts: Sequence[Verdict], sws: StructuredWorldState, pass_index: int,
               extensions_left: int, tighter: bool = False) -> JudgeDecision:
        hints = IdHints(sws)
        named = {c.object_id for r in records for c in r.candidates[:5]}
        named |= {v.object_id for v in verdicts} | {v.other_object_id for v in verdicts
                                                     if v.other_object_id}
        context = [_brief(sws, i) for i in sorted(named)
                   if sws.exists(i)][: self.cfg.context_items]
        note = ("" if self.cfg.examiner else
                "There is no Examiner in this run: verdicts are geometric checks only; weigh the "
                "objects perception added to the graph.")
        values = dict(
            instruction=instruction, evidence_note=note,
            records=json.dumps([{"reasoner_id": r.reasoner_id,
                                 "target": r.interpretation.target,
                                 "candidates": [c.model_dump() for c in r.candidates[:8]]}
                                for r in records]),
            verdicts=json.dumps([v.model_dump(mode="json")
                                 for v in verdicts][-2 * self.cfg.context_items:]),
            context=json.dumps(context))
        if tighter:
            prompt = self.prompts["judge_tight"].render(**values)
        else:
            prompt = self.prompts["judge"].render(pass_index=pass_index,
                                                  extensions_left=extensions_left,
                                                  max_turns=self.cfg.judge_turns, **values)

        def prune(o: JudgeOut) -> tuple[JudgeOut, list[str]]:
            probs: list[str] = []
            ext = hints.keep(o.extension_object_ids, "extension_object_ids", probs)
            kr = set(hints.keep([c.object_id for c in o.ranking], "ranking", probs))
            return o.model_copy(update={"extension_object_ids": ext, "ranking": [
                c for c in o.ranking if c.object_id in kr]}), probs

        def check(o: JudgeOut) -> None:
            if o.action == "commit":
                if o.target_id is None:
                    raise AgentError("commit needs a target_id", where="judge",
                                     fix="give the id of the selected object")
                p = hints.problem(o.target_id, "judge.target_id")
                if p:
                    raise AgentError(p.replace(" (dropped)", ""), where="judge")
                x, y = sws.get(o.target_id).centroid
                if not (np.isfinite(x) and np.isfinite(y)):
                    raise AgentError(f"{o.target_id} has no world position", where="judge")
            if o.action == "extend":
                if extensions_left <= 0 or tighter:
                    raise AgentError("no extension is left", where="judge",
                                     fix="commit to an object or answer 'none'")
                if not o.extension_object_ids:
                    raise AgentError("extend needs extension_object_ids (valid ids)",
                                     where="judge")
            if tighter and o.action != "commit":
                raise AgentError("the tighter re-run must commit", where="judge_tight")

        out = self._loop(self._msgs(prompt),
                         sws=sws, tools=() if tighter else make_sws_tools(lambda: sws),
                         schema=JudgeOut,
                         role="judge", stage="judge_tight" if tighter else "judge",
                         max_turns=1 if tighter else self.cfg.judge_turns, prune=prune,
                         check=check)
        xy = None
        if out.action == "commit" and out.target_id:
            x, y = sws.get(out.target_id).centroid
            xy = (float(x), float(y))
        return JudgeDecision(
            pass_index=pass_index, action=out.action,
            target_id=out.target_id if out.action == "commit" else None, target_xy=xy,
            extension_object_ids=tuple(out.extension_object_ids) if out.action == "extend" else (),
            ranking=_cands(out.ranking[:10]), rationale=out.rationale[:1000],
            via="judge_tight" if tighter else "judge")


__all__ = ["LLMExaminer", "LLMJudge", "LLMReasoner"]
