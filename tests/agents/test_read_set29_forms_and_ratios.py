"""Held-out set 29's form headings, American words and ratios (issue 11): a later sentence that
opens with a participle of standing ("Parked ...") places the target; a heading with a dash or
a colon ("Location - X.", "Site: X.") says where the target named after it is; "sidewalk" is
where a car stands and "kitty-corner from X" is across from X; "twice as long as the rest" of
a group is its longest. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _anchors(text: str) -> list[tuple[str, str | None, str]]:
    return [(a.phrase, a.head_class, a.relation) for a in parse_instruction(text).anchors]


@pytest.mark.parametrize(("text", "street"), [
    ("Silver estate car. Parked a few metres past the post box on Tanfield Lane", "Tanfield Lane"),
    ("A red pickup. Standing on Quillan Street near the corner", "Quillan Street"),
    ("Target: green taxi. Sitting 20 m along Borrow Lane, facing north", "Borrow Lane"),
])
def test_a_participle_sentence_after_the_target_places_it(text: str, street: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p
    assert (street, "road", "along") in _anchors(text), _anchors(text)


def test_a_participle_sentence_with_its_own_verb_places_another() -> None:
    anchors = _anchors("Red van on Tanfield Lane. Parked beside it is a blue car on Quillan Street")
    assert ("Tanfield Lane", "road", "along") in anchors and \
        not any(ph == "Quillan Street" for ph, _c, _r in anchors), anchors


@pytest.mark.parametrize(("text", "cls", "place", "rel"), [
    ("Location - Hallam Rise Allotments. The small green shed by the water butt", "building",
     "Hallam Rise Allotments", "inside"),
    ("Location: Hallam Rise Allotments. The small green shed by the water butt", "building",
     "Hallam Rise Allotments", "inside"),
    ("Location: Tarnwick Leisure Centre car park. Vehicle: red hatchback in the bays by the road",
     "vehicle", "Tarnwick Leisure Centre", "in_parking_of"),
])
def test_a_location_heading_says_where_the_object_after_it_is(text: str, cls: str, place: str,
                                                              rel: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, p
    assert any(ph == place and r == rel for ph, _c, r in _anchors(text)), _anchors(text)


def test_a_label_set_off_by_a_dash_is_a_field_label() -> None:
    text = "Target - grey van. On Pellow Street by the post box"
    assert parse_instruction(text).target_class == "vehicle"
    anchors = _anchors(text)
    assert ("Pellow Street", "road", "along") in anchors, anchors
    assert not any("Target" in ph for ph, _c, _r in anchors), anchors


def test_a_name_ending_in_a_label_word_before_a_dash_stays_a_name() -> None:
    p = parse_instruction("The Copper Roof - the lawn of about 500 m2 beside the Oriel Cafe.")
    assert (p.target_class, p.target_name) == ("grass", "Copper Roof"), p


@pytest.mark.parametrize("text", [
    "Is that the silver sedan parked on the sidewalk across from the Harlan Bakery?",
    "a red car parked half on the pavement outside the Olney Chapel",
])
def test_the_pavement_a_car_stands_on_is_no_anchor_beside_a_place(text: str) -> None:
    anchors = _anchors(text)
    assert len(anchors) == 1 and anchors[0][2] in ("across_from", "in_front_of"), anchors


@pytest.mark.parametrize("text", [
    "The white pickup kitty-corner from the Marlow Diner",
    "The white pickup catty corner to the Marlow Diner",
])
def test_kitty_corner_from_a_place_is_across_from_it(text: str) -> None:
    assert [(ph, r) for ph, _c, r in _anchors(text)] == [("Marlow Diner", "across_from")], \
        _anchors(text)


@pytest.mark.parametrize(("text", "kind"), [
    ("Of the three grey lorries at the depot it's the one about twice as long as the others",
     "longest"),
    ("Of the five huts by the lake, the one half as big as the rest", "smallest"),
    ("Of the two barns its the one roughly three times the size of the other", "largest"),
    ("Of the cottages on Pell Lane it is the one taller than all the others", "tallest"),
])
def test_a_ratio_against_the_rest_of_the_group_is_its_extreme(text: str, kind: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind, p.superlative


def test_a_ratio_against_a_named_object_is_no_extreme_of_the_group() -> None:
    assert parse_instruction("The car park twice the size of the Corby Road car park"
                             ).superlative is None


def test_a_bowling_alley_is_a_building_no_lane() -> None:
    anchors = _anchors("The grey car in the alley behind the bowling alley on Fenn Street")
    assert ("bowling alley", "building", "behind") in anchors, anchors
    assert ("alley", "road", "along") in anchors, anchors  # Guard: a lone alley is a lane


@pytest.mark.parametrize("text", [
    "Location: behind the Carrow Library. Vehicle: red van.",
    "Where: behind the Carrow Library. A red van with a ladder on top",
])
def test_a_location_heading_of_a_relation_places_the_object_after_it(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p
    assert ("Carrow Library", "behind") in [(ph, r) for ph, _c, r in _anchors(text)], \
        _anchors(text)
