"""Reading leftovers of issue 11: an object noun taken back for another ('a black motorbike? no,
a small black car, parked ...'): the speaker means the second, the first is neither the target
nor a place beside it; and 'motorbike' / 'motorcycle' are vehicles, seen from above as any
two-wheeler is. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text, sub, colour", [
    ("a grey scooter? no, a small grey car, parked outside number 4 on Tamar Lane", "car", "gray"),
    ("a red motorbike? no, a white van, by the Crown Inn on Quillon Street", "van", "white"),
    ("the blue van, no wait, the blue car in front of the Orrin Library", "car", "blue"),
])
def test_a_vehicle_noun_taken_back_gives_way_to_the_one_said_after(
        text: str, sub: str, colour: str) -> None:
    interp, parsed = interpret(text)
    assert interp.target_class == "vehicle", interp
    assert interp.target_subtype == sub, interp
    assert interp.attributes.get("colour") == colour, interp
    assert all(a.head_class != "vehicle" for a in parsed.anchors), parsed.anchors


@pytest.mark.parametrize("text", [
    "the red motorbike parked outside the Crown Inn",
    "a black motorcycle by the bins behind Tamar House",
    "the two motorbikes beside the Orrin Library",
])
def test_a_motorbike_is_a_vehicle(text: str) -> None:
    interp, _p = interpret(text)
    assert interp.target_class == "vehicle", interp
