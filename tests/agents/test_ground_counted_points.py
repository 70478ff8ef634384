"""A count among point objects ("the third of the five maples along X", "the second of the three
statues along Y"): the ordinal's unit names the class sought, so grounding ranks the matching set
by it as it does houses and buildings (issue 11, porto-unseen-v8). Invented sentences on invented
maps."""

from __future__ import annotations

from shapely.geometry import LineString, Point

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point


def _ground(objs, text: str, tag: str):
    interp, parse = interpret(text)
    return ground(interp, parse, world(objs, tag, (41.15, -8.61)), seed=0, instruction=text)


def _street():
    return tagged("w:rua", LineString([(0, 0), (0, 300)]), classify_line, highway="residential",
                  name="Rua Nova")


def test_a_count_among_trees_of_a_kind_ranks_the_tagged_ones_along_the_street() -> None:
    """Before: a tree was no counted unit, so "the third" ranked nothing; the untagged trees
    between the maples at the north end (they only may be maples) are no members of the five."""
    trees = [tagged(f"n:m{k}", Point(-4, 100 + 20 * k), classify_point, natural="tree",
                    genus="Acer") for k in range(5)]
    trees += [tagged(f"n:u{k}", Point(-4, 170 + 4 * k), classify_point, natural="tree")
              for k in range(2)]
    g = _ground([_street(), *trees], "the third of the five maples along Rua Nova", "counted01")
    assert g.candidates[0].object_id == "n:m2", [c.object_id for c in g.candidates[:5]]
    assert "number 3" in g.candidates[0].justification, g.candidates[0]


def test_a_count_among_statues_ranks_the_statues_along_the_street() -> None:
    """Before: "statue" was no counted unit either: the statues stood in a flat band."""
    statues = [tagged(f"n:b{k}", Point(5, 40 + 30 * k), classify_point, tourism="artwork",
                      artwork_type="statue", name=f"Figura {k}") for k in range(3)]
    g = _ground([_street(), *statues], "the second of the three statues along Rua Nova",
                "counted02")
    assert g.candidates[0].object_id == "n:b1", [c.object_id for c in g.candidates[:5]]
    assert "number 2" in g.candidates[0].justification, g.candidates[0]
