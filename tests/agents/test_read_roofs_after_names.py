"""A roof said after a named anchor is the target's (synthetic demo-v1 000, porto_centre-v1 004
and 016: "The building right next to Obra Social Diocesana that has a green gable roof"). A name
picks its object with no description, so "that has / with <a roof>" after it describes the
building sought; the reading gave it to the name, sought a building of no roof, and the map's
three neighbours tied (committed one 23 m off). After a generic anchor the clause may still pick
which one the anchor is, and stays the anchor's. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "The building right next to Varlow Social Club that has a green gable roof",
    "Search for the building right next to Casa Varlow that has a green gable roof",
    "the building beside Varlow House with a green gable roof",
])
def test_a_roof_after_a_name_is_the_targets(text: str) -> None:
    p = parse_instruction(text)
    assert (p.attributes.get("roof_colour"), p.attributes.get("roof_shape")) == (
        "green", "gable"), p.attributes
    assert [(a.phrase, a.relation) for a in p.anchors][0][1] == "next_to", p.anchors


def test_a_roof_after_a_generic_anchor_stays_the_anchors() -> None:
    p = parse_instruction("the house next to the church that has a green roof")
    assert "roof_colour" not in p.attributes, p.attributes
