"""A note-taker's short forms of plain words read as the words ("opp", "nr", "cts", "pk", "wht"):
the relation, the class and the colour they stand for are found, and the phrase keeps its
spelling (heldout31's K2 register; invented sentences)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "phrase", "relation"), [
    ("2 storey house opp Quarrendon Green, red door", "Quarrendon Green", "across_from"),
    ("blue hatchback parked opp. the bakery on Sallow Rd", "bakery", "across_from"),
    ("the bench nr Pellam Lodge", "Pellam Lodge", "near"),
    ("small shed btwn the two greenhouses bhd Corrow Farm", "Corrow Farm", "behind"),
])
def test_short_prepositions(text: str, phrase: str, relation: str) -> None:
    assert (phrase, relation) in [(p, r) for p, r, _c in anchors_of(text)], anchors_of(text)


@pytest.mark.parametrize(("text", "cls"), [
    ("the car pk behind Tarrow Mill", "parking"),
    ("small hse at the end of Brindle Way", "building"),
])
def test_short_nouns_give_the_target_class(text: str, cls: str) -> None:
    assert parse_instruction(text).target_class == cls


def test_a_short_noun_is_a_generic_anchor_kept_as_written() -> None:
    got = anchors_of("a bench nr the basketball cts at Ellery Fields")
    assert ("basketball cts", "near", "pitch") in got, got


@pytest.mark.parametrize(("text", "colour"), [
    ("blk estate car behind Tansley Forge", "black"),
    ("slvr van, 2nd from the end, by Merrow Hall", "silver"),
    ("dk blue pickup in the yard of Ortley Sawmill", "dark blue"),
])
def test_short_colours(text: str, colour: str) -> None:
    assert parse_instruction(text).attributes.get("colour") == colour, \
        parse_instruction(text).attributes
