"""Nouns of one English-speaking region that name a class of the map or a vehicle (issue 11):
an Australian "ute" is a pickup truck. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_ute_is_a_pickup_truck() -> None:
    p = parse_instruction("the red ute in the driveway of the corner house, a silver car behind it")
    assert (p.target_class, p.attributes.get("colour"), p.attributes.get("vehicle_type")) == (
        "vehicle", "red", "truck"), p
