"""Names written with an abbreviation inside them, as German-speaking writers shorten them (issue
11, munich-unseen-v8): a saint's or title's short form joined to the name by a hyphen
("St.-Georgs-Kirche", "Dr.-Weber-Haus") and a street or square whose generic part is shortened in
the word ("Blumenstr.", "Ostermaier-Pl."). The abbreviation's period ends no sentence: the name is
read whole, and what follows it stays with the target. Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "name"), [
    ("the St.-Georgs-Kirche in Giesing, right next to the old school",
     "place_of_worship", "St-Georgs-Kirche"),
    ("The Hl.-Kreuz-Kirche beside the market hall", "place_of_worship", "Hl-Kreuz-Kirche"),
])
def test_a_short_form_hyphened_to_a_name_is_part_of_it(text: str, cls: str, name: str) -> None:
    i, _p = interpret(text)
    assert (i.target_class, i.target_name) == (cls, name), i
    assert len(i.anchors) >= 2, i.anchors  # the place and the neighbour after the name are read


@pytest.mark.parametrize(("text", "street", "other"), [
    ("the small garden on the Blumenstr. side of the bridge, next to the school",
     "Blumenstraße", "school"),
    ("The kiosk on Ostermaier-Pl. beside the fountain", "Ostermaier-Platz", "fountain"),
    ("the cafe on the corner of Hubertuspl. and the market", "Hubertusplatz", "market"),
])
def test_a_shortened_street_word_in_a_name_is_read_in_full(text: str, street: str,
                                                          other: str) -> None:
    anchors = flat_anchors(text)
    phrases = [ph for ph, _rel in anchors]
    assert street in phrases, anchors
    assert any(other in ph for ph in phrases), anchors  # the sentence goes on past the period


def test_a_sentence_still_ends_after_a_shortened_street_at_its_end() -> None:
    i, _p = interpret("The bakery on Lindenstr. It has a red awning.")
    assert i.target_class == "shop" or i.target == "bakery", i
    assert [a.phrase for a in i.anchors] == ["Lindenstraße"], i.anchors


@pytest.mark.parametrize(("text", "street"), [
    ("the only building with a Lindenstraße address", "Lindenstraße"),
    ("the house with a Rosenallee frontage, four storeys", "Rosenallee"),
    ("the only seven-storey block with a Bergmann-Str. address", "Bergmann-Straße"),
])
def test_a_noun_after_a_street_named_by_its_suffix_is_no_part_of_the_name(
        text: str, street: str) -> None:
    # as after "Elm Street" ("an Elm Street address"): the street's name ends at its street word
    assert street in [ph for ph, _rel in flat_anchors(text)], flat_anchors(text)
