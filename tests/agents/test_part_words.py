"""The words for a whole's parts beside wing and tower (issue 11): a steeple, spire, belfry or
campanile is the tower the map tags (man_made=tower, tower:type=bell_tower), inside the whole;
an annex or extension is a building joined onto it. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


@pytest.mark.parametrize(("text", "relations", "side"), [
    ("the northern spire of Holm Chapel", {("Holm Chapel", "inside")}, "north"),
    ("the south steeple of the cathedral", {("cathedral", "inside")}, "south"),
    ("the east belfry of Holm Chapel", {("Holm Chapel", "inside")}, "east"),
    ("the western of the two belfries of Holm Chapel", {("Holm Chapel", "inside")}, "west"),
    ("the west annex of Marlow House", {("Marlow House", "attached_to"),
                                        ("Marlow House", "west_of")}, None),
])
def test_a_side_part_word_is_a_part_of_the_whole(text: str, relations: set,
                                                 side: str | None) -> None:
    """Before: the whole itself was sought, near its own name. A part inside X is on its side
    within X (counted from it, fixl38b); an annex, outside X, on that side of X."""
    p = parse_instruction(text)
    assert p.target_class == "building", (p.target, p.target_class)
    assert {(a.phrase, a.relation) for a in p.anchors} == relations, p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == ([(1, side)] if side else []), p.ordinals


def _map() -> list:
    """A chapel with a bell tower at each end, and a house with a wing joined on each side."""
    bell = {"man_made": "tower", "tower:type": "bell_tower", "building:part": "yes"}
    return [
        tagged("w:chapel", box(0, 0, 40, 80), building="church", amenity="place_of_worship",
               name="Holm Chapel"),
        tagged("w:nbell", box(10, 66, 30, 80), **bell),
        tagged("w:sbell", box(10, 0, 30, 14), **bell),
        tagged("w:house", box(200, 0, 240, 40), building="house", name="Marlow House"),
        tagged("w:wannex", box(185, 10, 200, 30), building="yes"),
        tagged("w:eannex", box(240, 10, 255, 30), building="yes"),
    ]


@pytest.mark.parametrize(("text", "expected"), [
    ("the northern steeple of Holm Chapel", "w:nbell"),
    ("the south belfry of Holm Chapel", "w:sbell"),
    ("the west annex of Marlow House", "w:wannex"),
    ("the east extension of Marlow House", "w:eannex"),
])
def test_the_part_word_grounds_to_the_part_on_that_side(text: str, expected: str) -> None:
    """Before: the chapel or the house itself, or any building near it."""
    interp, parse = interpret(text)
    g = ground(interp, parse, world(_map(), f"fixl37c-part-words-{expected}"), seed=0,
               instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]
    assert "satisfies all" in g.candidates[0].justification, g.candidates[0]
