"""Cross-sentence references (issue 11, held-out set 27's run-ons): a thing introduced in one
sentence with no class ("There's a tall grey one ...") and pointed back to in a later one ("That
red one is the house I mean", "from it"): the target's class comes from the pointer, its
describing words and places from the sentence that introduced it, and the one it is set
against ("Behind it ...", "Across the water from it ...") is an anchor whose own places locate
the target through it; so does a thing of no map class pointed back to ("a gap ... that gap").
A route sentence before with no end ("walk north up X for a bit") leaves the target by its road.
Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "attrs", "anchors"), [
    ("Theres a tall grey one on the corner of Melling Street and its not that. Behind it theres "
     "a low one with a red roof. That red one is the house I mean", "building",
     {"roof_colour": "red"}, {"tall grey one": "behind", "Melling Street": "at_corner_of"}),
    ("There is a big white one beside the river near Kelso Road but its not that. Across the "
     "water from it there is a narrow one with a green roof. That green one is the building we "
     "want", "building", {"roof_colour": "green", "size": "narrow"},
     {"big white one": "across_from", "water": "across_from", "Kelso Road": "near"}),
])
def test_a_one_pointed_back_to_takes_the_pointers_class(text: str, cls: str,
                                                        attrs: dict[str, str],
                                                        anchors: dict[str, str]) -> None:
    """Before: "one" was no mention, so the pointer's noun ("the house") was the whole target,
    with no describing words and no places."""
    p = parse_instruction(text)
    assert p.target_class == cls, p.target
    for k, v in attrs.items():
        assert p.attributes.get(k) == v, p.attributes
    got = dict(flat_anchors(text))
    assert got == anchors, got


def test_the_one_ruled_out_is_no_target_without_a_pointer() -> None:
    """Guard: with no pointer, "a small one" is still no mention, and the shed named is sought."""
    p = parse_instruction("Theres a small one by the gate. The shed behind the pond is the one")
    assert p.target_class == "building", p.target
    assert "small" not in p.target, p.target


@pytest.mark.parametrize(("text", "anchors"), [
    ("Past the bakery there's a patch between the sheds. The small tree growing in that patch is "
     "the one", {"bakery": "near", "sheds": "between"}),
    ("Behind the library there is a gap between the garages. The narrow path through that gap "
     "is the one", {"library": "behind", "garages": "between"}),
])
def test_that_noun_of_no_class_points_back_to_where_it_was_put(text: str,
                                                               anchors: dict[str, str]) -> None:
    """Before: "that patch" / "that gap" names no map object, so the places the sentence before
    put it at were lost and the target had no anchor."""
    got = dict(flat_anchors(text))
    assert got == anchors, got


@pytest.mark.parametrize(("text", "road", "relation"), [
    ("Walk north up Tarrant Road for a bit. The little lane on the left after the chapel is the "
     "one", "Tarrant Road", "next_to"),
    ("Head south down Corby Street for a while. Its the blue car outside the bakery",
     "Corby Street", "along"),
])
def test_a_way_with_no_end_leaves_the_target_by_its_road(text: str, road: str,
                                                        relation: str) -> None:
    """Before: a way with no end ("walk up X for a bit") gave no anchor, and "north up X" was
    no way at all; a road sought off it meets it (next_to), anything else is along it."""
    got = dict(flat_anchors(text))
    assert got.get(road) == relation, got


def test_a_way_that_turns_into_another_road_leaves_the_first() -> None:
    """Guard: "Walk up A and turn into B": the target is along B, not A."""
    got = dict(flat_anchors("Walk up Tarrant Road and turn into Mill Lane. The shop on the left "
                            "is the one"))
    assert got == {"Mill Lane": "along"}, got
