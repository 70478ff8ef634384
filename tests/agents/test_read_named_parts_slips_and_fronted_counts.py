"""Reading classes that blind set 21 found misread (issue 11), on invented sentences: a name's
possessed side ("on Hollin Road's north side"); a slip of a part noun ("in the midle of");
a lone lower-case street after "on" in a wholly lower-case text; a vehicle along a part of a
named car park; "the restaurant" that is the named place whose car park it is; a counted unit
that opens the sentence before a vehicle on the drive of one of them. And two of the leftovers
of set 4: what lies "off" a junction is beside it, and the places of an object that a later
request is set against ("There's a tower at the corner of A and B. Find the building behind
it") locate the target through it. And one of set 10: a chimney that opens a description is
sought, a structure of its own."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "expected"), [
    ("the red van on Hollin Road's north side", [("Hollin Road", "north_of")]),
    ("At Bexley Street's far end, a small shed with a green roof",
     [("Bexley Street", "at_end_of")]),
])
def test_a_named_places_possessed_side_is_the_side_of_that_place(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_a_name_with_no_name_head_keeps_its_apostrophe() -> None:
    # "Sainsbury's" may be the name itself: the possessive is not taken off it
    assert [p for p, _r in flat_anchors("the car at Sainsbury's far end")] == ["Sainsbury's"]


@pytest.mark.parametrize(("text", "expected"), [
    ("the bench in the midle of the square", [("square", "inside")]),
    ("the kiosk in the cornr of the car park", [("car park", "inside")]),
])
def test_a_slip_of_a_part_noun_before_of_still_finds_the_object(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_a_lone_lower_case_name_after_on_is_a_name() -> None:
    phrases = [p for p, _r in flat_anchors("grey car outside the pub on millbrook, next to a bin")]
    assert "millbrook" in phrases, phrases


def test_a_known_word_after_on_in_a_capitalised_text_is_no_name() -> None:
    assert flat_anchors("The car parked on gravel, near the Red Lion") == [("Red Lion", "near")]


def test_a_vehicle_along_a_part_of_a_named_car_park_is_in_its_parking() -> None:
    text = "the silver car parked along the north edge of the Asda car park"
    assert flat_anchors(text) == [("Asda", "in_parking_of")], flat_anchors(text)


@pytest.mark.parametrize("text", [
    "The two white cars in the Harvester car park off Mardale Road, the ones closest to the "
    "restaurant",
    "the black car in the Harvester car park, the one nearest the pub",
])
def test_the_eatery_is_the_named_place_whose_car_park_it_is(text: str) -> None:
    interp = interpret(text)[0]
    assert [a.phrase for a in interp.anchors if not a.named] == [], interp.anchors
    sup = interp.superlative
    assert sup is not None and sup.kind == "closest_to" and \
        interp.anchors[sup.anchor].phrase == "Harvester", (sup, interp.anchors)


@pytest.mark.parametrize("text", [
    # two names of no known class: which one "the pub" is cannot be told
    "the black car in the Harvester car park next to the Bellwether, the one nearest the pub",
    # a name that holds no car park of the target: the cafe is a place of its own
    "the blue car at the Bellwether, closest to the cafe",
])
def test_an_eatery_is_its_own_place_when_no_one_car_park_owner_is_named(text: str) -> None:
    assert [a.phrase for a in interpret(text)[0].anchors if not a.named], interpret(text)[0]


def test_a_vehicle_after_an_opening_count_of_houses_is_sought() -> None:
    interp = interpret("3 houses to the left of the Red Lion, the white van on the drive of the "
                       "house")[0]
    assert (interp.target_class, interp.target_subtype) == ("vehicle", "van"), interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("Red Lion", "left_of"), ("house", "in_parking_of")], interp.anchors


def test_a_house_after_an_opening_count_of_houses_is_still_the_house() -> None:
    interp = interpret("Two houses to the left of the Red Lion, the semi-detached house with a "
                       "blue door")[0]
    assert interp.target_class == "building", interp


def test_the_drive_of_a_house_repeats_no_street_named_before() -> None:
    text = "The grey car on Hexham Road, parked on the drive of the house"
    assert flat_anchors(text) == [("Hexham Road", "along"), ("house", "in_parking_of")], \
        flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("the petrol station right off the motorway exit", [("motorway exit", "next_to")]),
    ("the car park off the junction", [("junction", "next_to")]),
    # a street one is off stays the street it is along; "just off" stays a distance
    ("the car park off Mardale Road", [("Mardale Road", "along")]),
    ("the shop just off the roundabout", [("roundabout", "near")]),
])
def test_what_lies_off_a_junction_is_beside_it(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("There is a tall tower at the corner of Elm Road and Oak Street. Find the smaller "
     "building behind it",
     [("tall tower", "behind"), ("Elm Road", "at_corner_of"), ("Oak Street", "at_corner_of")]),
    ("On Elm Road there's a big office block. Find the small building right next to it",
     [("big office block", "next_to"), ("Elm Road", "along")]),
])
def test_the_places_of_an_object_a_request_is_set_against_locate_the_target(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


@pytest.mark.parametrize(("text", "attributes"), [
    ("The old chimney next to the canal", {}),
    ("a tall brick chimney by the railway, all that is left of the works",
     {"size": "tall", "material": "brick"}),
])
def test_a_description_that_opens_with_a_chimney_seeks_it(
        text: str, attributes: dict[str, str]) -> None:
    interp = interpret(text)[0]
    assert (interp.target_class, interp.target_subtype) == ("landuse", "chimney"), interp
    assert dict(interp.attributes) == attributes, interp.attributes


def test_a_chimney_a_building_has_is_still_its_feature() -> None:
    interp = interpret("a red house with a tall chimney, next to the canal")[0]
    assert interp.target_class == "building" and not any(
        "chimney" in a.phrase for a in interp.anchors), interp
