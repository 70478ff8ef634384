"""A part said for the whole (issue 11, held-out set 29): "the red roof of the barn" seeks the
barn (seen from above a building is its roof) with the roof's colour or shape, and "the corner
house" is a house on a corner (a generic anchor, "the back garden of the corner house" = a garden
behind it), not the corner of a house. Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_roof_said_for_the_building_gives_the_building_its_roof() -> None:
    p = parse_instruction("The red roof of the barn beside Colley Farm")
    assert (p.target_class, p.attributes.get("roof_colour")) == ("building", "red"), p.target
    assert ("Colley Farm", "next_to") in flat_anchors("The red roof of the barn beside Colley Farm")
    p = parse_instruction("the pitched slate roof of the old chapel on Mint Street")
    assert p.attributes.get("roof_shape") == "gable", p.attributes
    # Guard: a roof with nothing said of it adds nothing ("the roof of the barn")
    p = parse_instruction("the roof of the barn beside Colley Farm")
    assert p.target_class == "building" and not p.attributes, p.attributes


def test_the_corner_house_is_a_house() -> None:
    anchors = flat_anchors("the front garden of the corner house on Pell Street")
    assert ("corner house", "in_front_of") in anchors, anchors
    anchors = flat_anchors("a white van outside the corner house")
    assert ("corner house", "in_front_of") in anchors, anchors


def test_a_house_number_before_a_street_named_after_a_place_is_a_building() -> None:
    # "Mill", "Church" are object nouns, here the first word of the street's name
    anchors = flat_anchors("the shed behind number 3 Church Road")
    assert ("number 3", "behind") in anchors, anchors
    # Guard: a vehicle after the number is that vehicle's number
    assert parse_instruction("the number 9 bus outside the school").target_class == "vehicle"
