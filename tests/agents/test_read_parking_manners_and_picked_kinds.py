"""A short-hand writer's vehicles and buildings (heldout34's register; invented sentences): a
verb of how a vehicle is parked right after it ("Red SUV backed into ...") ends the noun phrase,
no word of a name; a list of vehicles of different kinds closed by "; it's the X" seeks the X
listed (its own colour); a roof-shape participle before a building noun ("a gabled cottage")
says its roof's shape."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "colour", "vehicle_type", "anchor"), [
    ("Red SUV backed into the last space of the Crowmere Inn car park", "red", "suv",
     "Crowmere Inn"),
    ("Grey MPV nosed in beside the skip behind Dunlow Hall", "gray", "van", "Dunlow Hall"),
    ("White Ford reversed in against the fence in the Tallow Arms car park", "white", None,
     "Tallow Arms"),
])
def test_a_parking_verb_after_a_capitalised_vehicle_ends_it(
        text: str, colour: str, vehicle_type: str | None, anchor: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "vehicle", (p.target_class, p.target)
    assert p.attributes.get("colour") == colour, p.attributes
    assert p.attributes.get("vehicle_type") == vehicle_type, p.attributes
    assert [a.phrase for a in p.anchors] == [anchor], [a.phrase for a in p.anchors]


@pytest.mark.parametrize(("text", "colour", "vehicle_type"), [
    ("3 grey cars & a green van parked outside Hollin Forge; it's the van", "green", "van"),
    ("Two red hatchbacks and a black pickup in the yard of Brackly Mill, it's the pickup",
     "black", "truck"),
    # the member's noun alone ("the estate") is no vehicle mention: the listed one by its noun
    ("Two silver hatchbacks and a red estate on the drive of Merrow House, it is the estate",
     "red", None),
])
def test_a_kind_picked_from_a_listed_group_in_the_same_sentence(
        text: str, colour: str, vehicle_type: str | None) -> None:
    p = parse_instruction(text)
    assert p.count == 1, p.count
    assert p.attributes.get("colour") == colour, p.attributes
    assert p.attributes.get("vehicle_type") == vehicle_type, p.attributes


def test_a_group_alone_stays_the_target() -> None:
    """No pick by kind: the plural target is kept ("it's the" names none of the listed)."""
    p = parse_instruction("2 white vans parked outside Hollin Forge; it's the yard one")
    assert p.attributes.get("colour") == "white", p.attributes


@pytest.mark.parametrize(("text", "shape"), [
    ("Gabled cottage w/ a slate roof at the end of Pitter Lane", "gable"),
    ("A hipped bungalow on the corner of Brenn Rd and Alder St", "hip"),
])
def test_a_roof_shape_participle_before_a_building_is_its_roofs(text: str, shape: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "building" and p.attributes.get("roof_shape") == shape, \
        p.attributes
