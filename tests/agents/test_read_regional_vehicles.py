"""Australian and Indian English vehicle words (issue 11, heldout32): a 4WD is an SUV, a tempo
or an auto-rickshaw a vehicle of no type of ours; a model said with its colour ("Grey
Innova", "Silver Scorpio", "White Alto") or as what the car is ("I reckon it's a Commodore")
names the vehicle sought, never an anchor. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "vtype"), [
    ("Brown 4WD in front of Ormsby Bakery", "suv"),
    ("Yellow tempo in front of Ormsby Bakery", None),
    ("Red auto-rickshaw in front of Ormsby Bakery", None),
])
def test_a_regional_vehicle_word_names_a_vehicle(text: str, vtype: str | None) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("vehicle_type") == vtype, i


@pytest.mark.parametrize(("text", "vtype"), [
    ("Grey Innova parked by Ormsby Bakery", "van"),
    ("Silver Scorpio parked by Ormsby Bakery", "suv"),
    ("White Alto near Ormsby Bakery", None),
    ("Blue car outside Ormsby Bakery, I reckon its a Commodore", None),
    ("Grey car outside Ormsby Bakery, I think it's a Corolla", None),
])
def test_a_regional_model_is_the_vehicle_not_an_anchor(text: str, vtype: str | None) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("vehicle_type") == vtype, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Bakery"], i
