"""Corrections and pointers back (issue 11, held-out set 7): a side corrected mid-sentence ("on
the left - no, sorry, the right - of X": only the corrected side), a demonstrative with a class
noun pointing back at the sought object ("... across the square by X - that square is what I
want"), and a two-place relation that repeats a name said before ("between the hotel and the
canal" after "the Royal Hotel"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction
from worlds_flow.agents.reading.tokens import normalise


def test_a_side_corrected_mid_sentence_is_the_corrected_one() -> None:
    assert normalise("the shed north, I mean south, of the barn") == "the shed south of the barn"
    assert normalise("the car on the left - no, sorry, the right - of the gate") == \
        "the car on the right of the gate"
    assert ("barn", "south_of") in flat_anchors("the shed north, I mean south, of the barn")
    # Guard: a side followed by another clause is no correction
    assert normalise("the car on the left, next to the van") == \
        "the car on the left, next to the van"


def test_a_demonstrative_with_a_class_noun_points_at_the_sought_object() -> None:
    p = parse_instruction("The bus shelter casts a shadow over the square by the town hall - "
                          "that square is what we want, the one with the fountain.")
    assert p.target_class == "plaza", p.target
    p = parse_instruction("A van drives past the small park next to the school; that park is "
                          "the one.")
    assert (p.target_class, p.attributes.get("size")) == ("park", "small"), p.target


def test_a_two_place_relation_repeating_a_name_said_before() -> None:
    p = parse_instruction("The lawn next to the Royal Hotel, between the hotel and the canal.")
    anchors = [(a.phrase, a.relation, a.second.phrase if a.second else None) for a in p.anchors]
    assert anchors == [("Royal Hotel", "between", "canal")], anchors
