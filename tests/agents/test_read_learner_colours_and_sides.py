"""English as a second language (issue 11, held-out set 33): a colour said with the noun
"colour" ("Van with colour dark blue", "the colour is red and white") is the colour of the thing
described, two colours of one body kept as a pair. Invented sentences, one failure class per
test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "colour"), [
    ("Van with colour dark blue is standing next to the bakery Orlandi", "dark blue"),
    ("Car with the colour light grey is parked behind from the library", "light gray"),
    ("Lorry with colour red and white is standing near of the depot", "red and white"),
    ("There is a small van which is parked behind of the chapel, the colour is red and white",
     "red and white"),
    ("A car parked in the front of the pharmacy, colour is silver", "silver"),
])
def test_a_colour_said_with_the_noun_colour_is_the_targets(text: str, colour: str) -> None:
    """Before: "with colour X" gave no colour; "the colour is A and B" gave A only."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == colour, p.attributes


def test_a_colour_of_a_part_stays_the_parts() -> None:
    """"with colour of the walls": no colour word follows, nothing is read."""
    p = parse_instruction("The house with colour of the walls like the church, near the school")
    assert "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize(("text", "anchors"), [
    ("House of 2 floors, on left from it is small playground and on right from it is the Tolsey "
     "pub", {"small playground": "right_of", "Tolsey pub": "left_of"}),
    ("Van is standing behind from the Orvell bakery", {"Orvell bakery": "behind"}),
    ("Bungalow with grey roof, behind from it is big playground, at the end of Orme Lane",
     {"big playground": "in_front_of", "Orme Lane": "at_end_of"}),
])
def test_a_side_said_in_a_learners_order_is_that_side(text: str,
                                                      anchors: dict[str, str]) -> None:
    """Before: "on left from it is X" placed X nowhere (X is to the target's left: the target
    is right of X); "behind from X" read near X."""
    got = {a.phrase: a.relation for a in parse_instruction(text).anchors}
    assert got == anchors, got


@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("Van is standing in front of bakery Morandi on the street Velsk",
     "Morandi", "shop"),
    ("Car is parked behind from supermarket Halvik, next to the bins", "Halvik", "shop"),
    ("The bus is waiting outside library Drennick", "Drennick", "amenity"),
    ("Basketball court behind from swimming pool Osterlind", "Osterlind", "swimming_pool"),
])
def test_a_kind_before_its_name_with_the_article_dropped_is_one_place(text: str, phrase: str,
                                                                      cls: str) -> None:
    """Before: "bakery Morandi" with no article read as two anchors, "bakery" and "Morandi"."""
    got = [(a.phrase, a.head_class) for a in parse_instruction(text).anchors]
    assert got[0] == (phrase, cls), got
    assert not any(p.lower() in ("bakery", "supermarket", "library") for p, _c in got), got


def test_more_near_of_one_of_two_is_the_closest() -> None:
    """Before: "this one is more near of the river" (of two courts) gave no superlative."""
    p = parse_instruction("Football pitch behind the school, there are two pitches and this one is "
                          "more near of the canal")
    assert p.superlative is not None and p.superlative[0] == "closest_to", p.superlative


@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("The blue van outside Mirtoft post office, near the bank", "Mirtoft post office", "amenity"),
    ("The grey car parked near Orbey post office on Tull Street", "Orbey post office",
     "amenity"),
])
def test_a_lower_case_compound_after_a_name_is_its_head(text: str, phrase: str, cls: str) -> None:
    """Before: the name was cut inside the compound ("Mirtoft post"), its class lost."""
    got = [(a.phrase, a.head_class) for a in parse_instruction(text).anchors]
    assert got[0] == (phrase, cls), got


def test_the_closer_of_the_two_keeps_its_of() -> None:
    """"the closer of the two to X" is English: its "of" names the group picked from."""
    p = parse_instruction("Two benches by the pond; go to the one between the oak and the yew, "
                          "the closer of the two to the oak")
    assert p.superlative is not None and p.superlative[0] == "closest_to", p.superlative
