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
