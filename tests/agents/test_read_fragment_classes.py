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
