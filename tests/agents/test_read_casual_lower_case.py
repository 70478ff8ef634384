"""Casual writing that blind set 13 found misread (issue 11), as classes on invented sentences:
a text written wholly in lower case names its shops without capitals ("next to the lidl") and
its streets with words that are also common words ("on pemberton walk"); an apostrophe-less
"its big and there is ..." predicates of the target before a new clause; a bare "across the
road" crosses the road, it does not stand across from it."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import interpret


def _attrs(text: str) -> dict[str, str]:
    return dict(interpret(text, seed=0)[0].attributes)


@pytest.mark.parametrize(("text", "expected"), [
    ("the van parked behind the lidl on pemberton walk",
     [("lidl", "behind"), ("pemberton walk", "along")]),
    ("a blue car next to the greggs", [("greggs", "next_to")]),
    ("the bench on brantley way", [("brantley way", "along")]),
])
def test_a_lower_case_text_names_shops_and_common_word_streets(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


@pytest.mark.parametrize("text", [
    "The van parked behind the bollards",  # capitals used: a lower-case word is no name
    "the shed all the way down the garden",  # "the way" after a known word is no street
    "Its the church on Elm Road. the church is the white one with the pillars.",  # capitals
    "the mast on the hill, north of the farm",  # a lone street word is generic ("the hill")
])
def test_capitals_and_known_words_still_tell_names_apart(text: str) -> None:
    assert all(p not in ("bollards", "way", "all the way", "pillars", "hill")
               for p, _r in flat_anchors(text)), \
        flat_anchors(text)


@pytest.mark.parametrize(("text", "key", "value"), [
    ("the hut near the pond, its small and has a red door", "size", "small"),
    ("the car park by the station, its really big and there is a kiosk at the gate", "size",
     "large"),
])
def test_its_adjective_and_a_new_clause_is_said_of_the_target(
        text: str, key: str, value: str) -> None:
    assert _attrs(text).get(key) == value, _attrs(text)


@pytest.mark.parametrize(("text", "expected"), [
    # Seen from a part of X, the target across the street stands across from X (heldout13 #20's
    # gold: 'Standing at the main entrance of the Thistle Hotel, ... the car park across the road').
    ("From the gate of the Bellmont Library, it is the bakery across the street.",
     [("Bellmont Library", "across_from")]),
    ("a grey van across the road, next to the Rose Inn.", [("Rose Inn", "next_to")]),
])
def test_a_bare_across_the_road_makes_no_road_anchor(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_across_the_road_from_a_place_keeps_the_place() -> None:
    assert flat_anchors("the house across the road from the Holm Chapel") == [
        ("Holm Chapel", "across_from")]
