"""Failure classes found by blind set 12 (the plain CityNav annotator register, second set),
each read on invented sentences (issue 11)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "A green shed in the corner of the Mill Street car park.",
    "This is a small kiosk in the far corner of the Orchard Road car park.",
])
def test_the_corner_of_a_car_park_named_after_its_street_is_inside_it(text: str) -> None:
    """"in the corner of the <Street> car park": the car park named after its street is one
    area, and a corner of one area lies inside it (a street's corner is a junction)."""
    anchors = flat_anchors(text)
    assert len(anchors) == 1 and anchors[0][1] == "inside", anchors
    assert anchors[0][0].endswith("car park"), anchors


def test_the_corner_of_two_streets_is_still_their_junction() -> None:
    text = "A green shed at the corner of Mill Street and Orchard Road."
    assert flat_anchors(text) == [("Mill Street", "at_corner_of"),
                                  ("Orchard Road", "at_corner_of")], flat_anchors(text)


@pytest.mark.parametrize("text", [
    "A white car in the front row of the car park behind the swimming baths.",
    "The black car parked in the back row of the car park next to Marsh Lane.",
])
def test_a_row_of_a_car_park_lies_inside_it(text: str) -> None:
    """"in the front / back row of the car park": the part word says which row, and every row
    of the car park lies inside it (not in front of it, behind it or at its end)."""
    anchors = flat_anchors(text)
    assert ("car park", "inside") in anchors, anchors


def test_the_top_deck_of_a_car_park_is_still_on_top_of_it() -> None:
    text = "A black SUV on the top deck of the car park on Fore Street."
    assert flat_anchors(text) == [("car park", "on_top_of"), ("Fore Street", "along")], \
        flat_anchors(text)


@pytest.mark.parametrize(("text", "cls", "shape"), [
    ("A rectangle shaped lawn beside Orchard Road.", "grass", "rectangular"),
    ("The circle shaped pond in Elm Park.", "water", "round"),
    ("A square shaped building on Orchard Road.", "building", "square"),
    ("A triangle-shaped patch of grass at the end of Orchard Road.", "grass", "triangular"),
    ("A kidney shaped pool behind the hotel.", "swimming_pool", "kidney_shaped"),
])
def test_a_shape_noun_before_shaped_is_that_shape(text: str, cls: str, shape: str) -> None:
    """"a rectangle shaped lawn" (spaced or hyphenated, as letter shapes are): the shape noun
    names the shape (rectangle -> rectangular), and the target is still the noun it shapes."""
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("shape")) == (cls, shape), (p.target_class,
                                                                         p.attributes)


@pytest.mark.parametrize("text", [
    "An oddly shaped plot of grass beside Orchard Road.",
    "The lawn beside Orchard Road, which was shaped by the old river.",
])
def test_an_adverb_or_verb_before_shaped_is_no_shape(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "grass" and "shape" not in p.attributes, p.attributes


@pytest.mark.parametrize("text", [
    "This is a netball court next to the Elm Road pavilion. There are three more courts by it.",
    "A pond next to another pond in Elm Park.",
    "The third house on Oak Lane, next to the other houses.",
])
def test_more_objects_of_the_targets_kind_are_lookalikes(text: str) -> None:
    """"two more courts beside it", "another pond", "the other houses": more objects of the
    target's own kind look like it and cannot say where it is, so they are context, no
    anchor."""
    p = parse_instruction(text)
    assert not [a for a in p.anchors if a.head_class == p.target_class], p.anchors
    assert p.context, p.context


def test_an_object_of_another_kind_beside_the_target_is_still_an_anchor() -> None:
    text = "The church next to the other building on Elm Road."
    assert flat_anchors(text) == [("other building", "next_to"), ("Elm Road", "along")], \
        flat_anchors(text)


@pytest.mark.parametrize(("text", "kept"), [
    ("A bowling green with a path around it, behind the Elm Road pavilion.",
     [("pavilion", "behind"), ("Elm Road", "along")]),
    ("A pond with trees around it in Elm Park.", [("Elm Park", "inside")]),
    ("The playground has benches around it, next to Elm Road.", [("Elm Road", "next_to")]),
    ("The church on the square, there are some trees around it.", [("square", "next_to")]),
])
def test_what_runs_around_the_target_is_its_rim_no_anchor(
        text: str, kept: list[tuple[str, str]]) -> None:
    """"a pitch with a running track around it", "there are trees around it": what encircles
    the target lies in the same place (its rim), so it says nothing of where the target is;
    it is context, and the anchors that do locate it stay."""
    assert flat_anchors(text) == kept, flat_anchors(text)
    assert parse_instruction(text).context, parse_instruction(text).context


def test_what_the_target_stands_around_is_still_an_anchor() -> None:
    text = "The benches around the fountain in Elm Park."
    assert ("fountain", "near") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "cls", "size"), [
    ("A long terrace of cottages on Elm Road.", "building", "long"),
    ("The long row of terraced houses along the north side of Elm Road.", "building", "long"),
    ("A small parade of shops at the end of Elm Road.", "shop", "small"),
    ("A large group of trees in Elm Park.", "tree", "large"),
])
def test_what_is_said_of_a_group_is_said_of_the_target(text: str, cls: str, size: str) -> None:
    """"a long terrace of houses", "a small parade of shops": the target is the group of the
    objects after "of", so the size stated of the group is the target's."""
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("size")) == (cls, size), (p.target_class,
                                                                       p.attributes)


def test_a_picked_member_does_not_take_the_groups_size() -> None:
    text = "Behind the mosque there's a long row of brick houses; it is the end one on the right."
    p = parse_instruction(text)
    assert p.target_class == "building" and "size" not in p.attributes, p.attributes
    assert p.attributes.get("material") == "brick", p.attributes
