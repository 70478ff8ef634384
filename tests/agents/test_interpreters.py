"""`agents.interpreter`: the heuristic Reasoner takes its reading from the rule grammar or from
the llm backend's Interpret step, by configuration only."""

from __future__ import annotations

import pytest

from worlds_flow.agents.base import AgentsConfig, make_agents
from worlds_flow.agents.interpreters import (
    HeuristicInterpreter,
    LLMInterpreter,
    interpretation_from_llm,
)
from worlds_flow.errors import ConfigError


def test_default_reader_is_the_rule_grammar(sws) -> None:
    agents = make_agents(AgentsConfig())
    assert isinstance(agents.reasoner.interpreter, HeuristicInterpreter)
    rec = agents.reasoner.plan("the red car next to Hotel Alpha", sws, reasoner_id="r0", seed=0)
    assert rec.interpretation.target_class == "vehicle"


def test_llm_reader_feeds_the_heuristic_reasoner(sws) -> None:
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from .scripted import ScriptedChatModel, final

    reply = {"target": "the parking lot", "target_class": "parking",
             "anchors": [{"phrase": "Hotel Alpha", "relation": "next_to"}], "in_prior": True}
    model = ScriptedChatModel(steps=[final(reply)])
    cfg = AgentsConfig(interpreter="llm", model="scripted")
    agents = make_agents(cfg.model_copy(update={"interpreter": "heuristic"}))
    agents.reasoner.interpreter = LLMInterpreter(cfg, usage=agents.usage, chat_model_obj=model)
    # the words say "car"; the scripted reader says parking: the reading comes from the reader
    rec = agents.reasoner.plan("the red car next to Hotel Alpha", sws, reasoner_id="r0", seed=0)
    assert rec.interpretation.target_class == "parking"
    a = rec.interpretation.anchors[0]
    assert a.phrase == "Hotel Alpha" and a.relation == "next_to"
    assert rec.candidates and all(sws.get(c.object_id).is_a("parking") for c in rec.candidates)
    assert len(model.seen) == 1  # one Interpret turn, grounding stays with the rules
    assert agents.usage.as_dict()  # the model's turn is accounted in the run's usage


def test_llm_reader_needs_a_model() -> None:
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    with pytest.raises(ConfigError, match="model"):
        make_agents(AgentsConfig(interpreter="llm"))


def test_llm_anchor_phrases_get_name_and_class() -> None:
    class Out:
        target, target_class, target_subtype = "car", "vehicle", None
        attributes: dict = {}
        readings: list = []
        concepts: list = []
        in_prior = False

        class A:
            def __init__(self, p: str, r: str | None) -> None:
                self.phrase, self.relation, self.within_m = p, r, None

        anchors = [A("the Old Mill", "behind"), A("a parking lot", None), A(" ", "near")]

    it = interpretation_from_llm(Out())
    assert [(a.phrase, a.named, a.cls, a.relation) for a in it.anchors] == [
        ("Old Mill", True, "building", "behind"),  # a name ending in "Mill": a mill building
        ("parking lot", False, "parking", "near")]


def test_bench_scores_an_llm_reader_against_gold() -> None:
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from worlds_flow.bench import interpret as bi

    from .scripted import ScriptedChatModel, final

    reply = {"target": "car", "target_class": "vehicle", "attributes": {"colour": "red"},
             "anchors": [{"phrase": "Elm Road", "relation": "along"}], "in_prior": False}
    model = ScriptedChatModel(steps=[final(reply), final(reply)])
    read = bi.llm_reader(AgentsConfig(interpreter="llm", model="scripted"), "probe",
                         chat_model_obj=model)
    gold = {"index": 0, "target": {"class": "vehicle"}, "attributes": {"colour": "red"},
            "anchors": [{"phrase": "Elm Road", "named": True, "class": "road",
                         "relation": "along"}], "superlative": None, "ordinals": []}
    scores, crashes = bi.score_reader(read, ["A red car on Elm Road"], [gold])
    assert crashes == 0 and scores[0].whole, scores[0].errors


def test_llm_reader_returns_a_stated_reach_and_a_size_against_a_named_object(sws) -> None:
    """The reply schema carries what the rule grammar reads (`Anchor.within_m`, the
    ``area_against`` attribute), so a model can say it and grounding receives it."""
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from worlds_flow.agents.llm_loop import inline_schema
    from worlds_flow.agents.llm_schemas import InterpretOut

    from .scripted import ScriptedChatModel, final

    bounded = inline_schema(InterpretOut, bounded=True)  # json mode's grammar
    assert {"area", "area_against"} <= set(bounded["properties"]["attributes"]["properties"])
    assert "within_m" in bounded["properties"]["anchors"]["items"]["properties"]
    reply = {"target": "the parking lot", "target_class": "parking",
             "attributes": {"area_against": "1..1.3 x Hotel Alpha"},
             "anchors": [{"phrase": "Hotel Alpha", "relation": "near", "within_m": 30}],
             "in_prior": True}
    model = ScriptedChatModel(steps=[final(reply)])
    cfg = AgentsConfig(interpreter="llm", model="scripted")
    reader = LLMInterpreter(cfg, chat_model_obj=model)
    interp, parse = reader.interpret("a lot a bit larger than Hotel Alpha, within about 30 m of "
                                     "it", sws, reasoner_id="r0", seed=0)
    assert interp.anchors[0].within_m == 30.0 and parse.anchors[0].within_m == 30.0
    assert interp.attributes["area_against"] == "1..1.3 x Hotel Alpha"
    assert "`within_m`" in model.seen[0][-1].content  # the prompt names the field


