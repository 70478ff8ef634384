"""Descriptions written loosely or in English as a second language (issue 11, held-out set 5):
a spare "of" after a relation word, "in front" without "of", the bare verb "park" after "is", a
colour predicated of the roof ("the roof is brown colour"), compounds whose first word is a
vehicle ("car wash"), everyday shop and hut nouns, and "the X of Y" anchors. Invented sentences,
one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


def _anchors(text: str) -> list[tuple[str, str | None, str]]:
    return [(a.phrase, a.head_class, a.relation) for a in parse_instruction(text).anchors]


@pytest.mark.parametrize(("text", "rel"), [
    ("The house which is white, it is stand beside of the small church.", "next_to"),
    ("A yellow van is waiting near of the petrol station.", "near"),
    ("the shed behind of the big barn", "behind"),
])
def test_a_spare_of_after_a_relation_word_keeps_its_object(text: str, rel: str) -> None:
    anchors = _anchors(text)
    assert [r for _p, _c, r in anchors] == [rel], anchors


def test_in_front_without_of_takes_its_object() -> None:
    anchors = _anchors("The red car, it waits in front the library, near the big tree.")
    assert ("library", "amenity", "in_front_of") in anchors, anchors


def test_park_after_is_is_the_verb_not_a_park() -> None:
    anchors = _anchors("The grey car is park to the left, near the bank.")
    assert anchors == [("bank", "amenity", "near")], anchors


def test_a_colour_predicated_of_the_roof_is_the_roofs() -> None:
    p = parse_instruction("The house which have two floor and the roof is red colour, near the "
                          "school.")
    assert p.attributes.get("roof_colour") == "red", p.attributes
    assert "colour" not in p.attributes and "wall_colour" not in p.attributes, p.attributes


@pytest.mark.parametrize(("text", "cls"), [
    ("the car wash with a green roof next to the pub", "amenity"),
    ("a bus shelter beside the church", "amenity"),
    ("the post office on the corner, with a flat roof", "amenity"),
])
def test_a_vehicle_word_before_a_place_noun_names_the_place(text: str, cls: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls, (p.target_class, p.target)


@pytest.mark.parametrize(("text", "cls"), [
    ("a black cab facing the bakery", "shop"),
    ("the silver car next to the gym", "building"),
    ("a white van outside the florist", "shop"),
])
def test_everyday_shop_and_sports_nouns_are_anchors(text: str, cls: str) -> None:
    anchors = _anchors(text)
    assert [c for _p, c, _r in anchors] == [cls], anchors


def test_a_small_hut_is_a_building_target() -> None:
    p = parse_instruction("the small wooden hut beside the pond")
    assert (p.target_class, p.attributes.get("size")) == ("building", "small"), p


def test_the_owner_of_an_anchor_is_an_anchor_too() -> None:
    anchors = _anchors("a red bus parked next to the library of the college on Mill Road")
    assert [(c, r) for _p, c, r in anchors] == [("amenity", "next_to"), ("school", "near"),
                                                ("road", "along")], anchors


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("the red truk beside the shed", "vehicle", "truck"),
    ("the grey buildng opposite the church", "building", None),
    ("the small shcool next to the park", "school", None),
])
def test_a_slip_of_an_object_noun_after_an_article_is_the_noun(
        text: str, cls: str, sub: str | None) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == (cls, sub), (p.target_class, p.target_subtype)


def test_a_slipped_anchor_noun_keeps_its_class() -> None:
    anchors = _anchors("the blue van in the middle of the feild, next to the shed")
    assert [(c, r) for _p, c, r in anchors] == [("grass", "inside"), ("building", "next_to")]


def test_an_unknown_capitalised_word_is_no_slip() -> None:
    """Guard (passes before and after): a name one letter from a noun stays a name."""
    anchors = _anchors("the red car outside the Hostel Lane garage")
    assert not any(ph == "Hostel" and c == "building" for ph, c, _r in anchors), anchors


def test_a_bare_field_is_open_land_and_a_sports_field_a_pitch() -> None:
    assert _anchors("the white horse box in the field next to the barn")[0][1] == "grass"
    assert _anchors("the minibus beside the football field")[0][1] == "pitch"


def test_park_after_is_without_a_vehicle_is_the_noun() -> None:
    p = parse_instruction("This is park next to the river, with a pond.")
    assert p.target_class == "park", p.target_class
