"""Reading classes that blind set 23 found misread (issue 11), on invented sentences: a
focusing adverb before a size fragment, a British street type ending a name, a thing placed in
the view opening the sentence, a British car body after a colour, a lower-case name joined by
"and", and a way crossing an area."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "The Copper Kettle car park off Mardle Street, only small, with a few cars in it",
    "The garden behind the Weald House, just small, with a bench",
])
def test_a_focusing_adverb_before_a_size_fragment_keeps_the_size(text: str) -> None:
    assert parse_instruction(text).attributes.get("size") == "small", \
        parse_instruction(text).attributes


def test_a_quay_ends_a_street_name() -> None:
    text = "The red brick warehouse on Tenterden Quay"
    assert flat_anchors(text) == [("Tenterden Quay", "along")], flat_anchors(text)


@pytest.mark.parametrize(("text", "cls"), [
    ("Canal at the top of the view, the white van parked by the Old Mill", "vehicle"),
    ("River along the bottom of the image, a small garden behind the Weald House", "park"),
])
def test_a_thing_placed_in_the_view_first_is_a_frame_not_the_target(text: str, cls: str) -> None:
    assert parse_instruction(text).target_class == cls, parse_instruction(text).target


@pytest.mark.parametrize("text", [
    "black estate under the tree by the Tollgate Inn",
    "A dark blue estate behind the Tollgate Inn",
])
def test_a_british_car_body_after_a_colour_is_a_car(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle" and p.attributes.get("colour"), (p.target, p.attributes)


def test_two_lower_case_name_words_joined_by_and_are_one_name() -> None:
    text = "red car parked behind the hare and lantern, near a bin"
    assert ("hare and lantern", "behind") in flat_anchors(text), flat_anchors(text)


def test_names_after_between_stay_two_places() -> None:
    text = "white van between the budgens and the lidl"
    assert all(" and " not in p for p, _r in flat_anchors(text)), flat_anchors(text)


def test_a_way_crossing_an_area_lies_inside_it() -> None:
    text = "The shortest footpath crossing the recreation ground next to Holm Lane"
    assert ("recreation ground", "inside") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "The blue car just past the zebra crossing on Mardle Street",
    "The closest house to the level crossing on Fenton Road",
])
def test_a_crossing_noun_is_no_relation(text: str) -> None:
    assert all(r != "inside" for _p, r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "A red car 3rd from the left in the row nearest the building, car park of the Oddfellows "
    "Hall off Kestrel Road",
    "a white van in the car park of the Lidl on Mardle Street. it is in the row closest to the "
    "shop, the second space from the left",
])
def test_a_row_by_the_car_parks_own_owner_is_no_pick_and_no_new_place(text: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is None, p.superlative
    assert all(a.phrase not in ("building", "shop") for a in p.anchors), flat_anchors(text)


def test_a_row_by_another_thing_than_the_owner_still_picks() -> None:
    p = parse_instruction("Grey car, 3rd from the end of the row nearest to the entrance of the "
                          "Lidl car park")
    assert p.superlative is not None and p.superlative[0] == "closest_to", p.superlative


@pytest.mark.parametrize(("text", "had"), [
    ("the lawn, the long one, with the birch in the middle, next to Holm Lane", "birch"),
    ("The small square with a statue in the centre, off Mardle Street", "statue"),
])
def test_what_an_open_target_has_in_the_middle_it_contains(text: str, had: str) -> None:
    assert (had, "contains") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "there is a big brown building with a courtyard in the middle, facing the park",
    "Small pond next to the clubhouse, has a fountain in the middle.",
    "A red car in the middle, with a van next to it",
])
def test_a_buildings_middle_or_a_later_remark_adds_no_place(text: str) -> None:
    assert all(r != "contains" for _p, r in flat_anchors(text)), flat_anchors(text)


def test_a_car_park_listed_after_the_vehicle_with_its_own_place_holds_it() -> None:
    text = "A red van next to a black car, and a car park behind the Old Mill on Holm Lane"
    assert ("car park", "inside") in flat_anchors(text), flat_anchors(text)


def test_a_car_park_the_vehicle_is_placed_against_keeps_its_relation() -> None:
    text = "A red van next to a black car, across from a car park behind the Old Mill"
    assert ("car park", "inside") not in flat_anchors(text), flat_anchors(text)


def test_the_end_of_a_houses_driveway_is_a_way_the_target_ends() -> None:
    text = "A green van. It is at the end of the driveway of the white bungalow on Holm Lane."
    assert ("driveway", "at_end_of") in flat_anchors(text), flat_anchors(text)


def test_a_driveway_with_no_end_is_no_way_of_its_own() -> None:
    text = "A green van on the driveway of the white bungalow on Holm Lane."
    assert all(p != "driveway" for p, _r in flat_anchors(text)), flat_anchors(text)
