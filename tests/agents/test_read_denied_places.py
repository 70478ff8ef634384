"""A place the target is said not to stand by ("the tree at the back of the hall, not behind the
church itself") is no anchor of it (issue 11, heldout32 #21); one an "it" points back to after
it still places the target. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "kept", "denied"), [
    ("The shed behind the bank, not behind the school, on Tallow Lane", "bank", "school"),
    ("The tree next to the library not next to the church itself on Tallow Lane", "library",
     "church"),
])
def test_a_place_said_after_not_is_no_anchor(text: str, kept: str, denied: str) -> None:
    i, _p = interpret(text)
    phrases = [a.phrase for a in i.anchors]
    assert kept in phrases and denied not in phrases, i


@pytest.mark.parametrize("text", [
    "Blue car parked not in front of Ormsby Bakery but opposite it",
    "The shed not far from Ormsby Church",
])
def test_a_place_pointed_back_to_or_a_not_phrase_stays(text: str) -> None:
    i, _p = interpret(text)
    assert [a.phrase for a in i.anchors] == [
        "Ormsby Bakery" if "Bakery" in text else "Ormsby Church"], i
