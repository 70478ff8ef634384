"""Reading classes that blind set 24 found misread (issue 11), on invented sentences: a line of a
car park counted "from the right of" its owner's car park, a pub's name opening with a part word,
lower-case names in text-speak (an -ly first word, "m&s", a name before "carpark", its short
forms), "round the back" as no shape, British house nouns, a standing viewer's "across the road",
a vehicle's kind said in apposition, a participle before a street's name, and a road counted on
a side."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "A red car second from the top in the third column from the left of the Lidl car park",
    "The silver car first from the right in the back row from the left of the Tesco car park",
])
def test_a_line_counted_from_a_side_of_a_car_park_is_in_its_owners_parking(text: str) -> None:
    owner = text.split(" of the ")[-1].removesuffix(" car park")
    assert flat_anchors(text) == [(owner, "in_parking_of")], flat_anchors(text)


@pytest.mark.parametrize(("text", "name"), [
    ("A blue car parked outside the Half Crown, next to a bin", "Half Crown"),
    ("The grey van outside the Top Hat on Mill Lane", "Top Hat"),
])
def test_a_pubs_name_may_open_with_a_part_word(text: str, name: str) -> None:
    assert (name, "in_front_of") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("blue car outside the lively lady on elm st", [("lively lady", "in_front_of"),
                                                    ("elm st", "along")]),
    ("black car 2nd frm left, front row of the b&q carpark off mill rd",
     [("b&q", "in_parking_of"), ("mill rd", "along")]),
    ("white car nxt to the trolleys in the asda carpark", [("asda", "in_parking_of")]),
    ("red van, 1st row, carpark of the greggs off hill rd",
     [("greggs", "in_parking_of"), ("hill rd", "along")]),
])
def test_lower_case_names_in_text_speak(text: str, expected: list[tuple[str, str]]) -> None:
    assert sorted(flat_anchors(text)) == sorted(expected), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the blue car in the staff car park behind the library",  # a kind of car park, no name
])
def test_a_car_parks_kind_is_no_owners_name(text: str) -> None:
    assert all(p != "staff" for p, _r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize(("text", "key", "value"), [
    ("the small car park round the back of the Swan", "shape", None),
    ("the pond, round and small, by the gate", "shape", "round"),  # still a shape
])
def test_round_before_an_article_is_no_shape(text: str, key: str, value: str | None) -> None:
    assert parse_instruction(text).attributes.get(key) == value, parse_instruction(text).attributes


@pytest.mark.parametrize(("text", "expected"), [
    ("Red car outside the end of terrace house on Elm Street",
     [("end-terrace house", "in_front_of"), ("Elm Street", "along")]),
    ("The front garden of the semi on Elm Street",
     [("semi-detached house", "in_front_of"), ("Elm Street", "along")]),
])
def test_british_house_nouns(text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_a_standing_viewer_across_the_road_is_across_from_where_they_stand() -> None:
    text = "If you're standing at the front of the Boots facing Elm Street, it's the bench " \
           "across the road"
    assert flat_anchors(text) == [("Boots", "across_from"), ("Elm Street", "next_to")], \
        flat_anchors(text)


def test_a_vehicles_kind_said_in_apposition_is_its_type() -> None:
    text = "By the church on Elm Road, the biggest vehicle in the row, a grey minibus"
    assert parse_instruction(text).attributes.get("vehicle_type") == "van", \
        parse_instruction(text).attributes


def test_a_participle_before_a_streets_name_is_not_the_names() -> None:
    text = "The footpath linking Elm Road and Oak Lane"
    assert [p for p, _r in flat_anchors(text)] == ["Elm Road", "Oak Lane"], flat_anchors(text)


@pytest.mark.parametrize(("text", "expected"), [
    ("Walking down Elm Street from the church, the third road on your right", (3, "road", "right")),
    ("Going north on Elm Street, the lane is the first turning on the left", (1, "road", "left")),
])
def test_a_road_counted_on_a_side_is_an_ordinal(text: str, expected: tuple[int, str, str]) -> None:
    ords = [(o.n, o.unit, o.side) for o in parse_instruction(text).ordinals]
    assert ords == [expected], ords
