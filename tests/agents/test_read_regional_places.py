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


@pytest.mark.parametrize("text", [
    "White ute on the footpath outside Ormsby Bakery on Tallow Road",
    "Red hatchback parked up on the path beside Ormsby Bakery",
])
def test_a_vehicle_on_the_footpath_beside_a_place_is_on_its_pavement(text: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle", i
    assert "Ormsby Bakery" in [a.phrase for a in i.anchors], i
    assert not any(a.phrase in ("footpath", "path") for a in i.anchors), i


@pytest.mark.parametrize(("text", "phrase"), [
    ("Red car on the footpath", "footpath"),  # the only place said: kept
    ("The tree beside the footpath behind Ormsby Church", "footpath"),  # no vehicle
])
def test_a_footpath_stays_an_anchor_where_it_is_the_place(text: str, phrase: str) -> None:
    i, _p = interpret(text)
    assert phrase in [a.phrase for a in i.anchors], i
