"""A greenhouse is an object of the map (building=greenhouse), not a word outside the
vocabulary (read30b's leftover: "the greenhouse behind the yellow house" had no target class,
so nothing was sought). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", ["the greenhouse behind the yellow house on Marlow Road",
                                  "Find the small glasshouse at the end of Marlow Road."])
def test_a_greenhouse_is_a_building_of_that_kind(text: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == ("building", "greenhouse"), p


def test_a_greenhouse_anchor_is_one_too() -> None:
    """"the shed next to the greenhouse": the shed sought, by a greenhouse."""
    p = parse_instruction("the shed next to the greenhouse in Marlow Park")
    assert (p.target_class, p.target_subtype) == ("building", "shed"), p
    assert any(a.phrase == "greenhouse" and (a.head_class, a.head_subtype) ==
               ("building", "greenhouse") for a in p.anchors), p.anchors
