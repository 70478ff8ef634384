"""A square the map names on the garden in its middle and on the roads that ring it
(London's Charterhouse Square: leisure=garden and highway ways, all named so): the square is
all of them, so the buildings "on" it stand by its roads (issue 11, blind london-unseen-v9
016). Invented map."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, mapped
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

_SQUARE = "Elm Square"


def _road(oid: str, coords: list[tuple[float, float]]) -> WorldObject:
    tags = {"highway": "residential", "name": _SQUARE}
    return WorldObject(id=oid, cls="road", subtype="residential", footprint=LineString(coords),
                       also=(), names=MappingProxyType({"name": _SQUARE}),
                       tags=MappingProxyType(tags))


def _objects() -> list[WorldObject]:
    garden = mapped("w:garden", box(0, 0, 60, 60), {"leisure": "garden", "name": _SQUARE})
    south = _road("w:r1", [(-10, -10), (70, -10)])
    west = _road("w:r2", [(-10, -10), (-10, 70)])
    # the school across the south road from the garden (16 m from it, 7 m from the road's
    # line), and a bigger four-storey block across the west road
    school = building("w:school", box(20, -36, 30, -17), "school", 4,
                      tags={"amenity": "school"})
    block = building("w:block", box(-37, 20, -17, 30), "yes", 4)
    far = building("w:far", box(200, 200, 210, 211), "yes", 4)
    return [garden, south, west, school, block, far]


def _world(tag: str) -> StructuredWorldState:
    return StructuredWorldState(PriorLayer.from_objects(_objects(), LocalFrame(51.5, -0.1),
                                                        source=f"memory:{tag}", content_hash=tag))


def test_on_a_square_is_by_its_garden_or_its_roads() -> None:
    """Before: the name's area (the garden) was the whole anchor, so "next to" failed every
    building around the square (16 m from the garden) and the Examiner's FAIL sank whichever
    candidate was asked first."""
    text = "The four-storey school building on Elm Square, a small one, not much over 190 m2."
    interp, parse = interpret(text)
    g = ground(interp, parse, _world("sqgarden001"), seed=0, instruction=text)
    anchor = next(a for a in g.anchors if a.phrase == _SQUARE)
    assert anchor.object_ids[0] == "w:garden" and {"w:r1", "w:r2"} <= set(anchor.object_ids)
    best = g.candidates[0]
    assert best.object_id == "w:school", g.candidates
    assert f"next to {_SQUARE}: pass" in best.justification, best.justification


def test_the_relation_holds_of_the_area_or_of_the_roads() -> None:
    sws = _world("sqgarden002")
    garden, south, west, school = (sws.prior.get(i) for i in ("w:garden", "w:r1", "w:r2",
                                                             "w:school"))
    assert check_relation(school, [garden], "next_to", None, sws)[0] is not Outcome.PASS
    assert check_relation(school, [garden, south, west], "next_to", None, sws)[0] \
        is Outcome.PASS
    far = sws.prior.get("w:far")
    assert check_relation(far, [garden, south, west], "next_to", None, sws)[0] is Outcome.FAIL
