"""One of a whole's parts picked against the others (issue 11): "the northern of the two towers
of X" is X's tower that lies farther north, inside X, even where both stand on X's east side.
Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


@pytest.mark.parametrize(("text", "target", "whole"), [
    ("The northern of the two towers of Holm Chapel.", "tower", "Holm Chapel"),
    ("the left one of the two wings of Marlow House", "house", "Marlow House"),
    ("the taller of the two towers of Holm Chapel", "tower", "Holm Chapel"),
    ("the eastern of Holm Chapel's two towers", "tower", "Holm Chapel"),
])
def test_a_part_picked_of_a_wholes_parts_is_sought_inside_it(text: str, target: str,
                                                              whole: str) -> None:
    """Before: the group ('two towers', count 2) or the whole itself was sought, near X."""
    p = parse_instruction(text)
    assert p.target == target and p.count == 1, (p.target, p.count)
    assert [(a.phrase, a.relation) for a in p.anchors] == [(whole, "inside")], p.anchors


def _chapel() -> list:
    """A chapel long east-west, its two towers flanking its east front (both east of its middle),
    a house north of it."""
    tower = {"man_made": "tower", "tower:type": "bell_tower", "building:part": "yes"}
    return [
        tagged("w:chapel", box(0, 0, 80, 40), building="church", amenity="place_of_worship",
               name="Holm Chapel"),
        tagged("w:ntower", box(70, 28, 80, 38), name="Nordturm", **tower),
        tagged("w:stower", box(70, 2, 80, 12), name="Suedturm", **tower),
        tagged("w:house", box(30, 60, 50, 80), building="house"),
    ]


@pytest.mark.parametrize(("text", "expected"), [
    ("The northern of the two towers of Holm Chapel.", "w:ntower"),
    ("the southern one of the two towers of Holm Chapel", "w:stower"),
    ("the northern of Holm Chapel's two towers", "w:ntower"),
])
def test_the_part_on_the_side_said_of_the_others_leads(text: str, expected: str) -> None:
    """Before: any building near the chapel; the side ranked nothing."""
    interp, parse = interpret(text)
    g = ground(interp, parse, world(_chapel(), f"fixl37c-part-picks-{expected}"), seed=0,
               instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]
    assert "satisfies all" in g.candidates[0].justification, g.candidates[0]
