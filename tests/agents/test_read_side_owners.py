"""Whose side a bare side is (issue 11): in "the shed with a red roof is on the north side" the
side is said of the shed, not of its roof, so the target is south of the shed. Invented
sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors


def test_a_side_said_of_a_noun_with_a_with_phrase_is_that_nouns() -> None:
    anchors = flat_anchors("The lawn next to the school, the shed with a red roof is on the "
                           "north side")
    assert ("shed", "south_of") in anchors, anchors


@pytest.mark.parametrize(("text", "expected"), [
    ("the old mill, on the north side there is a bakery", ("bakery", "south_of")),
    ("the old mill, at east side is the Elm Road", ("Elm Road", "west_of")),
])
def test_a_fronted_side_places_its_object_on_the_targets_side(
        text: str, expected: tuple[str, str]) -> None:
    anchors = flat_anchors(text)
    assert expected in anchors, anchors


def test_a_fronted_side_that_places_the_target_gives_no_anchor() -> None:
    assert flat_anchors("On the left there is a small white house") == []


@pytest.mark.parametrize("text", [
    "a yellow cottage facing Elm Road, behind it the small garden",
    "a yellow cottage facing Elm Road, and behind it is the small garden",
])
def test_a_clause_opening_with_a_relation_to_it_places_its_object(text: str) -> None:
    anchors = flat_anchors(text)
    assert ("small garden", "in_front_of") in anchors, anchors


def test_the_group_the_target_belongs_to_is_no_anchor() -> None:
    anchors = flat_anchors("a blue house, 3rd from the right in the row of 6 cottages on Elm Road")
    assert anchors == [("Elm Road", "along")], anchors
