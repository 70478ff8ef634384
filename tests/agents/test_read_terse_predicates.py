"""Terse predicates of the target (issue 11, held-out set 7): a comparison written with
"most"/"more" ("the most tall", "more big"), the roof stated in a note without an article
("Roof is flat.", "House top is flat" - from above a building's top is its roof), and "colour is
white" with no article. Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction
from worlds_flow.agents.reading.tokens import normalise


def test_most_and_more_before_a_short_adjective_compare() -> None:
    assert normalise("the most tall tower, more big, the most beautiful") == \
        "the tallest tower, bigger, the most beautiful"
    p = parse_instruction("We want the most small pond of the four, east of the church.")
    assert p.superlative == ("smallest", None), p.superlative


def test_a_roof_stated_in_a_terse_note() -> None:
    p = parse_instruction("The shop by the station. Roof is flat, colour is grey.")
    assert (p.attributes.get("roof_shape"), p.attributes.get("colour")) == ("flat", "gray"), \
        p.attributes
    p = parse_instruction("The warehouse near the canal. Warehouse top is gabled.")
    assert p.attributes.get("roof_shape") == "gable", p.attributes
    # Guard: "on top of" places; it states no roof
    p = parse_instruction("The tower on top of the hill, next to the mast.")
    assert "roof_shape" not in p.attributes, p.attributes
