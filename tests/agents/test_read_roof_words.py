"""Roof words between a colour and "roof" (issue 11): in "with green dome roof" or "with grey
slate gable roof" (the article left out) the colour is the roof's, not the walls'. A storey
named after the ground ("on ground floor", "at ground level") is no patch of grass. Invented
sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "the chapel with green dome roof beside the pond",
    "the chapel with green slate dome roof beside the pond",
])
def test_a_colour_before_a_roof_compound_is_the_roofs(text: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get("roof_colour") == "green", p.attributes
    assert "wall_colour" not in p.attributes and "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize("text", [
    "the office block with a cafe on ground floor, near the station",
    "the office block with a cafe at ground level, near the station",
])
def test_a_ground_storey_is_no_anchor(text: str) -> None:
    anchors = anchors_of(text)
    assert [p for p, _r, _c in anchors] == ["station"], anchors


def test_a_roof_shape_named_after_the_roof_is_the_roofs() -> None:
    p = parse_instruction("the cottage with grey slate roof hipped style, near the church")
    assert (p.attributes.get("roof_colour"), p.attributes.get("roof_shape")) == ("gray", "hip"), \
        p.attributes
