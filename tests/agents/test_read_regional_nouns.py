"""Nouns of one English-speaking region that name a class of the map or a vehicle (issue 11):
an Australian "ute" is a pickup truck. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_ute_is_a_pickup_truck() -> None:
    p = parse_instruction("the red ute in the driveway of the corner house, a silver car behind it")
    assert (p.target_class, p.attributes.get("colour"), p.attributes.get("vehicle_type")) == (
        "vehicle", "red", "truck"), p


def test_an_oval_is_a_sports_ground_and_before_a_noun_a_shape() -> None:
    p = parse_instruction("the cricket oval behind the school")
    assert (p.target_class, p.target_subtype) == ("pitch", "cricket"), p
    p = parse_instruction("an oval building behind the school")
    assert (p.target_class, p.attributes.get("shape")) == ("building", "round"), p
