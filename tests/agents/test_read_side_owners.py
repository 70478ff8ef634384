"""Whose side a bare side is (issue 11): in "the shed with a red roof is on the north side" the
side is said of the shed, not of its roof, so the target is south of the shed. Invented
sentences."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors


def test_a_side_said_of_a_noun_with_a_with_phrase_is_that_nouns() -> None:
    anchors = flat_anchors("The lawn next to the school, the shed with a red roof is on the "
                           "north side")
    assert ("shed", "south_of") in anchors, anchors
