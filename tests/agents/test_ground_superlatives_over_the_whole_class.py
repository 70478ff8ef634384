"""A distance superlative over a class with many members (issue 11, vancouver-unseen-v7 013: "Go
to the tree closest to Grandview Park", the map's closest tree 1.7 km off): the answer is
decided over every member of the class the map holds, against the anchor's geometry, not over
those a radius or a find limit kept; and with members mapped, the tree sought is no unmapped one
to look for in the buildings around the park."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point
from worlds_flow.sws.model import WorldObject


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return tagged(oid, Point(x, y), classify_point, natural="tree")


def _park_far_from_its_trees() -> list[WorldObject]:
    park = tagged("w:park", box(0, 0, 200, 120), leisure="park", name="Aldermoor Park")
    # Houses around the park; no tree within a kilometre of it.
    houses = [building(f"w:h{i}", box(-30 + 60 * i, 130, -5 + 60 * i, 150)) for i in range(5)]
    # A street of forty trees 1.3-1.5 km west (more than any find limit keeps), and one lone
    # tree 1.15 km east, the closest of all.
    street = [_tree(f"n:w{i}", -1300.0 - 5 * i, 60.0) for i in range(40)]
    return [park, *houses, *street, _tree("n:east", 1350.0, 60.0)]


def test_the_closest_tree_is_decided_over_every_tree_of_the_map() -> None:
    """Before: with no tree within the radius the tree was taken for an unmapped one and the
    houses by the park were the candidates; the closest tree was none of them."""
    text = "Go to the tree closest to Aldermoor Park."
    sws = world(_park_far_from_its_trees(), "wholeclass001")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    got = [c.object_id for c in g.candidates]
    assert got and got[0] == "n:east", got
    assert not any(i.startswith("w:h") for i in got), got


def test_a_closer_tree_of_many_near_the_anchor_still_wins() -> None:
    """Guard: with trees around the park the closest of them is the answer, as before."""
    objs = [*_park_far_from_its_trees(), _tree("n:by", 230.0, 60.0), _tree("n:by2", 260.0, 60.0)]
    text = "Go to the tree closest to Aldermoor Park."
    interp, parse = interpret(text)
    g = ground(interp, parse, world(objs, "wholeclass002"), seed=0, instruction=text)
    assert g.candidates[0].object_id == "n:by", [c.object_id for c in g.candidates]
