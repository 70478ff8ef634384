"""Targets stated late (issue 11, held-out set 6, class A): a landmark name opens the text and
a later sentence introduces the sought object ("X is on the corner. Next door, there's a ..."),
a side phrase opening that sentence places it against the landmark, and the walls stated in a
clause of their own ("its front is painted yellow"). Invented sentences, one failure class per
test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_landmark_name_first_and_the_target_introduced_later() -> None:
    text = "Costa is at the end of Elm Road. Next door, there's a tall brick building."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("size"), p.attributes.get("material")) == (
        "building", "tall", "brick"), p
    assert ("Costa", "next_door") in flat_anchors(text), flat_anchors(text)


def test_a_name_that_opens_the_text_stays_the_target_without_a_new_object() -> None:
    """Guard: with no object introduced later, the opening name is the one sought."""
    p = parse_instruction("Lasipalatsi is on Mannerheimintie. It is a low white building.")
    assert p.target_name == "Lasipalatsi", p


def test_walls_coloured_in_a_clause_of_their_own() -> None:
    p = parse_instruction("The narrow house on Mill Lane. Its roof is grey, its walls are "
                          "painted blue.")
    assert (p.attributes.get("roof_colour"), p.attributes.get("wall_colour")) == (
        "gray", "blue"), p.attributes


def test_that_one_after_a_dash_points_back_at_the_object_before() -> None:
    p = parse_instruction("The row of shops on King Street. The last unit, next to the bank, is a "
                          "narrow blue shop with a flat roof - that one.")
    assert (p.target_class, p.attributes.get("size"), p.attributes.get("colour")) == (
        "shop", "narrow", "blue"), p


def test_where_a_route_ends_locates_the_target() -> None:
    text = "Drive north until Church Lane ends. The grey bungalow there - that one."
    p = parse_instruction(text)
    assert p.target_subtype == "house", p.target
    assert ("Church Lane", "at_end_of") in flat_anchors(text), flat_anchors(text)


def test_a_vehicle_said_later_in_the_place_named_first_is_sought() -> None:
    text = ("Car park next to the Odeon cinema. From the entrance, it's the second row, third car "
            "from the right: a silver van.")
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("vehicle_type"), p.attributes.get("colour")) == (
        "vehicle", "van", "silver"), p
    assert ("Car park", "inside") in flat_anchors(text), flat_anchors(text)


def test_a_place_named_first_stays_the_target_without_a_vehicle_said_later() -> None:
    """Guard: "it's" a place attribute, no vehicle: the car park is still sought."""
    p = parse_instruction("Car park next to the Odeon cinema. It's the small one with trees.")
    assert p.target_class == "parking", p.target


def test_a_place_after_a_locative_inversion_in_a_route_is_sought() -> None:
    text = ("Walk along the towpath until it meets the river; a little further on, on the far "
            "bank, stands a tall brick factory with a flat roof.")
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype, p.attributes.get("material")) == (
        "building", "industrial", "brick"), p
    anchors = flat_anchors(text)
    assert ("river", "near") in anchors and ("towpath", "along") in anchors, anchors
    assert not any("bank" in ph for ph, _r in anchors), anchors  # the river's bank, no bank


def test_what_a_route_opening_the_sentence_follows_is_near_the_target() -> None:
    text = "Follow the old canal east; just past the lock, is a white mill."
    assert ("old canal", "near") in flat_anchors(text), flat_anchors(text)


def test_a_street_named_after_a_place_stays_one_street_name() -> None:
    """Guard: "mill" is a building now, but "mill lane" is still one street."""
    assert [ph for ph, _r in flat_anchors("a red van at the corner of mill lane and church st")] \
        == ["mill lane", "church st"]


def test_an_opening_relation_with_no_object_but_it_refers_to_the_sentence_before() -> None:
    text = "The Crown is on the left. Behind it, there's a yellow garage."
    assert flat_anchors(text) == [("Crown", "behind")], flat_anchors(text)
    text = "Boots is at the corner. Opposite, there's a tall grey block of flats."
    assert flat_anchors(text) == [("Boots", "across_from")], flat_anchors(text)


def test_a_named_street_first_holds_the_vehicle_said_later() -> None:
    text = "Elm Street, outside the bakery. It's the red car by the lamp post."
    p = parse_instruction(text)
    assert (p.target_class, p.target_name) == ("vehicle", None), p
    assert ("Elm Street", "along") in flat_anchors(text), flat_anchors(text)
