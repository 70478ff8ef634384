"""Reading classes that blind set 15 found misread (issue 11), on invented sentences: a road
crossed with no "from" in a viewer frame is crossed from the place the viewer comes out of; a
roof said right after open ground is the target's; "at the top of" a bare name is its end; the
car park "at" a named place is that place's own; a side of "its" whose subject is a thing "of
the target" places that thing; "its got" written without the apostrophe; "rec", the British
clipping of "recreation ground"."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "origin"), [
    ("If you come out of the Greggs onto Dale Street, it's the house straight across the road.",
     "Greggs"),
    ("Walking out of the library, the car is parked across the street.", "library"),
])
def test_a_road_crossed_from_where_the_viewer_comes_out(text: str, origin: str) -> None:
    assert (origin, "across_from") in flat_anchors(text), flat_anchors(text)


def test_a_road_crossed_from_a_stated_place_keeps_that_place() -> None:
    text = "Coming out of the Greggs, the shop is across the road from the bank."
    got = flat_anchors(text)
    assert ("bank", "across_from") in got and ("Greggs", "near") in got, got


@pytest.mark.parametrize("text", [
    "This is the building across the road with a flat red roof.",
    "The house beside the car park with a flat red roof.",
    "A building next to the river with a flat red roof.",
])
def test_a_roof_after_open_ground_is_the_targets(text: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get("roof_colour") == "red" and p.attributes.get("roof_shape") == \
        "flat", p.attributes


def test_a_roof_after_a_building_anchor_is_still_the_anchors() -> None:
    p = parse_instruction("The car next to the bank with a red roof.")
    assert "roof_colour" not in p.attributes and "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize(("text", "name"), [
    ("Beside the junction at the top of Kirkgate there is a small white house.", "Kirkgate"),
    ("The green van parked at the top of Highfold.", "Highfold"),
])
def test_at_the_top_of_a_bare_name_is_its_end(text: str, name: str) -> None:
    assert (name, "at_end_of") in flat_anchors(text), flat_anchors(text)


def test_on_top_of_a_bare_name_is_still_on_top_of_it() -> None:
    assert ("Westfield", "on_top_of") in flat_anchors("A red car on top of Westfield.")


@pytest.mark.parametrize(("text", "owner"), [
    ("The white car in the back row of the car park at Elmhurst Station.", "Elmhurst Station"),
    ("A blue van in the car park at Morrisons off Kings Road.", "Morrisons"),
])
def test_the_car_park_at_a_named_place_is_its_own(text: str, owner: str) -> None:
    got = anchors_of(text)
    assert any(a[0] == owner and a[1] == "in_parking_of" for a in got), got
    assert not any(a[0] == "car park" for a in got), got


def test_the_car_park_at_a_side_is_still_a_car_park() -> None:
    got = flat_anchors("A red car in the car park at the back of the school.")
    assert ("car park", "inside") in got and ("school", "behind") in got, got


@pytest.mark.parametrize(("text", "expected"), [
    ("A low building near Fenby Road. The car park of the building is at its right side.",
     ("car park", "left_of")),
    ("A small house by the canal. The garden of the house is on its left side.",
     ("garden", "right_of")),
])
def test_a_side_of_its_places_the_thing_of_the_target(
        text: str, expected: tuple[str, str]) -> None:
    assert expected in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the tennis court by the school, its got a green and white surface",
    "the house on mill lane, thats got a green and white roof",
])
def test_its_got_without_the_apostrophe_is_it_has(text: str) -> None:
    p = parse_instruction(text)
    got = {**p.attributes}
    assert "green and white" in got.values(), got


@pytest.mark.parametrize(("text", "phrase"), [
    ("the swings in hollin rec, the red ones", "hollin rec"),
    ("The bench in Moorside Rec.", "Moorside Rec"),
])
def test_rec_is_a_recreation_ground(text: str, phrase: str) -> None:
    got = anchors_of(text)
    assert any(a[0] == phrase and a[1] == "inside" for a in got), got
