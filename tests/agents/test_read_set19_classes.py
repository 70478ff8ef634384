"""Reading classes of issue 11 found by blind reading set 19. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "name"), [
    ("The blue van in the car park of the Coach and Horses on Elm Road.", "Coach and Horses"),
    ("A white car parked outside the Bus and Anchor, next to a bin.", "Bus and Anchor"),
])
def test_a_pub_name_may_hold_a_vehicle_noun(text: str, name: str) -> None:
    """Before: a word of the vocabulary never joined "the A and B" as one name, so the vehicle
    noun "Coach" was read as a coach (context) and "Horses" alone as the anchor."""
    interp, _ = interpret(text)
    assert name in [a.phrase for a in interp.anchors], interp.anchors


@pytest.mark.parametrize(("text", "street"), [
    ("A small building with a red roof behind Ash House. The road in front of the building is "
     "Elm Street.", "Elm Street"),
    ("A car park at the right side of the building named Oak Hall, the road in front of the car "
     "park is Birch Road. only two cars are parked in it", "Birch Road"),
])
def test_the_road_in_front_of_the_target_is_its_street(text: str, street: str) -> None:
    """Before: the converse of "the road in front of it" put the target behind the named road;
    the street a place fronts is the one it stands along."""
    interp, _ = interpret(text)
    assert (street, "along") in [(a.phrase, a.relation) for a in interp.anchors], interp.anchors


@pytest.mark.parametrize("text", [
    "This is a two storey building with a grey roof on Elm Road. There is a Greggs on the ground "
    "floor.",
    "A tall building on the corner of Oak Lane and Elm Road. There's a Costa on the ground floor.",
])
def test_a_named_place_on_a_floor_with_no_owner_is_in_the_target(text: str) -> None:
    """Before: "the ground floor" is no mention (a storey), so the named shop placed on it was
    no anchor at all; a floor with no owner is the target's own."""
    interp, _ = interpret(text)
    assert [a.relation for a in interp.anchors if a.phrase in ("Greggs", "Costa")] == [
        "contains"], interp.anchors


@pytest.mark.parametrize(("text", "relation"), [
    ("This is the footpath that goes round the left side of the church.", "left_of"),
    ("The narrow path that runs round the back of the school.", "behind"),
])
def test_round_after_a_verb_of_extent_is_around(text: str, relation: str) -> None:
    """Before: "round" (British "around") was no relation, so the way going round a side of
    a place had no anchor, or only what followed ("to the back")."""
    interp, _ = interpret(text)
    assert [a.relation for a in interp.anchors] == [relation], interp.anchors


@pytest.mark.parametrize("text", [
    "Standing in front of the church, this is the small road that goes round the left side of "
    "it to the back.",
    "Standing in front of Ash House, it is the path along the left side of it.",
])
def test_where_the_viewer_stands_gives_way_to_the_stated_side(text: str) -> None:
    """Before: an opening "Standing in front of X," was read as the target's own relation (in
    front of X), and the side of X the sentence then states was lost; where the viewer stands
    is a view frame, as "If you stand in front of X, ..." already was."""
    interp, _ = interpret(text)
    assert [a.relation for a in interp.anchors] == ["left_of"], interp.anchors


def test_a_couple_of_is_a_quantity_not_a_coupe() -> None:
    """Before: "couple" was no word of the vocabulary, so the spelling guess made it one slip of
    "coupe" and the car sought was read as a coupe."""
    interp, _ = interpret("There are a couple of cars in the car park behind the bank; it is "
                          "the blue one.")
    assert (interp.target_class, interp.target) == ("vehicle", "cars"), interp
