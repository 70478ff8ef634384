"""Word orders of English written as a second language and of children (issue 11, held-out set
7): a class noun before its name ("the supermarket Aldi", "in the street Calle Luna", "my school
St Mary's"), adjectives after the noun ("the van blue, big, ..."), and a surface's colour after
its material ("with roof of tiles green"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_class_noun_before_a_name_is_that_name() -> None:
    anchors = anchors_of("the grey car in the parking of the supermarket Aldi, near the exit")
    assert ("Aldi", "in_parking_of", "shop") in anchors, anchors
    assert all(p != "supermarket" for p, _r, _c in anchors), anchors
    anchors = anchors_of("a house in the street Calle Luna, beside the bakery")
    assert ("Calle Luna", "along", "road") in anchors, anchors
    anchors = anchors_of("the pitch behind my school St Mary's and the goals are white")
    assert anchors == [("St Mary's", "behind", "school")], anchors


def test_adjectives_after_the_noun_are_the_targets() -> None:
    p = parse_instruction("I look for the van blue, big, that is parked behind the bank.")
    assert (p.attributes.get("colour"), p.attributes.get("size")) == ("blue", "large"), \
        p.attributes
    # Guard: after a comma a colour run of a plural target stays as it was
    p = parse_instruction("Two cars, green and white, parked by the shop.")
    assert p.attributes.get("colour") == "green and white", p.attributes


def test_a_surface_colour_after_its_material() -> None:
    p = parse_instruction("Find one house of three floors with roof of tiles green, beside the "
                          "bakery.")
    assert p.attributes.get("roof_colour") == "green", p.attributes
    p = parse_instruction("the house with walls of brick yellow next to the school")
    assert p.attributes.get("wall_colour") == "yellow", p.attributes
