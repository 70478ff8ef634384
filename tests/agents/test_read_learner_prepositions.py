"""Prepositions as English learners write them (issue 11): "in the left of X" (to the left
of), "next of X" (next to), "faced to X" (facing), "between of A and B", "on the street side of
X" (along X). Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors


@pytest.mark.parametrize(("text", "expected"), [
    ("the grey van in the left of the bakery", [("bakery", "left_of")]),
    ("the grey van in the right of the bakery", [("bakery", "right_of")]),
    ("the grey van parked next of the bakery", [("bakery", "next_to")]),
    ("the small house faced to Elm Road", [("Elm Road", "facing")]),
    ("the small house between of the bakery and the pub", [("bakery", "between"),
                                                           ("pub", "between")]),
    ("the grey van parked on the street side of Elm Road", [("Elm Road", "along")]),
])
def test_a_learners_preposition_reads_as_meant(text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


@pytest.mark.parametrize("text", [
    "the small shed in the backyard of the white house",
    "the small shed in backyard of the white house",  # the article left out
])
def test_the_backyard_of_a_house_is_behind_it(text: str) -> None:
    assert flat_anchors(text) == [("white house", "behind")], flat_anchors(text)
