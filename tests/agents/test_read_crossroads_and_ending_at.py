"""A thing "at the crossroads" / "at the junction" stands on a corner of the meeting ways, and a
way "ending at X" meets X at its end, beside it, as one that "leads to X" does (issue 11,
heldout32 #6 #29). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "phrase"), [
    ("The house at the crossroads in Ormsby", "crossroads"),
    ("The shop at the junction in Ormsby", "junction"),
])
def test_at_a_crossing_of_ways_is_at_its_corner(text: str, phrase: str) -> None:
    i, _p = interpret(text)
    assert [a.relation for a in i.anchors if a.phrase == phrase] == ["at_corner_of"], i


@pytest.mark.parametrize(("text", "phrase"), [
    ("A gravel lane ending at the village green behind Ormsby Church", "village green"),
    ("The lane that ends at the church in Ormsby", "church"),
])
def test_a_way_ending_at_a_place_is_beside_it(text: str, phrase: str) -> None:
    i, _p = interpret(text)
    assert [a.relation for a in i.anchors if a.phrase == phrase] == ["next_to"], i
