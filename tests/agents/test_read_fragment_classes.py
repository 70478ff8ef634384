"""Attributes and relations stated in the loose style of crowd-written descriptions (issue 11,
held-out set 4): attribute fragments between commas, a head noun restated after a comma, a
hedged colour guess ("might be navy or black"), a noun ending in -ing that opens a fragment, a
roundabout's island, a sought car park "for X", and places people locate by. Invented
sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "want"), [
    ("flat roof, T-shaped, two storey, looks like a warehouse, behind the depot",
     {"roof_shape": "flat", "shape": "t_shaped", "levels": "2"}),
    ("the house next to the bakery, red with a white roof, facing the green",
     {"wall_colour": "red", "roof_colour": "white"}),
    ("the shed with solar panels on top, one-storey, beside the barn", {"levels": "1"}),
])
def test_attribute_fragments_between_commas_are_the_targets(text: str,
                                                            want: dict[str, str]) -> None:
    attrs = parse_instruction(text).attributes
    assert {k: attrs.get(k) for k in want} == want, attrs


def test_a_storey_fragment_gives_no_size() -> None:
    attrs = parse_instruction("A block of flats, six storeys high, behind the park.").attributes
    assert attrs.get("levels") == "6" and "size" not in attrs, attrs


def test_the_head_restated_after_a_comma_gives_its_colour() -> None:
    p = parse_instruction("Van parked by the depot gate, white transit van probably")
    assert p.attributes.get("colour") == "white", p.attributes


def test_a_hedged_colour_guess_gives_alternatives() -> None:
    p = parse_instruction("A small hatchback, could be silver or grey, outside the pub.")
    assert p.attributes.get("colour") == "silver", p.attributes
    assert set(p.colour_options) == {"silver", "gray"}, p.colour_options


def test_an_ing_noun_opening_a_fragment_is_the_target() -> None:
    p = parse_instruction("parking area behind the gym, there are some vans in it")
    assert p.target_class == "parking", (p.target, p.target_class)


@pytest.mark.parametrize(("text", "rel"), [
    ("A statue in the middle of the roundabout near the bank.", "inside"),
    ("A blue car in the middle of the roundabout.", "along"),
])
def test_the_middle_of_a_roundabout_is_its_island(text: str, rel: str) -> None:
    p = parse_instruction(text)
    assert ("road", rel) in [(a.head_class, a.relation) for a in p.anchors], p.anchors


def test_a_sought_car_park_for_a_place_is_its_parking() -> None:
    p = parse_instruction("It's the car park for the leisure centre, next to the river.")
    assert p.target_class == "parking"
    assert ("building", "in_parking_of") in [(a.head_class, a.relation) for a in p.anchors]


@pytest.mark.parametrize(("text", "cls"), [
    ("A bunker beside the clubhouse at the golf course.", "landuse"),
    ("The long building with the running track behind it.", "pitch"),
    ("A playground in the middle of the housing estate.", "landuse"),
    ("A red barn next to the farm.", "landuse"),
    ("A petrol station just off the highway.", "road"),
    ("A grass verge next to the off ramp.", "road"),
])
def test_places_people_locate_by(text: str, cls: str) -> None:
    p = parse_instruction(text)
    assert cls in [a.head_class for a in p.anchors], p.anchors


def test_a_barn_is_a_building() -> None:
    p = parse_instruction("the green roofed barn behind the farmhouse")
    assert (p.target_class, p.target_subtype) == ("building", "barn")
    assert p.attributes.get("roof_colour") == "green"


def test_a_sentence_opening_with_a_count_places_the_target() -> None:
    p = parse_instruction("Silver car. third row from the back, 4th car from the left, in the "
                          "car park behind the Lidl.")
    assert ("Lidl", "behind") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_the_big_one_picks_the_target_by_its_attributes() -> None:
    p = parse_instruction("the church. the small one with the graveyard behind it, west of "
                          "Elm Park")
    assert p.target_class == "place_of_worship"
    assert p.attributes.get("size") == "small", p.attributes
    assert ("Elm Park", "west_of") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_past_a_place_locates_near_it() -> None:
    p = parse_instruction("A black van on the side of the road, just past the school.")
    assert ("school", "near") in [(a.head_class, a.relation) for a in p.anchors], p.anchors


def test_a_roundabout_after_a_road_is_another_object() -> None:
    p = parse_instruction("A taxi on the left side of the road, past the roundabout.")
    heads = [(a.phrase, a.relation) for a in p.anchors]
    assert ("roundabout", "near") in heads, heads


@pytest.mark.parametrize(("text", "colour"), [
    ("Blue Toyota Corolla, parked on the left side of Mill Road.", "blue"),
    ("A red Ford parked next to the church.", "red"),
])
def test_a_car_make_names_a_car(text: str, colour: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle" and p.attributes.get("colour") == colour, p
    assert not any(a.phrase.endswith(("Corolla", "Ford")) for a in p.anchors), p.anchors


def test_a_make_before_a_lower_case_noun_is_a_name() -> None:
    p = parse_instruction("The bench at the Ford dealership.")
    assert p.target_class == "amenity" and p.anchors[0].phrase == "Ford dealership"


def test_a_superlatives_object_before_a_parking_noun_holds_the_car() -> None:
    p = parse_instruction("White van, 3rd from the end of the row closest to the entrance of "
                          "the Asda car park")
    assert ("Asda", "in_parking_of") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_a_part_of_its_is_a_part_of_the_object_introduced_before() -> None:
    p = parse_instruction("There's a long car park behind the school - the target is the garden "
                          "along its north side")
    assert ("parking", "north_of") in [(a.head_class, a.relation) for a in p.anchors], p.anchors


def test_a_place_at_one_end_of_the_target_is_in_it() -> None:
    p = parse_instruction("A long lawn behind the hall, there's a pond at one end")
    assert ("water", "contains") in [(a.head_class, a.relation) for a in p.anchors], p.anchors


def test_a_grassy_field_is_grass() -> None:
    p = parse_instruction("The tall oak on the edge of the grassy field by the school.")
    assert "grass" in [a.head_class for a in p.anchors], p.anchors
