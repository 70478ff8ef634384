"""Anchor and relation phrasings found on held-out set 3 (issue 11, read5): "the corner where A
meets B", "X is next door" in a later sentence, "the drive of X", "between the back of A and
B", a corner of a place as a map frame ("Top left of the park"), "just before X", "the road"
before the road's name, an ordinal count opening the description ("Three houses to the
right of X, the bungalow ..."), "the end one" picked from a plural, "Nth in the row of cars".
Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction

from .reading_views import anchors_of, flat_anchors


def test_an_ordinal_count_opener_is_no_target() -> None:
    p = parse_instruction("Three houses to the right of the pub on Elm Road, the bungalow with "
                          "a green roof.")
    assert p.attributes.get("roof_colour") == "green"
    assert p.target_subtype == "house" and p.count == 1


@pytest.mark.parametrize("text", [
    "The cafe on the corner where Kings Road meets Baker Street.",
    "A grey van at the junction where Kings Road crosses Baker Street.",
])

def test_where_a_meets_b_is_a_corner_of_two_roads(text: str) -> None:
    flat = flat_anchors(text)
    assert ("Kings Road", "at_corner_of") in flat and ("Baker Street", "at_corner_of") in flat


def test_a_later_sentence_x_is_next_door() -> None:
    assert ("Red Lion", "next_door") in [(p, r) for p, r, _c in anchors_of(
        "A small white cottage on Mill Lane. The Red Lion is next door.")]


def test_the_drive_of_a_house_is_its_parking() -> None:
    anchors = anchors_of("A silver car on the drive of the bungalow on Ash Close.")
    assert ("bungalow", "in_parking_of", "building") in anchors
    assert all(p != "drive" for p, _r, _c in anchors)


def test_between_the_back_of_a_and_b_keeps_both() -> None:
    flat = flat_anchors("The footpath between the back of the Town Hall and the library.")
    assert [r for _p, r in flat] == ["between", "between"]


@pytest.mark.parametrize("text", [
    "Small garden between Pell Rd and the back of St Orrin's church",
    "the shed between the pond and the far end of Corbel Lane",
])
def test_between_a_and_the_back_of_b_keeps_both(text: str) -> None:
    """B of "between A and the back of B" is B, as A of "between the back of A and B" is A
    (heldout34's register; was B "near", the between's second lost)."""
    flat = flat_anchors(text)
    assert [r for _p, r in flat] == ["between", "between"], flat


@pytest.mark.parametrize("text", [
    "Top left of the park, the small shed beside the pond.",
    "Bottom right of the car park, the white van next to the hedge.",
])

def test_a_corner_of_a_place_is_inside_it(text: str) -> None:
    assert anchors_of(text)[0][1] == "inside"


def test_just_before_x_is_near_x() -> None:
    anchors = anchors_of("The red van just before the bridge on Mill Road.")
    assert ("bridge", "near") in [(p, r) for p, r, _c in anchors]


def test_the_road_before_its_name_is_that_road() -> None:
    anchors = anchors_of("A blue car on the right side of the road next to the school on Kent "
                       "Street.")
    assert [p for p, _r, cls in anchors if cls == "road"] == ["Kent Street"]


def test_a_roundabout_after_the_road_is_another_anchor() -> None:
    anchors = anchors_of("A black taxi on the road just past the roundabout near the station.")
    assert ("roundabout", "near", "road") in anchors


def test_the_junction_with_x_is_x() -> None:
    p = parse_instruction("A blue van on Hazel Road. It is the one nearest to the junction with "
                          "Quarry Lane.")
    assert [a.phrase for a in p.anchors] == ["Hazel Road", "Quarry Lane"]
    assert p.superlative == ("closest_to", 1)


@pytest.mark.parametrize("text", [
    "The row of cottages opposite the church, the last one on the left.",
    "The terraced houses facing the park, the end one.",
])
def test_the_one_picked_from_a_plural_is_one(text: str) -> None:
    assert parse_instruction(text).count == 1


def test_a_plural_without_a_pick_stays_plural() -> None:
    assert parse_instruction("The two garages behind the pub on Mill Lane.").count == 2


def test_nth_in_the_row_of_units() -> None:
    p = parse_instruction("A red estate car, 4th in the line of cars along Hope Street.")
    assert [(o.n, o.unit) for o in p.ordinals] == [(4, "car")]


def test_two_ones_listed_are_the_members() -> None:
    p = parse_instruction("These are two sheds behind the school, the one with a blue door and "
                          "the one beside it.")
    assert p.count == 2


def test_a_named_car_park_placed_beside_gives_the_car_park_and_its_owner() -> None:
    """(issue 11) "next to the Lidl car park": the target is next to the car park, which is
    Lidl's; "in the Lidl car park" stays Lidl's parking alone."""
    p = parse_instruction("the grey warehouse next to the Lidl car park, on Elm Road")
    got = [(a.phrase, a.relation) for a in p.anchors]
    assert got[:2] == [("car park", "next_to"), ("Lidl", "in_parking_of")], got


def test_this_block_is_a_city_block_not_a_building() -> None:
    """(issue 11) "the biggest one of the three sheds in that block": a city block."""
    p = parse_instruction("the grey shed near the church, it is the biggest one of the three sheds "
                          "in that block")
    assert [a.phrase for a in p.anchors] == ["church"], p.anchors
