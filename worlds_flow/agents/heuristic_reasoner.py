"""Reasoner (heuristic backend): Interpret -> Ground -> Ask before flight, and the per-stop update
that treats verdicts as weighted evidence (paper §III-C).

Every id the Reasoner writes goes through its own `AgentRecordStore` (`sws.records`): an unknown id
comes back as an error and is never stored; the final record is validated once more
(`agents.base.validate_record`) before it leaves the backend.
"""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.base import AgentsConfig, Usage, validate_record
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_examiner import area_geometry
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.interpreters import make_interpreter
from worlds_flow.errors import UnknownIdError
from worlds_flow.perception import lexicon
from worlds_flow.records import (
    Candidate,
    EvidenceNote,
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.records import AgentRecordStore
from worlds_flow.sws.state import StructuredWorldState

W_VISUAL = 1.0
W_GEOMETRIC = 0.5
W_RUNTIME = 0.4  # a matching runtime node near a candidate, without any verdict
RUNTIME_AT_M = 5.0
_SIGN = {Outcome.PASS: 1.0, Outcome.FAIL: -1.0, Outcome.UNKNOWN: 0.0}


def cite(
    store: AgentRecordStore, agent_id: str, candidates: Sequence[Candidate]
) -> tuple[list[Candidate], list[str]]:
    """Record candidates through the store: valid ones come back, unknown ids as error texts."""
    kept: list[Candidate] = []
    errors: list[str] = []
    for c in candidates:
        res = store.try_add_candidate(agent_id, c.object_id, c.score, c.justification)
        if isinstance(res, UnknownIdError):
            errors.append(res.message)
        else:
            kept.append(res)
    return kept, errors


class HeuristicReasoner:
    def __init__(self, cfg: AgentsConfig, usage: Usage) -> None:
        self.cfg = cfg
        self.usage = usage
        self.interpreter = make_interpreter(cfg, usage)  # agents.interpreter: heuristic | llm

    # --- before flight ------------------------------------------------------------------------
    def plan(
        self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str, seed: int
    ) -> ReasonerRecord:
        with self.usage.timed("reasoner"):
            interp, parse = self.interpreter.interpret(instruction, sws,
                                                       reasoner_id=reasoner_id, seed=seed)
            g = ground(interp, parse, sws, seed=seed, max_candidates=self.cfg.max_candidates,
                       radius_m=self.cfg.search_radius_m, max_turns=self.cfg.grounding_turns,
                       instruction=instruction)
            store = AgentRecordStore(sws)
            cands, errors = cite(store, reasoner_id, g.candidates)
            anchors = tuple(a.model_copy(update={
                "object_ids": tuple(i for i in a.object_ids if sws.exists(i))})
                for a in g.anchors)
            update: dict = {"anchors": anchors}
            if g.target_class is not None and (
                    interp.target_class is None or g.target_class == interp.target_subtype
                    or g.class_from_name):
                # a named target; or one the words call a building of its use, mapped as an
                # object of that use's class ("the X school, the whole campus block" a college);
                # or one whose class the words read only from its name's head ("Barbican
                # Library": the library point the map names so, not the building around it)
                update.update(target_class=g.target_class, in_prior=True)
                if g.class_from_name:
                    update["target_subtype"] = g.target_subtype
            if g.area is not None:  # "a bit larger than X": the area asked, in m²
                update["attributes"] = {**interp.attributes, "area": g.area}
            interp = interp.model_copy(update=update)
            requests = ask(interp, anchors, tuple(cands), sws, reasoner_id=reasoner_id,
                           max_requests=self.cfg.max_requests,
                           context_ids=tuple(g.context_ids) if interp.in_prior else ())
            record = ReasonerRecord(
                reasoner_id=reasoner_id, seed=seed, interpretation=interp,
                candidates=tuple(cands), requests=requests,
                unresolved=tuple(g.unresolved) + tuple(errors),
                context_ids=tuple(i for i in g.context_ids if sws.exists(i)),
            )
            return validate_record(record, sws)

    # --- after each stop ----------------------------------------------------------------------
    def update(
        self, record: ReasonerRecord, verdicts: Sequence[Verdict], sws: StructuredWorldState
    ) -> ReasonerRecord:
        with self.usage.timed("reasoner_update"):
            return validate_record(self._update(record, verdicts, sws), sws)

    def _update(self, record: ReasonerRecord, verdicts: Sequence[Verdict],
                sws: StructuredWorldState) -> ReasonerRecord:
        mine: dict[str, Request] = {r.request_id: r for r in record.requests}
        cand_ids = {c.object_id for c in record.candidates}
        seen = {n.source for n in record.evidence}
        notes: list[EvidenceNote] = list(record.evidence)
        absent = not record.interpretation.in_prior
        target_cls = record.interpretation.target_class

        def note(object_id: str, text: str, weight: float, source: str) -> None:
            if source in seen or not sws.exists(object_id):
                return
            seen.add(source)
            notes.append(EvidenceNote(object_id=object_id, note=text, weight=round(weight, 4),
                                      source=source))

        for v in verdicts:
            if v.source == "visual" and not self.cfg.examiner:
                continue
            if v.request_id not in mine and v.object_id not in cand_ids:
                continue
            w = (W_VISUAL if v.source == "visual" else W_GEOMETRIC) * v.confidence
            src = f"{v.request_id}@{v.observation_ref}"
            q = mine[v.request_id].question if v.request_id in mine else v.request_id
            named_other = bool(v.other_object_id and v.other_object_id != v.object_id)
            # For a target the map cannot hold, a PASS at a context object (the lot) is evidence
            # for the object it names (the vehicle), and only a little for the lot itself.
            w_self = w * (0.3 if absent and named_other and v.outcome is Outcome.PASS else 1.0)
            note(v.object_id, f"{v.outcome.value}: {q}", _SIGN[v.outcome] * w_self, src)
            if v.other_object_id and v.other_object_id != v.object_id:
                credit = w * (1.0 if v.outcome is Outcome.PASS else 0.6)
                note(v.other_object_id, f"satisfies {v.request_id} per the Examiner", credit,
                     src + ":other")
        self._runtime_evidence(record, sws, note)
        # Re-rank: initial score (without evidence) + the evidence now held.
        old_ev: dict[str, float] = {}
        for n in record.evidence:
            old_ev[n.object_id] = old_ev.get(n.object_id, 0.0) + n.weight
        new_ev: dict[str, float] = {}
        for n in notes:
            new_ev[n.object_id] = new_ev.get(n.object_id, 0.0) + n.weight
        scored: dict[str, Candidate] = {}
        for c in record.candidates:
            base = c.score - old_ev.get(c.object_id, 0.0)
            scored[c.object_id] = c.model_copy(
                update={"score": round(base + new_ev.get(c.object_id, 0.0), 4)})
        for oid, w in new_ev.items():
            if oid not in scored and w > 0:
                o = sws.get(oid)
                scored[oid] = Candidate(object_id=oid, score=round(w, 4),
                                        justification=f"added from evidence: {o.label()}")
        def is_target(oid: str) -> bool:
            return bool(absent and target_cls and sws.get(oid).is_a(target_cls))

        # Once an object of an absent target's class has support, it leads the context objects.
        # Equal scores keep the order they held: a candidate's score is capped at 1, so two full
        # matches read alike while the order still holds what ranked one first (the ordinal
        # "the western one of the pair", a superlative); the id would undo it.
        held = {c.object_id: k for k, c in enumerate(record.candidates)}
        ranked = tuple(sorted(scored.values(), key=lambda c: (
            -(is_target(c.object_id) and c.score > 0), -c.score,
            held.get(c.object_id, len(held)), c.object_id)))
        return record.model_copy(update={"candidates": ranked, "evidence": tuple(notes)})

    def _runtime_evidence(self, record: ReasonerRecord, sws: StructuredWorldState, note) -> None:
        """Verdict-free evidence: runtime nodes perception added that match the Reasoner's own
        concepts, in or at one of its candidates (or context objects). A node of another class
        than the target ("the parking area with the beige SUV") is evidence for the place."""
        specs = sought_specs(record.interpretation.concepts)
        if not specs:
            return
        ids = dict.fromkeys([*record.context_ids, *(c.object_id for c in record.candidates)])
        places = [sws.get(i) for i in ids if sws.exists(i)]  # ordered: same text every process
        for node in sws.runtime_objects():
            spec = matching_spec(node, specs)
            if spec is None:
                continue
            at = [p for p in places if p.id != node.id and area_geometry(
                p.cls, p.subtype, p.footprint).distance(node.footprint) <= RUNTIME_AT_M]
            if not at:
                continue
            conf = node.evidence.confidence
            target_cls = record.interpretation.target_class
            if record.interpretation.in_prior and target_cls and not node.is_a(target_cls):
                note(at[0].id, f"perception found a {spec.canonical} in it ({node.id})",
                     W_RUNTIME * conf, f"runtime:{node.id}")
            else:
                note(node.id, f"perception found a {spec.canonical} at {at[0].label()}",
                     W_RUNTIME * conf, f"runtime:{node.id}")


def sought_specs(concepts: Sequence[str]) -> list[lexicon.ConceptSpec]:
    """The most specific presence concepts a record looks for ("yellow suv", not "suv"): a runtime
    node is evidence only when it has every feature asked."""
    specs = [s for s in (lexicon.parse_concept(c) for c in concepts)
             if s is not None and s.kind in ("vehicle", "pool", "tree", "court")]
    if not specs:
        return []
    best = max(specs, key=lambda s: (s.colour is not None, s.subtype is not None))
    return [s for s in specs if (s.colour is not None, s.subtype is not None)
            == (best.colour is not None, best.subtype is not None)]


def matching_spec(node: WorldObject,
                  specs: Sequence[lexicon.ConceptSpec]) -> lexicon.ConceptSpec | None:
    """The first spec a runtime node satisfies (class, type, colour per the lexicon)."""
    colour = node.attributes.get("colour")
    return next((s for s in specs if node.cls == s.cls and (
        s.subtype is None or node.subtype in (None, s.subtype))
        and s.accepts_colour(str(colour) if colour else None)), None)
