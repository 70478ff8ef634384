"""Failure classes of the blind held-out set 27 (issue 11): a colour set after the noun phrase
with a comma ("..., dark blue", "..., white with a blue stripe"), a roof colour with its covering
between ("a green felt roof"); a car body word that names other things too ("Silver estate in the
car park of X"). Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "colour", "anchor"), [
    ("In the row along Pell Street its the second van from the corner with Dunmore Lane, dark red",
     "dark red", "Dunmore Lane"),
    ("On the drive of the bungalow on Eske Road its the small car, dark green", "dark green",
     "Eske Road"),
])
def test_a_main_clause_opening_at_its_after_a_locating_opener(text: str, colour: str,
                                                              anchor: str) -> None:
    """Before: the opener ran to the comma before the trailing colour, so no target was read."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") == colour, p.attributes
    assert anchor in [a.phrase for a in p.anchors], p.anchors


@pytest.mark.parametrize(("text", "colour"), [
    ("The van parked outside the chemist on Eske Road, white with a red stripe", "white"),
    ("Car by the bus stop on Mill Hill, silver with black wheels", "silver"),
])
def test_a_trailing_colour_before_with_is_the_whole(text: str, colour: str) -> None:
    """Before: the fragment "white with a red stripe" ends in a noun, so its colour was lost."""
    p = parse_instruction(text)
    assert p.attributes.get("colour") == colour, p.attributes


def test_a_roof_colour_with_its_felt_between() -> None:
    """Before: "felt" between the colour and "roof" lost the roof's colour."""
    p = parse_instruction("The hut behind the pond on Eske Road, it has a red felt roof")
    assert p.attributes.get("roof_colour") == "red", p.attributes
    assert "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize("text", [
    "Dark green estate in the car park of the Swan on Pell Street",
    "my estate outside the chemist on Eske Road",
])
def test_a_body_word_after_a_colour_or_an_owner_is_a_car(text: str) -> None:
    """Before: "estate" was no object noun, so the car park was read as the target."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target


def test_an_estate_without_a_colour_stays_land() -> None:
    """Guard: "the housing estate" is a place, not a car."""
    p = parse_instruction("the shop on the housing estate by the Swan")
    assert p.target_class == "shop", p.target
