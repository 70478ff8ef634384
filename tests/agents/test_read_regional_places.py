"""Australian, Irish and Indian English place words (issue 11, heldout32): the servo, a car
yard, the nature strip, the milk bar, cricket nets, a boreen, the petrol bunk, a nullah name
the map's objects as the British and American words for them do. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("Blue van parked out the front of the servo on Tallow Road", "servo", "amenity"),
    ("Red car by the petrol bunk on Tallow Road", "petrol bunk", "amenity"),
    ("Grey car in the car yard on Tallow Road", "car yard", "shop"),
    ("A tree on the nature strip by the post office on Tallow Road", "nature strip", "grass"),
    ("Green bus outside the milk bar on Tallow Road", "milk bar", "shop"),
    ("The red shed near the cricket nets at Ormsby Reserve", "cricket nets", "pitch"),
    ("The cottage halfway along the boreen past Ormsby Church", "boreen", "road"),
    ("The hut next to the nullah behind Ormsby Church", "nullah", "waterway"),
])
def test_a_regional_place_word_is_a_generic_anchor(text: str, phrase: str, cls: str) -> None:
    i, _p = interpret(text)
    found = [a for a in i.anchors if a.phrase == phrase]
    assert found and not found[0].named and found[0].cls == cls, i
