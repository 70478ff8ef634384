"""A named place's own gates and parking bays ("the Corby School gates", "in the parking bays in
front of X"): details of the place, neither part of its name nor an object of their own, so
the place itself is the anchor (heldout31 #14, #24; invented sentences)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of


@pytest.mark.parametrize(("text", "phrase", "relation"), [
    ("red car parked at the Corby School gates", "Corby School", "near"),
    ("the bench just inside the Wetherly Park gates", "Wetherly Park", "inside"),
])
def test_the_gates_of_a_named_place_are_its_own(text: str, phrase: str, relation: str) -> None:
    got = anchors_of(text)
    assert (phrase, relation) in [(p, r) for p, r, _c in got], got


@pytest.mark.parametrize("text", [
    "the grey van in the parking bays in front of Dunmore Bakery",
    "silver car in the parking bay behind the Plough Inn",
])
def test_parking_bays_are_no_anchor_of_their_own(text: str) -> None:
    got = anchors_of(text)
    assert [c for _p, _r, c in got if c == "parking"] == [] and len(got) == 1, got
