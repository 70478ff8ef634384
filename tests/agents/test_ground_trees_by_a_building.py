"""The tree closest to a building (issue 11, london-unseen-v7 017: "Of all the trees around St
Bride's church, the one closest to the church"): a map often draws a tree by a church within the
church's outline (its canopy over the eaves). Such a point is no part of the building, as a
building:part piece of a cathedral is: it stays a candidate, and the closest of all."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import Point, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return WorldObject(id=oid, cls="tree", subtype=None, footprint=Point(x, y), also=(),
                       names=MappingProxyType({}), tags=MappingProxyType({"natural": "tree"}))


def _candidates(objs: list[WorldObject], text: str, tag: str) -> list[str]:
    sws = StructuredWorldState(PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1),
                                                       source=f"memory:{tag}", content_hash=tag))
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    return [c.object_id for c in g.candidates]


def _churchyard() -> list[WorldObject]:
    church = building("w:ch", box(0, 0, 40, 20), use="church",
                      tags={"amenity": "place_of_worship"}, name="St Aldric")
    # t:in stands just inside the outline, by its south-east corner; the others around it.
    return [church, _tree("t:in", 38.5, 1.0), _tree("t:6", 46.0, 2.0), _tree("t:9", 20.0, -9.0),
            _tree("t:12", -12.0, 10.0), _tree("t:15", 20.0, 35.0)]


def test_a_tree_drawn_inside_a_church_outline_is_the_closest() -> None:
    """Before: every hit half inside an anchor building was taken for a part of it, so the tree
    at 0 m was no candidate and the one 6 m off was "the closest"."""
    for text in ("Of all the trees around St Aldric church, the one closest to the church.",
                 "The tree closest to St Aldric church."):
        got = _candidates(_churchyard(), text, "churchyard001")
        assert "t:in" in got, text
        assert got[0] == "t:in", (text, got)


def test_a_building_inside_an_anchor_building_is_still_a_part() -> None:
    """Guard: a building drawn within a named building's outline (a chapel piece of the
    cathedral) is still no building beside it."""
    cathedral = building("w:cat", box(0, 0, 80, 40), use="cathedral",
                         tags={"amenity": "place_of_worship"}, name="St Aldric")
    piece = building("w:piece", box(5, 5, 20, 20))
    beside = building("w:next", box(85, 0, 100, 20))
    got = _candidates([cathedral, piece, beside], "The building next to St Aldric.", "parts001")
    assert "w:piece" not in got
    assert got[0] == "w:next"
