"""Reading classes that blind set 25 found misread (issue 11), on invented sentences: counts along
a row that is no car-park grid (of a noun of any kind, "one", "along in the row", "from the X
end", "counting from X" said after the count), and what stands at the end of a named car park."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def _ordinals(text: str) -> list[tuple[int, str | None, str | None]]:
    return [(o.n, o.unit, o.side) for o in parse_instruction(text).ordinals]


@pytest.mark.parametrize(("text", "expected"), [
    ("The fourth shed from the left behind the cottages on Holly Lane", (4, "shed", "left")),
    ("the 2nd lamp post from the right outside the chemist", (2, None, "right")),
    ("the third bench from the left by the pond in Elm Park", (3, "bench", "left")),
    ("the blue car, the second one parked on your left as you go down Mill Lane",
     (2, None, "left")),
    ("the red car that is third along in the row of cars on Tanner Street", (3, "car", None)),
    ("the white van fourth in the queue on Hay Street, counting from the left",
     (4, None, "left")),
])
def test_a_count_of_any_noun_or_of_one_along_a_row(
        text: str, expected: tuple[int, str | None, str | None]) -> None:
    got = _ordinals(text)
    assert len(got) == 1 and got[0][0] == expected[0] and got[0][2] == expected[2], got
    if expected[1] is not None:
        assert got[0][1] == expected[1], got


@pytest.mark.parametrize(("text", "n", "place"), [
    ("Grey car 4th from the Greggs end of the row parked along Mill Lane", 4, "Greggs"),
    ("the red car that is second along in the row on Tanner Street, counting from the corner "
     "with Ash Grove", 2, "Ash Grove"),
    ("the house third along from the Red Lion on Mill Lane", 3, "Red Lion"),
])
def test_a_count_runs_from_the_place_it_names(text: str, n: int, place: str) -> None:
    p = parse_instruction(text)
    assert [o.n for o in p.ordinals] == [n], p.ordinals
    o = p.ordinals[0]
    assert o.side is None and o.anchor is not None and p.anchors[o.anchor].phrase == place, (
        p.ordinals, p.anchors)


@pytest.mark.parametrize("text", [
    "the first church on First Avenue",  # a name's ordinal, and a noun with no side: no count
    "the second house on Mill Lane",  # a unit word keeps its count with no side
])
def test_a_noun_count_needs_a_side_or_a_place(text: str) -> None:
    got = _ordinals(text)
    assert got == ([(2, "house", None)] if "house" in text else []), got


@pytest.mark.parametrize(("text", "lot_relation", "owner"), [
    ("The small shed at the far end of the Wickes car park off Dale Road", "at_end_of", "Wickes"),
    ("the tree at the end of the car park of the Red Lion", "at_end_of", "Red Lion"),
    ("the bungalow behind the car park of the Plough on Mill Lane", "behind", "Plough"),
])
def test_what_stands_by_or_at_the_end_of_a_named_car_park_is_placed_by_the_car_park(
        text: str, lot_relation: str, owner: str) -> None:
    got = flat_anchors(text)
    assert ("car park", lot_relation) in got and (owner, "in_parking_of") in got, got


def test_a_vehicle_at_the_end_of_a_named_car_park_is_in_it() -> None:
    text = "the red car parked at the far end of the Tesco car park"
    assert flat_anchors(text) == [("Tesco", "in_parking_of")], flat_anchors(text)


@pytest.mark.parametrize("text", [
    "The blue van parked at the end of Hob Lane next to the recycling centre",
    "the skip lorry beside the recycling site off Kiln Road",
])
def test_a_recycling_centre_is_a_place(text: str) -> None:
    assert any(a.head_class == "amenity" and a.head_subtype == "recycling" and
               a.relation == "next_to" for a in parse_instruction(text).anchors), (
        parse_instruction(text).anchors)


@pytest.mark.parametrize(("text", "cls"), [
    ("the house behind the petrol staion on Mill Lane", "amenity"),
    ("the white van outside the leisure cenre on Mill Lane", "building"),
    ("the tree next to the bus shleter on Kiln Road", "amenity"),
])
def test_a_slip_in_the_end_of_a_compound(text: str, cls: str) -> None:
    first = parse_instruction(text).anchors[0]
    assert first.head_class == cls and first.relation != "near", parse_instruction(text).anchors


@pytest.mark.parametrize(("text", "cls", "passed"), [
    ("Walking along Tenter Street from the station you'll pass the Greggs and the van is just "
     "after it", "vehicle", "Greggs"),
    ("Walking down Mill Lane you pass the Oddfellows and the house is right after it, a white "
     "one", "building", "Oddfellows"),
])
def test_what_you_pass_on_the_way_is_no_target(text: str, cls: str, passed: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls and p.target_name is None, (p.target_class, p.target_name)
    assert passed in [a.phrase for a in p.anchors], p.anchors


@pytest.mark.parametrize(("text", "near"), [
    ("Green car between two vans in the Iceland car park on Hob Lane, in the row nearest the road",
     None),
    ("a silver estate in the Lidl car park, in the row closest to the church", "church"),
])
def test_the_row_nearest_a_place_ranks_no_target(text: str, near: str | None) -> None:
    p = parse_instruction(text)
    assert p.superlative is None, p.superlative
    if near is not None:
        assert (near, "near") in flat_anchors(text), flat_anchors(text)


def test_cars_in_a_line_closest_to_a_place_are_still_ranked() -> None:
    p = parse_instruction("The two blue cars parked in a line closest to the entrance of the Argos")
    assert p.superlative is not None and p.superlative[0] == "closest_to", p.superlative


@pytest.mark.parametrize(("text", "feature"), [
    ("The back garden of the end house on Moss Lane, the one with a pond in it", "pond"),
    ("Semi detached house on the corner of Ash Road and Elm Close, a garage on the side",
     "garage"),
    ("The second back garden from the right behind the houses on Hale Road, the one with a "
     "shed in it", "shed"),
])
def test_what_a_house_or_its_garden_has_of_its_own_is_context(text: str, feature: str) -> None:
    p = parse_instruction(text)
    assert all(feature not in a.phrase for a in p.anchors), p.anchors
    assert any(feature in c for c in p.context), p.context


def test_the_shed_a_thing_stands_by_is_still_a_place() -> None:
    text = "the swimming pool in the back garden of my house on Poppy Close, next to the shed"
    assert ("shed", "next_to") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "key", "value"), [
    ("Cottage with a red roof on the corner of Ash Road and Elm Close, yellow walls and a porch "
     "at the front", "wall_colour", "yellow"),
    ("The bungalow on Hale Road, a brown roof and a tree in the front garden", "roof_colour",
     "brown"),
])
def test_a_surface_listed_before_another_thing_the_target_has(text: str, key: str,
                                                              value: str) -> None:
    assert parse_instruction(text).attributes.get(key) == value, parse_instruction(text).attributes


@pytest.mark.parametrize(("text", "cls", "street"), [
    ("As you come over the bridge on Holt Lane the cottage with the porch is on your right",
     "building", "Holt Lane"),
    ("As you drive along Wick Road the chapel is on your left", "place_of_worship", "Wick Road"),
])
def test_the_subject_after_a_comma_free_as_you_clause_is_sought(text: str, cls: str,
                                                                street: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, (p.target_class, p.target)
    assert (street, "along") in flat_anchors(text), flat_anchors(text)


def test_a_street_still_modifies_a_noun_with_no_article_of_its_own() -> None:
    assert flat_anchors("the red car behind the Canterbury Road warehouses") == [
        ("warehouses", "behind"), ("Canterbury Road", "along")]


@pytest.mark.parametrize("text", [
    "Coming down Fore Street, take the second right after the Spar and the blue car is parked at "
    "the end on the right",
    "Go along Mill Lane, take the first left and the bungalow is at the end",
])
def test_the_end_of_a_counted_turning_is_the_end_of_that_way(text: str) -> None:
    p = parse_instruction(text)
    assert any(a.head_class == "road" and not a.named and a.relation == "at_end_of"
               for a in p.anchors), p.anchors


def test_what_you_pass_is_sought_when_nothing_else_is() -> None:
    p = parse_instruction("Coming along Ash Row you pass the Ash Row Depot right beside the "
                          "road. It's a walled yard, about 900 square metres.")
    assert p.target_name == "Ash Row Depot", (p.target_name, p.target_class)
