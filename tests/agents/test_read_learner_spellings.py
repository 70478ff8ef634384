"""Spellings of learners and fast typists (issue 11): a street word slipped or shortened as
other languages do at the end of a name ("Mill Stret", "NE 3rd Av"), kept as written but read
as a road; a graded adjective without its doubled consonant ("the bigest", "biger"). Invented
sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "name"), [
    ("the blue van parked on Harbour Stret near the bakery", "Harbour Stret"),
    ("the blue van parked on Harbour Avenu near the bakery", "Harbour Avenu"),
    ("the blue van parked on NE 3rd Av near the bakery", "NE 3rd Av"),
])
def test_a_slipped_street_word_ends_a_road_name(text: str, name: str) -> None:
    anchors = anchors_of(text)
    assert (name, "along", "road") in anchors, anchors


def test_a_corner_with_a_shortened_avenue_keeps_both_roads() -> None:
    p = parse_instruction("the grey office on the corner of NE 3rd Av and Pine street")
    a = p.anchors[0]
    assert (a.phrase, a.relation, a.second and a.second.phrase) == (
        "NE 3rd Av", "at_corner_of", "Pine street"), p.anchors


@pytest.mark.parametrize(("text", "kind"), [
    ("the bigest house on Elm Road", "largest"),
    ("the shed near the pub, the biger one", "largest"),
])
def test_an_undoubled_superlative_is_read(text: str, kind: str) -> None:
    p = parse_instruction(text)
    assert (p.superlative[0] if p.superlative else None) == kind, p.superlative


def test_its_before_the_is_it_is() -> None:
    p = parse_instruction("The hut near the pond, its the red one with a flat roof")
    assert p.attributes.get("colour") == "red", p.attributes
