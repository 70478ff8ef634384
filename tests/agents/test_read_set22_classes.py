"""Reading classes that blind set 22 found misread (issue 11), on invented sentences: a street
named as the road in front of an anchor building, a row of trees along the target (its edge),
a compass side opening the sentence with no article, a slip of "infront", a lower-case name of
two words, a barrier in a lower-case text, a car park named without its preposition after a
comma, and "its car park" after a named place."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_road_in_front_of_an_anchor_building_is_a_place_of_the_target() -> None:
    text = ("A small lawn at the back of the building named Pellow House. The road in front of "
            "the building is Carrow Street.")
    assert flat_anchors(text) == [("Pellow House", "behind"), ("Carrow Street", "near")], \
        flat_anchors(text)


def test_the_road_in_front_of_the_target_is_still_the_street_it_is_on() -> None:
    text = "This is a red house. The road in front of the house is Carrow Street."
    assert flat_anchors(text) == [("Carrow Street", "along")], flat_anchors(text)


def test_a_row_of_trees_along_the_target_is_its_edge_not_an_anchor() -> None:
    p = parse_instruction("The lawn beside the Copperfield Library, with a row of trees along it")
    assert [a.phrase for a in p.anchors] == ["Copperfield Library"], p.anchors
    assert "row of trees" in p.context, p.context


@pytest.mark.parametrize(("text", "expected"), [
    ("East side of Ridley Road, a white van parked by a lamp post", ("Ridley Road", "east_of")),
    ("North side of the Corn Exchange, a red car", ("Corn Exchange", "north_of")),
])
def test_a_compass_side_opening_the_sentence_places_the_target(
        text: str, expected: tuple[str, str]) -> None:
    assert expected in flat_anchors(text), flat_anchors(text)


def test_a_bare_compass_side_inside_a_sentence_ends_a_phrase_begun_before_it() -> None:
    text = ("The small garden by the Kestrel Museum; there is a bigger garden on the other, east "
            "side of the museum, it is not that one.")
    assert all(r != "east_of" for _p, r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the blue van parked infornt of the Co-op",
    "the blue van parked infrnot the Co-op",
])
def test_a_slip_of_infront_is_in_front_of(text: str) -> None:
    assert flat_anchors(text) == [("Co-op", "in_front_of")], flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("white van parked behind the brindle ferret on tamsin st",
     [("brindle ferret", "behind"), ("tamsin st", "along")]),
    ("blue car in the row by the hedge, in the car park of the lidl",
     [("lidl", "in_parking_of")]),
])
def test_lower_case_names_of_two_words_and_barriers(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("black car second from the right, car park of the Morrisons off Dale Road",
     [("Morrisons", "in_parking_of"), ("Dale Road", "along")]),
    ("a silver estate by the trolley bay, the car park of the Brewers Fayre",
     [("Brewers Fayre", "in_parking_of")]),
])
def test_a_car_park_named_without_its_preposition_after_a_comma_holds_the_target(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_a_car_park_opening_the_description_is_still_the_target() -> None:
    p = parse_instruction("The car park of the Morrisons off Dale Road")
    assert p.target_class == "parking", p.target_class


def test_its_car_park_after_a_named_place_is_that_place_s_parking() -> None:
    text = "The white van parked nearest the Red Lion in its car park off Hawley Road"
    assert flat_anchors(text) == [("Red Lion", "in_parking_of"), ("Hawley Road", "along")], \
        flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the white van is the second car in the row nearest the fence, in the car park of the Co-op",
    "Silver hatchback, fourth in the row closest to the railings of the Spar car park",
])
def test_a_row_picked_by_no_map_object_is_no_superlative_of_the_target(text: str) -> None:
    assert parse_instruction(text).superlative is None, parse_instruction(text).superlative


@pytest.mark.parametrize(("text", "kind"), [
    ("The two red cars parked at the far end of the lot, closest to the dumpsters", "closest_to"),
    ("Grey car, 2nd from the end of the row nearest to the entrance of the Tesco car park",
     "closest_to"),
])
def test_a_pick_by_a_non_map_object_or_a_row_by_a_map_object_stands(text: str, kind: str) -> None:
    sup = parse_instruction(text).superlative
    assert sup is not None and sup[0] == kind, sup


@pytest.mark.parametrize(("text", "side"), [
    ("The red car in front of the yellow house, the fourth house on the right on Birch Lane.",
     "right"),
    ("The yellow house, the 4th house on the left after you turn onto Birch Lane.", "left"),
])
def test_a_counted_restatement_on_a_side_is_a_count_not_a_neighbour(text: str,
                                                                     side: str) -> None:
    p = parse_instruction(text)
    assert all(a.relation not in ("left_of", "right_of") for a in p.anchors), p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == [(4, side)], p.ordinals
