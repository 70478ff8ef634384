"""A side and a part noun written with capitals ("the North East Tower of X", "the East Wing of
X") are still the part on that side of X (issue 11): read as one name running into X's, the
whole was sought near that name. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


@pytest.mark.parametrize(("text", "whole", "relations", "side"), [
    ("the North East Tower of Holm Chapel", "Holm Chapel", {"inside"}, "northeast"),
    ("The Northern Tower of Holm Chapel", "Holm Chapel", {"inside"}, "north"),
    ("the East Wing of Marlow House", "Marlow House", {"inside"}, "east"),
    ("South-West Spire of Holm Chapel, please", "Holm Chapel", {"inside"}, "southwest"),
    ("the West Annex of Marlow House", "Marlow House", {"attached_to", "west_of"}, None),
])
def test_a_capitalised_side_part_is_the_part_on_that_side(text: str, whole: str,
                                                          relations: set[str],
                                                          side: str | None) -> None:
    """Before: 'North East Tower of Holm Chapel' was one name, the chapel sought near it."""
    p = parse_instruction(text)
    assert p.target_class == "building", (p.target, p.target_class)
    assert {(a.phrase, a.relation) for a in p.anchors} == {(whole, r) for r in relations}, \
        p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == ([(1, side)] if side else []), p.ordinals


def test_a_capitalised_side_part_with_no_whole_stays_a_name() -> None:
    """Guard: "the East Wing" with no "of X" may be the map's own name for it."""
    p = parse_instruction("Fly to the East Wing.")
    assert p.target_name == "East Wing" or any(a.phrase == "East Wing" for a in p.anchors), p


@pytest.mark.parametrize(("text", "expected"), [
    ("the North East Tower of Holm Chapel", "w:ne"),
    ("the South West Tower of Holm Chapel", "w:sw"),
])
def test_the_capitalised_side_part_grounds_to_that_tower(text: str, expected: str) -> None:
    """Before: the chapel itself, sought near a name no object carries."""
    tower = {"man_made": "tower", "tower:type": "bell_tower", "building:part": "yes"}
    sws = world([
        tagged("w:chapel", box(0, 0, 60, 60), building="church", amenity="place_of_worship",
               name="Holm Chapel"),
        tagged("w:ne", box(48, 48, 60, 60), **tower),
        tagged("w:sw", box(0, 0, 12, 12), **tower),
        tagged("w:house", box(80, 80, 100, 100), building="house"),
    ], f"fixl38b-capitalised-sides-{expected}")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]
    assert "satisfies all" in g.candidates[0].justification, g.candidates[0]
