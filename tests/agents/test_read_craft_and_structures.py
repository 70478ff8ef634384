"""Sought objects the vocabulary lacked (issue 11): craft on water (a boat, a dinghy, a kayak) and
an ambulance are vehicles; a weir is a waterway, a mast a point of interest, as the map tags
them. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "colour"), [
    ("the red kayak drifting near the boathouse on the lake", "vehicle", "red"),
    ("a blue dinghy tied up beside the jetty", "vehicle", "blue"),
    ("the green ambulance outside the clinic", "vehicle", "green"),
])
def test_craft_and_ambulances_are_vehicles(text: str, cls: str, colour: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour")) == (cls, colour), p


@pytest.mark.parametrize(("text", "cls"), [
    ("the weir just downstream of the old mill", "waterway"),
    ("a tall mast behind the fire station", "poi"),
])
def test_weirs_and_masts_are_map_objects(text: str, cls: str) -> None:
    assert parse_instruction(text).target_class == cls
