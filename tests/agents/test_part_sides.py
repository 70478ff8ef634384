"""A whole's part named by a side of two compass points (issue 11): "the north-eastern tower of
X", "the north eastern wing of X", "the south-western of the two towers of X". Invented
sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


@pytest.mark.parametrize(("text", "relations", "side"), [
    ("the north-eastern tower of Holm Chapel", {("Holm Chapel", "inside")}, "northeast"),
    ("the north eastern wing of Marlow House", {("Marlow House", "inside")}, "northeast"),
    ("the southwestern tower of Holm Chapel", {("Holm Chapel", "inside")}, "southwest"),
    ("the south-western of the two towers of Holm Chapel", {("Holm Chapel", "inside")},
     "southwest"),
])
def test_a_two_point_side_places_the_part_of_the_whole(text: str, relations: set,
                                                        side: str) -> None:
    """Before: the part noun with its side took X as an anchor 'near' only (or sought X). The
    side is the side within X, counted from it (fixl38b)."""
    p = parse_instruction(text)
    assert p.target_class == "building", (p.target, p.target_class)
    assert {(a.phrase, a.relation) for a in p.anchors} == relations, p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == [(1, side)], p.ordinals


@pytest.mark.parametrize(("text", "expected"), [
    ("the north-eastern tower of Holm Chapel", "w:ne"),
    ("the south western tower of Holm Chapel", "w:sw"),
    ("the south-western of the two towers of Holm Chapel", "w:sw"),
    ("the north-eastern of Holm Chapel's two towers", "w:ne"),
    ("the North East Tower of Holm Chapel", "w:ne"),  # capitalised (fixl38b): not one name
    ("the South West Tower of Holm Chapel", "w:sw"),
])
def test_the_tower_at_that_corner_of_the_whole_leads(text: str, expected: str) -> None:
    """Before: either tower, only near the chapel."""
    tower = {"man_made": "tower", "tower:type": "bell_tower", "building:part": "yes"}
    sws = world([
        tagged("w:chapel", box(0, 0, 60, 60), building="church", amenity="place_of_worship",
               name="Holm Chapel"),
        tagged("w:ne", box(48, 48, 60, 60), **tower),
        tagged("w:sw", box(0, 0, 12, 12), **tower),
        tagged("w:house", box(80, 80, 100, 100), building="house"),
    ], f"fixl37c-part-sides-{expected}")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]
    assert "satisfies all" in g.candidates[0].justification, g.candidates[0]
