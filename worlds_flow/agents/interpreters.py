"""Which reader plays Interpret for the heuristic Reasoner: `agents.interpreter: heuristic | llm`.

The heuristic Reasoner grounds, asks and updates with rules; its reading of the instruction can
come from the rule grammar (`heuristic_interpret`, the default, offline) or from the llm backend's
Interpret step (its `reasoner_interpret` prompt, one schema-checked turn, no tools), so a better
reader is a config change, not a code change. Either way grounding receives the same records: the
`Interpretation` and the `Parse` rebuilt from it (`parse_from_interpretation`).
"""

from __future__ import annotations

import re
from typing import TYPE_CHECKING, Any, Protocol

from worlds_flow.agents.heuristic_interpret import Parse, interpret, parse_from_interpretation
from worlds_flow.agents.reading.words import object_word
from worlds_flow.records import Anchor, Interpretation

if TYPE_CHECKING:
    from worlds_flow.agents.base import AgentsConfig
    from worlds_flow.sws.state import StructuredWorldState


class Interpreter(Protocol):
    name: str

    def interpret(self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str,
                  seed: int) -> tuple[Interpretation, Parse]: ...


class HeuristicInterpreter:
    """The rule grammar (offline, deterministic for a seed)."""

    name = "heuristic"

    def interpret(self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str,
                  seed: int) -> tuple[Interpretation, Parse]:
        return interpret(instruction, seed=seed)


def _anchor_from_phrase(phrase: str, relation: str | None,
                        within_m: float | None = None) -> Anchor:
    """An llm anchor phrase with the fields grounding uses: a capitalised word after the article
    makes it a name; its last object noun gives its class."""
    body = re.sub(r"^(?:the|a|an)\s+", "", phrase.strip(), flags=re.I)
    named = bool(re.search(r"\b[A-Z\d]", body))
    cls = None
    for w in reversed(re.findall(r"[\w']+", body.lower())):
        ow = object_word(w)
        if ow is not None:
            cls = ow[0]
            break
    return Anchor(phrase=body or phrase, relation=relation or "near", named=named, cls=cls,
                  within_m=within_m)


def interpretation_from_llm(out: Any) -> Interpretation:
    """The llm backend's Interpret reply (its InterpretOut schema, or an Interpretation)."""
    if isinstance(out, Interpretation):
        return out
    return Interpretation(
        target=out.target or "?", target_class=out.target_class,
        target_subtype=out.target_subtype, attributes=dict(out.attributes),
        anchors=tuple(_anchor_from_phrase(a.phrase, a.relation, a.within_m)
                      for a in out.anchors if a.phrase.strip()),
        readings=tuple(out.readings), concepts=tuple(out.concepts), in_prior=out.in_prior)


class LLMInterpreter:
    """The llm backend's Interpret step, called as that backend calls it."""

    name = "llm"

    def __init__(self, cfg: AgentsConfig, *, usage: Any = None, chat_model_obj: Any = None
                 ) -> None:
        from worlds_flow.agents.llm import make_llm_agents

        backend = make_llm_agents(cfg.model_copy(update={"backend": "llm"}),
                                  chat_model_obj=chat_model_obj)
        reasoner = backend.reasoner
        self.reasoner = getattr(reasoner, "primary", reasoner)  # past a heuristic fallback
        if usage is not None:  # the model's calls count in the run's usage, role "reasoner"
            self.reasoner.usage = usage
            if getattr(self.reasoner, "session", None) is not None:
                self.reasoner.session.usage = usage

    def interpret(self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str,
                  seed: int) -> tuple[Interpretation, Parse]:
        r = self.reasoner
        if hasattr(r, "interpret"):  # a public step, when the llm backend offers one
            out = r.interpret(instruction, sws, reasoner_id=reasoner_id, seed=seed)
        else:
            from worlds_flow.agents.llm_roles import _CLASSES, _RELATIONS
            from worlds_flow.agents.llm_schemas import CLASSES, InterpretOut, prune_interpret

            def valid_class(o: Any) -> str | None:
                if o.target_class not in CLASSES:
                    return f"target_class {o.target_class!r} is not a class of the graph; use " \
                           f"one of: {_CLASSES}"
                return None

            msgs = r._msgs(r.prompts["reasoner_interpret"].render(
                reasoner_id=reasoner_id, classes=_CLASSES, relations=_RELATIONS,
                instruction=instruction))
            out = r._loop(msgs, sws=sws, tools=(), schema=InterpretOut, role="reasoner",
                          stage="interpret", max_turns=1, bind=r._seed_bind(seed),
                          prune=prune_interpret, essential=valid_class, agent=reasoner_id)
        interp = interpretation_from_llm(out)
        return interp, parse_from_interpretation(interp)


def make_interpreter(cfg: AgentsConfig, usage: Any = None) -> Interpreter:
    if cfg.interpreter == "llm":
        return LLMInterpreter(cfg, usage=usage)
    return HeuristicInterpreter()
