"""Reading class of issue 11: a shade said "off" a colour in two words ("off white", no hyphen)
is the colour "off-white" is, not "off" a place; a way named so keeps its name ("just off white
lane" in a lower-case text). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "colour"), [
    ("The off white bungalow on the corner of Tarrow Street.", "building", "white"),
    ("off white hatchback parked by the post box on kelling road", "vehicle", "white"),
    ("An off black van beside the garages behind Pellow Court.", "vehicle", "black"),
])
def test_off_and_a_colour_is_the_shade(text: str, cls: str, colour: str) -> None:
    p = parse_instruction(text)
    hyphened = parse_instruction(text.replace("off ", "off-").replace("Off ", "Off-"))
    assert p.target_class == cls, (p.target, p.target_class)
    assert p.attributes.get("colour") == colour, p.attributes
    assert p.attributes == hyphened.attributes
    assert [a.phrase for a in p.anchors] == [a.phrase for a in hyphened.anchors]


def test_a_way_named_white_is_still_off_it() -> None:
    p = parse_instruction("the little shed just off white lane")
    assert p.target_class == "building"
    assert "white lane" in [a.phrase for a in p.anchors]