def test_llm_reader_sizes_not_in_the_records_form_are_sent_back_then_dropped(sws) -> None:
    """A stated size grounding could not read ("bigger than X", no "LO..HI") goes back to the
    model as an error; after the bounded repairs the rest of the reading is kept without it."""
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from pydantic import ValidationError

    from worlds_flow.agents.llm_schemas import InterpretOut

    from .scripted import ScriptedChatModel, final

    bad = {"target": "the parking lot", "target_class": "parking",
           "attributes": {"colour": "grey", "area_against": "bigger than Hotel Alpha",
                          "area": "700"},
           "anchors": [{"phrase": "Hotel Alpha", "relation": "near"}], "in_prior": True}
    model = ScriptedChatModel(steps=[final(bad), final(bad)])
    cfg = AgentsConfig(interpreter="llm", model="scripted", max_invalid_replies=1)
    reader = LLMInterpreter(cfg, chat_model_obj=model)
    interp, _parse = reader.interpret("a grey lot bigger than Hotel Alpha", sws,
                                      reasoner_id="r0", seed=0)
    assert interp.attributes == {"colour": "grey"} and interp.anchors[0].phrase == "Hotel Alpha"
    repair = str(model.seen[1][-1].content)
    assert "attributes.area: '700' is not" in repair
    assert "attributes.area_against: 'bigger than Hotel Alpha' is not" in repair
    for reach in (-5, 0, float("inf")):  # a reach is a distance, metres > 0
        with pytest.raises(ValidationError, match="within_m"):
            InterpretOut.model_validate({"target": "x",
                                         "anchors": [{"phrase": "A", "within_m": reach}]})


def test_llm_reply_grammar_carries_the_map_tags_and_region_the_rule_grammar_reads() -> None:
    """A stated access or surface ("a private car park with asphalt surface") and a region of the
    area ("up in the north-west") are attributes grounding checks (`records.ATTRIBUTE_KEYS`):
    json mode's grammar gives a model those keys, and the prompt names every key it gives.
    Before: the grammar's fixed keys left them out, so a model under it could not say them."""
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from worlds_flow.prompts import load_prompt

    from worlds_flow.agents.llm_loop import inline_schema
    from worlds_flow.agents.llm_schemas import InterpretOut
    from worlds_flow.records import ATTRIBUTE_KEYS

    keys = set(inline_schema(InterpretOut, bounded=True)["properties"]["attributes"]["properties"])
    assert {"access", "surface", "region"} <= keys
    assert keys <= set(ATTRIBUTE_KEYS)
    text = load_prompt("reasoner_interpret").text
    assert all(k in text for k in keys), sorted(k for k in keys if k not in text)


def test_llm_reader_can_state_storeys_and_a_street_number_grounding_checks(sws) -> None:
    """Grounding checks a stated storey count against building:levels and a street number against
    addr:housenumber (`grounding.facts`), so json mode's grammar gives a model ``levels`` and
    ``address`` and the prompt says their form; a value not in digits ("number 9", "six") is sent
    back and then dropped, since it would match no object. Before: the grammar's fixed keys left
    both out, so a model under it could never say "an 18-storey block" or "number 9 on X"."""
    pytest.importorskip("langchain_core", reason="the llm extra is not installed")
    from worlds_flow.prompts import load_prompt

    from worlds_flow.agents.llm_loop import inline_schema
    from worlds_flow.agents.llm_schemas import InterpretOut, prune_interpret

    from .scripted import ScriptedChatModel, final

    keys = set(inline_schema(InterpretOut, bounded=True)["properties"]["attributes"]["properties"])
    assert {"levels", "address"} <= keys
    text = load_prompt("reasoner_interpret").text
    assert '-> "18"' in text and '-> "9"' in text  # the form each takes, by example
    reply = {"target": "the block", "target_class": "building",
             "attributes": {"levels": "18", "address": "12a"},
             "anchors": [{"phrase": "Baker Street", "relation": "along"}], "in_prior": True}
    reader = LLMInterpreter(AgentsConfig(interpreter="llm", model="scripted"),
                            chat_model_obj=ScriptedChatModel(steps=[final(reply)]))
    interp, _parse = reader.interpret("the 18-storey block at number 12a Baker Street", sws,
                                      reasoner_id="r0", seed=0)
    assert interp.attributes["levels"] == "18" and interp.attributes["address"] == "12a"
    bad = InterpretOut.model_validate({"target": "x", "attributes": {
        "levels": "six", "address": "number 9", "colour": "grey"}})
    pruned, why = prune_interpret(bad)
    assert pruned.attributes == {"colour": "grey"}
    assert any("attributes.levels: 'six'" in w for w in why)
    assert any("attributes.address: 'number 9'" in w for w in why)
