"""Requests typed into a drone app (issue 11, reading set 8): a verbless note after the request
("find my van. white ford, multi storey by the station, level 3"), a make typed in lower case,
and "multi storey" for the car park. Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_lower_case_make_with_a_colour_is_a_car() -> None:
    p = parse_instruction("find my car. red honda, outside the library")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "red"), p
    # Guard: a make-like word without a colour or an owner is no car ("past the ford")
    p = parse_instruction("The farmhouse past the ford.")
    assert p.target_class == "building", p


def test_multi_storey_alone_is_the_car_park() -> None:
    got = anchors_of("The blue van in the multi storey behind the station.")
    assert ("multi-storey", "inside", "parking") in got, got
    # Guard: before a noun it stays that noun's modifier
    p = parse_instruction("The multi-storey residential tower by the park.")
    assert p.target_class == "building", p


def test_a_place_listed_in_a_verbless_note_holds_the_target() -> None:
    got = anchors_of("find my van. white ford, multi storey by the station, level 3")
    assert ("multi-storey", "inside", "parking") in got, got
    got = anchors_of("Look for my bike shed. Small wooden hut, car park behind the school.")
    assert ("car park", "inside", "parking") in got, got


def test_a_typed_note_restating_the_vehicle_then_its_place_is_the_targets() -> None:
    p = parse_instruction("check my car pls. black bmw on Elm Road outside no 12")
    assert p.attributes.get("colour") == "black" and "context" not in p.attributes, p.attributes
    assert ("Elm Road", "along") in [(a.phrase, a.relation) for a in p.anchors], p.anchors
    # Guard: a participle after it makes it a neighbour's clause
    p = parse_instruction("The target is the white car in the lot. Black car parked on its left "
                          "side.")
    assert p.attributes.get("colour") == "white", p.attributes


def test_a_lower_case_model_after_the_make_is_part_of_the_car() -> None:
    p = parse_instruction("where's my van? white ford transit, multi storey by the station")
    assert p.attributes.get("colour") == "white", p.attributes
    assert ("multi-storey", "inside", "parking") in anchors_of(
        "where's my van? white ford transit, multi storey by the station")


def test_a_model_name_among_the_modifiers_keeps_the_note_the_targets() -> None:
    p = parse_instruction("find my van. red transit van, car park behind the Swan, near the bins")
    assert p.attributes.get("colour") == "red" and "context" not in p.attributes, p.attributes
    assert "parking" in [a.head_class for a in p.anchors], p.anchors
