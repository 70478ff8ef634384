"""A miniature golf course said the ways people say it ("the mini golf", "minigolf", "crazy
golf", "adventure golf"): OSM maps it as leisure=miniature_golf, which the prior loads as a
landuse area of that kind. Without the compound the reader found no target at all ("mini" is a
car model, "golf" alone names nothing), so a mission whose target is one never looked for it
(monaco-unseen-v7's class). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "Behind the Hotel Marine, inside Alder Park: the mini golf.",
    "the minigolf by the bandstand",
    "A crazy golf course next to the lido.",
    "the miniature golf at the end of the pier",
    "adventure golf, beside the car park on Quay Road",
])
def test_a_miniature_golf_course_is_the_sought_place(text: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == ("landuse", "miniature_golf"), p


def test_a_mini_said_after_a_colour_is_still_a_car() -> None:
    p = parse_instruction("a silver Mini parked by the golf course")
    assert p.target_class == "vehicle", p
    assert ("landuse", "golf_course") in [(a.head_class, a.head_subtype) for a in p.anchors], \
        p.anchors
