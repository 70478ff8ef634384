"""A note-taker's short forms of plain words read as the words ("opp", "nr", "cts", "pk", "wht"):
the relation, the class and the colour they stand for are found, and the phrase keeps its
spelling (heldout31's K2 register; invented sentences)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction
from worlds_flow.agents.reading.short_forms import spelt_out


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


@pytest.mark.parametrize(("text", "levels", "anchor"), [
    ("The square block round a courtyard (i.e. the old dairy; flat roof, 3 storeys) on the "
     "west side of Marrow Common", "3", ("Marrow Common", "west_of")),
    ("Long shed, e.g. the one w/ 2 storeys, behind Pelton Mill", "2", ("Pelton Mill", "behind")),
])
def test_a_latin_short_form_ends_no_sentence(text: str, levels: str,
                                              anchor: tuple[str, str]) -> None:
    """"i.e." / "e.g." restate or exemplify the target: their periods end no sentence, so what
    the restatement and the rest of the sentence say stays the target's."""
    p = parse_instruction(text)
    assert p.target_class == "building" and p.attributes.get("levels") == levels, p.attributes
    assert anchor in [(a.phrase, a.relation) for a in p.anchors], anchors_of(text)


def test_ampersand_between_two_streets_names_both() -> None:
    """"the corner of A Ave & B Rd": "&" after a street's suffix before another street joins
    two names, as "and" does (a pub's "Rose & Crown" stays one name)."""
    got = flat_anchors("Thatched cottage at the corner of Pellow Ave & Drisk Rd")
    assert ("Pellow Ave", "at_corner_of") in got and ("Drisk Rd", "at_corner_of") in got, got
    pub = flat_anchors("the red van outside the Rose & Crown")
    assert any(p == "Rose & Crown" for p, _r in pub), pub


@pytest.mark.parametrize(("text", "out"), [
    ("2 grey cars & a red van", "2 grey cars and a red van"),
    ("the m & s car park", "the m & s car park"),  # single letters: a name's
    ("the Rose & Crown", "the Rose & Crown"),
])
def test_ampersand_between_lower_case_words_is_and(text: str, out: str) -> None:
    """"&" between lower-case words is "and", no word of the next noun phrase."""
    assert spelt_out(text) == out
