"""The side of a part inside a whole is the side within the whole (issue 11): "the northern tower
of X" is the one of X's towers farthest north, as "the northern of the two towers of X" is, not
a tower north of X's middle. Both towers of a long church may stand at its east end, north and
south of its axis (munich_altstadt's Theatinerkirche), so neither lies north of the middle and a
building outside, north of it, passed the side. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


def _map() -> list:
    """A long chapel (west to east) with its two bell towers at the east end, one each side of
    its axis; a house to its north; a hall whose two wings are mapped as parts at its west end."""
    bell = {"man_made": "tower", "tower:type": "bell_tower", "building:part": "yes"}
    return [
        tagged("w:chapel", box(0, 0, 100, 40), building="church", amenity="place_of_worship",
               name="Holm Chapel"),
        tagged("w:ntower", box(80, 24, 92, 36), **bell),
        tagged("w:stower", box(80, 4, 92, 16), **bell),
        tagged("w:house", box(30, 60, 50, 80), building="house"),
        tagged("w:hall", box(200, 0, 300, 60), building="yes", name="Marlow Hall"),
        tagged("w:nwing", box(200, 35, 230, 60), building="yes"),
        tagged("w:swing", box(200, 0, 230, 25), building="yes"),
    ]


@pytest.mark.parametrize(("text", "expected"), [
    ("the northern tower of Holm Chapel", "w:ntower"),
    ("the south tower of Holm Chapel", "w:stower"),
    ("the north wing of Marlow Hall", "w:nwing"),
    ("the southern of the two towers of Holm Chapel", "w:stower"),
])
def test_the_part_farthest_that_way_within_the_whole_leads(text: str, expected: str) -> None:
    """Before: the side was north (south) of the chapel's middle, which neither tower is (both
    lie east of it): the house north of the chapel, outside it, or the other tower led."""
    interp, parse = interpret(text)
    g = ground(interp, parse, world(_map(), f"fixl38b-sides-within-{expected}"), seed=0,
               instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]
    assert "satisfies all" in g.candidates[0].justification, g.candidates[0]


def test_the_side_within_is_a_count_from_that_side_and_an_annex_keeps_its_side() -> None:
    """The part's side is read as "the northern of the two towers" is (inside X, the first from
    that side); an annex, joined onto X and outside it, still lies on that side of X."""
    p = parse_instruction("the north-eastern tower of Holm Chapel")
    assert {(a.phrase, a.relation) for a in p.anchors} == {("Holm Chapel", "inside")}, p.anchors
    assert [(o.n, o.side) for o in p.ordinals] == [(1, "northeast")], p.ordinals
    p = parse_instruction("the west annex of Marlow House")
    assert {(a.phrase, a.relation) for a in p.anchors} == {("Marlow House", "attached_to"),
                                                            ("Marlow House", "west_of")}
    assert not p.ordinals, p.ordinals
