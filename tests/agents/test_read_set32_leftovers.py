"""Leftovers of held-out set 32's reading (issue 11), one failure class per test, on invented
sentences: a ramp for skating is the skateboard pitch, no motorway slip road; what a garden
(a community garden, an allotment) is said to have in it is its own feature, the "the" of a
thing it has included; a colour said of a boundary wall ("a red compound wall") is the wall's,
not the target's; coloured glass on a building's front is its walls' colour."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "The small car park between Harrowby Library and the skate ramp",
    "the bench beside the skateboard ramp in Lowther Fields",
])
def test_a_skate_ramp_is_the_skateboard_pitch(text: str) -> None:
    i, _p = interpret(text)
    ramps = [a for a in i.anchors for a in (a, a.second) if a is not None and "ramp" in a.phrase]
    assert ramps and all((a.cls, a.subtype) == ("pitch", "skateboard") for a in ramps), i


@pytest.mark.parametrize("text", [
    "the community garden with the green shed in it, behind Harlow Court",
    "Behind Harlow Court, the allotment with a shed in it",
])
def test_what_a_garden_has_in_it_is_its_own(text: str) -> None:
    i, p = interpret(text)
    assert [a.phrase for a in i.anchors] == ["Harlow Court"], i
    assert any("shed" in c for c in p.context), p


def test_a_shed_a_garden_stands_by_is_still_a_place() -> None:
    i, _p = interpret("the community garden next to the shed, behind Harlow Court")
    assert ("shed", "next_to") in [(a.phrase, a.relation) for a in i.anchors], i
