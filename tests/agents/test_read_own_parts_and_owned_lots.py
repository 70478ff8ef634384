"""Heldout35 classes (issue 11).

- A thing the target has, placed in a part of its own ("the garden ..., with a fishpond in the
  middle of its lawn"): both are the target's own detail, no anchor. Read before, "its lawn" was
  a place the target lay inside.
- A car park whose noun names its owning building before its head ("next to the clubhouse
  parking lot", "behind the hotel car park"): the car park is placed, and it is that building's
  (`in_parking_of`), as "the car park of the clubhouse" reads. Read before, the owner was lost.
Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

OWN_PARTS = (
    ("The garden behind Kelby Cottage, with a round fishpond in the middle of its lawn",
     "lawn"),
    ("The park on Mill Lane with a bench at the edge of its pond", "pond"),
    # "the lawn" of a target that holds ground is as much its own
    ("The garden behind Kelby Cottage, with a round fishpond in the middle of the lawn", "lawn"),
    ("The park with a bandstand in the middle of the lawn, next to Quillon Street", "lawn"),
    ("The house on Tamar Lane with a trampoline at the end of the garden", "garden"),
)


@pytest.mark.parametrize(("text", "part"), OWN_PARTS)
def test_a_part_of_the_targets_own_is_no_anchor(text: str, part: str) -> None:
    interp, _ = interpret(text)
    assert all(part not in a.phrase for a in interp.anchors), interp.anchors


@pytest.mark.parametrize("text", [
    "The bench in the middle of the lawn behind Kelby Cottage",
    "The fountain with a bench in the middle of the lawn",  # a fountain holds no lawn
])
def test_a_lawn_that_is_not_its_own_still_places_it(text: str) -> None:
    interp, _ = interpret(text)
    assert any(a.cls == "grass" for a in interp.anchors), interp.anchors


@pytest.mark.parametrize("text", [
    # what "with" gives is the target's own part (its roof, its door): the place after it
    # places the target, not the part, so the garden is where the shed stands
    "Small wooden shed with a red roof at the bottom of the garden behind number 9 Ashcombe Road",
    "A summer house with a blue door at the end of the garden, next to the hedge",
])
def test_a_place_after_the_targets_own_part_places_the_target(text: str) -> None:
    interp, _ = interpret(text)
    assert any(a.phrase.endswith("garden") for a in interp.anchors), interp.anchors


OWNED_LOTS = (
    ("The tennis courts next to the clubhouse parking lot", "building"),
    ("The shed behind the hotel car park on Mill Lane", "building"),
    ("A small playground beside the school car park", "school"),
)


@pytest.mark.parametrize(("text", "owner_cls"), OWNED_LOTS)
def test_a_lots_owner_said_in_its_noun_is_its_owner(text: str, owner_cls: str) -> None:
    interp, _ = interpret(text)
    assert any(a.cls == "parking" for a in interp.anchors), interp.anchors
    assert any(a.relation == "in_parking_of" and a.cls == owner_cls
               for a in interp.anchors), interp.anchors


def test_a_lot_named_by_who_parks_there_has_no_owner() -> None:
    interp, _ = interpret("The shed next to the staff car park")
    assert all(a.relation != "in_parking_of" for a in interp.anchors), interp.anchors
